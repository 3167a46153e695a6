"""A robust start for the known-angle fit: one mistyped touch must not send it to a wrong minimum.

The closed-form start of :func:`core.calibration.positioner.initial_axes` is
the circle through ALL touches of an axis' main feature: one gross error
(a sign slip of 80 mm) bends that circle so far that Levenberg-Marquardt
converges to another minimum (on the paper's sample with B3's Z negated:
the tilt axis flipped, its origin 220 mm off).

Here, per fitted axis (lower axes first, as the closed-form start does),
every candidate axis line comes from a minimal subset, the paper's circle
through 3 touches (:func:`core.geometry.fitting.circle_three_points`); the
candidate predicts every touch of the feature from its known joint value,
and is scored by a bounded loss (each touch's squared normalised error,
capped at :data:`CAP_SIGMA` squared), so one wild touch costs the same as
one moderately bad one.  The best-supported candidate starts the same
maximum-likelihood fit, on the touches that agree with it; the fit and the
selection alternate until the selection is stable (:func:`robust_refit`).
Its nearest rivals (nearly as well supported, rejecting other touches) are
refined too, and the lowest bounded loss wins: a slip along the axis of one
of 4 touches can make a circle through the bad touch score as well as the
right one, and only the refined fits tell them apart.
It replaces the ordinary fit only when it has the lower bounded loss over
all touches.  A gross error therefore neither moves the fit to another
minimum nor drags it: the mistyped touch keeps its full residual, and the
diagnostics (:mod:`core.analysis.deletion`) name it.

With many touches only :data:`MAX_TRIPLES` well-spread triples are scored
(thirds of the joint range, in joint order), never all combinations: the cost
is ``O(MAX_TRIPLES * n)`` per axis.

Pairs (:func:`robust_rigid`) have no wrong minimum (the weighted Kabsch fit
is unique) but are dragged the same way: candidate frames come from rigid
fits of 3 points, scored and refined alike.

:func:`robust_refit` and :func:`robust_rigid` act only when the ordinary fit fails its
chi-square test (beyond the :data:`QUANTILE` quantile), so a consistent
session gives exactly the result of the ordinary fit.
"""
from __future__ import annotations

import itertools
from collections.abc import Callable, Iterable, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import least_squares

from core.calibration import chi2 as chi2_dist
from core.errors import CalibrationError
from core.geometry.fitting import RigidFit, circle_three_points, fit_rigid, orient_normal
from core.geometry.transforms import rotation_about_line

Array = NDArray[np.float64]

#: The ordinary fit is re-examined when its chi-square exceeds this quantile.
QUANTILE = 0.999
#: The touches a robust fit keeps agree when they pass the QUANTILE test, or (:func:`kept_consistent`) this looser
#: one while every touch left out is gross even against their own scatter: a gross error is then left out when the
#: rest are only just over the test by chance (1 in 1000 sessions: a sign slip of 780 mm had dragged a pair's fit
#: whose other 5 points gave chi2 29.1 on 9 dof against 27.9), while touches all noisier than touch_sigma says
#: (chi2 several times its dof) keep the ordinary fit.
KEPT_QUANTILE = 1 - 1e-6
#: A touch's contribution to a candidate's loss is capped at this many sigma (squared).
CAP_SIGMA = 5.0
#: At most this many triples are scored per axis.
MAX_TRIPLES = 60
#: At most this many starts per axis are refined: the best-supported candidate and its nearest rivals.
MAX_STARTS = 3
#: A choice of touches left out is singled out when its bounded loss beats every other consistent choice's by
#: this much (a likelihood ratio of exp(8 / 2), about 55, as the deletion diagnostics ask to name one of several).
MARGIN = 8.0
#: The robust fit may leave out at most this fraction of the touches (and at least one): mistyped
#: touches are a few among many; more disagreement than that is a wrong touch_sigma or a bad model.
MAX_LEFT_OUT = 0.1


