"""What the Cell tab draws: robots and positioners, pairs and measurements, loop status.

A pure function of the solved results (:func:`cell_graph`), so the GUI's graph
widget only draws and everything it shows is testable headless.
"""
from __future__ import annotations

from dataclasses import dataclass

from core.calibration.results import Results
from core.note import Note

_LOOP = "{1:.2f} {2} at the working point (expected {3:.2f}), {4:.3f} {5} (expected {6:.3f})"
#: The loop lines' templates (a :class:`~core.note.Note` each), by consistency: (no suspect, with a suspect).
LOOP_TEXTS = {
    True: ("{0}: consistent: " + _LOOP, "{0}: consistent: " + _LOOP + "; suspect: {7}"),
    False: ("{0}: INCONSISTENT: " + _LOOP, "{0}: INCONSISTENT: " + _LOOP + "; suspect: {7}"),
}


@dataclass(frozen=True)
class GraphNode:
    name: str
    kind: str  # "robot" or "positioner"
    is_world: bool
    connected: bool  # its frame is known in the world


@dataclass(frozen=True)
class GraphEdge:
    a: str
    b: str
    kind: str  # "pair" or "positioner"
    label: str
    solved: bool
    status: str  # "ok", "in_bad_loop", "suspect", "unsolved"
    rms: float | None  # residual after the joint fit (or the direct fit), session length unit
    index: int  # session index (pairs[i] or positioners[i])


@dataclass(frozen=True)
class GraphLoop:
    cycle: tuple[str, ...]
    consistent: bool
    text: str


@dataclass(frozen=True)
class CellGraph:
    """What the Cell tab draws: robots and positioners, pairs and measurements, loop status."""

    nodes: tuple[GraphNode, ...]
    edges: tuple[GraphEdge, ...]
    loops: tuple[GraphLoop, ...]
    world: str | None


def cell_graph(results: Results) -> CellGraph:
    """The drawable graph of a solved session (every pair and positioner of the session, solved or not)."""
    s = results.session
    ang = 1.0 / s.units.angle_to_rad
    L, A = s.units.length, s.units.angle
    loops = results.loops
    net = results.network
    bad: set[tuple[str, int]] = set()
    suspects: set[tuple[str, int]] = set()
    graph_loops = []
    if loops is not None:
        for lp in loops:
            keys = {(loops.links[i].kind, loops.links[i].ref) for i in lp.links}
            if not lp.consistent:
                bad |= keys
                if lp.suspect is not None:
                    suspects.add((loops.links[lp.suspect].kind, loops.links[lp.suspect].ref))
            walk = " \u2192 ".join(lp.cycle + (lp.cycle[0],))
            values = (walk, lp.displacement, L, lp.expected_displacement, lp.rotation * ang, A, lp.expected_rotation * ang)
            if lp.suspect is not None:
                template = LOOP_TEXTS[lp.consistent][1]
                values += (loops.links[lp.suspect].label,)
            else:
                template = LOOP_TEXTS[lp.consistent][0]
            graph_loops.append(GraphLoop(lp.cycle, lp.consistent, Note(template, *values)))
    pair_rms: dict[int, float] = {}
    if net is not None:
        pair_rms = {r.index: r.rms for r in net.pairs}
    else:
        pair_rms = {q.index: q.rms for q in results.pairs}
    solved_pairs = {q.index for q in results.pairs}
    solved_pos = {i for i, _ in results.positioners}
    pos_rms = {i: (f.axes[0].rms if f.axes else float("nan")) for i, f in results.positioners}
    nodes = [GraphNode(r, "robot", r == results.world, r in results.frames) for r in s.robots]
    for name in dict.fromkeys(p.name for p in s.positioners):
        if name not in s.robots:
            nodes.append(GraphNode(name, "positioner", False, name in results.frames))
    edges = []

    def status(key: tuple[str, int], solved: bool) -> str:
        if not solved:
            return "unsolved"
        return "suspect" if key in suspects else "in_bad_loop" if key in bad else "ok"

    for i, p in enumerate(s.pairs):
        ok = i in solved_pairs
        edges.append(GraphEdge(p.master, p.slave, "pair", f"{p.master}-{p.slave}", ok, status(("pair", i), ok),
                               pair_rms.get(i) if ok else None, i))
    for i, p in enumerate(s.positioners):
        ok = i in solved_pos
        edges.append(GraphEdge(p.measured_by, p.name, "positioner", f"{p.name} by {p.measured_by}", ok,
                               status(("positioner", i), ok), pos_rms.get(i) if ok else None, i))
    return CellGraph(tuple(nodes), tuple(edges), tuple(graph_loops), results.world)
