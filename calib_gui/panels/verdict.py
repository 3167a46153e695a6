"""The typo verdict where the operator looks: a red banner under a results header and a red status-bar line.

The live diagnostics (:func:`core.analysis.diagnostics.diagnose`) give each
positioner and pair a :class:`~core.analysis.verdict.CalibrationVerdict`
(consistent / inconsistent / failed, naming the suspect touch) and "did you
mean" :class:`~core.analysis.typos.Suggestion` objects.  :class:`VerdictBanner`
shows an inconsistent or failed verdict of one calibration in red, with one
button per suggestion and per alternative offered with it (the master's or the
slave's reading along parallel axes: the operator knows which pendant was typed),
one under the other; a click applies it as one undoable edit
(:meth:`calib_gui.controller.SessionController.apply_suggestion`).  Nothing
changes without the click.  When several touches could each be the one typed
wrong and one more touch would tell which (the verdict's
:attr:`~core.analysis.verdict.CalibrationVerdict.telling`), a first button asks
for that touch's row (``tellingRequested``: the tab adds it).
:func:`verdict_status` is the status-bar line, visible whatever tab is in front.
"""
from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PySide6.QtCore import Qt, Signal
from PySide6.QtWidgets import QLabel, QMainWindow, QPushButton, QVBoxLayout, QWidget

from calib_gui.core_text import shown, word
from calib_gui.tr import tr
from core.analysis.geometry_warnings import joint_text, point_text
from core.analysis.slips import typed_text
from core.model.paths import SessionPath

__all__ = ["VerdictBanner", "VerdictLabel", "add_point_text", "bad_verdicts", "suggestion_button_text",
           "telling_button_text", "verdict_status"]

RED = "#b00020"


def bad_verdicts(diagnostics: Any) -> list[Any]:
    """The inconsistent or failed calibration verdicts of ``diagnostics`` (none when there are none)."""
    verdicts = getattr(diagnostics, "verdicts", ()) if diagnostics is not None else ()
    return [v for v in verdicts if v.state in ("inconsistent", "failed")]


def suggestion_button_text(s: Any, one_of: bool = False) -> str:
    """``Apply: B3 Z \u2192 40.221``: what the click types (what was typed, and the kind of slip, are in the
    verdict line above the button and in its tooltip; a short button fits the results column at 1280 px).
    ``one_of``: the touch is one of several suspects, only one of them typed wrong: ``If B1: Y \u2192 145.69``."""
    names = {"xyz": "XYZ", "master": "XYZ", "slave": "XYZ"}.get(s.field)
    comps = tr("track") if s.field == "track" else ", ".join((names[i] if names else f"J{i + 1}") for i in s.indices)
    side = f" {word(s.field)}" if s.field in ("master", "slave") else ""
    new = ", ".join(typed_text(v) for v in s.suggested)
    if one_of:
        return tr("If {0}: {1}{2} \u2192 {3}").format(s.label, side.strip() + " " if side else "", comps, new)
    return tr("Apply: {0}{1} {2} \u2192 {3}").format(s.label, side, comps, new)


def add_point_text(point: Any) -> str:
    """``Add a point near (1347, 29, 637)``: the button that adds a row for a pair point to touch."""
    return tr("Add a point near ({0})").format(point_text(point))


def telling_button_text(telling: Any, session: Any) -> str:
    """``Add a tilt touch at 15 deg`` or ``Add a point near (1347, 29, 637)``: the row a verdict's ``telling`` asks for."""
    if telling.point is not None:
        return add_point_text(telling.point)
    path = SessionPath.parse(telling.axis)
    axis = session.positioners[path.positioner].axes[path.axis].name
    return tr("Add a {0} touch at {1}").format(axis, joint_text(telling.joint, session))


