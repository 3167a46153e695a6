"""Export from the window: where the bundle goes (asking only when it must), the 3-D picture, the export itself.

The bundle is :func:`core.export.bundle.export_bundle`, exactly what
``basecal export`` writes; the window adds the folder question, the
operator's name and (with OpenGL) a picture of its 3-D view.
"""
from __future__ import annotations

import logging
from collections.abc import Callable
from pathlib import Path
from typing import Any

from PySide6.QtCore import QBuffer, QByteArray, QIODevice, QSettings, QSize, Qt, QUrl
from PySide6.QtGui import QDesktopServices
from PySide6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QFileDialog,
    QLabel,
    QListWidget,
    QMessageBox,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

from calib_gui.core_text import error_text, shown
from calib_gui.tr import tr
from core.errors import BaseCalError
from core.export.bundle import export_bundle

from ..controller import SessionController

_log = logging.getLogger(__name__)

#: Folder under the session's folder that Export writes into (unless another was chosen).
EXPORTS_FOLDER = "exports"


def _export_key(path: Path | None) -> str:
    return "export/dir/" + (str(path.resolve()).replace("/", "|") if path else "untitled")


def export_folder(parent: QWidget, settings: QSettings, path: Path | None, ask: bool = False) -> Path | None:
    """Where Export writes its bundle folders for the session file ``path`` (None: the operator cancelled the question).

    A folder chosen with Export To is remembered per session file; else a
    saved session exports into ``<session folder>/exports`` without a
    question, and an unsaved one asks once (the answer is remembered for
    every unsaved session).
    """
    key = _export_key(path)
    remembered = str(settings.value(key, "") or "")
    if not ask and remembered:
        return Path(remembered)
    if not ask and path is not None:
        return path.resolve().parent / EXPORTS_FOLDER
    start = remembered or (str(path.resolve().parent) if path else str(settings.value("last_dir", "")))
    chosen = QFileDialog.getExistingDirectory(parent, tr("Export results into"), start)
    if not chosen:
        return None
    settings.setValue(key, chosen)
    return Path(chosen)


def view_png(view: Any, size: QSize) -> bytes | None:
    """PNG bytes of ``view.grab_image(size)`` (None when the grab fails or is empty)."""
    try:
        image = view.grab_image(size)
    except Exception as exc:  # noqa: BLE001 - the export goes on without the picture
        _log.warning("3D snapshot failed: %s", exc)
        return None
    if image is None or image.isNull():
        return None
    data = QByteArray()
    buffer = QBuffer(data)
    buffer.open(QIODevice.OpenModeFlag.WriteOnly)
    ok = image.save(buffer, "PNG")
    buffer.close()
    return bytes(data.data()) if ok else None


def export_results(parent: QWidget, ctl: SessionController, dest: Path, operator: str,
                   snapshot_png: Callable[[], bytes | None], show_status: Callable[[str], None]) -> Any:
    """Solve for export and write a new bundle folder into ``dest``; the bundle, or None (the status line says why)."""
    results = ctl.solve_for_export()
    if results is None:
        show_status(tr("Export failed: nothing solved ({0})").format(ctl.error))
        return None
    try:
        out = export_bundle(ctl.session, results, dest, ctl.path, operator=operator or None, snapshot_png=snapshot_png())
    except (BaseCalError, OSError) as exc:
        show_status(tr("Export failed: {0}").format(error_text(exc)))
        QMessageBox.critical(parent, tr("Export failed"), error_text(exc))
        return None
    n = len(out.files)
    text = (tr("Exported {0} files to {1}") if n != 1 else tr("Exported {0} file to {1}")).format(n, out.folder)
    if results.errors:
        text += " " + tr("(with {0} error(s))").format(len(results.errors))
    if out.warnings:
        text += " \u2014 " + "; ".join(shown(w) for w in out.warnings)
    show_status(text)
    return out


class ExportDoneDialog(QDialog):
    """What an export wrote: the folder, every file in it, the warnings, and an Open folder button.

    Non-modal: the operator can leave it open while going on; the status line
    says the same in one line.
    """

    def __init__(self, out: Any, errors: int = 0, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("exportDoneDialog")
        self.setWindowTitle(tr("Export written"))
        self.folder = Path(out.folder)
        lay = QVBoxLayout(self)
        n = len(out.files)
        head = QLabel(tr("{0} files written into the new folder:").format(n) if n != 1 else tr("1 file written into the new folder:"), self)
        lay.addWidget(head)
        self.folder_label = QLabel(str(self.folder), self)
        self.folder_label.setObjectName("exportFolder")
        self.folder_label.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.folder_label.setWordWrap(True)
        self.folder_label.setStyleSheet("font-weight: bold;")
        lay.addWidget(self.folder_label)
        self.files = QListWidget(self)
        self.files.setObjectName("exportFiles")
        for f in out.files:
            p = Path(f)
            try:
                name = str(p.relative_to(self.folder))
            except ValueError:
                name = str(p)
            self.files.addItem(name)
        lay.addWidget(self.files, 1)
        notes = []
        if errors:
            notes.append(tr("The results had {0} error(s): see the report.").format(errors))
        notes += [shown(w) for w in out.warnings]
        self.notes = QLabel("\n".join(notes), self)
        self.notes.setWordWrap(True)
        self.notes.setStyleSheet("color: #7a4f00;")
        self.notes.setVisible(bool(notes))
        lay.addWidget(self.notes)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close, self)
        self.open_button = QPushButton(tr("&Open folder"), self)
        self.open_button.setObjectName("openExportFolder")
        self.open_button.setToolTip(tr("Show the new folder in the desktop's file manager"))
        buttons.addButton(self.open_button, QDialogButtonBox.ButtonRole.ActionRole)
        self.open_button.clicked.connect(self.open_folder)
        buttons.rejected.connect(self.reject)
        lay.addWidget(buttons)
        self.resize(560, 380)

    def open_folder(self) -> bool:
        """Open the bundle folder with the desktop (``QDesktopServices.openUrl``)."""
        return bool(QDesktopServices.openUrl(QUrl.fromLocalFile(str(self.folder))))


__all__ = ["EXPORTS_FOLDER", "ExportDoneDialog", "export_folder", "export_results", "view_png"]
