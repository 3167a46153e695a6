"""The messages of the robot connections are Notes: the English the CLI prints, and a template per part that the
GUI translates (a decoder's reason inside the fault that quotes it stays a Note, see ``core.note.note_of``)."""

from __future__ import annotations

import pytest

from core.note import Note, note_of
from core.robot import BadRobotURLError, RobotState, open_robot
from core.robot.abb import abb_robtarget_to_transform
from core.robot.kuka import kuka_pose_to_transform
from core.robot.sim import SimCell
from core.robot.ur import ur_pose_to_transform
from core.robot.yaskawa import parse_answer
from tests.support.fake_translation import marked, raised_note
from tests.support.robot_emulators.kukavarproxy import KukaVarProxyEmulator

from .conftest import state_is


def raised(call, *args, kind: type[BaseException] = ValueError) -> Note:
    return raised_note(kind, call, *args)


def test_note_of_keeps_a_lone_note_and_reads_anything_else_as_str():
    note = Note("robot '{0}' is gone", "A")
    assert note_of(ValueError(note)) is note
    assert note_of(KeyError(note)) == "robot 'A' is gone"  # str(KeyError) would add quotes
    assert str(KeyError(note)) == "\"robot 'A' is gone\""
    assert note_of(ValueError("plain words")) == "plain words"
    assert not isinstance(note_of(ValueError(note, 2)), Note)


def test_decoder_errors_are_notes_with_the_english_of_before():
    msg = raised(kuka_pose_to_transform, {"Y": 1.0})
    assert msg == "no X in the pose (fields: Y)"
    assert raised(kuka_pose_to_transform, {}).translated(marked) == "<no X in the pose (fields: <none>)>"
    msg = raised(ur_pose_to_transform, [1.0, 2.0])
    assert msg.startswith("expected 6 finite numbers [x,y,z,rx,ry,rz], got [") and msg.template.endswith("got {0}")
    msg = raised(abb_robtarget_to_transform, [0, 0, 0], [1.0, 1.0, 0.0, 0.0])
    assert msg == "orientation: quaternion norm is 1.414214, not 1"
    assert msg.translated(marked) == "<orientation: quaternion norm is 1.414214, not 1>"
    msg = raised(parse_answer, b"YERC", 1, 0x75)
    assert msg == "answer of 4 bytes is shorter than the 32-byte header"


def test_a_malformed_answer_fault_translates_the_decoders_reason_too(robot):
    with KukaVarProxyEmulator({"$POS_ACT": "{E6POS: X 1.0, Y 2.0, Z ???, A 0, B 0, C 0}"}) as emulator:
        event = robot(emulator.url).recorder.wait_for(state_is(RobotState.FAULT), 3.0)
        reason = event.error.reason
    assert isinstance(reason, Note) and reason == "$POS_ACT: cannot read field 'Z ???' (expected NAME number)"
    assert reason.translated(marked) == "<$POS_ACT: <cannot read field 'Z ???' (expected NAME number)>>"


def test_the_sim_cells_refusals_are_notes():
    cell = SimCell("texts", seed=1)
    msg = raised(cell.move_to, "Z", (0.0, 0.0, 0.0), kind=KeyError)
    assert msg == "cell 'texts' has no robot 'Z' (robots: A, B)"
    assert msg.translated(marked) == "<cell 'texts' has no robot 'Z' (robots: A, B)>"
    features = ", ".join(cell.features)
    assert raised(cell.feature_pose, "A", "nowhere", kind=KeyError) == \
        f"cell 'texts' has no feature 'nowhere' (features: {features})"
    assert raised(cell.set_joints, 1.0) == "expected 2 finite joint values (tilt, turn), got [1.0]"
    assert raised(cell.set_fault, "A", "boom") == "unknown fault 'boom' (use None, silent, drop, refuse)"


def test_a_bad_timer_names_it_in_a_note():
    with pytest.raises(BadRobotURLError) as info:
        open_robot("sim://texts-timers", stale_after=2.0, dead_after=1.0)
    reason = info.value.reason
    assert isinstance(reason, Note) and reason == "dead_after (1.0) must be >= stale_after (2.0)"
    assert reason.translated(marked) == "<dead_after (1.0) must be >= stale_after (2.0)>"
