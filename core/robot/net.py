"""Socket helpers shared by the drivers: connect with a timeout, one-line reasons."""

from __future__ import annotations

import errno
import socket

from core.note import Note, os_reason

from .base import RobotConnectError, ThreadedRobot

__all__ = ["connect_socket", "describe_socket_error", "probe_port"]


def describe_socket_error(exc: BaseException, port: int) -> str:
    """A short reason for a failed connect: refused, timed out, unknown host..."""
    if isinstance(exc, ConnectionRefusedError) or getattr(exc, "errno", None) == errno.ECONNREFUSED:
        return Note("connection refused on port {0}", port)
    if isinstance(exc, socket.timeout):
        return Note("no answer on port {0} (timed out; wrong address or firewall?)", port)
    if isinstance(exc, socket.gaierror):
        return Note("unknown host name")
    return Note("cannot connect to port {0} ({1})", port, os_reason(exc)) if isinstance(exc, OSError) else str(exc)


def connect_socket(robot: ThreadedRobot, host: str, port: int, timeout: float, hint: str = "") -> socket.socket:
    """A TCP socket connected to ``(host, port)`` with ``timeout`` set on it.

    Raises
    ------
    RobotConnectError
        Naming the controller, URL and why (``hint`` is appended, e.g. what to enable).
    """
    try:
        sock = socket.create_connection((host, port), timeout=timeout)
    except OSError as exc:
        reason = describe_socket_error(exc, port)
        raise robot.error(RobotConnectError, Note("{0} - {1}", reason, hint) if hint else reason) from None
    sock.settimeout(timeout)
    return sock


def probe_port(robot: ThreadedRobot, host: str, port: int, timeout: float, hint: str = "") -> None:
    """Check that ``(host, port)`` accepts a TCP connection within ``timeout``; see :func:`connect_socket`."""
    connect_socket(robot, host, port, timeout, hint).close()
