"""Translations (Qt's .ts/.qm, English and Simplified Chinese complete and current), the language
choice, and a font that shows Chinese names (a positioner called 左变位机) instead of boxes."""
from __future__ import annotations

import ast
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from PySide6.QtCore import Qt
from PySide6.QtGui import QFont, QFontMetrics, QRawFont
from PySide6.QtWidgets import QApplication, QMessageBox

from calib_gui import i18n

from .conftest import sample

ROOT = Path(__file__).resolve().parents[2]
TOOLS = Path(sys.executable).parent
CHINESE_NAME = "左变位机"


@pytest.fixture
def app_font(qapp):
    """Restores the application font after a test that sets up the CJK fallback."""
    saved = QFont(qapp.font())
    yield qapp
    qapp.setFont(saved)


def messages(ts: Path) -> list[ET.Element]:
    return list(ET.parse(ts).getroot().iter("message"))


@pytest.mark.parametrize("code", sorted(i18n.LANGUAGES))
def test_every_message_is_translated(code):
    ts = i18n.I18N / f"basecal_{code}.ts"
    msgs = messages(ts)
    assert len(msgs) > 100
    unfinished = [m.find("source").text for m in msgs if m.find("translation").get("type") == "unfinished"]
    assert unfinished == []
    for m in msgs:
        src, tr = m.find("source").text, m.find("translation").text or ""
        assert tr.strip(), src
        # the placeholders survive the translation, and none is an f-string's (formatted before the lookup)
        assert sorted(re.findall(r"\{[^}]*\}", src)) == sorted(re.findall(r"\{[^}]*\}", tr)), src
        assert src.count("\t") == tr.count("\t"), src  # "Add row\tCtrl++" keeps its shortcut column
        if code == "zh_CN" and "&" in src.replace("&&", ""):
            assert "&" in tr.replace("&&", ""), src  # the mnemonic stays (as "(&F)")
    assert i18n.qm_path(code).is_file()


#: Calls whose text arguments reach the operator: status lines, the undo texts Edit > Undo shows, signal payloads,
#: and the texts of widgets, menus and tabs.
SHOWN_CALLS = {"emit", "showMessage", "show_status", "beginMacro", "set_fields", "insert_touches", "remove_touches", "compound",
               "setText", "setToolTip", "setWindowTitle", "setPlaceholderText", "setStatusTip", "setTitle", "setLabelText",
               "addItem", "addTab", "setTabText", "addAction", "addMenu", "setHorizontalHeaderLabels",
               "QLabel", "QPushButton", "QAction", "QCheckBox", "QGroupBox", "QRadioButton"}
MESSAGE_BOXES = {"critical", "warning", "information", "question"}  # of QMessageBox (a logger's warning is not shown)


def _prose(node: ast.AST) -> bool:
    """An English text written in place: words and a space (an f-string's fields count as words), leaving out
    names and formulas (``T_{0}_in_{1}``, ``slave.0``)."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        text = node.value
    elif isinstance(node, ast.JoinedStr):
        text = "".join(v.value if isinstance(v, ast.Constant) else "{}" for v in node.values)
    else:
        return False
    words = [w for w in text.split() if "_" not in w and "." not in w]
    return len(words) > 1 and any(re.search(r"[A-Za-z]{2,}", w) for w in words)


def test_no_english_text_reaches_the_operator_without_tr():
    """A status line, an undo text or a message box written as a plain string stays English in zh_CN: "撤销 add a
    tilt touch" on the Undo button.  Every such text goes through tr() (the undo commands' constructors too)."""
    bad = []
    for p in sorted((ROOT / "calib_gui").rglob("*.py")):
        for n in ast.walk(ast.parse(p.read_text(encoding="utf-8"))):
            if not isinstance(n, ast.Call):
                continue
            f = n.func
            name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", "")
            owner = f.value.id if isinstance(f, ast.Attribute) and isinstance(f.value, ast.Name) else ""
            shown = name in SHOWN_CALLS or name.endswith("Command") or (name in MESSAGE_BOXES and owner == "QMessageBox")
            bad += [f"{p.relative_to(ROOT)}:{n.lineno}: {ast.unparse(a)}" for a in n.args if shown and _prose(a)]
    assert bad == []


@pytest.mark.skipif(shutil.which("pyside6-lupdate", path=str(TOOLS)) is None, reason="PySide6 tools not installed")
def test_no_f_string_is_looked_up():
    """tr(f"...") is formatted before the lookup and never matches a translation: placeholders + .format instead."""
    bad = [f"{p.relative_to(ROOT)}:{n}" for p in (ROOT / "calib_gui").rglob("*.py")
           for n, line in enumerate(p.read_text(encoding="utf-8").splitlines(), 1) if re.search(r"\btr\(\s*f[\"']", line)]
    assert bad == []


def test_ts_files_cover_the_sources_and_qm_files_are_current(tmp_path):
    """lupdate over the GUI's sources finds no text missing from the .ts; lrelease gives the committed .qm."""
    sources = sorted(str(p) for p in (ROOT / "calib_gui").rglob("*.py"))
    fresh = tmp_path / "fresh.ts"
    subprocess.run([str(TOOLS / "pyside6-lupdate"), *sources, "-ts", str(fresh)], check=True, capture_output=True)
    found = {m.find("source").text for m in messages(fresh)} - {None}
    for code in i18n.LANGUAGES:
        have = {m.find("source").text for m in messages(i18n.I18N / f"basecal_{code}.ts")}
        assert found - have == set(), f"{code}: new texts; run pyside6-lupdate and translate them"
        qm = tmp_path / f"{code}.qm"
        subprocess.run([str(TOOLS / "pyside6-lrelease"), "-silent", str(i18n.I18N / f"basecal_{code}.ts"), "-qm", str(qm)],
                       check=True, capture_output=True)
        assert qm.read_bytes() == i18n.qm_path(code).read_bytes(), f"{code}: the .qm is older than its .ts: run pyside6-lrelease"


