"""The main window's actions, menus and toolbar (File, Edit, Cell, View, Language, Help).

:func:`build_actions` creates every window-level ``QAction`` as an attribute of
the window (``window.save_action``, ``window.record_action``, ...), then
:func:`build_menus` and :func:`build_toolbar` place them, with the tabs' own
actions (add robot, add positioner, plan, guide) in the Cell menu.  The
window's slots (``save``, ``export``, ``set_language``, ...) are connected by
name, so the window must have them before this runs.
"""
from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PySide6.QtCore import Qt
from PySide6.QtGui import QAction, QActionGroup, QKeySequence
from PySide6.QtWidgets import QDockWidget, QLineEdit, QMainWindow

from calib_gui.tr import tr

from .. import i18n
from ..dialogs.backup_compare import compare_and_export
from ..dialogs.help import build_help_menu
from ..tabs import labelled

__all__ = ["action", "build_actions", "build_menus", "build_toolbar"]

K = QKeySequence.StandardKey


def action(window: QMainWindow, text: str, slot: Callable[..., Any], keys: Any = None, tip: str = "") -> QAction:
    """A window action: ``keys`` is a standard key, a list of ``QKeySequence`` or None; ``tip`` is its status and tool tip."""
    a = QAction(text, window)
    if keys is not None:
        a.setShortcuts(keys if isinstance(keys, list) else [QKeySequence(keys)])
    if tip:
        a.setStatusTip(tip)
        a.setToolTip(tip)
    a.triggered.connect(lambda _checked=False: slot())
    return a


def _file_actions(w: Any) -> None:
    w.new_action = action(w, tr("&New"), w.new_session, K.New, tr("Start a new session"))
    w.open_action = action(w, tr("&Open\u2026"), w.open_dialog, K.Open, tr("Open a session file"))
    w.save_action = action(w, tr("&Save"), w.save, K.Save, tr("Save the session"))
    w.save_as_action = action(w, tr("Save &As\u2026"), w.save_as, [QKeySequence("Ctrl+Shift+S")], tr("Save under a new name"))
    w.import_action = action(w, tr("&Import points (CSV)\u2026"), w.import_dialog, [QKeySequence("Ctrl+I")],
                             tr("Append touches from a CSV file to the current axis table"))
    w.export_action = action(w, tr("&Export"), w.export, [QKeySequence("Ctrl+E")],
                             tr("Write the results bundle (YAML, JSON, CSV, snippets, report) into a new folder under the "
                             "session's exports folder, no questions asked"))
    w.export_to_action = action(w, tr("Export &To\u2026"), lambda: w.export(ask=True), [QKeySequence("Ctrl+Shift+E")],
                                tr("Choose the export folder (remembered for this session), then export"))
    w.compare_backup_action = action(w, tr("Compare with controller &backup\u2026"), lambda: compare_and_export(w), [],
                                     tr("Read a controller backup, show its frames next to the new calibration, "
                                     "and export with patched copies of the backup"))
    w.quit_action = action(w, tr("&Quit"), w.close, [QKeySequence("Ctrl+Q")], tr("Close BaseCal"))


def _edit_actions(w: Any) -> None:
    w.undo_action = w.ctl.undo_stack.createUndoAction(w, tr("&Undo"))
    w.undo_action.setShortcuts([QKeySequence(K.Undo)])
    w.redo_action = w.ctl.undo_stack.createRedoAction(w, tr("&Redo"))
    w.redo_action.setShortcuts([QKeySequence("Ctrl+Y"), QKeySequence("Ctrl+Shift+Z")])
    w.record_action = action(w, tr("&Record touch from the robot"), w.ctl.record_from_robot, [QKeySequence("F9")],
                             tr("Read the TCP and the positioner's joints from the controller into the selected row, "
                                "then go to the next row"))
    w.record_action.setShortcutContext(Qt.ShortcutContext.WindowShortcut)
    w.record_action.setEnabled(w.robot_panel is not None)
    w.add_row_action = action(w, tr("Add row\tCtrl++"), lambda: w._on_view("add_row"))
    w.remove_rows_action = action(w, tr("Remove rows\tCtrl+-"), lambda: w._on_view("remove_selected_rows"))


