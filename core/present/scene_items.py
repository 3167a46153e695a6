"""The items a :class:`Scene` is made of (frozen value types) and the colours they are drawn in.

:func:`core.present.scene.build_scene` makes them; ``core.present.scene``
re-exports every name here, so importers keep using that module.

Colours are RGBA floats in [0, 1].  A touch is coloured from green (residual
0) through yellow to red (residual >= 4 sigma of its alignment method,
:meth:`Session.sigma`); a disabled touch is grey and flagged hollow.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from core.geometry.transforms import Points3, Transform, Vector3

RGBA = tuple[float, float, float, float]

#: A residual of this many sigma (of the touch's alignment method) is full red.  A 3-D
#: distance has the tail probability of a 3-sigma Gaussian outlier (0.27 %) at 3.76
#: sigma, and a clean touch is ~1.6 sigma away on average: so red starts at 4.
RESIDUAL_FULL_SCALE = 4.0
GREY: RGBA = (0.55, 0.55, 0.55, 1.0)  # disabled touches (drawn hollow)
UNUSED: RGBA = (0.80, 0.80, 0.80, 1.0)  # enabled touches the fit did not use (axis failed, not solved)
#: Circle colour per axis (1st, 2nd, 3rd): none of them is on the residual colormap or a triad colour.
CIRCLE_RGBA: tuple[RGBA, ...] = ((0.15, 0.55, 1.0, 1.0), (1.0, 0.25, 0.85, 1.0), (0.2, 0.95, 0.95, 1.0))
AXIS_RGBA: RGBA = (0.95, 0.95, 0.95, 1.0)
CONE_RGBA: RGBA = (1.0, 0.6, 0.1, 0.30)
LABEL_RGBA: RGBA = (0.95, 0.95, 0.95, 1.0)
#: Triad axis colours: X red, Y green, Z blue.
TRIAD_RGBA: tuple[RGBA, RGBA, RGBA] = ((1.0, 0.1, 0.1, 1.0), (0.1, 0.9, 0.1, 1.0), (0.2, 0.3, 1.0, 1.0))
#: The target of a touch the diagnostics ask for (:mod:`core.present.marks`): on no colormap, circle or triad.
MARK_RGBA: RGBA = (0.62, 0.42, 1.0, 1.0)
#: Drawn cone half angles are clamped to this (rad) whatever the exaggeration.
MAX_CONE_HALF_ANGLE = math.radians(30.0)


def frozen_array(a: NDArray, dtype=np.float64) -> NDArray:
    """A read-only copy of ``a`` as ``dtype``."""
    arr = np.array(a, dtype=dtype)
    arr.flags.writeable = False
    return arr


@dataclass(frozen=True, eq=False)
class Polyline:
    """A named open polyline (a closed one repeats its first point)."""

    name: str
    points: Points3  # (M, 3)
    rgba: RGBA


@dataclass(frozen=True, eq=False)
class AxisArrow:
    """An axis line segment from ``start`` to the arrow tip ``end`` (the axis direction)."""

    name: str
    start: Vector3
    end: Vector3
    head: Points3  # (2K, 3): K line segments (pairs of rows) forming the arrow head
    rgba: RGBA


@dataclass(frozen=True, eq=False)
class Triad:
    """A frame to draw: X red, Y green, Z blue, each ``length`` long."""

    name: str
    frame: Transform  # (4, 4), in the scene frame
    length: float

    def segments(self) -> NDArray[np.float64]:
        """(3, 2, 3): for X, Y, Z the segment from the origin to origin + length * axis."""
        o = self.frame[:3, 3]
        return np.array([[o, o + self.length * self.frame[:3, i]] for i in range(3)])


@dataclass(frozen=True, eq=False)
class Label:
    """Text at a point; ``kind`` is 'frame' (triads), 'axis' (at arrow tips), 'point' (touch labels) or 'mark'
    (a touch the diagnostics ask for).

    ``urgency`` orders labels of one kind when space is short: a touch's
    residual in sigma, so the red touch keeps its name where the rest crowd.
    """

    text: str
    xyz: Vector3
    kind: str = "frame"
    rgba: RGBA = LABEL_RGBA
    urgency: float = 0.0


@dataclass(frozen=True, eq=False)
class Cone:
    """Uncertainty of an axis direction: a cone around it, half angle = exaggeration * sigma."""

    name: str
    apex: Vector3
    direction: Vector3  # unit
    length: float
    sigma: float  # 1-sigma of the direction (rad), as fitted
    half_angle: float  # drawn half angle (rad): exaggeration * sigma, clamped to MAX_CONE_HALF_ANGLE
    vertices: Points3  # (1 + CONE_SEGMENTS, 3): apex, then the rim
    faces: NDArray[np.int64]  # (CONE_SEGMENTS, 3) triangles
    outline: tuple[Points3, ...]  # the rim (closed) and four generator lines
    rgba: RGBA = CONE_RGBA


@dataclass(frozen=True, eq=False)
class Mark:
    """Where a touch is asked for (:mod:`core.present.marks`): the views draw a target there, of
    :data:`core.present.label_layout.MARK_SIZE_PX` on screen whatever the zoom (a cell 2 m wide fits 100 px of
    a projection at 1280x800: a target of 25 mm would be a dot)."""

    name: str
    xyz: Vector3
    rgba: RGBA = MARK_RGBA


@dataclass(frozen=True, eq=False)
class Scene:
    """Everything the 3-D view draws, in the frame ``frame`` (lengths in ``units``).

    Per-point arrays share the index: ``points[i]`` has colour ``point_rgba[i]``,
    is hollow when ``point_hollow[i]`` (disabled touch), has residual
    ``point_residual[i]`` (NaN when not used by a fit) and name ``point_names[i]``
    ('HBS150/tilt/B1', 'A-B/P1').  Item names start with the positioner's name,
    or 'name@robot' when two positioners share a name (one touched by two
    robots), and pairs with 'master-slave' ('master-slave#k' if repeated).
    """

    points: Points3
    point_rgba: NDArray[np.float64]  # (N, 4)
    point_hollow: NDArray[np.bool_]  # (N,)
    point_residual: NDArray[np.float64]  # (N,)
    point_names: tuple[str, ...]
    circles: tuple[Polyline, ...] = ()
    axes: tuple[AxisArrow, ...] = ()
    triads: tuple[Triad, ...] = ()
    labels: tuple[Label, ...] = ()
    cones: tuple[Cone, ...] = ()
    marks: tuple[Mark, ...] = ()  # targets of the touches asked for (core.present.marks)
    frame: str | None = None  # robot whose base the scene is in (None: each item in its robot's base)
    units: str = "mm"
    cone_exaggeration: float = 1.0
    local: tuple[str, ...] = ()  # positioners ('HBS150') and pairs ('A-B') left in their robot's base (robot not placed)
    notes: tuple[str, ...] = ()

    def circle(self, name: str) -> Polyline:
        """The circle called ``name`` (KeyError if absent)."""
        return _by_name(self.circles, name)

    def axis(self, name: str) -> AxisArrow:
        return _by_name(self.axes, name)

    def triad(self, name: str) -> Triad:
        return _by_name(self.triads, name)

    def cone(self, name: str) -> Cone:
        return _by_name(self.cones, name)

    def all_vertices(self) -> Points3:
        """Every drawn vertex (points, polylines, arrows, triad ends, cones), shape (K, 3)."""
        parts: list[NDArray[np.float64]] = [self.points.reshape(-1, 3)]
        parts += [c.points for c in self.circles]
        parts += [np.vstack([a.start, a.end, a.head]) for a in self.axes]
        parts += [t.segments().reshape(-1, 3) for t in self.triads]
        parts += [c.vertices for c in self.cones]
        parts += [np.array([m.xyz for m in self.marks]).reshape(-1, 3)]
        parts += [lab.xyz.reshape(1, 3) for lab in self.labels]
        return np.vstack(parts) if parts else np.zeros((0, 3))

    def box(self) -> tuple[Vector3, Vector3]:
        """(lower, upper) corners of the axis-aligned box around every drawn vertex."""
        v = self.all_vertices()
        if len(v) == 0:
            return np.zeros(3), np.zeros(3)
        return v.min(axis=0), v.max(axis=0)

    def focus_box(self, key: str) -> tuple[Vector3, Vector3] | None:
        """(lower, upper) corners around the items of one positioner or pair (``key`` as in the item
        names: 'HBS150', 'HBS150@B', 'A-B'); None when the scene has none of them."""
        def mine(name: str) -> bool:
            return name == key or name.startswith(key + "/")

        parts: list[NDArray[np.float64]] = [self.points[[mine(n) for n in self.point_names]].reshape(-1, 3)]
        parts += [c.points for c in self.circles if mine(c.name)]
        parts += [np.vstack([a.start, a.end, a.head]) for a in self.axes if mine(a.name)]
        parts += [t.segments().reshape(-1, 3) for t in self.triads if mine(t.name)]
        parts += [c.vertices for c in self.cones if mine(c.name)]
        parts += [np.array([m.xyz for m in self.marks if mine(m.name)]).reshape(-1, 3)]
        v = np.vstack(parts)
        if len(v) == 0:
            return None
        return v.min(axis=0), v.max(axis=0)

    def bounds(self) -> tuple[Vector3, float]:
        """(centre, extent): the box centre and its largest side (at least 100 mm)."""
        lo, hi = self.box()
        floor = 100.0 / _LENGTH_TO_MM.get(self.units, 1.0)
        return (lo + hi) / 2.0, float(max(np.max(hi - lo), floor))


_LENGTH_TO_MM = {"mm": 1.0, "m": 1000.0}


def _by_name(items, name: str):
    for item in items:
        if item.name == name:
            return item
    raise KeyError(f"no scene item named '{name}' (have: {', '.join(i.name for i in items) or 'none'})")


# -- colours --------------------------------------------------------------------------


def residual_rgba(residual: float, sigma: float) -> RGBA:
    """Green at 0, yellow at half of RESIDUAL_FULL_SCALE sigma, red at >= RESIDUAL_FULL_SCALE * sigma.

    Red never decreases and green never increases with the residual.
    """
    t = min(max(residual / (RESIDUAL_FULL_SCALE * sigma), 0.0), 1.0) if sigma > 0 else 1.0
    return (min(1.0, 2.0 * t), 0.85 * min(1.0, 2.0 * (1.0 - t)), 0.1, 1.0)
