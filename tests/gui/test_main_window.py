"""The main window: samples on screen vs core.solve, keyboard-only entry, files, export, safety."""
from __future__ import annotations

import copy
import json
import logging
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtCore import QEvent, QMimeData, QObject, QPointF, Qt, QUrl, Signal
from PySide6.QtGui import QDragEnterEvent, QDropEvent, QGuiApplication, QImage, QKeyEvent
from PySide6.QtWidgets import QApplication, QLineEdit, QMessageBox, QWidget

import core
from calib_gui.app import make_excepthook
from calib_gui.main_window import SCENE_DELAY_MS
from calib_gui.panels.results import FAIL_BG, PASS_BG
from core.geometry.poses import pose_values
from core.io.session_file import load_session

from .conftest import SAMPLES, activate, key, require_gl, sample

B = QMessageBox.StandardButton
CTRL, SHIFT, ALT = Qt.KeyboardModifier.ControlModifier, Qt.KeyboardModifier.ShiftModifier, Qt.KeyboardModifier.AltModifier
PM = "\u00b1"


def solved(name: str) -> core.Results:
    """Independent solve of a sample file (not the window's session)."""
    return core.solve(load_session(SAMPLES / name))


def type_text(qtbot, text: str) -> None:
    for ch in text:
        QApplication.processEvents()
        target = QApplication.focusWidget()
        assert target is not None, "nothing has keyboard focus"
        if ch.isascii():
            qtbot.keyClicks(target, ch)
        else:
            for kind in (QEvent.Type.KeyPress, QEvent.Type.KeyRelease):
                QApplication.sendEvent(target, QKeyEvent(kind, Qt.Key.Key_unknown, Qt.KeyboardModifier.NoModifier, ch))


def type_row(qtbot, values) -> None:
    """Cell by cell: type, Tab; Enter after the last one."""
    for i, value in enumerate(values):
        type_text(qtbot, value)
        assert isinstance(QApplication.focusWidget(), QLineEdit), f"typing {value!r} did not open an editor"
        key(qtbot, Qt.Key.Key_Return if i == len(values) - 1 else Qt.Key.Key_Tab)


def num(v: float) -> str:
    return repr(float(v)) if not float(v).is_integer() else str(int(v))


# -- samples on screen ------------------------------------------------------------

@pytest.mark.parametrize("name", ["hbs150_paper.yaml", "dual_rb08.yaml", "cell3_positioner.yaml"])
def test_sample_tables_and_results_match_core_solve(main_window, name):
    w = main_window(sample(name))
    res = solved(name)
    s = load_session(SAMPLES / name)
    assert w.windowTitle() == f"{name}[*] \u2014 BaseCal" and not w.isWindowModified()
    assert w.error_label.text() == ""
    # positioner tables and panel
    for (idx, fit), pos in zip(res.positioners, s.positioners):
        w.positioner_tab.set_index(idx)
        panel = w.positioner_tab.results
        for k, (axis, view) in enumerate(zip(pos.axes, w.positioner_tab.views)):
            m = view.point_model()
            assert m.rowCount() == len(axis.touches)
            for i, t in enumerate(axis.touches):
                assert m.data(m.index(i, m.column_of("label"))) == t.label
                assert m.data(m.index(i, m.column_of("xyz.0"))) == num(t.xyz[0])
                # EditRole: the number; the display may carry a diagnostics mark ("? 0.222" for a suspect)
                assert m.data(m.index(i, m.column_of("residual")), Qt.ItemDataRole.EditRole) == f"{fit.axes[k].residuals[i]:.3f}"
                assert m.data(m.index(i, m.column_of("residual"))).endswith(f"{fit.axes[k].residuals[i]:.3f}")
            a = fit.axes[k]
            f = panel.axis_fields[k]
            assert f["origin"].text() == "(" + ", ".join(f"{v:.3f}" for v in a.origin) + ") mm"
            assert f["radius"].text() == f"{a.radius:.3f} {PM} {a.sigma['radius']:.3f} mm"
            assert f["used"].text() == f"{len(axis.touches)} of {len(axis.touches)}"
        assert panel.fields["link_length"].text() == f"{fit.link_length:.3f} {PM} {fit.sigma['link_length']:.3f} mm"
        assert panel.fields["axis_angle"].text() == \
            f"{math.degrees(fit.axis_angle):.3f} {PM} {math.degrees(fit.sigma['axis_angle']):.3f} deg"
    # pair tables and panel
    tab = w.robots_tab
    w.tabs.setCurrentWidget(tab)
    assert tab.pair_tabs.count() == len(s.pairs)
    for q, pair in enumerate(s.pairs):
        tab.pair_tabs.setCurrentIndex(q)
        fit = res.pairs[q]
        m = tab.views[q].point_model()
        assert m.rowCount() == len(pair.touches)
        assert [m.data(m.index(i, m.column_of("slave.2"))) for i in range(m.rowCount())] == [num(t.slave[2]) for t in pair.touches]
        assert [m.data(m.index(i, m.column_of("residual")), Qt.ItemDataRole.EditRole)
                for i in range(m.rowCount())] == [f"{r:.3f}" for r in fit.residuals]
        pose = tab.results.pose_table
        expect = pose_values("kuka_abc", fit.transform)
        assert [float(pose.item(0, c).text()) for c in range(6)] == pytest.approx(expect, abs=6e-4)
        mat = tab.results.matrix_table
        assert np.allclose([[float(mat.item(r, c).text()) for c in range(4)] for r in range(4)], fit.transform, atol=6e-7)
        assert tab.results.fields["sigma_rotation"].text() == f"{PM} {math.degrees(fit.sigma['rotation']):.4f} deg"
    # cell: every frame in the world
    w.tabs.setCurrentWidget(w.cell_tab)
    table = w.cell_panel.frames_table
    names = [table.item(r, 0).text() for r in range(table.rowCount())]
    assert names == list(res.frames)
    for r, n in enumerate(names):
        assert [float(table.item(r, c).text()) for c in (2, 3, 4)] == pytest.approx(res.frames[n][:3, 3].tolist(), abs=6e-4)


