"""What the result panels share: convention chooser, grids, problem list, scrolling body, the panel base."""
from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from PySide6.QtCore import Qt, Signal
from PySide6.QtGui import QBrush, QColor, QGuiApplication
from PySide6.QtWidgets import (
    QAbstractItemView,
    QComboBox,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QPushButton,
    QScrollArea,
    QSizePolicy,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from calib_gui.core_text import shown
from calib_gui.tr import QT_TR_NOOP, tr
from core.geometry.poses import CONVENTIONS
from core.model.session import Session
from core.solve import Results

from ..controller import SessionController
from ..session.document import describe_where

#: The rotation conventions' names as the GUI shows them (the keys of :data:`core.geometry.poses.CONVENTIONS`).
CONVENTION_NAMES: dict[str, str] = {
    "kuka_abc": QT_TR_NOOP("KUKA A,B,C (deg)"),
    "fanuc_wpr": QT_TR_NOOP("FANUC W,P,R (deg)"),
    "yaskawa_rxyz": QT_TR_NOOP("Yaskawa Rx,Ry,Rz (deg)"),
    "abb_quat": QT_TR_NOOP("ABB quaternion q1..q4"),
    "ur_rotvec": QT_TR_NOOP("UR rotation vector (rad)"),
    "matrix": QT_TR_NOOP("3x3 matrix"),
}


def convention_name(key: str) -> str:
    """The name of rotation convention ``key`` in the installed language."""
    return tr(CONVENTION_NAMES[key]) if key in CONVENTION_NAMES else CONVENTIONS.get(key, key)


class ConventionChooser(QComboBox):
    """Vendor rotation convention (key in :data:`core.geometry.poses.CONVENTIONS`)."""

    conventionChanged = Signal(str)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        for key in CONVENTIONS:
            self.addItem(convention_name(key), key)
        self.setToolTip(tr("Rotation convention for poses and copy buttons"))
        self.currentIndexChanged.connect(lambda _i: self.conventionChanged.emit(self.convention))

    @property
    def convention(self) -> str:
        return str(self.currentData())

    def set_convention(self, key: str) -> None:
        i = self.findData(key)
        if i >= 0:
            self.setCurrentIndex(i)


def grid(rows: int, cols: int, parent: QWidget | None = None) -> QTableWidget:
    t = QTableWidget(rows, cols, parent)
    t.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
    t.setSelectionMode(QAbstractItemView.SelectionMode.ContiguousSelection)
    # sized by _fit_height after each refresh: a ResizeToContents header would re-measure every
    # column on each setItem (~0.5 ms each, 30 ms for the frames table of a three-robot cell)
    t.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Interactive)
    t.verticalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Interactive)
    t.setSizeAdjustPolicy(QAbstractItemView.SizeAdjustPolicy.AdjustToContents)
    t.setSizePolicy(QSizePolicy.Policy.Maximum, QSizePolicy.Policy.Maximum)
    return t


def set_cell(t: QTableWidget, r: int, c: int, text: str, tip: str = "", bg: QColor | None = None) -> None:
    """Show ``text`` in cell (r, c), reusing its item (only what changed is touched)."""
    item = t.item(r, c)
    if item is None:
        item = QTableWidgetItem(text)
        item.setFlags(Qt.ItemFlag.ItemIsEnabled | Qt.ItemFlag.ItemIsSelectable)
        t.setItem(r, c, item)
    elif item.text() != text:
        item.setText(text)
    if item.toolTip() != tip:
        item.setToolTip(tip)
    brush = QBrush(bg) if bg is not None else QBrush()
    if item.background() != brush:
        item.setBackground(brush)


def fit_height(t: QTableWidget, min_widths: dict[int, int] | None = None, widths: dict[int, int] | None = None) -> None:
    """Size a small read-only grid to its contents (the panel scrolls if it is too wide).

    ``min_widths``: at least these column widths; ``widths``: exactly these (e.g. columns of line edits).
    """
    t.resizeColumnsToContents()
    for c, width in (min_widths or {}).items():
        t.setColumnWidth(c, max(t.columnWidth(c), width))
    for c, width in (widths or {}).items():
        t.setColumnWidth(c, width)
    t.resizeRowsToContents()
    hh, vh = t.horizontalHeader(), t.verticalHeader()
    h = (hh.sizeHint().height() if not hh.isHidden() else 0) + 2 * t.frameWidth()
    h += sum(t.rowHeight(r) or vh.defaultSectionSize() for r in range(t.rowCount()))
    w = (vh.sizeHint().width() if not vh.isHidden() else 0) + 2 * t.frameWidth()
    w += sum(t.columnWidth(c) for c in range(t.columnCount()))
    t.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
    t.setVerticalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
    t.setFixedHeight(h + 2)
    t.setMinimumWidth(w + 2)