def candidate_triples(angles: Array, limit: int = MAX_TRIPLES) -> list[tuple[int, int, int]]:
    """Index triples of touches to build candidate circles from.

    All combinations while there are at most ``limit``; else triples one from
    each third of the touches sorted by joint value (well spread along the
    arc), ``limit`` of them, deterministic.
    """
    n = len(angles)
    if n < 3:
        return []
    combos = n * (n - 1) * (n - 2) // 6
    if combos <= limit:
        return list(itertools.combinations(range(n), 3))
    order = np.argsort(angles, kind="stable")
    third = n // 3
    rng = np.random.default_rng(n)  # deterministic for a given block size
    out = set()
    for s in range(limit):
        if s < third:  # regular spread first: i, i + n/3, i + 2n/3
            trip = (order[s], order[s + third], order[min(s + 2 * third, n - 1)])
        else:
            trip = (order[rng.integers(0, third)], order[rng.integers(third, 2 * third)], order[rng.integers(2 * third, n)])
        out.add(tuple(sorted(int(i) for i in trip)))
    return sorted(out)


def _rotate(center: Array, u: Array, angles: Array, points: Array) -> Array:
    """Each point turned by its angle about the line (center, u), shape (n, 3) (Rodrigues)."""
    v = points - center
    c, s = np.cos(angles)[:, None], np.sin(angles)[:, None]
    return center + v * c + np.cross(u, v) * s + np.outer(v @ u, u) * (1 - c)


def axis_candidates(points: Array, angles: Array, sigma: Array, limit: int = MAX_TRIPLES) -> list[tuple[float, Array, Array, Array]]:
    """Candidate axis lines of one feature's touches, best supported first: (loss, centre, direction, rejected).

    ``points`` (n, 3) are the touches with the lower axes undone, ``angles``
    (n,) their joint values (rad) on this axis, ``sigma`` (n,) their sigma.
    A candidate's loss is the sum over all touches of min((e_i / sigma_i)^2,
    CAP_SIGMA^2), ``e_i`` the distance of touch i from where the triple's
    circle puts the feature at joint value i; ``rejected`` (n,) marks the
    touches beyond twice the cap (a 3-touch circle predicts the others only
    roughly).
    """
    out = []
    for trip in candidate_triples(angles, limit):
        idx = list(trip)
        try:
            c = circle_three_points(*points[idx])
        except CalibrationError:
            continue
        u = orient_normal(c.center, c.normal, points[idx], angles[idx])
        homes = _rotate(c.center, u, -angles[idx], points[idx])
        home = homes.mean(axis=0)
        pred = _rotate(c.center, u, angles, np.broadcast_to(home, points.shape))
        e2 = np.sum((pred - points) ** 2, axis=1) / sigma**2
        out.append((float(np.sum(np.minimum(e2, CAP_SIGMA**2))), c.center, u, e2 > (2 * CAP_SIGMA) ** 2))
    out.sort(key=lambda t: t[0])
    return out


def ambiguous(cands: list[tuple]) -> bool:
    """True when another candidate is nearly as well supported (within one capped touch), rejects no more
    touches, but other ones.

    Then the touches cannot tell which of them is bad (e.g. a slip along the
    axis of one of 4 touches: any 3 define a plane the fourth is off), and
    committing to one choice could be worse than the ordinary fit.
    """
    if len(cands) < 2:
        return False
    best = cands[0]
    return any(c[0] < best[0] + CAP_SIGMA**2 and c[-1].sum() <= best[-1].sum() and not np.array_equal(c[-1], best[-1])
               for c in cands[1:])


def rivals(cands: list[tuple]) -> list[int]:
    """Indices of the candidates after the best that are nearly as well supported (within one capped touch)
    and reject other touches: other starts worth refining (at most :data:`MAX_STARTS` - 1)."""
    if not cands:
        return []
    best, seen, out = cands[0], [cands[0][-1]], []
    for i, c in enumerate(cands[1:], start=1):
        if c[0] >= best[0] + CAP_SIGMA**2 or len(out) >= MAX_STARTS - 1:
            break
        if not any(np.array_equal(c[-1], r) for r in seen):
            seen.append(c[-1])
            out.append(i)
    return out