def test_convention_chooser_and_copy_buttons(main_window, qtbot):
    w = main_window(sample("cell3_positioner.yaml"))
    res = solved("cell3_positioner.yaml")
    w.convention.set_convention("abb_quat")
    w.tabs.setCurrentWidget(w.cell_tab)
    t = w.cell_panel.frames_table
    assert [t.horizontalHeaderItem(c).text() for c in range(2, 9)] == ["x [mm]", "y [mm]", "z [mm]", "q1", "q2", "q3", "q4"]
    qtbot.mouseClick(w.cell_panel.copy_row.itemAt(0).widget(), Qt.MouseButton.LeftButton)
    lines = QGuiApplication.clipboard().text().splitlines()
    assert [ln.split("\t")[0] for ln in lines] == list(res.frames)
    for ln in lines:
        name, rest = ln.split("\t")
        values = [float(v) for v in rest.split()[1::2]]
        assert values == pytest.approx(pose_values("abb_quat", res.frames[name]), abs=1e-3)
    assert "ABB quaternion" in w.statusBar().currentMessage()
    w.tabs.setCurrentWidget(w.robots_tab)
    w.robots_tab.pair_tabs.setCurrentIndex(1)
    qtbot.mouseClick(w.robots_tab.results.copy_row.itemAt(1).widget(), Qt.MouseButton.LeftButton)
    got = np.array([[float(v) for v in row.split("\t")] for row in QGuiApplication.clipboard().text().splitlines()])
    assert np.allclose(got, res.pairs[1].transform, atol=1e-6)
    assert w.settings.value("convention") == "abb_quat"


def test_nominal_deviation_pass_fail(main_window):
    w = main_window(sample("hbs150_paper.yaml"))
    fit = solved("hbs150_paper.yaml").positioners[0][1]
    panel = w.positioner_tab.results
    g = panel.nominal
    dev = fit.link_length - 125.0  # -0.571 mm, sigma 0.358 mm
    assert g.deviations["link_length"].text() == f"{dev:+.3f} mm"
    # no tolerance in the session: |deviation| <= 3 sigma, as the export decides
    assert panel.tolerance_edits["link_length"].text() == "" and panel.tolerance_edits["link_length"].placeholderText() == "3 sigma"
    assert abs(dev) <= 3 * fit.sigma["link_length"]
    assert panel.verdict("link_length") == "PASS" and "3\u03c3" in g.results["link_length"].text()
    assert "3 sigma" in g.results["link_length"].toolTip()

    def set_tolerance(key: str, text: str) -> None:
        edit = panel.tolerance_edits[key]
        edit.setText(text)
        edit.editingFinished.emit()
        w.ctl.wait_idle()

    set_tolerance("link_length", f"{abs(dev) + 0.01:.4f}")
    assert panel.verdict("link_length") == "PASS"
    assert g.background("link_length") == PASS_BG
    set_tolerance("link_length", f"{abs(dev) - 0.01:.4f}")
    assert panel.verdict("link_length") == "FAIL" and "\u2716" in g.results["link_length"].text()  # a symbol, not colour alone
    assert g.background("link_length") == FAIL_BG
    assert w.ctl.session.positioners[0].extra["tolerance"] == {"link_length": pytest.approx(abs(dev) - 0.01, abs=1e-4)}
    assert panel.verdict("axis_angle") == ""  # no nominal given
    edit = panel.nominal_edits["axis_angle"]
    edit.setText("90")
    edit.editingFinished.emit()
    w.ctl.wait_idle()
    assert w.ctl.session.positioners[0].nominal == {"link_length": 125.0, "axis_angle": 90.0}
    angle_dev = abs(math.degrees(fit.axis_angle) - 90)  # 0.267 deg, 3 sigma = 0.454 deg
    assert panel.verdict("axis_angle") == ("PASS" if angle_dev <= 3 * math.degrees(fit.sigma["axis_angle"]) else "FAIL") == "PASS"
    set_tolerance("axis_angle", f"{angle_dev - 0.05:.3f}")
    assert panel.verdict("axis_angle") == "FAIL"
    set_tolerance("axis_angle", "-1")  # refused: not positive
    assert w.ctl.session.positioners[0].extra["tolerance"]["axis_angle"] == pytest.approx(angle_dev - 0.05, abs=1e-3)
    assert w.ctl.undo_stack.count() == 4
    w.ctl.undo_stack.undo()  # the axis-angle tolerance
    w.ctl.wait_idle()
    assert "axis_angle" not in w.ctl.session.positioners[0].extra["tolerance"] and panel.verdict("axis_angle") == "PASS"
    set_tolerance("link_length", "")  # empty: back to the 3-sigma rule, the key is gone from the file
    assert "tolerance" not in w.ctl.session.positioners[0].extra and panel.verdict("link_length") == "PASS"


def test_errors_are_listed_where_they_belong(main_window, qtbot):
    w = main_window(sample("hbs150_paper.yaml"))
    view = w.positioner_tab.views[1]
    view.point_model().remove_rows([0, 1])
    w.ctl.wait_idle()
    expect = core.solve(copy.deepcopy(w.ctl.session)).errors
    assert expect and expect[0].where == "positioners[0].axes[1]"
    assert w.error_label.text() == f"HBS150 / turn: {expect[0].message}"
    assert w.error_label.toolTip().splitlines() == [f"HBS150 / turn: {e.message}" for e in expect]  # not the session path
    assert any(expect[0].message in ln for ln in w.positioner_tab.results.problems.lines)
    assert w.positioner_tab.results.axis_fields[1]["origin"].text() == "not solved"
    assert w.cell_panel.problems.lines == []