class ProblemList(QLabel):
    """Errors and warnings the core reported for one part of the session."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWordWrap(True)
        self.setTextFormat(Qt.TextFormat.PlainText)
        self.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.lines: list[str] = []

    def show_problems(self, session: Session, errors: Sequence[tuple[str, str]], warnings: Sequence[tuple[str, str]]) -> None:
        def where(w: str) -> str:
            return describe_where(session, w) + ": " if w else ""
        self.lines = ([tr("\u2716 error: {0}{1}").format(where(w), shown(m)) for w, m in errors]
                      + [f"\u26a0 {where(w)}{shown(m)}" for w, m in warnings])
        self.setText("\n".join(self.lines))
        style = "color: #8e1b1b;" if errors else "color: #7a4f00;"
        if self.styleSheet() != style:  # setting it again re-polishes the widget (~9 ms after each solve)
            self.setStyleSheet(style)
        self.setVisible(bool(self.lines))


def problems_under(ctl: SessionController, results: Results | None, prefix: str) -> tuple[list[tuple[str, str]], list[tuple[str, str]]]:
    def under(w: str) -> bool:
        return w == prefix or w.startswith(prefix + ".") or w.startswith(prefix + "[")
    errors = [(w, m) for w, m in ctl.problems if under(w)]
    warnings = [(p.where, p.message) for p in (results.warnings if results else ()) if under(p.where)]
    return errors, warnings


def scrolling_body(widget: QWidget) -> tuple[QVBoxLayout, QWidget]:
    """Fill ``widget`` with a frameless scroll area; returns (the body's layout, the body)."""
    outer = QVBoxLayout(widget)
    outer.setContentsMargins(0, 0, 0, 0)
    scroll = QScrollArea(widget)
    scroll.setWidgetResizable(True)
    scroll.setFrameShape(QScrollArea.Shape.NoFrame)
    body = QWidget(scroll)
    layout = QVBoxLayout(body)
    scroll.setWidget(body)
    outer.addWidget(scroll)
    return layout, body


class RefreshWhenShown:
    """Mixin for a QWidget with ``refresh()``: :meth:`changed` redraws now when it is on
    screen, else at the next show (hidden tabs cost nothing per edit)."""

    _stale = True

    def changed(self, *_args: Any) -> None:
        if self.isVisible():  # type: ignore[attr-defined]
            self.refresh()  # type: ignore[attr-defined]
        else:
            self._stale = True

    def showEvent(self, event: Any) -> None:  # noqa: N802 - Qt name
        if self._stale:
            self._stale = False
            self.refresh()  # type: ignore[attr-defined]
        super().showEvent(event)  # type: ignore[misc]


class ResultsPanel(RefreshWhenShown, QWidget):
    """Common parts: controller, convention, a scrolling body, a copy row."""

    def __init__(self, controller: SessionController, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.ctl = controller
        self.convention = "kuka_abc"
        self.body, body = scrolling_body(self)
        self.title = QLabel(body)
        self.title.setStyleSheet("font-weight: bold;")
        self.title.setWordWrap(True)
        self.body.addWidget(self.title)
        self.problems = ProblemList(body)
        self.copy_row = QHBoxLayout()

    def finish(self, copy_row_placed: bool = False) -> None:
        """Add the problem list and (unless the panel placed it itself) the copy row under the body; connect."""
        self.body.addWidget(self.problems)
        if not copy_row_placed:
            self.body.addLayout(self.copy_row)
        self.body.addStretch(1)
        self._stale = False
        self.ctl.resultsChanged.connect(lambda _r: self.changed())
        self.ctl.sessionChanged.connect(self.changed)


    def copy_button(self, text: str, tip: str, make: Any) -> QPushButton:
        b = QPushButton(text, self)
        b.setToolTip(tip)
        b.clicked.connect(lambda: self._copy(make()))
        self.copy_row.addWidget(b)
        return b

    def _copy(self, text: str | None) -> None:
        if text:
            QGuiApplication.clipboard().setText(text)
            self.ctl.statusMessage.emit(tr("Copied to the clipboard ({0})").format(convention_name(self.convention)))
        else:
            self.ctl.statusMessage.emit(tr("Nothing to copy: not solved yet"))

    def set_convention(self, key: str) -> None:
        self.convention = key
        self.refresh()

    def refresh(self) -> None:  # pragma: no cover - abstract
        raise NotImplementedError


__all__ = ["CONVENTION_NAMES", "ConventionChooser", "convention_name", "ProblemList", "RefreshWhenShown", "ResultsPanel", "fit_height", "grid", "problems_under", "scrolling_body", "set_cell"]
