"""Errors in the user's language: a controller file error's hint (what was expected) and an OS error
(a file that cannot be read or written) are translated; their English ``str()`` stays as it was."""
from __future__ import annotations

import errno
import re

import numpy as np
import pytest

from calib_gui import core_text
from calib_gui.core_text import OS_ERROR_TEXTS, error_text, os_error_text
from core.controllers.common import ControllerNameError, Frame
from core.controllers.fanuc import check_uframe, write_program
from core.errors import SessionError
from core.io.safe_read import read_limited
from core.note import Note, os_reason
from tests.support.fake_translation import marked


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


def os_error(call, *args) -> OSError:
    """The OSError a real file operation raises."""
    with pytest.raises(OSError) as info:
        call(*args)
    return info.value


def test_an_os_error_on_a_file_names_it_in_the_installed_language(marking, tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("x")
    under_a_file = os_error(open, blocker / "report.pdf", "w")
    assert under_a_file.errno == errno.ENOTDIR
    assert error_text(under_a_file) == f"<{blocker / 'report.pdf'}: a part of the path is a file, not a folder>"
    missing = os_error(open, tmp_path / "gone" / "cell.yaml")
    assert missing.errno == errno.ENOENT
    assert os_error_text(missing) == f"<{tmp_path / 'gone' / 'cell.yaml'}: no such file or folder>"
    assert error_text(os_error(blocker.mkdir)) == f"<{blocker}: already exists>"
    assert error_text(os_error(blocker.rmdir)) == f"<{blocker}: a part of the path is a file, not a folder>"


def test_other_os_errors_keep_the_systems_words(marking):
    odd = OSError(errno.EIO, "Input/output error", "/dev/sdz")
    assert errno.EIO not in OS_ERROR_TEXTS and error_text(odd) == str(odd) == "[Errno 5] Input/output error: '/dev/sdz'"
    nameless = OSError(errno.ENOENT, "No such file or directory")
    assert error_text(nameless) == str(nameless)
    assert error_text(OSError("the recovery folder: cannot lock slot 3")) == "the recovery folder: cannot lock slot 3"


def test_every_os_error_text_names_the_file_and_is_listed_for_translation():
    assert {errno.ENOENT, errno.EACCES, errno.EPERM, errno.ENOSPC, errno.EROFS, errno.EEXIST, errno.EISDIR,
            errno.ENOTDIR, errno.ENAMETOOLONG, errno.EBUSY} <= set(OS_ERROR_TEXTS)
    assert all(re.fullmatch(r"\{0\}: [^{}]+", t) for t in OS_ERROR_TEXTS.values())


def test_an_os_error_in_chinese(chinese, tmp_path):
    missing = os_error(open, tmp_path / "gone" / "cell.yaml")
    text = error_text(missing)
    assert text.startswith(f"{tmp_path / 'gone' / 'cell.yaml'}") and re.search(r"[\u4e00-\u9fff]", text), text


def test_the_cores_os_reasons_are_the_systems_words_and_translated(marking, tmp_path):
    """The core wraps an OS error's reason into its own messages (``cannot read: {0}``): the English is the
    system's ``strerror``, a Note when it is one of the listed words, so the GUI translates that part too."""
    missing = os_error(open, tmp_path / "gone.yaml")
    reason = os_reason(missing)
    assert reason == missing.strerror == "No such file or directory" and isinstance(reason, Note)
    blocker = tmp_path / "a-file"
    blocker.write_text("x")
    assert os_reason(os_error(open, blocker / "x", "w")) == "Not a directory"
    odd = OSError(errno.EIO, "Input/output error")  # not listed: the words as they are, untranslated
    assert os_reason(odd) == "Input/output error" and not isinstance(os_reason(odd), Note)
    worded_otherwise = OSError(errno.ENOENT, "Datei nicht gefunden")  # a system that words it otherwise
    assert os_reason(worded_otherwise) == "Datei nicht gefunden" and not isinstance(os_reason(worded_otherwise), Note)
    assert os_reason(OSError("socket closed")) == "socket closed"  # no strerror: str(exc)
    with pytest.raises(SessionError) as info:
        read_limited(blocker / "cell.yaml")
    assert str(info.value) == f"{blocker / 'cell.yaml'}: cannot read: Not a directory"  # the English as before
    assert error_text(info.value) == f"{blocker / 'cell.yaml'}: <cannot read: <Not a directory>>"
    with pytest.raises(SessionError) as info:
        read_limited(tmp_path / "gone.yaml")
    assert error_text(info.value) == f"{tmp_path / 'gone.yaml'}: <no such file>"
