"""Per-touch diagnostics of positioner and pair fits: normalised residuals, outlier flags, leave-one-out.

For each used touch: its residual, the normalised residual of
:func:`core.analysis.statistics.touch_statistics`, the outlier flag of
:func:`core.analysis.statistics.snoop`, and the change of the results when the
touch is left out (an exact refit, or the one-step linear update).  When the
reported fit left touches out (a gross slip: ``fit.left_out``), that change is
measured by the refit without the touch and without them (:func:`_without_left_out`);
its chi-square, for the deletion test, is that of the refit without the touch alone.
"""
from __future__ import annotations

import copy
from collections.abc import Sequence
from typing import Any

import numpy as np
from scipy.optimize import least_squares

from core.analysis.deletion import chi2_limit
from core.analysis.statistics import (
    TouchDiagnostic,
    TouchStat,
    axis_changes,
    axis_changes_batch,
    frame_change,
    loo_fit_stats,
    loo_fit_stats_many,
    pair_used,
    snoop,
    touch_diagnostics,
    touch_statistics,
)
from core.calibration import chi2 as chi2_dist
from core.calibration.pairs import PairFit
from core.calibration.positioner import DerivedLayout, PositionerFit, calibrate_positioner, derived_batch
from core.calibration.track import calibrate_track_pair, pair_readings, refit_pair, slave_at_track_zero, track_pair_rows
from core.geometry.fitting import fit_rigid
from core.geometry.transforms import make_transform, rotation_about_line, rotation_angle, skew, unit
from core.model.session import Positioner, Session
from core.note import Note, join_notes

Array = np.ndarray

#: Blocks of at most this many used touches get exact leave-one-out refits; larger ones the one-step update
#: (``chi2 - r_i^T (I - H_ii)^+ r_i``, linear in the touches).
EXACT_MAX = 50


def _positioner_stats(pos: Positioner, p_index: int, fit: PositionerFit, session: Session) -> tuple[list[TouchStat], float, int]:
    """Per-touch statistics and the fit's (chi2, dof)."""
    where0 = f"positioners[{p_index}]"
    out: list[TouchStat] = []
    if fit.model is not None and fit.param_vector is not None:
        model, x = fit.model, fit.param_vector
        dist = np.linalg.norm(model.predict(x) - model.points, axis=1)
        stats = touch_statistics(model.jacobian(x), model.residuals(x), fit.covariance)
        # one-step leave-one-out changes cov J_i^T S^+ r_i of all touches at once; einsum, not a matrix product:
        # OpenBLAS runs a product of thousands of rows on two threads and the helper thread then spins
        # (about 0.1 s of CPU, measured as process_time() - thread_time() at 4096 touches per axis)
        steps = np.einsum("np,qp->nq", np.einsum("nkp,nk->np", np.array([st[4] for st in stats]).reshape(len(stats), 3, -1),
                                                 np.array([st[3] for st in stats]).reshape(len(stats), 3)), fit.covariance)
        for o, d, (stat, rank, p, _, _), step in zip(model.obs, dist.tolist(), stats, steps):
            t = pos.axes[o.block].touches[o.index]
            out.append(TouchStat((o.block, o.index), f"{where0}.axes[{o.block}].touches[{o.index}]", t.label or f"{pos.axes[o.block].name} {o.index + 1}",
                             d, stat, rank, p, step))
        return out, float(fit.chi2), int(fit.dof)
    # circle fits: residual = distance from the circle (2 constraints per touch, 6 parameters per axis);
    # normalised assuming equal leverage
    chi2, dof = 0.0, 0
    for a, k in zip(fit.axes, fit.axis_indices):
        used = [(i, r) for i, r in enumerate(a.residuals) if r is not None]
        n = len(used)
        dof += 2 * n - 6
        for i, res in used:
            t = pos.axes[k].touches[i]
            sig = session.sigma(t.alignment)
            chi2 += res**2 / sig**2
            stat = p = None
            if n > 3:
                stat = float(res**2 / (sig**2 * (1 - 3.0 / n)))
                p = float(chi2_dist.sf(stat, 2))
            out.append(TouchStat((k, i), f"{where0}.axes[{k}].touches[{i}]", t.label or f"{a.name} {i + 1}", float(res), stat,
                             2 if stat is not None else 0, p, None, approximate=True))
    return out, chi2, dof


def _refit_positioner(pos: Positioner, p_index: int, session: Session, left_out: Sequence[tuple[int, int]]) -> tuple[PositionerFit | None, str | None]:
    trial = copy.deepcopy(pos)
    for k, i in left_out:
        trial.axes[k].touches[i].enabled = False
    new, errors, _ = calibrate_positioner(trial, session, f"positioners[{p_index}]")
    if new is None or errors:
        return None, (errors[0].message if errors else Note("cannot be solved"))
    return new, None


