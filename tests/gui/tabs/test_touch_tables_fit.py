"""Touch tables at the cell's screen sizes: every column in view (no horizontal scrolling) and no number elided.

A number is elided when its column is narrower than the widest cell
(``sizeHintForColumn``); the horizontal scroll bar's maximum is 0 when every
column is in view.  1280x800 is the smallest screen the cell's pendant PCs and
laptops have; the 3-D dock keeps its first-start share (at most 300 px there).
"""
from __future__ import annotations

import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QApplication

from tests.gui.conftest import sample

SIZES = [(1280, 800), (1366, 768), (1920, 1080)]


def settle(w, rounds: int = 6) -> None:
    for _ in range(rounds):  # resize, then the tab's deferred re-arrangement, then the splitter's layout
        QApplication.processEvents()


def assert_fits(view) -> None:
    m = view.model()
    assert m.rowCount() > 0
    assert view.horizontalScrollBar().maximum() == 0, f"{view.objectName()} scrolls horizontally"
    for c in range(m.columnCount()):
        header = m.headerData(c, Qt.Orientation.Horizontal)
        assert view.columnWidth(c) >= view.sizeHintForColumn(c), f"{view.objectName()}: column {header} elides its widest cell"
        x = view.columnViewportPosition(c)
        assert 0 <= x and x + view.columnWidth(c) <= view.viewport().width(), f"{view.objectName()}: column {header} is cut"


@pytest.mark.parametrize("name", ["dual_rb08.yaml", "cell4_six_pairs.yaml", "track_positioner.yaml"])
@pytest.mark.parametrize("size", SIZES)
def test_pair_tables_show_every_number_without_scrolling(main_window, name, size):
    w = main_window(sample(name))
    w.resize(*size)
    w.tabs.setCurrentWidget(w.robots_tab)
    tab = w.robots_tab
    for q in range(len(tab.views)):
        tab.pair_tabs.setCurrentIndex(q)
        settle(w)
        assert_fits(tab.views[q])
    pose = tab.results.pose_table  # the pair's pose (X..C) is whole too, beside or under the table
    assert pose.columnCount() == 6
    assert pose.horizontalHeader().length() <= pose.viewport().width()
    side = tab.side_tabs.geometry()
    if size[0] >= 1920:  # room for both: the results beside the table
        assert tab.work_split.orientation() == Qt.Orientation.Horizontal
    else:  # the table needs ~700 px: the results go under it
        assert tab.work_split.orientation() == Qt.Orientation.Vertical
    assert side.width() > 0 and side.height() > 0


def test_pair_results_go_back_beside_the_table_when_the_window_widens(main_window):
    w = main_window(sample("dual_rb08.yaml"))
    w.tabs.setCurrentWidget(w.robots_tab)
    tab = w.robots_tab
    w.resize(1280, 800)
    settle(w)
    assert tab.work_split.orientation() == Qt.Orientation.Vertical
    w.resize(1920, 1080)
    settle(w)
    assert tab.work_split.orientation() == Qt.Orientation.Horizontal
    assert_fits(tab.views[0])
    assert tab.side_tabs.width() >= 380


@pytest.mark.parametrize("name", ["hbs150_paper.yaml", "cell3_positioner.yaml", "track_positioner.yaml"])
@pytest.mark.parametrize("size", SIZES)
def test_positioner_touch_tables_show_every_number_without_scrolling(main_window, name, size):
    w = main_window(sample(name))
    w.resize(*size)
    w.tabs.setCurrentWidget(w.positioner_tab)
    settle(w)
    views = [v for v in w.positioner_tab.views if v.isVisible() and v.model().rowCount()]
    assert views
    for v in views:
        assert_fits(v)


@pytest.mark.parametrize("name", ["hbs150_paper.yaml", "track_positioner.yaml"])
def test_touch_tables_fit_when_the_window_opens_at_1280_and_the_session_arrives_later(main_window, qtbot, name):
    """The application's own start: the window sized to the screen and shown with its 3-D dock at the
    first-start share (300 px at 1280), then the file read on a worker: the tables take the width
    their columns need from the results beside them (before, a 300-px dock left them 1 px short)."""
    w = main_window(None, show=False)
    w.resize(1280, 800)
    w.show()
    qtbot.waitExposed(w)
    w.open_path(sample(name))
    qtbot.waitUntil(lambda: w.ctl.path is not None and not w.ctl.loading and w.ctl.results is not None, timeout=30_000)
    w.ctl.wait_idle()
    settle(w)
    assert w.view3d_dock.isVisible() and w.view3d_dock.width() >= 300
    views = [v for v in w.positioner_tab.views if v.isVisible() and v.model().rowCount()]
    assert views
    for v in views:
        assert_fits(v)
    assert w.positioner_tab.side_tabs.width() >= 260  # the results keep their column
