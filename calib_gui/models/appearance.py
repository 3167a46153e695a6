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

from calib_gui.core_text import shown, word
from calib_gui.tr import tr
from core.model.provenance import split_fields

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
            return tr("The file's value is bad ({0}): type a new one (the file is unchanged until you save)").format(shown(mark))
        if self._missing(touch, col):
            if col.unit:
                return tr("Missing: type a number in {0} (this touch is left out until then)").format(col.unit)
            return tr("Missing: type a number (this touch is left out until then)")
        if col.kind == "text":
            problems = self.problems_at(row)
            return "\n".join(problems) if problems else None
        if col.kind == "residual":
            r = self.row_state(row)[0]
            L = self.ctl.session.units.length
            if r is None:
                if not touch.enabled:
                    return tr("Not used: this touch is disabled")
                problems = self.problems_at(row)
                return tr("Not used: {0}").format(problems[0] if problems else tr("its calibration is not solved"))
            sigma = self.touch_sigma(touch)
            d = self.diagnostic(row)
            if d is not None:
                return self.diagnostic_tooltip(d, r, sigma, touch.alignment)
            text = tr("Residual {0:.3f} {1} = {2:.1f} sigma (touch sigma {3:g} {1}, {4})").format(
                r, L, r / sigma, sigma, word(touch.alignment))
            if self.is_outlier(row):
                text += "\n" + tr("Unusually large (> {0:g} sigma): re-check this touch or untick 'enabled'").format(OUTLIER_SIGMAS)
            return text
        if col.kind == "alignment" and touch.aligned_at:
            return tr("Laser-confirmed at {0}").format(touch.aligned_at)
        return None

    def diagnostic_tooltip(self, d: Any, r: float, sigma: float, alignment: str) -> str:
        L = self.ctl.session.units.length
        z = (tr("not testable (the fit follows this touch exactly)") if d.normalised is None
             else tr("{0:.1f} sigma (normalised)").format(d.normalised))
        approx = tr(" (approximate: equal leverage assumed)") if d.approximate else ""
        if d.outlier:
            lines = [tr("{0} Outlier: {1}{2}").format(OUTLIER_MARK, z, approx)]
        elif d.suspect:
            without = "" if d.normalised is None or abs(d.normalised - d.normalised_clean) <= 0.05 else tr(" once the outliers are left out")
            lines = [tr("{0} Suspect: {1:.1f} sigma (normalised){2}{3}").format(SUSPECT_MARK, d.normalised_clean, without, approx),
                     tr("(not flagged as an outlier: about 1 touch in 370 is this far by chance)")]
        elif d.normalised is not None and d.normalised_clean is not None and abs(d.normalised - d.normalised_clean) > 0.05:
            lines = [tr("Normalised residual {0:.1f} sigma with the outliers in the fit, {1:.1f} sigma without them: "
                        "not an outlier itself{2}").format(d.normalised, d.normalised_clean, approx)]
        else:
            lines = [tr("Normalised residual {0}{1}").format(z, approx)]
        if d.loo_error:
            lines.append(tr("Leaving it out: the fit cannot be solved ({0})").format(shown(d.loo_error)))
        elif d.loo and "unmeasured" in d.loo:
            lines.append(tr("Leaving it out: its influence on the result is not measured ({0})").format(shown(d.loo["unmeasured"])))
        elif d.loo:
            lines.append(tr("Leaving it out {0}").format(self.loo_text(d.loo)))
            p = d.loo.get("p")
            if d.outlier and p is not None:
                lines.append(tr("Without it the fit is consistent (p {0:.2g})").format(p) if p >= 0.01
                             else tr("Without it the fit is still inconsistent (p {0:.2g})").format(p))
        lines.append(tr("Residual {0:.3f} {1} (touch sigma {2:.3g} {1}, {3})").format(r, L, sigma, word(alignment)))
        results = self.ctl.results
        if results is not None and d.where in results.left_out:
            lines.append(tr("Left out of the fit: the results are those of the other touches"))
            if d.outlier:
                lines.append(tr("Re-check this touch"))
        elif d.outlier:
            lines.append(tr("Re-check this touch, or untick 'enabled' to leave it out"))
        return "\n".join(lines)

    def row_header(self, section: int, role: int) -> Any:
        """The vertical header of a row: its number, the diagnostics' flag (visible when the residual
        column is scrolled away) and the recorded-from-the-controller mark; None for other roles."""
        mark = {"outlier": OUTLIER_MARK, "suspect": SUSPECT_MARK}.get(self.flag(section), "")
        touch = self.touches[section]
        recorded = getattr(touch, "source", None) is not None
        if role == Qt.ItemDataRole.DisplayRole:
            return (f"{mark} {section + 1}" if mark else str(section + 1)) + (f" {SOURCE_MARK}" if recorded else "")
        if role != Qt.ItemDataRole.ToolTipRole or not (recorded or mark):
            return None
        lines = []
        if mark:
            d = self.diagnostic(section)
            if d is not None and d.normalised is not None:
                z = d.normalised if d.outlier else d.normalised_clean
                lines.append(tr("{0}: {1:.1f} sigma (normalised); see its residual").format(word(d.flag).capitalize(), z))
            else:
                lines.append(tr("Unusually large residual; see its residual"))
        if touch.source == "controller":
            lines.append(tr("Read from the robot controller (Record touch); a value typed over a read one counts as typed"))
        elif recorded:
            read, typed = split_fields(touch)
            lines.append(tr("Read from the robot controller: {0}; typed: {1}").format(
                ", ".join(map(word, read)), ", ".join(map(word, typed))))
        return "\n".join(lines)
