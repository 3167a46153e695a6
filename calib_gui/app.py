"""``basecal-gui [SESSION] [--screenshot FILE]``: the BaseCal desktop application.

With no SESSION the last session is reopened (or a new one started).
``--screenshot FILE`` renders the window to a PNG and exits (docs, checks);
``--tab`` picks the tab shown (``guided``: the Positioner tab in guided mode),
``--size`` the window size, ``--language`` the GUI language.
Unexpected exceptions are logged and shown in a non-modal dialog; the window
keeps running.
"""
from __future__ import annotations

import argparse
import logging
import logging.handlers
import sys
import threading
import traceback
from collections.abc import Callable, Sequence
from pathlib import Path
from types import TracebackType

from PySide6.QtCore import QPoint, QRect, QSettings, QStandardPaths, Qt, QTimer
from PySide6.QtGui import QColor, QIcon, QImage, QPainter, QPalette
from PySide6.QtWidgets import QApplication, QMessageBox, QStyleFactory, QWidget

from calib_gui.tr import tr

_log = logging.getLogger("calib_gui")

ORGANIZATION = "BaseCal"
APPLICATION = "basecal-gui"
#: What --tab shows first: a tab's index ("guided": the Positioner tab in guided mode).
TABS = {"positioner": 0, "multi-robot": 1, "cell": 2, "guided": 0}


def parse_args(argv: Sequence[str] | None) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog="basecal-gui", description="BaseCal: base-frame calibration of multi-robot cells")
    p.add_argument("session", nargs="?", help="session file to open (default: the last one)")
    p.add_argument("--screenshot", metavar="FILE", help="render the window to a PNG file and exit")
    p.add_argument("--tab", choices=list(TABS), default="positioner", help="tab to show first (with --screenshot)")
    p.add_argument("--size", default="1800x1050", help="window size for --screenshot, WIDTHxHEIGHT")
    p.add_argument("--language", choices=["en", "zh_CN"], help="GUI language for this run (default: View > Language)")
    return p.parse_args(list(argv) if argv is not None else None)


def apply_style(app: QApplication) -> None:
    """Fusion with an explicit light palette: the same look on every platform and offscreen."""
    app.setStyle(QStyleFactory.create("Fusion"))
    pal = QPalette()
    R, G = QPalette.ColorRole, QPalette.ColorGroup
    colors = {
        R.Window: "#efefef", R.WindowText: "#1a1a1a", R.Base: "#ffffff", R.AlternateBase: "#f5f7fa",
        R.ToolTipBase: "#ffffdc", R.ToolTipText: "#1a1a1a", R.Text: "#1a1a1a", R.Button: "#e6e6e6",
        R.ButtonText: "#1a1a1a", R.BrightText: "#ffffff", R.Highlight: "#2f65ca", R.HighlightedText: "#ffffff",
        R.Link: "#2f65ca", R.PlaceholderText: "#8a8a8a", R.Light: "#ffffff", R.Midlight: "#dcdcdc",
        R.Mid: "#b4b4b4", R.Dark: "#8c8c8c", R.Shadow: "#505050",
    }
    for role, color in colors.items():
        pal.setColor(role, QColor(color))
    for role in (R.WindowText, R.Text, R.ButtonText):
        pal.setColor(G.Disabled, role, QColor("#9a9a9a"))
    app.setPalette(pal)


def data_folder() -> Path:
    loc = QStandardPaths.writableLocation(QStandardPaths.StandardLocation.AppDataLocation)
    return Path(loc) if loc else Path.home() / ".basecal"


