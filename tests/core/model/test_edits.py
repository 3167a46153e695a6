"""Structural edits on hand-built sessions: each returns an edited copy, or refuses with the reason."""
from __future__ import annotations

import copy

import pytest

from core.model import edits
from core.model.edits import EditError
from core.model.session import Axis, Pair, PairTouch, Positioner, Session, Touch


def cell() -> Session:
    """Robots A, B, C; positioner P (measured by B, axes tilt/turn, two touches, one check); pairs A-B, B-C; world B."""
    touches = [Touch([0.0, 10.0], [1.0, 2.0, 3.0]), Touch([5.0, 20.0], [4.0, 5.0, 6.0])]
    pos = Positioner("P", "B", [Axis("tilt", touches[:1]), Axis("turn", touches[1:])], checks=[Touch([1.0, 2.0], [0.0, 0.0, 0.0])])
    pairs = [Pair("A", "B", touches=[PairTouch([0.0, 0.0, 0.0], [1.0, 1.0, 1.0])]), Pair("B", "C")]
    return Session(robots=["A", "B", "C"], positioners=[pos], pairs=pairs, world="B")


def test_edits_return_a_copy_and_leave_the_session_alone() -> None:
    s = cell()
    before = copy.deepcopy(s)
    out = edits.add_axis(s, 0, "swivel")
    assert s == before
    assert out is not s and len(out.positioners[0].axes) == 3


def test_rename_robot_cascades_into_positioners_pairs_and_world() -> None:
    out = edits.rename_robot(cell(), "B", " R2 ")
    assert out.robots == ["A", "R2", "C"]
    assert out.positioners[0].measured_by == "R2"
    assert [(q.master, q.slave) for q in out.pairs] == [("A", "R2"), ("R2", "C")]
    assert out.world == "R2"


def test_rename_robot_refuses_a_taken_or_empty_name_or_unknown_robot() -> None:
    with pytest.raises(EditError, match="there is already a robot \\(or robot\\) named 'C'"):
        edits.rename_robot(cell(), "B", "C")
    with pytest.raises(EditError, match="the robot name must not be empty"):
        edits.rename_robot(cell(), "B", "  ")
    with pytest.raises(EditError, match="unknown robot 'Z'"):
        edits.rename_robot(cell(), "Z", "Y")


def test_add_and_remove_robot() -> None:
    s = edits.add_robot(cell(), " D ")
    assert s.robots == ["A", "B", "C", "D"]
    with pytest.raises(EditError, match="there is already a robot"):
        edits.add_robot(s, "A")
    s = edits.set_world(s, "D")
    s = edits.remove_robot(s, "D")
    assert s.robots == ["A", "B", "C"] and s.world is None
    with pytest.raises(EditError, match=r"robot 'B' is used by positioner P, pair A-B, pair B-C: change or remove that first"):
        edits.remove_robot(s, "B")
    with pytest.raises(EditError, match="unknown robot 'Q'"):
        edits.remove_robot(s, "Q")


def test_set_world() -> None:
    assert edits.set_world(cell(), "C").world == "C"
    assert edits.set_world(cell(), "").world is None
    with pytest.raises(EditError, match="unknown robot 'Q'"):
        edits.set_world(cell(), "Q")


def test_add_axis_pads_every_touch_and_check_with_a_zero_joint() -> None:
    out = edits.add_axis(cell(), 0)
    pos = out.positioners[0]
    assert [a.name for a in pos.axes] == ["tilt", "turn", "axis 3"]
    assert [t.joints for a in pos.axes for t in a.touches] == [[0.0, 10.0, 0.0], [5.0, 20.0, 0.0]]
    assert pos.checks[0].joints == [1.0, 2.0, 0.0]
    for name in ("four", "five", "six"):  # serial stacks of up to six axes (rotary and linear)
        out = edits.add_axis(out, 0, name)
    with pytest.raises(EditError, match="a positioner has at most 6 axes"):
        edits.add_axis(out, 0, "seven")
    with pytest.raises(EditError, match="there is already a axis \\(or robot\\) named 'tilt'"):
        edits.add_axis(cell(), 0, "tilt")


def test_remove_axis_drops_that_joint_value() -> None:
    out = edits.remove_axis(cell(), 0, 0)
    pos = out.positioners[0]
    assert [a.name for a in pos.axes] == ["turn"]
    assert [t.joints for t in pos.axes[0].touches] == [[20.0]]
    assert pos.checks[0].joints == [2.0]
    with pytest.raises(EditError, match="a positioner needs at least one axis"):
        edits.remove_axis(out, 0, 0)


def test_rename_axis() -> None:
    assert edits.rename_axis(cell(), 0, 1, " spin ").positioners[0].axes[1].name == "spin"
    assert edits.rename_axis(cell(), 0, 1, "turn").positioners[0].axes[1].name == "turn"
    with pytest.raises(EditError, match="named 'tilt'"):
        edits.rename_axis(cell(), 0, 1, "tilt")


