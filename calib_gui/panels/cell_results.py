"""Every frame of the cell in the world, and the chosen frame as a matrix."""
from __future__ import annotations

import numpy as np
from PySide6.QtCore import Qt
from PySide6.QtGui import QFont, QFontDatabase
from PySide6.QtWidgets import (
    QAbstractItemView,
    QHBoxLayout,
    QLabel,
    QVBoxLayout,
    QWidget,
)

from calib_gui.tr import tr
from core.geometry.covariance import point_sigma, rotation_sigma

from ..controller import SessionController
from .common import (
    ResultsPanel,
    fit_height,
    grid,
    set_cell,
)
from .results import matrix_text, pose_cells, pose_text

#: The 4x4's font is this much smaller than the panel's [pt].
MATRIX_FONT_STEP = 1


def matrix_font(base: QFont) -> QFont:
    """The system's fixed-width font, :data:`MATRIX_FONT_STEP` points smaller than ``base``: the digits line up."""
    font = QFontDatabase.systemFont(QFontDatabase.SystemFont.FixedFont)
    size = base.pointSizeF()
    if size > 0:
        font.setPointSizeF(max(6.0, size - MATRIX_FONT_STEP))
    return font


class CellPanel(ResultsPanel):
    """Every base frame in the world: a table in the chosen convention, the selected one as a 4x4.

    The world is chosen in the Cell tab's graph (:class:`calib_gui.views.cell_graph.CellGraphWidget`);
    this panel shows whatever world the results are in.
    """

    def __init__(self, controller: SessionController, parent: QWidget | None = None) -> None:
        super().__init__(controller, parent)
        self.frames_table = grid(0, 0, self)
        self.frames_table.setObjectName("framesTable")
        self.frames_table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.frames_table.setSelectionMode(QAbstractItemView.SelectionMode.SingleSelection)
        self.frames_table.currentCellChanged.connect(lambda *_: self._show_matrix())
        self.body.addWidget(self.frames_table)
        # the 4x4 beside its name, in a smaller monospace font: at 1280x800 the whole matrix fits the pane
        self.matrix_label = QLabel(self)
        self.matrix_label.setAlignment(Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignTop)
        self.matrix_table = grid(4, 4, self)
        self.matrix_table.setObjectName("cellMatrixTable")
        self.matrix_table.horizontalHeader().setVisible(False)
        self.matrix_table.verticalHeader().setVisible(False)
        self.matrix_table.setFont(matrix_font(self.font()))
        # the copy buttons under the matrix's name, beside the matrix: a row less in height, so the narrow
        # layout's frames pane (280 px at 1280x800) shows the 4x4 and both buttons whole in either language
        side = QVBoxLayout()
        side.setContentsMargins(0, 0, 0, 0)
        side.addWidget(self.matrix_label)
        side.addLayout(self.copy_row)
        side.addStretch(1)
        row = QHBoxLayout()
        row.addWidget(self.matrix_table)
        row.addLayout(side)
        row.addStretch(1)
        self.body.addLayout(row)
        self.copy_button(tr("Copy all frames"), tr("Every frame, one pose per line, in the chosen convention"), self.frames_copy)
        self.copy_button(tr("Copy 4x4"), tr("The selected frame as 4 tab-separated lines"), self.matrix_copy)
        self.copy_row.addStretch(1)
        self.names: list[str] = []
        self.finish(copy_row_placed=True)

    def frames(self) -> dict[str, np.ndarray]:
        res = self.ctl.results
        return dict(res.frames) if res else {}

    def refresh(self) -> None:
        s = self.ctl.session
        L, A = s.units.length, s.units.angle
        ang = 1.0 / s.units.angle_to_rad
        res = self.ctl.results
        world = res.world if res else None
        self.title.setText(tr("Every base frame in the world ({0}'s base)").format(world) if world else tr("No world frame: add a robot"))
        frames = self.frames()
        current = self.frames_table.currentRow()
        self.names = list(frames)
        labels = [lab for lab, _ in pose_cells(self.convention, np.eye(4), s)]
        headers = [tr("Frame"), tr("Kind")] + labels + [tr("sigma pos [{0}]").format(L), tr("sigma rot [{0}]").format(A)]
        t = self.frames_table
        t.setRowCount(len(frames))
        t.setColumnCount(len(headers))
        t.setHorizontalHeaderLabels(headers)
        positioners = {p.name for p in s.positioners}
        for r, (name, T) in enumerate(frames.items()):
            set_cell(t, r, 0, name)
            set_cell(t, r, 1, tr("positioner (axis 1)") if name in positioners and name not in s.robots else tr("robot base"))
            for c, (_lab, val) in enumerate(pose_cells(self.convention, T, s)):
                set_cell(t, r, 2 + c, val)
            cov = res.frames_cov.get(name) if res else None
            if cov is not None:
                set_cell(t, r, len(headers) - 2, f"{point_sigma(cov, T[:3, 3]):.3f}", tr("1-sigma of the frame origin in the world"))
                set_cell(t, r, len(headers) - 1, f"{rotation_sigma(cov) * ang:.4f}")
        t.resizeColumnsToContents()
        fit_height(t)
        if frames:
            t.setCurrentCell(min(max(current, 0), len(frames) - 1), 0)
        self._show_matrix()
        errors = [(w, m) for w, m in self.ctl.problems if not w.startswith(("positioners", "pairs"))]
        warnings = [(p.where, p.message) for p in (res.warnings if res else ()) if not p.where.startswith(("positioners", "pairs"))]
        self.problems.show_problems(s, errors, warnings)

    def selected(self) -> tuple[str, np.ndarray] | None:
        r = self.frames_table.currentRow()
        frames = self.frames()
        if 0 <= r < len(self.names) and self.names[r] in frames:
            return self.names[r], frames[self.names[r]]
        return None

    def _show_matrix(self) -> None:
        sel = self.selected()
        self.matrix_table.clearContents()
        if sel is None:
            self.matrix_label.setText("")
            return
        name, T = sel
        world = self.ctl.results.world if self.ctl.results else ""
        self.matrix_label.setText(f"T_{name}_in_{world} (4x4)")
        for r in range(4):
            for c in range(4):
                set_cell(self.matrix_table, r, c, f"{T[r, c]:.6f}" if r < 3 else f"{T[r, c]:g}")
        self.matrix_table.resizeColumnsToContents()
        fit_height(self.matrix_table)

    def frames_copy(self) -> str | None:
        frames = self.frames()
        if not frames:
            return None
        return "\n".join(f"{name}\t{pose_text(self.convention, T, self.ctl.session)}" for name, T in frames.items())

    def matrix_copy(self) -> str | None:
        sel = self.selected()
        return None if sel is None else matrix_text(sel[1])


__all__ = ["MATRIX_FONT_STEP", "CellPanel", "matrix_font"]
