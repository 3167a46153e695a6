"""Coordinated motion: where a point on the positioner's plate is, in every robot's base.

What the calibration is for (paper eqs. 8 and 12): with the positioner at
joint values ``q``, a point ``p`` fixed to its plate (given in the
positioner's TCP frame) is at

    p_world = T_P1_in_world  (A_1^r)^-1  T_tcp^r(q)  p

where ``T_tcp^r(q)`` is the positioner's forward kinematics as measured by
robot ``r`` (:meth:`core.calibration.positioner.PositionerFit.forward_kinematics`),
``A_1^r`` its axis-1 frame in ``r``'s base and ``T_P1_in_world`` the axis-1
frame placed in the world by the cell (tree or joint fit).  For a tree this is
just ``T_r_in_world T_tcp^r(q)``.  Each robot then sees the point at
``T_R_in_world^-1 p_world``; a robot's TCP (eq. 12) goes the other way.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import BaseCalError, CalibrationError
from core.geometry.covariance import point_sigma
from core.geometry.transforms import Transform, Vector3, apply, invert
from core.note import Note

PLATE = "plate"


class WhereError(BaseCalError):
    """The coordinated-motion question cannot be answered (one line, names the positioner or robot)."""


@dataclass(frozen=True)
class Where:
    """A point on the positioner's plate at given joint values, in every robot's base (session units)."""

    positioner: str
    joints: tuple[float, ...]  # rad
    world: str
    via: str  # the robot whose measurement of the positioner gives the kinematics
    plate: Vector3  # the point in the positioner's TCP frame
    world_point: Vector3
    bases: dict[str, Vector3]  # robot -> the point in its base (robots with a known base)
    tcp: Transform  # positioner TCP in the world at the joints
    others: dict[str, float] = field(default_factory=dict)  # other measuring robot -> distance of its answer

    def to_dict(self, angle_unit_per_rad: float | Sequence[float] = 1.0) -> dict[str, Any]:
        """``angle_unit_per_rad``: one factor, or one per joint (1 for a linear axis)."""
        f = np.broadcast_to(np.asarray(angle_unit_per_rad, dtype=np.float64), (len(self.joints),))
        return {"positioner": self.positioner, "joints": [float(q * k) for q, k in zip(self.joints, f)], "world": self.world,
                "via": self.via, "plate": self.plate.tolist(), "world_point": self.world_point.tolist(),
                "bases": {k: v.tolist() for k, v in self.bases.items()}, "others": dict(self.others)}


def measurements(results, name: str) -> list:
    """The solved fits of positioner ``name`` whose robot's base is known, anchored ones first.

    Anchored: the measurement the cell placed the positioner's axis-1 frame
    with (tree) or used in the joint fit.
    """
    s = results.session
    if name not in [p.name for p in s.positioners]:
        names = ", ".join(dict.fromkeys(p.name for p in s.positioners)) or Note("none")
        raise WhereError(Note("positioner '{0}' is not in the session (positioners: {1})", name, names))
    fits = [f for _, f in results.positioners if f.name == name]
    if not fits:
        why = [e.message for e in results.errors if e.where.startswith("positioners") and name in e.message]
        raise WhereError(Note("positioner '{0}' is not solved ({1})", name, why[0]) if why else Note("positioner '{0}' is not solved", name))
    known = [f for f in fits if f.measured_by in results.frames]
    if not known or name not in results.frames:
        by = ", ".join(dict.fromkeys(f.measured_by for f in fits))
        raise WhereError(Note("positioner '{0}' is measured by {1}, not connected to the world '{2}' by any solved pair", name, by, results.world))
    anchored = _anchored(results, name, known)
    return [f for f in known if f.measured_by in anchored] + [f for f in known if f.measured_by not in anchored]


def _anchored(results, name: str, known: list) -> set[str]:
    net = results.network
    if net is not None and any(p == name for p, _ in net.positioner_links):
        return {r for p, r in net.positioner_links if p == name}
    return {known[0].measured_by}  # the tree places the positioner with its first connected measurement


def _default_fit(fits: list, anchored: set[str]):
    """The anchored measurement with the smallest axis-1 position uncertainty (first on ties)."""
    def key(f) -> float:
        if not f.frame_covariances:
            return float("inf")
        return float(np.trace(f.frame_covariances[0][3:, 3:]))

    cands = [f for f in fits if f.measured_by in anchored] or fits
    return min(cands, key=key)


def _check_joints(results, name: str, joints: Sequence[float]) -> NDArray[np.float64]:
    n_axes = {len(p.axes) for p in results.session.positioners if p.name == name}
    if not n_axes:
        measurements(results, name)  # raises: not in the session
    q = np.asarray(joints, dtype=np.float64).ravel()
    if len(q) not in n_axes:
        raise WhereError(Note("positioner '{0}' has {1} axes, got {2} joint values", name, min(n_axes), len(q)))
    if not np.all(np.isfinite(q)):
        raise WhereError(Note("positioner '{0}': joint values must be finite numbers", name))
    return q


def joints_to_model(session, positioner: str, joints: Sequence[float]) -> NDArray[np.float64]:
    """Joint values in session units (angle unit; length unit for linear axes) -> model units (rad; length)."""
    q = np.asarray(joints, dtype=np.float64).ravel()
    pos = next((p for p in session.positioners if p.name == positioner), None)
    if pos is None or len(pos.axes) != len(q):
        return q * session.units.angle_to_rad  # the checks of where() report the mismatch
    return q * np.array(pos.joint_factors(session.units))


def track_span(session, robot: str) -> tuple[float, float] | None:
    """The smallest and largest track value robot ``robot`` was calibrated at (its track and pair touches), or None.

    The session records no travel limits: this is the range the fit has seen,
    outside which a frame at a track value is an extrapolation.
    """
    values = [float(t.track) for t in getattr(session.track_of(robot), "touches", ()) if t.enabled and t.is_complete()]
    values += [float(t.track) for p in session.pairs if p.slave == robot for t in p.touches
               if t.enabled and t.track is not None and t.is_complete()]
    return (min(values), max(values)) if values else None


def tracked_bases(results, tracks: Mapping[str, float]) -> dict[str, tuple[Vector3, float]]:
    """Robot on a solved track -> (its base origin in the world at its value in ``tracks``, 1-sigma of that origin).

    The sigma includes the travel's uncertainty (:meth:`core.calibration.results.Results.frame_cov_at`),
    which grows with the distance from track zero.
    """
    _check_tracks(results, tracks)
    out = {}
    for robot, value in tracks.items():
        if results.track(robot) is None:
            continue
        p = results.frame_at(robot, value)[:3, 3]
        out[robot] = (p, point_sigma(results.frame_cov_at(robot, value), p))
    return out


def _robot(results, robot: str, tracks: Mapping[str, float] | None = None) -> Transform:
    """Robot ``robot``'s base in the world; on a track, at its value in ``tracks`` (default 0)."""
    if robot not in results.session.robots:
        raise WhereError(Note("unknown robot '{0}' (robots are: {1})", robot, ', '.join(results.session.robots)))
    if robot not in results.frames:
        raise WhereError(Note("robot '{0}' is not connected to the world '{1}' by any solved pair", robot, results.world))
    value = (tracks or {}).get(robot, 0.0)
    if value != 0.0 and results.track(robot) is None:
        raise WhereError(Note("robot '{0}' is not on a solved track: it has no track value", robot))
    return results.frame_at(robot, value)


