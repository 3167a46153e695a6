"""The laser sensor's side of editing: the touch row the operator is on, and what an ALIGNED does to it.

:class:`LaserAlignment` is a mixin for the controller (like
:class:`~calib_gui.session.structure.StructureEdits`).  It needs the document,
a ``statusMessage(str)`` and a ``recordTargetChanged(str)`` signal, ``set_fields``
(one undo step) and, from :class:`~calib_gui.session.recording.RobotRecording`,
``auto_recording``, ``arm_auto_record``, ``robot_panel``, ``describe_target``
and ``emit_record_target``.

Two rules live here: a touch typed while a sensor is connected and never
laser-confirmed is ``visual`` (:meth:`LaserAlignment.visual_rule`), and an
ALIGNED from the sensor marks the current row ``laser`` unless the robot
records the touch (:meth:`LaserAlignment.on_aligned`).
"""
from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from PySide6.QtCore import Slot

from calib_gui.tr import tr

from .document import ListRef

if TYPE_CHECKING:  # pragma: no cover
    from PySide6.QtCore import SignalInstance

    from .document import SessionDocument

__all__ = ["SENSOR_CONNECTED", "LaserAlignment"]

# Sensor states in which a sensor counts as connected (typed touches become "visual").
SENSOR_CONNECTED = ("ready", "stale")


class LaserAlignment:
    """The current touch row, the attached alignment panel and the sensor state."""

    document: SessionDocument
    statusMessage: SignalInstance
    _current: tuple[ListRef, int, str] | None = None
    _sensor_state = "disconnected"
    _alignment_panel: Any = None

    # provided by RobotRecording and the controller
    auto_recording: bool
    robot_panel: Any
    arm_auto_record: Any
    describe_target: Any
    emit_record_target: Any
    set_fields: Any

    def set_current_touch(self, ref: ListRef | None, row: int = -1, field: str = "") -> None:
        """The touch row the operator is on (target of a laser confirmation and of Record touch).

        ``row`` may be one past the last row: a record then adds a row.
        """
        self._current = (ref, row, field) if ref is not None and row >= 0 else None
        self.emit_record_target()

    def forget_current_touch(self) -> None:
        """No row is current any more (a new session, a structural change)."""
        self.set_current_touch(None)

    @property
    def current_touch(self) -> tuple[ListRef, int, str] | None:
        return self._current

    @property
    def sensor_connected(self) -> bool:
        return self._sensor_state in SENSOR_CONNECTED

    @property
    def alignment_panel(self) -> Any:
        """The attached alignment panel (``is_aligned()``, ``last_aligned_at``), None before :meth:`attach_alignment`."""
        return self._alignment_panel

    def attach_alignment(self, panel: Any) -> None:
        """Wire an alignment panel (signals ``aligned(str)`` and ``stateChanged(str)``)."""
        self._alignment_panel = panel
        panel.aligned.connect(self.on_aligned)
        panel.stateChanged.connect(self.on_sensor_state)

    @Slot(str)
    def on_sensor_state(self, state: str) -> None:
        self._sensor_state = str(getattr(state, "value", state))

    def visual_rule(self, ref: ListRef, changes: Sequence[tuple[int, str, Any]]) -> list[tuple[int, str, Any]]:
        """A touch typed while a sensor is connected and never laser-confirmed is 'visual': the extra changes that says."""
        if not self.sensor_connected:
            return []
        touches = self.document.touches(ref)
        extra = []
        coord = ("xyz.", "master.", "slave.")
        touched = {r for r, f, _ in changes if f.startswith(coord)} - {r for r, f, _ in changes if f in ("alignment", "aligned_at")}
        for r in sorted(touched):
            if r < len(touches) and touches[r].aligned_at is None and touches[r].alignment != "visual":
                extra.append((r, "alignment", "visual"))
        return extra

    @Slot(str)
    def on_aligned(self, timestamp: str) -> None:
        """The laser confirmed alignment: mark the current touch row 'laser' (one undo step).

        With the Robot dock's auto-record on (and the robot connected) the whole touch is recorded instead
        (if the laser still says ALIGNED a moment later: ``arm_auto_record``); with the robot connected
        and auto-record off, nothing is marked: F9 records the touch and this alignment together.
        """
        if self.auto_recording:
            self.arm_auto_record()
            return
        if self.robot_panel is not None and self.robot_panel.connected:  # F9 records the touch with this alignment
            self.statusMessage.emit(tr("Laser aligned - F9 records {0}").format(self.describe_target() or tr("the selected row")))
            return
        cur = self.existing_current_touch()
        if cur is None:
            self.statusMessage.emit(tr("Laser aligned - select a touch row to record it"))
            return
        ref, row, _ = cur
        touch = self.document.touches(ref)[row]
        what = touch.label or tr("row {0}").format(row + 1)
        self.set_fields(ref, [(row, "alignment", "laser"), (row, "aligned_at", timestamp)], tr("Laser-confirm {0}").format(what))
        self.statusMessage.emit(tr("{0}: laser alignment recorded at {1}").format(what, timestamp))

    def existing_current_touch(self) -> tuple[ListRef, int, str] | None:
        """:attr:`current_touch` when it is an existing row (not a new row to come), else None."""
        if self._current is None:
            return None
        ref, row, _field = self._current
        rows = ref.resolve(self.document.session)
        return self._current if rows is not None and 0 <= row < len(rows) else None
