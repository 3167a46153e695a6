"""Texts the core makes, shown in the installed language: the one place the GUI translates them.

The core writes its messages (validation and solver problems, geometry
warnings, verdicts, "did you mean" suggestions, device faults) as
:class:`core.note.Note`: a ``str`` holding the English text that remembers its
template and values.  :func:`shown` looks the template up in the installed
translation (:data:`calib_gui.core_notes.CORE_TEMPLATES` lists them for
``pyside6-lupdate``) and formats the same values into it; a value that is
itself a Note (a kind such as "sign slip") is translated the same way.  A
plain ``str`` (a name from the session, a number, a controller's own words)
is shown as it is.

A few core values are short code words the GUI also compares (a touch's flag
``"outlier"``): they stay plain strings in the core and are translated by
value with :func:`word` from :data:`WORDS`.
"""
from __future__ import annotations

import errno
import os
from collections.abc import Iterable

from core.controllers.common import ControllerFileError
from core.errors import CalibrationError, SessionError
from core.note import Note
from core.robot.errors import RobotError
from core.sensor.errors import SensorError

from .tr import QT_TR_NOOP, tr

__all__ = ["OS_ERROR_TEXTS", "WORDS", "error_text", "os_error_text", "shown", "shown_lines", "word"]

#: Code words of the core shown as they are in English (a touch's flag, a verdict's state, a slip kind), by value.
WORDS: dict[str, str] = {
    "outlier": QT_TR_NOOP("outlier"),
    "one of": QT_TR_NOOP("one of"),
    "suspect": QT_TR_NOOP("suspect"),
    "unchecked": QT_TR_NOOP("unchecked"),
    "consistent": QT_TR_NOOP("consistent"),
    "inconsistent": QT_TR_NOOP("inconsistent"),
    "failed": QT_TR_NOOP("failed"),
    "laser": QT_TR_NOOP("laser"),
    "visual": QT_TR_NOOP("visual"),
    "master": QT_TR_NOOP("master"),
    "slave": QT_TR_NOOP("slave"),
    # the fields of a touch's provenance (core.model.provenance.FIELD_ORDER; master and slave above)
    "xyz": QT_TR_NOOP("X Y Z"),
    "joints": QT_TR_NOOP("joints"),
    "track": QT_TR_NOOP("track value"),
    # the slip kinds of a "did you mean" suggestion (core.analysis.typos.KINDS)
    "sign": QT_TR_NOOP("sign"),
    "swap": QT_TR_NOOP("swap"),
    "digit": QT_TR_NOOP("digit"),
    "decimal": QT_TR_NOOP("decimal"),
    "columns": QT_TR_NOOP("columns"),
}


#: errno -> what the GUI says when a file cannot be read or written, ``{0}`` the file's name (the system's own words,
#: ``OSError.strerror``, are in the language the system was installed in).
OS_ERROR_TEXTS: dict[int, str] = {
    errno.ENOENT: QT_TR_NOOP("{0}: no such file or folder"),
    errno.EACCES: QT_TR_NOOP("{0}: permission denied"),
    errno.EPERM: QT_TR_NOOP("{0}: operation not permitted"),
    errno.ENOSPC: QT_TR_NOOP("{0}: no space left on the disk"),
    errno.EROFS: QT_TR_NOOP("{0}: the disk is read-only"),
    errno.EEXIST: QT_TR_NOOP("{0}: already exists"),
    errno.EISDIR: QT_TR_NOOP("{0}: is a folder, not a file"),
    errno.ENOTDIR: QT_TR_NOOP("{0}: a part of the path is a file, not a folder"),
    errno.ENAMETOOLONG: QT_TR_NOOP("{0}: the name is too long"),
    errno.EBUSY: QT_TR_NOOP("{0}: in use by another program"),
}
if hasattr(errno, "EDQUOT"):  # not on Windows
    OS_ERROR_TEXTS[errno.EDQUOT] = QT_TR_NOOP("{0}: disk quota exceeded")


def os_error_text(exc: OSError) -> str:
    """An OS error on a file in the installed language: ``"<file>: no such file or folder"`` and the like for the
    common errnos (:data:`OS_ERROR_TEXTS`); any other error, or one that names no file, as ``str(exc)``."""
    text = OS_ERROR_TEXTS.get(exc.errno)
    if text is None or exc.filename is None:
        return str(exc)
    return tr(text).format(os.fsdecode(exc.filename) if isinstance(exc.filename, bytes) else exc.filename)


def shown(text: object) -> str:
    """``text`` as the GUI shows it: a :class:`~core.note.Note` translated, anything else as ``str(text)``."""
    if isinstance(text, Note):
        return text.translated(tr)
    return "" if text is None else str(text)


def shown_lines(texts: Iterable[object], sep: str = "\n") -> str:
    """:func:`shown` of each text, joined."""
    return sep.join(shown(t) for t in texts)


def error_text(exc: BaseException) -> str:
    """``str(exc)`` in the installed language: the core's message of a BaseCal, robot or sensor error (or of a
    ``ValueError(Note)``) translated, an OS error on a file by :func:`os_error_text`; file, line, field,
    controller, address and port kept as they are (``str()`` of an exception would lose the Note)."""
    if isinstance(exc, SessionError):
        return str(SessionError(shown(exc.problem), exc.file, exc.line, exc.field))
    if isinstance(exc, CalibrationError):
        message = shown(exc.message)
        return f"{exc.where}: {message}" if exc.where else message
    if isinstance(exc, ControllerFileError):
        where = exc.file if exc.line is None else f"{exc.file}:{exc.line}"
        return f"{where}: {shown(exc.problem)}" + (tr(" (expected {0})").format(shown(exc.expected)) if exc.expected else "")
    if isinstance(exc, RobotError):
        where = f"{exc.controller} {exc.url}" if exc.controller else exc.url
        return f"{where}: {shown(exc.reason)}"
    if isinstance(exc, SensorError):
        return f"{exc.port}: {shown(exc.reason)}"
    if len(exc.args) == 1 and isinstance(exc.args[0], Note):
        return shown(exc.args[0])
    if isinstance(exc, OSError):
        return os_error_text(exc)
    return str(exc)


def word(value: str) -> str:
    """A code word of the core (:data:`WORDS`) in the installed language; any other value as it is."""
    return tr(WORDS[value]) if value in WORDS else value
