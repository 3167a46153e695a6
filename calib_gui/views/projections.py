"""The 3-D view's 2-D fallback: a scene drawn as three projections (XY top, XZ front, YZ side) with pyqtgraph.

:class:`Projections` builds the three plots, hands a scene's arrays to their
items (reused from pools: ``setData``, no re-creation), places the labels
without overlap at the current ranges and frames a box.  The view
(:class:`~calib_gui.views.view3d.View3D`) decides what to draw and when.
"""
from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QT_TR_NOOP, QRectF, QSize, QTimer
from PySide6.QtGui import QColor, QFont, QPainterPath
from PySide6.QtWidgets import QGridLayout, QWidget

from calib_gui.tr import tr
from core.present.label_layout import MARK_SIZE_PX
from core.present.scene import GREY, TRIAD_RGBA, Label, Scene

from ..core_text import shown
from .drawing import nan_join, qcolor
from .labels2d import place_plot_labels
from .point_cloud import PointCloudItem
from .ticks import SpacedAxis

__all__ = ["BACKGROUND", "COLOUR_LEVELS", "LABEL_FONT", "MIN_PLOT_SIZE", "POINT_SIZE", "PROJECTIONS", "QUANTISE_POINTS", "Z_ORDER",
           "Projections"]

BACKGROUND = (18, 20, 28)
PROJECTIONS = (("XY", 0, 1, QT_TR_NOOP("top")), ("XZ", 0, 2, QT_TR_NOOP("front")), ("YZ", 1, 2, QT_TR_NOOP("side")))
POINT_SIZE = 11  # px
#: Smallest size of one 2-D projection: two side by side keep the 3D dock narrow (~250 px).
MIN_PLOT_SIZE = QSize(110, 100)
LABEL_FONT = "DejaVu Sans"
#: With more points than this, point colours are rounded to COLOUR_LEVELS levels per channel and the points
#: are one PointCloudItem (see Projections._point_styles).
QUANTISE_POINTS = 1000
COLOUR_LEVELS = 32
#: Drawing order of the items (higher on top): points over their circles, labels on top.
Z_ORDER = {"cones": 0, "circles": 1, "axes": 2, "triads": 3, "points": 4, "cloud": 4, "marks": 5, "leaders": 5, "labels": 6}
#: Items each projection makes ahead, hidden, one per event-loop turn after the view is built (what a
#: two-axis positioner's scene draws): made while the first scene is drawn they stalled the event loop
#: ~0.4 s (pyqtgraph's ``PlotDataItem``/``TextItem`` constructors and ``addItem``, ~10-20 ms each).
WARM_ITEMS = {"cones": 1, "circles": 2, "axes": 1, "triads": 3, "cloud": 1, "labels": 6}


def _target() -> QPainterPath:
    """A circle with a cross through it, in the unit square about 0 (a ``ScatterPlotItem`` symbol)."""
    path = QPainterPath()
    path.addEllipse(QRectF(-0.4, -0.4, 0.8, 0.8))
    for a, b in (((-0.5, 0.0), (0.5, 0.0)), ((0.0, -0.5), (0.0, 0.5))):
        path.moveTo(*a)
        path.lineTo(*b)
    return path


#: The symbol of a touch asked for (:class:`core.present.scene.Mark`).
TARGET = _target()


