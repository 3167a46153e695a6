"""GUI test fixtures: isolated QSettings, scripted dialogs and a ``main_window`` factory with cleanup."""
from __future__ import annotations

import os
from collections import deque
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

try:  # before any QApplication exists: the 3D view asks Qt to share OpenGL contexts
    import calib_gui.views.view3d  # noqa: F401
except Exception:  # noqa: BLE001 - the window tests cover a missing 3D view too
    pass

import pytest
from PySide6.QtCore import QCoreApplication, QSettings, Qt
from PySide6.QtWidgets import QApplication, QFileDialog, QLineEdit, QMessageBox

SAMPLES = Path(__file__).resolve().parents[2] / "sample_sessions"


@pytest.fixture(scope="session", autouse=True)
def application_look(qapp: QApplication) -> None:
    """The look the application gives itself (Fusion, its palette, the font with its CJK fallback), so text
    widths, and so what fits on a screen, are what the user sees."""
    from calib_gui import i18n
    from calib_gui.app import apply_style

    apply_style(qapp)
    i18n.setup_fonts(qapp)


@pytest.fixture
def chinese(qapp: QApplication) -> Iterator[None]:
    """The GUI in Simplified Chinese for one test (English again after it)."""
    from calib_gui import i18n

    assert i18n.install_translator("zh_CN")
    yield
    i18n.install_translator("en")


