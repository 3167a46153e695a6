"""Weak touch geometry (short arc, small radius, close joint values, a positioner axis whose touches cannot name a
slip, collinear pair points, pair points where a slip hides), with the gain of a fix.

The predicted sigma of each suggestion is that of the known-angle fit of a
modified noise-free copy of the session (:mod:`core.analysis.planning`), taken
from the fit's Jacobian at the fitted geometry
(:func:`core.analysis.plan_information.linearised_prediction`), and so is the
slip a positioner axis' touches can name
(:meth:`core.analysis.plan_information.PlanInformation.named_slip`).
A pair's hidden slip (:func:`hidden_slip`) is measured on its noise-free
points, by rigid refits.
"""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from core.analysis.deletion import chi2_limit
from core.analysis.plan_information import PlanInformation, linearised_prediction
from core.analysis.planning import (
    Block,
    PairPlan,
    PositionerLayout,
    block_touches,
    blocks_of,
    predict_pair,
    rotation_condition,
)
from core.analysis.statistics import pair_used, rms_sigma
from core.calibration.pairs import PairFit
from core.calibration.positioner import PositionerFit
from core.calibration.track import pair_readings, slave_at_track_zero
from core.errors import CalibrationError
from core.geometry.fitting import fit_rigid
from core.model.session import Positioner, Session
from core.note import Note, join_notes

#: Geometry thresholds (angles in deg, lengths in mm).
MIN_ARC_DEG = 60.0
TARGET_ARC_DEG = 120.0
MIN_RADIUS_MM = 50.0
TARGET_RADIUS_MM = 150.0
MIN_GAP_DEG = 5.0
MAX_CONDITION = 25.0
#: Linear axes: touches spanning less than MIN_TRAVEL_MM of the travel are warned, with a touch TARGET_TRAVEL_MM
#: from the lowest one suggested (the direction sigma of a line fit falls as 1 / span).
MIN_TRAVEL_MM = 200.0
TARGET_TRAVEL_MM = 500.0
#: A pair is warned when a slip this large (mm: a tens digit typed wrong) in one point's reading can pass the test.
HIDDEN_SLIP_MM = 10.0
#: ... tried at the points whose readings a rigid motion absorbs most of, at most this many (each costs some 20 refits).
WEAKEST_POINTS = 4
#: A positioner axis is warned when its touches cannot name a slip this large (mm) in one typed coordinate ...
NAMED_SLIP_MM = 10.0
#: ... for blocks of at most this many touches (each costs a pass over the plan's touches).
NAMED_SLIP_TOUCHES = 12


@dataclass(frozen=True)
class GeometryWarning:
    """A weak touch geometry, what to do about it, and what it would gain."""

    code: str  # short_arc | small_radius | close_joint_values | short_travel | unnamed_slip | collinear_points | hidden_slip
    where: str
    message: str
    quantity: str  # the sigma that the suggestion improves
    current: float | None
    predicted: float | None
    #: ``unnamed_slip``: the joint value (deg) of the warned axis for a further touch that names a slip of a tens
    #: digit, the other axes as its touches have them (the guided mode offers to add it); None: no such touch
    further_touch: float | None = None
    #: ``hidden_slip``: the point (the master's base, session length unit) the warning suggests touching too
    further_point: tuple[float, float, float] | None = None

    def to_dict(self) -> dict[str, Any]:
        extra: dict[str, Any] = {} if self.further_touch is None else {"further_touch": self.further_touch}
        if self.further_point is not None:
            extra["further_point"] = list(self.further_point)
        return {"code": self.code, "where": self.where, "message": self.message, "quantity": self.quantity,
                "current": self.current, "predicted": self.predicted, **extra}


