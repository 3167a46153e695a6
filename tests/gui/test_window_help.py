"""The window's first size, Help menu (shortcuts from the live actions, About, local docs),
the export report dialog with Open folder, the language choice and the 3-D framing actions."""
from __future__ import annotations

from pathlib import Path

import pytest
from PySide6.QtCore import QRect, QSize
from PySide6.QtGui import QAction, QDesktopServices, QKeySequence
from PySide6.QtWidgets import QApplication

import core
from calib_gui.dialogs import help as help_dialogs
from calib_gui.dialogs.help import ShortcutsDialog, about_text, shortcut_rows
from calib_gui.main_window import MAX_FIRST_SIZE, first_size

from .conftest import sample


class _Screen:
    def __init__(self, w: int, h: int) -> None:
        self._geo = QRect(0, 0, w, h)

    def availableGeometry(self) -> QRect:  # noqa: N802 - Qt's name
        return self._geo


@pytest.mark.parametrize(("w", "h", "expected"), [(1366, 768 - 40, QSize(1229, 655)), (1280, 800 - 30, QSize(1152, 693)),
                                                  (1920, 1080 - 40, QSize(1700, 936)), (3840, 2160, MAX_FIRST_SIZE)])
def test_first_start_fits_the_available_screen(w, h, expected):
    assert first_size(_Screen(w, h)) == expected


def test_first_window_is_no_larger_than_the_screen(main_window):
    w = main_window(sample("hbs150_paper.yaml"))
    avail = w.screen().availableGeometry()
    assert w.width() <= max(avail.width(), w.minimumSizeHint().width()) and w.height() <= max(avail.height(), w.minimumSizeHint().height())
    assert w.width() <= MAX_FIRST_SIZE.width() and w.height() <= MAX_FIRST_SIZE.height()


def test_f1_lists_every_shortcut_from_the_actions(main_window, qtbot):
    w = main_window(sample("hbs150_paper.yaml"))
    rows = shortcut_rows(w)
    keys = {k for _what, k, _menu in rows}
    native = QKeySequence.SequenceFormat.NativeText
    for a in (w.save_action, w.export_action, w.reset_view_action, w.frame_active_action, w.help_actions["shortcuts"]):
        assert any(a.shortcut().toString(native) in k for k in keys), a.text()
    assert ("Save", QKeySequence(QKeySequence.StandardKey.Save).toString(native), "File") in rows
    assert any(k == "Ctrl++" for k in keys)  # "Add row\tCtrl++": a table's own key, named in the action text
    assert any(k.startswith("Alt+1") for k in keys)  # the tabs' QShortcuts into their tables
    # a new action is listed at once: the list cannot go stale
    extra = QAction("Brand new thing", w)
    extra.setShortcut(QKeySequence("Ctrl+Alt+J"))
    w.addAction(extra)
    assert ("Brand new thing", "Ctrl+Alt+J", "") in shortcut_rows(w)
    w.help_actions["shortcuts"].trigger()
    dlg = w.help_dialog
    assert isinstance(dlg, ShortcutsDialog) and dlg.isVisible()
    assert dlg.table.rowCount() == len(dlg.rows) >= 15
    assert "F1" in {dlg.table.item(r, 1).text() for r in range(dlg.table.rowCount())} or any(
        "F1" in dlg.table.item(r, 1).text() for r in range(dlg.table.rowCount()))


def test_about_says_version_and_that_no_licence_is_chosen(main_window):
    w = main_window(None)
    assert core.__version__ in about_text() and "No licence chosen yet" in about_text()
    w.help_actions["about"].trigger()
    box = w.help_dialog
    assert box.isVisible() and core.__version__ in box.text()
    assert not box.isModal()  # the window keeps its keyboard
    box.close()


def test_help_opens_the_local_docs(main_window, monkeypatch):
    opened = []
    monkeypatch.setattr(QDesktopServices, "openUrl", lambda url: opened.append(url.toLocalFile()) or True)
    w = main_window(None)
    for _text, rel in help_dialogs.DOCS:
        a = w.help_actions[rel]
        assert a.isEnabled() and (help_dialogs.ROOT / rel).is_file()
        a.trigger()
    assert [Path(p).name for p in opened] == ["README.md", "session-format.md", "controllers.md", "robot-connections.md"]


