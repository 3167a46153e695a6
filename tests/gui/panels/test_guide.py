"""The guided mode: "Use this plan" makes the rows, the panel says what to do next, and the paper
protocol walked with the keyboard only gives the sample's result."""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QApplication

import core
from calib_gui.dialogs.plan import PlanDialog, plan_touches
from calib_gui.panels.guide import missing_text, recording_text, step_lines, steps
from core.analysis.planning import AxisPlan, PositionerPlan
from core.io.session_file import load_session
from core.model.session import Axis, Positioner, Touch
from tests.support.synthetic_extra import feature_at

from ..conftest import SAMPLES, activate, key, sample, type_cells

CTRL, SHIFT, ALT = Qt.KeyboardModifier.ControlModifier, Qt.KeyboardModifier.ShiftModifier, Qt.KeyboardModifier.AltModifier
SHOTS = os.environ.get("BASECAL_SHOTS")  # a folder: save pictures of the guided walk there
PAPER_PLAN = PositionerPlan("paper", (AxisPlan((-30.0, 0.0, 30.0, 60.0)), AxisPlan((0.0, 80.0, 160.0, 240.0))))


def guided_window(main_window, qtbot, session):
    """A window on ``session`` with the positioner tab in guided mode (Ctrl+Shift+G), its diagnostics in."""
    w = main_window(None, session=session)
    activate(qtbot, w)
    tab = w.positioner_tab
    tab.views[0].setFocus()
    key(qtbot, Qt.Key.Key_G, CTRL | SHIFT)
    w.ctl.wait_idle(30_000)
    return w, tab


# -- the text, headless ----------------------------------------------------------------

def test_plan_touches_follow_the_paper_protocol():
    pos = Positioner("P", "A", [Axis("tilt"), Axis("turn")])
    tilt, turn = plan_touches(pos, PAPER_PLAN)
    assert [t.joints for t in tilt] == [[-30.0, 0.0], [0.0, 0.0], [30.0, 0.0], [60.0, 0.0]]
    assert [t.joints for t in turn] == [[0.0, 0.0], [0.0, 80.0], [0.0, 160.0], [0.0, 240.0]]
    assert [t.label for t in tilt] == ["tilt1", "tilt2", "tilt3", "tilt4"]  # T and T would clash
    assert all(t.xyz == [None, None, None] and t.alignment == "visual" for t in tilt + turn)
    paper = load_session(SAMPLES / "hbs150_paper.yaml").positioners[0]
    tilt, _ = plan_touches(paper, PAPER_PLAN, "rad", "laser")
    assert [t.label for t in tilt] == ["B5", "B6", "B7", "B8"] and tilt[0].feature == "B"
    assert tilt[0].joints[0] == pytest.approx(-np.pi / 6, rel=1e-12) and tilt[0].alignment == "laser"
    with pytest.raises(ValueError, match="the plan has 2 axes, P has 1"):
        plan_touches(Positioner("P", "A", [Axis("turn")]), PAPER_PLAN)


def test_step_text_and_what_is_missing():
    paper = load_session(SAMPLES / "hbs150_paper.yaml").positioners[0]
    st = steps(paper)
    assert [(s.axis, s.row, s.number, s.total) for s in st][2:4] == [(0, 2, 3, 8), (0, 3, 4, 8)]
    heading, drive, feature, record = step_lines(paper, st[2], "deg")
    assert heading == "Touch 3 of 8: axis tilt, B3  \u2714 recorded"
    assert drive == "Drive tilt to 30 deg (keep turn 0 deg)"
    assert feature == "Touch feature B"
    assert record.startswith("Record: laser-confirmed")
    assert missing_text(paper) == "Enough touches for a result; every further touch makes it more certain"
    paper.axes[0].touches[2].xyz[2] = None
    paper.axes[0].touches[3].xyz[2] = None
    paper.axes[1].touches[0].enabled = False
    paper.axes[1].touches[1].enabled = False
    assert missing_text(paper) == "For a result: tilt needs 1 more touch; turn needs 1 more touch"
    for t in paper.axes[0].touches:
        t.xyz[2] = 1.0
        t.joints[0] = 0.0  # all at one tilt value: they count once
    assert missing_text(paper).startswith("For a result: tilt needs 2 more touches")
    t = Touch([0, 0], [None] * 3, source="controller")
    assert recording_text(t) == "Record: read from the controller (X Y Z, joints)"
    t.source = ("xyz",)  # the positioner's axes not mapped to the controller's external axes
    assert recording_text(t) == "Record: read from the controller (X Y Z); type the joints"
    assert recording_text(Touch([0, 0], [None] * 3)) == "Record: type X Y Z from the pendant (visual alignment)"


# -- the plan dialog --------------------------------------------------------------------

