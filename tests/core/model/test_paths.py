"""Session paths: text round trip, parsing errors, walking a hand-built session."""
from __future__ import annotations

import pytest

from core.model.paths import SessionPath, pair_path, parent_field, positioner_path, track_path
from core.model.session import Axis, Pair, PairTouch, Positioner, Session, Touch, Track, TrackTouch

TEXTS = [
    "positioners[0]", "positioners[3].axes[1]", "positioners[0].axes[2].touches[11]", "positioners[1].checks[0]",
    "pairs[2]", "pairs[0].touches[3]", "pairs[1].checks[4]", "tracks[0]", "tracks[2].touches[4]",
]


@pytest.mark.parametrize("text", TEXTS)
def test_text_round_trip(text: str) -> None:
    assert str(SessionPath.parse(text)) == text


def test_fields_and_builders() -> None:
    p = SessionPath.parse("positioners[3].axes[1].touches[7]")
    assert (p.positioner, p.axis, p.touch, p.pair, p.check) == (3, 1, 7, None, None)
    assert p == positioner_path(3, 1, 7) == positioner_path(3).with_axis(1).with_touch(7)
    assert str(p.parent) == "positioners[3].axes[1]"
    assert str(p.top) == "positioners[3]"
    assert SessionPath.parse("positioners[3]").parent is None
    assert str(pair_path(2).with_check(1)) == "pairs[2].checks[1]"
    assert positioner_path(3).contains(p) and not positioner_path(2).contains(p)
    assert not p.contains(positioner_path(3))


def test_track_paths_fields_and_builders() -> None:
    p = SessionPath.parse("tracks[1].touches[4]")
    assert (p.positioner, p.axis, p.touch, p.pair, p.check, p.track) == (None, None, 4, None, None, 1)
    assert p == track_path(1, 4) == track_path(1).with_touch(4)
    assert p.parent == p.top == track_path(1)
    assert track_path(1).parent is None
    assert track_path(1).contains(p) and not track_path(0).contains(p) and not pair_path(1).contains(p)
    assert SessionPath.split("tracks[0].robot") == (track_path(0), ".robot")
    assert SessionPath.split("tracks[0].touches[2].xyz") == (track_path(0, 2), ".xyz")


def test_split_keeps_the_field_after_the_path() -> None:
    assert SessionPath.split("positioners[0].axes[1].touches[2].joints") == (positioner_path(0, 1, 2), ".joints")
    assert SessionPath.split("pairs[1].slave") == (pair_path(1), ".slave")
    assert SessionPath.split("touch_sigma.laser") is None


@pytest.mark.parametrize("text", ["", "world", "positioners[x]", "positioners[0].axes[1].joints", "pairs[0]x",
                                  "tracks[0].checks[1]", "tracks[-1]", "tracks[0].axes[0]", "track[0]"])
def test_parse_refuses_what_is_not_a_path(text: str) -> None:
    with pytest.raises(ValueError, match=r"not a session path: '.*' \(expected e.g. positioners"):
        SessionPath.parse(text)


@pytest.mark.parametrize(("kwargs", "message"), [
    ({}, "one positioner, pair or track"),
    ({"positioner": 0, "pair": 0}, "one positioner, pair or track"),
    ({"pair": 0, "track": 0}, "one positioner, pair or track"),
    ({"positioner": 0, "axis": 0, "track": 0}, "one positioner, pair or track"),
    ({"track": 0, "check": 0}, "a track has touches, not checks"),
    ({"track": 0, "axis": 0}, "an axis path needs a positioner"),
    ({"track": -2}, "track index must be >= 0, got -2"),
    ({"pair": 0, "axis": 1}, "an axis path needs a positioner"),
    ({"positioner": 0, "touch": 1}, "a positioner touch path needs an axis"),
    ({"pair": 0, "touch": 1, "check": 0}, "a touch or a check, not both"),
    ({"positioner": 0, "axis": 0, "check": 0}, "checks belong to a positioner"),
    ({"positioner": -1}, "positioner index must be >= 0, got -1"),
])
def test_invalid_paths_are_refused(kwargs: dict[str, int], message: str) -> None:
    with pytest.raises(ValueError, match=message):
        SessionPath(**kwargs)


def test_resolve_walks_the_session() -> None:
    t0, t1, check = Touch([0.0, 0.0], [1.0, 2.0, 3.0]), Touch([0.0, 90.0], [4.0, 5.0, 6.0]), Touch([0.0, 0.0], [0.0, 0.0, 0.0])
    pt = PairTouch([0.0, 0.0, 0.0], [1.0, 1.0, 1.0])
    pos = Positioner("P", "A", [Axis("tilt"), Axis("turn", [t0, t1])], checks=[check])
    pair = Pair("A", "B", touches=[pt])
    s = Session(robots=["A", "B"], positioners=[pos], pairs=[pair])
    assert SessionPath.parse("positioners[0]").resolve(s) is pos
    assert SessionPath.parse("positioners[0].axes[1]").resolve(s) is pos.axes[1]
    assert SessionPath.parse("positioners[0].axes[1].touches[1]").resolve(s) is t1
    assert SessionPath.parse("positioners[0].checks[0]").resolve(s) is check
    assert SessionPath.parse("pairs[0]").resolve(s) is pair
    assert SessionPath.parse("pairs[0].touches[0]").resolve(s) is pt
    with pytest.raises(IndexError):
        SessionPath.parse("positioners[0].axes[0].touches[0]").resolve(s)


def test_resolve_walks_to_tracks_and_their_touches() -> None:
    t0, t1 = TrackTouch(0.0, [1.0, 2.0, 3.0], "T1"), TrackTouch(500.0, [1.0, 502.0, 3.0], "T2")
    track = Track("B", [t0, t1])
    s = Session(robots=["A", "B"], pairs=[Pair("A", "B")], tracks=[track])
    assert SessionPath.parse("tracks[0]").resolve(s) is track
    assert SessionPath.parse("tracks[0].touches[1]").resolve(s) is t1
    assert track_path(0, 0).resolve(s) is t0
    with pytest.raises(IndexError):
        track_path(0, 2).resolve(s)
    with pytest.raises(IndexError):
        track_path(1).resolve(s)
    with pytest.raises(IndexError):  # a track index is not a pair index
        pair_path(0, 0).resolve(s)


def test_parent_field_climbs_one_step_at_a_time() -> None:
    steps = ["positioners[0].axes[1].name"]
    while steps[-1]:
        steps.append(parent_field(steps[-1]))
    assert steps == ["positioners[0].axes[1].name", "positioners[0].axes[1]", "positioners[0].axes", "positioners[0]", "positioners", ""]
