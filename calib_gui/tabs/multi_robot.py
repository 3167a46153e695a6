"""The Multi-robot tab: robots, one point table per pair, the tracks' touches, the pair results and the pair's diagnostics.

Under the pair tables, when the session has tracks, the tracks' fixed-point
touches (:class:`~calib_gui.tabs.track_box.TrackBox`); the track shown follows
the selected pair's slave or the robot picked in the list.

A pair table's ten columns need ~700 px to show every number whole; the
results column beside it ~380 px.  Where the tab is narrower than both (a
1280x800 or 1366x768 screen with the 3-D dock open) the results go under the
table instead of squeezing it into horizontal scrolling (:meth:`MultiRobotTab._arrange`).
"""
from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PySide6.QtCore import Qt, QTimer, Signal
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import (
    QAbstractItemView,
    QCheckBox,
    QComboBox,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QListWidget,
    QListWidgetItem,
    QSplitter,
    QTabWidget,
    QVBoxLayout,
    QWidget,
)

from calib_gui.tr import tr
from core.analysis.geometry_warnings import point_text
from core.model.paths import SessionPath
from core.model.session import PAIR_METHODS

from ..controller import SessionController
from ..models.touch_tables import PairTableModel
from ..panels.pair_results import PairResultsPanel, method_name
from ..views.point_table import PointTableView
from .common import DiagnosticsSide, button, enter_table, labelled, select_row, table_tabs
from .track_box import TrackBox

#: The narrowest the results column beside a pair table may be (its pose table, X..C, is ~360 px).
SIDE_MIN_WIDTH = 380


def _touch_path(where: str) -> SessionPath | None:
    """The session path ``where`` names when it is a touch (else None)."""
    try:
        path = SessionPath.parse(where)
    except ValueError:
        return None
    return path if path.touch is not None else None


