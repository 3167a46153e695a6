"""Positioner results (axes, link geometry, nominal checks) and the number formats every result panel uses.

The pair results are in :mod:`calib_gui.panels.pair_results`, every frame of the cell in
:mod:`calib_gui.panels.cell_results`; what they share in :mod:`calib_gui.panels.common`.

Each panel shows what :func:`core.solve` found, with 1-sigma uncertainties
beside the numbers ("124.430 ± 0.360 mm"), the problems the core reported
for that part of the session, and copy buttons that put the result on the
clipboard in the chosen vendor convention.

The positioner's nominal pass/fail is :func:`core.analysis.nominal.nominal_checks`,
the very verdict the export and the report write: the nominals and the
tolerances are the session's (``positioners[i].nominal`` and
``positioners[i].tolerance``, saved in the file, each edit one undo step);
without a tolerance the rule is |deviation| <= 3 sigma.
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from PySide6.QtCore import QSettings, Qt
from PySide6.QtGui import QColor
from PySide6.QtWidgets import (
    QFormLayout,
    QGroupBox,
    QLabel,
    QLineEdit,
    QVBoxLayout,
    QWidget,
)

from calib_gui.core_text import error_text, shown
from calib_gui.tr import QT_TR_NOOP, tr
from core.analysis.nominal import nominal_checks, tolerance_of
from core.geometry.poses import CONVENTIONS, pose_labels, pose_values
from core.io.point_csv import parse_number
from core.model.paths import SessionPath, touch_label
from core.model.session import Session

from ..controller import SessionController
from .common import (
    ResultsPanel,
    problems_under,
)
from .nominal import NominalGrid
from .verdict import VerdictBanner

PM = "\u00b1"
PASS_BG, FAIL_BG = QColor("#c8e6c9"), QColor("#ffcdd2")
NOMINAL_KEYS = (("link_length", QT_TR_NOOP("Link length"), "length"), ("axis_angle", QT_TR_NOOP("Axis angle"), "angle"),
                ("common_normal", QT_TR_NOOP("Common normal"), "length"))


#: How a positioner fit is shown (session key -> text marked for translation, shown with tr()).
FIT_NAMES = {"known_angles": QT_TR_NOOP("known angles"), "circle": QT_TR_NOOP("circle")}


def fit_name(fit: str) -> str:
    """A positioner fit in the GUI language ("known angles" for ``known_angles``)."""
    return tr(FIT_NAMES.get(fit, fit.replace("_", " ")))


def _tol_text(value: float | None) -> str:
    return "" if value is None else f"{value:g}"


def pm(value: float | None, sigma: float | None = None, digits: int = 3, unit: str = "") -> str:
    """``124.430 ± 0.360 mm``; ``—`` for a missing value; no ``±`` when sigma is None."""
    if value is None or not math.isfinite(value):
        return "\u2014"
    text = f"{value:.{digits}f}"
    if sigma is not None and math.isfinite(sigma):
        text += f" {PM} {sigma:.{digits}f}"
    return f"{text} {unit}".rstrip()


def vec(v: Sequence[float], digits: int = 3) -> str:
    return "(" + ", ".join(f"{x:.{digits}f}" for x in v) + ")"


def length_scale(convention: str, session: Session) -> float:
    """Factor from session lengths to the convention's (UR poses are in metres)."""
    return session.units.length_to_mm / 1000.0 if convention == "ur_rotvec" else 1.0


def pose_cells(convention: str, T: np.ndarray, session: Session) -> list[tuple[str, str]]:
    """``[(label with unit, value text)]`` of a pose in a vendor convention."""
    values = pose_values(convention, T, length_scale(convention, session))
    L = "m" if convention == "ur_rotvec" else session.units.length
    rot_unit = {"kuka_abc": "deg", "fanuc_wpr": "deg", "yaskawa_rxyz": "deg", "ur_rotvec": "rad"}.get(convention, "")
    out = []
    for i, (label, v) in enumerate(zip(pose_labels(convention), values)):
        unit = L if i < 3 else rot_unit
        digits = (6 if convention == "ur_rotvec" else 3) if i < 3 else (3 if rot_unit == "deg" else 6)
        out.append((f"{label} [{unit}]" if unit else label, f"{v:.{digits}f}"))
    return out


def pose_text(convention: str, T: np.ndarray, session: Session) -> str:
    """One line for the clipboard: ``X 1.000 Y 2.000 Z 3.000 A 90.000 B 0.000 C 0.000``."""
    return " ".join(f"{lab.split(' [')[0]} {val}" for lab, val in pose_cells(convention, T, session))


def matrix_text(T: np.ndarray, digits: int = 6) -> str:
    """A 4x4 as four tab-separated lines (pastes into a spreadsheet)."""
    return "\n".join("\t".join(f"{v:.{digits}f}" for v in row) for row in np.asarray(T))


