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


def test_the_pair_results_name_the_base_at_track_zero_and_the_track_travel(main_window):
    import core

    w = main_window(sample("track_positioner.yaml"))
    w.tabs.setCurrentWidget(w.robots_tab)
    panel = w.robots_tab.results
    panel.refresh()
    track = core.solve(core.load_session(sample("track_positioner.yaml"))).tracks[0]
    assert panel.title.text().startswith("B's base at track zero in A's base")
    text = panel.fields["track"].text()
    assert panel.fields["track"].isVisibleTo(w)
    assert ", ".join(f"{v:.5f}" for v in track.direction) in text and f"scale {track.scale:.5f}" in text and "mm/mm" in text
    w2 = main_window(sample("dual_rb08.yaml"))  # fixed robots: no track row
    w2.tabs.setCurrentWidget(w2.robots_tab)
    w2.robots_tab.results.refresh()
    assert not w2.robots_tab.results.fields["track"].isVisibleTo(w2)
    assert w2.robots_tab.results.title.text().startswith("B's base in A's base")