@pytest.fixture(autouse=True)
def isolated_qsettings(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    """Every QSettings a test (or the code under test) opens lives in a temp folder, never the user's."""
    folder = tmp_path_factory.mktemp("qsettings")
    old = QCoreApplication.organizationName(), QCoreApplication.applicationName(), QSettings.defaultFormat()
    QCoreApplication.setOrganizationName("BaseCal-tests")
    QCoreApplication.setApplicationName("basecal-gui-tests")
    QSettings.setDefaultFormat(QSettings.Format.IniFormat)
    for scope in (QSettings.Scope.UserScope, QSettings.Scope.SystemScope):
        QSettings.setPath(QSettings.Format.IniFormat, scope, str(folder))
        QSettings.setPath(QSettings.Format.NativeFormat, scope, str(folder))
    yield folder
    QCoreApplication.setOrganizationName(old[0])
    QCoreApplication.setApplicationName(old[1])
    QSettings.setDefaultFormat(old[2])


@pytest.fixture
def settings(tmp_path: Path) -> QSettings:
    return QSettings(str(tmp_path / "settings.ini"), QSettings.Format.IniFormat)


class Dialogs:
    """Scripted answers for the static dialogs; every dialog shown is recorded.

    ``answers`` feeds ``QMessageBox.question``, ``files`` feeds the file
    dialogs.  A dialog with no scripted answer fails the test (it would block).
    """

    def __init__(self) -> None:
        self.answers: deque[Any] = deque()
        self.files: deque[str] = deque()
        self.shown: list[tuple[str, str, str]] = []

    def question(self, _parent: Any, title: str, text: str, *args: Any) -> Any:
        self.shown.append(("question", title, text))
        if not self.answers:
            raise AssertionError(f"unexpected question dialog: {title}: {text}")
        return self.answers.popleft()

    def message(self, kind: str) -> Callable[..., Any]:
        def show(_parent: Any, title: str, text: str, *args: Any) -> Any:
            self.shown.append((kind, title, text))
            return QMessageBox.StandardButton.Ok
        return show

    def file(self, kind: str) -> Callable[..., Any]:
        def ask(*args: Any, **kwargs: Any) -> Any:
            self.shown.append((kind, str(args[1]) if len(args) > 1 else "", ""))
            if not self.files:
                raise AssertionError(f"unexpected file dialog: {kind}")
            value = self.files.popleft()
            return value if kind == "dir" else (value, "")
        return ask

    def kinds(self) -> list[str]:
        return [k for k, _, _ in self.shown]


@pytest.fixture
def dialogs(monkeypatch: pytest.MonkeyPatch) -> Dialogs:
    d = Dialogs()
    monkeypatch.setattr(QMessageBox, "question", d.question)
    for kind in ("critical", "warning", "information"):
        monkeypatch.setattr(QMessageBox, kind, d.message(kind))
    monkeypatch.setattr(QFileDialog, "getOpenFileName", d.file("open"))
    monkeypatch.setattr(QFileDialog, "getSaveFileName", d.file("save"))
    monkeypatch.setattr(QFileDialog, "getExistingDirectory", d.file("dir"))
    return d


@pytest.fixture
def main_window(qtbot: Any, tmp_path: Path, settings: QSettings, dialogs: Dialogs) -> Iterator[Callable[..., Any]]:
    """Factory: ``main_window(path_or_None, session=None, alignment=None, recovery=True, ...)`` -> shown MainWindow.

    Windows are closed at the end without the unsaved-changes question.
    """
    from calib_gui.controller import SessionController
    from calib_gui.main_window import MainWindow
    from calib_gui.session.autosave import RecoveryStore
    from core.io.session_file import load_session

    made: list[Any] = []

    def make(path: str | Path | None = None, *, session: Any = None, alignment: Any = None, recovery: bool | Path = True,
             view3d_factory: Any = None, autosave_ms: int = 60_000, show: bool = True, background: bool = False,
             robot: Any = "auto") -> Any:
        if path is not None and session is None:
            session = load_session(path)
        ctl = SessionController(session, path, background=background)
        store = None
        if recovery:
            store = RecoveryStore(recovery if isinstance(recovery, Path) else tmp_path / "recovery")
        w = MainWindow(ctl, settings, recovery=store, alignment=alignment, view3d_factory=view3d_factory,
                       autosave_ms=autosave_ms, robot=robot)
        made.append(w)
        if show:
            w.show()
            qtbot.waitExposed(w)
        ctl.wait_idle()
        return w

    yield make
    import shiboken6

    for w in made:
        if not shiboken6.isValid(w):
            continue
        w.ctl.mark_clean()
        w.close()
        w.deleteLater()


def sample(name: str) -> Path:
    return SAMPLES / name


def activate(qtbot: Any, w: Any) -> None:
    """Make ``w`` the active window (Xvfb has no window manager to do it)."""
    w.activateWindow()
    qtbot.waitUntil(lambda: QApplication.activeWindow() is w)


def key(qtbot: Any, k: Any, mods: Any = Qt.KeyboardModifier.NoModifier) -> None:
    """A real key press on whatever has the keyboard focus."""
    QApplication.processEvents()
    target = QApplication.focusWidget()
    assert target is not None, "nothing has keyboard focus"
    qtbot.keyClick(target, k, mods)
    QApplication.processEvents()


def type_cells(qtbot: Any, cells: list[str]) -> None:
    """Type each text into the current cell (its first key opens the editor), Tab between them, Enter after the last."""
    for i, cell in enumerate(cells):
        qtbot.keyClicks(QApplication.focusWidget(), cell[0])
        editor = QApplication.focusWidget()
        assert isinstance(editor, QLineEdit), f"typing {cell!r} did not open an editor"
        qtbot.keyClicks(editor, cell[1:])
        key(qtbot, Qt.Key.Key_Return if i == len(cells) - 1 else Qt.Key.Key_Tab)


def require_gl(monkeypatch: Any) -> None:
    """An OpenGL test's start: the environment's BASECAL_NO_GL lifted, and OpenGL working (with
    ``BASECAL_REQUIRE_GL=1``, as CI runs the ``gl`` tests under xvfb-run, its absence fails the test)."""
    from calib_gui.views.view3d import gl_status

    monkeypatch.delenv("BASECAL_NO_GL", raising=False)
    ok, reason = gl_status()
    if not ok:
        if os.environ.get("BASECAL_REQUIRE_GL") == "1":
            pytest.fail(f"BASECAL_REQUIRE_GL=1 but {reason}")
        pytest.skip(reason)
