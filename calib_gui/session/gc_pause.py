"""Keeping the cyclic garbage collector off the event loop while workers crunch a big session.

The GUI and its workers share one interpreter: a full (generation 2) collection
started by any thread holds the GIL while it walks every tracked object.  With
a 10,000-touch session loaded that is ~200,000 objects and 150-200 ms here
(measured by ``tests/benchmarks/bench_gui_big_session.py`` with ``gc.callbacks``),
and a diagnosis, which makes hundreds of thousands of short-lived objects,
started eight of them in eight seconds: eight stalls of the window.

:func:`collector_paused` disables automatic collection while a worker job runs
(reference counting still frees everything that is not in a cycle, which is
nearly all a solve makes) and, for a big session, freezes what survives
(:func:`gc.freeze`: the session copies, results and diagnostics the window now
holds), so later collections walk only what was made since.  The session
model's objects hold no reference cycles; an incidental cycle frozen this way
stays in memory for the life of the process.  Jobs may overlap: the collector
is enabled again when the last one ends.

While a job runs the interpreter's switch interval is also shortened to
:data:`JOB_SWITCH_INTERVAL_S` (:func:`sys.setswitchinterval`, 5 ms by default):
a worker running Python code keeps the GIL until the GUI thread has waited
that long, and the GUI thread waits again at each return from Qt into a Python
slot, ``data()`` call or ``paint()`` (hundreds per repaint), so with the default
a repaint taking 40 ms alone took 300-500 ms while a diagnosis ran.
"""
from __future__ import annotations

import gc
import sys
import threading
from collections.abc import Iterator
from contextlib import contextmanager

from core.runtime import collector_paused as core_collector_paused

__all__ = ["JOB_SWITCH_INTERVAL_S", "active_jobs", "collector_paused"]

#: The interpreter's switch interval (s) while a worker job runs (see the module docstring).
JOB_SWITCH_INTERVAL_S = 0.0001

_lock = threading.Lock()
_depth = 0
_freeze = False
_interval = 0.005


@contextmanager
def collector_paused(freeze_after: bool) -> Iterator[None]:
    """No automatic cyclic collection inside (:func:`core.runtime.collector_paused`, which the core's own
    loading and solving also take); ``freeze_after``: freeze the survivors when the last job ends."""
    global _depth, _freeze, _interval
    with _lock:
        if _depth == 0:
            _freeze = False
            _interval = sys.getswitchinterval()
            sys.setswitchinterval(min(_interval, JOB_SWITCH_INTERVAL_S))
        _depth += 1
        _freeze |= freeze_after
    try:
        with core_collector_paused():
            yield
    finally:
        with _lock:
            _depth -= 1
            if _depth == 0:
                if _freeze:
                    gc.freeze()
                sys.setswitchinterval(_interval)


def active_jobs() -> int:
    """How many jobs are inside :func:`collector_paused` now (0: the collector is as the application set it)."""
    with _lock:
        return _depth