def _ml_chi2(fit: PositionerFit, chi2: float, dof: int) -> float:
    """The maximum-likelihood chi-square of a refit's touches (what the deletion test needs).

    A refit that is still inconsistent may come from the robust start
    (:mod:`core.calibration.robust_start`), which leaves its worst touches
    out; polishing it on all its touches gives the least-squares minimum
    near it (never more than ``chi2``).  Consistent refits are that minimum
    already and are returned unchanged.
    """
    limit = chi2_limit(dof)
    if fit.model is None or fit.param_vector is None or limit is None or chi2 <= limit:
        return chi2
    m = fit.model
    sol = least_squares(m.residuals, fit.param_vector, jac=m.jacobian, method="lm", xtol=1e-12, ftol=1e-12, gtol=1e-12)
    return min(chi2, 2 * float(sol.cost))


def _ml_pair_chi2(trial: Any, session: Session, chi2: float, dof: int, tracked: bool = False, index: int = 0) -> float:
    """As :func:`_ml_chi2` for a pair: the weighted Kabsch fit of all its touches is the unique minimum
    (``tracked``: the slave rides a track, pair ``index`` of ``session``: its Gauss-Newton fit of every touch)."""
    limit = chi2_limit(dof)
    if limit is None or chi2 <= limit or trial.method == "paper":
        return chi2
    if tracked:
        full, _, _, _ = calibrate_track_pair(trial, session, f"pairs[{index}]", index, robust=False)
        return chi2 if full is None else min(chi2, full.chi2)
    used = pair_used(trial)
    m = np.array([trial.touches[i].master for i in used], float)
    s = np.array([trial.touches[i].slave for i in used], float)
    sigma2 = 2 * np.array([session.sigma(trial.touches[i].alignment) for i in used]) ** 2
    return min(chi2, float(np.sum(fit_rigid(s, m, weights=1.0 / sigma2).residuals ** 2 / sigma2)))


def _mode(loo: str, n: int, chi2: float, dof: int) -> str:
    """The leave-one-out actually run on a block of ``n`` touches.

    Exact refits beyond :data:`EXACT_MAX` touches would cost ``O(n^2)``: the
    one-step update instead.  An inconsistent small block is refitted even in
    ``linear`` mode: the one-step update is meaningless for a gross error
    (the fit from the robust start does not follow it), and the deletion
    diagnostics need the true chi-square without each touch.
    """
    if n > EXACT_MAX:
        return "linear" if loo == "refit" else loo
    if loo == "linear" and chi2_limit(dof) is not None and chi2 > chi2_limit(dof):  # type: ignore[operator]
        return "refit"
    return loo


def _without_left_out(new: Any, st: TouchStat, gone: list[tuple[int, int]], refit: Any) -> Any:
    """The fit to measure touch ``st``'s influence by: ``new`` (the refit without it), or, when the reported fit
    left touches out (``gone``: their keys), the refit without it and without them, as the reported fit is
    (None when the rest cannot be solved without them all: its influence on the reported fit cannot be measured).

    The refit without one touch keeps a gross slip the reported fit left out, and is dragged by it: without
    that, the tilt touches' "leaving it out" read 3.8 deg on the paper's 4 + 4 touches with a turn touch
    10 mm off, their own influence being 0.05 mm.  Its chi-square (the deletion test) is still that of
    ``new``.  ``refit(keys)`` is the fit without the touches ``keys`` (or None)."""
    if not gone or st.key in gone:
        return new
    return refit([st.key, *gone])


def _loo_entry(change: dict[str, Any] | None, fit_stats: dict[str, Any], st: TouchStat, stats: list[TouchStat],
               gone: list[tuple[int, int]]) -> dict[str, Any]:
    """Touch ``st``'s leave-one-out entry: the ``change`` of the results (None: not measured, with the reason
    under ``unmeasured``; the reported fit already leaves out ``gone``) and ``fit_stats`` of the refit without
    it; ``left_out`` marks a touch the reported fit left out (leaving it out moves nothing)."""
    if change is None:
        labels = join_notes([s.label for s in stats if s.key in gone], ", ")
        return {**fit_stats, "unmeasured": Note("the fit already leaves out {0}, and without this touch too the rest "
                                                "cannot be solved", labels)}
    return {**change, **fit_stats, **({"left_out": True} if st.key in gone else {})}


