"""The main window's 3-D scene: rebuilt from the results after a pause, only while the view is shown, framed on the work.

:class:`SceneUpdates` is a mixin of :class:`~calib_gui.main_window.MainWindow`
(it uses the window's ``ctl``, ``view3d``, ``tabs``, ``positioner_tab``,
``robots_tab`` and ``show_status``).  :meth:`SceneUpdates._build_scene_timer`
makes the debounce timer; a new result restarts it, and the scene is built
:data:`SCENE_DELAY_MS` after the last one.  A new session or world frames the
cell again once drawn, even after the operator moved the camera.  A big session's diagnosis waits
while the scene of new results is on its way and being drawn (see
:attr:`calib_gui.session.scheduler.SolveScheduler.defer_diagnosis`).
"""
from __future__ import annotations

import logging
from collections.abc import Callable
from typing import Any

from PySide6.QtCore import QTimer

from calib_gui.tr import tr
from core.present.marks import Wanted, wanted_touches
from core.present.scene import build_scene, scene_keys

from ..controller import SessionController

__all__ = ["SCENE_DELAY_MS", "SceneUpdates"]

_log = logging.getLogger(__name__)

#: The 3D view is redrawn this long after the last result (one redraw per pause in typing; a
#: redraw itself takes ~5-10 ms in the 2-D fallback, ~4 ms with OpenGL, on the sample cells).
SCENE_DELAY_MS = 80


