"""The plan dialog's parts: the touch-noise and geometry box, the Positioner page and the Robot pairs page.

Widgets only; :class:`~calib_gui.dialogs.plan.PlanDialog` connects them and
fills them (with :mod:`calib_gui.dialogs.plan_rows`).
"""
from __future__ import annotations

from collections.abc import Sequence

from PySide6.QtWidgets import (
    QAbstractItemView,
    QFormLayout,
    QGroupBox,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QPushButton,
    QTableWidget,
    QVBoxLayout,
    QWidget,
)

from calib_gui.tr import tr
from core.analysis.planning import PositionerLayout

from .plan_rows import spin

__all__ = ["NoiseBox", "PairPage", "PositionerPage"]


def _table(rows: int, cols: int, parent: QWidget, headers: Sequence[str] = (), editable: bool = True,
           stretch: bool = True) -> QTableWidget:
    t = QTableWidget(rows, cols, parent)
    if headers:
        t.setHorizontalHeaderLabels(list(headers))
    t.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
    if stretch:
        t.horizontalHeader().setStretchLastSection(True)
    if not editable:
        t.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
    return t


class NoiseBox(QGroupBox):
    """Touch sigma and, without a solved layout, the editable tilt/turn geometry (``link``, ``radii``)."""

    def __init__(self, sigma: float, layout: PositionerLayout | None, axis_names: Sequence[str], parent: QWidget) -> None:
        super().__init__(tr("Cell and touch noise"), parent)
        form = QFormLayout(self)
        self.sigma = spin(sigma, 0.001, 10.0, 0.05, 3, " mm", self)
        self.sigma.setToolTip(tr("1-sigma of one touch (laser ~0.1 mm, by eye ~0.3 mm)"))
        form.addRow(tr("Touch sigma"), self.sigma)
        self.link = spin(125.0, 1.0, 5000.0, 5.0, 1, " mm", self)
        self.radii = [spin(r, 1.0, 5000.0, 10.0, 1, " mm", self) for r in (150.0, 120.0)]
        if layout is None:
            form.addRow(tr("Link length"), self.link)
            for name, s in zip(axis_names, self.radii):
                form.addRow(tr("Feature radius ({0})").format(name), s)
        else:
            form.addRow(tr("Geometry"), QLabel(tr("{0} as solved ({1} axes)").format(layout.name, len(layout.axis_names)), self))
            for s in [self.link, *self.radii]:
                s.hide()


class PositionerPage(QWidget):
    """The editable plan table with Add / Remove / Use, and the predicted 1-sigma of each plan (``results_table``, ``status``)."""

    def __init__(self, axis_names: Sequence[str], parent: QWidget) -> None:
        super().__init__(parent)
        page_lay = QVBoxLayout(self)
        plans = QGroupBox(tr("Plans (joint values in deg: -30,0,30,60 or -30..60:4; radius optional)"), self)
        pl = QVBoxLayout(plans)
        cols = [tr("Name")] + [tr("{0} angles").format(a) for a in axis_names] + [tr("{0} radius (mm)").format(a) for a in axis_names]
        self.plan_table = _table(0, len(cols), plans, cols)
        self.plan_table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.plan_table.setSelectionMode(QAbstractItemView.SelectionMode.SingleSelection)
        pl.addWidget(self.plan_table)
        row = QHBoxLayout()
        self.add_button = QPushButton(tr("Add plan"), plans)
        self.remove_button = QPushButton(tr("Remove plan"), plans)
        self.use_button = QPushButton(tr("&Use this plan"), plans)
        self.use_button.setObjectName("usePlanButton")
        for b in (self.add_button, self.remove_button):
            b.setAutoDefault(False)  # Enter is not "add a plan"
        row.addWidget(self.add_button)
        row.addWidget(self.remove_button)
        row.addStretch(1)
        row.addWidget(self.use_button)
        pl.addLayout(row)
        page_lay.addWidget(plans)

        res = QGroupBox(tr("Predicted 1-sigma (best in green)"), self)
        rl = QVBoxLayout(res)
        self.results_table = _table(0, 0, res, editable=False, stretch=False)
        rl.addWidget(self.results_table)
        self.status = QLabel(res)
        self.status.setWordWrap(True)
        self.status.setStyleSheet("color: #8e1b1b;")
        rl.addWidget(self.status)
        page_lay.addWidget(res, 1)


class PairPage(QWidget):
    """Robot-pair point patterns (``pair_table``: name, pattern, size), the sigma per pendant and their predictions."""

    def __init__(self, parent: QWidget) -> None:
        super().__init__(parent)
        ql = QVBoxLayout(self)
        ql.addWidget(QLabel(tr("Point patterns both robots touch: paper, box, plane or line; size in mm"), self))
        self.pair_table = _table(0, 3, self, [tr("Name"), tr("Pattern"), tr("Size (mm)")])
        ql.addWidget(self.pair_table)
        self.pair_sigma = spin(0.3, 0.001, 10.0, 0.05, 3, " mm", self)
        f2 = QFormLayout()
        f2.addRow(tr("Sigma per pendant"), self.pair_sigma)
        ql.addLayout(f2)
        self.pair_results = _table(0, 0, self, editable=False, stretch=False)
        ql.addWidget(self.pair_results, 1)
