"""The known-angle fit of a plan's noise-free touches, linearised: predicted sigmas of plans one touch away
(:func:`linearised_prediction`, :class:`PlanInformation`) and the slips its touches can name
(:meth:`PlanInformation.named_slip`), for the geometry warnings (:mod:`core.analysis.geometry_warnings`).
"""
from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from core.analysis.deletion import MARGIN_CHI2
from core.analysis.planning import DEG, LINEAR, ROTARY, Block, PositionerLayout
from core.calibration.positioner import check_block, feature_links
from core.calibration.positioner_model import AxisModel, KnownAngleModel, Observation
from core.calibration.positioner_uncertainty import propagate
from core.geometry.transforms import unit


def linearised_prediction(layout: PositionerLayout, blocks: Sequence[Block], sigma: float) -> tuple[dict[str, float], ...]:
    """Predicted 1-sigma (mm, deg) of each axis of ``layout`` touched as ``blocks``, with touch sigma ``sigma`` (mm).

    What :func:`core.analysis.planning.predict_blocks` predicts (the known-angle fit of the
    noise-free touches those blocks give on ``layout``) without running the fit: noise-free
    touches are fitted by the layout itself, so the fit's covariance is ``pinv(J^T J)`` (``J``
    the weighted Jacobian of :class:`~core.calibration.positioner_model.KnownAngleModel`)
    at the layout's parameters, propagated to the axes as the fit does.  One Jacobian instead
    of a start estimate and Levenberg-Marquardt iterations, so linear in the touches; the
    same values to the convergence tolerance of that fit.  The blocks are checked as the fit
    checks them (``CalibrationError`` when they cannot determine an axis).
    """
    return PlanInformation(layout, blocks, sigma).predict()


