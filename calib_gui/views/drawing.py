"""Plain helpers of the 3-D view: colours, polylines for line items, hollow markers, grid steps, the notes text."""
from __future__ import annotations

import math

import numpy as np
from PySide6.QtGui import QColor

import core.present.scene as scene_module
from calib_gui.tr import QT_TR_NOOP, tr
from core.note import Note
from core.present.scene import Scene

#: The templates of the notes (and label texts) the core's scene builder writes (:class:`core.note.Note`), listed so
#: that the translation tools collect them; a test checks the list against the notes of the sample scenes.
CORE_NOTES = (
    QT_TR_NOOP("positioner '{0}' is drawn in robot '{1}''s base: '{1}' is not placed in the world '{2}'"),
    QT_TR_NOOP("pair {0} is drawn in robot '{1}''s base: '{1}' is not placed in the world '{2}'"),
    QT_TR_NOOP("positioner '{0}' is not solved: its touches are drawn unfitted"),
    QT_TR_NOOP("pair {0} is not solved: its touches are drawn unfitted"),
    QT_TR_NOOP("uncertainty cones: half angle = {0:g} x the 1-sigma of each axis direction"),
    QT_TR_NOOP("robot '{0}' is not placed in the world: its base is not drawn"),
    QT_TR_NOOP("world=False: each positioner is drawn in its measuring robot's base, each pair in its master's base"),
    QT_TR_NOOP("violet target ({0}): {1}"),
    # labels (drawn translated by the views with calib_gui.core_text.shown)
    QT_TR_NOOP("{0} (world)"),
    QT_TR_NOOP("{0} (sigma {1}, cone x{2:g})"),
)


def qcolor(rgba) -> QColor:
    """A QColor from RGBA floats in [0, 1]."""
    return QColor.fromRgbF(*(float(c) for c in rgba))


def segments(polyline: np.ndarray) -> np.ndarray:
    """Segment pairs (2(M-1), 3) of a polyline (M, 3), for mode='lines'."""
    p = np.asarray(polyline, float)
    out = np.empty((2 * (len(p) - 1), 3))
    out[0::2], out[1::2] = p[:-1], p[1:]
    return out


def nan_join(polylines: list[np.ndarray]) -> np.ndarray:
    """Polylines joined with NaN rows between them (for connect='finite')."""
    parts = []
    for p in polylines:
        if parts:
            parts.append(np.full((1, 3), np.nan))
        parts.append(np.asarray(p, float).reshape(-1, 3))
    return np.vstack(parts) if parts else np.zeros((0, 3))


def hollow_rings(points: np.ndarray, r: float, n: int = 16) -> np.ndarray:
    """Three orthogonal small circles around each point: segment pairs of 'hollow' markers."""
    t = np.linspace(0, 2 * np.pi, n + 1)
    c, s = np.cos(t) * r, np.sin(t) * r
    z = np.zeros_like(t)
    rings = [np.column_stack(v) for v in ((c, s, z), (c, z, s), (z, c, s))]
    return np.vstack([segments(p + ring) for p in points for ring in rings]) if len(points) else np.zeros((0, 3))


def nice_step(x: float) -> float:
    """1, 2 or 5 times a power of ten, near x."""
    if not x > 0:
        return 1.0
    e = 10 ** math.floor(math.log10(x))
    return min((m * e for m in (1, 2, 5, 10)), key=lambda v: abs(math.log(v / x)))


def notes_text(scene: Scene | None) -> str:
    """The legend and the scene's notes, one per line."""
    if scene is None:
        return ""
    lines = [tr("Frame: {0}'s base").format(scene.frame) if scene.frame else tr("Frame: each robot's own base"),
             tr("Points: green = residual 0, red = {0:g} sigma or more; hollow grey = disabled").format(
                 scene_module.RESIDUAL_FULL_SCALE)]
    return "\n".join(lines + [n.translated(tr) if isinstance(n, Note) else n for n in scene.notes])
