"""The Robot dock with a fake controller connection: states and faults, settings, Record into rows."""
from __future__ import annotations

import math
import threading
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtCore import QSettings, Qt

from calib_gui.models.cells import SOURCE_MARK, SOURCE_ROLE
from calib_gui.models.touch_tables import PairTableModel, TouchTableModel, TrackTableModel
from calib_gui.panels.indicator import ROBOT_LOOKS
from calib_gui.panels.robot import RobotPanel, robot_url
from core.io.session_file import load_session
from core.io.session_writer import save_session
from core.robot import RobotConnectError, RobotEvent, RobotReading, RobotState, RobotTimeoutError

SAMPLES = Path(__file__).resolve().parents[3] / "sample_sessions"


class FakeRobot:
    """A RobotConnection whose events the test sends from another thread, like a driver."""

    def __init__(self, url: str) -> None:
        self.url = url
        self.controller = "KUKA"
        self.listeners: list = []
        self.started = self.stopped = False
        self.xyz = (1000.0, 250.0, -5.0)
        self.axes: dict[str, float | None] = {"E1": 30.0, "E2": -45.0}
        self.fail: Exception | None = None

    def add_listener(self, listener) -> None:
        self.listeners.append(listener)

    def remove_listener(self, listener) -> None:
        self.listeners.remove(listener)

    def start(self) -> None:
        self.started = True

    def stop(self) -> None:
        self.stopped = True

    def emit(self, *events: RobotEvent) -> None:
        def run() -> None:
            for e in events:
                for listener in list(self.listeners):
                    listener(e)
        t = threading.Thread(target=run)
        t.start()
        t.join()

    def read(self, timeout: float = 2.0) -> RobotReading:
        if self.fail is not None:
            raise self.fail
        T = np.eye(4)
        T[:3, 3] = self.xyz
        return RobotReading(T, dict(self.axes), self.controller, self.url)


@pytest.fixture
def fakes():
    return []


@pytest.fixture
def factory(fakes):
    def make(url: str) -> FakeRobot:
        if "bad" in url:
            raise RobotConnectError(url, "connection refused on port 7000", "KUKA")
        r = FakeRobot(url)
        fakes.append(r)
        return r
    return make


def connected(qtbot, panel: RobotPanel, fake: FakeRobot) -> None:
    fake.emit(RobotEvent("state", RobotState.CONNECTING), RobotEvent("state", RobotState.CONNECTED))
    qtbot.waitUntil(lambda: panel.connected, timeout=2000)


def test_url_from_driver_and_address():
    assert robot_url("kuka", " 10.0.0.5 ") == "kuka://10.0.0.5"
    assert robot_url("kuka", "abb://host:80") == "abb://host:80"


def test_states_faults_and_the_status_bar(main_window, qtbot, factory, fakes, settings):
    panel = RobotPanel(factory, settings)
    w = main_window(SAMPLES / "hbs150_paper.yaml", robot=panel)
    assert panel.indicator.text() == ROBOT_LOOKS["no_device"][0] and not panel.record_button.isEnabled()
    panel.choose_driver("kuka", "bad-host")
    assert not panel.connect_robot()
    assert panel.indicator.text() == "\u26a0 FAULT"
    # the error class gives the heading, the core's one line (controller, address) is kept under it
    assert panel.status_label.text() == "Cannot reach the controller\nKUKA kuka://bad-host: connection refused on port 7000"
    w.tabs.setCurrentWidget(w.cell_tab)  # whatever tab is in front
    assert w.device_label.isVisibleTo(w) and "Robot FAULT: KUKA kuka://bad-host" in w.device_label.text()

    panel.address_edit.setText("10.0.0.5")
    assert panel.connect_robot()
    fake = fakes[0]
    assert fake.url == "kuka://10.0.0.5" and fake.started and not w.device_label.isVisibleTo(w)
    connected(qtbot, panel, fake)
    assert panel.indicator.text() == "\u2714 CONNECTED" and panel.record_button.isEnabled()
    fake.emit(RobotEvent("state", RobotState.STALE))
    qtbot.waitUntil(lambda: panel.indicator_look == "stale", timeout=2000)
    assert "Robot: no data" in w.device_label.text()
    fake.emit(RobotEvent("state", RobotState.FAULT, "KUKA kuka://10.0.0.5:7000: no answer for 3 s (controller hung?)"))
    qtbot.waitUntil(lambda: panel.indicator_look == "fault", timeout=2000)
    assert "no answer for 3 s" in panel.indicator.toolTip() and "no answer for 3 s" in w.device_label.text()
    assert panel.status_label.text().splitlines()[0] == "Robot controller fault"  # a reason without an error class
    panel.disconnect_robot()
    assert fake.stopped and panel.indicator_look == "no_device" and not w.device_label.isVisibleTo(w)
    # the driver and its address are remembered
    again = RobotPanel(factory, settings)
    assert again.scheme == "kuka" and again.address_edit.text() == "10.0.0.5" and again.axes_map() == ["E1", "E2"]
    assert isinstance(settings, QSettings)


