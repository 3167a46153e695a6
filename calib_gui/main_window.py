"""BaseCal's main window: the tabs (:mod:`calib_gui.tabs`), 3D and alignment docks, files and export.

Everything here is a view of the :class:`~calib_gui.controller.SessionController`:
widgets call its methods (each one undo step) and redraw on its signals.
Collaborators are passed in (settings, recovery store, alignment panel,
3D view factory) so tests build windows without patching.

The window is composed of one part per job (:mod:`calib_gui.window`): the
actions, menus and toolbar (:mod:`~calib_gui.window.menus`), the docks and
status-bar labels (:mod:`~calib_gui.window.docks`), the File jobs
(:class:`~calib_gui.window.files.SessionFiles`), Export
(:class:`~calib_gui.window.exporting.Exporting`) and the debounced 3-D scene
(:class:`~calib_gui.window.scene.SceneUpdates`).  What stays here: wiring
the tabs to the controller, which point table is current, the title, the
status line, the window's geometry, closing and drops.

Export (Ctrl+E) asks nothing: it writes a new bundle folder
(:func:`core.export.bundle.export_bundle`) under ``<session folder>/exports``, or
under the folder chosen once with Export To (remembered per session file; an
unsaved session asks once).  The toolbar's Operator field (remembered) goes
into the record; with OpenGL, a picture of the 3-D view goes into the report.

The Positioner and Multi-robot tabs each get a
:class:`~calib_gui.panels.diagnostics.DiagnosticsPanel` beside their results
(fed by the tab from the controller's live diagnostics); Cell > Plan touches
(also a button in the Positioner tab) opens the non-modal
:class:`~calib_gui.dialogs.plan.PlanDialog`.
"""
from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from PySide6.QtCore import QProcess, QSettings, QSize, Qt, QTimer
from PySide6.QtGui import QCloseEvent, QDragEnterEvent, QDropEvent, QGuiApplication
from PySide6.QtWidgets import QApplication, QMainWindow, QMessageBox, QTabWidget, QWidget

from calib_gui.core_text import shown
from calib_gui.tr import tr

from . import i18n
from .controller import SessionController, describe_where
from .dialogs.export import ExportDoneDialog
from .dialogs.recovery import offer_recovery
from .panels.common import ConventionChooser
from .panels.diagnostics import DiagnosticsPanel
from .panels.robot import RobotPanel
from .robot_wiring import install_robot_dock
from .session.autosave import Autosaver, RecoveryStore
from .tabs import CellTab, MultiRobotTab, PositionerTab
from .views.point_table import PointTableView
from .window.docks import build_alignment, build_status, build_view3d
from .window.exporting import SNAPSHOT_SIZE, Exporting
from .window.files import MAX_RECENT, OPEN_FILTER, POINTS_FILTER, SESSION_FILTER, SessionFiles
from .window.menus import build_actions, build_menus, build_toolbar
from .window.scene import SCENE_DELAY_MS, SceneUpdates

__all__ = ["FIRST_SCREEN_SHARE", "MAX_FIRST_SIZE", "MAX_RECENT", "OPEN_FILTER", "POINTS_FILTER", "SCENE_DELAY_MS",
           "SESSION_FILTER", "SNAPSHOT_SIZE", "STATUS_MS", "MainWindow", "first_size"]

#: First start: this share of the screen's available area, at most MAX_FIRST_SIZE.
FIRST_SCREEN_SHARE = 0.9
MAX_FIRST_SIZE = QSize(1700, 980)
#: How long a status-bar message stays (ms).
STATUS_MS = 8000


def first_size(screen: Any) -> QSize:
    """The window size of a first start: :data:`FIRST_SCREEN_SHARE` of the screen's available area, at most
    :data:`MAX_FIRST_SIZE` (a 1366x768 laptop gets 1229x691, a 1920x1080 screen 1700x972 or less)."""
    if screen is None:
        return QSize(MAX_FIRST_SIZE)
    avail = screen.availableGeometry().size()
    return QSize(min(int(avail.width() * FIRST_SCREEN_SHARE), MAX_FIRST_SIZE.width()),
                 min(int(avail.height() * FIRST_SCREEN_SHARE), MAX_FIRST_SIZE.height()))


