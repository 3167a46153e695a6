"""The 2-D projections' tick labels never touch, in the narrow 3-D dock of a 1280x800 window and at 1920x1080."""
from __future__ import annotations

import math

import numpy as np
import pytest
from PySide6.QtGui import QImage, QPainter
from PySide6.QtWidgets import QApplication

from calib_gui.views.projections import PROJECTIONS
from calib_gui.views.ticks import LABEL_GAP, SpacedAxis

from ..conftest import sample


def drawn_labels(axis) -> list[tuple[float, float, str]]:
    """``(start, end, text)`` along the axis of every tick label pyqtgraph would draw, measured with its font."""
    image = QImage(10, 10, QImage.Format.Format_ARGB32)
    p = QPainter(image)
    p.setFont(axis.font())
    try:
        _, _, texts = axis.generateDrawSpecs(p)
    finally:
        p.end()
    horizontal = axis.orientation in ("bottom", "top")
    return sorted((r.left(), r.right(), s) if horizontal else (r.top(), r.bottom(), s) for r, _, s in texts)


@pytest.mark.parametrize("size", [(1280, 800), (1920, 1080)])
def test_projection_tick_labels_do_not_overlap(main_window, size):
    w = main_window(sample("cell3_loop.yaml"))
    w.resize(*size)
    for _ in range(5):
        QApplication.processEvents()
    w.flush()
    for _ in range(5):
        QApplication.processEvents()
    proj = w.view3d._projections
    assert proj is not None, "offscreen: the 2-D fallback is shown"
    for name, _, _, _ in PROJECTIONS:
        pi = proj.plots[name].getPlotItem()
        for side in ("bottom", "left"):
            axis = pi.getAxis(side)
            assert isinstance(axis, SpacedAxis)
            labels = drawn_labels(axis)
            assert labels, (name, side)  # the axis still says where it is
            for (_, end, a), (start, _, b) in zip(labels, labels[1:]):
                assert start - end >= LABEL_GAP / 2, f"{name} {side} at {size}: {a!r} and {b!r} touch"


def test_spacing_grows_with_the_label_width(qapp):
    axis = SpacedAxis("bottom")
    # 0..3000 on 130 px: "500" and "1000" need ~(22 + 30) / 2 + 8 = 34 px between centres:
    # 500 (22 px apart) is too tight, 1000 (43 px) fits; on 1300 px, 100 (43 px) fits and 50 (22 px) does not
    wide = axis.label_extents(["1000"])[0]
    assert 20 < wide < 40  # the font this reasoning assumes
    assert axis.tickSpacing(0.0, 3000.0, 130.0)[0][0] == 1000.0
    assert axis.tickSpacing(0.0, 3000.0, 1300.0)[0][0] == 100.0


def _smallest_spacing_by_brute_force(axis: SpacedAxis, lo: float, hi: float, size: float) -> float:
    """Every 1-2-5 spacing from a thousandth of the span up, each label measured: the first that fits."""
    span, scale = hi - lo, axis.autoSIPrefixScale * axis.scale
    exponent = math.floor(math.log10(span)) - 3
    while True:
        for step in (1.0, 2.0, 5.0):
            spacing = step * 10.0 ** exponent
            values = np.arange(math.ceil(lo / spacing), math.floor(hi / spacing) + 1) * spacing
            sizes = axis.label_extents(axis.tickStrings(list(values), scale, spacing))
            at = (values - lo) / span * size
            shown = [w for x, w in zip(at, sizes) if w / 2 <= x <= size - w / 2]
            need = max((0.5 * (a + b) for a, b in zip(shown, shown[1:])), default=0.0) + LABEL_GAP
            if spacing / span * size >= need or spacing >= span:
                return spacing
        exponent += 1


@pytest.mark.parametrize("orientation", ["bottom", "left"])
def test_the_spacing_is_the_smallest_that_fits_without_measuring_every_label(qtbot, orientation):
    axis = SpacedAxis(orientation)
    rng = np.random.default_rng(7)
    for _ in range(150):
        lo, span = rng.uniform(-3000, 3000), 10 ** rng.uniform(-2, 4)
        size = float(rng.choice([3, 20, 80, 130, 300, 600, 1500]))
        assert axis.tickSpacing(lo, lo + span, size)[0][0] == pytest.approx(
            _smallest_spacing_by_brute_force(axis, lo, lo + span, size)), (lo, span, size)