def test_record_fills_the_row_converts_units_and_moves_on(main_window, qtbot, factory, fakes, settings):
    s = load_session(SAMPLES / "hbs150_paper.yaml")
    s.units.length, s.units.angle = "m", "rad"  # the controller reads mm and deg
    panel = RobotPanel(factory, settings)
    w = main_window(None, session=s, robot=panel)
    w.record_action.trigger()
    assert "no robot connected" in w.statusBar().currentMessage()
    panel.choose_driver("kuka", "10.0.0.5")
    panel.connect_robot()
    fake = fakes[0]
    connected(qtbot, panel, fake)
    w.record_action.trigger()
    assert "select the touch row" in w.statusBar().currentMessage() and w.ctl.undo_stack.count() == 0
    view = w.positioner_tab.views[1]
    m = view.point_model()
    view.setFocus()
    view.set_cell(2, 0)
    before = load_session(SAMPLES / "hbs150_paper.yaml").positioners[0].axes[1].touches[2]
    w.record_action.trigger()
    t = w.ctl.session.positioners[0].axes[1].touches[2]
    assert t.xyz == pytest.approx([1.0, 0.25, -0.005])
    assert t.joints == pytest.approx([math.radians(30.0), math.radians(-45.0)])
    assert (t.source, t.alignment, t.aligned_at) == ("controller", "visual", None)  # no laser: visual
    assert w.ctl.undo_stack.count() == 1 and view.currentIndex().row() == 3  # on to the next row
    assert m.data(m.index(2, 0), SOURCE_ROLE) == "controller" and m.data(m.index(1, 0), SOURCE_ROLE) == "typed"
    assert m.headerData(2, Qt.Orientation.Vertical).endswith(SOURCE_MARK)
    # typed corrections still work on a recorded row, and make what they change typed; undo takes both back
    m.setData(m.index(2, m.column_of("xyz.0")), "1.5")
    assert t.xyz[0] == 1.5 and t.source == ("joints",)
    assert m.data(m.index(2, 0), SOURCE_ROLE) == "controller: joints"
    assert m.headerData(2, Qt.Orientation.Vertical).endswith(SOURCE_MARK)
    assert m.headerData(2, Qt.Orientation.Vertical, Qt.ItemDataRole.ToolTipRole).endswith(
        "\nRead from the robot controller: joints; typed: X Y Z")  # after its flag: the reading is far off
    w.ctl.undo_stack.undo()
    assert t.source == "controller"
    w.ctl.undo_stack.undo()
    assert (t.xyz, t.joints, t.source) == (before.xyz, before.joints, None)
    # a controller problem is a status line, nothing changes
    fake.fail = RobotTimeoutError(fake.url, "no reading within 1 s (state stale)", "KUKA")
    w.record_action.trigger()
    assert "no reading within 1 s" in w.statusBar().currentMessage() and w.ctl.undo_stack.index() == 0
    # an unused external axis is named
    fake.fail, fake.axes = None, {"E1": 30.0, "E2": None}
    w.record_action.trigger()
    assert "external axis E2 is not in use" in w.statusBar().currentMessage()


def test_record_after_the_last_row_appends_and_pairs_fill_master_then_slave(main_window, qtbot, factory, fakes, settings):
    panel = RobotPanel(factory, settings)
    w = main_window(SAMPLES / "dual_rb08.yaml", robot=panel)
    panel.choose_driver("abb", "192.168.125.1")
    panel.connect_robot()
    fake = fakes[0]
    connected(qtbot, panel, fake)
    w.tabs.setCurrentWidget(w.robots_tab)
    view = w.robots_tab.views[0]
    m = view.point_model()
    n = m.rowCount()
    view.setFocus()
    view.set_cell(n - 1, m.column_of("master.0"))
    w.record_action.trigger()
    t = w.ctl.session.pairs[0].touches[n - 1]
    assert t.master == pytest.approx([1000.0, 250.0, -5.0]) and t.source == ("master",)  # the slave still typed
    assert panel.target_label.text().endswith("(slave)")
    fake.xyz = (10.0, 20.0, 30.0)
    w.record_action.trigger()
    assert t.slave == pytest.approx([10.0, 20.0, 30.0]) and t.source == "controller"
    assert "new row" in panel.target_label.text() and "(master)" in panel.target_label.text()
    w.record_action.trigger()  # a new row, one undo step
    assert len(w.ctl.session.pairs[0].touches) == n + 1
    assert w.ctl.session.pairs[0].touches[n].master == pytest.approx([10.0, 20.0, 30.0])
    w.ctl.undo_stack.undo()
    assert len(w.ctl.session.pairs[0].touches) == n