def positioner_warnings(pos: Positioner, p_index: int, fit: PositionerFit, session: Session) -> list[GeometryWarning]:
    """Weak geometry of each axis block, with the sigma a better plan would give.

    The prediction is the covariance of the known-angle fit of a noise-free
    copy of the session's touches (fitted geometry), with the one change the
    warning suggests (:func:`linearised_prediction`); one touch sigma (the RMS
    of the used touches) is assumed for the copy.  A rotary axis is warned of a short
    arc, a small radius and close joint values; a linear axis of a short
    travel (:data:`MIN_TRAVEL_MM`), with its direction sigma if it were
    touched :data:`TARGET_TRAVEL_MM` further too.
    """
    L = session.units.length
    to_mm = session.units.length_to_mm
    layout_mm, blocks, sigma_mm = _plan_inputs(pos, fit, session)
    out: list[GeometryWarning] = []

    deg_to_unit = math.pi / 180.0 / session.units.angle_to_rad

    def prediction(bl: list, lay: PositionerLayout) -> tuple[dict[str, float], ...] | None:
        """The predicted sigma of each axis for the touch blocks ``bl`` (None when they cannot be solved)."""
        try:
            return linearised_prediction(lay, bl, sigma_mm)
        except (CalibrationError, np.linalg.LinAlgError):
            return None

    current_plan = _lazy_plan(layout_mm, blocks, sigma_mm)  # the current plan's, built once for every axis and key

    def changed(j: int, key: str, add: Block, remove: int | None = None) -> float | None:
        """Predicted sigma (session units) of ``key`` of axis j for the current plan with touches ``add`` added to
        block j and its touch ``remove`` left out."""
        info = current_plan()
        if info is None:
            return None
        try:
            return value(info.predict(j, add, remove), j, key)
        except (CalibrationError, np.linalg.LinAlgError):
            return None

    def value(p: tuple[dict[str, float], ...] | None, j: int, key: str) -> float | None:
        """Sigma (session units) of ``key`` of axis j in a prediction."""
        if p is None:
            return None
        v = p[j][key]
        return v * deg_to_unit if key == "direction" else v / to_mm

    def predicted(bl: list, lay: PositionerLayout, j: int, key: str = "origin_across") -> float | None:
        """Predicted sigma (session units) of ``key`` of axis j for the touch blocks ``bl``."""
        return value(prediction(bl, lay), j, key)

    now: list[tuple[dict[str, float], ...] | None] = []  # the current plan's prediction, computed once for every axis and key

    def current_of(j: int, key: str = "origin_across") -> float | None:
        if not now:
            info = current_plan()
            now.append(None if info is None else info.predict())
        return value(now[0], j, key)

    for j, k in enumerate(fit.axis_indices):
        a = fit.axes[j]
        where = f"positioners[{p_index}].axes[{k}]"
        feat = a.feature
        qs = [q[j] for q, f in blocks[j] if f == feat] or [q[j] for q, _ in blocks[j]]
        if not qs:
            continue
        ref = next(q for q, f in blocks[j] if f == feat)
        span = max(qs) - min(qs)

        def touch_at(angle: float) -> Block:
            q = list(ref)
            q[j] = angle
            return [(tuple(q), feat)]

        if a.linear:  # joint values in mm; arcs, radii and angle gaps do not apply
            if span < MIN_TRAVEL_MM:
                target = min(qs) + TARGET_TRAVEL_MM
                pred, current = changed(j, "direction", touch_at(target)), current_of(j, "direction")
                out.append(GeometryWarning(
                    "short_travel", where,
                    Note("axis '{0}': its touches span only {1:.3g} {2} of its travel: touch at {3:.3g} {2} too (if the axis "
                         "reaches it): the direction sigma drops from {4} to {5} {6}", a.name, span / to_mm, L, target / to_mm, _fmt(current), _fmt(pred), session.units.angle), "direction", current, pred))
            continue
        if span < MIN_ARC_DEG:
            target = min(qs) + TARGET_ARC_DEG
            pred, current = changed(j, "origin_across", touch_at(target)), current_of(j)
            out.append(GeometryWarning(
                "short_arc", where,
                Note("axis '{0}': its touches span only {1}: touch at {2} too (if the axis reaches it): the origin sigma "
                     "across the axis drops from {3} to {4} {5}", a.name, joint_text(span, session), joint_text(target, session),
                     _fmt(current), _fmt(pred), L), "origin_across", current, pred))
        r_mm = a.radius * to_mm
        if r_mm < MIN_RADIUS_MM:
            # with known angles the centre does not depend on the radius; the direction does (its lever arm)
            pred = predicted(blocks, layout_mm.with_feature_radius(feat, TARGET_RADIUS_MM), j, "direction")
            current = current_of(j, "direction")
            out.append(GeometryWarning(
                "small_radius", where,
                Note("axis '{0}': feature '{1}' is only {2:.3g} {3} from the axis: use a feature about {4:.3g} {3} out: "
                     "the direction sigma drops from {5} to {6} {7}", a.name, feat, a.radius, L, TARGET_RADIUS_MM / to_mm, _fmt(current), _fmt(pred), session.units.angle), "direction", current, pred))
        distinct = sorted(set(round(v, 9) for v in qs))
        close = [(u, v) for u, v in zip(distinct, distinct[1:]) if v - u < MIN_GAP_DEG]
        if close and span >= MIN_ARC_DEG:
            u, v = close[0]
            gaps = [(w - s, s, w) for s, w in zip(distinct, distinct[1:])]
            g, s0, s1 = max(gaps)
            target = (s0 + s1) / 2
            idx = next(i for i, (q, f) in enumerate(blocks[j]) if abs(q[j] - v) < 1e-9 and f == feat)
            q = list(blocks[j][idx][0])
            q[j] = target
            pred, current = changed(j, "origin_across", [(tuple(q), feat)], remove=idx), current_of(j)
            out.append(GeometryWarning(
                "close_joint_values", where,
                Note("axis '{0}': touches at {1} and {2} are nearly the same joint value: move the one at {2} to {3}: the "
                     "origin sigma across the axis goes from {4} to {5} {6}", a.name, joint_text(u, session), joint_text(v, session),
                     joint_text(target, session), _fmt(current), _fmt(pred), L),
                "origin_across", current, pred))
        unnamed = unnamed_slip_warning(pos, k, j, where, blocks[j], current_plan, session)
        if unnamed is not None:
            out.append(unnamed)
    return out


