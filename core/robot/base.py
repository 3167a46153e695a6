"""Robot-controller connections: the interface, the errors and a threaded base class.

:class:`RobotConnection` is the :class:`typing.Protocol` the GUI and the CLI
depend on; :class:`ThreadedRobot` is the base of every driver (UR, ABB, KUKA,
the simulated cell). Like :class:`core.sensor.SerialAlignmentSensor` it runs one
background thread per connection. Its life cycle::

    disconnected -> connecting -> connected <-> stale -> fault -> (retry) -> connected

* ``connecting``: the driver opens its client (every network call has an I/O
  timeout); a failed open goes straight to ``fault``.
* ``connected``: the driver polls the controller every ``poll_interval`` and
  keeps the newest :class:`RobotReading`.
* ``stale``: no fresh reading for ``stale_after`` seconds (the controller went
  silent); back to ``connected`` on the next reading, to ``fault`` after
  ``dead_after``.
* ``fault``: the reason names the controller and its address, e.g.
  ``"KUKA kuka://10.0.0.5:7000: connection refused (is KUKAVARPROXY running?)"``;
  the client is closed and reopened every ``reconnect_interval``.

:meth:`ThreadedRobot.read` never hangs: it waits at most ``timeout`` seconds for
a reading taken after the call began, and raises :class:`RobotTimeoutError` (or
the current fault) otherwise.

Listeners registered with ``add_listener`` are called **from the driver
thread** with a :class:`RobotEvent`; a GUI must marshal them to its own thread.
"""

from __future__ import annotations

import logging
import threading
import time
from typing import TYPE_CHECKING, ClassVar

import numpy as np
from numpy.typing import NDArray

from core.note import Note, note_of

from .errors import (
    BadRobotURLError,
    MalformedAnswerError,
    MissingExtraError,
    RobotConnectError,
    RobotError,
    RobotLostError,
    RobotSilentError,
    RobotTimeoutError,
    require_extra,
)
from .link import LinkTimings, ListenerList
from .values import Listener, RobotConnection, RobotEvent, RobotReading, RobotState

if TYPE_CHECKING:  # typing.Self is Python 3.11+
    from typing_extensions import Self

__all__ = [
    "BadRobotURLError",
    "LinkTimings",
    "MalformedAnswerError",
    "MissingExtraError",
    "RobotConnectError",
    "RobotConnection",
    "RobotError",
    "RobotEvent",
    "RobotLostError",
    "RobotReading",
    "RobotSilentError",
    "RobotState",
    "RobotTimeoutError",
    "ThreadedRobot",
    "require_extra",
]

_log = logging.getLogger(__name__)

