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

from collections.abc import Iterable

from core.controllers.common import ControllerFileError
from core.errors import CalibrationError, SessionError
from core.note import Note
from core.robot.errors import RobotError
from core.sensor.errors import SensorError

from .tr import QT_TR_NOOP, tr

__all__ = ["WORDS", "error_text", "shown", "shown_lines", "word"]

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
    # the slip kinds of a "did you mean" suggestion (core.analysis.typos.KINDS)
    "sign": QT_TR_NOOP("sign"),
    "swap": QT_TR_NOOP("swap"),
    "digit": QT_TR_NOOP("digit"),
    "decimal": QT_TR_NOOP("decimal"),
    "columns": QT_TR_NOOP("columns"),
}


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
    ``ValueError(Note)``) translated; file, line, field, controller, address and port kept as they are
    (``str()`` of an exception would lose the Note)."""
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
    return str(exc)


def word(value: str) -> str:
    """A code word of the core (:data:`WORDS`) in the installed language; any other value as it is."""
    return tr(WORDS[value]) if value in WORDS else value
