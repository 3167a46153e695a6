""""Did you mean": the one typed value that, corrected, makes a flagged touch agree with the others.

Operators type six numbers per touch, and the commonest bad touch is one
mistyped number.  For a touch the deletion diagnostics name
(:mod:`core.analysis.deletion`), the fit WITHOUT it predicts where the touch
should be, with the covariance of that prediction; each common slip of one
typed value (:mod:`core.analysis.slips`: a sign, a decimal point, two digits
swapped, one digit, two columns) is tried on the coordinates (positioner
``xyz``; pair ``master`` and ``slave``; a track's own ``xyz``), on a
positioner touch's joint values and on the typed ``track`` value (a track's
own touch, or a pair touch taken with the slave on its track).  A slip
explains the discrepancy when the corrected touch is within 3 sigma of the
prediction (its 3-D chi-square within the 3-sigma two-sided Gaussian
equivalent) while the typed one is not; the best such slip (lowest
chi-square) is the suggestion, and the others within :data:`MARGIN_CHI2` of
it are offered with it as alternatives (the master's and the slave's reading
along parallel axes explain a touch equally well); more than
:data:`MAX_ALTERNATIVES` of them give no suggestion.

Nothing is changed: a :class:`Suggestion` says where, which field and
components, what was typed and what to type instead.  Applying it (the
GUI's one-click fix, or a script) is::

    values = getattr(touch, s.field)          # touch = the session touch at s.where
    for i, v in zip(s.indices, s.suggested):  # s.indices: components of that field
        values[i] = v
    # field "track" is one number: touch.track = s.suggested[0]

``s.where`` is the session path of the touch
(``positioners[0].axes[0].touches[2]``, ``pairs[1].touches[3]``) and
``s.field`` one of ``xyz``, ``joints`` (positioners), ``master``, ``slave``
(pairs) or ``track``.  ``s.text`` is the line shown to the operator.

Values read from the robot controller (a touch's ``source``: :mod:`core.model.provenance`)
hold no typing slip: no slip is tried on them, so a touch whose values were all read gets
no suggestion, and a pair touch whose master reading was read is corrected, if at all, in
its slave reading.
"""
from __future__ import annotations

import copy
import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from core.analysis import deletion
from core.analysis.checks import feature_predictor
from core.analysis.slips import coordinate_slips, place, spacing, typed_text, unique_slips, value_slips
from core.calibration import chi2 as chi2_dist
from core.calibration.pairs import PairFit, calibrate_pair
from core.calibration.positioner import PositionerFit, batch_jacobian, calibrate_positioner
from core.calibration.track import fit_track, refit_pair, slave_at_track_zero
from core.geometry.transforms import skew
from core.model.provenance import all_read, read_fields
from core.model.session import Positioner, Session, Track
from core.note import Note, join_notes

Array = NDArray[np.float64]

#: The corrected touch must be within this chi-square (3 dof) of the prediction: the 3-sigma two-sided equivalent.
EXPLAINED_CHI2 = float(chi2_dist.isf(2 * 0.0013498980316301035, 3))
#: A suggestion must beat every other explaining slip by this much chi-square (a likelihood ratio of about 55).
MARGIN_CHI2 = deletion.MARGIN_CHI2
#: Digit slips are tried only in decimal places worth at least this many sigma, swaps only when they change the
#: value by that much (see :func:`_explaining` and :func:`core.analysis.slips.spacing`).
MIN_SPACING_SIGMA = 4.0
#: A digit slip names one touch among several candidates only in a decimal place worth this many sigma
#: (a coarser place than MIN_SPACING_SIGMA: a touch wrong in another way is then seldom explained by chance).
TELLING_SPACING_SIGMA = 20.0
#: At most this many alternatives are offered with a suggestion (more: no suggestion).  Three: a swap and a tens
#: digit can both explain a 9 mm slip, in the master's reading and in the slave's along a parallel axis.
MAX_ALTERNATIVES = 3
#: How each kind is said in a suggestion's text.
KIND_TEXT = {"sign": Note("sign slip"), "swap": Note("two digits swapped"), "digit": Note("one digit off"),
             "decimal": Note("decimal point shifted"), "columns": Note("columns swapped")}
