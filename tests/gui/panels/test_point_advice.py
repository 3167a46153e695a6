"""The pair's "one more point" offer: the paper's 4 coplanar points let a tens digit typed wrong normal to their
plane pass unseen; the results panel says so and adds the suggested point's row with one click.

The ground truth is the core's own geometry warning on the same session (:func:`core.solve` with diagnostics)
and, once the point is typed, the core's fit of the session with that point.
"""
from __future__ import annotations

import copy

import numpy as np
import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QApplication

import core
from core.io.session_file import load_session
from core.model.session import PairTouch

from ..conftest import activate, sample, type_cells


def _warning(session):
    """The core's hidden-slip warning of pair 0 (None without one)."""
    d = core.solve(session, diagnostics=True).diagnostics
    return next((w for w in d.warnings if w.code == "hidden_slip" and w.where == "pairs[0]"), None)


def test_the_pair_offers_the_point_that_finds_a_hidden_typo_and_one_click_adds_its_row(main_window, qtbot):
    w = main_window(sample("dual_rb08.yaml"))
    activate(qtbot, w)
    w.ctl.wait_idle(30_000)
    tab = w.robots_tab
    w.tabs.setCurrentWidget(tab)
    expected = _warning(load_session(sample("dual_rb08.yaml")))
    assert expected is not None and expected.further_point is not None
    advice = tab.results.point_advice
    assert advice.isVisibleTo(w) and not tab.results.verdict_banner.isVisibleTo(w)
    near = ", ".join(f"{v:.0f}" for v in expected.further_point)
    assert f"near ({near}) in A's base" in advice.label.text() and "passes the test unseen" in advice.label.text()
    assert advice.button.text() == f"Add a point near ({near})"

    count = w.ctl.undo_stack.count()
    qtbot.mouseClick(advice.button, Qt.MouseButton.LeftButton)
    touches = w.ctl.session.pairs[0].touches
    new = touches[-1]
    assert len(touches) == 5 and (new.label, new.alignment) == ("P5", touches[3].alignment)
    assert new.master == [None, None, None] and new.slave == [None, None, None]  # never the target: what is read
    assert w.ctl.undo_stack.count() == count + 1
    view = tab.views[0]
    m = view.point_model()
    assert (view.currentIndex().row(), view.currentIndex().column()) == (4, m.column_of("master.0"))
    assert QApplication.focusWidget() is view
    assert "P5: touch it near (" in w.statusBar().currentMessage()
    w.ctl.wait_idle(30_000)
    assert not advice.isVisibleTo(w)  # a point is still to type: nothing more is offered

    # the operator jogs both robots there and types what the pendants read (here: where the fit puts that point)
    T = w.ctl.results.pairs[0].transform
    master = np.round(np.array(expected.further_point), 3)
    slave = np.round(np.linalg.solve(T[:3, :3], master - T[:3, 3]), 3)
    type_cells(qtbot, [f"{v:.3f}" for v in (*master, *slave)])
    w.ctl.wait_idle(30_000)
    assert w.ctl.session.pairs[0].touches[4].master == pytest.approx(list(master)) and len(touches) == 5
    typed = copy.deepcopy(load_session(sample("dual_rb08.yaml")))
    typed.pairs[0].touches.append(PairTouch(master=list(master), slave=list(slave), label="P5",
                                            alignment=typed.pairs[0].touches[3].alignment))
    assert _warning(typed) is None  # the core: with that point, no slip hides
    assert w.ctl.results.pairs[0].transform == pytest.approx(core.solve(typed).pairs[0].transform, abs=1e-9)
    assert not advice.isVisibleTo(w)

    while w.ctl.undo_stack.index() > count:
        w.ctl.undo_stack.undo()
    w.ctl.wait_idle(30_000)
    assert len(w.ctl.session.pairs[0].touches) == 4 and advice.isVisibleTo(w)


def test_an_inconsistent_pair_has_its_verdict_not_the_offer(main_window):
    """P2's master Z typed 10 mm high: the red verdict names P2; the offer waits until the points agree."""
    from tests.support.synthetic_extra import as_typed, dual_session

    s = as_typed(dual_session(np.random.default_rng(1), 0.3))
    assert _warning(s) is not None  # the clean session has the offer
    s.pairs[0].touches[1].master[2] = round(s.pairs[0].touches[1].master[2] + 10.0, 3)
    w = main_window(None, session=s)
    w.ctl.wait_idle(30_000)
    w.tabs.setCurrentWidget(w.robots_tab)
    assert w.robots_tab.results.verdict_banner.isVisibleTo(w)
    assert not w.robots_tab.results.point_advice.isVisibleTo(w)


def test_six_points_off_one_plane_get_no_offer(main_window):
    """cell3_loop's pairs: no hidden-slip warning in the core, so nothing is offered."""
    s = load_session(sample("cell3_loop.yaml"))
    d = core.solve(s, diagnostics=True).diagnostics
    assert not [x for x in d.warnings if x.code == "hidden_slip"]
    w = main_window(None, session=s)
    w.ctl.wait_idle(30_000)
    w.tabs.setCurrentWidget(w.robots_tab)
    assert not w.robots_tab.results.point_advice.isVisibleTo(w)


def test_when_any_of_four_points_could_be_the_typo_the_point_that_tells_which_is_one_click_away(main_window, qtbot):
    """P4's master Z typed 10 mm high: normal to the plane of the 4 points any 3 fit, so the red verdict names all
    four and says where one more point would tell which; its first button adds that row."""
    s = load_session(sample("dual_rb08.yaml"))
    t = s.pairs[0].touches[3]
    t.master = [t.master[0], t.master[1], round(t.master[2] + 10.0, 3)]
    w = main_window(None, session=s)
    w.ctl.wait_idle(30_000)
    tab = w.robots_tab
    w.tabs.setCurrentWidget(tab)
    banner = tab.results.verdict_banner
    telling = w.ctl.diagnostics.verdicts[0].telling
    near = ", ".join(f"{v:.0f}" for v in telling.point)
    assert banner.isVisibleTo(w) and "P1 or P2 or P3 or P4: touch one of them again; one more point near (" in banner.label.text()
    assert f"near ({near}) in A's base would tell which" in banner.label.text()
    assert not tab.results.point_advice.isVisibleTo(w)  # the verdict offers it
    button = banner.buttons[0]  # first, as the message says it first
    assert button.objectName() == "addTellingTouch" and button.text() == f"Add a point near ({near})"
    offers = [b.text() for b in banner.buttons[1:]]  # "if it is this one": P4's tens digit among them, P3's too
    assert "If P4: master Z \u2192 300.109" in offers and any(x.startswith("If P3: master Z \u2192 ") for x in offers)
    assert not [x for x in offers if x.startswith("Apply")]
    qtbot.mouseClick(button, Qt.MouseButton.LeftButton)
    assert [x.label for x in w.ctl.session.pairs[0].touches] == ["P1", "P2", "P3", "P4", "P5"]
    assert w.ctl.session.pairs[0].touches[4].master == [None, None, None]
    view = tab.views[0]
    assert (view.currentIndex().row(), view.currentIndex().column()) == (4, view.point_model().column_of("master.0"))
