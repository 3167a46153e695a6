"""Geometric fits: planes, circles (3-D), the paper's 3-point circle, rigid transforms.

All functions take points of shape (N, 3) in one length unit and return
frozen result objects.  Degenerate input raises :class:`CalibrationError`
with the measured reason (e.g. the spread of nearly collinear points).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import least_squares

from core.errors import CalibrationError
from core.geometry.transforms import Matrix3, Transform, Vector3, check_points, cross, make_transform, perpendicular_basis, unit
from core.note import Note

#: Points whose spread across their best line is below this fraction of their
#: extent (or below 1e-9 absolute) are treated as collinear.
COLLINEAR_RATIO = 1e-6


@dataclass(frozen=True)
class PlaneFit:
    centroid: Vector3
    normal: Vector3


@dataclass(frozen=True)
class CircleFit:
    """A circle in 3-D: centre, unit normal (right-handed with point order if known), radius."""

    center: Vector3
    normal: Vector3
    radius: float
    residuals: NDArray  # (N,) distance of each point from the circle


def line_spread(points: ArrayLike) -> tuple[float, float]:
    """(spread across the best line, extent along it) of points, RMS and max."""
    p = check_points(points, 1)
    s = np.linalg.svd(p - p.mean(axis=0), compute_uv=False) / np.sqrt(len(p))
    s = np.pad(s, (0, 3 - len(s)))
    return float(np.hypot(s[1], s[2])), float(s[0])


def check_not_collinear(points: ArrayLike, what: str = "points") -> None:
    """Raise :class:`CalibrationError` if points are (nearly) on one line."""
    across, along = line_spread(points)
    if along <= 1e-12 or across <= max(1e-9, COLLINEAR_RATIO * along):
        raise CalibrationError(Note("{0} are collinear (spread {1:.3g} across a line {2:.3g} long): a circle or frame needs points off "
                                    "the line", what, across, 2 * along))


def fit_plane(points: ArrayLike) -> PlaneFit:
    """Least-squares plane through points (SVD)."""
    p = check_points(points, 3)
    c = p.mean(axis=0)
    _, _, vt = np.linalg.svd(p - c, full_matrices=False)  # U of (N, 3), not (N, N)
    return PlaneFit(c, vt[2])


def _circle_2d_kasa(xy: NDArray) -> tuple[NDArray, float]:
    A = np.column_stack([2 * xy, np.ones(len(xy))])
    b = (xy**2).sum(axis=1)
    sol, *_ = np.linalg.lstsq(A, b, rcond=None)
    center = sol[:2]
    return center, float(np.sqrt(max(sol[2] + center @ center, 0.0)))


def fit_circle(points: ArrayLike, refine: bool = True) -> CircleFit:
    """Plane (SVD) + geometric circle fit, as a plain circle fit with no joint angles.

    The normal's sign is arbitrary here; callers that know the rotation sense
    orient it (see :func:`orient_normal`).  ``refine=False`` keeps the
    algebraic (Kasa) circle, enough as a starting point.
    """
    p = check_points(points, 3)
    check_not_collinear(p, Note("touches"))
    plane = fit_plane(p)
    e1, e2 = perpendicular_basis(plane.normal)
    d = p - plane.centroid
    xy = np.column_stack([d @ e1, d @ e2])
    c2, r = _circle_2d_kasa(xy)

    def res(x: NDArray) -> NDArray:
        return np.hypot(xy[:, 0] - x[0], xy[:, 1] - x[1]) - x[2]

    if refine and len(p) > 3:
        sol = least_squares(res, [c2[0], c2[1], r], method="lm")
        c2, r = sol.x[:2], float(abs(sol.x[2]))
    center = plane.centroid + c2[0] * e1 + c2[1] * e2
    return CircleFit(center, plane.normal, r, circle_residuals(p, center, plane.normal, r))


def circle_residuals(points: ArrayLike, center: ArrayLike, normal: ArrayLike, radius: float) -> NDArray:
    """3-D distance of each point from the circle (center, normal, radius)."""
    d = np.asarray(points, dtype=np.float64) - center
    n = unit(normal)
    h = d @ n
    rho = np.linalg.norm(d - np.outer(h, n), axis=1)
    return np.hypot(h, rho - radius)


def orient_normal(center: ArrayLike, normal: ArrayLike, points: ArrayLike, angles: ArrayLike) -> Vector3:
    """Flip ``normal`` so rotation about it by increasing ``angles`` is right-handed.

    The score is ``sum over pairs with a_i < a_j of (p_i x p_j) . n``.  The cross
    product is bilinear, so it equals ``sum_j (P_j x p_j) . n`` with ``P_j`` the sum
    of the points at smaller angles: a sort and a cumulative sum, O(N log N).
    """
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3) - np.asarray(center, dtype=np.float64)
    a = np.asarray(angles, dtype=np.float64).reshape(-1)
    n = unit(normal)
    order = np.argsort(a, kind="stable")
    a_sorted, p_sorted = a[order], p[order]
    before = np.vstack([np.zeros((1, 3)), np.cumsum(p_sorted, axis=0)])  # before[k] = sum of the first k sorted points
    smaller = before[np.searchsorted(a_sorted, a_sorted, side="left")]  # sum over strictly smaller angles (ties excluded)
    score = float(np.sum(np.cross(smaller, p_sorted) @ n))
    return n if score >= 0 else -n


def circle_three_points(p1: ArrayLike, p2: ArrayLike, p3: ArrayLike) -> CircleFit:
    """The paper's construction (eq. 1 and the perpendicular bisectors of AB and BC).

    The normal is ``(B - A) x (C - B)``, as the paper's plane normal.
    """
    a, b, c = (np.asarray(p, dtype=np.float64) for p in (p1, p2, p3))
    check_not_collinear(np.array([a, b, c]), Note("the three touches"))
    n = unit(cross(b - a, c - b))
    # Centre x: on the plane, equidistant from A, B and C.
    M = np.array([b - a, c - b, n])
    rhs = np.array([(b @ b - a @ a) / 2, (c @ c - b @ b) / 2, n @ a])
    center = np.linalg.solve(M, rhs)
    pts = np.array([a, b, c])
    r = float(np.linalg.norm(b - center))
    return CircleFit(center, n, r, circle_residuals(pts, center, n, r))


@dataclass(frozen=True)
class RigidFit:
    """``p_master = R @ p_slave + t`` as ``transform`` (the slave's base in the master's)."""

    transform: Transform
    residuals: NDArray  # (N,) |T p_slave - p_master|


def fit_rigid(slave: ArrayLike, master: ArrayLike, weights: ArrayLike | None = None) -> RigidFit:
    """Weighted Kabsch/Umeyama without scale, with the reflection fix.

    Needs at least 3 non-collinear points; coplanar points are fine (the
    determinant fix picks the proper rotation).
    """
    s = check_points(slave, 3, "slave points")
    m = check_points(master, 3, "master points")
    if len(s) != len(m):
        raise CalibrationError(Note("master and slave point counts differ ({0} vs {1})", len(m), len(s)))
    check_not_collinear(s, Note("the touches"))
    check_not_collinear(m, Note("the touches"))
    w = np.ones(len(s)) if weights is None else np.asarray(weights, dtype=np.float64)
    w = w / w.sum()
    cs, cm = w @ s, w @ m
    H = (s - cs).T @ ((m - cm) * w[:, None])
    U, _, Vt = np.linalg.svd(H)
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(Vt.T @ U.T)) or 1.0])
    R: Matrix3 = Vt.T @ D @ U.T
    t = cm - R @ cs
    T = make_transform(R, t)
    return RigidFit(T, np.linalg.norm(s @ R.T + t - m, axis=1))


def paper_pair_frame(points: ArrayLike) -> Transform:
    """The paper's section II-B frame from P1..P4: origin = circle centre of P1..P3,
    Z = its normal, X toward P4 (made orthogonal to Z), Y = Z x X."""
    p = check_points(points, 4)
    circ = circle_three_points(p[0], p[1], p[2])
    x = p[3] - circ.center
    x = x - (x @ circ.normal) * circ.normal
    if np.linalg.norm(x) < 1e-9:
        raise CalibrationError(Note("P4 lies on the normal through the centre of P1..P3: X is undefined"))
    x = unit(x)
    return make_transform(np.column_stack([x, cross(circ.normal, x), circ.normal]), circ.center)


def fit_rigid_paper(slave: ArrayLike, master: ArrayLike) -> RigidFit:
    """The paper's pair method: the same frame built in both bases from P1..P4."""
    s = check_points(slave, 4, "slave points")
    m = check_points(master, 4, "master points")
    F_m = paper_pair_frame(m[:4])
    F_s = paper_pair_frame(s[:4])
    T = F_m @ np.linalg.inv(F_s)
    return RigidFit(T, np.linalg.norm(s @ T[:3, :3].T + T[:3, 3] - m, axis=1))

