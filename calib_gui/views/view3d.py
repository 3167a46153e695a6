"""The 3-D view: draws a :class:`core.present.scene.Scene` with pyqtgraph's OpenGL widget,
or, where no OpenGL context can be had, as three 2-D projections (XY, XZ, YZ).

The scene (what to draw) comes from :func:`core.present.scene.build_scene`; this
module decides what is drawn (which labels), frames the camera, keeps the notes
and grabs images.  The drawing itself is :class:`~calib_gui.views.gl_scene.GLScene`
(OpenGL) or :class:`~calib_gui.views.projections.Projections` (the fallback).
Whether OpenGL is usable is decided once per platform by
:func:`~calib_gui.views.gl_support.gl_status` (``BASECAL_NO_GL=1`` forces the
fallback); the reason is in :attr:`View3D.fallback_reason` for the status bar.
Importing this module before the ``QApplication`` exists shares OpenGL contexts
(see :mod:`calib_gui.views.gl_support`).
"""
from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QCoreApplication, QDeadlineTimer, QEvent, QObject, QSize, Qt, QTimer
from PySide6.QtGui import QImage
from PySide6.QtWidgets import QLabel, QVBoxLayout, QWidget

from calib_gui.tr import tr
from core.calibration.results import Results
from core.present.marks import Wanted
from core.present.scene import Scene, build_scene

from .drawing import notes_text
from .gl_support import gl_status, note_gl_view
from .projections import PROJECTIONS, QUANTISE_POINTS, Projections
from .scene_builder import SceneBuilder, SceneGeometry

__all__ = ["BACKGROUND_SCENE_TOUCHES", "FRAME_MARGIN", "MAX_EVERY_LABELS", "MAX_POINT_LABELS", "PROJECTIONS", "View3D", "gl_status"]

#: More labelled touches than this and touch labels are left out unless asked for (they hide each other).
MAX_POINT_LABELS = 12
#: Even with every touch labelled, at most this many touch labels are drawn (the rest are counted in the notes):
#: placing them without overlap grows with their number, and thousands could never be read anyway.
MAX_EVERY_LABELS = 200
#: Scenes of sessions with more touches than this are built on a worker thread (see show_results).
BACKGROUND_SCENE_TOUCHES = 1000
#: Pause (ms) between the projections of a scene drawn in steps: a real timer, so that timers already due
#: (and input) run in between, not only the paint (a 0-ms one ran before them).
STEP_MS = 1
#: Room around what is framed (the active positioner or pair): its box grows by this factor.
FRAME_MARGIN = 1.25