class MainWindow(SessionFiles, Exporting, SceneUpdates, QMainWindow):
    """The BaseCal main window.

    Parameters
    ----------
    controller : SessionController
    settings : QSettings
        Window geometry, recent files, export folders, convention, tolerances.
    recovery : RecoveryStore, optional
        Where recovery copies go (none: no autosave).
    alignment : object, optional
        ``"auto"`` builds the real AlignmentPanel when importable; None for
        none; or a panel object (a QDockWidget with the panel's signals).
    view3d_factory : callable, optional
        ``factory(parent) -> widget`` with ``set_scene``; default
        :class:`calib_gui.views.view3d.View3D` when importable.
    autosave_ms : int
        Delay of the recovery copy after an edit.
    robot : object, optional
        ``"auto"`` builds the Robot dock (:class:`~calib_gui.panels.robot.RobotPanel`); None for none; or a panel.
    """

    def __init__(self, controller: SessionController, settings: QSettings, *, recovery: RecoveryStore | None = None,
                 alignment: Any = "auto", view3d_factory: Callable[[QWidget], QWidget] | None = None,
                 autosave_ms: int = 3000, robot: Any = "auto") -> None:
        super().__init__()
        self._asked_to_close = False  # True once restart() asked about unsaved changes
        self.ctl = controller
        self.settings = settings
        self.setObjectName("BaseCalMainWindow")
        self.setAcceptDrops(True)
        self.last_view: PointTableView | None = None
        self.last_export: Any = None
        self.export_dialog: ExportDoneDialog | None = None
        self._sized_docks = False
        self._build_tabs()

        self.convention = ConventionChooser(self)
        self.convention.setObjectName("conventionChooser")
        self.convention.set_convention(str(settings.value("convention", "kuka_abc")))
        self.convention.conventionChanged.connect(self._convention_changed)
        self._convention_changed(self.convention.convention, save=False)

        build_view3d(self, view3d_factory)
        self.alignment_panel = build_alignment(self, alignment)
        self.robot_panel = install_robot_dock(self, RobotPanel(None, settings, self) if robot == "auto" else robot)
        build_actions(self)
        build_menus(self)
        build_toolbar(self)
        build_status(self)

        self.autosaver: Autosaver | None = None
        if recovery is not None:
            self.autosaver = Autosaver(controller.document, recovery, autosave_ms, self)
            self.autosaver.failed.connect(self.show_status)

        controller.statusMessage.connect(self.show_status)
        controller.openFailed.connect(lambda text: QMessageBox.critical(self, tr("Cannot open"), text))
        controller.edited.connect(self.statusBar().clearMessage)  # an edit that worked: old complaints go
        controller.errorChanged.connect(self._show_error)
        controller.dirtyChanged.connect(lambda _d: self._update_title())
        controller.fileChanged.connect(lambda _f: self._update_title())
        self._build_scene_timer()
        self._wire_tabs()
        self._restore_geometry()
        self._update_title()
        self._show_error(controller.error)
        self._update_scene(force=True)

    # ------------------------------------------------------------ building
    def _build_tabs(self) -> None:
        """The Positioner, Multi-robot and Cell tabs, with a diagnostics panel beside each tab's results."""
        self.tabs = QTabWidget(self)
        self.tabs.setObjectName("mainTabs")
        self.positioner_tab = PositionerTab(self.ctl, self.settings, self.tabs)
        self.robots_tab = MultiRobotTab(self.ctl, self.tabs)
        self.cell_tab = CellTab(self.ctl, self.tabs)
        self.cell_panel = self.cell_tab.frames
        self.tabs.addTab(self.positioner_tab, tr("&Positioner"))
        self.tabs.addTab(self.robots_tab, tr("M&ulti-robot"))
        self.tabs.addTab(self.cell_tab, tr("&Cell"))
        self.setCentralWidget(self.tabs)
        self.positioner_tab.reveal = lambda: self.tabs.setCurrentWidget(self.positioner_tab)
        self.robots_tab.reveal = lambda: self.tabs.setCurrentWidget(self.robots_tab)
        # outliers, the paper's solutions, geometry warnings and checks beside each tab's results
        # (drawn only while shown: lazy)
        self.positioner_diagnostics = DiagnosticsPanel(None, lazy=True)
        self.positioner_diagnostics.setObjectName("positionerDiagnostics")
        self.positioner_tab.set_diagnostics_panel(self.positioner_diagnostics)
        self.pair_diagnostics = DiagnosticsPanel(None, lazy=True)
        self.pair_diagnostics.setObjectName("pairDiagnostics")
        self.robots_tab.set_diagnostics_panel(self.pair_diagnostics)
        self.panels = [self.positioner_tab.results, self.robots_tab.results, self.cell_panel]

    def _wire_tabs(self) -> None:
        """Point tables report their current touch; switching tab, positioner or pair refocuses the 3D view."""
        for tab in (self.positioner_tab, self.robots_tab):
            tab.viewCreated.connect(self._wire_view)
        for v in self.table_views():
            self._wire_view(v)
        QApplication.instance().focusChanged.connect(self._focus_changed)
        self.tabs.currentChanged.connect(lambda _i: self._refocus())
        self.positioner_tab.combo.currentIndexChanged.connect(lambda _i: QTimer.singleShot(0, self._refocus))
        self.positioner_tab.guideChanged.connect(self._remark)  # the guided mode's touch, marked in the 3-D view
        self.robots_tab.pair_tabs.currentChanged.connect(lambda _i: QTimer.singleShot(0, self._refocus))

    # ------------------------------------------------------------ plumbing
    def _wire_view(self, view: PointTableView) -> None:
        view.message.connect(self.show_status)
        model = view.point_model()

        def current(ix: Any, _prev: Any = None, v: PointTableView = view) -> None:
            m = v.point_model()
            if m is not None and ix.isValid():
                self.ctl.set_current_touch(m.ref, ix.row(), m.columns[ix.column()].key)
        if model is not None:
            view.selectionModel().currentChanged.connect(current)

    def _focus_changed(self, _old: QWidget | None, new: QWidget | None) -> None:
        w = new
        while w is not None and not isinstance(w, PointTableView):
            w = w.parentWidget()
        if isinstance(w, PointTableView) and w.window() is self:
            self.last_view = w
            m, ix = w.point_model(), w.currentIndex()
            if m is not None and ix.isValid():
                self.ctl.set_current_touch(m.ref, ix.row(), m.columns[ix.column()].key)

    def table_views(self) -> list[PointTableView]:
        """Every point table: the positioner axes', the pairs' and the tracks'."""
        return self.positioner_tab.views + self.robots_tab.views + self.robots_tab.track_box.views

    def current_view(self) -> PointTableView | None:
        """The point table the operator worked in last (if still on screen)."""
        if self.last_view in self.table_views():
            return self.last_view
        tab = self.tabs.currentWidget()
        if tab is self.positioner_tab and self.positioner_tab.views:
            return self.positioner_tab.views[0]
        if tab is self.robots_tab and self.robots_tab.views:
            return self.robots_tab.views[max(self.robots_tab.index, 0)]
        if tab is self.robots_tab:
            return self.robots_tab.track_box.current_view()  # a robot on a track and no pair yet
        return None

    def _on_view(self, method: str) -> None:
        view = self.current_view()
        if view is not None:
            getattr(view, method)()

    def show_status(self, text: str) -> None:
        """A status message that expires after :data:`STATUS_MS` (the next successful edit clears it sooner)."""
        self.statusBar().showMessage(text, STATUS_MS)

    def _show_error(self, text: str) -> None:
        self.error_label.setText(text)
        session = self.ctl.session
        self.error_label.setToolTip("\n".join(f"{describe_where(session, w)}: {shown(m)}" if w else shown(m)
                                              for w, m in self.ctl.problems))

    def _convention_changed(self, key: str, save: bool = True) -> None:
        for p in self.panels:
            p.set_convention(key)
        if save:
            self.settings.setValue("convention", key)

    def _update_title(self) -> None:
        name = self.ctl.path.name if self.ctl.path else tr("Untitled")
        self.setWindowTitle(tr("{0}[*] \u2014 BaseCal").format(name))
        self.setWindowModified(self.ctl.dirty)

    def set_language(self, code: str) -> None:
        """Remember the GUI language; it applies at the next start, which is offered now (:meth:`restart`)."""
        changed = code != i18n.language(self.settings)
        self.settings.setValue(i18n.SETTINGS_KEY, code)
        for c, a in self.language_actions.items():
            a.setChecked(c == code)
        self.show_status(tr("Language: {0}. It applies when BaseCal is started again.").format(i18n.LANGUAGES[code]))
        if not changed:
            return
        B = QMessageBox.StandardButton
        answer = QMessageBox.question(self, tr("Language"), tr("Start BaseCal again now, in {0}? The session file is opened "
                                                               "again; unsaved changes are asked about first.").format(
                                          i18n.LANGUAGES[code]), B.Yes | B.No, B.No)
        if answer == B.Yes:
            self.restart()

    def restart(self) -> bool:
        """Start BaseCal again with this session's file and close this window (unsaved changes are asked about
        first, as when closing); False when the operator cancels or the new process cannot start."""
        if not self.maybe_save():
            return False
        path = self.ctl.path
        args = ["-m", "calib_gui.app"] + ([str(path)] if path is not None else [])
        if not QProcess.startDetached(sys.executable, args):
            self.show_status(tr("Could not start BaseCal again: start it yourself to use the new language"))
            return False
        self._asked_to_close = True  # asked above: closing does not ask again
        self.close()
        return True

    def _point_labels(self, every: bool, save: bool = True) -> None:
        if self.view3d is not None and hasattr(self.view3d, "set_point_labels"):
            self.view3d.set_point_labels(True if every else None)
        if save:
            self.settings.setValue("view3d/point_labels", every)

    # ------------------------------------------------------------ recovery
    def offer_recovery(self) -> bool:
        """After a crash: offer the newest recovery copy; True when one was restored."""
        if self.autosaver is None:
            return False
        return offer_recovery(self, self.autosaver, self.ctl, self.show_status)

    # ------------------------------------------------------------ window
    def _restore_geometry(self) -> None:
        geo = self.settings.value("window/geometry")
        if geo is not None:
            self.restoreGeometry(geo)
        else:
            self.resize(first_size(self.screen() or QGuiApplication.primaryScreen()))
        state = self.settings.value("window/state")
        if state is not None:
            self.restoreState(state)

    def showEvent(self, event: Any) -> None:  # noqa: N802 - Qt name
        super().showEvent(event)
        if not self._sized_docks and self.settings.value("window/state") is None:
            # 22 %: at 1920 px the touch tables keep their Residual column; at 1280 the dock keeps 300 px
            self.resizeDocks([self.view3d_dock], [max(300, int(self.width() * 0.22))], Qt.Orientation.Horizontal)
        self._sized_docks = True

    def closeEvent(self, event: QCloseEvent) -> None:  # noqa: N802 - Qt name
        if not self._asked_to_close and not self.maybe_save():
            event.ignore()
            return
        self.settings.setValue("window/geometry", self.saveGeometry())
        self.settings.setValue("window/state", self.saveState())
        self.settings.sync()
        if self.autosaver is not None:
            self.autosaver.close()
        for dock in (self.alignment_panel, self.robot_panel):
            if dock is not None and hasattr(dock, "shutdown"):
                dock.shutdown()
        event.accept()

    def dragEnterEvent(self, event: QDragEnterEvent) -> None:  # noqa: N802 - Qt name
        if self._dropped_file(event) is not None:
            event.acceptProposedAction()
        else:
            event.ignore()

    def dropEvent(self, event: QDropEvent) -> None:  # noqa: N802 - Qt name
        path = self._dropped_file(event)
        if path is not None:
            event.acceptProposedAction()
            QTimer.singleShot(0, lambda: self.open_path(path))

    @staticmethod
    def _dropped_file(event: Any) -> Path | None:
        md = event.mimeData()
        if not md.hasUrls():
            return None
        for url in md.urls():
            if url.isLocalFile() and Path(url.toLocalFile()).suffix.lower() in (".yaml", ".yml", ".csv", ".txt"):
                return Path(url.toLocalFile())
        return None
