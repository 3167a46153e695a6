"""The session document and its undo commands, without a controller, a solver or any widget."""
from __future__ import annotations

import pytest
from PySide6.QtCore import QCoreApplication

from calib_gui.session.document import ListRef, SessionDocument, describe_where, get_field, set_field
from calib_gui.session.undo import (
    InsertRowsCommand,
    MacroCommand,
    RemoveRowsCommand,
    SessionSnapshotCommand,
    SetFieldsCommand,
    WorldCommand,
)
from core.model import edits
from core.model.session import Axis, Pair, PairTouch, Positioner, Session, Touch, Track, TrackTouch

AXIS = ListRef("axis", 0, 1)
PAIR = ListRef("pair", 0)


@pytest.fixture
def doc(qapp: QCoreApplication) -> SessionDocument:
    touches = [Touch([0.0, float(k)], [float(k), 0.0, 0.0], label=f"t{k}") for k in range(3)]
    pos = Positioner("HBS", "A", [Axis("tilt"), Axis("turn", touches)])
    pair = Pair("A", "B", touches=[PairTouch([0.0, 0.0, 0.0], [1.0, 1.0, 1.0], label="p0")])
    return SessionDocument(Session(robots=["A", "B"], positioners=[pos], pairs=[pair]), "cell.yaml")


def record(doc: SessionDocument) -> list[tuple]:
    log: list[tuple] = []
    for name in ("pathsMoved", "sessionChanged", "sessionReplaced", "touchesChanged", "rowsAboutToBeInserted", "rowsInserted",
                 "rowsAboutToBeRemoved", "rowsRemoved", "contentChanged", "dirtyChanged", "fileChanged"):
        getattr(doc, name).connect(lambda *args, name=name: log.append((name, *args)))
    return log


def labels(doc: SessionDocument, ref: ListRef = AXIS) -> list[str]:
    return [t.label for t in doc.touches(ref)]


def test_list_refs_name_their_session_paths(doc: SessionDocument) -> None:
    assert AXIS.where == "positioners[0].axes[1]" and PAIR.where == "pairs[0]"
    assert AXIS.touch_where(2) == "positioners[0].axes[1].touches[2]"
    assert AXIS.resolve(doc.session) is doc.session.positioners[0].axes[1].touches
    assert ListRef("axis", 0, 5).resolve(doc.session) is None and ListRef("pair", 3).resolve(doc.session) is None
    assert doc.touches(ListRef("pair", 3)) == []


def test_fields_by_name() -> None:
    t = Touch([1.0, 2.0], [3.0, 4.0, 5.0])
    assert get_field(t, "xyz.2") == 5.0 and get_field(t, "joints.5") is None and get_field(t, "alignment") == "visual"
    set_field(t, "joints.3", 9.0)
    assert t.joints == [1.0, 2.0, None, 9.0]


def test_set_fields_undo_redo_and_dirty(doc: SessionDocument) -> None:
    log = record(doc)
    assert not doc.dirty
    doc.push(SetFieldsCommand(doc, AXIS, [(1, "xyz.0", 7.5), (2, "label", "x")], "edit"))
    assert doc.touches(AXIS)[1].xyz[0] == 7.5 and labels(doc) == ["t0", "t1", "x"]
    assert ("touchesChanged", AXIS, [1, 2]) in log and ("contentChanged", "touches") in log and ("dirtyChanged", True) in log
    assert doc.dirty
    doc.undo_stack.undo()
    assert doc.touches(AXIS)[1].xyz[0] == 1.0 and labels(doc) == ["t0", "t1", "t2"]
    assert not doc.dirty and log[-1] == ("dirtyChanged", False)
    doc.undo_stack.redo()
    assert labels(doc) == ["t0", "t1", "x"]


def test_appending_rows_moves_no_path_but_inserting_does(doc: SessionDocument) -> None:
    log = record(doc)
    doc.push(InsertRowsCommand(doc, AXIS, 3, [Touch([0.0, 0.0], [0.0, 0.0, 0.0], label="end")], "append"))
    assert labels(doc) == ["t0", "t1", "t2", "end"]
    assert ("pathsMoved",) not in log
    assert ("rowsAboutToBeInserted", AXIS, 3, 3) in log and ("rowsInserted", AXIS, 3, 3) in log
    log.clear()
    doc.push(InsertRowsCommand(doc, AXIS, 0, [Touch([0.0, 0.0], [0.0, 0.0, 0.0], label="first")], "insert"))
    assert labels(doc) == ["first", "t0", "t1", "t2", "end"]
    assert log[0] == ("pathsMoved",)
    doc.undo_stack.undo()
    doc.undo_stack.undo()
    assert labels(doc) == ["t0", "t1", "t2"]


