"""What the panels show of the core's texts, in Simplified Chinese: the diagnostics of an inconsistent session,
its verdict banner and status-bar line, the solver's problems.  What may stay Latin is a unit, a touch label,
a name from the session or an identifier of the session file (``least_squares``)."""
from __future__ import annotations

import re
from pathlib import Path

import pytest

import core
from calib_gui import i18n

from ..conftest import sample

CJK = re.compile(r"[\u4e00-\u9fff]")



#: Proper nouns, units and identifiers that are the same in every language (the session's own words too).
LATIN = {"mm", "deg", "rad", "sigma", "RMS", "LOO", "chi2", "HBS150", "tilt", "turn", "known_angles", "least_squares",
         "touch_sigma", "BaseCal", "XYZ", "TCP", "dof"}


def english_words(text: str, allowed: set[str] = frozenset()) -> list[str]:
    words = re.findall(r"[A-Za-z][A-Za-z0-9_\-]*", text)
    return [w for w in words if sum(c.isalpha() for c in w) >= 2 and w not in LATIN | set(allowed)
            and not re.fullmatch(r"[A-Z]\d+", w)]  # touch labels B3, H1


def flipped_b3(tmp_path: Path) -> Path:
    """The paper's session with B3's Z typed with the wrong sign (the verdict names B3, the fit is inconsistent)."""
    text = sample("hbs150_paper.yaml").read_text(encoding="utf-8")
    assert "[1028.76, 145.397, 40.221]" in text
    path = tmp_path / "flipped.yaml"
    path.write_text(text.replace("[1028.76, 145.397, 40.221]", "[1028.76, 145.397, -40.221]"), encoding="utf-8")
    return path


def test_an_inconsistent_session_in_chinese_diagnostics_and_verdict(main_window, tmp_path, chinese):
    w = main_window(flipped_b3(tmp_path))
    assert w.ctl.wait_idle()
    tab = w.positioner_tab
    panel = tab.diagnostics
    tab.side_tabs.setCurrentWidget(panel)
    w.ctl.wait_idle()
    texts = {"consistency": panel.consistency.text(), "outliers": panel.outliers.text(), "influence": panel.influence.text(),
             "warnings": panel.warnings.text()}
    table = panel.touch_table
    texts |= {f"touch {r},{c}": panel.cell_text(table, r, c) for r in range(table.rowCount()) for c in range(table.columnCount())}
    texts |= {f"touch tip {r}": table.item(r, 0).toolTip() for r in range(table.rowCount())}
    texts |= {f"header {c}": table.horizontalHeaderItem(c).text() for c in range(table.columnCount())}
    bad = {k: english_words(v) for k, v in texts.items() if english_words(v)}
    assert bad == {}
    assert "残差过大" in texts["consistency"] and "离群点" in texts["outliers"]
    tab.side_tabs.setCurrentWidget(tab.results)
    banner = tab.results.verdict_banner
    assert banner.isVisible() and CJK.search(banner.label.text())
    assert english_words(banner.label.text()) == [], banner.label.text()
    assert [english_words(b.text()) for b in banner.buttons] == [[]] * len(banner.buttons)
    assert all(english_words(b.toolTip()) == [] for b in banner.buttons)
    assert english_words(w.verdict_label.text()) == [] and english_words(w.verdict_label.toolTip()) == []


def test_solver_problems_in_the_results_panel_in_chinese(main_window, tmp_path, chinese):
    s = core.load_session(sample("hbs150_paper.yaml"))
    del s.positioners[0].axes[1].touches[2:]  # turn: 2 touches
    w = main_window(None, session=s)
    assert w.ctl.wait_idle()
    lines = w.positioner_tab.results.problems.lines
    assert any("轴“turn”至少需要 3 个启用的触点，实际 2 个" in line for line in lines), lines
    assert all(english_words(line) == [] for line in lines), lines


@pytest.mark.parametrize("code", ["zh_CN", "en"])
def test_the_cell_tab_shows_both_copy_buttons_whole_at_1280x800(main_window, qtbot, code):
    """The narrow layout gives the frames pane about 280 px: the 4x4 and its copy buttons fit it, no scrolling."""
    from PySide6.QtCore import QPoint, QRect
    from PySide6.QtWidgets import QScrollArea

    assert i18n.install_translator(code)
    try:
        w = main_window(sample("cell3_loop.yaml"))
        w.resize(1280, 800)
        w.tabs.setCurrentWidget(w.cell_tab)
        w.flush()
        qtbot.wait(50)
        panel = w.cell_panel
        viewport = panel.findChild(QScrollArea).viewport()
        buttons = [panel.copy_row.itemAt(i).widget() for i in range(panel.copy_row.count())]
        buttons = [b for b in buttons if b is not None]
        assert len(buttons) == 2 and all(b.isVisible() for b in buttons)
        for b in buttons:
            assert viewport.rect().contains(QRect(b.mapTo(viewport, QPoint(0, 0)), b.size())), (b.text(), viewport.size())
            assert b.width() >= b.sizeHint().width()  # the text is not elided or cut
        assert viewport.rect().contains(QRect(panel.matrix_table.mapTo(viewport, QPoint(0, 0)), panel.matrix_table.size()))
    finally:
        i18n.install_translator("en")


