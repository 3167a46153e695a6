"""The Positioner tab: positioner choosers, one point table per axis, the positioner results and diagnostics,
"Plan touches..." and the guided mode.

The guided mode (Ctrl+Shift+G, or "Use this plan" in the plan dialog) shows the
:class:`~calib_gui.panels.guide.GuidePanel` above the tables.  It follows the
table cursor: the row the operator is on is the touch it describes.  F8 skips
to the next touch of the plan, Shift+F8 goes back, and Enter on the last row of
an axis goes on to the next touch still to record (in the next axis's table).

See :mod:`calib_gui.tabs` for how a tab feeds its diagnostics panel.
"""
from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PySide6.QtCore import QSettings, Qt, QTimer, Signal
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import (
    QComboBox,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QSplitter,
    QTabWidget,
    QToolButton,
    QVBoxLayout,
    QWidget,
)

from calib_gui.tr import tr
from core.model.paths import SessionPath
from core.model.session import POSITIONER_FITS

from ..controller import SessionController
from ..dialogs.plan import PlanDialog
from ..models.touch_tables import TouchTableModel
from ..panels.results import PositionerResultsPanel, fit_name
from ..views.point_table import PointTableView
from .common import DiagnosticsSide, button, enter_table, labelled, select_row
from .guided import GuidedMode


def _touch_path(where: str) -> SessionPath | None:
    """The session path ``where`` names when it is a touch (else None)."""
    try:
        path = SessionPath.parse(where)
    except ValueError:
        return None
    return path if path.touch is not None else None


#: The results column keeps at least this width when the touch tables take what they need.
SIDE_MIN_WIDTH = 260