def test_plan_dialog_opens_at_a_usable_size(qtbot):
    dlg = PlanDialog()
    qtbot.addWidget(dlg)
    dlg.show()
    qtbot.waitExposed(dlg)
    assert dlg.width() >= 700 and dlg.height() >= 600  # was 477 x 533
    t = dlg.plan_table
    fm = t.fontMetrics()
    for c in range(t.columnCount()):
        header = t.horizontalHeaderItem(c).text()
        assert t.columnWidth(c) >= fm.horizontalAdvance(header), f"header {header!r} truncated"
    for r in range(t.rowCount()):
        name = t.item(r, 0).text()
        assert t.columnWidth(0) >= fm.horizontalAdvance(name), f"plan name {name!r} truncated"
        assert t.visualRect(t.model().index(r, 0)).bottom() <= t.viewport().height(), "a plan row scrolled out of sight"
    assert not dlg.use_button.isEnabled() and "Add a positioner first" in dlg.use_button.toolTip()


def test_use_this_plan_makes_the_rows_in_one_undo_step(main_window, qtbot):
    w = main_window(sample("hbs150_paper.yaml"))
    activate(qtbot, w)
    tab = w.positioner_tab
    dlg = tab.open_plan_dialog()
    qtbot.waitExposed(dlg)
    assert dlg.use_button.isEnabled()
    count = w.ctl.undo_stack.count()
    dlg.plan_table.selectRow(1)  # "6 over 150 / 300 deg"
    qtbot.mouseClick(dlg.use_button, Qt.MouseButton.LeftButton)
    axes = w.ctl.session.positioners[0].axes
    assert [len(a.touches) for a in axes] == [10, 10]
    assert [t.joints[0] for t in axes[0].touches[4:]] == [-60.0, -30.0, 0.0, 30.0, 60.0, 90.0]
    assert w.ctl.undo_stack.count() == count + 1 and tab.guide.isVisible()
    assert tab.guide_at == (0, 4) and "Touch 5 of 20: axis tilt, B5" in tab.guide.text()
    w.ctl.wait_idle()
    m = tab.views[0].point_model()
    assert any(p.code == "incomplete_touch" for p in w.ctl.results.warnings)
    assert m.data(m.index(4, 0), Qt.ItemDataRole.BackgroundRole) is None  # a touch still to make is no error
    w.ctl.undo_stack.undo()
    assert [len(a.touches) for a in axes] == [4, 4]


def test_use_this_plan_replaces_empty_rows(main_window, qtbot):
    w = main_window(None, recovery=False)
    activate(qtbot, w)
    key(qtbot, Qt.Key.Key_P, CTRL | SHIFT)
    key(qtbot, Qt.Key.Key_Return)
    key(qtbot, Qt.Key.Key_1, ALT)  # into the tilt table: it makes an empty first row
    axes = w.ctl.session.positioners[0].axes
    assert len(axes[0].touches) == 1 and axes[0].touches[0].xyz == [None] * 3
    count = w.ctl.undo_stack.count()
    assert w.positioner_tab.use_plan(PAPER_PLAN)
    assert [[t.joints for t in a.touches] for a in axes] == [
        [[-30.0, 0.0], [0.0, 0.0], [30.0, 0.0], [60.0, 0.0]], [[0.0, 0.0], [0.0, 80.0], [0.0, 160.0], [0.0, 240.0]]]
    assert w.ctl.undo_stack.count() == count + 1
    w.ctl.undo_stack.undo()
    assert [len(a.touches) for a in axes] == [1, 0]


def test_skip_and_back(main_window, qtbot):
    w = main_window(sample("hbs150_paper.yaml"))
    activate(qtbot, w)
    tab = w.positioner_tab
    key_target = tab.views[0]
    key_target.setFocus()
    key(qtbot, Qt.Key.Key_G, CTRL | SHIFT)
    assert tab.guide.isVisible() and tab.guide_at == (0, 0)
    key(qtbot, Qt.Key.Key_F8)
    assert tab.guide_at == (0, 1) and tab.guide.text().startswith("Touch 2 of 8")
    for _ in range(3):
        key(qtbot, Qt.Key.Key_F8)
    assert tab.guide_at == (1, 0) and QApplication.focusWidget() is tab.views[1]
    assert "Drive turn to 0 deg (keep tilt 0 deg)" in tab.guide.text()
    key(qtbot, Qt.Key.Key_F8, SHIFT)
    assert tab.guide_at == (0, 3) and QApplication.focusWidget() is tab.views[0]
    qtbot.mouseClick(tab.guide.skip_button, Qt.MouseButton.LeftButton)
    assert tab.guide_at == (1, 0)
    qtbot.mouseClick(tab.guide.close_button, Qt.MouseButton.LeftButton)
    assert not tab.guide.isVisible() and not tab.guide_action.isChecked()


