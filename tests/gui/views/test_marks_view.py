"""The target of the touch the diagnostics ask for, in the 3-D view: drawn (2-D projections and OpenGL), and in
the main window from the moment the red verdict asks for it until the touch typed there names the typo.

Ground truth for the touch: the clean sample's own fit (where it puts the feature at tilt 15 deg), as in
``tests/core/analysis/test_telling_hint.py``."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from PySide6.QtCore import QSize, Qt

import core
from calib_gui.views.view3d import View3D
from core.io.session_file import load_session
from core.present.label_layout import MARK_SIZE_PX
from core.present.marks import Wanted, wanted_touches
from core.present.scene import MARK_RGBA, build_scene
from tests.support.synthetic_extra import feature_at, slipped

from ..conftest import SAMPLES, type_cells
from .test_view3d import count_colour, pixels, shown_gl_view


def _b1_slipped():
    """The paper's sample, B1's Y typed 10 mm high: any 3 of the 4 tilt touches fit, the verdict names all four."""
    s = load_session(SAMPLES / "hbs150_paper.yaml")
    s.positioners[0].axes[0].touches[0].xyz = slipped(s.positioners[0].axes[0].touches[0].xyz, 1, 10.0)
    return s


def _marked_scene():
    s = _b1_slipped()
    r = core.solve(s, diagnostics=True)
    return build_scene(s, r, wanted=wanted_touches(s, r.diagnostics))


def test_the_projections_draw_the_target_over_the_points_with_its_label(qtbot, monkeypatch):
    monkeypatch.setenv("BASECAL_NO_GL", "1")
    view = View3D()
    qtbot.addWidget(view)
    view.resize(1100, 800)
    scene = _marked_scene()
    (mark,) = scene.marks
    view.set_scene(scene)
    for plane, (i, j) in {"XY": (0, 1), "XZ": (0, 2), "YZ": (1, 2)}.items():
        item = view.items[plane]["marks"]
        assert item.isVisible() and item.zValue() > view.items[plane]["points"].zValue()
        x, y = item.getData()
        np.testing.assert_allclose([x[0], y[0]], [mark.xyz[i], mark.xyz[j]])
        (spot,) = item.points()
        assert spot.size() == MARK_SIZE_PX  # on screen, whatever the zoom
        assert spot.pen().color().getRgbF()[:3] == pytest.approx(MARK_RGBA[:3], abs=1 / 255)
    texts = [t.toPlainText() for t in view.items["XZ"]["labels"]]
    assert "touch at tilt 15 deg" in texts
    assert "violet target (HBS150): touch at tilt 15 deg" in view.notes_label.text()
    violet = count_colour(view.grab_image(QSize(1100, 800)), MARK_RGBA, tol=30)
    view.set_scene(dataclasses.replace(scene, marks=()))
    assert "marks" not in view.items["XY"]  # its pooled item hidden: the count below
    assert violet > 150 and count_colour(view.grab_image(QSize(1100, 800)), MARK_RGBA, tol=30) < violet / 3


@pytest.mark.gl
def test_the_gl_view_draws_the_target(qtbot, monkeypatch):
    view = shown_gl_view(qtbot, monkeypatch)
    scene = _marked_scene()
    view.set_scene(scene)
    qtbot.waitUntil(lambda: "marks" in view.items)
    np.testing.assert_allclose(view.items["marks"].pos, [scene.marks[0].xyz])
    assert any(lab.kind == "mark" for lab in view.items["labels"].labels)
    with_target = pixels(view.grab_image()).astype(int)
    view.set_scene(dataclasses.replace(scene, marks=()))  # its label stays: what changes is the disc
    assert "marks" not in view.items
    changed = np.any(np.abs(pixels(view.grab_image()).astype(int) - with_target) > 40, axis=2)
    assert changed.sum() > 0.5 * np.pi * (MARK_SIZE_PX / 2) ** 2  # most of a disc of the target's size


def test_the_window_marks_the_telling_touch_until_it_is_typed(main_window, qtbot, monkeypatch):
    """The red verdict asks for a tilt touch at 15 deg: the 3-D view marks where that touch is. The operator adds
    its row and types what the pendant reads there; the verdict then names B1 alone and the target goes."""
    monkeypatch.setenv("BASECAL_NO_GL", "1")
    clean = core.solve(load_session(SAMPLES / "hbs150_paper.yaml")).positioners[0][1]
    p = feature_at(clean, "B", [15.0, 0.0])
    w = main_window(None, session=_b1_slipped())
    w.ctl.wait_idle(30_000)
    w.flush()
    scene = w.view3d.scene
    assert w.wanted == (Wanted("positioners[0].axes[0]", 15.0),)
    (mark,) = scene.marks
    assert np.linalg.norm(mark.xyz - p) < 1.0  # the fit on screen leaves B1 out
    banner = w.positioner_tab.results.verdict_banner
    qtbot.mouseClick(banner.buttons[0], Qt.MouseButton.LeftButton)  # "Add a tilt touch at 15 deg"
    w.ctl.wait_idle(30_000)
    w.flush()
    assert len(w.view3d.scene.marks) == 1  # the row is empty: the touch is still asked for
    type_cells(qtbot, [f"{v:.3f}" for v in p])
    w.ctl.wait_idle(30_000)
    w.flush()
    assert w.ctl.diagnostics.verdicts[0].suspect_labels == ("B1",)
    assert w.wanted == () and w.view3d.scene.marks == ()
    assert "violet target" not in w.view3d.notes_label.text()


def test_the_guided_mode_marks_its_touch_the_offered_one_too_until_the_mode_is_off(main_window, qtbot):
    """The paper's 8 touches, all made and consistent, in guided mode: the guide offers one more tilt touch at
    15 deg and the 3-D view marks it; once its row is added the row's target stays ("touch B5 here", in the same
    place) while its reading is to type; the guided mode off, nothing is marked."""
    from ..panels.test_guide import guided_window

    clean = core.solve(load_session(SAMPLES / "hbs150_paper.yaml")).positioners[0][1]
    w, tab = guided_window(main_window, qtbot, load_session(SAMPLES / "hbs150_paper.yaml"))
    w.flush()
    assert w.wanted == (Wanted("positioners[0].axes[0]", 15.0),)
    (before,) = [x for x in w.view3d.scene.labels if x.kind == "mark"]
    assert str(before.text) == "touch at tilt 15 deg"
    qtbot.mouseClick(tab.guide.add_button, Qt.MouseButton.LeftButton)
    w.ctl.wait_idle(30_000)
    w.flush()
    assert w.wanted == (Wanted("positioners[0].axes[0].touches[4]"),)
    (after,) = [x for x in w.view3d.scene.labels if x.kind == "mark"]
    assert str(after.text) == "touch B5 here" and np.allclose(after.xyz, before.xyz, atol=1e-9)
    (mark,) = w.view3d.scene.marks
    assert np.linalg.norm(mark.xyz - feature_at(clean, "B", [15.0, 0.0])) < 0.01  # the fit on screen is the clean one
    tab.guide_action.setChecked(False)
    w.flush()
    assert w.wanted == () and w.view3d.scene.marks == ()
