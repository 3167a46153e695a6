"""Saving over a file someone else changed: reload it, save under another name, or overwrite (the operator decides).

:func:`ask` is the dialog (tests replace it); :func:`save_changed_on_disk` acts on the answer.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from PySide6.QtWidgets import QMessageBox, QWidget

from calib_gui.core_text import error_text
from calib_gui.tr import tr
from core.errors import BaseCalError

__all__ = ["ask", "save_changed_on_disk"]

CHOICES = ("reload", "save_as", "overwrite", "cancel")


def ask(parent: QWidget, path: Path) -> str:
    """One of :data:`CHOICES`."""
    box = QMessageBox(QMessageBox.Icon.Warning, tr("File changed on disk"),
                      tr("{0} was changed on disk since it was opened here (by another window or program).\n\n"
                         "Reload it (your unsaved changes here are lost), save yours under another name, or overwrite "
                         "it (the other changes are lost)?").format(path.name), QMessageBox.StandardButton.NoButton, parent)
    buttons = {box.addButton(tr("Reload"), QMessageBox.ButtonRole.DestructiveRole): "reload",
               box.addButton(tr("Save As\u2026"), QMessageBox.ButtonRole.AcceptRole): "save_as",
               box.addButton(tr("Overwrite"), QMessageBox.ButtonRole.DestructiveRole): "overwrite",
               box.addButton(QMessageBox.StandardButton.Cancel): "cancel"}
    box.exec()
    return buttons.get(box.clickedButton(), "cancel")


def save_changed_on_disk(window: Any, path: Path) -> bool:
    """Ask, then reload / save as / overwrite; True when the session ended up saved (or reloaded)."""
    choice = ask(window, path)
    if choice == "reload":
        window.ctl.open(path)
        return True
    if choice == "save_as":
        return bool(window.save_as())
    if choice == "overwrite":
        try:
            window.ctl.save(path, overwrite=True)
        except BaseCalError as exc:
            window.show_status(tr("Save failed: {0}").format(error_text(exc)))
            return False
        return True
    window.show_status(tr("Not saved: {0} changed on disk").format(path.name))
    return False