def test_remove_rows_in_any_order_and_back(doc: SessionDocument) -> None:
    doc.push(RemoveRowsCommand(doc, AXIS, [2, 0], "remove"))
    assert labels(doc) == ["t1"]
    doc.undo_stack.undo()
    assert labels(doc) == ["t0", "t1", "t2"]


def test_macro_is_one_undo_step(doc: SessionDocument) -> None:
    parts = [InsertRowsCommand(doc, PAIR, 1, [PairTouch([0.0] * 3, [0.0] * 3, label="p1")], "add"),
             SetFieldsCommand(doc, PAIR, [(0, "label", "first")], "set")]
    doc.push(MacroCommand("paste", parts))
    assert labels(doc, PAIR) == ["first", "p1"] and doc.undo_stack.count() == 1
    doc.undo_stack.undo()
    assert labels(doc, PAIR) == ["p0"]


def test_structural_snapshot_swaps_sessions_and_commands_follow(doc: SessionDocument) -> None:
    log = record(doc)
    before = doc.session
    doc.push(SessionSnapshotCommand(doc, before, edits.add_axis(before, 0, "swivel"), "add axis"))
    assert [a.name for a in doc.session.positioners[0].axes] == ["tilt", "turn", "swivel"]
    assert log[0] == ("pathsMoved",) and ("sessionChanged",) in log and ("contentChanged", "structure") in log
    # a field command made now resolves its list in whatever session is current when it runs
    doc.push(SetFieldsCommand(doc, AXIS, [(0, "label", "new")], "label"))
    assert doc.touches(AXIS)[0].joints == [0.0, 0.0, 0.0] and labels(doc)[0] == "new"
    doc.undo_stack.undo()
    doc.undo_stack.undo()
    assert [a.name for a in doc.session.positioners[0].axes] == ["tilt", "turn"] and labels(doc)[0] == "t0"


def test_world_command(doc: SessionDocument) -> None:
    log = record(doc)
    doc.push(WorldCommand(doc, None, "B", "world"))
    assert doc.session.world == "B" and ("contentChanged", "world") in log
    doc.undo_stack.undo()
    assert doc.session.world is None


def test_reset_and_mark_saved(doc: SessionDocument, tmp_path) -> None:
    doc.push(SetFieldsCommand(doc, AXIS, [(0, "label", "x")], "edit"))
    log = record(doc)
    doc.reset(Session(robots=["R"]), None, dirty=True)
    assert doc.session.robots == ["R"] and doc.path is None and doc.dirty and doc.undo_stack.count() == 0
    names = [e[0] for e in log]
    assert names.index("pathsMoved") < names.index("sessionChanged") < names.index("sessionReplaced")
    assert ("fileChanged", "") in log
    doc.mark_saved(tmp_path / "s.yaml")
    assert not doc.dirty and doc.path == tmp_path / "s.yaml" and log[-2:] == [("fileChanged", str(tmp_path / "s.yaml")), ("dirtyChanged", False)]


def test_describe_where_in_the_operators_words(doc: SessionDocument) -> None:
    s = doc.session
    assert describe_where(s, "positioners[0].axes[1]") == "HBS / turn"
    assert describe_where(s, "positioners[0].axes[1].touches[2].joints") == "HBS / turn / t2"
    assert describe_where(s, "positioners[0].name") == "HBS"
    assert describe_where(s, "pairs[0].touches[0]") == "pair A-B / p0"
    assert describe_where(s, "pairs[0].slave") == "pair A-B"
    assert describe_where(s, "positioners[4]") == "positioners[4]"  # no such positioner: the path as it is
    assert describe_where(s, "touch_sigma.laser") == "touch_sigma.laser"


def test_track_list_ref_and_its_words(doc: SessionDocument) -> None:
    s = doc.session
    s.tracks = [Track("B", [TrackTouch(0.0, [1.0, 2.0, 3.0], "T1"), TrackTouch(500.0, [1.0, 502.0, 3.0])])]
    ref = ListRef("track", 0)
    assert ref.where == "tracks[0]" and ref.touch_where(1) == "tracks[0].touches[1]"
    assert ref.resolve(s) is s.tracks[0].touches and ListRef("track", 1).resolve(s) is None
    assert describe_where(s, "tracks[0].touches[0].xyz") == "track of B / T1"
    assert describe_where(s, "tracks[0].touches[1]") == "track of B / row 2"  # no label: the row number
    assert describe_where(s, "tracks[0].robot") == "track of B"
    assert describe_where(s, "tracks[3]") == "tracks[3]"
    doc.push(SetFieldsCommand(doc, ref, [(0, "track", 10.0), (1, "xyz.1", 501.0)], "edit"))
    assert s.tracks[0].touches[1].xyz[1] == 501.0
    assert s.tracks[0].touches[0].track == 10.0
    doc.undo_stack.undo()
    assert s.tracks[0].touches[0].track == 0.0 and s.tracks[0].touches[1].xyz[1] == 502.0
