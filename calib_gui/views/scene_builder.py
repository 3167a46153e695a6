"""Building a big session's 3-D scene on a worker thread, so the window keeps drawing meanwhile.

:func:`core.present.scene.build_scene` is pure Python, ~30 ms per 1,000 touches
here (a 10,000-touch session: ~0.3 s on the GUI thread, measured with
``tests/benchmarks/bench_gui_big_session.py``).  :class:`SceneBuilder` runs it
on a :class:`QRunnable` and calls back on the GUI thread; only the newest
request is answered.  The worker reads ``results.session``: for a session this
big it is the solver's private copy (:mod:`calib_gui.session.scheduler` solves
sessions of more than ``BIG_SESSION_TOUCHES`` touches on a snapshot), which the
GUI never edits.
"""
from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from PySide6.QtCore import QCoreApplication, QDeadlineTimer, QObject, QRunnable, QThreadPool, Signal

from calib_gui.session.gc_pause import collector_paused
from core.calibration.results import Results
from core.present.marks import Wanted
from core.present.scene import Scene, build_scene

__all__ = ["SceneBuilder", "SceneGeometry"]

Done = Callable[[Scene | None, Exception | None, object], None]
Prepare = Callable[[Scene], object]


class _Job(QRunnable):
    def __init__(self, results: Results, ticket: int, relay: SceneBuilder, prepare: Prepare | None,
                 wanted: Sequence[Wanted] = ()) -> None:
        super().__init__()
        self._results, self._ticket, self._relay, self._prepare = results, ticket, relay, prepare
        self._wanted = tuple(wanted)

    def run(self) -> None:  # worker thread
        prepared = None
        try:
            with collector_paused(freeze_after=True):  # see calib_gui.session.gc_pause
                scene, error = build_scene(self._results.session, self._results, wanted=self._wanted), None
                if self._prepare is not None:
                    prepared = self._prepare(scene)
        except Exception as exc:  # noqa: BLE001 - reported on the GUI thread
            scene, error = None, exc
        try:
            self._relay._done.emit(self._ticket, (scene, prepared), error)
        except RuntimeError:  # "Signal source has been deleted": the view closed while it built
            pass


class SceneBuilder(QObject):
    """Builds scenes off the GUI thread; ``done(scene, error, prepared)`` is called on the GUI thread for the newest
    request, ``prepared`` being what ``prepare(scene)`` returned on the worker (arrays the view would compute)."""

    _done = Signal(int, object, object)

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._ticket = 0
        self._busy = False
        self._callback: Done | None = None
        self._done.connect(self._on_done)

    @property
    def busy(self) -> bool:
        return self._busy

    def build(self, results: Results, done: Done, prepare: Prepare | None = None, wanted: Sequence[Wanted] = ()) -> None:
        self._ticket += 1
        self._busy = True
        self._callback = done
        QThreadPool.globalInstance().start(_Job(results, self._ticket, self, prepare, wanted))

    def cancel(self) -> None:
        """Forget the running request (a scene built on the GUI thread replaced it)."""
        self._ticket += 1
        self._busy = False
        self._callback = None

    def wait(self, timeout_ms: int = 10_000) -> bool:
        """Run the event loop until the newest scene is drawn (tests, screenshots); True when it was."""
        deadline = QDeadlineTimer(timeout_ms)
        while self._busy and not deadline.hasExpired():
            QThreadPool.globalInstance().waitForDone(10)
            QCoreApplication.processEvents()
        return not self._busy

    def _on_done(self, ticket: int, built: tuple[Scene | None, object], error: Exception | None) -> None:
        if ticket != self._ticket:
            return  # an older request: a newer one is on its way
        self._busy = False
        callback, self._callback = self._callback, None
        if callback is not None:
            callback(built[0], error, built[1])


class SceneGeometry:
    """A scene's ``box()``, ``bounds()`` and ``focus_box(key)``, each computed once: each stacks every vertex
    of the scene (~30 ms for 10,000 touches) and every reframe asks again.  :meth:`prepare` computes them
    on the builder's worker (the scene is frozen), :meth:`use` hands them to the GUI thread's cache."""

    def __init__(self) -> None:
        self._scene: Scene | None = None
        self._cache: dict[tuple, Any] = {}

    @staticmethod
    def prepare(scene: Scene, focus: str | None) -> dict[tuple, Any]:
        out: dict[tuple, Any] = {("box",): scene.box(), ("bounds",): scene.bounds()}
        if focus:
            out[("focus_box", focus)] = scene.focus_box(focus)
        return out

    def use(self, scene: Scene | None, prepared: dict[tuple, Any] | None = None) -> None:
        self._scene, self._cache = scene, dict(prepared or {})

    def get(self, scene: Scene, name: str, *args: object) -> Any:
        """``scene.<name>(*args)``, from the cache when ``scene`` is the one in use."""
        if scene is not self._scene:
            self.use(scene)
        key = (name, *args)
        if key not in self._cache:
            self._cache[key] = getattr(scene, name)(*args)
        return self._cache[key]