def robust_axes(obs_by_block: dict[int, list[Any]], fitted: list[int], axis_model: Callable[[Array, Array], Any],
                choice: dict[int, int] | None = None) -> tuple[list[Any], bool, list[tuple[int, int]]] | None:
    """The best-supported axis line of each fitted axis (lower axes undone with the robust lines below).

    ``axis_model(point, direction)`` builds the caller's axis value;
    ``choice[j]`` picks fitted axis ``j``'s candidate by rank (default the
    best).  Returns (lines, ambiguous, rivals): ``ambiguous`` when some axis'
    best candidate is not clearly better than one rejecting other touches
    (:func:`ambiguous`); ``rivals`` the (axis, rank) of those other
    candidates (:func:`rivals`), starts to try as well.  None when some axis
    has no candidate (fewer than 3 non-collinear touches of its main
    feature).
    """
    models: list[Any] = []
    doubt = False
    others: list[tuple[int, int]] = []
    for j, k in enumerate(fitted):
        block = obs_by_block[k]
        counts: dict[str, int] = {}
        for o in block:
            counts[o.feature] = counts.get(o.feature, 0) + 1
        main = max(counts, key=lambda f: (counts[f], -list(counts).index(f)))
        sel = [o for o in block if o.feature == main]
        pts = []
        for o in sel:
            T = np.eye(4)
            for jj in range(j):
                T = T @ rotation_about_line(models[jj].point, models[jj].direction, o.joints[fitted[jj]])
            pts.append(np.linalg.solve(T, np.append(o.point, 1.0))[:3])
        cands = axis_candidates(np.array(pts), np.array([o.joints[k] for o in sel]), np.array([o.sigma for o in sel]))
        if not cands:
            return None
        doubt = doubt or ambiguous(cands)
        others += [(j, i) for i in rivals(cands)]
        pick = cands[min((choice or {}).get(j, 0), len(cands) - 1)]
        models.append(axis_model(pick[1], pick[2]))
    return models, doubt, others


def inconsistent(chi2: float, dof: int, quantile: float = QUANTILE) -> bool:
    """True when ``chi2`` exceeds the ``quantile`` of the chi-square distribution with ``dof`` (False for dof < 1)."""
    return dof >= 1 and chi2 > chi2_dist.ppf(quantile, dof)


def kept_consistent(chi2: float, dof: int, drop: float, left_out: int = 1) -> bool:
    """Whether touches kept with chi-square ``chi2`` on ``dof`` agree well enough to leave out ``left_out``
    touches, whose leaving out lowered the chi-square of the fit by ``drop``.

    They do when they pass the :data:`QUANTILE` test; or when they pass the :data:`KEPT_QUANTILE` one and the
    drop per touch left out is still beyond the :data:`KEPT_QUANTILE` cut of one touch (3 dof) with
    touch_sigma scaled up to as much as the kept touches allow (their chi-square over its ``1 - QUANTILE``
    quantile: a scale from a few degrees of freedom is itself uncertain): a gross error among touches just
    over the test by chance, not one of many touches all noisier than touch_sigma says.  The drop, not the
    touch's own residual, measures it: a touch a 3-touch circle predicts poorly has a large residual without
    being far off.
    """
    if not inconsistent(chi2, dof):
        return True
    if inconsistent(chi2, dof, KEPT_QUANTILE) or dof < 1 or left_out < 1:
        return False
    scale = chi2 / chi2_dist.ppf(1.0 - QUANTILE, dof)  # touch_sigma^2 could be this many times larger
    return bool(drop / left_out / scale > chi2_dist.ppf(KEPT_QUANTILE, 3))


def _homes(axes: list[Any], obs: list[Any], links: dict[str, int], fitted: list[int], feature: str) -> Array:
    """Each touch of ``feature`` turned back to home by the axes ``axes`` at its joint values, shape (n, 3)."""
    out = []
    for o in obs:
        if o.feature != feature:
            continue
        T = np.eye(4)
        for j, k in enumerate(fitted):
            if k <= links[feature]:
                T = T @ rotation_about_line(axes[j].point, axes[j].direction, o.joints[k])
        out.append(np.linalg.solve(T, np.append(o.point, 1.0))[:3])
    return np.array(out)


