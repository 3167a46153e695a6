"""FANUC R-30iA/iB: a TP program (``.LS``) that sets user frames through a position register.

The program has the sections of a backup's ``.LS`` files: ``/PROG``, ``/ATTR`` (OWNER, COMMENT,
PROG_SIZE, CREATE, MODIFIED, FILE_NAME, VERSION, LINE_COUNT, MEMORY_SIZE, PROTECT, TCD,
DEFAULT_GROUP, CONTROL_CODE), ``/MN`` with numbered lines ``   1:  stmt ;``, ``/POS``, ``/END``.
Each frame: ``PR[m:comment]=LPOS``, ``PR[m]=PR[m]-PR[m]`` (zero, keeps group and config),
``PR[m,1]=x`` ... ``PR[m,6]=r`` (mm, W,P,R deg, fixed X-Y-Z), ``UFRAME[n]=PR[m]``.  A negative
constant is written ``(-20.5)`` as the TP editor shows it.  See docs/controllers.md.
"""
from __future__ import annotations

import re
import textwrap
from collections.abc import Sequence
from datetime import datetime, timezone

from numpy.typing import ArrayLike

from core.geometry.poses import convention_from_matrix, matrix_from_convention
from core.geometry.transforms import Transform, make_transform
from core.note import Note

from .common import (
    NUM,
    ControllerFileError,
    ControllerNameError,
    Entry,
    Frame,
    Namer,
    NoFramesError,
    check_transform,
    comment_text,
    fmt,
    found,
    line_of,
    number_frames,
)

MM_DIGITS = 6
DEG_DIGITS = 7
MAX_UFRAMES = 9  # UFRAME[1..9] on a standard controller ($SCR.$MAXNUMUFRAM)
REMARK_LEN = 32
PROG_COMMENT_LEN = 16
REG_COMMENT_LEN = 16
_REMARK_FORBIDDEN = ';"'  # ';' ends a TP line


def program_namer(name_len: int = 8) -> Namer:
    """Program names: upper-case letters, digits, ``_``, starting with a letter (8 on older controllers)."""
    return Namer(name_len, allowed="A-Z0-9_", upper=True, fallback="BC", what="FANUC program name")


def value(v: float, digits: int) -> str:
    """A TP constant: a negative one in parentheses, ``(-20.5)``."""
    text = fmt(v, digits)
    return f"({text})" if text.startswith("-") else text


def _reg_comment(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9 _.-]", "_", comment_text(text, REG_COMMENT_LEN))[:REG_COMMENT_LEN].strip()


def _remarks(text: str, max_len: int = 3 * REMARK_LEN) -> list[str]:
    """``text`` as remark lines of at most 32 characters (at most ``max_len`` in all)."""
    return textwrap.wrap(comment_text(text, max_len, _REMARK_FORBIDDEN), REMARK_LEN) or [""]


