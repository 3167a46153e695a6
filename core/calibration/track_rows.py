"""The equations of a track's fits, solved, and the robust leave-one-out that keeps one mistyped touch from dragging them.

* A track's own touches of one fixed point: the line ``x_i = P - t_i d``
  (:func:`line_fit`, weighted linear least squares; :func:`robust_line`).
* A pair whose slave rides the track, with the track's own touches:
  ``m_k = R0 (s_k + t_k d) + p0`` and ``x_i = P - t_i d``
  (:class:`TrackedPairRows`: residuals and Jacobian, Gauss-Newton, robust).

Both robust fits act only when the least-squares fit fails its chi-square
test: then the fit without the one touch whose removal leaves the rest
consistent is taken (:func:`one_left_out`), as the minimal-subset start does
for positioners and rigid pairs (:mod:`core.calibration.robust_start`).
:mod:`core.calibration.track` builds the fits' results from them.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.spatial.transform import Rotation

from core.calibration.robust_start import bounded_loss, inconsistent, kept_consistent
from core.errors import CalibrationError
from core.geometry.fitting import fit_rigid
from core.geometry.transforms import Transform, Vector3, make_transform, skew_many

__all__ = ["TrackedPairRows", "line_fit", "one_left_out", "residuals_jacobian", "robust_line", "touch_e2"]


def line_fit(q: NDArray[np.float64], x: NDArray[np.float64], w: NDArray[np.float64]) -> tuple[Vector3, Vector3]:
    """(P, d) of the weighted least-squares line ``x_i = P - q_i d``."""
    A = np.column_stack([np.ones(len(q)), -q]) * w[:, None]
    coef, *_ = np.linalg.lstsq(A, x * w[:, None], rcond=None)
    return coef[0], coef[1]


def robust_line(q: NDArray[np.float64], x: NDArray[np.float64], w: NDArray[np.float64], named: int | None = None
                ) -> tuple[Vector3, Vector3, NDArray[np.bool_]]:
    """(P, d, kept touches) of a track's line: the least-squares line of all touches when it is consistent; else
    that of all but the one :func:`one_left_out` finds (one refit per touch, as :meth:`TrackedPairRows.robust` for a
    tracked pair), or all but touch ``named`` (the one the diagnostics name) when the rest still fix the line."""
    n = len(q)

    def e2(P: Vector3, d: Vector3) -> NDArray[np.float64]:
        return np.sum(((x - (P - q[:, None] * d)) * w[:, None]) ** 2, axis=1)

    def without(j: int) -> tuple[tuple[Vector3, Vector3], NDArray[np.float64]] | None:
        k = np.arange(n) != j
        if np.ptp(q[k]) < 1e-9:
            return None
        line = line_fit(q[k], x[k], w[k])
        return line, e2(*line)

    full = line_fit(q, x, w)
    found = one_left_out(e2(*full), 3 * n - 6, without, named) if n >= 4 else None
    if found is None:
        return full[0], full[1], np.ones(n, bool)
    j, (P, d) = found
    return P, d, np.arange(n) != j


def one_left_out(e2: NDArray[np.float64], dof: int, refit: Callable[[int], tuple[Any, NDArray[np.float64]] | None],
                 named: int | None = None) -> tuple[int, Any] | None:
    """The one touch that explains an inconsistent fit: ``(j, refit's solution)``, or None.

    ``named``: a touch the diagnostics name (:func:`core.solve.follow_diagnostics`): it is the one whenever the
    rest still determine the fit.

    ``e2`` is every touch's squared normalised error in the fit of all, ``dof``
    its degrees of freedom; ``refit(j)`` fits without touch ``j``: (solution,
    every touch's squared normalised error under it), or None when the rest do
    not determine it.  Of the refits whose kept touches are consistent
    (:func:`~core.calibration.robust_start.kept_consistent`), the one
    with the lowest bounded loss over all touches
    (:func:`core.calibration.robust_start.bounded_loss`) is taken when it beats
    the full fit's; a consistent fit gives None.
    """
    if named is not None and (got := refit(named)) is not None:
        return named, got[0]
    if not inconsistent(float(e2.sum()), dof):
        return None
    best, best_loss = None, bounded_loss(e2)
    for j in range(len(e2)):
        got = refit(j)
        if got is None:
            continue
        loss = bounded_loss(got[1])
        kept = float(got[1].sum() - got[1][j])
        if loss < best_loss and kept_consistent(kept, dof - 3, float(e2.sum()) - kept):
            best, best_loss = (j, got[0]), loss
    return best


@dataclass(frozen=True)
class TrackedPairRows:
    """The readings of a tracked pair's fit: pair touches ``m``, ``s`` at track values ``tq`` (weights ``ws``), and
    the track's own touches ``xk`` at ``tk`` (weights ``wk``; in the fit when ``has_point``)."""

    m: NDArray[np.float64]
    s: NDArray[np.float64]
    tq: NDArray[np.float64]
    ws: NDArray[np.float64]
    tk: NDArray[np.float64]
    xk: NDArray[np.float64]
    wk: NDArray[np.float64]
    has_point: bool

    def without(self, j: int) -> TrackedPairRows:
        """These rows without touch ``j`` (pair touches first, then track touches)."""
        n = len(self.m)
        if j < n:
            k = np.arange(n) != j
            return TrackedPairRows(self.m[k], self.s[k], self.tq[k], self.ws[k], self.tk, self.xk, self.wk, self.has_point)
        k = np.arange(len(self.tk)) != j - n
        return TrackedPairRows(self.m, self.s, self.tq, self.ws, self.tk[k], self.xk[k], self.wk[k], self.has_point)

    def residuals(self, T: Transform, d: Vector3, P: Vector3) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        return residuals_jacobian(T, d, P, self.m, self.s, self.tq, self.ws, self.tk, self.xk, self.wk, self.has_point)

    def solve(self) -> tuple[Transform, Vector3, Vector3]:
        """The maximum-likelihood (T, d, P): Gauss-Newton from the travel of the track touches (or 0) and a rigid fit
        of the slave points moved by it.  Raises CalibrationError when the rigid start cannot be made."""
        P, d = line_fit(self.tk, self.xk, self.wk) if self.has_point else (np.zeros(3), np.zeros(3))
        T = fit_rigid(self.s + self.tq[:, None] * d, self.m, weights=self.ws**2).transform
        for _ in range(50):
            r, J = self.residuals(T, d, P)
            step, *_ = np.linalg.lstsq(J, -r, rcond=None)
            T = make_transform(Rotation.from_rotvec(step[:3]).as_matrix(), step[3:6]) @ T
            d = d + step[6:9]
            if self.has_point:
                P = P + step[9:12]
            if np.max(np.abs(step)) < 1e-12:
                break
        return T, d, P

    def robust(self, T: Transform, d: Vector3, P: Vector3, dof: int, named: int | None = None
               ) -> tuple[Transform, Vector3, Vector3, NDArray[np.bool_]]:
        """(T, d, P, kept touches): the fit ``(T, d, P)`` and every touch when it is consistent; else the fit
        without the one touch :func:`one_left_out` finds (pair touches first, then track touches), or without
        touch ``named`` (the one the diagnostics name) when the rest still determine the fit.

        One touch at most (a mistyped one among a pair's 4-12 and a track's 3-6): with two gross errors the
        fit is kept and the diagnostics say "several bad touches".  The cost is one refit per touch.
        """
        n = len(self.m) + (len(self.tk) if self.has_point else 0)

        def without(j: int) -> tuple[tuple[Transform, Vector3, Vector3], NDArray[np.float64]] | None:
            sub = self.without(j)
            if len(sub.m) < 3 or (len(sub.tk) < 2 or np.ptp(sub.tk) < 1e-9 if self.has_point else np.ptp(sub.tq) < 1e-9):
                return None  # the travel would not be determined
            try:
                sol = sub.solve()
            except CalibrationError:
                return None
            return sol, touch_e2(self.residuals(*sol)[0])

        found = one_left_out(touch_e2(self.residuals(T, d, P)[0]), dof, without, named) if n >= 5 else None
        if found is None:
            return T, d, P, np.ones(n, bool)
        j, (T, d, P) = found
        return T, d, P, np.arange(n) != j


def touch_e2(r: NDArray[np.float64]) -> NDArray[np.float64]:
    """Each touch's squared normalised error from whitened residuals (3 rows per touch)."""
    return np.sum(r.reshape(-1, 3) ** 2, axis=1)


def residuals_jacobian(T, d, P, m, s, tq, ws, tk, xk, wk, has_point):
    """Weighted residuals and Jacobian in (omega, v, d[, P]) at the current estimate.

    Pair rows: ``y = T (s + t d)``, a left perturbation moves it by
    ``omega x y + v`` (``dy/domega = -[y]x``), ``dy/dd = t R``.
    Track rows: ``P - t d``.
    """
    R = T[:3, :3]
    n = len(m)
    y = (s + tq[:, None] * d) @ R.T + T[:3, 3]
    npar = 12 if has_point else 9
    Jp = np.zeros((n, 3, npar))
    Jp[:, :, :3] = -skew_many(y)
    Jp[:, :, 3:6] = np.eye(3)
    Jp[:, :, 6:9] = tq[:, None, None] * R
    rows = [((y - m) * ws[:, None]).ravel()]
    jac = [(Jp * ws[:, None, None]).reshape(-1, npar)]
    if has_point:
        k = len(tk)
        Jk = np.zeros((k, 3, npar))
        Jk[:, :, 6:9] = -tk[:, None, None] * np.eye(3)
        Jk[:, :, 9:12] = np.eye(3)
        rows.append(((P - tk[:, None] * d - xk) * wk[:, None]).ravel())
        jac.append((Jk * wk[:, None, None]).reshape(-1, npar))
    return np.concatenate(rows), np.vstack(jac)