def bounded_loss(e2: Array) -> float:
    """The loss of squared normalised errors ``e2``, each capped at :data:`CAP_SIGMA` squared: one wild touch costs as much as one bad one."""
    return float(np.sum(np.minimum(e2, CAP_SIGMA**2)))


def _errors(model: Any, x: Array) -> Array:
    """Squared normalised 3-D error of every touch of ``model`` at ``x``."""
    return np.sum(model.residuals(x).reshape(-1, 3) ** 2, axis=1)


def robust_refit(chi2: float, model: Any, sol: Any, obs_by_block: dict[int, list[Any]], links: dict[str, int],
                 axis_model: Callable[[Array, Array], Any]) -> tuple[Any, Any] | None:
    """A fit of the touches that agree, from the robust start, when the ordinary fit is inconsistent; else None.

    Parameters
    ----------
    chi2 : float
        Chi-square of the ordinary fit ``sol`` of ``model`` (a
        :class:`core.calibration.positioner.KnownAngleModel` over all touches).
    obs_by_block, links :
        The touches per axis block and each feature's link, as the fit uses them.
    axis_model : callable
        ``axis_model(point, direction)`` builds an axis line of the model.

    Returns
    -------
    (model, solution) or None
        None when the ordinary fit is consistent (clean data keep it exactly),
        when no robust start exists, when the bad touch cannot be singled out
        (:func:`ambiguous`, and the refined starts leave out different
        touches as well) and the ordinary fit agrees with at least half
        of the touches (it is no wrong minimum), when no subset of the touches is itself
        consistent (:func:`kept_consistent`: every touch noisier than ``touch_sigma`` says), or when the
        ordinary fit agrees with more touches.  Else the maximum-likelihood fit (same model class, same
        features) of the touches within :data:`QUANTILE` of the fit itself,
        found by alternating fit and selection from the best-supported
        candidate lines, or from a nearly as well supported rival
        (:func:`rivals`) when its refined fit has the lower bounded loss; the touches it leaves out keep their (large) residual
        when the caller re-evaluates the model on all touches.
    """
    obs, fitted = list(model.obs), list(model.fitted)
    if not inconsistent(chi2, model.points.size - model.n_params):
        return None
    found = robust_axes(obs_by_block, fitted, axis_model)
    if found is None:
        return None
    axes, doubt, others = found
    ordinary = bounded_loss(_errors(model, sol.x))
    # the best-supported start, then its rivals: a slip along the axis of one of 4 touches can make a circle
    # through the bad touch as well supported as the right one, and only the refined fits tell them apart
    starts = [axes] + [robust_axes(obs_by_block, fitted, axis_model, {j: i})[0] for j, i in others]  # type: ignore[index]
    fits = [f for f in (_refine(model, start, obs_by_block, links, ordinary, chi2) for start in starts) if f is not None]
    if not fits:
        return None
    best = min(fits, key=lambda f: f[2])
    # the ordinary fit is no wrong minimum: leave it only for the one consistent choice of touches
    if doubt and ordinary <= 0.5 * len(obs) * CAP_SIGMA**2 and several_choices(fits, lambda f: frozenset(map(id, f[0].obs))):
        return None  # the bad touch cannot be singled out: keep the ordinary fit
    return best[0], best[1]


def several_choices(fits: list[tuple], kept: Callable[[tuple], Any]) -> bool:
    """Whether refined ``fits`` (..., bounded loss last) within :data:`MARGIN` of the best keep different touches
    (``kept(fit)``, hashable): then no one choice of touches left out can be singled out."""
    best = min(f[-1] for f in fits)
    return len({kept(f) for f in fits if f[-1] < best + MARGIN}) > 1