# -- keyboard only ----------------------------------------------------------------

def test_an_operator_builds_the_paper_cell_with_the_keyboard(main_window, qtbot, dialogs, tmp_path):
    w = main_window(None, recovery=False)
    activate(qtbot, w)
    paper = load_session(SAMPLES / "hbs150_paper.yaml")
    dual = load_session(SAMPLES / "dual_rb08.yaml")
    assert w.ctl.session.robots == ["A"] and not w.ctl.session.positioners

    key(qtbot, Qt.Key.Key_P, CTRL | SHIFT)  # add positioner; the name is selected
    type_text(qtbot, "HBS150")
    key(qtbot, Qt.Key.Key_Return)
    assert w.ctl.session.positioners[0].name == "HBS150"
    assert [a.name for a in w.ctl.session.positioners[0].axes] == ["tilt", "turn"]
    for k, axis in enumerate(paper.positioners[0].axes):
        key(qtbot, getattr(Qt.Key, f"Key_{k + 1}"), ALT)  # into axis k's table
        for _i, t in enumerate(axis.touches):
            type_row(qtbot, [t.label] + [num(v) for v in t.joints] + [num(v).replace("-", "\u2212") for v in t.xyz] + ["l"])
        assert len(w.ctl.session.positioners[0].axes[k].touches) == len(axis.touches)  # Enter added no blank row
    typed = w.ctl.session.positioners[0]
    for a, b in zip(typed.axes, paper.positioners[0].axes):
        assert [(t.label, t.joints, t.xyz, t.alignment) for t in a.touches] == [(t.label, t.joints, t.xyz, t.alignment) for t in b.touches]
    w.ctl.wait_idle()
    fit, expect = w.ctl.results.positioners[0][1], solved("hbs150_paper.yaml").positioners[0][1]
    assert fit.link_length == pytest.approx(expect.link_length, abs=1e-6)
    for a, b in zip(fit.axes, expect.axes):
        assert np.allclose(a.origin, b.origin, atol=1e-6) and np.allclose(a.direction, b.direction, atol=1e-9)
    assert w.positioner_tab.results.fields["link_length"].text().startswith(f"{expect.link_length:.3f} {PM}")

    key(qtbot, Qt.Key.Key_R, CTRL | SHIFT)  # robot B
    key(qtbot, Qt.Key.Key_A, CTRL | SHIFT)  # pair A <- B, focus in its table
    assert w.tabs.currentWidget() is w.robots_tab
    assert [(q.master, q.slave) for q in w.ctl.session.pairs] == [("A", "B")]
    for t in dual.pairs[0].touches:
        type_row(qtbot, [t.label] + [num(v) for v in t.master + t.slave])
    assert [(t.label, t.master, t.slave) for t in w.ctl.session.pairs[0].touches] == \
        [(t.label, t.master, t.slave) for t in dual.pairs[0].touches]
    w.ctl.wait_idle()
    assert np.allclose(w.ctl.results.pairs[0].transform, solved("dual_rb08.yaml").pairs[0].transform, atol=1e-9)
    assert "B" in w.ctl.results.frames and "HBS150" in w.ctl.results.frames

    path = tmp_path / "paper_cell.yaml"
    dialogs.files.append(str(path))
    key(qtbot, Qt.Key.Key_S, CTRL)
    assert path.is_file() and not w.ctl.dirty and w.windowTitle().startswith("paper_cell.yaml")
    assert load_session(path) == w.ctl.session
    dialogs.files.append(str(tmp_path / "exports"))
    (tmp_path / "exports").mkdir()
    key(qtbot, Qt.Key.Key_E, CTRL)
    assert w.last_export is not None and {p.name for p in w.last_export.files} >= {"results.json", "results.yaml"}


def test_undo_redo_shortcuts_in_the_window(main_window, qtbot):
    w = main_window(sample("dual_rb08.yaml"))
    activate(qtbot, w)
    w.tabs.setCurrentWidget(w.robots_tab)
    view = w.robots_tab.views[0]
    m = view.point_model()
    view.setFocus()
    qtbot.waitUntil(view.hasFocus)
    view.set_cell(0, m.column_of("master.0"))
    type_text(qtbot, "1000,5")
    key(qtbot, Qt.Key.Key_Return)
    assert w.ctl.session.pairs[0].touches[0].master[0] == 1000.5 and w.isWindowModified()
    key(qtbot, Qt.Key.Key_Z, CTRL)
    assert w.ctl.session == load_session(SAMPLES / "dual_rb08.yaml") and not w.isWindowModified()
    key(qtbot, Qt.Key.Key_Y, CTRL)
    assert w.ctl.session.pairs[0].touches[0].master[0] == 1000.5


def test_structure_edits_follow_references_and_undo(main_window, qtbot):
    w = main_window(sample("cell3_positioner.yaml"))
    before = copy.deepcopy(w.ctl.session)
    item = w.robots_tab.robot_list.item(0)
    item.setText("R1")
    s = w.ctl.session
    assert s.robots[0] == "R1" and s.positioners[0].measured_by == "R1" and s.pairs[0].master == "R1"
    assert w.robots_tab.pair_tabs.tabText(0) == "R1 \u2190 B"
    w.positioner_tab.add_axis_action.trigger()
    assert len(w.ctl.session.positioners[0].axes) == 3 and len(w.positioner_tab.views) == 3
    assert all(t.joints[2] == 0.0 for t in w.ctl.session.positioners[0].axes[0].touches)
    assert not w.ctl.remove_robot("B")  # used by pairs: refused
    assert "used by pair" in w.statusBar().currentMessage()
    w.ctl.undo_stack.undo()
    w.ctl.undo_stack.undo()
    assert w.ctl.session == before and len(w.positioner_tab.views) == 2