def test_positioner_edits() -> None:
    s = edits.add_positioner(cell())
    assert [(p.name, p.measured_by, [a.name for a in p.axes]) for p in s.positioners][1] == ("P1", "A", ["tilt", "turn"])
    s = edits.add_positioner(s, "Q", "C", axes=("spin",))
    assert (s.positioners[2].measured_by, [a.name for a in s.positioners[2].axes]) == ("C", ["spin"])
    with pytest.raises(EditError, match="there is already a positioner \\(or robot\\) named 'A'"):
        edits.add_positioner(s, "A")
    assert edits.add_positioner(Session()).robots == ["A"]
    s = edits.rename_positioner(s, 2, "R")
    assert s.positioners[2].name == "R"
    with pytest.raises(EditError, match="named 'P'"):
        edits.rename_positioner(s, 2, "P")
    s = edits.remove_positioner(s, 1)
    assert [p.name for p in s.positioners] == ["P", "R"]
    assert edits.set_measured_by(s, 0, "A").positioners[0].measured_by == "A"
    with pytest.raises(EditError, match="unknown robot 'Z'"):
        edits.set_measured_by(s, 0, "Z")
    assert edits.set_fit(s, 0, "circle").positioners[0].fit == "circle"
    with pytest.raises(EditError, match="unknown fit 'spline'"):
        edits.set_fit(s, 0, "spline")


def test_nominal_and_tolerance() -> None:
    s = edits.set_nominal(cell(), 0, "offset", 12)
    assert s.positioners[0].nominal == {"offset": 12.0}
    assert edits.set_nominal(s, 0, "offset", None).positioners[0].nominal == {}
    s = edits.set_tolerance(s, 0, "offset", 0.5)
    assert s.positioners[0].extra["tolerance"] == {"offset": 0.5}
    assert "tolerance" not in edits.set_tolerance(s, 0, "offset", None).positioners[0].extra
    with pytest.raises(EditError, match="Tolerance offset: must be a positive number, got -1"):
        edits.set_tolerance(s, 0, "offset", -1.0)


def test_pair_edits() -> None:
    s = edits.add_pair(cell())
    assert (s.pairs[2].master, s.pairs[2].slave) == ("A", "C")
    with pytest.raises(EditError, match="every robot is already paired with A"):
        edits.add_pair(s)
    with pytest.raises(EditError, match="master and slave must be different robots"):
        edits.add_pair(s, "B", "B")
    with pytest.raises(EditError, match="a pair needs two robots: add a robot first"):
        edits.add_pair(Session(robots=["A"]))
    s = edits.set_pair_robots(s, 2, "C", "A")
    assert (s.pairs[2].master, s.pairs[2].slave) == ("C", "A")
    with pytest.raises(EditError, match="master and slave must be different robots"):
        edits.set_pair_robots(s, 2, "A", "A")
    assert edits.set_pair_method(s, 0, "paper").pairs[0].method == "paper"
    with pytest.raises(EditError, match="unknown method 'magic'"):
        edits.set_pair_method(s, 0, "magic")
    assert [(q.master, q.slave) for q in edits.remove_pair(s, 0).pairs] == [("B", "C"), ("C", "A")]


def test_set_name_and_unique_name() -> None:
    assert edits.set_name(cell(), "  cell 4 ").name == "cell 4"
    assert edits.unique_name("P", ["P1", "P2", "P4"]) == "P3"
    assert edits.unique_name("axis ", ["axis 3"], start=3) == "axis 4"


def test_a_robot_put_on_a_track_gets_an_empty_track_entry_and_taken_off_loses_its_pair_track_values() -> None:
    from core.io.session_file import dumps_session, loads_session
    from core.model.session import Track, TrackTouch

    on = edits.set_rides_track(cell(), "C", True)
    assert [t.robot for t in on.tracks] == ["C"] and on.tracks[0].touches == []
    assert on.slave_rides_track(on.pairs[1]) and not on.slave_rides_track(on.pairs[0])  # B-C has C as slave; A-B does not
    assert loads_session(dumps_session(on)).tracks == on.tracks  # the empty track is kept in the file
    assert edits.set_rides_track(on, "C", True) == on  # already on: nothing changes
    on.pairs[1].touches = [PairTouch([0.0, 0.0, 0.0], [1.0, 1.0, 1.0], track=250.0)]
    off = edits.set_rides_track(on, "C", False)
    assert off.tracks == [] and off.pairs[1].touches[0].track is None and not off.slave_rides_track(off.pairs[1])
    with_touches = copy.deepcopy(on)
    with_touches.tracks = [Track("C", [TrackTouch(0.0, [1.0, 2.0, 3.0]), TrackTouch(500.0, [1.0, 2.0, 3.0])])]
    with pytest.raises(EditError, match="robot C's track has 2 touches of its own: remove them from the file first"):
        edits.set_rides_track(with_touches, "C", False)
    with pytest.raises(EditError, match="robot B is the master of pair B-C: a robot on a track must be the slave of its pairs"):
        edits.set_rides_track(cell(), "B", True)
    with pytest.raises(EditError, match="no robot named 'Z'"):
        edits.set_rides_track(cell(), "Z", True)


def test_a_new_axis_makes_read_joints_typed() -> None:
    """The joint value added for the new axis was never read from a controller: a touch whose joints were read
    keeps its X Y Z read, its joints typed now."""
    s = cell()
    s.positioners[0].axes[0].touches[0].source = "controller"
    s.positioners[0].axes[1].touches[0].source = ("xyz",)
    pos = edits.add_axis(s, 0).positioners[0]
    assert [t.source for a in pos.axes for t in a.touches] == [("xyz",), ("xyz",)]
    assert pos.checks[0].source is None
