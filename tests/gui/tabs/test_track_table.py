"""The Multi-robot tab's track touch table: typed and pasted values reach the session and the track fit, a bad one
stays red in its editor, Undo takes edits back, the table fits a 1280x800 screen, and its residuals are the core's.

Ground truth: the residuals are recomputed here from the touches (a linear least-squares fit of ``x_i = P - t_i d``
with numpy for a track fitted alone; :func:`core.calibration.track.calibrate_track_pair` on a copy of the session
for a track fitted with its pair).
"""
from __future__ import annotations

import copy

import numpy as np
import pytest
from PySide6.QtCore import Qt
from PySide6.QtGui import QGuiApplication
from PySide6.QtWidgets import QAbstractItemView, QApplication

from calib_gui.models.cells import INVALID_BG, MISSING_BG, OUTLIER_BG, OUTLIER_MARK
from calib_gui.views.point_table import INVALID_EDITOR_STYLE
from core.calibration.track import calibrate_track_pair
from core.io.session_file import load_session
from core.model.session import Session, Track, TrackTouch, Units

from ..conftest import activate, key, sample
from ..views.test_point_entry import type_in
from .test_touch_tables_fit import SIZES, assert_fits, settle

CTRL = Qt.KeyboardModifier.ControlModifier
SAMPLE = "track_positioner.yaml"  # B on a track: 5 touches of its own, and pair A-B touches with track values


def track_table(w):
    """The Multi-robot tab (made current), its track table view and model."""
    tab = w.robots_tab
    w.tabs.setCurrentWidget(tab)
    settle(w)
    view = tab.track_box.current_view()
    assert view is not None and tab.track_box.isVisible()
    return tab, view, view.point_model()


def shown_residuals(m) -> list[str]:
    c = m.column_of("residual")
    return [m.data(m.index(r, c), Qt.ItemDataRole.EditRole) for r in range(m.rowCount())]


def core_pair_track_residuals(session) -> tuple[float | None, ...]:
    """The track residuals of the fit of pair 0 with its slave's track, computed on a copy of the session."""
    s = copy.deepcopy(session)
    _pair, track, errors, _warnings = calibrate_track_pair(s.pairs[0], s, "pairs[0]", 0)
    assert not errors and track is not None
    return track.residuals


def lstsq_residuals(touches: list[TrackTouch], leave_out: int | None = None) -> np.ndarray:
    """|x_i - (P - t_i d)| of every touch for the least-squares P, d (equal weights) of the touches but ``leave_out``:
    independent of the core's fit."""
    t = np.array([k.track for k in touches], float)
    x = np.array([k.xyz for k in touches], float)
    keep = np.arange(len(t)) != leave_out
    coef, *_ = np.linalg.lstsq(np.column_stack([np.ones(len(t)), -t])[keep], x[keep], rcond=None)
    return np.linalg.norm(x - (coef[0] - t[:, None] * coef[1]), axis=1)


def synthetic_track_session(seed: int = 11, bad: int | None = None) -> Session:
    """Robot R alone on a 0..2400 mm track touching one point (0.05 mm noise, laser sigma 0.1 mm); ``bad``: that touch
    1 mm off in Z."""
    rng = np.random.default_rng(seed)
    d = np.array([0.02, 0.9995, -0.01])
    d /= np.linalg.norm(d)
    P = np.array([850.0, -600.0, 310.0])
    touches = []
    for i, t in enumerate(np.linspace(0.0, 2400.0, 7)):
        x = P - t * d + rng.normal(0.0, 0.05, 3)
        if i == bad:
            x = x + np.array([0.0, 0.0, 1.0])
        touches.append(TrackTouch(track=float(t), xyz=[round(float(v), 4) for v in x], label=f"T{i + 1}", alignment="laser"))
    return Session(robots=["R"], name="synthetic track", units=Units(length="mm"), touch_sigma={"laser": 0.1, "visual": 0.3},
                   tracks=[Track("R", touches)])


