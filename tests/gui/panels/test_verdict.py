"""A mistyped number is found where the operator looks (status bar, results header, in red, naming the
suspect) and the "did you mean" suggestion is applied with one click, as one undoable edit."""
from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtCore import Qt

from core.io.session_file import load_session
from core.solve import solve

SAMPLES = Path(__file__).resolve().parents[3] / "sample_sessions"


def slipped():
    s = load_session(SAMPLES / "hbs150_paper.yaml")
    b3 = s.positioners[0].axes[0].touches[2]
    assert b3.label == "B3" and b3.xyz[2] == 40.221
    b3.xyz[2] = -40.221  # the sign slip
    return s


def origins(results):
    return np.array([a.origin for a in results.positioner("HBS150").axes])


def test_b3_sign_slip_is_named_and_fixed_with_one_click(main_window, qtbot):
    clean = solve(load_session(SAMPLES / "hbs150_paper.yaml"))
    w = main_window(None, session=slipped())
    w.ctl.wait_idle(30_000)
    assert w.ctl.diagnostics is not None
    w.tabs.setCurrentWidget(w.cell_tab)  # the status bar says it whatever tab is in front
    label = w.verdict_label
    assert label.isVisibleTo(w) and label.text() == "\u2716 HBS150 inconsistent: suspect B3"
    assert "b00020" in label.styleSheet()
    w.tabs.setCurrentWidget(w.positioner_tab)
    banner = w.positioner_tab.results.verdict_banner
    assert banner.isVisibleTo(w) and "B3 is the outlier" in banner.label.text()
    assert len(banner.buttons) == 1
    button = banner.buttons[0]
    assert button.text() == "Apply: B3 Z \u2192 40.221"
    assert "B3 Z: typed -40.221, the other touches say" in button.toolTip() and "sign slip?" in button.toolTip()
    assert np.abs(origins(w.ctl.results) - origins(clean)).max() > 0.1  # the slip really moved the fit (mm)
    assert w.ctl.undo_stack.count() == 0  # nothing changed without the click

    qtbot.mouseClick(button, Qt.MouseButton.LeftButton)
    assert w.ctl.session.positioners[0].axes[0].touches[2].xyz[2] == 40.221
    assert w.ctl.undo_stack.count() == 1
    w.ctl.wait_idle(30_000)
    assert origins(w.ctl.results) == pytest.approx(origins(clean), abs=1e-9)  # back to the clean result
    assert not label.isVisibleTo(w) and not banner.isVisibleTo(w)

    w.ctl.undo_stack.undo()  # and undoable like any edit
    w.ctl.wait_idle(30_000)
    assert w.ctl.session.positioners[0].axes[0].touches[2].xyz[2] == -40.221
    assert label.isVisibleTo(w) and "B3" in label.text()


def test_a_stale_suggestion_is_refused(main_window):
    w = main_window(None, session=slipped())
    w.ctl.wait_idle(30_000)
    s = w.positioner_tab.results.verdict_banner.verdict.suggestions[0]
    m = w.positioner_tab.views[0].point_model()
    m.setData(m.index(2, m.column_of("xyz.2")), "40.2")  # the operator fixed it by hand meanwhile
    assert not w.ctl.apply_suggestion(s)
    assert "B3 changed since the suggestion" in w.statusBar().currentMessage()
    assert w.ctl.session.positioners[0].axes[0].touches[2].xyz[2] == 40.2


