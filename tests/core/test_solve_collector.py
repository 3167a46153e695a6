"""``solve`` pauses the cyclic garbage collector while it runs and restores it as it found it."""
from __future__ import annotations

import gc
import importlib
import threading

import pytest

import core
from core.runtime import collector_paused

solve_module = importlib.import_module("core.solve")  # the module (``core.solve`` is also the function)


@pytest.fixture
def collector_state():
    was = gc.isenabled()
    yield
    if was:
        gc.enable()
    else:
        gc.disable()


def _record_during_solve(monkeypatch) -> list[bool]:
    seen: list[bool] = []
    place = solve_module.place_frames

    def spy(*args, **kwargs):
        seen.append(gc.isenabled())
        return place(*args, **kwargs)

    monkeypatch.setattr(solve_module, "place_frames", spy)
    return seen


@pytest.mark.parametrize("enabled", [True, False])
def test_the_collector_is_off_during_a_solve_and_as_before_after_it(monkeypatch, collector_state, enabled: bool) -> None:
    seen = _record_during_solve(monkeypatch)
    (gc.enable if enabled else gc.disable)()
    r = core.solve(core.load_session("sample_sessions/hbs150_paper.yaml"), diagnostics=True)
    assert r.ok and r.diagnostics is not None
    assert seen == [False]
    assert gc.isenabled() is enabled


def test_an_error_inside_still_restores_the_collector(monkeypatch, collector_state) -> None:
    def fail(*args, **kwargs):
        raise RuntimeError("boom")

    monkeypatch.setattr(solve_module, "place_frames", fail)
    gc.enable()
    with pytest.raises(RuntimeError, match="boom"):
        core.solve(core.load_session("sample_sessions/hbs150_paper.yaml"))
    assert gc.isenabled()


def test_overlapping_pauses_restore_the_collector_when_the_last_ends(collector_state) -> None:
    gc.enable()
    inside, leave = threading.Event(), threading.Event()

    def other() -> None:
        with collector_paused():
            inside.set()
            leave.wait(5)

    t = threading.Thread(target=other)
    with collector_paused():
        t.start()
        assert inside.wait(5)
    assert not gc.isenabled()  # the other pause is still running
    leave.set()
    t.join(5)
    assert gc.isenabled()
