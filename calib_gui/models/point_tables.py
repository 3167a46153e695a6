"""Point tables: ``QAbstractTableModel`` adapters over the session's touch lists (their view: :mod:`calib_gui.views.point_table`).

This module holds the base model (the Qt interface and the controller's
notifications); its jobs are mixins: editing and validation in
:mod:`calib_gui.models.editing`, flags, tints and tooltips in
:mod:`calib_gui.models.appearance`, copy and paste in :mod:`calib_gui.models.paste`.
The axis, pair and track tables are in :mod:`calib_gui.models.touch_tables`, the
cells' columns, colours and parsing in :mod:`calib_gui.models.cells`.

The models are the only path by which the GUI edits points: ``setData``,
paste, Delete and row insert/remove all go through the
:class:`~calib_gui.controller.SessionController` as undo commands.  Numbers
are parsed by :func:`core.io.pendant.parse_value` (decimal comma, U+2212
minus, an axis letter or a unit as a pendant shows them; a whole pendant pose
in an X, Y or Z cell fills all three); a bad value is refused with a message,
never written as 0.

The residual column shows the diagnostics' verdict on each touch
(:meth:`SessionController.touch_diagnostic`): an outlier is marked
``\u26a0`` (and tinted), a suspect ``?``, and the tooltip gives the
normalised residual and how far leaving the touch out moves the result.
Until diagnostics exist (or if they fail) a residual larger than
:data:`OUTLIER_SIGMAS` touch sigmas is marked instead.

Keyboard (``PointTableView``): typing starts editing, Tab moves right, Enter
moves down (back to the column where a Tab run started) and adds a row at the
end, Delete clears the selected cells, Ctrl+Plus / Ctrl+Minus add / remove
rows, Ctrl+C / Ctrl+V copy and paste (tab-, semicolon- or comma-separated).
"""
from __future__ import annotations

from typing import Any

from PySide6.QtCore import QAbstractTableModel, QModelIndex, Qt, Signal
from PySide6.QtGui import QBrush
from PySide6.QtWidgets import QWidget

from calib_gui.core_text import word
from calib_gui.tr import tr
from core.model.provenance import source_text
from core.model.session import PairTouch, Touch

from ..controller import SessionController
from ..session.document import ListRef, get_field
from .appearance import CellAppearance
from .cells import (
    COLUMN_HELP,
    DISABLED_FG,
    OUTLIER_MARK,
    SOURCE_ROLE,
    SUSPECT_MARK,
    Column,
    Index,
    format_number,
)
from .editing import CellEditing
from .paste import PasteMixin

_DISPLAY, _EDIT, _CHECK, _ALIGN, _BACKGROUND, _FOREGROUND, _TOOLTIP = (int(r) for r in (
    Qt.ItemDataRole.DisplayRole, Qt.ItemDataRole.EditRole, Qt.ItemDataRole.CheckStateRole, Qt.ItemDataRole.TextAlignmentRole,
    Qt.ItemDataRole.BackgroundRole, Qt.ItemDataRole.ForegroundRole, Qt.ItemDataRole.ToolTipRole))
#: The roles :meth:`PointTableModel.data` answers (as ints: a paint asks thousands of times).
_DATA_ROLES = frozenset((int(SOURCE_ROLE), _DISPLAY, _EDIT, _CHECK, _ALIGN, _BACKGROUND, _FOREGROUND, _TOOLTIP))
_RIGHT = Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter
_HORIZONTAL = Qt.Orientation.Horizontal
_NO_FLAGS = Qt.ItemFlag.NoItemFlags
#: A cell's flags by (editable, a check box).
_FLAGS = {(editable, check): Qt.ItemFlag.ItemIsEnabled | Qt.ItemFlag.ItemIsSelectable
          | (Qt.ItemFlag.ItemIsEditable if editable else _NO_FLAGS) | (Qt.ItemFlag.ItemIsUserCheckable if check else _NO_FLAGS)
          for editable in (False, True) for check in (False, True)}
_CHECKED, _UNCHECKED = Qt.CheckState.Checked, Qt.CheckState.Unchecked


