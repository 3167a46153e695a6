"""Errors in the user's language: a controller file error's hint (what was expected) and an OS error
(a file that cannot be read or written) are translated; their English ``str()`` stays as it was."""
from __future__ import annotations

import numpy as np
import pytest

from calib_gui import core_text
from calib_gui.core_text import error_text
from core.controllers.common import ControllerNameError, Frame
from core.controllers.fanuc import check_uframe, write_program


def marked(text: str, *_: object) -> str:
    """A fake translation: the English source in angle brackets, so each translated part shows."""
    return "<" + text + ">"


@pytest.fixture
def marking(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(core_text, "tr", marked)


def raised(call, *args, **kw) -> ControllerNameError:
    with pytest.raises(ControllerNameError) as info:
        call(*args, **kw)
    return info.value


def test_a_controller_name_errors_hint_is_translated_and_its_english_unchanged(marking):
    T = np.eye(4)
    out_of_range = raised(write_program, [Frame("table", T, number=12)], "R1", max_uframes=9)
    # the English the f-strings made: f"{where}: {problem} (expected {what} {low}..{high})"
    assert str(out_of_range) == "<text>: UFRAME 12 for 'table' is out of range (expected UFRAME 1..9)"
    assert error_text(out_of_range) == "<text>: <UFRAME 12 for 'table' is out of range>< (expected <UFRAME 1..9>)>"
    twice = raised(write_program, [Frame("table", T), Frame("table", T)], "R1")
    assert str(twice) == "<text>: frame name 'table' is given twice (expected one frame per name)"
    assert error_text(twice) == "<text>: <<frame> name 'table' is given twice>< (expected <one <frame> per name>)>"
    taken = raised(write_program, [Frame("a", T, number=3), Frame("b", T, number=3)], "R1")
    assert str(taken) == "<text>: UFRAME 3 is given twice (expected one frame per UFRAME)"
    assert error_text(taken).endswith("< (expected <one frame per UFRAME>)>")
    missing = raised(check_uframe, 10, 9)
    assert str(missing) == "<text>: UFRAME[10] does not exist on this controller (expected 1..9)"
    assert error_text(missing) == "<text>: <UFRAME[10] does not exist on this controller>< (expected <1..9>)>"
