"""Which values of a touch were read from the controller (``source``), worked by hand."""
from __future__ import annotations

import pytest

from core.model.provenance import field_of, normal_source, read_fields, source_after, source_text, touch_fields
from core.model.session import PairTouch, Touch, TrackTouch


def test_the_fields_of_each_kind_of_touch():
    assert touch_fields(Touch([0.0], [1.0, 2.0, 3.0])) == ("xyz", "joints")
    assert touch_fields(PairTouch([0.0] * 3, [0.0] * 3)) == ("master", "slave")
    assert touch_fields(PairTouch([0.0] * 3, [0.0] * 3, track=500.0)) == ("master", "slave", "track")
    assert touch_fields(TrackTouch(500.0, [0.0] * 3)) == ("xyz", "track")
    with pytest.raises(TypeError):
        touch_fields(object())
    assert [field_of(n) for n in ("xyz.1", "joints.0", "master.2", "slave.0", "track", "label", "enabled")] == \
        ["xyz", "joints", "master", "slave", "track", "", ""]


def test_controller_means_every_field_and_a_tuple_the_fields_listed():
    pair = PairTouch([0.0] * 3, [0.0] * 3, source="controller")
    assert read_fields(pair) == {"master", "slave"}
    pair.source = ("master",)
    assert read_fields(pair) == {"master"} and source_text(pair) == "controller: master"
    pair.source = None
    assert read_fields(pair) == set() and source_text(pair) == "typed"
    assert normal_source(pair, {"slave", "master"}) == "controller" and normal_source(pair, set()) is None
    assert normal_source(pair, {"slave"}) == ("slave",)


def test_a_pair_recorded_side_by_side_is_controller_once_both_sides_are_read():
    pair = PairTouch([0.0] * 3, [0.0] * 3)
    pair.source = source_after(pair, read={"master"})
    assert pair.source == ("master",)  # the slave still typed
    pair.source = source_after(pair, read={"slave"})
    assert pair.source == "controller"


def test_a_value_typed_over_a_read_one_makes_its_field_typed():
    t = Touch([10.0, 20.0], [1.0, 2.0, 3.0], source="controller")
    assert source_after(t, typed={"xyz"}) == ("joints",)
    t.source = ("joints",)
    assert source_after(t, typed={"joints"}) is None  # nothing read is left
    assert source_after(t, read={"xyz"}) == "controller"
    track = TrackTouch(500.0, [0.0] * 3, source="controller")
    assert source_after(track, typed={"track"}) == ("xyz",)


def test_a_track_value_read_or_typed_on_a_pair_touch_that_had_none():
    """The slave's side recorded with its track value on a touch without one yet: both sides read is "controller";
    the track value typed onto a fully read touch leaves the two readings read."""
    pair = PairTouch([0.0] * 3, [0.0] * 3, source=("master",))
    assert source_after(pair, read={"slave", "track"}) == "controller"
    pair.source = ("master", "slave")  # written by a version that had no track: still every field it has
    assert pair.source != "controller" and normal_source(pair, read_fields(pair)) == "controller"
    pair.source = "controller"
    assert source_after(pair, typed={"track"}) == ("master", "slave")
    pair.source = ("master",)
    assert source_after(pair, read={"slave"}, typed={"track"}) == ("master", "slave")
