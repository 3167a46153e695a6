"""Diagnostics panel: what the operator sees matches the core's diagnostics."""
from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import Qt

import core
from calib_gui.panels.diagnostics import OUTLIER_BG, DiagnosticsPanel
from core.analysis.diagnostics import diagnose
from tests.core.analysis.test_diagnostics import same_name_twice
from tests.support.synthetic_extra import positioner_session


@pytest.fixture
def panel(qtbot):
    p = DiagnosticsPanel()
    qtbot.addWidget(p)
    p.show()
    return p


def _with_outlier():
    s = positioner_session(np.random.default_rng(12), 0.1)
    t = s.positioners[0].axes[0].touches[2]
    t.xyz = list(np.asarray(t.xyz) + [1.8, -1.44, 1.92])
    r = core.solve(s)
    return s, r, diagnose(s, r)


def test_empty_panel_says_solve_first(panel):
    assert panel.empty.isVisible() and not panel.touch_box.isVisible()


def test_outlier_row_is_highlighted_and_named(panel):
    _, _, d = _with_outlier()
    panel.set_diagnostics(d)
    t = panel.touch_table
    assert t.rowCount() == 8
    rows = {panel.cell_text(t, r, 1): r for r in range(t.rowCount())}
    bad = rows["B3"]
    assert panel.cell_text(t, bad, 4) == "outlier"
    assert t.item(bad, 0).background().color() == OUTLIER_BG
    assert t.item(rows["B1"], 0).background().style() == Qt.BrushStyle.NoBrush
    assert "B3" in panel.outliers.text() and "disable" in panel.outliers.text()
    assert float(panel.cell_text(t, bad, 3)) == pytest.approx(next(x.normalised for x in d.touches if x.label == "B3"), abs=0.01)
    assert "p 0.2" in panel.cell_text(t, bad, 7)  # without B3 the fit is consistent again


def test_double_click_emits_the_touch_path(panel, qtbot):
    _, _, d = _with_outlier()
    panel.set_diagnostics(d)
    with qtbot.waitSignal(panel.touchActivated) as sig:
        panel.touch_table.cellDoubleClicked.emit(2, 3)
    assert sig.args == ["positioners[0].axes[0].touches[2]"]


def test_solutions_table_and_table_three(panel):
    s = core.load_session("sample_sessions/hbs150_paper.yaml")
    r = core.solve(s)
    d = diagnose(s, r, loo="none")
    panel.set_diagnostics(d)
    t = panel.solution_table
    assert t.rowCount() == 4 + 4
    assert panel.cell_text(t, 0, 1) == "B1+B2+B3"
    x, y, z = d.solutions[0].solutions[0].origin
    assert panel.cell_text(t, 0, 2) == f"({x:.3f}, {y:.3f}, {z:.3f})"
    assert "Table" in panel.solutions_box.title()
    assert f"{d.links[0].average:.3f}" in panel.links.text() and "nominal 125" in panel.links.text()
    assert "is found but cannot be named" in panel.warnings.text()  # the paper's 4 touches per axis
    assert "consistent" in panel.consistency.text()


def test_warnings_are_shown_with_their_predicted_gain(panel):
    s = positioner_session(np.random.default_rng(3), 0.1, tilt=(0.0, 7.0, 14.0, 20.0))
    d = diagnose(s, core.solve(s), loo="none")
    panel.set_diagnostics(d)
    assert "touch at 120 deg too" in panel.warnings.text()


def test_prefix_shows_only_one_positioner(panel):
    s = core.load_session("sample_sessions/cell3_positioner.yaml")
    r = core.solve(s)
    d = diagnose(s, r, loo="linear")
    panel.set_diagnostics(d, prefix="positioners[0]")
    assert panel.touch_table.rowCount() == 8
    assert "A-B" not in panel.consistency.text() and "HBS150" in panel.consistency.text()
    panel.set_diagnostics(d, prefix="pairs[1]")
    assert panel.touch_table.rowCount() == 5 and not panel.solutions_box.isVisible()
    s = same_name_twice(np.random.default_rng(4))  # two positioners called HBS150: Table III of the one shown
    d = diagnose(s, core.solve(s), loo="none")
    panel.set_diagnostics(d, prefix="positioners[1]")
    assert panel.links.text().count("HBS150 first link length") == 1
    assert f"average {d.links[1].average:.3f}" in panel.links.text()
    panel.set_diagnostics(None)
    assert panel.empty.isVisible() and panel.touch_table.rowCount() == 0


def test_checks_table(panel):
    from tests.support.synthetic import hbs150_truth
    from tests.support.synthetic_extra import noisy_checks

    rng = np.random.default_rng(8)
    s = positioner_session(rng, 0.1)
    s.positioners[0].checks = noisy_checks(hbs150_truth(), rng, 0.1)
    s.positioners[0].checks[1].xyz = list(np.asarray(s.positioners[0].checks[1].xyz) + [0, 0, 2.0])
    d = diagnose(s, core.solve(s), loo="none")
    panel.set_diagnostics(d)
    t = panel.check_table
    assert t.rowCount() == 5
    assert t.item(1, 0).background().color() == OUTLIER_BG
    assert t.item(0, 0).background().style() == Qt.BrushStyle.NoBrush


# -- plan dialog -------------------------------------------------------------------------------


def test_a_lazy_panel_draws_only_when_shown(qtbot):
    _, _, d = _with_outlier()
    p = DiagnosticsPanel(lazy=True)
    qtbot.addWidget(p)
    p.set_diagnostics(d)
    assert p.diagnostics is None and p.touch_table.rowCount() == 0  # hidden: only noted
    p.show()
    qtbot.waitExposed(p)
    assert p.diagnostics is d and p.touch_table.rowCount() == 8
    p.set_diagnostics(None)  # shown: at once
    assert p.diagnostics is None and p.empty.isVisible()


def test_a_click_emits_the_path_and_values_without_the_outliers_are_shown(panel, qtbot):
    _, _, d = _with_outlier()
    panel.set_diagnostics(d, prefix="positioners[0]")
    t = panel.touch_table
    rows = {panel.cell_text(t, r, 1): r for r in range(t.rowCount())}
    with qtbot.waitSignal(panel.touchClicked) as sig:
        qtbot.mouseClick(t.viewport(), Qt.MouseButton.LeftButton, pos=t.visualRect(t.model().index(rows["B1"], 2)).center())
    b1 = next(x for x in d.touches if x.label == "B1")
    assert sig.args == [b1.where]
    # a neighbour of the blunder: the fit (from the robust start) does not follow the blunder, so the neighbour
    # stays small with it in the fit and without it (both shown)
    assert panel.cell_text(t, rows["B1"], 3) == f"{b1.normalised:.2f} \u2192 {b1.normalised_clean:.2f}"
    assert b1.normalised < 3 and b1.normalised_clean < 3


def test_the_touch_column_says_only_what_the_prefix_does_not(panel):
    s = core.load_session("sample_sessions/cell3_positioner.yaml")
    d = diagnose(s, core.solve(s), loo="none")
    panel.set_diagnostics(d, prefix="positioners[0]", session=s)
    t = panel.touch_table
    assert {panel.cell_text(t, r, 0) for r in range(t.rowCount())} == {"tilt", "turn"} and not t.isColumnHidden(0)
    panel.set_diagnostics(d, prefix="pairs[0]", session=s)  # one pair: the column would repeat "pair A-B"
    assert t.isColumnHidden(0) and t.rowCount() == 5
    panel.set_diagnostics(d, session=s)  # everything: full places
    assert not t.isColumnHidden(0) and panel.cell_text(t, 0, 0) == "HBS150 / tilt"
