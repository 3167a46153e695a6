"""The batched chi-square helpers equal the one-at-a-time functions bit for bit (they feed byte-compared outputs)."""
from __future__ import annotations

from core.analysis.statistics import chi2_z, chi2_z_many, loo_fit_stats, loo_fit_stats_many
from core.calibration import chi2 as chi2_dist

# ordinary values, a gross error whose tail underflows (the log-tail and cube-root branches), zero
STATS = [0.0, 0.3, 2.7, 11.3, 40.0, 800.0, 5.0e5, 3.2, None, 7.0]
DOFS = [3, 1, 2, 3, 3, 3, 3, 0, 3, 2]


def test_chi2_z_many_is_chi2_z_one_at_a_time() -> None:
    got = chi2_z_many(STATS, DOFS)
    want = [None if x is None or d < 1 else chi2_z(x, d) for x, d in zip(STATS, DOFS)]
    assert got == want  # exact equality, None where untestable
    assert got[-3] is None and got[-2] is None and got[5] is not None and got[6] is not None


def test_sf_many_and_loo_fit_stats_many_are_the_scalar_calls() -> None:
    pairs = [(x, d) for x, d in zip(STATS, DOFS) if x is not None and d >= 1]
    xs, ds = [x for x, _ in pairs], [d for _, d in pairs]
    assert chi2_dist.sf_many(xs, ds) == [chi2_dist.sf(x, d) for x, d in pairs]
    assert chi2_dist.sf_many([], []) == []
    # a fit left with no degrees of freedom has no p-value
    assert loo_fit_stats_many(xs + [3.2], ds + [0]) == [loo_fit_stats(x, d) for x, d in pairs] + [{"chi2": 3.2, "dof": 0, "p": None}]
