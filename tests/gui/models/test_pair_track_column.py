"""A pair whose slave rides a track: its table has the slave's track value column, typed like any number,
undone like any edit, carried to the next row; a pair on fixed robots has no such column."""
from __future__ import annotations

from pathlib import Path

import pytest
from PySide6.QtCore import Qt

import core
from calib_gui.controller import SessionController
from calib_gui.models.touch_tables import PairTableModel

SAMPLES = Path(__file__).resolve().parents[3] / "sample_sessions"


def controller(name: str) -> SessionController:
    return SessionController(core.load_session(SAMPLES / name), background=False)


def residual(m, row: int) -> float:
    return float(m.data(m.index(row, m.column_of("residual"))).split()[-1])  # "⚠ 5.850" when flagged


def headers(m) -> list[str]:
    return [m.headerData(c, Qt.Orientation.Horizontal) for c in range(m.columnCount())]


def test_the_track_column_shows_each_touch_track_value_and_editing_it_refits_with_the_travel(qapp, qtmodeltester):
    ctl = controller("track_positioner.yaml")
    m = PairTableModel(ctl, 0)
    qtmodeltester.check(m)
    assert headers(m) == ["Label", "A X [mm]", "A Y [mm]", "A Z [mm]", "B X [mm]", "B Y [mm]", "B Z [mm]", "B track [mm]",
                          "Alignment", "Enabled", "Residual [mm]"]
    c = m.column_of("track")
    assert [m.data(m.index(r, c)) for r in range(m.rowCount())] == ["0", "1000", "2000", "0", "1000", "2000"]
    assert ctl.wait_idle()
    clean = residual(m, 1)
    assert clean < 1.0
    assert m.setData(m.index(1, c), "1010 mm")  # P2 typed 10 mm down the track from where it was read
    assert ctl.session.pairs[0].touches[1].track == 1010.0
    assert ctl.wait_idle()
    assert residual(m, 1) > 3.0  # the fit moves P2's slave reading by the travel
    ctl.undo_stack.undo()
    assert ctl.session.pairs[0].touches[1].track == 1000.0
    assert ctl.wait_idle()
    assert residual(m, 1) == pytest.approx(clean, abs=1e-3)
    assert not m.setData(m.index(1, c), "far")  # a bad number is refused like any other
    assert ctl.session.pairs[0].touches[1].track == 1000.0


def test_a_new_row_keeps_the_track_where_the_row_above_left_it(qapp):
    ctl = controller("track_positioner.yaml")
    m = PairTableModel(ctl, 0)
    n = m.rowCount()
    assert m.insertRows(n, 1)
    new = ctl.session.pairs[0].touches[n]
    assert new.track == 2000 and new.master == [None, None, None]
    assert m.data(m.index(n, m.column_of("track"))) == "2000"


def test_a_pair_of_fixed_robots_has_no_track_column(qapp):
    m = PairTableModel(controller("dual_rb08.yaml"), 0)
    assert "track" not in [c.key for c in m.columns]
    assert not any("track" in h for h in headers(m))
