"""Unit slips read from the geometry: degrees typed in a ``rad`` session, radians in a ``deg`` one,
millimetres under ``length: m`` and metres under ``length: mm``.

A slipped unit often still solves, and for lengths it can even look consistent (a touch sigma of 0.3
"m" hides a millimetre session), so the check looks at what the numbers say about a robot cell:

* angles: a positioner whose fit is inconsistent (chi-square beyond the 0.999 quantile) and whose
  joint values are all larger than 2*pi in magnitude somewhere (``rad`` session) or all within
  +-2*pi (``deg`` session: arcs of a few degrees) is refitted with the values read in the other
  unit; when that refit is consistent the slip is named with both chi-squares;
* lengths: a cell whose coordinates reach beyond :data:`MAX_CELL_M` (50 m: no robot cell is that
  large) in a session whose unit is not mm, or whose coordinates all stay within
  :data:`MIN_CELL_MM` (10 mm: no robot reaches only that far) in a mm session.
"""
from __future__ import annotations

import copy
import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from core.calibration.chi2 import ppf
from core.calibration.positioner import calibrate_positioner
from core.model.session import Session, Units
from core.note import Note

#: Coordinates beyond this (in metres) are not a robot cell: the lengths are in a smaller unit.
MAX_CELL_M = 50.0
#: Coordinates all within this (in millimetres) are not a robot cell: the lengths are in a larger unit.
MIN_CELL_MM = 10.0
#: The chi-square quantile the refit is tested against (the verdict's).
QUANTILE = 0.999


@dataclass(frozen=True)
class UnitSlip:
    """One unit the numbers contradict (``where`` = ``units.angle`` / ``units.length`` or a positioner)."""

    where: str
    kind: str  # angle | length
    typed: str  # the unit the values look like
    declared: str  # the unit the session says
    message: str

    def to_dict(self) -> dict[str, Any]:
        return {"where": self.where, "kind": self.kind, "typed": self.typed, "declared": self.declared,
                "message": self.message}


def _coordinates(session: Session) -> list[float]:
    out: list[float] = []
    for pos in session.positioners:
        for axis in pos.axes:
            out += [abs(float(v)) for t in axis.touches if t.enabled and t.is_complete() for v in t.xyz]
    for pair in session.pairs:
        out += [abs(float(v)) for t in pair.touches if t.enabled and t.is_complete() for v in (*t.master, *t.slave)]
    return [v for v in out if math.isfinite(v)]


def length_slips(session: Session) -> list[UnitSlip]:
    """Lengths implausible for a robot cell in the session's unit (see the module docstring)."""
    values = _coordinates(session)
    if not values:
        return []
    to_mm = session.units.length_to_mm
    big_mm = max(values) * to_mm
    L = session.units.length
    if big_mm > MAX_CELL_M * 1000.0 and L != "mm":
        if L == "m":
            text = Note("lengths look like mm but the session says {0}: coordinates reach {1:,.0f} {0}, implausible for a "
                        "robot cell (> {2:g} m)", L, max(values), MAX_CELL_M)
        else:
            text = Note("lengths look like mm but the session says {0}: coordinates reach {1:,.0f} {0} ({2:,.0f} m), "
                        "implausible for a robot cell (> {3:g} m)", L, max(values), big_mm / 1000.0, MAX_CELL_M)
        return [UnitSlip("units.length", "length", "mm", L, text)]
    if big_mm < MIN_CELL_MM and L == "mm":
        return [UnitSlip("units.length", "length", "m", L,
                         Note("lengths look like m but the session says mm: every coordinate is within {0:.3g} mm, "
                              "implausible for a robot cell (a reach of less than {1:g} mm)", max(values), MIN_CELL_MM))]
    return []


def _chi2(session: Session, index: int) -> tuple[float, int] | None:
    fit, _w, errors = calibrate_positioner(session.positioners[index], session, f"positioners[{index}]")
    if fit is None or errors or fit.dof <= 0 or fit.chi2 is None:
        return None
    return float(fit.chi2), int(fit.dof)


def _consistent(chi2: float, dof: int) -> bool:
    return dof <= 0 or chi2 <= ppf(QUANTILE, dof)


def angle_slips(session: Session, results: Any) -> list[UnitSlip]:
    """Positioners whose joint values are in the other angle unit (see the module docstring)."""
    out: list[UnitSlip] = []
    declared = session.units.angle
    other = "deg" if declared == "rad" else "rad"
    for idx, fit in results.positioners:
        if fit.dof <= 0 or fit.chi2 is None or _consistent(fit.chi2, fit.dof):
            continue
        joints = [abs(float(v)) for a in session.positioners[idx].axes for t in a.touches if t.enabled and t.is_complete()
                  for v in t.joints]
        if not joints:
            continue
        looks_other = max(joints) > 2 * math.pi if declared == "rad" else max(joints) <= 2 * math.pi
        if not looks_other:
            continue
        trial = copy.copy(session)
        trial.units = Units(session.units.length, other)
        refit = _chi2(trial, idx)
        if refit is None or not _consistent(*refit):
            continue
        why = (Note("joint values up to {0:.4g} exceed 2*pi", max(joints)) if declared == "rad"
               else Note("every joint value is within +-2*pi (arcs of a few degrees)"))
        looks = Note("degrees") if other == "deg" else Note("radians")
        out.append(UnitSlip(f"positioners[{idx}]", "angle", other, declared,
                            Note("{0}: joint values look like {1} but the session says {2} ({3}): refit with {4} is "
                                 "consistent (chi2 {5:.0f} / {6})", fit.name, looks, declared, why, other, refit[0], refit[1])))
    return out


def unit_slips(session: Session, results: Any) -> list[UnitSlip]:
    """Every unit slip of ``session`` (solved as ``results``), lengths first."""
    return length_slips(session) + angle_slips(session, results)


def slip_messages(slips: Iterable[UnitSlip]) -> list[str]:
    return [s.message for s in slips]
