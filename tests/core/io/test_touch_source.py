"""The touch field ``source``: read from the robot controller (``controller``) or typed (absent)."""
from __future__ import annotations

import pytest

from core.errors import SessionError
from core.io.session_file import dumps_session, loads_session

FILE = """format: basecal-session
version: 1
robots: [A, B]
positioners:
  - name: P
    measured_by: A
    axes:
      - name: tilt
        touches:
          - {joints: [0], xyz: [1, 2, 3], source: controller}
          - {joints: [10], xyz: [1, 2, 4]}
          - {joints: [20], xyz: [1, 2, 5], source: typed}
pairs:
  - master: A
    slave: B
    touches:
      - {master: [0, 0, 0], slave: [1, 1, 1], source: controller}
      - {master: [1, 0, 0], slave: [2, 1, 1]}
"""


def test_source_is_read_and_written_only_when_controller():
    s = loads_session(FILE)
    touches = s.positioners[0].axes[0].touches
    assert [t.source for t in touches] == ["controller", None, None]
    assert [t.source for t in s.pairs[0].touches] == ["controller", None]
    assert not any("source" in t.extra for t in touches)
    text = dumps_session(s)
    assert text.count("source: controller") == 2
    assert "typed" not in text  # absent means typed: never written
    again = loads_session(text)
    assert [t.source for t in again.positioners[0].axes[0].touches] == ["controller", None, None]
    assert [t.source for t in again.pairs[0].touches] == ["controller", None]


def test_unknown_source_names_line_and_field():
    bad = FILE.replace("source: typed", "source: pendant")
    with pytest.raises(SessionError, match=r"<session>:12: positioners\[0\]\.axes\[0\]\.touches\[2\]\.source.*expected one of controller, typed, got 'pendant'"):
        loads_session(bad)


LISTS = FILE.replace("xyz: [1, 2, 3], source: controller}", "xyz: [1, 2, 3], source: [xyz]}").replace(
    "slave: [2, 1, 1]}", "slave: [2, 1, 1], source: [slave]}").replace(
    "xyz: [1, 2, 5], source: typed}", "xyz: [1, 2, 5], source: [joints, xyz]}")


def test_the_fields_read_are_listed_when_not_all_were_and_controller_when_all_were():
    s = loads_session(LISTS)
    assert [t.source for t in s.positioners[0].axes[0].touches] == [("xyz",), None, "controller"]
    assert [t.source for t in s.pairs[0].touches] == ["controller", ("slave",)]
    text = dumps_session(s)
    assert "xyz: [1, 2, 3], source: [xyz]}" in text and "slave: [2, 1, 1], source: [slave]}" in text
    assert text.count("source: controller") == 2  # [joints, xyz] is every field of a positioner touch
    assert [t.source for t in loads_session(text).positioners[0].axes[0].touches] == [("xyz",), None, "controller"]


def test_a_field_a_touch_does_not_have_names_line_and_field():
    bad = FILE.replace("source: controller}", "source: [xyz, master]}", 1)
    with pytest.raises(SessionError, match=r"<session>:10: positioners\[0\]\.axes\[0\]\.touches\[0\]\.source\[1\].*"
                                           r"expected one of xyz, joints, got 'master'"):
        loads_session(bad)


def test_a_pair_touch_lists_master_slave_or_track():
    bad = FILE.replace("slave: [2, 1, 1]}", "slave: [2, 1, 1], source: [xyz]}")
    with pytest.raises(SessionError, match=r"<session>:18: pairs\[0\]\.touches\[1\]\.source\[0\].*expected one of "
                                           r"master, slave, track, got 'xyz'"):
        loads_session(bad)
