"""The 3-D view: the automatic 2-D fallback offscreen, BASECAL_NO_GL, and (marked ``gl``,
run under xvfb-run with Mesa) the OpenGL rendering checked by its pixels."""
from __future__ import annotations

import dataclasses
import os
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtCore import QPoint, QPointF, QSize, Qt
from PySide6.QtGui import QGuiApplication, QImage, QWheelEvent
from PySide6.QtWidgets import QApplication

import core
from calib_gui.views import gl_support, view3d
from calib_gui.views.labels2d import visible_label_rects
from calib_gui.views.projections import WARM_ITEMS
from calib_gui.views.view3d import View3D, gl_status
from core.present.scene import CIRCLE_RGBA, GREY, LABEL_RGBA, build_scene
from tests.support import synthetic as syn

from ..conftest import require_gl

SAMPLES = Path(__file__).resolve().parents[3] / "sample_sessions"


def sample_scene(name: str = "hbs150_paper.yaml"):
    session = core.load_session(SAMPLES / name)
    return build_scene(session, core.solve(session))


def pixels(image: QImage) -> np.ndarray:
    """(H, W, 3) uint8 RGB of a QImage."""
    img = image.convertToFormat(QImage.Format.Format_RGB888)
    w, h = img.width(), img.height()
    raw = np.frombuffer(img.constBits(), np.uint8, count=img.bytesPerLine() * h).reshape(h, img.bytesPerLine())
    return raw[:, : 3 * w].reshape(h, w, 3).copy()


def count_colour(image: QImage, rgba, tol: int = 40) -> int:
    """Pixels within ``tol`` (per channel, 0-255) of a colour."""
    target = np.round(np.array(rgba[:3]) * 255).astype(int)
    return int(np.sum(np.all(np.abs(pixels(image).astype(int) - target) <= tol, axis=2)))


@pytest.fixture
def make_view(qtbot):
    def make() -> View3D:
        view = View3D()
        qtbot.addWidget(view)
        view.resize(900, 650)
        return view

    return make


offscreen_only = pytest.mark.skipif(
    os.environ.get("QT_QPA_PLATFORM") != "offscreen", reason="checks the automatic fallback of the offscreen platform")


# -- the automatic fallback (offscreen) -------------------------------------------------------


@offscreen_only
def test_offscreen_chooses_the_fallback_without_probing_gl(qapp, monkeypatch):
    def boom():
        raise AssertionError("must not create an OpenGL context offscreen")

    monkeypatch.setattr(gl_support, "_probe_gl", boom)
    monkeypatch.delenv("BASECAL_NO_GL", raising=False)
    assert QGuiApplication.platformName() == "offscreen"
    ok, reason = gl_status()
    assert not ok and reason == "OpenGL unavailable (offscreen platform): showing 2-D projections"


@offscreen_only
def test_offscreen_view_draws_three_projections(make_view, monkeypatch):
    monkeypatch.delenv("BASECAL_NO_GL", raising=False)
    view = make_view()
    assert view.uses_gl is False
    assert "offscreen" in view.fallback_reason and "2-D projections" in view.fallback_reason
    assert view.banner.text() == view.fallback_reason and not view.banner.isHidden()
    assert set(view.plots) == {"XY", "XZ", "YZ"}
    scene = sample_scene()
    view.set_scene(scene)
    for plane, (i, j) in {"XY": (0, 1), "XZ": (0, 2), "YZ": (1, 2)}.items():
        drawn = view.items[plane]
        x, y = drawn["points"].getData()
        np.testing.assert_allclose(x, scene.points[:, i])
        np.testing.assert_allclose(y, scene.points[:, j])
        assert len(drawn["circles"]) == len(scene.circles) == 2
        for item, circle in zip(drawn["circles"], scene.circles):
            cx, cy = item.getData()
            np.testing.assert_allclose(cx, circle.points[:, i])
            np.testing.assert_allclose(cy, circle.points[:, j])
            assert item.opts["pen"].color().getRgbF()[:3] == pytest.approx(circle.rgba[:3], abs=1 / 255)
        # X red, Y green, Z blue: one curve per triad axis, holding every triad
        assert len(drawn["triads"]) == 3
        tx, ty = drawn["triads"][0].getData()
        starts = np.array([t.segments()[0][0] for t in scene.triads])
        np.testing.assert_allclose(tx[0::3], starts[:, i])
        np.testing.assert_allclose(ty[0::3], starts[:, j])
        assert drawn["triads"][0].opts["pen"].color().red() > 200
        ax, _ = drawn["axes"].getData()
        assert np.isfinite(ax).sum() == sum(2 + len(a.head) for a in scene.axes)
        assert [t.toPlainText() for t in drawn["labels"]] == [lab.text for lab in scene.labels]
        vb = view.plots[plane].getPlotItem().getViewBox()
        assert vb.state["aspectLocked"] == 1.0  # equal aspect
    assert "Frame: A's base" in view.notes_label.text()
    assert all(n in view.notes_label.text() for n in scene.notes) and scene.notes


