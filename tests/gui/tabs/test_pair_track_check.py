"""The Multi-robot tab's "on a track" box: a slave put on a track from the GUI gets the track value column,
its typed track values reach the fit, and Undo takes it all back."""
from __future__ import annotations

import numpy as np
from PySide6.QtCore import Qt

from tests.gui.conftest import sample


def test_putting_the_slave_on_a_track_adds_the_column_and_the_values_reach_the_fit(main_window, qtbot):
    w = main_window(sample("dual_rb08.yaml"))
    tab = w.robots_tab
    w.tabs.setCurrentWidget(tab)
    box = tab.track_check
    assert box.isEnabled() and not box.isChecked()
    model = tab.views[0].model()
    assert "track" not in [c.key for c in model.columns]
    box.setChecked(True)  # as a click does
    assert w.ctl.session.track_of("B") is not None
    model = tab.views[0].model()
    c = model.column_of("track")
    assert model.headerData(c, Qt.Orientation.Horizontal) == "B track [mm]"
    # the readings were taken with B standing at 0: typing 0 everywhere keeps the fixed-robot fit
    fixed = w.ctl.results.pairs[0].transform.copy()
    for r in range(model.rowCount()):
        assert model.setData(model.index(r, c), "0")
    w.ctl.wait_idle()
    assert all(t.track == 0.0 for t in w.ctl.session.pairs[0].touches)
    errors = [e.message for e in w.ctl.results.errors]
    assert any("the slave's track is not determined" in m for m in errors)  # all at one track value: no travel to fit
    # undo: the values, then the track itself
    for _ in range(model.rowCount() + 1):
        w.ctl.undo_stack.undo()
    w.ctl.wait_idle()
    assert w.ctl.session.track_of("B") is None and not box.isChecked()
    assert "track" not in [c.key for c in tab.views[0].model().columns]
    assert np.allclose(w.ctl.results.pairs[0].transform, fixed, atol=1e-9)


def test_a_track_with_touches_of_its_own_is_not_taken_off_by_the_box(main_window):
    w = main_window(sample("track_positioner.yaml"))
    tab = w.robots_tab
    w.tabs.setCurrentWidget(tab)
    assert tab.track_check.isChecked()
    messages: list[str] = []
    w.ctl.statusMessage.connect(messages.append)
    tab.track_check.setChecked(False)
    assert tab.track_check.isChecked()  # refused: the box shows what the session says
    assert w.ctl.session.track_of("B") is not None
    assert any("robot B's track has 5 touches of its own" in m for m in messages)