class SceneUpdates:
    """The debounced 3-D scene of the main window this is mixed into."""

    ctl: SessionController
    view3d: Any
    view3d_dock: Any
    tabs: Any
    positioner_tab: Any
    robots_tab: Any
    show_status: Callable[[str], None]

    def _build_scene_timer(self) -> None:
        """The debounce timer and the controller and dock connections that drive it."""
        self.scene_error = ""
        self._scene_timer = QTimer(self)  # type: ignore[arg-type]  # the QMainWindow this mixin is part of
        self._scene_timer.setSingleShot(True)
        self._scene_timer.setInterval(SCENE_DELAY_MS)
        self._scene_timer.timeout.connect(self._update_scene)
        self._scene_pending = False
        self._reframe = False
        self.wanted: tuple[Wanted, ...] = ()  # the touches marked in the scene: those asked for, and the guide's
        self._asked: tuple[Wanted, ...] = ()  # the diagnostics' part of them
        self.ctl.diagnosticsChanged.connect(self._diagnostics_arrived)
        self.ctl.sessionReplaced.connect(self._new_session_loaded)
        self.ctl.worldChanged.connect(self._world_changed)
        self.ctl.resultsChanged.connect(lambda _r: self._scene_timer.start())
        self.view3d_dock.visibilityChanged.connect(lambda shown: shown and self._scene_pending and self._update_scene())
        self.ctl.scheduler.defer_diagnosis = self._drawing_scene

    def _drawing_scene(self) -> bool:
        """Whether the shown 3D view is about to draw, building or drawing the scene of new results."""
        view = self.view3d
        return view is not None and view.isVisible() and (self._scene_timer.isActive() or bool(getattr(view, "building", False)))

    def _update_scene(self, force: bool = False, background: bool = True) -> None:
        """Hand the 3D view a new scene (debounced; skipped while the view is hidden; a big one built on a worker)."""
        results = self.ctl.results
        if self.view3d is None or results is None or not hasattr(self.view3d, "set_scene"):
            return
        if not force and not self.view3d.isVisible():
            self._scene_pending = True
            self.ctl.scheduler.resume_diagnosis()
            return
        self._scene_pending = False
        try:
            if hasattr(self.view3d, "show_results"):  # calls _scene_drawn once drawn
                # the new scene frames the focus: framing the old one first only repainted it (while a worker
                # built the new one, fighting over the GIL: ~100-250 ms with 10,000 touches)
                self.view3d.set_focus(self.focus_key(), frame=False)
                self.view3d.show_results(results, self._scene_drawn, background=background, wanted=self.wanted)
                return
            if hasattr(self.view3d, "set_focus"):
                self.view3d.set_focus(self.focus_key())
            self.view3d.set_scene(build_scene(self.ctl.session, results, wanted=self.wanted))
        except Exception as exc:  # noqa: BLE001 - the rest of the window keeps working
            self._scene_drawn(exc)
            return
        self._scene_drawn(None)

    def _scene_drawn(self, exc: Exception | None) -> None:
        """After a scene was drawn (or failed): frame a new cell, or say why the view was not updated."""
        self.ctl.scheduler.resume_diagnosis()
        if exc is not None:
            if str(exc) != self.scene_error:
                _log.warning("3D scene failed: %s", exc)
                self.show_status(tr("3D view not updated: {0}").format(exc))
            self.scene_error = str(exc)
            return
        if self._reframe:  # a new cell or world: frame what is worked on even after a camera move
            if hasattr(self.view3d, "frame_focus"):
                self.view3d.frame_focus()
            elif hasattr(self.view3d, "reset_view"):
                self.view3d.reset_view()
        self._reframe = False
        self.scene_error = ""

    def _world_changed(self, _world: str) -> None:
        self._reframe = True  # every coordinate moved: frame the cell again once it is drawn

    def _diagnostics_arrived(self, diagnostics: Any) -> None:
        """Take the touches the new diagnostics ask for (:func:`core.present.marks.wanted_touches`) to mark them.
        Diagnostics of older results leave the last ones (placed on each new result: typing a reading does not
        make them blink); none (dropped, failed, no results) clear them."""
        if diagnostics is None:
            self._asked = ()
        elif self.ctl.diagnostics_current:
            self._asked = wanted_touches(self.ctl.session, diagnostics)
        self._remark()

    def _remark(self) -> None:
        """Mark what the diagnostics ask for and the guided mode's touch (a new scene when they differ from those
        marked)."""
        tab = getattr(self, "positioner_tab", None)  # the diagnostics may come before the tabs are made
        guide = tab.guide_wanted() if tab is not None else None
        wanted = self._asked + ((guide,) if guide is not None and guide not in self._asked else ())
        if wanted != self.wanted:
            self.wanted = wanted
            self._scene_timer.start()

    def _new_session_loaded(self) -> None:
        self.wanted = self._asked = ()  # another cell: its own diagnostics will say
        self._reframe = True  # frame the new cell once its scene is drawn
        self._scene_timer.start()

    @property
    def scene_pending(self) -> bool:
        """Whether a 3D scene update is still to come (waiting for a pause, or for the view to be shown)."""
        return self._scene_timer.isActive() or self._scene_pending or bool(getattr(self.view3d, "building", False))

    def flush(self) -> None:
        """Finish pending work now: the solve and the 3D scene (screenshots, exports, tests)."""
        self.ctl.wait_idle()
        if self._scene_timer.isActive() or self._scene_pending or getattr(self.view3d, "building", False):
            self._scene_timer.stop()
            self._update_scene(force=True, background=False)

    def _reset_view(self) -> None:
        if self.view3d is not None and hasattr(self.view3d, "reset_view"):
            self.view3d.reset_view()

    def focus_key(self) -> str | None:
        """The 3-D scene key of what the current tab works on: its positioner or pair (None: the whole cell)."""
        pos_keys, pair_keys = scene_keys(self.ctl.session)
        tab = self.tabs.currentWidget()
        if tab is self.positioner_tab and 0 <= self.positioner_tab.index < len(pos_keys):
            return pos_keys[self.positioner_tab.index]
        if tab is self.robots_tab and 0 <= self.robots_tab.index < len(pair_keys):
            return pair_keys[self.robots_tab.index]
        return None

    def _refocus(self) -> None:
        if self.view3d is not None and hasattr(self.view3d, "set_focus") and self.ctl.results is not None:
            self.view3d.set_focus(self.focus_key())

    def _frame_active(self) -> None:
        if self.view3d is not None and hasattr(self.view3d, "frame_focus"):
            self.view3d.set_focus(self.focus_key())
            self.view3d.frame_focus()
