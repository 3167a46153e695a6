"""The main window's File jobs: new, open (a CSV is imported instead), save, save as, import points, recent files.

:class:`SessionFiles` is a mixin of :class:`~calib_gui.main_window.MainWindow`
(it uses the window's ``ctl``, ``settings``, ``tabs``, ``positioner_tab``,
``recent_menu``, ``current_view`` and ``show_status``).  A save over a file
someone else changed meanwhile goes to
:func:`calib_gui.dialogs.changed_on_disk.save_changed_on_disk`; a session
with bad touch values opens with them marked (:func:`calib_gui.models.marks.open_marked`).
"""
from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from PySide6.QtCore import QT_TR_NOOP, QSettings
from PySide6.QtWidgets import QFileDialog, QMessageBox, QWidget

from calib_gui.core_text import error_text
from calib_gui.tr import tr
from core.errors import BaseCalError

from ..controller import FileChangedError, SessionController
from ..dialogs import changed_on_disk
from ..models.marks import open_marked

__all__ = ["MAX_RECENT", "OPEN_FILTER", "POINTS_FILTER", "SESSION_FILTER", "SessionFiles"]

MAX_RECENT = 8
SESSION_FILTER = QT_TR_NOOP("BaseCal sessions (*.yaml *.yml);;All files (*)")
POINTS_FILTER = QT_TR_NOOP("Point files (*.csv *.txt);;All files (*)")
OPEN_FILTER = QT_TR_NOOP("BaseCal sessions (*.yaml *.yml);;Point files (*.csv *.txt);;All files (*)")


class SessionFiles:
    """File > New / Open / Open Recent / Save / Save As / Import points, for the main window this is mixed into."""

    ctl: SessionController
    settings: QSettings
    tabs: Any
    positioner_tab: Any
    recent_menu: Any
    show_status: Callable[[str], None]
    current_view: Callable[[], Any]

    def _me(self) -> QWidget:
        return self  # type: ignore[return-value]  # the QMainWindow this mixin is part of

    def _start_dir(self) -> str:
        return str(self.ctl.path.parent) if self.ctl.path else str(self.settings.value("last_dir", ""))

    def maybe_save(self) -> bool:
        """Ask about unsaved changes; True when it is fine to go on."""
        if not self.ctl.dirty:
            return True
        name = self.ctl.path.name if self.ctl.path else tr("the new session")
        B = QMessageBox.StandardButton
        answer = QMessageBox.question(self._me(), tr("Unsaved changes"), tr("Save the changes to {0}?").format(name),
                                      B.Save | B.Discard | B.Cancel, B.Save)
        if answer == B.Save:
            return self.save()
        return answer == B.Discard

    def new_session(self) -> None:
        if self.maybe_save():
            self.ctl.new()

    def open_dialog(self) -> None:
        """Open a session (or import a CSV point file into the current axis)."""
        path, _ = QFileDialog.getOpenFileName(self._me(), tr("Open session"), self._start_dir(), tr(OPEN_FILTER))
        if path:
            self.open_path(path)

    def open_path(self, path: str | Path, ask: bool = True) -> bool:
        """Open a session file (a CSV is imported into the current axis instead)."""
        p = Path(path)
        if p.suffix.lower() in (".csv", ".txt"):
            return self.import_csv(p)
        if ask and not self.maybe_save():
            return False
        try:
            self.ctl.open(p)
        except BaseCalError as exc:
            if not open_marked(self.ctl, p, self.show_status):  # bad touch values: open them marked
                self.show_status(error_text(exc))
                QMessageBox.critical(self._me(), tr("Cannot open"), error_text(exc))
                return False
        self._add_recent(p)
        self.settings.setValue("last_dir", str(p.resolve().parent))
        return True

    def save(self) -> bool:
        if self.ctl.path is None:
            return self.save_as()
        return self._save_to(self.ctl.path)

    def save_as(self) -> bool:
        start = str(self.ctl.path) if self.ctl.path else str(Path(str(self.settings.value("last_dir", ""))) / "session.yaml")
        path, _ = QFileDialog.getSaveFileName(self._me(), tr("Save session as"), start, tr(SESSION_FILTER))
        if not path:
            return False
        if not Path(path).suffix:
            path += ".yaml"
        return self._save_to(Path(path))

    def _save_to(self, path: Path) -> bool:
        try:
            self.ctl.save(path)
        except FileChangedError:  # someone else saved it meanwhile: the operator decides
            return changed_on_disk.save_changed_on_disk(self._me(), path)
        except BaseCalError as exc:
            self.show_status(tr("Save failed: {0}").format(error_text(exc)))
            QMessageBox.critical(self._me(), tr("Save failed"), tr("{0}\n\nNothing was lost: the session is still open, and the old file is unchanged.").format(error_text(exc)))
            return False
        self._add_recent(path)
        self.settings.setValue("last_dir", str(path.resolve().parent))
        return True

    def import_dialog(self) -> None:
        path, _ = QFileDialog.getOpenFileName(self._me(), tr("Import points"), self._start_dir(), tr(POINTS_FILTER))
        if path:
            self.import_csv(Path(path))

    def import_csv(self, path: Path) -> bool:
        """Append the touches of a CSV point file to the current axis table (else the first positioner's first axis)."""
        view = self.current_view()
        model = view.point_model() if view is not None else None
        if model is None or model.ref.kind != "axis":
            view = self.positioner_tab.views[0] if self.positioner_tab.views else None
            model = view.point_model() if view is not None else None
        if model is None:
            self.show_status(tr("Add a positioner first: points are imported into an axis table"))
            return False
        try:
            self.ctl.import_points_csv(path, model.ref)
        except BaseCalError as exc:
            self.show_status(error_text(exc))
            QMessageBox.warning(self._me(), tr("Cannot import points"), error_text(exc))
            return False
        self.tabs.setCurrentWidget(self.positioner_tab)
        return True

    def recent_files(self) -> list[str]:
        """The recently opened session files, newest first."""
        value = self.settings.value("recent", [])
        if isinstance(value, str):
            value = [value]
        return [str(v) for v in (value or [])]

    def _add_recent(self, path: Path) -> None:
        p = str(Path(path).resolve())
        recent = [p] + [r for r in self.recent_files() if r != p]
        self.settings.setValue("recent", recent[:MAX_RECENT])

    def _fill_recent(self) -> None:
        self.recent_menu.clear()
        recent = self.recent_files()
        for i, p in enumerate(recent):
            a = self.recent_menu.addAction(f"&{i + 1} {Path(p).name.replace('&', '&&')}")  # '&' would be a mnemonic
            a.setToolTip(p)
            a.triggered.connect(lambda _c=False, p=p: self.open_path(p))
        self.recent_menu.setEnabled(bool(recent))
