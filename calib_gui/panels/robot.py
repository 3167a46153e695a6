"""Robot dock: a live connection to the robot controller, to record touches instead of typing them.

The operator picks a driver (UR, ABB, KUKA, Yaskawa, the simulated cell) and
an address (both remembered in QSettings), sees the connection state in a big
indicator (symbol + word, the fault reason in the status line and tooltip,
like the alignment dock), and presses *Record touch* (F9): the controller
(:meth:`calib_gui.controller.SessionController.record_from_robot`) takes a
fresh reading through :meth:`RobotPanel.read_now` and fills the selected row.
*Auto-record on ALIGNED* records whenever the laser reports ALIGNED.

The panel depends only on :class:`core.robot.RobotConnection`, made by an
injected factory ``url -> connection`` (default :func:`core.robot.open_robot`);
driver callbacks arrive on the driver's thread and are marshalled to the GUI
thread through a queued signal.

Training mode: with the simulated cell (``sim://cell?robot=A``) a pad jogs
the cell's robot, the positioner's joints can be set and the robot sent near a
feature; the cell's laser (``sim://cell``, the same cell) is what the
alignment dock shows (:attr:`RobotPanel.cellChanged` tells the window).

The device scaffolding (listener, queued events, Connect row, indicator,
status line) is :class:`~calib_gui.panels.device_dock.DeviceDock`, shared with
the alignment dock; the driver / address / axes form is
:mod:`~calib_gui.panels.robot_form`, the training box
:mod:`~calib_gui.panels.robot_training`.
"""
from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import QSettings, Qt, Signal, Slot
from PySide6.QtWidgets import QCheckBox, QPushButton, QVBoxLayout, QWidget

from core.robot import RobotConnection, RobotError, RobotEvent, RobotReading, RobotState, open_robot
from core.robot.sim import SimCell, SimRobot

from ..core_text import error_text
from ..tr import tr
from .device_dock import DeviceDock, wrapping_label
from .device_texts import ROBOT_FAULTS
from .indicator import ROBOT_LOOKS
from .robot_form import DRIVERS, RobotForm, robot_url
from .robot_training import TrainingBox

__all__ = ["DRIVERS", "RobotFactory", "RobotPanel", "robot_url"]

RobotFactory = Callable[[str], RobotConnection]

#: Seconds a Record waits for a reading taken after the key press.
READ_TIMEOUT = 1.0
#: Robot state -> key of :data:`ROBOT_LOOKS`.
LOOK_OF_STATE = {RobotState.DISCONNECTED: "no_device", RobotState.CONNECTING: "connecting",
                 RobotState.CONNECTED: "connected", RobotState.STALE: "stale", RobotState.FAULT: "fault"}


