"""The target of a touch the diagnostics ask for (core.present.marks) and its place in the 3-D scene.

Ground truth: the synthetic HBS150's own kinematics (``PositionerTruth.locate``: where the feature is at given
joint values), the synthetic cell's robot placements, and the verdicts of seeded typos.
"""
from __future__ import annotations

import copy
import math

import numpy as np
import pytest

import core
from core.model.session import Axis, Positioner, Session, Touch, Units
from core.present.marks import Wanted, offered_point, wanted_position, wanted_touches
from core.present.scene import MARK_RGBA, build_scene
from tests.support.synthetic import hbs150_truth
from tests.support.synthetic_extra import as_typed, cell_session, dual_session, positioner_session, slipped


def _slipped_b1():
    """The synthetic HBS150 (seed 0), B1's Y typed 10 mm high: along the tilt axis, so B1 or B2 could be it."""
    s = as_typed(positioner_session(np.random.default_rng(0), 0.1))
    b1 = s.positioners[0].axes[0].touches[0]
    b1.xyz = slipped(b1.xyz, 1, 10.0)
    return s


def test_an_ambiguous_verdict_marks_its_telling_touch_near_where_the_feature_really_is():
    s = _slipped_b1()
    r = core.solve(s, diagnostics=True)
    (v,) = [x for x in r.diagnostics.verdicts if x.state == "inconsistent"]
    assert len(v.suspects) > 1 and v.telling is not None and v.telling.joint == 15.0
    (w,) = wanted_touches(s, r.diagnostics)
    assert w == Wanted("positioners[0].axes[0]", 15.0)
    robot, xyz, text = wanted_position(s, r, w)
    assert robot == "A" and str(text) == "touch at tilt 15 deg"
    # the fit on screen is dragged by the slip, a little: the mark is where to jog, to a few mm
    assert np.linalg.norm(xyz - hbs150_truth().locate("B", [15.0, 0.0])) < 3.0


def test_the_other_joints_are_the_axis_first_touch_and_an_angle_unit_changes_nothing():
    """Turn touches made with the tilt at 30 deg (noise-free): one more turn touch at 120 deg is where the true
    kinematics put the hole at tilt 30, turn 120; the same session in radians marks the same place."""
    truth = hbs150_truth()
    tilt = [Touch([a, 0.0], list(truth.locate("B", [a, 0.0])), label=f"B{i + 1}", feature="B")
            for i, a in enumerate((-30.0, 0.0, 30.0, 60.0))]
    turn = [Touch([30.0, b], list(truth.locate("hole-1", [30.0, b])), label=f"H{i + 1}", feature="hole-1")
            for i, b in enumerate((0.0, 80.0, 160.0, 240.0))]
    s = Session(robots=["A"], units=Units(), touch_sigma={"laser": 0.1},
                positioners=[Positioner("HBS150", "A", [Axis("tilt", tilt), Axis("turn", turn)])])
    w = Wanted("positioners[0].axes[1]", 120.0)
    _, xyz, text = wanted_position(s, core.solve(s), w)
    assert np.linalg.norm(xyz - truth.locate("hole-1", [30.0, 120.0])) < 1e-6 and str(text) == "touch at turn 120 deg"
    rad = copy.deepcopy(s)
    rad.units = Units(angle="rad")
    for axis in rad.positioners[0].axes:
        for t in axis.touches:
            t.joints = [math.radians(v) for v in t.joints]
    _, xyz_rad, text_rad = wanted_position(rad, core.solve(rad), w)
    assert np.allclose(xyz_rad, xyz, atol=1e-6) and str(text_rad) == "touch at turn 2.09 rad"


def test_the_scene_draws_a_target_there_a_label_and_a_legend_line():
    s = _slipped_b1()
    r = core.solve(s, diagnostics=True)
    wanted = wanted_touches(s, r.diagnostics)
    _, xyz, _ = wanted_position(s, r, wanted[0])
    scene = build_scene(s, r, wanted=wanted)
    (mark,) = scene.marks
    assert mark.name == "HBS150/wanted" and mark.rgba == MARK_RGBA and np.allclose(mark.xyz, xyz)
    (label,) = [x for x in scene.labels if x.kind == "mark"]
    assert str(label.text) == "touch at tilt 15 deg" and np.allclose(label.xyz, xyz)
    assert "violet target (HBS150): touch at tilt 15 deg" in [str(n) for n in scene.notes]
    lo, hi = scene.focus_box("HBS150")
    assert np.all(lo <= xyz) and np.all(xyz <= hi)
    plain = build_scene(s, r)
    assert plain.marks == () and not [x for x in plain.labels if x.kind == "mark"]