class Projections:
    """Three projection plots in a grid on ``canvas``; ``moved`` is called when the operator pans or zooms,
    ``relayout`` when a range or size changed (the labels must be placed again)."""

    def __init__(self, canvas: QWidget, moved: Callable[..., None], relayout: Callable[[], None]) -> None:
        self.grid = QGridLayout(canvas)
        self.grid.setContentsMargins(0, 0, 0, 0)
        self.plots: dict[str, pg.PlotWidget] = {}
        #: What was drawn, ``{plane: {name: item or list}}``; ``points`` is a ``ScatterPlotItem``, or over
        #: QUANTISE_POINTS points a :class:`~calib_gui.views.point_cloud.PointCloudItem`.
        self.items: dict[str, dict] = {}
        self._pools: dict[str, dict[str, list]] = {}
        self._pens: dict[tuple, object] = {}
        self._brushes: dict[tuple | None, object] = {}
        self._axis_units: str | None = None
        self._label_font = QFont(LABEL_FONT, 8)
        for k, (name, _, _, view) in enumerate(PROJECTIONS):
            pw = pg.PlotWidget(background=BACKGROUND, axisItems={"bottom": SpacedAxis("bottom"), "left": SpacedAxis("left")})
            pw.setAspectLocked(True)
            pw.showGrid(x=True, y=True, alpha=0.25)
            pw.setTitle(f"{name} ({tr(view)})", color="#dddddd", size="10pt")
            pw.setMinimumSize(MIN_PLOT_SIZE)
            vb = pw.getPlotItem().getViewBox()
            vb.sigRangeChangedManually.connect(moved)
            vb.sigRangeChanged.connect(lambda *_: relayout())
            vb.sigResized.connect(lambda *_: relayout())
            self.plots[name] = pw
            self.grid.addWidget(pw, k // 2, k % 2)
        self._warm = [(name, key) for key, n in WARM_ITEMS.items() for name, _, _, _ in PROJECTIONS for _ in range(n)]
        QTimer.singleShot(0, self.grid, self._warm_next)  # cancelled with the view

    def _warm_next(self) -> None:
        """Make the next of the :data:`WARM_ITEMS`, hidden, in its pool; the rest on later event-loop turns."""
        if not self._warm:
            return
        name, key = self._warm.pop()
        items = self._pools.setdefault(name, {}).setdefault(key, [])
        if sum(1 for n, k in self._warm if (n, k) == (name, key)) + len(items) < WARM_ITEMS[key]:
            item = self._make(key)
            item.setVisible(False)
            item.setZValue(Z_ORDER[key])
            self.plots[name].addItem(item)
            items.append(item)
        QTimer.singleShot(0, self.grid, self._warm_next)  # cancelled with the view

    def _make(self, key: str) -> object:
        """A new item for the pool ``key``."""
        if key == "labels":
            return self._new_label()
        if key == "cloud":
            return PointCloudItem(POINT_SIZE)
        if key == "points":
            return pg.ScatterPlotItem(size=POINT_SIZE)
        return pg.PlotDataItem(connect="finite")

    def view_box(self, name: str) -> pg.ViewBox:
        return self.plots[name].getPlotItem().getViewBox()

    # -- drawing ---------------------------------------------------------------------------

    def draw(self, scene: Scene | None, labels: list[Label], point_groups: tuple | None = None) -> None:
        """Hand the scene's arrays to the projections' items, reusing them (``setData``, no re-creation).

        Items are created on first use and kept in pools per projection; an item
        a scene does not need is hidden (hidden items do not count in the auto
        range).  Z values keep the drawing order whatever order the pools grew in.  ``point_groups``:
        :meth:`point_groups` of the scene when it was computed already (on a worker thread).  The same as
        :meth:`begin` and then :meth:`draw_plane` for each projection (which a big scene does one per
        event-loop turn).
        """
        if scene is None:
            for pw in self.plots.values():
                pw.clear()
            self._pools = {}
            self._axis_units = None
            self.items = {}
            return
        shared = self.begin(scene, point_groups)
        for name, _, _, _ in PROJECTIONS:
            self.draw_plane(name, shared, labels)

    def begin(self, scene: Scene, point_groups: tuple | None = None) -> dict:
        """Start drawing ``scene``: the axis titles, and the arrays the projections share (for :meth:`draw_plane`);
        :attr:`items` holds only the projections drawn since."""
        if self._axis_units != scene.units:
            for name, _, _, _ in PROJECTIONS:
                pi = self.plots[name].getPlotItem()
                pi.setLabel("bottom", f"{name[0]} [{scene.units}]")
                pi.setLabel("left", f"{name[1]} [{scene.units}]")
            self._axis_units = scene.units
        shared: dict = {"scene": scene, "cones": None, "axes": None}
        if scene.cones:
            shared["cones"] = nan_join([o for c in scene.cones for o in c.outline])
        if scene.axes:
            polys = []
            for a in scene.axes:
                polys.append(np.array([a.start, a.end]))
                polys += [a.head[k:k + 2] for k in range(0, len(a.head), 2)]
            shared["axes"] = nan_join(polys)
        shared["triads"] = [nan_join([t.segments()[axis] for t in scene.triads]) for axis in range(3)] if scene.triads else []
        shared["circles"] = [np.asarray(c.points, float) for c in scene.circles]
        shared["marks"] = np.array([m.xyz for m in scene.marks], float) if scene.marks else None
        shared["cloud"] = len(scene.points) > QUANTISE_POINTS
        if shared["cloud"]:
            shared["groups"] = point_groups if point_groups is not None else self.point_groups(scene)
        else:
            shared["styles"] = self._point_styles(scene)
        self.items = {}
        return shared

    def draw_plane(self, name: str, shared: dict, labels: list[Label]) -> None:
        """Draw one projection (``XY``, ``XZ`` or ``YZ``) of what :meth:`begin` returned."""
        i, j = next((i, j) for n, i, j, _ in PROJECTIONS if n == name)
        scene: Scene = shared["scene"]
        pool = self._pools.setdefault(name, {})
        used: dict[str, int] = {}
        drawn: dict = {}

        def curve(key: str, xyz: np.ndarray, rgba, width: float) -> pg.PlotDataItem:
            item = self._pooled(name, pool, used, key, lambda: pg.PlotDataItem(connect="finite"))
            item.setData(xyz[:, i], xyz[:, j], pen=self._pen(tuple(rgba), width), connect="finite")
            return item

        if shared["cones"] is not None:
            drawn["cones"] = curve("cones", shared["cones"], scene.cones[0].rgba[:3] + (0.9,), 1.0)
        drawn["circles"] = [curve("circles", xyz, c.rgba, 2.5) for xyz, c in zip(shared["circles"], scene.circles)]
        if shared["axes"] is not None:
            drawn["axes"] = curve("axes", shared["axes"], scene.axes[0].rgba, 1.5)
        drawn["triads"] = [curve("triads", xyz, TRIAD_RGBA[axis], 2.5) for axis, xyz in enumerate(shared["triads"])]
        if shared["marks"] is not None:  # over the points: the target may sit on a touch
            item = self._pooled(name, pool, used, "marks", lambda: pg.ScatterPlotItem(size=MARK_SIZE_PX, symbol=TARGET))
            item.setData(x=shared["marks"][:, i], y=shared["marks"][:, j], size=MARK_SIZE_PX, symbol=TARGET,
                         pen=self._pen(scene.marks[0].rgba, 2.0), brush=self._brush(None))
            drawn["marks"] = item
        if shared["cloud"]:
            sorted_points, groups = shared["groups"]
            item = self._pooled(name, pool, used, "cloud", lambda: PointCloudItem(POINT_SIZE))
            plane = sorted_points[:, [i, j]]
            item.set_groups([(plane[a:b], rim, fill) for a, b, rim, fill in groups])
            drawn["points"] = item
        elif len(scene.points):
            pens, brushes = shared["styles"]
            sp = self._pooled(name, pool, used, "points", lambda: pg.ScatterPlotItem(size=POINT_SIZE))
            sp.setData(x=scene.points[:, i], y=scene.points[:, j], size=POINT_SIZE, pen=pens, brush=brushes,
                       data=list(scene.point_names))
            drawn["points"] = sp
        texts = []
        for lab in labels:
            t = self._pooled(name, pool, used, "labels", self._new_label)
            text = shown(lab.text)  # "A (world)": a core Note, in the installed language
            if t.toPlainText() != text:
                t.setText(text)
            rgba = tuple(lab.rgba)
            if getattr(t, "_basecal_rgba", None) != rgba:
                t.setColor(qcolor(rgba))
                t._basecal_rgba = rgba
            texts.append(t)
        drawn["labels"] = texts
        for key, items in pool.items():  # what this scene does not need (leaders: drawn by layout_labels)
            if key == "leaders":
                continue
            for item in items[used.get(key, 0):]:
                if item.isVisible():
                    item.setVisible(False)
        self.items[name] = drawn

    def layout_labels(self, labels: list[Label]) -> dict[str, int]:
        """Place the drawn labels without overlap at the current ranges; how many were left out per projection."""
        return {name: place_plot_labels(self.view_box(name), self.items[name]["labels"], labels, i, j, self._leaders(name))
                for name, i, j, _ in PROJECTIONS if name in self.items}

    def _point_styles(self, scene: Scene) -> tuple[list | None, list | None]:
        """Per-point pens and brushes for one ``ScatterPlotItem``, shared by points of one colour."""
        n = len(scene.points)
        if not n:
            return None, None
        rgba = np.asarray(scene.point_rgba, float).reshape(n, 4)
        hollow = np.asarray(scene.point_hollow, bool).reshape(n)
        unique, inverse = np.unique(np.column_stack([rgba, hollow]), axis=0, return_inverse=True)
        styles = [(self._pen(GREY, 2.0), self._brush(None)) if u[4] > 0.5 else
                  (self._pen(tuple(float(v) for v in u[:4]), 1.0, darker=True), self._brush(tuple(float(v) for v in u[:4])))
                  for u in unique]
        inverse = inverse.reshape(-1)
        return [styles[k][0] for k in inverse], [styles[k][1] for k in inverse]

    @staticmethod
    def point_groups(scene: Scene) -> tuple[np.ndarray, list[tuple[int, int, QColor, QColor | None]]]:
        """The points sorted by colour, and each colour's ``(start, stop, rim, fill or None for hollow)``.

        For more than :data:`QUANTISE_POINTS` points, drawn by a :class:`~calib_gui.views.point_cloud.PointCloudItem`:
        pyqtgraph's per-point preparation costs seconds on the GUI thread for a 10,000-touch session.  The
        colours are rounded to :data:`COLOUR_LEVELS` levels per channel (a few dozen dots to draw).
        """
        n = len(scene.points)
        levels = np.round(np.asarray(scene.point_rgba, float).reshape(n, 4) * COLOUR_LEVELS).astype(np.int64)
        key = levels @ (COLOUR_LEVELS + 1) ** np.arange(3, -1, -1, dtype=np.int64)
        key = 2 * key + np.asarray(scene.point_hollow, bool).reshape(n)
        order = np.argsort(key, kind="stable")
        keys, starts = np.unique(key[order], return_index=True)
        stops = np.append(starts[1:], n)
        groups = []
        for k, a, b in zip(keys, starts, stops):
            c = levels[order[a]] / COLOUR_LEVELS
            hollow = bool(k % 2)
            groups.append((int(a), int(b), qcolor(GREY) if hollow else qcolor(c).darker(160), None if hollow else qcolor(c)))
        return np.asarray(scene.points, float)[order], groups

    # -- framing ---------------------------------------------------------------------------

    def auto_range(self, planes: tuple[str, ...] | None = None) -> None:
        """Frame everything drawn, in ``planes`` (default: every projection)."""
        for name in self.plots:
            if planes is None or name in planes:
                self.view_box(name).autoRange(padding=0.08)

    def frame_box(self, lo: np.ndarray, hi: np.ndarray, margin: float, floor: float,
                  planes: tuple[str, ...] | None = None) -> None:
        """Show the box ``lo``..``hi`` grown by ``margin``, each half side at least ``floor`` (in ``planes``,
        default: every projection)."""
        half = np.maximum(0.5 * margin * (hi - lo), floor)
        mid = (lo + hi) / 2.0
        for name, i, j, _ in PROJECTIONS:
            if planes is not None and name not in planes:
                continue
            self.view_box(name).setRange(xRange=(mid[i] - half[i], mid[i] + half[i]),
                                         yRange=(mid[j] - half[j], mid[j] + half[j]), padding=0.0)

    def ranges(self) -> dict[str, list]:
        return {k: self.view_box(k).viewRange() for k in self.plots}

    def set_ranges(self, ranges: dict[str, list]) -> None:
        for k, (xr, yr) in ranges.items():
            self.view_box(k).setRange(xRange=xr, yRange=yr, padding=0)

    # -- items -----------------------------------------------------------------------------

    def _leaders(self, plane: str) -> pg.PlotDataItem:
        """The projection's leader lines (one item, from moved labels to their anchors)."""
        pool = self._pools.setdefault(plane, {}).setdefault("leaders", [])
        if not pool:
            item = pg.PlotDataItem(pen=pg.mkPen((200, 200, 200, 140), width=1))
            item.setZValue(Z_ORDER["leaders"])
            self.plots[plane].addItem(item, ignoreBounds=True)  # they follow the range: must not set it
            pool.append(item)
        if plane in self.items:
            self.items[plane]["leaders"] = pool[0]
        return pool[0]

    def _pooled(self, plane: str, pool: dict, used: dict[str, int], key: str, make) -> object:
        """The next free item of ``pool[key]`` (made and added to the plot when the pool is short), shown."""
        items = pool.setdefault(key, [])
        k = used.get(key, 0)
        used[key] = k + 1
        if k < len(items):
            item = items[k]
            if not item.isVisible():
                item.setVisible(True)
            return item
        item = make()
        item.setZValue(Z_ORDER[key])
        self.plots[plane].addItem(item)
        items.append(item)
        return item

    def _new_label(self) -> pg.TextItem:
        t = pg.TextItem("", anchor=(0.0, 0.0))  # placed by its top left corner (see labels2d)
        t.setFont(self._label_font)
        return t

    def _pen(self, rgba: tuple, width: float, darker: bool = False):
        key = (rgba, width, darker)
        pen = self._pens.get(key)
        if pen is None:
            c = qcolor(rgba)
            pen = self._pens[key] = pg.mkPen(c.darker(160) if darker else c, width=width)
        return pen

    def _brush(self, rgba: tuple | None):
        brush = self._brushes.get(rgba)
        if brush is None:
            brush = self._brushes[rgba] = pg.mkBrush(None if rgba is None else qcolor(rgba))
        return brush