AXES = "XYZ"


@dataclass(frozen=True)
class Suggestion:
    """A corrected value for a mistyped touch (see the module docstring for how to apply it)."""

    where: str  # session path of the touch
    label: str
    field: str  # xyz | joints | master | slave | track (one value: indices (0,))
    indices: tuple[int, ...]  # components of the field that change (two for a column swap)
    typed: tuple[float, ...]
    suggested: tuple[float, ...]
    predicted: tuple[float, ...]  # what the other touches say each changed component is
    sigma: tuple[float, ...]  # 1-sigma of that prediction
    kind: str  # one of KINDS
    chi2: float  # 3-D chi-square of the corrected touch against the prediction
    text: str
    alternatives: tuple[Suggestion, ...] = ()  # other slips that explain the touch almost as well (best first)

    @property
    def telling(self) -> bool:
        """Whether this slip is evidence enough to name its touch among several candidates.

        A sign, a shifted decimal point, swapped columns or two swapped
        digits is one candidate value (a number has one swap per pair of
        neighbouring digits), which a touch wrong in another way (a bad
        contact, a wrong pose) seldom meets; a digit slip is one of ten
        values a place apart, so it tells only in a place worth
        :data:`TELLING_SPACING_SIGMA` sigma or more.  With alternatives
        (the master's or the slave's reading, say), each must tell.
        """
        if self.kind == "digit" and not all(place(v - t) >= TELLING_SPACING_SIGMA * sg
                                            for v, t, sg in zip(self.suggested, self.typed, self.sigma)):
            return False
        return all(a.telling for a in self.alternatives)

    def to_dict(self) -> dict[str, Any]:
        return {"where": self.where, "label": self.label, "field": self.field, "indices": list(self.indices),
                "typed": list(self.typed), "suggested": list(self.suggested), "predicted": list(self.predicted),
                "sigma": list(self.sigma), "kind": self.kind, "chi2": self.chi2, "text": self.text,
                "alternatives": [a.to_dict() for a in self.alternatives]}


def _number_text(v: float, sigma: float) -> tuple[str, str]:
    """(value, sigma) with the decimals of sigma's 2 significant digits."""
    d = 0 if sigma <= 0 or not math.isfinite(sigma) else max(0, 1 - math.floor(math.log10(sigma)))
    return f"{v:.{d}f}", f"{sigma:.{d}f}"


def _text(label: str, field_name: str, typed: tuple[float, ...], predicted: tuple[float, ...], sigma: tuple[float, ...], kind: str) -> str:
    parts = [_number_text(p, s) for p, s in zip(predicted, sigma)]
    said = join_notes([Note("{0} +- {1}", v, s) for v, s in parts], ", ")
    return Note("{0} {1}: typed {2}, the other touches say {3}: {4}?", label, field_name, ", ".join(typed_text(t) for t in typed),
                said, KIND_TEXT[kind])


def _explaining(e_of: Any, cands: list[tuple[str, tuple[int, ...], tuple[float, ...]]], Cinv: Array,
                typed: Array | None = None, sd: Array | None = None) -> list[tuple[float, str, tuple[int, ...], tuple[float, ...]]]:
    """Every candidate whose corrected touch is within EXPLAINED_CHI2 of the prediction, best first.

    With ``typed`` and ``sd`` (the typed components and the sigma of their
    difference from the prediction), digit and swap slips whose
    :func:`core.analysis.slips.spacing` is less than :data:`MIN_SPACING_SIGMA` sigma are not
    tried: digit candidates (one per digit value) so close together that one
    always explains a moderate error of any kind, or a swap that moves the
    value less than the noise does.
    """
    out = []
    for kind, idx, vals in cands:
        e = e_of(idx, vals)
        if sd is not None and kind in ("digit", "swap") and any(spacing(kind, v - typed[i]) < MIN_SPACING_SIGMA * sd[i] for i, v in zip(idx, vals)):
            continue  # too close to its neighbours or to the typed value: it would fit by chance
        c2 = float(e @ Cinv @ e)
        if c2 <= EXPLAINED_CHI2:
            out.append((c2, kind, idx, vals))
    out.sort(key=lambda c: c[0])
    return out