def _plan_inputs(pos: Positioner, fit: PositionerFit, session: Session) -> tuple[PositionerLayout, list[Block], float]:
    """The fitted geometry (mm), the touch blocks of the fitted axes and the touch sigma (mm, the RMS of the
    enabled touches): what the plan predictions of the warnings are made from."""
    to_mm = session.units.length_to_mm
    layout_mm = PositionerLayout.from_fit(fit, [a.name for a in fit.axes]).scaled(to_mm)
    sigma_mm = rms_sigma([session.sigma(t.alignment) for a in pos.axes for t in a.touches if t.enabled]) * to_mm
    blocks_all = blocks_of(pos, session)
    return layout_mm, [[(tuple(q[k] for k in fit.axis_indices), f) for q, f in blocks_all[k]] for k in fit.axis_indices], sigma_mm


def _lazy_plan(layout_mm: PositionerLayout, blocks: list[Block], sigma_mm: float) -> Callable[[], PlanInformation | None]:
    """The plan's information, built on the first call and kept (None when it cannot be solved)."""
    plan: list[PlanInformation | None] = []

    def current_plan() -> PlanInformation | None:
        if not plan:
            try:
                plan.append(PlanInformation(layout_mm, blocks, sigma_mm))
            except (CalibrationError, np.linalg.LinAlgError):
                plan.append(None)
        return plan[0]

    return current_plan


def further_touch(pos: Positioner, p_index: int, fit: PositionerFit, session: Session, k: int) -> float | None:
    """The joint value (deg) of one more touch of axis ``k`` that names a tens-digit slip in any of its touches,
    chosen as the unnamed-slip warning chooses it, whatever the size of the slip its touches leave unnamed
    now (the warning itself waits for :data:`NAMED_SLIP_MM`); None when there is no such touch (or axis ``k``
    is linear or not fitted).  It is what would tell which of an axis' touches a found slip is in."""
    if k not in fit.axis_indices or pos.axes[k].linear:
        return None
    j = fit.axis_indices.index(k)
    layout_mm, blocks, sigma_mm = _plan_inputs(pos, fit, session)
    w = unnamed_slip_warning(pos, k, j, f"positioners[{p_index}].axes[{k}]", blocks[j], _lazy_plan(layout_mm, blocks, sigma_mm), session,
                             unnamed_from=0.0)
    return None if w is None else w.further_touch


