"""report.pdf through Qt (offscreen): pages, A4, readable text, the numbers, the figures.

The PDF is checked with poppler-utils (pdfinfo, pdftotext, pdfimages), not with Qt.
"""
from __future__ import annotations

import os
import re
import statistics
import subprocess
import sys
from importlib.metadata import entry_points
from pathlib import Path

import pytest

from calib_gui.report_pdf import CSS_DPI, PDF_DPI, figure_image, render_pdf
from core import load_session, solve
from core.analysis.diagnostics import solution_tables
from core.export.bundle import RENDERER_GROUP, export_bundle
from core.export.report_html import Figure, build_report, circle_figure

ROOT = Path(__file__).resolve().parents[2]
SAMPLES = ROOT / "sample_sessions"


def tool(*args: str) -> str:
    out = subprocess.run(list(args), capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, f"{args[0]} failed: {out.stderr}"
    return out.stdout


def pdf_text(path: Path) -> str:
    text = tool("pdftotext", "-layout", str(path), "-")
    for lig, letters in (("\ufb00", "ff"), ("\ufb01", "fi"), ("\ufb02", "fl"), ("\ufb03", "ffi"), ("\ufb04", "ffl")):
        text = text.replace(lig, letters)  # the PDF's font joins letters; pdftotext keeps the ligature
    return text


def pdf_info(path: Path) -> dict[str, str]:
    return dict(line.split(":", 1) for line in tool("pdfinfo", str(path)).splitlines() if ":" in line)


def pdf_images(path: Path) -> list[tuple[int, int, int]]:
    """(page, width, height) of every image in the PDF."""
    rows = tool("pdfimages", "-list", str(path)).splitlines()[2:]
    return [(int(r.split()[0]), int(r.split()[3]), int(r.split()[4])) for r in rows if r.strip() and r.split()[2] == "image"]


def non_white_fraction(img) -> float:
    """Share of pixels darker than light grey, sampled on a grid."""
    w, h = img.width(), img.height()
    step = max(1, min(w, h) // 200)
    dark = total = 0
    for y in range(0, h, step):
        for x in range(0, w, step):
            c = img.pixelColor(x, y)
            total += 1
            dark += (c.red() + c.green() + c.blue()) < 600
    return dark / total


@pytest.fixture(params=["hbs150_paper.yaml", "cell3_positioner.yaml"])
def bundle(request, qtbot, tmp_path):
    path = SAMPLES / request.param
    s = load_session(path)
    r = solve(s)
    out = export_bundle(s, r, tmp_path, path, operator="Ada Lovelace", pdf_renderer=render_pdf)
    assert out.warnings == ()
    return s, r, out


def test_pdf_is_a4_with_pages_and_key_numbers(bundle):
    s, r, out = bundle
    pdf = out.folder / "report.pdf"
    assert pdf in out.files and pdf.read_bytes().startswith(b"%PDF")
    info = pdf_info(pdf)
    assert int(info["Pages"]) >= 3
    w, h = (float(v) for v in re.match(r"\s*([\d.]+) x ([\d.]+) pts", info["Page size"]).groups())
    assert abs(w - 595.28) < 1 and abs(h - 841.89) < 1  # A4
    assert info["Title"].strip() == f"Calibration record - {s.name}"
    text = pdf_text(pdf)
    flat = " ".join(text.split())
    for needle in ("Base-frame calibration record", s.name, "Ada Lovelace", "Three-touch solutions", "Touches", "Sign-off",
                   "Warnings and errors", "PASS", "Solution 4", f"BaseCal version {__import__('core').__version__}"):
        assert needle in flat, needle
    for _, fit in r.positioners:
        assert f"{fit.link_length:.3f} ± {fit.sigma['link_length']:.3f} mm" in flat
        for a in fit.axes:
            assert f"{a.radius:.3f} ± {a.sigma['radius']:.3f}" in flat
            for v in a.origin:
                assert f"{v:.3f}" in flat
    for q in r.pairs:
        for v in q.transform[:3, 3]:
            assert f"{v:.3f}" in flat
    for link in solution_tables(s, r)[1]:  # the paper's Table III, per solution pair
        assert all(f"Solution {i + 1}" in flat and f"{v:.3f}" in flat for i, v in enumerate(link.values))
    for p in s.positioners:
        for axis in p.axes:
            for t in axis.touches:
                assert re.search(rf"\b{t.label}\b", flat) and f"{t.xyz[0]:.3f}" in flat
    pages = text.split("\f")
    assert all(p.strip() for p in pages if p is not pages[-1]), "a blank page"


def test_pdf_text_keeps_its_point_size(bundle):
    _, _, out = bundle
    html = tool("pdftotext", "-bbox", str(out.folder / "report.pdf"), "-")
    words = [(m.group(5), float(m.group(4)) - float(m.group(2)))
             for m in re.finditer(r'<word xMin="([\d.]+)" yMin="([\d.]+)" xMax="([\d.]+)" yMax="([\d.]+)">([^<]*)</word>', html)]
    heights = {w: h for w, h in words}
    assert heights["Base-frame"] > 14  # the 17 pt title
    body = statistics.median(h for _, h in words)
    assert 7 < body < 14, body  # 8-9.5 pt text, not shrunk to device pixels


def test_no_word_of_a_wide_touch_table_is_broken(qtbot, tmp_path):
    """A tracked pair's table has 11 columns: at 8 pt Qt broke its "alignment" header as "alignmen / t"; set in
    7 pt (class ``wide``), every header and number of every touch table stays whole."""
    s = load_session(SAMPLES / "track_positioner.yaml")
    html = build_report(s, solve(s)).html
    wide = re.findall(r'<table class="wide".*?colspan="\d+">([^<]*)<', html, re.S)
    assert wide == ["Robot pairs (the slave&#x27;s base in the master&#x27;s base)",  # 12 columns: pose and sigmas
                    "Pair A \u2190 B (least_squares): master and slave readings"]  # the others keep 8 pt
    render_pdf(build_report(s, solve(s)), tmp_path / "r.pdf")
    words = re.findall(r"<word [^>]*>([^<]*)</word>", tool("pdftotext", "-bbox", str(tmp_path / "r.pdf"), "-"))
    # the two axes', the pair's and the track's headers (and a header repeated on the next page), each whole
    assert {w for w in words if w.startswith("alignmen")} == {"alignment"} and words.count("alignment") >= 4
    for t in s.pairs[0].touches:
        assert all(f"{v:.3f}" in words for v in t.master + t.slave)


def test_pdf_has_every_figure_at_print_resolution_and_none_is_empty(bundle, tmp_path):
    _, r, out = bundle
    report = build_report(r.session, r)
    images = pdf_images(out.folder / "report.pdf")
    assert len(images) == len(report.figures)
    for (_, w, h), fig in zip(images, report.figures):
        assert (w, h) == (round(fig.width * PDF_DPI / CSS_DPI), round(fig.height * PDF_DPI / CSS_DPI))
    tool("pdfimages", "-png", str(out.folder / "report.pdf"), str(tmp_path / "img"))
    from PySide6.QtGui import QImage

    for png in sorted(tmp_path.glob("img-*.png")):
        img = QImage(str(png))
        assert not img.isNull() and non_white_fraction(img) > 0.01, png


def test_figure_image_rasterises_svg_for_300_dpi(qtbot):
    s = load_session(SAMPLES / "hbs150_paper.yaml")
    r = solve(s)
    (p_i, fit), = r.positioners
    fig = circle_figure(r, p_i, fit, 0, "c.svg")
    img = figure_image(fig)
    assert (img.width(), img.height()) == (round(fig.width * 300 / 96), round(fig.height * 300 / 96))
    assert non_white_fraction(img) > 0.01
    # the four touch markers are drawn in blue
    blue = sum(1 for y in range(0, img.height(), 2) for x in range(0, img.width() // 2, 2)
               if (lambda c: c.blue() > 140 and c.red() < 60 and c.green() < 120)(img.pixelColor(x, y)))
    assert blue > 40
    with pytest.raises(ValueError, match="figure bad.svg: not a valid SVG image"):
        figure_image(Figure("bad.svg", "svg", b"<svg", 10, 10))


def test_snapshot_png_is_printed_instead_of_the_projection(qtbot, tmp_path):
    from PySide6.QtCore import QBuffer, QIODevice, Qt
    from PySide6.QtGui import QColor, QImage, QPainter

    img = QImage(800, 450, QImage.Format.Format_RGB32)
    img.fill(QColor("#203040"))
    painter = QPainter(img)
    painter.fillRect(100, 100, 300, 200, Qt.GlobalColor.yellow)
    painter.end()
    buf = QBuffer()
    buf.open(QIODevice.OpenModeFlag.WriteOnly)
    img.save(buf, "PNG")
    s = load_session(SAMPLES / "hbs150_paper.yaml")
    out = export_bundle(s, solve(s), tmp_path, "h.yaml", pdf_renderer=render_pdf, snapshot_png=bytes(buf.data()))
    images = pdf_images(out.folder / "report.pdf")
    assert images[0][1:] == (800, 450)
    assert "3-D view of the cell" in pdf_text(out.folder / "report.pdf")


def test_render_pdf_creates_its_own_offscreen_application(tmp_path):
    code = (
        "from core import load_session, solve\n"
        "from core.export.report_html import build_report\n"
        "from calib_gui.report_pdf import render_pdf\n"
        "from PySide6.QtGui import QGuiApplication\n"
        "s = load_session('sample_sessions/hbs150_paper.yaml')\n"
        "assert QGuiApplication.instance() is None\n"
        f"render_pdf(build_report(s, solve(s)), {str(tmp_path / 'r.pdf')!r})\n"
        "print(QGuiApplication.platformName())\n"
    )
    env = {k: v for k, v in os.environ.items() if k not in ("QT_QPA_PLATFORM", "DISPLAY", "WAYLAND_DISPLAY")}
    proc = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split()[-1] == "offscreen"
    assert int(pdf_info(tmp_path / "r.pdf")["Pages"]) >= 3


def test_unwritable_pdf_path_raises(qtbot, tmp_path):
    s = load_session(SAMPLES / "dual_rb08.yaml")
    with pytest.raises(OSError, match="Qt wrote no PDF"):
        render_pdf(build_report(s, solve(s)), tmp_path / "missing" / "r.pdf")


def test_registered_pdf_entry_point_is_this_renderer():
    eps = [ep for ep in entry_points(group=RENDERER_GROUP) if ep.name == "pdf"]
    assert all(ep.value == "calib_gui.report_pdf:render_pdf" for ep in eps), [ep.value for ep in eps]
    for ep in eps:
        assert ep.load() is render_pdf
