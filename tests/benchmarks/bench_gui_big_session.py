"""How long the GUI's event loop stalls with a big session: open, edit one cell, undo.

    python tests/benchmarks/bench_gui_big_session.py [--per-axis 1000,5000,10000] [--target-ms 100]
        [--view both|closed|front] [--profile stacks|slots]

Offscreen Qt with the 3-D view's 2-D fallback.  For each size (touches per
axis of a two-axis positioner, ``tests/support`` generator) and with the 3-D
view closed and in front, a 10 ms QTimer heartbeat records the longest gap
between its ticks (ms, wall clock) and the most CPU time the GUI thread itself
used within one gap (ms: what it computed, not what it waited for a core or
the GIL) while:

* ``open``: the file is read, solved and diagnosed (on worker threads) and
  everything is on screen (tables, results, diagnostics, the scene);
* ``edit``: one X cell of the first axis table is typed (``setData``), until
  the new results and diagnostics are on screen; ``shown`` is the time from the
  edit to the new results on screen (issue 14: within about 100 ms);
* ``undo``: the same for Ctrl+Z.

The target (issues 14 and 17) is no gap over ``--target-ms`` (100 ms); the exit
code is 1 when one is missed.  Timings depend on the machine and on its load
(a 2-core machine shared with other work stalls more): not a test.  The test
``tests/gui/session/test_big_session.py`` asserts the target on the GUI thread's
CPU time and a looser bound on the wall time.

``--profile`` says what ran in each gap over 100 ms: ``stacks`` samples the
GUI thread's Python stack every millisecond (where time goes inside a slot),
``slots`` records every call Qt made into Python (which slots, paints and model
calls, with their wall and CPU time, and the time outside them: Qt's own work
or waiting); both slow the GUI down, so compare their numbers with each other.
"""
from __future__ import annotations

import argparse
import collections
import os
import sys
import tempfile
import threading
import time
from pathlib import Path

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
os.environ.setdefault("BASECAL_NO_GL", "1")
ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from PySide6.QtCore import QSettings, Qt  # noqa: E402
from PySide6.QtWidgets import QApplication  # noqa: E402

import calib_gui.views.view3d  # noqa: E402,F401  (before the QApplication: GL context sharing)
from calib_gui.controller import SessionController  # noqa: E402
from calib_gui.main_window import MainWindow  # noqa: E402
from tests.gui.session.test_big_session import Heartbeat, big_session_file, settled  # noqa: E402


class StackSampler:
    """Samples the GUI thread's Python stack every millisecond on a thread of its own (``--profile``): for each
    long gap of a heartbeat, :meth:`report` says what the GUI thread was running (the frames inside the slot
    Qt called, innermost last, with the share of the gap's samples)."""

    def __init__(self) -> None:
        self.main = threading.main_thread().ident
        self.samples: list[tuple[float, tuple[str, ...], int]] = []
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        me = threading.get_ident()
        while not self._stop.wait(0.001):
            frames = sys._current_frames()
            f = frames.get(self.main)
            stack = []
            while f is not None and f.f_code.co_name not in ("run_until",):
                stack.append(f"{Path(f.f_code.co_filename).stem}.{f.f_code.co_name}:{f.f_lineno}")
                f = f.f_back
            busy = sum(1 for t in frames if t not in (self.main, me))
            self.samples.append((time.perf_counter(), tuple(reversed(stack)), busy))

    def stop(self) -> None:
        self._stop.set()
        self._thread.join()

    def report(self, gaps: list[tuple[float, float, float, float]], depth: int = 9) -> str:
        out = []
        for t0, t1, busy, process in gaps:
            inside = [(st, b) for t, st, b in self.samples if t0 <= t <= t1]
            out.append(f"  gap {1000 * (t1 - t0):.0f} ms (GUI thread busy {busy:.0f} ms, process {process:.0f} ms), "
                       f"{len(inside)} samples, "
                       f"other threads {max((b for _, b in inside), default=0)}")
            counts = collections.Counter(st[1:][:depth] for st, _ in inside)
            for st, n in counts.most_common(6):
                out.append(f"    {100 * n / max(1, len(inside)):3.0f}%  " + " > ".join(st))
        return "\n".join(out)


class SlotTracer:
    """Records every call Qt makes into Python on the GUI thread (``--profile slots``, with
    :func:`sys.setprofile`, which slows Python code down): :meth:`report` lists, for each long gap of a
    heartbeat, the slowest of those calls (wall and GUI-thread CPU ms) and the time spent outside them
    (Qt's own C++ work, or waiting for the GIL)."""

    #: The functions that run the event loop (a call made from Qt has one of them as its caller frame).
    loops = ("run_until",)

    def __init__(self) -> None:
        self.calls: list[tuple[float, float, float, str]] = []
        self._open: dict[int, tuple[float, float]] = {}
        sys.setprofile(self._event)

    def _event(self, frame, event: str, _arg) -> None:
        back = frame.f_back
        if back is None or back.f_code.co_name not in self.loops or event not in ("call", "return"):
            return
        if event == "call":
            self._open[id(frame)] = (time.perf_counter(), time.thread_time())
            return
        t0, c0 = self._open.pop(id(frame), (None, None))
        if t0 is not None:
            code = frame.f_code
            self.calls.append((t0, time.perf_counter(), 1000 * (time.thread_time() - c0),
                               f"{Path(code.co_filename).stem}.{code.co_qualname}"))

    def stop(self) -> None:
        sys.setprofile(None)

    def report(self, gaps: list[tuple[float, float, float, float]]) -> str:
        out = []
        for g0, g1, busy, process in gaps:
            inside = [(t1 - t0, cpu, name) for t0, t1, cpu, name in self.calls if t0 < g1 and t1 > g0]
            python = sum(max(0.0, min(t1, g1) - max(t0, g0)) for t0, t1, _, _ in self.calls if t0 < g1 and t1 > g0)
            out.append(f"  gap {1000 * (g1 - g0):.0f} ms (GUI thread busy {busy:.0f} ms, process {process:.0f} ms): "
                       f"{len(inside)} calls "
                       f"{1000 * python:.0f} ms, outside them {1000 * (g1 - g0 - python):.0f} ms")
            for wall, cpu, name in sorted(inside, reverse=True)[:5]:
                out.append(f"    {1000 * wall:6.1f} ms (cpu {cpu:5.1f})  {name}")
            many = collections.Counter(name for _, _, name in inside).most_common(4)
            out.append("    most called: " + ", ".join(f"{name} x{n}" for name, n in many))
        return "\n".join(out)


