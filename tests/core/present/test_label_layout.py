"""Label layout: free spots near the anchors, never two boxes in one place, never nearer another touch, nothing outside the area."""
from __future__ import annotations

import math

import numpy as np
import pytest

import core
from core.present.label_layout import MARK_SIZE_PX, layout_labels
from core.present.scene import build_scene
from tests.support.synthetic_extra import dual_session


def overlap(a, b) -> bool:
    return a[0] < b[0] + b[2] and b[0] < a[0] + a[2] and a[1] < b[1] + b[3] and b[1] < a[1] + a[3]


def test_a_lone_label_goes_right_above_its_anchor():
    (box,) = layout_labels(np.array([[100.0, 100.0]]), np.array([[40.0, 12.0]]), gap=3.0)
    assert box == (103.0, 85.0, 40.0, 12.0)


def test_labels_on_one_spot_spread_out_and_the_rest_are_hidden():
    anchors = np.tile([[200.0, 200.0]], (40, 1))  # e.g. "B4", "B1", "B2", ... on top of each other
    sizes = np.tile([[30.0, 12.0]], (40, 1))
    boxes = layout_labels(anchors, sizes, area=(0.0, 0.0, 400.0, 400.0))
    placed = [b for b in boxes if b is not None]
    assert 8 <= len(placed) < 40  # the spots around one anchor run out
    for i in range(len(placed)):
        for j in range(i):
            assert not overlap(placed[i], placed[j])


def test_frames_are_placed_before_touches_and_boxes_stay_inside():
    anchors = np.array([[10.0, 10.0], [10.0, 10.0], [395.0, 200.0], [-5.0, 50.0]])
    sizes = np.array([[30.0, 12.0], [30.0, 12.0], [60.0, 12.0], [20.0, 12.0]])
    boxes = layout_labels(anchors, sizes, ["point", "frame", "axis", "frame"], area=(0.0, 0.0, 400.0, 300.0))
    assert boxes[1] == (13.0, 13.0, 30.0, 12.0)  # the frame got the first free spot (above is outside)
    assert boxes[0] is not None and not overlap(boxes[0], boxes[1])
    x, y, w, h = boxes[2]
    assert x + w <= 400.0 and x < 395.0  # near the right edge: put on the left, not cut
    assert boxes[3] is None  # anchor outside the area


def test_a_crowded_projection_at_1280x800_keeps_every_frame_label_and_overlaps_nothing():
    # one of the 3-D dock's 2-D projections at 1280x800 (the dock is 300 px wide): ~147 x 290 px;
    # a four-robot cell's frames and 60 touches bunched around them, labels 7 px per character, 14 px high
    area = (0.0, 0.0, 147.0, 290.0)
    rng = np.random.default_rng(1280)
    frames = np.array([[40.0, 150.0], [110.0, 140.0], [75.0, 60.0], [75.0, 230.0]])
    touches = frames[rng.integers(0, 4, 60)] + rng.normal(0.0, 12.0, (60, 2))
    anchors = np.vstack([touches, frames])
    sizes = np.array([[7.0 * 3 + 4, 14.0]] * 60 + [[7.0 * 9 + 4, 14.0]] * 4)  # "P12", "A (world)"
    kinds = ["point"] * 60 + ["frame"] * 4
    boxes = layout_labels(anchors, sizes, kinds, area=area)
    assert all(b is not None for b in boxes[60:])  # every frame is named
    assert sum(b is None for b in boxes[:60]) > 0  # 60 touches do not fit: some are hidden, none piled up
    placed = [b for b in boxes if b is not None]
    for b in placed:
        assert b[0] >= 0 and b[1] >= 0 and b[0] + b[2] <= 147.0 and b[1] + b[3] <= 290.0
    for i in range(len(placed)):
        for j in range(i):
            assert not overlap(placed[i], placed[j])


def centre_distance(box, p) -> float:
    x, y, w, h = box
    return float(np.hypot(x + w / 2 - p[0], y + h / 2 - p[1]))


def edge_distance(box, p) -> float:
    x, y, w, h = box
    return float(np.hypot(max(x - p[0], 0.0, p[0] - x - w), max(y - p[1], 0.0, p[1] - y - h)))


def test_a_label_never_sits_nearer_another_touch_than_its_own():
    # P2 and P3 32 px apart on one line (a projection at 1280x800): right above P2, its 25 px label's centre
    # would be 18.4 px from P2 and 19.3 px from P3 and read as P3's name; it goes to P2's left instead
    anchors = np.array([[240.0, 300.0], [272.0, 300.0]])
    sizes = np.array([[25.0, 14.0], [25.0, 14.0]])
    p2, p3 = layout_labels(anchors, sizes, ["point", "point"], area=(0.0, 0.0, 400.0, 400.0), gap=3.0, clearance=8.0)
    assert p3 == (275.0, 283.0, 25.0, 14.0)  # its first spot: nothing else near
    assert p2 == (240.0 - 3.0 - 25.0, 283.0, 25.0, 14.0)  # above-left: 3 px from P2, 35 px from P3
    assert centre_distance(p2, anchors[1]) - centre_distance(p2, anchors[0]) >= 8.0


