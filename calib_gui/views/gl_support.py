"""Whether this process can draw with OpenGL: decided once per platform, with the reason when it cannot.

Qt's ``offscreen`` platform has no OpenGL: a ``GLViewWidget`` fails there and
its ``renderToArray()`` segfaults, so none is ever created there.
``BASECAL_NO_GL=1`` forces the 2-D fallback.

pyqtgraph caches its compiled shader programs per item class, i.e. for ONE
OpenGL context: a second ``GLViewWidget`` (even after the first is deleted)
draws nothing unless contexts are shared.  Importing this module before the
``QApplication`` exists sets ``Qt.AA_ShareOpenGLContexts``; when the
application was created without it, only the first GL view of the process
uses OpenGL (:func:`note_gl_view`) and later ones fall back, with the reason.
"""
from __future__ import annotations

import os

from PySide6.QtCore import QCoreApplication, Qt
from PySide6.QtGui import QGuiApplication, QOffscreenSurface, QOpenGLContext

from calib_gui.tr import tr

__all__ = ["NO_GL_PLATFORMS", "gl_status", "note_gl_view"]

NO_GL_PLATFORMS = ("offscreen", "minimal")

_gl_cache: dict[str, tuple[bool, str]] = {}
_gl_views_made = 0  # GL views created in this process

if QCoreApplication.instance() is None:
    QCoreApplication.setAttribute(Qt.ApplicationAttribute.AA_ShareOpenGLContexts)


def gl_status() -> tuple[bool, str]:
    """(usable, reason): can this process draw with OpenGL?

    ``reason`` is empty when usable, else a status-bar sentence ending in
    "showing 2-D projections".  Needs a ``QGuiApplication``.
    """
    if os.environ.get("BASECAL_NO_GL", "").strip() not in ("", "0"):
        return False, tr("OpenGL disabled (BASECAL_NO_GL=1): showing 2-D projections")
    platform = QGuiApplication.platformName()
    if platform in NO_GL_PLATFORMS:
        return False, tr("OpenGL unavailable ({0} platform): showing 2-D projections").format(platform)
    if platform not in _gl_cache:
        _gl_cache[platform] = _probe_gl()
    if _gl_cache[platform][0] and _gl_views_made and not QCoreApplication.testAttribute(
            Qt.ApplicationAttribute.AA_ShareOpenGLContexts):
        return False, ("OpenGL contexts are not shared (Qt.AA_ShareOpenGLContexts was not set before the "
                       "QApplication): showing 2-D projections")
    return _gl_cache[platform]


def note_gl_view() -> None:
    """Count a GL view made (a second one needs shared contexts: see :func:`gl_status`)."""
    global _gl_views_made
    _gl_views_made += 1


def _probe_gl() -> tuple[bool, str]:
    try:
        import OpenGL.GL  # noqa: F401  (PyOpenGL, needed by pyqtgraph.opengl)
    except Exception as exc:  # ImportError, or a missing libGL
        return False, tr("OpenGL unavailable (PyOpenGL: {0}): showing 2-D projections").format(exc)
    ctx = QOpenGLContext()
    if not ctx.create():
        return False, tr("OpenGL unavailable (no OpenGL context could be created): showing 2-D projections")
    surface = QOffscreenSurface()
    surface.setFormat(ctx.format())
    surface.create()
    try:
        if not surface.isValid() or not ctx.makeCurrent(surface):
            return False, tr("OpenGL unavailable (the OpenGL context cannot be made current): showing 2-D projections")
        fmt = ctx.format()
        version = (fmt.majorVersion(), fmt.minorVersion())
        ctx.doneCurrent()
        if version < (2, 0):
            return False, f"OpenGL {version[0]}.{version[1]} is too old (2.0 needed): showing 2-D projections"
        return True, ""
    finally:
        surface.destroy()
