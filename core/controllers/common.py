"""What every vendor module shares: the error class, number formatting, the frame entries a
parser finds, and the safe-text rules (identifiers, quoted names, comment text).

Safe text
---------
Every user string that reaches a controller file goes through one of three functions here,
called by each vendor module with that language's limits:

* :class:`Namer` -- identifiers and quoted names: ASCII, the vendor's character set and
  length.  A name that had to be changed (any character dropped or replaced, or truncated)
  gets a short hash of the *original* name as a suffix, so two different names never give
  the same identifier; the hash is of the UTF-8 bytes (lone surrogates kept), so it is the
  same on every machine.  A Namer is one scope (a file or a bundle): the same name always
  gives the same identifier and a collision that remains is an error, never silent.
* :func:`comment_text` -- printable ASCII only, the vendor's comment/string terminators
  removed, non-ASCII shown as ``<U+XXXX>``: the real name, readable, on one line that cannot
  end the comment.
"""
from __future__ import annotations

import hashlib
import re
import unicodedata
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from core.errors import BaseCalError
from core.geometry.transforms import Transform
from core.note import Note

#: a number as controllers write it: sign, integer or decimal, optional exponent (1E-05, 2.5e+3)
NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


class ControllerFileError(BaseCalError):
    """A controller file (or text) cannot be read or written.

    ``str(err)`` is ``FILE:LINE: problem (expected ...)`` on one line; the parts are attributes
    (``problem`` and ``expected`` are Notes where they have words to translate, plain syntax such as
    ``"PR[m,1..6]"`` as it is).
    """

    def __init__(self, problem: str, file: str = "<text>", line: int | None = None, expected: str = "") -> None:
        self.problem = problem
        self.file = file
        self.line = line
        self.expected = expected
        super().__init__(str(self))

    def __str__(self) -> str:
        where = self.file if self.line is None else f"{self.file}:{self.line}"
        text = f"{where}: {self.problem}" + (f" (expected {self.expected})" if self.expected else "")
        return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)  # one line, control chars escaped


class NoFramesError(ControllerFileError):
    """A file of the right kind that holds no frame (e.g. a motion program in a FANUC backup)."""


def found(entries: list, file: str, expected: str) -> list:
    """``entries``, or :class:`NoFramesError` when there are none: a parser never returns nothing."""
    if not entries:
        raise NoFramesError(Note("no frame found"), file, None, expected)
    return entries


class ControllerNameError(ControllerFileError):
    """Two names give the same identifier in one scope, or a number is out of the controller's range."""


@dataclass(frozen=True)
class Entry:
    """One frame a parser found in a controller file.

    ``key`` names it the controller's way (``BASE_DATA[3]``, ``UFRAME[2]``, ``ROB_1``...);
    ``transform`` has its translation in mm; ``start``/``end`` are the character offsets
    (in the text as read, line endings kept) of the part a patch replaces; ``line`` is 1-based.
    """

    key: str
    transform: Transform
    line: int
    start: int
    end: int
    label: str = ""
    file: str = "<text>"
    parts: tuple = ()  # ((start, end), ...) when the values are spread over several places (FANUC)


def fmt(value: float, digits: int) -> str:
    """``value`` with ``digits`` decimals and a decimal point (never a comma, never ``-0``)."""
    text = f"{float(value):.{digits}f}"
    if text.startswith("-") and float(text) == 0.0:
        text = text[1:]
    return text


def check_transform(T: ArrayLike, what: str = "frame") -> Transform:
    """A finite 4x4 with a proper rotation, as float64; ``ValueError`` naming ``what`` otherwise."""
    arr = np.asarray(T, dtype=np.float64)
    if arr.shape != (4, 4) or not np.all(np.isfinite(arr)):
        raise ValueError(f"{what}: expected a finite 4x4 transform, got shape {arr.shape}")
    R = arr[:3, :3]
    if not np.allclose(R @ R.T, np.eye(3), atol=1e-6) or np.linalg.det(R) < 0:
        raise ValueError(f"{what}: the rotation part is not a proper rotation")
    return arr