class PositionerTab(GuidedMode, DiagnosticsSide, QWidget):
    """Positioners: chooser, name, measured_by, fit; one point table per axis; results and diagnostics."""

    viewCreated = Signal(object)
    # the guided mode's step or offer may have changed (guide_wanted: what the 3-D view marks for it)
    guideChanged = Signal()

    def __init__(self, controller: SessionController, settings: QSettings | None, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.ctl = controller
        self.index = 0
        self.views: list[PointTableView] = []
        self.name_edits: list[QLineEdit] = []
        self._shape: tuple[int, int] | None = None
        #: Called before focusing a widget of this tab (the window makes the tab current).
        self.reveal: Callable[[], None] = lambda: None

        self.add_positioner_action = QAction(tr("Add &positioner"), self)
        self.add_positioner_action.setShortcut(QKeySequence("Ctrl+Shift+P"))
        self.add_positioner_action.triggered.connect(self.add_positioner)
        self.remove_positioner_action = QAction(tr("Remove positioner"), self)
        self.remove_positioner_action.triggered.connect(self.remove_positioner)
        self.add_axis_action = QAction(tr("Add a&xis"), self)
        self.add_axis_action.setShortcut(QKeySequence("Ctrl+Shift+X"))
        self.add_axis_action.triggered.connect(self.add_axis)
        self.plan_action = QAction(tr("Plan &touches\u2026"), self)
        self.plan_action.setToolTip(tr("Predict and compare the uncertainty of touch plans for this positioner"))
        self.plan_action.setStatusTip(self.plan_action.toolTip())
        self.plan_action.setShortcut(QKeySequence("Ctrl+Shift+T"))
        self.plan_action.triggered.connect(self.open_plan_dialog)
        #: The plan dialog last opened (non-modal), if still open.
        self.plan_dialog: Any = None

        top = QHBoxLayout()
        self.combo = QComboBox(self)
        self.combo.setObjectName("positionerCombo")
        self.combo.activated.connect(self.set_index)
        self.name_edit = QLineEdit(self)
        self.name_edit.setObjectName("positionerName")
        self.name_edit.editingFinished.connect(self._rename)
        self.measured_combo = QComboBox(self)
        self.measured_combo.setObjectName("measuredByCombo")
        self.measured_combo.activated.connect(self._measured_by)
        self.fit_combo = QComboBox(self)
        self.fit_combo.setObjectName("fitCombo")
        for f in POSITIONER_FITS:
            self.fit_combo.addItem(fit_name(f), f)
        self.fit_combo.setToolTip(tr("known angles: maximum-likelihood fit using the joint values (default);\n"
                                  "circle: plane + circle per axis, as in the paper"))
        self.fit_combo.activated.connect(self._fit)
        self.combo.setToolTip(tr("The positioner whose axes are shown below (a cell can have several; Ctrl+Shift+P adds one)"))
        self.name_edit.setToolTip(tr("The positioner's name: used in results, exports and controller files"))
        self.measured_combo.setToolTip(tr("The robot whose TCP touched this positioner's features: its base frame is the\n"
                                       "frame the touches' X Y Z are in"))
        self.name_edit.setMinimumWidth(140)
        self.combo.setMinimumWidth(120)
        for w in (labelled(tr("Posi&tioner"), self.combo, self), self.combo, button(self.add_positioner_action, self),
                  button(self.remove_positioner_action, self), labelled(tr("&Name"), self.name_edit, self), self.name_edit):
            top.addWidget(w)
        top.addStretch(1)
        second = QHBoxLayout()
        for w in (labelled(tr("&Measured by"), self.measured_combo, self), self.measured_combo,
                  labelled(tr("F&it"), self.fit_combo, self), self.fit_combo, button(self.add_axis_action, self)):
            second.addWidget(w)
        second.addStretch(1)
        self._build_guide()
        second.addWidget(button(self.guide_action, self))
        second.addWidget(button(self.plan_action, self))

        self.axes_splitter = QSplitter(Qt.Orientation.Vertical, self)
        self.empty_label = QLabel(tr("No positioner yet. Add one with 'Add positioner' (Ctrl+Shift+P)."), self)
        self.empty_label.setWordWrap(True)
        left = QWidget(self)
        lv = QVBoxLayout(left)
        lv.setContentsMargins(0, 0, 0, 0)
        lv.addLayout(top)
        lv.addLayout(second)
        lv.addWidget(self.empty_label)
        lv.addWidget(self.guide)
        lv.addWidget(self.axes_splitter, 1)
        self.results = PositionerResultsPanel(controller, settings, self)
        self.results.verdict_banner.tellingRequested.connect(self.add_telling_touch)
        # the right column: results, and a "Diagnostics" tab once a panel is set (the tab bar hides
        # itself while there is only one tab)
        self.side_tabs = QTabWidget(self)
        self.side_tabs.setObjectName("positionerSideTabs")
        self.side_tabs.setTabBarAutoHide(True)
        self.side_tabs.setDocumentMode(True)
        self.side_tabs.addTab(self.results, tr("Results"))
        self.diagnostics: QWidget | None = None
        self._diag_title = tr("Diagnostics")
        split = QSplitter(Qt.Orientation.Horizontal, self)
        split.addWidget(left)
        split.addWidget(self.side_tabs)
        split.setStretchFactor(0, 5)  # the touch tables show every column at 1280 px; the results wrap
        split.setStretchFactor(1, 2)
        split.setSizes([740, 360])
        self.work_split = split
        self._finish_setup(split, table_shortcuts=3)
        self._follow_guide()

    def _arrange(self) -> None:
        """Give the touch tables the width that shows every column whole, while the results beside them
        (which wrap) keep :data:`SIDE_MIN_WIDTH`."""
        views = [v for v in self.views if v.isVisible()]
        if not views:
            return
        left = self.work_split.widget(0)
        need = max(v.needed_width() + left.width() - v.width() for v in views)
        sizes = self.work_split.sizes()
        room = sum(sizes)
        if sizes[0] < need and room - need >= SIDE_MIN_WIDTH:
            self.work_split.setSizes([need, room - need])

    def resizeEvent(self, event: Any) -> None:  # noqa: N802 - Qt name
        super().resizeEvent(event)
        QTimer.singleShot(0, self._arrange)  # after the splitter has its new size

    def _diagnostics_prefix(self) -> str | None:
        return str(SessionPath(self.index)) if 0 <= self.index < len(self.ctl.session.positioners) else None

    def select_touch(self, where: str, focus: bool = False) -> bool:
        """Select the touch ``positioners[i].axes[k].touches[r]`` in its axis table (showing positioner i)."""
        path = _touch_path(where)
        if path is None or path.positioner is None or path.axis is None or path.touch is None:
            return False
        i, k, r = path.positioner, path.axis, path.touch
        if not 0 <= i < len(self.ctl.session.positioners):
            return False
        if i != self.index:
            self.set_index(i)
        if k >= len(self.views):
            return False
        self.reveal()
        return select_row(self.views[k], r, focus)

    def open_plan_dialog(self) -> Any:
        """Plan touches (non-modal): the current positioner's solved geometry, its touches as 'current'
        (no solved positioner: the paper's HBS150 layout; robot-pair patterns either way)."""
        if self.plan_dialog is not None:
            self.plan_dialog.close()
        index = self.index if 0 <= self.index < len(self.ctl.session.positioners) else None
        dlg = PlanDialog.for_results(self.ctl.session, self.ctl.results, self.window(), positioner=index)
        dlg.set_target(self.ctl.session.positioners[index].name if index is not None else None)
        dlg.planChosen.connect(self.use_plan)
        dlg.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
        dlg.destroyed.connect(lambda *_: setattr(self, "plan_dialog", None) if self.plan_dialog is dlg else None)
        self.plan_dialog = dlg
        dlg.show()
        return dlg

    def focus_table(self, k: int) -> None:
        """Alt+1..3: into axis k's table (a first row is added when it is empty)."""
        if k < len(self.views):
            self.reveal()
            enter_table(self.views[k])

    # -- actions
    def add_positioner(self) -> None:
        self.reveal()
        if self.ctl.add_positioner():
            self.set_index(len(self.ctl.session.positioners) - 1)
            self.name_edit.setFocus()
            self.name_edit.selectAll()

    def remove_positioner(self) -> None:
        if 0 <= self.index < len(self.ctl.session.positioners):
            self.ctl.remove_positioner(self.index)

    def add_axis(self) -> None:
        self.reveal()
        if 0 <= self.index < len(self.ctl.session.positioners) and self.ctl.add_axis(self.index):
            self.name_edits[-1].setFocus()
            self.name_edits[-1].selectAll()

    def _rename(self) -> None:
        s = self.ctl.session
        if 0 <= self.index < len(s.positioners) and self.name_edit.text().strip() != s.positioners[self.index].name:
            if not self.ctl.rename_positioner(self.index, self.name_edit.text()):
                self.name_edit.setText(s.positioners[self.index].name)

    def _measured_by(self, i: int) -> None:
        robot = self.measured_combo.itemText(i)
        if 0 <= self.index < len(self.ctl.session.positioners) and robot != self.ctl.session.positioners[self.index].measured_by:
            self.ctl.set_measured_by(self.index, robot)

    def _fit(self, i: int) -> None:
        fit = self.fit_combo.itemData(i)
        if 0 <= self.index < len(self.ctl.session.positioners) and fit != self.ctl.session.positioners[self.index].fit:
            self.ctl.set_fit(self.index, fit)

    def _rename_axis(self, k: int, edit: QLineEdit) -> None:
        s = self.ctl.session
        try:
            current = s.positioners[self.index].axes[k].name
        except IndexError:
            return
        if edit.text().strip() != current and not self.ctl.rename_axis(self.index, k, edit.text()):
            edit.setText(current)

    def _remove_axis(self, k: int) -> None:
        self.ctl.remove_axis(self.index, k)

    def set_index(self, index: int) -> None:
        self.index = index
        self.results.set_index(index)
        self.sync()

    # -- keeping up with the session
    def sync(self) -> None:
        s = self.ctl.session
        n = len(s.positioners)
        self.index = min(max(self.index, 0), max(n - 1, 0))
        self.combo.blockSignals(True)
        self.combo.clear()
        for p in s.positioners:
            self.combo.addItem(p.name)
        self.combo.setCurrentIndex(self.index if n else -1)
        self.combo.blockSignals(False)
        has = n > 0
        for w in (self.combo, self.name_edit, self.measured_combo, self.fit_combo):
            w.setEnabled(has)
        self.remove_positioner_action.setEnabled(has)
        self.add_axis_action.setEnabled(has)
        self.empty_label.setVisible(not has)
        self.measured_combo.blockSignals(True)
        self.measured_combo.clear()
        self.measured_combo.addItems(s.robots)
        if has:
            pos = s.positioners[self.index]
            if not self.name_edit.hasFocus():
                self.name_edit.setText(pos.name)
            self.measured_combo.setCurrentIndex(s.robots.index(pos.measured_by) if pos.measured_by in s.robots else -1)
            self.fit_combo.setCurrentIndex(max(0, self.fit_combo.findData(pos.fit)))
        self.measured_combo.blockSignals(False)
        shape = (self.index, len(s.positioners[self.index].axes)) if has else (-1, 0)
        if shape != self._shape:
            self._build_axes(shape)
        elif has:
            for _k, (edit, axis) in enumerate(zip(self.name_edits, s.positioners[self.index].axes)):
                if not edit.hasFocus():
                    edit.setText(axis.name)
        self.results.set_index(self.index)
        self.show_diagnostics()
        self.update_guide()

    def _build_axes(self, shape: tuple[int, int]) -> None:
        self._shape = shape
        for i in reversed(range(self.axes_splitter.count())):
            w = self.axes_splitter.widget(i)
            w.hide()
            w.setParent(None)
            w.deleteLater()
        self.views, self.name_edits = [], []
        index, n_axes = shape
        if index < 0:
            return
        pos = self.ctl.session.positioners[index]
        for k in range(n_axes):
            box = QGroupBox(tr("Axis {0}  (Alt+{0}: its table)").format(k + 1), self.axes_splitter)
            v = QVBoxLayout(box)
            row = QHBoxLayout()
            edit = QLineEdit(pos.axes[k].name, box)
            edit.setObjectName(f"axisName{k}")
            edit.setToolTip(tr("Name of axis {0} (its joint column in both tables); axes go in kinematic order, ground first,\n"
                               "e.g. tilt, then turn").format(k + 1))
            edit.editingFinished.connect(lambda k=k, e=edit: self._rename_axis(k, e))
            remove = QToolButton(box)
            remove.setText(tr("Remove axis"))
            remove.clicked.connect(lambda _=False, k=k: self._remove_axis(k))
            remove.setEnabled(n_axes > 1)
            row.addWidget(labelled(tr("Axis {0} name").format(k + 1), edit, box))
            row.addWidget(edit)
            row.addStretch(1)
            row.addWidget(remove)
            v.addLayout(row)
            view = PointTableView(box)
            view.setObjectName(f"axisTable{k}")
            view.setModel(TouchTableModel(self.ctl, index, k, view))
            v.addWidget(view)
            self.axes_splitter.addWidget(box)
            self.views.append(view)
            view.horizontalHeader().sectionResized.connect(lambda *_: QTimer.singleShot(0, self._arrange))
            self.name_edits.append(edit)
            self._watch_view(k, view)
            self.viewCreated.emit(view)


__all__ = ["PositionerTab"]