def point_text(xyz: Any) -> str:
    """``1347, 29, 637``: a point to touch, to the whole unit (the messages' "near (...)")."""
    return ", ".join(f"{v:.0f}" for v in xyz)


def joint_text(v_deg: float, session: Session) -> str:
    """A rotary joint value (deg) in the session's angle unit: ``15 deg``, ``22.5 deg`` (to 0.1 deg), ``0.262 rad``."""
    unit = session.units.angle
    return f"{round(v_deg, 1) + 0.0:g} deg" if unit == "deg" else f"{v_deg * math.pi / 180.0 / session.units.angle_to_rad:.3g} {unit}"


def unnamed_slip_warning(pos: Positioner, k: int, j: int, where: str, block: Block,
                         plan: Callable[[], PlanInformation | None], session: Session,
                         unnamed_from: float = NAMED_SLIP_MM) -> GeometryWarning | None:
    """An axis whose touches cannot name a slip of :data:`NAMED_SLIP_MM` (a tens digit) in one typed coordinate
    (:meth:`PlanInformation.named_slip`), with the joint value of a further touch that would, or None.

    The paper's 4 touches per axis are the case: along the axis they are checked only by the plane of
    their circle, so any 3 of them fit and a slip there in one reads as one in another (found, not named).
    Blocks of more than :data:`NAMED_SLIP_TOUCHES` touches are not examined (the cost grows with the
    block's touches times the plan's).  ``plan()`` gives the plan's information (None when it cannot be solved),
    built only when needed.  ``unnamed_from``: the slip (mm) left unnamed that is warned of.
    """
    if not 4 <= len(block) <= NAMED_SLIP_TOUCHES:
        return None
    info = plan()
    if info is None:
        return None
    to_mm = session.units.length_to_mm
    L = session.units.length
    sizes = info.named_slip(j)
    worst = np.nanmax(sizes, initial=0.0)
    if not worst > unnamed_from:
        return None
    c = int(np.nanargmax(np.nanmax(np.where(np.isnan(sizes), -1.0, sizes), axis=0)))  # the coordinate of the worst
    touches = block_touches(pos, k)  # the touches of ``block``, in its order
    weak = [touches[i].label or f"{pos.axes[k].name} {i + 1}" for i in np.flatnonzero(sizes[:, c] > NAMED_SLIP_MM)]
    qs = sorted({round(q[j], 9) for q, _ in block})
    step = (qs[-1] - qs[0]) / (len(qs) - 1) if len(qs) > 1 else 30.0

    def new_angles(angles: list[float]) -> list[float]:  # not within MIN_GAP_DEG of a joint value touched already
        return [a for a in angles if all(abs((a - q + 180.0) % 360.0 - 180.0) >= MIN_GAP_DEG for q in qs)]

    def worst_with(a: float) -> float | None:
        """The largest slip not named with one more touch at joint value ``a``."""
        q = list(block[0][0])
        q[j] = a
        try:
            return float(np.nanmax(info.named_slip(j, [(tuple(q), block[0][1])]), initial=0.0))
        except (CalibrationError, np.linalg.LinAlgError):
            return None

    inside = [(w, a) for a in new_angles([(u + v) / 2 for u, v in zip(qs, qs[1:])]) if (w := worst_with(a)) is not None]
    enough = [x for x in inside if x[0] <= NAMED_SLIP_MM]  # a joint value the axis surely reaches, when one is enough
    outside = [] if enough else [(w, a) for a in new_angles([qs[-1] + step, qs[0] - step]) if (w := worst_with(a)) is not None]
    best = min(enough or inside + outside, default=None)
    axis = "XYZ"[c]
    size = Note("up to {0:.3g} {1}", worst / to_mm, L) if math.isfinite(worst) else Note("any size")
    head = Note("axis '{0}': a slip of {1} in the {2} of {3} (a tens or hundreds digit) is found but cannot be named: "
                "the rest fit as well without any one of them", pos.axes[k].name, size, axis, join_notes(weak, " or "))
    if best is None:
        return GeometryWarning("unnamed_slip", where, head, "named_slip", worst / to_mm, None)
    return GeometryWarning("unnamed_slip", where,
                           Note("{0}; touch at {1} too (if the axis reaches it): then a slip of {2:.2g} {3} or more is named",
                                head, joint_text(best[1], session), best[0] / to_mm, L),
                           "named_slip", worst / to_mm, best[0] / to_mm, float(f"{best[1]:.9g}") if best[0] <= NAMED_SLIP_MM else None)


