"""The serial link to a LaserBuzz board: what the driver's background thread does.

:class:`BoardLink` opens the port, waits for ``HELLO`` (asking ``VER?`` once
half-way, for boards that do not reset on open), sends the buzzer and stream
settings and ``BEAM?``, then follows ``EVT BEAM`` / ``LEVEL`` lines, pings a
quiet line and declares it stale, then dead. Any :class:`SensorError` ends the
connection: :meth:`BoardLink.run` reports it as a ``fault`` and reopens the
port every ``reconnect_interval``. Everything it learns goes to a
:class:`~core.sensor.events.SensorStatus`.
"""

from __future__ import annotations

import logging
import queue
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, fields
from typing import Any

import serial

from core.note import Note, note_of

from .errors import (
    DeviceLostError,
    DeviceSilentError,
    HelloTimeoutError,
    SensorError,
    WrongDeviceError,
    describe_open_error,
    silence_message,
)
from .events import LinkStats, SensorState, SensorStatus
from .protocol import (
    PROTOCOL_VERSION,
    Beam,
    Err,
    Hello,
    HostCommand,
    Level,
    LineBuffer,
    ProtocolError,
    encode_line,
    format_host_command,
    parse_board_line,
)

__all__ = ["BoardLink", "LinkTimings"]

_log = logging.getLogger(__name__)

#: Bytes of unparsable input kept for the "no valid line" message.
SILENCE_TAIL = 32


def check_timers(timings: Any) -> None:
    """Refuse timer settings (a dataclass of seconds) that are not > 0, or ``dead_after`` < ``stale_after``.

    Shared with the robot connections' timers (:mod:`core.robot.link`), which have the same two rules.

    Raises
    ------
    ValueError
        Naming the setting.
    """
    for f in fields(timings):
        value = getattr(timings, f.name)
        if not value > 0:
            raise ValueError(Note("{0} must be > 0, got {1!r}", f.name, value))
    if timings.dead_after < timings.stale_after:
        raise ValueError(Note("dead_after ({0}) must be >= stale_after ({1})", timings.dead_after, timings.stale_after))


@dataclass(frozen=True)
class LinkTimings:
    """The link's timers in seconds (see :class:`~core.sensor.driver.SerialAlignmentSensor`).

    Raises
    ------
    ValueError
        If a value is not > 0, or ``dead_after`` < ``stale_after``, naming it.
    """

    hello_timeout: float = 3.0
    ping_interval: float = 0.5
    stale_after: float = 1.5
    dead_after: float = 5.0
    reconnect_interval: float = 2.0
    poll_interval: float = 0.02

    def __post_init__(self) -> None:
        check_timers(self)


