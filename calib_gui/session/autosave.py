"""Recovery copies: autosave a few seconds after each edit; after a crash, offer to restore.

Each running window owns a *slot* in the recovery folder: ``<slot>.lock``
(a :class:`QLockFile`, held while the window lives), ``<slot>.yaml`` (the
session) and ``<slot>.json`` (where it came from, when it was written).  A
clean exit deletes all three.  At the next start, a slot whose lock can be
taken (its process is gone) and that still has a ``.yaml`` is a crash
left-over: :meth:`RecoveryStore.find_orphans` returns it, holding its lock
so that two new windows never restore the same copy.  Copies are written
with :class:`QSaveFile` (temp file + rename), so a crash while writing leaves
the previous copy intact.  A recovery copy is the operator's unsaved work:
the folder is made private (0700) and every file in it 0600 (owner only).

A session of more than :data:`BACKGROUND_TOUCHES` touches is written by a
worker thread from a private copy (its YAML takes a good part of a second on
the GUI thread at 10,000 touches); one copy is written at a time.
"""
from __future__ import annotations

import datetime as _dt
import json
import logging
import os
import threading
import uuid
from dataclasses import dataclass
from pathlib import Path

from PySide6.QtCore import QFileDevice, QIODevice, QLockFile, QObject, QRunnable, QSaveFile, QThreadPool, QTimer, Signal, Slot

from calib_gui.core_text import error_text
from calib_gui.tr import QT_TR_NOOP, tr
from core.io.session_file import dumps_session, load_session
from core.model.session import Session

from .document import SessionDocument
from .gc_pause import collector_paused
from .snapshot import snapshot_session

_log = logging.getLogger(__name__)

#: Delay between the last edit and the recovery copy (ms).
AUTOSAVE_DELAY_MS = 3000
#: Sessions with more touches than this are written on a worker thread.
BACKGROUND_TOUCHES = 1000
#: Why a recovery slot's lock file could not be taken (``QLockFile.error()``), for the message.
LOCK_ERRORS = {
    QLockFile.LockError.NoError: QT_TR_NOOP("no error"),
    QLockFile.LockError.LockFailedError: QT_TR_NOOP("another BaseCal window holds it"),
    QLockFile.LockError.PermissionError: QT_TR_NOOP("no permission to create the lock file"),
    QLockFile.LockError.UnknownError: QT_TR_NOOP("unknown error"),
}


@dataclass(frozen=True)
class Recovery:
    """A recovery copy left by a window that did not close cleanly."""

    slot: str
    session_file: Path
    original: Path | None  # the file the session was opened from / saved to, if any
    saved_at: str  # ISO time of the copy
    name: str  # the session's name


#: Permissions of the recovery folder and of the files in it.
FOLDER_MODE, FILE_MODE = 0o700, 0o600
_OWNER_RW = QFileDevice.Permission.ReadOwner | QFileDevice.Permission.WriteOwner