# -- the whole protocol, keyboard only ----------------------------------------------------

@pytest.mark.parametrize("size", [(1280, 800), (1920, 1080), (1366, 768)])
def test_guided_paper_protocol_with_the_keyboard_only(main_window, qtbot, size):
    paper = load_session(SAMPLES / "hbs150_paper.yaml")
    w = main_window(None, recovery=False)
    w.resize(*size)
    activate(qtbot, w)
    tab = w.positioner_tab
    key(qtbot, Qt.Key.Key_P, CTRL | SHIFT)  # add a positioner, name it
    qtbot.keyClicks(QApplication.focusWidget(), "HBS150")
    key(qtbot, Qt.Key.Key_Return)
    key(qtbot, Qt.Key.Key_T, CTRL | SHIFT)  # Plan touches...
    dlg = tab.plan_dialog
    qtbot.waitExposed(dlg)
    activate(qtbot, dlg)
    assert dlg.chosen_plan().name == "4 angles over 90 deg (paper)"
    key(qtbot, Qt.Key.Key_U, ALT)  # Use this plan
    qtbot.waitUntil(lambda: tab.plan_dialog is None or not tab.plan_dialog.isVisible())
    activate(qtbot, w)
    assert tab.guide.isVisible()
    shots = {1, 3, 6}
    n = 0
    for k, axis in enumerate(paper.positioners[0].axes):
        for r, t in enumerate(axis.touches):
            n += 1
            qtbot.waitUntil(lambda k=k, r=r: tab.guide_at == (k, r))
            text = tab.guide.text()
            moving = f"{t.joints[k]:g}"
            assert text.startswith(f"Touch {n} of 8: axis {axis.name}")
            assert f"Drive {axis.name} to {moving} deg" in text
            assert f"{n - 1} of 8 recorded. For a result:" in text if n < 7 else "of 8 recorded" in text
            if SHOTS and n in shots:
                w.grab().save(str(Path(SHOTS) / f"guided_{size[0]}x{size[1]}_touch{n}.png"))
            assert QApplication.focusWidget() is tab.views[k]
            type_cells(qtbot, [repr(float(v)) for v in t.xyz] + ["l"])
    got = w.ctl.session.positioners[0]
    assert [[t.xyz for t in a.touches] for a in got.axes] == [[t.xyz for t in a.touches] for a in paper.positioners[0].axes]
    assert missing_text(got).startswith("Enough touches")
    assert "All 8 touches recorded. Enough touches for a result" in tab.guide.text()
    w.ctl.wait_idle()
    fit, expect = w.ctl.results.positioners[0][1], core.solve(paper).positioners[0][1]
    assert fit.link_length == pytest.approx(expect.link_length, abs=1e-9)
    for a, b in zip(fit.axes, expect.axes):
        assert np.allclose(a.origin, b.origin, atol=1e-9) and np.allclose(a.direction, b.direction, atol=1e-12)
    if SHOTS:
        w.grab().save(str(Path(SHOTS) / f"guided_{size[0]}x{size[1]}_done.png"))


def test_the_guide_says_which_touch_does_not_fit_and_marks_its_step(main_window, qtbot):
    """B3's Z typed negative on the paper's sample, walked in guided mode: once the diagnostics arrive the last line
    turns red and names B3, and B3's step is marked; after the suggested correction it reads as before."""
    s = load_session(SAMPLES / "hbs150_paper.yaml")
    b3 = s.positioners[0].axes[0].touches[2]
    b3.xyz = [b3.xyz[0], b3.xyz[1], -b3.xyz[2]]
    w, tab = guided_window(main_window, qtbot, s)
    assert tab.guide_at == (0, 0)
    text = tab.guide.text()
    assert text.endswith("All 8 touches recorded. B3 does not fit the other touches: check what was typed, or touch it again")
    assert "does not fit the others" not in text.splitlines()[0]  # B1's step
    assert "b00020" in tab.guide.missing.styleSheet()
    key(qtbot, Qt.Key.Key_F8)
    key(qtbot, Qt.Key.Key_F8)
    assert tab.guide_at == (0, 2)
    assert tab.guide.text().splitlines()[0] == "Touch 3 of 8: axis tilt, B3  \u2714 recorded  \u26a0 does not fit the others"
    (suggestion,) = w.ctl.diagnostics.suggestions
    assert w.ctl.apply_suggestion(suggestion)
    w.ctl.wait_idle(30_000)
    assert "All 8 touches recorded. Enough touches for a result; every further touch makes it more certain" in tab.guide.text()
    assert "does not fit" not in tab.guide.text() and "7a4f00" in tab.guide.missing.styleSheet()