def test_the_verdict_and_its_button_fit_the_results_column_at_1280(main_window, qtbot, tmp_path):
    """The application's own start at 1280x800 (3-D dock 300 px, touch tables whole): the results column
    keeps 260 px, and the red verdict wraps in it while the suggestion's button fits (before, the button's
    long text widened the column's contents: a sideways scroll bar and the verdict cut mid-number)."""
    from PySide6.QtWidgets import QScrollArea

    from core.io.session_file import save_session

    path = tmp_path / "b3.yaml"
    save_session(slipped(), path)
    w = main_window(None, show=False)
    w.resize(1280, 800)
    w.show()
    qtbot.waitExposed(w)
    w.open_path(path)
    qtbot.waitUntil(lambda: w.ctl.path == path and w.ctl.diagnostics is not None, timeout=30_000)
    w.ctl.wait_idle(30_000)
    for _ in range(6):
        qtbot.wait(10)
    panel = w.positioner_tab.results
    banner = panel.verdict_banner
    assert banner.isVisible() and len(banner.buttons) == 1
    scroll = panel.findChild(QScrollArea)
    assert scroll.horizontalScrollBar().maximum() == 0
    assert banner.buttons[0].width() >= banner.buttons[0].sizeHint().width()  # the whole text
    assert banner.label.width() <= scroll.viewport().width()


def test_a_pair_touch_s_mistyped_track_value_is_named_and_typed_back_with_one_click(main_window):
    """B rides a track; P2 was taken at track 1000 and typed 100: the pair's results name P2 in red and offer
    the track value back (the sample file's value is the truth)."""
    s = load_session(SAMPLES / "track_positioner.yaml")
    clean = solve(load_session(SAMPLES / "track_positioner.yaml")).pairs[0].transform
    assert s.pairs[0].touches[1].track == 1000.0
    s.pairs[0].touches[1].track = 100.0
    w = main_window(None, session=s)
    w.ctl.wait_idle(30_000)
    w.tabs.setCurrentWidget(w.robots_tab)
    banner = w.robots_tab.results.verdict_banner
    assert w.verdict_label.text() == "\u2716 A-B inconsistent: suspect P2"
    assert banner.isVisibleTo(w) and "P2 track: typed 100, the other touches say 99" in banner.label.text()
    (button,) = banner.buttons
    assert button.text() == "Apply: P2 track \u2192 1000"
    button.click()
    w.ctl.wait_idle(30_000)
    assert w.ctl.session.pairs[0].touches[1].track == 1000.0 and w.ctl.undo_stack.count() == 1
    assert w.ctl.results.pairs[0].transform == pytest.approx(clean, abs=1e-9)
    assert not w.verdict_label.isVisibleTo(w) and not banner.isVisibleTo(w)


def test_a_slip_in_a_track_touch_fitted_with_its_pair_is_shown_with_the_pair(main_window):
    """B's track is fitted with pair A-B (its pair touches record track values): T3's X typed with the wrong sign
    is named under the pair's results and in its Diagnostics tab, and one click types it back."""
    s = load_session(SAMPLES / "track_positioner.yaml")
    clean = solve(load_session(SAMPLES / "track_positioner.yaml")).pairs[0].transform
    t3 = s.tracks[0].touches[2]
    assert t3.label == "T3" and t3.xyz[0] == 893.9
    t3.xyz[0] = -893.9
    w = main_window(None, session=s)
    w.ctl.wait_idle(30_000)
    tab = w.robots_tab
    w.tabs.setCurrentWidget(tab)
    assert w.verdict_label.text() == "\u2716 A-B inconsistent: suspect T3"
    banner = tab.results.verdict_banner
    assert banner.isVisibleTo(w) and "T3 is the outlier" in banner.label.text()
    (button,) = banner.buttons
    assert button.text() == "Apply: T3 X \u2192 893.9"
    title = tab.side_tabs.tabText(tab.side_tabs.indexOf(tab.diagnostics))
    assert title.endswith("\u26a0 1")  # the track touch counts among the pair's outliers
    tab.side_tabs.setCurrentWidget(tab.diagnostics)  # a hidden panel fills its tables when shown
    table = tab.diagnostics.touch_table
    labels = [table.item(r, 1).text() for r in range(table.rowCount())]
    assert "T3" in labels and "P1" in labels
    button.click()
    w.ctl.wait_idle(30_000)
    assert w.ctl.session.tracks[0].touches[2].xyz[0] == 893.9
    assert w.ctl.results.pairs[0].transform == pytest.approx(clean, abs=1e-9)
    assert not w.verdict_label.isVisibleTo(w)


