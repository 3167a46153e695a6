"""The texts the core makes (problems, warnings, verdicts, device faults) are Notes whose templates the GUI lists
for translation, and the GUI shows them in the installed language: one place translates them
(:mod:`calib_gui.core_text`), plain strings (names, addresses, the controller's own words) stay as they are."""
from __future__ import annotations

import copy
import pickle
import re
from itertools import chain

import pytest

import core
from calib_gui.core_notes import CORE_TEMPLATES
from calib_gui.core_text import WORDS, error_text, shown, word
from calib_gui.views.cell_graph import CORE_LOOP_TEXTS
from calib_gui.views.drawing import CORE_NOTES
from core.analysis.statistics import TouchDiagnostic
from core.controllers.common import ControllerFileError
from core.errors import CalibrationError, SessionError
from core.model.edits import EditError, add_robot
from core.note import Note
from core.robot import RobotConnectError
from core.sensor.errors import describe_open_error
from tests.support.note_templates import CORE_NOTES as CORE_NOTES_FILE
from tests.support.note_templates import core_notes_source, note_templates

from .conftest import sample

LISTED = set(chain.from_iterable(CORE_TEMPLATES.values())) | set(CORE_NOTES) | set(CORE_LOOP_TEXTS)
CJK = re.compile(r"[\u4e00-\u9fff]")



# -- every template is listed -------------------------------------------------------------------------------------


def test_every_note_template_in_the_core_is_listed_for_translation():
    found = note_templates()
    assert found.dynamic == [], "Note(...) with a template that is not a literal or a *_TEXTS constant"
    assert len(found.all()) > 150
    assert found.all() - LISTED == set(), "new core texts: python -m tests.support.note_templates, then lupdate and translate"
    stale = set(chain.from_iterable(CORE_TEMPLATES.values())) - found.all()
    assert stale == set(), "listed but no longer made by the core"


def test_the_generated_list_is_current():
    assert CORE_NOTES_FILE.read_text(encoding="utf-8") == core_notes_source(note_templates()), \
        "calib_gui/core_notes.py is stale: python -m tests.support.note_templates"


def test_the_template_finder_sees_literals_constants_choices_and_refuses_f_strings(tmp_path):
    pkg = tmp_path / "core"
    pkg.mkdir()
    (pkg / "a.py").write_text(
        'from core.note import Note\n'
        'LOST = "lost {0}"\n'
        'GONE = "gone {0}"\n'
        'def f(x, k):\n'
        '    t = LOST if k else GONE\n'
        '    return [Note("axis \'{0}\' " "split", x), Note(LOST, x), Note(t, x)]\n', encoding="utf-8")
    (pkg / "b.py").write_text('from core.note import Note\ndef g(x):\n    return Note(f"{x} typed")\n', encoding="utf-8")
    (pkg / "c.py").write_text('from core.note import Note\nKIND_TEXTS = {"a": "one {0}", "b": ("two", "three {0}")}\n'
                              'def h(k, x):\n    return Note(KIND_TEXTS[k], x)\n', encoding="utf-8")
    found = note_templates(pkg)
    assert found.templates["core/a.py"] == {"axis '{0}' split", "lost {0}", "gone {0}"}
    assert found.templates["core/c.py"] == {"one {0}", "two", "three {0}"}
    assert found.dynamic == ["core/b.py:3"]


def test_the_translations_keep_every_placeholder(chinese):
    """A translation that lost or renamed a placeholder would raise (or show the wrong value) when formatted."""
    from calib_gui.tr import tr

    for t in LISTED:
        zh = tr(t)
        assert zh != t or not re.search(r"[a-z]{3}", t.replace("{", " ")), t
        assert sorted(re.findall(r"\{[^{}]*\}", zh)) == sorted(re.findall(r"\{[^{}]*\}", t)), t


# -- Note itself ----------------------------------------------------------------------------------------------------