# -- files ------------------------------------------------------------------------

def test_save_and_reload(main_window, tmp_path):
    w = main_window(sample("hbs150_paper.yaml"))
    m = w.positioner_tab.views[0].point_model()
    m.setData(m.index(0, m.column_of("label")), "first")
    assert w.isWindowModified()
    target = tmp_path / "copy.yaml"
    assert w._save_to(target)
    w2 = main_window(target)
    assert w2.ctl.session == w.ctl.session
    assert w2.ctl.session.positioners[0].axes[0].touches[0].label == "first"
    assert w.settings.value("recent")[0] == str(target.resolve())


def test_failed_save_says_so_and_loses_nothing(main_window, dialogs, tmp_path):
    w = main_window(sample("hbs150_paper.yaml"))
    m = w.positioner_tab.views[0].point_model()
    m.setData(m.index(0, m.column_of("xyz.0")), "1")
    edited = copy.deepcopy(w.ctl.session)
    dialogs.files.append(str(tmp_path / "no" / "such" / "folder" / "x.yaml"))
    assert not w.save_as()
    assert dialogs.kinds()[-1] == "critical" and "cannot save" in dialogs.shown[-1][2]
    assert "Save failed" in w.statusBar().currentMessage()
    assert w.ctl.dirty and w.ctl.session == edited and w.ctl.path == sample("hbs150_paper.yaml")
    assert load_session(sample("hbs150_paper.yaml")) != edited  # the original file is untouched


def test_open_recent_and_geometry_persist(main_window, settings):
    w = main_window(None)
    assert w.open_path(sample("dual_rb08.yaml"))
    width = w.minimumSizeHint().width()  # the offscreen screen is small: restoreGeometry clamps to it
    w.resize(width, 640)
    w.close()
    w2 = main_window(None)
    assert (w2.width(), w2.height()) == (width, 640)
    w2.resize(width, 700)
    w2._fill_recent()
    actions = w2.recent_menu.actions()
    assert actions[0].toolTip() == str(sample("dual_rb08.yaml").resolve())
    actions[0].trigger()
    assert w2.ctl.path == sample("dual_rb08.yaml").resolve()


def test_recent_entries_show_names_with_ampersands(main_window, tmp_path):
    """A file name with '&' is listed as typed (Qt would take '&B' for a mnemonic and show 'AB')."""
    target = tmp_path / "A&B cell.yaml"
    target.write_bytes(sample("dual_rb08.yaml").read_bytes())
    w = main_window(None)
    assert w.open_path(target)
    w._fill_recent()
    first = w.recent_menu.actions()[0]
    assert first.text() == "&1 A&&B cell.yaml"
    assert first.iconText() == "1 A&B cell.yaml"  # the text Qt shows, mnemonics resolved
    assert w.recent_menu.toolTipsVisible() and first.toolTip() == str(target.resolve())