def _fmt(v: float | None) -> str:
    """A predicted sigma in a message: 2 significant digits below 1, else 3; "(not predictable)" when the plan cannot be solved."""
    return Note("(not predictable)") if v is None else f"{v:.2g}" if v < 1 else f"{v:.3g}"


def pair_warnings(pair: Any, fit: PairFit, session: Session) -> list[GeometryWarning]:
    """Points nearly on one line (the rotation is weak), else points where a slip of one reading hides."""
    used = pair_used(pair)
    m = np.array([pair.touches[i].master for i in used], float)
    cond = rotation_condition(m)
    if cond <= MAX_CONDITION:
        return pair_hidden_slip(pair, fit, session)
    to_mm = session.units.length_to_mm
    sig_mm = rms_sigma([session.sigma(pair.touches[i].alignment) for i in used]) * to_mm
    pts = m * to_mm
    c = pts.mean(axis=0)
    d = pts - c
    _, sv, vt = np.linalg.svd(d)
    extent = float(np.max(np.abs(d @ vt[0]))) or 100.0
    ang_unit = session.units.angle
    ang = 1.0 / session.units.angle_to_rad
    current = fit.sigma["rotation"] * ang
    # add a point off the line (or plane) along the weakest direction
    weak = vt[1] if sv[1] < 0.2 * sv[0] else vt[2]
    new_pt = c + extent * weak
    try:
        pred = predict_pair(PairPlan("fix", np.vstack([pts, new_pt]), sig_mm, "least_squares")).rotation * math.pi / 180 * ang
    except CalibrationError:
        pred = None
    what = Note("nearly on one line") if sv[1] < 0.2 * sv[0] else Note("badly spread")
    return [GeometryWarning(
        "collinear_points", f"pairs[{fit.index}]",
        Note("pair {0}-{1}: the touched points are {2} (rotation condition number {3:.3g}): touch a point about "
             "{4:.3g} {5} off the line, near ({6}) in {0}'s base: the rotation sigma drops from {7} to {8} {9}", fit.master, fit.slave, what, cond, extent / to_mm, session.units.length, point_text(new_pt / to_mm), _fmt(current), _fmt(pred), ang_unit), "rotation", current, pred)]


def _slip_chi2(x: NDArray[np.float64], sigma: NDArray[np.float64], i: int, step: NDArray[np.float64]) -> float:
    """Chi-square of the rigid fit of noise-free points ``x`` when point ``i`` is read ``step`` off."""
    moved = x.copy()
    moved[i] += step
    f = fit_rigid(x, moved, weights=1.0 / sigma**2)
    return float(np.sum(f.residuals**2 / sigma**2))


def hidden_slip(x: NDArray[np.float64], sigma: NDArray[np.float64], limit: float,
                most: float = 1000.0) -> list[tuple[float, int, NDArray[np.float64]]]:
    """The largest slip of one point's reading that a pair's test cannot see: (size, point, direction), largest first.

    ``x`` (n, 3) are the pair's points without noise, ``sigma`` (n,) the
    sigma of each point's residual, ``limit`` the test's chi-square limit.
    Each point's weakest direction is where the rigid motions absorb most of
    a displacement (the smallest eigenvalue of its 3x3 block of the
    residual projector, to first order: exactly 0 normal to the plane of
    coplanar points, whose distances then change only to second order); the
    slip along it is grown, by rigid refits, until the chi-square it alone
    makes reaches ``limit`` (to 0.1 mm; ``most`` when it never does), at the
    :data:`WEAKEST_POINTS` weakest points.
    """
    n = len(x)
    c = x - np.average(x, axis=0, weights=1.0 / sigma**2)
    A = np.zeros((n, 3, 6))  # d(residual_j) = omega x c_j + v: the rigid motions, per point
    A[:, 0, 1], A[:, 0, 2], A[:, 1, 0] = c[:, 2], -c[:, 1], -c[:, 2]
    A[:, 1, 2], A[:, 2, 0], A[:, 2, 1] = c[:, 0], c[:, 1], -c[:, 0]
    A[:, :, 3:] = np.eye(3)
    A /= sigma[:, None, None]
    M = np.linalg.pinv(np.einsum("nki,nkj->ij", A, A))
    B = np.eye(3) - np.einsum("nik,kl,njl->nij", A, M, A)  # each point's 3x3 block of the residual projector
    lam, vec = np.linalg.eigh(B)
    out: list[tuple[float, int, NDArray[np.float64]]] = []
    for i in np.argsort(lam[:, 0], kind="stable")[:WEAKEST_POINTS]:  # the points a rigid motion absorbs most of
        u = vec[i, :, 0]
        lo, hi = 0.0, 1.0
        while hi < most and _slip_chi2(x, sigma, int(i), hi * u) < limit:
            lo, hi = hi, 2.0 * hi
        while hi < most and hi - lo > 0.1:
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if _slip_chi2(x, sigma, int(i), mid * u) < limit else (lo, mid)
        out.append((min(lo, most), int(i), u))
    return sorted(out, key=lambda h: -h[0])


