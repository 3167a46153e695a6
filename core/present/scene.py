"""The 3-D scene of a session and its results, as named numpy arrays (no Qt).

:func:`build_scene` turns a :class:`~core.model.session.Session` and its
:class:`~core.solve.Results` into a frozen :class:`Scene`: touched points
coloured by residual, fitted circles, axis arrows, frame triads, labels and
uncertainty cones, and a target where the diagnostics ask for one more touch
(:mod:`core.present.marks`), all in ONE frame (the world robot's base by default).  The
GUI's 3-D view (``calib_gui.views.view3d``) only hands these arrays to its plot
items, so everything drawn is testable headless.

Frames: positioner data is in the base of the robot that measured it
(``measured_by``) and is mapped with ``results.frames[measured_by]``; a
positioner whose robot is not placed in the world stays in that robot's base
and is listed in ``Scene.local`` and ``Scene.notes``.

The item types (:class:`Scene`, :class:`Polyline`, ...) and their colours are
in :mod:`core.present.scene_items`; this module re-exports them.
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from core.calibration.positioner_model import joint_transform
from core.geometry.transforms import Transform, Vector3, apply
from core.model.paths import SessionPath
from core.model.session import Session
from core.note import Note
from core.present.marks import Wanted, wanted_position
from core.present.scene_items import AXIS_RGBA as AXIS_RGBA  # the items and colours, re-exported: importers use core.present.scene
from core.present.scene_items import CIRCLE_RGBA as CIRCLE_RGBA
from core.present.scene_items import CONE_RGBA as CONE_RGBA
from core.present.scene_items import GREY as GREY
from core.present.scene_items import LABEL_RGBA as LABEL_RGBA
from core.present.scene_items import MARK_RGBA as MARK_RGBA
from core.present.scene_items import MAX_CONE_HALF_ANGLE as MAX_CONE_HALF_ANGLE
from core.present.scene_items import RESIDUAL_FULL_SCALE as RESIDUAL_FULL_SCALE
from core.present.scene_items import RGBA as RGBA
from core.present.scene_items import TRIAD_RGBA as TRIAD_RGBA
from core.present.scene_items import UNUSED as UNUSED
from core.present.scene_items import AxisArrow as AxisArrow
from core.present.scene_items import Cone as Cone
from core.present.scene_items import Label as Label
from core.present.scene_items import Mark as Mark
from core.present.scene_items import Polyline as Polyline
from core.present.scene_items import Scene as Scene
from core.present.scene_items import Triad as Triad
from core.present.scene_items import frozen_array as _frozen
from core.present.scene_items import residual_rgba as residual_rgba
from core.present.shapes import AUTO_CONE_TARGET as AUTO_CONE_TARGET  # the shapes, re-exported: importers use core.present.scene
from core.present.shapes import CIRCLE_SEGMENTS as CIRCLE_SEGMENTS
from core.present.shapes import CONE_SEGMENTS as CONE_SEGMENTS
from core.present.shapes import arrow_head, circle_polyline, cone_mesh, nice_exaggeration
from core.solve import Results

#: Notes of what is drawn in its measuring robot's base, because that robot is not placed in the world.
POSITIONER_IN_OWN_BASE = "positioner '{0}' is drawn in robot '{1}''s base: '{1}' is not placed in the world '{2}'"
PAIR_IN_OWN_BASE = "pair {0} is drawn in robot '{1}''s base: '{1}' is not placed in the world '{2}'"

# -- the scene ---------------------------------------------------------------------------


@dataclass
class _Builder:
    """Collects scene items while build_scene walks the session."""

    session: Session
    results: Results
    world: bool
    points: list[Vector3] = field(default_factory=list)
    rgba: list[RGBA] = field(default_factory=list)
    hollow: list[bool] = field(default_factory=list)
    residual: list[float] = field(default_factory=list)
    names: list[str] = field(default_factory=list)
    circles: list[Polyline] = field(default_factory=list)
    axes: list[AxisArrow] = field(default_factory=list)
    triads: list[Triad] = field(default_factory=list)
    labels: list[Label] = field(default_factory=list)
    cones: list[Cone] = field(default_factory=list)
    marks: list[Mark] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    local: list[str] = field(default_factory=list)
    cone_specs: list[tuple[str, Vector3, Vector3, float, float]] = field(default_factory=list)  # name, apex, u, length, sigma
    axis_labels: list[tuple[str, Vector3, float | None]] = field(default_factory=list)  # text, where, direction sigma

    @property
    def scene_frame(self) -> str | None:
        return self.results.world if self.world else None

    def to_scene(self, robot: str, key: str, kind: str) -> Transform:
        """T_robot_in_scene; identity (and ``key`` listed in Scene.local) when the robot is not placed."""
        if not self.world:
            return np.eye(4)
        T = self.results.frames.get(robot)
        if T is None:
            if key not in self.local:
                self.local.append(key)
                template = (POSITIONER_IN_OWN_BASE if kind == "positioner" else PAIR_IN_OWN_BASE)
                self.notes.append(Note(template, key, robot, self.scene_frame))
            return np.eye(4)
        return np.asarray(T, float)

    def add_point(self, xyz: Vector3, name: str, label: str, enabled: bool, residual: float | None, sigma: float) -> None:
        self.points.append(np.asarray(xyz, float))
        self.names.append(name)
        if not enabled:
            self.rgba.append(GREY)
            self.hollow.append(True)
            self.residual.append(math.nan)
        elif residual is None:
            self.rgba.append(UNUSED)
            self.hollow.append(False)
            self.residual.append(math.nan)
        else:
            self.rgba.append(residual_rgba(residual, sigma))
            self.hollow.append(False)
            self.residual.append(float(residual))
        if label:
            urgency = self.residual[-1] / sigma if sigma > 0 and math.isfinite(self.residual[-1]) else 0.0
            self.labels.append(Label(label, _frozen(xyz), "point", urgency=urgency))

    # -- one positioner: touches, circles, axis arrows, A_k and TCP triads (cones come later)

    def add_positioner(self, idx: int, key: str, prefix: str) -> None:
        session, pos = self.session, self.session.positioners[idx]
        T = self.to_scene(pos.measured_by, key, "positioner")
        fit = dict(self.results.positioners).get(idx)
        if fit is None:
            self.notes.append(Note("positioner '{0}' is not solved: its touches are drawn unfitted", key))
        axis_fit = dict(zip(fit.axis_indices, fit.axes)) if fit is not None else {}
        for k, axis in enumerate(pos.axes):
            af = axis_fit.get(k)
            for i, t in enumerate(axis.touches):
                if _placed_xyz(t.xyz):
                    res = af.residuals[i] if af is not None and i < len(af.residuals) else None
                    self.add_point(apply(T, np.asarray(t.xyz, float)), f"{key}/{axis.name}/{t.label or i + 1}", t.label,
                                   t.enabled, res, session.sigma(t.alignment))
        if fit is None:
            return
        size = max((a.radius for a in fit.axes), default=0.0)
        if not size > 0:
            size = 100.0 / session.units.length_to_mm
        for j, (k, af) in enumerate(zip(fit.axis_indices, fit.axes)):
            # the circle where the block's touches are: lower axes at the joint values the block's
            # touches share (home when they are zero or differ)
            lower = _lower_joints(pos.axes[k].touches, k, af.feature, pos, session)
            M = np.eye(4)
            for jj, kk in enumerate(fit.axis_indices[:j]):
                M = M @ joint_transform(fit.lines[jj], lower[kk])
            F = T @ M @ af.frame
            if af.linear:
                self.add_linear_axis(f"{key}/{af.name}", F, af, _joint_range(pos, k, session), size)
                self.triads.append(Triad(f"{key}/A{k + 1}", _frozen(T @ af.frame), 0.35 * size))
                continue
            self.circles.append(Polyline(f"{key}/{af.name}", _frozen(circle_polyline(F[:3, 3], F[:3, 0], F[:3, 1], af.radius)),
                                         CIRCLE_RGBA[k % len(CIRCLE_RGBA)]))
            # the axis arrow through the A_k origin (home pose), along the fitted direction
            H = T @ af.frame
            o, u = H[:3, 3], H[:3, 2]
            start, tip = o - 0.6 * size * u, o + 1.25 * size * u
            head = arrow_head(tip, u, 0.15 * size, 0.06 * size)
            self.axes.append(AxisArrow(f"{key}/{af.name}", _frozen(start), _frozen(tip), _frozen(head), AXIS_RGBA))
            sig = af.sigma.get("direction") if af.sigma else None
            has_cone = sig is not None and math.isfinite(sig)
            self.axis_labels.append((af.name, tip + 0.05 * size * u, float(sig) if has_cone else None))
            if has_cone:
                self.cone_specs.append((f"{key}/{af.name}", o, u, 1.25 * size, float(sig)))
            self.triads.append(Triad(f"{key}/A{k + 1}", _frozen(H), 0.35 * size))
            self.labels.append(Label(f"{prefix}A{k + 1}", _frozen(o - 0.08 * size * (H[:3, 0] + H[:3, 1])), "frame"))
        tcp = T @ fit.tcp
        self.triads.append(Triad(f"{key}/TCP", _frozen(tcp), 0.25 * size))
        # at the end of the TCP's Z axis: the TCP often sits on a touched feature, with its own label
        self.labels.append(Label(f"{prefix}TCP", _frozen(tcp[:3, 3] + 0.3 * size * tcp[:3, 2]), "frame"))

    def add_linear_axis(self, name: str, F: Transform, af, travel: tuple[float, float], size: float) -> None:
        """A linear axis: an arrow along its travel over the block's joint values, from the feature at joint zero."""
        o, u = F[:3, 3], F[:3, 2]
        lo, hi = (v * af.scale for v in travel)
        if hi - lo < 1e-9:
            lo, hi = 0.0, size
        start, tip = o + lo * u, o + hi * u
        head = arrow_head(tip, u, 0.15 * size, 0.06 * size)
        self.axes.append(AxisArrow(name, _frozen(start), _frozen(tip), _frozen(head), AXIS_RGBA))
        sig = af.sigma.get("direction") if af.sigma else None
        self.axis_labels.append((name.split("/")[-1], tip + 0.05 * size * u, float(sig) if sig is not None and math.isfinite(sig) else None))

    def add_tracks(self) -> None:
        """Each robot on a solved track: an arrow from its base at track zero along the travel (touched range)."""
        for t in self.results.tracks:
            if t.robot not in self.results.frames:
                continue
            values = [x.track for tr in self.session.tracks if tr.robot == t.robot for x in tr.touches if x.track is not None]
            values += [x.track for p in self.session.pairs if p.slave == t.robot for x in p.touches if x.track is not None]
            B0 = np.asarray(self.results.frames[t.robot], float)
            d = B0[:3, :3] @ t.travel
            lo, hi = (min(values, default=0.0), max(values, default=0.0))
            if hi - lo < 1e-9:
                lo, hi = 0.0, 1000.0 / self.session.units.length_to_mm
            start, tip = B0[:3, 3] + lo * d, B0[:3, 3] + hi * d
            u = d / np.linalg.norm(d)
            w = 0.04 * float(np.linalg.norm(tip - start))
            self.axes.append(AxisArrow(f"track/{t.robot}", _frozen(start), _frozen(tip), _frozen(arrow_head(tip, u, 2.5 * w, w)), AXIS_RGBA))

    def add_pair(self, q: int, key: str) -> None:
        """A pair's touches: the master's reading, mapped through the master's base."""
        pair = self.session.pairs[q]
        T = self.to_scene(pair.master, key, "pair")
        pf = next((p for p in self.results.pairs if p.index == q), None)
        if pf is None:
            self.notes.append(Note("pair {0} is not solved: its touches are drawn unfitted", key))
        for i, t in enumerate(pair.touches):
            if not _placed_xyz(t.master):
                continue
            res = pf.residuals[i] if pf is not None and i < len(pf.residuals) else None
            text = f"{key} {t.label}" if t.label and len(self.session.pairs) > 1 else t.label
            # a pair residual compares two readings (master and slave): its sigma is sqrt(2) sigma
            self.add_point(apply(T, np.asarray(t.master, float)), f"{key}/{t.label or i + 1}", text, t.enabled, res,
                           math.sqrt(2.0) * self.session.sigma(t.alignment))

    def add_wanted(self, wanted: Wanted, keys: dict[str, str]) -> None:
        """A target where ``wanted`` is (:mod:`core.present.marks`), its label and a legend line."""
        found = wanted_position(self.session, self.results, wanted)
        key = keys.get(wanted.owner)
        if found is None or key is None:
            return
        robot, xyz, text = found
        centre = _frozen(apply(self.to_scene(robot, key, "pair" if wanted.point is not None else "positioner"), xyz))
        self.marks.append(Mark(f"{key}/wanted", centre))
        self.labels.append(Label(text, centre, "mark", MARK_RGBA))
        # in the legend too: a narrow projection (1280 px wide) has no room for the label beside the target
        self.notes.append(Note("violet target ({0}): {1}", key, text))

    def add_cones(self, factor: float) -> None:
        """Cones of the collected axis directions, and the axis labels that state their sigma."""
        for name, apex, u, length, sig in self.cone_specs:
            half = min(factor * sig, MAX_CONE_HALF_ANGLE)
            verts, faces, outline = cone_mesh(apex, u, length, half)
            self.cones.append(Cone(name, _frozen(apex), _frozen(u), length, sig, half, _frozen(verts),
                                   _frozen(faces, np.int64), tuple(_frozen(o) for o in outline)))
        deg = self.session.units.angle == "deg"
        for text, where, sig in self.axis_labels:
            if sig is not None:
                shown = f"{math.degrees(sig):.3f} deg" if deg else f"{sig:.2e} rad"
                text = Note("{0} (sigma {1}, cone x{2:g})", text, shown, factor)
            self.labels.append(Label(text, _frozen(where), "axis"))
        if self.cone_specs:
            self.notes.append(Note("uncertainty cones: half angle = {0:g} x the 1-sigma of each axis direction", factor))

    def add_robots(self) -> None:
        """Base triads, sized from the extent of everything else (8 %, at least 50 mm)."""
        session, frames = self.session, self.results.frames
        if self.world:
            robots = [r for r in session.robots if r in frames]
        else:
            used = [p.measured_by for p in session.positioners] + [q.master for q in session.pairs]
            robots = [r for r in session.robots if r in used] or list(session.robots[:1])
        poses = {r: np.asarray(frames[r], float) if self.world else np.eye(4) for r in robots}
        parts = [np.asarray(self.points).reshape(-1, 3)] + [c.points for c in self.circles]
        parts.append(np.array([T[:3, 3] for T in poses.values()]).reshape(-1, 3))
        v = np.vstack(parts)
        cell_size = float(np.max(v.max(axis=0) - v.min(axis=0))) if len(v) else 0.0
        length = max(0.08 * cell_size, 50.0 / session.units.length_to_mm)
        for r, T in poses.items():
            self.triads.append(Triad(r, _frozen(T), length))
            text = Note("{0} (world)", r) if self.world and r == self.scene_frame else r
            self.labels.append(Label(text, _frozen(T[:3, 3] - 0.12 * length * (T[:3, 0] + T[:3, 1])), "frame"))
        if self.world:
            self.notes += [Note("robot '{0}' is not placed in the world: its base is not drawn", r)
                           for r in session.robots if r not in frames]
        else:
            self.notes.append(Note("world=False: each positioner is drawn in its measuring robot's base, each pair in its master's base"))

    def scene(self, factor: float) -> Scene:
        n = len(self.points)
        return Scene(
            points=_frozen(np.array(self.points).reshape(n, 3)),
            point_rgba=_frozen(np.array(self.rgba).reshape(n, 4)),
            point_hollow=_frozen(np.array(self.hollow, dtype=bool), bool),
            point_residual=_frozen(np.array(self.residual, dtype=float)),
            point_names=tuple(self.names),
            circles=tuple(self.circles), axes=tuple(self.axes), triads=tuple(self.triads), labels=tuple(self.labels),
            marks=tuple(self.marks),
            cones=tuple(self.cones), frame=self.scene_frame, units=self.session.units.length,
            cone_exaggeration=float(factor), local=tuple(self.local), notes=tuple(self.notes),
        )