def _write_atomic(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file; an :class:`OSError` in the installed language (with Qt's
    reason) when it fails."""
    f = QSaveFile(str(path))
    if not f.open(QIODevice.OpenModeFlag.WriteOnly):
        raise OSError(tr("{0}: cannot open for writing ({1})").format(path, f.errorString()))
    if f.write(data) != len(data):
        err = f.errorString()
        f.cancelWriting()
        f.commit()
        raise OSError(tr("{0}: cannot write ({1})").format(path, err))
    f.setPermissions(_OWNER_RW)  # the temporary file, renamed over the copy: never readable by others
    if not f.commit():
        raise OSError(tr("{0}: cannot write ({1})").format(path, f.errorString()))
    os.chmod(path, FILE_MODE)


class RecoveryStore:
    """The recovery folder: this window's slot and the orphans of crashed ones.

    Parameters
    ----------
    folder : str or Path
        Created if missing.
    slot : str, optional
        This window's slot name (default: pid + random suffix).
    """

    def __init__(self, folder: str | os.PathLike[str], slot: str | None = None) -> None:
        self.folder = Path(folder)
        self.folder.mkdir(mode=FOLDER_MODE, parents=True, exist_ok=True)
        os.chmod(self.folder, FOLDER_MODE)  # also an older folder made with the umask's permissions
        self.slot = slot or f"{os.getpid()}-{uuid.uuid4().hex[:8]}"
        self._lock = self._lock_for(self.slot)
        self._held: dict[str, QLockFile] = {}
        if not self._lock.tryLock(0):
            raise OSError(tr("{0}: cannot lock recovery slot {1} ({2})").format(self.folder, self.slot,
                                                                               tr(LOCK_ERRORS[self._lock.error()])))
        os.chmod(self.folder / f"{self.slot}.lock", FILE_MODE)

    def _lock_for(self, slot: str) -> QLockFile:
        lock = QLockFile(str(self.folder / f"{slot}.lock"))
        lock.setStaleLockTime(0)  # stale only when its process is gone, never by age
        return lock

    def _paths(self, slot: str) -> tuple[Path, Path]:
        return self.folder / f"{slot}.yaml", self.folder / f"{slot}.json"

    @property
    def session_file(self) -> Path:
        return self._paths(self.slot)[0]

    def write(self, session: Session, original: str | os.PathLike[str] | None) -> Path:
        """Write this window's recovery copy. Raises OSError when the disk refuses."""
        yaml_path, meta_path = self._paths(self.slot)
        _write_atomic(yaml_path, dumps_session(session, "BaseCal recovery copy").encode("utf-8"))
        meta = {"original": str(original) if original else None, "name": session.name, "pid": os.getpid(),
                "saved_at": _dt.datetime.now().astimezone().isoformat(timespec="seconds")}
        _write_atomic(meta_path, json.dumps(meta).encode("utf-8"))
        return yaml_path

    def clear(self) -> None:
        """Delete this window's recovery copy (after a save, or at a clean exit)."""
        for p in self._paths(self.slot):
            try:
                p.unlink()
            except (FileNotFoundError, NotADirectoryError):  # no copy there (the folder is gone, or is a file now)
                pass

    def release(self) -> None:
        """Clean exit: delete the copy and the lock."""
        self.clear()
        self._lock.unlock()
        for lock in self._held.values():
            lock.unlock()
        self._held.clear()

    def find_orphans(self) -> list[Recovery]:
        """Recovery copies of windows that are gone, newest first (their locks are now held here)."""
        slots = {p.stem for p in self.folder.glob("*.yaml")} - {self.slot}
        found = []
        for slot in slots:
            lock = self._held.get(slot) or self._lock_for(slot)
            if slot not in self._held:
                if not lock.tryLock(0):
                    continue  # its window is still running
                self._held[slot] = lock
            yaml_path, meta_path = self._paths(slot)
            try:
                meta = json.loads(meta_path.read_text(encoding="utf-8"))
            except (OSError, ValueError):
                meta = {}
            saved_at = meta.get("saved_at") or _dt.datetime.fromtimestamp(yaml_path.stat().st_mtime).astimezone().isoformat(timespec="seconds")
            found.append(Recovery(slot, yaml_path, Path(meta["original"]) if meta.get("original") else None, saved_at, meta.get("name") or ""))
        return sorted(found, key=lambda r: r.saved_at, reverse=True)

    def load(self, rec: Recovery) -> Session:
        """The recovered session. Raises SessionError if the copy is unreadable."""
        return load_session(rec.session_file)

    def discard(self, rec: Recovery) -> None:
        """Delete an orphan's files and its lock."""
        for p in self._paths(rec.slot):
            try:
                p.unlink()
            except FileNotFoundError:
                pass
        lock = self._held.pop(rec.slot, None)
        if lock is not None:
            lock.unlock()


class _Flag:
    """A threading.Event that can also be waited on until it is clear."""

    def __init__(self) -> None:
        self._cond = threading.Condition()
        self._set = False

    def set(self) -> None:
        with self._cond:
            self._set = True

    def clear(self) -> None:
        with self._cond:
            self._set = False
            self._cond.notify_all()

    def is_set(self) -> bool:
        return self._set

    def wait_clear(self, timeout_s: float) -> bool:
        with self._cond:
            return self._cond.wait_for(lambda: not self._set, timeout_s)


class _WriteJob(QRunnable):
    def __init__(self, store: RecoveryStore, session: Session, original: Path | None, ticket: int,
                 autosaver: Autosaver) -> None:
        super().__init__()
        self._store, self._session, self._original = store, session, original
        self._ticket, self._autosaver = ticket, autosaver

    def run(self) -> None:  # worker thread
        flag = self._autosaver._writing
        try:
            with collector_paused(freeze_after=False):
                path, exc = self._store.write(self._session, self._original), None
        except OSError as e:
            path, exc = None, e
        finally:
            flag.clear()
        try:
            self._autosaver._written.emit(self._ticket, path, exc)
        except RuntimeError:  # "Signal source has been deleted": the window closed meanwhile
            pass


def _touch_count(session: Session) -> int:
    return sum(len(a.touches) for p in session.positioners for a in p.axes) + sum(len(q.touches) for q in session.pairs)


class Autosaver(QObject):
    """Writes the document's session to the store ``delay_ms`` after the last edit.

    Signals
    -------
    saved(str)
        Path of the recovery copy just written.
    failed(str)
        The copy could not be written (the session itself is untouched).
    """

    saved = Signal(str)
    failed = Signal(str)
    _written = Signal(int, object, object)  # ticket, Path | None, OSError | None (from the worker)

    def __init__(self, document: SessionDocument, store: RecoveryStore, delay_ms: int = AUTOSAVE_DELAY_MS,
                 parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.doc = document
        self.store = store
        self.timer = QTimer(self)
        self.timer.setSingleShot(True)
        self.timer.setInterval(delay_ms)
        self.timer.timeout.connect(self._autosave)
        self._ticket = 0
        self._writing = _Flag()
        self._written.connect(self._on_written)
        document.contentChanged.connect(self._on_edit)
        document.sessionChanged.connect(self._on_edit)
        document.dirtyChanged.connect(self._on_dirty)

    @Slot()
    def _on_edit(self, *_: object) -> None:
        self.timer.start()

    @Slot(bool)
    def _on_dirty(self, dirty: bool) -> None:
        if not dirty:
            self.timer.stop()
            self.store.clear()  # saved (or undone back to the saved state): nothing to recover

    @Slot()
    def save_now(self) -> None:
        """Write the copy now (here, on the calling thread) if there are unsaved changes."""
        self.timer.stop()
        if not self.doc.dirty:
            return
        self.wait_written()  # a copy still being written in the background is older: it must not land after this one
        self._ticket += 1
        try:
            path = self.store.write(self.doc.session, self.doc.path)
        except OSError as exc:
            self._report(None, exc)
            return
        self._report(path, None)

    @Slot()
    def _autosave(self) -> None:
        """The pause after an edit is over: write the copy, a big session's on a worker thread.

        Writing a session of more than :data:`BACKGROUND_TOUCHES` touches (YAML) takes a good part of
        a second on the GUI thread; the worker writes a private copy of it (:func:`snapshot_session`,
        ~30 ms for 10,000 touches), so edits made meanwhile go into the next copy.
        """
        self.timer.stop()
        if not self.doc.dirty:
            return
        if _touch_count(self.doc.session) <= BACKGROUND_TOUCHES:
            self.save_now()
            return
        if self._writing.is_set():
            self.timer.start()  # one at a time: try again after a pause
            return
        self._ticket += 1
        self._writing.set()
        QThreadPool.globalInstance().start(_WriteJob(self.store, snapshot_session(self.doc.session), self.doc.path,
                                                     self._ticket, self))

    def _on_written(self, ticket: int, path: object, exc: object) -> None:
        if ticket != self._ticket:
            return  # a newer copy was written meanwhile (save_now)
        if not self.doc.dirty:
            self.store.clear()  # saved while it was being written: nothing to recover
            return
        self._report(path if isinstance(path, Path) else None, exc if isinstance(exc, OSError) else None)

    def _report(self, path: Path | None, exc: OSError | None) -> None:
        if exc is not None or path is None:
            _log.warning("recovery copy failed: %s", exc)
            self.failed.emit(tr("Recovery copy could not be written: {0}").format(error_text(exc) if exc else ""))
            return
        self.saved.emit(str(path))

    def wait_written(self, timeout_s: float = 30.0) -> bool:
        """Block until no copy is being written in the background (tests, and before closing); True when none is."""
        return self._writing.wait_clear(timeout_s)

    def close(self) -> None:
        """Clean exit: no recovery copy is left (a copy being written is waited for, then deleted)."""
        self.timer.stop()
        self.wait_written()
        self._ticket += 1
        self.store.release()