def run_until(app: QApplication, done, timeout_s: float = 300.0) -> float:
    """Run the event loop until ``done()``; the seconds it took."""
    t0 = time.perf_counter()
    while not done() and time.perf_counter() - t0 < timeout_s:
        app.processEvents()
        time.sleep(0.002)
    return time.perf_counter() - t0


def measure(app: QApplication, folder: Path, per_axis: int, view: bool,
            sampler: StackSampler | SlotTracer | None = None) -> dict[str, tuple[float, float, float]]:
    """{step: (worst gap ms, seconds until settled / ms until shown, GUI thread's busiest gap ms)} for one size
    and view state; with a ``sampler``, what ran in each gap over 100 ms is printed."""
    path = big_session_file(folder, 2 * per_axis)
    settings = QSettings(str(folder / f"{per_axis}-{view}.ini"), QSettings.Format.IniFormat)
    w = MainWindow(SessionController(None, None), settings, recovery=None)
    w.resize(1400, 900)
    w.show()
    if view:
        w.view3d_dock.raise_()
    else:
        w.view3d_dock.hide()
    run_until(app, lambda: settled(w), 30)
    out: dict[str, tuple[float, float]] = {}
    beat = Heartbeat()
    beat.start()
    w.open_path(path)
    took = run_until(app, lambda: w.ctl.path == path and settled(w))
    run_until(app, lambda: False, 0.3)  # what follows the last signal (repaints)
    beat.stop()
    out["open"] = (beat.worst, took, beat.worst_busy)
    if sampler is not None:
        print(f"open {per_axis} {view}:\n{sampler.report(beat.gaps)}", flush=True)
    model = w.positioner_tab.views[0].point_model()
    column = model.column_of("xyz.0")
    for step in ("edit", "undo"):
        before = w.ctl.results
        beat.start()
        t0 = time.perf_counter()
        if step == "edit":
            index = model.index(3, column)
            model.setData(index, str(float(model.data(index, Qt.ItemDataRole.EditRole)) + 0.5), Qt.ItemDataRole.EditRole)
        else:
            w.ctl.undo_stack.undo()
        run_until(app, lambda: w.ctl.results is not before)
        shown = (time.perf_counter() - t0) * 1000.0
        run_until(app, lambda: settled(w))
        run_until(app, lambda: False, 0.3)
        beat.stop()
        out[step] = (beat.worst, shown, beat.worst_busy)
        if sampler is not None:
            print(f"{step} {per_axis} {view}:\n{sampler.report(beat.gaps)}", flush=True)
    w.ctl.mark_clean()
    w.close()
    w.deleteLater()
    app.processEvents()
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--per-axis", default="1000,5000,10000", help="touches per axis, comma-separated")
    ap.add_argument("--target-ms", type=float, default=100.0)
    ap.add_argument("--profile", choices=("stacks", "slots"),
                    help="print what the GUI thread ran in each long gap: sampled stacks, or the calls from Qt")
    ap.add_argument("--view", choices=("both", "closed", "front"), default="both", help="the 3-D view's states to run")
    args = ap.parse_args(argv)
    sizes = [int(v) for v in args.per_axis.split(",") if v.strip()]
    app = QApplication.instance() or QApplication(sys.argv[:1])
    missed = False
    print(f"longest event-loop gap / the GUI thread's busiest gap (ms); open: s to settled; edit/undo: ms to new results on screen; "
          f"load {os.getloadavg()[0]:.1f}", flush=True)
    print(f"{'per axis':>9} {'3-D view':>9} {'open':>14} {'edit':>16} {'undo':>16}")
    with tempfile.TemporaryDirectory() as tmp:
        for per_axis in sizes:
            for view in {"both": (False, True), "closed": (False,), "front": (True,)}[args.view]:
                sampler = {"stacks": StackSampler, "slots": SlotTracer}[args.profile]() if args.profile else None
                r = measure(app, Path(tmp), per_axis, view, sampler)
                if sampler is not None:
                    sampler.stop()
                missed |= any(gap > args.target_ms for gap, _, _ in r.values())
                print(f"{per_axis:>9} {'in front' if view else 'closed':>9} "
                      f"{r['open'][0]:6.0f}/{r['open'][2]:3.0f} ({r['open'][1]:4.1f} s) "
                      f"{r['edit'][0]:6.0f}/{r['edit'][2]:3.0f} ({r['edit'][1]:5.0f} ms) "
                      f"{r['undo'][0]:6.0f}/{r['undo'][2]:3.0f} ({r['undo'][1]:5.0f} ms)",
                      flush=True)
    print(f"target: no gap over {args.target_ms:.0f} ms: {'missed' if missed else 'met'}")
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