# ---------------------------------------------------------------------- driver
class ThreadedRobot:
    """Base of the drivers: background polling, heartbeat, stale/fault, reconnect.

    Subclasses set :attr:`CONTROLLER` and implement :meth:`_open` (connect the
    client, raising :class:`RobotError`), :meth:`_poll` (one reading, or None
    when the controller sent nothing new, raising :class:`RobotError`) and
    :meth:`_close`. Every blocking call inside them must have a timeout
    (``io_timeout``), so the worker thread never hangs for long either.

    Parameters
    ----------
    url : str
        Connection URL (used in every message).
    poll_interval, stale_after, dead_after, reconnect_interval, io_timeout : float
        The timers in seconds, described and checked by :class:`LinkTimings`
        (a bad one raises :class:`BadRobotURLError`).
    """

    CONTROLLER: ClassVar[str] = "robot"

    def __init__(
        self,
        url: str,
        *,
        poll_interval: float = 0.05,
        stale_after: float = 1.0,
        dead_after: float = 3.0,
        reconnect_interval: float = 1.0,
        io_timeout: float = 0.5,
    ) -> None:
        if not url or not url.strip():
            raise BadRobotURLError("<empty>", Note("robot URL must not be empty"), self.CONTROLLER)
        self._url = url.strip()
        try:
            timings = LinkTimings(poll_interval, stale_after, dead_after, reconnect_interval, io_timeout)
        except ValueError as exc:
            raise BadRobotURLError(self._url, note_of(exc), self.CONTROLLER) from None
        self.poll_interval = timings.poll_interval
        self.stale_after = timings.stale_after
        self.dead_after = timings.dead_after
        self.reconnect_interval = timings.reconnect_interval
        self.io_timeout = timings.io_timeout
        self._cond = threading.Condition()
        self._listeners = ListenerList(self._url)
        self._state = RobotState.DISCONNECTED
        self._reason = ""
        self._error: RobotError | None = None
        self._latest: RobotReading | None = None
        self._seq = 0
        self._stop_event = threading.Event()
        self._thread: threading.Thread | None = None
        self.reconnects = 0

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self._url!r}, state={self._state.value})"

    # ---------------------------------------------------------- to implement
    def _open(self) -> None:
        """Connect the client; raise :class:`RobotError` on failure."""
        raise NotImplementedError

    def _poll(self) -> RobotReading | None:
        """Read once; None when the controller has nothing new; raise :class:`RobotError`."""
        raise NotImplementedError

    def _close(self) -> None:
        """Release the client (must not raise)."""

    # ---------------------------------------------------------- helpers
    def error(self, cls: type[RobotError], reason: str) -> RobotError:
        """An error of class ``cls`` naming this controller and URL."""
        return cls(self._url, reason, self.CONTROLLER)

    def reading(self, transform: NDArray[np.float64], external_axes: dict[str, float | None] | None = None,
                **kw: object) -> RobotReading:
        """A :class:`RobotReading` of this connection."""
        return RobotReading(np.asarray(transform, dtype=np.float64), dict(external_axes or {}),
                            self.CONTROLLER, self._url, **kw)  # type: ignore[arg-type]

    # ---------------------------------------------------------- properties
    @property
    def url(self) -> str:
        """Connection URL."""
        return self._url

    @property
    def controller(self) -> str:
        """Controller kind."""
        return self.CONTROLLER

    @property
    def state(self) -> RobotState:
        """Current state."""
        with self._cond:
            return self._state

    @property
    def reason(self) -> str:
        """Fault reason (with controller and URL), empty unless in ``fault``."""
        with self._cond:
            return self._reason

    @property
    def last_error(self) -> RobotError | None:
        """Exception behind the current fault."""
        with self._cond:
            return self._error

    @property
    def latest(self) -> RobotReading | None:
        """Newest reading, None before the first one."""
        with self._cond:
            return self._latest

    @property
    def running(self) -> bool:
        """True while the background thread runs."""
        return self._thread is not None and self._thread.is_alive()

    # ---------------------------------------------------------- control
    def add_listener(self, listener: Listener) -> None:
        """Call ``listener(event)`` (from the driver thread) on every change."""
        self._listeners.add(listener)

    def remove_listener(self, listener: Listener) -> None:
        """Stop calling ``listener``."""
        self._listeners.remove(listener)

    def start(self) -> None:
        """Begin connecting in the background (no-op when running)."""
        if self.running:
            return
        self._stop_event.clear()
        self._thread = threading.Thread(target=self._run, name=f"robot {self._url}", daemon=True)
        self._thread.start()

    def stop(self, timeout: float = 2.0) -> None:
        """Stop the background thread, waiting at most ``timeout`` s for it."""
        self._stop_event.set()
        with self._cond:
            self._cond.notify_all()
        thread = self._thread
        if thread is not None and thread is not threading.current_thread():
            thread.join(timeout)
        self._thread = None

    def __enter__(self) -> Self:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def wait_for_state(self, states: set[RobotState] | RobotState, timeout: float) -> RobotState:
        """Wait up to ``timeout`` s until the state is one of ``states``; return the state then."""
        wanted = {states} if isinstance(states, RobotState) else set(states)
        deadline = time.monotonic() + timeout
        with self._cond:
            while self._state not in wanted:
                left = deadline - time.monotonic()
                if left <= 0:
                    break
                self._cond.wait(left)
            return self._state

    def read(self, timeout: float = 2.0, *, fail_on_fault: bool = False) -> RobotReading:
        """A reading taken after this call began (starts the connection if needed).

        Parameters
        ----------
        timeout : float
            Longest wait in seconds.
        fail_on_fault : bool
            Raise the fault at once instead of waiting for a reconnect (the CLI).

        Raises
        ------
        RobotError
            The current fault (e.g. :class:`RobotConnectError`) if the connection
            is in ``fault`` when the time is up, else :class:`RobotTimeoutError`.
        """
        if not self.running:
            self.start()
        deadline = time.monotonic() + timeout
        with self._cond:
            seq0 = self._seq
            while self._seq == seq0:
                left = deadline - time.monotonic()
                if fail_on_fault and self._state is RobotState.FAULT and self._error is not None:
                    raise self._error
                if left <= 0:
                    if self._state is RobotState.FAULT and self._error is not None:
                        raise self._error
                    raise self.error(
                        RobotTimeoutError, Note("no reading within {0:g} s (state {1})", timeout, self._state.value)
                    )
                self._cond.wait(left)
            assert self._latest is not None
            return self._latest

    def connect(self, timeout: float = 5.0) -> None:
        """Start and wait up to ``timeout`` s for ``connected``; raise the fault or :class:`RobotTimeoutError`."""
        self.read(timeout, fail_on_fault=True)

    def read_pose(self, timeout: float = 2.0) -> NDArray[np.float64]:
        """The TCP pose now: 4x4, mm, in the robot's base frame (see :meth:`read`)."""
        return self.read(timeout).transform

    def read_external_axes(self, timeout: float = 2.0) -> dict[str, float | None]:
        """The external axes now, deg or mm, None for unused (see :meth:`read`)."""
        return self.read(timeout).external_axes

    # ---------------------------------------------------------- worker
    def _set_state(self, state: RobotState, error: RobotError | None = None) -> None:
        reason = str(error) if (state is RobotState.FAULT and error is not None) else ""
        with self._cond:
            if state is self._state and reason == self._reason:
                return
            self._state, self._reason, self._error = state, reason, error
            self._cond.notify_all()
        self._listeners.emit(RobotEvent("state", state, reason, error))

    def _got(self, reading: RobotReading) -> None:
        with self._cond:
            self._latest = reading
            self._seq += 1
            self._cond.notify_all()
        self._listeners.emit(RobotEvent("reading", self.state, reading=reading))

    def _run(self) -> None:
        try:
            while not self._stop_event.is_set():
                try:
                    self._session()
                except RobotError as exc:
                    if not self._stop_event.is_set():
                        self._set_state(RobotState.FAULT, exc)
                except Exception as exc:  # noqa: BLE001 - never die silently
                    _log.exception("robot %s: unexpected error", self._url)
                    self._set_state(RobotState.FAULT, self.error(RobotError, Note("internal error: {0}", note_of(exc))))
                finally:
                    self._safe_close()
                if self._stop_event.wait(self.reconnect_interval):
                    break
                self.reconnects += 1
        finally:
            self._safe_close()
            self._set_state(RobotState.DISCONNECTED)

    def _safe_close(self) -> None:
        try:
            self._close()
        except Exception as exc:  # noqa: BLE001 - closing a lost connection may fail
            _log.debug("robot %s: close failed: %s", self._url, exc)

    def _session(self) -> None:
        if self.state is not RobotState.FAULT:
            self._set_state(RobotState.CONNECTING)
        self._open()
        last_rx = time.monotonic()
        while not self._stop_event.is_set():
            reading = self._poll()
            now = time.monotonic()
            if reading is not None:
                last_rx = now
                self._got(reading)
                if self.state is not RobotState.CONNECTED:
                    self._set_state(RobotState.CONNECTED)
            else:
                quiet = now - last_rx
                if quiet >= self.dead_after:
                    raise self.error(RobotSilentError, Note("no answer for {0:g} s (controller hung?)", self.dead_after))
                if quiet >= self.stale_after and self.state is RobotState.CONNECTED:
                    self._set_state(RobotState.STALE)
            self._stop_event.wait(self.poll_interval)