def _placed_xyz(xyz: list) -> bool:
    return len(xyz) == 3 and all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in xyz)


def build_scene(session: Session, results: Results, *, world: bool = True,
                cone_exaggeration: float | None = None, wanted: Sequence[Wanted] = ()) -> Scene:
    """The scene of ``session`` and its ``results`` (see the module docstring).

    Parameters
    ----------
    session : Session
        The session the results were solved from (touches, labels, enabled flags).
    results : Results
        ``core.solve(session)``; what could not be fitted is not drawn, its
        touches are (in the UNUSED colour).
    world : bool
        True: everything in the world frame (``results.world``).  False: no cell
        frames are applied; each positioner is drawn in its measuring robot's
        base and each pair's touches in its master's base (useful for one
        robot, or to look at one positioner at a time).
    cone_exaggeration : float, optional
        Factor from the direction's 1-sigma to the drawn cone half angle.
        Default: the largest of 1, 2, 5, 10, ... keeping the widest cone
        within 8 deg (:func:`nice_exaggeration`).
    wanted : sequence of Wanted, optional
        The touches the diagnostics ask for (:func:`core.present.marks.wanted_touches`), each drawn as a
        target with its label (``Scene.marks``); those that cannot be placed are left out.

    Returns
    -------
    Scene
    """
    b = _Builder(session, results, world)
    pos_keys, pair_keys = scene_keys(session)
    for idx, key in enumerate(pos_keys):
        b.add_positioner(idx, key, f"{key} " if len(pos_keys) > 1 else "")
    for q, key in enumerate(pair_keys):
        b.add_pair(q, key)
    keys = {str(SessionPath(positioner=i)): k for i, k in enumerate(pos_keys)}
    keys |= {str(SessionPath(pair=q)): k for q, k in enumerate(pair_keys)}
    for w in wanted:
        b.add_wanted(w, keys)
    factor = cone_exaggeration if cone_exaggeration is not None else nice_exaggeration([c[4] for c in b.cone_specs])
    b.add_cones(factor)
    b.add_robots()
    if world:
        b.add_tracks()
    return b.scene(factor)


