"""The solve scheduler: re-solves the document after every edit, and diagnoses each new result after a pause.

``core.solve`` takes ~10 ms on the sample sessions, so it runs on the GUI
thread from a 0-ms single-shot timer (edits in one event-loop turn share one
solve); if solves keep taking longer than :data:`BACKGROUND_AFTER_MS`, later
solves run on a worker thread on a copy of the session and stale answers are
dropped.  Every edit bumps a *generation*; an answer is shown only if it is
of the current generation.

A session of more than :data:`BIG_SESSION_TOUCHES` touches is solved on
the worker from the start (a load must not freeze the window).  Workers get a
private copy of the session (:func:`calib_gui.session.snapshot.snapshot_session`,
~30 ms for 10,000 touches where ``deepcopy`` takes ~350 ms).

Diagnostics (:func:`core.analysis.diagnostics.diagnose` with the linear
leave-one-out, ~5-25 ms on the sample sessions, but 33 s for 200 touches in
an earlier version) follow each solve after a pause of
:data:`DIAGNOSE_DELAY_MS`, so typing pays only for the solve; they always run
on a worker thread, one at a time; an answer for an older edit is dropped
(the newest results then ask again), and they arrive with ``diagnosticsChanged``.  A field edit keeps the diagnostics on
screen until the new ones arrive (the touch paths they name are still right);
an edit that moves touch paths drops them at once (:meth:`SolveScheduler.drop_diagnostics`).
When the diagnostics name a touch a fit kept, the job fits again without it
(:func:`core.solve.follow_diagnostics`) and those results replace the ones on screen, with
``resultsChanged`` just before ``diagnosticsChanged``: the numbers shown are then those
``basecal solve`` and the export give.
While :attr:`SolveScheduler.defer_diagnosis` says the window is busy with the new results (drawing a big
session's 3-D scene), a big session's diagnosis waits for it: a diagnosis holding the GIL on a worker made
every call from Qt into Python on the GUI thread wait, so drawing that scene stalled the window twice as long.

A change of world re-expresses the results on screen in the new world's base
(:func:`core.calibration.cell.reexpress`) instead of solving again, since the
fit does not depend on which base is the world (:meth:`SolveScheduler.world_changed`).
"""
from __future__ import annotations

import dataclasses
import logging
import time
from collections.abc import Callable
from typing import TYPE_CHECKING

from PySide6.QtCore import (
    QCoreApplication,
    QDeadlineTimer,
    QObject,
    QRunnable,
    QThreadPool,
    QTimer,
    Signal,
    Slot,
)

from calib_gui.core_text import error_text, shown
from calib_gui.tr import tr
from core.calibration.cell import reexpress
from core.errors import BaseCalError, Problem
from core.model.session import Session, validate_session
from core.solve import Results, follow_diagnostics, solve

from .document import SessionDocument, describe_where
from .gc_pause import collector_paused
from .snapshot import CopyTracker, snapshot_session

if TYPE_CHECKING:  # pragma: no cover - core.analysis.diagnostics pulls in scipy.stats (~0.7 s): imported at the first diagnosis
    from core.analysis.diagnostics import Diagnostics, TouchDiagnostic

_log = logging.getLogger(__name__)

#: Three solves in a row slower than this (ms) move later solves off the GUI thread.
BACKGROUND_AFTER_MS = 30.0
#: Diagnostics are computed this long (ms) after the last new result (one per pause in typing).
DIAGNOSE_DELAY_MS = 120
#: Sessions with more touches than this are solved on a worker thread from the start.
BIG_SESSION_TOUCHES = 1000
#: Leave-one-out variant of the live diagnostics (see :func:`core.analysis.diagnostics.diagnose`).
LIVE_LOO = "linear"


class _Relay(QObject):
    done = Signal(int, object, object)  # generation, Results | None, exception | None
    diagnosed = Signal(int, object, object)  # generation, (Diagnostics, touches by path, followed Results | None) | None, exception | None


def _run_diagnose(results: Results) -> tuple[Results, Diagnostics]:
    """The diagnostics of ``results``, and the results the fits give when they follow them
    (:func:`core.solve.follow_diagnostics`: ``results`` itself unless they name a touch a fit kept)."""
    from core.analysis.diagnostics import diagnose  # scipy.stats (~0.7 s): imported at the first diagnosis

    return follow_diagnostics(results.session, results, diagnose(results.session, results, loo=LIVE_LOO))


