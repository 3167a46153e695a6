"""The plan dialog's table contents: reading plans from table text, filling the comparison, and the rows a plan makes.

Pure helpers of :class:`~calib_gui.dialogs.plan.PlanDialog` over
:mod:`core.analysis.planning`: :func:`read_plans` and :func:`read_pair_plans`
turn the editable tables into plans plus one message per row that cannot be
read; :func:`fill_comparison` shows predictions side by side (the best of each
row in green); :func:`plan_touches` makes a chosen plan's touches.
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from PySide6.QtCore import Qt
from PySide6.QtGui import QBrush, QColor
from PySide6.QtWidgets import QDoubleSpinBox, QTableWidget, QTableWidgetItem, QWidget

from calib_gui.core_text import shown
from calib_gui.tr import tr
from core.analysis.planning import (
    AxisPlan,
    PairPlan,
    PositionerLayout,
    PositionerPlan,
    PositionerPrediction,
    blocks_of,
    pair_pattern,
    parse_angles,
    predict_blocks,
    predict_pair,
)
from core.errors import CalibrationError
from core.model.session import ANGLE_UNITS, Positioner, Touch

__all__ = ["BEST_BG", "editable", "fill_comparison", "fixed", "plan_touches", "read_pair_plans", "read_plans", "solved_layout", "spin"]

BEST_BG = QColor("#c8e6c9")


def spin(value: float, lo: float, hi: float, step: float, decimals: int, suffix: str, parent: QWidget) -> QDoubleSpinBox:
    """A spin box that reports a value only when editing ends (no recompute per keystroke)."""
    s = QDoubleSpinBox(parent)
    s.setRange(lo, hi)
    s.setDecimals(decimals)
    s.setSingleStep(step)
    s.setValue(value)
    s.setSuffix(suffix)
    s.setKeyboardTracking(False)
    return s


def editable(text: str) -> QTableWidgetItem:
    return QTableWidgetItem(text)


def fixed(text: str, bg: QColor | None = None, tip: str = "") -> QTableWidgetItem:
    """A read-only cell."""
    it = QTableWidgetItem(text)
    it.setFlags(Qt.ItemFlag.ItemIsEnabled | Qt.ItemFlag.ItemIsSelectable)
    if bg is not None:
        it.setBackground(QBrush(bg))
    if tip:
        it.setToolTip(tip)
    return it


def _text(table: QTableWidget, row: int, col: int) -> str:
    item = table.item(row, col)
    return item.text().strip() if item is not None else ""


def plan_name(table: QTableWidget, row: int) -> str:
    """The name in column 0 of ``row`` (``plan N`` when empty)."""
    return _text(table, row, 0) or f"plan {row + 1}"


def read_plans(table: QTableWidget, axis_names: Sequence[str], sigma: float) -> tuple[list[PositionerPlan], list[str]]:
    """The plans of a plan table (name, one angles column per axis, one radius column per axis) and one message per bad row."""
    out, errors = [], []
    n = len(axis_names)
    for r in range(table.rowCount()):
        name = plan_name(table, r)
        try:
            axes = []
            for k in range(n):
                text = _text(table, r, 1 + k)
                if not text:
                    raise CalibrationError(f"axis '{axis_names[k]}' has no joint values")
                rtext = _text(table, r, 1 + n + k)
                try:
                    radius = float(rtext) if rtext else None
                except ValueError:
                    raise CalibrationError(tr("axis '{0}' radius must be a number, got '{1}'").format(axis_names[k], rtext)) from None
                axes.append(AxisPlan(parse_angles(text), radius))
            out.append(PositionerPlan(name, tuple(axes), sigma))
        except CalibrationError as exc:
            errors.append(f"{name}: {shown(exc.message)}")
    return out, errors


def read_pair_plans(table: QTableWidget, sigma: float) -> tuple[list, list[str]]:
    """Predictions for the pair patterns of a (name, pattern, size) table and one message per bad row."""
    preds, errors = [], []
    for r in range(table.rowCount()):
        cells = [_text(table, r, c) for c in range(3)]
        try:
            size = float(cells[2] or 250)
            preds.append(predict_pair(PairPlan(cells[0] or f"pattern {r + 1}", pair_pattern(cells[1] or "paper", size=size), sigma)))
        except ValueError:
            errors.append(tr("{0}: size must be a number, got '{1}'").format(cells[0], cells[2]))
        except CalibrationError as exc:
            errors.append(f"{cells[0]}: {shown(exc.message)}")
    return preds, errors


def fill_comparison(table: QTableWidget, columns: list[tuple[str, list[tuple[str, float | None]]]],
                    lower_is_better_except: Sequence[str] = ("touches",)) -> None:
    """One column per prediction, one row per quantity; the lowest of each row in green (except the counts)."""
    labels: list[str] = []
    for _, rows in columns:
        for lab, _ in rows:
            if lab not in labels:
                labels.append(lab)
    table.clear()
    table.setRowCount(len(labels))
    table.setColumnCount(len(columns))
    table.setHorizontalHeaderLabels([name for name, _ in columns])
    table.setVerticalHeaderLabels([shown(lab) for lab in labels])
    for r, lab in enumerate(labels):
        vals = [dict(rows).get(lab) for _, rows in columns]
        finite = [v for v in vals if v is not None and math.isfinite(v)]
        best = min(finite) if finite and lab not in lower_is_better_except and len(finite) > 1 else None
        for c, v in enumerate(vals):
            text = "\u2014" if v is None else ("\u221e" if not math.isfinite(v) else
                                               f"{v:.0f}" if lab in ("touches", "points") else f"{v:.3f}")
            table.setItem(r, c, fixed(text, BEST_BG if best is not None and v == best else None))


def plan_touches(pos: Positioner, plan: PositionerPlan, angle_unit: str = "deg", alignment: str = "visual") -> list[list[Touch]]:
    """New touches, axis by axis, for ``plan`` on ``pos``: axis k's joint at each planned value, the others at 0.

    Labels continue the axis's own (``B5`` after ``B4``) or start at the axis
    name's initial (``T1``; the full name when two axes share an initial); the
    feature is the one the axis's touches already name (None for a new axis).

    Raises
    ------
    ValueError
        When the plan has a different number of axes than the positioner.
    """
    if len(plan.axes) != len(pos.axes):
        raise ValueError(f"the plan has {len(plan.axes)} axes, {pos.name} has {len(pos.axes)}")
    scale = ANGLE_UNITS["deg"] / ANGLE_UNITS[angle_unit]
    initials = [a.name[:1].upper() for a in pos.axes]
    out = []
    for k, (axis, ap) in enumerate(zip(pos.axes, plan.axes)):
        last = axis.touches[-1].label if axis.touches else ""
        stem, start = last.rstrip("0123456789"), last[len(last.rstrip("0123456789")):]
        if not start:
            stem, start = (initials[k] if initials.count(initials[k]) == 1 else axis.name), "0"
        feature = next((t.feature for t in axis.touches if t.feature), None)
        rows = []
        for i, angle in enumerate(ap.angles, start=1):
            joints: list[float | None] = [0.0] * len(pos.axes)
            joints[k] = float(f"{angle * scale:.12g}")
            rows.append(Touch(joints=joints, xyz=[None, None, None], alignment=alignment,
                              label=f"{stem}{int(start) + i}", feature=feature))
        out.append(rows)
    return out


def solved_layout(session: Any, results: Any, positioner: int | None = None
                  ) -> tuple[str, PositionerLayout, PositionerPrediction | None, float] | None:
    """What the plan dialog starts from for a solved positioner: (name, layout in mm, prediction of its touches, sigma in mm).

    ``positioner`` is the session index (default, or when it is not solved:
    the first solved one); None when no positioner is solved.  The current
    prediction is None when the session's touches cannot be predicted.
    """
    if results is None or not results.positioners:
        return None
    idx, fit = next(((i, f) for i, f in results.positioners if i == positioner), results.positioners[0])
    pos = session.positioners[idx]
    to_mm = session.units.length_to_mm
    lay = PositionerLayout.from_fit(fit).scaled(to_mm)
    used = [session.sigma(t.alignment) for a in pos.axes for t in a.touches if t.enabled]
    sig = (sum(used) / len(used) if used else 0.1) * to_mm
    blocks = blocks_of(pos, session)
    blocks = [[(tuple(q[k] for k in fit.axis_indices), f) for q, f in blocks[k]] for k in fit.axis_indices]
    try:
        current = predict_blocks(lay, blocks, sig, tr("current touches"), tr("the session's touches"))
    except CalibrationError:
        current = None
    return pos.name, lay, current, sig