@offscreen_only
def test_fallback_image_shows_the_circles(make_view):
    view = make_view()
    scene = sample_scene()
    view.set_scene(scene)
    image = view.grab_image(QSize(1000, 700))
    assert image.width() == 1000 and image.height() == 700
    assert count_colour(image, CIRCLE_RGBA[0]) > 200  # tilt circle: a ring in XZ, a line in XY and YZ
    view.set_scene(dataclasses.replace(scene, circles=()))
    assert count_colour(view.grab_image(QSize(1000, 700)), CIRCLE_RGBA[0]) < 20


def test_no_gl_env_forces_the_fallback(make_view, monkeypatch):
    monkeypatch.setenv("BASECAL_NO_GL", "1")
    ok, reason = gl_status()
    assert not ok and "BASECAL_NO_GL=1" in reason
    view = make_view()
    assert not view.uses_gl and view.fallback_reason == reason
    view.set_scene(sample_scene("cell3_positioner.yaml"))
    assert len(view.items["XY"]["points"].getData()[0]) == 18


def test_disabled_touch_is_hollow_in_the_fallback(make_view, monkeypatch):
    monkeypatch.setenv("BASECAL_NO_GL", "1")
    session = syn.hbs150_session()
    session.positioners[0].axes[0].touches[1].enabled = False
    scene = build_scene(session, core.solve(session))
    view = make_view()
    view.set_scene(scene)
    spots = view.items["XY"]["points"].points()
    j = scene.point_names.index("HBS150/tilt/B2")
    assert spots[j].brush().style().name == "NoBrush"
    assert spots[j].pen().color().getRgbF()[:3] == pytest.approx(GREY[:3], abs=1 / 255)
    assert all(s.brush().style().name == "SolidPattern" for k, s in enumerate(spots) if k != j)


def wheel(widget, delta: int = 120) -> None:
    """A mouse-wheel turn over the middle of ``widget`` (what an operator zooming does)."""
    centre = QPointF(widget.width() / 2, widget.height() / 2)
    event = QWheelEvent(centre, widget.mapToGlobal(centre), QPoint(0, 0), QPoint(0, delta), Qt.MouseButton.NoButton,
                        Qt.KeyboardModifier.NoModifier, Qt.ScrollPhase.NoScrollPhase, False)
    QApplication.sendEvent(widget, event)


def test_clearing_and_reset_view(make_view, monkeypatch):
    monkeypatch.setenv("BASECAL_NO_GL", "1")
    view = make_view()
    view.show()
    scene = sample_scene()
    view.set_scene(scene)
    pw = view.plots["XY"]
    vb = pw.getPlotItem().getViewBox()
    before = vb.viewRange()
    wheel(pw.viewport())  # the operator zooms...
    assert view.user_moved
    zoomed = vb.viewRange()
    assert zoomed != before
    view.set_scene(scene)  # ...so a re-solve keeps the operator's view...
    np.testing.assert_allclose(vb.viewRange(), zoomed)
    view.reset_view()  # ...until they ask
    assert not view.user_moved
    (x0, x1), (y0, y1) = vb.viewRange()
    lo, hi = scene.box()
    assert x0 <= lo[0] and x1 >= hi[0] and y0 <= lo[1] and y1 >= hi[1]
    view.set_scene(None)
    assert view.items == {} and view.plots["XY"].getPlotItem().listDataItems() == []


