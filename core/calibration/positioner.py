"""Positioner calibration: axis lines from TCP touches (paper section II-A).

Calibrating one positioner of a session: its usable touches, the fit (the
known-angle model of :mod:`core.calibration.positioner_model` by default;
``circle`` ignores the joint values: plane + circle per axis), and the result
(:class:`PositionerFit`).

Frames: ``A_k`` has Z = ``u_k``, origin = centre of the circle traced by the
axis' first feature (the foot of that feature on the axis line), X toward
the feature at joint value zero, Y = Z x X.  A linear axis has no line
position (translations do not determine it): its frame's origin is its first
feature at joint zero, X a fixed perpendicular of ``u_k``, and its ``scale``
(travel per unit of joint value, 1 for an exact encoder) is reported with its
sigma instead of a radius.  All in the base frame of the
robot that measured the touches (``measured_by``).
"""
from __future__ import annotations

import itertools
import operator
from collections.abc import Collection
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from core.calibration.positioner_model import (
    LINEAR,
    AxisModel,
    KnownAngleModel,
    Observation,
    joint_transform,
    solve_known_angles,
    undo_lower_axes,
)
from core.calibration.positioner_uncertainty import (
    DerivedLayout,
    axis_sigma,
    batch_jacobian,
    derived_batch,
    frame_jacobian,
    link_sigma,
    numeric_jacobian,
    propagate,
)
from core.calibration.residuals import ResidualSummary
from core.errors import CalibrationError, Problem
from core.geometry.fitting import check_not_collinear, circle_residuals, fit_circle, orient_normal
from core.geometry.poses import matrix_from_convention
from core.geometry.transforms import (
    Transform,
    Vector3,
    angle_between,
    cross,
    line_line_distance,
    make_transform,
    perpendicular_basis,
    point_line_distance,
    rotation_about_line,
    unit,
)
from core.model.session import ALIGNMENTS, Touch
from core.note import Note

# The model's names used by the analysis modules, importable from here as before the split.
__all__ = [
    "AxesSolution", "AxisFit", "AxisModel", "DerivedLayout", "KnownAngleModel", "Observation", "PositionerFit",
    "axis_frame", "axis_sigma", "batch_jacobian", "calibrate_positioner", "check_block", "collect_observations",
    "derived_batch", "derived_of_fit", "feature_links", "frame_jacobian", "joint_transform", "link_geometry", "link_sigma",
    "numeric_jacobian", "undo_lower_axes",
]

@dataclass(frozen=True)
class AxisFit(ResidualSummary):
    name: str
    origin: Vector3
    direction: Vector3
    frame: Transform
    radius: float
    feature: str
    residuals: tuple[float | None, ...]  # per touch of the block, file order; None = not used
    sigma: dict[str, float] = field(default_factory=dict)  # origin_across, origin_along, direction (rad), radius or scale
    kind: str = "rotary"  # or "linear": origin = first feature at joint zero, radius 0, scale fitted
    scale: float = 1.0  # linear: travel per unit of joint value

    @property
    def linear(self) -> bool:
        return self.kind == LINEAR