def test_each_alternative_is_a_button_too(main_window):
    """P3's slave X typed 10 mm high; the slave's base is turned 178 deg about the master's Z, so a 10 mm slip in
    the master's X explains P3 as well: both corrections are offered, one button each, and the operator, who
    knows which pendant was typed, clicks the slave's: the fit is the clean one again."""
    from tests.support.synthetic import spread_points
    from tests.support.synthetic_extra import as_typed, dual_session

    def session():
        rng = np.random.default_rng(11)
        return as_typed(dual_session(rng, 0.3, spread_points(6, rng)))

    clean = solve(session()).pairs[0].transform
    s = session()
    assert s.pairs[0].touches[2].slave[0] == 1446.595
    s.pairs[0].touches[2].slave[0] = 1456.595
    w = main_window(None, session=s)
    w.ctl.wait_idle(30_000)
    w.tabs.setCurrentWidget(w.robots_tab)
    banner = w.robots_tab.results.verdict_banner
    assert banner.isVisibleTo(w) and "P3 is the outlier" in banner.label.text()
    texts = [b.text() for b in banner.buttons]
    assert len(texts) == 2 and texts[0].startswith("Apply: P3 master X \u2192 ")
    assert texts[1] == "Apply: P3 slave X \u2192 1446.595"
    assert "P3 slave X: typed 1456.595, the other touches say" in banner.buttons[1].toolTip()
    banner.buttons[1].click()
    w.ctl.wait_idle(30_000)
    assert w.ctl.session.pairs[0].touches[2].slave[0] == 1446.595 and w.ctl.undo_stack.count() == 1
    assert w.ctl.results.pairs[0].transform == pytest.approx(clean, abs=1e-9)
    assert not banner.isVisibleTo(w)


def test_the_frame_on_screen_leaves_out_the_point_the_diagnostics_name(main_window):
    """P2's master Z typed 10 mm high among the paper's 4 points: the rest fit without any one point, so the fit
    alone keeps all 4, dragged; a tens digit explains P2 and no slip the others, so the diagnostics name P2, and
    once they arrive the frame on screen is that of P1, P3 and P4 (P2 keeps its residual in the table)."""
    from tests.support.synthetic_extra import as_typed, dual_session

    s = as_typed(dual_session(np.random.default_rng(1), 0.3))
    s.pairs[0].touches[1].master[2] = round(s.pairs[0].touches[1].master[2] + 10.0, 3)
    dragged = solve(s).pairs[0]
    assert dragged.left_out == ()
    without = copy.deepcopy(s)
    without.pairs[0].touches[1].enabled = False
    meant = solve(without).pairs[0].transform
    w = main_window(None, session=s)
    w.ctl.wait_idle(30_000)
    w.tabs.setCurrentWidget(w.robots_tab)
    assert w.ctl.results.pairs[0].left_out == ("pairs[0].touches[1]",)
    assert w.ctl.results.pairs[0].transform == pytest.approx(meant, abs=1e-12)
    panel = w.robots_tab.results
    shown = [panel.matrix_table.item(r, 3).text() for r in range(3)]
    assert shown == [f"{v:.6f}" for v in meant[:3, 3]] != [f"{v:.6f}" for v in dragged.transform[:3, 3]]
    assert "P2 is the outlier" in panel.verdict_banner.label.text()
    assert w.ctl.results.pairs[0].residuals[1] > 5.0
    m = w.robots_tab.views[0].point_model()
    tip = m.data(m.index(1, m.column_of("residual")), Qt.ItemDataRole.ToolTipRole)
    assert "Left out of the fit: the results are those of the other touches" in tip and "untick" not in tip
    p1_tip = m.data(m.index(0, m.column_of("residual")), Qt.ItemDataRole.ToolTipRole)
    assert "Left out" not in p1_tip
    # P1, P3, P4 are all the reported frame has: leaving one out too cannot be solved, so no influence is shown
    assert "its influence on the result is not measured (the fit already leaves out P2" in p1_tip
    w.robots_tab.side_tabs.setCurrentWidget(w.robots_tab.diagnostics)
    table = w.robots_tab.diagnostics.touch_table
    rows = {table.item(r, 1).text(): r for r in range(table.rowCount())}
    for label in ("P1", "P3", "P4"):
        assert [table.item(rows[label], c).text() for c in (5, 6)] == ["\u2014", "\u2014"]
        assert table.item(rows[label], 5).toolTip().startswith("Not measured: the fit already leaves out P2")
        assert table.item(rows[label], 7).text().startswith("chi-square ")  # the deletion test's fit is shown
    assert not w.robots_tab.diagnostics.influence.isVisibleTo(w)  # no touch's influence was measured (P2's is nil)


