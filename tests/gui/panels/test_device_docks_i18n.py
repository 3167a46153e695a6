"""The Robot and alignment docks in Simplified Chinese: every label, button, title and tooltip they show is
translated; what stays Latin is a proper noun, a unit, a number, an address or a name from the session.
Device faults: a Chinese heading (from the error class) over the core's English detail line, kept as it is.

With ``BASECAL_SHOTS=folder`` the docks are also saved as PNGs (window at 1280x800, both languages)."""
from __future__ import annotations

import os
import re
from collections.abc import Iterator
from pathlib import Path

import pytest
from PySide6.QtCore import Qt
from PySide6.QtGui import QFontMetricsF
from PySide6.QtWidgets import QAbstractButton, QAbstractSpinBox, QDockWidget, QGroupBox, QLabel, QWidget

from calib_gui import i18n
from calib_gui.panels.alignment import AlignmentPanel
from calib_gui.panels.robot import RobotPanel
from core.model.session import Axis, Positioner, Session, Touch
from core.robot import RobotConnectError
from core.robot.sim import forget_cells
from core.sensor import SIM_URL, PortInfo, forget_boards

SHOTS = os.environ.get("BASECAL_SHOTS")
CJK = re.compile(r"[\u4e00-\u9fff]")
#: Addresses, URLs and file paths (shown as typed).
ADDRESS = re.compile(r"\S+://\S*|docs/\S+|\S+\.md\b")
#: Proper nouns, protocol words and units that are the same in every language.
PROPER = {"BaseCal", "TCP", "mm", "LaserBuzz", "HELLO", "LEVEL", "BUZ", "URL", "IP", "F9",
          "KUKA", "KL", "ABB", "IRBT", "eax_a"}  # controller and track product names, an ABB axis name
#: Names from the session and the simulated cell (user data, never translated).
SESSION_NAMES = {"HBS150", "tilt", "turn"}


def english_words(text: str, allowed: set[str]) -> list[str]:
    """Words with two or more Latin letters that are neither a proper noun nor an allowed name."""
    words = re.findall(r"[A-Za-z][A-Za-z0-9_\-]*", ADDRESS.sub(" ", text))
    return [w for w in words if sum(c.isalpha() for c in w) >= 2 and w not in PROPER | allowed]


def shown_texts(dock: QDockWidget) -> Iterator[tuple[str, str]]:
    """(widget, text) of every text the dock shows: its title, labels, buttons, group titles, suffixes, tooltips."""
    yield "title", dock.windowTitle()
    for w in dock.findChildren(QWidget):
        if not w.isVisibleTo(dock):
            continue
        name = w.objectName() or type(w).__name__
        if isinstance(w, (QLabel, QAbstractButton)):
            yield name, w.text()
        if isinstance(w, QGroupBox):
            yield name, w.title()
        if isinstance(w, QAbstractSpinBox):
            yield name, w.suffix() if hasattr(w, "suffix") else ""
        yield name + " tooltip", w.toolTip()


def untranslated(dock: QDockWidget, allowed: set[str] = frozenset()) -> list[tuple[str, str]]:
    return [(name, text) for name, text in shown_texts(dock) if english_words(text, set(allowed))]



def template() -> Session:
    tilt = [Touch([None, None], [None] * 3, label=f"B{i + 1}", feature="B") for i in range(4)]
    return Session(robots=["A"], positioners=[Positioner("HBS150", "A", [Axis("tilt", tilt), Axis("turn", [])])])


def test_the_checker_finds_english():
    assert english_words("\u2013 NOT CONNECTED", set()) == ["NOT", "CONNECTED"]
    assert english_words("TCP 1.000, 2.000, 3.000 mm\nE1 30.000", set()) == []
    assert english_words("sim://gui?robot=A - 已连接", set()) == []
    assert english_words("记录到：HBS150 / tilt / new row 5", {"HBS150", "tilt"}) == ["new", "row"]


@pytest.mark.parametrize("code", ["zh_CN", "en"])
def test_robot_dock_in_a_training_cell_is_all_chinese(main_window, qtbot, code):
    forget_cells()
    if code == "zh_CN":
        assert i18n.install_translator("zh_CN")
    try:
        w = main_window(None, session=template(), alignment=AlignmentPanel(None))
        panel, align = w.robot_panel, w.alignment_panel
        if code == "zh_CN":  # before connecting: the NOT CONNECTED dock
            assert untranslated(panel) == [] and untranslated(align) == []
            assert panel.indicator.text() == "\u2013 未连接" and align.indicator.text() == "\u2013 无设备"
            assert panel.driver_combo.itemText(0) == "模拟工作站（训练）"
            assert w.robot_panel.toggleViewAction().text() == "机器人"
        panel.choose_driver("sim", "zh-dock?seed=7&robot=A")
        qtbot.mouseClick(panel.connect_button, Qt.MouseButton.LeftButton)
        qtbot.waitUntil(lambda: panel.connected and align.indicator_look in ("aligned", "not_aligned"), timeout=15_000)
        panel.approach("B")
        qtbot.waitUntil(lambda: panel.reading_label.text() != "", timeout=5000)
        view = w.positioner_tab.views[0]
        view.setFocus()
        view.set_cell(1, 0)
        qtbot.waitUntil(lambda: "B2" in panel.target_label.text(), timeout=2000)
        if code == "zh_CN":
            names = SESSION_NAMES | set(panel.cell.features)
            assert untranslated(panel, names) == [] and untranslated(align, names) == []
            assert panel.indicator.text() == "\u2714 已连接" and panel.target_label.text() == "记录到：HBS150 / tilt / B2"
            assert panel.status_label.text() == "sim://zh-dock?seed=7&robot=A - 已连接"
            assert panel.jog_pad.pin_label.text().startswith("偏离 B 的轴线")
        if SHOTS:
            save_shots(w, qtbot, code)
    finally:
        i18n.install_translator("en")
        forget_cells()