class PlanInformation:
    """The noise-free touches of a plan on a layout as the known-angle fit sees them, for predictions
    (:func:`linearised_prediction`) of that plan and of plans one touch away from it.

    ``J^T J`` is a sum over the touches of their own three rows' ``J_i^T J_i``, so a plan
    with a touch added or moved has that of this plan plus or minus those of the touches
    changed: a prediction of it costs no pass over the touches.
    """

    def __init__(self, layout: PositionerLayout, blocks: Sequence[Block], sigma: float) -> None:
        self.layout, self.blocks, self.sigma = layout, blocks, sigma
        K = len(blocks)
        self.by_block = {j: self._observations(j, block) for j, block in enumerate(blocks)}
        for j in range(K):
            self._check(j, self.by_block[j])
        obs = [o for j in range(K) for o in self.by_block[j]]
        self.links = feature_links(obs, K)
        axes0 = [AxisModel(np.asarray(layout.points[j], dtype=np.float64), unit(layout.directions[j]),
                           LINEAR if layout.linear(j) else ROTARY, layout.scales[j] if j < len(layout.scales) else 1.0)
                 for j in range(K)]
        self.model = KnownAngleModel(axes0, {f: np.asarray(layout.features[f][1], dtype=np.float64) for f in self.links}, obs,
                                     self.links, list(range(K)))
        self.x = self.model.x0()
        J = self.model.jacobian(self.x)
        self.jacobian = J  # the weighted Jacobian of every touch (3 rows each), for named_slip
        self.information = J.T @ J
        self.first = [self.by_block[j][0].feature for j in range(K)]
        self.joints = np.array([o.joints for o in obs]).reshape(len(obs), K)  # of every touch, model units
        self.start = [int(v) for v in np.cumsum([0] + [len(b) for b in blocks])]  # block j's first row in ``joints``

    def _observations(self, j: int, block: Block) -> list[Observation]:
        """Block ``j``'s touches (joint values as in a block, feature) as noise-free observations on the layout."""
        K = len(self.blocks)
        to_model = np.array([1.0 if self.layout.linear(k) else DEG for k in range(K)])
        q = np.array([b[0] for b in block], dtype=np.float64).reshape(len(block), K) * to_model
        feats = [f for _, f in block]
        points = np.empty((len(block), 3))
        for f in dict.fromkeys(feats):  # one batch per feature
            rows = np.flatnonzero(np.array(feats) == f)
            points[rows] = self.layout.locate_many(f, q[rows])
        return [Observation(j, i, qi, p, self.sigma, f) for i, (qi, p, f) in enumerate(zip(q, points, feats))]

    def _check(self, j: int, obs: list[Observation]) -> None:
        name, linear = self.layout.axis_names[j], self.layout.linear(j)
        check_block(name, obs, j, name, 1.0 if linear else 1.0 / DEG, "mm" if linear else "deg", linear=linear)

    def predict(self, block: int | None = None, add: Block = (), remove: int | None = None) -> tuple[dict[str, float], ...]:
        """Per axis, the predicted 1-sigma (mm, deg) of the plan, or of the plan with touches ``add``
        (as in a block) added to block ``block`` and its touch ``remove`` (an index in it) left out."""
        info = self.information
        if block is not None:
            added = self._observations(block, list(add))
            if remove is not None:  # adding touches cannot make a block unsolvable, leaving one out can
                self._check(block, [o for i, o in enumerate(self.by_block[block]) if i != remove] + added)
            if not self._same_links(block, added, remove):  # the touches change the model: predict the plan anew
                bl = [list(b) for b in self.blocks]
                bl[block] = [t for i, t in enumerate(bl[block]) if i != remove] + list(add)
                return linearised_prediction(self.layout, bl, self.sigma)
            if added:
                R = self._rows(added)
                info = info + R.T @ R
            if remove is not None:
                R = self._rows([self.by_block[block][remove]])
                info = info - R.T @ R
        cov = np.linalg.pinv(info, rcond=1e-12)
        per_axis, _, _ = propagate(self.model, self.x, cov, self.first)
        return tuple({k: (v / DEG if k == "direction" else v) for k, v in a.items()} for a in per_axis)

    def named_slip(self, block: int, add: Block = ()) -> NDArray[np.float64]:
        """Per touch of block ``block`` (then the touches ``add`` added to it) and per coordinate X Y Z: the
        smallest slip (mm) of that one typed value that the touches alone name (``inf``: none; ``nan``: not seen).

        A slip ``d`` of touch ``t`` in coordinate ``c`` leaves the normalised residuals ``(d / sigma) M u``
        (``M = I - W C W^T`` the residual maker of the weighted Jacobian ``W``, ``u`` the unit vector of that
        value); leaving touch ``i`` out leaves the rest the chi-square ``(d / sigma)^2 (u^T M u - r_i^T M_ii^+
        r_i)``, ``r_i`` the rows of ``M u`` of touch ``i`` (0 for ``i = t``), as the deletion diagnostics'
        one-step update.  It is named when every other touch's removal costs :data:`MARGIN_CHI2` more.
        Costs ``O(n)`` per touch of the block (``n`` the touches of the plan).
        """
        W, info = self.jacobian, self.information
        extra = self._observations(block, list(add))
        if extra:
            R = self._rows(extra)
            W, info = np.vstack([W, R]), info + R.T @ R
        C = np.linalg.pinv(info, rcond=1e-12)
        WC = W @ C
        n = len(W) // 3
        W3, WC3 = W.reshape(n, 3, -1), WC.reshape(n, 3, -1)
        Mii = np.eye(3)[None] - np.einsum("nap,nbp->nab", WC3, W3)  # each touch's own 3x3 block of M
        Mii_inv = np.linalg.pinv(Mii, rcond=1e-9, hermitian=True)
        rows = list(range(self.start[block], self.start[block + 1])) + list(range(n - len(extra), n))
        out = np.full((len(rows), 3), np.nan)
        for a, t in enumerate(rows):
            for c in range(3):
                m = -(WC @ W[3 * t + c]).reshape(n, 3)  # M u, per touch
                m[t, c] += 1.0
                seen = m[t, c]  # u^T M u
                if seen < 1e-9:
                    continue  # the fit absorbs it: not seen at all
                others = seen - np.einsum("na,nab,nb->n", m, Mii_inv, m)
                others[t] = np.inf
                worst = float(np.min(others))
                out[a, c] = math.sqrt(MARGIN_CHI2 / worst) * self.sigma if worst > 1e-12 else math.inf
        return out

    def _rows(self, obs: list[Observation]) -> np.ndarray:
        """The rows (3 per touch) of the plan's weighted Jacobian that touches ``obs`` would have."""
        return KnownAngleModel(self.model.axes0, self.model.features0, obs, self.links, self.model.fitted).jacobian(self.x)

    def _same_links(self, block: int, added: list[Observation], remove: int | None) -> bool:
        """Whether each feature stays fixed to the same link (:func:`feature_links`) with these changes."""
        names = self.model.feature_names
        for f in {o.feature for o in added} | ({self.by_block[block][remove].feature} if remove is not None else set()):
            if f not in self.links:
                return False
            keep = self.model.fidx == names.index(f)
            if remove is not None:
                keep[self.start[block] + remove] = False
            q = np.vstack([self.joints[keep]] + [o.joints[None, :] for o in added if o.feature == f])
            varying = [k for k in range(q.shape[1]) if len(q) and np.ptp(q[:, k]) > 1e-9]
            if (max(varying) if varying else -1) != self.links[f]:
                return False
        return True
