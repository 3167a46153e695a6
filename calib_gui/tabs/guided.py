"""The guided mode of the positioner tab (a mixin of :class:`~calib_gui.tabs.positioner.PositionerTab`).

See :mod:`calib_gui.tabs.positioner` for what it does and :mod:`calib_gui.panels.guide` for what it says.
"""
from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PySide6.QtCore import Qt
from PySide6.QtGui import QAction, QKeySequence, QShortcut

from calib_gui.core_text import error_text
from calib_gui.tr import tr
from core.analysis.geometry_warnings import joint_text
from core.analysis.planning import AxisPlan, PositionerPlan
from core.model.paths import SessionPath
from core.present.marks import Wanted, offered_touch

from ..controller import SessionController
from ..dialogs.plan_rows import plan_touches
from ..panels.guide import BACK_KEY, SKIP_KEY, GuidePanel, Step, steps
from ..views.point_table import PointTableView


class GuidedMode:
    """Guided mode over the tab's axis tables: ``views`` (one per axis of positioner ``index``)."""

    ctl: SessionController
    index: int
    views: list[PointTableView]
    reveal: Callable[[], None]
    guideChanged: Any  # the tab's Signal(): the step or the offer may have changed

    def _build_guide(self) -> None:
        """The guide action, panel and shortcuts (the tab places ``guide`` and a button for ``guide_action``)."""
        me: Any = self  # the QWidget this mixin is part of
        self.guide_action = QAction(tr("&Guided mode"), me)
        self.guide_action.setCheckable(True)
        self.guide_action.setShortcut(QKeySequence("Ctrl+Shift+G"))
        self.guide_action.setToolTip(tr("Show the next touch to make, in large type ({0}: skip, {1}: back)").format(SKIP_KEY, BACK_KEY))
        self.guide_action.toggled.connect(self.set_guided)
        #: The touch the guided mode is on: (axis, row).
        self.guide_at: tuple[int, int] = (0, 0)
        self.guide = GuidePanel(me)
        self.guide.hide()
        self.guide.skipRequested.connect(self.guide_skip)
        self.guide.backRequested.connect(self.guide_back)
        self.guide.closeRequested.connect(lambda: self.guide_action.setChecked(False))
        self.guide.addRequested.connect(self.add_further_touch)
        for keys, slot in ((SKIP_KEY, self.guide_skip), (BACK_KEY, self.guide_back)):
            sc = QShortcut(QKeySequence(keys), me, context=Qt.ShortcutContext.WidgetWithChildrenShortcut)  # type: ignore[call-overload]
            sc.activated.connect(slot)

    def _follow_guide(self) -> None:
        for sig in (self.ctl.touchesChanged, self.ctl.rowsInserted, self.ctl.rowsRemoved):
            sig.connect(lambda *_: self.update_guide())
        # a bound method, not a lambda: the diagnostics may arrive after the tab is gone, and Qt then drops the call
        self.ctl.diagnosticsChanged.connect(self._guide_diagnosed)

    def _guide_diagnosed(self, _diagnostics: Any) -> None:
        self.update_guide()

    def _watch_view(self, k: int, view: PointTableView) -> None:
        """Follow axis ``k``'s table cursor, and its Enter on the last row."""
        view.selectionModel().currentChanged.connect(lambda ix, _p, k=k: self._cursor_moved(k, ix.row()))
        view.pastLastRow.connect(lambda k=k: self._past_last_row(k))

    # -- walking the plan
    def use_plan(self, plan: Any) -> bool:
        """Append ``plan``'s touches to the current positioner's tables and guide them.

        Empty rows at the end of a table (nothing typed yet) are replaced; all of it is one undo step.
        """
        s = self.ctl.session
        if not 0 <= self.index < len(s.positioners):
            return False
        pos = s.positioners[self.index]
        try:
            new = plan_touches(pos, plan, s.units.angle, "laser" if self.ctl.sensor_connected else "visual")
        except ValueError as exc:
            self.ctl.statusMessage.emit(tr("Plan not used: {0}").format(error_text(exc)))
            return False
        stack = self.ctl.undo_stack
        stack.beginMacro(tr("Use plan '{0}'").format(plan.name))
        for k, axis in enumerate(pos.axes):
            n = len(axis.touches)
            while n and self._blank(axis.touches[n - 1], k):
                n -= 1
            if n < len(axis.touches):
                self.ctl.remove_touches(self.ref(k), list(range(n, len(axis.touches))), tr("remove empty rows"))
        first = (0, len(pos.axes[0].touches))
        parts = [self.ctl.insert_touches_command(self.ref(k), len(pos.axes[k].touches), rows, f"add {a.name} rows")
                 for k, (a, rows) in enumerate(zip(pos.axes, new)) if rows]
        self.ctl.compound(tr("add the plan's rows"), parts)
        stack.endMacro()
        self.guide_action.setChecked(True)
        self.go_to(*first)
        n = sum(len(r) for r in new)
        self.ctl.statusMessage.emit(tr("Plan '{0}': {1} touches to make; the panel above the tables says which").format(plan.name, n))
        return True

    @staticmethod
    def _blank(touch: Any, k: int) -> bool:
        """A row made empty (Alt+1 into an empty table): no coordinates and no value of its own joint."""
        return all(v is None for v in touch.xyz) and (k >= len(touch.joints) or touch.joints[k] is None)

    def ref(self, k: int) -> Any:
        m = self.views[k].point_model() if k < len(self.views) else None
        assert m is not None
        return m.ref

    def set_guided(self, on: bool) -> None:
        if self.guide_action.isChecked() != on:
            self.guide_action.setChecked(on)  # comes back here through toggled
            return
        self.guide.setVisible(on)
        if on:
            self.reveal()
            step = self._first_open_step()
            if step is not None and not self._on_step_row():
                self.go_to(step.axis, step.row)
        self.update_guide()

    def guide_steps(self) -> list[Step]:
        s = self.ctl.session
        return steps(s.positioners[self.index]) if 0 <= self.index < len(s.positioners) else []

    def _on_step_row(self) -> bool:
        return any((st.axis, st.row) == self.guide_at for st in self.guide_steps())

    def _first_open_step(self, after: int = 0) -> Step | None:
        pos = self.ctl.session.positioners[self.index] if 0 <= self.index < len(self.ctl.session.positioners) else None
        all_steps = self.guide_steps()
        if pos is None or not all_steps:
            return None
        open_ = [st for st in all_steps if not pos.axes[st.axis].touches[st.row].is_complete()]
        return next((st for st in open_ if st.number > after), open_[0] if open_ else all_steps[0])

    def current_step(self) -> Step | None:
        """The step the guide shows: the row the cursor is on (else the first touch still to record)."""
        return next((st for st in self.guide_steps() if (st.axis, st.row) == self.guide_at), None) or self._first_open_step()

    def update_guide(self) -> None:
        self.guideChanged.emit()
        if not self.guide.isVisible() and not self.guide_action.isChecked():
            return
        s = self.ctl.session
        pos = s.positioners[self.index] if 0 <= self.index < len(s.positioners) else None
        further = self._further()
        shown = None if further is None or pos is None else (pos.axes[further[0]].name, joint_text(further[1], s))
        self.guide.show_step(pos, self.current_step() if pos is not None else None, s.units.angle, self._verdict(), shown)

    def guide_wanted(self) -> Wanted | None:
        """The touch the guided mode asks for, for the 3-D view to mark (:mod:`core.present.marks`): the step's row
        while its reading is still to type, else the further touch offered once every touch is made; None when the
        mode is off, or when the verdict is not consistent (its own telling touch is marked then)."""
        if not self.guide_action.isChecked() or not 0 <= self.index < len(self.ctl.session.positioners):
            return None
        verdict = self._verdict()
        if verdict is not None and verdict.state != "consistent":
            return None
        step = self.current_step()
        if step is not None and not self.ctl.session.positioners[self.index].axes[step.axis].touches[step.row].is_complete():
            return Wanted(str(SessionPath(positioner=self.index, axis=step.axis, touch=step.row)))
        further = self._further()
        return None if further is None else Wanted(str(SessionPath(positioner=self.index, axis=further[0])), further[1])

    def _further(self) -> tuple[int, float] | None:
        """(axis, joint value in deg) of the further touch the diagnostics on screen offer this positioner once
        every touch planned is made (:func:`core.present.marks.offered_touch`: while the touches agree, the one
        that would name a typo; when several could each be the one typed wrong, the one that tells which)."""
        diag = self.ctl.diagnostics if self.ctl.diagnostics_current else None
        return offered_touch(self.ctl.session, diag, self.index)

    def add_further_touch(self) -> bool:
        """Add the further touch :meth:`_further` suggests (:meth:`add_touch_at`)."""
        further = self._further()
        return further is not None and self.add_touch_at(*further)

    def add_telling_touch(self, telling: Any) -> bool:
        """Add the touch an inconsistent verdict asks for to tell which suspect is off (its ``telling``)."""
        if telling.axis is None:
            return False
        path = SessionPath.parse(telling.axis)
        return path.positioner == self.index and path.axis is not None and self.add_touch_at(path.axis, telling.joint)

    def add_touch_at(self, k: int, deg: float) -> bool:
        """Add a touch of axis ``k`` at joint value ``deg`` as its last row (one undo step) and put the cursor in its
        X (the guide, when shown, guides it): its joint values those of the axis' first touch with the axis' own at
        ``deg``, the next label, the axis' feature and alignment."""
        s = self.ctl.session
        if not 0 <= self.index < len(s.positioners) or not 0 <= k < len(s.positioners[self.index].axes):
            return False
        pos = s.positioners[self.index]
        axis = pos.axes[k]
        plan = PositionerPlan("further", tuple(AxisPlan((deg,) if i == k else ()) for i in range(len(pos.axes))))
        ref = next((t for t in axis.touches if t.is_complete()), None)
        if ref is None:
            return False
        touch = plan_touches(pos, plan, s.units.angle, ref.alignment)[k][0]
        touch.joints = [touch.joints[k] if i == k else v for i, v in enumerate(ref.joints)]
        row = len(axis.touches)
        self.ctl.insert_touches(self.ref(k), row, [touch], tr("add a {0} touch").format(axis.name))
        self.go_to(k, row)
        said = (tr("{0}: one more touch at {1}; the panel above the tables says where") if self.guide.isVisible()
                else tr("{0}: one more touch at {1}: touch it and type X Y Z"))
        self.ctl.statusMessage.emit(said.format(axis.name, joint_text(deg, s)))
        return True

    def _verdict(self) -> Any | None:
        """This positioner's calibration verdict, when the diagnostics on screen are the session's (else None)."""
        diag = self.ctl.diagnostics if self.ctl.diagnostics_current else None
        where = f"positioners[{self.index}]"
        return next((v for v in diag.verdicts if v.where == where), None) if diag is not None else None

    def go_to(self, axis: int, row: int) -> None:
        """Put the cursor on touch ``row`` of ``axis``, in its X cell, with the keyboard there."""
        if axis >= len(self.views):
            return
        view = self.views[axis]
        m = view.point_model()
        if m is None or not 0 <= row < m.rowCount():
            return
        self.reveal()
        view.cancel_append()
        view.setFocus()
        view.set_cell(row, m.column_of("xyz.0"))
        self.guide_at = (axis, row)
        self.update_guide()

    def guide_skip(self) -> None:
        """F8: the next touch of the plan (this one stays as it is)."""
        st = self.current_step()
        all_steps = self.guide_steps()
        if st is not None and st.number < len(all_steps):
            nxt = all_steps[st.number]
            self.go_to(nxt.axis, nxt.row)

    def guide_back(self) -> None:
        """Shift+F8: the previous touch of the plan."""
        st = self.current_step()
        if st is not None and st.number > 1:
            prev = self.guide_steps()[st.number - 2]
            self.go_to(prev.axis, prev.row)

    def _past_last_row(self, axis: int) -> None:
        """Enter on an axis's last row: in guided mode, on to the next touch still to record."""
        if not self.guide_action.isChecked():
            return
        st = self.current_step()
        nxt = self._first_open_step(after=st.number if st is not None else 0)
        pos = self.ctl.session.positioners[self.index]
        if nxt is not None and not pos.axes[nxt.axis].touches[nxt.row].is_complete() and (nxt.axis, nxt.row) != self.guide_at:
            self.go_to(nxt.axis, nxt.row)

    def _cursor_moved(self, axis: int, row: int) -> None:
        if row >= 0:
            self.guide_at = (axis, row)
            self.update_guide()



__all__ = ["GuidedMode"]