def test_new_data_frames_the_active_positioner_unless_the_camera_was_moved(make_view, monkeypatch):
    monkeypatch.setenv("BASECAL_NO_GL", "1")
    view = make_view()
    view.show()
    scene = sample_scene("cell3_positioner.yaml")
    key = next(c.name.split("/")[0] for c in scene.circles)
    lo, hi = scene.focus_box(key)
    all_lo, all_hi = scene.box()
    assert np.max(hi - lo) < 0.5 * np.max(all_hi - all_lo)  # the positioner is a small part of the cell
    view.set_focus(key)
    view.set_scene(scene)
    for name, i, j, _ in view3d.PROJECTIONS:
        (x0, x1), (y0, y1) = view.plots[name].getPlotItem().getViewBox().viewRange()
        assert x0 <= lo[i] and x1 >= hi[i] and y0 <= lo[j] and y1 >= hi[j], name  # all of it, with a margin
        assert (x1 - x0) < 0.6 * (all_hi[i] - all_lo[i]) or (y1 - y0) < 0.6 * (all_hi[j] - all_lo[j]), name  # and close up
    view.set_focus(None)  # e.g. the Cell tab: everything
    (x0, x1), _ = view.plots["XY"].getPlotItem().getViewBox().viewRange()
    assert x0 <= all_lo[0] and x1 >= all_hi[0]
    view.set_focus(key)
    wheel(view.plots["XZ"].viewport())
    kept = view.plots["XY"].getPlotItem().getViewBox().viewRange()
    view.set_scene(scene)
    view.set_focus(None)
    np.testing.assert_allclose(view.plots["XY"].getPlotItem().getViewBox().viewRange(), kept)
    view.frame_focus()
    assert not view.user_moved


@pytest.mark.parametrize("name", sorted(p.name for p in SAMPLES.glob("*.yaml")))
def test_no_visible_label_overlaps_another_in_the_fallback(make_view, monkeypatch, name):
    monkeypatch.setenv("BASECAL_NO_GL", "1")
    view = make_view()
    view.show()
    view.set_point_labels(True)  # every touch labelled: the crowded case
    scene = sample_scene(name)
    view.set_scene(scene, reset=True)
    shown = 0
    for plane, pw in view.plots.items():
        rects = visible_label_rects(pw, view.items[plane]["labels"])
        area = pw.getPlotItem().getViewBox().sceneBoundingRect()
        shown += len(rects)
        for a in range(len(rects)):
            assert area.contains(rects[a]), (plane, a)  # not cut at the pane edge
            for b in range(a):
                assert not rects[a].intersects(rects[b]), (plane, view.items[plane]["labels"][a].toPlainText(),
                                                           view.items[plane]["labels"][b].toPlainText())
    assert shown > 0
    n = len(view.drawn_labels(scene))
    if view.hidden_labels:
        assert "labels left out where they would overlap" in view.notes_label.text()
    assert view.hidden_labels < n


# -- OpenGL (CI: QT_QPA_PLATFORM=xcb BASECAL_REQUIRE_GL=1 xvfb-run ... -m gl) -----------------------


def shown_gl_view(qtbot, monkeypatch) -> View3D:
    """An OpenGL 3-D view of 900 x 650, shown (:func:`require_gl` first)."""
    require_gl(monkeypatch)
    view = View3D()
    qtbot.addWidget(view)
    view.resize(900, 650)
    view.show()
    qtbot.waitExposed(view)
    return view


