"""A simulated LaserBuzz board: beam physics, firmware behaviour and faults.

The board models a through-beam laser aligned with the axis of a hole: the beam
is received (``BEAM 1``) when the pin's distance from the hole axis is at most
``tolerance`` (0.05 mm by default). The received light (``LEVEL``) falls off
smoothly over the capture range (3 mm by default): 100 % on the axis, 93 % at
the switching point, 71 % at 0.5 mm, 20 % at 2 mm, 0 from 3 mm on, so a pin
jogged in 0.1 mm steps sees it change at every step (the model is in
:mod:`core.sensor.sim_physics`).

The pin can be jogged, which is what the GUI's training mode does. Each board
also speaks the line protocol of :mod:`core.sensor.protocol`; the pyserial URL
handler ``sim://`` (:mod:`core.sensor.urlhandler.protocol_sim`) connects a
serial port object to it, so the real driver talks to it unchanged.

The pieces: the physics in :mod:`core.sensor.sim_physics`, the board's program
in :mod:`core.sensor.sim_firmware`, the options and their URL syntax in
:mod:`core.sensor.sim_options`; this module is the board (its pin, its USB
link and cable) and the registry of boards by URL.

URL options (``sim://NAME?opt=value&...``; ``NAME`` is optional):

=========== ===============================================================
``beam``    ``1`` starts with the pin on the axis, ``0`` (default) 1 mm off
``tol``     tolerance in mm (default 0.05)
``capture`` capture range in mm: the offset from which no light arrives
            (default 3, > 0)
``pin``     start pin position ``x,y,z`` in mm (overrides ``beam``)
``hole``    a point of the hole axis ``x,y,z`` (default 0,0,0)
``axis``    hole axis direction ``x,y,z`` (default 0,0,1)
``fw``      firmware text sent in HELLO (default ``sim-1.0``)
``reset``   seconds between open and HELLO, like an Arduino reset (default 0)
``fault``   ``garbage`` (noise and overlong lines between valid ones),
            ``silent`` (greets, then never answers: the link goes stale),
            ``nohello`` (never says anything: wrong device or baud rate),
            ``noreset`` (no greeting on open, but answers ``VER?``)
``unplug``  seconds after open at which the board is unplugged (once)
``replug``  seconds it stays unplugged before it can be opened again
            (default 0.5)
=========== ===============================================================

Boards are kept in a registry keyed by URL (:func:`board_for_url`), so a
reconnecting driver finds the same board and the GUI can reach it to jog.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field

from core.note import Note

from .sim_firmware import STREAM_INTERVAL, SimFirmware
from .sim_options import FAULT_MODES, MAX_SIM_COORDINATE, SimOptions, Vec3
from .sim_physics import offset_from_axis, point_off_axis, received_light, unit_vector

__all__ = [
    "FAULT_MODES",
    "MAX_SIM_COORDINATE",
    "STREAM_INTERVAL",
    "SimOptions",
    "SimulatedBoard",
    "BoardUnpluggedError",
    "board_for_url",
    "forget_boards",
]


class BoardUnpluggedError(OSError):
    """The simulated board is unplugged (raised by its link methods)."""


class SimulatedBoard:
    """Simulated LaserBuzz board with simple through-beam physics.

    Physics (:meth:`jog`, :attr:`offset`, :attr:`beam_received`, :attr:`level`)
    can be used on its own. The link methods (:meth:`attach`, :meth:`detach`,
    :meth:`write`, :meth:`read`) are what the ``sim://`` serial port calls.
    All methods are thread-safe.

    Parameters
    ----------
    options : SimOptions, optional
        Start position, tolerance, firmware text and fault mode.
    clock : callable, optional
        Monotonic time source in seconds (injectable for tests).
    """

    def __init__(
        self,
        options: SimOptions | None = None,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self.options = options or SimOptions()
        self._clock = clock
        self._cond = threading.Condition()
        self.hole_point: Vec3 = self.options.hole
        self.hole_axis: Vec3 = unit_vector(self.options.axis)
        self.tolerance = float(self.options.tolerance)
        #: Capture range in mm: the offset from which no light arrives.
        self.capture = float(self.options.capture)
        if not self.capture > 0:
            raise ValueError(Note("capture range must be > 0 mm, got {0!r}", self.options.capture))
        if self.options.pin is not None:
            self._pin: Vec3 = self.options.pin
        elif self.options.beam:
            self._pin = self.hole_point
        else:
            self._pin = point_off_axis(self.hole_point, self.hole_axis, 1.0)
        self._fw = SimFirmware(self.options, clock, self._beam_now, self._level_now, self._cond.notify_all)
        self._attached = False
        self._unplug_due: float | None = None
        self._unplug_used = False
        self._unplugged_until: float | None = None
        self._last_beam = self._beam_now()

    # ------------------------------------------------------------------ physics
    @property
    def pin(self) -> Vec3:
        """Pin (TCP) position in mm."""
        with self._cond:
            return self._pin

    def _offset_locked(self) -> float:
        return offset_from_axis(self._pin, self.hole_point, self.hole_axis)

    @property
    def offset(self) -> float:
        """Distance of the pin from the hole axis in mm."""
        with self._cond:
            return self._offset_locked()

    def _beam_now(self) -> bool:
        return self._offset_locked() <= self.tolerance

    @property
    def beam_received(self) -> bool:
        """True if the beam reaches the receiver (pin aligned)."""
        with self._cond:
            return self._beam_now()

    def _level_now(self) -> int:
        return int(round(received_light(self._offset_locked(), self.tolerance, self.capture)))

    @property
    def level(self) -> int:
        """Received light in percent (0-100)."""
        with self._cond:
            return self._level_now()

    @property
    def buzzing(self) -> bool:
        """True while the board's buzzer sounds (enabled and beam received)."""
        with self._cond:
            return self._fw.buzzer_enabled and self._beam_now()

    def move_to(self, x: float, y: float, z: float) -> None:
        """Put the pin at ``(x, y, z)`` mm; sends ``EVT BEAM`` if the beam changes."""
        with self._cond:
            self._pin = (float(x), float(y), float(z))
            self._beam_changed_locked()

    def jog(self, dx: float = 0.0, dy: float = 0.0, dz: float = 0.0) -> None:
        """Move the pin by ``(dx, dy, dz)`` mm; sends ``EVT BEAM`` if the beam changes."""
        with self._cond:
            x, y, z = self._pin
            self._pin = (x + dx, y + dy, z + dz)
            self._beam_changed_locked()

    def _beam_changed_locked(self) -> None:
        beam = self._beam_now()
        if beam != self._last_beam:
            self._last_beam = beam
            if self._attached:
                self._fw.beam_changed(beam)

    # --------------------------------------------------------------- firmware
    @property
    def firmware(self) -> str:
        """Firmware text sent in HELLO."""
        return self._fw.name

    @property
    def buzzer_enabled(self) -> bool:
        """Buzzer setting of the firmware (``BUZ 1|0``; on after each reset)."""
        with self._cond:
            return self._fw.buzzer_enabled

    @buzzer_enabled.setter
    def buzzer_enabled(self, enabled: bool) -> None:
        with self._cond:
            self._fw.buzzer_enabled = bool(enabled)

    @property
    def streaming(self) -> bool:
        """True while the firmware streams ``LEVEL`` lines."""
        with self._cond:
            return self._fw.streaming

    @property
    def received_lines(self) -> list[str]:
        """Every line the host sent, in order."""
        return self._fw.received_lines

    def _service_locked(self, now: float) -> None:
        """Emit whatever is due at ``now`` (unplug, greeting, LEVEL)."""
        if self._unplug_due is not None and now >= self._unplug_due:
            self._unplug_due = None
            self._unplugged_until = now + self.options.replug_after
            self._attached = False
            self._fw.out.clear()
            self._cond.notify_all()
            return
        self._fw.service(now)

    def _next_due_locked(self) -> float | None:
        times = [t for t in (self._unplug_due, self._fw.next_due()) if t is not None]
        return min(times) if times else None

    # ------------------------------------------------------------------- link
    @property
    def unplugged(self) -> bool:
        """True while the simulated USB cable is out."""
        with self._cond:
            self._service_locked(self._clock())
            return self._unplugged_until is not None and self._clock() < self._unplugged_until

    def unplug(self, duration: float | None = None) -> None:
        """Pull the cable now, for ``duration`` s (default: the ``replug`` option)."""
        with self._cond:
            d = self.options.replug_after if duration is None else duration
            self._unplugged_until = self._clock() + d
            self._unplug_due = None
            self._attached = False
            self._fw.out.clear()
            self._cond.notify_all()

    def replug(self) -> None:
        """Put the cable back now (the next open succeeds)."""
        with self._cond:
            self._unplugged_until = None
            self._unplug_due = None

    def attach(self) -> None:
        """Open the link: resets the firmware like an Arduino on port open.

        Raises
        ------
        BoardUnpluggedError
            If the board is unplugged (errno 2, like a missing device node).
        """
        with self._cond:
            now = self._clock()
            if self._unplugged_until is not None and now < self._unplugged_until:
                raise BoardUnpluggedError(2, "No such file or directory")
            self._unplugged_until = None
            self._attached = True
            self._fw.reset(now)
            self._last_beam = self._beam_now()
            if self.options.unplug_after is not None and not self._unplug_used:
                self._unplug_used = True
                self._unplug_due = now + self.options.unplug_after

    def detach(self) -> None:
        """Close the link."""
        with self._cond:
            self._attached = False
            self._fw.halt()
            self._cond.notify_all()

    def _check_attached_locked(self) -> None:
        if not self._attached:
            raise BoardUnpluggedError(5, "Input/output error")

    def write(self, data: bytes) -> int:
        """Host to board bytes.

        Raises
        ------
        BoardUnpluggedError
            If the link is not attached (unplugged).
        """
        with self._cond:
            self._service_locked(self._clock())
            self._check_attached_locked()
            self._fw.receive(bytes(data))
            return len(data)

    def in_waiting(self) -> int:
        """Number of board-to-host bytes ready to read."""
        with self._cond:
            self._service_locked(self._clock())
            self._check_attached_locked()
            return len(self._fw.out)

    def read(self, size: int, timeout: float | None) -> bytes:
        """Board to host bytes, waiting up to ``timeout`` s for at least one.

        Raises
        ------
        BoardUnpluggedError
            If the board is (or gets) unplugged.
        """
        deadline = None if timeout is None else self._clock() + timeout
        with self._cond:
            while True:
                now = self._clock()
                self._service_locked(now)
                self._check_attached_locked()
                if self._fw.out:
                    data = bytes(self._fw.out[:size])
                    del self._fw.out[:size]
                    return data
                if deadline is not None and now >= deadline:
                    return b""
                waits = [t - now for t in (deadline, self._next_due_locked()) if t is not None]
                self._cond.wait(max(0.0, min(waits)) if waits else None)

    def cancel(self) -> None:
        """Wake up a blocked :meth:`read`."""
        with self._cond:
            self._cond.notify_all()


@dataclass
class _Registry:
    boards: dict[str, SimulatedBoard] = field(default_factory=dict)
    lock: threading.Lock = field(default_factory=threading.Lock)


_REGISTRY = _Registry()


def board_for_url(url: str) -> SimulatedBoard:
    """The simulated board behind ``url``, created on first use.

    The same URL always gives the same board, so a driver that reconnects finds
    it again and the GUI can jog the board the driver talks to.

    Raises
    ------
    ValueError
        If the URL or one of its options is invalid.
    """
    with _REGISTRY.lock:
        board = _REGISTRY.boards.get(url)
        if board is None:
            board = SimulatedBoard(SimOptions.from_url(url))
            _REGISTRY.boards[url] = board
        return board


def forget_boards() -> None:
    """Drop all registered boards (tests use it for isolation)."""
    with _REGISTRY.lock:
        _REGISTRY.boards.clear()