def write_program(frames: Sequence[Frame], robot: str, program: str = "BCFRAMES", pr: int = 50,
                  max_uframes: int = MAX_UFRAMES, header: Sequence[str] = (), group: int = 1,
                  when: datetime | None = None, name_len: int = 8, newline: str = "\r\n") -> str:
    """A TP program setting ``UFRAME[n]`` of each frame (``Frame.number``, else the next free one).

    Parameters
    ----------
    frames : user frames in the robot's world frame, mm
    robot : the robot whose controller runs the program (named in the remarks)
    pr : position register used (overwritten)
    max_uframes : user frames of this controller; a higher number is an error
    when : CREATE/MODIFIED time (default now, UTC)
    """
    if not 1 <= group <= 5:
        raise ValueError("motion group must be 1..5")
    numbers = number_frames(frames, 1, max_uframes, "UFRAME")
    name = program_namer(name_len).get(program)
    body = [f"!{r}" for t in (f"BaseCal frames for the controller of robot {robot}", *header) for r in _remarks(t)]
    body.append(f"!PR[{pr}] is overwritten")
    for f, n in zip(frames, numbers):
        T = check_transform(f.transform, f.name)
        vals = list(T[:3, 3]) + convention_from_matrix("fanuc_wpr", T[:3, :3])
        body += [f"!{r}" for r in _remarks(f"UFRAME[{n}] {f.name}")]
        if f.carrier:
            body += [f"!{r}" for r in _remarks(f"relative to the flange of {f.carrier}")]
        body += [f"PR[{pr}:{_reg_comment('BaseCal')}]=LPOS", f"PR[{pr}]=PR[{pr}]-PR[{pr}]"]
        body += [f"PR[{pr},{i + 1}]={value(v, MM_DIGITS if i < 3 else DEG_DIGITS)}" for i, v in enumerate(vals)]
        body.append(f"UFRAME[{n}]=PR[{pr}]")
    stamp = (when or datetime.now(timezone.utc)).strftime("DATE %y-%m-%d  TIME %H:%M:%S")
    groups = ",".join("1" if g == group else "*" for g in range(1, 6))
    lines = [f"/PROG  {name}", "/ATTR", "OWNER\t\t= MNEDITOR;",
             f'COMMENT\t\t= "{_reg_comment("BaseCal " + robot)[:PROG_COMMENT_LEN]}";',
             "PROG_SIZE\t= 0;", f"CREATE\t\t= {stamp};", f"MODIFIED\t= {stamp};", f"FILE_NAME\t= {name};",
             "VERSION\t\t= 0;", f"LINE_COUNT\t= {len(body)};", "MEMORY_SIZE\t= 0;", "PROTECT\t\t= READ_WRITE;",
             "TCD:  STACK_SIZE\t= 0,", "      TASK_PRIORITY\t= 50,", "      TIME_SLICE\t= 0,",
             "      BUSY_LAMP_OFF\t= 0,", "      ABORT_REQUEST\t= 0,", "      PAUSE_REQUEST\t= 0;",
             f"DEFAULT_GROUP\t= {groups};", "CONTROL_CODE\t= 00000000 00000000;", "/MN"]
    lines += [f"{i + 1:4d}:  {stmt} ;" for i, stmt in enumerate(body)]
    lines += ["/POS", "/END"]
    return newline.join(lines) + newline


# -- reading -------------------------------------------------------------------------------------

_LINE = re.compile(r"^\s*\d*\s*:(?P<stmt>.*?);\s*$")
_REG = r"PR\[\s*(?P<r>\d+)\s*(?::[^\]]*)?\]"
_ELEM = re.compile(rf"^\s*PR\[\s*(?P<r>\d+)\s*,\s*(?P<i>\d+)\s*(?::[^\]]*)?\]\s*=\s*(?P<v>\(\s*{NUM}\s*\)|{NUM})\s*$")
_POS = re.compile(rf"P\[(?P<n>\d+)(?::[^\]]*)?\]\s*\{{.*?X\s*=\s*(?P<x>{NUM})\s*mm\s*,\s*Y\s*=\s*(?P<y>{NUM})\s*mm\s*,"
                  rf"\s*Z\s*=\s*(?P<z>{NUM})\s*mm\s*,\s*W\s*=\s*(?P<w>{NUM})\s*deg\s*,\s*P\s*=\s*(?P<p>{NUM})\s*deg\s*,"
                  rf"\s*R\s*=\s*(?P<rr>{NUM})\s*deg.*?\}};", re.DOTALL)


def _num(text: str) -> float:
    return float(text.strip().strip("()"))


def _positions(text: str) -> dict[int, list[float]]:
    at = text.find("/POS")
    if at < 0:
        return {}
    return {int(m.group("n")): [float(m.group(k)) for k in ("x", "y", "z", "w", "p", "rr")]
            for m in _POS.finditer(text, at)}