def _emit(relay: _Relay, signal: str, generation: int, result: object, error: Exception | None) -> None:
    """Send a worker's answer; nobody to tell when the window closed while it worked."""
    try:
        getattr(relay, signal).emit(generation, result, error)
    except RuntimeError:  # "Signal source has been deleted"
        _log.debug("answer of generation %d dropped: its scheduler is gone", generation)


class _DiagnoseJob(QRunnable):
    def __init__(self, results: Results, generation: int, relay: _Relay) -> None:
        super().__init__()
        self._results = results
        self._generation = generation
        self._relay = relay

    def run(self) -> None:  # worker thread
        try:
            with collector_paused(freeze_after=_touch_count(self._results.session) > BIG_SESSION_TOUCHES):
                followed, diag = _run_diagnose(self._results)
                # the look-up table too (10,000 touches), and the results again when the fits followed the diagnostics
                result, error = (diag, {t.where: t for t in diag.touches}, None if followed is self._results else followed), None
        except Exception as exc:  # noqa: BLE001 - reported on the GUI thread
            result, error = None, exc
        _emit(self._relay, "diagnosed", self._generation, result, error)


class _SolveJob(QRunnable):
    def __init__(self, session: Session, generation: int, relay: _Relay) -> None:
        super().__init__()
        self._session = session
        self._generation = generation
        self._relay = relay

    def run(self) -> None:  # worker thread
        # the session's own checks too (~15 ms for 10,000 touches): the copy is the document as of this generation
        try:
            with collector_paused(freeze_after=_touch_count(self._session) > BIG_SESSION_TOUCHES):
                checked = validate_session(self._session)
                result, error = solve(self._session), None
        except Exception as exc:  # noqa: BLE001 - reported on the GUI thread
            checked, result, error = None, None, exc
        _emit(self._relay, "done", self._generation, (result, checked), error)


class _DiagnosticsOnScreen:
    """The diagnostics on screen, of which generation, and the last failure (plain Python, GUI thread only)."""

    def __init__(self) -> None:
        self.diagnostics: Diagnostics | None = None
        self.touches: dict[str, TouchDiagnostic] = {}  # by touch path
        self.generation = -1  # generation of the diagnostics on screen
        self.failed = -1  # generation whose diagnosis raised
        self.error = ""

    def set(self, generation: int, diag: Diagnostics | None, exc: Exception | None,
            touches: dict[str, TouchDiagnostic] | None = None) -> None:
        """Put the answer for ``generation`` on screen (``exc``: the diagnosis raised, logged unless a BaseCalError;
        ``touches``: ``diag``'s touches by path, when made already)."""
        if exc is not None:
            if not isinstance(exc, BaseCalError):
                _log.error("diagnostics failed (the tables fall back to the residual size)", exc_info=exc)
            self.failed, self.error = generation, tr("diagnostics failed: {0}").format(error_text(exc))
        self.diagnostics = diag
        self.generation = generation
        self.touches = ({t.where: t for t in diag.touches} if touches is None else touches) if diag is not None else {}

    def forget(self) -> bool:
        """Forget the diagnostics on screen; True when there were some."""
        self.generation = -1
        if self.diagnostics is None:
            return False
        self.diagnostics = None
        self.touches = {}
        return True


def _problems(session: Session, results: Results | None, exc: Exception | None,
              checked: list[Problem] | None = None) -> list[tuple[str, str]]:
    """(where, message) of the session's validation problems (``checked``: found already), the solve's failure
    ``exc`` and the results' errors."""
    problems = [(p.where, p.message) for p in (validate_session(session) if checked is None else checked)]
    if exc is not None:
        if not isinstance(exc, BaseCalError):
            _log.error("solve failed", exc_info=exc)
        problems.append(("", tr("could not solve: {0}").format(error_text(exc))))
    if results is not None:
        problems += [(e.where, e.message) for e in results.errors]
    return problems