def _check_tracks(results, tracks: Mapping[str, float] | None) -> None:
    for r in tracks or {}:
        _robot(results, r, tracks)


def tcp_in_world(results, name: str, joints_rad: Sequence[float], via: str | None = None) -> tuple[Transform, str]:
    """Pose of positioner ``name``'s TCP in the world at ``joints_rad`` and the robot whose kinematics were used."""
    fits = measurements(results, name)
    anchored = _anchored(results, name, fits)
    if via is None:
        fit = _default_fit(fits, anchored)
    else:
        sel = [f for f in fits if f.measured_by == via]
        if not sel:
            raise WhereError(Note("positioner '{0}' has no solved measurement by '{1}' (measured by: {2})", name, via, ', '.join(f.measured_by for f in fits)))
        fit = sel[0]
    q = _check_joints(results, name, joints_rad)
    try:
        fk = fit.forward_kinematics(q)
    except CalibrationError as exc:
        raise WhereError(Note("positioner '{0}': {1}", name, exc.message)) from exc
    return _base_of(results, fit, anchored) @ fk, fit.measured_by


def _base_of(results, fit, anchored: set[str]) -> Transform:
    """Where ``fit``'s robot-base description of the positioner sits in the world."""
    if fit.measured_by in anchored:
        return results.frames[fit.name] @ invert(fit.axes[0].frame)
    return results.frames[fit.measured_by]


