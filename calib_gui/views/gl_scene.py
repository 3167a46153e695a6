"""The 3-D view's OpenGL drawing: a scene's arrays handed to pyqtgraph GL items, and the camera framed on a box.

Imported only where an OpenGL context exists (it imports ``pyqtgraph.opengl``;
see :func:`calib_gui.views.gl_support.gl_status`).
"""
from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pyqtgraph as pg
import pyqtgraph.opengl as gl
from PySide6.QtGui import QFont

from core.present.label_layout import MARK_SIZE_PX
from core.present.scene import GREY, TRIAD_RGBA, Label, Scene

from .drawing import hollow_rings, nice_step, segments
from .gl_labels import GLLabelsItem
from .projections import BACKGROUND, LABEL_FONT, POINT_SIZE

__all__ = ["FOV_DEG", "GLScene"]

FOV_DEG = 40.0


class GLScene:
    """A ``GLViewWidget`` (:attr:`canvas`) and the items of the scene drawn on it (:attr:`items`)."""

    def __init__(self) -> None:
        self.canvas = gl.GLViewWidget()
        self.canvas.setBackgroundColor(BACKGROUND)
        self.canvas.setCameraParams(fov=FOV_DEG)  # narrower than pyqtgraph's 60: less distortion across a cell
        self.canvas.setMinimumSize(200, 150)
        #: What was drawn, ``{name: GL item}``.
        self.items: dict[str, object] = {}

    def draw(self, scene: Scene | None, labels: list[Label], on_hidden: Callable[[int], None]) -> None:
        """Replace the items by those of ``scene`` (None clears); ``on_hidden`` gets the count of labels left out."""
        view = self.canvas
        for item in list(view.items):
            view.removeItem(item)
        self.items = {}
        if scene is None:
            return
        centre, extent = scene.bounds()
        lo, hi = scene.box()
        grid = gl.GLGridItem(color=(255, 255, 255, 40))
        step = nice_step(extent / 10.0)
        sx, sy = (step * (math.ceil(1.1 * (hi[k] - lo[k]) / step) + 1) for k in (0, 1))
        grid.setSize(sx, sy, 1)
        grid.setSpacing(step, step, 1)
        grid.translate(round(centre[0] / step) * step, round(centre[1] / step) * step, float(lo[2]))
        view.addItem(grid)
        self.items["grid"] = grid

        def lines(name: str, pos: np.ndarray, color, width: float) -> None:
            if len(pos) == 0:
                return
            # no antialiasing: Mesa's smoothed wide lines come out dashed under the depth test
            item = gl.GLLinePlotItem(pos=pos, color=color, width=width, mode="lines", antialias=False, glOptions="translucent")
            view.addItem(item)
            self.items[name] = item

        # Points first: at equal depth the line drawn later loses, so points stay on top of their circles.
        filled = ~scene.point_hollow
        if filled.any():
            sp = gl.GLScatterPlotItem(pos=scene.points[filled], color=scene.point_rgba[filled], size=POINT_SIZE,
                                      pxMode=True, glOptions="translucent")
            view.addItem(sp)
            self.items["points"] = sp
        if scene.point_hollow.any():
            lines("hollow", hollow_rings(scene.points[scene.point_hollow], 0.006 * extent), GREY, 2.0)
        if scene.circles:
            pos = [segments(c.points) for c in scene.circles]
            col = [np.tile(c.rgba, (len(p), 1)) for c, p in zip(scene.circles, pos)]
            lines("circles", np.vstack(pos), np.vstack(col), 3.0)
        if scene.marks:  # a translucent disc twice a point's size, over what it covers
            mk = gl.GLScatterPlotItem(pos=np.array([m.xyz for m in scene.marks], float), color=scene.marks[0].rgba[:3] + (0.55,),
                                      size=MARK_SIZE_PX, pxMode=True, glOptions="translucent")
            view.addItem(mk)
            self.items["marks"] = mk
        if scene.axes:
            pos = np.vstack([np.vstack([[a.start, a.end], a.head]) for a in scene.axes])
            lines("axes", pos, scene.axes[0].rgba, 2.0)
        if scene.triads:
            segs = np.vstack([t.segments().reshape(-1, 3) for t in scene.triads])
            col = np.tile(np.repeat(np.array(TRIAD_RGBA), 2, axis=0), (len(scene.triads), 1))
            lines("triads", segs, col, 3.0)
        if scene.cones:  # last: translucent surfaces over what is behind them
            outline = np.vstack([segments(o) for c in scene.cones for o in c.outline])
            lines("cone_outline", outline, scene.cones[0].rgba[:3] + (0.8,), 1.0)
            verts, faces, off = [], [], 0
            for c in scene.cones:
                verts.append(c.vertices)
                faces.append(c.faces + off)
                off += len(c.vertices)
            mesh = gl.GLMeshItem(vertexes=np.vstack(verts), faces=np.vstack(faces), color=scene.cones[0].rgba,
                                 smooth=False, drawEdges=False, glOptions="translucent")
            view.addItem(mesh)
            self.items["cone_mesh"] = mesh
        item = GLLabelsItem(labels, QFont(LABEL_FONT, 10))
        item.setDepthValue(10)  # painted last, over everything
        item.on_hidden = on_hidden
        view.addItem(item)
        self.items["labels"] = item

    def frame_sphere(self, centre: np.ndarray, radius: float) -> None:
        """Point the camera at ``centre`` from the front left, the sphere of ``radius`` filling the vertical field of view."""
        fov = math.radians(self.canvas.opts.get("fov", FOV_DEG))
        self.canvas.setCameraPosition(pos=pg.Vector(*centre), distance=0.95 * radius / math.sin(fov / 2),
                                      elevation=30, azimuth=-55)