@dataclass(frozen=True)
class PositionerFit:
    """Result of calibrating one positioner (lengths in session units, angles in rad)."""

    name: str
    measured_by: str
    fit: str
    axes: tuple[AxisFit, ...]
    axis_indices: tuple[int, ...]  # which session axes were fitted (the others failed)
    lines: tuple[AxisModel, ...]  # fitted axis lines, same order as axes
    features: dict[str, Vector3]
    tcp: Transform  # positioner TCP at home, in measured_by's base (paper eq. 7)
    link_length: float | None = None
    axis_angle: float | None = None
    common_normal: float | None = None
    sigma: dict[str, float] = field(default_factory=dict)  # link_length, axis_angle (rad)
    covariance: NDArray[np.float64] | None = None  # of the fit parameters, touch-sigma scaled
    chi2: float | None = None
    dof: int = 0
    param_vector: NDArray[np.float64] | None = None
    model: KnownAngleModel | None = None  # the fit's parameterisation (for propagation)
    frame_covariances: tuple[NDArray[np.float64], ...] = ()  # 6x6 per axis frame, in measured_by's base
    left_out: tuple[str, ...] = ()  # session paths of the touches the fit left out (their residuals still reported)

    def forward_kinematics(self, joints_rad: NDArray[np.float64] | list[float], tcp: Transform | None = None) -> Transform:
        """Pose of the positioner TCP (paper eq. 8) in measured_by's base, joints in rad
        (a linear axis' value in the session's length unit; see ``Positioner.joint_factors``).

        Joint values of axes that could not be fitted must be zero.
        """
        q = np.asarray(joints_rad, dtype=np.float64)
        T = np.eye(4)
        for k, line in zip(self.axis_indices, self.lines):
            T = T @ joint_transform(line, q[k])
        missing = [k for k in range(len(q)) if k not in self.axis_indices and q[k] != 0]
        if missing:
            raise CalibrationError(Note("axis {0} of {1} is not calibrated: its joint value must be 0", missing[0] + 1, self.name))
        return T @ (self.tcp if tcp is None else tcp)

    def frame(self, axis: int) -> Transform:
        return self.axes[axis].frame

    def axis_fit(self, session_axis: int) -> AxisFit | None:
        """The fit of the session's axis ``session_axis`` (None when that axis failed)."""
        return self.axes[self.axis_indices.index(session_axis)] if session_axis in self.axis_indices else None


# -- observation handling ---------------------------------------------------------------


def feature_links(obs: list[Observation], n_axes: int) -> dict[str, int]:
    """The link each feature is fixed to: the highest axis whose value varies among its touches."""
    if not obs:
        return {}
    names = list(dict.fromkeys(o.feature for o in obs))
    index = {f: i for i, f in enumerate(names)}
    fidx = np.array([index[o.feature] for o in obs])
    q = np.array([o.joints for o in obs]).reshape(len(obs), -1)
    links: dict[str, int] = {}
    for i, name in enumerate(names):
        qf = q[fidx == i]
        varying = [k for k in range(n_axes) if np.ptp(qf[:, k]) > 1e-9]
        links[name] = max(varying) if varying else -1
    return links


def check_block(name: str, obs: list[Observation], k: int, joint_name: str, angle_to_unit: float, angle_unit: str,
                linear: bool = False) -> None:
    """Raise CalibrationError when a block cannot determine its axis.

    A linear axis (``angle_to_unit``/``angle_unit`` then its length unit)
    needs 3 touches at 2 or more joint values; its touches are collinear by nature.
    """
    if len(obs) < 3:
        raise CalibrationError(Note("axis '{0}' needs at least 3 enabled touches, got {1}", name, len(obs)))
    qk = np.array([o.joints[k] for o in obs])
    distinct = np.unique(np.round(qk, 9))
    if linear:
        if len(distinct) == 1:
            raise CalibrationError(Note("all touches of linear axis '{0}' are at one {1} value ({2:g} {3}): the axis must move between "
                                        "touches", name, joint_name, distinct[0] * angle_to_unit, angle_unit))
        return
    if len(distinct) == 1:
        raise CalibrationError(
            Note("all touches of axis '{0}' are at one {1} value ({2:g} {3}): the axis must turn between touches", name, joint_name, distinct[0] * angle_to_unit, angle_unit)
        )
    if len(distinct) < 3:
        raise CalibrationError(Note("axis '{0}' needs touches at 3 or more different {1} values, got {2}", name, joint_name, len(distinct)))
    check_not_collinear(np.array([o.point for o in obs]), Note("touches of axis '{0}'", name))


def axis_frame(line: AxisModel, feature_home: Vector3) -> tuple[Vector3, Transform, float]:
    """(origin, A_k frame, radius) of an axis line and its first feature's home position.

    A linear axis: origin = the feature's home, X = ``perpendicular_basis(u)[0]``, radius 0.
    """
    u = line.direction
    if line.linear:
        x = perpendicular_basis(u)[0]
        return feature_home, make_transform(np.column_stack([x, cross(u, x), u]), feature_home), 0.0
    d = feature_home - line.point
    origin = line.point + (d @ u) * u
    radial = feature_home - origin
    r = float(np.linalg.norm(radial))
    x = unit(radial) if r > 1e-12 else perpendicular_basis(u)[0]
    return origin, make_transform(np.column_stack([x, cross(u, x), u]), origin), r


