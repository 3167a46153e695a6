"""The "next touch" panel of the guided mode: what to drive to, what to touch, what to record, what is missing.

The guided mode walks a positioner's touches in plan order (axis 1's rows,
then axis 2's, ...; the rows usually come from "Use this plan" in the Plan
touches dialog).  The step shown is the row the operator is on; the panel
says, in large type:

* which axis is being measured and how far along the plan is (``touch 3 of 8``);
* the joint values to drive the positioner to (the moving axis first);
* the feature to touch;
* how the touch is expected to be recorded: typed from the pendant,
  laser-confirmed (``alignment: laser``), or read from the controller (the
  touch's ``source``: :mod:`core.model.provenance`);
* what is still missing for a result: each axis needs
  :data:`MIN_TOUCHES` complete, enabled touches at :data:`MIN_TOUCHES`
  different joint values (the fit's own requirement,
  :mod:`core.calibration.positioner`);
* once there is a result whose touches do not agree (the positioner's verdict,
  :mod:`core.analysis.verdict`), which touch to check instead, in red, and
  on that touch's step a mark: a typo is found where the operator looks while
  walking the plan, not only in the results column (:func:`verdict_text`).

The text is made by pure functions (:func:`step_lines`, :func:`missing_text`)
over session objects, so it is tested without a window; the panel only shows
it and offers Back / Skip.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from PySide6.QtCore import Qt, Signal
from PySide6.QtGui import QFont
from PySide6.QtWidgets import QFrame, QHBoxLayout, QLabel, QPushButton, QVBoxLayout, QWidget

from calib_gui.core_text import word
from calib_gui.tr import tr
from core.model.provenance import split_fields
from core.model.session import Positioner, Touch

#: Complete, enabled touches at different joint values an axis needs before it can be fitted.
MIN_TOUCHES = 3
#: Shortcuts of the panel's buttons (the positioner tab installs them).
SKIP_KEY, BACK_KEY = "F8", "Shift+F8"
#: The last line's colours: what is missing (amber), and touches that do not agree (the verdict's red).
MISSING_STYLE, BAD_STYLE = "color: #7a4f00;", "color: #b00020; font-weight: bold;"


@dataclass(frozen=True)
class Step:
    """One touch of the guided walk: axis ``axis``'s row ``row``, number ``number`` (1-based) of ``total``."""

    axis: int
    row: int
    number: int
    total: int


def steps(pos: Positioner) -> list[Step]:
    """Every touch of ``pos`` in walk order: axis by axis, row by row."""
    pairs = [(k, r) for k, a in enumerate(pos.axes) for r in range(len(a.touches))]
    return [Step(k, r, i + 1, len(pairs)) for i, (k, r) in enumerate(pairs)]


def _num(v: Any) -> str:
    return f"{float(v):g}" if isinstance(v, int | float) else "?"


def recording_text(touch: Touch) -> str:
    """How this touch is expected to be recorded."""
    read, typed = split_fields(touch)
    if read:
        text = tr("Record: read from the controller ({0})").format(", ".join(map(word, read)))
        return text + (tr("; type the {0}").format(", ".join(map(word, typed))) if typed else "")
    if touch.alignment == "laser":
        return tr("Record: laser-confirmed \u2014 align on the laser, then type or read X Y Z")
    return tr("Record: type X Y Z from the pendant (visual alignment)")


def step_lines(pos: Positioner, step: Step, angle_unit: str) -> tuple[str, str, str, str]:
    """(heading, drive, feature, record) lines for ``step``."""
    axis = pos.axes[step.axis]
    touch = axis.touches[step.row]
    done = tr("  \u2714 recorded") if touch.is_complete() else ""
    name = touch.label or tr("row {0}").format(step.row + 1)
    heading = tr("Touch {0} of {1}: axis {2}, {3}").format(step.number, step.total, axis.name, name) + done
    moving = touch.joints[step.axis] if step.axis < len(touch.joints) else None
    others = [f"{a.name} {_num(v)} {angle_unit}" for k, (a, v) in enumerate(zip(pos.axes, touch.joints)) if k != step.axis]
    drive = tr("Drive {0} to {1} {2}").format(axis.name, _num(moving), angle_unit)
    if others:
        drive += tr(" (keep {0})").format(", ".join(others))
    if touch.feature:
        feature = tr("Touch feature {0}").format(touch.feature)
    else:
        feature = tr("Touch the same feature as the other {0} touches").format(axis.name)
    return heading, drive, feature, recording_text(touch)