def line_of(text: str, offset: int) -> int:
    """1-based line number of character ``offset``."""
    return text.count("\n", 0, offset) + 1


def newline_of(text: str) -> str:
    """The line ending a file uses (``\\r\\n`` if its first line ends so)."""
    first = text.find("\n")
    return "\r\n" if first > 0 and text[first - 1] == "\r" else "\n"


def name_hash(name: str, length: int = 6) -> str:
    """Deterministic hex digest of ``name`` (UTF-8, lone surrogates kept)."""
    return hashlib.sha1(name.encode("utf-8", "surrogatepass")).hexdigest()[:length].upper()


def ascii_fold(name: str) -> str:
    """Accents removed (``é`` -> ``e``); other non-ASCII characters kept for the caller to replace."""
    try:
        decomposed = unicodedata.normalize("NFKD", name)
    except UnicodeError:  # pragma: no cover - normalize accepts lone surrogates
        decomposed = name
    return "".join(c for c in decomposed if not unicodedata.combining(c))


class Namer:
    """Identifiers (or quoted names) for one scope: a file or a whole bundle.

    Parameters
    ----------
    max_len : longest identifier the controller accepts
    allowed : regex character class of allowed characters, e.g. ``A-Za-z0-9_``
    upper : identifiers in upper case (FANUC, Yaskawa)
    first : regex class the first character must match ("" = any allowed one)
    fallback : used when nothing of the name is left (``frame`` -> ``frame_3F2A1C``)
    what : what the names are, for error messages
    sep : what replaces a run of characters the controller does not take, and precedes the hash
    """

    def __init__(self, max_len: int, allowed: str = "A-Za-z0-9_", upper: bool = False, first: str = "A-Za-z",
                 fallback: str = "F", what: str = "identifier", sep: str = "_") -> None:
        self.max_len, self.allowed, self.upper, self.first, self.sep = max_len, allowed, upper, first, sep
        self.fallback, self.what = fallback, what
        self._by_name: dict[str, str] = {}
        self._by_ident: dict[str, str] = {}

    def _make(self, name: str, force_hash: bool = False) -> str:
        sep = self.sep
        folded = ascii_fold(name)
        base = re.sub(rf"[^{self.allowed}]+", sep, folded.upper() if self.upper else folded)
        if sep:
            base = re.sub(rf"{re.escape(sep)}+", sep, base).strip(sep + " ")
        if not base:
            base = self.fallback
        if self.first and not re.match(rf"[{self.first}]", base):
            base = self.fallback + sep + base
        if base == name and len(base) <= self.max_len and not force_hash:
            return base
        hash_len = 4 if self.max_len <= 12 else 6
        keep = self.max_len - hash_len - len(sep)
        if keep < 1:
            raise ValueError(f"{self.what}: max_len {self.max_len} leaves no room for a name")
        head = base[:keep].rstrip("_ ") or self.fallback[:keep]
        return f"{head}{sep}{name_hash(name, hash_len)}"

    def get(self, name: str) -> str:
        """The identifier of ``name`` in this scope (the same one every time it is asked)."""
        if name in self._by_name:
            return self._by_name[name]
        ident = self._make(name)
        if ident.upper() in self._by_ident:  # e.g. "Frame" after "frame" in a case-blind language
            ident = self._make(name, force_hash=True)
        other = self._by_ident.get(ident.upper())
        if other is not None:
            raise ControllerNameError(Note("{0} {1!r} would stand for both {2!r} and {3!r}", self.what, ident, other, name),
                                      expected=Note("names that differ after the controller's rules"))
        self._by_name[name] = ident
        self._by_ident[ident.upper()] = name
        return ident

    def reserve(self, idents: Iterable[str]) -> None:
        """Identifiers already used in the file (never handed out for another name)."""
        for ident in idents:
            self._by_ident.setdefault(ident.upper(), ident)
            self._by_name.setdefault(ident, ident)


