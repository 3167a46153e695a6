"""Dual-robot calibration (paper section II-B): the slave's base in the master's base.

Both robots touch the same physical points; ``transform`` maps slave
coordinates to master coordinates (``p_master = T_slave_in_master @ p_slave``),
i.e. it is the paper's :math:`T_{B0}^{A0}` (eq. 11).

Uncertainty is a 6x6 covariance of a left perturbation ``xi = (omega, v)``
(``T_true = exp(xi) @ T``, in the master's base): a point ``x`` moves by
``omega x x + v``.
"""
from __future__ import annotations

from collections.abc import Collection
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from core.calibration.positioner_uncertainty import numeric_jacobian
from core.calibration.residuals import ResidualSummary
from core.calibration.robust_start import rigid_without, robust_rigid
from core.errors import CalibrationError, Problem
from core.geometry.covariance import point_sigma, rotation_sigma, xi_of
from core.geometry.fitting import RigidFit, fit_rigid, fit_rigid_paper
from core.geometry.transforms import Transform, Vector3, skew
from core.note import Note


@dataclass(frozen=True)
class PairFit(ResidualSummary):
    master: str
    slave: str
    method: str
    transform: Transform  # slave base in master base
    residuals: tuple[float | None, ...]  # per touch, file order; None = not used
    centroid: Vector3  # of the used master points
    covariance: NDArray[np.float64]  # 6x6, left perturbation (omega, v) in master's base
    chi2: float
    dof: int
    sigma: dict[str, float] = field(default_factory=dict)  # rotation (rad), translation (at centroid)
    index: int = 0  # position in session.pairs
    slave_track: NDArray[np.float64] | None = None  # slave on a track: travel per track unit in its base at track zero
    track_point: NDArray[np.float64] | None = None  # the fixed point its track's own touches read (slave's base at zero)
    left_out: tuple[str, ...] = ()  # session paths of the touches its robust fit left out (their residuals still reported)

    def point_sigma(self, point: NDArray[np.float64]) -> float:
        """RMS error (1-sigma, sqrt of trace) of a slave point mapped into the master base at ``point``."""
        return point_sigma(self.covariance, point)


def rigid_covariance(slave: NDArray[np.float64], T: Transform, sigma2: NDArray[np.float64]) -> NDArray[np.float64]:
    """Linearised ML covariance of a least-squares rigid fit (per-point isotropic variances ``sigma2``)."""
    x = slave @ T[:3, :3].T + T[:3, 3]
    w = 1.0 / np.sqrt(sigma2)
    J = np.zeros((len(x), 3, 6))
    J[:, :, :3] = -np.array([skew(p) for p in x])
    J[:, :, 3:] = np.eye(3)
    J = (J * w[:, None, None]).reshape(-1, 6)
    return np.linalg.pinv(J.T @ J)


def _xi_between(T: Transform, T0: Transform) -> NDArray[np.float64]:
    """The left perturbation taking T0 to T (first order)."""
    return xi_of(T @ np.linalg.inv(T0))


def paper_covariance(slave: NDArray[np.float64], master: NDArray[np.float64], T: Transform,
                     s_sigma: NDArray[np.float64], m_sigma: NDArray[np.float64]) -> NDArray[np.float64]:
    """Covariance of the paper's construction by linear propagation of the touch errors."""
    n = len(slave)
    x0 = np.concatenate([slave.ravel(), master.ravel()])

    def est(x: NDArray[np.float64]) -> NDArray[np.float64]:
        s, m = x[: 3 * n].reshape(n, 3), x[3 * n:].reshape(n, 3)
        return _xi_between(fit_rigid_paper(s, m).transform, T)

    D = numeric_jacobian(est, x0, step=1e-6)
    var = np.concatenate([np.repeat(s_sigma**2, 3), np.repeat(m_sigma**2, 3)])
    return (D * var) @ D.T


