"""Languages and fonts of the GUI: Qt translators from ``resources/i18n/*.qm`` and a CJK-capable font.

Every visible string goes through ``QCoreApplication.translate`` (``tr``);
the sources are ``resources/i18n/basecal_<lang>.ts`` (``pyside6-lupdate``),
compiled to ``.qm`` with ``pyside6-lrelease`` and shipped as package data.
After changing texts::

    python -m tests.support.note_templates   (after changing a core message: relists calib_gui/core_notes.py)
    pyside6-lupdate -no-obsolete $(git ls-files 'calib_gui/*.py') -ts resources/i18n/basecal_zh_CN.ts
    (same for basecal_en.ts; translate the new messages, e.g. in pyside6-linguist)
    pyside6-lrelease resources/i18n/basecal_zh_CN.ts -qm resources/i18n/basecal_zh_CN.qm

(``tests/gui/test_i18n.py`` fails while a text is untranslated or a .qm is stale.)
The language is chosen in View > Language and remembered in QSettings
(``language``); it applies at the next start, and the menu's title says so
(the window is built once, so a live switch would have to rebuild every tab).

Texts the core makes (problems, warnings, verdicts, suggestions, device
faults) arrive as :class:`core.note.Note`; :mod:`calib_gui.core_text` shows
them translated (their templates are listed in :mod:`calib_gui.core_notes`,
which lupdate reads like any other GUI module).  Device docks show a device
fault as a translated heading chosen by the core's error class over the
core's one-line detail, translated the same way while ports, addresses and
the controller's own words stay as they are: :mod:`calib_gui.panels.device_texts`.

Chinese names (a positioner called 左变位机) need a font with CJK glyphs:
Debian's ``fonts-noto-cjk`` ("Noto Sans CJK SC").  :func:`setup_fonts` puts the
first installed CJK family behind the Latin one, so Latin text keeps its look
and CJK text never shows as boxes, on every platform plugin (offscreen too).
"""
from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QCoreApplication, QLibraryInfo, QLocale, QSettings, QTranslator
from PySide6.QtGui import QFont, QFontDatabase, QGuiApplication

import resources

#: Language code -> its name in that language (as the menu shows it).
LANGUAGES = {"en": "English", "zh_CN": "简体中文"}
SETTINGS_KEY = "language"
I18N = Path(resources.path("i18n"))
#: Latin family first (the look of the GUI), then CJK families tried in order.
LATIN_FAMILY = "DejaVu Sans"
CJK_FAMILIES = ("Noto Sans CJK SC", "Noto Sans SC", "Source Han Sans SC", "WenQuanYi Zen Hei", "Noto Serif CJK SC",
                "Droid Sans Fallback")

_installed: list[QTranslator] = []


def language(settings: QSettings) -> str:
    """The chosen language code; by default the system's when we have it, else English."""
    chosen = str(settings.value(SETTINGS_KEY, "") or "")
    if chosen in LANGUAGES:
        return chosen
    system = QLocale.system().name()
    return system if system in LANGUAGES else ("zh_CN" if system.startswith("zh") else "en")


def qm_path(code: str) -> Path:
    return I18N / f"basecal_{code}.qm"


def install_translator(code: str) -> bool:
    """Install the translator of ``code`` (English: none needed), replacing any installed before."""
    app = QCoreApplication.instance()
    for t in _installed:
        app.removeTranslator(t)
    _installed.clear()
    if code == "en":
        return True
    t = QTranslator(app)
    if not t.load(str(qm_path(code))):
        return False
    # Qt's own texts (dialog buttons: Close, Cancel, Yes, No; context menus), from the Qt installation
    qt = QTranslator(app)
    if qt.load(f"qtbase_{code}", QLibraryInfo.path(QLibraryInfo.LibraryPath.TranslationsPath)):
        app.installTranslator(qt)
        _installed.append(qt)
    app.installTranslator(t)
    _installed.append(t)
    return True


def cjk_family() -> str | None:
    """The first installed family of :data:`CJK_FAMILIES` (None: Chinese would show as boxes)."""
    have = set(QFontDatabase.families())
    return next((f for f in CJK_FAMILIES if f in have), None)


def setup_fonts(app: QGuiApplication) -> str | None:
    """Give the application font a CJK fallback; returns the CJK family used (None when none is installed)."""
    cjk = cjk_family()
    font = QFont(app.font())
    families = [LATIN_FAMILY] if LATIN_FAMILY in QFontDatabase.families() else list(font.families())[:1]
    if cjk:
        families.append(cjk)
    font.setFamilies(families)
    app.setFont(font)
    return cjk


__all__ = ["CJK_FAMILIES", "LANGUAGES", "SETTINGS_KEY", "cjk_family", "install_translator", "language", "qm_path", "setup_fonts"]
