"""The pair's "one more point" offer, under its results header: where a typo would pass unseen, and a button.

With the paper's 4 points in one plane, a tens digit typed wrong in a reading
normal to the plane passes the pair's test unseen: the rigid fit absorbs it
(:func:`core.analysis.geometry_warnings.pair_hidden_slip`).  The diagnostics
then warn and suggest a point off the plane
(:attr:`~core.analysis.geometry_warnings.GeometryWarning.further_point`).
:class:`PointAdvice` shows that warning where the operator looks, once every
point is typed and the pair is consistent, with a button that asks for the new
point's row (when such a slip was found but could be in any of several points,
the red verdict above says that one more point would tell which, and offers it:
:class:`~calib_gui.panels.verdict.VerdictBanner`).  The tab adds the row (one
undo step) and puts the cursor in its first reading.  The row is empty: what is
typed there must be what the pendants read, never the target.
"""
from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PySide6.QtCore import Signal
from PySide6.QtWidgets import QHBoxLayout, QLabel, QPushButton, QVBoxLayout, QWidget

from calib_gui.core_text import shown
from calib_gui.tr import tr
from core.present.marks import offered_point

from .verdict import add_point_text

__all__ = ["AMBER", "PointAdvice", "suggested_point"]

AMBER = "#7a4f00"  # the diagnostics' warning colour


def suggested_point(controller: Any, q: int) -> Any | None:
    """The hidden-slip warning to show for pair ``q`` (its point would find a typo that passes unseen), when the
    diagnostics on screen are the session's (:func:`core.present.marks.offered_point` says when: every enabled
    point typed, the pair not inconsistent); else None."""
    diag = controller.diagnostics if controller.diagnostics_current else None
    return offered_point(controller.session, diag, q)


class PointAdvice(QWidget):
    """The hidden-slip warning of one pair (``index()`` gives which) with *Add a point near (x, y, z)*; hidden otherwise."""

    # the operator asked for the suggested point's row: (pair index, the point in the master's base)
    addRequested = Signal(int, object)

    def __init__(self, controller: Any, index: Callable[[], int], parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("pointAdvice")
        self.ctl = controller
        self._index = index
        self.point: tuple[float, float, float] | None = None
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 2, 0, 2)
        self.label = QLabel(self)
        self.label.setObjectName("pointAdviceText")
        self.label.setWordWrap(True)
        self.label.setStyleSheet(f"QLabel#pointAdviceText {{ color: {AMBER}; }}")
        layout.addWidget(self.label)
        row = QHBoxLayout()
        self.button = QPushButton(self)  # its text says where (refresh)
        self.button.setObjectName("addSuggestedPoint")
        self.button.setToolTip(tr("A new row for that point: jog both robots to it and type what their pendants read"))
        self.button.clicked.connect(self._clicked)
        row.addWidget(self.button)
        row.addStretch(1)
        layout.addLayout(row)
        controller.diagnosticsChanged.connect(self.refresh)  # bound slots: disconnected when the panel goes
        controller.sessionChanged.connect(self.refresh)
        self.refresh()

    def refresh(self, *_: Any) -> None:
        found = suggested_point(self.ctl, self._index())
        self.point = None if found is None else found.further_point
        self.label.setText("" if found is None else f"\u26a0 {shown(found.message)}")
        if found is not None:
            self.button.setText(add_point_text(found.further_point))
        self.setVisible(found is not None)

    def _clicked(self) -> None:
        if self.point is not None:
            self.addRequested.emit(self._index(), self.point)