def link_geometry(lines: list[AxisModel], origins: list[Vector3]) -> tuple[float, float, float]:
    """(link length, axis angle rad, common normal) between axes 1 and 2 (paper Table III)."""
    return (
        point_line_distance(origins[1], lines[0].point, lines[0].direction),
        angle_between(lines[0].direction, lines[1].direction),
        line_line_distance(lines[0].point, lines[0].direction, lines[1].point, lines[1].direction),
    )


def derived_of_fit(fit: PositionerFit) -> NDArray[np.float64]:
    """The derived vector (:class:`DerivedLayout`) of a fit result."""
    parts: list[NDArray[np.float64]] = []
    for a in fit.axes:
        parts += [a.origin, a.direction, np.array([a.scale if a.linear else a.radius]), a.frame[:3, 0]]
    if len(fit.axes) >= 2:
        parts.append(np.array([fit.link_length, fit.axis_angle], float))
    return np.concatenate(parts)


# -- calibrating one positioner of a session --------------------------------------------


#: What the fit reads of a touch, fetched in one pass over the touches (each pass over thousands of
#: touch objects costs memory traffic: they outgrow a core's L2 cache from about 4,000 per axis).
_TOUCH_FIELDS = operator.attrgetter("enabled", "joints", "xyz", "alignment", "feature")


def _usable(joints: list, xyz: list, touches: list[Touch], n_axes: int,
            to_model: NDArray[np.float64]) -> tuple[list[bool], NDArray[np.float64], NDArray[np.float64]]:
    """Which ``touches`` (their ``joints`` and ``xyz`` lists) are complete with ``n_axes`` joint values
    (:meth:`Touch.is_complete`), and the joints (in the model's units) and points of those that are,
    as (n, n_axes) and (n, 3) arrays.

    Checked in bulk when every value is a plain number (the common case), one touch at a time otherwise.
    """
    if {*map(len, joints)} <= {n_axes} and {*map(len, xyz)} <= {3} and \
            {*map(type, itertools.chain.from_iterable(joints)), *map(type, itertools.chain.from_iterable(xyz))} <= {float, int}:
        q, p = np.array(joints, float).reshape(len(touches), n_axes), np.array(xyz, float).reshape(len(touches), 3)
        ok = np.isfinite(q).all(axis=1) & np.isfinite(p).all(axis=1)
        if ok.all():
            return [True] * len(touches), q * to_model, p
        return ok.tolist(), q[ok] * to_model, p[ok]
    ok = [t.is_complete() and len(t.joints) == n_axes for t in touches]
    good = [t for t, g in zip(touches, ok) if g]
    return ok, np.array([t.joints for t in good], float).reshape(len(good), n_axes) * to_model, np.array([t.xyz for t in good], float).reshape(len(good), 3)


def collect_observations(pos, session, where: str) -> tuple[dict[int, list[Observation]], list[Problem]]:
    """Usable touches per axis block (enabled, complete), joints in rad."""
    to_model = np.array(pos.joint_factors(session.units))
    out: dict[int, list[Observation]] = {}
    warnings: list[Problem] = []
    sigma = {a: session.sigma(a) for a in ALIGNMENTS}
    n_axes = len(pos.axes)
    for k, axis in enumerate(pos.axes):
        fields = list(map(_TOUCH_FIELDS, axis.touches))
        enabled = [i for i, f in enumerate(fields) if f[0]]
        rows = [fields[i] for i in enabled]
        ok, joints, points = _usable([f[1] for f in rows], [f[2] for f in rows], [axis.touches[i] for i in enabled], n_axes, to_model)
        good: list[tuple[int, tuple]] = []
        for i, f, usable in zip(enabled, rows, ok):
            if not usable:
                warnings.append(Problem(f"{where}.axes[{k}].touches[{i}]", Note("touch is incomplete and was left out of the fit"), "incomplete_touch"))
                continue
            good.append((i, f))
        # one array per block (rows are the observations' joints and points): no small arrays per touch
        out[k] = [Observation(k, i, q, p, sigma[f[3]] if f[3] in sigma else session.sigma(f[3]), f[4] or pos.feature_of(k, axis.touches[i]))
                  for (i, f), q, p in zip(good, list(joints), list(points))]
    return out, warnings


