"""What the tabs share: small widget helpers and the diagnostics side column (results + diagnostics panel)."""
from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PySide6.QtCore import Qt, QTimer
from PySide6.QtGui import QAction, QKeySequence, QShortcut
from PySide6.QtWidgets import (
    QLabel,
    QTabWidget,
    QToolButton,
    QVBoxLayout,
    QWidget,
)

from calib_gui.tr import QT_TR_NOOP, tr

from ..controller import SessionController
from ..views.point_table import PointTableView


def button(action: QAction, parent: QWidget) -> QToolButton:
    b = QToolButton(parent)
    b.setDefaultAction(action)
    b.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextOnly)
    return b


def enter_table(view: PointTableView) -> None:
    view.setFocus()
    model = view.model()
    if model is not None and model.rowCount() == 0:
        model.insertRows(0, 1)
    if model is not None and not view.currentIndex().isValid() and model.rowCount():
        view.set_cell(0, 0)


def labelled(text: str, widget: QWidget, parent: QWidget) -> QLabel:
    lab = QLabel(text, parent)
    lab.setBuddy(widget)
    return lab


def select_row(view: PointTableView, row: int, focus: bool) -> bool:
    """Make ``row`` of ``view`` current (on its residual cell), scrolled into sight."""
    m = view.point_model()
    if m is None or not 0 <= row < m.rowCount():
        return False
    view.set_cell(row, m.column_of("residual"))
    if focus:
        view.setFocus()
    return True


def table_tabs(tabs: QTabWidget, n: int, name: str, model: Callable[[int, PointTableView], Any],
               resized: Callable[[], None], created: Callable[[PointTableView], None]) -> list[PointTableView]:
    """Make ``tabs`` hold ``n`` touch tables again (the old ones deleted): table ``k`` is named ``f"{name}{k}"`` and
    shows ``model(k, view)``; ``resized`` is called (on the next event-loop turn) when its columns change width,
    ``created`` with each new table (the window wires it).  No ``currentChanged`` while they are made."""
    tabs.blockSignals(True)
    while tabs.count():
        w = tabs.widget(0)
        tabs.removeTab(0)
        w.deleteLater()
    views = []
    for k in range(n):
        view = PointTableView(tabs)
        view.setObjectName(f"{name}{k}")
        view.setModel(model(k, view))
        tabs.addTab(view, "")
        view.horizontalHeader().sectionResized.connect(lambda *_: QTimer.singleShot(0, resized))
        views.append(view)
        created(view)
    tabs.blockSignals(False)
    return views


class DiagnosticsSide:
    """The right column of a tab: the results, and a diagnostics panel fed from the controller."""

    ctl: SessionController
    side_tabs: QTabWidget
    diagnostics: QWidget | None
    _diag_title: str

    def _diagnostics_prefix(self) -> str | None:  # pragma: no cover - per tab
        raise NotImplementedError

    def select_touch(self, where: str, focus: bool = False) -> bool:  # pragma: no cover - per tab
        raise NotImplementedError

    def set_diagnostics_panel(self, panel: QWidget | None, title: str = QT_TR_NOOP("Diagnostics")) -> None:
        """Put ``panel`` (e.g. :class:`calib_gui.panels.diagnostics.DiagnosticsPanel`) beside the results.

        It becomes a second tab of the right column (replacing an earlier one);
        None removes it.  A panel with ``set_diagnostics`` is fed by this tab
        (see the module docstring); any other widget just gets the room.
        """
        old = self.diagnostics
        if old is not None:
            self.side_tabs.removeTab(self.side_tabs.indexOf(old))
            if hasattr(old, "set_diagnostics"):
                for sig, slot in ((old.touchActivated, self._diag_touch_focus), (old.touchClicked, self._diag_touch)):
                    try:
                        sig.disconnect(slot)
                    except (RuntimeError, TypeError):
                        pass
            old.setParent(None)
        self.diagnostics = panel
        self._diag_title = tr(title)
        if panel is not None:
            self.side_tabs.addTab(panel, tr(title))
            if hasattr(panel, "set_diagnostics"):
                panel.touchActivated.connect(self._diag_touch_focus)
                panel.touchClicked.connect(self._diag_touch)
                self.show_diagnostics()

    def _finish_setup(self, split: QWidget, table_shortcuts: int) -> None:
        """Common end of a touch tab's construction: layout, Alt+1..N into the tables, signals, first sync."""
        lay = QVBoxLayout(self)  # type: ignore[arg-type]
        lay.setContentsMargins(4, 4, 4, 4)
        lay.addWidget(split)
        for k in range(table_shortcuts):
            sc = QShortcut(QKeySequence(f"Alt+{k + 1}"), self, context=Qt.ShortcutContext.WidgetWithChildrenShortcut)  # type: ignore[call-overload]
            sc.activated.connect(lambda k=k: self.focus_table(k))
        self.ctl.sessionChanged.connect(self.sync)
        self.ctl.diagnosticsChanged.connect(self.show_diagnostics)
        self.ctl.sessionReplaced.connect(self._forget_diagnostics)
        self.sync()

    def _forget_diagnostics(self) -> None:
        """Another session was loaded: the old diagnostics go at once (the new ones follow)."""
        self.show_diagnostics(keep=False)

    def _diag_touch(self, where: str) -> None:
        self.select_touch(where, focus=False)

    def _diag_touch_focus(self, where: str) -> None:
        self.select_touch(where, focus=True)

    def show_diagnostics(self, _diag: Any = None, keep: bool = True) -> None:
        """Give the panel the controller's diagnostics of this tab's part.

        While new ones are on their way (after an edit that moved rows) the
        panel keeps what it shows, unless ``keep`` is False.
        """
        panel = self.diagnostics
        if panel is None or not hasattr(panel, "set_diagnostics"):
            return
        diag = self.ctl.diagnostics
        prefix = self._diagnostics_prefix()
        pending = self.ctl.diagnostics_pending
        if keep and diag is None and pending and prefix is not None and panel.diagnostics is not None:
            return  # no flicker: the old ones stay until the new ones come
        if prefix is None or (diag is not None and not any(c.where == prefix for c in diag.consistency)):
            diag = None  # nothing of this part was solved, so nothing was diagnosed
        if self.ctl.diagnostics_error:
            empty = self.ctl.diagnostics_error
        elif prefix is None:
            empty = tr("Nothing to diagnose here yet.")
        else:
            empty = tr("Diagnosing\u2026") if pending else tr("No diagnostics: this part is not solved (see Results).")
        panel.empty.setText(empty)
        panel.set_diagnostics(diag, prefix=prefix or "", session=self.ctl.session)
        n = 0
        if diag is not None and prefix is not None:
            n = sum(1 for t in diag.touches_of(prefix) if t.outlier)
        i = self.side_tabs.indexOf(panel)
        self.side_tabs.setTabText(i, self._diag_title + (f" \u26a0 {n}" if n else ""))
        self.side_tabs.setTabToolTip(i, f"{n} outlier{'s' if n != 1 else ''} among the touches" if n else "")


__all__ = ["DiagnosticsSide", "button", "enter_table", "labelled", "select_row"]
