"""What the device docks (laser sensor, robot controller) say, in the installed language.

The core reports a device problem as an exception class (the structured part:
*what* went wrong) carrying a one-line detail that names the port or the
controller and its address (``KUKA kuka://10.0.0.5: connection refused on
port 7000``).  The docks translate the class into a heading here and show the
detail under it: its wording is the core's :class:`~core.note.Note`, translated
(:func:`calib_gui.core_text.error_text`), while addresses, ports and the
controller's own words (quoted in it as values) stay as they are, as an
operator or a service engineer must see them.
Connection states (:class:`core.robot.RobotState`, :class:`core.sensor.SensorState`)
are translated by their value.
"""
from __future__ import annotations

from core.robot import (
    BadRobotURLError,
    MalformedAnswerError,
    MissingExtraError,
    RobotConnectError,
    RobotError,
    RobotLostError,
    RobotSilentError,
    RobotTimeoutError,
)
from core.sensor import (
    DeviceLostError,
    DeviceSilentError,
    HelloTimeoutError,
    PortOpenError,
    SensorError,
    WrongDeviceError,
)

from ..tr import QT_TR_NOOP, tr

__all__ = ["ROBOT_FAULTS", "SENSOR_FAULTS", "STATE_NAMES", "fault_heading", "fault_text", "state_name"]

#: Robot error class -> heading (the most specific class in the error's MRO wins).
ROBOT_FAULTS: dict[type[BaseException], str] = {
    BadRobotURLError: QT_TR_NOOP("Invalid robot address"),
    MissingExtraError: QT_TR_NOOP("The controller's client library is not installed"),
    RobotConnectError: QT_TR_NOOP("Cannot reach the controller"),
    RobotLostError: QT_TR_NOOP("Connection to the controller lost"),
    RobotSilentError: QT_TR_NOOP("The controller stopped answering"),
    RobotTimeoutError: QT_TR_NOOP("No fresh reading from the controller"),
    MalformedAnswerError: QT_TR_NOOP("The controller's answer cannot be understood"),
    RobotError: QT_TR_NOOP("Robot controller fault"),
    Exception: QT_TR_NOOP("Robot controller fault"),
}
#: Sensor error class -> heading; a ValueError is the factory refusing the port or URL.
SENSOR_FAULTS: dict[type[BaseException], str] = {
    PortOpenError: QT_TR_NOOP("Cannot open the port"),
    HelloTimeoutError: QT_TR_NOOP("No greeting from the board"),
    WrongDeviceError: QT_TR_NOOP("Not a supported LaserBuzz board"),
    DeviceLostError: QT_TR_NOOP("Sensor lost"),
    DeviceSilentError: QT_TR_NOOP("The sensor stopped answering"),
    SensorError: QT_TR_NOOP("Sensor fault"),
    ValueError: QT_TR_NOOP("Invalid port or URL"),
    Exception: QT_TR_NOOP("Sensor fault"),
}
#: State value (robot and sensor) -> its word in the status line.
STATE_NAMES: dict[str, str] = {
    "disconnected": QT_TR_NOOP("disconnected"),
    "connecting": QT_TR_NOOP("connecting"),
    "connected": QT_TR_NOOP("connected"),
    "ready": QT_TR_NOOP("ready"),
    "stale": QT_TR_NOOP("no fresh data"),
    "fault": QT_TR_NOOP("fault"),
}


def state_name(state: object) -> str:
    """The translated word of a connection state (its ``value``, or ``str(state)``)."""
    value = str(getattr(state, "value", state))
    return tr(STATE_NAMES[value]) if value in STATE_NAMES else value


def fault_heading(error: BaseException | None, table: dict[type[BaseException], str]) -> str:
    """The translated heading of ``error`` by its class (the table's ``Exception`` entry when None)."""
    for cls in type(error).__mro__ if error is not None else (Exception,):
        if cls in table:
            return tr(table[cls])
    return tr(table[Exception])


def fault_text(error: BaseException | None, detail: str, table: dict[type[BaseException], str]) -> str:
    """Heading and the core's detail line under it (the detail as it is; empty detail: the heading alone)."""
    heading = fault_heading(error, table)
    return f"{heading}\n{detail}" if detail else heading