@pytest.mark.gl
def test_gl_view_renders_the_paper_sample(qtbot, monkeypatch):
    view = shown_gl_view(qtbot, monkeypatch)
    assert view.uses_gl and view.fallback_reason == "" and view.banner.isHidden()
    scene = sample_scene()
    view.set_scene(scene)
    qtbot.waitUntil(lambda: {"points", "circles", "axes", "triads", "cone_mesh", "grid"} <= set(view.items))
    assert {"points", "circles", "axes", "triads", "cone_mesh", "grid"} <= set(view.items)
    assert view.items["labels"].labels == list(scene.labels)
    assert "uncertainty cones: half angle = 50 x" in view.notes_label.text()
    np.testing.assert_allclose(view.items["circles"].pos[:2], scene.circles[0].points[:2])
    image = view.grab_image()
    assert image.width() > 0
    tilt, turn = count_colour(image, CIRCLE_RGBA[0]), count_colour(image, CIRCLE_RGBA[1])
    assert tilt > 300 and turn > 300, (tilt, turn)
    # the operator's wheel keeps the camera through a new scene, reset_view frames it again
    wheel(view.canvas)
    assert view.user_moved
    view.canvas.setCameraPosition(distance=12345.0)
    view.set_scene(scene)
    assert view.canvas.opts["distance"] == 12345.0
    view.reset_view()
    assert view.canvas.opts["distance"] < 5000.0 and not view.user_moved
    # labels laid out: none overlaps another
    view.set_scene(scene)
    view.grab_image()
    boxes = [b for b in view.items["labels"].placed if b is not None]
    assert len(boxes) >= 3
    for a in range(len(boxes)):
        for b in range(a):
            ax, ay, aw, ah = boxes[a]
            bx, by, bw, bh = boxes[b]
            assert not (ax < bx + bw and bx < ax + aw and ay < by + bh and by < ay + ah)
    # the pixels come from the circles: without them they are gone
    view.set_scene(dataclasses.replace(scene, circles=()))
    qtbot.waitUntil(lambda: count_colour(view.grab_image(), CIRCLE_RGBA[0]) < 30)
    # a grab at another size (for the report) sees them too, and the labels (white text)
    view.set_scene(scene)
    sized = view.grab_image(QSize(640, 480))
    assert (sized.width(), sized.height()) == (640, 480)
    assert count_colour(sized, CIRCLE_RGBA[0]) > 150
    no_labels = dataclasses.replace(scene, labels=())
    view.set_scene(no_labels)
    white_without = count_colour(view.grab_image(QSize(640, 480)), LABEL_RGBA, tol=30)
    assert count_colour(sized, LABEL_RGBA, tol=30) > white_without + 100
    assert view.size().width() == 900  # restored after the sized grab


# -- the decision itself (platform and probe stubbed) -------------------------------------------


class _Platform:
    def __init__(self, name: str) -> None:
        self.name = name

    def platformName(self) -> str:  # noqa: N802 (Qt's name)
        return self.name


def test_gl_decision_follows_platform_probe_and_context_sharing(qapp, monkeypatch):
    monkeypatch.delenv("BASECAL_NO_GL", raising=False)
    monkeypatch.setattr(gl_support, "_gl_cache", {})
    monkeypatch.setattr(gl_support, "_gl_views_made", 0)
    for name in ("offscreen", "minimal"):
        monkeypatch.setattr(gl_support, "QGuiApplication", _Platform(name))
        assert gl_status() == (False, f"OpenGL unavailable ({name} platform): showing 2-D projections")
    monkeypatch.setattr(gl_support, "QGuiApplication", _Platform("xcb"))
    calls = []
    no_ctx = (False, "OpenGL unavailable (no OpenGL context could be created): showing 2-D projections")
    monkeypatch.setattr(gl_support, "_probe_gl", lambda: calls.append(1) or no_ctx)
    assert gl_status() == no_ctx and gl_status() == no_ctx and len(calls) == 1  # probed once per platform
    monkeypatch.setenv("BASECAL_NO_GL", "0")  # "0" does not force anything
    assert gl_status() == no_ctx
    monkeypatch.setattr(gl_support, "_gl_cache", {"xcb": (True, "")})
    assert gl_status() == (True, "")
    # a second GL view without shared contexts would draw nothing: refuse it
    monkeypatch.setattr(gl_support, "_gl_views_made", 1)
    monkeypatch.setattr(gl_support.QCoreApplication, "testAttribute", staticmethod(lambda attr: False))
    ok, reason = gl_status()
    assert not ok and "AA_ShareOpenGLContexts" in reason
    monkeypatch.setattr(gl_support.QCoreApplication, "testAttribute", staticmethod(lambda attr: True))
    assert gl_status() == (True, "")


def test_view_shows_the_probe_reason(make_view, monkeypatch):
    reason = "OpenGL unavailable (the OpenGL context cannot be made current): showing 2-D projections"
    monkeypatch.setattr(view3d, "gl_status", lambda: (False, reason))
    view = make_view()
    assert not view.uses_gl and view.fallback_reason == reason == view.banner.text()


