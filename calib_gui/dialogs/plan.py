"""Touch-plan dialog: predict and compare the uncertainty of touch patterns before going to the cell.

A thin layer over :mod:`core.analysis.planning`: the operator edits plans in a table
(one row per plan: joint values per axis as ``-30,0,30,60`` or
``-30..60:4``, optional feature radius), and the dialog shows the predicted
1-sigma of every result side by side (one column per plan; the best value of
each row is highlighted).  Robot-pair point patterns are compared the same
way.  Bad input shows a one-line message per plan, never an exception.

"Use this plan" turns the selected plan into table rows (:func:`plan_touches`:
one touch per joint value of each axis, the other axes at 0, as in the paper's
protocol) and starts the guided mode; the dialog emits :attr:`PlanDialog.planChosen`
and the positioner tab makes the rows (one undo step).

The widgets are in :mod:`calib_gui.dialogs.plan_pages`, reading and filling
the tables in :mod:`calib_gui.dialogs.plan_rows`; the dialog connects them.
"""
from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from PySide6.QtCore import QSize, Signal
from PySide6.QtGui import QGuiApplication
from PySide6.QtWidgets import QDialog, QDialogButtonBox, QTabWidget, QVBoxLayout, QWidget

from calib_gui.core_text import shown
from calib_gui.tr import QT_TR_NOOP, tr
from core.analysis.planning import PositionerLayout, PositionerPlan, PositionerPrediction, predict_positioner
from core.errors import CalibrationError

from .plan_pages import NoiseBox, PairPage, PositionerPage
from .plan_rows import editable, fill_comparison, plan_name, plan_touches, read_pair_plans, read_plans, solved_layout

__all__ = ["DEFAULT_PAIR_PLANS", "DEFAULT_PLANS", "PlanDialog", "plan_touches"]

DEFAULT_PLANS = ((QT_TR_NOOP("4 angles over 90 deg (paper)"), ("-30,0,30,60", "0,80,160,240")),
                 (QT_TR_NOOP("6 over 150 / 300 deg"), ("-60..90:6", "0..300:6")))
DEFAULT_PAIR_PLANS = ((QT_TR_NOOP("paper P1..P4"), "paper", 250.0), (QT_TR_NOOP("cube corners"), "box", 300.0))