class View3D(QWidget):
    """Draws a :class:`~core.present.scene.Scene`: OpenGL when available, else three 2-D projections.

    Attributes
    ----------
    uses_gl : bool
        True when the OpenGL view is used.
    fallback_reason : str
        Empty with OpenGL, else why the 2-D projections are shown (for the status bar).
    focus : str or None
        The scene key ('HBS150', 'A-B') of what is being worked on; None for the whole scene.
    user_moved : bool
        The operator moved the camera (drag, wheel): new data no longer reframes
        until :meth:`frame_all` or :meth:`frame_focus` is asked for.
    plots : dict[str, pyqtgraph.PlotWidget]
        The fallback's projections by name ('XY', 'XZ', 'YZ'); empty with OpenGL.
    items : dict
        What was drawn: with OpenGL ``{name: GL item or list}``; in the fallback
        ``{plane: {name: item or list}}``.
    """

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.uses_gl, reason = gl_status()
        self.fallback_reason = "" if self.uses_gl else reason
        self.scene: Scene | None = None
        #: Touch labels: None = only when there are few (see set_point_labels).
        self.point_labels: bool | None = None
        self.focus: str | None = None
        self.user_moved = False
        self.hidden_labels = 0
        self._notes = ""
        self._framing = False  # our own camera moves are not the operator's
        self._relayout = QTimer(self)  # labels follow pan, zoom and resize (once per burst)
        self._relayout.setSingleShot(True)
        self._relayout.setInterval(0)
        self._relayout.timeout.connect(self._layout_labels_2d)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.setSpacing(2)
        self.banner = QLabel(self.fallback_reason)
        self.banner.setStyleSheet("color: #c08000; padding: 2px 6px;")
        self.banner.setWordWrap(True)  # a long reason must not set the dock's minimum width
        self.banner.setVisible(not self.uses_gl)
        layout.addWidget(self.banner)
        self.notes_label = QLabel()
        self.notes_label.setWordWrap(True)
        self._projections: Projections | None = None
        self._builder = SceneBuilder(self)
        self._geometry = SceneGeometry()
        self._prepared: dict[str, Any] = {}  # what a worker computed for the scene about to be drawn
        self._steps = 0  # bumped by each new scene: a scene drawn in steps stops when it changes
        self._stepping = False  # a scene is being drawn in steps (_draw_in_steps)
        if self.uses_gl:
            from .gl_scene import GLScene  # imports pyqtgraph.opengl: only with a usable context

            note_gl_view()
            self._gl = GLScene()
            self.canvas: QWidget = self._gl.canvas
            self.canvas.installEventFilter(self)
            layout.addWidget(self.canvas, 1)
            layout.addWidget(self.notes_label)  # under the GL canvas
        else:
            self.canvas = QWidget()
            self._projections = Projections(self.canvas, self._moved_by_user, self._relayout.start)
            self.notes_label.setAlignment(Qt.AlignmentFlag.AlignTop | Qt.AlignmentFlag.AlignLeft)
            self.notes_label.setStyleSheet("background: rgb(18,20,28); color: #dddddd; padding: 6px;")
            self._projections.grid.addWidget(self.notes_label, 1, 1)
            layout.addWidget(self.canvas, 1)

    @property
    def plots(self) -> dict[str, pg.PlotWidget]:
        """The fallback's projections by name ('XY', 'XZ', 'YZ'); empty with OpenGL."""
        return self._projections.plots if self._projections is not None else {}

    @property
    def items(self) -> dict:
        """What was drawn: with OpenGL ``{name: GL item}``; in the fallback ``{plane: {name: item or list}}``."""
        return self._projections.items if self._projections is not None else self._gl.items

    # -- public API ----------------------------------------------------------------------

    def set_scene(self, scene: Scene | None, *, reset: bool | None = None) -> None:
        """Draw ``scene`` (None clears).

        ``reset=True`` frames the whole scene (:meth:`reset_view`).  By default
        every new scene frames what is being worked on (:attr:`focus`, with a
        margin) unless the operator moved the camera since the last framing;
        ``reset=False`` keeps the camera.
        """
        self._builder.cancel()  # this scene is newer than one still building
        self._steps += 1  # and than one being drawn in steps
        self._stepping = False
        prepared, self._prepared = self._prepared, {}
        self.scene = scene
        self._geometry.use(scene, prepared.get("geometry"))
        labels = self.drawn_labels(scene) if scene is not None else []
        if self._projections is not None:
            self._projections.draw(scene, labels, prepared.get("point_groups"))
        else:
            self._gl.draw(scene, labels, self._gl_hidden)
        self._set_notes(scene, labels)
        if reset:
            self.reset_view()
        elif reset is None and not self.user_moved:
            self._frame(self.focus)
        else:
            self._layout_labels_2d()

    def _set_notes(self, scene: Scene | None, labels: list, show: bool = True) -> None:
        """The notes of ``scene`` drawn with ``labels`` (what is not shown, and why), shown unless ``show`` is False."""
        notes = notes_text(scene)
        hidden = _point_label_count(scene) - sum(lab.kind == "point" for lab in labels) if scene is not None else 0
        if hidden and self.point_labels:
            notes += "\n" + tr("touch labels: the first {0} drawn, {1} more hidden (too many to place)").format(
                MAX_EVERY_LABELS, hidden)
        elif hidden:
            notes += "\n" + tr("touch labels hidden ({0} touches): View > Label every touch").format(hidden)
        self._notes = notes
        if show:
            self.notes_label.setText(notes)

    def _draw_in_steps(self, scene: Scene, done: Callable[[], None]) -> None:
        """:meth:`set_scene` (framing as by default) one projection per event-loop turn, then ``done()``.

        Drawing a big scene's three projections and painting them took ~80 ms of the GUI thread in one
        turn (10,000 touches); each projection is now drawn, framed and painted on its own turn.  With
        OpenGL it is :meth:`set_scene` at once.  A newer scene (or :meth:`set_scene`) drops the rest.
        """
        if self._projections is None:
            self.set_scene(scene)
            done()
            return
        self._builder.cancel()
        self._steps += 1
        ticket = self._steps
        self._stepping = True
        prepared, self._prepared = self._prepared, {}
        self.scene = scene
        self._geometry.use(scene, prepared.get("geometry"))
        labels = self.drawn_labels(scene)
        projections = self._projections
        shared = projections.begin(scene, prepared.get("point_groups"))
        planes = [name for name, _, _, _ in PROJECTIONS]

        def step(k: int) -> None:
            if ticket != self._steps or self.scene is not scene:
                return  # a newer scene took over
            projections.draw_plane(planes[k], shared, labels)
            if not self.user_moved:
                self._frame(self.focus, planes=(planes[k],))
            if k + 1 < len(planes):
                QTimer.singleShot(STEP_MS, self, lambda: step(k + 1))
                return
            self._stepping = False
            self._set_notes(scene, labels, show=False)
            self._layout_labels_2d()  # shows the notes once (a change of their height resizes every projection)
            done()

        step(0)

    def show_results(self, results: Results, done: Callable[[Exception | None], None], *,
                     background: bool = True, wanted: Sequence[Wanted] = ()) -> bool:
        """Build the scene of ``results`` (of ``results.session``), with a target at each touch in ``wanted``
        (:func:`core.present.marks.wanted_touches`), and draw it as :meth:`set_scene` does.

        A session of more than :data:`BACKGROUND_SCENE_TOUCHES` touches is built on a worker thread
        (``background=False``: here, e.g. to flush before a screenshot) and drawn in steps
        (:meth:`_draw_in_steps`); ``done(error)`` is called once it is drawn, or with the exception when :func:`~core.present.scene.build_scene` failed.  Returns True
        when the build runs in the background (``done`` comes later), False when it is done already.
        """
        if background and _touch_count(results) > BACKGROUND_SCENE_TOUCHES:
            def drawn(scene: Scene | None, error: Exception | None, prepared: object) -> None:
                if scene is None:
                    done(error)
                    return
                self._prepared = prepared if isinstance(prepared, dict) else {}
                self._draw_in_steps(scene, lambda: done(None))

            self._builder.build(results, drawn, self._prepare_scene, wanted)
            return True
        self._builder.cancel()
        try:
            scene = build_scene(results.session, results, wanted=wanted)
        except Exception as exc:  # noqa: BLE001 - the caller reports it (the rest of the window keeps working)
            done(exc)
            return False
        self.set_scene(scene)
        done(None)
        return False

    @property
    def building(self) -> bool:
        """Whether a scene is being built on a worker thread or drawn in steps (:meth:`show_results`)."""
        return self._builder.busy or self._stepping

    def wait_built(self, timeout_ms: int = 10_000) -> bool:
        """Wait (running the event loop) until a scene building in the background is drawn; True when it is."""
        deadline = QDeadlineTimer(timeout_ms)
        self._builder.wait(timeout_ms)
        while self._stepping and not deadline.hasExpired():
            QCoreApplication.processEvents()
        return not self.building

    def set_focus(self, key: str | None, frame: bool = True) -> None:
        """What is being worked on (a scene key, None: everything); framed now unless the operator moved the camera
        (or ``frame`` is False: a new scene, which frames it, is on its way)."""
        changed = key != self.focus
        self.focus = key
        if frame and changed and self.scene is not None and not self.user_moved:
            self._frame(key)

    def frame_all(self) -> None:
        """Frame the whole scene, and follow the work again on the next change."""
        self.reset_view()

    def frame_focus(self) -> None:
        """Frame what is being worked on, and follow the work again on the next change."""
        self.user_moved = False
        self._frame(self.focus)

    def eventFilter(self, obj: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt name
        """The GL canvas: a drag or the wheel is the operator moving the camera."""
        kind = event.type()
        if kind == QEvent.Type.Wheel or (kind == QEvent.Type.MouseMove and event.buttons() != Qt.MouseButton.NoButton):
            self._moved_by_user()
        return super().eventFilter(obj, event)

    def _moved_by_user(self, *_args) -> None:
        if not self._framing:
            self.user_moved = True

    def set_point_labels(self, show: bool | None) -> None:
        """Touch labels: True every one, False none, None (default) only when there are few.

        With more than :data:`MAX_POINT_LABELS` labelled touches the labels hide
        each other (a multi-robot cell), so by default only frame and axis
        labels are drawn then.  Redraws the current scene.
        """
        self.point_labels = show
        if self.scene is not None:
            self.set_scene(self.scene, reset=False)

    def drawn_labels(self, scene: Scene) -> list:
        """The labels of ``scene`` that are drawn (see :meth:`set_point_labels`)."""
        n_points = _point_label_count(scene)
        show = self.point_labels
        if show is None:
            show = n_points <= MAX_POINT_LABELS
        if not show:
            return [lab for lab in scene.labels if lab.kind != "point"]
        if n_points <= MAX_EVERY_LABELS:
            return list(scene.labels)
        out, kept = [], 0  # every touch asked for, but too many to lay out: the first MAX_EVERY_LABELS
        for lab in scene.labels:
            if lab.kind == "point":
                if kept >= MAX_EVERY_LABELS:
                    continue
                kept += 1
            out.append(lab)
        return out

    def reset_view(self) -> None:
        """Frame the whole scene (GL: oblique view from the front left; 2-D: auto range); follow the work again."""
        self.user_moved = False
        self._frame(None)

    def _frame(self, key: str | None, planes: tuple[str, ...] | None = None) -> None:
        """Frame the items of ``key`` (with :data:`FRAME_MARGIN`), or the whole scene for None or an absent key
        (in the fallback's ``planes`` only, default all)."""
        box = self._geometry.get(self.scene, "focus_box", key) if self.scene is not None and key else None
        margin = FRAME_MARGIN if box is not None else 1.0
        if box is None and self.scene is not None:
            box = self._geometry.get(self.scene, "box")
        self._framing = True
        try:
            if self._projections is None:
                if box is None:
                    centre, radius = np.zeros(3), 500.0
                else:
                    lo, hi = box
                    extent = self._geometry.get(self.scene, "bounds")[1]
                    floor = 0.5 * extent if key is None else 0.25 * extent / 10.0
                    centre, radius = (lo + hi) / 2.0, max(0.5 * margin * float(np.linalg.norm(hi - lo)), floor, 1e-6)
                self._gl.frame_sphere(centre, radius)  # the bounding sphere fits the vertical field of view
            elif box is None or key is None:
                self._projections.auto_range(planes)
            else:
                self._projections.frame_box(box[0], box[1], margin, 0.5 * 0.1 * self._geometry.get(self.scene, "bounds")[1] / 2.0,
                                            planes)
        finally:
            self._framing = False
        self._layout_labels_2d()

    def _prepare_scene(self, scene: Scene) -> dict[str, Any]:
        """What :meth:`set_scene` would compute from ``scene``, computed on the builder's worker instead."""
        out: dict[str, Any] = {"geometry": SceneGeometry.prepare(scene, self.focus)}
        if self._projections is not None and len(scene.points) > QUANTISE_POINTS:
            out["point_groups"] = Projections.point_groups(scene)
        return out

    def grab_image(self, size: QSize | None = None) -> QImage:
        """The drawing as an image, optionally laid out at ``size`` for the grab.

        GL: ``grabFramebuffer()`` (labels included, works on a hidden widget;
        ``renderToArray()`` would lose the labels, which are painted with
        QPainter).  2-D: ``grab()`` of the three projections and the notes.
        The current camera / view ranges are kept.
        """
        def grab() -> QImage:
            return self.canvas.grabFramebuffer() if self.uses_gl else self.canvas.grab().toImage()

        layout = self.layout()
        layout.activate()
        if size is None or size == self.canvas.size():
            return grab()
        ranges = self._projections.ranges() if self._projections is not None else {}
        old = self.size()
        self.resize(size + (old - self.canvas.size()))
        layout.activate()
        for _ in range(2):  # the notes under the GL canvas re-wrap at the new width: adjust again
            before = self.canvas.size()
            if not self.uses_gl or before == size:
                break
            self.resize(size + (self.size() - before))
            layout.activate()
            if self.canvas.size() == before:  # the layout did not follow (hidden widget)
                break
        if self._projections is not None:
            self._projections.auto_range()
        self._layout_labels_2d()
        image = grab()
        self.resize(old)
        layout.activate()
        if self._projections is not None:
            self._projections.set_ranges(ranges)
        self._layout_labels_2d()
        return image

    # -- labels ----------------------------------------------------------------------------

    def _layout_labels_2d(self) -> None:
        """Place the fallback's labels without overlap at the current ranges; the notes say how many did not fit."""
        if self._projections is None or self.scene is None:
            return
        self._relayout.stop()
        hidden = self._projections.layout_labels(self.drawn_labels(self.scene))
        if self._stepping:
            return  # the notes are of the whole scene: set once its last projection is drawn
        self.hidden_labels = max(hidden.values(), default=0)
        text = self._notes
        if any(hidden.values()):
            text += "\n" + tr("labels left out where they would overlap: ") + ", ".join(f"{k} {v}" for k, v in hidden.items() if v)
        if self.notes_label.text() != text:
            self.notes_label.setText(text)

    def _gl_hidden(self, n: int) -> None:
        self.hidden_labels = n
        text = self._notes + ("\n" + tr("labels left out where they would overlap: ") + str(n) if n else "")
        if self.notes_label.text() != text:
            self.notes_label.setText(text)


_label_counts: dict[int, tuple[Scene, int]] = {}


def _point_label_count(scene: Scene) -> int:
    """How many touch labels ``scene`` has (counted once per scene: 10,000 labels take ~5 ms to count)."""
    got = _label_counts.get(id(scene))
    if got is None or got[0] is not scene:
        _label_counts.clear()  # only the newest scene is asked about
        got = _label_counts[id(scene)] = (scene, sum(lab.kind == "point" for lab in scene.labels))
    return got[1]


def _touch_count(results: Results) -> int:
    s = results.session
    return sum(len(a.touches) for p in s.positioners for a in p.axes) + sum(len(q.touches) for q in s.pairs)