def setup_logging(folder: Path) -> Path | None:
    """Log warnings and errors to ``folder/basecal-gui.log`` (rotated)."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
        path = folder / "basecal-gui.log"
        handler = logging.handlers.RotatingFileHandler(path, maxBytes=1_000_000, backupCount=3, encoding="utf-8")
    except OSError:
        return None
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(name)s: %(message)s"))
    root = logging.getLogger()
    root.addHandler(handler)
    root.setLevel(logging.INFO)
    return path


ExceptHook = Callable[[type[BaseException], BaseException, TracebackType | None], None]


def make_excepthook(log_file: Path | None = None, parent: Callable[[], QWidget | None] | None = None,
                    max_dialogs: int = 3) -> ExceptHook:
    """A ``sys.excepthook`` that logs the traceback and shows it in a non-modal dialog (never exits)."""
    open_dialogs: list[QMessageBox] = []

    def hook(etype: type[BaseException], value: BaseException, tb: TracebackType | None) -> None:
        if issubclass(etype, KeyboardInterrupt):
            sys.__excepthook__(etype, value, tb)
            return
        text = "".join(traceback.format_exception(etype, value, tb))
        _log.error("unexpected error\n%s", text)
        if QApplication.instance() is None or len(open_dialogs) >= max_dialogs:
            return
        #: Title of the dialog that shows a bug's traceback (BaseCal keeps running).
        box = QMessageBox(QMessageBox.Icon.Critical, tr("Unexpected error"), f"{etype.__name__}: {value}",
                          QMessageBox.StandardButton.Close, parent() if parent else None)
        box.setInformativeText(tr("BaseCal keeps running; your session is unchanged.")
                               + ("\n" + tr("Details are in {0}.").format(log_file) if log_file else ""))
        box.setDetailedText(text)
        box.setWindowModality(Qt.WindowModality.NonModal)
        box.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
        box.finished.connect(lambda _r, b=box: open_dialogs.remove(b) if b in open_dialogs else None)
        open_dialogs.append(box)
        box.show()

    hook.dialogs = open_dialogs  # type: ignore[attr-defined]
    return hook


def main(argv: Sequence[str] | None = None) -> int:
    args = parse_args(argv)
    try:  # before the QApplication: it asks Qt to share OpenGL contexts
        from .views import view3d  # noqa: F401
    except Exception as exc:  # noqa: BLE001 - the window shows why there is no 3D view
        _log.warning("3D view unavailable: %s", exc)
    app = QApplication.instance() or QApplication(sys.argv[:1])
    app.setOrganizationName(ORGANIZATION)
    app.setApplicationName(APPLICATION)
    apply_style(app)
    import resources

    from . import i18n

    i18n.setup_fonts(app)
    i18n.install_translator(args.language or i18n.language(QSettings()))

    app.setWindowIcon(QIcon(str(resources.path("basecal.svg"))))

    from core.errors import BaseCalError

    from .controller import SessionController
    from .main_window import MainWindow
    from .session.autosave import RecoveryStore

    folder = data_folder()
    log_file = setup_logging(folder)
    window_ref: list[QWidget] = []
    sys.excepthook = make_excepthook(log_file, lambda: window_ref[0] if window_ref else None)
    threading.excepthook = lambda a: _log.error("error in thread %s", a.thread, exc_info=(a.exc_type, a.exc_value, a.exc_traceback))

    settings = QSettings()
    shot = args.screenshot is not None
    recovery = None
    if not shot:
        try:
            recovery = RecoveryStore(folder / "recovery")
        except OSError as exc:
            _log.warning("no recovery copies: %s", exc)
    controller = SessionController()
    window = MainWindow(controller, settings, recovery=recovery, alignment="auto")
    window_ref.append(window)
    session = args.session
    if session is None and not shot:
        recent = window.recent_files()
        session = recent[0] if recent and Path(recent[0]).is_file() else None
    if session is not None:
        if shot:
            try:
                controller.open(session)
            except BaseCalError as exc:
                print(f"basecal-gui: {exc}", file=sys.stderr)
                return 2
        else:
            window.open_path(session, ask=False)
    window.tabs.setCurrentIndex(TABS[args.tab])
    if args.tab == "guided":
        window.positioner_tab.guide_action.setChecked(True)
    if shot:
        return _screenshot(app, window, args.screenshot, args.size)
    window.show()
    QTimer.singleShot(0, window.offer_recovery)
    return app.exec()


def window_image(window: QWidget) -> QImage:
    """``window.grab()`` with the OpenGL 3-D view painted in from its own framebuffer grab.

    A widget grab of the whole window renders the GL canvas without what is
    painted over it with QPainter (the labels); ``grab_image()`` has them.
    """
    image = window.grab().toImage()
    view = getattr(window, "view3d", None)
    if view is None or not getattr(view, "uses_gl", False) or not view.isVisible():
        return image
    gl = view.grab_image()
    if gl.isNull():
        return image
    top_left = view.canvas.mapTo(window, QPoint(0, 0))
    painter = QPainter(image)
    painter.drawImage(QRect(top_left, view.canvas.size()), gl)
    painter.end()
    return image


def _screenshot(app: QApplication, window: QWidget, path: str, size: str) -> int:
    try:
        w, h = (int(v) for v in size.lower().split("x"))
    except ValueError:
        print(f"basecal-gui: --size: expected WIDTHxHEIGHT, got '{size}'", file=sys.stderr)
        return 2
    window.resize(w, h)
    window.show()
    for _ in range(5):
        app.processEvents()
    window.flush()  # type: ignore[attr-defined]
    for _ in range(3):
        app.processEvents()
    ok = window_image(window).save(path, "PNG")
    window.hide()
    if not ok:
        print(f"basecal-gui: cannot write screenshot {path}", file=sys.stderr)
        return 2
    print(path)
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
