"""The collector pause of the worker jobs: off while any job runs, back on after the last, survivors frozen; the
switch interval shortened meanwhile."""
from __future__ import annotations

import gc
import sys
import threading
import time

import pytest
from PySide6.QtCore import QThreadPool

from calib_gui.session.gc_pause import JOB_SWITCH_INTERVAL_S, active_jobs, collector_paused
from core.runtime import pauses


@pytest.fixture(autouse=True)
def no_job_running() -> None:
    """Worker jobs an earlier GUI test started (a solve, a diagnosis, an autosave) have ended: none holds the pause."""
    assert QThreadPool.globalInstance().waitForDone(60_000)
    deadline = time.monotonic() + 30  # and any job on a plain thread, or a core load or solve (they pause it too)
    while (active_jobs() or pauses()) and time.monotonic() < deadline:
        time.sleep(0.01)
    assert active_jobs() == 0 and pauses() == 0, "a worker job of an earlier test did not end within 30 s"


def test_overlapping_jobs_keep_the_collector_off_until_the_last_ends_then_freeze_the_survivors():
    assert gc.isenabled()
    frozen = gc.get_freeze_count()
    inner_started, outer_may_end = threading.Event(), threading.Event()
    seen: list[bool] = []

    def other_job() -> None:
        with collector_paused(freeze_after=True):
            inner_started.set()
            outer_may_end.wait(5)
        seen.append(gc.isenabled())  # the first job still runs: still off

    try:
        with collector_paused(freeze_after=False):
            assert not gc.isenabled()
            t = threading.Thread(target=other_job)
            t.start()
            assert inner_started.wait(5)
            kept = [[i] for i in range(1000)]  # survivors of the jobs
            outer_may_end.set()
            t.join(5)
        assert seen == [False]
        assert gc.isenabled()  # the last job ended
        assert gc.get_freeze_count() >= frozen + len(kept)  # one job asked: what survived is frozen
    finally:
        gc.unfreeze()
        gc.enable()


def test_a_job_that_raises_turns_the_collector_back_on():
    with pytest.raises(ValueError, match="boom"), collector_paused(freeze_after=False):
        raise ValueError("boom")
    assert gc.isenabled()


def test_a_job_shortens_the_switch_interval_until_the_last_job_ends():
    before = sys.getswitchinterval()
    assert before > JOB_SWITCH_INTERVAL_S  # the interpreter's default, 5 ms
    with collector_paused(freeze_after=False):
        assert sys.getswitchinterval() == pytest.approx(JOB_SWITCH_INTERVAL_S)
        with collector_paused(freeze_after=False):
            pass
        assert sys.getswitchinterval() == pytest.approx(JOB_SWITCH_INTERVAL_S)  # the outer job still runs
    assert sys.getswitchinterval() == pytest.approx(before)
    with pytest.raises(ValueError, match="boom"), collector_paused(freeze_after=False):
        raise ValueError("boom")
    assert sys.getswitchinterval() == pytest.approx(before)
