"""The session's files: new, open (big files read on a worker thread), save, and importing a CSV point file.

:class:`SessionFiles` is a mixin for the controller (like
:class:`~calib_gui.session.structure.StructureEdits`).  It needs the
``document`` and ``scheduler``, the ``statusMessage(str)`` and
``openFailed(str)`` signals and ``push`` (one undo step).

Loading replaces the session without an undo step (the stack is cleared) and
solves it; a file over :data:`~calib_gui.session.loader.BIG_FILE_BYTES` is
parsed by a :class:`~calib_gui.session.loader.SessionLoader`, so the window
keeps drawing while it reads.
"""
from __future__ import annotations

import logging
from pathlib import Path
from typing import TYPE_CHECKING, Any

from PySide6.QtCore import QTimer

from calib_gui.core_text import error_text
from calib_gui.tr import tr
from core.errors import BaseCalError, SessionError
from core.io.point_csv import load_point_csv
from core.io.session_file import load_session, save_session
from core.model.session import Session

from .document import ListRef
from .loader import BIG_FILE_BYTES, SessionLoader
from .undo import InsertRowsCommand

if TYPE_CHECKING:  # pragma: no cover
    from PySide6.QtCore import SignalInstance

    from .document import SessionDocument
    from .scheduler import SolveScheduler

__all__ = ["FileChangedError", "SessionFiles", "new_session"]

_log = logging.getLogger(__name__)


#: How long after a file read in the background appears its solve starts (ms): the window paints it first.
LOADED_SOLVE_DELAY_MS = 60


class FileChangedError(SessionError):
    """The session's file changed on disk since it was loaded or saved here: saving would drop those changes."""


def new_session() -> Session:
    """A blank session: one robot ``A``, millimetres and degrees."""
    return Session(robots=["A"])


class SessionFiles:
    """New, open, save and CSV import, on the document; a big file is read in the background."""

    document: SessionDocument
    scheduler: SolveScheduler
    statusMessage: SignalInstance
    openFailed: SignalInstance
    push: Any
    _loader: SessionLoader | None = None
    _solve_pending = False

    def set_session(self, session: Session, path: str | Path | None = None, dirty: bool = False, *,
                    solve_copy: Session | None = None) -> None:
        """Replace the session (no undo: the stack is cleared); ``solve_copy``: a private copy for a worker to solve."""
        self.scheduler.invalidate()
        self.document.reset(session, path, dirty)
        self.scheduler.solve_soon(solve_copy)

    def new(self) -> None:
        self.set_session(new_session())
        self.statusMessage.emit(tr("New session"))

    def open(self, path: str | Path) -> None:
        """Load a session file. Raises SessionError (one line) and leaves the current session as it was.

        A file over :data:`~calib_gui.session.loader.BIG_FILE_BYTES` is read on a worker thread: this
        returns at once, the session appears when read (:attr:`loading`), a failure comes as ``openFailed``.
        """
        p = Path(path)
        if p.is_file() and p.stat().st_size > BIG_FILE_BYTES:
            if self._loader is None:
                self._loader = SessionLoader(self)  # type: ignore[arg-type]  # the controller is a QObject
                self._loader.loaded.connect(self._on_loaded)
            self._loader.start(p)
            self.statusMessage.emit(tr("Opening {0}\u2026").format(p.name))
            return
        session = load_session(path)
        self.set_session(session, path)
        self.statusMessage.emit(tr("Opened {0}").format(p.name))

    @property
    def loading(self) -> bool:
        """Whether a big file is being read in the background."""
        return self._solve_pending or (self._loader is not None and self._loader.busy)

    def _on_loaded(self, path: str, loaded: Any, exc: Any) -> None:
        if loaded is None:
            if not isinstance(exc, BaseCalError):
                _log.error("opening %s failed", path, exc_info=exc)
            self.openFailed.emit(error_text(exc) if isinstance(exc, BaseCalError) else tr("{0}: cannot open: {1}").format(path, error_text(exc)))
            return
        self.scheduler.invalidate()
        self.document.reset(loaded[0], path, False)
        # the solve starts once the new tables are on screen: a worker running Python meanwhile made every
        # call from Qt into the tables' models wait for the GIL (their first paint took ~200 ms, not ~40)
        self._solve_pending = True
        QTimer.singleShot(LOADED_SOLVE_DELAY_MS, self, lambda copy=loaded[1]: self._solve_loaded(copy))  # type: ignore[call-overload]  # the controller QObject
        self.statusMessage.emit(tr("Opened {0}").format(Path(path).name))

    def _solve_loaded(self, copy: Session) -> None:
        self._solve_pending = False
        self.scheduler.solve_soon(copy)

    def save(self, path: str | Path | None = None, *, overwrite: bool = False) -> Path:
        """Save to ``path`` (default: the current file). Raises SessionError; nothing is lost then.

        Raises :class:`FileChangedError` instead of writing over the session's own file when someone
        else changed it since it was loaded or saved here (another window, another program), unless
        ``overwrite``.
        """
        doc = self.document
        target = Path(path) if path else doc.path
        if target is None:
            raise SessionError("no file name yet (use Save As)", "<session>")
        same = doc.path is not None and target.resolve() == doc.path.resolve()
        if same and not overwrite and doc.changed_on_disk():
            raise FileChangedError("changed on disk since it was opened here (another window or program saved it)",
                                   str(target))
        save_session(doc.session, target)
        doc.mark_saved(target)
        self.statusMessage.emit(tr("Saved {0}").format(target.name))
        return target

    def mark_clean(self) -> None:
        """Forget unsaved changes without saving (tests, and a window closed on purpose)."""
        self.document.mark_saved()

    def import_points_csv(self, path: str | Path, ref: ListRef) -> int:
        """Append the touches of a CSV point file to an axis table (one undo step); returns the count."""
        session = self.document.session
        if ref.kind != "axis" or ref.resolve(session) is None:
            raise SessionError("choose a positioner axis to import points into", Path(path).name)
        pos = session.positioners[ref.index]
        touches = load_point_csv(path, n_joints=len(pos.axes), units=session.units)
        rows = self.document.touches(ref)
        name = Path(path).name
        self.push(InsertRowsCommand(self.document, ref, len(rows), touches, tr("Import {0} points from {1}").format(len(touches), name)))
        self.statusMessage.emit(tr("Imported {0} touches from {1} into {2} / {3}").format(len(touches), name, pos.name,
                                                                                         pos.axes[ref.axis].name))
        return len(touches)