class PointTableModel(CellEditing, CellAppearance, PasteMixin, QAbstractTableModel):
    """Base of the touch and pair tables: one touch list of the session (by :class:`ListRef`).

    Signals
    -------
    editRejected(str)
        A typed or pasted value was refused; the message says why.
    editNotice(str)
        A value was taken, with something worth saying (a pose's rotation was ignored).
    """

    editRejected = Signal(str)
    editNotice = Signal(str)

    def __init__(self, controller: SessionController, ref: ListRef, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.ctl = controller
        self.ref = ref
        self.columns: list[Column] = self._make_columns()
        controller.touchesChanged.connect(self._on_touches_changed)
        controller.rowsAboutToBeInserted.connect(self._on_about_to_insert)
        controller.rowsInserted.connect(self._on_inserted)
        controller.rowsAboutToBeRemoved.connect(self._on_about_to_remove)
        controller.rowsRemoved.connect(self._on_removed)
        controller.resultsChanged.connect(self._on_results)
        controller.diagnosticsChanged.connect(self._on_diagnostics)
        controller.sessionChanged.connect(self._on_session_changed)

    # -- to implement in subclasses
    def _make_columns(self) -> list[Column]:  # pragma: no cover - abstract
        raise NotImplementedError

    def new_touch(self, row: int) -> Touch | PairTouch:  # pragma: no cover - abstract
        raise NotImplementedError

    def residual(self, row: int) -> float | None:  # pragma: no cover - abstract
        raise NotImplementedError

    def loo_text(self, loo: dict[str, Any]) -> str:  # pragma: no cover - abstract
        raise NotImplementedError

    def new_touch_after(self, above: Any) -> Any:  # pragma: no cover - abstract
        raise NotImplementedError

    def touch_sigma(self, touch: Any) -> float:
        """Expected size of one residual (session length unit)."""
        return self.ctl.session.sigma(touch.alignment)

    # -- helpers
    @property
    def touches(self) -> list[Any]:
        return self.ref.resolve(self.ctl.session) or []

    def column_of(self, key: str) -> int:
        return next(i for i, c in enumerate(self.columns) if c.key == key)

    def where(self, row: int) -> str:
        """Session path of a row's touch: ``positioners[0].axes[1].touches[2]``."""
        return self.ref.touch_where(row)

    # -- Qt model interface
    def rowCount(self, parent: Index = QModelIndex()) -> int:
        return 0 if parent.isValid() else len(self.touches)

    def columnCount(self, parent: Index = QModelIndex()) -> int:
        return 0 if parent.isValid() else len(self.columns)

    def headerData(self, section: int, orientation: Qt.Orientation, role: int = Qt.ItemDataRole.DisplayRole) -> Any:
        if role != _DISPLAY and role != _TOOLTIP:
            return None  # the vertical header's size hint asks ~10 roles per row: the others answered at once
        if orientation == _HORIZONTAL:
            if 0 <= section < len(self.columns):
                col = self.columns[section]
                if role == _DISPLAY:
                    return col.header
                return (tr(COLUMN_HELP[col.kind]) if col.kind in COLUMN_HELP else "") + (tr(" (in {0})").format(col.unit) if col.unit else "")
            return None
        if 0 <= section < len(self.touches):
            return self.row_header(section, role)
        return str(section + 1) if role == _DISPLAY else None

    def flags(self, index: Index) -> Qt.ItemFlag:
        if not index.isValid():
            return _NO_FLAGS
        col = self.columns[index.column()]
        return _FLAGS[(col.editable, col.kind == "enabled")]

    def data(self, index: Index, role: int = Qt.ItemDataRole.DisplayRole) -> Any:
        # roles as ints and answers made once: the delegate asks ~8 roles per cell per paint, and each look-up
        # or ``|`` of a Qt enum costs microseconds (a big table's repaint asks ~900 times)
        if role not in _DATA_ROLES or not index.isValid():
            return None  # font, decoration... answered at once
        row = index.row()
        touches = self.touches
        if row >= len(touches):
            return None
        touch = touches[row]
        col = self.columns[index.column()]
        if role == SOURCE_ROLE:
            return source_text(touch)
        if role == _DISPLAY or role == _EDIT:
            if col.kind == "enabled":
                return None
            if col.kind == "residual":
                r = self.row_state(row)[0]
                if r is None:
                    return ""
                mark = {"outlier": OUTLIER_MARK, "suspect": SUSPECT_MARK}.get(self.flag(row)) if role == _DISPLAY else None
                return f"{mark} {r:.3f}" if mark else f"{r:.3f}"
            value = get_field(touch, col.key)
            if col.kind == "alignment" and role == _DISPLAY:
                return word(value or "")  # "laser" shown in the installed language; edited and copied as typed
            return format_number(value) if col.kind == "number" else (value or "")
        if role == _CHECK and col.kind == "enabled":
            return _CHECKED if touch.enabled else _UNCHECKED
        if role == _ALIGN and col.kind in ("number", "residual"):
            return _RIGHT
        if role == _BACKGROUND:
            return self.background(touch, row, col)
        if role == _FOREGROUND and not touch.enabled:
            return QBrush(DISABLED_FG)
        if role == _TOOLTIP:
            return self.tooltip(touch, row, col)
        return None

    def number_text(self, row: int, column: int) -> str:
        """The text a number cell shows (its DisplayRole), without a QModelIndex: sizing the columns asks
        for hundreds."""
        value = get_field(self.touches[row], self.columns[column].key)
        return format_number(value)

    # -- controller notifications
    def _on_touches_changed(self, ref: ListRef, rows: list[int]) -> None:
        self.forget_row_states()
        if ref == self.ref and rows:
            self.dataChanged.emit(self.index(min(rows), 0), self.index(max(rows), len(self.columns) - 1))
            self.headerDataChanged.emit(Qt.Orientation.Vertical, min(rows), max(rows))

    def _on_about_to_insert(self, ref: ListRef, first: int, last: int) -> None:
        self.forget_row_states()
        if ref == self.ref:
            self.beginInsertRows(QModelIndex(), first, last)

    def _on_inserted(self, ref: ListRef, first: int, last: int) -> None:
        self.forget_row_states()
        if ref == self.ref:
            self.endInsertRows()

    def _on_about_to_remove(self, ref: ListRef, first: int, last: int) -> None:
        self.forget_row_states()
        if ref == self.ref:
            self.beginRemoveRows(QModelIndex(), first, last)

    def _on_removed(self, ref: ListRef, first: int, last: int) -> None:
        self.forget_row_states()
        if ref == self.ref:
            self.endRemoveRows()

    def _on_results(self, _results: Any) -> None:
        self.forget_row_states()
        if self.rowCount():
            self.dataChanged.emit(self.index(0, 0), self.index(self.rowCount() - 1, len(self.columns) - 1))

    def _on_diagnostics(self, _diagnostics: Any) -> None:
        self.forget_row_states()
        if self.rowCount() and self.columns:
            c = self.column_of("residual")
            self.dataChanged.emit(self.index(0, c), self.index(self.rowCount() - 1, c))
            self.headerDataChanged.emit(Qt.Orientation.Vertical, 0, self.rowCount() - 1)

    def _on_session_changed(self) -> None:
        self.forget_row_states()
        self.beginResetModel()
        self.columns = self._make_columns()
        self.endResetModel()


__all__ = ["PointTableModel"]
