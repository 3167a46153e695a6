"""The known-angle model of a positioner, its maximum-likelihood fit and its uncertainty.

The method is that of H. Deng, H. Wu, C. Yang, Y. Guan, H. Zhang and
J. Liu, "Base Frame Calibration for Multi-robot Coordinated Systems"
(section II-A: the positioner's forward kinematics from TCP touches at known
joint angles); BaseCal fits the model to every touch at once instead of one
three-point circle per axis.

Model (the paper's eq. 8 written for points): a feature fixed to link L has a
home position ``f`` (all joints at zero); touched at joint values ``q`` it is at

    p = M_1(q_1) M_2(q_2) ... M_L(q_L) f

where ``M_k(q)`` rotates by ``q`` (right-hand rule) about axis k's line
(point ``c_k``, unit direction ``u_k``) at home for a rotary axis, and
translates by ``q s_k u_k`` for a linear axis (``q`` a distance in the
session's length unit, ``s_k`` the fitted distance per unit of joint value:
1 for an exact encoder).  Any serial order of rotary and linear axes is one
chain.  A linear axis' line position is not observable (a translation is the
same along every parallel line): only its direction and scale are fitted.  :func:`solve_known_angles`
is the maximum-likelihood estimate of every axis line and feature home
position from all touches, weighted by each touch's sigma, by
Levenberg-Marquardt with the analytic Jacobian of
:meth:`KnownAngleModel.jacobian`; :mod:`core.calibration.positioner_uncertainty`
turns the parameter covariance into the 1-sigma of every derived quantity.
"""
from __future__ import annotations

from collections.abc import Callable, Collection, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import leastsq

from core.calibration.robust_start import determined, robust_refit
from core.geometry.fitting import fit_circle, orient_normal
from core.geometry.transforms import Transform, Vector3, cross, perpendicular_basis, rotation_about_line, skew, skew_many, unit


@dataclass(frozen=True, slots=True)
class Observation:
    """One usable touch: block (axis) index, index in the block, joints (rad), point, sigma."""

    block: int
    index: int
    joints: NDArray[np.float64]
    point: NDArray[np.float64]
    sigma: float
    feature: str


ROTARY, LINEAR = "rotary", "linear"


@dataclass(frozen=True)
class AxisModel:
    """An axis at home: a point on its line, its unit direction, its type and scale.

    For a linear axis ``point`` is only a place to draw it (the touched
    feature at joint zero): a translation does not determine its line.
    ``scale`` is the travel per unit of joint value (linear axes; 1 for rotary).
    """

    point: Vector3
    direction: Vector3
    kind: str = ROTARY
    scale: float = 1.0

    @property
    def linear(self) -> bool:
        return self.kind == LINEAR


def joint_transform(line: AxisModel, q: float) -> Transform:
    """The 4x4 motion of one axis at joint value ``q`` (rad, or length unit for a linear axis)."""
    if line.linear:
        T = np.eye(4)
        T[:3, 3] = q * line.scale * line.direction
        return T
    return rotation_about_line(line.point, line.direction, q)


