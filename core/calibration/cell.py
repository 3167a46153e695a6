"""The cell: every robot's and positioner's base in the world (paper II-C, eqs. 13-14).

Pair results form a graph of robots; for a tree, each base is found by
composing pair transforms along the tree of pairs from the world robot,
inverting an edge where needed (a pair A->B also gives B->A).  Covariances
(6x6, left perturbations in the world frame, see :mod:`core.calibration.pairs`) are
propagated along the same chain.  With redundancy (cycles of pairs, a
positioner measured by several robots) :func:`place_frames` fits every base
jointly and checks every loop (:mod:`core.calibration.network`); :func:`reexpress`
changes the world without refitting.
"""
from __future__ import annotations

from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from core.calibration.network import LoopReport, NetworkFit, build_network, fit_network, loop_closures
from core.calibration.pairs import PairFit
from core.calibration.positioner import PositionerFit
from core.calibration.results import Results
from core.errors import Problem
from core.geometry.covariance import Cov6, compose_with_cov, invert_with_cov
from core.geometry.transforms import Transform, invert
from core.model.session import Session
from core.note import Note


@dataclass(frozen=True)
class Edge:
    """A measured relation: ``T_child_in_parent`` with its covariance (in the parent's base)."""

    parent: str
    child: str
    transform: Transform
    covariance: Cov6
    index: int  # pair index in the session


def compose_tree(world: str, robots: list[str], edges: list[Edge]) -> tuple[dict[str, Transform], dict[str, Cov6], dict[str, list[int]]]:
    """Each robot reachable from ``world`` (breadth first): pose, covariance and the pairs used.

    Robots not connected to the world are absent from the result.
    """
    adj: dict[str, list[tuple[str, Transform, Cov6, int]]] = {r: [] for r in robots}
    for e in edges:
        adj.setdefault(e.parent, []).append((e.child, e.transform, e.covariance, e.index))
        Ti, ci = invert_with_cov(e.transform, e.covariance)
        adj.setdefault(e.child, []).append((e.parent, Ti, ci, e.index))
    poses = {world: np.eye(4)}
    covs = {world: np.zeros((6, 6))}
    paths: dict[str, list[int]] = {world: []}
    queue = deque([world])
    while queue:
        a = queue.popleft()
        for b, T_ab, c_ab, idx in adj.get(a, []):
            if b in poses:
                continue
            poses[b], covs[b] = compose_with_cov(poses[a], covs[a], T_ab, c_ab)
            paths[b] = paths[a] + [idx]
            queue.append(b)
    return poses, covs, paths


def express_in(frames: dict[str, Transform], new_world: str) -> dict[str, Transform]:
    """Re-express every frame in ``new_world``'s base without refitting."""
    W = invert(frames[new_world])
    return {k: W @ T for k, T in frames.items()}


def _tree_frames(session: Session, world: str, positioners: Sequence[tuple[int, PositionerFit]],
                 pairs: Sequence[PairFit]) -> tuple[dict[str, Transform], dict[str, Cov6], list[Problem]]:
    """The paper's composition (eqs. 13-14) along the breadth-first tree of pairs from ``world``."""

    frames: dict[str, Transform] = {}
    covs: dict[str, Cov6] = {}
    warnings: list[Problem] = []
    edges = [Edge(p.master, p.slave, p.transform, p.covariance, p.index) for p in pairs]
    poses, pcovs, _ = compose_tree(world, session.robots, edges)
    for r in session.robots:
        if r in poses:
            frames[r], covs[r] = poses[r], pcovs[r]
        else:
            warnings.append(unconnected_warning(r, world))
    for _, fit in positioners:
        if fit.measured_by in poses and fit.name not in frames:
            frames[fit.name], covs[fit.name] = compose_with_cov(
                poses[fit.measured_by], pcovs[fit.measured_by], fit.axes[0].frame,
                fit.frame_covariances[0] if fit.frame_covariances else np.zeros((6, 6)))
    return frames, covs, warnings


