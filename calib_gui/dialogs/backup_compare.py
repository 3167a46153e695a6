"""Compare with controller backup: the controller's current frames next to the new calibration, before writing.

The comparison is :func:`core.export.controller_files.compare_with_backup`, the one
``basecal export --backup`` prints: per frame the current and the new origin, the
translation (mm) and rotation (deg) differences, each also in units of the new
result's sigma, and the verdict ("unchanged within 2 sigma" / "moved 2.30 mm, 7.0
sigma").  Nothing is written until the operator chooses *Export with patched
backup*; then the bundle gets ``backup-patched/`` copies and their ``.diff``.
"""
from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from PySide6.QtCore import Qt
from PySide6.QtGui import QColor
from PySide6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QFileDialog,
    QHeaderView,
    QLabel,
    QMessageBox,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from calib_gui.core_text import error_text
from calib_gui.tr import tr
from core.errors import BaseCalError
from core.export.bundle import export_bundle
from core.export.controller_files import BackupComparison, compare_with_backup

#: Table columns of the comparison.
COLUMNS = ("Backup file", "Robot", "Frame", "Matched by", "Current X Y Z (mm)", "New X Y Z (mm)",
           "Moved (mm)", "Turned (deg)", "Sigmas", "Verdict")
MOVED_BG = QColor("#f6c0c0")
SAME_BG = QColor("#c8efc8")


def comparison_rows(comparisons: Sequence[BackupComparison]) -> list[list[str]]:
    """One row of :data:`COLUMNS` per calibrated frame of each backup file, then one per unmatched entry."""
    rows: list[list[str]] = []
    for c in comparisons:
        name = Path(c.file.path).name
        for m in c.matches:
            new = " ".join(f"{v:.3f}" for v in m.frame.transform[:3, 3])
            if m.entry is None or m.difference is None:
                rows.append([name, c.robot, m.frame.name, "", "", new, "", "", "", "not in the backup"])
                continue
            d = m.difference
            cur = " ".join(f"{v:.3f}" for v in m.entry.transform[:3, 3])
            k = d.sigmas
            rows.append([name, c.robot, m.frame.name, m.how, cur, new, f"{d.translation_mm:.3f}", f"{d.rotation_deg:.4f}",
                         "" if k is None else f"{k:.1f}", d.verdict])
        for e in c.unmatched_backup:
            rows.append([name, c.robot, getattr(e, "key", str(e)), "", "", "", "", "", "", "in the backup only (not calibrated)"])
    return rows


class BackupCompareDialog(QDialog):
    """The comparison table; ``accepted`` means: export with these backups patched."""

    def __init__(self, comparisons: Sequence[BackupComparison], parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle(tr("Compare with controller backup"))
        self.comparisons = list(comparisons)
        rows = comparison_rows(self.comparisons)
        layout = QVBoxLayout(self)
        moved = sum(1 for r in rows if r[-1].startswith("moved"))
        self.summary = QLabel(tr("{n} frames compared, {m} moved beyond 2 sigma. Nothing is written until you export.")
                              .format(n=sum(1 for r in rows if r[3]), m=moved), self)
        layout.addWidget(self.summary)
        self.table = QTableWidget(len(rows), len(COLUMNS), self)
        self.table.setHorizontalHeaderLabels(list(COLUMNS))
        self.table.setEditTriggers(QTableWidget.EditTrigger.NoEditTriggers)
        for r, row in enumerate(rows):
            for c, text in enumerate(row):
                item = QTableWidgetItem(text)
                if c == len(COLUMNS) - 1 and text:
                    item.setBackground(MOVED_BG if text.startswith("moved") else SAME_BG if text.startswith("unchanged") else QColor())
                if c in (6, 7, 8):
                    item.setTextAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
                self.table.setItem(r, c, item)
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        layout.addWidget(self.table)
        buttons = QDialogButtonBox(self)
        self.export_button = buttons.addButton(tr("Export with patched backup"), QDialogButtonBox.ButtonRole.AcceptRole)
        buttons.addButton(QDialogButtonBox.StandardButton.Close)
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        layout.addWidget(buttons)
        self.resize(min(1400, 160 + 110 * len(COLUMNS)), min(700, 160 + 26 * max(len(rows), 4)))


def choose_backup(parent: QWidget, start: str = "") -> list[str]:
    """Backup files, or (when none are chosen) a backup folder; empty when the operator cancels."""
    files, _ = QFileDialog.getOpenFileNames(parent, tr("Controller backup files (or cancel to pick a folder)"), start,
                                            "Controller files (*.dat *.cfg *.mod *.modx *.sys *.ls *.LS *.va *.VA *.cnd *.CND "
                                            "*.script);;All files (*)")
    if files:
        return files
    folder = QFileDialog.getExistingDirectory(parent, tr("Controller backup folder"), start)
    return [folder] if folder else []


def compare_and_export(window: Any, paths: Sequence[str] | None = None,
                       confirm: Callable[[BackupCompareDialog], bool] | None = None) -> Any:
    """The window's *Compare with controller backup...*: choose the backup, show the table, export on request.

    Returns the export result, or None when nothing was written (cancelled, unreadable backup,
    nothing solved: the status line says which).  ``paths`` and ``confirm`` (default: the
    dialog's ``exec``) let tests drive it without file dialogs.
    """
    paths = list(paths) if paths is not None else choose_backup(window)
    if not paths:
        return None
    results = window.ctl.solve_for_export()
    if results is None:
        window.show_status(tr("Compare failed: nothing solved ({0})").format(window.ctl.error))
        return None
    try:
        comparisons = compare_with_backup(results, paths)
    except BaseCalError as exc:
        window.show_status(tr("Compare failed: {0}").format(error_text(exc)))
        QMessageBox.critical(window, tr("Controller backup"), error_text(exc))
        return None
    dialog = BackupCompareDialog(comparisons, window)
    window.last_backup_dialog = dialog
    accepted = confirm(dialog) if confirm is not None else dialog.exec() == QDialog.DialogCode.Accepted
    if not accepted:
        return None
    dest = window.export_folder()
    if dest is None:
        return None
    try:
        out = export_bundle(window.ctl.session, results, dest, window.ctl.path, operator=window.operator or None,
                            backup=paths)
    except (BaseCalError, OSError) as exc:
        window.show_status(tr("Export failed: {0}").format(error_text(exc)))
        QMessageBox.critical(window, tr("Export failed"), error_text(exc))
        return None
    patched = [p for p in out.files if "backup-patched" in p.parts]
    window.show_status(tr("Exported {0} files to {1}, {2} of them patched backup files and diffs").format(len(out.files), out.folder, len(patched)))
    window.last_export = out
    return out