def _ranked(found: list[Any]) -> tuple[Any, list[Any]] | None:
    """The best explaining slip and the others within :data:`MARGIN_CHI2` of it (at most :data:`MAX_ALTERNATIVES`).

    Many slips are tried (every digit of six numbers); when other corrections
    explain the touch about as well (a master reading and a slave reading
    along parallel axes, a units digit next to a tens digit) the data cannot
    tell which was meant: they are offered together, best first, and with
    more than :data:`MAX_ALTERNATIVES` of them nothing is suggested.
    """
    if not found:
        return None
    close = [c for c in found[1:] if c[0] - found[0][0] < MARGIN_CHI2]
    if len(close) > MAX_ALTERNATIVES:
        return None
    return found[0], close


def _with_alternatives(best: Suggestion, others: list[Suggestion]) -> Suggestion:
    if not others:
        return best
    def field_of(o: Suggestion) -> str:  # "master Y" (a Note: its side translated too)
        args = getattr(o.text, "args", ())
        return args[1] if len(args) > 1 else o.text.split(": typed ", 1)[0].removeprefix(best.label + " ")

    text = Note("{0} (or {1})", best.text, join_notes([Note("{0} {1}{2}", field_of(o), typed_text(o.suggested[0]),
                                                            "" if len(o.suggested) == 1 else "...") for o in others], "; "))
    return Suggestion(best.where, best.label, best.field, best.indices, best.typed, best.suggested, best.predicted, best.sigma,
                      best.kind, best.chi2, text, tuple(others))


# -- positioners -------------------------------------------------------------------------------


def positioner_suggestion(pos: Positioner, p_index: int, key: tuple[int, int], session: Session) -> Suggestion | None:
    """The slip that explains touch ``key`` = (axis, touch index) of positioner ``p_index``, or None.

    Needs a known-angle fit without the touch that still has the touch's feature.
    """
    k, i = key
    t = pos.axes[k].touches[i]
    if all_read(t):  # values read from the controller hold no typing slip
        return None
    read = read_fields(t)
    where = f"positioners[{p_index}].axes[{k}].touches[{i}]"
    trial = copy.deepcopy(pos)
    trial.axes[k].touches[i].enabled = False
    fit, errors, _ = calibrate_positioner(trial, session, f"positioners[{p_index}]")
    feat = pos.feature_of(k, t)
    if fit is None or errors or fit.model is None or feat not in fit.model.feature_names or fit.covariance is None:
        return None
    to_rad = np.array(pos.joint_factors(session.units))  # rad; length unit for linear axes
    q = np.asarray(t.joints, float)
    xyz = np.asarray(t.xyz, float)
    x = fit.param_vector
    fun = feature_predictor(fit, feat, None, q * to_rad)
    pred = fun(x[None])[0]
    D = batch_jacobian(fun, x)
    Cp = D @ fit.covariance @ D.T
    sig = session.sigma(t.alignment)
    Cinv = np.linalg.inv(Cp + sig**2 * np.eye(3))
    e0 = xyz - pred
    if float(e0 @ Cinv @ e0) <= EXPLAINED_CHI2:
        return None
    label = t.label or f"{pos.axes[k].name} {i + 1}"
    sd = np.sqrt(np.maximum(np.diag(Cp), 0.0))

    def e_xyz(idx: tuple[int, ...], vals: tuple[float, ...]) -> Array:
        new = xyz.copy()
        new[list(idx)] = vals
        return new - pred

    found = [] if "xyz" in read else _explaining(e_xyz, coordinate_slips(xyz), Cinv, xyz, np.sqrt(np.diag(Cp) + sig**2))
    ranked = _ranked(found)
    if ranked is not None:
        best, others = ranked
        make = [_point_suggestion(where, label, "xyz", "", xyz, pred, sd, c) for c in [best] + others]
        return _with_alternatives(make[0], make[1:])
    # a joint value slip: the touch is where the fit puts the feature at other joint values
    joint_cands = unique_slips([c for j in fit.axis_indices for c in value_slips(q[j], j)])

    def e_joint(idx: tuple[int, ...], vals: tuple[float, ...]) -> Array:
        qq = q.copy()
        qq[list(idx)] = vals
        return xyz - feature_predictor(fit, feat, None, qq * to_rad)(x[None])[0]

    if found or "joints" in read:  # a coordinate slip explains it, but not uniquely: a joint slip would only add to the doubt
        return None
    ranked = _ranked(_explaining(e_joint, joint_cands, Cinv))
    if ranked is None or ranked[1]:
        return None
    c2, kind, idx, vals = ranked[0]
    j = idx[0]
    return Suggestion(where, label, "joints", idx, (float(q[j]),), vals, (float("nan"),), (float("nan"),), kind, c2,
                      Note("{0} {1}: typed {2} {3}, the touched point fits {4} {3}: {5}?", label, pos.axes[j].name, typed_text(q[j]),
                           session.units.angle, typed_text(vals[0]), KIND_TEXT[kind]))