def comment_text(text: str, max_len: int = 200, forbidden: str = "") -> str:
    """``text`` as one printable-ASCII line that cannot end the comment or string it goes in.

    Non-ASCII and control characters become ``<U+XXXX>``; characters in ``forbidden`` become
    ``?``; longer than ``max_len`` is cut and ends in ``...``.
    """
    out: list[str] = []
    for c in text:
        if c in forbidden:
            out.append("?")
        elif " " <= c <= "~":
            out.append(c)
        else:
            out.append(f"<U+{ord(c):04X}>")
    line = "".join(out).strip()
    if len(line) > max_len:
        line = line[: max_len - 3].rstrip() + "..."
    return line


def rotation_difference_deg(R1: ArrayLike, R2: ArrayLike) -> float:
    """Angle (deg) of the rotation taking ``R1`` to ``R2``."""
    R = np.asarray(R1, dtype=np.float64)[:3, :3].T @ np.asarray(R2, dtype=np.float64)[:3, :3]
    c = np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0)
    s = np.linalg.norm([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2.0
    return float(np.degrees(np.arctan2(s, c)))


@dataclass(frozen=True)
class Frame:
    """A frame to load into a controller.

    ``transform`` (translation in mm) is in the controller's robot base, or, when ``carrier``
    names a positioner, in that positioner's flange (its last axis frame at joint value 0).
    ``number`` is the controller's slot (base, user frame); ``None`` = next free one.
    """

    name: str
    transform: ArrayLike
    number: int | None = None
    carrier: str = ""


@dataclass(frozen=True)
class Positioner:
    """A positioner: its axis frames at joint value 0 (Z = the axis) in the robot base, in mm.

    ``unit`` is its mechanical unit on the controller (ABB ``STN1``); "" = derived from ``name``.
    """

    name: str
    axes: tuple
    unit: str = ""
    singles: tuple = ()  # ABB SINGLE instance per axis; () = derived from the unit


def header_lines(robot: str, lines: Iterable[str], prefix: str, max_len: int, forbidden: str) -> list[str]:
    """Comment lines naming the controller a file is for, each made safe by :func:`comment_text`."""
    first = f"BaseCal frames for the controller of robot {robot}"
    return [f"{prefix}{comment_text(t, max_len, forbidden)}".rstrip() for t in (first, *lines)]


def unique_names(names: Iterable[str], what: str = Note("frame")) -> None:
    """Raise :class:`ControllerNameError` when a name is given twice (``what`` names the kind, a Note to translate)."""
    seen: set[str] = set()
    for n in names:
        if n in seen:
            raise ControllerNameError(Note("{0} name {1!r} is given twice", what, comment_text(n, 60)), expected=Note("one {0} per name", what))
        seen.add(n)


def number_frames(frames: Iterable[Frame], low: int, high: int, what: str, reserved: Iterable[int] = ()) -> list[int]:
    """Slot numbers for ``frames``: their own or the next free one; duplicates and out-of-range are errors,
    and so is a frame name given twice."""
    frames = list(frames)
    unique_names(f.name for f in frames)
    used = set(reserved)
    out: list[int] = []
    for f in frames:
        if f.number is not None:
            if not low <= f.number <= high:
                raise ControllerNameError(Note("{0} {1} for {2!r} is out of range", what, f.number, f.name),
                                          expected=Note("{0} {1}..{2}", what, low, high))
            if f.number in used:
                raise ControllerNameError(Note("{0} {1} is given twice", what, f.number), expected=Note("one frame per {0}", what))
            used.add(f.number)
    nxt = low
    for f in frames:
        if f.number is not None:
            out.append(f.number)
            continue
        while nxt in used:
            nxt += 1
        if nxt > high:
            raise ControllerNameError(Note("no free {0} left for {1!r}", what, f.name), expected=Note("{0} {1}..{2}", what, low, high))
        used.add(nxt)
        out.append(nxt)
    return out