class BoardLink:
    """Connection to one board, reopened after every fault.

    Parameters
    ----------
    url : str
        What ``serial_factory`` opens.
    port_name : str
        Name put at the start of every message.
    baudrate : int
        Serial speed.
    timings : LinkTimings
        Timers.
    status : SensorStatus
        Receives state, beam, level and device errors.
    serial_factory : callable
        ``factory(url, **kwargs)`` returning an open pyserial-like port.
    buzzer, stream : bool
        Settings sent after each greeting.
    """

    def __init__(self, url: str, port_name: str, *, baudrate: int, timings: LinkTimings, status: SensorStatus,
                 serial_factory: Callable[..., Any], buzzer: bool, stream: bool) -> None:
        self.url = url
        self.port_name = port_name
        self.baudrate = baudrate
        self.timings = timings
        self.buzzer = buzzer
        self.stream = stream
        self.stats = LinkStats()
        self.buffer = LineBuffer()
        #: Set to end :meth:`run`; cleared by the owner before it starts a thread.
        self.stop_requested = threading.Event()
        self._status = status
        self._serial_factory = serial_factory
        self._commands: queue.Queue[HostCommand] = queue.Queue()
        self._port: Any = None

    # ------------------------------------------------------------- control
    def send(self, cmd: HostCommand) -> None:
        """Queue ``cmd`` for the board (sent while greeted; dropped when a new connection starts)."""
        self._commands.put(cmd)

    def request_stop(self) -> None:
        """Ask :meth:`run` to end, waking a blocked read."""
        self.stop_requested.set()
        port = self._port
        if port is not None and hasattr(port, "cancel_read"):
            try:
                port.cancel_read()
            except Exception:  # noqa: BLE001 - best effort wake-up
                pass

    def run(self) -> None:
        """Connect, serve, and reconnect after faults until stopped; ends ``disconnected``."""
        stop = self.stop_requested
        try:
            while not stop.is_set():
                try:
                    self._session()
                except SensorError as exc:
                    if not stop.is_set():
                        self._status.set_state(SensorState.FAULT, exc)
                except Exception as exc:  # noqa: BLE001 - never die silently
                    _log.exception("alignment sensor %s: unexpected error", self.port_name)
                    self._status.set_state(
                        SensorState.FAULT, SensorError(self.port_name, Note("internal error: {0}", note_of(exc)))
                    )
                if stop.wait(self.timings.reconnect_interval):
                    break
                self.stats.reconnects += 1
        finally:
            self._close_port()
            self._status.set_state(SensorState.DISCONNECTED)

    # ---------------------------------------------------------------- port
    def _open(self) -> Any:
        try:
            port = self._serial_factory(
                self.url,
                baudrate=self.baudrate,
                timeout=self.timings.poll_interval,
                write_timeout=1.0,
                exclusive=True,
            )
        except (serial.SerialException, OSError, ValueError) as exc:
            raise describe_open_error(self.port_name, exc) from exc
        return port

    def _close_port(self) -> None:
        port, self._port = self._port, None
        if port is not None:
            try:
                port.close()
            except Exception:  # noqa: BLE001 - closing a lost port may fail
                pass

    def _write(self, cmd: HostCommand) -> None:
        data = encode_line(format_host_command(cmd))
        try:
            self._port.write(data)
        except (serial.SerialException, OSError) as exc:
            raise DeviceLostError(self.port_name, Note("device lost (unplugged?)")) from exc

    def _read(self) -> bytes:
        port = self._port
        try:
            waiting = port.in_waiting
            data = port.read(waiting if waiting > 0 else 1)
        except (serial.SerialException, OSError) as exc:
            if self.stop_requested.is_set():
                return b""
            raise DeviceLostError(self.port_name, Note("device lost (unplugged?)")) from exc
        return bytes(data or b"")

    # ------------------------------------------------------------ dialogue
    def _greeted(self, hello: Hello) -> None:
        if hello.version != PROTOCOL_VERSION:
            raise WrongDeviceError(
                self.port_name,
                Note("unsupported LaserBuzz protocol version {0} (this program speaks {1})", hello.version, PROTOCOL_VERSION),
            )
        # keep the last beam report: a firmware reset does not move the pin;
        # the BEAM? below corrects it if it changed
        self._status.set_firmware(hello.firmware)
        # settings first, then the beam query, so the reply order is fixed
        self._write(HostCommand("BUZ", self.buzzer))
        if self.stream:
            self._write(HostCommand("STREAM", True))
        self._write(HostCommand("BEAM?"))
        self._status.set_state(SensorState.READY)

    def _handle_line(self, line: str, greeted: bool) -> bool:
        """Process one line; return whether the board has greeted."""
        try:
            msg = parse_board_line(line)
        except ProtocolError:
            self.stats.unknown += 1
            _log.debug("%s: ignoring %r", self.port_name, line)
            return greeted
        if isinstance(msg, Hello):
            self._greeted(msg)
            return True
        if not greeted:
            return False
        if isinstance(msg, Beam):
            self._status.set_beam(msg.received)
        elif isinstance(msg, Level):
            self._status.set_level(msg.percent)
        elif isinstance(msg, Err):
            self.stats.device_errors += 1
            self._status.device_error(f"{self.port_name}: ERR {msg.code} {msg.text}")
        return True

    def _session(self) -> None:
        """One connection: open, greet, serve until a fault or stop."""
        self._port = self._open()
        if self._status.state is not SensorState.FAULT:
            self._status.set_state(SensorState.CONNECTING)
        try:
            self._serve()
        finally:
            self._close_port()

    def _serve(self) -> None:
        t = self.timings
        status = self._status
        self.buffer.clear()
        while not self._commands.empty():
            self._commands.get_nowait()
        opened = time.monotonic()
        last_rx = opened
        last_ping = opened
        greeted = False
        probed = False
        garbage0, overlong0 = self.buffer.garbage, self.buffer.overlong
        unanswered = bytearray()  # bytes since the last valid line (the tail of them), for the silence message
        unanswered_count = 0
        while not self.stop_requested.is_set():
            data = self._read()
            now = time.monotonic()
            lines = self.buffer.feed(data) if data else []
            if lines:
                unanswered.clear()
                unanswered_count = 0
            elif data:
                unanswered_count += len(data)
                unanswered += data
                del unanswered[:-SILENCE_TAIL]
            self.stats.garbage += self.buffer.garbage - garbage0
            self.stats.overlong += self.buffer.overlong - overlong0
            garbage0, overlong0 = self.buffer.garbage, self.buffer.overlong
            for line in lines:
                self.stats.lines += 1
                last_rx = now
                greeted = self._handle_line(line, greeted)
            if self.stop_requested.is_set():
                return
            if not greeted:
                if not probed and now - opened >= t.hello_timeout / 2:
                    probed = True
                    self._write(HostCommand("VER?"))
                if now - opened >= t.hello_timeout:
                    raise HelloTimeoutError(
                        self.port_name,
                        Note("no HELLO within {0:g} s - wrong device or baud rate?", t.hello_timeout),
                    )
                continue
            if lines and status.state is SensorState.STALE:
                status.set_state(SensorState.READY)
            while not self._commands.empty():
                self._write(self._commands.get_nowait())
            quiet = now - last_rx
            if quiet >= t.dead_after:
                raise DeviceSilentError(self.port_name, silence_message(t.dead_after, unanswered_count, bytes(unanswered)))
            if quiet >= t.stale_after and status.state is SensorState.READY:
                status.set_state(SensorState.STALE)
            if quiet >= t.ping_interval and now - last_ping >= t.ping_interval:
                last_ping = now
                self._write(HostCommand("PING"))
