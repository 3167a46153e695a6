"""Validation touches (not used in the fit): measured vs predicted by the fitted model, with the expected difference."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from core.analysis.statistics import chi2_z
from core.calibration import chi2 as chi2_dist
from core.calibration.pairs import PairFit
from core.calibration.positioner import PositionerFit, batch_jacobian, feature_links
from core.calibration.track import slave_at_track_zero
from core.geometry.transforms import rotation_about_line, skew
from core.model.session import Positioner, Session
from core.note import Note

Array = NDArray[np.float64]


@dataclass(frozen=True)
class CheckResult:
    """A validation touch not used in the fit: measured vs predicted by the fitted model."""

    where: str
    label: str
    measured: tuple[float, float, float]
    predicted: tuple[float, float, float] | None
    distance: float | None  # |measured - predicted|
    predicted_sigma: float | None  # RMS (sqrt trace) of the expected difference
    normalised: float | None  # Gaussian-equivalent |z| of the 3-D chi-square
    p: float | None
    reference: str | None = None  # label of the check touch the prediction starts from (new features)
    error: str | None = None

    def to_dict(self) -> dict[str, Any]:
        return {"where": self.where, "label": self.label, "measured": list(self.measured),
                "predicted": None if self.predicted is None else list(self.predicted), "distance": self.distance,
                "predicted_sigma": self.predicted_sigma, "normalised": self.normalised, "p": self.p,
                "reference": self.reference, "error": self.error}


def feature_predictor(fit: PositionerFit, feature: str | None, ref: tuple[Array, Array] | None, joints_rad: Array):
    """A function of parameter rows (B, P) -> predicted points (B, 3) of a check touch at ``joints_rad``."""
    model = fit.model
    n_axes = len(joints_rad)
    if feature is not None and model is not None:
        links = feature_links(list(model.obs), n_axes)
        link = links.get(feature, fit.axis_indices[-1])
        f_index = model.feature_names.index(feature)

        def fun(X: Array) -> Array:
            C, U, F = model.unpack_batch(X)
            out = []
            for b in range(len(X)):
                T = np.eye(4)
                for j, k in enumerate(fit.axis_indices):
                    if k <= link:
                        T = T @ rotation_about_line(C[b, j], U[b, j], joints_rad[k])
                out.append((T @ np.append(F[b, f_index], 1.0))[:3])
            return np.array(out)
        return fun
    assert ref is not None
    p_ref, q_ref = ref

    def fun_rel(X: Array) -> Array:
        C, U, _ = model.unpack_batch(X)
        out = []
        for b in range(len(X)):
            T = np.eye(4)
            T0 = np.eye(4)
            for j, k in enumerate(fit.axis_indices):
                T = T @ rotation_about_line(C[b, j], U[b, j], joints_rad[k])
                T0 = T0 @ rotation_about_line(C[b, j], U[b, j], q_ref[k])
            out.append((T @ np.linalg.solve(T0, np.append(p_ref, 1.0)))[:3])
        return np.array(out)
    return fun_rel


def _check_stats(e: Array, C: Array) -> tuple[float, float, float]:
    """(sqrt trace C, |z|, p) of a 3-D difference ``e`` with covariance ``C``."""
    stat = float(e @ np.linalg.solve(C, e))
    p = float(chi2_dist.sf(stat, 3))
    return float(np.sqrt(np.trace(C))), chi2_z(stat, 3), p


def positioner_checks(pos: Positioner, p_index: int, fit: PositionerFit, session: Session) -> list[CheckResult]:
    """Predicted vs measured for each positioner check touch.

    A check of a fitted feature is predicted from that feature's fitted home
    position; a check of another feature is predicted from the first check
    touch of that feature (its reference), moved by the fitted axes to the
    other joint values (the feature is assumed fixed to the last link).
    """
    to_rad = np.array(pos.joint_factors(session.units))  # rad; length unit for linear axes
    out: list[CheckResult] = []
    refs: dict[str, tuple[Array, Array, str, float]] = {}
    known = fit.features
    for c, t in enumerate(pos.checks):
        where = f"positioners[{p_index}].checks[{c}]"
        label = t.label or f"check {c + 1}"
        if not (t.enabled and t.is_complete() and len(t.joints) == len(pos.axes)):
            continue
        q = np.asarray(t.joints, float) * to_rad
        meas = np.asarray(t.xyz, float)
        sig = session.sigma(t.alignment)
        missing = [k for k in range(len(q)) if k not in fit.axis_indices and abs(q[k]) > 1e-12]
        if missing:
            out.append(CheckResult(where, label, tuple(meas.tolist()), None, None, None, None, None,  # type: ignore[arg-type]
                                   error=Note("axis '{0}' is not solved", pos.axes[missing[0]].name)))
            continue
        feat = t.feature
        if feat is not None and feat in known:
            ref_label, noise = None, sig**2
            if fit.model is None:
                pred = _fk_point(fit, known[feat], q, feat)
                out.append(CheckResult(where, label, tuple(meas.tolist()), tuple(pred.tolist()), float(np.linalg.norm(meas - pred)),  # type: ignore[arg-type]
                                       None, None, None))
                continue
            fun = feature_predictor(fit, feat, None, q)
        else:
            key = feat or "(check feature)"
            if key not in refs:
                refs[key] = (meas, q, label, sig)
                continue
            p_ref, q_ref, ref_label, s_ref = refs[key]
            noise = sig**2 + s_ref**2
            if fit.model is None:
                T = fit.forward_kinematics(q, np.eye(4)) @ np.linalg.inv(fit.forward_kinematics(q_ref, np.eye(4)))
                pred = (T @ np.append(p_ref, 1.0))[:3]
                out.append(CheckResult(where, label, tuple(meas.tolist()), tuple(pred.tolist()), float(np.linalg.norm(meas - pred)),  # type: ignore[arg-type]
                                       None, None, None, ref_label))
                continue
            fun = feature_predictor(fit, None, (p_ref, q_ref), q)
        x = fit.param_vector
        pred = fun(x[None])[0]
        D = batch_jacobian(fun, x)
        C = D @ fit.covariance @ D.T + noise * np.eye(3)
        e = meas - pred
        s, z, p = _check_stats(e, C)
        out.append(CheckResult(where, label, tuple(meas.tolist()), tuple(pred.tolist()), float(np.linalg.norm(e)), s, z, p, ref_label))  # type: ignore[arg-type]
    return out


def _fk_point(fit: PositionerFit, home: Array, q: Array, feature: str) -> Array:
    T = np.eye(4)
    links = {a.feature: k for a, k in zip(fit.axes, fit.axis_indices)}
    link = links.get(feature, fit.axis_indices[-1])
    for line, k in zip(fit.lines, fit.axis_indices):
        if k <= link:
            T = T @ rotation_about_line(line.point, line.direction, q[k])
    return (T @ np.append(home, 1.0))[:3]


def pair_checks(pair: Any, fit: PairFit, session: Session) -> list[CheckResult]:
    """Predicted (``T @ slave``) vs measured master coordinates of each pair check."""
    out = []
    for c, t in enumerate(pair.checks):
        if not (t.enabled and t.is_complete()):
            continue
        where = f"pairs[{fit.index}].checks[{c}]"
        s = slave_at_track_zero(fit, np.asarray(t.slave, float), t.track)  # a check on a track: at its track value
        m = np.asarray(t.master, float)
        pred = fit.transform[:3, :3] @ s + fit.transform[:3, 3]
        J = np.hstack([-skew(pred), np.eye(3)])
        C = J @ fit.covariance @ J.T + 2 * session.sigma(t.alignment) ** 2 * np.eye(3)
        e = m - pred
        sg, z, p = _check_stats(e, C)
        out.append(CheckResult(where, t.label or f"check {c + 1}", tuple(m.tolist()), tuple(pred.tolist()), float(np.linalg.norm(e)), sg, z, p))  # type: ignore[arg-type]
    return out