# -- pairs -------------------------------------------------------------------------------------


def pair_suggestion(pair: Any, q_index: int, i: int, session: Session, solved: PairFit | None = None) -> Suggestion | None:
    """The slip that explains touch ``i`` of pair ``q_index`` (master or slave reading), or None.

    ``solved`` is the pair's fit with every touch: the fit without touch ``i`` uses its model (the
    slave's track when it has one).
    """
    t = pair.touches[i]
    if all_read(t):
        return None  # every value read from the controllers: no typing slip
    trial = copy.deepcopy(pair)
    trial.touches[i].enabled = False
    if solved is not None:
        fit, _ = refit_pair(trial, solved, session, f"pairs[{q_index}]", q_index)
    else:
        fit, _, _ = calibrate_pair(trial, session, f"pairs[{q_index}]", q_index)
    if fit is None or fit.dof < 0:
        return None
    return _pair_slip(fit, t, f"pairs[{q_index}].touches[{i}]", t.label or f"touch {i + 1}", session.sigma(t.alignment))


def _pair_slip(fit: PairFit, t: Any, where: str, label: str, sig: float) -> Suggestion | None:
    T = fit.transform
    R, p = T[:3, :3], T[:3, 3]
    m = np.asarray(t.master, float)
    s = np.asarray(t.slave, float)
    shift = slave_at_track_zero(fit, np.zeros(3), t.track)  # the slave's travel to its base at track zero (0 without a track)
    pred_m = R @ (s + shift) + p
    J = np.hstack([-skew(pred_m), np.eye(3)])
    Cp = J @ fit.covariance @ J.T
    C = Cp + 2 * sig**2 * np.eye(3)
    Cinv = np.linalg.inv(C)
    e0 = m - pred_m
    if float(e0 @ Cinv @ e0) <= EXPLAINED_CHI2:
        return None

    def e_master(idx: tuple[int, ...], vals: tuple[float, ...]) -> Array:
        new = m.copy()
        new[list(idx)] = vals
        return new - pred_m

    def e_slave(idx: tuple[int, ...], vals: tuple[float, ...]) -> Array:
        new = s.copy()
        new[list(idx)] = vals
        return m - (R @ (new + shift) + p)

    sd_m = np.sqrt(np.maximum(np.diag(Cp) + sig**2, 0.0))
    sd_s = np.sqrt(np.maximum(np.diag(R.T @ Cp @ R) + sig**2, 0.0))
    read = read_fields(t)  # values read from the controllers hold no typing slip
    found = [] if "master" in read else [(c[0], "master", c) for c in _explaining(e_master, coordinate_slips(m), Cinv, m, sd_m)]
    found += [] if "slave" in read else [(c[0], "slave", c) for c in _explaining(e_slave, coordinate_slips(s), Cinv, s, sd_s)]
    if fit.slave_track is not None and t.track is not None and "track" not in read:  # the slave's typed track value
        q, travel = float(t.track), R @ np.asarray(fit.slave_track, float)  # travel in the master's base per track unit
        q_pred = q + float(travel @ e0) / float(travel @ travel)
        sd_q = math.sqrt(float(travel @ C @ travel)) / float(travel @ travel)

        def e_track(_idx: tuple[int, ...], vals: tuple[float, ...]) -> Array:
            return e0 - (vals[0] - q) * travel

        found += [(c[0], "track", c) for c in _explaining(e_track, unique_slips(value_slips(q)), Cinv, np.array([q]), np.array([sd_q]))]
    ranked = _ranked(sorted(found, key=lambda c: c[0]))
    if ranked is None:
        return None
    pred_s = R.T @ (m - p) - shift

    def make(c: tuple[float, str, Any]) -> Suggestion:
        if c[1] == "master":
            return _point_suggestion(where, label, "master", "master ", m, pred_m, sd_m, c[2])
        if c[1] == "track":
            return _track_value_suggestion(where, label, q, q_pred, sd_q, c[2])
        return _point_suggestion(where, label, "slave", "slave ", s, pred_s, sd_s, c[2])

    best, others = ranked
    return _with_alternatives(make(best), [make(o) for o in others])


