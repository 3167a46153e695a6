"""The 3-D view's notes come from the core in English and are shown in the installed language."""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

import core
import core.present.scene as scene_module
from calib_gui import i18n
from calib_gui.views.drawing import CORE_NOTES, notes_text
from core.note import Note
from core.present.scene import build_scene

SAMPLES = Path(__file__).resolve().parents[3] / "sample_sessions"


def _templates_in_scene_module() -> set[str]:
    """Every string literal the scene builder passes to Note(...) directly or through a module constant."""
    tree = ast.parse(Path(scene_module.__file__).read_text(encoding="utf-8"))
    consts = {t.id: n.value.value for n in tree.body if isinstance(n, ast.Assign) and isinstance(n.value, ast.Constant)
              for t in n.targets if isinstance(t, ast.Name) and isinstance(n.value.value, str)}
    found = {name: text for name, text in consts.items() if "{0}" in text}
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and getattr(node.func, "id", "") == "Note" and node.args:
            first = node.args[0]
            if isinstance(first, ast.Constant):
                found[f"line {node.lineno}"] = first.value
    return set(found.values())


def test_every_note_template_of_the_scene_builder_is_listed_for_translation() -> None:
    templates = _templates_in_scene_module()
    assert len(templates) == 10
    assert templates == set(CORE_NOTES)


@pytest.mark.parametrize("world", [True, False])
def test_sample_scene_notes_are_notes_with_listed_templates(world: bool) -> None:
    seen = 0
    for path in sorted(SAMPLES.glob("*.yaml")):
        s = core.load_session(path)
        for n in build_scene(s, core.solve(s), world=world).notes:
            assert isinstance(n, Note) and n.template in CORE_NOTES, n
            assert n == n.template.format(*n.args)
            seen += 1
    assert seen > 0


def test_notes_shown_in_chinese(qapp) -> None:
    s = core.load_session(SAMPLES / "hbs150_paper.yaml")
    scene = build_scene(s, core.solve(s))
    cones = next(n for n in scene.notes if n.startswith("uncertainty cones"))
    assert i18n.install_translator("zh_CN")
    try:
        text = notes_text(scene)
    finally:
        i18n.install_translator("en")
    assert cones not in text and f"{cones.args[0]:g}" in text
    assert "不确定" in text
    assert cones in notes_text(scene)  # English again


def test_loop_line_templates_are_listed_for_translation() -> None:
    from calib_gui.views.cell_graph import CORE_LOOP_TEXTS
    from core.present.cell_graph import LOOP_TEXTS

    assert set(CORE_LOOP_TEXTS) == {t for pair in LOOP_TEXTS.values() for t in pair}


def test_loop_lines_in_chinese(qapp) -> None:
    from calib_gui.views.cell_graph import CellGraphWidget

    s = core.load_session(SAMPLES / "cell3_loop.yaml")
    r = core.solve(s)
    assert i18n.install_translator("zh_CN")
    try:
        view = CellGraphWidget()
        view.set_results(r)
        lines = [view.loops.item(i).text() for i in range(view.loops.count())]
    finally:
        i18n.install_translator("en")
    assert len(lines) == 2 and all("working point" not in t and "一致" in t for t in lines), lines
