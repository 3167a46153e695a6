"""Process-wide switches the core sets for a while: the cyclic garbage collector paused.

Loading and solving a big session make hundreds of thousands of small objects
that live until the call returns; each full (generation 2) collection walks
every tracked object, so their number made the cost grow faster than the
session (measured in README "Scale": 6 full collections, 0.47 s, in a 2.0 s
diagnostic solve at 10,000 touches per axis; composing a 10,000-touch file
took 1.9 s with the collector and 0.3 s without).  Reference counting still
frees everything that is not in a cycle, which is nearly all these calls make.
"""
from __future__ import annotations

import gc
import threading
from collections.abc import Iterator
from contextlib import contextmanager

__all__ = ["collector_paused", "pauses"]

_lock = threading.Lock()
_depth = 0
_was_enabled = True


@contextmanager
def collector_paused() -> Iterator[None]:
    """No automatic cyclic garbage collection inside.

    Calls may nest and overlap in threads: the collector is switched off by the
    first and restored, as the first found it, when the last one ends.
    """
    global _depth, _was_enabled
    with _lock:
        if _depth == 0:
            _was_enabled = gc.isenabled()
            gc.disable()
        _depth += 1
    try:
        yield
    finally:
        with _lock:
            _depth -= 1
            if _depth == 0 and _was_enabled:
                gc.enable()


def pauses() -> int:
    """How many :func:`collector_paused` are open now, in any thread (0: the collector is as it was set)."""
    with _lock:
        return _depth
