"""An axis whose tick labels never touch: the tick spacing is chosen from the axis' length in pixels.

pyqtgraph's :class:`~pyqtgraph.AxisItem` picks its spacing from the axis length
alone, not from the labels' widths: in a narrow plot (the 3-D dock's 2-D
projections at 1280x800, ~130 px per axis) the labels of a bottom axis ran
together ("10001100").  :class:`SpacedAxis` takes the smallest 1-2-5 spacing whose
labels, as measured with the axis' font, leave a gap of :data:`LABEL_GAP` pixels.
"""
from __future__ import annotations

import math

import numpy as np
import pyqtgraph as pg
from PySide6.QtGui import QFontMetricsF

__all__ = ["LABEL_GAP", "SpacedAxis"]

#: Smallest empty space between two tick labels [px].
LABEL_GAP = 8.0
_STEPS = (1.0, 2.0, 5.0)


class SpacedAxis(pg.AxisItem):
    """An axis with labelled major ticks only, spaced so that neighbouring labels keep :data:`LABEL_GAP` apart."""

    def __init__(self, orientation: str, **kwargs) -> None:
        super().__init__(orientation, **kwargs)
        self.setStyle(maxTextLevel=0)  # minor ticks (grid lines) carry no text

    def label_extents(self, strings: list[str]) -> list[float]:
        """The size of each of ``strings`` along the axis [px] (width on a horizontal axis, height on a vertical one)."""
        fm = QFontMetricsF(self.style["tickFont"] or self.font())
        if self.orientation in ("bottom", "top"):
            return [fm.horizontalAdvance(s) for s in strings]
        return [fm.height()] * len(strings)

    def tickSpacing(self, minVal: float, maxVal: float, size: float):  # noqa: N802 - pyqtgraph name
        """``[(major, 0), (minor, 0)]``: the smallest 1-2-5 major spacing whose labels do not touch at ``size`` px."""
        span = abs(maxVal - minVal)
        if span == 0 or size <= 0 or not math.isfinite(span):
            return super().tickSpacing(minVal, maxVal, size)
        lo = min(minVal, maxVal)
        scale = self.autoSIPrefixScale * self.scale
        exponent = math.floor(math.log10(span)) - 3
        spacing = span
        while True:
            for step in _STEPS:
                spacing = step * 10.0 ** exponent
                px = spacing / span * size
                values = np.arange(math.ceil(lo / spacing), math.floor((lo + span) / spacing) + 1) * spacing
                at = (values - lo) / span * size
                if spacing < span and self._too_close(values, at, size, px, scale, spacing):
                    continue  # without measuring every label (thousands at the finest spacings: ~25 ms per paint)
                sizes = self.label_extents(self.tickStrings(list(values), scale, spacing))
                # pyqtgraph drops a label that sticks out of the axis (with a grid, the plot is as long): the others
                shown = [w for x, w in zip(at, sizes) if w / 2 <= x <= size - w / 2]
                # neighbours centred ``px`` apart: each needs half its own size, plus the gap
                need = max((0.5 * (a + b) for a, b in zip(shown, shown[1:])), default=0.0) + LABEL_GAP
                if px >= need or spacing >= span:
                    minor = spacing / (2.0 if step == 5.0 else 5.0 if step == 1.0 else 4.0)
                    return [(spacing, 0.0), (minor, 0.0)]
            exponent += 1

    def _too_close(self, values: np.ndarray, at: np.ndarray, size: float, px: float, scale: float, spacing: float) -> bool:
        """Whether two neighbouring labels in the middle of the axis, both shown, already need more than ``px``."""
        k = len(values) // 2
        if px < LABEL_GAP:
            return True
        if k < 1:
            return False
        a, b = self.label_extents(self.tickStrings([float(values[k - 1]), float(values[k])], scale, spacing))
        inside = a / 2 <= at[k - 1] <= size - a / 2 and b / 2 <= at[k] <= size - b / 2
        return inside and px < 0.5 * (a + b) + LABEL_GAP