def test_the_results_say_which_touch_the_fit_left_out(main_window):
    """H2's Z typed 10 mm high among the paper's 4 turn touches: the fit on screen leaves H2 out, and the turn
    axis' results say so (its residual is still in the table)."""
    from tests.support.synthetic_extra import as_typed, positioner_session

    s = as_typed(positioner_session(np.random.default_rng(0), 0.1))
    h2 = s.positioners[0].axes[1].touches[1]
    h2.xyz = [h2.xyz[0], h2.xyz[1], round(h2.xyz[2] + 10.0, 3)]
    w = main_window(None, session=s)
    w.ctl.wait_idle(30_000)
    assert w.ctl.results.positioners[0][1].left_out == ("positioners[0].axes[1].touches[1]",)
    fields = w.positioner_tab.results.axis_fields
    assert fields[0]["used"].text() == "4 of 4"
    assert fields[1]["used"].text() == "3 of 4 (H2 left out of the fit)"


def test_an_ambiguous_positioner_verdict_offers_the_touch_that_tells_which(main_window):
    """B1's Y typed 10 mm high (along the tilt axis): any 3 of the 4 tilt touches fit, so the red verdict names all
    four, says one more tilt touch at 15 deg would tell which, and its first button adds that row (without the
    guided mode): B1's other joint values, the next label, the cursor in its X."""
    s = load_session(SAMPLES / "hbs150_paper.yaml")
    b1 = s.positioners[0].axes[0].touches[0]
    b1.xyz = [b1.xyz[0], round(b1.xyz[1] + 10.0, 3), b1.xyz[2]]
    w = main_window(None, session=s)
    w.ctl.wait_idle(30_000)
    tab = w.positioner_tab
    banner = tab.results.verdict_banner
    assert "one more touch of axis 'tilt' at 15 deg would tell which" in banner.label.text()
    button = banner.buttons[0]  # first, as the message says it first
    assert button.objectName() == "addTellingTouch" and button.text() == "Add a tilt touch at 15 deg"
    # one correction per suspect, each offered as "if it is this one": only one of the four is typed wrong
    offers = {b.text(): b.toolTip() for b in banner.buttons[1:]}
    assert offers and all(b.objectName() == "applySuggestion" for b in banner.buttons[1:])
    assert "If B1: Y \u2192 145.69" in offers  # the value meant for (the seeded slip was +10 in B1's Y)
    assert all(text.startswith(("If B1: ", "If B2: ", "If B3: ", "If B4: ")) for text in offers)
    assert all("Only one of B1, B2, B3, B4 is typed wrong: click this only if you know it is B" in tip
               for tip in offers.values())
    assert not tab.guide.isVisible()
    button.click()
    tilt = w.ctl.session.positioners[0].axes[0].touches
    assert len(tilt) == 5 and tilt[4].joints == [15.0, 0.0] and tilt[4].xyz == [None, None, None] and tilt[4].label == "B5"
    view = tab.views[0]
    assert (view.currentIndex().row(), view.currentIndex().column()) == (4, view.point_model().column_of("xyz.0"))
    assert "tilt: one more touch at 15 deg: touch it and type X Y Z" in w.statusBar().currentMessage()
    w.ctl.undo_stack.undo()
    assert len(tilt) == 4