def _point_suggestion(where: str, label: str, field: str, prefix: str, typed: Array, pred: Array, sd: Array, cand: Any) -> Suggestion:
    """The suggestion of one explaining slip ``cand`` = (chi2, kind, indices, values) of a typed point."""
    c2, kind, idx, vals = cand
    axes = "/".join(AXES[c] for c in idx) if kind == "columns" else AXES[idx[0]]
    side = {"master ": Note("master"), "slave ": Note("slave")}.get(prefix)  # "master Y": the side translated too
    name = Note("{0} {1}", side, axes) if side else prefix + axes
    ty = tuple(float(typed[c]) for c in idx)
    pr = tuple(float(pred[c]) for c in idx)
    sg = tuple(float(sd[c]) for c in idx)
    return Suggestion(where, label, field, idx, ty, tuple(vals), pr, sg, kind, float(c2), _text(label, name, ty, pr, sg, kind))


def _track_value_suggestion(where: str, label: str, q: float, q_pred: float, sd_q: float, cand: Any) -> Suggestion:
    """The suggestion of a corrected track value (one number: field ``track``, index 0)."""
    c2, kind, _, vals = cand
    return Suggestion(where, label, "track", (0,), (q,), tuple(vals), (q_pred,), (sd_q,), kind, float(c2),
                      _text(label, Note("track"), (q,), (q_pred,), (sd_q,), kind))


# -- tracks ------------------------------------------------------------------------------------


