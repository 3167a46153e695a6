"""Per-touch diagnostics of a track fitted from its own touches (a typed track value or X Y Z gone wrong).

A track's own fit is linear (:func:`core.calibration.track.fit_track`): the
fixed point read at track value ``q_i`` is ``x_i = P - q_i d``.  Its per-touch
statistics, outlier flags and leave-one-out are those of the positioner and pair
fits (:mod:`core.analysis.statistics`), so the deletion diagnostics name a
mistyped touch and the verdict of the track says "inconsistent" like any other
calibration.  Being linear, the one-step leave-one-out update is the exact
refit.  All of it is computed on the least-squares fit of every used touch,
also when the reported fit (:func:`core.calibration.track.fit_track`, robust)
left a mistyped touch out.  A track fitted together with a pair (its pair
touches record track values) is judged with the pair
(:func:`core.analysis.outliers.pair_touches`) and is not listed here.
"""
from __future__ import annotations

import copy
from typing import Any

import numpy as np

from core.analysis.statistics import (
    Consistency,
    TouchDiagnostic,
    TouchStat,
    consistency,
    loo_fit_stats,
    rms_sigma,
    snoop,
    touch_diagnostics,
    touch_statistics,
)
from core.calibration.track import TrackFit, fit_track, travel_sigma
from core.model.session import Session, Track
from core.note import Note

__all__ = ["own_track_fits", "track_consistency", "track_touches"]

Array = np.ndarray


def own_track_fits(session: Session, results: Any) -> list[tuple[int, Track, TrackFit, TrackFit]]:
    """``(k, track, fit, least-squares fit)`` of every session track whose solved fit is its own touches' (not a
    pair's): the reported fit, and the least-squares fit of every used touch the diagnostics judge
    (:func:`_least_squares`)."""
    out = []
    for k, track in enumerate(session.tracks):
        fit = results.track(track.robot)
        if fit is not None and fit.source == "track touches" and fit.point is not None:
            out.append((k, track, fit, _least_squares(track, k, fit, session)))
    return out


def _used(fit: TrackFit) -> list[int]:
    return [i for i, r in enumerate(fit.residuals) if r is not None]


def _track_stats(track: Track, k: int, fit: TrackFit, session: Session) -> tuple[list[TouchStat], float, int]:
    """Per-touch statistics of ``track``'s own fit (weighted by each touch's sigma): (stats, chi2, dof)."""
    used = _used(fit)
    q = np.array([track.touches[i].track for i in used], float)
    x = np.array([track.touches[i].xyz for i in used], float)
    w = 1.0 / np.array([session.sigma(track.touches[i].alignment) for i in used])
    predicted = fit.point - q[:, None] * fit.travel
    J = np.zeros((len(used), 3, 6))  # d x_i / d (P, d)
    J[:, :, :3] = np.eye(3)
    J[:, :, 3:] = -q[:, None, None] * np.eye(3)
    J = (J * w[:, None, None]).reshape(-1, 6)
    r = ((x - predicted) * w[:, None]).ravel()
    cov = np.linalg.pinv(J.T @ J)
    out = []
    for n, (i, (stat, rank, p, Sr, Ji)) in enumerate(zip(used, touch_statistics(J, r, cov))):
        label = track.touches[i].label or f"touch {i + 1}"
        out.append(TouchStat((0, i), f"tracks[{k}].touches[{i}]", label, float(np.linalg.norm(x[n] - predicted[n])),
                             stat, rank, p, cov @ Ji.T @ Sr))
    return out, float(r @ r), 3 * len(used) - 6


def _refit(track: Track, k: int, session: Session, left_out: list[tuple[int, int]]) -> tuple[TrackFit | None, Track, Any]:
    """The track fitted again without the touches ``left_out``: (fit or None, the reduced track, error)."""
    trial = copy.deepcopy(track)
    for _, i in left_out:
        trial.touches[i].enabled = False
    new, errors, _ = fit_track(trial, session, f"tracks[{k}]", robust=False)
    return new, trial, None if new is not None else (errors[0].message if errors else Note("cannot be solved"))


def _change(new: TrackFit, fit: TrackFit, span: float, ang: float) -> dict[str, Any]:
    """How far the results move: the base at the far end of the track (``span`` from zero), the travel's direction
    (session angle unit) and its scale."""
    cosine = float(np.clip(new.direction @ fit.direction, -1.0, 1.0))
    return {"shift": float(np.linalg.norm(new.travel - fit.travel) * span), "direction": float(np.arccos(cosine)) * ang,
            "scale": new.scale - fit.scale}


def _least_squares(track: Track, k: int, fit: TrackFit, session: Session) -> TrackFit:
    """The least-squares fit of every used touch: ``fit`` itself unless its robust fit left a touch out
    (the statistics, the leave-one-out and the chi-square test are those of the least-squares fit, exactly)."""
    ml, _, _ = fit_track(track, session, f"tracks[{k}]", robust=False)
    return fit if ml is None else ml


def track_touches(track: Track, k: int, fit: TrackFit, session: Session, loo: str) -> list[TouchDiagnostic]:
    """Diagnostics of each used touch of ``track`` under its least-squares ``fit`` (``loo``: "refit" and "linear" both
    refit, "none" skips it)."""
    stats, chi2, dof = _track_stats(track, k, fit, session)

    def refit(keys: list[tuple[int, int]]) -> tuple[list[TouchStat], float, int] | None:
        new, trial, _ = _refit(track, k, session, keys)
        return None if new is None else _track_stats(trial, k, new, session)

    flagged, clean = snoop(stats, chi2, dof, refit)
    span = max((abs(float(track.touches[i].track)) for i in _used(fit)), default=0.0)
    ang = 1.0 / session.units.angle_to_rad
    loo_out: dict[tuple[int, int], tuple[dict | None, str | None]] = {}
    if loo != "none":
        for st in stats:
            new, trial, err = _refit(track, k, session, [st.key])
            if new is None:
                loo_out[st.key] = (None, err)
                continue
            _, c2, d2 = _track_stats(trial, k, new, session)
            loo_out[st.key] = ({**_change(new, fit, span, ang), **loo_fit_stats(c2, d2)}, None)
    return touch_diagnostics(stats, flagged, clean, loo_out)


def track_consistency(track: Track, k: int, fit: TrackFit, ml: TrackFit, session: Session) -> Consistency:
    """The chi-square test of ``track``'s own fit, named ``track of <robot>``: the residuals of its least-squares fit
    ``ml``, each over its sigma; the sigma of the travel reported (``fit``)."""
    used = _used(ml)
    sigmas = [session.sigma(track.touches[i].alignment) for i in used]
    chi2 = float(sum((ml.residuals[i] / s) ** 2 for i, s in zip(used, sigmas)))
    dof = 3 * len(used) - 6
    sig = rms_sigma(sigmas)
    s = travel_sigma(fit.travel, fit.covariance)
    sigma = {"direction": s["direction"] / session.units.angle_to_rad, "scale": s["scale"]}
    return consistency(f"tracks[{k}]", Note("track of {0}", track.robot), chi2, dof, sig, sigma)
