"""Reading input files with bounded cost: regular files only, a size limit, text checks, a nesting pre-scan.

A YAML parser's time and stack grow with nesting (PyYAML's pure-Python
composer recurses once per level: 100,000 nested ``[`` took two minutes to be
refused) and its memory with the size of the document.  Before anything is
parsed, :func:`read_limited` refuses what is not an ordinary file (a FIFO
would block ``open`` forever, ``/dev/zero`` never ends) and reads at most
``limit + 1`` bytes; :func:`check_text` refuses binary and UTF-16 data and
documents nested deeper than :data:`MAX_DEPTH` levels, in one pass over the
bytes, with an error naming the file, the line and the limit.
"""
from __future__ import annotations

import os
import re
import stat
from pathlib import Path

import numpy as np

from core.errors import SessionError
from core.note import Note, os_reason

#: Largest input file read, in bytes (16 MiB: about 100,000 touches; the 10,000-per-axis benchmark file is 3 MB).
MAX_BYTES = 16 * 1024 * 1024
#: Deepest nesting accepted, counted in brackets ([ and {) and in indentation levels separately
#: (a session nests 6 levels: positioners, axes, touches, xyz).
MAX_DEPTH = 64

_OPEN = np.zeros(256, dtype=np.int8)
_OPEN[[ord("["), ord("{")]] = 1
_OPEN[[ord("]"), ord("}")]] = -1
_LINE_START = re.compile(rb"^( *)((?:[-?] +)*)(?=[^ \r\n#])", re.MULTILINE)


def _size_text(n: int) -> str:
    return f"{n / 2**20:g} MiB" if n >= 2**20 else f"{n} bytes"


def _missing(p: Path) -> str:
    """Why ``p`` cannot be opened when it does not exist: a dangling link says where it points."""
    if p.is_symlink():
        try:
            target = os.readlink(p)
        except OSError:
            return Note("no such file")
        return Note("no such file: it is a link to '{0}', which does not exist (share not mounted?)", target)
    return Note("no such file")


def read_limited(path: str | os.PathLike[str], limit: int | None = None) -> bytes:
    """The bytes of a regular file of at most ``limit`` bytes (default :data:`MAX_BYTES`).

    Raises
    ------
    SessionError
        No such file, a folder, not a regular file (FIFO, device, socket),
        larger than ``limit``, or unreadable; one line naming the file.
    """
    p = Path(path)
    limit = MAX_BYTES if limit is None else limit
    try:
        # O_NONBLOCK: opening a FIFO must not wait for a writer; it changes nothing for regular files.
        fd = os.open(p, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_BINARY", 0))
    except FileNotFoundError:
        raise SessionError(_missing(p), str(p)) from None
    except IsADirectoryError:
        raise SessionError(Note("is a folder, not a session file"), str(p)) from None
    except OSError as exc:
        raise SessionError(Note("cannot read: {0}", os_reason(exc)), str(p)) from None
    try:
        st = os.fstat(fd)
        mode = st.st_mode
        if stat.S_ISDIR(mode):
            raise SessionError(Note("is a folder, not a session file"), str(p))
        if not stat.S_ISREG(mode):
            kind = Note("a FIFO") if stat.S_ISFIFO(mode) else Note("a device") if stat.S_ISCHR(mode) or stat.S_ISBLK(mode) \
                else Note("a socket or other special file")
            raise SessionError(Note("not a regular file ({0}): read sessions from ordinary files", kind), str(p))
        if st.st_size > limit:
            raise SessionError(Note("file is larger than the limit of {0} ({1})", _size_text(limit), _size_text(st.st_size)), str(p))
        with os.fdopen(fd, "rb", closefd=False) as f:
            data = f.read(limit + 1)  # the file may have grown since fstat
    except OSError as exc:
        raise SessionError(Note("cannot read: {0}", os_reason(exc)), str(p)) from None
    finally:
        os.close(fd)
    if len(data) > limit:
        raise SessionError(Note("file is larger than the limit of {0}", _size_text(limit)), str(p))
    return data


def _line_at(raw: bytes, offset: int) -> int:
    return raw.count(b"\n", 0, offset) + 1


def check_text(data: str | bytes, file: str, limit: int | None = None, max_depth: int | None = None) -> str:
    """``data`` as text after the checks of the module docstring; raises :class:`SessionError`.

    ``limit`` and ``max_depth`` default to :data:`MAX_BYTES` and :data:`MAX_DEPTH`.
    """
    limit = MAX_BYTES if limit is None else limit
    max_depth = MAX_DEPTH if max_depth is None else max_depth
    if isinstance(data, str):
        text = data
        raw = data.encode("utf-8", "surrogatepass")
    else:
        raw = data
        if raw[:2] in (b"\xff\xfe", b"\xfe\xff"):
            raise SessionError(Note("UTF-16 text (byte order mark at the start): save the session as UTF-8"), file, 1)
        text = ""
    if len(raw) > limit:
        raise SessionError(Note("document is larger than the limit of {0} ({1})", _size_text(limit), _size_text(len(raw))), file)
    nul = raw.find(b"\x00")
    if nul >= 0:
        raise SessionError(Note("binary data, not text (NUL byte at byte {0}; UTF-16 text also has them): save the session as UTF-8 "
                                "text", nul),
                           file, _line_at(raw, nul))
    if isinstance(data, bytes):
        try:
            text = raw.decode("utf-8-sig")
        except UnicodeDecodeError as exc:
            raise SessionError(Note("not UTF-8 text (byte {0})", exc.start), file, _line_at(raw, exc.start)) from None
    _check_depth(raw, file, max_depth)
    return text


def _check_depth(raw: bytes, file: str, max_depth: int) -> None:
    """Refuse bracket nesting or indentation nesting deeper than ``max_depth`` (brackets in quoted text count too)."""
    if b"[" in raw or b"{" in raw:
        steps = _OPEN[np.frombuffer(raw, dtype=np.uint8)]
        at = np.flatnonzero(steps)  # offsets of the brackets: the depth only changes there
        depth = np.cumsum(steps[at], dtype=np.int64)
        if len(depth) and int(depth.max()) > max_depth:
            first = int(at[np.argmax(depth > max_depth)])
            raise SessionError(Note("nested more than {0} levels deep in brackets ([ and {{), the limit", max_depth), file, _line_at(raw, first))
    # A line's indentation depth is at most the length of its run of leading spaces and - ? indicators,
    # so only a document with such a run longer than the limit needs the exact count.
    if not re.search(rb"^[ ?-]{%d}" % (max_depth + 1), raw, re.MULTILINE):
        return
    levels = [-1]
    for m in _LINE_START.finditer(raw):
        indent = len(m.group(1))
        while levels[-1] > indent:
            levels.pop()
        if indent > levels[-1]:
            levels.append(indent)
        if len(levels) - 1 + m.group(2).count(b"-") + m.group(2).count(b"?") > max_depth:
            raise SessionError(Note("nested more than {0} levels deep in indentation, the limit", max_depth), file, _line_at(raw, m.start()))