def test_open_refuses_a_bad_file_with_one_line(main_window, dialogs, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("format: basecal-session\nversion: 1\nrobots: [A, A]\n")
    w = main_window(sample("dual_rb08.yaml"))
    assert not w.open_path(bad)
    assert dialogs.shown[-1][0] == "critical" and dialogs.shown[-1][2] == "bad.yaml:3: robots[1]: duplicate robot name 'A'"
    assert w.ctl.path == sample("dual_rb08.yaml")


def drop(w: QWidget, path: Path) -> None:
    md = QMimeData()
    md.setUrls([QUrl.fromLocalFile(str(path))])
    enter = QDragEnterEvent(QPointF(w.rect().center()), Qt.DropAction.CopyAction, md, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier)
    QApplication.sendEvent(w, enter)
    assert enter.isAccepted()
    ev = QDropEvent(QPointF(w.rect().center()), Qt.DropAction.CopyAction, md, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier)
    QApplication.sendEvent(w, ev)


def test_drop_a_session_or_a_csv(main_window, qtbot, tmp_path):
    w = main_window(None)
    drop(w, sample("hbs150_paper.yaml"))
    qtbot.waitUntil(lambda: w.ctl.path == sample("hbs150_paper.yaml"))
    csv = tmp_path / "more.csv"
    csv.write_text("label,tilt,turn,x,y,z\n,deg,deg,m,m,m\nB5,90,0,0.9,0.145,-0.03\n", encoding="utf-8")
    w.last_view = w.positioner_tab.views[0]
    drop(w, csv)
    qtbot.waitUntil(lambda: len(w.ctl.session.positioners[0].axes[0].touches) == 5)
    t = w.ctl.session.positioners[0].axes[0].touches[4]
    assert (t.label, t.joints, t.xyz) == ("B5", [90.0, 0.0], [900.0, 145.0, -30.0])
    assert "Imported 1 touches from more.csv" in w.statusBar().currentMessage()
    assert w.ctl.undo_stack.count() == 1


def test_bad_csv_import_is_refused(main_window, dialogs, tmp_path):
    w = main_window(sample("hbs150_paper.yaml"))
    csv = tmp_path / "bad.csv"
    csv.write_text("label,tilt,x,y,z\nB5,90,1,2,3\n", encoding="utf-8")
    assert not w.import_csv(csv)
    assert dialogs.shown[-1][2] == "bad.csv:1: header: expected 2 joint columns (one per axis), got 1 (tilt)"
    assert len(w.ctl.session.positioners[0].axes[0].touches) == 4


# -- export -----------------------------------------------------------------------

def copied(name: str, folder: Path) -> Path:
    """A sample session copied into ``folder`` (exports go next to the session file)."""
    folder.mkdir(parents=True, exist_ok=True)
    target = folder / name
    target.write_text((SAMPLES / name).read_text(encoding="utf-8"), encoding="utf-8")
    return target


def test_one_click_export_asks_nothing_and_goes_next_to_the_session(main_window, dialogs, tmp_path):
    path = copied("cell3_positioner.yaml", tmp_path / "cell")
    w = main_window(path)
    first = w.export()
    second = w.export()
    assert dialogs.kinds() == []  # no question, not even the first time
    assert first.folder != second.folder
    assert first.folder.parent == second.folder.parent == tmp_path / "cell" / "exports"
    assert first.folder.name.startswith("cell3_positioner-")
    for out in (first, second):
        assert {p.name for p in out.files} >= {"results.json", "results.yaml", "session.yaml", "report.html"}
        assert all(p.is_file() and p.is_relative_to(out.folder) for p in out.files)
    doc = json.loads((second.folder / "results.json").read_text())
    res = solved("cell3_positioner.yaml")
    assert doc["positioners"][0]["link_length"] == pytest.approx(res.positioners[0][1].link_length, abs=1e-9)
    assert np.allclose(doc["frames"]["C"], res.frames["C"], atol=1e-9)
    # one line: how many files and where, not every file name
    assert w.statusBar().currentMessage() == f"Exported {len(second.files)} files to {second.folder}"
    # Export To asks, and this session remembers the answer
    other = tmp_path / "elsewhere"
    other.mkdir()
    dialogs.files.append(str(other))
    third = w.export(ask=True)
    assert dialogs.kinds() == ["dir"] and third.folder.parent == other
    assert w.export().folder.parent == other and dialogs.kinds() == ["dir"]


def test_unsaved_session_export_asks_once(main_window, dialogs, tmp_path):
    w = main_window(None, session=load_session(SAMPLES / "dual_rb08.yaml"))
    dest = tmp_path / "untitled-exports"
    dest.mkdir()
    dialogs.files.append(str(dest))
    first = w.export()
    assert dialogs.kinds() == ["dir"] and first.folder.parent == dest
    assert first.folder.name.startswith("session-")
    w.new_session()  # another unsaved session: the same remembered folder, no question
    w.ctl.set_session(load_session(SAMPLES / "hbs150_paper.yaml"))
    assert w.export().folder.parent == dest and dialogs.kinds() == ["dir"]
    dialogs.files.append("")  # cancelled: nothing written
    assert w.export(ask=True) is None and sorted(p.parent for p in dest.iterdir()) == [dest, dest]


def _numbers_equal(a, b, path="") -> None:
    """Two results documents hold the same structure, strings and numbers (to 1e-9)."""
    if isinstance(a, dict):
        assert set(a) == set(b), path
        for k in a:
            if k in ("exported_at", "created", "seconds"):  # when, and how long it took
                continue
            _numbers_equal(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            _numbers_equal(x, y, f"{path}[{i}]")
    elif isinstance(a, float) or isinstance(b, float):
        assert a == pytest.approx(b, rel=1e-9, abs=1e-9), path
    else:
        assert a == b, path


@pytest.mark.parametrize("name", ["cell3_loop.yaml", "hbs150_paper.yaml"])
def test_gui_export_is_the_core_bundle(main_window, qtbot, tmp_path, name):
    from core.export.bundle import export_bundle

    path = copied(name, tmp_path / "cell")
    w = main_window(path)
    activate(qtbot, w)
    w.operator_edit.setFocus()
    type_text(qtbot, "J. Rivera")
    gui = w.export()
    s = load_session(path)
    ref = export_bundle(s, core.solve(s, diagnostics=True), tmp_path / "core", path, operator="J. Rivera")
    assert sorted(str(p.relative_to(gui.folder)) for p in gui.files) == sorted(str(p.relative_to(ref.folder)) for p in ref.files)
    assert gui.warnings == ref.warnings
    a = json.loads((gui.folder / "results.json").read_text())
    b = json.loads((ref.folder / "results.json").read_text())
    assert a["operator"] == "J. Rivera" == b["operator"] and a["frames"]
    _numbers_equal(a, b)
    # frames.csv is the same table (numbers as text)
    assert (gui.folder / "frames.csv").read_text() == (ref.folder / "frames.csv").read_text()


def test_operator_is_remembered(main_window, qtbot, settings, tmp_path):
    path = copied("dual_rb08.yaml", tmp_path / "cell")
    w = main_window(path)
    activate(qtbot, w)
    w.operator_edit.setFocus()
    type_text(qtbot, "Ana")
    assert settings.value("export/operator") == "Ana"
    w.close()
    w2 = main_window(path)
    assert w2.operator_edit.text() == "Ana" and w2.operator == "Ana"
    doc = json.loads((w2.export().folder / "results.json").read_text())
    assert doc["operator"] == "Ana"


def test_export_warnings_go_to_the_status_bar(main_window, monkeypatch, tmp_path):
    import core.export.bundle

    monkeypatch.setattr(core.export.bundle, "find_renderer", lambda name="pdf": None)  # no PDF renderer installed
    w = main_window(copied("dual_rb08.yaml", tmp_path / "cell"))
    out = w.export()
    assert out.warnings and "report.pdf not written" in out.warnings[0]
    assert "report.pdf" not in {p.name for p in out.files}
    msg = w.statusBar().currentMessage()
    assert msg.startswith(f"Exported {len(out.files)} files to {out.folder} \u2014 ") and out.warnings[0] in msg


class FakeGLView(QWidget):
    """A 3-D view that says it draws with OpenGL, for the export snapshot."""

    uses_gl = True
    fallback_reason = ""

    def __init__(self, parent=None):
        super().__init__(parent)
        self.grabs = []

    def set_scene(self, scene):
        pass

    def grab_image(self, size=None):
        self.grabs.append(size)
        image = QImage(size.width(), size.height(), QImage.Format.Format_RGB32)
        image.fill(0x123456)
        return image


def test_export_report_gets_the_gl_snapshot(main_window, tmp_path):
    import base64

    w = main_window(copied("dual_rb08.yaml", tmp_path / "cell"), view3d_factory=FakeGLView)
    png = w.snapshot_png()
    assert png.startswith(b"\x89PNG") and QImage.fromData(png).pixel(3, 3) & 0xFFFFFF == 0x123456
    out = w.export()
    html = (out.folder / "report.html").read_text()
    assert base64.b64encode(png).decode("ascii") in html and "3-D view of the cell." in html
    assert w.view3d.grabs[-1].width() >= 800  # a report-sized picture, whatever the dock's size


def test_export_without_gl_lets_the_report_draw_projections(main_window, monkeypatch, tmp_path):
    monkeypatch.setenv("BASECAL_NO_GL", "1")  # the 2-D fallback on any platform
    w = main_window(copied("dual_rb08.yaml", tmp_path / "cell"))
    assert not w.view3d.uses_gl and w.snapshot_png() is None
    html = (w.export().folder / "report.html").read_text()
    assert "3-D view of the cell." not in html and "3-view projection of the cell (no 3-D picture was given)." in html


@pytest.mark.gl
def test_export_puts_the_real_gl_view_into_the_report(main_window, monkeypatch, tmp_path):
    from core.present.scene import CIRCLE_RGBA

    require_gl(monkeypatch)
    w = main_window(copied("hbs150_paper.yaml", tmp_path / "cell"))
    assert w.view3d.uses_gl
    png = w.snapshot_png()
    image = QImage.fromData(png)
    assert (image.width(), image.height()) == (1200, 800)
    rgb = np.array([[QImage.pixel(image, x, y) & 0xFFFFFF for x in range(0, 1200, 3)] for y in range(0, 800, 3)])
    tilt = int(round(CIRCLE_RGBA[0][0] * 255)) << 16 | int(round(CIRCLE_RGBA[0][1] * 255)) << 8 | int(round(CIRCLE_RGBA[0][2] * 255))
    reds, greens, blues = (rgb >> 16) & 255, (rgb >> 8) & 255, rgb & 255
    near = (abs(reds - (tilt >> 16)) < 40) & (abs(greens - ((tilt >> 8) & 255)) < 40) & (abs(blues - (tilt & 255)) < 40)
    assert near.sum() > 20  # the tilt circle is in the picture
    html = (w.export().folder / "report.html").read_text()
    assert "3-D view of the cell." in html and "image/png;base64," in html
    assert "3-view projection of the cell" not in html


def test_export_failure_is_reported(main_window, dialogs, tmp_path):
    w = main_window(sample("dual_rb08.yaml"))
    blocker = tmp_path / "file-not-folder"
    blocker.write_text("x")
    dialogs.files.append(str(blocker))
    assert w.export(ask=True) is None
    assert dialogs.kinds()[-1] == "critical" and "Export failed" in w.statusBar().currentMessage()


# -- unsaved changes --------------------------------------------------------------

def test_unsaved_changes_prompt(main_window, dialogs, qtbot, tmp_path):
    w = main_window(sample("dual_rb08.yaml"))
    m = w.robots_tab.views[0].point_model()
    m.setData(m.index(0, m.column_of("label")), "changed")
    dialogs.answers.append(B.Cancel)
    w.close()
    assert w.isVisible() and w.ctl.dirty
    assert dialogs.shown[-1][:2] == ("question", "Unsaved changes") and "dual_rb08.yaml" in dialogs.shown[-1][2]
    dialogs.answers.append(B.Cancel)
    w.new_session()
    assert w.ctl.session.pairs  # still the edited session
    dialogs.answers.append(B.Discard)
    w.close()
    assert not w.isVisible()

    target = tmp_path / "saved.yaml"
    w2 = main_window(sample("dual_rb08.yaml"))
    w2.ctl.save(target)
    m2 = w2.robots_tab.views[0].point_model()
    m2.setData(m2.index(1, m2.column_of("label")), "kept")
    dialogs.answers.append(B.Save)
    w2.close()
    assert not w2.isVisible()
    assert load_session(target).pairs[0].touches[1].label == "kept"


# -- 3D view embedding ------------------------------------------------------------

class FakeView(QWidget):
    def __init__(self, parent=None):
        super().__init__(parent)
        self.scenes = []
        self.uses_gl = False
        self.fallback_reason = "fake: no OpenGL here"
        self.resets = 0

    def set_scene(self, scene):
        self.scenes.append(scene)

    def reset_view(self):
        self.resets += 1


def test_view_gets_a_new_scene_after_edits(main_window, qtbot):
    w = main_window(sample("hbs150_paper.yaml"), view3d_factory=FakeView)
    from core.present.scene import Scene

    v = w.view3d
    assert v.scenes and isinstance(v.scenes[-1], Scene)
    n = len(v.scenes)
    m = w.positioner_tab.views[0].point_model()
    m.setData(m.index(0, m.column_of("enabled")), Qt.CheckState.Unchecked.value, Qt.ItemDataRole.CheckStateRole)
    w.ctl.wait_idle()
    qtbot.waitUntil(lambda: len(v.scenes) == n + 1)
    w.ctl.wait_idle()
    qtbot.waitUntil(lambda: not w.scene_pending, timeout=10 * SCENE_DELAY_MS)
    assert len(v.scenes) == n + 1  # one redraw per pause, not one per keystroke
    assert w.view3d_label.text() == "fake: no OpenGL here" and not w.view3d_label.isHidden()
    assert v.resets == 0  # edits keep the operator's view...
    w.open_path(sample("dual_rb08.yaml"), ask=False)
    w.flush()
    assert v.resets == 1 and len(v.scenes) == n + 2  # ...a newly opened cell is framed
    w.reset_view_action.trigger()
    assert v.resets == 2


def test_offscreen_uses_the_2d_fallback_and_says_why(main_window):
    from calib_gui.views.view3d import View3D

    w = main_window(sample("hbs150_paper.yaml"))
    assert isinstance(w.view3d, View3D)
    assert QGuiApplication.platformName() != "offscreen" or not w.view3d.uses_gl
    if not w.view3d.uses_gl:
        assert w.view3d.fallback_reason and w.view3d_label.text() == w.view3d.fallback_reason
    assert w.view3d_dock.toggleViewAction() in w.menuBar().actions()[3].menu().actions()


def test_a_broken_view_never_takes_the_window_down(main_window):
    def broken(_parent):
        raise RuntimeError("no GPU today")
    w = main_window(sample("dual_rb08.yaml"), view3d_factory=broken)
    assert w.view3d is None and "no GPU today" in w.view3d_label.text()
    assert w.ctl.results.pairs  # the rest works


# -- alignment dock wiring ----------------------------------------------------------

class FakePanel(QObject):
    aligned = Signal(str)
    alignedChanged = Signal(bool)
    stateChanged = Signal(str)

    def is_aligned(self):
        return False


def test_alignment_marks_the_selected_touch(main_window, qtbot):
    panel = FakePanel()
    w = main_window(sample("dual_rb08.yaml"), alignment=panel)
    w.tabs.setCurrentWidget(w.robots_tab)
    view = w.robots_tab.views[0]
    m = view.point_model()
    view.setFocus()
    view.set_cell(2, m.column_of("master.1"))
    panel.aligned.emit("2025-06-01T10:00:00.000+02:00")
    t = w.ctl.session.pairs[0].touches[2]
    assert (t.alignment, t.aligned_at) == ("laser", "2025-06-01T10:00:00.000+02:00")
    assert w.ctl.undo_stack.count() == 1
    assert m.data(m.index(2, m.column_of("alignment")), Qt.ItemDataRole.ToolTipRole) == "Laser-confirmed at 2025-06-01T10:00:00.000+02:00"
    # a laser-confirmed touch stays laser when its coordinates are typed with the sensor connected
    panel.stateChanged.emit("ready")
    m.setData(m.index(2, m.column_of("master.0")), "1")
    assert w.ctl.session.pairs[0].touches[2].alignment == "laser"
    w.ctl.undo_stack.undo()
    w.ctl.undo_stack.undo()
    assert w.ctl.session == load_session(SAMPLES / "dual_rb08.yaml")


def test_touch_typed_with_a_sensor_and_never_confirmed_is_visual(main_window):
    panel = FakePanel()
    w = main_window(sample("hbs150_paper.yaml"), alignment=panel)
    m = w.positioner_tab.views[0].point_model()
    assert w.ctl.session.positioners[0].axes[0].touches[1].alignment == "laser"  # typed as laser, no timestamp
    m.setData(m.index(1, m.column_of("xyz.0")), "1106.5")  # no sensor: left as it is
    assert w.ctl.session.positioners[0].axes[0].touches[1].alignment == "laser"
    panel.stateChanged.emit("stale")
    m.setData(m.index(1, m.column_of("xyz.1")), "145.5")
    assert w.ctl.session.positioners[0].axes[0].touches[1].alignment == "visual"
    w.ctl.undo_stack.undo()  # one step: value and alignment together
    assert w.ctl.session.positioners[0].axes[0].touches[1].alignment == "laser"
    assert w.ctl.session.positioners[0].axes[0].touches[1].xyz[1] == 145.42
    m.insertRows(4, 1)
    assert w.ctl.session.positioners[0].axes[0].touches[4].alignment == "visual"  # new rows too
    panel.stateChanged.emit("disconnected")
    m.setData(m.index(2, m.column_of("xyz.1")), "1")
    assert w.ctl.session.positioners[0].axes[0].touches[2].alignment == "laser"


def test_fill_from_simulated_pendant_is_gone(main_window):
    """The pin of the plain simulated board (~0, 0, 0) never goes into a real row: recording is the Robot dock's."""
    w = main_window(sample("hbs150_paper.yaml"), alignment=FakePanel())
    assert not hasattr(w, "fill_action") and not hasattr(w.ctl, "fill_from_pendant")
    texts = [a.text() for m in w.menuBar().actions() for a in m.menu().actions()]
    assert not any("pendant" in t for t in texts) and "&Record touch from the robot" in texts


def test_real_alignment_panel_is_docked(main_window):
    from calib_gui.panels.alignment import AlignmentPanel

    w = main_window(sample("dual_rb08.yaml"), alignment=AlignmentPanel(None))
    assert w.dockWidgetArea(w.alignment_panel) == Qt.DockWidgetArea.RightDockWidgetArea
    assert w.alignment_panel.toggleViewAction() in w.menuBar().actions()[3].menu().actions()
    assert w.robot_panel.toggleViewAction() in w.menuBar().actions()[3].menu().actions()
    assert w.record_action.isEnabled()


# -- crash safety -----------------------------------------------------------------

def test_excepthook_logs_and_shows_a_non_blocking_dialog(qtbot, caplog, tmp_path):
    hook = make_excepthook(tmp_path / "gui.log")
    try:
        raise ValueError("boom in a slot")
    except ValueError as exc:
        info = (type(exc), exc, exc.__traceback__)
    with caplog.at_level(logging.ERROR, logger="calib_gui"):
        hook(*info)
    assert "boom in a slot" in caplog.text and "Traceback" in caplog.text
    (box,) = hook.dialogs
    assert box.isVisible() and box.windowModality() == Qt.WindowModality.NonModal
    assert "ValueError: boom in a slot" == box.text() and "boom in a slot" in box.detailedText()
    for _ in range(5):
        hook(*info)
    assert len(hook.dialogs) == 3  # capped, never a flood
    for b in list(hook.dialogs):
        b.close()
    qtbot.waitUntil(lambda: not hook.dialogs)


def test_screenshot_renders_a_png_and_exits(tmp_path):
    out = tmp_path / "shot.png"
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen", HOME=str(tmp_path), XDG_CONFIG_HOME=str(tmp_path / "cfg"),
               XDG_DATA_HOME=str(tmp_path / "data"), XDG_CACHE_HOME=str(tmp_path / "cache"))
    r = subprocess.run([sys.executable, "-m", "calib_gui.app", "--screenshot", str(out), "--size", "1400x900",
                        str(sample("hbs150_paper.yaml"))], env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    img = QImage(str(out))
    assert (img.width(), img.height()) == (1400, 900)
    colours = {img.pixel(x, y) for x in range(0, 1400, 23) for y in range(0, 900, 19)}
    assert len(colours) > 20  # not a blank window
    r = subprocess.run([sys.executable, "-m", "calib_gui.app", "--screenshot", str(out), str(tmp_path / "missing.yaml")],
                       env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and r.stderr.strip() == f"basecal-gui: {tmp_path / 'missing.yaml'}: no such file"


def test_screenshot_of_the_guided_mode_in_chinese(tmp_path):
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen", HOME=str(tmp_path), XDG_CONFIG_HOME=str(tmp_path / "cfg"),
               XDG_DATA_HOME=str(tmp_path / "data"), XDG_CACHE_HOME=str(tmp_path / "cache"))
    shots = {}
    for tab in ("positioner", "guided"):
        shots[tab] = tmp_path / f"{tab}.png"
        r = subprocess.run([sys.executable, "-m", "calib_gui.app", "--screenshot", str(shots[tab]), "--size", "1280x800",
                            "--tab", tab, "--language", "zh_CN", str(sample("hbs150_paper.yaml"))],
                           env=env, capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, r.stderr
    plain, guided = QImage(str(shots["positioner"])), QImage(str(shots["guided"]))
    assert (guided.width(), guided.height()) == (1280, 800)
    assert plain != guided  # the guide panel is shown above the tables


def test_background_solving_keeps_only_the_latest_answer(main_window, qtbot):
    w = main_window(sample("cell3_positioner.yaml"), background=True)
    m = w.positioner_tab.views[0].point_model()
    col = m.column_of("xyz.2")
    answers = []
    w.ctl.resultsChanged.connect(answers.append)
    m.setData(m.index(0, col), "-11.5")
    qtbot.waitUntil(lambda: w.ctl.solving)  # a worker is solving the first edit...
    m.setData(m.index(0, col), "-10.5")  # ...when the second one arrives
    assert w.ctl.wait_idle()
    assert len(answers) == 1  # the stale answer was dropped, not shown
    expect = core.solve(copy.deepcopy(w.ctl.session))
    assert w.ctl.session.positioners[0].axes[0].touches[0].xyz[2] == -10.5
    assert w.ctl.results.positioners[0][1].link_length == pytest.approx(expect.positioners[0][1].link_length, abs=1e-12)
    assert w.positioner_tab.results.fields["link_length"].text().startswith(f"{expect.positioners[0][1].link_length:.3f}")


def test_world_fit_and_measured_by_choosers(main_window, qtbot):
    w = main_window(sample("cell3_positioner.yaml"))
    w.tabs.setCurrentWidget(w.cell_tab)
    combo = w.cell_tab.graph.world_box
    combo.setCurrentIndex(combo.findData("B"))
    qtbot.waitUntil(lambda: w.ctl.session.world == "B")
    w.ctl.wait_idle()
    s = copy.deepcopy(w.ctl.session)
    expect = core.solve(s)
    assert np.allclose(w.ctl.results.frames["B"], np.eye(4)) and np.allclose(w.ctl.results.frames["A"], expect.frames["A"])
    t = w.cell_panel.frames_table
    row = [t.item(r, 0).text() for r in range(t.rowCount())].index("A")
    assert [float(t.item(row, c).text()) for c in (2, 3, 4)] == pytest.approx(expect.frames["A"][:3, 3].tolist(), abs=6e-4)
    w.tabs.setCurrentWidget(w.positioner_tab)
    tab = w.positioner_tab
    tab.fit_combo.activated.emit(tab.fit_combo.findData("circle"))
    tab.measured_combo.activated.emit(tab.measured_combo.findText("B"))
    assert (w.ctl.session.positioners[0].fit, w.ctl.session.positioners[0].measured_by) == ("circle", "B")
    w.ctl.wait_idle()
    assert w.ctl.results.positioners[0][1].fit == "circle"
    assert "B's base (circle fit)" in tab.results.title.text()
    rt = w.robots_tab
    w.tabs.setCurrentWidget(rt)
    rt.method_combo.activated.emit(rt.method_combo.findData("paper"))
    assert w.ctl.session.pairs[0].method == "paper"
    assert w.ctl.undo_stack.count() == 4


def test_open_dialog_asks_about_unsaved_changes_only_for_sessions(main_window, dialogs, tmp_path):
    w = main_window(sample("hbs150_paper.yaml"))
    m = w.positioner_tab.views[0].point_model()
    m.setData(m.index(0, m.column_of("label")), "edited")
    csv = tmp_path / "pts.csv"
    csv.write_text("label,tilt,turn,x,y,z\nB9,45,0,1,2,3\n", encoding="utf-8")
    dialogs.files.append(str(csv))
    w.open_dialog()  # a point file joins the open session: no question
    assert dialogs.kinds() == ["open"] and len(w.ctl.session.positioners[0].axes[0].touches) == 5
    dialogs.files.append(str(sample("dual_rb08.yaml")))
    dialogs.answers.append(B.Discard)
    w.open_dialog()
    assert dialogs.kinds() == ["open", "open", "question"] and w.ctl.path == sample("dual_rb08.yaml")
