"""``solve(session) -> Results``: every calibration of a session, and the cell's frames.

A calibration that cannot be solved (too few touches, collinear points, ...)
is reported in ``Results.errors`` while the others still solve.
"""
from __future__ import annotations

import dataclasses
from collections.abc import Collection

from core.analysis.diagnostics import Diagnostics, circle_mode_uncertainty, diagnose
from core.calibration.cell import place_frames
from core.calibration.pairs import PairFit, calibrate_pair
from core.calibration.positioner import PositionerFit, calibrate_positioner
from core.calibration.results import RESULTS_FORMAT, RESULTS_VERSION, Results
from core.calibration.track import calibrate_track_pair, calibrate_tracks, pair_uses_track
from core.errors import CalibrationError, Problem
from core.model.paths import SessionPath
from core.model.session import Session
from core.note import Note
from core.runtime import collector_paused

__all__ = ["RESULTS_FORMAT", "RESULTS_VERSION", "Results", "fit_left_out", "follow_diagnostics", "solve", "with_circle_uncertainty"]

def with_circle_uncertainty(pos, session: Session, where: str, fit: PositionerFit) -> tuple[PositionerFit, list[Problem]]:
    """A ``fit: circle`` result with its sigma, by propagating the touch errors through the
    circle fit (it is not the maximum-likelihood model, so it has no covariance of its own)."""
    try:
        per_axis, extra, frame_covs = circle_mode_uncertainty(pos, session, where)
    except CalibrationError as exc:
        return fit, [Problem(where, Note("no uncertainty for the circle fit: {0}", exc.message), "no_sigma")]
    axes = tuple(dataclasses.replace(a, sigma=s) for a, s in zip(fit.axes, per_axis))
    return dataclasses.replace(fit, axes=axes, sigma=extra, frame_covariances=tuple(frame_covs)), []


def solve(session: Session, *, diagnostics: bool = False, leave_out: Collection[str] = ()) -> Results:
    """Solve every positioner and pair of ``session`` and place all frames in the world.

    ``diagnostics=True`` adds :func:`core.analysis.diagnostics.diagnose` (normalised residuals,
    outliers, leave-one-out, the paper's 3-touch solutions, geometry warnings, checks)
    as ``Results.diagnostics``; it costs a few milliseconds more.  The cyclic garbage
    collector is paused meanwhile (:func:`core.runtime.collector_paused`: a solve with
    diagnostics makes several objects per touch, and full collections walking them made
    the cost grow faster than the touches).  With diagnostics, the fits follow them
    (:func:`follow_diagnostics`).

    ``leave_out``: session paths of touches the fits leave out (their residuals
    still reported) instead of those their robust start would choose; the
    positioner and pair fits take it when the rest still determine them (a
    tracked pair's and a track's, when it names one of their touches).
    """
    with collector_paused():
        results = _solve(session, leave_out)
        if diagnostics:
            results, diag = follow_diagnostics(session, results, diagnose(session, results, loo="linear"))
            results = results.with_diagnostics(diag)
        return results


def follow_diagnostics(session: Session, results: Results, diag: Diagnostics) -> tuple[Results, Diagnostics]:
    """The results and diagnostics again when the diagnostics name an outlier the fit kept; else as they are.

    A fit's robust start leaves a gross touch out only when one choice is
    clearly best (:mod:`core.calibration.robust_start`); when several choices
    fit as well (a slip along an axis of the paper's 4 touches), it keeps the
    ordinary fit, dragged by the slip.  The diagnostics refit without each
    touch and weigh which slip of a typed value explains it
    (:mod:`core.analysis.deletion`, :mod:`core.analysis.typos`), and may still
    name one touch.  Then the calibrations are fitted again leaving out the
    touches named (``solve(..., leave_out=...)``) and diagnosed again; that
    answer is taken when every such fit left out just those touches and its
    diagnostics name them too (a tracked pair's fit, and a track's from its own
    touches, leave out one touch at most).
    """
    wanted: dict[str, set[str]] = {}
    for block in diag.deletions:
        named = {t.where for t in block.suspects} if block.finding == "outlier" else set()
        left = fit_left_out(results, block.where)
        if named and left is not None and named != set(left):
            wanted[block.where] = named
    if not wanted:
        return results, diag
    again = _solve(session, frozenset().union(*wanted.values()))
    if any(set(fit_left_out(again, w) or ()) != named for w, named in wanted.items()):
        return results, diag
    diag_again = diagnose(session, again, diag.working_point, loo=diag.loo)
    named_again = {b.where: {t.where for t in b.suspects} for b in diag_again.deletions if b.finding == "outlier"}
    if any(named_again.get(w) != named for w, named in wanted.items()):
        return results, diag
    return again, diag_again


def fit_left_out(results: Results, where: str) -> tuple[str, ...] | None:
    """The touches the fit of calibration ``where`` (``positioners[i]``, ``pairs[q]``, ``tracks[k]`` fitted from its own
    touches) left out; None for another calibration or one not solved."""
    path = SessionPath.parse(where)
    if path.positioner is not None:
        return next((fit.left_out for i, fit in results.positioners if i == path.positioner), None)
    if path.pair is not None:
        return next((fit.left_out for fit in results.pairs if fit.index == path.pair), None)
    if path.track is not None and path.track < len(results.session.tracks):
        fit_t = results.track(results.session.tracks[path.track].robot)
        return fit_t.left_out if fit_t is not None and fit_t.pair is None else None
    return None


def _solve(session: Session, leave_out: Collection[str]) -> Results:
    errors: list[Problem] = []
    warnings: list[Problem] = []
    positioners: list[tuple[int, PositionerFit]] = []
    for i, pos in enumerate(session.positioners):
        where = str(SessionPath(positioner=i))
        fit, e, w = calibrate_positioner(pos, session, where, leave_out)
        if fit is not None and fit.fit == "circle":
            fit, w2 = with_circle_uncertainty(pos, session, where, fit)
            w += w2
        errors += e
        warnings += w
        if fit is not None:
            positioners.append((i, fit))
    tracks, e, w = calibrate_tracks(session, leave_out)
    errors += e
    warnings += w
    pairs: list[PairFit] = []
    for i, pair in enumerate(session.pairs):
        if pair_uses_track(pair) or (pair.slave in tracks and pair.master not in tracks):
            fit_p, fit_t, e, w = calibrate_track_pair(pair, session, str(SessionPath(pair=i)), i, leave_out=leave_out)
            if fit_t is not None:
                tracks[pair.slave] = fit_t
        else:
            fit_p, e, w = calibrate_pair(pair, session, str(SessionPath(pair=i)), i, leave_out)
        errors += e
        warnings += w
        if fit_p is not None:
            pairs.append(fit_p)
    placed = place_frames(session, positioners, pairs)
    warnings += placed.warnings
    results = Results(session, tuple(positioners), tuple(pairs), placed.frames, placed.covariances, session.world_robot,
                      tuple(errors), tuple(warnings), network=placed.network, loops=placed.loops,
                      tracks=tuple(tracks.values()))
    return results
