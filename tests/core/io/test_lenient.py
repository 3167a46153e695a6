"""Lenient opening: bad touch values read as missing and marked with the loader's reason; the rest still refused."""
from __future__ import annotations

from pathlib import Path

import pytest

from core.errors import SessionError
from core.io.lenient import CellMark, load_session_lenient, loads_session_lenient
from core.io.session_file import load_session

SAMPLES = Path(__file__).resolve().parents[3] / "sample_sessions"
HEAD = "format: basecal-session\nversion: 1\nrobots: [A]\npositioners:\n- name: P\n  measured_by: A\n  axes:\n"
BAD = HEAD + """\
  - name: tilt
    touches:
    - {label: B1, joints: [-30, 0], xyz: [abc, 145.69, -11.808]}
    - {label: B2, joints: [0, x], xyz: [1, 2], alignment: lazer, enabled: maybe}
  - name: turn
    touches:
    - {label: H1, joints: [0, .nan], xyz: 7}
"""


def test_bad_values_are_missing_and_marked():
    s, marks = loads_session_lenient(BAD, "bad.yaml")
    tilt, turn = s.positioners[0].axes
    assert tilt.touches[0].xyz == [None, 145.69, -11.808]
    assert tilt.touches[1].joints == [0.0, None] and tilt.touches[1].xyz == [1.0, 2.0, None]
    assert tilt.touches[1].alignment == "visual" and tilt.touches[1].enabled is True
    assert turn.touches[0].joints == [0.0, None] and turn.touches[0].xyz == [None, None, None]
    t0, t1, h0 = (f"positioners[0].axes[{a}].touches[{r}]" for a, r in ((0, 0), (0, 1), (1, 0)))
    assert marks == [
        CellMark(t0, "xyz.0", "line 10: 'abc' is not a finite number"),
        CellMark(t1, "joints.1", "line 11: 'x' is not a finite number"),
        *[CellMark(t1, f"xyz.{i}", "line 11: expected 3 numbers, got 2") for i in range(3)],
        CellMark(t1, "alignment", "line 11: expected one of laser, visual, got 'lazer'"),
        CellMark(t1, "enabled", "line 11: expected true or false, got 'maybe'"),
        CellMark(h0, "joints.1", "line 14: '.nan' is not a finite number"),
        *[CellMark(h0, f"xyz.{i}", "line 14: expected 3 numbers, got '7'") for i in range(3)],
    ]


def test_a_good_file_reads_as_the_loader_reads_it():
    for path in sorted(SAMPLES.glob("*.yaml")):
        s, marks = load_session_lenient(path)
        assert marks == [] and s == load_session(path)


def test_pair_values_too(tmp_path):
    text = "format: basecal-session\nversion: 1\nrobots: [A, B]\npairs:\n- master: A\n  slave: B\n  touches:\n" \
           "  - {label: P1, master: [1, 2, 3], slave: [4, five, 6]}\n"
    path = tmp_path / "pair.yaml"
    path.write_text(text, encoding="utf-8")
    s, marks = load_session_lenient(path)
    assert s.pairs[0].touches[0].slave == [4.0, None, 6.0]
    assert marks == [CellMark("pairs[0].touches[0]", "slave.1", "line 8: 'five' is not a finite number")]
    assert path.read_text(encoding="utf-8") == text  # the file is not touched


def test_track_values_and_track_touches_too():
    text = "format: basecal-session\nversion: 1\nrobots: [A, B]\npairs:\n- master: A\n  slave: B\n  touches:\n" \
           "  - {label: P1, master: [1, 2, 3], slave: [4, 5, 6], track: 1OOO}\n" \
           "tracks:\n- robot: B\n  touches:\n" \
           "  - {label: T1, track: 0, xyz: [1, 2, 3]}\n" \
           "  - {label: T2, track: 5OO, xyz: [1, 2, x]}\n"
    s, marks = loads_session_lenient(text, "track.yaml")
    assert s.pairs[0].touches[0].track is None
    t1, t2 = s.tracks[0].touches
    assert (t1.track, t1.xyz) == (0.0, [1.0, 2.0, 3.0]) and (t2.track, t2.xyz) == (None, [1.0, 2.0, None])
    assert marks == [
        CellMark("pairs[0].touches[0]", "track", "line 8: expected a number, got '1OOO'"),
        CellMark("tracks[0].touches[1]", "track", "line 13: expected a number, got '5OO'"),
        CellMark("tracks[0].touches[1]", "xyz.2", "line 13: 'x' is not a finite number"),
    ]


@pytest.mark.parametrize("text, match", [
    ("a: [1, 2\n", r"bad.yaml:\d+: invalid YAML"),
    ("format: something-else\nversion: 1\n", "bad.yaml:1: format"),
    (HEAD.replace("robots: [A]", "robots: A"), "bad.yaml:3: robots: expected a list"),
    (HEAD + "  - name: tilt\n    touches: 5\n", r"bad.yaml:9: positioners\[0\]\.axes\[0\]\.touches: expected a list"),
    (HEAD.replace("version: 1\n", "version: 1\nunits: {length: inch}\n") + "  - name: tilt\n",
     "bad.yaml:3: units.length: expected one of mm, m, got 'inch'"),
])
def test_structural_errors_are_still_refused_in_one_line(text, match):
    with pytest.raises(SessionError, match=match) as info:
        loads_session_lenient(text, "bad.yaml")
    assert "\n" not in str(info.value)