class PlanDialog(QDialog):
    """Compare touch plans side by side.

    Parameters
    ----------
    layout : PositionerLayout, optional
        The positioner geometry (mm); default: a tilt/turn positioner like the
        paper's HBS150 whose link length and radii can be edited here.
    current : PositionerPrediction, optional
        The prediction for the touches already in the session (shown first).
    sigma : float
        Touch sigma (mm).

    Signals
    -------
    planChosen(PositionerPlan)
        "Use this plan" on the selected (else the first readable) plan.
    """

    planChosen = Signal(object)

    def __init__(self, parent: QWidget | None = None, layout: PositionerLayout | None = None,
                 current: PositionerPrediction | None = None, sigma: float = 0.1) -> None:
        super().__init__(parent)
        self.setWindowTitle(tr("Plan touches"))
        self.fixed_layout = layout
        self.current = current
        self.predictions: list[PositionerPrediction] = []
        self.pair_predictions: list[Any] = []
        self.errors: list[str] = []
        self._busy = False
        self.axis_names = layout.axis_names if layout is not None else ("tilt", "turn")
        self._build(sigma, layout)
        self._busy = True
        for name, angles in (DEFAULT_PLANS if len(self.axis_names) == 2 else ()):
            self.add_plan(tr(name), angles)  # the starting plans' names in the installed language
        for name, kind, size in DEFAULT_PAIR_PLANS:
            self._add_pair_row(tr(name), kind, size)
        self._busy = False
        self._connect()
        self.recompute()
        if self.plan_table.rowCount():
            self.plan_table.selectRow(0)
        self._fit_tables()
        self.resize(self.sizeHint())

    def _build(self, sigma: float, layout: PositionerLayout | None) -> None:
        """The noise box above two pages (Positioner, Robot pairs) and Close; their widgets become the dialog's attributes."""
        root = QVBoxLayout(self)
        noise = NoiseBox(sigma, layout, self.axis_names, self)
        self.sigma, self.link, self.radii = noise.sigma, noise.link, noise.radii
        root.addWidget(noise)
        self.tabs = QTabWidget(self)
        root.addWidget(self.tabs, 1)
        page = PositionerPage(self.axis_names, self.tabs)
        self.tabs.addTab(page, tr("Positioner"))
        self.plan_table, self.results_table, self.status = page.plan_table, page.results_table, page.status
        self.add_button, self.remove_button, self.use_button = page.add_button, page.remove_button, page.use_button
        self.set_target(None)
        pairs = PairPage(self.tabs)
        self.tabs.addTab(pairs, tr("Robot pairs"))
        self.pair_table, self.pair_sigma, self.pair_results = pairs.pair_table, pairs.pair_sigma, pairs.pair_results
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close, self)
        buttons.rejected.connect(self.reject)
        buttons.accepted.connect(self.accept)
        root.addWidget(buttons)

    def _connect(self) -> None:
        n_axes = len(self.axis_names)
        self.add_button.clicked.connect(lambda: self.add_plan(f"plan {self.plan_table.rowCount() + 1}", ("",) * n_axes))
        self.remove_button.clicked.connect(self._remove_plan)
        self.use_button.clicked.connect(self.use_plan)
        self.plan_table.itemChanged.connect(lambda _it: self.recompute())
        self.pair_table.itemChanged.connect(lambda _it: self.recompute())
        for s in [self.sigma, self.link, self.pair_sigma, *self.radii]:
            s.valueChanged.connect(lambda _v: self.recompute())

    def _fit_tables(self) -> None:
        """Tall enough for every plan row (at least 3) and the pair patterns: nothing scrolls out of sight."""
        for t in (self.plan_table, self.pair_table):
            rows = max(t.rowCount(), 3)
            h = t.horizontalHeader().sizeHint().height() + rows * t.verticalHeader().defaultSectionSize() + 2 * t.frameWidth() + 4
            t.setMinimumHeight(h)

    def sizeHint(self) -> QSize:  # noqa: N802 - Qt name
        """Wide enough for the plans' names and headers, within the screen."""
        t = self.plan_table
        t.resizeColumnsToContents()
        width = sum(t.columnWidth(c) for c in range(t.columnCount())) + t.verticalHeader().width() + 2 * t.frameWidth() + 60
        hint = super().sizeHint()
        want = QSize(max(width, hint.width(), 860), max(hint.height(), 700))
        screen = self.screen() or QGuiApplication.primaryScreen()
        if screen is not None:
            avail = screen.availableGeometry()
            want = want.boundedTo(QSize(int(avail.width() * 0.95), int(avail.height() * 0.92)))
        return want

    def set_target(self, target: str | None) -> None:
        """Enable "Use this plan" for positioner ``target`` (None: no positioner to put rows in)."""
        self.use_button.setEnabled(target is not None)
        self.use_button.setDefault(target is not None)
        self.use_button.setToolTip(tr("Create the selected plan's rows in {0}'s tables, with their joint values "
                                      "(one undo step),\nand guide the touches one by one").format(target) if target is not None else
                                   tr("Add a positioner first: the plan's rows go in its tables"))

    def chosen_plan(self) -> PositionerPlan | None:
        """The selected plan (else the first) if it can be read."""
        plans, _ = self.plans()
        names = [plan_name(self.plan_table, r) for r in range(self.plan_table.rowCount())]
        r = max(self.plan_table.currentRow(), 0)
        if not 0 <= r < len(names):
            return None
        return next((p for p in plans if p.name == names[r]), None)

    def use_plan(self) -> None:
        """"Use this plan": emit :attr:`planChosen` and close (a plan that cannot be read says why and stays)."""
        plan = self.chosen_plan()
        if plan is None:
            self.status.setText(tr("This plan cannot be used: {0}").format("; ".join(self.errors) or tr("select a plan first")))
            self.status.setVisible(True)
            return
        self.planChosen.emit(plan)
        self.accept()

    # -- construction from a session --------------------------------------------------------

    @classmethod
    def for_results(cls, session: Any, results: Any, parent: QWidget | None = None,
                    positioner: int | None = None) -> PlanDialog:
        """A dialog on the geometry of a solved positioner, its touches as 'current'.

        ``positioner`` is the session index of the positioner to plan for
        (default, or when it is not solved: the first solved one); with no
        solved positioner the dialog starts from the paper's HBS150 layout.
        """
        solved = solved_layout(session, results, positioner)
        if solved is None:
            return cls(parent)
        name, lay, current, sig = solved
        dlg = cls(parent, lay, current, sig)
        dlg.setWindowTitle(tr("Plan touches \u2014 {0}").format(name))
        return dlg

    # -- editing --------------------------------------------------------------------------

    def add_plan(self, name: str, angles: Sequence[str], radii: Sequence[str] = ()) -> int:
        """Append a plan row; returns its row."""
        was, self._busy = self._busy, True
        t = self.plan_table
        r = t.rowCount()
        t.insertRow(r)
        n = len(self.axis_names)
        t.setItem(r, 0, editable(name))
        for k in range(n):
            t.setItem(r, 1 + k, editable(angles[k] if k < len(angles) else ""))
            t.setItem(r, 1 + n + k, editable(radii[k] if k < len(radii) else ""))
        self._busy = was
        self.recompute()
        return r

    def set_cell(self, row: int, col: int, text: str) -> None:
        """Edit one plan cell (as typing would)."""
        self.plan_table.item(row, col).setText(text)

    def _remove_plan(self) -> None:
        r = self.plan_table.currentRow()
        if r < 0:
            r = self.plan_table.rowCount() - 1
        if r >= 0:
            self.plan_table.removeRow(r)
            self.recompute()

    def _add_pair_row(self, name: str, kind: str, size: float) -> None:
        r = self.pair_table.rowCount()
        self.pair_table.insertRow(r)
        for c, text in enumerate((name, kind, f"{size:g}")):
            self.pair_table.setItem(r, c, editable(text))

    # -- prediction -----------------------------------------------------------------------

    def layout_now(self) -> PositionerLayout:
        if self.fixed_layout is not None:
            return self.fixed_layout
        return PositionerLayout.tilt_turn(self.link.value(), self.radii[0].value(), self.radii[1].value())

    def plans(self) -> tuple[list[PositionerPlan], list[str]]:
        """The plans in the table and one message per row that cannot be read."""
        return read_plans(self.plan_table, self.axis_names, self.sigma.value())

    def recompute(self) -> None:
        """Predict every plan and refill the comparison tables."""
        if self._busy:
            return
        plans, errors = self.plans()
        preds: list[PositionerPrediction] = [self.current] if self.current is not None else []
        lay = self.layout_now()
        for p in plans:
            try:
                preds.append(predict_positioner(lay, p))
            except CalibrationError as exc:
                errors.append(shown(exc.message))
        self.predictions = preds
        fill_comparison(self.results_table, [(p.name, p.rows()) for p in preds])
        pair_preds, pair_err = read_pair_plans(self.pair_table, self.pair_sigma.value())
        self.pair_predictions = pair_preds
        fill_comparison(self.pair_results, [(p.name, p.rows()) for p in pair_preds], lower_is_better_except=("points",))
        self.errors = errors + pair_err
        self.status.setText("\n".join(self.errors))
        self.status.setVisible(bool(self.errors))

    # -- for tests ------------------------------------------------------------------------

    def value(self, row_label: str, column: str, pairs: bool = False) -> float | None:
        """A predicted number from the comparison table (None if absent)."""
        t = self.pair_results if pairs else self.results_table
        rows = [t.verticalHeaderItem(r).text() for r in range(t.rowCount())]
        cols = [t.horizontalHeaderItem(c).text() for c in range(t.columnCount())]
        if row_label not in rows or column not in cols:
            return None
        text = t.item(rows.index(row_label), cols.index(column)).text()
        try:
            return float(text)
        except ValueError:
            return None
