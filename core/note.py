"""A message that is also its template: shown as English text by the core, translated by the GUI.

A :class:`Note` is a ``str`` (the English text, for the CLI, logs, exports
and tests: byte for byte what an f-string would have made) that keeps the
``str.format`` template it was made from and the values put into it, so a
front end can look the template up in its translations and format the same
values into it.  A value that is itself a Note (a kind such as
``Note("sign slip")``, or a message quoted inside another) is translated the
same way, so a message built from parts is translated part by part.

Write the template as a literal at the call, ``Note("axis '{0}' needs at least
3 enabled touches, got {1}", name, n)``: the GUI lists every template (in
:mod:`calib_gui.core_notes`) so that Qt's translation tools see them, and a
test finds the literal templates of the core's sources that are not listed.
A template chosen at run time comes from a module constant whose name ends in
``_TEXTS`` (a tuple or a dict of templates), which the test collects as well.

The module sits in the lowest layer (beside :mod:`core.errors`), so every
layer, the robot connections included, can make Notes.
"""
from __future__ import annotations

import errno
from collections.abc import Iterable
from typing import Any

__all__ = ["JOIN_TEXTS", "OS_REASON_TEXTS", "Note", "join_notes", "note_of", "os_reason"]

#: Separator -> the template that joins two parts with it (a list of parts is joined pairwise, left to right).
JOIN_TEXTS = {"; ": "{0}; {1}", ", ": "{0}, {1}", " or ": "{0} or {1}"}


class Note(str):
    """``template.format(*args)``, remembering ``template`` and ``args``."""

    template: str
    args: tuple[Any, ...]

    def __new__(cls, template: str, *args: Any) -> Note:
        self = super().__new__(cls, template.format(*args))
        self.template = template
        self.args = args
        return self

    def __getnewargs__(self) -> tuple[Any, ...]:  # type: ignore[override]
        """Copies and pickles are made from the template and values (str's default would re-format the text)."""
        return (self.template, *self.args)

    def translated(self, translate: Any) -> str:
        """The note in another language: ``translate(template)`` formatted with the same values, Notes among them translated too."""
        args = tuple(a.translated(translate) if isinstance(a, Note) else a for a in self.args)
        return str(translate(self.template)).format(*args)


def join_notes(parts: Iterable[str], sep: str = "; ") -> str:
    """``sep.join(parts)`` as a Note (pairwise, with the template of :data:`JOIN_TEXTS`), so each part stays
    translatable; ``""`` for no parts, the part itself for one."""
    out: str | None = None
    for p in parts:
        out = p if out is None else Note(JOIN_TEXTS[sep], out, p)
    return "" if out is None else out


def note_of(exc: BaseException) -> str:
    """The message of ``exc`` to put into another Note: its Note when it was raised with one alone
    (``ValueError(Note(...))``), so the message stays translatable; else ``str(exc)``.

    The English is ``str(exc)`` either way, except for a ``KeyError(Note)``, whose ``str()`` would quote it.
    """
    if len(exc.args) == 1 and isinstance(exc.args[0], Note):
        return exc.args[0]
    return str(exc)


#: errno name -> the C library's words for it (``os.strerror`` as glibc words them), as templates the
#: GUI translates.  :func:`os_reason` makes a Note of one only when it is the error's own ``strerror`` (a system
#: that words it otherwise keeps its own words).
OS_REASON_TEXTS = {
    "ENOENT": "No such file or directory",
    "EACCES": "Permission denied",
    "EPERM": "Operation not permitted",
    "ENOSPC": "No space left on device",
    "EROFS": "Read-only file system",
    "EEXIST": "File exists",
    "EISDIR": "Is a directory",
    "ENOTDIR": "Not a directory",
    "ENAMETOOLONG": "File name too long",
    "EBUSY": "Device or resource busy",
    "ECONNREFUSED": "Connection refused",
    "ETIMEDOUT": "Connection timed out",
    "EHOSTUNREACH": "No route to host",
    "ENETUNREACH": "Network is unreachable",
    "ECONNRESET": "Connection reset by peer",
    "EPIPE": "Broken pipe",
}


def os_reason(exc: BaseException) -> str:
    """Why an OS call failed, in the system's words: ``exc.strerror`` (``str(exc)`` when it has none), as a Note
    when it is one of :data:`OS_REASON_TEXTS` (so a front end shows it in its language; the English is the same)."""
    reason = getattr(exc, "strerror", None)
    if not reason:
        return str(exc)
    known = OS_REASON_TEXTS.get(errno.errorcode.get(getattr(exc, "errno", None) or 0, ""))
    return Note(known) if known == reason else str(reason)
