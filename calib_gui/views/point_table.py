"""The point table view: keyboard-only point entry over a :mod:`calib_gui.models.point_tables` model.

Typing starts editing, Tab moves right, Enter moves down (back to the column
where a Tab run started), Delete clears the selected cells, Ctrl+Plus /
Ctrl+Minus add / remove rows, Ctrl+C / Ctrl+V copy and paste (tab-,
semicolon- or comma-separated, or pendant poses).

Enter on the last row adds no row by itself: the view waits below the table,
and the row is made when the operator types its first key (so typing exactly
the touches of a protocol leaves no blank row to save, export or count).

A value the model refuses keeps its editor open, red, with the reason as its
tooltip (:class:`PointDelegate` validates before committing); Escape gives the
old value back.
"""
from __future__ import annotations

from typing import Any

from PySide6.QtCore import QEvent, QItemSelectionModel, QModelIndex, QObject, QPersistentModelIndex, QSize, Qt, Signal
from PySide6.QtGui import QAction, QGuiApplication, QKeySequence
from PySide6.QtWidgets import (
    QAbstractItemDelegate,
    QAbstractItemView,
    QHeaderView,
    QLineEdit,
    QStyle,
    QStyledItemDelegate,
    QStyleOptionHeader,
    QTableView,
    QToolTip,
    QWidget,
)

from calib_gui.tr import tr

from ..models.cells import OUTLIER_MARK
from ..models.point_tables import PointTableModel

Index = QModelIndex | QPersistentModelIndex

#: Rows (the first and last halves) whose values set the number columns' widths.
SIZE_SAMPLE_ROWS = 40
#: Qt's header measures this many sections at each end for its size hint (each asking the model ~9 roles).
QT_HEADER_SAMPLE = 100
#: Style of an editor holding a value the cell refuses.
INVALID_EDITOR_STYLE = "QLineEdit { background: #ffd0d0; color: #5c0000; }"
_COMMIT_KEYS = (Qt.Key.Key_Return, Qt.Key.Key_Enter, Qt.Key.Key_Tab, Qt.Key.Key_Backtab)


