"""The pass/fail verdict of a positioner's fitted link geometry against its nominals.

A session positioner may carry ``nominal: {link_length, axis_angle, common_normal}``
and ``tolerance: {<same keys>}``.  :func:`tolerance_of` is the one rule for
reading a tolerance (the export, the report and the GUI all use it);
:func:`nominal_checks` gives every check's verdict.
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from core.note import Note

#: The quantities a positioner's nominals and tolerances may name.
NOMINAL_KEYS = ("link_length", "axis_angle", "common_normal")


@dataclass(frozen=True)
class NominalCheck:
    """A fitted quantity against its nominal (session units; angles in the session's angle unit).

    ``criterion`` says how ``passed`` was decided: a tolerance from the session
    (``positioners[i].tolerance.<key>``), else |deviation| <= 3 sigma; ``passed``
    is None when neither is available.
    """

    positioner: str
    key: str
    nominal: float
    actual: float | None
    sigma: float | None
    tolerance: float | None
    criterion: str
    passed: bool | None

    @property
    def deviation(self) -> float | None:
        return None if self.actual is None else self.actual - self.nominal

    def to_dict(self) -> dict[str, Any]:
        return {"positioner": self.positioner, "quantity": self.key, "nominal": self.nominal, "actual": self.actual,
                "deviation": self.deviation, "sigma": self.sigma, "tolerance": self.tolerance,
                "criterion": self.criterion, "passed": self.passed}


def _number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def tolerances(pos: Any, keys: Sequence[str], where: str = "positioner") -> tuple[dict[str, float | int], list[str]]:
    """The usable tolerances ``pos.extra['tolerance'][key]`` of a session positioner, and what was refused.

    Parameters
    ----------
    pos : core.model.session.Positioner
    keys : sequence of str
        The quantities asked for (e.g. the keys of ``pos.nominal``).
    where : str
        The positioner's session path for the messages, e.g. ``positioners[0]``.

    Returns
    -------
    (tolerances, problems)
        ``tolerances[key]``: a positive finite number (int or float, as in the
        session) for each usable entry; ``problems``: one message per entry that
        is ignored (the tolerance is not a mapping; a value is not a positive
        number), in the order of ``keys``.
    """
    raw = pos.extra.get("tolerance", {})
    if not isinstance(raw, dict):
        return {}, [Note("{0}.tolerance: expected a mapping of quantity: tolerance, ignored", where)]
    good: dict[str, float | int] = {}
    problems: list[str] = []
    for key in keys:
        tol = raw.get(key)
        if tol is None:
            continue
        if _number(tol) and tol > 0:
            good[key] = tol
        else:
            problems.append(Note("{0}.tolerance.{1}: must be a positive number, got {2!r}; ignored", where, key, tol))
    return good, problems


def tolerance_of(pos: Any, key: str) -> float | None:
    """The usable tolerance of ``key`` (None: none given, or refused by :func:`tolerances`)."""
    tol = tolerances(pos, (key,))[0].get(key)
    return None if tol is None else float(tol)


def nominal_checks(results: Any) -> tuple[list[NominalCheck], list[str]]:
    """Pass/fail of every nominal of every solved positioner of ``results`` (a :class:`core.solve.Results`).

    Returns (checks, warnings); the warnings name each tolerance that was
    refused (:func:`tolerances`).
    """
    s = results.session
    ang = 1.0 / s.units.angle_to_rad
    checks: list[NominalCheck] = []
    warnings: list[str] = []
    for idx, p in results.positioners:
        pos = s.positioners[idx]
        tols, problems = tolerances(pos, list(pos.nominal), f"positioners[{idx}]")
        warnings += problems
        sg = p.sigma or {}
        values = {"link_length": (p.link_length, sg.get("link_length")),
                  "axis_angle": (None if p.axis_angle is None else p.axis_angle * ang,
                                 None if sg.get("axis_angle") is None else sg["axis_angle"] * ang),
                  "common_normal": (p.common_normal, None)}
        for key, nominal in pos.nominal.items():
            actual, sigma = values.get(key, (None, None))
            tol = tols.get(key)
            if actual is None:
                crit, ok = (Note("not computed"), None)
            elif tol is not None:
                crit, ok = (Note("|deviation| <= {0:g} (tolerance)", tol), abs(actual - nominal) <= tol)
            elif sigma:
                crit, ok = (Note("|deviation| <= 3 sigma (no tolerance given)"), abs(actual - nominal) <= 3 * sigma)
            else:
                crit, ok = (Note("no tolerance and no sigma"), None)
            checks.append(NominalCheck(p.name, key, float(nominal), actual, sigma, tol, crit, ok))
    return checks, warnings


def checks_verdict(checks: list[NominalCheck]) -> str:
    """``"pass"``, ``"fail"`` or ``"no checks defined"`` (no check had a criterion to decide it)."""
    decided = [c.passed for c in checks if c.passed is not None]
    if not decided:
        return "no checks defined"
    return "pass" if all(decided) else "fail"