def calibrate_positioner(pos, session, where: str, leave_out: Collection[str] = ()) -> tuple[PositionerFit | None, list[Problem], list[Problem]]:
    """Fit one positioner of ``session``; returns (fit or None, errors, warnings).

    An axis whose touches cannot determine it is an error for that axis; the
    other axes are still fitted when they do not depend on it.  ``leave_out``:
    session paths of touches the known-angle fit leaves out when the rest
    still determine it (:func:`core.calibration.positioner_model.solve_known_angles`).
    """
    by_block, warnings = collect_observations(pos, session, where)
    errors: list[Problem] = []
    to_unit = 1.0 / session.units.angle_to_rad
    good: list[int] = []
    for k, axis in enumerate(pos.axes):
        try:
            if axis.linear:
                check_block(axis.name, by_block[k], k, axis.name, 1.0, session.units.length, linear=True)
            else:
                check_block(axis.name, by_block[k], k, axis.name, to_unit, session.units.angle)
            good.append(k)
        except CalibrationError as exc:
            errors.append(Problem(f"{where}.axes[{k}]", exc.message))
    # A feature whose touches need an unfitted axis (non-zero joint value) cannot be used.
    all_obs = [o for k in good for o in by_block[k]]
    links = feature_links(all_obs, len(pos.axes))
    for k in list(good) if len(good) < len(pos.axes) else ():  # only an axis left out can block a touch
        for o in by_block[k]:
            blocked = [j for j in range(links[o.feature] + 1) if j not in good and abs(o.joints[j]) > 1e-12]
            if blocked:
                j = blocked[0]
                errors.append(Problem(f"{where}.axes[{k}]", Note("axis '{0}' cannot be placed at home: its touches are at {1} != 0 and axis '{1}' is not solved", pos.axes[k].name, pos.axes[j].name)))
                good.remove(k)
                break
    if not good:
        return None, errors, warnings
    obs = [o for k in good for o in by_block[k]]
    links = feature_links(obs, len(pos.axes))
    first = [by_block[k][0].feature for k in good]
    try:
        if pos.fit == "circle" and any(pos.axes[k].linear for k in good):
            raise CalibrationError(Note("fit 'circle' has no linear axes: use known_angles"))
        if pos.fit == "circle":
            fit = _fit_circle_mode(pos, by_block, good, links, first)
        else:
            gone = {(k, i) for k in good for i in range(len(pos.axes[k].touches))
                    if f"{where}.axes[{k}].touches[{i}]" in leave_out} if leave_out else set()
            fit = _fit_known_angles(pos, by_block, obs, good, links, first, gone)
    except (CalibrationError, np.linalg.LinAlgError, ValueError) as exc:
        reason = exc.message if isinstance(exc, CalibrationError) and not exc.where else str(exc)  # a Note stays one
        errors.append(Problem(where, Note("positioner '{0}' could not be fitted: {1}", pos.name, reason)))
        return None, errors, warnings
    tcp = fit.axes[-1].frame
    if pos.tcp is not None:
        tcp = make_transform(matrix_from_convention(pos.tcp.rotation_key, pos.tcp.rotation), pos.tcp.xyz)
    lines = fit.lines
    origins = [a.origin for a in fit.axes]
    ll = ang = cn = None
    if len(lines) >= 2:
        ll, ang, cn = link_geometry(lines, origins)
        if lines[0].linear or lines[1].linear:  # no line position: only the angle is defined
            ll = cn = None
    return PositionerFit(
        name=pos.name, measured_by=pos.measured_by, fit=pos.fit, axes=tuple(fit.axes), axis_indices=tuple(good),
        lines=tuple(lines), features=fit.features, tcp=tcp, link_length=ll, axis_angle=ang, common_normal=cn,
        sigma=fit.sigma, covariance=fit.covariance, chi2=fit.chi2, dof=fit.dof,
        param_vector=fit.x, model=fit.model, frame_covariances=fit.frame_covariances,
        left_out=tuple(f"{where}.axes[{o.block}].touches[{o.index}]" for o in fit.left_out),
    ), errors, warnings


