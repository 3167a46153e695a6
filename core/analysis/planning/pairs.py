"""Pair plans: the uncertainty of a robot pair's transform from the points both robots will touch (mm, deg)."""
from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from core.calibration.pairs import calibrate_pair
from core.errors import CalibrationError
from core.geometry.covariance import point_sigma, rotation_sigma
from core.model.session import Pair, PairTouch, Session, Units
from core.note import Note

from .layout import DEG

#: Distance (mm) at which a pair's "error at 1 m" is evaluated.
ONE_METRE_MM = 1000.0


@dataclass(frozen=True)
class PairPlan:
    """Points (mm, in the master's base) both robots will touch, and each pendant's sigma."""

    name: str
    points: NDArray[np.float64]  # (N, 3)
    sigma: float = 0.3
    method: str = "least_squares"
    working_point: NDArray[np.float64] | None = None


@dataclass(frozen=True)
class PairPrediction:
    """Predicted 1-sigma of a pair plan: rotation (deg), translation at the centroid / working point /
    1 m from the centroid (mm), and the condition number of the rotation information."""

    name: str
    points: int
    rotation: float
    translation: float
    at_1m: float
    condition: float
    working_point: float | None = None

    def rows(self) -> list[tuple[str, float | None]]:
        out: list[tuple[str, float | None]] = [(Note("points"), float(self.points)), (Note("rotation (deg)"), self.rotation),
                                               (Note("translation at centroid (mm)"), self.translation),
                                               (Note("error at 1 m (mm)"), self.at_1m),
                                               (Note("rotation condition number"), self.condition)]
        if self.working_point is not None:
            out.append((Note("translation at working point (mm)"), self.working_point))
        return out

    def to_dict(self) -> dict:
        return {"name": self.name, "points": self.points, "rotation": self.rotation, "translation": self.translation,
                "at_1m": self.at_1m, "condition": self.condition, "working_point": self.working_point}


def at_distance_sigma(cov: NDArray[np.float64], center: NDArray[np.float64], distance: float = ONE_METRE_MM) -> float:
    """RMS error of a mapped point ``distance`` from ``center``, averaged over all directions.

    For a left perturbation ``(omega, v)``: ``E|omega x d + v_c|^2 = tr C_vc + (2/3) d^2 tr C_omega``
    (``v_c`` the translation error at ``center``).
    """
    tc = point_sigma(cov, center) ** 2
    return float(math.sqrt(max(tc + (2.0 / 3.0) * distance**2 * float(np.trace(cov[:3, :3])), 0.0)))


def rotation_condition(points: NDArray[np.float64]) -> float:
    """Condition number of the rotation information of a point set (inf when collinear).

    The information about a small rotation at the centroid is ``sum |d|^2 I - d d^T``;
    a large ratio means one rotation is poorly determined (nearly collinear points).
    """
    d = np.asarray(points, float) - np.mean(points, axis=0)
    info = sum(float(x @ x) * np.eye(3) - np.outer(x, x) for x in d)
    ev = np.linalg.eigvalsh(info)
    return float(ev[-1] / ev[0]) if ev[0] > 1e-12 * max(ev[-1], 1e-300) else math.inf


def predict_pair(plan: PairPlan, T_slave_in_master: NDArray[np.float64] | None = None) -> PairPrediction:
    """Predicted sigma of a pair plan, from :func:`core.calibration.pairs.calibrate_pair` on noise-free touches."""
    pts = np.asarray(plan.points, float)
    if not plan.sigma > 0:
        raise CalibrationError(Note("plan '{0}': touch sigma must be positive, got {1:g}", plan.name, plan.sigma))
    T = np.eye(4) if T_slave_in_master is None else np.asarray(T_slave_in_master, float)
    Ti = np.linalg.inv(T)
    touches = [PairTouch(list(p), list((Ti @ np.append(p, 1.0))[:3]), label=f"P{i + 1}", alignment="visual")
               for i, p in enumerate(pts)]
    session = Session(robots=["master", "slave"], units=Units("mm", "deg"), touch_sigma={"visual": float(plan.sigma)},
                      pairs=[Pair("master", "slave", plan.method, touches)])
    fit, errors, _ = calibrate_pair(session.pairs[0], session, "plan")
    if fit is None:
        raise CalibrationError(Note("plan '{0}': {1}", plan.name, errors[0].message if errors else Note("cannot be solved")))
    C = fit.covariance
    wp = None if plan.working_point is None else point_sigma(C, np.asarray(plan.working_point, float))
    return PairPrediction(plan.name, len(pts), rotation_sigma(C) / DEG, fit.sigma["translation"],
                          at_distance_sigma(C, fit.centroid), rotation_condition(pts), wp)


def pair_pattern(kind: str, center: Sequence[float] = (1200.0, 0.0, 300.0), size: float = 250.0, n: int = 8) -> NDArray[np.float64]:
    """Standard point patterns (mm) for pair plans.

    ``paper``: the paper's Fig. 5 (P1..P3 on an arc of radius ``size``, P4 along X, one plane);
    ``box``: the 8 corners of a cube of half-size ``size``;
    ``plane``: ``n`` points on a circle of radius ``size`` in the XY plane;
    ``line``: ``n`` points on a line of half-length ``size`` (degenerate, for comparison).
    """
    c = np.asarray(center, float)
    if kind == "paper":
        arc = [c + size * np.array([math.cos(a), math.sin(a), 0.0]) for a in np.radians([-60.0, 30.0, 120.0])]
        return np.array(arc + [c + np.array([1.6 * size, 0.0, 0.0])])
    if kind == "box":
        return c + size * np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    if kind == "plane":
        a = 2 * np.pi * np.arange(n) / n
        return c + size * np.column_stack([np.cos(a), np.sin(a), np.zeros(n)])
    if kind == "line":
        return c + np.outer(np.linspace(-size, size, n), [1.0, 0.0, 0.0])
    raise CalibrationError(Note("unknown point pattern '{0}' (use paper, box, plane or line)", kind))


def fitzpatrick_tre(points: NDArray[np.float64], fle: float, target: NDArray[np.float64]) -> float:
    """Fitzpatrick-West expected target registration error (RMS) at ``target`` (independent check).

    ``TRE^2 = FLE^2 / N (1 + 1/3 sum_k d_k^2 / f_k^2)`` with ``d_k`` the target's
    distance from principal axis k and ``f_k`` the RMS distance of the points
    from it; ``FLE^2`` the 3-D fiducial error (both pendants: ``2 * 3 sigma^2``).
    """
    p = np.asarray(points, float)
    c = p.mean(axis=0)
    d = p - c
    _, _, vt = np.linalg.svd(d)
    t = np.asarray(target, float) - c
    s = 0.0
    for k in range(3):
        ax = vt[k]
        dk2 = float(t @ t - (t @ ax) ** 2)
        fk2 = float(np.mean(np.sum(d * d, axis=1) - (d @ ax) ** 2))
        s += dk2 / fk2
    return float(math.sqrt(fle**2 / len(p) * (1 + s / 3)))