class VerdictBanner(QWidget):
    """The verdict of one calibration (``prefix()`` gives its path, ``positioners[0]``), hidden when consistent."""

    # the operator asked for the row that would tell which suspect is off (the verdict's Telling)
    tellingRequested = Signal(object)

    def __init__(self, controller: Any, prefix: Callable[[], str | None], parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("verdictBanner")
        self.ctl = controller
        self._prefix = prefix
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 2, 0, 2)
        self.label = QLabel(self)
        self.label.setObjectName("verdictText")
        self.label.setWordWrap(True)
        self.label.setStyleSheet(f"QLabel#verdictText {{ color: {RED}; font-weight: bold; }}")
        layout.addWidget(self.label)
        self._row = QVBoxLayout()  # one button per line: the results column is 260 px at 1280x800
        layout.addLayout(self._row)
        self.buttons: list[QPushButton] = []
        self.verdict: Any = None
        controller.diagnosticsChanged.connect(self.refresh)  # bound slots: disconnected when the banner goes
        controller.sessionChanged.connect(self.refresh)
        self.refresh()

    def refresh(self, *_: Any) -> None:
        prefix = self._prefix()
        found = [v for v in bad_verdicts(self.ctl.diagnostics) if v.where == prefix] if prefix else []
        self.verdict = found[0] if found else None
        for b in self.buttons:
            b.deleteLater()
        self.buttons = []
        if self.verdict is None:
            self.label.setText("")
            self.setVisible(False)
            return
        v = self.verdict
        self.label.setText(f"\u2716 {shown(v.message)}")
        if v.telling is not None:  # first, as the message says it first: the touch that tells which suspect it is
            b = QPushButton(telling_button_text(v.telling, self.ctl.session), self)
            b.setObjectName("addTellingTouch")
            b.setToolTip(tr("A new row for that touch, its readings empty: touch it and type what the pendant reads"))
            b.clicked.connect(lambda _c=False, t=v.telling: self.tellingRequested.emit(t))
            self._row.addWidget(b, 0, Qt.AlignmentFlag.AlignLeft)
            self.buttons.append(b)
        one_of = len(v.suspects) > 1  # only one suspect is typed wrong: each button is "if it is this one"
        for s in (x for best in v.suggestions for x in (best, *best.alternatives)):
            b = QPushButton(suggestion_button_text(s, one_of), self)
            b.setObjectName("applySuggestion")
            tip = [shown(s.text), tr("One click changes this value (Undo takes it back)")]
            if one_of:
                tip.insert(1, tr("Only one of {0} is typed wrong: click this only if you know it is {1}")
                           .format(", ".join(v.suspect_labels), s.label))
            b.setToolTip("\n".join(tip))
            b.clicked.connect(lambda _c=False, s=s: self.ctl.apply_suggestion(s))
            self._row.addWidget(b)
            self.buttons.append(b)
        self.setVisible(True)


class VerdictLabel(QLabel):
    """The status-bar line of :func:`verdict_status`."""

    def __init__(self, controller: Any, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.ctl = controller
        self.setObjectName("verdictLabel")
        self.setStyleSheet(f"QLabel#verdictLabel {{ color: {RED}; font-weight: bold; }}")
        controller.diagnosticsChanged.connect(self.refresh)  # a bound slot: disconnected when the label goes
        self.refresh()

    def refresh(self, *_: Any) -> None:
        bad = bad_verdicts(self.ctl.diagnostics)
        if not bad:
            self.setVisible(False)
            self.setText("")
            return
        v = bad[0]
        suspect = tr(": suspect {0}").format(", ".join(v.suspect_labels)) if v.suspect_labels else ""
        more = tr(" (+{0} more)").format(len(bad) - 1) if len(bad) > 1 else ""
        self.setText(tr("\u2716 {0} {1}{2}{3}").format(shown(v.name), word(v.state), suspect, more))
        self.setToolTip("\n".join(shown(x.message) for x in bad))
        self.setVisible(True)


def verdict_status(window: QMainWindow, controller: Any) -> QLabel:
    """A permanent red status-bar label: the first inconsistent / failed calibration, naming its suspect."""
    label = VerdictLabel(controller, window)
    window.statusBar().addPermanentWidget(label)
    label.refresh()
    return label