def _direction(u: NDArray[np.float64]) -> str:
    """'Z' for a direction within 20 deg of a base axis, else its components."""
    k = int(np.argmax(np.abs(u)))
    return "XYZ"[k] if abs(u[k]) >= math.cos(math.radians(20.0)) else "(" + ", ".join(f"{v:.2f}" for v in u) + ")"


def pair_hidden_slip(pair: Any, fit: PairFit, session: Session) -> list[GeometryWarning]:
    """A warning when a slip of :data:`HIDDEN_SLIP_MM` in one point's reading passes the pair's test unseen.

    With the paper's 4 points in one plane, a tens digit typed wrong in a
    reading normal to that plane moves the point distances only to second
    order: the rigid fit absorbs up to about 20 mm.  The suggestion is a
    point off the plane along that direction, with the slip that would then
    hide.
    """
    used = pair_used(pair)
    if len(used) < 4 or fit.dof < 1:
        return []
    to_mm = session.units.length_to_mm
    T = fit.transform
    _, slave, tq = pair_readings(pair, used)
    slave = slave_at_track_zero(fit, slave, tq)  # a slave on a track: its readings at track zero, as the fit takes them
    x = (slave @ T[:3, :3].T + T[:3, 3]) * to_mm  # the slave's points in the master base: no noise between them
    sigma = np.array([math.sqrt(2.0) * session.sigma(pair.touches[i].alignment) for i in used]) * to_mm
    limit = chi2_limit(3 * len(used) - 6)
    hidden = hidden_slip(x, sigma, limit)  # type: ignore[arg-type]
    size, _, u = hidden[0]
    if size < HIDDEN_SLIP_MM:
        return []
    extent = float(np.max(np.linalg.norm(x - x.mean(axis=0), axis=1)))
    new_pt = x.mean(axis=0) + extent * u
    after = hidden_slip(np.vstack([x, new_pt]), np.append(sigma, np.median(sigma)), chi2_limit(3 * len(used) - 3))[0][0]  # type: ignore[arg-type]
    label = join_notes([pair.touches[used[i]].label or f"{used[i] + 1}" for h, i, _ in sorted(hidden, key=lambda h: h[1])
                        if h >= HIDDEN_SLIP_MM], " or ")
    unit_l = session.units.length
    return [GeometryWarning(
        "hidden_slip", f"pairs[{fit.index}]",
        Note("pair {0}-{1}: a slip of up to {2:.3g} {3} along {4} in a reading of {5} passes the test unseen (a tens digit typed "
             "wrong there is not found): touch a point about {6:.3g} {3} off along {4}, near ({7}) in {0}'s base: then a slip "
             "hides only up to {8:.3g} {3}", fit.master, fit.slave, size / to_mm, unit_l, _direction(u), label, extent / to_mm,
             point_text(new_pt / to_mm), after / to_mm), "slip", size / to_mm, after / to_mm,
        further_point=tuple(float(v / to_mm) for v in new_pt))]  # type: ignore[arg-type]
