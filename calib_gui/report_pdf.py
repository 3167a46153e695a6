"""Render the calibration record (:class:`core.export.report_html.Report`) to PDF with Qt.

Registered for the core as entry point ``pdf`` in group
``basecal.report_renderers``; works without a display: when no Qt
application exists one is created, on the ``offscreen`` platform unless
``QT_QPA_PLATFORM`` says otherwise.  Pages are A4 at 300 dpi (QPdfWriter's
page size and resolution, never device-pixel page sizes, so text keeps its
point size); SVG figures are rasterised with QSvgRenderer at print
resolution and added to the QTextDocument as image resources.
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Any

PDF_DPI = 300
CSS_DPI = 96  # HTML sizes are CSS px

_app: Any = None  # the QGuiApplication this module created, kept alive


def ensure_gui_application() -> Any:
    """The running Qt application, or a new offscreen QGuiApplication."""
    global _app
    from PySide6.QtGui import QGuiApplication

    app = QGuiApplication.instance()
    if app is None:
        os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
        _app = app = QGuiApplication(["basecal-report"])
    return app


def figure_image(fig: Any, dpi: int = PDF_DPI) -> Any:
    """A QImage of a figure: SVG rasterised for ``dpi`` at its display size, PNG decoded.

    Raises
    ------
    ValueError
        The figure data cannot be read.
    """
    from PySide6.QtCore import QByteArray, QRectF, Qt
    from PySide6.QtGui import QImage, QPainter
    from PySide6.QtSvg import QSvgRenderer

    if fig.kind == "png":
        img = QImage.fromData(QByteArray(fig.data), "PNG")
        if img.isNull():
            raise ValueError(f"figure {fig.name}: not a readable PNG image")
        return img
    renderer = QSvgRenderer(QByteArray(fig.data))
    if not renderer.isValid():
        raise ValueError(f"figure {fig.name}: not a valid SVG image")
    scale = dpi / CSS_DPI
    img = QImage(round(fig.width * scale), round(fig.height * scale), QImage.Format.Format_ARGB32_Premultiplied)
    img.fill(Qt.GlobalColor.white)
    painter = QPainter(img)
    try:
        painter.setRenderHint(QPainter.RenderHint.Antialiasing, True)
        painter.setRenderHint(QPainter.RenderHint.TextAntialiasing, True)
        renderer.render(painter, QRectF(0, 0, img.width(), img.height()))
    finally:
        painter.end()
    return img


def render_pdf(report: Any, path: str | os.PathLike[str]) -> None:
    """Write ``report`` (a :class:`core.export.report_html.Report`) as an A4 PDF at ``path``.

    Raises
    ------
    OSError
        The PDF could not be written.
    ValueError
        A figure cannot be read.
    """
    ensure_gui_application()
    from PySide6.QtCore import QMarginsF, QUrl
    from PySide6.QtGui import QFont, QPageLayout, QPageSize, QPdfWriter, QTextDocument

    from calib_gui.tr import tr

    target = Path(path)
    doc = QTextDocument()
    doc.setDefaultFont(QFont("DejaVu Sans", 9))
    for fig in report.figures:
        doc.addResource(QTextDocument.ResourceType.ImageResource, QUrl(fig.name), figure_image(fig))
    doc.setHtml(report.html)
    writer = QPdfWriter(str(target))
    writer.setTitle(report.title)
    writer.setCreator("BaseCal")
    writer.setResolution(PDF_DPI)
    writer.setPageLayout(QPageLayout(QPageSize(QPageSize.PageSizeId.A4), QPageLayout.Orientation.Portrait,
                                     QMarginsF(0, 0, 0, 0), QPageLayout.Unit.Millimeter))
    doc.print_(writer)  # 2 cm margins and page numbers (QTextDocument.print_ on an unpaginated document)
    del writer  # closes the file
    if not target.exists() or target.stat().st_size == 0:
        raise OSError(tr("{0}: Qt wrote no PDF (is the folder writable?)").format(target))