def test_record_into_a_track_touch_fills_its_x_y_z_and_moves_down(main_window, qtbot, factory, fakes, settings, tmp_path):
    panel = RobotPanel(factory, settings)
    w = main_window(SAMPLES / "track_positioner.yaml", robot=panel)
    panel.choose_driver("kuka", "10.0.0.5")
    panel.connect_robot()
    fake = fakes[0]
    connected(qtbot, panel, fake)
    w.tabs.setCurrentWidget(w.robots_tab)
    view = w.robots_tab.track_box.current_view()
    m = view.point_model()
    n = m.rowCount()
    view.setFocus()
    view.set_cell(n - 1, m.column_of("xyz.0"))
    assert panel.target_label.text().endswith("track of B / T5")
    w.record_action.trigger()
    t = w.ctl.session.tracks[0].touches[n - 1]
    # no track axis named: the track value stays the typed one, and the mark says so
    assert t.xyz == pytest.approx([1000.0, 250.0, -5.0]) and t.track == 2000 and t.source == ("xyz",)
    assert m.data(m.index(n - 1, 0), SOURCE_ROLE) == "controller: xyz" and m.data(m.index(0, 0), SOURCE_ROLE) == "typed"
    assert m.headerData(n - 1, Qt.Orientation.Vertical).endswith(SOURCE_MARK)
    saved = tmp_path / "recorded.yaml"
    save_session(w.ctl.session, saved)  # the mark is kept in the file
    assert load_session(saved).tracks[0].touches[n - 1].source == ("xyz",)
    assert "source: [xyz]" in saved.read_text()
    assert "new row 6" in panel.target_label.text()
    w.record_action.trigger()  # after the last touch: a new row, its track value still to type
    new = w.ctl.session.tracks[0].touches[n]
    assert new.xyz == pytest.approx([1000.0, 250.0, -5.0]) and new.track is None
    w.ctl.undo_stack.undo()
    w.ctl.undo_stack.undo()
    assert w.ctl.session == load_session(SAMPLES / "track_positioner.yaml")


def test_record_reads_the_track_value_from_the_named_track_axis(main_window, qtbot, factory, fakes, settings):
    """With the track's external axis named in the dock, a Record into a track touch or a tracked slave's side takes
    the track value from it (mm, into the session's unit); the name is remembered per driver."""
    panel = RobotPanel(factory, settings)
    w = main_window(SAMPLES / "track_positioner.yaml", robot=panel)
    panel.choose_driver("kuka", "10.0.0.5")
    panel.form.track_edit.setText(" E3 ")
    panel.connect_robot()
    fake = fakes[0]
    fake.axes = {"E1": 30.0, "E2": -45.0, "E3": 1234.5}
    connected(qtbot, panel, fake)
    assert settings.value("robot/track/kuka") == "E3"
    w.tabs.setCurrentWidget(w.robots_tab)
    view = w.robots_tab.track_box.current_view()
    m = view.point_model()
    view.setFocus()
    view.set_cell(0, m.column_of("xyz.0"))
    w.record_action.trigger()
    t = w.ctl.session.tracks[0].touches[0]
    assert t.track == pytest.approx(1234.5) and t.xyz == pytest.approx([1000.0, 250.0, -5.0]) and t.source == "controller"
    assert w.statusBar().currentMessage().endswith(", track E3")
    pair_view = w.robots_tab.views[0]
    pm = pair_view.point_model()
    pair_view.setFocus()
    pair_view.set_cell(0, pm.column_of("master.0"))
    w.record_action.trigger()  # the master side: no track value
    touch = w.ctl.session.pairs[0].touches[0]
    assert touch.track == load_session(SAMPLES / "track_positioner.yaml").pairs[0].touches[0].track
    assert touch.source == ("master",)
    fake.axes["E3"] = 1500.0
    w.record_action.trigger()  # then the slave side, on the track
    assert touch.track == pytest.approx(1500.0) and touch.slave == pytest.approx([1000.0, 250.0, -5.0])
    assert touch.source == "controller"
    pm.setData(pm.index(0, pm.column_of("track")), "1499")  # the track value typed over: typed again
    assert touch.source == ("master", "slave")
    fake.axes = {"E1": 30.0, "E2": -45.0}  # the named axis is missing: refused, naming it, nothing written
    view.setFocus()
    view.set_cell(1, m.column_of("xyz.0"))
    before = w.ctl.undo_stack.count()
    w.record_action.trigger()
    assert "E3" in w.statusBar().currentMessage() and w.ctl.undo_stack.count() == before
    panel.form.track_edit.setText("")  # no track axis: the track value stays to be typed
    w.record_action.trigger()
    second = w.ctl.session.tracks[0].touches[1]
    assert second.track == load_session(SAMPLES / "track_positioner.yaml").tracks[0].touches[1].track
    assert second.source == ("xyz",)
    assert w.statusBar().currentMessage().endswith("(no track axis named: type the track value)")


