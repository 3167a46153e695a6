"""Robot pair results: the slave base in the master base, with uncertainties and copy buttons."""
from __future__ import annotations

from typing import Any

from PySide6.QtCore import Qt
from PySide6.QtWidgets import (
    QFormLayout,
    QLabel,
    QWidget,
)

from calib_gui.tr import QT_TR_NOOP, tr
from core.model.paths import SessionPath

from ..controller import SessionController
from .common import (
    ResultsPanel,
    fit_height,
    grid,
    problems_under,
    set_cell,
)
from .point_advice import PointAdvice
from .results import PM, matrix_text, pose_cells, pose_text
from .verdict import VerdictBanner

#: How a pair's method is shown (session key -> text marked for translation, shown with tr()).
METHOD_NAMES = {"least_squares": QT_TR_NOOP("least squares"), "paper": QT_TR_NOOP("paper")}


def method_name(method: str) -> str:
    """A pair method in the GUI language ("least squares" for ``least_squares``)."""
    return tr(METHOD_NAMES.get(method, method.replace("_", " ")))


class PairResultsPanel(ResultsPanel):
    """One robot pair: the slave's base in the master's base, as a pose and a 4x4, with residuals."""

    def __init__(self, controller: SessionController, parent: QWidget | None = None) -> None:
        super().__init__(controller, parent)
        self.index = 0
        self.verdict_banner = VerdictBanner(controller, lambda: f"pairs[{self.index}]", self)
        self.body.addWidget(self.verdict_banner)  # under the title, in red: inconsistent, the suspect, "did you mean"
        self.point_advice = PointAdvice(controller, lambda: self.index, self)
        self.body.addWidget(self.point_advice)  # or, consistent: where a typo would pass unseen, and one more point
        self.pose_table = grid(1, 6, self)
        self.pose_table.setObjectName("poseTable")
        self.pose_table.verticalHeader().setVisible(False)
        self.body.addWidget(self.pose_table)
        self.matrix_table = grid(4, 4, self)
        self.matrix_table.setObjectName("matrixTable")
        self.matrix_table.horizontalHeader().setVisible(False)
        self.matrix_table.verticalHeader().setVisible(False)
        self.body.addWidget(self.matrix_table)
        form = QFormLayout()
        self.fields: dict[str, QLabel] = {}
        for key, label in (("sigma_rotation", QT_TR_NOOP("Rotation sigma")), ("sigma_translation", QT_TR_NOOP("Translation sigma")),
                           ("residuals", QT_TR_NOOP("Residual RMS / max")), ("chi2", QT_TR_NOOP("chi\u00b2 / dof"))):
            self.fields[key] = QLabel(self)
            self.fields[key].setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
            self.fields[key].setWordWrap(True)  # a narrow pane wraps between words, never cuts a number
            form.addRow(tr(label), self.fields[key])
        # a slave on a track: the travel per unit of track value, in its base at track zero
        self.fields["track"] = QLabel(self)
        self.fields["track"].setObjectName("trackTravel")
        self.fields["track"].setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.fields["track"].setWordWrap(True)
        self.track_label = QLabel(tr("Track travel"), self)
        form.addRow(self.track_label, self.fields["track"])
        self.form = form
        self.body.addLayout(form)
        self.copy_button(tr("Copy pose"), tr("X, Y, Z and rotation in the chosen convention"), self.pose_copy)
        self.copy_button(tr("Copy 4x4"), tr("The transform as 4 tab-separated lines"), self.matrix_copy)
        self.copy_row.addStretch(1)
        self.finish()

    def set_index(self, index: int) -> None:
        self.index = index
        self.verdict_banner.refresh()
        self.point_advice.refresh()
        self.refresh()

    def fit(self) -> Any:
        res = self.ctl.results
        return next((f for f in res.pairs if f.index == self.index), None) if res else None

    def refresh(self) -> None:
        s = self.ctl.session
        L, A = s.units.length, s.units.angle
        ang = 1.0 / s.units.angle_to_rad
        if not 0 <= self.index < len(s.pairs):
            self.title.setText(tr("No robot pair: add one with 'Add pair'"))
            self.pose_table.setColumnCount(0)
            self.matrix_table.clearContents()
            for lab in self.fields.values():
                lab.setText(tr("\u2014"))
            self.problems.show_problems(s, [], [])
            return
        pair = s.pairs[self.index]
        fit = self.fit()
        track = None if fit is None or fit.slave_track is None else next(
            (t for t in self.ctl.results.tracks if t.robot == pair.slave), None)
        if track is not None:
            self.title.setText(tr("{0}'s base at track zero in {1}'s base (p_{1} = T p_{0}), {2}").format(
                pair.slave, pair.master, method_name(pair.method)))
        else:
            self.title.setText(tr("{0}'s base in {1}'s base (p_{1} = T p_{0}), {2}").format(pair.slave, pair.master, method_name(pair.method)))
        self.form.setRowVisible(self.track_label, track is not None)
        if track is not None:
            sg = track.sigma
            d = ", ".join(f"{v:.5f}" for v in track.direction)
            self.fields["track"].setText(tr("direction ({0}) in {1}'s base, {2} {3} {4}; scale {5} {2} {6} {7}/{7}").format(
                d, pair.slave, PM, f"{sg['direction'] * ang:.4f}", A, f"{track.scale:.5f}", f"{sg['scale']:.5f}", L))
        if fit is None:
            self.pose_table.setColumnCount(0)
            self.matrix_table.clearContents()
            for lab in self.fields.values():
                lab.setText(tr("\u2014 (not solved)"))
        else:
            cells = pose_cells(self.convention, fit.transform, s)
            self.pose_table.setColumnCount(len(cells))
            self.pose_table.setHorizontalHeaderLabels([c[0] for c in cells])
            for c, (_lab, val) in enumerate(cells):
                set_cell(self.pose_table, 0, c, val)
            self.pose_table.resizeColumnsToContents()
            fit_height(self.pose_table)
            for r in range(4):
                for c in range(4):
                    set_cell(self.matrix_table, r, c, f"{fit.transform[r, c]:.6f}" if r < 3 else f"{fit.transform[r, c]:g}")
            self.matrix_table.resizeColumnsToContents()
            fit_height(self.matrix_table)
            self.fields["sigma_rotation"].setText(f"{PM} {fit.sigma['rotation'] * ang:.4f} {A}")
            self.fields["sigma_translation"].setText(tr("{0} (at the touch centroid)").format(f"{PM} {fit.sigma['translation']:.3f} {L}"))
            self.fields["residuals"].setText(f"{fit.rms:.3f} / {fit.max:.3f} {L}")
            self.fields["chi2"].setText(f"{fit.chi2:.2f} / {fit.dof}")
        self.problems.show_problems(s, *problems_under(self.ctl, self.ctl.results, str(SessionPath(pair=self.index))))

    def pose_copy(self) -> str | None:
        fit = self.fit()
        return None if fit is None else pose_text(self.convention, fit.transform, self.ctl.session)

    def matrix_copy(self) -> str | None:
        fit = self.fit()
        return None if fit is None else matrix_text(fit.transform)


__all__ = ["METHOD_NAMES", "PairResultsPanel", "method_name"]