def usable_touches(pair: Any, where: str) -> tuple[list[int], list[Problem]]:
    """Indices of the pair's enabled, complete touches, and a warning for each incomplete one."""
    used: list[int] = []
    warnings: list[Problem] = []
    for i, t in enumerate(pair.touches):
        if not t.enabled:
            continue
        if not t.is_complete():
            warnings.append(Problem(f"{where}.touches[{i}]", Note("touch is incomplete and was left out of the fit"), "incomplete_touch"))
            continue
        used.append(i)
    return used, warnings


def _named_left_out(slave: NDArray[np.float64], master: NDArray[np.float64], sigma2: NDArray[np.float64],
                    named: list[bool]) -> tuple[RigidFit, NDArray[np.bool_]] | None:
    """(fit, keep) without the points ``named``, or None when none is named or the rest cannot fix a frame."""
    keep = ~np.array(named, bool)
    if keep.all() or keep.sum() < 3:
        return None
    try:
        return rigid_without(slave, master, sigma2, keep), keep
    except CalibrationError:
        return None


def calibrate_pair(pair, session, where: str, index: int = 0, leave_out: Collection[str] = ()
                   ) -> tuple[PairFit | None, list[Problem], list[Problem]]:
    """Fit one robot pair; returns (fit or None, errors, warnings).

    The ``least_squares`` fit leaves out the touches of ``leave_out`` (session paths: those the diagnostics name,
    :func:`core.solve.follow_diagnostics`) when at least 3 others fix the frame; else its robust start
    (:func:`core.calibration.robust_start.robust_rigid`) chooses."""
    errors: list[Problem] = []
    warnings: list[Problem] = []
    used, skipped = usable_touches(pair, where)
    warnings += skipped
    need = 4 if pair.method == "paper" else 3
    if len(used) < need:
        what = Note("the paper's method needs P1..P4") if pair.method == "paper" else Note("a rigid transform needs 3 non-collinear points")
        errors.append(Problem(where, Note("pair {0}-{1} needs at least {2} enabled touches, got {3} ({4})", pair.master, pair.slave, need, len(used), what)))
        return None, errors, warnings
    m = np.array([pair.touches[i].master for i in used], dtype=float)
    s = np.array([pair.touches[i].slave for i in used], dtype=float)
    # each touch is read on both pendants: FLE^2 = sigma_master^2 + sigma_slave^2
    sig = np.array([session.sigma(pair.touches[i].alignment) for i in used])
    sigma2 = 2 * sig**2
    labels = [pair.touches[i].label or f"touch {i + 1}" for i in used]
    left_out: tuple[str, ...] = ()
    try:
        if pair.method == "paper":
            fit = fit_rigid_paper(s, m)
            cov = paper_covariance(s, m, fit.transform, sig, sig)
            if len(used) > 4:
                warnings.append(Problem(where, Note("the paper's method uses only the first 4 touches ({0}); least_squares would use all {1}", ', '.join(labels[:4]), len(used)), "paper_uses_four"))
        else:
            named = _named_left_out(s, m, sigma2, [f"{where}.touches[{i}]" in leave_out for i in used]) if leave_out else None
            # else the robust start: one gross error must not drag the frame
            fit, keep = named or robust_rigid(s, m, sigma2, fit_rigid(s, m, weights=1.0 / sigma2))
            left_out = tuple(f"{where}.touches[{i}]" for i, k in zip(used, keep) if not k)
            cov = rigid_covariance(s[keep], fit.transform, sigma2[keep])
    except CalibrationError as exc:
        msg = exc.message.replace("the touches", f"touches {labels[0]}..{labels[-1]}").replace("the three touches", f"touches {', '.join(labels[:3])}")
        errors.append(Problem(where, msg))
        return None, errors, warnings
    res = dict(zip(used, fit.residuals.tolist()))
    centroid = m.mean(axis=0)
    chi2 = float(np.sum(fit.residuals**2 / sigma2))
    sigma = {"rotation": rotation_sigma(cov), "translation": point_sigma(cov, centroid)}
    return PairFit(pair.master, pair.slave, pair.method, fit.transform,
                   tuple(res.get(i) for i in range(len(pair.touches))), centroid, cov, chi2, 3 * len(used) - 6, sigma, index,
                   left_out=left_out), errors, warnings