class PositionerResultsPanel(ResultsPanel):
    """One positioner: per-axis origin, direction, radius, residuals; link geometry; nominal pass/fail.

    ``settings`` is kept for callers; the tolerances are no longer settings
    but part of the session (see the module docstring).
    """

    AXIS_ROWS = (("origin", QT_TR_NOOP("Origin")), ("origin_sigma", QT_TR_NOOP("Origin sigma")), ("direction", QT_TR_NOOP("Direction")),
                 ("radius", QT_TR_NOOP("Radius")), ("residuals", QT_TR_NOOP("Residual RMS / max")), ("used", QT_TR_NOOP("Touches used")),
                 ("frame", QT_TR_NOOP("Frame")))

    def __init__(self, controller: SessionController, settings: QSettings | None = None, parent: QWidget | None = None) -> None:
        super().__init__(controller, parent)
        self.settings = settings
        self.index = 0
        self.verdict_banner = VerdictBanner(controller, lambda: f"positioners[{self.index}]", self)
        self.body.addWidget(self.verdict_banner)  # under the title, in red: inconsistent, the suspect, "did you mean"
        self.axes_box = QVBoxLayout()
        self.body.addLayout(self.axes_box)
        self.axis_boxes: list[QGroupBox] = []
        #: per axis: {row key: value label}
        self.axis_fields: list[dict[str, QLabel]] = []
        link = QGroupBox(tr("Link geometry"), self)
        form = QFormLayout(link)
        self.fields: dict[str, QLabel] = {}
        for key, label in (("link_length", QT_TR_NOOP("Link length")), ("axis_angle", QT_TR_NOOP("Axis angle")),
                           ("common_normal", QT_TR_NOOP("Common normal")), ("chi2", QT_TR_NOOP("chi\u00b2 / dof"))):
            self.fields[key] = QLabel(link)
            self.fields[key].setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
            self.fields[key].setWordWrap(True)  # a narrow column wraps between words, never cuts a number
            form.addRow(tr(label), self.fields[key])
        self.body.addWidget(link)
        nominal = QGroupBox(tr("Deviation from nominal"), self)
        nv = QVBoxLayout(nominal)
        self.nominal_note = QLabel(tr("Nominals and tolerances are saved in the session; the export gives the same "
                                   "verdict. No tolerance: |deviation| \u2264 3\u03c3."), nominal)
        self.nominal_note.setWordWrap(True)
        self.nominal_note.setStyleSheet("color: #555555;")
        nv.addWidget(self.nominal_note)
        self.nominal = NominalGrid([(key, label) for key, label, _ in NOMINAL_KEYS], nominal)
        self.nominal.setObjectName("nominalGrid")
        self.nominal_edits = self.nominal.nominal_edits
        self.tolerance_edits = self.nominal.tolerance_edits
        #: PASS / FAIL / "" per quantity, as shown (for tests and reports).
        self.verdicts: dict[str, str] = {}
        for key, label, _ in NOMINAL_KEYS:
            edit = self.nominal_edits[key]
            edit.setObjectName(f"nominal_{key}")
            edit.setPlaceholderText(tr("none"))
            edit.setToolTip(tr("Nominal {0} from the drawing; empty for none").format(tr(label).lower()))
            edit.editingFinished.connect(lambda k=key, e=edit: self._nominal_edited(k, e))
            tol = self.tolerance_edits[key]
            tol.setObjectName(f"tolerance_{key}")
            tol.setPlaceholderText(tr("3 sigma"))
            tol.setToolTip(tr("Allowed |deviation| of the {0} (saved in the session);\n"
                              "empty: the rule is |deviation| <= 3 sigma").format(tr(label).lower()))
            tol.editingFinished.connect(lambda k=key, e=tol: self._tolerance_edited(k, e))
        self.nominal.set_edit_width(self.fontMetrics().horizontalAdvance("3 sigma__"))
        nv.addWidget(self.nominal)
        self.body.addWidget(nominal)
        self.copy_button(tr("Copy axes"), tr("Axis origins, directions and frames (in the chosen convention)"), self.copy_text)
        self.copy_button(tr("Copy link geometry"), tr("Link length, axis angle and common normal with sigma"), self.link_text)
        self.copy_row.addStretch(1)
        self.finish()

    def tolerance(self, key: str) -> float | None:
        """The session's tolerance of ``key`` for the current positioner (None: the 3-sigma rule)."""
        s = self.ctl.session
        if not 0 <= self.index < len(s.positioners):
            return None
        return tolerance_of(s.positioners[self.index], key)

    def _edited_number(self, what: str, key: str, edit: QLineEdit) -> tuple[bool, float | None]:
        """(ok, value) of a nominal/tolerance cell: empty is None; a bad number is reported, not ok."""
        if not 0 <= self.index < len(self.ctl.session.positioners):
            return False, None
        text = edit.text().strip()
        try:
            return True, (None if not text else parse_number(text))
        except ValueError as exc:
            self.ctl.statusMessage.emit(f"{tr(what)} {key}: {error_text(exc)}")
            return False, None

    def _tolerance_edited(self, key: str, edit: QLineEdit) -> None:
        ok, value = self._edited_number(QT_TR_NOOP("Tolerance"), key, edit)
        if not ok:
            return
        if value is not None and not value > 0:
            self.ctl.statusMessage.emit(tr("Tolerance {0}: must be a positive number (empty for the 3-sigma rule), got {1}").format(
                key, edit.text().strip()))
            edit.setText(_tol_text(self.tolerance(key)))
            return
        if value != self.tolerance(key):
            self.ctl.set_tolerance(self.index, key, value)

    def _nominal_edited(self, key: str, edit: QLineEdit) -> None:
        ok, value = self._edited_number(QT_TR_NOOP("Nominal"), key, edit)
        if ok and value != self.ctl.session.positioners[self.index].nominal.get(key):
            self.ctl.set_nominal(self.index, key, value)

    def set_index(self, index: int) -> None:
        self.index = index
        self.verdict_banner.refresh()
        self.refresh()

    def fit(self) -> tuple[Any, Any] | None:
        res = self.ctl.results
        if res is None:
            return None
        for idx, f in res.positioners:
            if idx == self.index:
                return res, f
        return None

    def _used_text(self, left_out: Sequence[str], k: int, with_residual: int, touches: Sequence[Any]) -> str:
        """How many of axis ``k``'s touches the fit uses, naming those it left out (a gross slip keeps its residual)."""
        axis = SessionPath(positioner=self.index, axis=k)
        out = [p.touch for p in map(SessionPath.parse, left_out) if p.parent == axis]
        text = tr("{0} of {1}").format(with_residual - len(out), len(touches))
        if out:
            text += tr(" ({0} left out of the fit)").format(", ".join(touch_label(touches[i], i) for i in out))  # type: ignore[index]
        return text

    def refresh(self) -> None:
        s = self.ctl.session
        L, A = s.units.length, s.units.angle
        ang = 1.0 / s.units.angle_to_rad
        if not 0 <= self.index < len(s.positioners):
            self.title.setText(tr("No positioner: add one with 'Add positioner'"))
            self._axis_forms(0)
            for lab in self.fields.values():
                lab.setText(tr("\u2014"))
            self.problems.show_problems(s, [], [])
            return
        pos = s.positioners[self.index]
        got = self.fit()
        fit = got[1] if got else None
        self.title.setText(tr("{0}: axes in {1}'s base ({2} fit)").format(pos.name, pos.measured_by, fit_name(pos.fit)))
        self._axis_forms(len(pos.axes))
        for k, axis in enumerate(pos.axes):
            self.axis_boxes[k].setTitle(tr("Axis {0}: {1}").format(k + 1, axis.name))
            f = self.axis_fields[k]
            a = fit.axis_fit(k) if fit else None
            if a is None:
                for key, _ in self.AXIS_ROWS:
                    f[key].setText(tr("not solved") if key == "origin" else "")
                continue
            sg = a.sigma or {}
            f["origin"].setText(f"{vec(a.origin)} {L}")
            f["origin_sigma"].setText(tr("{0} {1} across / {2} along {3}").format(PM, f"{sg['origin_across']:.3f}", f"{sg['origin_along']:.3f}", L)
                                      if sg else "\u2014")
            f["direction"].setText(vec(a.direction, 5) + (f" {PM} {sg['direction'] * ang:.3f} {A}" if sg else ""))
            f["radius"].setText(pm(a.radius, sg.get("radius"), unit=L))
            f["residuals"].setText(f"{a.rms:.3f} / {a.max:.3f} {L}")
            f["used"].setText(self._used_text(fit.left_out, k, len(a.used), axis.touches))
            f["frame"].setText(pose_text(self.convention, a.frame, s))
        sig = (fit.sigma or {}) if fit else {}
        if fit is not None and fit.link_length is not None:
            self.fields["link_length"].setText(pm(fit.link_length, sig.get("link_length"), unit=L))
            self.fields["axis_angle"].setText(pm(fit.axis_angle * ang, sig["axis_angle"] * ang if "axis_angle" in sig else None, unit=A))
            self.fields["common_normal"].setText(pm(fit.common_normal, unit=L))
        else:
            for key in ("link_length", "axis_angle", "common_normal"):
                self.fields[key].setText(tr("\u2014 (needs two solved axes)") if fit is not None else "\u2014")
        self.fields["chi2"].setText(f"{fit.chi2:.2f} / {fit.dof}" if fit is not None and fit.chi2 is not None else "\u2014")
        self._show_nominal(pos, fit, ang)
        self.problems.show_problems(s, *problems_under(self.ctl, self.ctl.results, str(SessionPath(positioner=self.index))))

    def _axis_forms(self, n: int) -> None:
        while len(self.axis_boxes) > n:
            box = self.axis_boxes.pop()
            self.axis_fields.pop()
            box.setParent(None)
            box.deleteLater()
        tips = {"origin": tr("Centre of the first feature's circle, on the axis line"),
                "origin_sigma": tr("1-sigma of the origin across the axis (what matters) / along it"),
                "frame": tr("Axis frame in the chosen convention: Z along the axis, X toward the feature at zero")}
        while len(self.axis_boxes) < n:
            box = QGroupBox(self)
            form = QFormLayout(box)
            form.setRowWrapPolicy(QFormLayout.RowWrapPolicy.WrapLongRows)  # narrow pane: the value goes under its name
            fields = {}
            for key, label in self.AXIS_ROWS:
                lab = QLabel(box)
                lab.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
                lab.setWordWrap(True)  # wraps at the spaces between numbers, never cuts one
                lab.setToolTip(tips.get(key, ""))
                form.addRow(tr(label), lab)
                fields[key] = lab
            self.axes_box.addWidget(box)
            self.axis_boxes.append(box)
            self.axis_fields.append(fields)

    def actual(self, fit: Any, key: str, ang: float) -> float | None:
        if fit is None or fit.link_length is None:
            return None
        return {"link_length": fit.link_length, "axis_angle": fit.axis_angle * ang, "common_normal": fit.common_normal}.get(key)

    def _show_nominal(self, pos: Any, fit: Any, ang: float) -> None:
        s = self.ctl.session
        g = self.nominal
        res = self.ctl.results
        # the export's own verdict, on the session the results were solved from
        checks = {c.key: c for c in nominal_checks(res)[0] if c.positioner == fit.name} if res is not None and fit is not None else {}
        for key, _label, kind in NOMINAL_KEYS:
            unit = s.units.length if kind == "length" else s.units.angle
            nominal = pos.nominal.get(key)
            edit = self.nominal_edits[key]
            if not edit.hasFocus():
                edit.setText("" if nominal is None else f"{nominal:g}")
            tol_edit = self.tolerance_edits[key]
            if not tol_edit.hasFocus():
                tol_edit.setText(_tol_text(tolerance_of(pos, key)))
            actual = self.actual(fit, key, ang)
            c = checks.get(key)
            if nominal is None or actual is None or c is None:
                g.set_deviation(key, "")
                g.set_result(key, "")
                self.verdicts[key] = ""
                continue
            dev = actual - nominal
            tip = tr("actual {0}, nominal {1:g} {2}: |deviation| {3:.3f} {2}; rule: {4}").format(
                pm(actual, c.sigma, unit=unit), nominal, unit, abs(dev), shown(c.criterion))
            g.set_deviation(key, f"{dev:+.3f} {unit}", tip)
            if c.passed is None:
                g.set_result(key, tr("\u2014 no rule"), tip + "\n" + tr("No sigma for this quantity: give a tolerance"))
                self.verdicts[key] = ""
                continue
            limit = f"{c.tolerance:g}" if c.tolerance is not None else "3\u03c3"
            text = tr("\u2714 PASS (\u2264 {0})").format(limit) if c.passed else tr("\u2716 FAIL (> {0})").format(limit)
            g.set_result(key, text, tip, PASS_BG if c.passed else FAIL_BG)
            self.verdicts[key] = "PASS" if c.passed else "FAIL"

    def verdict(self, key: str) -> str:
        """PASS / FAIL / '' of a nominal row, as shown (for tests and reports)."""
        return self.verdicts.get(key, "")

    def copy_text(self) -> str | None:
        got = self.fit()
        if got is None:
            return None
        s = self.ctl.session
        fit = got[1]
        lines = [f"{fit.name} axes in {fit.measured_by}'s base ({s.units.length}, {CONVENTIONS[self.convention]})"]
        for a in fit.axes:
            lines.append(f"{a.name}\torigin {vec(a.origin)}\tdirection {vec(a.direction, 6)}\tradius {a.radius:.3f}")
            lines.append(f"{a.name} frame\t{pose_text(self.convention, a.frame, s)}")
        return "\n".join(lines)

    def link_text(self) -> str | None:
        got = self.fit()
        if got is None or got[1].link_length is None:
            return None
        return "\n".join(f"{label}\t{self.fields[key].text()}" for key, label, _ in NOMINAL_KEYS)


__all__ = ["FAIL_BG", "FIT_NAMES", "NOMINAL_KEYS", "PASS_BG", "PM", "PositionerResultsPanel", "fit_name", "length_scale", "matrix_text", "pm", "pose_cells", "pose_text", "tolerance_of", "vec"]
