"""Coordinated-motion panel: positioner joints, track values and a plate point -> coordinates in every robot's base.

A thin view over :func:`core.analysis.where.where`: recomputes on every edit (the core
answers in well under a millisecond once the session is solved). Errors
(positioner not solved or not connected, ...) go to the status line, never a
dialog.  A robot on a solved track gets a track-value input (session length
unit); the table then gives the point in its base at that value, and the
"Bases on tracks" table its base origin in the world there
(:meth:`core.calibration.results.Results.frame_at`).
"""
from __future__ import annotations

from PySide6.QtCore import Signal, Slot
from PySide6.QtWidgets import (
    QAbstractItemView,
    QComboBox,
    QDoubleSpinBox,
    QFormLayout,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QSizePolicy,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from calib_gui.core_text import error_text
from calib_gui.tr import tr
from core.analysis.where import PLATE, Where, WhereError, joints_to_model, track_span, tracked_bases, where

__all__ = ["WherePanel"]


def _spin(lo: float, hi: float, decimals: int, suffix: str, parent: QWidget | None = None) -> QDoubleSpinBox:
    s = QDoubleSpinBox(parent)
    s.setRange(lo, hi)
    s.setDecimals(decimals)
    s.setSuffix(f" {suffix}")
    s.setKeyboardTracking(False)
    s.setMinimumWidth(80)  # the range would ask for ~150 px each: the Cell tab could not get narrow
    return s


class WherePanel(QWidget):
    """Where is a point on the plate, in every robot's base, at given positioner joints?"""

    answered = Signal(object)  # core.analysis.where.Where, or None after an error

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._results = None
        self._last: Where | None = None
        self.positioner_box = QComboBox(self)
        self.positioner_box.currentTextChanged.connect(self._rebuild_joints)
        self.point_in_box = QComboBox(self)
        self.point_in_box.setToolTip(tr("'plate': the point in the positioner's TCP frame; a robot: as read in its base at home"))
        self.point_in_box.currentTextChanged.connect(self.recompute)
        self.joints_row = QHBoxLayout()
        self.joint_spins: list[QDoubleSpinBox] = []
        self.point_spins = [_spin(-1e5, 1e5, 3, "mm", self) for _ in range(3)]
        pr = QHBoxLayout()
        for s in self.point_spins:
            s.valueChanged.connect(self.recompute)
            pr.addWidget(s)
        form = QFormLayout()
        form.addRow(tr("Positioner:"), self.positioner_box)
        form.addRow(tr("Joints:"), self.joints_row)
        form.addRow(tr("Point (X Y Z):"), pr)
        form.addRow(tr("Point given in:"), self.point_in_box)
        self.table = QTableWidget(0, 3, self)
        self.table.setHorizontalHeaderLabels([tr("X"), tr("Y"), tr("Z")])
        self.table.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        # as tall as its rows (a few robots), the columns share the width
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Stretch)
        self.table.setSizeAdjustPolicy(QAbstractItemView.SizeAdjustPolicy.AdjustToContents)
        self.table.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Maximum)
        self.tracks_row = QHBoxLayout()
        self.track_spins: dict[str, QDoubleSpinBox] = {}
        self.tracks_label = QLabel(tr("Track values:"), self)
        form.addRow(self.tracks_label, self.tracks_row)
        self.bases_table = QTableWidget(0, 4, self)
        self.bases_table.setObjectName("trackBasesTable")
        self.bases_table.setHorizontalHeaderLabels([tr("X"), tr("Y"), tr("Z"), tr("1-sigma")])
        self.bases_table.setToolTip(tr("Origin of each robot's base in the world at its track value; "
                                       "its 1-sigma includes the track's travel, growing away from track zero"))
        self.bases_table.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.bases_table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Stretch)
        self.bases_table.setSizeAdjustPolicy(QAbstractItemView.SizeAdjustPolicy.AdjustToContents)
        self.bases_table.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Maximum)
        self.bases_label = QLabel(tr("Bases on tracks (origin in the world):"), self)
        self.status = QLabel(self)
        self.status.setWordWrap(True)
        lay = QVBoxLayout(self)
        lay.addLayout(form)
        lay.addWidget(self.table)
        lay.addWidget(self.bases_label)
        lay.addWidget(self.bases_table)
        lay.addWidget(self.status)
        lay.addStretch(1)

    def last(self) -> Where | None:
        return self._last

    def set_results(self, results) -> None:
        """Show the positioners of ``results`` (keeps the typed values when possible)."""
        self._results = results
        current = self.positioner_box.currentText()
        self.positioner_box.blockSignals(True)
        self.positioner_box.clear()
        self.point_in_box.blockSignals(True)
        current_in = self.point_in()
        self.point_in_box.clear()
        if results is not None:
            s = results.session
            names = list(dict.fromkeys(p.name for p in s.positioners))
            self.positioner_box.addItems(names)
            if current in names:
                self.positioner_box.setCurrentText(current)
            self.point_in_box.addItem(tr("plate"), PLATE)  # the core's word, shown translated
            for r in s.robots:
                if r in results.frames:
                    self.point_in_box.addItem(r, r)
            if current_in:
                self._choose_point_in(current_in)
            for sp in self.point_spins:
                sp.setSuffix(f" {s.units.length}")
        self.point_in_box.blockSignals(False)
        self.positioner_box.blockSignals(False)
        self._rebuild_tracks()
        self._rebuild_joints()

    def _rebuild_tracks(self) -> None:
        """One track-value spin box per robot on a solved track (keeps the typed values)."""
        old = {r: sp.value() for r, sp in self.track_spins.items()}
        for sp in self.track_spins.values():
            self.tracks_row.removeWidget(sp)
            sp.hide()
            sp.deleteLater()
        self.track_spins = {}
        r = self._results
        robots = [t.robot for t in r.tracks if t.robot in r.frames] if r is not None else []
        for robot in robots:
            unit = r.session.units.length
            span = track_span(r.session, robot)
            sp = _spin(-1e6, 1e6, 3, unit, self)
            if span is not None:
                sp.setToolTip(tr("track value of robot {0} (calibrated from {1:g} to {2:g} {3})").format(robot, span[0], span[1], unit))
            else:
                sp.setToolTip(tr("track value of robot {0}").format(robot))
            sp.setObjectName(f"track_{robot}")
            sp.setValue(old.get(robot, 0.0))
            sp.valueChanged.connect(self.recompute)
            self.tracks_row.addWidget(sp)
            self.track_spins[robot] = sp
        for w in (self.tracks_label, self.bases_label, self.bases_table):
            w.setVisible(bool(robots))

    def set_track(self, robot: str, value: float) -> None:
        """Set robot ``robot``'s track value (session length unit) and recompute."""
        if robot not in self.track_spins:
            raise KeyError(f"robot '{robot}' is not on a solved track")
        self.track_spins[robot].setValue(value)

    def track_values(self) -> dict[str, float]:
        """Robot -> the track value typed for it (session length unit)."""
        return {r: sp.value() for r, sp in self.track_spins.items()}

    def bases_values(self) -> dict[str, tuple[float, ...]]:
        """Robot on a track -> (X, Y, Z, 1-sigma) of its base origin in the world, as shown in the "Bases on tracks" table."""
        t = self.bases_table
        return {t.verticalHeaderItem(row).text(): tuple(float(t.item(row, c).text()) for c in range(4)) for row in range(t.rowCount())}

    def _show_bases(self) -> None:
        bases = tracked_bases(self._results, self.track_values())
        self.bases_table.setRowCount(len(bases))
        for row, (robot, (p, sigma)) in enumerate(bases.items()):
            self.bases_table.setVerticalHeaderItem(row, QTableWidgetItem(robot))
            for c, v in enumerate((*p, sigma)):
                self.bases_table.setItem(row, c, QTableWidgetItem(f"{v:.3f}"))

    def point_in(self) -> str:
        """The frame the point is given in: ``plate`` (:data:`core.analysis.where.PLATE`) or a robot's name."""
        data = self.point_in_box.currentData()
        return str(data) if data is not None else self.point_in_box.currentText()

    def _choose_point_in(self, name: str) -> None:
        i = self.point_in_box.findData(name)
        if i >= 0:
            self.point_in_box.setCurrentIndex(i)

    def set_inputs(self, positioner: str, joints: list[float], point: list[float], point_in: str = PLATE) -> None:
        """Set every input at once (session units) and recompute once."""
        for w in [self.positioner_box, self.point_in_box] + self.point_spins:
            w.blockSignals(True)
        self.positioner_box.setCurrentText(positioner)
        self._choose_point_in(point_in)
        for w in [self.positioner_box]:
            w.blockSignals(False)
        self._rebuild_joints(recompute=False)
        for s, v in zip(self.joint_spins, joints):
            s.blockSignals(True)
            s.setValue(v)
            s.blockSignals(False)
        for s, v in zip(self.point_spins, point):
            s.setValue(v)
        for w in [self.point_in_box] + self.point_spins:
            w.blockSignals(False)
        self.recompute()

    @Slot()
    def _rebuild_joints(self, *_args, recompute: bool = True) -> None:
        old = [s.value() for s in self.joint_spins]
        for s in self.joint_spins:
            self.joints_row.removeWidget(s)
            s.hide()
            s.deleteLater()
        self.joint_spins = []
        r = self._results
        name = self.positioner_box.currentText()
        if r is not None and name:
            s = r.session
            pos = next(p for p in s.positioners if p.name == name)
            for k, axis in enumerate(pos.axes):
                sp = _spin(-1e6 if axis.linear else -1e4, 1e6 if axis.linear else 1e4, 3,
                           s.units.length if axis.linear else s.units.angle, self)
                sp.setToolTip(tr("joint {0} ({1})").format(k + 1, axis.name))
                if k < len(old):
                    sp.setValue(old[k])
                sp.valueChanged.connect(self.recompute)
                self.joints_row.addWidget(sp)
                self.joint_spins.append(sp)
        if recompute:
            self.recompute()

    def table_values(self) -> dict[str, tuple[float, float, float]]:
        """Robot -> the coordinates shown in the table."""
        out = {}
        for row in range(self.table.rowCount()):
            name = self.table.verticalHeaderItem(row).text().replace(" (world)", "")
            out[name] = tuple(float(self.table.item(row, c).text()) for c in range(3))
        return out

    @Slot()
    def recompute(self, *_args) -> None:
        r = self._results
        self.table.setRowCount(0)
        self.bases_table.setRowCount(0)
        self._last = None
        if r is not None:
            self._show_bases()
        if r is None or not self.positioner_box.currentText():
            self.status.setText(tr("No positioner in this session.") if r is not None else "")
            self.answered.emit(None)
            return
        s = r.session
        name = self.positioner_box.currentText()
        q = joints_to_model(s, name, [sp.value() for sp in self.joint_spins])
        point = [sp.value() for sp in self.point_spins]
        try:
            w = where(r, name, q, point, self.point_in() or PLATE, tracks=self.track_values())
        except WhereError as exc:
            self.status.setText(f"\u26a0 {error_text(exc)}")
            self.answered.emit(None)
            return
        self._last = w
        self.table.setRowCount(len(w.bases))
        for row, (robot, p) in enumerate(w.bases.items()):
            self.table.setVerticalHeaderItem(row, QTableWidgetItem(tr("{0} (world)").format(robot) if robot == r.world else robot))
            for c in range(3):
                self.table.setItem(row, c, QTableWidgetItem(f"{p[c]:.3f}"))
        text = tr("Kinematics of {0} as measured by {1}; {2} in each robot's base").format(w.positioner, w.via, s.units.length)
        moved = {k: v for k, v in self.track_values().items() if v != 0.0}
        at = [tr("{0} at track {1} {2}").format(k, f"{v:g}", s.units.length) for k, v in moved.items()]
        text += (" (" + ", ".join(at) + ")." if moved else ".")
        for other, d in w.others.items():
            text += tr(" With {0}'s measurement: {1} {2} away.").format(other, f"{d:.3f}", s.units.length)
        self.status.setText(text)
        self.answered.emit(w)
