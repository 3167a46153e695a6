"""The session controller: the one object widgets talk to; it wires the document, the undo stack and the solver.

Widgets never edit the session directly: table models and editing widgets
call the controller, which pushes an undo command
(:mod:`calib_gui.session.undo`) onto the document
(:class:`~calib_gui.session.document.SessionDocument`); every change that runs
(do, undo, redo) schedules a re-solve (:class:`~calib_gui.session.scheduler.SolveScheduler`),
so results are always those of the session on screen.  Structural edits are
the core's pure functions (:mod:`core.model.edits`), applied to a copy of the
session as one undo step.

The one exception is the world: :meth:`SessionController.set_world` (one
undo step, like any edit) re-expresses the results on screen in the new
world's base instead of solving again, since the fit does not depend on
which base is the world.

The controller's jobs are mixins, one module each under :mod:`calib_gui.session`:
files (:mod:`~calib_gui.session.files`: new, open, save, CSV import), the laser
(:mod:`~calib_gui.session.alignment`: the current row, ALIGNED, the visual rule),
recording from a robot (:mod:`~calib_gui.session.recording`) and structural edits
(:mod:`~calib_gui.session.structure`); this module keeps the signals, the state
read-outs, the row commands, the world and the solve.
"""
from __future__ import annotations

import logging
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from PySide6.QtCore import QCoreApplication, QDeadlineTimer, QEventLoop, QObject, Signal, Slot
from PySide6.QtGui import QUndoCommand, QUndoStack

from calib_gui.core_text import error_text, shown, word
from calib_gui.tr import tr
from core.errors import BaseCalError
from core.model import edits
from core.model.paths import SessionPath
from core.model.session import Session
from core.solve import Results, solve

from .session.alignment import SENSOR_CONNECTED, LaserAlignment
from .session.document import ListRef, SessionDocument, describe_where
from .session.files import FileChangedError, SessionFiles, new_session
from .session.recording import RobotRecording
from .session.scheduler import BACKGROUND_AFTER_MS, DIAGNOSE_DELAY_MS, SolveScheduler
from .session.structure import StructureEdits
from .session.undo import InsertRowsCommand, MacroCommand, RemoveRowsCommand, SetFieldsCommand, WorldCommand

if TYPE_CHECKING:  # pragma: no cover
    from core.analysis.diagnostics import Diagnostics, TouchDiagnostic

_log = logging.getLogger(__name__)