def test_the_sample_track_table_shows_the_core_residuals(main_window):
    w = main_window(sample(SAMPLE))
    tab, view, m = track_table(w)
    assert tab.track_box.title().startswith("Track of B")
    assert [m.headerData(c, Qt.Orientation.Horizontal) for c in range(m.columnCount())] == [
        "Label", "Track [mm]", "X [mm]", "Y [mm]", "Z [mm]", "Alignment", "Enabled", "Residual [mm]"]
    assert m.rowCount() == len(w.ctl.session.tracks[0].touches) == 5
    expected = core_pair_track_residuals(load_session(sample(SAMPLE)))
    assert all(r is not None for r in expected)
    assert shown_residuals(m) == [f"{r:.3f}" for r in expected]
    assert [m.residual(r) for r in range(m.rowCount())] == pytest.approx(expected, abs=1e-9)


def test_a_track_fitted_alone_shows_the_residuals_of_the_fit_without_its_outlier_and_flags_it(main_window):
    """T4 is 1 mm (10 sigma) off: the fit leaves it out (it does not drag the travel) and shows its full residual."""
    s = synthetic_track_session(bad=3)
    w = main_window(session=copy.deepcopy(s))
    w.ctl.wait_idle()
    assert w.ctl.results.track("R") is not None and w.ctl.results.track("R").source == "track touches"
    _tab, view, m = track_table(w)
    expected = lstsq_residuals(s.tracks[0].touches, leave_out=3)
    assert expected[3] > 0.9 and max(np.delete(expected, 3)) < 0.2
    assert [m.residual(r) for r in range(m.rowCount())] == pytest.approx(expected.tolist(), abs=1e-6)
    c = m.column_of("residual")
    assert [m.data(m.index(r, c), Qt.ItemDataRole.EditRole) for r in range(m.rowCount())] == [f"{r:.3f}" for r in expected]
    # the diagnostics flag the touch whose removal makes the fit consistent, and say what leaving it out changes
    for r in range(m.rowCount()):
        cell = m.index(r, c)
        if r == 3:
            assert m.data(cell) == f"{OUTLIER_MARK} {expected[r]:.3f}"
            assert m.data(cell, Qt.ItemDataRole.BackgroundRole).color() == OUTLIER_BG
            assert m.headerData(r, Qt.Orientation.Vertical).startswith(OUTLIER_MARK)
            tip = m.data(cell, Qt.ItemDataRole.ToolTipRole)
            assert "Outlier" in tip and "moves the base at the track's far end" in tip
        else:
            assert m.data(cell) == f"{expected[r]:.3f}" and m.data(cell, Qt.ItemDataRole.BackgroundRole) is None


def test_a_mistyped_track_value_is_named_in_red_and_one_click_types_it_back(main_window, qtbot):
    s = synthetic_track_session()
    s.tracks[0].touches[2].track = 80.0  # 800 typed with the decimal point shifted
    w = main_window(session=copy.deepcopy(s))
    w.ctl.wait_idle()
    tab, _view, _m = track_table(w)
    assert w.verdict_label.isVisible() and w.verdict_label.text() == "\u2716 track of R inconsistent: suspect T3"
    banner = tab.track_box.verdict_banner
    assert banner.isVisible() and "T3 is the outlier" in banner.label.text()
    assert "T3 track: typed 80, the other touches say 800" in banner.label.text()
    (button,) = banner.buttons
    assert button.text() == "Apply: T3 track \u2192 800"
    button.click()
    w.ctl.wait_idle()
    assert w.ctl.session.tracks[0].touches[2].track == 800.0
    assert not w.verdict_label.isVisible() and not banner.isVisible()
    w.ctl.undo_stack.undo()
    w.ctl.wait_idle()
    assert w.ctl.session.tracks[0].touches[2].track == 80.0 and banner.isVisible()