def test_export_shows_what_was_written_and_opens_the_folder(main_window, monkeypatch, tmp_path):
    opened = []
    monkeypatch.setattr(QDesktopServices, "openUrl", lambda url: opened.append(url.toLocalFile()) or True)
    src = tmp_path / "cell.yaml"
    src.write_text(sample("dual_rb08.yaml").read_text())
    w = main_window(src)
    out = w.export()
    dlg = w.export_dialog
    assert out is not None and dlg is not None and dlg.isVisible()
    assert dlg.folder_label.text() == str(out.folder)
    shown = [dlg.files.item(i).text() for i in range(dlg.files.count())]
    assert len(shown) == len(out.files) and "frames.csv" in " ".join(shown)
    assert all((out.folder / s).exists() for s in shown)
    dlg.open_button.click()
    assert opened == [str(out.folder)]


def test_frame_actions_reach_the_view(main_window):
    w = main_window(sample("cell3_positioner.yaml"))
    v = w.view3d
    assert w.focus_key() == "HBS150"
    v.user_moved = True
    w.frame_active_action.trigger()
    assert not v.user_moved and v.focus == "HBS150"
    w.tabs.setCurrentWidget(w.cell_tab)
    QApplication.processEvents()
    assert w.focus_key() is None and v.focus is None
    v.user_moved = True
    w.reset_view_action.trigger()
    assert not v.user_moved


@pytest.mark.parametrize("size", [(1280, 800), (1366, 768), (1920, 1080)])
def test_results_and_frames_fit_without_cutting_a_number(main_window, size):
    from PySide6.QtWidgets import QScrollArea

    w = main_window(sample("cell3_loop.yaml"))
    w.resize(*size)
    QApplication.processEvents()
    results = w.positioner_tab.results
    scroll = results.findChild(QScrollArea)
    QApplication.processEvents()
    assert not scroll.horizontalScrollBar().isVisible()  # the body fits the pane: nothing cut at its right edge
    for fields in results.axis_fields:
        for lab in fields.values():
            if lab.text():
                assert lab.width() >= lab.minimumSizeHint().width(), lab.text()
                assert lab.geometry().right() <= scroll.viewport().width(), lab.text()
    w.tabs.setCurrentWidget(w.cell_tab)
    QApplication.processEvents()
    t = w.cell_panel.frames_table
    assert t.horizontalHeader().length() <= t.viewport().width()  # every column (the sigmas too) in view
    frames_scroll = w.cell_panel.findChild(QScrollArea)
    assert not frames_scroll.horizontalScrollBar().isVisible()


@pytest.mark.parametrize(("size", "wide"), [((1280, 800), False), ((1920, 1080), True)])
def test_nominal_checks_fit_the_results_pane(main_window, qtbot, size, wide):
    """At 1280x800 the results pane is ~260 px: the nominal grid turns into blocks, nothing scrolls sideways."""
    from PySide6.QtWidgets import QScrollArea

    w = main_window(sample("hbs150_paper.yaml"))
    w.resize(*size)
    QApplication.processEvents()
    results = w.positioner_tab.results
    scroll = results.findChild(QScrollArea)
    g = results.nominal
    QApplication.processEvents()
    assert g.wide is wide
    assert not scroll.horizontalScrollBar().isVisible()
    body = scroll.widget()
    shown = [*g.nominal_edits.values(), *g.tolerance_edits.values(), *g.deviations.values(), *g.results.values(),
             *g.names.values()]
    assert g.deviations["link_length"].text() and g.results["link_length"].text()  # the sample has a nominal
    boxes = []
    for widget in shown:
        assert widget.isVisible()
        top_left = widget.mapTo(body, widget.rect().topLeft())
        box = widget.rect().translated(top_left)
        assert box.left() >= 0 and box.right() <= scroll.viewport().width(), widget.objectName() or widget.text()
        if hasattr(widget, "minimumSizeHint") and not hasattr(widget, "setPlaceholderText"):
            assert widget.width() >= widget.minimumSizeHint().width(), widget.text()  # a value is never cut
        boxes.append(box)
    for i, a in enumerate(boxes):  # no two cells on top of each other
        assert not any(a.intersects(b) for b in boxes[i + 1:])
    # a grid alone switches by its width: the table from wide_width() on, blocks below it
    from calib_gui.panels.nominal import NominalGrid

    alone = NominalGrid([("link_length", "Link length"), ("axis_angle", "Axis angle")])
    qtbot.addWidget(alone)
    alone.show()
    alone.set_deviation("link_length", "-0.571 mm")
    QApplication.processEvents()  # polished: the size hints are final
    for extra, expect in ((5, True), (-1, False), (0, True)):
        alone.resize(alone.wide_width() + extra, alone.height())
        QApplication.processEvents()
        assert alone.wide is expect, extra
    alone.set_result("link_length", "\u2714 PASS (\u2264 3\u03c3) and a longer text")  # a longer value: blocks again
    assert alone.wide is False
