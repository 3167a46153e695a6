"""The chi-square distribution as the fits use it: ``sf``, ``cdf``, ``ppf``, ``isf``, ``logsf``.

Thin wrappers over ``scipy.special`` (``chdtrc``, ``chdtr``, ``chdtri``), the functions
``scipy.stats.chi2`` itself evaluates; importing ``scipy.stats`` would add about 0.3 s to
every ``basecal`` start.  ``dof`` must be at least 1 (the callers check it).
"""
from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from scipy.special import chdtr, chdtrc, chdtri


def sf(x: float, dof: float) -> float:
    """P(X > x) for X ~ chi2(dof)."""
    return float(chdtrc(dof, x))


def sf_many(x: Sequence[float], dof: Sequence[float]) -> list[float]:
    """:func:`sf` of each (x, dof) pair in one call of the same function (equal to one call each, bit for bit)."""
    return chdtrc(np.asarray(dof, dtype=np.float64), np.asarray(x, dtype=np.float64)).tolist() if len(x) else []


def cdf(x: float, dof: float) -> float:
    """P(X <= x)."""
    return float(chdtr(dof, x))


def isf(p: float, dof: float) -> float:
    """The x with P(X > x) = p."""
    return float(chdtri(dof, p))


def ppf(q: float, dof: float) -> float:
    """The x with P(X <= x) = q (the q quantile)."""
    return float(chdtri(dof, 1.0 - q))


def logsf(x: float, dof: float) -> float:
    """log P(X > x) (-inf when it underflows)."""
    p = sf(x, dof)
    return math.log(p) if p > 0 else -math.inf