class SessionController(StructureEdits, SessionFiles, LaserAlignment, RobotRecording, QObject):
    """Owns the session document (session, file path, dirty flag, undo stack) and the solver of its results.

    Parameters
    ----------
    session : Session, optional
        Initial session (default: a new one with robot ``A``).
    path : str or Path, optional
        File the session came from.
    background : bool, optional
        Force solving on a worker thread (True) or on the GUI thread (False);
        default: GUI thread until a solve is slower than :data:`BACKGROUND_AFTER_MS`.

    Signals
    -------
    sessionChanged()
        The structure changed or a new session was loaded: rebuild views.
    sessionReplaced()
        A different session was loaded (new, open, restore): e.g. re-frame the 3D view.
    touchesChanged(ListRef, list[int])
        Fields of these rows changed.
    rowsAboutToBeInserted / rowsInserted(ListRef, first, last), rowsAboutToBeRemoved / rowsRemoved(...)
        Row-level changes, for the table models.
    resultsChanged(Results | None)
        A new solve finished.
    diagnosticsChanged(Diagnostics | None)
        New diagnostics of the results on screen (None: none, or dropped by a row edit).
    errorChanged(str)
        The first current problem ("" when there is none).
    dirtyChanged(bool), fileChanged(str)
        Unsaved-changes flag; file path ("" for none).
    edited()
        The session content changed (any command done, undone or redone).
    statusMessage(str)
        What was last done, for the status bar.
    worldChanged(str)
        The world robot changed (the results were re-expressed, or a solve is on its way).
    selectTouchRequested(str)
        Show and select this touch (a session path) in its table: a record moved on.
    recordTargetChanged(str)
        The row a Record (F9) or a laser ALIGNED goes to, in the operator's words ("" for none).
    openFailed(str)
        A big file read in the background could not be opened (the one-line reason; the session is unchanged).
    """

    sessionChanged = Signal()
    sessionReplaced = Signal()
    touchesChanged = Signal(object, object)
    rowsAboutToBeInserted = Signal(object, int, int)
    rowsInserted = Signal(object, int, int)
    rowsAboutToBeRemoved = Signal(object, int, int)
    rowsRemoved = Signal(object, int, int)
    resultsChanged = Signal(object)
    diagnosticsChanged = Signal(object)
    errorChanged = Signal(str)
    dirtyChanged = Signal(bool)
    fileChanged = Signal(str)
    edited = Signal()
    statusMessage = Signal(str)
    worldChanged = Signal(str)
    selectTouchRequested = Signal(str)
    recordTargetChanged = Signal(str)
    openFailed = Signal(str)

    def __init__(self, session: Session | None = None, path: str | Path | None = None,
                 parent: QObject | None = None, *, background: bool | None = None) -> None:
        super().__init__(parent)
        self._doc = SessionDocument(session if session is not None else new_session(), path, self)
        self._sched = SolveScheduler(self._doc, self, background=background)
        doc, sched = self._doc, self._sched
        doc.pathsMoved.connect(sched.drop_diagnostics)
        for name in ("sessionChanged", "sessionReplaced", "touchesChanged", "rowsAboutToBeInserted", "rowsInserted",
                     "rowsAboutToBeRemoved", "rowsRemoved", "dirtyChanged", "fileChanged"):
            getattr(doc, name).connect(getattr(self, name))
        for name in ("resultsChanged", "diagnosticsChanged", "errorChanged"):
            getattr(sched, name).connect(getattr(self, name))
        doc.contentChanged.connect(self._on_content_changed)
        doc.sessionChanged.connect(self.forget_current_touch)
        #: Whether the last world change re-expressed the results (True) or needed a solve.
        self.last_world_reexpressed = False
        self.solve_now()

    # ------------------------------------------------------------------ parts
    @property
    def document(self) -> SessionDocument:
        return self._doc

    @property
    def scheduler(self) -> SolveScheduler:
        return self._sched

    # ------------------------------------------------------------------ state
    @property
    def session(self) -> Session:
        return self._doc.session

    @property
    def path(self) -> Path | None:
        return self._doc.path

    @property
    def undo_stack(self) -> QUndoStack:
        return self._doc.undo_stack

    @property
    def dirty(self) -> bool:
        return self._doc.dirty

    @property
    def results(self) -> Results | None:
        return self._sched.results

    @property
    def last_solve_ms(self) -> float:
        return self._sched.last_solve_ms

    @property
    def last_diagnose_ms(self) -> float:
        return self._sched.last_diagnose_ms

    @property
    def solving(self) -> bool:
        """Whether a worker thread is solving right now."""
        return self._sched.solving

    @property
    def diagnostics(self) -> Diagnostics | None:
        """Diagnostics of the results on screen (None until computed, or when they failed or were dropped).

        After a field edit they may be those of the previous results for up
        to :data:`DIAGNOSE_DELAY_MS` plus their computation;
        :attr:`diagnostics_current` tells.
        """
        return self._sched.diagnostics

    @property
    def diagnostics_current(self) -> bool:
        """Whether :attr:`diagnostics` are those of the results on screen."""
        return self._sched.diagnostics_current

    @property
    def diagnostics_pending(self) -> bool:
        """True while diagnostics of the current session are still to come (a solve or diagnosis is on its way)."""
        return self._sched.diagnostics_pending

    @property
    def diagnostics_error(self) -> str:
        """Why the diagnostics of the results on screen could not be computed ("" when they could)."""
        return self._sched.diagnostics_error

    def touch_diagnostic(self, where: str) -> TouchDiagnostic | None:
        """The diagnostics of one touch by its session path (``positioners[0].axes[1].touches[2]``)."""
        return self._sched.touch_diagnostic(where)

    @property
    def problems(self) -> list[tuple[str, str]]:
        """Current problems ``(where, message)``: session validation first, then solve errors."""
        return self._sched.problems

    @property
    def error(self) -> str:
        return self._sched.error

    # --------------------------------------------------------------- commands
    def push(self, command: QUndoCommand) -> None:
        """Run a command and put it on the undo stack."""
        self._doc.push(command)

    def set_fields(self, ref: ListRef, changes: Sequence[tuple[int, str, Any]], text: str) -> None:
        """Set touch fields ``[(row, field, value)]`` as one undo step (see :func:`calib_gui.session.document.get_field`)."""
        self.push(self.set_fields_command(ref, changes, text))

    def set_fields_command(self, ref: ListRef, changes: Sequence[tuple[int, str, Any]], text: str) -> QUndoCommand:
        """The command :meth:`set_fields` would push (the visual and the typed rules applied), to be part of a
        :meth:`compound`."""
        return SetFieldsCommand(self._doc, ref, list(changes) + self.visual_rule(ref, changes) + self.typed_rule(ref, changes), text)

    def insert_touches(self, ref: ListRef, row: int, touches: Sequence[Any], text: str) -> None:
        self.push(InsertRowsCommand(self._doc, ref, row, touches, text))

    def insert_touches_command(self, ref: ListRef, row: int, touches: Sequence[Any], text: str) -> QUndoCommand:
        """The command :meth:`insert_touches` would push, to be part of a :meth:`compound`."""
        return InsertRowsCommand(self._doc, ref, row, touches, text)

    def remove_touches(self, ref: ListRef, rows: Sequence[int], text: str) -> None:
        if rows:
            self.push(RemoveRowsCommand(self._doc, ref, rows, text))

    def compound(self, text: str, parts: Sequence[QUndoCommand]) -> None:
        """Several commands (made without a parent) as one undo step."""
        self.push(MacroCommand(text, parts))

    @Slot(str)
    def _on_content_changed(self, kind: str) -> None:
        if kind == "world":
            was_current = self._sched.results_current
            self._sched.invalidate()  # results on screen are now stale
            self.edited.emit()
            self.last_world_reexpressed = self._sched.world_changed(was_current)
            self.worldChanged.emit(self.session.world_robot or "")
            return
        self._sched.invalidate()
        self.edited.emit()
        self._sched.schedule()

    # --------------------------------------------------------- world
    def set_world(self, robot: str | None) -> bool:
        """Make ``robot``'s base the world (None: the first robot) as one undo step, without refitting.

        When the results on screen are those of the session and ``robot``'s base
        is known, every frame and covariance is re-expressed at once
        (:func:`core.calibration.cell.reexpress`); otherwise (a solve pending, a robot not
        connected) the session is solved again as after any edit.
        """
        robot = robot or None
        try:
            edits.set_world(self.session, robot)
        except ValueError as exc:
            self.statusMessage.emit(error_text(exc))
            return False
        if robot == self.session.world:
            return False
        self.push(WorldCommand(self._doc, self.session.world, robot, tr("World frame: {0}").format(robot or tr("first robot"))))
        self.statusMessage.emit(tr("World frame: {0}'s base").format(self.session.world_robot)
                                + (tr(" (frames re-expressed, no refit)") if self.last_world_reexpressed else ""))
        return True

    # --------------------------------------------------------------- did you mean
    def apply_suggestion(self, suggestion: Any) -> bool:
        """Apply a "did you mean" :class:`~core.analysis.typos.Suggestion` as one undo step (its one click).

        Refused (False, with a status line) when the touch no longer holds the typed value.
        """
        s = suggestion
        try:
            path = SessionPath.parse(s.where)
        except ValueError:
            path = None
        if path is None or path.touch is None:
            self.statusMessage.emit(tr("Cannot apply the suggestion: {0} is not a touch").format(s.where))
            return False
        if path.positioner is not None:
            ref = ListRef("axis", path.positioner, path.axis or 0)
        elif path.track is not None:
            ref = ListRef("track", path.track)
        else:
            ref = ListRef("pair", path.pair or 0)
        rows = ref.resolve(self.session)
        if rows is None or not 0 <= path.touch < len(rows):
            self.statusMessage.emit(tr("Cannot apply the suggestion: {0} is gone").format(s.label))
            return False
        values = getattr(rows[path.touch], s.field)
        scalar = not isinstance(values, list)  # a track value: one number, no components
        if scalar:
            values = [values]
        if any(i >= len(values) or values[i] != t for i, t in zip(s.indices, s.typed)):
            self.statusMessage.emit(tr("{0} changed since the suggestion: not applied").format(s.label))
            return False
        self.set_fields(ref, [(path.touch, s.field if scalar else f"{s.field}.{i}", float(v))
                              for i, v in zip(s.indices, s.suggested)],
                        tr("Did you mean: {0} ({1})").format(s.label, word(s.kind)))
        self.statusMessage.emit(tr("Applied: {0} (Undo takes it back)").format(shown(s.text)))
        return True

    # ------------------------------------------------------------------ solve
    def solve_now(self) -> None:
        """Solve at once on the GUI thread (no debounce)."""
        self._sched.solve_now()

    def solve_for_export(self) -> Results | None:
        """A full solve of the session with diagnostics, as ``basecal export`` does (nothing is published).

        None when it fails (the reason is in :attr:`error`).
        """
        self.wait_idle()
        try:
            return solve(self.session, diagnostics=True)
        except Exception as exc:  # noqa: BLE001 - reported like any solve failure
            if not isinstance(exc, BaseCalError):
                _log.error("solve for export failed", exc_info=exc)
            self._sched.report_error(tr("could not solve: {0}").format(error_text(exc)))
            return None

    def wait_idle(self, timeout_ms: int = 5000) -> bool:
        """Block until no load, solve or diagnostics are pending (tests, screenshots); True when idle."""
        deadline = QDeadlineTimer(timeout_ms)
        while self.loading:
            if deadline.hasExpired():
                return False
            QCoreApplication.processEvents(QEventLoop.ProcessEventsFlag.AllEvents, 10)
        return self._sched.wait_idle(max(int(deadline.remainingTime()), 0))


__all__ = ["BACKGROUND_AFTER_MS", "DIAGNOSE_DELAY_MS", "SENSOR_CONNECTED", "FileChangedError", "SessionController", "describe_where",
           "new_session"]