def scene_keys(session: Session) -> tuple[list[str], list[str]]:
    """The item-name keys of the session's positioners and pairs, by index (see :class:`Scene`)."""
    pos_keys = _unique_keys([p.name for p in session.positioners], [f"{p.name}@{p.measured_by}" for p in session.positioners])
    pair_keys = _unique_keys([f"{q.master}-{q.slave}" for q in session.pairs],
                             [f"{q.master}-{q.slave}#{i + 1}" for i, q in enumerate(session.pairs)])
    return pos_keys, pair_keys


def _unique_keys(plain: list[str], qualified: list[str]) -> list[str]:
    """``plain[i]`` where it is unique, else ``qualified[i]`` (e.g. 'HBS150' vs 'HBS150@B')."""
    return [p if plain.count(p) == 1 else q for p, q in zip(plain, qualified)]


def _joint_range(pos, k: int, session: Session) -> tuple[float, float]:
    """(min, max) of axis ``k``'s joint value over its block's usable touches (model units), (0, 0) if none."""
    f = pos.joint_factors(session.units)[k]
    q = [t.joints[k] * f for t in pos.axes[k].touches if t.enabled and t.is_complete() and len(t.joints) == len(pos.axes)]
    return (min(q), max(q)) if q else (0.0, 0.0)


def _lower_joints(touches, k: int, feature: str, pos, session: Session) -> list[float]:
    """Joint values (model units: rad, length for linear axes) of the axes below ``k`` shared by the block's
    touches of ``feature``; zeros otherwise."""
    to_rad = np.array(pos.joint_factors(session.units))
    n = len(pos.axes)
    rows = [t.joints for t in touches
            if t.enabled and t.is_complete() and len(t.joints) == n and pos.feature_of(k, t) == feature]
    if not rows:
        return [0.0] * n
    q = np.asarray(rows, float) * to_rad
    out = [0.0] * n
    for j in range(k):
        if np.ptp(q[:, j]) < 1e-9:
            out[j] = float(q[0, j])
    return out

