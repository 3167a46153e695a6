"""Recording touches from the robot controller: the selected row filled from a reading, as one undo step.

:class:`RobotRecording` is a mixin for the controller (like
:class:`~calib_gui.session.structure.StructureEdits`).  It needs the document,
``statusMessage(str)``, ``selectTouchRequested(str)`` (the window selects that
touch in its table) and ``recordTargetChanged(str)`` signals, the command
builders of the controller, the current row and alignment panel of
:class:`~calib_gui.session.alignment.LaserAlignment`, and a robot panel
(:meth:`attach_robot`) with ``read_now()``, ``axes_map()``, ``track_axis()``, ``connected`` and ``auto_record``.

A record writes, through the document's public primitives (one
:class:`~calib_gui.session.undo.MacroCommand`): ``xyz`` (converted from the
controller's mm to the session unit), the positioner's joints from the mapped
external axes (deg to the session unit), a track touch's (or a tracked slave's)
track value from the track's external axis when one is named (mm to the session
unit), ``alignment``/``aligned_at`` (laser only when the laser reports ALIGNED
now) and ``source``: the fields read (:mod:`core.model.provenance`; ``controller`` when every value was read:
the joints only when every positioner axis is mapped, a track value only when the track's axis is named).  A value
typed over a read one makes its field typed again (:meth:`RobotRecording.typed_rule`, applied to every edit).  Then the
target moves on: the next row; after the last row of an axis, the first empty
row of a later axis of the same positioner, else a new row at the end.  On a
pair, the master side first, then the slave side of the same row (the same point,
read on the other robot's controller).
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from PySide6.QtCore import QTimer

from calib_gui.core_text import error_text
from calib_gui.tr import tr
from core.model.provenance import field_of, source_after
from core.model.session import PairTouch, Touch, TrackTouch
from core.robot import RobotError, record_touch

from .document import ListRef, describe_where

if TYPE_CHECKING:  # pragma: no cover
    from PySide6.QtCore import SignalInstance
    from PySide6.QtGui import QUndoCommand

    from .document import SessionDocument

__all__ = ["AUTO_DWELL_MS", "AUTO_MIN_MOVE_MM", "RobotRecording"]

#: Auto-record waits this long after ALIGNED and records only if the laser still says ALIGNED (a jog
#: that only crosses the beam records nothing).
AUTO_DWELL_MS = 250
#: ... and only if the TCP moved this far (mm) since the last auto-recorded touch (one record per touch).
AUTO_MIN_MOVE_MM = 1.0


class RobotRecording:
    """Record touches from an attached robot panel into the current row (F9, or on ALIGNED)."""

    document: SessionDocument
    statusMessage: SignalInstance
    selectTouchRequested: SignalInstance
    recordTargetChanged: SignalInstance
    _robot_panel: Any = None
    # provided by LaserAlignment
    current_touch: tuple[ListRef, int, str] | None
    alignment_panel: Any
    set_current_touch: Any
    _auto_timer: QTimer | None = None
    _last_auto_xyz: Any = None

    def attach_robot(self, panel: Any) -> None:
        """Wire a robot panel (signal ``recordRequested()``; ``read_now``, ``axes_map``, ``connected``, ``auto_record``)."""
        self._robot_panel = panel
        panel.recordRequested.connect(self.record_from_robot)
        self.emit_record_target()

    @property
    def robot_panel(self) -> Any:
        return self._robot_panel

    @property
    def auto_recording(self) -> bool:
        """Whether an ALIGNED records the touch from the robot (auto-record on, robot connected)."""
        p = self._robot_panel
        return p is not None and bool(p.auto_record) and bool(p.connected)

    def arm_auto_record(self) -> None:
        """The laser said ALIGNED with auto-record on: record after :data:`AUTO_DWELL_MS` if it still does."""
        if self._auto_timer is None:
            self._auto_timer = QTimer(self)  # type: ignore[arg-type]  # the controller is a QObject
            self._auto_timer.setSingleShot(True)
            self._auto_timer.timeout.connect(self._auto_fire)
        self._auto_timer.start(AUTO_DWELL_MS)

    @property
    def auto_record_armed(self) -> bool:
        return self._auto_timer is not None and self._auto_timer.isActive()

    def _auto_fire(self) -> None:
        if self.auto_recording and self.alignment_panel is not None and self.alignment_panel.is_aligned():
            self.record_from_robot(auto=True)

    # ------------------------------------------------------------ target
    def record_target(self) -> tuple[ListRef, int, str] | None:
        """Where the next record goes: ``(list, row, field)``; ``row`` may be one past the end (a new row)."""
        current = self.current_touch
        if current is None:
            return None
        ref, row, field = current
        rows = ref.resolve(self.document.session)
        return current if rows is not None and 0 <= row <= len(rows) else None

    def describe_target(self) -> str:
        """The next record's row in the operator's words (``HBS150 / tilt / B2``), "" for none."""
        target = self.record_target()
        if target is None:
            return ""
        ref, row, field = target
        session = self.document.session
        rows = self.document.touches(ref)
        text = describe_where(session, ref.touch_where(row)) if row < len(rows) else \
            tr("{0} / new row {1}").format(describe_where(session, ref.where), row + 1)
        if ref.kind == "pair":
            text += tr(" (slave)") if field.startswith("slave") else tr(" (master)")
        return text

    def emit_record_target(self) -> None:
        self.recordTargetChanged.emit(self.describe_target())

    # ------------------------------------------------------------ record
    def record_from_robot(self, auto: bool = False) -> bool:
        """Fill the target row from a fresh controller reading (one undo step) and move on; False when nothing was recorded.

        ``auto``: an auto-record, skipped while the TCP is still at the last auto-recorded touch.
        """
        panel = self._robot_panel
        target = self.record_target()
        if panel is None or panel.connection is None:
            self.statusMessage.emit(tr("Record touch: no robot connected (Robot dock: choose a driver, Connect)"))
            return False
        if target is None:
            self.statusMessage.emit(tr("Record touch: select the touch row to record into first"))
            return False
        ref, row, field = target
        session = self.document.session
        aligned = self.alignment_panel is not None and bool(self.alignment_panel.is_aligned())
        track = self._records_track(ref, field)
        if ref.kind == "axis":
            axes = panel.axes_map()[:len(session.positioners[ref.index].axes)]
        else:  # a track value read with the TCP when the track's axis is named, else typed
            track_axis = panel.track_axis() if track else ""
            axes = [track_axis] if track_axis else []
        try:
            reading = panel.read_now()
            fields = record_touch(reading, axes,
                                  alignment="laser" if aligned else "visual",
                                  aligned_at=self.alignment_panel.last_aligned_at if aligned else None)
        except RobotError as exc:
            self.statusMessage.emit(tr("Record touch: {0}").format(error_text(exc)))
            return False
        if auto and self._last_auto_xyz is not None and \
                np.linalg.norm(np.asarray(fields["xyz"]) - self._last_auto_xyz) < AUTO_MIN_MOVE_MM:
            return False  # still the touch recorded last: wait for the next one
        self._last_auto_xyz = np.asarray(fields["xyz"]) if auto else None
        changes = self._record_changes(ref, row, field, fields, aligned, track)
        rows = self.document.touches(ref)
        parts: list[QUndoCommand] = []
        if row == len(rows):
            parts.append(self.insert_touches_command(ref, row, [self._blank(ref)], "new row"))
        label = rows[row].label if row < len(rows) and rows[row].label else tr("row {0}").format(row + 1)
        parts.append(self.set_fields_command(ref, [(row, f, v) for f, v in changes], "record"))
        self.compound(tr("Record {0} from the controller").format(label), parts)
        if ref.kind == "axis":
            joints = tr(", joints {0}").format(", ".join(axes)) if axes else \
                tr(" (no external axes mapped: type the joint values)")
        elif track:
            joints = tr(", track {0}").format(axes[0]) if axes else tr(" (no track axis named: type the track value)")
        else:
            joints = ""
        self.statusMessage.emit(tr("Recorded {0} from {1}").format(label, reading.url) + joints
                                + (tr(" - laser aligned") if aligned else ""))
        self._advance(ref, row, field)
        return True

    def _records_track(self, ref: ListRef, field: str) -> bool:
        """Whether a Record into ``field`` of ``ref`` takes a track value: a track's touch, or the slave side of a pair
        whose slave rides a track."""
        if ref.kind == "track":
            return True
        session = self.document.session
        return ref.kind == "pair" and field.startswith("slave") and session.slave_rides_track(session.pairs[ref.index])

    def _record_changes(self, ref: ListRef, row: int, field: str, fields: dict[str, Any], aligned: bool,
                        track: bool) -> list[tuple[str, Any]]:
        session = self.document.session
        units = session.units
        side = "xyz" if ref.kind in ("axis", "track") else ("slave" if field.startswith("slave") else "master")
        changes: list[tuple[str, Any]] = [(f"{side}.{i}", float(v) / units.length_to_mm) for i, v in enumerate(fields["xyz"])]
        read = {side}
        if ref.kind == "axis":
            per_deg = math.pi / 180.0 / units.angle_to_rad  # exactly 1.0 for a session in deg
            changes += [(f"joints.{j}", float(v) * per_deg) for j, v in enumerate(fields["joints"])]
            if len(fields["joints"]) >= len(session.positioners[ref.index].axes):  # every joint mapped: none typed
                read.add("joints")
        elif track and fields["joints"]:  # the track value, mm as the controller reports it
            changes.append(("track", float(fields["joints"][0]) / units.length_to_mm))
            read.add("track")
        changes += [("alignment", fields["alignment"]), ("aligned_at", fields["aligned_at"] if aligned else None)]
        rows = self.document.touches(ref)
        touch = rows[row] if row < len(rows) else self._blank(ref)
        changes.append(("source", source_after(touch, read=read)))
        return changes

    def typed_rule(self, ref: ListRef, changes: Sequence[tuple[int, str, Any]]) -> list[tuple[int, str, Any]]:
        """A value typed over one read from the controller makes its field typed again: the extra ``source`` changes
        that say so (none for a record, which sets ``source`` itself; see :mod:`core.model.provenance`)."""
        touches = self.document.touches(ref)
        typed: dict[int, set[str]] = {}
        for r, name, _ in changes:
            if field_of(name):
                typed.setdefault(r, set()).add(field_of(name))
        explicit = {r for r, name, _ in changes if name == "source"}
        extra = []
        for r in sorted(set(typed) - explicit):
            if r < len(touches) and touches[r].source is not None:
                after = source_after(touches[r], typed=typed[r])
                if after != touches[r].source:
                    extra.append((r, "source", after))
        return extra

    def _blank(self, ref: ListRef) -> Touch | PairTouch | TrackTouch:
        if ref.kind == "axis":
            n = len(self.document.session.positioners[ref.index].axes)
            return Touch([None] * n, [None, None, None])
        if ref.kind == "track":
            return TrackTouch(None, [None, None, None])
        return PairTouch([None, None, None], [None, None, None])

    def _advance(self, ref: ListRef, row: int, field: str) -> None:
        rows = self.document.touches(ref)
        if ref.kind == "pair":
            if not field.startswith("slave"):  # the same point on the other robot next
                self._move_to(ref, row, "slave.0")
            else:
                self._move_to(ref, row + 1, "master.0")
            return
        if row + 1 < len(rows) or ref.kind == "track":  # a track's next touch: its next row (a new one after the last)
            self._move_to(ref, row + 1, field)
            return
        axes = self.document.session.positioners[ref.index].axes
        for k in range(ref.axis + 1, len(axes)):
            for r, t in enumerate(axes[k].touches):
                if all(v is None for v in t.xyz):
                    self._move_to(ListRef("axis", ref.index, k), r, field)
                    return
        self._move_to(ref, len(rows), field)

    def _move_to(self, ref: ListRef, row: int, field: str) -> None:
        if row < len(self.document.touches(ref)):
            self.selectTouchRequested.emit(ref.touch_where(row))  # the window selects it (and reports it current)
        self.set_current_touch(ref, row, field)
