"""Statistics of weighted least-squares fits of touches: normalised residuals, data snooping, chi-square tests.

* :func:`touch_statistics`: per touch, the statistic ``r_i^T (I - H_ii)^+ r_i``
  (``H`` the hat matrix of the weighted fit), chi-square with ``rank(I - H_ii)``
  degrees of freedom, and the one-step leave-one-out change of the parameters;
* :func:`snoop`: iterative data snooping (flag the worst touch, refit, test again);
* :func:`consistency`: the chi-square test of a fit against the session's ``touch_sigma``.

Values are in the session's units.  No Qt here.
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.special import ndtri, ndtri_exp

from core.calibration import chi2 as chi2_dist
from core.calibration.positioner import PositionerFit, collect_observations
from core.geometry.transforms import angle_between, cross, rotation_angle
from core.model.session import Positioner, Session
from core.note import Note

Array = NDArray[np.float64]


#: A touch is an outlier when its normalised residual exceeds this many sigma (two-sided Gaussian equivalent).
OUTLIER_SIGMA = 3.0
#: Minimum redundancy (degrees of freedom) for a residual-based sigma.
MIN_DOF = 3


#: Chi-square test: p below this (either tail) is reported as inconsistent.
P_INCONSISTENT = 0.01


@dataclass(frozen=True)
class TouchDiagnostic:
    """One used touch: residual, normalised residual, outlier flag and leave-one-out change."""

    where: str  # session path, e.g. positioners[0].axes[1].touches[2]
    label: str
    residual: float  # |predicted - measured| (length unit)
    normalised: float | None  # Gaussian-equivalent |z| of the chi-square statistic; None if not testable
    chi2: float | None
    dof: int  # rank of the touch's residual covariance (3 = fully testable)
    p: float | None
    outlier: bool  # found by iterative data snooping (see :func:`snoop`)
    loo: dict[str, Any] | None = None  # change of the results when this touch is left out
    loo_error: str | None = None  # why the fit without it cannot be solved
    approximate: bool = False  # True when the normalisation assumes equal leverage (circle fits)
    suspect: bool = False  # beyond OUTLIER_SIGMA in the fit without the outliers, yet not an outlier
    normalised_clean: float | None = None  # normalised residual in the fit without the flagged outliers

    candidate: bool = False  # one of several touches that could each explain an inconsistent fit (deletion diagnostics)

    @property
    def unchecked(self) -> bool:
        """Nothing else checks this touch (leverage 1: the fit follows it exactly), so it cannot be tested."""
        return self.dof == 0

    @property
    def flag(self) -> str:
        """'outlier', 'one of' (several candidates), 'suspect', 'unchecked' or ''."""
        return ("outlier" if self.outlier else "one of" if self.candidate else "suspect" if self.suspect
                else "unchecked" if self.unchecked else "")

    def to_dict(self) -> dict[str, Any]:
        return {"where": self.where, "label": self.label, "residual": self.residual, "normalised": self.normalised,
                "chi2": self.chi2, "dof": self.dof, "p": self.p, "outlier": self.outlier, "suspect": self.suspect,
                "normalised_clean": self.normalised_clean, "loo": self.loo, "loo_error": self.loo_error,
                "approximate": self.approximate, "candidate": self.candidate, "unchecked": self.unchecked}


@dataclass(frozen=True)
class Consistency:
    """Chi-square test of one fit's residuals against the session's touch sigma."""

    where: str
    name: str
    chi2: float
    dof: int
    p_upper: float | None  # P(chi2 >= observed): small = residuals larger than touch_sigma predicts
    p_lower: float | None  # P(chi2 <= observed): small = residuals smaller (touch_sigma pessimistic)
    touch_sigma: float  # RMS touch sigma of the used touches (length unit)
    residual_sigma: float | None  # touch sigma implied by the residuals (None: too few redundant touches)
    verdict: str  # consistent | residuals too large | residuals too small | too few redundant touches
    sigma: dict[str, Any] = field(default_factory=dict)  # linear sigma from touch_sigma
    sigma_residual: dict[str, Any] = field(default_factory=dict)  # the same scaled by the residuals

    def to_dict(self) -> dict[str, Any]:
        return {"where": self.where, "name": self.name, "chi2": self.chi2, "dof": self.dof, "p_upper": self.p_upper,
                "p_lower": self.p_lower, "touch_sigma": self.touch_sigma, "residual_sigma": self.residual_sigma,
                "verdict": self.verdict, "sigma": self.sigma, "sigma_residual": self.sigma_residual}


def gaussian_z(p: float) -> float:
    """The two-sided Gaussian |z| with tail probability ``p`` (``p = 0.0027`` -> 3); inf for ``p = 0``."""
    if p <= 0:
        return math.inf
    return float(-ndtri(min(p, 1.0) / 2))


def chi2_z(stat: float, dof: int) -> float:
    """The two-sided Gaussian |z| of a chi-square statistic ``stat`` with ``dof`` degrees of freedom.

    Computed from the log tail probability so that gross errors stay finite
    (a touch 80 mm off at sigma 0.1 mm is not "inf sigma"); where even the log
    tail underflows, the Wilson-Hilferty cube-root approximation (exact to a
    few per cent there) is used.
    """
    p = float(chi2_dist.sf(stat, dof))
    if p > 1e-300:
        return gaussian_z(p)
    logp = float(chi2_dist.logsf(stat, dof))
    if math.isfinite(logp):
        return float(max(-ndtri_exp(min(logp, 0.0) - math.log(2.0)), 0.0))
    h = 2.0 / (9.0 * dof)
    return float(((stat / dof) ** (1.0 / 3.0) - (1.0 - h)) / math.sqrt(h))


def chi2_z_many(stats: Sequence[float | None], dofs: Sequence[int]) -> list[float | None]:
    """:func:`chi2_z` of each (statistic, dof); None where the statistic is None or dof < 1.

    The tail probabilities and their Gaussian |z| in one call each of the same functions,
    so equal to :func:`chi2_z` one at a time, bit for bit (its far-tail branches, one at a time).
    """
    out: list[float | None] = [None] * len(stats)
    idx = [i for i, (x, d) in enumerate(zip(stats, dofs)) if x is not None and d >= 1]
    if not idx:
        return out
    p = np.array(chi2_dist.sf_many([stats[i] for i in idx], [dofs[i] for i in idx]))  # type: ignore[misc]
    z = (-ndtri(np.minimum(p, 1.0) / 2)).tolist()
    for i, pi, zi in zip(idx, p.tolist(), z):
        out[i] = zi if pi > 1e-300 else chi2_z(stats[i], dofs[i])  # type: ignore[arg-type]
    return out


def touch_statistics(J: Array, r: Array, cov: Array | None = None) -> list[tuple[float | None, int, float | None, Array, Array]]:
    """Per touch (3 rows each) of a weighted least-squares fit: (chi2, rank, p, S^+ r_i, J_i).

    ``J`` (3n, P) and ``r`` (3n,) are the weighted Jacobian and residuals
    (unit variance).  The statistic is ``r_i^T (I - H_ii)^+ r_i``: with the
    touch's own influence removed it is chi-square with ``rank(I - H_ii)``
    degrees of freedom; equal to the squared prediction error of the touch
    from a fit without it, divided by its variance.
    """
    if cov is None:
        cov = np.linalg.pinv(J.T @ J, rcond=1e-12)
    n = len(r) // 3
    Jb = J[: 3 * n].reshape(n, 3, -1)
    S = np.eye(3) - (Jb @ cov) @ Jb.transpose(0, 2, 1)  # the 3 x 3 blocks of I - H on the diagonal: O(n), no n x n matrix
    ev, V = np.linalg.eigh((S + S.transpose(0, 2, 1)) / 2)
    keep = ev > 1e-8
    inv = np.divide(1.0, ev, out=np.zeros_like(ev), where=keep)
    rb = r[: 3 * n].reshape(n, 3)
    Sr = np.einsum("nij,nj,nkj,nk->ni", V, inv, V, rb)  # S^+ r_i = V diag(1/ev) V^T r_i over the kept eigenvalues
    stats = np.einsum("ni,ni->n", rb, Sr).tolist()
    ranks = keep.sum(axis=1).tolist()
    p = chi2_dist.sf_many(stats, ranks)  # every touch's tail probability in one call (rank 0 ones unused)
    out: list[tuple[float | None, int, float | None, Array, Array]] = []
    for i in range(n):
        if ranks[i] == 0:
            out.append((None, 0, None, np.zeros(3), Jb[i]))
            continue
        out.append((stats[i], ranks[i], p[i], Sr[i], Jb[i]))
    return out


def frame_change(T_new: Array, T_old: Array) -> tuple[float, float]:
    """(origin displacement, rotation angle rad) between two frames."""
    return float(np.linalg.norm(T_new[:3, 3] - T_old[:3, 3])), rotation_angle(T_new[:3, :3] @ T_old[:3, :3].T)


def axis_changes(new_axes: Sequence[tuple[str, Array, Array]], fit: PositionerFit, ang: float) -> tuple[dict[str, Any], float, float]:
    """Per-axis change (origin across / along, direction) between refitted axes and ``fit``'s."""
    out: dict[str, Any] = {}
    shift = rot = 0.0
    by_name = {a.name: a for a in fit.axes}
    for name, o, u in new_axes:
        a = by_name.get(name)
        if a is None:
            continue
        d = o - a.origin
        along = float(d @ a.direction)
        across = float(np.linalg.norm(d - along * a.direction))
        dirc = angle_between(u, a.direction)
        out[name] = {"origin_across": across, "origin_along": along, "direction": dirc * ang}
        shift, rot = max(shift, across), max(rot, dirc)
    return out, shift, rot