def test_verdict_text():
    from types import SimpleNamespace

    from calib_gui.panels.guide import verdict_text

    def verdict(state: str, labels: tuple[str, ...]) -> SimpleNamespace:
        return SimpleNamespace(state=state, suspect_labels=labels)

    assert verdict_text(None) == verdict_text(verdict("consistent", ())) == ""
    assert verdict_text(verdict("inconsistent", ("H1", "H4"))) == (
        "One of H1 or H4 does not fit the other touches: check what was typed, or touch them again")
    assert verdict_text(verdict("inconsistent", ())).startswith("The touches do not agree with each other")
    assert verdict_text(verdict("failed", ())) == ""  # no result: what is missing says why


def test_the_guide_offers_the_touch_that_lets_a_typo_be_named(main_window, qtbot):
    """The paper's 4 + 4 touches, all made and consistent: a tens-digit slip along an axis would be found but not
    named (the unnamed-slip warning), so the guide offers the further touch the warning names, and one click adds
    it as the next step (one undo step), with B1's other joint values, the next label, feature and alignment."""
    w = main_window(sample("hbs150_paper.yaml"))
    activate(qtbot, w)
    tab = w.positioner_tab
    tab.views[0].setFocus()
    key(qtbot, Qt.Key.Key_G, CTRL | SHIFT)
    w.ctl.wait_idle(30_000)
    (tilt,) = [x for x in w.ctl.diagnostics.warnings if x.code == "unnamed_slip" and x.where.endswith("axes[0]")]
    assert tilt.further_touch == 15.0 and "touch at 15 deg too" in tilt.message
    assert tab.guide.text().endswith("All 8 touches recorded. Enough touches for a result; every further touch makes it more "
                                     "certain. A typo in one tilt touch would be found but not named: one more tilt touch at "
                                     "15 deg names it")
    assert tab.guide.add_button.isVisible() and tab.guide.add_button.text() == "Add a tilt touch at 15 deg"
    count = w.ctl.undo_stack.count()
    qtbot.mouseClick(tab.guide.add_button, Qt.MouseButton.LeftButton)
    tilt_touches = w.ctl.session.positioners[0].axes[0].touches
    new = tilt_touches[-1]
    assert len(tilt_touches) == 5 and new.joints == [15.0, 0.0] and new.xyz == [None, None, None]
    assert (new.label, new.feature, new.alignment) == ("B5", "B", "laser")
    assert w.ctl.undo_stack.count() == count + 1 and tab.guide_at == (0, 4)
    assert tab.guide.text().startswith("Touch 5 of 9: axis tilt, B5") and "Drive tilt to 15 deg (keep turn 0 deg)" in tab.guide.text()
    assert not tab.guide.add_button.isVisible()  # a touch is still to make: nothing more is offered
    w.ctl.undo_stack.undo()
    assert len(tilt_touches) == 4


def test_when_any_of_four_touches_could_be_the_typo_the_guide_offers_the_touch_that_tells_which(main_window, qtbot):
    """B1's Y typed 10 mm high on the paper's 4 tilt touches: along the tilt axis any 3 of them fit, so the verdict
    names all four.  The guide says which touch would tell, one click adds it, and once it is typed (where the clean
    sample's fit puts it) the red line names B1 alone."""
    clean = core.solve(load_session(SAMPLES / "hbs150_paper.yaml")).positioners[0][1]
    s = load_session(SAMPLES / "hbs150_paper.yaml")
    b1 = s.positioners[0].axes[0].touches[0]
    b1.xyz = [b1.xyz[0], round(b1.xyz[1] + 10.0, 3), b1.xyz[2]]
    w, tab = guided_window(main_window, qtbot, s)
    assert tab.guide.text().endswith("One of B1 or B2 or B3 or B4 does not fit the other touches: check what was typed, or touch "
                                     "them again. One more tilt touch at 15 deg would tell which")
    assert tab.guide.add_button.isVisible() and tab.guide.add_button.text() == "Add a tilt touch at 15 deg"
    qtbot.mouseClick(tab.guide.add_button, Qt.MouseButton.LeftButton)
    tilt = w.ctl.session.positioners[0].axes[0].touches
    assert len(tilt) == 5 and tilt[4].joints == [15.0, 0.0] and tab.guide_at == (0, 4)
    p = feature_at(clean, "B", [15.0, 0.0])
    type_cells(qtbot, [f"{v:.3f}" for v in p])
    w.ctl.wait_idle(30_000)
    assert tilt[4].xyz == pytest.approx(p)
    assert "B1 does not fit the other touches: check what was typed, or touch it again" in tab.guide.text()
    assert not tab.guide.add_button.isVisible()  # named: nothing more to offer