def first_cut(e2: Array, most: int) -> NDArray[np.bool_]:
    """The touches a start's squared normalised errors ``e2`` keep: those within the :data:`QUANTILE` cut, but
    at most ``most`` left out, the worst.

    A start from 3 touches predicts the others only roughly (a circle's
    feature home 5-14 sigma off on the paper's arcs), so more may exceed the
    cut; the refit from the rest judges them again.  A looser cut (10 sigma)
    kept a pair point 6 mm off among the paper's 4 (7.5-9 sigma from the
    3-point frame of the others), and the fit without it was never tried.
    """
    order = np.argsort(np.argsort(-e2, kind="stable"), kind="stable")  # 0 for the worst
    return (e2 <= chi2_dist.ppf(QUANTILE, 3)) | (order >= most)


def determined(obs: Sequence[Any], fitted: Sequence[int], features: Iterable[str]) -> bool:
    """Whether positioner touches ``obs`` still fit a known-angle model of ``features``: 3 on every fitted axis
    block, and every feature touched."""
    return {o.feature for o in obs} == set(features) and all(sum(o.block == k for o in obs) >= 3 for k in fitted)


def _refine(model: Any, axes: list[Any], obs_by_block: dict[int, list[Any]], links: dict[str, int],
            best_loss: float, chi2_all: float) -> tuple[Any, Any, float] | None:
    """(model, solution, bounded loss) of the touches that agree, refined from the axis lines ``axes``,
    when its bounded loss over all touches is below ``best_loss`` and the touches kept are consistent
    (:func:`kept_consistent`, against ``chi2_all``, the ordinary fit's chi-square); else None.

    The model's ``obs`` are the touches kept."""
    obs, fitted = list(model.obs), list(model.fitted)
    cls = type(model)
    feats = {f: np.median(_homes(axes, obs, links, fitted, f), axis=0) for f in model.feature_names}
    trial = cls(axes, feats, obs, links, fitted)
    e2 = _errors(trial, trial.x0())
    most = max(1, int(MAX_LEFT_OUT * len(obs)))
    keep = first_cut(e2, most)
    cut = chi2_dist.ppf(QUANTILE, 3)
    best: tuple[Any, Any, float] | None = None
    for _ in range(4):
        use = [o for o, k in zip(obs, keep) if k]
        if len(obs) - len(use) > most or 3 * len(use) <= model.n_params or not determined(use, fitted, model.feature_names):
            break
        sub = cls(axes, {f: feats[f] for f in model.feature_names}, use, links, fitted)
        fit = least_squares(sub.residuals, sub.x0(), jac=sub.jacobian, method="lm", xtol=1e-12, ftol=1e-12, gtol=1e-12)
        axes, feats = sub.unpack(fit.x)
        every = cls(axes, feats, obs, links, fitted)
        e2 = _errors(every, every.x0())
        loss = bounded_loss(e2)
        # the touches kept must agree within touch_sigma: when every touch is noisier than the session
        # says (a wrong touch_sigma, not a typo) no subset does, and the ordinary fit stays
        kept = 2 * float(fit.cost)
        if loss < best_loss and kept_consistent(kept, sub.points.size - sub.n_params, chi2_all - kept, len(obs) - len(use)):
            best = (sub, fit, loss)
            best_loss = loss
        new_keep = e2 <= cut
        if np.array_equal(new_keep, keep):
            break
        keep = new_keep
    return best


# -- pairs: candidate rigid frames from 3 points -----------------------------------------------