def test_a_touch_at_the_edge_keeps_its_label_centred_right_above_it():
    # the red touch at a projection's right edge, a green one 32 px to its left: right above is cut, left
    # above reads as the green one's; centred above, slid inside the edge, its label is 3 px from it, 17.7 from the other
    anchors = np.array([[140.0, 300.0], [108.0, 300.0]])
    sizes = np.array([[21.6, 21.0], [21.6, 21.0]])
    red, _ = layout_labels(anchors, sizes, ["point", "point"], area=(0.0, 0.0, 147.0, 400.0), urgency=[24.0, 0.5])
    assert red == (147.0 - 21.6, 300.0 - 3.0 - 21.0, 21.6, 21.0)
    assert edge_distance(red, anchors[0]) == 3.0 and edge_distance(red, anchors[1]) > 5 * 3.0


def test_in_a_random_cloud_every_label_is_clearly_nearest_its_own_anchor():
    rng = np.random.default_rng(800)
    anchors = rng.uniform(20.0, 280.0, (30, 2))
    sizes = np.tile([[25.0, 14.0]], (30, 1))
    boxes = layout_labels(anchors, sizes, ["point"] * 30, area=(0.0, 0.0, 300.0, 300.0))
    assert sum(b is not None for b in boxes) >= 15
    for i, b in enumerate(boxes):
        if b is None:
            continue
        others = [a for k, a in enumerate(anchors) if k != i and np.hypot(*(a - anchors[i])) >= 8.0]
        by_centre = min(centre_distance(b, a) for a in others) >= centre_distance(b, anchors[i]) + 8.0
        edge = edge_distance(b, anchors[i])
        by_edge = min(edge_distance(b, a) for a in others) >= max(3 * edge, edge + 8.0)
        assert by_centre or by_edge


def test_where_only_one_label_fits_the_touch_with_the_larger_residual_keeps_its_name():
    anchors = np.array([[50.0, 50.0], [50.0, 50.0]])  # two touches on one spot, room for one label (right above)
    sizes = np.array([[25.0, 12.0], [25.0, 12.0]])
    area = (50.0, 35.0, 28.0, 15.5)
    assert layout_labels(anchors, sizes, ["point", "point"], area=area) == [(53.0, 35.0, 25.0, 12.0), None]  # by default the first
    first, red = layout_labels(anchors, sizes, ["point", "point"], area=area, urgency=[0.3, 24.0])
    assert first is None and red == (53.0, 35.0, 25.0, 12.0)


def test_a_touch_label_carries_its_residual_in_sigma():
    s = dual_session(np.random.default_rng(4), 0.3)
    s.pairs[0].touches[2].master = list(np.asarray(s.pairs[0].touches[2].master) + [1.5, 1.0, 5.5])
    r = core.solve(s)
    labels = {lab.text: lab.urgency for lab in build_scene(s, r).labels if lab.kind == "point"}
    res = r.pairs[0].residuals  # mm, per touch: a pair's compares two readings of 0.3 mm each
    sigma = math.sqrt(2.0) * 0.3
    assert labels["P3"] == pytest.approx(res[2] / sigma) and labels["P3"] > 4 * max(labels["P1"], labels["P2"], labels["P4"])


def test_a_targets_label_never_sits_over_a_touch_and_no_touch_label_over_the_target():
    """The target of a touch asked for ("touch here", placed first) 40 px left of P2 on one line: right above the
    target its 70 px label would cover P2 and read as P2's name, so it goes above-left; P2's own label keeps its
    first spot, right above P2."""
    anchors = np.array([[200.0, 300.0], [240.0, 300.0]])  # the target, P2
    sizes = np.array([[70.0, 14.0], [20.0, 14.0]])
    mark, p2 = layout_labels(anchors, sizes, ["mark", "point"], area=(0.0, 0.0, 400.0, 400.0), gap=3.0, clearance=8.0)
    d = 3.0 + MARK_SIZE_PX / 2  # a target's label starts beyond the target drawn about its anchor
    assert mark == (200.0 - d - 70.0, 300.0 - d - 14.0, 70.0, 14.0)  # above-left, clear of P2
    assert p2 == (243.0, 283.0, 20.0, 14.0)
    # a frame's label, read only against frames, keeps its first spot over the touch
    first, _ = layout_labels(anchors, sizes, ["frame", "point"], area=(0.0, 0.0, 400.0, 400.0), gap=3.0, clearance=8.0)
    assert first == (203.0, 283.0, 70.0, 14.0)
