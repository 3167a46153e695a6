"""A fake translation for the tests of translatable texts, and the Note an error was raised with."""
from __future__ import annotations

from collections.abc import Callable
from typing import Any

import pytest

from core.note import Note


def marked(text: str, *_: object) -> str:
    """The English source in angle brackets, so each translated part of a text shows (``tr``'s signature too)."""
    return "<" + text + ">"


def raised_note(kind: type[BaseException], call: Callable[..., Any], *args: Any) -> Note:
    """The Note ``call(*args)`` raises ``kind`` with (the test fails when it raises another message)."""
    with pytest.raises(kind) as info:
        call(*args)
    (message,) = info.value.args
    assert isinstance(message, Note)
    return message