def _error_line(session: Session, problems: list[tuple[str, str]]) -> str:
    """The status line of ``problems``: the first one (its place described), and how many more."""
    if not problems:
        return ""
    where, msg = problems[0]
    error = f"{describe_where(session, where)}: {shown(msg)}" if where else shown(msg)
    if len(problems) > 1:
        error += tr(" (+{0} more)").format(len(problems) - 1)
    return error


class SolveScheduler(QObject):
    """Solves and diagnoses the session of ``document``, publishing results, problems and diagnostics.

    Parameters
    ----------
    document : SessionDocument
        Whose session is solved.
    background : bool, optional
        Force solving on a worker thread (True) or on the GUI thread (False);
        default: GUI thread until solves are slower than :data:`BACKGROUND_AFTER_MS`.

    Signals
    -------
    resultsChanged(Results | None), diagnosticsChanged(Diagnostics | None), errorChanged(str)
        As :class:`calib_gui.controller.SessionController` re-emits them.
    """

    resultsChanged = Signal(object)
    diagnosticsChanged = Signal(object)
    errorChanged = Signal(str)

    def __init__(self, document: SessionDocument, parent: QObject | None = None, *, background: bool | None = None) -> None:
        super().__init__(parent)
        self._doc = document
        self._results: Results | None = None
        self._problems: list[tuple[str, str]] = []
        self._error = ""
        self._background = background
        self._auto_background = background is None
        self.last_solve_ms = 0.0
        self._slow = 0  # consecutive solves slower than BACKGROUND_AFTER_MS
        self._generation = 0  # bumped by every edit
        self._published = -1  # generation of the results on screen
        #: Whether the results' session is a worker's private copy (nobody edits it: diagnose it as it is).
        self._results_private = False
        self._running: int | None = None
        self._t0 = 0.0
        self._copies = CopyTracker()  # each solve's private copy shares what did not change with the last one
        document.touchesChanged.connect(self._copies.note_rows)
        document.rowsInserted.connect(self._copies.note_list)
        document.rowsRemoved.connect(self._copies.note_list)
        document.sessionChanged.connect(self._copies.note_all)
        self._relay = _Relay(self)
        self._relay.done.connect(self._on_background_done)
        self._relay.diagnosed.connect(self._on_diagnosed)
        self._diag = _DiagnosticsOnScreen()
        self._diagnosing: int | None = None  # generation of the running diagnostics job
        self.last_diagnose_ms = 0.0
        self._diag_t0 = 0.0
        self._diag_timer = QTimer(self)
        self._diag_timer.setSingleShot(True)
        self._diag_timer.setInterval(DIAGNOSE_DELAY_MS)
        self._diag_timer.timeout.connect(self._diagnose)
        self._deferred = False  # a diagnosis waits for resume_diagnosis()
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.setInterval(0)
        self._timer.timeout.connect(self._solve)
        #: Asked before a big session's diagnosis starts: while it returns True the diagnosis waits, asking
        #: again after each :data:`DIAGNOSE_DELAY_MS` (the window calls :meth:`resume_diagnosis` when done,
        #: which restarts that pause).  None: never wait.
        self.defer_diagnosis: Callable[[], bool] | None = None

    # ------------------------------------------------------------------ state
    @property
    def results(self) -> Results | None:
        return self._results

    @property
    def problems(self) -> list[tuple[str, str]]:
        return list(self._problems)

    @property
    def error(self) -> str:
        return self._error

    @property
    def background(self) -> bool:
        """Whether solves run on a worker thread now."""
        return bool(self._background)

    @property
    def solving(self) -> bool:
        """Whether a worker is solving right now."""
        return self._running is not None

    @property
    def results_current(self) -> bool:
        """Whether the results on screen are those of the session (no solve pending)."""
        return (self._results is not None and self._published == self._generation and self._running is None
                and not self._timer.isActive())

    @property
    def diagnostics(self) -> Diagnostics | None:
        return self._diag.diagnostics

    @property
    def diagnostics_current(self) -> bool:
        return self._diag.diagnostics is not None and self._diag.generation == self._published == self._generation

    @property
    def diagnostics_pending(self) -> bool:
        return (self._results is not None or self._timer.isActive() or self._running is not None) \
            and not self.diagnostics_current and self._diag.failed != self._generation

    @property
    def diagnostics_error(self) -> str:
        return self._diag.error if self._diag.failed == self._generation else ""

    def touch_diagnostic(self, where: str) -> TouchDiagnostic | None:
        return self._diag.touches.get(where)

    def report_error(self, error: str) -> None:
        """Show ``error`` as the current error (until the next solve)."""
        self._error = error
        self.errorChanged.emit(error)

    # ------------------------------------------------------------------ edits
    def invalidate(self) -> None:
        """The session changed: the results on screen are stale."""
        self._generation += 1

    def schedule(self) -> None:
        """Solve soon (edits in one event-loop turn share one solve)."""
        self._timer.start()

    def world_changed(self, was_current: bool) -> bool:
        """Re-express the results in the new world (or schedule a solve); True when re-expressed.

        ``was_current`` is :attr:`results_current` before the change; call after :meth:`invalidate`.
        """
        target = self._doc.session.world_robot
        results = None
        old = self._results
        if was_current and old is not None and target is not None and target in old.frames:
            try:
                results = reexpress(old, target)
            except ValueError as exc:  # not expected (checked above): solve instead
                _log.warning("re-expressing in %s failed: %s", target, exc)
        if results is None:
            self._timer.start()
            return False
        world = self._doc.session.world
        # the results' own copy of the session states the new world too
        results = dataclasses.replace(results, session=dataclasses.replace(results.session, world=world))
        # the diagnostics are in each measuring robot's base: the world does not change them
        current_diag = self._diag.diagnostics is not None and self._diag.generation == self._published
        self._published = self._generation
        self._publish(results, None, diagnose_again=not current_diag)
        if current_diag:
            self._diag.generation = self._generation
        return True

    # ------------------------------------------------------------------ solve
    def solve_soon(self, copy: Session | None = None) -> None:
        """Solve a session just loaded: at once on the GUI thread, or on the worker when it is big.

        ``copy``: a private copy of the session for the worker (made off the GUI thread by the loader).
        """
        if _touch_count(self._doc.session) > BIG_SESSION_TOUCHES:
            self._timer.stop()
            if self._running is None:
                self._start_job(copy)
            return
        self.solve_now()

    def solve_now(self) -> None:
        """Solve at once on the GUI thread (no debounce)."""
        self._timer.stop()
        t0 = time.perf_counter()
        try:
            results, exc = solve(self._doc.session), None
        except Exception as e:  # noqa: BLE001 - shown as the current error
            results, exc = None, e
        self.last_solve_ms = (time.perf_counter() - t0) * 1000.0
        self._published = self._generation
        self._results_private = False  # its session is the document's, edited on: diagnosed on a copy
        self._publish(results, exc)

    def republish(self) -> None:
        """Publish the results on screen again (benchmarks: the cost of refreshing the views)."""
        self._publish(self._results, None)

    @Slot()
    def _solve(self) -> None:
        if not self._background and _touch_count(self._doc.session) <= BIG_SESSION_TOUCHES:
            self.solve_now()
            self._slow = self._slow + 1 if self.last_solve_ms > BACKGROUND_AFTER_MS else 0
            if self._auto_background and self._slow >= 3:
                _log.info("solves take %.1f ms: solving on a worker thread from now on", self.last_solve_ms)
                self._background = True
            return
        if self._running is None:
            self._start_job()
        # else: the running job is for an older edit; _on_background_done starts the next one

    def _start_job(self, copy: Session | None = None) -> None:
        self._running = self._generation
        self._t0 = time.perf_counter()
        if copy is None:
            copy = self._copies.snapshot(self._doc.session)
        else:
            self._copies.took(copy)
        QThreadPool.globalInstance().start(_SolveJob(copy, self._generation, self._relay))

    @Slot(int, object, object)
    def _on_background_done(self, generation: int, answer: tuple[Results | None, list[Problem] | None],
                            exc: Exception | None) -> None:
        results, checked = answer
        self._running = None
        if generation != self._generation:  # the session changed meanwhile: this answer is stale
            if self._published != self._generation:
                self._start_job()
            return
        self.last_solve_ms = (time.perf_counter() - self._t0) * 1000.0
        self._published = generation
        self._results_private = True  # solved on the job's own snapshot
        self._publish(results, exc, checked=checked)

    def _publish(self, results: Results | None, exc: Exception | None, *, diagnose_again: bool = True,
                 checked: list[Problem] | None = None) -> None:
        session = self._doc.session
        problems = _problems(session, results, exc, checked)
        self._results = results
        self._problems = problems
        if results is None:
            self._diag_timer.stop()
            self._diag.forget()
            self.diagnosticsChanged.emit(None)  # none will come (views stop waiting for them)
        elif diagnose_again:
            self._diag_timer.start()
        self.resultsChanged.emit(results)
        error = _error_line(session, problems)
        if error != self._error:
            self._error = error
            self.errorChanged.emit(error)

    # ------------------------------------------------------------ diagnostics
    @Slot()
    def _diagnose(self, force: bool = False) -> None:
        """Diagnose the results on screen on a worker thread (never on the GUI thread: they can take seconds);
        a big session's waits while :attr:`defer_diagnosis` says so, unless ``force``."""
        self._diag_timer.stop()
        results = self._results
        if results is None or self._published != self._generation or self._timer.isActive() or self._running is not None:
            return  # a newer solve is on its way and will ask again
        if (not force and self.defer_diagnosis is not None and _touch_count(results.session) > BIG_SESSION_TOUCHES
                and self.defer_diagnosis()):
            self._deferred = True
            self._diag_timer.start()  # asks again after the pause (or sooner: resume_diagnosis)
            return
        if self._diagnosing is None:
            self._diagnosing = self._generation
            self._diag_t0 = time.perf_counter()
            job_results = results if self._results_private else \
                dataclasses.replace(results, session=snapshot_session(results.session))
            QThreadPool.globalInstance().start(_DiagnoseJob(job_results, self._generation, self._relay))
        else:
            self._diag_timer.start()  # one at a time: try again after the running one (whose answer is stale)

    def resume_diagnosis(self) -> None:
        """What :attr:`defer_diagnosis` waited for is done: start the deferred diagnosis (after the usual pause)."""
        if self._deferred:
            self._deferred = False
            self._diag_timer.start()

    @Slot(int, object, object)
    def _on_diagnosed(self, generation: int, answer: tuple[Diagnostics, dict[str, TouchDiagnostic], Results | None] | None,
                      exc: Exception | None) -> None:
        diag, touches, followed = answer if answer is not None else (None, None, None)
        self._diagnosing = None
        self.last_diagnose_ms = (time.perf_counter() - self._diag_t0) * 1000.0
        if generation != self._generation or self._published != generation:
            return  # stale: the results it was computed for are gone; the new ones scheduled their own
        if followed is not None:  # a fit left out the touch the diagnostics name: those are the results now
            self._results = followed
            self._results_private = True  # fitted on the job's copy of the session
            self.resultsChanged.emit(followed)
        self._diag.set(generation, diag, exc, touches)
        self.diagnosticsChanged.emit(diag)

    @Slot()
    def drop_diagnostics(self) -> None:
        """Forget the diagnostics (their touch paths no longer fit the session), telling the views if there were some."""
        if self._diag.forget():
            self.diagnosticsChanged.emit(None)

    def wait_idle(self, timeout_ms: int = 5000) -> bool:
        """Block until no solve or diagnostics are pending (tests, screenshots); True when idle.

        A diagnostics run waiting for its delay is started at once.
        """
        deadline = QDeadlineTimer(timeout_ms)
        while (self._timer.isActive() or self._running is not None or self._diag_timer.isActive()
               or self._diagnosing is not None or self._deferred):
            if deadline.hasExpired():
                return False
            QCoreApplication.processEvents()
            if (self._diag_timer.isActive() or self._deferred) and not self._timer.isActive() and self._running is None:
                self._deferred = False
                self._diagnose(force=True)
            if self._running is not None or self._diagnosing is not None:
                QThreadPool.globalInstance().waitForDone(10)
        return True


def _touch_count(session: Session) -> int:
    return sum(len(a.touches) for p in session.positioners for a in p.axes) + sum(len(q.touches) for q in session.pairs)


__all__ = ["BACKGROUND_AFTER_MS", "BIG_SESSION_TOUCHES", "DIAGNOSE_DELAY_MS", "LIVE_LOO", "SolveScheduler"]