def test_the_track_axis_is_remembered_per_driver(settings, factory):
    panel = RobotPanel(factory, settings)
    panel.choose_driver("abb", "192.168.125.1")
    panel.form.track_edit.setText("eax_a")
    panel.form.remember()
    panel.choose_driver("kuka")
    assert panel.track_axis() == ""
    panel.choose_driver("abb")
    assert panel.track_axis() == "eax_a"
    assert RobotPanel(factory, settings).track_axis() == "eax_a"  # a new dock restores the driver remembered last


KRL_POSE = "{E6POS: X 1000.5,Y 250.25,Z -5.5,A 0.0,B 90.0,C 0.0,S 6,T 27,E1 30.0,E2 -45.0,E3 1234.5,E4 0.0,E5 0.0,E6 0.0}"


def test_a_pasted_pose_fills_the_joints_and_the_track_value_the_dock_names(main_window, factory, settings):
    """A KUKA E6POS as the controller writes it (no space after the commas) pasted into a row: its X Y Z, and the
    external axes the Robot dock names for the positioner's joints (E1, E2: deg) or for the track (E3: mm),
    in one undo step, with a notice naming them; nothing else is taken from it, nor without a name in the dock."""
    panel = RobotPanel(factory, settings)
    w = main_window(SAMPLES / "track_positioner.yaml", robot=panel)
    panel.choose_driver("kuka", "10.0.0.5")
    panel.form.axes_edit.setText("E1, E2")
    panel.form.track_edit.setText("E3")
    original = load_session(SAMPLES / "track_positioner.yaml")
    s = w.ctl.session
    notices: list[str] = []

    tilt = TouchTableModel(w.ctl, 0, 0)
    tilt.editNotice.connect(notices.append)
    assert tilt.paste_text(KRL_POSE, 2, tilt.column_of("xyz.0")) is None
    b3 = s.positioners[0].axes[0].touches[2]
    assert b3.xyz == [1000.5, 250.25, -5.5] and b3.joints == [30.0, -45.0]
    assert notices[-1] == ("Pasted X Y Z of 1 pose, tilt, turn from E1, E2; "
                           "rotation A B C (0, 90, 0) ignored: a touch is a position only")

    track = TrackTableModel(w.ctl, 0)
    track.editNotice.connect(notices.append)
    assert track.paste_text(KRL_POSE, 1, track.column_of("xyz.1")) is None
    t2 = s.tracks[0].touches[1]
    assert t2.xyz == [1000.5, 250.25, -5.5] and t2.track == 1234.5 and notices[-1].startswith("Pasted X Y Z of 1 pose, Track from E3;")

    pair = PairTableModel(w.ctl, 0)
    assert pair.paste_text(KRL_POSE, 0, pair.column_of("master.0")) is None  # the master does not ride the track
    p1 = s.pairs[0].touches[0]
    assert p1.master == [1000.5, 250.25, -5.5] and p1.track == original.pairs[0].touches[0].track
    assert pair.paste_text(KRL_POSE, 0, pair.column_of("slave.0")) is None  # its slave B does
    assert p1.slave == [1000.5, 250.25, -5.5] and p1.track == 1234.5

    panel.form.track_edit.setText("")  # no track axis named: the track value stays as typed
    assert track.paste_text(KRL_POSE, 2, track.column_of("xyz.0")) is None
    assert s.tracks[0].touches[2].track == original.tracks[0].touches[2].track
    assert w.ctl.undo_stack.count() == 5
    for _ in range(5):
        w.ctl.undo_stack.undo()
    assert w.ctl.session == original


def test_a_pasted_robtarget_fills_the_track_from_its_logical_axis(main_window, factory, settings):
    panel = RobotPanel(factory, settings)
    w = main_window(SAMPLES / "track_positioner.yaml", robot=panel)
    panel.choose_driver("abb", "192.168.125.1")
    panel.form.track_edit.setText("eax_a")
    track = TrackTableModel(w.ctl, 0)
    text = "CONST robtarget p20:=[[1000.5,250.25,-5.5],[1,0,0,0],[1,1,0,0],[1500.5,9E9,9E9,9E9,9E9,9E9]];"
    assert track.paste_text(text, 0, track.column_of("xyz.0")) is None
    assert w.ctl.session.tracks[0].touches[0].track == 1500.5
