"""The session document: the open session, its file, dirty flag and undo stack, and the signals of every change.

This is the one object that changes the session the GUI shows.  It knows
nothing of solving or widgets: undo commands (:mod:`calib_gui.session.undo`)
change it through its public primitives, which emit the row and structure
signals the table models and views follow.  Touch lists are named by a
:class:`ListRef` and resolved when used, so a structural undo (which swaps
in a copy of the session) leaves no command pointing at stale objects.
"""
from __future__ import annotations

import hashlib
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

from PySide6.QtCore import QObject, Signal
from PySide6.QtGui import QUndoCommand, QUndoStack

from calib_gui.tr import tr
from core.model.paths import SessionPath, pair_path, positioner_path, track_path
from core.model.session import PairTouch, Session, Touch, TrackTouch

AnyTouch = Touch | PairTouch | TrackTouch


@dataclass(frozen=True)
class ListRef:
    """A touch list of the session: one positioner axis (``kind='axis'``), one pair (``'pair'``) or the
    fixed-point touches of one track (``'track'``, ``index`` into ``session.tracks``)."""

    kind: str
    index: int
    axis: int = 0

    @cached_property
    def path(self) -> SessionPath:
        """The list's :class:`~core.model.paths.SessionPath` (an axis, a pair or a track)."""
        if self.kind == "track":
            return track_path(self.index)
        return positioner_path(self.index, self.axis) if self.kind == "axis" else pair_path(self.index)

    def resolve(self, session: Session) -> list[Any] | None:
        """The list itself, or None when the session has no such axis or pair.

        Indexed directly (as :meth:`SessionPath.resolve` does): a table asks for it at every cell it paints.
        """
        try:
            if self.kind == "axis":
                return session.positioners[self.index].axes[self.axis].touches
            if self.kind == "track":
                return session.tracks[self.index].touches
            return session.pairs[self.index].touches
        except IndexError:
            return None

    @property
    def where(self) -> str:
        """Session path as used in core problems: ``positioners[0].axes[1]``, ``pairs[2]`` or ``tracks[0]``."""
        return str(self.path)

    def touch_where(self, row: int) -> str:
        """Session path of touch ``row`` of this list: ``positioners[0].axes[1].touches[2]``."""
        return str(self.path.with_touch(row))


def get_field(touch: AnyTouch, name: str) -> Any:
    """Value of a field: ``label``, ``alignment``, ``enabled``, ``aligned_at`` or ``xyz.1``, ``joints.0``, ``master.2``..."""
    if "." in name:
        attr, i = name.split(".")
        values = getattr(touch, attr)
        k = int(i)
        return values[k] if k < len(values) else None
    return getattr(touch, name)


def set_field(touch: AnyTouch, name: str, value: Any) -> None:
    """Set a field named as in :func:`get_field` (lists grow with None as needed)."""
    if "." in name:
        attr, i = name.split(".")
        values = getattr(touch, attr)
        k = int(i)
        while len(values) <= k:
            values.append(None)
        values[k] = value
    else:
        setattr(touch, name, value)


def describe_where(session: Session, where: str) -> str:
    """A core problem location in the operator's words: ``positioners[0].axes[1]`` -> ``HBS150 / turn``."""
    found = SessionPath.split(where)
    if found is None:
        return where
    path = found[0]
    parts: list[str] = []
    try:
        if path.positioner is not None:
            pos = session.positioners[path.positioner]
            parts.append(pos.name)
            if path.axis is not None:
                axis = pos.axes[path.axis]
                parts.append(axis.name)
                if path.touch is not None:
                    parts.append(axis.touches[path.touch].label or tr("row {0}").format(path.touch + 1))
        elif path.track is not None:
            track = session.tracks[path.track]
            parts.append(tr("track of {0}").format(track.robot))
            if path.touch is not None:
                parts.append(track.touches[path.touch].label or tr("row {0}").format(path.touch + 1))
        else:
            pair = session.pairs[path.pair]  # type: ignore[index]
            parts.append(tr("pair {0}-{1}").format(pair.master, pair.slave))
            k = path.touch if path.touch is not None else path.check
            if k is not None:
                parts.append((pair.touches if path.touch is not None else pair.checks)[k].label or tr("row {0}").format(k + 1))
    except IndexError:
        return where
    return " / ".join(parts)


def file_signature(path: Path | None) -> tuple[int, int, str] | None:
    """``(size, mtime_ns, sha256)`` of a file, None when there is none."""
    if path is None:
        return None
    try:
        st = path.stat()
        return st.st_size, st.st_mtime_ns, hashlib.sha256(path.read_bytes()).hexdigest()
    except OSError:
        return None


