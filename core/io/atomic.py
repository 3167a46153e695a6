"""Atomic file writes beside the target, and the clean-up of what a killed write leaves.

A write goes to ``.<name>.<8 random characters>.tmp`` in the target's folder and is renamed over the
target when complete (``os.replace``: a reader sees the old file or the new one, never half of one).
A write killed half-way (``kill -9``, a power cut) leaves its temporary file; the next write of the
same target removes those older than :data:`STALE_TMP_S`, by that exact name pattern only.
"""
from __future__ import annotations

import os
import re
import stat
import tempfile
import time
from pathlib import Path

from core.errors import SessionError
from core.note import Note, os_reason

#: A save writes ``.<name>.<8 random characters>.tmp`` beside the file and renames it; one left by a save
#: that was killed (``kill -9``, a power cut) and older than this is removed by the next save of that file.
STALE_TMP_S = 300.0
_TMP_RANDOM = re.compile(r"[A-Za-z0-9_]{8}")


def remove_stale_temporaries(target: Path, now: float | None = None) -> list[Path]:
    """Delete our own temporary files of ``target`` (exactly ``.<name>.XXXXXXXX.tmp``, regular files,
    older than :data:`STALE_TMP_S`) and return them; nothing else is touched, and failures are ignored."""
    now = time.time() if now is None else now
    folder = target.parent if str(target.parent) else Path(".")
    prefix = f".{target.name}."
    removed = []
    try:
        names = os.listdir(folder)
    except OSError:
        return []
    for name in names:
        if not (name.startswith(prefix) and name.endswith(".tmp") and _TMP_RANDOM.fullmatch(name[len(prefix):-4])):
            continue
        old = folder / name
        try:
            st = os.lstat(old)
            if stat.S_ISREG(st.st_mode) and now - st.st_mtime > STALE_TMP_S:
                os.unlink(old)
                removed.append(old)
        except OSError:
            pass
    return removed


def write_atomic(target: Path, text: str) -> None:
    """Write ``text`` (UTF-8, ``\\n`` line ends) to ``target`` atomically; a one-line SessionError on failure."""
    folder = target.parent if str(target.parent) else Path(".")
    remove_stale_temporaries(target)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=folder)
    except OSError as exc:
        raise SessionError(Note("cannot save: {0}", os_reason(exc)), str(target)) from None
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        if target.exists():
            try:
                os.chmod(tmp, target.stat().st_mode & 0o7777)
            except OSError:
                pass
        os.replace(tmp, target)
    except OSError as exc:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise SessionError(Note("cannot save: {0}", os_reason(exc)), str(target)) from None
    try:  # make the rename itself durable
        dfd = os.open(folder, os.O_RDONLY)
        try:
            os.fsync(dfd)
        finally:
            os.close(dfd)
    except OSError:
        pass
