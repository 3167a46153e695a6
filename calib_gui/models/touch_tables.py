"""The point tables: one positioner axis's touches, one robot pair's common points, one track's fixed-point touches."""
from __future__ import annotations

import math
import re
from typing import Any

from PySide6.QtWidgets import QWidget

from calib_gui.tr import tr
from core.model.session import PairTouch, Touch, TrackTouch

from ..controller import SessionController
from ..session.document import ListRef
from .cells import (
    Column,
)
from .point_tables import PointTableModel


def _next_label(label: str, fallback: str) -> str:
    m = re.match(r"^(.*?)(\d+)$", label or "")
    if not m:
        return fallback
    n = m.group(2)
    return f"{m.group(1)}{int(n) + 1:0{len(n)}d}"


class TouchTableModel(PointTableModel):
    """Touches of one positioner axis: label, joints, X Y Z, alignment, enabled, residual."""

    def __init__(self, controller: SessionController, positioner: int, axis: int, parent: QWidget | None = None) -> None:
        super().__init__(controller, ListRef("axis", positioner, axis), parent)

    def _make_columns(self) -> list[Column]:
        s = self.ctl.session
        L, A = s.units.length, s.units.angle
        try:
            pos = s.positioners[self.ref.index]
        except IndexError:
            return []
        cols = [Column("label", tr("Label"), kind="text")]
        cols += [Column(f"joints.{k}", a.name, A) for k, a in enumerate(pos.axes)]
        cols += [Column(f"xyz.{i}", n, L) for i, n in enumerate("XYZ")]
        cols += [Column("alignment", tr("Alignment"), kind="alignment"), Column("enabled", tr("Enabled"), kind="enabled"),
                 Column("residual", tr("Residual"), L, kind="residual")]
        return cols

    def _fallback_label(self, n: int) -> str:
        try:
            name = self.ctl.session.positioners[self.ref.index].axes[self.ref.axis].name
        except IndexError:
            name = "T"
        return f"{(name[:1] or 'T').upper()}{n}"

    def new_touch(self, row: int) -> Touch:
        touches = self.touches
        if row > 0 and row - 1 < len(touches):
            return self.new_touch_after(touches[row - 1])
        n_axes = sum(1 for c in self.columns if c.key.startswith("joints."))
        joints: list[float | None] = [0.0] * n_axes
        if self.ref.axis < n_axes:
            joints[self.ref.axis] = None
        return Touch(joints=joints, xyz=[None, None, None], label=self._fallback_label(1))

    def new_touch_after(self, above: Touch) -> Touch:
        joints = list(above.joints)
        if self.ref.axis < len(joints):
            joints[self.ref.axis] = None
        alignment = "visual" if self.ctl.sensor_connected else above.alignment
        return Touch(joints=joints, xyz=[None, None, None], alignment=alignment,
                     label=_next_label(above.label, self._fallback_label(len(self.touches) + 1)), feature=above.feature)

    def loo_text(self, loo: dict[str, Any]) -> str:
        s = self.ctl.session
        axes = loo.get("axes") or {}
        name = max(axes, key=lambda a: axes[a]["origin_across"]) if axes else None
        if name:
            return tr("moves the {0} axis {1:.2f} {2} across and turns the axes up to {3:.3f} {4}").format(
                name, loo["shift"], s.units.length, loo["rotation"], s.units.angle)
        return tr("moves the axes {0:.2f} {1} across and turns the axes up to {2:.3f} {3}").format(
            loo["shift"], s.units.length, loo["rotation"], s.units.angle)

    def residual(self, row: int) -> float | None:
        res = self.ctl.results
        if res is None:
            return None
        for idx, fit in res.positioners:
            axis_fit = fit.axis_fit(self.ref.axis) if idx == self.ref.index else None
            if axis_fit is not None:
                return axis_fit.residuals[row] if row < len(axis_fit.residuals) else None
        return None


