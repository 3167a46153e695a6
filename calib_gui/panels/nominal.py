"""The positioner's deviation from nominal: a grid that reflows to the width of the results pane.

Wide enough, it is a table: a header row, then one row per quantity (name,
nominal, tolerance, deviation, result).  In a narrower pane (the positioner
tab at 1280x800 leaves the results ~260 px) each quantity becomes a block:
its name over four labelled rows.  Every value stays whole and nothing scrolls
sideways; a table widget there scrolled alone and hid its last row under the
scroll bar.
"""
from __future__ import annotations

from collections.abc import Sequence

from PySide6.QtCore import QSize
from PySide6.QtGui import QColor, QFont, QPalette, QResizeEvent
from PySide6.QtWidgets import QGridLayout, QLabel, QLayout, QLineEdit, QWidget

from calib_gui.tr import QT_TR_NOOP, tr

__all__ = ["NOMINAL_COLUMNS", "NominalGrid"]

#: The actual values are in "Link geometry" just above (and in each deviation's tooltip).
NOMINAL_COLUMNS = (QT_TR_NOOP("Nominal"), QT_TR_NOOP("Tolerance"), QT_TR_NOOP("Deviation"), QT_TR_NOOP("Result"))


class NominalGrid(QWidget):
    """For each ``(key, label)`` of ``quantities``: a nominal and a tolerance edit, the deviation and the verdict.

    ``nominal_edits``, ``tolerance_edits``, ``deviations`` and ``results`` hold the widgets by key; the panel
    fills them.  :attr:`wide` says which arrangement is shown.
    """

    def __init__(self, quantities: Sequence[tuple[str, str]], parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.grid = QGridLayout(self)
        self.grid.setContentsMargins(0, 0, 0, 0)
        # the grid must not hold the widget at the table's width: the width decides the arrangement
        self.grid.setSizeConstraint(QLayout.SizeConstraint.SetNoConstraint)
        self.quantities = list(quantities)
        self.headers = [QLabel(tr(c), self) for c in NOMINAL_COLUMNS]
        bold = QFont(self.font())
        bold.setBold(True)
        self.names: dict[str, QLabel] = {}
        #: Per quantity, the labels of its block in the narrow arrangement (the headers' words).
        self.captions: dict[str, list[QLabel]] = {}
        self.nominal_edits: dict[str, QLineEdit] = {}
        self.tolerance_edits: dict[str, QLineEdit] = {}
        self.deviations: dict[str, QLabel] = {}
        self.results: dict[str, QLabel] = {}
        for key, label in self.quantities:
            self.names[key] = QLabel(tr(label), self)
            self.captions[key] = [QLabel(tr(c), self) for c in NOMINAL_COLUMNS]
            for c in self.captions[key]:
                c.setStyleSheet("color: #555555;")
            self.nominal_edits[key] = QLineEdit(self)
            self.tolerance_edits[key] = QLineEdit(self)
            self.deviations[key] = QLabel(self)
            self.results[key] = QLabel(self)
        for header in self.headers:
            header.setFont(bold)
        self.wide: bool | None = None
        self._arrange(True)

    def set_edit_width(self, width: int) -> None:
        """Give every nominal and tolerance edit ``width`` px."""
        for edit in (*self.nominal_edits.values(), *self.tolerance_edits.values()):
            edit.setFixedWidth(width)
        self.wide = None
        self._arrange(self.width() >= self.wide_width())

    def set_result(self, key: str, text: str, tip: str = "", background: QColor | None = None) -> None:
        """Show the verdict of ``key`` (its background coloured, or the widget's own)."""
        label = self.results[key]
        label.setText(text)
        label.setToolTip(tip)
        palette = QPalette(self.palette())
        if background is not None:
            palette.setColor(QPalette.ColorRole.Window, background)
        label.setPalette(palette)
        label.setAutoFillBackground(background is not None)
        self._text_changed()

    def set_deviation(self, key: str, text: str, tip: str = "") -> None:
        self.deviations[key].setText(text)
        self.deviations[key].setToolTip(tip)
        self._text_changed()

    def background(self, key: str) -> QColor:
        """The background the verdict of ``key`` is shown on."""
        return self.results[key].palette().color(QPalette.ColorRole.Window)

    def _columns(self) -> list[list[QWidget]]:
        """The widgets of each column of the wide arrangement, header first (the names' column has none)."""
        keys = [k for k, _ in self.quantities]
        return [[self.names[k] for k in keys],
                *[[self.headers[c]] + [w[k] for k in keys]
                  for c, w in enumerate((self.nominal_edits, self.tolerance_edits, self.deviations, self.results))]]

    @staticmethod
    def _hint(widget: QWidget) -> int:
        """The width ``widget`` takes: its fixed width, else its size hint (an edit's hint ignores a fixed width)."""
        if widget.minimumWidth() == widget.maximumWidth():
            return widget.minimumWidth()
        return widget.sizeHint().width()

    def wide_width(self) -> int:
        """The width the table arrangement needs to show every value whole."""
        spacing = self.grid.horizontalSpacing()
        columns = self._columns()
        return sum(max(self._hint(w) for w in col) for col in columns) + spacing * (len(columns) - 1)

    def narrow_width(self) -> int:
        """The width the block arrangement needs."""
        captions = max(c.sizeHint().width() for cs in self.captions.values() for c in cs)
        values = max(self._hint(w) for d in (self.nominal_edits, self.tolerance_edits, self.deviations, self.results)
                     for w in d.values())
        names = max(n.sizeHint().width() for n in self.names.values())
        return max(names, captions + self.grid.horizontalSpacing() + values)

    def _arrange(self, wide: bool) -> None:
        if wide == self.wide:
            return
        self.wide = wide
        g = self.grid
        for w in self.findChildren(QWidget):
            g.removeWidget(w)
        for header in self.headers:
            header.setVisible(wide)
        for key, _ in self.quantities:
            for c in self.captions[key]:
                c.setVisible(not wide)
        widgets = (self.nominal_edits, self.tolerance_edits, self.deviations, self.results)
        if wide:
            for c, header in enumerate(self.headers):
                g.addWidget(header, 0, c + 1)
            for r, (key, _) in enumerate(self.quantities, start=1):
                g.addWidget(self.names[key], r, 0)
                for c, w in enumerate(widgets):
                    g.addWidget(w[key], r, c + 1)
            g.setColumnStretch(2, 0)
            g.setColumnStretch(5, 1)
        else:
            row = 0
            for key, _ in self.quantities:
                g.addWidget(self.names[key], row, 0, 1, 2)
                for c, w in enumerate(widgets):
                    g.addWidget(self.captions[key][c], row + 1 + c, 0)
                    g.addWidget(w[key], row + 1 + c, 1)
                row += 1 + len(widgets)
            g.setColumnStretch(5, 0)
            g.setColumnStretch(2, 1)  # the values stay beside their captions; the room left is on the right
        for key, _ in self.quantities:
            self.names[key].setFont(self.headers[0].font() if not wide else self.font())
        self.updateGeometry()

    def _text_changed(self) -> None:
        """A value's width may decide the arrangement: look again."""
        self.updateGeometry()
        if self.wide and self.width() < self.wide_width():
            self._arrange(False)

    def minimumSizeHint(self) -> QSize:  # noqa: N802 - Qt's name
        return QSize(self.narrow_width(), self.grid.minimumSize().height())

    def sizeHint(self) -> QSize:  # noqa: N802 - Qt's name
        return QSize(self.wide_width(), self.grid.sizeHint().height())

    def resizeEvent(self, event: QResizeEvent) -> None:  # noqa: N802 - Qt's name
        self._arrange(event.size().width() >= self.wide_width())
        super().resizeEvent(event)
