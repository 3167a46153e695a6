"""Recovery copies: written after edits, cleared on save and exit, offered after a real crash."""
from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from PySide6.QtWidgets import QMessageBox

from calib_gui.session.autosave import BACKGROUND_TOUCHES, Autosaver, RecoveryStore
from calib_gui.session.document import ListRef, SessionDocument
from calib_gui.session.undo import SetFieldsCommand
from core.io.session_file import load_session

from ..conftest import sample
from .test_big_session import big_session_file

B = QMessageBox.StandardButton
ROOT = Path(__file__).resolve().parents[3]

CRASHER = textwrap.dedent("""
    import os, sys
    from calib_gui.session.autosave import RecoveryStore
    from core.io.session_file import load_session

    folder, original, mode = sys.argv[1:4]
    s = load_session(original)
    s.pairs[0].touches[0].label = "unsaved edit"
    store = RecoveryStore(folder)
    store.write(s, original)
    print(store.slot, flush=True)
    if mode == "crash":
        os._exit(1)          # no clean-up: what a crash leaves behind
    sys.stdin.readline()     # a window that is still running
""")


def run_other_window(folder: Path, mode: str) -> subprocess.Popen:
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen", PYTHONPATH=str(ROOT))
    proc = subprocess.Popen([sys.executable, "-c", CRASHER, str(folder), str(sample("dual_rb08.yaml")), mode],
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    line = proc.stdout.readline().strip()
    assert line, proc.stderr.read()
    proc.slot = line  # type: ignore[attr-defined]
    return proc


def edit(w, label: str = "edited") -> None:
    m = w.robots_tab.views[0].point_model()
    m.setData(m.index(0, m.column_of("label")), label)


def test_a_recovery_copy_follows_each_edit(main_window, qtbot, tmp_path):
    w = main_window(sample("dual_rb08.yaml"), autosave_ms=50)
    store = w.autosaver.store
    edit(w)
    assert not store.session_file.exists()  # a few seconds (here 50 ms) after the edit, not during it
    qtbot.waitUntil(store.session_file.exists)
    assert load_session(store.session_file) == w.ctl.session
    meta = json.loads(store.session_file.with_suffix(".json").read_text())
    assert meta["original"] == str(sample("dual_rb08.yaml")) and meta["pid"] == os.getpid()
    w.ctl.save(tmp_path / "saved.yaml")
    assert not store.session_file.exists()  # saved: nothing to recover
    edit(w, "edited again")
    w.autosaver.save_now()
    assert store.session_file.exists()
    w.ctl.undo_stack.undo()  # back to the saved state
    assert not store.session_file.exists()


def test_clean_exit_leaves_nothing_behind(main_window, dialogs, tmp_path):
    folder = tmp_path / "rec"
    w = main_window(sample("dual_rb08.yaml"), recovery=folder, autosave_ms=50)
    edit(w)
    w.autosaver.save_now()
    assert sorted(p.suffix for p in folder.iterdir()) == [".json", ".lock", ".yaml"]
    dialogs.answers.append(B.Discard)
    w.close()
    assert list(folder.iterdir()) == []


def test_after_a_crash_the_next_start_offers_to_restore(main_window, dialogs, tmp_path):
    folder = tmp_path / "rec"
    folder.mkdir()
    proc = run_other_window(folder, "crash")
    assert proc.wait(timeout=60) == 1
    assert (folder / f"{proc.slot}.lock").exists()  # the crashed window's lock is still there
    w = main_window(None, recovery=folder)
    dialogs.answers.append(B.Yes)
    assert w.offer_recovery()
    assert "did not close properly" in dialogs.shown[-1][2] and "dual_rb08.yaml" in dialogs.shown[-1][2]
    s = w.ctl.session
    assert s.pairs[0].touches[0].label == "unsaved edit"
    assert w.ctl.path == sample("dual_rb08.yaml") and w.ctl.dirty and w.isWindowModified()
    assert not (folder / f"{proc.slot}.yaml").exists() and not (folder / f"{proc.slot}.lock").exists()
    assert load_session(w.autosaver.store.session_file) == s  # now protected by this window's copy
    assert not w.offer_recovery()  # offered once


def test_a_declined_recovery_is_discarded(main_window, dialogs, tmp_path):
    folder = tmp_path / "rec"
    folder.mkdir()
    assert run_other_window(folder, "crash").wait(timeout=60) == 1
    w = main_window(sample("hbs150_paper.yaml"), recovery=folder)
    dialogs.answers.append(B.No)
    assert not w.offer_recovery()
    assert w.ctl.path == sample("hbs150_paper.yaml") and not w.ctl.dirty
    assert [p for p in folder.iterdir() if p.suffix == ".yaml"] == []


def test_a_running_window_is_not_a_crash(main_window, tmp_path):
    folder = tmp_path / "rec"
    folder.mkdir()
    proc = run_other_window(folder, "wait")
    try:
        store = RecoveryStore(folder)
        assert store.find_orphans() == []  # its lock is held by a live process
        proc.kill()
        proc.wait(timeout=60)
        (rec,) = store.find_orphans()  # killed: now it is a left-over
        assert rec.slot == proc.slot and load_session(rec.session_file).pairs[0].touches[0].label == "unsaved edit"
        other = RecoveryStore(folder)
        assert other.find_orphans() == []  # claimed by the first store: never restored twice
        store.discard(rec)
        store.release()
        other.release()
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(timeout=60)


def test_an_unreadable_copy_is_reported_and_dropped(main_window, dialogs, tmp_path):
    folder = tmp_path / "rec"
    folder.mkdir()
    (folder / "4242-dead.yaml").write_text("format: basecal-session\nversion: 1\nrobots: [A, A]\n")
    w = main_window(sample("dual_rb08.yaml"), recovery=folder)
    dialogs.answers.append(B.Yes)
    assert not w.offer_recovery()
    assert "Recovery copy unreadable" in w.statusBar().currentMessage()
    assert not (folder / "4242-dead.yaml").exists()
    assert w.ctl.path == sample("dual_rb08.yaml")


def test_a_failing_recovery_copy_says_so_and_keeps_the_session(main_window, qtbot, tmp_path):
    folder = tmp_path / "rec"
    w = main_window(sample("dual_rb08.yaml"), recovery=folder)
    for p in folder.iterdir():
        p.unlink()
    folder.rmdir()  # the disk "went away"
    edit(w)
    with qtbot.waitSignal(w.autosaver.failed) as sig:
        w.autosaver.save_now()
    assert sig.args[0].startswith("Recovery copy could not be written:")
    assert w.statusBar().currentMessage() == sig.args[0]
    assert w.ctl.dirty and w.ctl.session.pairs[0].touches[0].label == "edited"


def test_store_refuses_a_taken_slot(tmp_path):
    a = RecoveryStore(tmp_path, slot="same")
    with pytest.raises(OSError) as info:
        RecoveryStore(tmp_path, slot="same")
    # the lock's reason in words, not Qt's enum name (LockError.LockFailedError)
    assert str(info.value) == f"{tmp_path}: cannot lock recovery slot same (another BaseCal window holds it)"
    a.release()


def test_a_big_session_is_copied_on_a_worker_and_edits_meanwhile_go_into_the_next_copy(qtbot, tmp_path):
    path = big_session_file(tmp_path, 2 * BACKGROUND_TOUCHES + 2)  # just over the threshold
    doc = SessionDocument(load_session(path), path)
    store = RecoveryStore(tmp_path / "rec")
    saver = Autosaver(doc, store, delay_ms=20)
    ref = ListRef("axis", 0, 0)
    doc.push(SetFieldsCommand(doc, ref, [(0, "label", "first")], "edit"))
    with qtbot.waitSignal(saver.saved, timeout=30_000):
        pass  # written by the worker: the event loop ran meanwhile
    assert saver.wait_written()
    copy = load_session(store.session_file)
    assert copy.positioners[0].axes[0].touches[0].label == "first" and copy == doc.session
    doc.push(SetFieldsCommand(doc, ref, [(1, "label", "second")], "edit"))
    with qtbot.waitSignal(saver.saved, timeout=30_000):
        pass
    assert load_session(store.session_file) == doc.session
    doc.push(SetFieldsCommand(doc, ref, [(2, "label", "third")], "edit"))
    qtbot.waitUntil(lambda: not saver.timer.isActive(), timeout=5_000)  # the worker is writing (or has written)
    doc.mark_saved(path)  # saved meanwhile: no copy may be left behind when the worker finishes
    assert saver.wait_written()
    qtbot.wait(50)
    assert not store.session_file.exists()
    saver.close()
    assert not (tmp_path / "rec" / f"{store.slot}.lock").exists()


def test_a_failing_recovery_copy_is_told_in_the_installed_language_and_names_the_file(main_window, qtbot, tmp_path,
                                                                                       monkeypatch):
    from calib_gui import core_text
    from calib_gui.session import autosave
    from tests.support.fake_translation import marked

    monkeypatch.setattr(autosave, "tr", marked)
    monkeypatch.setattr(core_text, "tr", marked)
    folder = tmp_path / "rec"
    w = main_window(sample("dual_rb08.yaml"), recovery=folder)
    for p in folder.iterdir():
        p.unlink()
    folder.rmdir()
    folder.write_text("not a folder any more")  # the copy goes under a regular file: Qt cannot open it
    edit(w)
    with qtbot.waitSignal(w.autosaver.failed) as sig:
        w.autosaver.save_now()
    copy = w.autosaver.store.session_file
    assert re.fullmatch(rf"<Recovery copy could not be written: <{re.escape(str(copy))}: cannot open for writing \(.+\)>>",
                        sig.args[0]), sig.args[0]