def robust_rigid(slave: Array, master: Array, sigma2: Array, fit: Any) -> tuple[Any, Array]:
    """The rigid fit of the points that agree, when the ordinary weighted fit ``fit`` is inconsistent.

    Parameters
    ----------
    slave, master : arrays, shape (n, 3)
        The pair's readings; ``sigma2`` (n,) the variance of ``T slave - master``.
    fit : core.geometry.fitting.RigidFit
        The ordinary weighted fit of all points.

    Returns
    -------
    (fit, keep)
        ``keep`` (n,) marks the points the returned fit uses.  The ordinary
        fit and all points when it is consistent (clean data keep it exactly)
        or when no candidate does better.  Else, candidate frames from
        :func:`candidate_triples` of the points (a rigid fit of 3 points
        each) are scored by the bounded loss of all points; the supporters of
        the best one and of its nearest rivals (within one capped point,
        rejecting other points) are refitted (weighted Kabsch) and the
        selection repeated until stable; the lowest bounded loss wins, unless
        another choice of points left out is consistent too and nearly as good
        (within :data:`MARGIN`): then none can be singled out and the
        ordinary fit stays.  The result is kept when it leaves out at most
        :data:`MAX_LEFT_OUT` of the points (at least one), the kept points are
        consistent (:func:`kept_consistent`), and its bounded loss beats the ordinary fit's; its
        ``residuals`` cover every point (the left-out ones keep their full
        residual).
    """
    n = len(slave)
    every = np.ones(n, bool)
    e2 = fit.residuals**2 / sigma2
    chi2_all = float(np.sum(e2))  # the ordinary fit's chi-square
    if n < 4 or not inconsistent(chi2_all, 3 * n - 6):
        return fit, every
    best_loss = bounded_loss(e2)
    cands = []  # (bounded loss, each point's e2, rejected points), as axis_candidates' for rivals()
    for trip in candidate_triples(np.arange(n, dtype=float)):
        idx = list(trip)
        try:
            f3 = fit_rigid(slave[idx], master[idx])
        except CalibrationError:
            continue
        e2 = _rigid_e2(f3.transform, slave, master, sigma2)
        cands.append((bounded_loss(e2), e2, e2 > (2 * CAP_SIGMA) ** 2))
    if not cands:
        return fit, every
    cands.sort(key=lambda c: c[0])
    # the best-supported frame, then its rivals (as robust_refit's circles)
    fits = [f for f in (_refine_rigid(slave, master, sigma2, fit, cands[i][1], best_loss, chi2_all) for i in [0] + rivals(cands))
            if f is not None]
    if not fits:
        return fit, every
    best = min(fits, key=lambda f: f[2])
    if several_choices(fits, lambda f: f[1].tobytes()):
        return fit, every  # several choices of points leave the rest consistent: none can be singled out
    return best[0], best[1]


def _refine_rigid(slave: Array, master: Array, sigma2: Array, fit: Any, e2: Array, best_loss: float,
                  chi2_all: float) -> tuple[Any, Array, float] | None:
    """(fit, keep, bounded loss) of the points that agree with a start whose errors are ``e2``, when its bounded loss
    is below ``best_loss`` and the points kept are consistent (:func:`kept_consistent`); else None (see
    :func:`robust_rigid`)."""
    n = len(slave)
    most = max(1, int(MAX_LEFT_OUT * n))
    keep = first_cut(e2, most)
    cut = chi2_dist.ppf(QUANTILE, 3)
    best: tuple[Any, Array, float] | None = None
    for _ in range(4):
        if n - keep.sum() > most or keep.sum() < 3:
            break
        try:
            sub = rigid_without(slave, master, sigma2, keep)
        except CalibrationError:
            break
        e2 = sub.residuals**2 / sigma2
        loss = bounded_loss(e2)
        kept = float(np.sum(e2[keep]))
        if loss < best_loss and kept_consistent(kept, 3 * int(keep.sum()) - 6, chi2_all - kept, n - int(keep.sum())):
            best = (sub, keep.copy(), loss)
            best_loss = loss
        new_keep = e2 <= cut
        if np.array_equal(new_keep, keep):
            break
        keep = new_keep
    return best


def rigid_without(slave: Array, master: Array, sigma2: Array, keep: NDArray[np.bool_]) -> RigidFit:
    """The weighted rigid fit of the points ``keep`` marks, with the residuals of every point (those left out keep
    their full residual); raises :class:`~core.errors.CalibrationError` when the points kept cannot fix a frame."""
    T = fit_rigid(slave[keep], master[keep], weights=1.0 / sigma2[keep]).transform
    return RigidFit(T, np.linalg.norm(slave @ T[:3, :3].T + T[:3, 3] - master, axis=1))


def _rigid_e2(T: Array, slave: Array, master: Array, sigma2: Array) -> Array:
    return np.sum((slave @ T[:3, :3].T + T[:3, 3] - master) ** 2, axis=1) / sigma2