def _view_actions(w: Any) -> None:
    w.reset_view_action = action(w, tr("Frame &all (3D view)"), w._reset_view, [QKeySequence("Ctrl+0")],
                                 tr("Show the whole cell; the view follows the work again after the camera was moved"))
    w.frame_active_action = action(w, tr("&Frame the active positioner or pair"), w._frame_active,
                                   [QKeySequence("Ctrl+.")], tr("Frame what the current tab works on (done "
                                   "after every change unless the camera was moved)"))
    for a in (w.reset_view_action, w.frame_active_action):
        a.setShortcutContext(Qt.ShortcutContext.WindowShortcut)
    w.point_labels_action = QAction(tr("Label every touch in the 3D view"), w)
    w.point_labels_action.setCheckable(True)
    w.point_labels_action.setToolTip(tr("Off: touch labels are drawn only when there are few (they hide each other)"))
    w.point_labels_action.setChecked(str(w.settings.value("view3d/point_labels", "false")).lower() == "true")
    w.point_labels_action.toggled.connect(w._point_labels)
    w._point_labels(w.point_labels_action.isChecked(), save=False)


def build_actions(window: QMainWindow) -> None:
    """Create the window's File, Edit and View actions (attributes ``*_action`` of ``window``)."""
    _file_actions(window)
    _edit_actions(window)
    _view_actions(window)


def _fill(menu: Any, actions: tuple[QAction | None, ...]) -> None:
    """Add ``actions`` to ``menu`` (None: a separator)."""
    for a in actions:
        menu.addSeparator() if a is None else menu.addAction(a)


def _language_menu(w: Any, view_menu: Any) -> None:
    w.language_menu = view_menu.addMenu(tr("&Language (applies at next start)"))  # which is offered at once
    w.language_actions = {}
    group = QActionGroup(w)
    current = i18n.language(w.settings)
    for code, name in i18n.LANGUAGES.items():
        a = w.language_menu.addAction(name)
        a.setCheckable(True)
        a.setChecked(code == current)
        a.triggered.connect(lambda _c=False, code=code: w.set_language(code))
        group.addAction(a)
        w.language_actions[code] = a


def build_menus(window: QMainWindow) -> None:
    """The menu bar: File (with Open Recent, ``window.recent_menu``), Edit, Cell, View (with Language), Help."""
    w: Any = window
    mb = w.menuBar()
    f = mb.addMenu(tr("&File"))
    _fill(f, (w.new_action, w.open_action))
    w.recent_menu = f.addMenu(tr("Open &Recent"))
    w.recent_menu.aboutToShow.connect(w._fill_recent)
    w.recent_menu.setToolTipsVisible(True)  # each entry's tooltip is the file's full path
    w._fill_recent()
    _fill(f, (w.save_action, w.save_as_action, None, w.import_action, w.export_action, w.export_to_action,
              w.compare_backup_action, None, w.quit_action))
    _fill(mb.addMenu(tr("&Edit")), (w.undo_action, w.redo_action, None, w.add_row_action, w.remove_rows_action, None,
                                    w.record_action))
    pos, robots = w.positioner_tab, w.robots_tab
    _fill(mb.addMenu(tr("Ce&ll")), (robots.add_robot_action, robots.remove_robot_action, None,
                                    pos.add_positioner_action, pos.remove_positioner_action, pos.add_axis_action, None,
                                    robots.add_pair_action, robots.remove_pair_action, None, pos.plan_action, pos.guide_action))
    for a in (robots.add_robot_action, pos.add_positioner_action, pos.add_axis_action, robots.add_pair_action):
        a.setShortcutContext(Qt.ShortcutContext.WindowShortcut)
    v = mb.addMenu(tr("&View"))
    v.addAction(w.view3d_dock.toggleViewAction())
    for dock in (w.alignment_panel, w.robot_panel):
        if isinstance(dock, QDockWidget):
            v.addAction(dock.toggleViewAction())
    _fill(v, (w.reset_view_action, w.frame_active_action, w.point_labels_action, None))
    _language_menu(w, v)
    w.help_actions = build_help_menu(w, w.show_status)


def build_toolbar(window: QMainWindow) -> None:
    """The Main toolbar: file and undo actions, the convention chooser and the Operator field (``window.operator_edit``)."""
    w: Any = window
    tb = w.addToolBar(tr("Main"))
    tb.setObjectName("MainToolBar")
    _fill(tb, (w.new_action, w.open_action, w.save_action, w.save_as_action, w.export_action, None,
               w.undo_action, w.redo_action, None))
    tb.addWidget(labelled(tr(" Con&vention "), w.convention, w))
    tb.addWidget(w.convention)
    tb.addSeparator()
    w.operator_edit = QLineEdit(str(w.settings.value("export/operator", "") or ""), w)
    w.operator_edit.setObjectName("operatorEdit")
    w.operator_edit.setPlaceholderText(tr("name for the record"))
    w.operator_edit.setToolTip(tr("Operator: written into every export (results and report); remembered"))
    w.operator_edit.setMaximumWidth(180)
    w.operator_edit.textChanged.connect(lambda text: w.settings.setValue("export/operator", text.strip()))
    tb.addWidget(labelled(tr(" Op&erator "), w.operator_edit, w))
    tb.addWidget(w.operator_edit)
