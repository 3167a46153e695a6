"""Plan specs as typed on the command line or in the plan dialog, and the side-by-side comparison table."""
from __future__ import annotations

import math
import re
from collections.abc import Iterable, Sequence

import numpy as np

from core.errors import CalibrationError
from core.note import Note

from .pairs import PairPrediction
from .positioner import AxisPlan, PositionerPlan, PositionerPrediction
from .tracks import TrackPrediction

_RANGE = re.compile(r"^\s*(-?[\d.]+)\s*\.\.\s*(-?[\d.]+)\s*:\s*(\d+)\s*$")


def parse_angles(text: str) -> tuple[float, ...]:
    """Joint values from ``"-30,0,30,60"`` or a range ``"-30..60:4"`` (4 values from -30 to 60).

    Raises
    ------
    CalibrationError
        On anything that is not a list of numbers or a range.
    """
    m = _RANGE.match(text)
    try:
        if m:
            a, b, n = float(m.group(1)), float(m.group(2)), int(m.group(3))
            if n < 1:
                raise ValueError
            return tuple(float(v) for v in (np.linspace(a, b, n) if n > 1 else [a]))
        values = tuple(float(v) for v in text.replace(" ", "").split(",") if v != "")
    except ValueError:
        raise CalibrationError(Note("angles: expected numbers like -30,0,30,60 or a range like -30..60:4, got '{0}'", text)) from None
    if not values or not all(math.isfinite(v) for v in values):
        raise CalibrationError(Note("angles: expected numbers like -30,0,30,60 or a range like -30..60:4, got '{0}'", text))
    return values


def parse_plan(spec: str, n_axes: int, sigma: float, radii: Sequence[float | None] = (), name: str | None = None) -> PositionerPlan:
    """A plan from ``"NAME=ANGLES/ANGLES"`` (one angle list per axis, ``/`` between axes).

    Each angle list may end with ``@R`` (feature radius, mm) and ``xN`` (N
    features per angle), e.g. ``"wide=-60..90:6@200/0..300:6x2"``.
    """
    label, _, body = spec.rpartition("=") if "=" in spec else ("", "", spec)
    parts = [p for p in body.split("/")]
    if len(parts) != n_axes:
        raise CalibrationError(Note("plan '{0}': expected {1} angle lists separated by '/', got {2}", spec, n_axes, len(parts)))
    axes = []
    for k, part in enumerate(parts):
        feats = 1
        radius = radii[k] if k < len(radii) else None
        m = re.search(r"x(\d+)\s*$", part)
        if m:
            feats, part = int(m.group(1)), part[: m.start()]
        if "@" in part:
            part, _, rtext = part.partition("@")
            try:
                radius = float(rtext)
            except ValueError:
                raise CalibrationError(Note("plan '{0}': radius after '@' must be a number, got '{1}'", spec, rtext)) from None
        axes.append(AxisPlan(parse_angles(part), radius, feats))
    return PositionerPlan(name or label.strip() or body, tuple(axes), sigma)


def format_table(columns: Sequence[tuple[str, Sequence[tuple[str, float | None]]]], digits: int = 3) -> str:
    """Side-by-side text table: ``columns`` is ``[(heading, [(row label, value), ...]), ...]``."""
    labels: list[str] = []
    for _, rows in columns:
        for lab, _ in rows:
            if lab not in labels:
                labels.append(lab)
    cells = [[("-" if (v := dict(rows).get(lab)) is None else (f"{v:.0f}" if lab in ("touches", "points") else
              ("inf" if not math.isfinite(v) else f"{v:.{digits}f}"))) for lab in labels] for _, rows in columns]
    w0 = max(len(x) for x in labels + ["1-sigma"])
    widths = [max(len(h), *(len(c) for c in col)) for (h, _), col in zip(columns, cells)]
    out = ["  ".join([f"{'1-sigma':<{w0}}"] + [f"{h:>{w}}" for (h, _), w in zip(columns, widths)])]
    out.append("  ".join(["-" * w0] + ["-" * w for w in widths]))
    for i, lab in enumerate(labels):
        out.append("  ".join([f"{lab:<{w0}}"] + [f"{col[i]:>{w}}" for col, w in zip(cells, widths)]))
    return "\n".join(out)


def compare(predictions: Iterable[PositionerPrediction | PairPrediction | TrackPrediction], digits: int = 3) -> str:
    """Plans side by side (one column each)."""
    preds = list(predictions)
    return format_table([(p.name, p.rows()) for p in preds], digits)
