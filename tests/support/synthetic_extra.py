"""Seeded sessions and true values for the uncertainty tests and the accuracy benchmark.

Built on :mod:`tests.support.synthetic` (the ground truth); nothing here uses the
fitting code.  Lengths in mm, angles in rad unless a name says deg.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from core.model.session import Pair, PairTouch, Positioner, Session, Touch, Units
from tests.support.synthetic import (
    ROBOT_B_IN_A,
    ROBOT_C_IN_A,
    TILT_ANGLES,
    TURN_ANGLES,
    PositionerTruth,
    hbs150_truth,
    pair_touches,
    paper_pair_points,
    positioner_touches,
    spread_points,
)

#: Shared points of the A-B and B-C pairs of :func:`cell_session` (fixed, so every trial has the same geometry).
AB_POINTS = spread_points(5, np.random.default_rng(11))
BC_POINTS_IN_B = spread_points(5, np.random.default_rng(12), center=(1100.0, 900.0, 400.0))
C_IN_B = np.linalg.inv(ROBOT_B_IN_A) @ ROBOT_C_IN_A


@dataclass(frozen=True)
class AxisTruth:
    origin: np.ndarray  # foot of the axis' frame feature on the true line
    direction: np.ndarray
    radius: float
    frame: np.ndarray  # 4x4: Z = direction, X toward the feature at home


def axis_truth(truth: PositionerTruth, k: int, feature: str) -> AxisTruth:
    """True origin, direction, radius and frame of axis ``k`` (frame defined by ``feature`` at home)."""
    u = truth.directions[k] / np.linalg.norm(truth.directions[k])
    home = truth.features[feature][1]
    o = truth.foot(k, home)
    radial = home - o
    r = float(np.linalg.norm(radial))
    x = radial / r
    T = np.eye(4)
    T[:3, :3] = np.column_stack([x, np.cross(u, x), u])
    T[:3, 3] = o
    return AxisTruth(o, u, r, T)


def true_axis_angle(truth: PositionerTruth) -> float:
    u0, u1 = (d / np.linalg.norm(d) for d in truth.directions)
    return float(np.arctan2(np.linalg.norm(np.cross(u0, u1)), u0 @ u1))


def positioner_session(rng: np.random.Generator, sigma: float, tilt=TILT_ANGLES, turn=TURN_ANGLES,
                       truth: PositionerTruth | None = None, fit: str = "known_angles") -> Session:
    """The paper's positioner protocol with touch noise ``sigma`` (mm); ``touch_sigma`` says the same."""
    truth = truth or hbs150_truth()
    pos = Positioner("HBS150", "A", positioner_touches(truth, rng, sigma, tilt, turn), fit=fit)
    return Session(robots=["A"], units=Units(), touch_sigma={"laser": sigma, "visual": sigma}, positioners=[pos])


def cell_session(rng: np.random.Generator, pos_sigma: float, pair_sigma: float) -> Session:
    """Three robots and the HBS150: positioner measured by A, pairs A-B and B-C (5 points each)."""
    truth = hbs150_truth()
    pos = Positioner("HBS150", "A", positioner_touches(truth, rng, pos_sigma, alignment="laser"))
    ab = Pair("A", "B", touches=pair_touches(ROBOT_B_IN_A, AB_POINTS, rng, pair_sigma, alignment="visual"))
    bc = Pair("B", "C", touches=pair_touches(C_IN_B, BC_POINTS_IN_B, rng, pair_sigma, alignment="visual"))
    return Session(robots=["A", "B", "C"], units=Units(), touch_sigma={"laser": pos_sigma, "visual": pair_sigma},
                   positioners=[pos], pairs=[ab, bc])


def dual_session(rng: np.random.Generator, sigma: float, points: np.ndarray | None = None, method: str = "least_squares") -> Session:
    """Robots A and B touching ``points`` (default: the paper's P1..P4), each pendant with noise ``sigma``."""
    pts = paper_pair_points() if points is None else points
    pair = Pair("A", "B", method, touches=pair_touches(ROBOT_B_IN_A, pts, rng, sigma, alignment="visual"))
    return Session(robots=["A", "B"], units=Units(), touch_sigma={"visual": sigma, "laser": sigma}, pairs=[pair])


def xi_between(T_true: np.ndarray, T_fit: np.ndarray) -> np.ndarray:
    """The left perturbation (omega, v) with ``T_true = exp(xi) T_fit`` (first order), from scipy."""
    D = T_true @ np.linalg.inv(T_fit)
    return np.concatenate([Rotation.from_matrix(D[:3, :3]).as_rotvec(), D[:3, 3]])


def rotation_error(R_fit: np.ndarray, R_true: np.ndarray) -> float:
    """Angle (rad) between two rotations, from scipy."""
    return float(Rotation.from_matrix(R_fit @ R_true.T).magnitude())


def noisy_checks(truth: PositionerTruth, rng: np.random.Generator, sigma: float) -> list[Touch]:
    """Check touches: feature B at other tilt values, and a new feature 'candle' on the plate touched
    at home and at three other joint values (its home position is not known to the fit)."""
    truth = PositionerTruth(truth.points, truth.directions, {**truth.features, "candle": (1, np.array([1100.0, 60.0, 40.0]))})
    out = [Touch([a, 0.0], list(truth.locate("B", [a, 0.0]) + rng.normal(0, sigma, 3)), alignment="laser",
                 label=f"B@{a:g}", feature="B") for a in (-15.0, 45.0)]
    for q in ([0.0, 0.0], [20.0, 0.0], [0.0, 90.0], [40.0, 200.0]):
        out.append(Touch(list(q), list(truth.locate("candle", q) + rng.normal(0, sigma, 3)), alignment="laser",
                         label=f"candle@{q[0]:g},{q[1]:g}", feature="candle"))
    return out


def pair_checks(T: np.ndarray, points: np.ndarray, rng: np.random.Generator, sigma: float) -> list[PairTouch]:
    return pair_touches(T, points, rng, sigma, prefix="C")


def as_typed(s: Session, digits: int = 3) -> Session:
    """``s`` with every reading rounded to ``digits`` decimals, as a pendant shows it and an operator types it."""
    def typed(values: list) -> list:
        return [round(float(v), digits) for v in values]

    for p in s.positioners:
        for a in p.axes:
            for t in a.touches:
                t.xyz = typed(t.xyz)
    for track in s.tracks:
        for t in track.touches:
            t.xyz = typed(t.xyz)
    for q in s.pairs:
        for t in q.touches:
            t.master, t.slave = typed(t.master), typed(t.slave)
    return s


def slipped(values, column: int, mm: float, digits: int = 3) -> list:
    """``values`` (a reading) with ``column`` typed ``mm`` off, rounded as a pendant shows it: a tens digit slip."""
    return [round(v + mm, digits) if i == column else v for i, v in enumerate(values)]


def feature_at(fit, feature: str, joints_deg, digits: int = 3) -> list[float]:
    """Where positioner ``fit`` puts ``feature`` at joint values ``joints_deg`` (paper eq. 8), rounded as a pendant
    shows it: the reading of a touch made there."""
    home = np.eye(4)
    home[:3, 3] = fit.features[feature]
    return [round(float(v), digits) for v in fit.forward_kinematics(np.radians(joints_deg), tcp=home)[:3, 3]]