def test_typing_a_track_value_changes_the_session_and_the_fit_and_undo_restores(main_window, qtbot):
    w = main_window(sample(SAMPLE))
    activate(qtbot, w)
    _tab, view, m = track_table(w)
    before = shown_residuals(m)
    view.setFocus()
    view.set_cell(2, m.column_of("track"))
    type_in(qtbot, "1010")
    key(qtbot, Qt.Key.Key_Return)
    qtbot.waitUntil(lambda: view.state() != QAbstractItemView.State.EditingState)
    w.ctl.wait_idle()
    assert w.ctl.session.tracks[0].touches[2].track == 1010.0
    after = core_pair_track_residuals(w.ctl.session)
    assert shown_residuals(m) == [f"{r:.3f}" for r in after] != before
    assert after[2] > 1.0  # 10 mm off the line the other touches and the pair give
    assert w.ctl.undo_stack.undoText() == "Edit Track of T3"
    w.ctl.undo_stack.undo()
    w.ctl.wait_idle()
    assert w.ctl.session == load_session(sample(SAMPLE))
    assert shown_residuals(m) == before


def test_a_bad_value_stays_red_in_its_editor_and_changes_nothing(main_window, qtbot):
    w = main_window(sample(SAMPLE))
    activate(qtbot, w)
    _tab, view, m = track_table(w)
    view.setFocus()
    view.set_cell(1, m.column_of("track"))
    editor = type_in(qtbot, "5OO")
    key(qtbot, Qt.Key.Key_Return)
    assert view.state() == QAbstractItemView.State.EditingState and QApplication.focusWidget() is editor
    assert editor.styleSheet() == INVALID_EDITOR_STYLE
    assert editor.toolTip() == "Track [mm], row 2: '5OO' is not a number"
    assert w.statusBar().currentMessage() == editor.toolTip()
    assert w.ctl.session == load_session(sample(SAMPLE)) and w.ctl.undo_stack.count() == 0
    qtbot.keyClick(editor, Qt.Key.Key_Escape)
    qtbot.waitUntil(lambda: view.state() != QAbstractItemView.State.EditingState)
    assert w.ctl.session.tracks[0].touches[1].track == 500


def test_a_pasted_pendant_line_fills_x_y_z_of_the_row(main_window, qtbot):
    w = main_window(sample(SAMPLE))
    activate(qtbot, w)
    _tab, view, m = track_table(w)
    view.setFocus()
    view.set_cell(1, m.column_of("xyz.0"))
    QGuiApplication.clipboard().setText("{E6POS: X 910.5, Y -219.25, Z 290.75, A 0, B 90, C 0, S 6, T 27, E1 500}")
    key(qtbot, Qt.Key.Key_V, CTRL)
    w.ctl.wait_idle()
    touch = w.ctl.session.tracks[0].touches[1]
    assert touch.xyz == [910.5, -219.25, 290.75] and touch.track == 500
    assert w.ctl.undo_stack.count() == 1
    assert "Pasted X Y Z of 1 pose" in w.statusBar().currentMessage()
    assert shown_residuals(m) == [f"{r:.3f}" for r in core_pair_track_residuals(w.ctl.session)]
    w.ctl.undo_stack.undo()
    assert w.ctl.session == load_session(sample(SAMPLE))


def test_add_and_remove_track_touches(main_window, qtbot):
    w = main_window(sample(SAMPLE))
    tab, view, m = track_table(w)
    tab.track_box.add_row_action.trigger()
    touches = w.ctl.session.tracks[0].touches
    assert m.rowCount() == len(touches) == 6
    new = touches[5]
    assert new.label == "T6" and new.track is None and new.xyz == [None, None, None]
    assert m.data(m.index(5, m.column_of("track")), Qt.ItemDataRole.BackgroundRole).color() == MISSING_BG
    w.ctl.wait_idle()
    assert not [e for e in w.ctl.results.errors]  # a row still to type is left out, not an error
    view.set_cell(0, 0)
    tab.track_box.remove_row_action.trigger()
    assert [t.label for t in w.ctl.session.tracks[0].touches] == ["T2", "T3", "T4", "T5", "T6"]
    w.ctl.undo_stack.undo()
    w.ctl.undo_stack.undo()
    assert w.ctl.session == load_session(sample(SAMPLE))