@dataclass(frozen=True)
class Placement:
    """Every frame in the world with its covariance, the warnings, and the network fit when there is one."""

    frames: dict[str, Transform]
    covariances: dict[str, Cov6]
    warnings: list[Problem]
    network: NetworkFit | None = None
    loops: LoopReport | None = None


def place_frames(session: Session, positioners: Sequence[tuple[int, PositionerFit]], pairs: Sequence[PairFit]) -> Placement:
    """Every robot's base and every positioner's axis-1 frame in the world.

    A tree of pairs (no redundancy) is composed as the paper does.  With
    redundancy (pairs forming cycles, a positioner measured by several
    robots) every base is fitted jointly over the raw touches
    (:func:`core.calibration.network.fit_network`), starting from the composed
    tree, and the placement carries the joint fit and the loop closures (they
    become ``Results.network`` and ``Results.loops``).
    """
    world = session.world_robot
    if world is None:
        return Placement({}, {}, [])
    net = build_network(session, positioners, pairs)
    if not net.needs_joint_fit:
        tree, tree_covs, tree_warnings = _tree_frames(session, world, positioners, pairs)
        return Placement(tree, tree_covs, list(net.warnings) + tree_warnings)
    warnings: list[Problem] = list(net.warnings)
    fit = fit_network(net, world)
    loops = loop_closures(net)
    frames: dict[str, Transform] = {}
    covs: dict[str, Cov6] = {}
    for r in session.robots:
        if r in fit.frames:
            frames[r], covs[r] = fit.frames[r], fit.frame_cov(r)
        else:
            warnings.append(unconnected_warning(r, world))
    for name in fit.order:
        if name not in frames:
            frames[name], covs[name] = fit.frames[name], fit.frame_cov(name)
    for lp in loops.inconsistent:
        walk = "-".join(lp.cycle + (lp.cycle[0],))
        sus = f"; suspect: {loops.links[lp.suspect].label}" if lp.suspect is not None else ""
        L = session.units.length
        warnings.append(Problem("network", Note("loop {0} does not close: {1:.3g} {2} at the working point, {3:.3g} {2} expected (chi2 {4:.1f}, {5} "
                                                "dof){6}", walk, lp.displacement, L, lp.expected_displacement, lp.chi2, lp.dof, sus), "loop_inconsistent"))
    return Placement(frames, covs, warnings, network=fit, loops=loops)


def unconnected_warning(robot: str, world: str) -> Problem:
    """The warning for a robot that no solved pair connects to the world."""
    return Problem("robots", Note("robot '{0}' is not connected to the world '{1}' by any solved pair: its base is unknown", robot, world), "unconnected")


def reexpress(results: Results, new_world: str) -> Results:
    """``results`` with every frame and covariance in ``new_world``'s base, without refitting.

    Frames are re-expressed (:func:`express_in`); covariances come from the
    joint covariance of the network fit, or, for a tree, by composing the
    direct pair results again from the new world.  Loops and residuals do
    not depend on the world and are kept as they are.

    Raises
    ------
    ValueError
        If ``new_world`` is not a robot whose base is known.
    """
    robots = results.session.robots
    if new_world not in robots or new_world not in results.frames:
        known = ", ".join(r for r in robots if r in results.frames) or "none"
        raise ValueError(f"world '{new_world}' must be a robot whose base is known (known: {known})")
    frames = express_in(results.frames, new_world)
    net = results.network
    covs: dict[str, Cov6] = {}
    if net is not None:
        for name in frames:
            if name in net.frames:
                frames[name], covs[name] = net.relative(name, new_world)
    else:
        _, tree_covs, _ = _tree_frames(results.session, new_world, list(results.positioners), list(results.pairs))
        covs = {k: tree_covs[k] for k in frames if k in tree_covs}
    # the same robots stay unconnected (the new world is in the old one's component); say so from the new world
    unconnected = [r for r in robots if r not in results.frames]
    warnings = tuple(w for w in results.warnings if w.code != "unconnected") + tuple(unconnected_warning(r, new_world) for r in unconnected)
    return replace(results, frames=frames, frames_cov=covs, world=new_world, warnings=warnings)