def test_import_asks_qt_to_share_gl_contexts(qapp):
    from PySide6.QtCore import QCoreApplication, Qt

    # set by importing calib_gui.views.view3d before the QApplication existed (pyqtgraph's shader cache needs it)
    assert QCoreApplication.testAttribute(Qt.ApplicationAttribute.AA_ShareOpenGLContexts)


# -- the fallback reuses its items (a redraw after an edit is a setData, not a rebuild) ----------


def _data_items(view: View3D) -> dict[str, list]:
    return {k: list(pw.getPlotItem().items) for k, pw in view.plots.items()}


@offscreen_only
def test_fallback_redraw_reuses_items_and_shows_the_new_data(make_view, monkeypatch):
    monkeypatch.delenv("BASECAL_NO_GL", raising=False)
    session = core.load_session(SAMPLES / "cell3_positioner.yaml")
    view = make_view()
    view.set_point_labels(True)
    view.set_scene(build_scene(session, core.solve(session)))
    before = _data_items(view)
    drawn = {k: dict(v) for k, v in view.items.items()}
    # an edit: one touch moves by 40 mm, another is disabled
    session.positioners[0].axes[0].touches[0].xyz[2] += 40.0
    session.pairs[0].touches[1].enabled = False
    scene = build_scene(session, core.solve(session))
    view.set_scene(scene)
    assert _data_items(view) == before  # the same items, nothing added or removed
    for plane, (i, j) in {"XY": (0, 1), "XZ": (0, 2), "YZ": (1, 2)}.items():
        now = view.items[plane]
        assert now["points"] is drawn[plane]["points"] and now["circles"] == drawn[plane]["circles"]
        assert now["labels"] == drawn[plane]["labels"]
        x, y = now["points"].getData()
        np.testing.assert_allclose(x, scene.points[:, i])
        np.testing.assert_allclose(y, scene.points[:, j])
        for item, circle in zip(now["circles"], scene.circles):
            np.testing.assert_allclose(item.getData()[1], circle.points[:, j])
        k = scene.point_names.index("A-B/P2")
        assert now["points"].points()[k].brush().style().name == "NoBrush"  # the disabled one is hollow now
        assert [t.toPlainText() for t in now["labels"]] == [lab.text for lab in scene.labels]
        vb = view.plots[plane].getPlotItem().getViewBox()
        for t, lab in zip(now["labels"], scene.labels):  # each shown label next to its new anchor (laid out in pixels)
            if t.isVisible():
                anchor = vb.mapViewToScene(QPointF(float(lab.xyz[i]), float(lab.xyz[j])))
                rect = t.textItem.mapRectToScene(t.textItem.boundingRect())
                reach = 3 * rect.height() + 4
                assert rect.adjusted(-reach, -reach, reach, reach).contains(anchor), (plane, lab.text)


@offscreen_only
def test_fallback_hides_what_a_smaller_scene_does_not_need(make_view, monkeypatch):
    monkeypatch.delenv("BASECAL_NO_GL", raising=False)
    view = make_view()
    scene = sample_scene("cell3_positioner.yaml")
    view.set_scene(scene)
    small = dataclasses.replace(scene, circles=scene.circles[:1], labels=scene.labels[:3], cones=(), axes=())
    view.set_scene(small)
    pi = view.plots["XZ"].getPlotItem()
    visible = [it for it in pi.items if it.isVisible()]
    drawn = view.items["XZ"]
    assert len(drawn["circles"]) == 1 and len(drawn["labels"]) == 3 and "cones" not in drawn and "axes" not in drawn
    shown = {id(it) for it in visible}
    assert {id(it) for it in drawn["circles"] + [t for t in drawn["labels"] if t.isVisible()] + drawn["triads"]
            + [drawn["points"], drawn["leaders"]]} == shown
    # the auto range ignores hidden items: it fits the smaller scene
    view.reset_view()
    (x0, x1), _ = view.plots["XY"].getPlotItem().getViewBox().viewRange()
    lo, hi = small.box()
    assert x0 <= lo[0] and x1 >= hi[0]
    view.set_scene(scene)  # and they come back
    assert len(view.items["XZ"]["circles"]) == len(scene.circles)
    assert all(it.isVisible() for it in view.items["XZ"]["circles"])
    assert count_colour(view.grab_image(QSize(900, 650)), CIRCLE_RGBA[1]) > 20  # the turn circle is drawn again (0 hidden)


