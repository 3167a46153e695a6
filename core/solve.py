"""``solve(session) -> Results``: every calibration of a session, and the cell's frames.

A calibration that cannot be solved (too few touches, collinear points, ...)
is reported in ``Results.errors`` while the others still solve.
"""
from __future__ import annotations

import dataclasses

from core.analysis.diagnostics import circle_mode_uncertainty, diagnose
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

__all__ = ["RESULTS_FORMAT", "RESULTS_VERSION", "Results", "solve", "with_circle_uncertainty"]

def with_circle_uncertainty(pos, session: Session, where: str, fit: PositionerFit) -> tuple[PositionerFit, list[Problem]]:
    """A ``fit: circle`` result with its sigma, by propagating the touch errors through the
    circle fit (it is not the maximum-likelihood model, so it has no covariance of its own)."""
    try:
        per_axis, extra, frame_covs = circle_mode_uncertainty(pos, session, where)
    except CalibrationError as exc:
        return fit, [Problem(where, Note("no uncertainty for the circle fit: {0}", exc.message), "no_sigma")]
    axes = tuple(dataclasses.replace(a, sigma=s) for a, s in zip(fit.axes, per_axis))
    return dataclasses.replace(fit, axes=axes, sigma=extra, frame_covariances=tuple(frame_covs)), []


def solve(session: Session, *, diagnostics: bool = False) -> Results:
    """Solve every positioner and pair of ``session`` and place all frames in the world.

    ``diagnostics=True`` adds :func:`core.analysis.diagnostics.diagnose` (normalised residuals,
    outliers, leave-one-out, the paper's 3-touch solutions, geometry warnings, checks)
    as ``Results.diagnostics``; it costs a few milliseconds more.  The cyclic garbage
    collector is paused meanwhile (:func:`core.runtime.collector_paused`: a solve with
    diagnostics makes several objects per touch, and full collections walking them made
    the cost grow faster than the touches).
    """
    with collector_paused():
        return _solve(session, diagnostics)


def _solve(session: Session, diagnostics: bool) -> Results:
    errors: list[Problem] = []
    warnings: list[Problem] = []
    positioners: list[tuple[int, PositionerFit]] = []
    for i, pos in enumerate(session.positioners):
        where = str(SessionPath(positioner=i))
        fit, e, w = calibrate_positioner(pos, session, where)
        if fit is not None and fit.fit == "circle":
            fit, w2 = with_circle_uncertainty(pos, session, where, fit)
            w += w2
        errors += e
        warnings += w
        if fit is not None:
            positioners.append((i, fit))
    tracks, e, w = calibrate_tracks(session)
    errors += e
    warnings += w
    pairs: list[PairFit] = []
    for i, pair in enumerate(session.pairs):
        if pair_uses_track(pair) or (pair.slave in tracks and pair.master not in tracks):
            fit_p, fit_t, e, w = calibrate_track_pair(pair, session, str(SessionPath(pair=i)), i)
            if fit_t is not None:
                tracks[pair.slave] = fit_t
        else:
            fit_p, e, w = calibrate_pair(pair, session, str(SessionPath(pair=i)), i)
        errors += e
        warnings += w
        if fit_p is not None:
            pairs.append(fit_p)
    placed = place_frames(session, positioners, pairs)
    warnings += placed.warnings
    results = Results(session, tuple(positioners), tuple(pairs), placed.frames, placed.covariances, session.world_robot,
                      tuple(errors), tuple(warnings), network=placed.network, loops=placed.loops,
                      tracks=tuple(tracks.values()))
    if diagnostics:
        results = results.with_diagnostics(diagnose(session, results, loo="linear"))
    return results
