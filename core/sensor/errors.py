"""Errors of the alignment sensor: each message starts with the port name.

:func:`describe_open_error` turns what pyserial raises on open into a
:class:`PortOpenError` with a reason an operator can act on;
:func:`silence_message` says why a board that stopped talking counts as dead.
"""

from __future__ import annotations

import errno as _errno
import sys

from core.note import Note

__all__ = [
    "SensorError",
    "PortOpenError",
    "HelloTimeoutError",
    "WrongDeviceError",
    "DeviceLostError",
    "DeviceSilentError",
    "describe_open_error",
    "port_name",
    "silence_message",
]


def silence_message(seconds: float, received: int, tail: bytes) -> str:
    """Why the board counts as dead: nothing at all, or bytes that were no valid line (shown)."""
    if received == 0:
        return Note("no reply for {0:g} s (board hung?)", seconds)
    return Note("no valid line for {0:g} s: received {1} bytes that are not the LaserBuzz protocol, ending {2!r} "
                "(wrong baud rate or another device?)", seconds, received, tail)


class SensorError(ConnectionError):
    """A sensor problem; the message starts with the port name.

    Attributes
    ----------
    port : str
        Port name or URL.
    """

    def __init__(self, port: str, reason: str) -> None:
        super().__init__(f"{port}: {reason}")
        self.port = port
        self.reason = reason


class PortOpenError(SensorError):
    """The port could not be opened (missing, no permission, busy...).

    Attributes
    ----------
    errno : int or None
        The OS error number when known.
    """

    def __init__(self, port: str, reason: str, errno: int | None = None) -> None:
        super().__init__(port, reason)
        self.errno = errno


class HelloTimeoutError(SensorError, TimeoutError):
    """The port opened but no LaserBuzz greeting arrived."""


class WrongDeviceError(SensorError):
    """The device greeted with an unsupported protocol version."""


class DeviceLostError(SensorError):
    """Reading or writing failed after the port was open (unplugged)."""


class DeviceSilentError(SensorError, TimeoutError):
    """The board stopped answering for ``dead_after`` seconds."""


def port_name(url: str) -> str:
    """Name of a port for messages: the device path, ``COM3``, or the URL."""
    return url


def describe_open_error(port: str, exc: BaseException, platform: str | None = None) -> PortOpenError:
    """Turn an exception raised while opening ``port`` into a :class:`PortOpenError`.

    Parameters
    ----------
    port : str
        Port name or URL, put at the start of the message.
    exc : BaseException
        Usually a ``serial.SerialException`` (which carries ``errno`` on POSIX;
        on Windows only its text tells ``FileNotFoundError``/``PermissionError``).
    platform : str, optional
        ``sys.platform`` value; on ``win32`` "access denied" means another
        program holds the port.

    Returns
    -------
    PortOpenError
        With messages such as ``"<port>: no such port"``,
        ``"<port>: permission denied (add yourself to the dialout group)"``,
        ``"<port>: port busy (another program has it open?)"``.
    """
    platform = sys.platform if platform is None else platform
    code = getattr(exc, "errno", None)
    text = str(exc)
    if code is None:
        if "FileNotFoundError" in text or "No such file" in text:
            code = _errno.ENOENT
        elif "PermissionError" in text or "Access is denied" in text:
            code = _errno.EACCES
    if code == _errno.ENOENT or code == _errno.ENODEV or code == _errno.ENXIO:
        return PortOpenError(port, Note("no such port"), code)
    if code == _errno.EACCES or code == _errno.EPERM:
        if platform == "win32":
            return PortOpenError(port, Note("port busy (another program has it open?)"), code)
        return PortOpenError(port, Note("permission denied (add yourself to the dialout group)"), code)
    if code in (_errno.EBUSY, _errno.EAGAIN, _errno.EWOULDBLOCK) or "exclusively lock" in text:
        return PortOpenError(port, Note("port busy (another program has it open?)"), code)
    detail = text
    lowered = detail.lower()
    prefix = f"could not open port {port}: ".lower()
    if lowered.startswith(prefix):
        detail = detail[len(prefix):]
    for e in (exc, exc.__cause__ or exc.__context__):  # the simulator's own reason (pyserial wraps it in its words)
        args = getattr(e, "args", ())
        if len(args) == 1 and isinstance(args[0], Note) and args[0] == detail:
            detail = args[0]  # a Note stays one: translated where it is shown
    return PortOpenError(port, Note("cannot open ({0})", detail), code)