def axis_changes_batch(origins: Array, directions: Array, fit: PositionerFit, ang: float) -> list[tuple[dict[str, Any], float, float]]:
    """:func:`axis_changes` of many refits at once: ``origins`` and ``directions`` (N, axes, 3), in ``fit.axes`` order.

    Equal to N calls of :func:`axis_changes` (to rounding, ~1e-16 relative).
    """
    P, U = np.asarray(origins, float), np.asarray(directions, float)
    a_o = np.array([a.origin for a in fit.axes], float)
    a_u = np.array([a.direction for a in fit.axes], float)
    d = P - a_o
    along = np.einsum("nji,ji->nj", d, a_u)
    across = np.linalg.norm(d - along[..., None] * a_u, axis=-1)
    u = U / np.linalg.norm(U, axis=-1, keepdims=True)
    v = a_u / np.linalg.norm(a_u, axis=-1, keepdims=True)
    dirc = np.arctan2(np.linalg.norm(cross(u, v), axis=-1), np.einsum("nji,ji->nj", u, v))
    names = [a.name for a in fit.axes]
    out = []
    for acr, alo, dr in zip(across.tolist(), along.tolist(), dirc.tolist()):
        axes = {n: {"origin_across": c, "origin_along": g, "direction": r * ang} for n, c, g, r in zip(names, acr, alo, dr)}
        out.append((axes, max([0.0, *acr]), max([0.0, *dr])))
    return out


