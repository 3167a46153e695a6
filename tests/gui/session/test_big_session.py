"""A 10,000-touch session opened in the GUI: the file is read, solved, diagnosed and its 3-D scene built on
worker threads, so the event loop keeps running while it loads (a QTimer heartbeat measures the gaps between
its ticks) and everything arrives.

The target is no gap over 100 ms (issues 14 and 17); it is measured, with edits and undo and at other sizes, by
``python tests/benchmarks/bench_gui_big_session.py``.  On the shared 2-core development machine the longest gap
of an open with the 2-D view in front is 120-300 ms depending on the machine's load, so the test asserts the
looser :data:`OPEN_GAP_MS`; before this work it was 0.9 s with the 3-D view closed and 2.8 s with it in front
(column sizing over every row, pyqtgraph's per-point scatter styles, the scene built on the GUI thread), which
this bound catches."""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtCore import QThreadPool, QTimer

from calib_gui.session.scheduler import DIAGNOSE_DELAY_MS
from core.io.session_file import save_session
from tests.support.synthetic_extra import positioner_session

#: The longest event-loop gap (ms) a 10,000-touch open may cause here (the target, 100 ms, is the benchmark's).
OPEN_GAP_MS = 750.0


class Heartbeat:
    """Ticks every 10 ms; ``worst`` is the longest gap between two ticks (ms, wall clock), ``worst_busy`` the
    most CPU time the GUI thread itself used within one gap (ms, :func:`time.thread_time`: what it computed,
    not the time it waited for the GIL or for a core), ``gaps`` every gap over ``keep_ms`` as
    ``(start, end, busy ms)`` on the :func:`time.perf_counter` clock."""

    def __init__(self, keep_ms: float = 100.0) -> None:
        self.timer = QTimer()
        self.timer.setInterval(10)
        self.timer.timeout.connect(self._tick)
        self.keep_ms = keep_ms
        self.last = 0.0
        self.last_cpu = 0.0
        self.worst = 0.0
        self.worst_busy = 0.0
        self.ticks = 0
        self.gaps: list[tuple[float, float, float]] = []

    def _tick(self) -> None:
        now, cpu = time.perf_counter(), time.thread_time()
        if self.last:
            gap, busy = (now - self.last) * 1000.0, (cpu - self.last_cpu) * 1000.0
            self.worst = max(self.worst, gap)
            self.worst_busy = max(self.worst_busy, busy)
            if gap > self.keep_ms:
                self.gaps.append((self.last, now, busy))
        self.last, self.last_cpu = now, cpu
        self.ticks += 1

    def start(self) -> None:
        """Start (again): ``worst``, ``worst_busy``, ``gaps`` and ``ticks`` count from now."""
        self.last = 0.0
        self.worst = 0.0
        self.worst_busy = 0.0
        self.ticks = 0
        self.gaps = []
        self.timer.start()

    def stop(self) -> None:
        self.timer.stop()