def test_a_pair_point_is_drawn_in_the_world_through_its_masters_base():
    """Pair B-C's point, given in B's base, lands where B's base (solved from pair A-B) puts it in A's world."""
    s = cell_session(np.random.default_rng(2), 0.1, 0.3)
    r = core.solve(s)
    p = (400.0, -100.0, 250.0)
    scene = build_scene(s, r, wanted=[Wanted("pairs[1]", point=p)])
    B = np.asarray(r.frames["B"])
    assert np.allclose(scene.marks[0].xyz, B[:3, :3] @ p + B[:3, 3], atol=1e-9)
    assert scene.marks[0].name == "B-C/wanted"
    local = build_scene(s, r, wanted=[Wanted("pairs[1]", point=p)], world=False)
    assert np.allclose(local.marks[0].xyz, p, atol=1e-12)


@pytest.mark.parametrize("where", ["pairs[3]", "positioners[2].axes[0]", "positioners[0].axes[5]", "tracks[0]", "nonsense"])
def test_a_touch_asked_for_in_a_part_no_longer_there_is_not_drawn(where):
    s = positioner_session(np.random.default_rng(0), 0.1)
    r = core.solve(s)
    assert wanted_position(s, r, Wanted(where, 15.0, (0.0, 0.0, 0.0))) is None
    assert build_scene(s, r, wanted=[Wanted(where, 15.0, (0.0, 0.0, 0.0))]).marks == ()


def test_the_pairs_offered_point_waits_for_every_point_and_gives_way_to_a_red_verdict():
    """The paper's 4 points in one plane, all consistent: the hidden-slip point is offered (and asked for); with a
    point not typed yet it is not; with a tens digit normal to the plane the red verdict asks for its own point."""
    s = as_typed(dual_session(np.random.default_rng(4), 0.3))
    d = core.solve(s, diagnostics=True).diagnostics
    w = offered_point(s, d, 0)
    assert w is not None and w.code == "hidden_slip"
    assert wanted_touches(s, d) == (Wanted("pairs[0]", point=w.further_point),)
    half = copy.deepcopy(s)
    half.pairs[0].touches[2].slave = [None, None, None]
    assert offered_point(half, d, 0) is None and wanted_touches(half, d) == ()
    bad = copy.deepcopy(s)
    bad.pairs[0].touches[3].master = slipped(bad.pairs[0].touches[3].master, 2, 10.0)
    d_bad = core.solve(bad, diagnostics=True).diagnostics
    (v,) = d_bad.verdicts
    assert v.state == "inconsistent" and len(v.suspects) == 4 and offered_point(bad, d_bad, 0) is None
    assert wanted_touches(bad, d_bad) == (Wanted("pairs[0]", point=v.telling.point),)


def test_on_a_stage_of_slides_and_a_turntable_the_turntables_touch_is_placed_and_a_slides_is_not():
    """A sample stage (X slide, turntable, Y and Z slides; noise-free): one more turntable touch at 100 deg is
    where the stage's true kinematics put its feature; a slide's joint value is a distance, which no telling
    touch is, so a Wanted on it is not drawn."""
    from tests.support.synthetic_linear import stack_session, stage_truth

    truth = stage_truth()
    s = stack_session(truth, np.random.default_rng(0), 0.0)
    r = core.solve(s)
    _, xyz, text = wanted_position(s, r, Wanted("positioners[0].axes[1]", 100.0))
    assert np.linalg.norm(xyz - truth.locate("F2", [0.0, 100.0, 0.0, 0.0])) < 1e-6 and str(text) == "touch at j2 100 deg"
    assert wanted_position(s, r, Wanted("positioners[0].axes[0]", 100.0)) is None


def test_a_row_still_to_type_is_placed_at_its_own_joint_values():
    """The guided mode asks for the touch of its step's row: a tilt row at 15 deg with the turn at 40 deg (its
    readings empty) is where the true kinematics put B there; a row whose joints are not all typed is not placed."""
    truth = hbs150_truth()
    s = positioner_session(np.random.default_rng(1), 1e-9)
    r = core.solve(s)
    s.positioners[0].axes[0].touches.append(Touch([15.0, 40.0], [None, None, None], label="B5", feature="B"))
    _, xyz, text = wanted_position(s, r, Wanted("positioners[0].axes[0].touches[4]"))
    assert np.linalg.norm(xyz - truth.locate("B", [15.0, 40.0])) < 1e-3 and str(text) == "touch B5 here"
    s.positioners[0].axes[0].touches[4].joints = [15.0, None]
    assert wanted_position(s, r, Wanted("positioners[0].axes[0].touches[4]")) is None
    assert wanted_position(s, r, Wanted("positioners[0].axes[0].touches[9]")) is None