def rms_sigma(sigmas: Sequence[float]) -> float:
    """The RMS of touch sigmas (NaN for none)."""
    return float(np.sqrt(np.mean(np.square(sigmas)))) if len(sigmas) else float("nan")


@dataclass(frozen=True)
class TouchStat:
    """Normalised residual of one used touch in one fit."""

    key: tuple[int, int]  # (axis block, touch index); (0, touch index) for pairs
    where: str
    label: str
    residual: float
    chi2: float | None
    dof: int
    p: float | None
    step: Array | None  # one-step leave-one-out change of the parameters (linear), if available
    approximate: bool = False

    @property
    def z(self) -> float | None:
        return None if self.chi2 is None or self.dof < 1 else chi2_z(self.chi2, self.dof)


def snoop(stats: list[TouchStat], chi2: float, dof: int, refit: Any, limit: int = 5) -> tuple[list[tuple[int, int]], list[TouchStat]]:
    """Iterative data snooping: while the fit fails its chi-square test, flag the touch with the largest
    normalised residual (if beyond OUTLIER_SIGMA) and refit without it.

    One gross error inflates the residuals of every touch of its block (the fit
    bends toward it); removing the worst touch first and testing again keeps
    the clean touches unflagged.  ``refit(keys)`` returns ``(stats, chi2, dof)``
    of the fit without ``keys``, or None if it cannot be solved.

    Returns the flagged keys (in order) and the statistics of the final fit.
    """
    flagged: list[tuple[int, int]] = []
    while len(flagged) < limit and dof >= 1 and chi2_dist.sf(chi2, dof) < P_INCONSISTENT:
        cand = [st for st in stats if st.z is not None and st.key not in flagged]
        if not cand:
            break
        worst = max(cand, key=lambda st: st.z)
        if worst.z <= OUTLIER_SIGMA:
            break
        res = refit(flagged + [worst.key])
        flagged.append(worst.key)
        if res is None:
            break
        stats, chi2, dof = res
    return flagged, stats