class SessionDocument(QObject):
    """The open :class:`~core.model.session.Session` with its file path, dirty flag and undo stack.

    Signals
    -------
    pathsMoved()
        About to change in a way that moves touch paths (rows inserted or
        removed before the end, a structural replace): the session is still
        the old one when this is emitted.
    sessionChanged()
        The structure changed or a new session was loaded: rebuild views.
    sessionReplaced()
        A different session was loaded (:meth:`reset`).
    touchesChanged(ListRef, list[int])
        Fields of these rows changed.
    rowsAboutToBeInserted / rowsInserted(ListRef, first, last), rowsAboutToBeRemoved / rowsRemoved(...)
        Row-level changes, for the table models.
    contentChanged(str)
        The content changed by an edit, done, undone or redone: ``"touches"``,
        ``"rows"``, ``"structure"`` or ``"world"``.
    dirtyChanged(bool), fileChanged(str)
        Unsaved-changes flag; file path ("" for none).
    """

    pathsMoved = Signal()
    sessionChanged = Signal()
    sessionReplaced = Signal()
    touchesChanged = Signal(object, object)
    rowsAboutToBeInserted = Signal(object, int, int)
    rowsInserted = Signal(object, int, int)
    rowsAboutToBeRemoved = Signal(object, int, int)
    rowsRemoved = Signal(object, int, int)
    contentChanged = Signal(str)
    dirtyChanged = Signal(bool)
    fileChanged = Signal(str)

    def __init__(self, session: Session, path: str | Path | None = None, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._session = session
        self._path: Path | None = Path(path) if path else None
        self._stack = QUndoStack(self)
        self._stack.cleanChanged.connect(self._emit_dirty)
        self._force_dirty = False
        self._disk = file_signature(self._path)  # the file as loaded / last saved: see changed_on_disk

    # ------------------------------------------------------------ state
    @property
    def session(self) -> Session:
        return self._session

    @property
    def path(self) -> Path | None:
        return self._path

    @property
    def undo_stack(self) -> QUndoStack:
        return self._stack

    @property
    def dirty(self) -> bool:
        return self._force_dirty or not self._stack.isClean()

    def changed_on_disk(self) -> bool:
        """Whether the file was changed by someone else since it was loaded or saved here (its content hash differs).

        A file that is gone is not a conflict (saving writes it again).
        """
        now = file_signature(self._path)
        return self._disk is not None and now is not None and now[2] != self._disk[2]

    def touches(self, ref: ListRef) -> list[Any]:
        """The touch list ``ref`` names ([] when the session has none)."""
        return ref.resolve(self._session) or []

    def _emit_dirty(self, *_: Any) -> None:
        self.dirtyChanged.emit(self.dirty)

    # ------------------------------------------------------------ whole session
    def reset(self, session: Session, path: str | Path | None = None, dirty: bool = False) -> None:
        """Load another session (no undo: the stack is cleared)."""
        self._stack.clear()
        self.pathsMoved.emit()
        self._session = session
        self._path = Path(path) if path else None
        self._disk = file_signature(self._path)
        self._force_dirty = dirty
        self._stack.setClean()
        self.sessionChanged.emit()
        self.sessionReplaced.emit()
        self.fileChanged.emit(str(self._path or ""))
        self._emit_dirty()

    def mark_saved(self, path: str | Path | None = None) -> None:
        """The session is now what is in ``path`` (default: its file): not dirty."""
        if path is not None:
            self._path = Path(path)
        self._disk = file_signature(self._path)
        self._force_dirty = False
        self._stack.setClean()
        self.fileChanged.emit(str(self._path or ""))
        self._emit_dirty()

    def push(self, command: QUndoCommand) -> None:
        """Run a command and put it on the undo stack."""
        self._stack.push(command)

    # ------------------------------------------------------------ primitives (the undo commands call these)
    def set_fields(self, ref: ListRef, changes: Sequence[tuple[int, str, Any]]) -> list[tuple[int, str, Any]]:
        """Set touch fields ``[(row, field, value)]``; returns the old values in the same form."""
        touches = self.touches(ref)
        old = []
        for row, name, value in changes:
            old.append((row, name, get_field(touches[row], name)))
            set_field(touches[row], name, value)
        self.touchesChanged.emit(ref, sorted({r for r, _, _ in changes}))
        self.contentChanged.emit("touches")
        return old

    def insert_rows(self, ref: ListRef, row: int, touches: list[Any]) -> None:
        """Insert ``touches`` at ``row`` of the list ``ref``."""
        target = ref.resolve(self._session)
        if target is None or not touches:
            return
        if row < len(target):
            self.pathsMoved.emit()  # the touch paths after ``row`` move (appending moves none)
        self.rowsAboutToBeInserted.emit(ref, row, row + len(touches) - 1)
        target[row:row] = touches
        self.rowsInserted.emit(ref, row, row + len(touches) - 1)
        self.contentChanged.emit("rows")

    def remove_rows(self, ref: ListRef, row: int, count: int) -> list[Any]:
        """Remove ``count`` rows from ``row`` of the list ``ref``; returns them."""
        target = ref.resolve(self._session)
        if target is None or count <= 0:
            return []
        if row + count < len(target):
            self.pathsMoved.emit()  # the touch paths after the removed rows move
        self.rowsAboutToBeRemoved.emit(ref, row, row + count - 1)
        removed = target[row:row + count]
        del target[row:row + count]
        self.rowsRemoved.emit(ref, row, row + count - 1)
        self.contentChanged.emit("rows")
        return removed

    def replace_session(self, session: Session) -> None:
        """Swap in an edited session (a structural edit or its undo)."""
        self.pathsMoved.emit()
        self._session = session
        self.sessionChanged.emit()
        self.contentChanged.emit("structure")

    def set_world(self, world: str | None) -> None:
        """Make ``world``'s base the world (None: the first robot)."""
        self._session.world = world
        self.contentChanged.emit("world")


__all__ = ["AnyTouch", "ListRef", "SessionDocument", "describe_where", "get_field", "set_field"]