class KnownAngleModel:
    """Parameterisation, residuals and analytic Jacobian of the joint fit.

    Parameters per fitted rotary axis: 2 for the direction (tilt of the
    initial direction toward its two perpendiculars) and 2 for the point
    (offset across the initial direction); per linear axis: 2 for the
    direction and 1 for the scale (added to the initial scale); 3 per
    feature (home position).  ``offsets[j]`` is axis ``j``'s first column.
    """

    def __init__(self, axes0: list[AxisModel], features0: dict[str, Vector3], obs: list[Observation],
                 links: dict[str, int], fitted: list[int]) -> None:
        self.axes0 = axes0
        self.bases = [perpendicular_basis(a.direction) for a in axes0]
        self.feature_names = list(features0)
        self.features0 = features0
        self.fitted = fitted
        self.obs = obs
        n = len(obs)
        K = len(fitted)
        self.points = np.array([o.point for o in obs]).reshape(n, 3)
        self.w = 1.0 / np.array([o.sigma for o in obs])
        index = {f: i for i, f in enumerate(self.feature_names)}
        self.fidx = np.array([index[o.feature] for o in obs], dtype=int)
        # angle[i, j]: rotation of obs i about fitted axis j (0 when the axis does not move it)
        self.angles = np.zeros((n, K))
        if n and K:
            joints = np.array([o.joints for o in obs])[:, fitted]  # (n, K)
            link = np.array([links[f] for f in self.feature_names])[self.fidx]  # (n,)
            moves = np.array(fitted)[None, :] <= link[:, None]
            self.angles[moves] = joints[moves]
        self.widths = [3 if a.linear else 4 for a in axes0]
        self.offsets = [int(v) for v in np.cumsum([0] + self.widths[:-1])]
        self.n_axis_params = int(sum(self.widths))
        self.n_params = self.n_axis_params + 3 * len(self.feature_names)
        self._last_chain: tuple[bytes, Any] | None = None  # (x, _chain(x)) of the last residuals call, until a jacobian call

    @property
    def has_linear(self) -> bool:
        return any(a.linear for a in self.axes0)

    def x0(self) -> NDArray[np.float64]:
        return np.concatenate([np.zeros(self.n_axis_params)] + [self.features0[f] for f in self.feature_names])

    def unpack(self, x: NDArray[np.float64]) -> tuple[list[AxisModel], dict[str, Vector3]]:
        axes = []
        for j, a0 in enumerate(self.axes0):
            e1, e2 = self.bases[j]
            o = self.offsets[j]
            u = unit(a0.direction + x[o] * e1 + x[o + 1] * e2)
            if a0.linear:
                axes.append(AxisModel(a0.point, u, LINEAR, a0.scale + x[o + 2]))
            else:
                axes.append(AxisModel(a0.point + x[o + 2] * e1 + x[o + 3] * e2, u))
        off = self.n_axis_params
        feats = {f: x[off + 3 * i: off + 3 * i + 3] for i, f in enumerate(self.feature_names)}
        return axes, feats

    def unpack_batch(self, X: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
        """Axis points (B, K, 3), directions (B, K, 3) and feature homes (B, F, 3) of parameter rows X (B, P).

        A linear axis' point is its constant drawing point; its scale is in :meth:`scales_batch`.
        """
        B, K = len(X), len(self.fitted)
        C = np.empty((B, K, 3))
        U = np.empty((B, K, 3))
        for j, a0 in enumerate(self.axes0):
            e1, e2 = self.bases[j]
            o = self.offsets[j]
            raw = a0.direction + X[:, o, None] * e1 + X[:, o + 1, None] * e2
            U[:, j] = raw / np.linalg.norm(raw, axis=1)[:, None]
            C[:, j] = a0.point if a0.linear else a0.point + X[:, o + 2, None] * e1 + X[:, o + 3, None] * e2
        F = X[:, self.n_axis_params:].reshape(B, -1, 3)
        return C, U, F

    def scales_batch(self, X: NDArray[np.float64]) -> NDArray[np.float64]:
        """Scale (B, K) of each axis (1 for rotary axes) of parameter rows X (B, P)."""
        out = np.ones((len(X), len(self.axes0)))
        for j, a0 in enumerate(self.axes0):
            if a0.linear:
                out[:, j] = a0.scale + X[:, self.offsets[j] + 2]
        return out

    def _chain(self, x: NDArray[np.float64]):
        axes, feats = self.unpack(x)
        F = np.array([feats[f] for f in self.feature_names])
        w = F[self.fidx].copy()
        K = len(axes)
        Rs, vs = [None] * K, [None] * K
        for j in range(K - 1, -1, -1):
            u, c = axes[j].direction, axes[j].point
            th = self.angles[:, j]
            if axes[j].linear:
                Rs[j], vs[j] = np.broadcast_to(np.eye(3), (len(th), 3, 3)), w
                w = w + (th * axes[j].scale)[:, None] * u
                continue
            Ku = skew(u)
            R = np.eye(3) + np.sin(th)[:, None, None] * Ku + (1 - np.cos(th))[:, None, None] * (Ku @ Ku)
            v = w - c
            w = c + np.einsum("nij,nj->ni", R, v)
            Rs[j], vs[j] = R, v
        return axes, w, Rs, vs

    def predict(self, x: NDArray[np.float64]) -> NDArray[np.float64]:
        return self._chain(x)[1]

    def residuals(self, x: NDArray[np.float64]) -> NDArray[np.float64]:
        chain = self._chain(x)
        # Levenberg-Marquardt asks for the Jacobian where it last asked for the residuals: keep the chain for it
        self._last_chain = (np.array(x, dtype=np.float64).tobytes(), chain)
        return ((chain[1] - self.points) * self.w[:, None]).ravel()

    def jacobian(self, x: NDArray[np.float64]) -> NDArray[np.float64]:
        r"""Analytic Jacobian of :meth:`residuals` (weighted, shape (3 n, P)).

        Derivation.  :meth:`_chain` evaluates the model from the innermost
        axis out: ``w_K = f`` (the feature at home), ``v_j = w_{j+1} - c_j``,
        ``w_j = c_j + R_j v_j``, prediction ``p = w_0``, with
        ``R_j = I + sin(q) [u_j]x + (1 - cos q) [u_j]x^2`` (Rodrigues) at the
        touch's joint value ``q`` of axis ``j`` (0, so ``R_j = I``, for an
        axis that does not move the feature).  Differentiating,
        ``dw_j = (I - R_j) dc_j + dR_j v_j + R_j dw_{j+1}``, so a change at
        level ``j`` reaches ``p`` through ``G_j = R_0 R_1 ... R_{j-1}``:

        * point ``c_j = c0_j + s e1 + t e2``: ``dp/d(s, t) = G_j (I - R_j) [e1 e2]``;
        * direction ``u_j = (u0_j + a e1 + b e2) / |.|``: with
          ``du/d(a, b) = (I - u u^T) [e1 e2] / |u0_j + a e1 + b e2|`` and, from
          ``d(u x v)/du = -[v]x`` and ``d(u x (u x v))/du = -[u x v]x - [u]x [v]x``,
          ``d(R_j v)/du = -sin(q) [v]x + (1 - cos q) (-[u x v]x - [u]x [v]x)``,
          ``dp/d(a, b) = G_j d(R_j v)/du du/d(a, b)``;
        * feature home ``f``: ``dp/df = G_K = R_0 ... R_{K-1}``.

        A linear axis ``j`` has ``w_j = w_{j+1} + q s_j u_j`` and ``R_j = I``:
        ``dp/d(a, b) = G_j q s_j du/d(a, b)`` and ``dp/ds = G_j q u_j``.

        Each touch's three rows are then multiplied by its weight ``1/sigma``.
        ``tests/core/calibration/test_positioner.py`` compares it with central
        differences.
        """
        last, self._last_chain = self._last_chain, None
        key = np.array(x, dtype=np.float64).tobytes()
        axes, _, Rs, vs = last[1] if last is not None and last[0] == key else self._chain(x)
        n, K = len(self.obs), len(axes)
        J = np.zeros((n, 3, self.n_params))
        G = np.broadcast_to(np.eye(3), (n, 3, 3)).copy()  # R_0 ... R_{j-1}
        for j in range(K):
            u = axes[j].direction
            e1, e2 = self.bases[j]
            E = np.column_stack([e1, e2])
            o = self.offsets[j]
            raw = self.axes0[j].direction + x[o] * e1 + x[o + 1] * e2
            dU = (np.eye(3) - np.outer(u, u)) @ E / np.linalg.norm(raw)
            th = self.angles[:, j]
            if axes[j].linear:
                J[:, :, o: o + 2] = (th * axes[j].scale)[:, None, None] * (G @ dU)
                J[:, :, o + 2] = th[:, None] * (G @ u)
                continue
            v = vs[j]
            Vx = skew_many(v)
            UxV = skew_many(cross(u, v))
            dRv = -np.sin(th)[:, None, None] * Vx + (1 - np.cos(th))[:, None, None] * (-UxV - skew(u) @ Vx)
            J[:, :, o: o + 2] = G @ dRv @ dU
            J[:, :, o + 2: o + 4] = G @ (np.eye(3) - Rs[j]) @ E
            G = G @ Rs[j]
        cols = self.n_axis_params + 3 * self.fidx[:, None] + np.arange(3)  # (n, 3) feature columns of each touch
        J[np.arange(n)[:, None, None], np.arange(3)[None, :, None], cols[:, None, :]] = G
        J *= self.w[:, None, None]
        return J.reshape(3 * n, self.n_params)


def undo_lower_axes(lines: Sequence[AxisModel], axis_indices: Sequence[int], j: int,
                    joints_rad: NDArray[np.float64], point: NDArray[np.float64]) -> Vector3:
    """``point`` with the rotations of the fitted axes below fitted axis ``j`` undone.

    ``lines[jj]`` is fitted axis ``jj``'s line at home and ``axis_indices[jj]``
    its session axis (the index of its value in ``joints_rad``).  The result is
    where the touch would be with those axes at zero, so the touches of axis
    ``j`` lie on one circle about its line.
    """
    joints = np.asarray(joints_rad, dtype=np.float64)[None, :]
    return undo_axes_many(lines, axis_indices, range(j), joints, np.asarray(point, dtype=np.float64)[None, :])[0]


def undo_axes_many(lines: Sequence[AxisModel], axis_indices: Sequence[int], which: Sequence[int],
                   joints_rad: NDArray[np.float64], points: NDArray[np.float64]) -> NDArray[np.float64]:
    """Points (N, 3) taken back through the rotations about fitted axes ``which`` at each row's joints (N, n_axes).

    Batched over the touches (``T^-1 p`` with ``T = T_a T_b ...`` in ``which`` order, one 4x4
    solve per touch), so the start values cost time linear in the number of touches.
    """
    n = len(points)
    T = np.broadcast_to(np.eye(4), (n, 4, 4)).copy()
    for jj in which:
        T = T @ _joint_transforms(lines[jj], joints_rad[:, axis_indices[jj]])
    homog = np.column_stack([points, np.ones(n)])
    return np.linalg.solve(T, homog[:, :, None])[:, :3, 0]


def _joint_transforms(line: AxisModel, values: NDArray[np.float64]) -> NDArray[np.float64]:
    """:func:`joint_transform` for each of ``values`` (N,): shape (N, 4, 4)."""
    if line.linear:
        T = np.broadcast_to(np.eye(4), (len(values), 4, 4)).copy()
        T[:, :3, 3] = (values * line.scale)[:, None] * line.direction
        return T
    return _rotations_about_line(line.point, line.direction, values)


def _rotations_about_line(point: Vector3, direction: Vector3, angles: NDArray[np.float64]) -> NDArray[np.float64]:
    """:func:`core.geometry.transforms.rotation_about_line` for each of ``angles`` (N,): shape (N, 4, 4)."""
    K = skew(direction)
    s, c = np.sin(angles)[:, None, None], np.cos(angles)[:, None, None]
    R = np.eye(3) + s * K + (1.0 - c) * (K @ K)
    p = np.asarray(point, dtype=np.float64)
    T = np.zeros((len(angles), 4, 4))
    T[:, :3, :3] = R
    T[:, :3, 3] = p - R @ p
    T[:, 3, 3] = 1.0
    return T


def initial_axes(obs_by_block: dict[int, list[Observation]], fitted: list[int],
                 kinds: Sequence[str] | None = None) -> list[AxisModel]:
    """Closed-form start: per rotary axis, plane SVD + circle through the block's main feature,
    with lower axes undone using their joint values; direction oriented by the joint order.
    A linear axis (``kinds[j] == "linear"``) starts from :func:`initial_linear_axis`."""
    models: list[AxisModel] = []
    for j, k in enumerate(fitted):
        block = obs_by_block[k]
        counts: dict[str, int] = {}
        for o in block:
            counts[o.feature] = counts.get(o.feature, 0) + 1
        main = max(counts, key=lambda f: (counts[f], -list(counts).index(f)))
        sel = [o for o in block if o.feature == main]
        if len(sel) < 3:
            sel = block
        joints = np.array([o.joints for o in sel])
        pts_a = undo_axes_many(models, fitted, range(j), joints, np.array([o.point for o in sel]))
        if kinds is not None and kinds[j] == LINEAR:
            models.append(initial_linear_axis(pts_a, np.array([o.joints[k] for o in sel])))
            continue
        circ = fit_circle(pts_a, refine=False)
        n = orient_normal(circ.center, circ.normal, pts_a, [o.joints[k] for o in sel])
        models.append(AxisModel(circ.center, n))
    return models


def initial_linear_axis(points: NDArray[np.float64], q: NDArray[np.float64]) -> AxisModel:
    """A linear axis from touches of one feature (lower axes undone) at joint values ``q``.

    Least squares of ``p = a + q d``: direction ``d / |d|`` (toward increasing
    joint value), scale ``|d|``, drawing point ``a`` (the feature at joint zero).
    """
    A = np.column_stack([np.ones(len(q)), q])
    coef, *_ = np.linalg.lstsq(A, points, rcond=None)
    a, d = coef[0], coef[1]
    s = float(np.linalg.norm(d))
    if s < 1e-12:
        raise ValueError("the touches do not move with the linear axis' joint value")
    return AxisModel(a, d / s, LINEAR, s)


def initial_features(axes: list[AxisModel], obs: list[Observation], links: dict[str, int], fitted: list[int]) -> dict[str, Vector3]:
    feats: dict[str, Vector3] = {}
    for name in links:
        sel = [o for o in obs if o.feature == name]
        moving = [j for j, k in enumerate(fitted) if k <= links[name]]
        homes = undo_axes_many(axes, fitted, moving, np.array([o.joints for o in sel]), np.array([o.point for o in sel]))
        feats[name] = np.mean(homes, axis=0)
    return feats


@dataclass(frozen=True)
class LMSolution:
    """What the fit keeps of a Levenberg-Marquardt run: the parameters and half the sum of squares."""

    x: NDArray[np.float64]
    cost: float


def levenberg_marquardt(model: KnownAngleModel) -> LMSolution:
    """MINPACK's ``lmder`` on ``model`` from ``model.x0()``, tolerances 1e-12.

    The same call and solution as ``least_squares(..., method="lm", xtol=ftol=gtol=1e-12)``
    (its ``max_nfev`` of 100 per parameter included; the cost summed without BLAS, so equal to
    rounding) through ``leastsq``, which does not evaluate the Jacobian once more at the
    solution and multiply it by the residuals.  ``leastsq`` checks the functions at ``x0``
    before ``lmder`` evaluates them there again: the second call returns the first's value.
    """
    x0 = model.x0()
    with np.errstate(over="ignore", invalid="ignore"):  # leastsq's own covariance (not used) of a degenerate fit overflows
        x, _, info, _, _ = leastsq(_last_value(model.residuals), x0, Dfun=_last_value(model.jacobian), full_output=True,
                                   xtol=1e-12, ftol=1e-12, gtol=1e-12, maxfev=100 * x0.size)
    f = info["fvec"]
    # not np.dot: OpenBLAS runs a dot product of more than 10,000 values on two threads, and the helper
    # thread then spins for about 0.1 s of CPU (measured: 4096 touches per axis, 24,576 residuals)
    return LMSolution(np.asarray(x, dtype=np.float64), 0.5 * float(np.sum(f * f)))


def _last_value(fn: Callable[[NDArray[np.float64]], NDArray[np.float64]]) -> Callable[[NDArray[np.float64]], NDArray[np.float64]]:
    """``fn`` that returns its previous value when called again with the same ``x`` (bit for bit)."""
    last: list = [None, None]

    def call(x: NDArray[np.float64]) -> NDArray[np.float64]:
        key = np.asarray(x, dtype=np.float64).tobytes()
        if last[0] != key:
            last[0], last[1] = key, fn(x)
        return last[1]

    return call


def solve_known_angles(obs: list[Observation], obs_by_block: dict[int, list[Observation]], fitted: list[int],
                       links: dict[str, int], kinds: Sequence[str] | None = None, leave_out: Collection[tuple[int, int]] = ()
                       ) -> tuple[KnownAngleModel, NDArray[np.float64], NDArray[np.float64], list[Observation]]:
    """Refine the closed-form start by Levenberg-Marquardt; returns (model, x, covariance, touches left out).

    ``kinds[j]`` is fitted axis ``j``'s type (``rotary`` when omitted).  The
    touches left out are those the robust start left out (:func:`robust_refit`), or
    the ``(block, index)`` pairs of ``leave_out`` (the touches the diagnostics
    name: :func:`core.solve.follow_diagnostics`) when the rest still determine
    every axis and feature.  The model returned covers every touch, so those
    left out keep their full residual.
    """
    keep = [o for o in obs if (o.block, o.index) not in leave_out] if leave_out else obs
    named = len(keep) < len(obs) and determined(keep, fitted, links)
    use, by_block = (keep, {k: [o for o in b if (o.block, o.index) not in leave_out] for k, b in obs_by_block.items()}) if named \
        else (obs, obs_by_block)
    axes0 = initial_axes(by_block, fitted, kinds)
    model = KnownAngleModel(axes0, initial_features(axes0, use, links, fitted), use, links, fitted)
    sol = levenberg_marquardt(model)
    if not named:
        # one gross error can bend the closed-form start into another minimum: retry from minimal subsets
        model, sol = robust_refit(2 * float(sol.cost), model, sol, obs_by_block, links, AxisModel) or (model, sol)
    used = {id(o) for o in model.obs}
    left = [o for o in obs if id(o) not in used]
    # Re-centre the chart on the solution so the covariance is evaluated where the
    # parameterisation is well conditioned.
    axes, feats = model.unpack(sol.x)
    model = KnownAngleModel(axes, feats, obs, links, fitted)
    x = model.x0()
    J = model.jacobian(x)
    cov = np.linalg.pinv(J.T @ J, rcond=1e-12)
    return model, x, cov, left
