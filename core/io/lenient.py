"""Open a session file whose touches hold bad values, so they can be fixed where they are.

:func:`core.io.session_file.load_session` refuses a file at its first problem,
which is right for the CLI but leaves a GUI user unable to open (and so to
fix) a file with one mistyped coordinate.  :func:`load_session_lenient` reads
the same file with the same loader; each time the loader refuses a *value of a
touch* (a coordinate, joint or track value that is not a finite number, an unknown
alignment, an ``enabled`` that is not true/false, a coordinate list of the
wrong length) it reads that value as missing (``null``; ``visual``; ``true``)
in its copy of the text, notes a :class:`CellMark` with the loader's own
message, and reads again.  The file itself is never written.

Everything else (not YAML, not a BaseCal session, a wrong structure, a bad
unit) is still refused with the loader's one-line :class:`~core.errors.SessionError`.
"""
from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass
from pathlib import Path

import yaml

from core.errors import SessionError
from core.io.safe_read import read_limited
from core.io.session_file import loads_session
from core.model.paths import SessionPath
from core.model.session import Session
from core.note import Note

#: At most this many values are read as missing before the file is refused after all.
MAX_MARKS = 500
#: The fields of a touch whose bad value is read as missing.
_TOUCH_FIELDS = frozenset({"joints", "xyz", "master", "slave", "track", "alignment", "enabled", "label", "feature"})
_STEP = re.compile(r"([^.\[\]]+)|\[(\d+)\]")
_DEFAULTS = {"alignment": "visual", "enabled": "true", "label": "''", "feature": "null", "track": "null"}


@dataclass(frozen=True)
class CellMark:
    """A value of the file read as missing: touch ``where``, field ``key`` (``xyz.0``, ``alignment``), and why."""

    where: str
    key: str
    message: str


def _node_at(root: yaml.Node, path: str) -> yaml.Node | None:
    node: yaml.Node | None = root
    for name, index in _STEP.findall(path):
        if node is None:
            return None
        if name and isinstance(node, yaml.MappingNode):
            node = next((v for k, v in node.value if isinstance(k, yaml.ScalarNode) and k.value == name), None)
        elif index and isinstance(node, yaml.SequenceNode) and int(index) < len(node.value):
            node = node.value[int(index)]
        else:
            return None
    return node


def _is_number(node: yaml.Node) -> bool:
    if not isinstance(node, yaml.ScalarNode):
        return False
    try:
        value = yaml.safe_load(node.value) if node.style is None else node.value
    except yaml.YAMLError:
        return False
    return value is None or (isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value))


def _touch_field(where: str) -> tuple[str, str] | None:
    """``(touch path, field)`` of a touch's field path (``pairs[0].touches[2].slave``), None for anything else."""
    found = SessionPath.split(where)
    if found is None or found[0].touch is None or not found[1].startswith("."):
        return None
    field = found[1][1:]
    return (str(found[0]), field) if field in _TOUCH_FIELDS else None


def _fix(text: str, exc: SessionError) -> tuple[str, list[CellMark]] | None:
    """The text with the value ``exc`` names read as missing, and its marks (None: not a touch value)."""
    found = _touch_field(exc.field or "")
    if found is None:
        return None
    try:
        root = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.YAMLError:
        return None
    node = _node_at(root, exc.field) if root is not None else None
    if node is None:
        return None
    touch, field = found
    line = node.start_mark.line + 1
    edits: list[tuple[int, int, str]] = []
    marks: list[CellMark] = []
    if field in _DEFAULTS:
        edits.append((node.start_mark.index, node.end_mark.index, _DEFAULTS[field]))
        marks.append(CellMark(touch, field, Note("line {0}: {1}", line, exc.problem)))
    elif not isinstance(node, yaml.SequenceNode):
        n = 3 if field != "joints" else 0
        if not n:
            return None
        edits.append((node.start_mark.index, node.end_mark.index, "[null, null, null]"))
        marks += [CellMark(touch, f"{field}.{i}", Note("line {0}: {1}", line, exc.problem)) for i in range(3)]
    else:
        for i, item in enumerate(node.value):
            if not _is_number(item):
                shown = item.value if isinstance(item, yaml.ScalarNode) else Note("a list or mapping")
                edits.append((item.start_mark.index, item.end_mark.index, "null"))
                marks.append(CellMark(touch, f"{field}.{i}", Note("line {0}: '{1}' is not a finite number", item.start_mark.line + 1, shown)))
        if not edits and field != "joints" and len(node.value) != 3:
            values = [text[v.start_mark.index:v.end_mark.index] for v in node.value[:3]]
            values += ["null"] * (3 - len(values))
            edits.append((node.start_mark.index, node.end_mark.index, "[" + ", ".join(values) + "]"))
            marks += [CellMark(touch, f"{field}.{i}", Note("line {0}: {1}", line, exc.problem)) for i in range(3)]
    if not edits:
        return None
    for start, end, new in sorted(edits, reverse=True):
        text = text[:start] + new + text[end:]
    return text, marks


def loads_session_lenient(text: str, file: str = "<session>") -> tuple[Session, list[CellMark]]:
    """Session text read with its bad touch values as missing, and the marks saying which and why.

    Raises
    ------
    SessionError
        For anything that is not a touch value (the loader's own one-line message).
    """
    marks: list[CellMark] = []
    while True:
        try:
            return loads_session(text, file), marks
        except SessionError as exc:
            fixed = _fix(text, exc) if len(marks) < MAX_MARKS else None
            if fixed is None:
                raise
            text, new = fixed
            marks += new


def load_session_lenient(path: str | os.PathLike[str]) -> tuple[Session, list[CellMark]]:
    """:func:`loads_session_lenient` of a file (read only; errors name its base name, as the loader's do)."""
    p = Path(path)
    data = read_limited(p)  # regular files of bounded size only: a FIFO must not block the GUI
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        return loads_session(data, p.name), []  # the loader's own 'not UTF-8' message
    return loads_session_lenient(text, p.name)


__all__ = ["MAX_MARKS", "CellMark", "load_session_lenient", "loads_session_lenient"]