def test_a_note_is_its_english_text_and_survives_copies_and_pickles():
    n = Note("pair {0}-{1} needs {2} ({3}) {{braces}}", "A", "B", 3, Note("the paper's method needs P1..P4"))
    assert n == "pair A-B needs 3 (the paper's method needs P1..P4) {braces}" and isinstance(n, str)
    for twin in (copy.deepcopy(n), pickle.loads(pickle.dumps(n)), copy.copy(n)):
        assert twin == n and isinstance(twin, Note) and twin.template == n.template and twin.args == n.args


# -- the GUI's one translating place -----------------------------------------------------------------------------


def test_shown_translates_notes_their_note_values_and_leaves_plain_strings(chinese):
    n = Note("axis '{0}' needs at least 3 enabled touches, got {1}", "tilt", 2)
    assert shown(n) == "轴“tilt”至少需要 3 个启用的触点，实际 2 个"
    assert shown(str(n)) == str(n)  # a plain str (a name, the controller's words) as it is
    nested = Note("pair {0}-{1} needs at least {2} enabled touches, got {3} ({4})", "A", "B", 3, 1,
                  Note("a rigid transform needs 3 non-collinear points"))
    assert shown(nested) == "机器人对 A-B 至少需要 3 个启用的触点，实际 1 个（刚体变换需要 3 个不共线的点）"
    assert word("outlier") == "离群点" and word("B3") == "B3"
    assert all(CJK.search(word(w)) for w in WORDS)


def test_shown_is_english_without_a_translator(qapp):
    n = Note("axis '{0}' needs at least 3 enabled touches, got {1}", "tilt", 2)
    assert shown(n) == n and word("outlier") == "outlier"


def test_error_texts_are_translated_with_file_field_and_address_kept(chinese):
    e = SessionError(Note("must be a positive number, got {0!r}", -1), "cell.yaml", 12, "touch_sigma.laser")
    assert str(e) == "cell.yaml:12: touch_sigma.laser: must be a positive number, got -1"
    assert error_text(e) == "cell.yaml:12: touch_sigma.laser: 必须为正数，输入为 -1"
    c = CalibrationError(Note("axis '{0}' needs at least 3 enabled touches, got {1}", "turn", 2), "positioners[0]")
    assert error_text(c) == "positioners[0]: 轴“turn”至少需要 3 个启用的触点，实际 2 个"
    with pytest.raises(EditError, match="there is already a robot \\(or robot\\) named 'A'") as edit:
        add_robot(core.load_session(sample("hbs150_paper.yaml")), "A")
    assert error_text(edit.value) == "已有名为“A”的机器人（或机器人）"
    r = RobotConnectError("kuka://10.0.0.9", Note("connection refused on port {0}", 7000), "KUKA")
    assert str(r) == "KUKA kuka://10.0.0.9: connection refused on port 7000"
    assert error_text(r) == "KUKA kuka://10.0.0.9: 端口 7000 拒绝连接"
    p = describe_open_error("/dev/ttyUSB0", PermissionError(13, "Permission denied"), platform="linux")
    assert str(p) == "/dev/ttyUSB0: permission denied (add yourself to the dialout group)"
    assert error_text(p) == "/dev/ttyUSB0: 权限不足（请将当前用户加入 dialout 组）"
    assert error_text(ValueError("COM3: ERR 1 unknown command")) == "COM3: ERR 1 unknown command"  # the board's words
    f = ControllerFileError(Note("not a TP program"), "UF.LS", 1, "/PROG and /MN sections")
    assert str(f) == "UF.LS:1: not a TP program (expected /PROG and /MN sections)"
    assert error_text(f) == "UF.LS:1: 不是 TP 程序（应为 /PROG and /MN sections）"


def test_a_touch_flag_is_a_code_word_the_gui_translates():
    d = TouchDiagnostic("positioners[0].axes[0].touches[2]", "B3", 1.0, 30.0, 900.0, 3, 0.0, True)
    assert d.flag == "outlier" and d.flag in WORDS