class PairTableModel(PointTableModel):
    """Touches of one robot pair: label, master X Y Z, slave X Y Z, alignment, enabled, residual."""

    def __init__(self, controller: SessionController, pair: int, parent: QWidget | None = None) -> None:
        super().__init__(controller, ListRef("pair", pair), parent)

    def _make_columns(self) -> list[Column]:
        s = self.ctl.session
        L = s.units.length
        try:
            pair = s.pairs[self.ref.index]
        except IndexError:
            return []
        cols = [Column("label", tr("Label"), kind="text")]
        cols += [Column(f"master.{i}", f"{pair.master} {n}", L) for i, n in enumerate("XYZ")]
        cols += [Column(f"slave.{i}", f"{pair.slave} {n}", L) for i, n in enumerate("XYZ")]
        if self.slave_on_track():
            cols.append(Column("track", tr("{0} track").format(pair.slave), L))
        cols += [Column("alignment", tr("Alignment"), kind="alignment"), Column("enabled", tr("Enabled"), kind="enabled"),
                 Column("residual", tr("Residual"), L, kind="residual")]
        return cols

    def slave_on_track(self) -> bool:
        """Whether the slave rides a track (:meth:`~core.model.session.Session.slave_rides_track`): the table
        then has the slave's track value column."""
        s = self.ctl.session
        return 0 <= self.ref.index < len(s.pairs) and s.slave_rides_track(s.pairs[self.ref.index])

    def touch_sigma(self, touch: Any) -> float:
        return math.sqrt(2.0) * self.ctl.session.sigma(touch.alignment)  # read on both pendants

    def new_touch(self, row: int) -> PairTouch:
        touches = self.touches
        if row > 0 and row - 1 < len(touches):
            return self.new_touch_after(touches[row - 1])
        return PairTouch(master=[None, None, None], slave=[None, None, None], label=tr("P1"))

    def new_touch_after(self, above: PairTouch) -> PairTouch:
        alignment = "visual" if self.ctl.sensor_connected else above.alignment
        # the track stays where it was until it is moved: the row above's track value
        return PairTouch(master=[None, None, None], slave=[None, None, None], alignment=alignment,
                         label=_next_label(above.label, f"P{len(self.touches) + 1}"), track=above.track)

    def loo_text(self, loo: dict[str, Any]) -> str:
        s = self.ctl.session
        try:
            slave = s.pairs[self.ref.index].slave
        except IndexError:
            slave = tr("the slave")
        return tr("moves {0}'s base {1:.2f} {2} (at the touch centroid) and turns it {3:.3f} {4}").format(
            slave, loo["shift"], s.units.length, loo["rotation"], s.units.angle)

    def residual(self, row: int) -> float | None:
        res = self.ctl.results
        if res is None:
            return None
        for fit in res.pairs:
            if fit.index == self.ref.index:
                return fit.residuals[row] if row < len(fit.residuals) else None
        return None


class TrackTableModel(PointTableModel):
    """Fixed-point touches of one robot's track (``tracks[k]``): label, track value, X Y Z, alignment, enabled, residual.

    The robot touches one fixed point at several track values; the residual is
    each touch's distance from the point as the session's track fit predicts it
    (:attr:`core.calibration.track.TrackFit.residuals`: the pair fit that uses the
    track when there is one, else the track's own fit).
    """

    def __init__(self, controller: SessionController, track: int, parent: QWidget | None = None) -> None:
        super().__init__(controller, ListRef("track", track), parent)

    def robot(self) -> str | None:
        """The robot on this track (None when the session has no such track any more)."""
        tracks = self.ctl.session.tracks
        return tracks[self.ref.index].robot if 0 <= self.ref.index < len(tracks) else None

    def _make_columns(self) -> list[Column]:
        if self.robot() is None:
            return []
        L = self.ctl.session.units.length
        cols = [Column("label", tr("Label"), kind="text"), Column("track", tr("Track"), L)]
        cols += [Column(f"xyz.{i}", n, L) for i, n in enumerate("XYZ")]
        cols += [Column("alignment", tr("Alignment"), kind="alignment"), Column("enabled", tr("Enabled"), kind="enabled"),
                 Column("residual", tr("Residual"), L, kind="residual")]
        return cols

    def new_touch(self, row: int) -> TrackTouch:
        touches = self.touches
        if row > 0 and row - 1 < len(touches):
            return self.new_touch_after(touches[row - 1])
        return TrackTouch(track=None, xyz=[None, None, None], label="T1")

    def new_touch_after(self, above: TrackTouch) -> TrackTouch:
        # the track moves between these touches: its value is typed for each row (none is taken from above)
        alignment = "visual" if self.ctl.sensor_connected else above.alignment
        return TrackTouch(track=None, xyz=[None, None, None], alignment=alignment,
                          label=_next_label(above.label, f"T{len(self.touches) + 1}"))

    def loo_text(self, loo: dict[str, Any]) -> str:
        """What leaving a touch out changes: the base at the far end of the track, the travel's direction
        (a track fitted from its own touches is diagnosed; one fitted with a pair is judged with the pair)."""
        s = self.ctl.session
        return tr("moves the base at the track's far end {0:.2f} {1} and turns the travel {2:.4f} {3}").format(
            loo["shift"], s.units.length, loo["direction"], s.units.angle)

    def residual(self, row: int) -> float | None:
        res = self.ctl.results
        robot = self.robot()
        fit = res.track(robot) if res is not None and robot is not None else None
        if fit is None:
            return None
        return fit.residuals[row] if row < len(fit.residuals) else None


__all__ = ["PairTableModel", "TouchTableModel", "TrackTableModel"]
