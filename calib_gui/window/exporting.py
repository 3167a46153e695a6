"""The main window's Export jobs: one-click export (Ctrl+E), Export To, and the 3-D picture for the report.

:class:`Exporting` is a mixin of :class:`~calib_gui.main_window.MainWindow`
(it uses the window's ``ctl``, ``settings``, ``operator_edit``, ``view3d``,
``flush`` and ``show_status``, and sets ``last_export`` and ``export_dialog``).
Export asks nothing: it writes a new bundle folder
(:func:`core.export.bundle.export_bundle`) under ``<session folder>/exports``
or under the folder chosen once with Export To.  A calibration marked FAIL is
written without controller files; the operator may then export them anyway,
their headers saying FAIL.
"""
from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from PySide6.QtCore import QSettings, QSize
from PySide6.QtWidgets import QMessageBox, QWidget

from calib_gui.core_text import error_text, shown
from calib_gui.tr import tr
from core.errors import BaseCalError
from core.export.bundle import export_bundle

from ..controller import SessionController
from ..dialogs.export import ExportDoneDialog, export_folder, export_results, view_png

__all__ = ["SNAPSHOT_SIZE", "Exporting"]

#: Size of the 3-D picture put into the exported report (OpenGL view only).
SNAPSHOT_SIZE = QSize(1200, 800)


class Exporting:
    """Export and Export To for the main window this is mixed into."""

    ctl: SessionController
    settings: QSettings
    operator_edit: Any
    view3d: Any
    last_export: Any
    export_dialog: ExportDoneDialog | None
    show_status: Callable[[str], None]
    flush: Callable[[], None]

    def _me(self) -> QWidget:
        return self  # type: ignore[return-value]  # the QMainWindow this mixin is part of

    def export_folder(self, ask: bool = False) -> Path | None:
        """Where Export writes its bundle folders (see :func:`calib_gui.dialogs.export.export_folder`)."""
        return export_folder(self._me(), self.settings, self.ctl.path, ask)

    @property
    def operator(self) -> str:
        """The operator's name for the record ("" for none: the session's own ``operator`` is used)."""
        return self.operator_edit.text().strip()

    def snapshot_png(self) -> bytes | None:
        """PNG of the OpenGL 3-D view for the report; None without OpenGL (the report draws projections)."""
        view = self.view3d
        if view is None or not getattr(view, "uses_gl", False) or not hasattr(view, "grab_image"):
            return None
        self.flush()
        return view_png(view, SNAPSHOT_SIZE)

    def export(self, ask: bool = False) -> Any:
        """One-click export: a new timestamped bundle folder (see :meth:`export_folder`)."""
        dest = self.export_folder(ask)
        if dest is None:
            return None
        out = export_results(self._me(), self.ctl, dest, self.operator, self.snapshot_png, self.show_status)
        if out is not None and out.withheld:  # marked FAIL: the record is written, the controller files are not
            out = self._export_failed_anyway(out, dest)
        if out is not None:
            self.last_export = out
            if self.export_dialog is not None:
                self.export_dialog.close()
            errors = len(self.ctl.results.errors) if self.ctl.results is not None else 0
            self.export_dialog = ExportDoneDialog(out, errors, self._me())
            self.export_dialog.show()
        return out

    def _export_failed_anyway(self, out: Any, dest: Path) -> Any:
        """After an export marked FAIL: ask whether to export the controller files too (headers saying FAIL)."""
        B = QMessageBox.StandardButton
        question = tr("{0}.\n\nThe record is in {1}, without controller files. Export again with the controller files "
                      "(their headers say FAIL)?").format(shown(out.verdict.header), out.folder)
        if QMessageBox.question(self._me(), tr("Calibration marked FAIL"), question, B.Yes | B.No, B.No) != B.Yes:
            return out
        try:
            out = export_bundle(self.ctl.session, self.ctl.solve_for_export(), dest, self.ctl.path,
                                operator=self.operator or None, snapshot_png=self.snapshot_png(), force=True)
        except (BaseCalError, OSError) as exc:
            QMessageBox.critical(self._me(), tr("Export failed"), error_text(exc))
            return None
        self.show_status(tr("Exported {0} files to {1}, controller files marked FAIL").format(len(out.files), out.folder))
        return out