def read_entries(text: str, file: str = "<text>") -> list[Entry]:
    """The user frames a TP program sets (``UFRAME[n]=PR[m]``), running its PR assignments.

    ``PR[m]=P[k]`` takes the position from ``/POS``; a UFRAME from a register that was not fully set
    in the program (e.g. read from the robot) is an error naming the line."""
    if not re.search(r"^/PROG\b", text, re.MULTILINE) or not re.search(r"^/MN\b", text, re.MULTILINE):
        raise ControllerFileError(Note("not a TP program"), file, 1, Note("/PROG and /MN sections"))
    pos = _positions(text)
    regs: dict[int, list[float | None]] = {}
    spans: dict[int, list[tuple[int, int] | None]] = {}
    out: list[Entry] = []
    offset, in_mn = 0, False
    for lineno, raw in enumerate(text.splitlines(keepends=True), start=1):
        start, offset = offset, offset + len(raw)
        line = raw.rstrip("\r\n")
        if line.startswith("/"):
            in_mn = line.startswith("/MN")
            continue
        m = _LINE.match(line) if in_mn else None
        if not m:
            continue
        stmt = m.group("stmt").strip()
        s0 = start + m.start("stmt") + (len(m.group("stmt")) - len(m.group("stmt").lstrip()))
        if stmt.startswith("!") or not stmt.startswith(("PR[", "UFRAME[")):
            continue
        if e := _ELEM.match(stmt):
            r, i = int(e.group("r")), int(e.group("i"))
            if not 1 <= i <= 6:
                raise ControllerFileError(Note("PR[{0},{1}] is not a Cartesian element", r, i), file, lineno, "PR[m,1..6]")
            regs.setdefault(r, [None] * 6)[i - 1] = _num(e.group("v"))
            spans.setdefault(r, [None] * 6)[i - 1] = (s0 + e.start("v"), s0 + e.end("v"))
        elif e := re.fullmatch(r"PR\[\s*(?P<r>\d+)\s*,\s*(?P<i>\d+)\s*(?::[^\]]*)?\]\s*=.*", stmt):
            # an element set from a register or an expression (PR[52,1]=R[100]): unknown from here on
            r, i = int(e.group("r")), int(e.group("i"))
            if 1 <= i <= 6 and r in regs:
                regs[r][i - 1], spans[r][i - 1] = None, None
        elif a := re.fullmatch(rf"{_REG}\s*=\s*(?P<src>.+)", stmt):
            r, src = int(a.group("r")), a.group("src").replace(" ", "")
            if re.fullmatch(rf"PR\[{r}(?::[^\]]*)?\]-PR\[{r}(?::[^\]]*)?\]", src):
                regs[r], spans[r] = [0.0] * 6, [None] * 6
            elif p := re.fullmatch(r"P\[(\d+)(?::[^\]]*)?\]", src):
                if int(p.group(1)) not in pos:
                    raise ControllerFileError(Note("P[{0}] is not in /POS", p.group(1)), file, lineno, Note("a Cartesian P[n] in /POS"))
                regs[r], spans[r] = list(pos[int(p.group(1))]), [None] * 6
            else:  # LPOS, JPOS, an expression: unknown until set element by element
                regs[r], spans[r] = [None] * 6, [None] * 6
        elif u := re.fullmatch(rf"UFRAME\[\s*(?P<n>\d+)\s*\]\s*=\s*{_REG}", stmt):
            r = int(u.group("r"))
            vals = regs.get(r)
            if vals is None or any(v is None for v in vals):
                raise ControllerFileError(Note("UFRAME[{0}] is set from PR[{1}], which the program does not set", u.group('n'), r),
                                          file, lineno, Note("PR[{0},1..6] or PR[{0}]=P[n] before it", r))
            T = make_transform(matrix_from_convention("fanuc_wpr", vals[3:]), vals[:3])
            parts = tuple(spans[r]) if all(spans[r]) else ()
            out.append(Entry(f"UFRAME[{u.group('n')}]", T, lineno, start, offset, "", file, parts))
    return found(out, file, Note("UFRAME[n]=PR[m] in /MN"))


def parse(text: str, file: str = "<text>") -> dict[str, Transform]:
    """``{"UFRAME[n]": T}`` of :func:`read_entries` (mm)."""
    return {e.key: e.transform for e in read_entries(text, file)}


def patch_parts(T: ArrayLike) -> list[str]:
    """The six constants for ``PR[m,1..6]`` of ``T``."""
    T = check_transform(T)
    vals = list(T[:3, 3]) + convention_from_matrix("fanuc_wpr", T[:3, :3])
    return [value(v, MM_DIGITS if i < 3 else DEG_DIGITS) for i, v in enumerate(vals)]


