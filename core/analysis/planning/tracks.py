"""Track plans: the uncertainty of a track's travel from the track values its fixed point will be touched at (mm, deg).

The prediction runs :func:`core.calibration.track.fit_track` on the noise-free
touches the plan would give; its covariance ``sigma^2 (A^T A)^-1`` is exact for
that linear fit (straight-line regression per coordinate:
``sigma_d = sigma / sqrt(sum (t_i - mean t)^2)`` per component).
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from core.calibration.track import fit_track
from core.errors import CalibrationError
from core.geometry.covariance import trace_sigma
from core.model.session import Session, Track, TrackTouch, Units
from core.note import Note

from .layout import DEG


@dataclass(frozen=True)
class TrackPlan:
    """Track values (mm) at which a robot on a track will touch one fixed point, and the touch sigma (mm)."""

    name: str
    values: tuple[float, ...]
    sigma: float = 0.1


@dataclass(frozen=True)
class TrackPrediction:
    """Predicted 1-sigma of a track plan: travel direction (deg), scale (per mm), and the base's
    displacement error from the travel at the plan's farthest track value (mm)."""

    name: str
    touches: int
    direction: float
    scale: float
    at_far_end: float
    far_end: float

    def rows(self) -> list[tuple[str, float | None]]:
        return [(Note("touches"), float(self.touches)), (Note("track direction (deg)"), self.direction),
                (Note("track scale (ppm)"), self.scale * 1e6),
                (Note("base error from the travel at {0:g} mm (mm)", self.far_end), self.at_far_end)]

    def to_dict(self) -> dict:
        return {"name": self.name, "touches": self.touches, "direction": self.direction, "scale": self.scale,
                "at_far_end": self.at_far_end, "far_end": self.far_end}


def predict_track(plan: TrackPlan, far_end: float | None = None) -> TrackPrediction:
    """Predicted sigma of a track plan; ``far_end`` (mm, default the plan's largest |value|) where the base error is given.

    Raises
    ------
    CalibrationError
        Fewer than 3 values, all at one value, or a non-positive sigma.
    """
    if not plan.sigma > 0:
        raise CalibrationError(Note("track plan '{0}': touch sigma must be positive, got {1:g}", plan.name, plan.sigma))
    values: Sequence[float] = plan.values
    point = np.array([1000.0, 0.0, 300.0])
    travel = np.array([0.0, 1.0, 0.0])  # the fit's covariance does not depend on the direction
    track = Track("robot", [TrackTouch(float(t), list(point - t * travel), label=f"T{i + 1}", alignment="laser")
                            for i, t in enumerate(values)])
    session = Session(robots=["robot"], units=Units("mm", "deg"), touch_sigma={"laser": float(plan.sigma)}, tracks=[track])
    fit, errors, _ = fit_track(track, session, "plan")
    if fit is None:
        raise CalibrationError(Note("track plan '{0}': {1}", plan.name, errors[0].message))
    end = max(abs(float(v)) for v in values) if far_end is None else abs(float(far_end))
    sig = fit.sigma
    return TrackPrediction(plan.name, len(values), sig["direction"] / DEG, sig["scale"], end * trace_sigma(fit.covariance), end)


__all__ = ["TrackPlan", "TrackPrediction", "predict_track"]