def positioner_touches(pos: Positioner, p_index: int, fit: PositionerFit, session: Session, loo: str) -> list[TouchDiagnostic]:
    ang = 1.0 / session.units.angle_to_rad
    stats, chi2, dof = _positioner_stats(pos, p_index, fit, session)

    def refit(keys: list[tuple[int, int]]) -> tuple[list[TouchStat], float, int] | None:
        new, _ = _refit_positioner(pos, p_index, session, keys)
        return None if new is None else _positioner_stats(pos, p_index, new, session)

    flagged, clean = snoop(stats, chi2, dof, refit)
    loo_out: dict[tuple[int, int], tuple[dict | None, str | None]] = {}
    gone = [st.key for st in stats if st.where in fit.left_out]
    first = [a.feature for a in fit.axes]
    loo = _mode(loo, len(stats), chi2, dof)
    stepped = [st for st in stats if st.step is not None]
    changes = {}  # the axis changes of all one-step updates, in one batch (derived vectors row-wise, so equal to one at a time)
    if loo == "linear" and stepped:
        Y = derived_batch(fit.model, fit.param_vector + np.array([st.step for st in stepped]), first)
        J = range(len(fit.axes))
        orig = np.stack([Y[:, DerivedLayout.origin(j)] for j in J], axis=1)
        U = np.stack([Y[:, DerivedLayout.direction(j)] for j in J], axis=1)
        changes = dict(zip([st.key for st in stepped], axis_changes_batch(orig, U, fit, ang)))
        without = dict(zip([st.key for st in stepped], loo_fit_stats_many([max(chi2 - (st.chi2 or 0.0), 0.0) for st in stepped],
                                                                          [dof - st.dof for st in stepped])))
    for st in stats:
        if loo == "linear" and st.step is not None:
            axes, shift, rot = changes[st.key]
            loo_out[st.key] = ({"shift": shift, "rotation": rot * ang, "axes": axes, **without[st.key], "exact": False}, None)
        elif loo in ("refit", "linear"):
            new, err = _refit_positioner(pos, p_index, session, [st.key])
            if new is None:
                loo_out[st.key] = (None, err)
                continue
            _, c2, d2 = _positioner_stats(pos, p_index, new, session)
            c2 = _ml_chi2(new, c2, d2)
            moved = _without_left_out(new, st, gone, lambda keys: _refit_positioner(pos, p_index, session, keys)[0])
            change: dict[str, Any] | None = None
            if moved is not None:
                axes, shift, rot = axis_changes([(a.name, a.origin, a.direction) for a in moved.axes], fit, ang)
                ft, fr = frame_change(moved.axes[0].frame, fit.axes[0].frame)
                change = {"shift": shift, "rotation": rot * ang, "axes": axes, "frame": {"translation": ft, "rotation": fr * ang}}
                if moved.link_length is not None and fit.link_length is not None:
                    change["link_length"] = moved.link_length - fit.link_length
            loo_out[st.key] = (_loo_entry(change, loo_fit_stats(c2, d2), st, stats, gone), None)
    return touch_diagnostics(stats, flagged, clean, loo_out)


def _pair_stats(pair: Any, fit: PairFit, session: Session) -> tuple[list[TouchStat], float, int]:
    """Per-touch statistics of ``pair`` under ``fit``'s model: the rigid transform, or with the slave's track
    (its travel and the track touches in the fit: every touch's leverage counts them, and the track's own
    touches are judged here too, keyed ``(1, i)`` at ``tracks[k].touches[i]``)."""
    T = fit.transform
    trk_used: list[int] = []
    if fit.slave_track is not None:
        used, trk_used, r, J = track_pair_rows(pair, fit, session)
    else:
        used = pair_used(pair)
    m, s, tq = pair_readings(pair, used)
    s = slave_at_track_zero(fit, s, tq)
    x = s @ T[:3, :3].T + T[:3, 3]  # each slave reading in the master's base, as the fit predicts it
    if fit.slave_track is not None:
        chi2, dof = float(r @ r), fit.dof
    else:
        sig = np.array([session.sigma(pair.touches[i].alignment) for i in used])
        w = 1.0 / np.sqrt(2 * sig**2)
        J = np.zeros((len(used), 3, 6))
        J[:, :, :3] = -np.array([skew(p) for p in x])
        J[:, :, 3:] = np.eye(3)
        J = (J * w[:, None, None]).reshape(-1, 6)
        r = ((x - m) * w[:, None]).ravel()
        chi2, dof = float(np.sum(r * r)), 3 * len(used) - 6
    cov = np.linalg.pinv(J.T @ J)
    stats = touch_statistics(J, r, cov)
    out = []
    for n, (i, (stat, rank, p, Sr, Ji)) in enumerate(zip(used, stats)):
        # the one-step update moves the transform only (its first 6 parameters; a track's travel is not reported here)
        step = None if fit.method == "paper" else (cov @ Ji.T @ Sr)[:6]
        out.append(TouchStat((0, i), f"pairs[{fit.index}].touches[{i}]", pair.touches[i].label or f"touch {i + 1}",
                             float(np.linalg.norm(x[n] - m[n])), stat, rank, p, step, approximate=fit.method == "paper"))
    if trk_used:
        track = session.track_of(pair.slave)
        k = session.tracks.index(track)
        for n, (i, (stat, rank, p, Sr, Ji)) in enumerate(zip(trk_used, stats[len(used):]), start=len(used)):
            t = track.touches[i]
            out.append(TouchStat((1, i), f"tracks[{k}].touches[{i}]", t.label or f"touch {i + 1}",  # its rows are whitened
                                 float(np.linalg.norm(r[3 * n:3 * n + 3])) * session.sigma(t.alignment), stat, rank, p,
                                 (cov @ Ji.T @ Sr)[:6]))
    return out, chi2, dof