def save_shots(w, qtbot, code: str) -> None:
    shots = Path(SHOTS)
    shots.mkdir(parents=True, exist_ok=True)
    w.resize(1280, 800)
    for dock, name in ((w.robot_panel, "robot"), (w.alignment_panel, "alignment")):
        dock.show()
        dock.raise_()
        w.flush()
        qtbot.wait(200)
        w.grab().save(str(shots / f"window_{name}_{code}_1280x800.png"))
        dock.grab().save(str(shots / f"dock_{name}_{code}.png"))


def test_alignment_dock_with_the_simulated_board_is_all_chinese(qtbot, chinese):
    forget_boards()
    panel = AlignmentPanel(None, port_lister=lambda: [PortInfo(SIM_URL, "Simulated LaserBuzz board")])
    qtbot.addWidget(panel)
    panel.show()
    try:
        assert panel.port_combo.currentText() == "模拟"
        panel.connect_sensor("sim://zh-board?beam=0")
        qtbot.waitUntil(lambda: panel.indicator_look == "not_aligned", timeout=5000)
        assert panel.jog_box.isVisible() and untranslated(panel) == []
        assert panel.indicator.text() == "\u2716 未对准" and panel.level_bar.format().startswith("光强")
        assert panel.pin_label.text().startswith("针尖 1.000, 0.000, 0.000 mm")
        assert panel.target_label.text() == "已对准时记录到：未选择触点行"
        if SHOTS:
            panel.resize(226, 700)  # the dock's width in a 1280x800 window
            qtbot.wait(100)
            panel.grab().save(str(Path(SHOTS) / "dock_alignment_board_zh_CN.png"))
    finally:
        panel.shutdown()
        forget_boards()


def test_faults_are_a_chinese_heading_over_the_core_detail(main_window, qtbot, settings, chinese):
    def refuse(url: str):
        raise RobotConnectError(url, "connection refused on port 7000", "KUKA")

    panel = RobotPanel(refuse, settings)
    w = main_window(None, robot=panel)
    panel.choose_driver("kuka", "10.0.0.9")
    assert not panel.connect_robot()
    assert panel.indicator.text() == "\u26a0 故障"
    assert panel.status_label.text() == "无法连接到控制器\nKUKA kuka://10.0.0.9: connection refused on port 7000"
    assert panel.indicator.toolTip() == panel.status_label.text()
    assert w.device_label.text() == "\u26a0 机器人故障：KUKA kuka://10.0.0.9: connection refused on port 7000"
    if SHOTS:
        w.resize(1280, 800)
        panel.raise_()
        w.flush()
        qtbot.wait(200)
        panel.grab().save(str(Path(SHOTS) / "dock_robot_fault_zh_CN.png"))
    align = AlignmentPanel(lambda url: (_ for _ in ()).throw(ValueError("sensor URL must not be empty")),
                           port_lister=lambda: [])
    qtbot.addWidget(align)
    assert not align.connect_sensor("")
    assert align.status_label.text() == "端口或 URL 无效\n（无端口）：sensor URL must not be empty"


@pytest.mark.parametrize("code", ["en", "zh_CN"])
def test_the_docks_fit_the_dock_width_of_a_1280x800_window(qtbot, code):
    """At 1280x800 the right dock area is about 226 px wide: no text or group may make the docks wider
    (they would scroll sideways and cut the Connect row); the big indicator shrinks its font to fit."""
    forget_cells()
    forget_boards()
    assert i18n.install_translator(code)
    robot, align = RobotPanel(None), AlignmentPanel(None, port_lister=lambda: [])
    try:
        for dock in (robot, align):
            qtbot.addWidget(dock)
            dock.show()
        robot.connect_robot("sim://fit?robot=A")  # the training box shows
        align.connect_sensor("sim://fit-board")  # the jog pad shows
        qtbot.waitUntil(lambda: robot.training_box.isVisible() and align.jog_box.isVisible(), timeout=5000)
        for dock in (robot, align):
            body = dock.widget().widget()
            assert body.minimumSizeHint().width() <= 226 - 16, (dock.objectName(), body.minimumSizeHint())
        robot.disconnect_robot()  # the longest word: NOT CONNECTED
        robot.resize(200, 600)
        qtbot.waitUntil(lambda: robot.indicator.width() < 200, timeout=2000)
        ind = robot.indicator
        if code == "en":
            assert ind.font().pointSizeF() < ind._largest  # shrunk ("\u2013 未连接" fits at full size)
        assert QFontMetricsF(ind.font()).horizontalAdvance(ind.text()) <= ind.contentsRect().width()
    finally:
        robot.shutdown()
        align.shutdown()
        i18n.install_translator("en")
        forget_cells()
        forget_boards()
