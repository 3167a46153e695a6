"""How a point table's cells look: residual flags, tints and tooltips, from the results and the diagnostics.

:class:`CellAppearance` is a mixin of :class:`~calib_gui.models.point_tables.PointTableModel`
(it needs the model's ``ctl``, ``ref``, ``touches``, ``residual``,
``touch_sigma``, ``loo_text`` and ``where``).  A paint asks for a row's
residual, diagnostic and flag several times per cell, so they are cached per
row until :meth:`CellAppearance.forget_row_states` (every controller
notification calls it); only the rows asked for (the visible ones) are computed.
"""
from __future__ import annotations

from typing import Any

from PySide6.QtCore import Qt
from PySide6.QtGui import QBrush

from calib_gui.core_text import shown

from ..session.document import get_field
from .cells import (
    INVALID_BG,
    MISSING_BG,
    OUTLIER_BG,
    OUTLIER_MARK,
    OUTLIER_SIGMAS,
    SOURCE_MARK,
    SUSPECT_BG,
    SUSPECT_MARK,
    Column,
)
from .marks import MARKS

__all__ = ["CellAppearance"]


class CellAppearance:
    """Residual flags, backgrounds and tooltips of a point table's cells."""

    ctl: Any
    ref: Any
    touches: list[Any]
    residual: Any
    touch_sigma: Any
    loo_text: Any
    where: Any
    _state: dict[int, tuple[float | None, Any, str]] | None = None

    def forget_row_states(self) -> None:
        """Drop the cached row states (results, diagnostics or rows changed)."""
        self._state = None

    def problems_at(self, row: int, incomplete: bool = True) -> list[str]:
        """Problems of a row's touch; ``incomplete=False`` leaves out 'incomplete' (its yellow cells say it)."""
        where = self.ref.touch_where(row)
        res = self.ctl.results
        out = [shown(m) for w, m in self.ctl.problems if w == where]
        if res is not None:
            out += [shown(p.message) for p in res.warnings if p.where == where and (incomplete or p.code != "incomplete_touch")]
        return out

    def row_state(self, row: int) -> tuple[float | None, Any, str]:
        """(residual, diagnostic, flag) of a row, from a cache that every controller notification clears
        (a paint asks for them several times per cell)."""
        if not 0 <= row < len(self.touches):
            return None, None, ""
        if self._state is None:
            self._state = {}  # filled per row as asked: a paint asks for the visible rows only
        got = self._state.get(row)
        if got is None:
            got = self._state[row] = self._compute_state(row)
        return got

    def _compute_state(self, row: int) -> tuple[float | None, Any, str]:
        touch = self.touches[row]
        r = self.residual(row)
        if r is None or not touch.enabled:
            return r, None, ""
        d = self.ctl.touch_diagnostic(self.where(row))
        if d is not None:
            return r, d, d.flag
        return r, None, "outlier" if r > OUTLIER_SIGMAS * self.touch_sigma(touch) else ""

    def diagnostic(self, row: int) -> Any:
        """The :class:`core.analysis.diagnostics.TouchDiagnostic` of a used touch (None: disabled, unsolved, not diagnosed yet)."""
        return self.row_state(row)[1]

    def flag(self, row: int) -> str:
        """``outlier``, ``suspect`` or ``""`` by the diagnostics; without them ``outlier`` for a residual
        over :data:`OUTLIER_SIGMAS` touch sigmas (the fallback)."""
        return self.row_state(row)[2]

    def is_outlier(self, row: int) -> bool:
        return self.flag(row) == "outlier"

    def _missing(self, touch: Any, col: Column) -> bool:
        return col.kind == "number" and get_field(touch, col.key) is None

    def background(self, touch: Any, row: int, col: Column) -> QBrush | None:
        if MARKS.message(self.ctl.session, touch, col.key):
            return QBrush(INVALID_BG)
        if self._missing(touch, col):
            return QBrush(MISSING_BG)
        if col.kind == "residual":
            flag = self.flag(row)
            if flag:
                return QBrush(OUTLIER_BG if flag == "outlier" else SUSPECT_BG)
        if col.kind == "text" and self.problems_at(row, incomplete=False):
            return QBrush(INVALID_BG)  # not for a touch still to record (a planned row): not an error
        return None

    def tooltip(self, touch: Any, row: int, col: Column) -> str | None:
        mark = MARKS.message(self.ctl.session, touch, col.key)
        if mark:
            return f"The file's value is bad ({mark}): type a new one (the file is unchanged until you save)"
        if self._missing(touch, col):
            return f"Missing: type a number{f' in {col.unit}' if col.unit else ''} (this touch is left out until then)"
        if col.kind == "text":
            problems = self.problems_at(row)
            return "\n".join(problems) if problems else None
        if col.kind == "residual":
            r = self.row_state(row)[0]
            L = self.ctl.session.units.length
            if r is None:
                if not touch.enabled:
                    return "Not used: this touch is disabled"
                problems = self.problems_at(row)
                return "Not used: " + (problems[0] if problems else "its calibration is not solved")
            sigma = self.touch_sigma(touch)
            d = self.diagnostic(row)
            if d is not None:
                return self.diagnostic_tooltip(d, r, sigma, touch.alignment)
            text = f"Residual {r:.3f} {L} = {r / sigma:.1f} sigma (touch sigma {sigma:g} {L}, {touch.alignment})"
            if self.is_outlier(row):
                text += f"\nUnusually large (> {OUTLIER_SIGMAS:g} sigma): re-check this touch or untick 'enabled'"
            return text
        if col.kind == "alignment" and touch.aligned_at:
            return f"Laser-confirmed at {touch.aligned_at}"
        return None

    def diagnostic_tooltip(self, d: Any, r: float, sigma: float, alignment: str) -> str:
        L = self.ctl.session.units.length
        z = "not testable (the fit follows this touch exactly)" if d.normalised is None else f"{d.normalised:.1f} sigma (normalised)"
        approx = " (approximate: equal leverage assumed)" if d.approximate else ""
        if d.outlier:
            lines = [f"{OUTLIER_MARK} Outlier: {z}{approx}"]
        elif d.suspect:
            without = "" if d.normalised is None or abs(d.normalised - d.normalised_clean) <= 0.05 else " once the outliers are left out"
            lines = [f"{SUSPECT_MARK} Suspect: {d.normalised_clean:.1f} sigma (normalised){without}{approx}",
                     "(not flagged as an outlier: about 1 touch in 370 is this far by chance)"]
        elif d.normalised is not None and d.normalised_clean is not None and abs(d.normalised - d.normalised_clean) > 0.05:
            lines = [f"Normalised residual {d.normalised:.1f} sigma with the outliers in the fit, "
                     f"{d.normalised_clean:.1f} sigma without them: not an outlier itself{approx}"]
        else:
            lines = [f"Normalised residual {z}{approx}"]
        if d.loo_error:
            lines.append(f"Leaving it out: the fit cannot be solved ({d.loo_error})")
        elif d.loo:
            lines.append("Leaving it out " + self.loo_text(d.loo))
            p = d.loo.get("p")
            if d.outlier and p is not None:
                lines.append(f"Without it the fit is {'consistent' if p >= 0.01 else 'still inconsistent'} (p {p:.2g})")
        lines.append(f"Residual {r:.3f} {L} (touch sigma {sigma:.3g} {L}, {alignment})")
        if d.outlier:
            lines.append("Re-check this touch, or untick 'enabled' to leave it out")
        return "\n".join(lines)

    def row_header(self, section: int, role: int) -> Any:
        """The vertical header of a row: its number, the diagnostics' flag (visible when the residual
        column is scrolled away) and the recorded-from-the-controller mark; None for other roles."""
        mark = {"outlier": OUTLIER_MARK, "suspect": SUSPECT_MARK}.get(self.flag(section), "")
        recorded = self.touches[section].source == "controller"
        if role == Qt.ItemDataRole.DisplayRole:
            return (f"{mark} {section + 1}" if mark else str(section + 1)) + (f" {SOURCE_MARK}" if recorded else "")
        if role == Qt.ItemDataRole.ToolTipRole and recorded and not mark:
            return "Read from the robot controller (Record touch); typed values can still correct it"
        if role == Qt.ItemDataRole.ToolTipRole and mark:
            d = self.diagnostic(section)
            if d is not None and d.normalised is not None:
                z = d.normalised if d.outlier else d.normalised_clean
                return f"{d.flag.capitalize()}: {z:.1f} sigma (normalised); see its residual"
            return "Unusually large residual; see its residual"
        return None
