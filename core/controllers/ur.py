"""Universal Robots: a URScript program with one global pose per frame.

``def basecal_frames():`` ... ``global name=p[x,y,z,rx,ry,rz]`` ... ``end``; poses in **metres**
and a rotation vector in **rad** (axis times angle), relative to the robot base.  ``#`` starts a
comment.  See docs/controllers.md.
"""
from __future__ import annotations

import re
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from core.geometry.poses import convention_from_matrix, matrix_from_convention
from core.geometry.transforms import Transform, make_transform
from core.note import Note

from .common import (
    NUM,
    ControllerFileError,
    Entry,
    Frame,
    Namer,
    check_transform,
    comment_text,
    fmt,
    found,
    header_lines,
    unique_names,
)

M_DIGITS = 10
RAD_DIGITS = 12
IDENT_LEN = 32
KEYWORDS = {"def", "end", "global", "if", "else", "elif", "while", "for", "return", "thread", "run", "kill",
            "and", "or", "not", "xor", "True", "False", "p", "local", "halt", "break", "continue", "pass", "sec"}


class _URNamer(Namer):
    def _make(self, name: str, force_hash: bool = False) -> str:
        ident = super()._make(name, force_hash)
        return super()._make(name, True) if ident in KEYWORDS else ident


def namer() -> Namer:
    """URScript identifiers: ASCII letters, digits, ``_``, starting with a letter, not a keyword."""
    return _URNamer(IDENT_LEN, what="URScript name")


def pose(T: ArrayLike) -> str:
    """``p[x,y,z,rx,ry,rz]`` (m, rad)."""
    T = check_transform(T)
    rv = convention_from_matrix("ur_rotvec", T[:3, :3])
    return "p[" + ",".join([fmt(v / 1000.0, M_DIGITS) for v in T[:3, 3]] + [fmt(v, RAD_DIGITS) for v in rv]) + "]"


def write_script(frames: Sequence[Frame], robot: str, program: str = "basecal_frames",
                 header: Sequence[str] = (), newline: str = "\n") -> str:
    """The program; each frame's real name is in a ``#`` comment above its variable.

    Parameters
    ----------
    frames : poses in the robot base, mm (written in metres)
    robot : the robot whose controller runs it (named in the header)
    program : the ``def`` name (made a URScript identifier)
    """
    names = namer()
    unique_names(f.name for f in frames)
    out = header_lines(robot, [*header, "metres, rotation vector in rad, relative to the robot base"], "# ", 200, "")
    out.append(f"def {names.get(program)}():")
    for f in frames:
        out += [f"  # {comment_text(f.name, 200)}", f"  global {names.get(f.name)}={pose(f.transform)}"]
    out.append("end")
    return newline.join(out) + newline


_ASSIGN = re.compile(r"^(?P<head>\s*(?:global\s+)?(?P<name>[A-Za-z_]\w*)\s*=\s*)p\s*\[(?P<v>.*)\]\s*$")
_SIX = re.compile(rf"^\s*{NUM}\s*(?:,\s*{NUM}\s*){{5}}$")


def read_entries(text: str, file: str = "<text>") -> list[Entry]:
    """Every ``name=p[...]`` with six numbers (``global`` or not); key = the variable, mm."""
    out: list[Entry] = []
    offset = 0
    for lineno, raw in enumerate(text.splitlines(keepends=True), start=1):
        start, offset = offset, offset + len(raw)
        line = raw.rstrip("\r\n").split("#", 1)[0]
        m = _ASSIGN.match(line)
        if not m:
            if re.search(r"=\s*p\s*\[", line):
                raise ControllerFileError(Note("cannot read {0!r}", line.strip()[:60]), file, lineno, "name=p[x,y,z,rx,ry,rz]")
            continue
        if not _SIX.match(m.group("v")):
            if re.fullmatch(r"[\s\d.,eE+-]*", m.group("v")):
                raise ControllerFileError(Note("pose {0} does not have six numbers", m.group('name')), file, lineno,
                                          "p[x,y,z,rx,ry,rz]")
            continue  # an expression such as p[a[0],...]: not a constant frame
        v = [float(t) for t in m.group("v").split(",")]
        T = make_transform(matrix_from_convention("ur_rotvec", v[3:]), np.array(v[:3]) * 1000.0)
        out.append(Entry(m.group("name"), T, lineno, start + m.end("head"), start + len(line.rstrip()), "", file))
    return found(out, file, "name=p[x,y,z,rx,ry,rz]")


def parse(text: str, file: str = "<text>") -> dict[str, Transform]:
    """``{name: T}`` (mm)."""
    return {e.key: e.transform for e in read_entries(text, file)}