def check_uframe(number: int, max_uframes: int = MAX_UFRAMES) -> None:
    """Raise :class:`ControllerNameError` when ``number`` is not a user frame of the controller."""
    if not 1 <= number <= max_uframes:
        raise ControllerNameError(Note("UFRAME[{0}] does not exist on this controller", number), expected=Note("{0}..{1}", 1, max_uframes))



# -- SYSFRAME.VA (a backup's listing of $MNUFRAME) -----------------------------------------------

_VA_HEAD = re.compile(r"^\[\*SYSTEM\*\]\$MNUFRAME\s.*ARRAY\[\s*(\d+)\s*,\s*(\d+)\s*\]\s+OF\s+POSITION", re.MULTILINE)
_VA_ELEM = re.compile(r"^\s*\[(\d+),(\d+)\]\s*=(.*)$")
_VA_XYZ = re.compile(rf"^\s*X:\s*(?P<a>{NUM})\s+Y:\s*(?P<b>{NUM})\s+Z:\s*(?P<c>{NUM})\s*$")
_VA_WPR = re.compile(rf"^\s*W:\s*(?P<a>{NUM})\s+P:\s*(?P<b>{NUM})\s+R:\s*(?P<c>{NUM})\s*$")


def uframe_count(text: str, file: str = "<text>") -> int:
    """User frames per group of the controller a ``SYSFRAME.VA`` comes from (``ARRAY[g,n]`` -> n)."""
    m = _VA_HEAD.search(text)
    if not m:
        raise ControllerFileError(Note("no $MNUFRAME array"), file, None, "[*SYSTEM*]$MNUFRAME ... ARRAY[g,n] OF POSITION")
    return int(m.group(2))


def read_sysframe_entries(text: str, file: str = "<text>") -> list[Entry]:
    """User frames of a backup's ``SYSFRAME.VA``: ``$MNUFRAME[g,n]`` with ``X: Y: Z:`` / ``W: P: R:`` lines.

    Keys ``UFRAME[n]`` for group 1, ``GP<g>:UFRAME[n]`` for other groups; an uninitialized element
    is passed over.  The controller loads ``SYSFRAME.SV``, not this listing: it is read, not patched."""
    head = _VA_HEAD.search(text)
    if not head:
        raise NoFramesError(Note("no $MNUFRAME array"), file, None, "[*SYSTEM*]$MNUFRAME ... ARRAY[g,n] OF POSITION")
    out: list[Entry] = []
    lines = text[head.end():].splitlines(keepends=True)
    first = line_of(text, head.start())
    offset = head.end() + len(lines[0]) if lines else head.end()
    elem, vals, spans = None, [], []
    for k, raw in enumerate(lines[1:], start=first + 1):
        start, offset = offset, offset + len(raw)
        line = raw.rstrip("\r\n")
        if line.startswith("[*"):
            break
        if m := _VA_ELEM.match(line):
            elem, vals, spans = (int(m.group(1)), int(m.group(2)), k), [], []
            continue
        for pat in (_VA_XYZ, _VA_WPR):
            if (m := pat.match(line)) and elem:
                if (pat is _VA_WPR) != (len(vals) == 3):
                    raise ControllerFileError(Note("$MNUFRAME[{0},{1}]: lines out of order", elem[0], elem[1]), file, k,
                                              Note("X: Y: Z: then W: P: R:"))
                vals += [float(m.group(g)) for g in "abc"]
                spans += [(start + m.start(g), start + m.end(g)) for g in "abc"]
                break
        else:
            if elem and re.match(r"^\s*[XW]:", line):
                raise ControllerFileError(Note("cannot read {0!r}", line.strip()[:60]), file, k, "X: n Y: n Z: n / W: n P: n R: n")
        if elem and len(vals) == 6:
            g, n, ln = elem
            key = f"UFRAME[{n}]" if g == 1 else f"GP{g}:UFRAME[{n}]"
            T = make_transform(matrix_from_convention("fanuc_wpr", vals[3:]), vals[:3])
            out.append(Entry(key, T, ln, spans[0][0], spans[-1][1], "", file, tuple(spans)))
            elem = None
    return found(out, file, Note("$MNUFRAME elements with X: Y: Z: / W: P: R:"))
