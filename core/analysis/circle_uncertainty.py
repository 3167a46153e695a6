"""Linearised uncertainty of ``fit: circle`` positioners (the circle fit has no covariance of its own)."""
from __future__ import annotations

import copy

import numpy as np
from numpy.typing import NDArray

from core.calibration.positioner import (
    axis_sigma,
    calibrate_positioner,
    derived_of_fit,
    frame_jacobian,
    link_sigma,
    numeric_jacobian,
)
from core.errors import CalibrationError
from core.model.session import Positioner, Session
from core.note import Note

Array = NDArray[np.float64]


def circle_mode_uncertainty(pos: Positioner, session: Session, where: str = "positioner",
                            step: float = 1e-4) -> tuple[list[dict[str, float]], dict[str, float], list[Array]]:
    """Linearised uncertainty of a ``fit: circle`` positioner by propagating the touch errors.

    The circle fit is not a maximum-likelihood fit of the known-angle model,
    so its covariance is ``D Sigma D^T`` with ``D`` the numerical derivative of
    the whole estimator (``calibrate_positioner``) with respect to every used
    touch coordinate and ``Sigma`` the touch variances.

    Returns what :func:`core.calibration.positioner.propagate` returns: per-axis sigma
    (origin_across, origin_along, direction rad, radius), the positioner's
    (link_length, axis_angle rad) and each axis frame's 6x6 covariance (left
    perturbation in the measuring robot's base).
    """
    base, errors, _ = calibrate_positioner(pos, session, where)
    if base is None or errors:
        raise CalibrationError(errors[0].message if errors else Note("cannot be solved"), where)
    slots = [(k, i) for k in base.axis_indices for i, t in enumerate(pos.axes[k].touches)
             if t.enabled and t.is_complete() and len(t.joints) == len(pos.axes)]
    x0 = np.array([v for k, i in slots for v in pos.axes[k].touches[i].xyz], float)
    var = np.repeat([session.sigma(pos.axes[k].touches[i].alignment) ** 2 for k, i in slots], 3)
    trial = copy.deepcopy(pos)

    def derived(x: Array) -> Array:
        for n, (k, i) in enumerate(slots):
            trial.axes[k].touches[i].xyz = list(x[3 * n: 3 * n + 3])
        fit, errs, _ = calibrate_positioner(trial, session, where)
        if fit is None or errs or len(fit.axes) != len(base.axes):
            raise CalibrationError(Note("the circle fit fails near the data: no uncertainty"), where)
        return derived_of_fit(fit)

    D = numeric_jacobian(derived, x0, step)
    y = derived_of_fit(base)
    C = (D * var) @ D.T
    per_axis, frames = [], []
    for j in range(len(base.axes)):
        per_axis.append(axis_sigma(y, C, j))
        J6 = frame_jacobian(y, D, j)
        frames.append((J6 * var) @ J6.T)
    return per_axis, link_sigma(C, len(base.axes)), frames