def _needs(pos: Positioner) -> list[str]:
    """What each axis still lacks for a result ('tilt needs 1 more touch'); empty when it has enough."""
    needs = []
    for axis in pos.axes:
        used = [t for t in axis.touches if t.enabled and t.is_complete()]
        distinct = {round(float(t.joints[pos.axes.index(axis)]), 9) for t in used} if used else set()
        n = MIN_TOUCHES - min(len(used), len(distinct))
        if n > 0:
            needs.append((tr("{0} needs {1} more touches") if n > 1 else tr("{0} needs {1} more touch")).format(axis.name, n))
    return needs


def missing_text(pos: Positioner) -> str:
    """What the positioner still lacks for a result ('tilt needs 1 more touch'), or that it has enough."""
    needs = _needs(pos)
    if needs:
        return tr("For a result: {0}").format("; ".join(needs))
    return tr("Enough touches for a result; every further touch makes it more certain")


def further_text(axis: str, joint: str) -> str:
    """The further touch an ``unnamed_slip`` warning suggests (:attr:`core.analysis.geometry_warnings.GeometryWarning.further_touch`)."""
    return tr("A typo in one {0} touch would be found but not named: one more {0} touch at {1} names it").format(axis, joint)


def verdict_text(verdict: Any | None) -> str:
    """What to do when the touches do not agree (the positioner's :class:`~core.analysis.verdict.CalibrationVerdict`),
    or "" when they do (or there is no verdict yet)."""
    if verdict is None or verdict.state != "inconsistent":
        return ""
    labels = verdict.suspect_labels
    if len(labels) == 1:
        return tr("{0} does not fit the other touches: check what was typed, or touch it again").format(labels[0])
    if labels:
        return tr("One of {0} does not fit the other touches: check what was typed, or touch them again").format(
            tr(" or ").join(labels))
    return tr("The touches do not agree with each other (see Diagnostics): more than one may be off")


def _label(parent: QWidget, scale: float, bold: bool = False, name: str = "") -> QLabel:
    lab = QLabel(parent)
    f = QFont(lab.font())
    f.setPointSizeF(f.pointSizeF() * scale)
    f.setBold(bold)
    lab.setFont(f)
    lab.setWordWrap(True)
    lab.setTextInteractionFlags(Qt.TextInteractionFlag.NoTextInteraction)
    if name:
        lab.setObjectName(name)
    return lab