def test_touch_labels_only_when_few_or_asked(make_view, monkeypatch):
    monkeypatch.setenv("BASECAL_NO_GL", "1")
    view = make_view()
    few = sample_scene("hbs150_paper.yaml")
    many = sample_scene("cell3_loop.yaml")
    n_points = sum(lab.kind == "point" for lab in many.labels)
    assert sum(lab.kind == "point" for lab in few.labels) <= view3d.MAX_POINT_LABELS < n_points
    view.set_scene(few)
    assert len(view.items["XY"]["labels"]) == len(few.labels)
    view.set_scene(many)
    texts = [t.toPlainText() for t in view.items["XY"]["labels"]]
    assert texts == [lab.text for lab in many.labels if lab.kind != "point"]
    assert f"touch labels hidden ({n_points} touches)" in view.notes_label.text()
    view.set_point_labels(True)
    assert len(view.items["XY"]["labels"]) == len(many.labels) and "hidden" not in view.notes_label.text()
    view.set_point_labels(False)
    assert all(lab.kind != "point" for lab in view.drawn_labels(few))


def test_fallback_minimum_width_lets_the_window_be_narrow(make_view, monkeypatch):
    monkeypatch.setenv("BASECAL_NO_GL", "1")
    view = make_view()
    view.set_scene(sample_scene("cell3_loop.yaml"))
    assert view.minimumSizeHint().width() <= 260  # was ~416 px: the status reason set it
    view.resize(260, 500)
    view.show()
    assert view.width() == 260 and view.banner.height() > view.banner.fontMetrics().height()  # the reason wraps


@pytest.mark.gl
def test_window_screenshot_keeps_the_gl_labels(qtbot, monkeypatch):
    """``basecal-gui --screenshot`` under OpenGL: the window picture has the labels in the 3-D canvas."""
    from PySide6.QtCore import QRect
    from PySide6.QtWidgets import QVBoxLayout, QWidget

    from calib_gui.app import window_image

    require_gl(monkeypatch)
    win = QWidget()
    qtbot.addWidget(win)
    view = View3D(win)
    QVBoxLayout(win).addWidget(view)
    win.view3d = view
    win.resize(900, 650)
    win.show()
    qtbot.waitExposed(win)
    scene = sample_scene()

    def label_pixels(s) -> int:
        view.set_scene(s, reset=True)
        image = window_image(win)
        canvas = QRect(view.canvas.mapTo(win, QPoint(0, 0)), view.canvas.size())
        return count_colour(image.copy(canvas), LABEL_RGBA, tol=30)

    with_labels = label_pixels(scene)
    without = label_pixels(dataclasses.replace(scene, labels=()))
    assert with_labels > without + 100, (with_labels, without)


@offscreen_only
def test_the_2d_projections_make_their_usual_items_ahead_and_the_first_scene_reuses_them(make_view, qtbot):
    view = make_view()
    expected = sum(WARM_ITEMS.values())
    qtbot.waitUntil(lambda: all(sum(map(len, view._projections._pools.get(p, {}).values())) == expected
                                for p in view.plots), timeout=10_000)
    made = {p: len(pw.getPlotItem().items) for p, pw in view.plots.items()}
    assert all(not item.isVisible() for pw in view.plots.values() for item in pw.getPlotItem().items)
    session = core.load_session(SAMPLES / "hbs150_paper.yaml")  # one positioner, two axes: no item to add
    view.set_scene(build_scene(session, core.solve(session)))
    drawn = view.items["XY"]
    assert drawn["circles"] and drawn["triads"] and drawn["labels"]
    assert all(item.isVisible() for item in drawn["circles"] + drawn["triads"])
    new = {p: len(pw.getPlotItem().items) - made[p] for p, pw in view.plots.items()}
    extra_labels = len(drawn["labels"]) - WARM_ITEMS["labels"]  # 14 touch and frame labels: 8 more than made ahead
    assert extra_labels == 8
    # beside those only the scatter item of the few points and the leader lines (the lines and circles were ready)
    assert new == {p: 2 + extra_labels for p in view.plots}
