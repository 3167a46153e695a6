"""The LaserBuzz serial driver, :class:`SerialAlignmentSensor`.

It satisfies :class:`~core.sensor.interface.AlignmentSensor`, the
:class:`typing.Protocol` the GUI depends on. The connection itself (port,
line dialogue, heartbeat, reconnects) is :class:`~core.sensor.link.BoardLink`;
the state it reports is kept by :class:`~core.sensor.events.SensorStatus`.
The names of :mod:`core.sensor.errors`, :mod:`core.sensor.events` and
:mod:`core.sensor.interface` are importable from here too.

The driver runs one background thread per sensor. Its life cycle::

    disconnected -> connecting -> ready <-> stale -> fault -> (retry) -> ready
                                    \\_______________/^

* ``connecting``: the port is open (a failed open goes straight to ``fault``),
  waiting up to ``hello_timeout`` for ``HELLO``
  (an Arduino resets when the port opens). Half-way it asks ``VER?`` once, for
  boards that do not reset on open.
* ``ready``: greeted; the driver sends its buzzer and stream settings and
  ``BEAM?``, then follows ``EVT BEAM`` / ``LEVEL`` lines and sends ``PING``
  whenever the line has been quiet for ``ping_interval``.
* ``stale``: nothing received for ``stale_after``; back to ``ready`` on the
  next line, to ``fault`` after ``dead_after``.
* ``fault``: the reason names the port, e.g. ``"COM3: no HELLO within 3 s -
  wrong device or baud rate?"``; the port is closed and reopened every
  ``reconnect_interval`` while the state stays ``fault`` (a new event is sent
  only when the reason changes).

Listeners registered with ``add_listener`` are called **from the driver
thread** with a :class:`SensorEvent`; a GUI must marshal them to its own thread.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import Any
from urllib.parse import urlsplit

import serial

from core.note import Note

from .errors import (
    DeviceLostError,
    DeviceSilentError,
    HelloTimeoutError,
    PortOpenError,
    SensorError,
    WrongDeviceError,
    describe_open_error,
    port_name,
    silence_message,
)
from .events import LinkStats, Listener, SensorEvent, SensorState, SensorStatus
from .interface import AlignmentSensor
from .link import BoardLink, LinkTimings
from .protocol import BAUDRATE, HostCommand
from .simulator import SimulatedBoard, board_for_url

__all__ = [
    "SensorState",
    "SensorEvent",
    "LinkStats",
    "LinkTimings",
    "AlignmentSensor",
    "SerialAlignmentSensor",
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


class SerialAlignmentSensor:
    """LaserBuzz driver over any pyserial URL, with heartbeat and reconnect.

    Parameters
    ----------
    url : str
        ``/dev/ttyUSB0``, ``COM3``, ``hwgrep://VID:PID``, ``socket://host:port``,
        ``sim://...`` or anything ``serial.serial_for_url`` accepts.
    baudrate : int
        115200 for the LaserBuzz board.
    hello_timeout : float
        Seconds to wait for ``HELLO`` after opening (3 s; an Arduino resets).
    ping_interval : float
        Send ``PING`` after this many quiet seconds.
    stale_after : float
        Quiet seconds after which the state becomes ``stale``.
    dead_after : float
        Quiet seconds after which the link is declared faulty and reopened.
    reconnect_interval : float
        Seconds between reopen attempts after a fault.
    poll_interval : float
        Read timeout of the worker loop (latency of commands and timers).
    buzzer : bool
        Initial buzzer setting sent after each greeting.
    stream : bool
        Ask the board to stream ``LEVEL`` lines.
    serial_factory : callable
        ``factory(url, **kwargs)`` returning an open pyserial-like port
        (``read``, ``write``, ``in_waiting``, ``close``); default
        ``serial.serial_for_url``. Tests inject scripted ports here.
    """

    def __init__(
        self,
        url: str,
        *,
        baudrate: int = BAUDRATE,
        hello_timeout: float = 3.0,
        ping_interval: float = 0.5,
        stale_after: float = 1.5,
        dead_after: float = 5.0,
        reconnect_interval: float = 2.0,
        poll_interval: float = 0.02,
        buzzer: bool = True,
        stream: bool = True,
        serial_factory: Callable[..., Any] | None = None,
    ) -> None:
        if not url or not url.strip():
            raise ValueError(Note("sensor URL must not be empty"))
        timings = LinkTimings(hello_timeout, ping_interval, stale_after, dead_after, reconnect_interval, poll_interval)
        self._url = url.strip()
        self._port_name = port_name(self._url)
        self._status = SensorStatus()
        self._link = BoardLink(self._url, self._port_name, baudrate=baudrate, timings=timings, status=self._status,
                               serial_factory=serial_factory or serial.serial_for_url, buzzer=buzzer, stream=stream)
        self._thread: threading.Thread | None = None
        #: Line traffic counters (lines, garbage, overlong, unknown, device errors, reconnects).
        self.stats: LinkStats = self._link.stats

    def __repr__(self) -> str:
        return f"SerialAlignmentSensor({self._url!r}, state={self._status.state.value})"

    # ---------------------------------------------------------- properties
    @property
    def url(self) -> str:
        """Port name or URL."""
        return self._url

    @property
    def baudrate(self) -> int:
        """Serial speed."""
        return self._link.baudrate

    @property
    def timings(self) -> LinkTimings:
        """The timers given to the constructor (``hello_timeout`` ... ``poll_interval``)."""
        return self._link.timings

    @property
    def hello_timeout(self) -> float:
        """``hello_timeout`` of :attr:`timings`, in seconds."""
        return self._link.timings.hello_timeout

    @property
    def ping_interval(self) -> float:
        """``ping_interval`` of :attr:`timings`, in seconds."""
        return self._link.timings.ping_interval

    @property
    def stale_after(self) -> float:
        """``stale_after`` of :attr:`timings`, in seconds."""
        return self._link.timings.stale_after

    @property
    def dead_after(self) -> float:
        """``dead_after`` of :attr:`timings`, in seconds."""
        return self._link.timings.dead_after

    @property
    def reconnect_interval(self) -> float:
        """``reconnect_interval`` of :attr:`timings`, in seconds."""
        return self._link.timings.reconnect_interval

    @property
    def poll_interval(self) -> float:
        """``poll_interval`` of :attr:`timings`, in seconds."""
        return self._link.timings.poll_interval

    @property
    def state(self) -> SensorState:
        """Current state."""
        return self._status.state

    @property
    def beam(self) -> bool | None:
        """Last beam report, None when unknown."""
        return self._status.beam

    @property
    def aligned(self) -> bool:
        """True when ready and the beam is received."""
        return self._status.aligned

    @property
    def level(self) -> int | None:
        """Last received light in percent, None when unknown."""
        return self._status.level

    @property
    def reason(self) -> str:
        """Fault reason (with the port name), empty unless in ``fault``."""
        return self._status.reason

    @property
    def error(self) -> SensorError | None:
        """Exception behind the current fault."""
        return self._status.error

    @property
    def firmware(self) -> str:
        """Firmware text from the last HELLO."""
        return self._status.firmware

    @property
    def buzzer(self) -> bool:
        """Buzzer setting (sent to the board after each greeting)."""
        return self._link.buzzer

    @property
    def simulated_board(self) -> SimulatedBoard | None:
        """The simulated board for ``sim://`` URLs, else None."""
        if urlsplit(self._url).scheme.lower() != "sim":
            return None
        return board_for_url(self._url)

    @property
    def partial_line(self) -> bytes:
        """Bytes of an incomplete line received so far (diagnostics)."""
        return self._link.buffer.pending

    @property
    def running(self) -> bool:
        """True while the background thread runs."""
        return self._thread is not None and self._thread.is_alive()

    # ------------------------------------------------------------- control
    def add_listener(self, listener: Listener) -> None:
        """Call ``listener(event)`` (from the driver thread) on every change."""
        self._status.add_listener(listener)

    def remove_listener(self, listener: Listener) -> None:
        """Stop calling ``listener``; unknown listeners are ignored."""
        self._status.remove_listener(listener)

    def start(self) -> None:
        """Start the background thread (no-op if running)."""
        if self.running:
            return
        self._link.stop_requested.clear()
        self._thread = threading.Thread(
            target=self._link.run, name=f"LaserBuzz {self._port_name}", daemon=True
        )
        self._thread.start()

    def stop(self, timeout: float = 2.0) -> None:
        """Close the port and end the thread; the state becomes ``disconnected``."""
        self._link.request_stop()
        thread = self._thread
        if thread is not None and thread is not threading.current_thread():
            thread.join(timeout)
        self._thread = None

    def set_buzzer(self, enabled: bool) -> None:
        """Enable or mute the buzzer (sent now if ready, and after each greeting)."""
        self._link.buzzer = bool(enabled)
        self._link.send(HostCommand("BUZ", self._link.buzzer))

    def set_streaming(self, enabled: bool) -> None:
        """Ask the board to stream ``LEVEL`` lines, or stop."""
        self._link.stream = bool(enabled)
        self._link.send(HostCommand("STREAM", self._link.stream))

    def request_beam(self) -> None:
        """Ask the board for the beam state (``BEAM?``)."""
        self._link.send(HostCommand("BEAM?"))

    def wait_for(self, predicate: Callable[[SerialAlignmentSensor], bool], timeout: float) -> bool:
        """Block until ``predicate(self)`` is true or ``timeout`` s pass.

        Returns
        -------
        bool
            The last value of the predicate.
        """
        return self._status.wait_until(lambda: predicate(self), timeout)