class GuidePanel(QFrame):
    """The large "next touch" panel (see the module docstring).

    Signals
    -------
    backRequested(), skipRequested(), closeRequested()
        The buttons (the positioner tab moves the table cursor).
    addRequested()
        The button adding the further touch :func:`further_text` suggests (the tab adds its row).
    """

    backRequested = Signal()
    skipRequested = Signal()
    closeRequested = Signal()
    addRequested = Signal()

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("guidePanel")
        self.setFrameShape(QFrame.Shape.StyledPanel)
        self.setStyleSheet("#guidePanel { background: #eef5ff; border: 1px solid #7da7d9; border-radius: 4px; }")
        self.heading = _label(self, 1.35, True, "guideHeading")
        self.drive = _label(self, 1.6, True, "guideDrive")
        self.feature = _label(self, 1.35, False, "guideFeature")
        self.record = _label(self, 1.1, False, "guideRecord")
        self.missing = _label(self, 1.1, False, "guideMissing")
        self.missing.setStyleSheet(MISSING_STYLE)
        self.back_button = QPushButton(tr("\u25c0 Back ({0})").format(BACK_KEY), self)
        self.skip_button = QPushButton(tr("Skip \u25b6 ({0})").format(SKIP_KEY), self)
        self.close_button = QPushButton(tr("End guided mode"), self)
        self.add_button = QPushButton(self)  # its text names the touch (show_step)
        self.add_button.hide()
        self.add_button.clicked.connect(self.addRequested)
        for b in (self.back_button, self.skip_button, self.add_button, self.close_button):
            b.setFocusPolicy(Qt.FocusPolicy.NoFocus)  # the keyboard stays in the table
        self.back_button.setToolTip(tr("Go to the previous touch of the plan"))
        self.skip_button.setToolTip(tr("Leave this touch for later and go to the next one"))
        self.back_button.clicked.connect(self.backRequested)
        self.skip_button.clicked.connect(self.skipRequested)
        self.close_button.clicked.connect(self.closeRequested)
        lay = QVBoxLayout(self)
        lay.setContentsMargins(10, 6, 10, 6)
        lay.setSpacing(2)
        for w in (self.heading, self.drive, self.feature, self.record, self.missing):
            lay.addWidget(w)
        row = QHBoxLayout()
        row.addWidget(self.back_button)
        row.addWidget(self.skip_button)
        row.addWidget(self.add_button)
        row.addStretch(1)
        row.addWidget(self.close_button)
        lay.addLayout(row)
        self.step: Step | None = None

    def show_step(self, pos: Positioner | None, step: Step | None, angle_unit: str, verdict: Any | None = None,
                  further: tuple[str, str] | None = None) -> None:
        """Show ``step`` of ``pos`` (None: nothing to guide); ``verdict``: the positioner's calibration verdict, when
        its diagnostics are those of the session on screen; ``further``: (axis name, joint value text) of a further
        touch to offer, once the touches are enough: while they agree, the one that names a typo
        (:func:`further_text`); when several could each be the one typed wrong, the one that tells which."""
        self.step = step
        bad = verdict_text(verdict)
        offer = further is not None and pos is not None and not _needs(pos)
        if pos is None or step is None:
            self.heading.setText(tr("Guided mode: no touches planned yet"))
            self.drive.setText(tr("Plan touches\u2026 \u2192 Use this plan creates the rows"))
            self.feature.setText("")
            self.record.setText("")
            self.missing.setText(missing_text(pos) if pos is not None else "")
        else:
            lines = list(step_lines(pos, step, angle_unit))
            if bad and f"{verdict.where}.axes[{step.axis}].touches[{step.row}]" in verdict.suspects:
                lines[0] += tr("  \u26a0 does not fit the others")
            for lab, text in zip((self.heading, self.drive, self.feature, self.record), lines):
                lab.setText(text)
            recorded = sum(t.is_complete() for a in pos.axes for t in a.touches)
            done = (tr("All {0} touches recorded. ").format(step.total) if recorded == step.total
                    else tr("{0} of {1} recorded. ").format(recorded, step.total))
            said = bad or missing_text(pos)
            if offer and further:
                tells = (tr("One more {0} touch at {1} would tell which").format(*further) if bad
                         else further_text(*further))
                said = tr("{0}. {1}").format(said, tells)  # two sentences
            self.missing.setText(done + said)
        self.missing.setStyleSheet(BAD_STYLE if bad else MISSING_STYLE)
        self.add_button.setVisible(offer and step is not None)
        if offer and further:
            self.add_button.setText(tr("Add a {0} touch at {1}").format(*further))
        self.back_button.setEnabled(step is not None and step.number > 1)
        self.skip_button.setEnabled(step is not None and step.number < step.total)

    def text(self) -> str:
        """Everything the panel says, one line per label (for tests and screen readers)."""
        return "\n".join(w.text() for w in (self.heading, self.drive, self.feature, self.record, self.missing) if w.text())


__all__ = ["BACK_KEY", "MIN_TOUCHES", "SKIP_KEY", "GuidePanel", "Step", "further_text", "missing_text", "recording_text",
           "step_lines", "steps", "verdict_text"]