class MultiRobotTab(DiagnosticsSide, QWidget):
    """Robots list, one point table per pair (master/slave/method choosers), the pair results and diagnostics."""

    viewCreated = Signal(object)

    def __init__(self, controller: SessionController, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.ctl = controller
        self.views: list[PointTableView] = []
        self._pairs_shape = -1
        self._tables_balanced = False  # the pair and track tables' heights shared by their rows (_balance_tables)
        #: Called before focusing a widget of this tab (the window makes the tab current).
        self.reveal: Callable[[], None] = lambda: None

        self.add_robot_action = QAction(tr("Add &robot"), self)
        self.add_robot_action.setShortcut(QKeySequence("Ctrl+Shift+R"))
        self.add_robot_action.triggered.connect(self.add_robot)
        self.remove_robot_action = QAction(tr("Remove robot"), self)
        self.remove_robot_action.triggered.connect(self.remove_robot)
        self.add_pair_action = QAction(tr("Add p&air"), self)
        self.add_pair_action.setShortcut(QKeySequence("Ctrl+Shift+A"))
        self.add_pair_action.triggered.connect(self.add_pair)
        self.remove_pair_action = QAction(tr("Remove pair"), self)
        self.remove_pair_action.triggered.connect(self.remove_pair)

        robots = QGroupBox(tr("Robots"), self)
        rv = QVBoxLayout(robots)
        self.robot_list = QListWidget(robots)
        self.robot_list.setObjectName("robotList")
        self.robot_list.setEditTriggers(QAbstractItemView.EditTrigger.EditKeyPressed | QAbstractItemView.EditTrigger.DoubleClicked
                                        | QAbstractItemView.EditTrigger.AnyKeyPressed)
        self.robot_list.setToolTip(tr("Type or F2 to rename a robot; its pairs and positioners follow"))
        self.robot_list.itemChanged.connect(self._robot_renamed)
        robots.setMaximumWidth(170)
        rv.addWidget(self.robot_list)
        for a in (self.add_robot_action, self.remove_robot_action):
            b = button(a, robots)
            b.setSizePolicy(b.sizePolicy().horizontalPolicy().Expanding, b.sizePolicy().verticalPolicy())
            rv.addWidget(b)

        top = QHBoxLayout()
        self.master_combo = QComboBox(self)
        self.master_combo.setObjectName("masterCombo")
        self.slave_combo = QComboBox(self)
        self.slave_combo.setObjectName("slaveCombo")
        self.method_combo = QComboBox(self)
        self.method_combo.setObjectName("methodCombo")
        for m in PAIR_METHODS:
            self.method_combo.addItem(method_name(m), m)
        self.method_combo.setToolTip(tr("least squares: rigid fit on all touches (default);\npaper: circle P1..P3 + direction P4"))
        self.track_check = QCheckBox(tr("on a trac&k"), self)
        self.track_check.setObjectName("slaveTrackCheck")
        self.track_check.setToolTip(tr("The slave rides a track (a linear 7th axis): each touch records the track value\n"
                                       "its pendant shows, and the fit finds the track's direction with the base"))
        self.track_check.toggled.connect(self._track_toggled)
        self.master_combo.activated.connect(self._robots_chosen)
        self.slave_combo.activated.connect(self._robots_chosen)
        self.method_combo.activated.connect(self._method)
        for w in (button(self.add_pair_action, self), button(self.remove_pair_action, self),
                  labelled(tr("Mas&ter"), self.master_combo, self), self.master_combo,
                  labelled(tr("S&lave"), self.slave_combo, self), self.slave_combo, self.track_check):
            top.addWidget(w)
        top.addStretch(1)
        second = QHBoxLayout()
        second.addWidget(labelled(tr("Met&hod"), self.method_combo, self))
        second.addWidget(self.method_combo)
        second.addStretch(1)
        self.pair_tabs = QTabWidget(self)
        self.pair_tabs.setObjectName("pairTabs")
        self.pair_tabs.currentChanged.connect(self._pair_selected)
        self.empty_label = QLabel(tr("No robot pair yet. Add a second robot, then 'Add pair' (Ctrl+Shift+A)."), self)
        self.empty_label.setWordWrap(True)
        self.track_box = TrackBox(controller, self, self.viewCreated.emit, self._arrange)
        # the pair tables above the track's touches (shown when the session has a track)
        self.table_split = QSplitter(Qt.Orientation.Vertical, self)
        self.table_split.setObjectName("pairTrackSplit")
        self.table_split.setChildrenCollapsible(False)
        self.table_split.addWidget(self.pair_tabs)
        self.table_split.addWidget(self.track_box)
        self.table_split.setStretchFactor(0, 3)
        self.table_split.setStretchFactor(1, 2)
        centre = QWidget(self)
        cv = QVBoxLayout(centre)
        cv.setContentsMargins(0, 0, 0, 0)
        cv.addLayout(top)
        cv.addLayout(second)
        cv.addWidget(self.empty_label)
        cv.addWidget(self.table_split, 1)
        self.results = PairResultsPanel(controller, self)
        self.results.point_advice.addRequested.connect(self.add_suggested_point)
        self.results.verdict_banner.tellingRequested.connect(self._add_telling_point)
        self.side_tabs = QTabWidget(self)
        self.side_tabs.setObjectName("pairSideTabs")
        self.side_tabs.setTabBarAutoHide(True)
        self.side_tabs.setDocumentMode(True)
        self.side_tabs.addTab(self.results, tr("Results"))
        self.diagnostics: QWidget | None = None
        self._diag_title = tr("Diagnostics")
        self.robots_box = robots
        # the pair table and the results side by side when both fit, else the results under the table
        # (see _arrange): a pair table needs ~690 px for its ten columns, the results ~380 px
        self.work_split = QSplitter(Qt.Orientation.Horizontal, self)
        self.work_split.setObjectName("pairWorkSplit")
        self.work_split.setChildrenCollapsible(False)
        self.work_split.addWidget(centre)
        self.work_split.addWidget(self.side_tabs)
        self.work_split.setStretchFactor(0, 3)
        self.work_split.setStretchFactor(1, 2)
        split = QSplitter(Qt.Orientation.Horizontal, self)
        split.addWidget(robots)
        split.addWidget(self.work_split)
        split.setStretchFactor(0, 0)
        split.setStretchFactor(1, 1)
        split.setSizes([120, 1080])
        self.robot_list.currentRowChanged.connect(self._robot_selected)
        self.robot_list.itemClicked.connect(lambda item: self._robot_selected(self.robot_list.row(item)))  # the current one too
        self._finish_setup(split, table_shortcuts=9)

    def table_width(self) -> int:
        """The width the current pair table (or the track table under it, if wider) needs to show every column whole,
        with room for a vertical scroll bar."""
        need = 0
        view = self.views[max(self.index, 0)] if self.views else None
        if view is not None and view.needed_width():
            need = view.needed_width() + self.pair_tabs.width() - view.width()  # the pair tabs' frame around the table
        return max(need, self.track_box.needed_width())

    def _arrange(self) -> None:
        """Results beside the pair table when the tab is wide enough for both, else under it (no horizontal scrolling)."""
        table = self.table_width()
        if not table:
            return
        room = self.work_split.width()
        wide = room >= table + SIDE_MIN_WIDTH + self.work_split.handleWidth()
        want = Qt.Orientation.Horizontal if wide else Qt.Orientation.Vertical
        if self.work_split.orientation() != want:
            self.work_split.setOrientation(want)
            extent = room if wide else self.work_split.height()
            first = table if wide else self._table_height(extent)
            self.work_split.setSizes([first, max(extent - first, 1)])
            self._tables_balanced = False
        elif wide and self.work_split.sizes()[0] < table:
            self.work_split.setSizes([table, max(room - table, 1)])
        if not self._tables_balanced:
            QTimer.singleShot(0, self._balance_tables)  # once the splitter above has laid the tables out

    @staticmethod
    def _rows_height(view: PointTableView) -> int:
        """The height that shows a table's header and every row and one more."""
        rows = view.model().rowCount() + 1
        return view.horizontalHeader().height() + rows * view.verticalHeader().defaultSectionSize() + 2 * view.frameWidth()

    def _balance_tables(self) -> None:
        """Share the height between the pair table and the track table by their rows: the pair table as tall as its
        rows (at most half), the track table the rest.  Done once per arrangement: a dragged handle stays."""
        pair, track = (self.views[max(self.index, 0)] if self.views else None), self.track_box.current_view()
        extent = self.table_split.height()
        if pair is None or track is None or not self.track_box.isVisibleTo(self) or extent <= 0:
            return
        self._tables_balanced = True
        chrome = self.pair_tabs.height() - pair.height()  # the pair tabs' bar and frame
        first = min(chrome + self._rows_height(pair), extent // 2)
        self.table_split.setSizes([first, max(extent - first - self.table_split.handleWidth(), 1)])

    def _table_height(self, extent: int) -> int:
        """Stacked: the height of the choosers and the pair table with every row and one more (and of the track table
        when shown), within 30-60 % of ``extent`` (70 % with a track table)."""
        view = self.views[max(self.index, 0)] if self.views else self.track_box.current_view()
        if view is None:
            return int(0.3 * extent)
        tables = [v for v in (view, self.track_box.current_view()) if v is not None and v.isVisibleTo(self)]
        chrome = self.work_split.widget(0).height() - sum(v.height() for v in tables)  # choosers, tab bars, the box
        table = sum(self._rows_height(v) for v in tables)
        most = 0.7 if len(tables) > 1 else 0.6
        return int(min(max(chrome + table, 0.3 * extent), most * extent))

    def resizeEvent(self, event: Any) -> None:  # noqa: N802 - Qt name
        super().resizeEvent(event)
        QTimer.singleShot(0, self._arrange)  # after the splitter has its new size

    def _diagnostics_prefix(self) -> str | None:
        return str(SessionPath(pair=self.index)) if 0 <= self.index < len(self.ctl.session.pairs) else None

    def select_touch(self, where: str, focus: bool = False) -> bool:
        """Select the touch ``pairs[q].touches[r]`` in pair q's table (showing that pair), or ``tracks[k].touches[r]``
        in track k's table."""
        path = _touch_path(where)
        if path is not None and path.track is not None and path.touch is not None:
            if not 0 <= path.track < len(self.track_box.views):
                return False
            self.reveal()
            return self.track_box.select(path.track, path.touch, focus)
        if path is None or path.pair is None or path.touch is None:
            return False
        q, r = path.pair, path.touch
        if not 0 <= q < len(self.views):
            return False
        self.reveal()
        self.pair_tabs.setCurrentIndex(q)
        return select_row(self.views[q], r, focus)

    def add_suggested_point(self, q: int, point: Any) -> bool:
        """Add a row to pair ``q`` for the point its hidden-slip warning suggests (one undo step), its readings
        empty, and put the cursor in its master X: the operator jogs both robots there and types what they read."""
        if not 0 <= q < len(self.views) or q >= len(self.ctl.session.pairs):
            return False
        view = self.views[q]
        model = view.point_model()
        touches = self.ctl.session.pairs[q].touches
        row = len(touches)
        touch = model.new_touch_after(touches[-1]) if touches else model.new_touch(0)
        self.ctl.insert_touches(model.ref, row, [touch], tr("add a point"))
        self.reveal()
        self.pair_tabs.setCurrentIndex(q)
        view.setFocus()
        view.set_cell(row, model.column_of("master.0"))
        self.ctl.statusMessage.emit(tr("{0}: touch it near ({1}) in {2}'s base and type both pendants' readings").format(
            touch.label, point_text(point), self.ctl.session.pairs[q].master))
        return True

    def _add_telling_point(self, telling: Any) -> None:
        """The point an inconsistent pair's verdict asks for to tell which of its suspects is off."""
        if telling.point is not None:
            self.add_suggested_point(self.index, telling.point)

    def focus_table(self, k: int) -> None:
        """Alt+1..9: into pair k's table (a first row is added when it is empty)."""
        if k < len(self.views):
            self.reveal()
            self.pair_tabs.setCurrentIndex(k)
            enter_table(self.views[k])

    @property
    def index(self) -> int:
        return self.pair_tabs.currentIndex()

    def add_robot(self) -> None:
        s = self.ctl.session
        name = next(c for c in (chr(ord("A") + i) for i in range(26)) if c not in s.robots) if len(s.robots) < 26 else f"R{len(s.robots) + 1}"
        self.reveal()
        if self.ctl.add_robot(name):
            item = self.robot_list.item(self.robot_list.count() - 1)
            self.robot_list.setCurrentItem(item)
            self.robot_list.setFocus()

    def remove_robot(self) -> None:
        item = self.robot_list.currentItem()
        if item is not None:
            self.ctl.remove_robot(item.data(Qt.ItemDataRole.UserRole))

    def _robot_renamed(self, item: QListWidgetItem) -> None:
        old = item.data(Qt.ItemDataRole.UserRole)
        if old is not None and item.text().strip() != old:
            if not self.ctl.rename_robot(old, item.text()):
                QTimer.singleShot(0, self.sync)

    def add_pair(self) -> None:
        self.reveal()
        if self.ctl.add_pair():
            self.focus_table(len(self.ctl.session.pairs) - 1)

    def remove_pair(self) -> None:
        if 0 <= self.index < len(self.ctl.session.pairs):
            self.ctl.remove_pair(self.index)

    def _robots_chosen(self, _i: int) -> None:
        q = self.index
        s = self.ctl.session
        if not 0 <= q < len(s.pairs):
            return
        m, sl = self.master_combo.currentText(), self.slave_combo.currentText()
        if (m, sl) != (s.pairs[q].master, s.pairs[q].slave) and not self.ctl.set_pair_robots(q, m, sl):
            self.sync()

    def _method(self, i: int) -> None:
        q = self.index
        if 0 <= q < len(self.ctl.session.pairs) and self.method_combo.itemData(i) != self.ctl.session.pairs[q].method:
            self.ctl.set_pair_method(q, self.method_combo.itemData(i))

    def _track_toggled(self, on: bool) -> None:
        q = self.index
        if 0 <= q < len(self.ctl.session.pairs) and on != self._slave_on_track(q):
            self.ctl.set_rides_track(self.ctl.session.pairs[q].slave, on)
            self._sync_choosers()  # refused (a track with its own touches): the box shows what the session says

    def _slave_on_track(self, q: int) -> bool:
        return self.ctl.session.slave_rides_track(self.ctl.session.pairs[q])

    def _robot_selected(self, row: int) -> None:
        robots = self.ctl.session.robots
        if 0 <= row < len(robots):
            self.track_box.show_track_of(robots[row])

    def _pair_selected(self, _i: int) -> None:
        pairs = self.ctl.session.pairs
        if 0 <= self.index < len(pairs):
            self.track_box.show_track_of(pairs[self.index].slave)  # the track of the pair's slave, when it rides one
        self._sync_choosers()
        self.results.set_index(self.index)
        self.show_diagnostics()

    def sync(self) -> None:
        s = self.ctl.session
        self.robot_list.blockSignals(True)
        current = self.robot_list.currentRow()
        self.robot_list.clear()
        for r in s.robots:
            item = QListWidgetItem(r)
            item.setData(Qt.ItemDataRole.UserRole, r)
            item.setFlags(item.flags() | Qt.ItemFlag.ItemIsEditable)
            self.robot_list.addItem(item)
        if s.robots:
            self.robot_list.setCurrentRow(min(max(current, 0), len(s.robots) - 1))
        self.robot_list.blockSignals(False)
        self.remove_robot_action.setEnabled(bool(s.robots))
        self.add_pair_action.setEnabled(len(s.robots) >= 2)
        n = len(s.pairs)
        keep = self.pair_tabs.currentIndex()
        if n != self._pairs_shape:
            self._build_pairs(n)
            self.pair_tabs.setCurrentIndex(min(max(keep, 0), n - 1) if n else -1)
        for q, pair in enumerate(s.pairs):
            self.pair_tabs.setTabText(q, f"{pair.master} \u2190 {pair.slave}")
        self.empty_label.setVisible(n == 0)
        self._sync_tracks()
        self._sync_choosers()
        self.results.set_index(self.index)
        self.show_diagnostics()

    def _sync_choosers(self) -> None:
        s = self.ctl.session
        q = self.index
        has = 0 <= q < len(s.pairs)
        for combo, value in ((self.master_combo, s.pairs[q].master if has else None), (self.slave_combo, s.pairs[q].slave if has else None)):
            combo.blockSignals(True)
            combo.clear()
            combo.addItems(s.robots)
            combo.setCurrentIndex(s.robots.index(value) if value in s.robots else -1)
            combo.setEnabled(has)
            combo.blockSignals(False)
        self.method_combo.setEnabled(has)
        self.track_check.blockSignals(True)
        self.track_check.setChecked(has and self._slave_on_track(q))
        self.track_check.setEnabled(has)
        self.track_check.blockSignals(False)
        self.remove_pair_action.setEnabled(has)
        if has:
            self.method_combo.setCurrentIndex(max(0, self.method_combo.findData(s.pairs[q].method)))

    def _sync_tracks(self) -> None:
        pairs = self.ctl.session.pairs
        if self.track_box.sync(pairs[self.index].slave if 0 <= self.index < len(pairs) else None):
            self._tables_balanced = False

    def _build_pairs(self, n: int) -> None:
        self._pairs_shape = n
        self.views = table_tabs(self.pair_tabs, n, "pairTable", lambda q, view: PairTableModel(self.ctl, q, view),
                                self._arrange, self.viewCreated.emit)

__all__ = ["MultiRobotTab"]