def test_a_device_fault_detail_is_translated_with_its_address_kept(main_window, settings, chinese):
    from calib_gui.panels.robot import RobotPanel
    from core.note import Note
    from core.robot import RobotConnectError
    from core.robot.sim import forget_cells

    def refuse(url: str):
        raise RobotConnectError(url, Note("connection refused on port {0}", 7000), "KUKA")

    panel = RobotPanel(refuse, settings)
    w = main_window(None, robot=panel)
    panel.choose_driver("kuka", "10.0.0.9")
    assert not panel.connect_robot()
    assert panel.status_label.text() == "无法连接到控制器\nKUKA kuka://10.0.0.9: 端口 7000 拒绝连接"
    assert w.device_label.text() == "\u26a0 机器人故障：KUKA kuka://10.0.0.9: 端口 7000 拒绝连接"
    forget_cells()
    real = RobotPanel(None, settings)  # the core's own factory refuses the option
    try:
        assert not real.connect_robot("sim://zh-bad?tol=0")
        assert real.status_label.text().endswith("sim sim://zh-bad?tol=0: 选项 tol：必须 > 0"), real.status_label.text()
    finally:
        real.disconnect_robot()
        forget_cells()


def test_qts_own_dialog_buttons_are_chinese(chinese):
    """Qt's standard buttons (Close, Cancel, Yes, No) come from Qt's own translation, installed with ours."""
    from PySide6.QtWidgets import QDialogButtonBox

    B = QDialogButtonBox.StandardButton
    box = QDialogButtonBox(B.Close | B.Cancel | B.Yes | B.No)
    texts = [box.button(b).text() for b in (B.Close, B.Cancel, B.Yes, B.No)]
    assert all(CJK.search(t) for t in texts), texts


def test_plan_dialog_predictions_are_chinese(main_window, chinese):
    w = main_window(sample("hbs150_paper.yaml"))
    d = w.positioner_tab.open_plan_dialog()
    t = d.results_table
    rows = [t.verticalHeaderItem(r).text() for r in range(t.rowCount())]
    cols = [t.horizontalHeaderItem(c).text() for c in range(t.columnCount())]
    assert rows and all(english_words(x) == [] for x in rows + cols), (rows, cols)
    d.close()


def test_a_pair_verdict_and_its_suggestion_in_chinese(main_window, tmp_path, chinese):
    """Two digits swapped in P2's master Y: the pair's banner, its button and the status line say so in Chinese."""
    text = sample("dual_rb08.yaml").read_text(encoding="utf-8")
    assert "[1416.219, 125.268, 300.287]" in text
    path = tmp_path / "swapped.yaml"
    path.write_text(text.replace("[1416.219, 125.268, 300.287]", "[1416.219, 152.268, 300.287]"), encoding="utf-8")
    w = main_window(path)
    assert w.ctl.wait_idle()
    w.tabs.setCurrentWidget(w.robots_tab)
    banner = w.robots_tab.results.verdict_banner
    banner.refresh()
    assert banner.verdict is not None
    label = banner.label.text()
    assert "主机器人 Y" in label and "两位数字颠倒" in label and english_words(label, {"A-B"}) == [], label
    assert [english_words(b.text()) for b in banner.buttons] == [[]] and "125.268" in banner.buttons[0].text()
    assert "两位数字颠倒" in banner.buttons[0].toolTip()  # what was typed and the kind of slip: the line above, and the tooltip
    assert english_words(w.verdict_label.text(), {"A-B"}) == [] and "A-B" in w.verdict_label.text()


def test_a_refused_sensor_url_says_why_in_chinese(qtbot, chinese):
    from calib_gui.panels.alignment import AlignmentPanel
    from core.sensor import forget_boards

    panel = AlignmentPanel(None, port_lister=lambda: [])
    qtbot.addWidget(panel)
    try:
        panel.connect_sensor("sim://zh-bad?tol=0")  # refused when the port opens (the link's thread)
        qtbot.waitUntil(lambda: panel.indicator_look == "fault", timeout=5000)
        assert panel.status_label.text() == "无法打开端口\nsim://zh-bad?tol=0: 无法打开（模拟选项 tol：必须 > 0）", panel.status_label.text()
        assert english_words(panel.status_label.text(), {"sim", "zh-bad", "tol"}) == [], panel.status_label.text()
    finally:
        panel.shutdown()
        forget_boards()


@pytest.mark.parametrize("case", ["degrees in a rad session", "radians in a deg session", "mm under length: m"])
def test_unit_slips_are_said_in_chinese(tmp_path, chinese, case):
    """A unit slip reaches the GUI in the export's FAIL question: its message, with the slip's own words
    ('degrees', the reason), in Chinese; the numbers and units kept."""
    from calib_gui.core_text import shown
    from core.analysis.units_check import unit_slips
    from tests.hostile import sessions
    from tests.hostile.test_02_false_pass import CASES

    s = core.load_session(sessions.write(tmp_path, "cell.yaml", CASES[case][0]()))
    (slip,) = unit_slips(s, core.solve(s))
    text = shown(slip.message)
    assert CJK.search(text) and english_words(text, {"pi", "deg", "rad", "HBS150"}) == [], text
    assert str(slip.message).startswith(("HBS150: joint values look like", "lengths look like"))  # English as before