def test_a_problem_on_a_track_touch_selects_its_row(main_window):
    w = main_window(sample(SAMPLE))
    tab, view, m = track_table(w)
    assert tab.select_touch("tracks[0].touches[3]")
    assert view.currentIndex().row() == 3 and tab.track_box.index == 0
    assert not tab.select_touch("tracks[1].touches[0]")


@pytest.mark.parametrize("size", SIZES)
def test_the_track_table_shows_every_number_without_scrolling(main_window, size):
    w = main_window(sample(SAMPLE))
    w.resize(*size)
    _tab, view, _m = track_table(w)
    settle(w)
    assert_fits(view)
    assert view.viewport().height() >= view.verticalHeader().length()  # every touch in view, no vertical scrolling
    assert_fits(w.robots_tab.views[0])  # and the pair table above it still fits


def test_a_file_with_a_bad_track_value_opens_with_that_cell_red(main_window, qtbot, dialogs, tmp_path):
    text = sample(SAMPLE).read_text(encoding="utf-8").replace("{label: T2, track: 500,", "{label: T2, track: 5OO,")
    path = tmp_path / "typo.yaml"
    path.write_text(text, encoding="utf-8")
    w = main_window(None, recovery=False)
    activate(qtbot, w)
    assert w.open_path(path, ask=False)
    assert dialogs.kinds() == [] and "typo.yaml with 1 bad value marked red" in w.statusBar().currentMessage()
    _tab, view, m = track_table(w)
    ix = m.index(1, m.column_of("track"))
    assert m.data(ix) == "" and m.data(ix, Qt.ItemDataRole.BackgroundRole).color() == INVALID_BG
    line = next(i for i, ln in enumerate(text.splitlines(), start=1) if "5OO" in ln)
    assert m.data(ix, Qt.ItemDataRole.ToolTipRole).startswith(f"The file's value is bad (line {line}: expected a number, got '5OO')")
    assert m.residual(1) is None  # left out of the fit until typed
    view.setFocus()
    view.set_cell(1, m.column_of("track"))
    type_in(qtbot, "500")
    key(qtbot, Qt.Key.Key_Return)
    qtbot.waitUntil(lambda: m.data(ix, Qt.ItemDataRole.BackgroundRole) is None)
    w.ctl.wait_idle()
    assert w.ctl.session == load_session(sample(SAMPLE))
    assert shown_residuals(m) == [f"{r:.3f}" for r in core_pair_track_residuals(w.ctl.session)]


def test_two_tracks_get_a_tab_each_and_the_selection_picks_one(main_window, qtbot):
    s = load_session(sample(SAMPLE))
    s.tracks.append(Track("A", [TrackTouch(track=0.0, xyz=[1.0, 2.0, 3.0], label="T1")]))
    w = main_window(session=s)
    tab, view, m = track_table(w)
    assert tab.track_box.tabs.tabBar().isVisible() and [tab.track_box.tabs.tabText(k) for k in range(2)] == ["Track of B", "Track of A"]
    assert tab.track_box.index == 0 and m.rowCount() == 5  # the pair's slave B
    robot_a = tab.robot_list.item(0)
    assert robot_a.text() == "A"
    qtbot.mouseClick(tab.robot_list.viewport(), Qt.MouseButton.LeftButton, pos=tab.robot_list.visualItemRect(robot_a).center())
    assert tab.track_box.index == 1 and tab.track_box.current_view().point_model().rowCount() == 1
    assert tab.track_box.title().startswith("Track of A")
    tab.robot_list.setCurrentRow(1)  # robot B, by the keyboard
    assert tab.track_box.index == 0 and tab.track_box.title().startswith("Track of B")


def test_four_decimal_coordinates_are_not_elided(main_window):
    """Values typed with 4 decimals (-1399.8027) are wider than the 4-digit minimum the columns start from."""
    w = main_window(session=synthetic_track_session())
    w.resize(1280, 800)
    _tab, view, m = track_table(w)
    assert max(len(m.number_text(r, m.column_of("xyz.1"))) for r in range(m.rowCount())) >= 10
    assert_fits(view)
