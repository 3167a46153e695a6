"""Yaskawa DX100/DX200/YRC1000: user frames in ``UFRAME.CND``.

One block per frame (CRLF line ends in controller files)::

    //UFRAME 2
    ///NAME TABLE
    ///TOOL 0
    ///GROUP 1,0,0,... (32 values)
    ///PULSE
    ////RORG C000=0,0,0,0,0,0
    ////RXX C001=0,0,0,0,0,0
    ////RXY C002=0,0,0,0,0,0
    ////BUSER 2139.407,337.361,-69.060,51.8855,0.1512,-89.5443

``BUSER`` is the frame in the robot frame: X, Y, Z in mm (3 decimals), Rx, Ry, Rz in deg
(4 decimals, fixed X-Y-Z, ``yaskawa_rxyz``).  The ``RORG``/``RXX``/``RXY`` pulses are where the
three points were taught; a computed frame writes zeros (as offline tools do).  The format has no
comment lines, so the controller a file is for is in its file name (see :func:`file_name`).
"""
from __future__ import annotations

import re
from collections.abc import Sequence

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
    NoFramesError,
    check_transform,
    fmt,
    found,
    number_frames,
)

MM_DIGITS = 3
DEG_DIGITS = 4
MAX_UFRAMES = 63
NAME_LEN = 16


def namer() -> Namer:
    """Frame names: upper-case ASCII letters, digits, ``_``, at most 16 characters."""
    return Namer(NAME_LEN, allowed="A-Z0-9_", upper=True, what="Yaskawa frame name")


def buser(T: ArrayLike) -> str:
    """``x,y,z,rx,ry,rz`` (mm 3 decimals, deg 4 decimals)."""
    T = check_transform(T)
    rot = convention_from_matrix("yaskawa_rxyz", T[:3, :3])
    return ",".join([fmt(v, MM_DIGITS) for v in T[:3, 3]] + [fmt(v, DEG_DIGITS) for v in rot])


def file_name(robot: str) -> str:
    """``UFRAME_<robot>.CND``: rename to ``UFRAME.CND`` on the controller's media."""
    return f"UFRAME_{Namer(24, what='Yaskawa file name').get(robot)}.CND"


def write_uframe_cnd(frames: Sequence[Frame], robot: str = "", tool: int = 0, group: int = 1,
                     max_frames: int = MAX_UFRAMES, newline: str = "\r\n") -> str:
    """``UFRAME.CND`` blocks for ``frames`` (robot frame, mm); ``Frame.number`` or the next free one.

    Parameters
    ----------
    frames : user frames in the robot frame, mm
    robot : unused in the text (the format has no comments): see :func:`file_name`
    tool : the ``///TOOL`` number recorded with the frame
    group : the first ``///GROUP`` value (robot group)
    max_frames : user frames of this controller
    """
    names = namer()
    out: list[str] = []
    for f, n in zip(frames, number_frames(frames, 1, max_frames, "UFRAME")):
        out += [f"//UFRAME {n}", f"///NAME {names.get(f.name)}", f"///TOOL {int(tool)}",
                "///GROUP " + ",".join([str(int(group))] + ["0"] * 31), "///PULSE",
                "////RORG C000=0,0,0,0,0,0", "////RXX C001=0,0,0,0,0,0", "////RXY C002=0,0,0,0,0,0",
                f"////BUSER {buser(check_transform(f.transform, f.name))}"]
    return newline.join(out) + newline


_BUSER = re.compile(rf"^(?P<head>\s*/+BUSER\s+)(?P<v>{NUM}(?:\s*,\s*{NUM}){{5}})\s*$", re.IGNORECASE)


def read_entries(text: str, file: str = "<text>") -> list[Entry]:
    """Every ``//UFRAME n`` block's ``BUSER`` frame; key ``UFRAME n``, label its ``///NAME``."""
    out: list[Entry] = []
    number, name, seen = None, "", False
    offset = 0
    for lineno, raw in enumerate(text.splitlines(keepends=True), start=1):
        start, offset = offset, offset + len(raw)
        line = raw.rstrip("\r\n")
        if m := re.match(r"^//UFRAME\s+(\d+)\s*$", line):
            if number is not None and not seen:
                raise ControllerFileError(Note("//UFRAME {0} has no ////BUSER line", number), file, lineno, "////BUSER x,y,z,rx,ry,rz")
            number, name, seen = int(m.group(1)), "", False
        elif line.startswith("//UFRAME"):
            raise ControllerFileError(Note("cannot read {0!r}", line[:40]), file, lineno, "//UFRAME <number>")
        elif m := re.match(r"^///NAME\s?(.*)$", line):
            name = m.group(1).strip()
        elif re.match(r"^\s*/+BUSER", line, re.IGNORECASE):
            b = _BUSER.match(line)
            if number is None or not b:
                raise ControllerFileError(Note("cannot read {0!r}", line.strip()[:60]), file, lineno,
                                          Note("////BUSER x,y,z,rx,ry,rz after //UFRAME n"))
            v = [float(t) for t in b.group("v").split(",")]
            T = make_transform(matrix_from_convention("yaskawa_rxyz", v[3:]), v[:3])
            out.append(Entry(f"UFRAME {number}", T, lineno, start + b.start("v"), start + b.end("v"), name, file))
            seen = True
    if number is not None and not seen:
        raise ControllerFileError(Note("//UFRAME {0} has no ////BUSER line", number), file, None, "////BUSER x,y,z,rx,ry,rz")
    if not out and text.strip():
        raise NoFramesError(Note("no //UFRAME block"), file, 1, Note("//UFRAME n blocks"))
    return found(out, file, Note("//UFRAME n blocks"))


def parse(text: str, file: str = "<text>") -> dict[str, Transform]:
    """``{"UFRAME n": T}`` (mm)."""
    return {e.key: e.transform for e in read_entries(text, file)}
