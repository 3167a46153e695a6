"""The tracks' fixed-point touches, under the Multi-robot tab's pair tables.

A robot on a linear track touches one fixed point with the track at several
values (``tracks[k].touches``); the fit finds the track's direction from them
(with the pair touches that record a track value).  :class:`TrackBox` holds one
table per session track (a tab each, the bar hidden for one), with the same
:class:`~calib_gui.views.point_table.PointTableView` and undoable editing as a
pair table (:class:`~calib_gui.models.touch_tables.TrackTableModel`), the
buttons that add and remove a touch, and the verdict of a track fitted from its
own touches (red with its "did you mean" buttons when a touch does not fit).  The tab decides which track is shown
(the selected pair's slave, or the robot picked in the list).
"""
from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PySide6.QtGui import QAction
from PySide6.QtWidgets import QGroupBox, QHBoxLayout, QTabWidget, QVBoxLayout, QWidget

from calib_gui.tr import tr

from ..controller import SessionController
from ..models.touch_tables import TrackTableModel
from ..panels.verdict import VerdictBanner
from ..views.point_table import PointTableView
from .common import button, select_row, table_tabs

__all__ = ["TrackBox"]


class TrackBox(QGroupBox):
    """One touch table per session track; ``created`` is called with each new table (the window wires it),
    ``resized`` when a table's column widths change (the tab arranges its tables again)."""

    def __init__(self, controller: SessionController, parent: QWidget, created: Callable[[PointTableView], None],
                 resized: Callable[[], None]) -> None:
        super().__init__(parent)  # titled by _title: the track shown
        self.ctl = controller
        self._created, self._resized = created, resized
        #: One table per session track (``tracks[k]``), in :attr:`tabs`.
        self.views: list[PointTableView] = []
        self._shape = -1
        self.setObjectName("trackBox")
        self.setToolTip(tr("The robot on the track touches one fixed point with the track at several values;\n"
                           "the fit finds the track's direction from them (with the pair touches that record a track value)"))
        lay = QVBoxLayout(self)
        lay.setContentsMargins(4, 4, 4, 4)
        bar = QHBoxLayout()
        self.add_row_action = QAction(tr("Add track touch"), self)
        self.add_row_action.triggered.connect(lambda: self._on_view("add_row"))
        self.remove_row_action = QAction(tr("Remove track touch"), self)
        self.remove_row_action.triggered.connect(lambda: self._on_view("remove_selected_rows"))
        for a in (self.add_row_action, self.remove_row_action):
            bar.addWidget(button(a, self))
        bar.addStretch(1)
        lay.addLayout(bar)
        self.tabs = QTabWidget(self)
        self.tabs.setObjectName("trackTabs")
        self.tabs.setTabBarAutoHide(True)  # one track: no bar to pick from
        self.tabs.setDocumentMode(True)
        self.tabs.currentChanged.connect(self._title)
        lay.addWidget(self.tabs, 1)
        self.verdict_banner = VerdictBanner(controller, lambda: f"tracks[{self.index}]" if self.index >= 0 else None, self)
        self.tabs.currentChanged.connect(self.verdict_banner.refresh)
        lay.addWidget(self.verdict_banner)

    @property
    def index(self) -> int:
        """The session track whose touches are shown (-1: none)."""
        return self.tabs.currentIndex()

    def current_view(self) -> PointTableView | None:
        k = self.index
        return self.views[k] if 0 <= k < len(self.views) else None

    def show_track_of(self, robot: str | None) -> bool:
        """Show the track carrying ``robot`` (False when it has none)."""
        robots = [t.robot for t in self.ctl.session.tracks]
        if robot not in robots or robots.index(robot) >= self.tabs.count():
            return False
        self.tabs.setCurrentIndex(robots.index(robot))
        return True

    def select(self, track: int, row: int, focus: bool) -> bool:
        """Select touch ``row`` of track ``track`` (showing that track)."""
        if not 0 <= track < len(self.views):
            return False
        self.tabs.setCurrentIndex(track)
        return select_row(self.views[track], row, focus)

    def needed_width(self) -> int:
        """The width the shown table needs to show every column whole, with the box's frame and margins (0: none)."""
        view = self.current_view()
        if view is None or not self.isVisibleTo(self.parentWidget()) or not view.needed_width():
            return 0
        return view.needed_width() + self.width() - view.width()

    def sync(self, robot: str | None) -> bool:
        """Follow the session's tracks (a table each; when they are new, show ``robot``'s track); True when the tables
        were made again."""
        tracks = self.ctl.session.tracks
        keep = self.tabs.currentIndex()
        rebuilt = len(tracks) != self._shape
        if rebuilt:
            self._build(len(tracks))
            self.tabs.setCurrentIndex(min(max(keep, 0), len(tracks) - 1) if tracks else -1)
            if keep < 0:
                self.show_track_of(robot)
        for k, track in enumerate(tracks):
            self.tabs.setTabText(k, tr("Track of {0}").format(track.robot))
        self._title()
        self.setVisible(bool(tracks))
        return rebuilt

    def _build(self, n: int) -> None:
        """One table per track, as the tab does for the pairs."""
        self._shape = n
        self.views = table_tabs(self.tabs, n, "trackTable", lambda k, view: TrackTableModel(self.ctl, k, view),
                                self._resized, self._created)

    def _title(self, *_args: Any) -> None:
        tracks = self.ctl.session.tracks
        k = self.index
        robot = tracks[k].robot if 0 <= k < len(tracks) else ""
        self.setTitle(tr("Track of {0}: touches of one fixed point at several track values").format(robot))

    def _on_view(self, method: str) -> None:
        view = self.current_view()
        if view is not None:
            getattr(view, method)()
            view.setFocus()
