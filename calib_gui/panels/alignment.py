"""Alignment panel: a dock that shows the LaserBuzz sensor and its beam.

The panel depends only on :class:`core.sensor.AlignmentSensor`; the sensor is
made by an injected factory ``url -> sensor`` so tests pass fakes. Sensor
callbacks arrive on the driver's thread and are marshalled to the GUI thread
through a queued signal. Faults are shown in the indicator (symbol + text, the
reason in its tooltip) and never open a dialog.

With the simulated board (``sim://``) a jog pad appears: the operator moves a
virtual pin towards the hole and sees / hears the alignment.  A simulated cell's
laser (``sim://cell``, opened with ``cell_driven=True``) has no pad here: the pin
is the cell robot's, jogged in the Robot dock (:mod:`calib_gui.panels.robot`),
which records the cell's real coordinates.

:meth:`AlignmentPanel.set_target` names the touch row a laser confirmation
will go to.

The device scaffolding (listener, queued events, Connect row, indicator,
status line) is :class:`~calib_gui.panels.device_dock.DeviceDock`, shared with
the Robot dock; the port chooser is :mod:`~calib_gui.panels.port_chooser`; the
flash and beep, the light bar and the board's jog pad are in
:mod:`~calib_gui.panels.alignment_parts`.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from datetime import datetime
from typing import Any

from PySide6.QtCore import Signal, Slot
from PySide6.QtWidgets import QCheckBox, QVBoxLayout, QWidget

from core.sensor import AlignmentSensor, PortInfo, SensorEvent, SensorState, SerialAlignmentSensor

from ..core_text import error_text
from ..tr import tr
from .alignment_parts import HAVE_SOUND, AlignmentAlert, BoardPad, LevelBar
from .device_dock import DeviceDock, wrapping_label
from .device_texts import SENSOR_FAULTS
from .indicator import INDICATOR_LOOKS
from .port_chooser import PortChooser

__all__ = ["AlignmentPanel", "SensorFactory", "INDICATOR_LOOKS", "HAVE_SOUND"]

SensorFactory = Callable[[str], AlignmentSensor]
#: Sensor state (other than ready) -> key of :data:`INDICATOR_LOOKS`.
LOOK_OF_STATE = {SensorState.DISCONNECTED: "no_device", SensorState.CONNECTING: "connecting",
                 SensorState.STALE: "stale", SensorState.FAULT: "fault"}


def _iso(timestamp: float) -> str:
    return datetime.fromtimestamp(timestamp).astimezone().isoformat(timespec="milliseconds")


class AlignmentPanel(DeviceDock):
    """Dock widget showing an alignment sensor.

    Parameters
    ----------
    sensor_factory : callable, optional
        ``factory(url) -> AlignmentSensor``; default
        :class:`core.sensor.SerialAlignmentSensor`.
    parent : QWidget, optional
        Usually the main window.
    port_lister : callable, optional
        Returns the ports to offer (default :func:`core.sensor.list_ports`,
        which appends the simulator).
    flash_ms : int
        Duration of the visual flash on alignment.

    Signals
    -------
    alignedChanged(bool)
        The aligned flag changed (ready and beam received).
    aligned(str)
        Emitted on each transition to aligned, with the ISO 8601 local time.
    stateChanged(str)
        The sensor state changed: ``disconnected``, ``connecting``, ``ready``,
        ``stale`` or ``fault``.
    """

    alignedChanged = Signal(bool)
    aligned = Signal(str)
    stateChanged = Signal(str)

    def __init__(
        self,
        sensor_factory: SensorFactory | None = None,
        parent: QWidget | None = None,
        *,
        port_lister: Callable[[], list[PortInfo]] | None = None,
        flash_ms: int = 400,
    ) -> None:
        super().__init__(tr("Alignment sensor"), tr("Alignment sensor"), SENSOR_FAULTS, parent)
        self.setObjectName("AlignmentPanel")
        self._factory: SensorFactory = sensor_factory or SerialAlignmentSensor
        self._state = SensorState.DISCONNECTED
        self._is_aligned = False
        self._last_aligned_at: str | None = None
        self._look = "no_device"
        self._device_message = ""
        self._alert = AlignmentAlert(self, self._show_look, flash_ms)
        self._build(port_lister)
        self.refresh_ports()
        self._show_look()

    # ------------------------------------------------------------------ UI
    def _build(self, port_lister: Callable[[], list[PortInfo]] | None) -> None:
        body = QWidget(self)
        layout = QVBoxLayout(body)
        self.ports = PortChooser(body, port_lister)
        self.port_combo, self.refresh_button = self.ports.port_combo, self.ports.refresh_button
        layout.addLayout(self.ports)
        self._connect_row(body, layout, "alignmentIndicator", self.connect_sensor, self.disconnect_sensor)

        self.target_label = wrapping_label(body, "alignmentTarget")
        self.target_label.setToolTip(tr("The touch row a laser confirmation (ALIGNED) is recorded into"))
        layout.addWidget(self.target_label)
        self.set_target("")
        layout.addWidget(self._status_line(body, "sensorStatus"))

        self.level_bar = LevelBar(body)
        layout.addWidget(self.level_bar)

        self.mute_check = QCheckBox(tr("Mute buzzer"), body)
        self.mute_check.setToolTip(tr("Silence the board's buzzer (BUZ 0) and the app's sound"))
        self.mute_check.toggled.connect(self._on_mute)
        layout.addWidget(self.mute_check)

        self.jog_box = BoardPad(body)
        self.step_spin, self.jog_buttons, self.pin_label = self.jog_box.step_spin, self.jog_box.buttons, self.jog_box.pin_label
        self.jog_box.setVisible(False)
        layout.addWidget(self.jog_box)
        layout.addStretch(1)
        self._scrolled(body)
        self._update_buttons()

    # ---------------------------------------------------------- ports
    @Slot()
    def refresh_ports(self) -> None:
        """Re-read the port list, keeping the current choice if still there."""
        self.ports.refresh_ports()

    def current_url(self) -> str:
        """URL of the chosen port (or the text typed into the chooser)."""
        return self.ports.current_url()

    def set_url(self, url: str) -> None:
        """Select ``url`` in the chooser (typing it if not listed)."""
        self.ports.set_url(url)

    # -------------------------------------------------------- connection
    @property
    def sensor(self) -> AlignmentSensor | None:
        """The connected sensor, if any."""
        return self._device

    @property
    def state(self) -> SensorState:
        """Last known sensor state."""
        return self._state

    def is_aligned(self) -> bool:
        """True while the sensor is ready and reports the beam received."""
        return self._is_aligned

    @property
    def last_aligned_at(self) -> str | None:
        """ISO time of the last transition to aligned."""
        return self._last_aligned_at

    @property
    def indicator_look(self) -> str:
        """Key of :data:`INDICATOR_LOOKS` currently shown."""
        return self._look

    @property
    def flashing(self) -> bool:
        """True during the alignment flash."""
        return self._alert.flashing

    @property
    def flash_count(self) -> int:
        """Number of alignment flashes shown (for tests and diagnostics)."""
        return self._alert.count

    def set_target(self, text: str) -> None:
        """Name the touch row an ALIGNED goes to (``""``: none selected)."""
        self.target_label.setText(tr("ALIGNED goes to: {0}").format(text) if text
                                  else tr("ALIGNED goes to: no touch row selected"))

    def connect_sensor(self, url: str | None = None, *, cell_driven: bool = False) -> bool:
        """Create a sensor for ``url`` (default: the chooser's) and start it.

        ``cell_driven``: the laser of a simulated cell, whose pin the cell's robot
        moves (no jog pad here).

        Returns
        -------
        bool
            False if the factory refused the URL (the reason is shown as a fault).
        """
        url = (url if url is not None else self.current_url()).strip()
        self.disconnect_sensor()
        try:
            sensor = self._factory(url)
        except Exception as exc:  # noqa: BLE001 - shown in the panel, not raised
            self._refused(f"{url}: {error_text(exc)}" if url else tr("(no port): {0}").format(error_text(exc)), exc)
            self._apply_state(SensorState.FAULT)
            return False
        self._listen(sensor)
        self.set_url(url)
        if self.mute_check.isChecked():
            sensor.set_buzzer(False)
        self.jog_box.setVisible(self._board() is not None and not cell_driven)
        self._update_pin_label()
        self._update_buttons()
        sensor.start()
        return True

    @Slot()
    def disconnect_sensor(self) -> None:
        """Stop the sensor; the indicator shows NO DEVICE."""
        self._let_go()
        self.jog_box.setVisible(False)
        self._apply_state(SensorState.DISCONNECTED)
        self.level_bar.set_level(None)
        self._update_buttons()

    @Slot()
    def shutdown(self) -> None:
        """Disconnect (call from the main window's close event)."""
        self.disconnect_sensor()

    def _update_buttons(self) -> None:
        connected = self._device is not None
        self.connect_button.setEnabled(not connected)
        self.disconnect_button.setEnabled(connected)
        self.ports.set_enabled(not connected)

    # ------------------------------------------------------------ events
    @Slot(object, object)
    def _on_device_event(self, sensor: object, event: SensorEvent) -> None:
        if sensor is not self._device:
            return  # a late event of a sensor we already let go
        if event.kind == "state":
            self._reason, self._error = event.reason, event.error
            self._device_message = ""
        elif event.kind == "device_error":
            self._device_message = tr("The board answered an error: {0}").format(event.reason)  # its own words
        self.level_bar.set_level(event.level)
        self._apply_state(event.state, event.aligned, event.timestamp)
        self._update_pin_label()

    def _apply_state(self, state: SensorState, aligned: bool = False, timestamp: float | None = None) -> None:
        changed = state is not self._state
        self._state = state
        aligned = bool(aligned) and state is SensorState.READY
        if aligned != self._is_aligned:
            self._is_aligned = aligned
            if aligned:
                self._last_aligned_at = _iso(timestamp if timestamp is not None else time.time())
                self._alert.alert(beep=self._board() is not None and not self.mute_check.isChecked())
            self.alignedChanged.emit(aligned)
            if aligned:
                self.aligned.emit(self._last_aligned_at)
        self._show_look()
        if changed:
            self.stateChanged.emit(state.value)

    def _look_for_state(self) -> str:
        if self._state is SensorState.READY:
            return "aligned" if self._is_aligned else "not_aligned"
        return LOOK_OF_STATE[self._state]

    def _show_look(self) -> None:
        self._look = self._look_for_state()
        url = self._device.url if self._device is not None else ""
        tips = {
            "aligned": tr("{0}: beam received - the pin is on the hole axis").format(url),
            "not_aligned": tr("{0}: beam interrupted - the pin is off the hole axis").format(url),
            "no_device": tr("No sensor connected; the rest of BaseCal works without one"),
            "connecting": tr("{0}: waiting for the board's HELLO").format(url),
            "stale": tr("{0}: no data from the board recently (checking)").format(url),
            "fault": self.fault_text,
        }
        flash = self._alert.flashing and self._look == "aligned"
        self._paint(INDICATOR_LOOKS[self._look], flash, tips[self._look], self._state, self._device_message)

    @Slot(bool)
    def _on_mute(self, muted: bool) -> None:
        if self._device is not None:
            self._device.set_buzzer(not muted)

    # ----------------------------------------------------- training mode
    def _board(self) -> Any:
        if self._device is None:
            return None
        try:
            return getattr(self._device, "simulated_board", None)
        except Exception:  # noqa: BLE001 - a bad sim URL is a fault, not a crash
            return None

    def jog(self, axis: str, direction: float = 1.0) -> None:
        """Move the simulated pin by ``direction * step`` along ``axis`` (x, y, z)."""
        self.jog_box.jog(axis, direction)

    def _update_pin_label(self) -> None:
        self.jog_box.board = self._board()
        self.jog_box.show_pin()
