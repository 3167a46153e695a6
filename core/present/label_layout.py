"""Where the 3-D view's labels go on screen: boxes that never overlap (no Qt).

The views project each :class:`core.present.scene.Label` to pixels and measure
its text; :func:`layout_labels` picks a free spot near each anchor, or none
(the view hides that label and says how many it hid).  A spot must also be
clearly nearer its own anchor than any other: "P2" right above P3's marker
reads as P3's name, however free the spot is.  Kept apart from the
scene so it is testable with plain numbers.
"""
from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

#: Which labels are placed first when space is short: a touch asked for, frames, axes, then touches.
LABEL_PRIORITY = {"mark": -1, "frame": 0, "axis": 1, "point": 2}
#: Where a label box may go around its anchor, as (dx, dy) in units of (box width, box height) plus
#: the gap: right-above first (as a plotted point's label), then the other corners, then centred (above or below:
#: slid along the area's edge when it would cross it, so a touch at the edge keeps its label over it).
LABEL_SPOTS = ((0.0, -1.0), (0.0, 0.0), (-1.0, -1.0), (-1.0, 0.0), (-0.5, -1.0), (-0.5, 0.0), (0.0, -0.5), (-1.0, -0.5))
#: The size on screen of a target where a touch is asked for (:class:`core.present.scene.Mark`): its label
#: starts beyond it, half of it further from the anchor than other labels.
MARK_SIZE_PX = 24.0
#: Rings of spots tried, each one box height further out than the last.
LABEL_RINGS = 3
#: Pixels by which a label must be nearer its own anchor than any other anchor of its kind (see names_its_own):
#: at 1280x800 two markers 32 px apart on a line are common.
CLEARANCE = 8.0

Box = tuple[float, float, float, float]  # x, y (top left), width, height: pixels, y down


def _overlap(a: Box, b: Box) -> bool:
    return a[0] < b[0] + b[2] and b[0] < a[0] + a[2] and a[1] < b[1] + b[3] and b[1] < a[1] + a[3]


def _box_distance(box: Box, points: NDArray[np.float64]) -> NDArray[np.float64]:
    """Distance of each point to the nearest point of ``box`` (0 inside it)."""
    x, y, w, h = box
    dx = np.maximum(np.maximum(x - points[:, 0], points[:, 0] - (x + w)), 0.0)
    dy = np.maximum(np.maximum(y - points[:, 1], points[:, 1] - (y + h)), 0.0)
    return np.hypot(dx, dy)


def names_its_own(box: Box, own: NDArray[np.float64], others: NDArray[np.float64], clearance: float = CLEARANCE) -> bool:
    """Whether a label in ``box`` reads as the name of the anchor ``own`` and of none of ``others``.

    The eye pairs a text with the marker nearest its middle, or with the one
    it nearly touches: either its centre is ``clearance`` pixels nearer ``own``
    than any other anchor, or its edge is three times nearer (and by
    ``clearance``), as a label centred right above its touch is.
    """
    if not len(others):
        return True
    x, y, w, h = box
    centre = np.array([x + w / 2, y + h / 2])
    if np.hypot(*(others - centre).T).min() >= np.hypot(*(own - centre)) + clearance:
        return True
    edge = _box_distance(box, own[None])[0]
    return bool(_box_distance(box, others).min() >= max(3.0 * edge, edge + clearance))


def layout_labels(anchors: NDArray[np.float64], sizes: NDArray[np.float64], kinds: list[str] | None = None,
                  area: Box | None = None, gap: float = 3.0, clearance: float = CLEARANCE,
                  urgency: list[float] | None = None) -> list[Box | None]:
    """Boxes for labels near their anchors that overlap no other box, name no other anchor and stay inside ``area``.

    Greedy: labels are placed in :data:`LABEL_PRIORITY` order (then by
    decreasing ``urgency``, then in the given order), each at the first of
    the :data:`LABEL_SPOTS` around its anchor, ring after ring, that is free
    and reads as its own anchor's name, not another's of its kind
    (:func:`names_its_own`; a frame's name is not read as a touch's, but a
    target's label and any other are read against each other's anchor; anchors
    closer together than ``clearance`` are one blob on screen and do not
    count).  A label with no such spot, or whose anchor is outside ``area``,
    gets None (the view hides it and says how many it hid).  Never two labels
    in one place: texts cannot merge; never a label beside another touch
    rather than its own: it cannot be read as that touch's name.

    Parameters
    ----------
    anchors : array-like, shape (N, 2)
        Anchor points in pixels (x right, y down).
    sizes : array-like, shape (N, 2)
        Width and height of each label's text box in pixels.
    kinds : list of str, optional
        Each label's kind ('mark', 'frame', 'axis', 'point'): sets the order.
    area : (x, y, width, height), optional
        The drawing area; boxes must lie inside it.
    gap : float
        Pixels between the anchor and the nearest box corner.
    clearance : float
        Pixels by which a box must be nearer its own anchor than any other of its kind (see :func:`names_its_own`).
    urgency : list of float, optional
        Within a kind, larger first (a touch's residual in sigma: the red one keeps its name).

    Returns
    -------
    list of (x, y, width, height) or None, by label index.
    """
    a = np.asarray(anchors, float).reshape(-1, 2)
    wh = np.asarray(sizes, float).reshape(-1, 2)
    n = len(a)
    order = sorted(range(n), key=lambda i: (LABEL_PRIORITY.get(kinds[i], 3) if kinds else 0, -urgency[i] if urgency else 0.0, i))
    kind = np.array(kinds if kinds else [""] * n)
    placed: list[Box] = []
    out: list[Box | None] = [None] * n
    for i in order:
        (ax, ay), (w, h) = a[i], wh[i]
        if not (math.isfinite(ax) and math.isfinite(ay)):
            continue
        if area is not None and not (area[0] <= ax <= area[0] + area[2] and area[1] <= ay <= area[1] + area[3]):
            continue
        # the anchors it must not read as naming: those of its kind; and a target's label ("touch here") is read
        # against every anchor, as every label is against a target's (neither may sit over the other's marker)
        rivals = (kind == kind[i]) | (kind[i] == "mark") | (kind == "mark")
        ok = np.isfinite(a).all(axis=1) & (np.hypot(*(a - a[i]).T) >= clearance) & rivals
        others = a[ok]
        for ring in range(LABEL_RINGS):
            d = gap + ring * h + (MARK_SIZE_PX / 2.0 if kind[i] == "mark" else 0.0)
            for fx, fy in LABEL_SPOTS:
                x = ax + fx * w + (d if fx == 0.0 else -d if fx == -1.0 else 0.0)
                y = ay + fy * h + (-d if fy == -1.0 else d if fy == 0.0 else 0.0)
                if area is not None and fx == -0.5:  # centred above or below: slid along the edge, still over the anchor
                    x = min(max(x, area[0]), area[0] + area[2] - w)
                box = (x, y, float(w), float(h))
                if area is not None and not (x >= area[0] and y >= area[1] and x + w <= area[0] + area[2]
                                             and y + h <= area[1] + area[3]):
                    continue
                if any(_overlap(box, p) for p in placed):
                    continue
                if not names_its_own(box, a[i], others, clearance):
                    continue
                out[i] = box
                placed.append(box)
                break
            if out[i] is not None:
                break
    return out