def track_suggestion(track: Track, k: int, i: int, session: Session) -> Suggestion | None:
    """The slip that explains touch ``i`` of track ``k`` (its X Y Z or its track value), or None.

    The track's other touches predict the fixed point as read at track value ``q``: ``P - q d`` (their
    own linear fit), with the variance ``[1, -q] M [1, -q]^T`` per coordinate (``M`` the inverse
    normal matrix of that fit).  A corrected track value ``q'`` is judged against the prediction at ``q'``.
    """
    t = track.touches[i]
    if all_read(t):  # values read from the controller hold no typing slip
        return None
    read = read_fields(t)
    trial = copy.deepcopy(track)
    trial.touches[i].enabled = False
    fit, _, _ = fit_track(trial, session, f"tracks[{k}]", robust=False)
    if fit is None or fit.point is None:
        return None
    used = [j for j, r in enumerate(fit.residuals) if r is not None]
    qs = np.array([trial.touches[j].track for j in used], float)
    ws = 1.0 / np.array([session.sigma(trial.touches[j].alignment) for j in used])
    A = np.column_stack([np.ones_like(qs), -qs]) * ws[:, None]  # the weighted design of that fit
    M = np.linalg.inv(A.T @ A)
    sig = session.sigma(t.alignment)

    def spread(q: float) -> float:  # variance of the typed point against the prediction at track value q
        return float(np.array([1.0, -q]) @ M @ np.array([1.0, -q])) + sig**2

    q, x = float(t.track), np.asarray(t.xyz, float)
    pred = fit.point - q * fit.travel
    Cinv = np.eye(3) / spread(q)
    if float((x - pred) @ Cinv @ (x - pred)) <= EXPLAINED_CHI2:
        return None

    def e_xyz(idx: tuple[int, ...], vals: tuple[float, ...]) -> Array:
        new = x.copy()
        new[list(idx)] = vals
        return new - pred

    def e_track(_idx: tuple[int, ...], vals: tuple[float, ...]) -> Array:  # scaled so that e Cinv e is its own chi2
        return (x - (fit.point - vals[0] * fit.travel)) * math.sqrt(spread(q) / spread(vals[0]))

    sd = np.full(3, math.sqrt(spread(q)))
    q_pred = float(fit.travel @ (fit.point - x)) / float(fit.travel @ fit.travel)
    sd_q = math.sqrt(spread(q)) / fit.scale
    track_cands = [] if "track" in read else unique_slips(value_slips(q))
    found = sorted(([] if "xyz" in read else [(c[0], "xyz", c) for c in _explaining(e_xyz, coordinate_slips(x), Cinv, x, sd)])
                   + [(c[0], "track", c) for c in _explaining(e_track, track_cands, Cinv, np.array([q]), np.array([sd_q]))],
                   key=lambda c: c[0])
    ranked = _ranked(found)
    if ranked is None:
        return None
    where, label = f"tracks[{k}].touches[{i}]", t.label or f"touch {i + 1}"

    def make(c: tuple[float, str, Any]) -> Suggestion:
        if c[1] == "xyz":
            return _point_suggestion(where, label, "xyz", "", x, pred, sd, c[2])
        return _track_value_suggestion(where, label, q, q_pred, sd_q, c[2])

    best, others = ranked
    return _with_alternatives(make(best), [make(o) for o in others])


def suggestions_for(session: Session, results: Any, wheres: list[str]) -> list[Suggestion]:
    """Suggestions for the touches at session paths ``wheres`` (those the deletion diagnostics name)."""
    fits_p: dict[int, PositionerFit] = dict(results.positioners)
    out = []
    for w in wheres:
        parts = w.replace("]", "").split(".")
        head = parts[0].split("[")
        if head[0] == "positioners" and len(parts) == 3:
            p = int(head[1])
            if p in fits_p:
                s = positioner_suggestion(session.positioners[p], p, (int(parts[1].split("[")[1]), int(parts[2].split("[")[1])), session)
                if s is not None:
                    out.append(s)
        elif head[0] == "pairs" and len(parts) == 2:
            q = int(head[1])
            solved = next((f for f in results.pairs if f.index == q), None)
            s = pair_suggestion(session.pairs[q], q, int(parts[1].split("[")[1]), session, solved)
            if s is not None:
                out.append(s)
        elif head[0] == "tracks" and len(parts) == 2:
            k = int(head[1])
            s = track_suggestion(session.tracks[k], k, int(parts[1].split("[")[1]), session)
            if s is not None:
                out.append(s)
    return out