def where(results, positioner: str, joints_rad: Sequence[float], point: ArrayLike, point_in: str = PLATE,
          via: str | None = None, tracks: Mapping[str, float] | None = None) -> Where:
    """Where a point on the plate is at ``joints_rad``, in every robot's base.

    Parameters
    ----------
    results : core.solve.Results
    positioner : str
    joints_rad : sequence of float, one per positioner axis (rad)
    point : array-like, shape (3,)
        In the positioner's TCP frame (``point_in='plate'``), or as read in
        robot ``point_in``'s base with the positioner at home (all joints 0).
    via : str, optional
        Use this robot's measurement of the positioner (default: the best one).
    tracks : mapping robot -> track value (length unit), optional
        Robots on tracks at these values (default 0: their bases at track zero).
        ``point_in`` and the positioner's measuring robot are read at track zero.

    Raises
    ------
    WhereError
        The positioner is unknown, not solved or not connected; wrong joint
        count; an unknown or unconnected robot.
    """
    p = np.asarray(point, dtype=np.float64).ravel()
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise WhereError(Note("point: expected 3 finite numbers X Y Z"))
    measurements(results, positioner)
    q = _check_joints(results, positioner, joints_rad)
    T, used = tcp_in_world(results, positioner, q, via)
    if point_in == PLATE:
        plate = p
    else:
        home, _ = tcp_in_world(results, positioner, np.zeros_like(q), used)
        plate = apply(invert(home), apply(_robot(results, point_in), p))
    pw = apply(T, plate)
    _check_tracks(results, tracks)
    bases = {r: apply(invert(_robot(results, r, tracks)), pw) for r in results.session.robots if r in results.frames}
    others = {}
    for f in measurements(results, positioner):
        if f.measured_by != used:
            T2, _ = tcp_in_world(results, positioner, q, f.measured_by)
            if point_in == PLATE:
                plate2 = p
            else:
                home2, _ = tcp_in_world(results, positioner, np.zeros_like(q), f.measured_by)
                plate2 = apply(invert(home2), apply(_robot(results, point_in), p))
            others[f.measured_by] = float(np.linalg.norm(apply(T2, plate2) - pw))
    return Where(positioner, tuple(float(v) for v in q), results.world, used, plate, pw, bases, T, others)


def robot_tcp(results, robot: str, xyz: ArrayLike, positioner: str | None = None,
              joints_rad: Sequence[float] | None = None, via: str | None = None,
              tracks: Mapping[str, float] | None = None) -> dict[str, Vector3]:
    """Robot ``robot``'s TCP position (in its own base) in every robot's base (paper eq. 12).

    ``tracks``: robots on tracks at these values (see :func:`where`).

    With ``positioner`` and ``joints_rad`` the result also has key ``'plate'``:
    the TCP in the positioner's TCP frame at those joints.
    """
    p = np.asarray(xyz, dtype=np.float64).ravel()
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise WhereError(Note("robot TCP: expected 3 finite numbers X Y Z"))
    _check_tracks(results, tracks)
    pw = apply(_robot(results, robot, tracks), p)
    out = {r: apply(invert(_robot(results, r, tracks)), pw) for r in results.session.robots if r in results.frames}
    if positioner is not None:
        T, _ = tcp_in_world(results, positioner, joints_rad if joints_rad is not None else [], via)
        out[PLATE] = apply(invert(T), pw)
    return out


def follow(results, positioner: str, plate_point: ArrayLike, joint_path: ArrayLike,
           via: str | None = None) -> dict[str, NDArray[np.float64]]:
    """The paper's following-motion experiment: a plate point along a joint path, in every robot's base.

    ``joint_path`` has shape (K, n_axes) in rad; returns robot -> (K, 3).
    """
    Q = np.atleast_2d(np.asarray(joint_path, dtype=np.float64))
    out: dict[str, list[Vector3]] = {}
    for q in Q:
        w = where(results, positioner, q, plate_point, PLATE, via)
        for r, v in w.bases.items():
            out.setdefault(r, []).append(v)
    return {r: np.array(v) for r, v in out.items()}