def _residual_tuple(pos, k: int, by_block: dict[int, list[Observation]], values: dict[tuple[int, int], float]) -> tuple[float | None, ...]:
    return tuple(values.get((k, i)) for i in range(len(pos.axes[k].touches)))


@dataclass(frozen=True)
class AxesSolution:
    """What a fit mode (known angles or circle) solves: the axes and what only the known-angle fit has."""

    axes: list[AxisFit]
    lines: list[AxisModel]
    features: dict[str, Vector3]
    sigma: dict[str, float] = field(default_factory=dict)  # link_length, axis_angle (rad)
    covariance: NDArray[np.float64] | None = None  # of the parameters x
    chi2: float | None = None
    dof: int = 0
    x: NDArray[np.float64] | None = None
    model: KnownAngleModel | None = None
    frame_covariances: tuple[NDArray[np.float64], ...] = ()
    left_out: list[Observation] = field(default_factory=list)


def _fit_known_angles(pos, by_block, obs, good, links, first, leave_out: Collection[tuple[int, int]] = ()) -> AxesSolution:
    model, x, cov, left = solve_known_angles(obs, by_block, good, links, [pos.axes[k].type for k in good], leave_out)
    lines, feats = model.unpack(x)
    pred = model.predict(x)
    dist = np.linalg.norm(pred - model.points, axis=1)
    residuals: dict[int, list[float | None]] = {k: [None] * len(pos.axes[k].touches) for k in good}  # None: not in the fit
    for o, d in zip(obs, dist.tolist()):
        residuals[o.block][o.index] = d
    per_axis_sigma, extra_sigma, frame_covs = propagate(model, x, cov, first)
    axes = []
    for j, k in enumerate(good):
        origin, frame, r = axis_frame(lines[j], feats[first[j]])
        axes.append(AxisFit(pos.axes[k].name, origin, lines[j].direction, frame, r, first[j],
                            tuple(residuals[k]), per_axis_sigma[j], lines[j].kind, lines[j].scale))
    chi2 = float(np.sum(model.residuals(x) ** 2))
    dof = 3 * len(obs) - model.n_params
    return AxesSolution(axes, lines, feats, extra_sigma, cov, chi2, dof, x, model, tuple(frame_covs), left)


def _fit_circle_mode(pos, by_block, good, links, first) -> AxesSolution:
    """Plane + circle per axis on its first feature's touches (joint values only orient it)."""
    lines: list[AxisModel] = []
    axes: list[AxisFit] = []
    feats: dict[str, Vector3] = {}
    for j, k in enumerate(good):
        sel = [o for o in by_block[k] if o.feature == first[j]]
        if len(sel) < 3:
            raise CalibrationError(Note("axis '{0}': fit 'circle' needs 3 touches of feature '{1}', got {2}", pos.axes[k].name, first[j], len(sel)))
        pts_a = np.array([undo_lower_axes(lines, good, j, o.joints, o.point) for o in sel])
        circ = fit_circle(pts_a)
        angles = [o.joints[k] for o in sel]
        u = orient_normal(circ.center, circ.normal, pts_a, angles)
        line = AxisModel(circ.center, u)
        # the feature at joint value zero: each touch turned back by its own angle, averaged in angle
        back = [rotation_about_line(circ.center, u, -a)[:3, :3] @ (p - circ.center) for p, a in zip(pts_a, angles)]
        home = circ.center + circ.radius * unit(np.mean([unit(b - (b @ u) * u) for b in back], axis=0))
        origin, frame, _ = axis_frame(line, home)
        feats[first[j]] = home
        res = circle_residuals(pts_a, circ.center, u, circ.radius)
        values = {(o.block, o.index): float(d) for o, d in zip(sel, res)}
        lines.append(line)
        axes.append(AxisFit(pos.axes[k].name, origin, u, frame, circ.radius, first[j], _residual_tuple(pos, k, by_block, values)))
    return AxesSolution(axes, lines, feats)
