"""What the laser and robot docks share: one live device, its listener, the Connect row, the big indicator.

A device (an :class:`core.sensor.AlignmentSensor` or a
:class:`core.robot.RobotConnection`) calls its listeners on the driver's
thread; :class:`DeviceDock` hands each event to the GUI thread through a queued
signal and drops events of a device it already let go.  A dock deleted without
``shutdown()`` still stops its device (the ``destroyed`` hook holds no
reference to the dock), and quitting the application shuts it down.
"""
from __future__ import annotations

import functools
import logging
from collections.abc import Callable
from typing import Any

from PySide6.QtCore import Qt, Signal, Slot
from PySide6.QtWidgets import (
    QApplication,
    QComboBox,
    QDockWidget,
    QHBoxLayout,
    QLabel,
    QPushButton,
    QScrollArea,
    QSizePolicy,
    QVBoxLayout,
    QWidget,
)

from ..core_text import error_text
from ..tr import tr
from .device_texts import fault_text, state_name
from .indicator import make_indicator, show_look

__all__ = ["DeviceDock", "narrow_combo", "wrapping_label"]

_log = logging.getLogger(__name__)


class DeviceDock(QDockWidget):
    """Base of a dock that drives one device; subclasses implement :meth:`_on_device_event`.

    ``what`` names the device in the indicator's accessible name; ``faults`` maps
    error classes to headings (:mod:`calib_gui.panels.device_texts`).
    """

    _deviceEvent = Signal(object, object)

    def __init__(self, title: str, what: str, faults: dict[type[BaseException], str],
                 parent: QWidget | None = None) -> None:
        super().__init__(title, parent)
        self._what = what
        self._faults = faults
        self._device: Any = None
        self._listener: Any = None
        self._reason = ""
        self._error: BaseException | None = None
        self._holder: list[Any] = []
        self.destroyed.connect(functools.partial(_stop_held, self._holder))
        self._deviceEvent.connect(self._on_device_event, Qt.ConnectionType.QueuedConnection)
        app = QApplication.instance()
        if app is not None:
            app.aboutToQuit.connect(self.shutdown)

    # ------------------------------------------------------------ building
    def _connect_row(self, body: QWidget, layout: QVBoxLayout, indicator: str,
                     connect: Callable[[], object], disconnect: Callable[[], object]) -> None:
        """Connect / Disconnect buttons (``connect_button``, ``disconnect_button``) calling ``connect`` /
        ``disconnect``, and the indicator (named ``indicator``) below them."""
        row = QHBoxLayout()
        self.connect_button = QPushButton(tr("Connect"), body)
        self.connect_button.clicked.connect(lambda: connect())
        self.disconnect_button = QPushButton(tr("Disconnect"), body)
        self.disconnect_button.clicked.connect(lambda: disconnect())
        row.addWidget(self.connect_button)
        row.addWidget(self.disconnect_button)
        layout.addLayout(row)
        self.indicator = make_indicator(body, indicator)
        layout.addWidget(self.indicator)

    def _status_line(self, body: QWidget, name: str) -> QLabel:
        """The status line under the indicator (``status_label``): the state, or the fault's heading and detail."""
        self.status_label = wrapping_label(body, name)
        return self.status_label

    def _scrolled(self, body: QWidget) -> None:
        """Put ``body`` in a frameless scroll area, so the dock never widens the dock area (1280x800 screens)."""
        scroll = QScrollArea(self)
        scroll.setWidgetResizable(True)
        scroll.setFrameShape(QScrollArea.Shape.NoFrame)
        scroll.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)  # the body follows the dock's width
        scroll.setWidget(body)
        self.setWidget(scroll)

    # ------------------------------------------------------------- device
    def _listen(self, device: Any) -> None:
        """Make ``device`` the current one and listen to it (not started yet)."""

        def listener(event: Any, _device: Any = device) -> None:
            self._deviceEvent.emit(_device, event)

        self._device, self._listener = device, listener
        self._holder[:] = [device]
        device.add_listener(listener)

    def _let_go(self) -> Any:
        """Stop listening to the current device and stop it; returns it (None when there was none)."""
        device, self._device = self._device, None
        self._holder.clear()
        if device is not None:
            if self._listener is not None:
                device.remove_listener(self._listener)
            try:
                device.stop()
            except Exception:  # noqa: BLE001 - a broken device must not break the GUI
                _log.exception("stopping %s failed", self._what)
        self._listener = None
        self._reason, self._error = "", None
        return device

    def _refused(self, detail: str, exc: BaseException) -> None:
        """The factory refused the URL: show ``detail`` (naming the URL) as a fault."""
        self._reason, self._error = detail, exc

    @Slot(object, object)
    def _on_device_event(self, device: object, event: Any) -> None:  # pragma: no cover - abstract
        raise NotImplementedError

    # -------------------------------------------------------------- looks
    @property
    def reason(self) -> str:
        """The fault's detail (the core's one line naming the device, in the installed language), empty unless in fault."""
        if self._error is not None and self._reason == str(self._error):
            return error_text(self._error)  # the core's own line: its Note translated, addresses as they are
        return self._reason

    @property
    def fault_text(self) -> str:
        """The fault in the installed language: a heading from the error class, the core's detail under it."""
        return fault_text(self._error, self.reason, self._faults)

    def _paint(self, look: tuple[str, str, str], flash: bool, tip: str, state: object, extra: str = "") -> None:
        """Paint the indicator with ``look`` and its tooltip ``tip``; the status line says ``state`` (and ``extra``)."""
        show_look(self.indicator, look, self._what, flash)
        self.indicator.setToolTip(tip)
        url = getattr(self._device, "url", "")
        value = str(getattr(state, "value", state))
        if value == "fault":
            status = self.fault_text
        elif value == "disconnected":
            status = tr("Not connected")
        else:
            status = tr("{0} - {1}").format(url, state_name(state))
        self.status_label.setText(status + ("\n" + extra if extra else ""))

    @Slot()
    def shutdown(self) -> None:  # pragma: no cover - abstract
        raise NotImplementedError


def wrapping_label(parent: QWidget, name: str) -> QLabel:
    """A word-wrapped label that never sets the dock's width (an address without spaces is cut, not widening)."""
    label = QLabel(parent)
    label.setObjectName(name)
    label.setWordWrap(True)
    label.setSizePolicy(QSizePolicy.Policy.Ignored, QSizePolicy.Policy.Preferred)
    return label


def narrow_combo(combo: QComboBox) -> QComboBox:
    """Let ``combo`` be narrower than its longest item (the list still shows it whole)."""
    combo.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
    combo.setMinimumContentsLength(5)
    return combo


def _stop_held(holder: list[Any], *_: object) -> None:
    """Stop the device of a dock deleted without ``shutdown()``."""
    for device in holder:
        try:
            device.stop()
        except Exception:  # noqa: BLE001 - called during teardown
            pass
    holder.clear()