class PointDelegate(QStyledItemDelegate):
    """Line editors that start with their text selected (typing replaces it, as in a spreadsheet) and
    that stay open, red, with the reason as tooltip, while their text is refused.

    Signals
    -------
    refused(str)
        Enter or Tab on a refused value: the message (``X [mm], row 2: 'abc' is not a number``).
    """

    refused = Signal(str)

    def setEditorData(self, editor: QWidget, index: Index) -> None:  # noqa: N802 - Qt name
        if editor.property("cellRow") is not None:
            return  # a solve finishing while the operator types must not replace the typed text
        super().setEditorData(editor, index)
        if isinstance(editor, QLineEdit):
            editor.setProperty("cellRow", index.row())
            editor.setProperty("cellColumn", index.column())
            editor.selectAll()
            editor.textEdited.connect(lambda _t, e=editor: self._unmark(e))

    def problem(self, editor: QLineEdit) -> str:
        """Why the editor's text cannot be committed ('' when it can)."""
        model = self.parent().model() if isinstance(self.parent(), QTableView) else None
        row, col = editor.property("cellRow"), editor.property("cellColumn")
        if not isinstance(model, PointTableModel) or row is None or col is None:
            return ""
        ix = model.index(int(row), int(col))
        problem = model.validate(ix, editor.text())
        return tr("{0}, row {1}: {2}").format(model.columns[ix.column()].header, ix.row() + 1, problem) if problem else ""

    def eventFilter(self, editor: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt name
        if (isinstance(editor, QLineEdit) and event.type() == QEvent.Type.KeyPress
                and event.key() in _COMMIT_KEYS):  # type: ignore[attr-defined]
            problem = self.problem(editor)
            if problem:
                editor.setStyleSheet(INVALID_EDITOR_STYLE)
                editor.setToolTip(problem)
                QToolTip.showText(editor.mapToGlobal(editor.rect().bottomLeft()), problem, editor)
                self.refused.emit(problem)
                return True  # the editor stays open on the refused text
        return super().eventFilter(editor, event)

    @staticmethod
    def _unmark(editor: QLineEdit) -> None:
        if editor.styleSheet():
            editor.setStyleSheet("")
            editor.setToolTip("")
            QToolTip.hideText()


class RowHeader(QHeaderView):
    """The vertical header, as wide as the row numbers of :data:`SIZE_SAMPLE_ROWS` rows with an outlier mark.

    Qt's header measures 200 sections for its size hint, asking the model ~9 roles each (~1,800 calls
    into Python, ~20 ms, after every change of the header's data: each new result and diagnosis of a big
    session); with more rows than that it measures :data:`SIZE_SAMPLE_ROWS` and the last row's number
    with a mark (so the columns do not move when a mark appears).
    """

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(Qt.Orientation.Vertical, parent)
        self.setSectionsClickable(True)  # as QTableView's own vertical header
        self.setHighlightSections(True)
        self._hint: QSize | None = None  # until the header's data, the rows or the font change

    def setModel(self, model: Any) -> None:  # noqa: N802 - Qt name
        super().setModel(model)
        self._hint = None
        if model is not None:
            for sig in (model.headerDataChanged, model.modelReset, model.rowsInserted, model.rowsRemoved, model.layoutChanged):
                sig.connect(self._forget_hint)

    def _forget_hint(self, *_args: Any) -> None:
        self._hint = None

    def changeEvent(self, event: QEvent) -> None:  # noqa: N802 - Qt name
        if event.type() in (QEvent.Type.FontChange, QEvent.Type.StyleChange):
            self._hint = None
        super().changeEvent(event)

    def sizeHint(self) -> QSize:  # noqa: N802 - Qt name
        m = self.model()
        n = m.rowCount() if m is not None else 0
        if n <= 2 * QT_HEADER_SAMPLE:
            return super().sizeHint()
        if self._hint is None:
            self._hint = self._measure(m, n)
        return QSize(self._hint)

    def _measure(self, m: Any, n: int) -> QSize:
        half = SIZE_SAMPLE_ROWS // 2
        display, vertical = Qt.ItemDataRole.DisplayRole, Qt.Orientation.Vertical
        texts = [str(m.headerData(r, vertical, display) or "") for r in (*range(half), *range(n - half, n))]
        texts.append(f"{OUTLIER_MARK} {n}")
        opt = QStyleOptionHeader()
        self.initStyleOption(opt)
        opt.fontMetrics = self.fontMetrics()
        opt.text = max(texts, key=opt.fontMetrics.horizontalAdvance)
        return self.style().sizeFromContents(QStyle.ContentsType.CT_HeaderSection, opt, QSize(), self)


class PointTableView(QTableView):
    """A table for keyboard-only point entry (see the module docstring).

    Signals
    -------
    message(str)
        Something to show in the status bar (a refused paste, a rejected value, an ignored rotation).
    pastLastRow()
        Enter on the last (complete) row: the view now waits to make a new row on the next
        typed key; a listener may go elsewhere instead (calling :meth:`cancel_append`).
    """

    message = Signal(str)
    pastLastRow = Signal()

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        T = QAbstractItemView.EditTrigger
        self.setEditTriggers(T.AnyKeyPressed | T.DoubleClicked | T.EditKeyPressed | T.SelectedClicked)
        self.setSelectionMode(QAbstractItemView.SelectionMode.ExtendedSelection)
        self.setAlternatingRowColors(True)
        self.setTabKeyNavigation(True)
        delegate = PointDelegate(self)
        delegate.refused.connect(self.message)
        self.setItemDelegate(delegate)
        self.setVerticalHeader(RowHeader(self))
        self.verticalHeader().setDefaultSectionSize(24)
        self.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Interactive)
        self.horizontalHeader().setStretchLastSection(True)
        self.horizontalHeader().setMinimumSectionSize(24)
        self._tab_start: int | None = None
        #: The column a new row starts in once a key is typed (Enter on the last row), else None.
        self.append_column: int | None = None
        self.add_row_action = self._action(tr("Add row"), [QKeySequence("Ctrl++"), QKeySequence("Ctrl+="), QKeySequence("Ctrl+Ins")], self.add_row)
        self.remove_rows_action = self._action(tr("Remove rows"), [QKeySequence("Ctrl+-")], self.remove_selected_rows)
        self.paste_action = self._action(tr("Paste"), [QKeySequence(QKeySequence.StandardKey.Paste)], self.paste)
        self.copy_action = self._action(tr("Copy"), [QKeySequence(QKeySequence.StandardKey.Copy)], self.copy)

    def _action(self, text: str, keys: list[QKeySequence], slot: Any) -> QAction:
        a = QAction(text, self)
        a.setShortcuts(keys)
        a.setShortcutContext(Qt.ShortcutContext.WidgetWithChildrenShortcut)
        a.triggered.connect(slot)
        self.addAction(a)
        return a

    def point_model(self) -> PointTableModel | None:
        m = self.model()
        return m if isinstance(m, PointTableModel) else None

    def setModel(self, model: Any) -> None:  # noqa: N802 - Qt name
        super().setModel(model)
        if isinstance(model, PointTableModel):
            model.editRejected.connect(self.message)
            model.editNotice.connect(self.message)
            for sig in (model.modelReset, model.rowsInserted):
                sig.connect(self.resize_columns)
            self.resize_columns()

    def resize_columns(self) -> None:
        """Number columns as wide as their widest value in :data:`SIZE_SAMPLE_ROWS` rows (at least a
        4-digit coordinate), the others as their header.

        Not ``sizeHintForColumn``: on a table not yet shown it asks every row for its data (5,000 rows:
        seconds of Python ``data()`` calls on the GUI thread).
        """
        m = self.point_model()
        if m is None:
            return
        fm = self.fontMetrics()
        n = m.rowCount()
        half = SIZE_SAMPLE_ROWS // 2
        rows = range(n) if n <= SIZE_SAMPLE_ROWS else [*range(half), *range(n - half, n)]
        # the item delegate's room around a text: the focus frame margin on each side, plus the grid line, plus 2 px
        # for the fractional advance the integer one rounds away (a 69 px "-1399.8027" was elided in 76 px)
        pad = 2 * (self.style().pixelMetric(QStyle.PixelMetric.PM_FocusFrameHMargin, None, self) + 1) + 1 + 2
        for c, col in enumerate(m.columns):
            width = fm.horizontalAdvance(col.header) + 8
            if col.kind == "number":  # as wide as the widest value typed (a 4-digit coordinate before any is)
                widest = max((fm.horizontalAdvance(m.number_text(r, c)) for r in rows), default=0)
                width = max(width, fm.horizontalAdvance("-0000.000") + 8, widest + pad)
            self.setColumnWidth(c, width)
        # room for an outlier mark beside the row number: the columns do not jump when one appears
        self.verticalHeader().setMinimumWidth(fm.horizontalAdvance(f"{OUTLIER_MARK} 99") + 6)

    def needed_width(self) -> int:
        """The width this table needs to show every column whole, with room for a vertical scroll bar."""
        header, last = self.horizontalHeader(), self.model().columnCount() - 1 if self.model() is not None else -1
        if last < 0:
            return 0
        bar = self.style().pixelMetric(QStyle.PixelMetric.PM_ScrollBarExtent)
        # the last column stretches to fill the row: count its natural width, not its stretched one
        columns = sum(self.columnWidth(c) for c in range(last)) + max(self.sizeHintForColumn(last), header.sectionSizeHint(last))
        return columns + self.verticalHeader().width() + 2 * self.frameWidth() + bar

    # -- keyboard
    def keyPressEvent(self, event: Any) -> None:  # noqa: N802 - Qt name
        key = event.key()
        editing = self.state() == QAbstractItemView.State.EditingState
        if self.append_column is not None and not editing:
            typed = event.text() and event.text().isprintable() and not event.modifiers() & (
                Qt.KeyboardModifier.ControlModifier | Qt.KeyboardModifier.AltModifier)
            if typed and self._start_appended_row():
                super().keyPressEvent(event)  # the key starts editing the new row
                return
            if key not in (Qt.Key.Key_Return, Qt.Key.Key_Enter, Qt.Key.Key_Shift):
                self.cancel_append()
        if not editing and key in (Qt.Key.Key_Return, Qt.Key.Key_Enter) and not event.modifiers() & ~Qt.KeyboardModifier.KeypadModifier:
            self.move_down()
            return
        if not editing and key in (Qt.Key.Key_Delete, Qt.Key.Key_Backspace):
            m = self.point_model()
            if m is not None:
                m.clear_cells(self.selectedIndexes() or [self.currentIndex()])
            return
        if not editing and key == Qt.Key.Key_Tab and self._tab_start is None:
            self._tab_start = self.currentIndex().column()
        elif key not in (Qt.Key.Key_Tab, Qt.Key.Key_Backtab) and event.text() == "" and key not in (Qt.Key.Key_Shift, Qt.Key.Key_Control):
            self._tab_start = None  # arrows etc. end a Tab run
        super().keyPressEvent(event)

    def closeEditor(self, editor: QWidget, hint: QAbstractItemDelegate.EndEditHint) -> None:  # noqa: N802 - Qt name
        H = QAbstractItemDelegate.EndEditHint
        if hint == H.SubmitModelCache:  # Enter in the editor
            super().closeEditor(editor, H.NoHint)
            self.move_down()
            return
        if hint == H.EditNextItem and self._tab_start is None:
            self._tab_start = self.currentIndex().column()
        super().closeEditor(editor, hint)

    def mousePressEvent(self, event: Any) -> None:  # noqa: N802 - Qt name
        self._tab_start = None
        self.cancel_append()
        super().mousePressEvent(event)

    def move_down(self) -> None:
        """Next row, in the column where the Tab run started; after the last row, wait for a typed key
        to make a new one (see the module docstring)."""
        m = self.point_model()
        cur = self.currentIndex()
        if m is None or self.append_column is not None:
            return
        row = cur.row() if cur.isValid() else -1
        col = self._tab_start if self._tab_start is not None else max(cur.column(), 0)
        self._tab_start = None
        if row + 1 >= m.rowCount():
            if m.rowCount() and m.is_blank(m.rowCount() - 1):
                self.message.emit(tr("The last row is still empty: type its values first"))
                return
            self.append_column = col
            self.clearSelection()
            self.message.emit(tr("End of the table: type to start a new row"))
            self.pastLastRow.emit()
            return
        self.set_cell(row + 1, col)

    def cancel_append(self) -> None:
        """Forget a pending new row (Enter on the last row, then something other than typing)."""
        self.append_column = None

    def _start_appended_row(self) -> bool:
        m = self.point_model()
        col, self.append_column = self.append_column, None
        if m is None or col is None:
            return False
        m.insertRows(m.rowCount(), 1)
        self.set_cell(m.rowCount() - 1, col)
        return True

    def set_cell(self, row: int, col: int) -> None:
        m = self.model()
        if m is None or not (0 <= row < m.rowCount()):
            return
        ix = m.index(row, min(col, m.columnCount() - 1))
        self.setCurrentIndex(ix)
        self.selectionModel().select(ix, QItemSelectionModel.SelectionFlag.ClearAndSelect)
        self.scrollTo(ix)

    def add_row(self) -> None:
        """Ctrl+Plus: a new row below the current one (at the end when none is current)."""
        m = self.point_model()
        if m is None:
            return
        cur = self.currentIndex()
        row = cur.row() + 1 if cur.isValid() else m.rowCount()
        m.insertRows(row, 1)
        self.set_cell(row, 0 if not cur.isValid() else cur.column())

    def remove_selected_rows(self) -> None:
        """Ctrl+Minus: remove the rows of the selection (or the current row)."""
        m = self.point_model()
        if m is None:
            return
        rows = {i.row() for i in self.selectedIndexes()} or ({self.currentIndex().row()} if self.currentIndex().isValid() else set())
        if rows:
            m.remove_rows(sorted(rows))
            self.set_cell(min(min(rows), m.rowCount() - 1), max(self.currentIndex().column(), 0))

    def paste(self) -> None:
        m = self.point_model()
        if m is None:
            return
        cur = self.currentIndex()
        top, left = (cur.row(), cur.column()) if cur.isValid() else (m.rowCount(), 0)
        if self.append_column is not None:  # Enter on the last row, then Ctrl+V: into a new row
            top, left = m.rowCount(), self.append_column
            self.cancel_append()
        problem = m.paste_text(QGuiApplication.clipboard().text(), top, left)
        if problem:
            self.message.emit(problem)

    def copy(self) -> None:
        m = self.point_model()
        if m is not None:
            QGuiApplication.clipboard().setText(m.copy_text(self.selectedIndexes()))


__all__ = ["PointDelegate", "PointTableView", "RowHeader"]
