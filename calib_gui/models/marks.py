"""Cells marked as holding a bad value of the opened file (see :mod:`core.io.lenient`).

A mark belongs to a touch object, not to a row number, so it stays on its
touch when rows are added or removed above it; it goes when a value is typed
into its cell (or the session is replaced).  The point table models paint a
marked cell red with the mark's message as its tooltip.
"""
from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from core.errors import BaseCalError
from core.io.lenient import CellMark, load_session_lenient
from core.model.paths import SessionPath
from core.model.session import Session


class CellMarks:
    """Marks of one session: ``{id(touch): (touch, {field key: message})}``."""

    def __init__(self) -> None:
        self.session: Session | None = None
        self._marks: dict[int, tuple[Any, dict[str, str]]] = {}

    def set(self, session: Session, marks: list[CellMark]) -> None:
        """Mark ``session``'s cells (replacing any earlier marks)."""
        self.session = session
        self._marks = {}
        for mark in marks:
            touch = _touch(session, mark.where)
            if touch is not None:
                self._marks.setdefault(id(touch), (touch, {}))[1][mark.key] = mark.message

    def message(self, session: Session, touch: Any, key: str) -> str:
        """The mark on ``touch``'s field ``key`` ('' if none)."""
        if session is not self.session:
            return ""
        entry = self._marks.get(id(touch))
        return entry[1].get(key, "") if entry is not None and entry[0] is touch else ""

    def clear(self, touch: Any, keys: list[str]) -> None:
        entry = self._marks.get(id(touch))
        if entry is not None and entry[0] is touch:
            for k in keys:
                entry[1].pop(k, None)

    def count(self) -> int:
        return sum(len(fields) for _, fields in self._marks.values())


def _touch(session: Session, where: str) -> Any:
    """The touch ``where`` names (an axis's, a pair's or a track's), None when it names none."""
    try:
        path = SessionPath.parse(where)
        return path.resolve(session) if path.touch is not None else None
    except (ValueError, IndexError):
        return None


#: The marks of the session on screen (one application, one document).
MARKS = CellMarks()



def open_marked(ctl: Any, path: str | Path, report: Callable[[str], None]) -> bool:
    """Open ``path`` with its bad touch values marked (after the strict loader refused it).

    Returns False, changing nothing, when the file has problems other than touch
    values (the caller then shows the loader's one-line message).  The document
    is left unsaved: the file is unchanged until the operator saves.
    """
    try:
        session, marks = load_session_lenient(path)
    except BaseCalError:
        return False
    if not marks:
        return False
    MARKS.set(session, marks)
    ctl.set_session(session, path, dirty=True)
    n = len(marks)
    report(f"Opened {Path(path).name} with {n} bad value{'s' if n > 1 else ''} marked red: type new values, then save "
           "(the file is unchanged until then)")
    return True


__all__ = ["MARKS", "CellMarks", "open_marked"]