class RobotPanel(DeviceDock):
    """Dock widget of one robot controller connection.

    Parameters
    ----------
    robot_factory : callable, optional
        ``factory(url) -> RobotConnection`` (not started); default :func:`core.robot.open_robot`.
    settings : QSettings, optional
        Remembers the driver, address, external axes and the auto-record switch.
    parent : QWidget, optional

    Signals
    -------
    stateChanged(str)
        ``disconnected``, ``connecting``, ``connected``, ``stale`` or ``fault``.
    recordRequested()
        The Record button was pressed.
    autoRecordChanged(bool)
        The auto-record switch changed.
    cellChanged(object)
        The simulated cell connected (a :class:`core.robot.sim.SimCell`) or None.
    """

    stateChanged = Signal(str)
    recordRequested = Signal()
    autoRecordChanged = Signal(bool)
    cellChanged = Signal(object)

    def __init__(self, robot_factory: RobotFactory | None = None, settings: QSettings | None = None,
                 parent: QWidget | None = None) -> None:
        super().__init__(tr("Robot"), tr("Robot"), ROBOT_FAULTS, parent)
        self.setObjectName("RobotPanel")
        self._factory: RobotFactory = robot_factory or open_robot
        self._settings = settings
        self._state = RobotState.DISCONNECTED
        self._latest: RobotReading | None = None
        self._build()
        if settings is not None:
            self.auto_check.setChecked(str(settings.value("robot/auto_record", "false")).lower() == "true")
        self._show_look()

    # ------------------------------------------------------------------ UI
    def _build(self) -> None:
        body = QWidget(self)
        layout = QVBoxLayout(body)
        self.form = RobotForm(body, self._settings)
        self.driver_combo, self.address_edit, self.axes_edit = self.form.driver_combo, self.form.address_edit, self.form.axes_edit
        layout.addLayout(self.form)
        self._connect_row(body, layout, "robotIndicator", self.connect_robot, self.disconnect_robot)
        layout.addWidget(self._status_line(body, "robotStatus"))
        self.reading_label = wrapping_label(body, "robotReading")
        self.reading_label.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        layout.addWidget(self.reading_label)

        self.target_label = wrapping_label(body, "robotTarget")
        layout.addWidget(self.target_label)
        self.record_button = QPushButton(tr("Record touch (F9)"), body)
        self.record_button.setObjectName("recordButton")
        self.record_button.setToolTip(tr("Read the TCP and the positioner's joints from the controller into the "
                                         "selected row, then go to the next row (one undo step)"))
        self.record_button.clicked.connect(self.recordRequested)
        layout.addWidget(self.record_button)
        self.auto_check = QCheckBox(tr("Auto-record on ALIGNED"), body)
        self.auto_check.setObjectName("autoRecord")
        self.auto_check.setToolTip(tr("Record the touch whenever the laser sensor reports ALIGNED"))
        self.auto_check.toggled.connect(self._auto_toggled)
        layout.addWidget(self.auto_check)

        self.training_box = TrainingBox(body)
        self.joint_spins, self.feature_combo = self.training_box.joint_spins, self.training_box.feature_combo
        self.approach_button, self.jog_pad = self.training_box.approach_button, self.training_box.jog_pad
        layout.addWidget(self.training_box)
        layout.addStretch(1)
        self._scrolled(body)
        self.set_target("")
        self._update_buttons()

    def choose_driver(self, scheme: str, address: str | None = None) -> None:
        """Select the driver ``scheme`` (``ur``, ``abb``, ``kuka``, ``yaskawa``, ``sim``) and optionally an address."""
        self.form.choose_driver(scheme, address)

    @Slot(bool)
    def _auto_toggled(self, on: bool) -> None:
        if self._settings is not None:
            self._settings.setValue("robot/auto_record", on)
        self.autoRecordChanged.emit(on)

    # -------------------------------------------------------- state
    @property
    def scheme(self) -> str:
        return self.form.scheme

    def current_url(self) -> str:
        return self.form.current_url()

    @property
    def connection(self) -> RobotConnection | None:
        return self._device

    @property
    def state(self) -> RobotState:
        return self._state

    @property
    def connected(self) -> bool:
        """Connected and reading (a stale connection is not good enough to record)."""
        return self._device is not None and self._state is RobotState.CONNECTED

    @property
    def auto_record(self) -> bool:
        return self.auto_check.isChecked()

    @property
    def cell(self) -> SimCell | None:
        """The simulated cell behind the connection (training mode), else None."""
        return self._device.cell if isinstance(self._device, SimRobot) else None

    @property
    def cell_robot(self) -> str:
        return self._device.robot if isinstance(self._device, SimRobot) else ""

    def axes_map(self) -> list[str]:
        """The external axes giving the positioner joints, in axis order."""
        return self.form.axes_map()

    def track_axis(self) -> str:
        """The external axis giving the track position ("": the track values are typed)."""
        return self.form.track_axis()

    def set_target(self, text: str) -> None:
        """Name the row the next Record goes to."""
        self.target_label.setText(tr("Record goes to: {0}").format(text) if text
                                  else tr("Record goes to: no touch row selected"))

    # -------------------------------------------------------- connection
    def connect_robot(self, url: str | None = None) -> bool:
        """Make the connection for ``url`` (default: driver + address) and start it; False if refused (shown as a fault)."""
        url = (url if url is not None else self.current_url()).strip()
        self.disconnect_robot()
        try:
            robot = self._factory(url)
        except Exception as exc:  # noqa: BLE001 - shown in the panel, not raised
            detail = f"{url}: {error_text(exc)}" if url else tr("(no address): {0}").format(error_text(exc))
            self._refused(str(exc) if isinstance(exc, RobotError) else detail, exc)
            self._apply_state(RobotState.FAULT)
            return False
        self.form.remember()
        self._listen(robot)
        cell = self.cell
        self.training_box.set_cell(cell, self.cell_robot)
        self._update_buttons()
        robot.start()
        self.cellChanged.emit(cell)
        return True

    @Slot()
    def disconnect_robot(self) -> None:
        """Stop the connection; the indicator shows NOT CONNECTED."""
        had_cell = isinstance(self._let_go(), SimRobot)
        self.training_box.set_cell(None)
        self._latest = None
        self._apply_state(RobotState.DISCONNECTED)
        self.reading_label.setText("")
        self._update_buttons()
        if had_cell:
            self.cellChanged.emit(None)

    @Slot()
    def shutdown(self) -> None:
        """Disconnect (the main window's close event)."""
        self.disconnect_robot()

    def read_now(self, timeout: float = READ_TIMEOUT) -> RobotReading:
        """A reading taken after this call began (waits at most ``timeout`` s).

        Raises
        ------
        RobotError
            Not connected (naming the address), or the controller's fault / timeout.
        """
        if self._device is None:
            raise RobotError(self.current_url(), tr("not connected: press Connect in the Robot dock first"))
        reading = self._device.read(timeout)
        self._latest = reading
        self._show_reading(reading)
        return reading

    def _update_buttons(self) -> None:
        on = self._device is not None
        self.connect_button.setEnabled(not on)
        self.disconnect_button.setEnabled(on)
        self.form.set_enabled(not on)
        self.record_button.setEnabled(on)

    # ------------------------------------------------------------ events
    @Slot(object, object)
    def _on_device_event(self, robot: object, event: RobotEvent) -> None:
        if robot is not self._device:
            return  # a late event of a connection we already let go
        if event.kind == "reading" and event.reading is not None:
            self._latest = event.reading
            self._show_reading(event.reading)
        if event.kind == "state":
            self._reason, self._error = event.reason, event.error
        self._apply_state(event.state)

    def _apply_state(self, state: RobotState) -> None:
        changed = state is not self._state
        self._state = state
        self._show_look()
        if changed:
            self.stateChanged.emit(state.value)

    @property
    def indicator_look(self) -> str:
        """Key of :data:`ROBOT_LOOKS` currently shown."""
        return LOOK_OF_STATE[self._state]

    def _show_look(self) -> None:
        look = self.indicator_look
        url = self._device.url if self._device is not None else ""
        tips = {"connected": tr("{0}: reading the controller").format(url),
                "no_device": tr("No robot connected; type the touches, or choose a driver and Connect"),
                "connecting": tr("{0}: connecting").format(url),
                "stale": tr("{0}: no fresh reading for a while (controller silent?)").format(url),
                "fault": self.fault_text}
        self._paint(ROBOT_LOOKS[look], False, tips[look], self._state)

    def _show_reading(self, reading: RobotReading) -> None:
        x, y, z = reading.xyz
        axes = ", ".join(f"{k} {v:.3f}" if v is not None else f"{k} -" for k, v in reading.external_axes.items())
        self.reading_label.setText(tr("TCP {0}, {1}, {2} mm").format(f"{x:.3f}", f"{y:.3f}", f"{z:.3f}")
                                   + (f"\n{axes}" if axes else ""))

    # ----------------------------------------------------- training mode
    def set_cell_joints(self, *values: float) -> None:
        """Turn the simulated positioner (tilt, turn in deg), as the spin boxes do."""
        self.training_box.set_joints(*values)

    def approach(self, feature: str, distance: tuple[float, float] = (0.08, 0.2)) -> None:
        """Move the cell's robot near ``feature``, off its hole axis by a random ``distance`` (mm) range."""
        self.training_box.approach(feature, distance)