def big_session_file(folder: Path, n: int) -> Path:
    rng = np.random.default_rng(10_000)
    s = positioner_session(rng, 0.1, tuple(np.linspace(-30, 60, n // 2)), tuple(np.linspace(0, 300, n // 2)))
    path = folder / f"big{n}.yaml"
    save_session(s, path)
    return path


def settled(w) -> bool:
    """Whether everything a session causes is on screen: loaded, solved, diagnosed, the 3-D scene drawn
    (when the 3-D view is shown: a hidden one waits until it is)."""
    ctl = w.ctl
    return (not ctl.loading and ctl.results is not None and ctl.scheduler.results_current
            and (ctl.diagnostics_current or bool(ctl.diagnostics_error))
            and not (w.scene_pending and w.view3d.isVisible()))


def open_and_watch(w, qtbot, path: Path) -> Heartbeat:
    """Open ``path`` with a heartbeat running until its diagnostics are on screen."""
    beat = Heartbeat()
    beat.start()
    w.open_path(path)
    qtbot.waitUntil(lambda: w.ctl.path == path, timeout=120_000)
    qtbot.waitUntil(lambda: w.ctl.diagnostics is not None, timeout=120_000)  # diagnostics appear when done
    qtbot.wait(300)
    beat.stop()
    return beat


def test_opening_10000_touches_keeps_the_window_responsive(main_window, qtbot, tmp_path):
    path = big_session_file(tmp_path, 10_000)
    w = main_window(None)
    w.view3d_dock.hide()  # View > 3D view off (the 3-D view itself still stalls: see the next test)
    beat = open_and_watch(w, qtbot, path)
    assert len(w.ctl.session.positioners[0].axes[0].touches) == 5000
    assert w.positioner_tab.views[0].point_model().rowCount() == 5000
    assert w.ctl.results is not None and w.ctl.results.positioner("HBS150") is not None
    assert len(w.ctl.diagnostics.touches) == 10_000
    assert beat.ticks > 100  # the loop ran all along (a GUI-thread read would give a handful of ticks)


@pytest.mark.slow
def test_opening_10000_touches_with_the_3d_view_in_front_has_no_long_stall(main_window, qtbot, tmp_path):
    path = big_session_file(tmp_path, 10_000)
    w = main_window(None)
    w.view3d_dock.show()
    w.view3d_dock.raise_()
    assert not w.view3d.uses_gl  # offscreen: the 2-D fallback, which draws every point
    qtbot.waitUntil(lambda: settled(w), timeout=30_000)
    beat = Heartbeat()
    beat.start()
    w.open_path(path)
    qtbot.waitUntil(lambda: w.ctl.path == path and settled(w), timeout=180_000)
    qtbot.wait(300)  # the repaints that follow
    beat.stop()
    assert len(w.ctl.diagnostics.touches) == 10_000
    model = w.positioner_tab.views[0].point_model()
    assert model.diagnostic(0) is not None and model.diagnostic(4999) is not None  # the table shows the verdicts
    for plane in ("XY", "XZ", "YZ"):  # drawn one per event-loop turn, all of them by the time it settled
        drawn = w.view3d.items[plane]["points"]
        assert len(drawn.getData()[0]) == 10_000  # every touch drawn, none merged or left out
    assert "touch labels hidden (10000 touches)" in w.view3d.notes_label.text()  # labels capped, with the count
    assert beat.worst < OPEN_GAP_MS, f"the event loop stalled {beat.worst:.0f} ms"


def test_a_big_sessions_diagnosis_waits_while_the_window_asks_and_starts_when_resumed(qtbot):
    from calib_gui.controller import SessionController

    rng = np.random.default_rng(3)
    session = positioner_session(rng, 0.1, tuple(np.linspace(-30, 60, 600)), tuple(np.linspace(0, 300, 600)))
    ctl = SessionController(None, None)
    busy = [True]
    ctl.scheduler.defer_diagnosis = lambda: busy[0]
    ctl.set_session(session)
    qtbot.waitUntil(lambda: ctl.scheduler.results_current, timeout=60_000)
    qtbot.wait(3 * DIAGNOSE_DELAY_MS)
    # not started: it would be running on the pool or done
    assert ctl.diagnostics is None and QThreadPool.globalInstance().activeThreadCount() == 0
    assert ctl.diagnostics_pending  # still to come
    busy[0] = False
    ctl.scheduler.resume_diagnosis()
    qtbot.waitUntil(lambda: ctl.diagnostics_current, timeout=60_000)
    assert len(ctl.diagnostics.touches) == 1200


def test_waiting_for_idle_does_not_wait_for_a_deferred_diagnosis(qtbot):
    from calib_gui.controller import SessionController

    rng = np.random.default_rng(4)
    session = positioner_session(rng, 0.1, tuple(np.linspace(-30, 60, 600)), tuple(np.linspace(0, 300, 600)))
    ctl = SessionController(None, None)
    ctl.scheduler.defer_diagnosis = lambda: True  # never resumed
    ctl.set_session(session)
    assert ctl.wait_idle(60_000)
    assert ctl.diagnostics_current  # wait_idle (screenshots, exports, tests) diagnoses at once


def test_a_big_tables_row_header_is_sized_from_samples_with_room_for_a_mark(qtbot):
    from calib_gui.controller import SessionController
    from calib_gui.models.cells import OUTLIER_MARK
    from calib_gui.models.touch_tables import TouchTableModel
    from calib_gui.views.point_table import PointTableView

    rng = np.random.default_rng(5)
    ctl = SessionController(None, None)
    ctl.set_session(positioner_session(rng, 0.1, tuple(np.linspace(-30, 60, 1500)), (0.0, 100.0, 200.0)))
    view = PointTableView()
    qtbot.addWidget(view)
    model = TouchTableModel(ctl, 0, 0, view)
    view.setModel(model)
    width = view.verticalHeader().sizeHint().width()
    # Qt's own measures the 200 first and last rows (~1,800 calls into the model) and leaves no room for a mark
    assert width > view.fontMetrics().horizontalAdvance(f"{OUTLIER_MARK} 1500")