def _refit_pair(pair: Any, fit: PairFit, session: Session, left_out: Sequence[tuple[int, int]]
                ) -> tuple[PairFit | None, Any, Session, str | None]:
    """The pair refitted without ``left_out`` (with the model of ``fit``): (fit or None, the reduced pair, the
    session it was fitted in, error).  Keys ``(0, i)`` are pair touches, ``(1, i)`` touches of the slave's track
    (left out of a copy of the session)."""
    trial = copy.deepcopy(pair)
    in_session = session
    for block, i in left_out:
        if block == 0:
            trial.touches[i].enabled = False
            continue
        if in_session is session:
            in_session = copy.copy(session)
            in_session.tracks = [copy.deepcopy(t) if t.robot == pair.slave else t for t in session.tracks]
        in_session.track_of(pair.slave).touches[i].enabled = False  # type: ignore[union-attr]
    new, errors = refit_pair(trial, fit, in_session, f"pairs[{fit.index}]", fit.index)
    if new is None:
        return None, trial, in_session, (errors[0].message if errors else Note("cannot be solved"))
    return new, trial, in_session, None


def pair_touches(pair: Any, fit: PairFit, session: Session, loo: str) -> list[TouchDiagnostic]:
    ang = 1.0 / session.units.angle_to_rad
    stats, chi2, dof = _pair_stats(pair, fit, session)

    def refit(keys: list[tuple[int, int]]) -> tuple[list[TouchStat], float, int] | None:
        new, trial, in_session, _ = _refit_pair(pair, fit, session, keys)
        return None if new is None else _pair_stats(trial, new, in_session)

    flagged, clean = snoop(stats, chi2, dof, refit)
    loo_out: dict[tuple[int, int], tuple[dict | None, str | None]] = {}
    gone = [st.key for st in stats if st.where in fit.left_out]
    T = fit.transform
    loo = _mode(loo, len(stats), chi2, dof)
    for st in stats:
        if loo == "linear" and st.step is not None:
            xi = st.step
            angle = float(np.linalg.norm(xi[:3]))
            R = rotation_about_line(np.zeros(3), unit(xi[:3]) if angle > 0 else np.array([0.0, 0.0, 1.0]), angle)[:3, :3]
            d = _pair_change(make_transform(R, xi[3:]) @ T, T, fit.centroid, ang)
            loo_out[st.key] = ({**d, **loo_fit_stats(max(chi2 - (st.chi2 or 0.0), 0.0), dof - st.dof), "exact": False}, None)
        elif loo in ("refit", "linear"):
            new, trial, in_session, err = _refit_pair(pair, fit, session, [st.key])
            if new is None:
                loo_out[st.key] = (None, err)
                continue
            _, c2, d2 = _pair_stats(trial, new, in_session)
            c2 = _ml_pair_chi2(trial, in_session, c2, d2, new.slave_track is not None, fit.index)
            moved = _without_left_out(new, st, gone, lambda keys: _refit_pair(pair, fit, session, keys)[0])
            change = None if moved is None else _pair_change(moved.transform, T, fit.centroid, ang)
            loo_out[st.key] = (_loo_entry(change, loo_fit_stats(c2, d2), st, stats, gone), None)
    return touch_diagnostics(stats, flagged, clean, loo_out)


def _pair_change(T_new: Array, T: Array, centroid: Array, ang: float) -> dict[str, Any]:
    D = T_new @ np.linalg.inv(T)
    moved = D[:3, :3] @ centroid + D[:3, 3]
    return {"shift": float(np.linalg.norm(moved - centroid)), "rotation": rotation_angle(D[:3, :3]) * ang}
