"""Diagnostics panel: geometry warnings, outliers, the paper's solutions and the validation checks.

A thin view of :class:`core.analysis.diagnostics.Diagnostics` (``set_diagnostics``);
it computes nothing itself.  Flagged touches are highlighted in the touch
table (tint and the word in the Flag column); clicking a touch row emits
:attr:`DiagnosticsPanel.touchClicked`, double-clicking it (or Enter)
:attr:`DiagnosticsPanel.touchActivated`, with its session path (e.g.
``positioners[0].axes[1].touches[2]``) so the tab can select that row of its
point table.  A ``prefix`` shows one part of the session (the positioner
tab shows only its own positioner, the multi-robot tab one pair).  With
``lazy`` set, diagnostics given while the panel is hidden are drawn when it
is next shown (a hidden panel costs nothing per edit).
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from PySide6.QtCore import Qt, Signal
from PySide6.QtGui import QBrush, QColor
from PySide6.QtWidgets import (
    QAbstractItemView,
    QGroupBox,
    QHeaderView,
    QLabel,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from calib_gui.core_text import shown, word
from calib_gui.tr import QT_TR_NOOP, tr
from core.analysis.diagnostics import Diagnostics
from core.model.paths import SessionPath

from ..session.document import describe_where
from .common import scrolling_body

PM = "\u00b1"
OUTLIER_BG = QColor("#ffcdd2")
SUSPECT_BG = QColor("#fff3c4")
WARN_STYLE = "color: #7a4f00;"
OK_STYLE = "color: #1b5e20;"
BAD_STYLE = "color: #8e1b1b;"

TOUCH_COLUMNS = (QT_TR_NOOP("Touch"), QT_TR_NOOP("Label"), QT_TR_NOOP("Residual"), QT_TR_NOOP("Normalised"), QT_TR_NOOP("Flag"),
                 QT_TR_NOOP("LOO shift"), QT_TR_NOOP("LOO rotation"), QT_TR_NOOP("Fit without it"))
SOLUTION_COLUMNS = (QT_TR_NOOP("Axis"), QT_TR_NOOP("Touches"), QT_TR_NOOP("Origin"), QT_TR_NOOP("Radius"), QT_TR_NOOP("Off fitted axis"))
CHECK_COLUMNS = (QT_TR_NOOP("Check"), QT_TR_NOOP("Label"), QT_TR_NOOP("Measured"), QT_TR_NOOP("Predicted"), QT_TR_NOOP("Distance"),
                 QT_TR_NOOP("Expected (RMS)"), QT_TR_NOOP("Sigmas"))


def _top(where: str) -> str:
    """The positioner or pair a session path is in: ``positioners[0].axes[1].touches[2]`` -> ``positioners[0]``."""
    found = SessionPath.split(where)
    return str(found[0].top) if found is not None else where.split(".")[0]


def _num(v: float | None, digits: int = 3) -> str:
    if v is None:
        return "\u2014"
    if not math.isfinite(v):
        return "\u221e"
    return f"{v:.{digits}f}"


def _vec(v: Sequence[float] | None, digits: int = 3) -> str:
    return "\u2014" if v is None else "(" + ", ".join(f"{x:.{digits}f}" for x in v) + ")"


def _table(columns: Sequence[str], parent: QWidget) -> QTableWidget:
    t = QTableWidget(0, len(columns), parent)
    t.setHorizontalHeaderLabels([tr(c) for c in columns])
    t.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
    t.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
    t.verticalHeader().setVisible(False)
    # sized once per refill (_fit_rows): a ResizeToContents header re-measures every column on each
    # setItem (~0.3 ms each, ~30 ms per refill of a three-robot cell)
    t.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Interactive)
    t.horizontalHeader().setStretchLastSection(True)
    return t


def _fit_rows(t: QTableWidget, max_rows: int = 14) -> None:
    """Columns to their contents; height to show up to ``max_rows`` rows without an inner scroll bar."""
    t.resizeColumnsToContents()
    t.resizeRowsToContents()
    rows = min(t.rowCount(), max_rows)
    # room for a horizontal scroll bar (the wide tables get one in a narrow column)
    h = t.horizontalHeader().sizeHint().height() + 2 * t.frameWidth() + 4 + t.horizontalScrollBar().sizeHint().height()
    h += sum(t.rowHeight(r) for r in range(rows)) if rows else t.verticalHeader().defaultSectionSize()
    t.setMinimumHeight(h)
    t.setMaximumHeight(h if t.rowCount() <= max_rows else 16777215)


def _item(text: str, tip: str = "", bg: QColor | None = None, data: Any = None) -> QTableWidgetItem:
    it = QTableWidgetItem(text)
    it.setFlags(Qt.ItemFlag.ItemIsEnabled | Qt.ItemFlag.ItemIsSelectable)
    if tip:
        it.setToolTip(tip)
    if bg is not None:
        it.setBackground(QBrush(bg))
    if data is not None:
        it.setData(Qt.ItemDataRole.UserRole, data)
    return it


class DiagnosticsPanel(QWidget):
    """Warnings, consistency, outliers / leave-one-out, the paper's solutions and checks."""

    touchActivated = Signal(str)  # session path of a double-clicked touch (or Enter)
    touchClicked = Signal(str)  # session path of a clicked touch

    def __init__(self, parent: QWidget | None = None, units: tuple[str, str] = ("mm", "deg"), lazy: bool = False) -> None:
        super().__init__(parent)
        self.units = units
        self.lazy = lazy
        self._pending: tuple[Any, ...] | None = None
        self.diagnostics: Diagnostics | None = None
        self.session: Any = None
        self.prefix = ""
        lay, body = scrolling_body(self)

        self.empty = QLabel(tr("No diagnostics yet: solve the session first."), body)
        lay.addWidget(self.empty)

        self.warnings_box = QGroupBox(tr("Geometry warnings"), body)
        wl = QVBoxLayout(self.warnings_box)
        self.warnings = QLabel(self.warnings_box)
        self.warnings.setWordWrap(True)
        self.warnings.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        wl.addWidget(self.warnings)
        lay.addWidget(self.warnings_box)

        self.consistency_box = QGroupBox(tr("Consistency with the touch sigma"), body)
        cl = QVBoxLayout(self.consistency_box)
        self.consistency = QLabel(self.consistency_box)
        self.consistency.setWordWrap(True)
        self.consistency.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        cl.addWidget(self.consistency)
        lay.addWidget(self.consistency_box)

        self.touch_box = QGroupBox(tr("Touches: residuals, outliers, leave-one-out"), body)
        tl = QVBoxLayout(self.touch_box)
        self.outliers = QLabel(self.touch_box)
        self.outliers.setWordWrap(True)
        tl.addWidget(self.outliers)
        self.touch_table = _table(TOUCH_COLUMNS, self.touch_box)
        self.touch_table.setWordWrap(False)
        self.touch_table.cellDoubleClicked.connect(self._activated)
        self.touch_table.cellActivated.connect(self._activated)
        self.touch_table.cellClicked.connect(self._clicked)
        tl.addWidget(self.touch_table)
        self.influence = QLabel(self.touch_box)
        self.influence.setWordWrap(True)
        tl.addWidget(self.influence)
        lay.addWidget(self.touch_box)

        self.solutions_box = QGroupBox(tr("The paper's 3-touch solutions (Tables I-III)"), body)
        sl = QVBoxLayout(self.solutions_box)
        self.solution_table = _table(SOLUTION_COLUMNS, self.solutions_box)
        sl.addWidget(self.solution_table)
        self.links = QLabel(self.solutions_box)
        self.links.setWordWrap(True)
        sl.addWidget(self.links)
        lay.addWidget(self.solutions_box)

        self.checks_box = QGroupBox(tr("Validation checks (not used in the fit)"), body)
        kl = QVBoxLayout(self.checks_box)
        self.check_table = _table(CHECK_COLUMNS, self.checks_box)
        kl.addWidget(self.check_table)
        lay.addWidget(self.checks_box)
        lay.addStretch(1)
        self.set_diagnostics(None)

    # -- public ---------------------------------------------------------------------------

    def set_diagnostics(self, diag: Diagnostics | None, units: tuple[str, str] | None = None, prefix: str = "",
                        session: Any = None) -> None:
        """Show ``diag`` (``None`` clears).  ``prefix`` keeps only one part, e.g. ``"positioners[0]"``;
        ``session`` (optional) names places in the operator's words and sets the units.

        With :attr:`lazy` set and the panel hidden, this only notes the arguments.
        """
        if self.lazy and not self.isVisible():
            self._pending = (diag, units, prefix, session)
            return
        self._pending = None
        self.diagnostics = diag
        self.session = session
        if units is not None:
            self.units = units
        elif session is not None:
            self.units = (session.units.length, session.units.angle)
        self.prefix = prefix
        self.empty.setVisible(diag is None)
        for box in (self.warnings_box, self.consistency_box, self.touch_box, self.solutions_box, self.checks_box):
            box.setVisible(diag is not None)
        if diag is None:
            for t in (self.touch_table, self.solution_table, self.check_table):
                t.setRowCount(0)
            return
        self._show_warnings(diag)
        self._show_consistency(diag)
        self._show_touches(diag)
        self._show_solutions(diag)
        self._show_checks(diag)

    def showEvent(self, event: Any) -> None:  # noqa: N802 - Qt name
        super().showEvent(event)
        if self._pending is not None:
            diag, units, prefix, session = self._pending
            self.set_diagnostics(diag, units, prefix, session)

    def place(self, where: str) -> str:
        """``positioners[0].axes[1].touches[2]`` -> ``HBS150 / turn`` when the session is known."""
        found = SessionPath.split(where)
        parent = str(found[0].parent) if found is not None and (found[0].touch is not None or found[0].check is not None) else where
        if self.session is None:
            return where
        return describe_where(self.session, parent)

    def short_place(self, where: str) -> str:
        """:meth:`place` without the part the prefix already says (``tilt`` for ``HBS150 / tilt``)."""
        full = self.place(where)
        if not self.prefix or self.session is None or not self._mine(where):
            return full
        head = self.place(self.prefix)
        if full == head:
            return ""
        return full[len(head) + 3:] if full.startswith(head + " / ") else full

    def _mine(self, where: str) -> bool:
        p = self.prefix
        return not p or where == p or where.startswith(p + ".") or where.startswith(p + "[")

    # -- sections -------------------------------------------------------------------------

    def _show_warnings(self, diag: Diagnostics) -> None:
        ws = [w for w in diag.warnings if self._mine(w.where)]
        self.warnings.setText("\n".join(f"\u26a0 {shown(w.message)}" for w in ws) if ws else tr("None: the touch geometry is sound."))
        self.warnings.setStyleSheet(WARN_STYLE if ws else OK_STYLE)

    def _show_consistency(self, diag: Diagnostics) -> None:
        L = self.units[0]
        lines, bad = [], False
        for c in diag.consistency:
            if not self._mine(c.where):
                continue
            if c.p_upper is None:
                lines.append(f"{c.name}: {shown(c.verdict)}")
                continue
            text = tr("{0}: chi-square {1:.2f} for {2} dof, p = {3:.3g}: {4}").format(c.name, c.chi2, c.dof, c.p_upper, shown(c.verdict))
            if c.residual_sigma is not None:
                text += tr("; touches scatter like {0:.3f} {1} (touch_sigma {2:.3f} {1})").format(c.residual_sigma, L, c.touch_sigma)
            bad |= c.verdict != "consistent"
            lines.append(text)
        self.consistency.setText("\n".join(lines) or "\u2014")
        self.consistency.setStyleSheet(WARN_STYLE if bad else "")

    def _show_touches(self, diag: Diagnostics) -> None:
        L, A = self.units
        # a pair's part includes its slave's track touches when they were fitted with it
        touches = [t for t in diag.touches if self._mine(t.where) or diag.calibration_of(t.where) == self.prefix]
        t = self.touch_table
        t.setRowCount(len(touches))
        for r, d in enumerate(touches):
            bg = OUTLIER_BG if d.outlier else SUSPECT_BG if d.suspect else None
            tip = (tr("normalised {0} sigma (chi-square {1}, {2} dof, p {3})").format(_num(d.normalised, 2), _num(d.chi2, 2), d.dof, _num(d.p, 4))
                   + (tr("; {0} sigma once the outliers are left out").format(_num(d.normalised_clean, 2))
                      if d.normalised_clean is not None else "")
                   + (tr(" (approximate: equal leverage)") if d.approximate else ""))
            loo = d.loo or {}
            without = "\u2014"
            if d.loo_error:
                without = tr("cannot solve: {0}").format(shown(d.loo_error))
            elif loo.get("p") is not None:
                without = tr("chi-square {0:.1f}, p {1:.2g}").format(loo["chi2"], loo["p"])
            normalised = _num(d.normalised, 2)
            if d.normalised is not None and d.normalised_clean is not None and abs(d.normalised - d.normalised_clean) > 0.05:
                normalised += f" \u2192 {d.normalised_clean:.2f}"  # once the outliers are left out
            cells = [self.short_place(d.where), d.label, f"{_num(d.residual)} {L}", normalised, word(d.flag),
                     f"{_num(loo.get('shift'))} {L}" if "shift" in loo else "\u2014",
                     f"{_num(loo.get('rotation'))} {A}" if "rotation" in loo else "\u2014", without]
            for c, text in enumerate(cells):
                # a touch the reported fit cannot do without: why its influence is not shown, on its leave-one-out cells
                cell_tip = tr("Not measured: {0}").format(shown(loo["unmeasured"])) if c in (5, 6) and "unmeasured" in loo else tip
                t.setItem(r, c, _item(text, cell_tip, bg, d.where))
        outl = [d for d in touches if d.outlier]
        sus = [d for d in touches if d.suspect]
        parts = []
        if outl:
            parts.append(tr("Outliers: {0} \u2014 disable them or touch them again.").format(
                ", ".join(tr("{0} ({1} sigma)").format(d.label, _num(d.normalised, 1)) for d in outl)))
        if sus:
            parts.append(tr("Suspect: {0} (the fit is still consistent; about 1 touch in 370 is this far by chance).").format(
                ", ".join(tr("{0} ({1} sigma)").format(d.label, _num(d.normalised_clean, 1)) for d in sus)))
        t.setColumnHidden(0, all(not self.cell_text(t, r, 0) for r in range(t.rowCount())))  # one pair: said above
        _fit_rows(t)
        self.outliers.setText("\n".join(parts) or tr("No outliers."))
        self.outliers.setStyleSheet(BAD_STYLE if outl else WARN_STYLE if sus else OK_STYLE)
        lines = []
        for prefix in sorted({_top(d.where) for d in touches}):
            top = diag.most_influential(prefix + ".")
            if top is not None and self._mine(top.where):
                lines.append(tr("{0}: leaving out {1} moves the result most ({2} {3}, {4} {5}).").format(
                    self.place(prefix), top.label, _num(top.loo["shift"]), L, _num(top.loo["rotation"]), A))
        self.influence.setText("\n".join(lines))
        self.influence.setVisible(bool(lines))

    def _show_solutions(self, diag: Diagnostics) -> None:
        L = self.units[0]
        sols = [s for s in diag.solutions if self._mine(s.where)]
        rows = sum(len(s.solutions) for s in sols)
        t = self.solution_table
        t.setRowCount(rows)
        r = 0
        for s in sols:
            for k, so in enumerate(s.solutions):
                bg = QColor("#eeeeee") if so.error else None
                cells = [f"{s.axis} {k + 1}", "+".join(so.labels), shown(so.error) if so.error else _vec(so.origin), _num(so.radius),
                         f"{_num(so.off_axis)} {L}" if so.off_axis is not None else "\u2014"]
                for c, text in enumerate(cells):
                    t.setItem(r, c, _item(text, tr("spread of {0}'s solutions: {1} {2}").format(s.axis, _num(s.spread), L), bg))
                r += 1
        _fit_rows(t, 20)
        self.solutions_box.setVisible(bool(sols))
        lines = []
        for ls in diag.links:
            if not self._mine(ls.where):
                continue
            vals = ", ".join(_num(v) for v in ls.values)
            text = tr("{0} first link length per solution pair: {1}; average {2} {3}").format(ls.positioner, vals, _num(ls.average), L)
            text += f"  \u2014  BaseCal {_num(ls.fitted)} {PM} {_num(ls.fitted_sigma)} {L}"
            if ls.nominal is not None:
                text += tr(" (nominal {0:g})").format(ls.nominal)
            lines.append(text)
        self.links.setText("\n".join(lines))
        self.links.setVisible(bool(lines))

    def _show_checks(self, diag: Diagnostics) -> None:
        L = self.units[0]
        checks = [c for c in diag.checks if self._mine(c.where)]
        t = self.check_table
        t.setRowCount(len(checks))
        for r, c in enumerate(checks):
            bad = c.normalised is not None and c.normalised > 3
            cells = [self.place(c.where), c.label, _vec(c.measured), _vec(c.predicted) if c.predicted else (shown(c.error) if c.error else "\u2014"),
                     f"{_num(c.distance)} {L}", f"{_num(c.predicted_sigma)} {L}", _num(c.normalised, 1)]
            tip = tr("predicted from {0}").format(c.reference) if c.reference else tr("predicted from the fitted model")
            for col, text in enumerate(cells):
                t.setItem(r, col, _item(text, tip, OUTLIER_BG if bad else None))
        _fit_rows(t)
        self.checks_box.setVisible(bool(checks))

    def _activated(self, row: int, _col: int) -> None:
        it = self.touch_table.item(row, 0)
        if it is not None:
            self.touchActivated.emit(str(it.data(Qt.ItemDataRole.UserRole)))

    def _clicked(self, row: int, _col: int) -> None:
        it = self.touch_table.item(row, 0)
        if it is not None:
            self.touchClicked.emit(str(it.data(Qt.ItemDataRole.UserRole)))

    # -- for tests and the report ---------------------------------------------------------

    def cell_text(self, table: QTableWidget, row: int, col: int) -> str:
        it = table.item(row, col)
        return it.text() if it is not None else ""
