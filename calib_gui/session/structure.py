"""The structural edits as undo steps: each one a :mod:`core.model.edits` function applied to the document's session.

:class:`StructureEdits` is a mixin for the object widgets talk to (the
controller): it needs a ``document`` (:class:`~calib_gui.session.document.SessionDocument`)
and a ``statusMessage(str)`` signal, where a refused edit says why.
"""
from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

from calib_gui.core_text import error_text
from core.model import edits
from core.model.edits import DEFAULT_AXES
from core.model.session import Session

from .undo import SessionSnapshotCommand

if TYPE_CHECKING:  # pragma: no cover
    from PySide6.QtCore import SignalInstance

    from .document import SessionDocument


class StructureEdits:
    """Robots, positioners, axes, pairs, names, fits, methods, nominals and tolerances: each edit one undo step."""

    document: SessionDocument
    statusMessage: SignalInstance

    def edit_structure(self, text: str, change: Callable[[Session], Session]) -> bool:
        """Apply ``change`` (a :mod:`core.model.edits` function of the session) as one undo step.

        ``change`` raises ValueError (:class:`core.model.edits.EditError`) to refuse; the message goes to the status bar.
        """
        try:
            after = change(self.document.session)
        except ValueError as exc:
            self.statusMessage.emit(error_text(exc))
            return False
        self.document.push(SessionSnapshotCommand(self.document, self.document.session, after, text))
        self.statusMessage.emit(text)
        return True

    def set_name(self, name: str) -> bool:
        return self.edit_structure("Rename session", lambda s: edits.set_name(s, name))

    def add_robot(self, name: str) -> bool:
        return self.edit_structure(f"Add robot {name.strip()}", lambda s: edits.add_robot(s, name))

    def rename_robot(self, old: str, new: str) -> bool:
        if new.strip() == old:
            return False
        return self.edit_structure(f"Rename robot {old} to {new.strip()}", lambda s: edits.rename_robot(s, old, new))

    def remove_robot(self, name: str) -> bool:
        return self.edit_structure(f"Remove robot {name}", lambda s: edits.remove_robot(s, name))

    def add_positioner(self, name: str = "", measured_by: str | None = None, axes: Sequence[str] = DEFAULT_AXES) -> bool:
        return self.edit_structure(f"Add positioner {name or ''}".rstrip(), lambda s: edits.add_positioner(s, name, measured_by, axes))

    def remove_positioner(self, index: int) -> bool:
        name = self.document.session.positioners[index].name
        return self.edit_structure(f"Remove positioner {name}", lambda s: edits.remove_positioner(s, index))

    def rename_positioner(self, index: int, name: str) -> bool:
        return self.edit_structure(f"Rename positioner to {name.strip()}", lambda s: edits.rename_positioner(s, index, name))

    def set_measured_by(self, index: int, robot: str) -> bool:
        return self.edit_structure(f"{self.document.session.positioners[index].name} measured by {robot}",
                                   lambda s: edits.set_measured_by(s, index, robot))

    def set_fit(self, index: int, fit: str) -> bool:
        return self.edit_structure(f"Fit {fit}", lambda s: edits.set_fit(s, index, fit))

    def set_nominal(self, index: int, key: str, value: float | None) -> bool:
        return self.edit_structure(f"Nominal {key}: {'none' if value is None else f'{value:g}'}",
                                   lambda s: edits.set_nominal(s, index, key, value))

    def set_tolerance(self, index: int, key: str, value: float | None) -> bool:
        """Tolerance of a nominal check (``positioners[i].tolerance.<key>``, saved in the file) as one undo step.

        None removes it (the rule is then |deviation| <= 3 sigma, as in the
        export); a value must be a positive number.
        """
        return self.edit_structure(f"Tolerance {key}: {'3 sigma' if value is None else f'{value:g}'}",
                                   lambda s: edits.set_tolerance(s, index, key, value))

    def add_axis(self, index: int, name: str = "") -> bool:
        return self.edit_structure(f"Add axis {name}".rstrip() + " (existing touches get joint value 0)",
                                   lambda s: edits.add_axis(s, index, name))

    def remove_axis(self, index: int, axis: int) -> bool:
        return self.edit_structure(f"Remove axis {self.document.session.positioners[index].axes[axis].name}",
                                   lambda s: edits.remove_axis(s, index, axis))

    def rename_axis(self, index: int, axis: int, name: str) -> bool:
        return self.edit_structure(f"Rename axis to {name.strip()}", lambda s: edits.rename_axis(s, index, axis, name))

    def add_pair(self, master: str | None = None, slave: str | None = None) -> bool:
        return self.edit_structure("Add pair", lambda s: edits.add_pair(s, master, slave))

    def remove_pair(self, index: int) -> bool:
        q = self.document.session.pairs[index]
        return self.edit_structure(f"Remove pair {q.master}-{q.slave}", lambda s: edits.remove_pair(s, index))

    def set_pair_robots(self, index: int, master: str, slave: str) -> bool:
        return self.edit_structure(f"Pair {master}-{slave}", lambda s: edits.set_pair_robots(s, index, master, slave))

    def set_pair_method(self, index: int, method: str) -> bool:
        return self.edit_structure(f"Method {method}", lambda s: edits.set_pair_method(s, index, method))

    def set_rides_track(self, robot: str, on: bool) -> bool:
        """Robot ``robot`` on a track (its pair tables get a track value column) or standing still, one undo step."""
        return self.edit_structure(f"{robot} {'on a track' if on else 'without a track'}",
                                   lambda s: edits.set_rides_track(s, robot, on))


__all__ = ["StructureEdits"]
