"""After a crash: offer the recovery copies the autosaver left, newest first."""
from __future__ import annotations

from collections.abc import Callable

from PySide6.QtWidgets import QMessageBox, QWidget

from calib_gui.core_text import error_text
from calib_gui.tr import tr
from core.errors import BaseCalError

from ..controller import SessionController
from ..session.autosave import Autosaver


def offer_recovery(parent: QWidget, autosaver: Autosaver, ctl: SessionController, show_status: Callable[[str], None]) -> bool:
    """Ask about each orphaned recovery copy; True when one was restored into ``ctl`` (as unsaved changes)."""
    store = autosaver.store
    B = QMessageBox.StandardButton
    for rec in store.find_orphans():
        what = f"{rec.original.name}" if rec.original else (rec.name or tr("an unsaved session"))
        answer = QMessageBox.question(parent, tr("Restore unsaved changes?"),
                                      tr("BaseCal did not close properly. Restore the unsaved changes to {0} "
                                         "(recovery copy of {1})?").format(what, rec.saved_at), B.Yes | B.No, B.Yes)
        if answer != B.Yes:
            store.discard(rec)
            continue
        try:
            session = store.load(rec)
        except BaseCalError as exc:
            show_status(tr("Recovery copy unreadable: {0}").format(error_text(exc)))
            store.discard(rec)
            continue
        ctl.set_session(session, rec.original, dirty=True)
        autosaver.save_now()
        store.discard(rec)
        show_status(tr("Restored unsaved changes from {0}: save them to keep them").format(rec.saved_at))
        return True
    return False


__all__ = ["offer_recovery"]