def test_language_is_remembered_and_chinese_shows_chinese_menus(main_window, settings, dialogs):
    w = main_window(None)
    assert set(w.language_actions) == set(i18n.LANGUAGES)
    assert w.language_menu.title() == "&Language (applies at next start)"  # the switch is not live: the menu says so
    dialogs.answers.append(QMessageBox.StandardButton.No)  # "Start BaseCal again now?": later
    w.language_actions["zh_CN"].trigger()
    assert dialogs.shown[-1][0] == "question" and "Start BaseCal again now, in" in dialogs.shown[-1][2]
    assert settings.value(i18n.SETTINGS_KEY) == "zh_CN" and i18n.language(settings) == "zh_CN"
    assert "applies when BaseCal is started again" in w.statusBar().currentMessage()
    assert w.language_actions["zh_CN"].isChecked() and not w.language_actions["en"].isChecked()
    assert i18n.install_translator("zh_CN")
    try:
        w2 = main_window(sample("hbs150_paper.yaml"))  # what a restart builds
        titles = [a.text() for a in w2.menuBar().actions()]
        assert titles[0] == "文件(&F)" and titles[-1] == "帮助(&H)", titles
        assert [w2.tabs.tabText(i) for i in range(3)] == ["变位机(&P)", "多机器人(&U)", "工作站(&C)"]
        assert w2.view3d_dock.windowTitle() == "三维视图"
        assert w2.language_menu.title() == "语言（下次启动时生效）(&L)"
    finally:
        i18n.install_translator("en")
    w3 = main_window(None)
    assert w3.menuBar().actions()[0].text() == "&File"


def test_chinese_names_have_glyphs_in_the_gui_font(app_font):
    qapp = app_font
    family = i18n.setup_fonts(qapp)
    assert family is not None, "no CJK font installed (Debian: fonts-noto-cjk)"
    assert family in qapp.font().families()
    raw = QRawFont.fromFont(QFont(family))
    assert all(raw.supportsCharacter(ch) for ch in CHINESE_NAME)
    # the application font (Latin family first) still resolves every character: no boxes
    fm = QFontMetrics(qapp.font())
    assert all(fm.inFontUcs4(ord(ch)) for ch in CHINESE_NAME)


def test_a_chinese_positioner_name_is_shown(main_window, app_font):
    qapp = app_font
    i18n.setup_fonts(qapp)
    from core.io.session_file import load_session

    session = load_session(sample("hbs150_paper.yaml"))
    session.positioners[0].name = CHINESE_NAME
    w = main_window(None, session=session)
    combo = w.positioner_tab.combo
    assert combo.itemText(0) == CHINESE_NAME
    fm = QFontMetrics(combo.font())
    assert all(fm.inFontUcs4(ord(ch)) for ch in CHINESE_NAME)
    QApplication.processEvents()


def test_choosing_a_language_offers_a_restart_that_reopens_the_session_file(main_window, settings, dialogs, monkeypatch, tmp_path):
    from PySide6.QtCore import QProcess

    started: list[tuple[str, list[str]]] = []
    monkeypatch.setattr(QProcess, "startDetached", lambda program, args: started.append((program, list(args))) or True)
    path = tmp_path / "cell.yaml"
    path.write_text(sample("hbs150_paper.yaml").read_text(encoding="utf-8"), encoding="utf-8")
    w = main_window(path)
    w.ctl.rename_positioner(0, "P2")  # an unsaved change: asked about first
    dialogs.answers.extend([QMessageBox.StandardButton.Yes, QMessageBox.StandardButton.Cancel])
    w.language_actions["zh_CN"].trigger()
    assert started == [] and w.isVisible()  # cancelled at "Save the changes?": nothing restarts, nothing lost
    assert settings.value(i18n.SETTINGS_KEY) == "zh_CN"  # the choice is kept for the next start
    dialogs.answers.extend([QMessageBox.StandardButton.Yes, QMessageBox.StandardButton.Save])
    w.language_actions["en"].trigger()
    assert started == [(sys.executable, ["-m", "calib_gui.app", str(path)])]
    assert not w.isVisible() and "P2" in path.read_text(encoding="utf-8")  # saved, then closed without asking again
    assert [k for k in dialogs.kinds()] == ["question", "question", "question", "question"]
    assert settings.value(i18n.SETTINGS_KEY) == "en"
    w.language_actions["en"].trigger()  # the language it already has: no question
    assert len(dialogs.shown) == 4


def test_the_undo_button_names_the_guides_touch_in_chinese(main_window, qtbot, chinese):
    """The guide's *Add a tilt touch at 15 deg* in zh_CN: the Undo button and the status line say it in Chinese
    (they read "撤销 add a tilt touch")."""
    from .conftest import activate, key

    w = main_window(sample("hbs150_paper.yaml"))
    activate(qtbot, w)
    w.positioner_tab.views[0].setFocus()
    key(qtbot, Qt.Key.Key_G, Qt.KeyboardModifier.ControlModifier | Qt.KeyboardModifier.ShiftModifier)
    w.ctl.wait_idle(30_000)
    qtbot.mouseClick(w.positioner_tab.guide.add_button, Qt.MouseButton.LeftButton)
    assert "添加一个 tilt 触点" in w.undo_action.text()
    assert w.statusBar().currentMessage() == "tilt：在 15 deg 处再触碰一次；表格上方的面板会说明位置"