def touch_diagnostics(stats: list[TouchStat], flagged: list[tuple[int, int]], clean: list[TouchStat], loo: dict[tuple[int, int], tuple[dict | None, str | None]]) -> list[TouchDiagnostic]:
    zs = chi2_z_many([st.chi2 for st in stats], [st.dof for st in stats])  # each TouchStat.z, in one batch
    clean_z = dict(zip([st.key for st in clean], zs if clean is stats else chi2_z_many([st.chi2 for st in clean], [st.dof for st in clean])))
    out = []
    for st, z in zip(stats, zs):
        zc = clean_z.get(st.key)
        outlier = st.key in flagged
        ld, le = loo.get(st.key, (None, None))
        out.append(TouchDiagnostic(st.where, st.label, st.residual, z, st.chi2, st.dof, st.p, outlier, ld, le, st.approximate,
                                   bool(not outlier and zc is not None and zc > OUTLIER_SIGMA), zc))
    return out


def loo_fit_stats(chi2: float, dof: int) -> dict[str, Any]:
    """(chi2, dof, p) of a fit without one touch, as the ``loo`` entry shows them."""
    return {"chi2": chi2, "dof": dof, "p": float(chi2_dist.sf(chi2, dof)) if dof >= 1 else None}


def loo_fit_stats_many(chi2: Sequence[float], dof: Sequence[int]) -> list[dict[str, Any]]:
    """:func:`loo_fit_stats` of many fits, the p-values in one call (equal to one at a time, bit for bit)."""
    p = chi2_dist.sf_many(chi2, dof)
    return [{"chi2": c, "dof": d, "p": pi if d >= 1 else None} for c, d, pi in zip(chi2, dof, p)]


def positioner_consistency(pos: Positioner, p_index: int, fit: PositionerFit, session: Session) -> Consistency:
    ang = 1.0 / session.units.angle_to_rad
    by_block, _ = collect_observations(pos, session, f"positioners[{p_index}]")
    sig = [o.sigma for k in fit.axis_indices for o in by_block[k]]
    if fit.chi2 is not None:
        chi2, dof = fit.chi2, fit.dof
    else:  # circle fits: each touch gives 2 constraints (its angle on the circle is free), 6 parameters per axis
        chi2, dof = 0.0, 0
        for a, k in zip(fit.axes, fit.axis_indices):
            used = [(i, r) for i, r in enumerate(a.residuals) if r is not None]
            chi2 += sum(r**2 / session.sigma(pos.axes[k].touches[i].alignment) ** 2 for i, r in used)
            dof += 2 * len(used) - 6
    sigma = {a.name: {kk: (v * ang if kk == "direction" else v) for kk, v in a.sigma.items()} for a in fit.axes if a.sigma}
    if fit.sigma:
        sigma["positioner"] = {kk: (v * ang if kk == "axis_angle" else v) for kk, v in fit.sigma.items()}
    return consistency(f"positioners[{p_index}]", fit.name, chi2, dof, rms_sigma(sig), sigma)


def consistency(where: str, name: str, chi2: float, dof: int, touch_sigma: float, sigma: dict[str, Any]) -> Consistency:
    if dof < 1:
        return Consistency(where, name, chi2, dof, None, None, touch_sigma, None, Note("too few redundant touches"), sigma, {})
    pu, pl = float(chi2_dist.sf(chi2, dof)), float(chi2_dist.cdf(chi2, dof))
    scale = math.sqrt(chi2 / dof)
    enough = dof >= MIN_DOF
    verdict = (Note("residuals too large") if pu < P_INCONSISTENT else Note("residuals too small") if pl < P_INCONSISTENT
               else Note("consistent"))
    if not enough:
        verdict = Note("too few redundant touches ({0} at dof {1})", verdict, dof)

    def scaled(d: Any) -> Any:
        return {k: scaled(v) for k, v in d.items()} if isinstance(d, dict) else d * scale

    return Consistency(where, name, chi2, dof, pu, pl, touch_sigma, scale * touch_sigma if enough else None, verdict,
                       sigma, scaled(sigma) if enough else {})


def pair_used(pair: Any) -> list[int]:
    """Indices of a pair's enabled, complete touches (the ones its fit uses)."""
    return [i for i, t in enumerate(pair.touches) if t.enabled and t.is_complete()]
