"""The report's figures (matplotlib SVG): deterministic bytes, searchable text, and no import cost for ``solve``."""
from __future__ import annotations

import datetime as dt
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from core import load_session, solve
from core.export.figures import Figure, pair_figure, png_size
from core.export.report_html import build_report

ROOT = Path(__file__).resolve().parents[3]
SAMPLES = ROOT / "sample_sessions"
NS = "{http://www.w3.org/2000/svg}"
NOW = dt.datetime(2026, 1, 2, 3, 4, 5, tzinfo=dt.timezone.utc)


def texts(fig: Figure) -> list[str]:
    return ["".join(t.itertext()) for t in ET.fromstring(fig.data).iter(f"{NS}text")]


def test_two_exports_of_a_session_have_identical_figures():
    s = load_session(SAMPLES / "cell3_loop.yaml")
    r = solve(s)
    one, two = build_report(s, r, created=NOW), build_report(s, r, created=NOW)
    assert [f.name for f in one.figures] == [f.name for f in two.figures] and len(one.figures) == 8
    assert all(a.data == b.data for a, b in zip(one.figures, two.figures))
    assert one.standalone_html() == two.standalone_html()
    assert all(b"<dc:date>" not in f.data for f in one.figures)


def test_circle_figure_text_names_touches_radius_sigma_and_magnification():
    s = load_session(SAMPLES / "hbs150_paper.yaml")
    r = solve(s)
    fig = build_report(s, r).figures[1]
    (_, fit), = r.positioners
    words = texts(fig)
    assert f"r = {fit.axes[0].radius:.3f} mm" in " ".join(words)
    assert [w for w in words if re.fullmatch(r"B\d \(-?\d+\u00b0\)", w)] == ["B1 (-30\u00b0)", "B2 (0\u00b0)", "B3 (30\u00b0)", "B4 (60\u00b0)"]
    assert any(w.startswith("dashed: touch \u03c3 = ") for w in words)
    assert any(re.search(r"radial deviations drawn \u00d7\d+", w) for w in words)
    assert f"RMS {fit.axes[0].rms:.3f}, max {fit.axes[0].max:.3f} mm (3-D distance to the fit)" in words


def test_pair_figure_labels_every_touch_and_says_what_sigma_means():
    s = load_session(SAMPLES / "dual_rb08.yaml")
    r = solve(s)
    q = r.pairs[0]
    words = texts(pair_figure(r, q, "p.svg"))
    assert [w for w in words if w in {t.label for t in s.pairs[0].touches}] == [t.label for t in s.pairs[0].touches]
    assert any("\u221a2 \u00d7 the per-pendant \u03c3" in w for w in words)


def test_three_view_figure_names_every_robot_and_the_legend():
    s = load_session(SAMPLES / "cell3_loop.yaml")
    fig = build_report(s, solve(s)).figures[0]
    words = texts(fig)
    assert fig.name == "cell-3view.svg" and (fig.width, fig.height) == (640, 580)
    for robot in s.robots:
        assert words.count(robot) == 3  # one label per view
    assert "Legend" in words and "robot base Z axis" in words


def test_png_size_reads_the_header_and_refuses_other_data():
    header = b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR" + (1280).to_bytes(4, "big") + (720).to_bytes(4, "big")
    assert png_size(header) == (1280, 720)
    with pytest.raises(ValueError, match="snapshot is not a PNG image"):
        png_size(b"GIF89a" + b"\x00" * 30)


def test_solving_and_building_the_report_module_do_not_import_matplotlib():
    code = ("import sys\nimport core.cli.main, core.export.report_html, core.export.figures\n"
            "from core import load_session, solve\nsolve(load_session('sample_sessions/hbs150_paper.yaml'))\n"
            "print(sorted(m for m in sys.modules if m.split('.')[0] == 'matplotlib'))\n")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]"


def test_a_dollar_sign_in_a_name_is_drawn_as_typed_not_parsed_as_mathtext():
    """Hypothesis found it: a robot named ``0$x`` (one '$') made matplotlib's mathtext refuse the pair figure's
    title and the export fail; names typed by users are plain text in every figure."""
    s = load_session(SAMPLES / "dual_rb08.yaml")
    for old, new in (("A", "A$1"), ("B", "B $2")):
        s.robots[s.robots.index(old)] = new
        for p in s.pairs:
            p.master = new if p.master == old else p.master
            p.slave = new if p.slave == old else p.slave
    r = solve(s)
    words = texts(pair_figure(r, r.pairs[0], "p.svg"))
    assert any("A$1" in w and "B $2" in w for w in words), words
