"""One-click export: bundle contents against a noise-free synthetic cell, never overwriting, CLI.

Ground truth comes from tests/support/synthetic.py (true bases and axis lines); vendor
values are recomputed here with scipy, not with core.geometry.poses.
"""
from __future__ import annotations

import copy
import csv
import datetime as dt
import io
import json
import math
import re
import struct
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ET
import zlib
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy.spatial.transform import Rotation

import core.export.bundle as export_mod
from core import load_session, solve
from core.analysis.diagnostics import solution_tables
from core.cli.main import run
from core.controllers import kuka, ur
from core.errors import BaseCalError
from core.export.bundle import ExportError, export_bundle, find_renderer, nominal_checks, results_document
from core.export.report_html import build_report
from core.geometry.fitting import circle_three_points
from core.model.session import Pair, Positioner, Session, Units
from tests.core.analysis.test_diagnostics import same_name_twice
from tests.support.synthetic import ROBOT_B_IN_A, ROBOT_C_IN_A, hbs150_truth, pair_touches, positioner_touches, spread_points

ROOT = Path(__file__).resolve().parents[3]
SAMPLES = ROOT / "sample_sessions"
NOW = dt.datetime(2024, 5, 17, 9, 30, 15)
TOL = 1e-6


def exact_cell(unit: str = "mm") -> Session:
    """Robots A, B, C and the HBS150 positioner measured by A, touches without noise."""
    rng = np.random.default_rng(5)
    truth = hbs150_truth()
    pos = Positioner("HBS150", "A", positioner_touches(truth, rng, 0.0), nominal={"link_length": 125.0})
    c_in_b = np.linalg.inv(ROBOT_B_IN_A) @ ROBOT_C_IN_A
    ab = Pair("A", "B", touches=pair_touches(ROBOT_B_IN_A, spread_points(5, rng), rng, 0.0))
    bc = Pair("B", "C", touches=pair_touches(c_in_b, spread_points(5, rng, center=(1100.0, 900.0, 400.0)), rng, 0.0))
    s = Session(robots=["A", "B", "C"], name="exact cell", positioners=[pos], pairs=[ab, bc])
    if unit == "m":
        s.units = Units("m", "deg")
        s.touch_sigma = {"laser": 1e-4, "visual": 3e-4}
        pos.nominal = {"link_length": 0.125}
        for a in pos.axes:
            for t in a.touches:
                t.xyz = [v / 1000 for v in t.xyz]
        for q in (ab, bc):
            for t in q.touches:
                t.master, t.slave = [v / 1000 for v in t.master], [v / 1000 for v in t.slave]
    return s


def true_axis_frames() -> list[np.ndarray]:
    """Axis frames of the true HBS150 in A's base (mm): origin = foot of the feature, Z = axis, X toward the feature."""
    truth = hbs150_truth()
    frames = []
    for k, feature in ((0, "B"), (1, "hole-1")):
        f = truth.features[feature][1]
        o = truth.foot(k, f)
        z = truth.directions[k] / np.linalg.norm(truth.directions[k])
        x = (f - o) / np.linalg.norm(f - o)
        T = np.eye(4)
        T[:3, :3] = np.column_stack([x, np.cross(z, x), z])
        T[:3, 3] = o
        frames.append(T)
    return frames


def fake_pdf(report, path):
    Path(path).write_bytes(b"%PDF-1.4 fake " + report.title.encode())


@pytest.fixture(scope="module")
def exact_bundle(tmp_path_factory):
    s = exact_cell()
    r = solve(s)
    assert r.ok
    out = export_bundle(s, r, tmp_path_factory.mktemp("exp"), "cells/exact.yaml", operator="Ada", pdf_renderer=fake_pdf, now=NOW)
    return s, r, out


def rows(path: Path) -> list[dict[str, str]]:
    return list(csv.DictReader(io.StringIO(path.read_text(encoding="utf-8"))))


# -- the bundle ----------------------------------------------------------------------------


def test_bundle_has_every_part_in_a_new_timestamped_folder(exact_bundle):
    s, r, out = exact_bundle
    assert out.folder.name == "exact-20240517-093015"
    rel = {p.relative_to(out.folder).as_posix() for p in out.files}
    assert {"results.yaml", "results.json", "session.yaml", "touches.csv", "frames.csv", "report.html", "report.pdf"} <= rel
    assert all(p.is_file() and p.stat().st_size > 0 for p in out.files)
    assert {p.relative_to(out.folder).as_posix() for p in out.folder.rglob("*") if p.is_file()} == rel
    vendors = {p.split("/")[1] for p in rel if p.startswith("controllers/")}
    assert vendors == {"kuka", "abb", "fanuc", "yaskawa", "ur"}
    # per robot A, B, C: KUKA config.dat + machine.dat, ABB MOC.cfg + module, FANUC .ls, UFRAME.CND, UR script
    assert len([p for p in rel if p.startswith("controllers/")]) == 3 * 7
    assert out.warnings == ()


def test_never_overwrites(tmp_path):
    s = exact_cell()
    r = solve(s)
    first = export_bundle(s, r, tmp_path, "exact.yaml", pdf=False, now=NOW)
    before = {p: p.read_bytes() for p in first.files}
    second = export_bundle(s, r, tmp_path, "exact.yaml", pdf=False, now=NOW)
    assert second.folder.name == "exact-20240517-093015-2"
    assert {p: p.read_bytes() for p in first.files} == before
    squatter = tmp_path / "exact-20240517-093015-3"
    squatter.mkdir()
    (squatter / "results.json").write_text("mine")
    third = export_bundle(s, r, tmp_path, "exact.yaml", pdf=False, now=NOW)
    assert third.folder.name == "exact-20240517-093015-4"
    assert (squatter / "results.json").read_text() == "mine"


def test_unwritable_destination_is_one_line(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    s = exact_cell()
    with pytest.raises(ExportError, match=r"cannot create export folder") as info:
        export_bundle(s, solve(s), blocker / "sub", "exact.yaml", pdf=False, now=NOW)
    assert "\n" not in str(info.value) and str(blocker) in str(info.value)


def test_results_json_and_yaml_agree_and_say_where_they_came_from(exact_bundle):
    s, r, out = exact_bundle
    doc = json.loads((out.folder / "results.json").read_text(encoding="utf-8"))
    assert yaml.safe_load((out.folder / "results.yaml").read_text(encoding="utf-8")) == doc
    assert doc["basecal_version"] == __import__("core").__version__
    assert doc["session"] == "exact cell" and doc["session_file"] == "cells/exact.yaml" and doc["operator"] == "Ada"
    assert dt.datetime.fromisoformat(doc["exported_at"]).replace(tzinfo=None) == NOW
    assert doc["session_data"]["robots"] == ["A", "B", "C"]
    assert np.allclose(doc["frames"]["B"], ROBOT_B_IN_A, atol=TOL)
    assert np.allclose(doc["frames"]["C"], ROBOT_C_IN_A, atol=TOL)
    assert {"warnings", "errors", "frames_sigma", "paper_solutions", "nominal_checks"} <= set(doc)
    assert len(doc["positioners"][0]["axes"][0]["residuals"]) == 4 and doc["positioners"][0]["axes"][0]["sigma"]
    assert load_session(out.folder / "session.yaml").robots == ["A", "B", "C"]


def test_touches_csv_has_every_touch_with_its_residual(tmp_path):
    s = load_session(SAMPLES / "cell3_positioner.yaml")
    r = solve(s)
    table = rows(export_bundle(s, r, tmp_path, "c.yaml", pdf=False).folder / "touches.csv")
    header = list(table[0])
    assert {"j1 (deg)", "j2 (deg)", "x (mm)", "slave z (mm)", "residual (mm)"} <= set(header)
    n_touches = sum(len(a.touches) for p in s.positioners for a in p.axes) + sum(len(q.touches) for q in s.pairs)
    assert len(table) == n_touches
    doc = r.to_dict()
    for row in table:
        for key, value in row.items():
            assert not re.fullmatch(r"-?\d+,\d+", value), (key, value)  # decimal point, never a comma
        if row["kind"] == "pair":
            q = next(p for p in doc["pairs"] if f"{p['master']}-{p['slave']}" == row["calibration"])
            T = np.array(q["transform"])
            m = np.array([float(row[f"{c} (mm)"]) for c in "xyz"])
            sl = np.array([float(row[f"slave {c} (mm)"]) for c in "xyz"])
            assert float(row["residual (mm)"]) == pytest.approx(np.linalg.norm(T[:3, :3] @ sl + T[:3, 3] - m), abs=2e-6)
        else:
            pos_name, axis_name = row["calibration"].split("/")
            ax = next(a for a in doc["positioners"][0]["axes"] if a["name"] == axis_name)
            assert float(row["residual (mm)"]) == pytest.approx(ax["residuals"][int(row["n"]) - 1], abs=1e-6)
            assert row["base"] == "A" and row["used"] == "yes"


def test_the_touch_tables_say_which_values_were_read_from_a_controller(tmp_path):
    """touches.csv and the report's touch tables carry each touch's source: typed, controller, or the fields read."""
    s = load_session(SAMPLES / "cell3_positioner.yaml")
    s.positioners[0].axes[0].touches[1].source = "controller"
    s.positioners[0].axes[0].touches[2].source = ("xyz",)
    s.pairs[0].touches[0].source = ("master",)
    r = solve(s)
    table = rows(export_bundle(s, r, tmp_path, "c.yaml", pdf=False).folder / "touches.csv")
    tilt = [row["source"] for row in table if row["calibration"].endswith("/tilt")]
    assert tilt == ["typed", "controller", "controller: xyz", "typed"]
    assert [row["source"] for row in table if row["kind"] == "pair"][:2] == ["controller: master", "typed"]
    html = build_report(s, r).html
    assert "<th>source</th>" in html and ">controller: xyz<" in html and ">controller: master<" in html


def test_the_touch_tables_carry_the_track_values_and_the_track_s_own_touches(tmp_path):
    """A slave on a track: each pair touch's track value, and the track's own touches with theirs and their
    residuals, are in touches.csv and in the report (before, neither had a track value anywhere)."""
    s = load_session(SAMPLES / "track_positioner.yaml")
    r = solve(s)
    table = rows(export_bundle(s, r, tmp_path, "t.yaml", pdf=False).folder / "touches.csv")
    pair = [row for row in table if row["kind"] == "pair"]
    assert [float(row["track (mm)"]) for row in pair] == [t.track for t in s.pairs[0].touches]
    own = [row for row in table if row["kind"] == "track"]
    fit = r.track("B")
    assert [(row["calibration"], row["base"], row["label"]) for row in own] == [("track of B", "B", t.label) for t in s.tracks[0].touches]
    assert [float(row["track (mm)"]) for row in own] == [t.track for t in s.tracks[0].touches]
    assert [float(row["residual (mm)"]) for row in own] == pytest.approx(list(fit.residuals), abs=1e-6)
    assert all(row["track (mm)"] == "" for row in table if row["kind"] == "positioner")
    html = build_report(s, r).html
    assert "<th>B track (mm)</th>" in html and "Track of B: one fixed point read in B&#x27;s base" in html


def test_frames_csv_gives_every_vendor_convention_of_the_true_frames(exact_bundle):
    s, r, out = exact_bundle
    table = {(row["frame"], row["in"]): row for row in rows(out.folder / "frames.csv")}
    truths = {("B", "A"): ROBOT_B_IN_A, ("C", "A"): ROBOT_C_IN_A, ("A", "A"): np.eye(4),
              ("HBS150 tilt", "A"): true_axis_frames()[0], ("HBS150 turn", "A"): true_axis_frames()[1],
              ("B base", "A"): ROBOT_B_IN_A,
              ("C base", "B"): np.linalg.inv(ROBOT_B_IN_A) @ ROBOT_C_IN_A}
    assert set(truths) <= set(table)
    for key, T in truths.items():
        row = table[key]
        rot = Rotation.from_matrix(T[:3, :3])
        assert [float(row[f"{c} (mm)"]) for c in "XYZ"] == pytest.approx(T[:3, 3], abs=1e-5)
        assert [float(row[f"KUKA {c} (deg)"]) for c in "ABC"] == pytest.approx(rot.as_euler("ZYX", degrees=True), abs=1e-5)
        assert [float(row[f"FANUC {c} (deg)"]) for c in "WPR"] == pytest.approx(rot.as_euler("xyz", degrees=True), abs=1e-5)
        assert [float(row[f"Yaskawa {c} (deg)"]) for c in ("Rx", "Ry", "Rz")] == pytest.approx(rot.as_euler("xyz", degrees=True), abs=1e-5)
        x, y, z, w = rot.as_quat()
        q = np.array([float(row[f"ABB q{i}"]) for i in range(1, 5)])
        assert abs(abs(q @ [w, x, y, z]) - 1) < 1e-9
        assert [float(row[f"UR r{c} (rad)"]) for c in "xyz"] == pytest.approx(rot.as_rotvec(), abs=1e-7)


def test_frames_csv_lists_each_frame_once(exact_bundle):
    """A positioner measured by the world robot is its axis-1 row, not a second identical 'HBS150' row."""
    _, _, out = exact_bundle
    table = rows(out.folder / "frames.csv")
    values = [tuple(v for k, v in row.items() if k != "frame") for row in table]  # same kind, frame and numbers
    assert len(values) == len(set(values))
    assert "HBS150" not in {row["frame"] for row in table} and "HBS150 tilt" in {row["frame"] for row in table}


def test_metre_session_converts_each_vendor_and_says_so(tmp_path):
    s = exact_cell("m")
    r = solve(s)
    assert r.ok
    out = export_bundle(s, r, tmp_path, "exact_m.yaml", pdf=False, now=NOW)
    doc = json.loads((out.folder / "results.json").read_text())
    assert doc["units"]["length"] == "m"
    assert np.allclose(np.array(doc["frames"]["B"])[:3, 3], ROBOT_B_IN_A[:3, 3] / 1000, atol=1e-9)
    text = (out.folder / "controllers/kuka/kuka_A_config.dat").read_text()
    assert np.max(np.abs(kuka.parse(text)["BASE_DATA[1]"] - ROBOT_B_IN_A)) < TOL
    assert "session lengths are in m: converted to mm" in text
    script = (out.folder / "controllers/ur/ur_A.script").read_text()
    assert np.max(np.abs(ur.parse(script)["B"] - ROBOT_B_IN_A)) < TOL  # metres in the file, mm read back
    assert f"p[{ROBOT_B_IN_A[0, 3] / 1000:.10f}," in script
    assert "x (m)" in (out.folder / "touches.csv").read_text().splitlines()[0]
    assert "X (m)" in (out.folder / "frames.csv").read_text().splitlines()[0]


# -- the PDF renderer --------------------------------------------------------------------------


def test_missing_renderer_leaves_out_the_pdf_with_a_warning(tmp_path, monkeypatch):
    monkeypatch.setattr(export_mod, "find_renderer", lambda name="pdf": None)
    s = exact_cell()
    out = export_bundle(s, solve(s), tmp_path, "exact.yaml", now=NOW)
    assert not (out.folder / "report.pdf").exists() and (out.folder / "report.html").exists()
    assert len(out.warnings) == 1 and "no PDF renderer installed" in out.warnings[0] and "basecal.report_renderers" in out.warnings[0]


def test_failing_renderer_leaves_no_partial_pdf(tmp_path):
    def broken(report, path):
        Path(path).write_bytes(b"%PDF-1.4 half")
        raise RuntimeError("printer on fire")

    s = exact_cell()
    out = export_bundle(s, solve(s), tmp_path, "exact.yaml", pdf_renderer=broken, now=NOW)
    assert not (out.folder / "report.pdf").exists()
    assert out.warnings == ("report.pdf not written: RuntimeError: printer on fire",)
    assert (out.folder / "results.json").exists()
    out = export_bundle(s, solve(s), tmp_path, "exact.yaml", pdf_renderer=lambda rep, path: Path(path).touch(), now=NOW)
    assert out.warnings == ("report.pdf not written: the renderer produced no file",)
    assert not (out.folder / "report.pdf").exists()


def test_the_pdf_entry_point_is_looked_up_by_default(tmp_path, monkeypatch):
    asked = []
    monkeypatch.setattr(export_mod, "find_renderer", lambda name="pdf": asked.append(name) or fake_pdf)
    s = exact_cell()
    out = export_bundle(s, solve(s), tmp_path, "exact.yaml", now=NOW)
    assert asked == ["pdf"]
    assert (out.folder / "report.pdf").read_bytes().startswith(b"%PDF-1.4 fake Calibration record - exact cell")
    assert out.folder / "report.pdf" in out.files


def test_find_renderer_reads_the_entry_point_group(tmp_path, monkeypatch):
    dist = tmp_path / "fake_basecal_renderer-1.0.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: fake-basecal-renderer\nVersion: 1.0\n")
    (dist / "entry_points.txt").write_text("[basecal.report_renderers]\nfake-test-pdf = fake_basecal_renderer_mod:render\n")
    (tmp_path / "fake_basecal_renderer_mod.py").write_text("def render(report, path):\n    open(path, 'wb').write(b'%PDF')\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    renderer = find_renderer("fake-test-pdf")
    assert renderer is not None and renderer.__module__ == "fake_basecal_renderer_mod"
    assert find_renderer("no-such-renderer-name") is None


# -- what the record shows ---------------------------------------------------------------------


def test_solution_tables_of_exact_touches_are_the_true_circle_centres_and_link_length():
    s = exact_cell()
    r = solve(s)
    sols, links = solution_tables(s, r)
    truth = hbs150_truth()
    tilt, turn = sols
    assert (tilt.axis, turn.axis) == ("tilt", "turn")
    assert [x.labels for x in tilt.solutions] == [("B1", "B2", "B3"), ("B1", "B2", "B4"), ("B1", "B3", "B4"), ("B2", "B3", "B4")]
    assert len(turn.solutions) == 4
    for x in tilt.solutions:
        assert np.allclose(x.origin, truth.foot(0, truth.features["B"][1]), atol=1e-6)
    for x in turn.solutions:
        assert np.allclose(x.origin, truth.foot(1, truth.features["hole-1"][1]), atol=1e-6)
    (link,) = links
    assert link.values == pytest.approx([truth.link_length()] * 4, abs=1e-6) and link.nominal == 125.0


def test_results_document_carries_the_solutions_once_from_the_diagnostics():
    s = load_session(SAMPLES / "hbs150_paper.yaml")
    plain = results_document(s, solve(s), now=NOW)
    with_diag = results_document(s, solve(s, diagnostics=True), now=NOW)
    assert "paper_solutions" not in with_diag  # the diagnostics block has them
    assert plain["paper_solutions"]["solutions"] == with_diag["diagnostics"]["solutions"]
    assert plain["paper_solutions"]["link_solutions"] == with_diag["diagnostics"]["link_solutions"]
    # the tables of the results' diagnostics are reused as they are, not computed again
    r = solve(s, diagnostics=True)
    assert solution_tables(s, r) == (r.diagnostics.solutions, r.diagnostics.links)
    assert solution_tables(s, r)[0][0] is r.diagnostics.solutions[0]


def test_paper_circle_through_three_touches():
    pts = np.array([[1 + 5 * math.cos(a), 2 + 5 * math.sin(a), 3.0] for a in (0.1, 1.7, 4.0)])
    c = circle_three_points(*pts)
    assert np.allclose(c.center, [1, 2, 3]) and c.radius == pytest.approx(5)


def test_nominal_checks_pass_fail_and_criteria():
    s = exact_cell()  # true link length 124.3..., nominal 125
    truth = hbs150_truth().link_length()
    (c,), warn = nominal_checks(solve(s))
    assert c.actual == pytest.approx(truth, abs=1e-6) and c.deviation == pytest.approx(truth - 125, abs=1e-6)
    assert c.criterion.startswith("|deviation| <= 3 sigma") and c.passed is (abs(truth - 125) <= 3 * c.sigma) and not warn
    s.positioners[0].extra["tolerance"] = {"link_length": 1.0}
    (c,), _ = nominal_checks(solve(s))
    assert c.passed is True and c.tolerance == 1.0
    s.positioners[0].extra["tolerance"] = {"link_length": 0.2}
    (c,), _ = nominal_checks(solve(s))
    assert c.passed is False
    s.positioners[0].extra["tolerance"] = {"link_length": "tight"}
    (c,), warn = nominal_checks(solve(s))
    assert warn == ["positioners[0].tolerance.link_length: must be a positive number, got 'tight'; ignored"]
    assert c.tolerance is None


def tiny_png(w: int, h: int) -> bytes:
    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    raw = b"".join(b"\x00" + b"\x80\x80\x80" * w for _ in range(h))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def test_report_html_figures_and_numbers():
    s = load_session(SAMPLES / "cell3_positioner.yaml")
    r = solve(s)
    rep = build_report(s, r, operator="Ada", created=NOW, session_file=Path("cell3.yaml"))
    names = [f.name for f in rep.figures]
    assert names == ["cell-3view.svg", "circle-0-0.svg", "circle-0-1.svg", "pair-0.svg", "pair-1.svg"]
    for f in rep.figures:
        assert f'src="{f.name}"' in rep.html and f.width <= 640
        ET.fromstring(f.data)  # well-formed SVG
    ns = "{http://www.w3.org/2000/svg}"
    circle = ET.fromstring(rep.figures[1].data)
    labels = [t.text for t in circle.iter(f"{ns}text") if t.text and re.match(r"B\d \(", t.text)]
    assert labels == ["B1 (-30\u00b0)", "B2 (0\u00b0)", "B3 (30\u00b0)", "B4 (60\u00b0)"]
    fit = r.positioner("HBS150")
    assert f"{fit.link_length:.3f}" in rep.html and f"{r.pair('A', 'B').transform[0, 3]:.3f}" in rep.html
    assert "Ada" in rep.html and "Three-touch solutions" in rep.html and "PASS" in rep.html
    sols, (link,) = solution_tables(s, r)  # the report's Tables I-III are the diagnostics' ones
    for a in sols:
        assert all(_vec_html(so.origin) in rep.html for so in a.solutions)
        assert f"<td>{a.spread:.3f}</td>" in rep.html
    assert all(f"<td>{v:.3f}</td>" in rep.html for v in link.values)
    assert f"<td>{link.average:.3f}</td>" in rep.html and f"<td>{link.spread:.3f}</td>" in rep.html
    standalone = rep.standalone_html()
    assert re.findall(r'<img src="([^"]{0,40})', standalone) and all(
        src.startswith("data:image/svg+xml;base64,") for src in re.findall(r'<img src="([^"]+)"', standalone))


def _vec_html(v) -> str:
    return "(" + ", ".join(f"{x:.3f}" for x in v) + ")"


def test_report_shows_a_triple_without_circle_and_says_why():
    s = load_session(SAMPLES / "hbs150_paper.yaml")
    turn = s.positioners[0].axes[1].touches
    extra = copy.deepcopy(turn[0])
    extra.label, extra.joints = "H1b", [0.0, 1e-4]  # H1 again: H1, H1b and any third touch are nearly collinear
    turn.insert(1, extra)
    r = solve(s)
    assert r.ok, r.errors
    rep = build_report(s, r)
    bad = [so for so in solution_tables(s, r)[0][1].solutions if so.error]
    assert bad and rep.html.count('<td class="na">no circle</td>') == len(bad)
    assert all(",".join(so.labels) in rep.html for so in bad) and "No circle: " in rep.html


def test_report_pairs_each_positioner_with_its_own_table_three():
    s = same_name_twice(np.random.default_rng(4))  # two positioners called HBS150, link lengths 2 mm apart
    r = solve(s)
    _, links = solution_tables(s, r)
    html = build_report(s, r).html
    tables = html.split("Three-touch solutions")[1].split("<h2>")[0].split("Positioner HBS150")[1:]
    assert len(tables) == 2
    for table, link, other in zip(tables, links, links[::-1]):
        assert all(f"<td>{v:.3f}</td>" in table and f"<td>{w:.3f}</td>" not in table for v, w in zip(link.values, other.values))


def test_report_with_snapshot_uses_the_picture_instead_of_the_projection():
    s = load_session(SAMPLES / "hbs150_paper.yaml")
    rep = build_report(s, solve(s), snapshot_png=tiny_png(1280, 720))
    snap = rep.figures[0]
    assert snap.name == "snapshot.png" and (snap.width, snap.height) == (640, 360)
    assert "cell-3view.svg" not in [f.name for f in rep.figures]
    assert "data:image/png;base64," in rep.standalone_html()


def test_bad_snapshot_falls_back_to_the_projection_with_a_warning(tmp_path):
    s = load_session(SAMPLES / "hbs150_paper.yaml")
    out = export_bundle(s, solve(s), tmp_path, "h.yaml", pdf=False, snapshot_png=b"GIF89a...", now=NOW)
    assert out.warnings == ("snapshot ignored: snapshot is not a PNG image",)
    assert "3-view projection of the cell" in (out.folder / "report.html").read_text()


def test_failed_calibrations_are_exported_and_reported(tmp_path):
    s = load_session(SAMPLES / "cell3_positioner.yaml")
    s.positioners[0].axes[1].touches = s.positioners[0].axes[1].touches[:2]
    r = solve(s)
    assert r.errors
    out = export_bundle(s, r, tmp_path, "broken.yaml", pdf=False, now=NOW)
    doc = json.loads((out.folder / "results.json").read_text())
    assert doc["errors"] == [{"where": e.where, "message": e.message} for e in r.errors]
    html = (out.folder / "report.html").read_text()
    assert "needs at least 3 enabled touches, got 2" in html and "FAIL" in html
    turn_rows = [row for row in rows(out.folder / "touches.csv") if row["calibration"] == "HBS150/turn"]
    assert len(turn_rows) == 2 and all(row["residual (mm)"] == "" and row["used"] == "no" for row in turn_rows)


def test_operator_defaults_to_the_session_extra(tmp_path):
    s = exact_cell()
    s.extra["operator"] = "Grace"
    r = solve(s)
    doc = json.loads((export_bundle(s, r, tmp_path, None, pdf=False, now=NOW).folder / "results.json").read_text())
    assert doc["operator"] == "Grace" and doc["session_file"] is None
    doc = json.loads((export_bundle(s, r, tmp_path, None, operator="Ada", pdf=False, now=NOW).folder / "results.json").read_text())
    assert doc["operator"] == "Ada"


# -- the command line --------------------------------------------------------------------------


def test_cli_export_writes_the_bundle_next_to_the_session(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(export_mod, "find_renderer", lambda name="pdf": fake_pdf)
    session = tmp_path / "cell" / "hbs.yaml"
    session.parent.mkdir()
    session.write_bytes((SAMPLES / "hbs150_paper.yaml").read_bytes())
    assert run(["export", str(session), "--operator", "Ada"]) == 0
    out, err = capsys.readouterr()
    folder = Path(out.strip())
    assert folder.parent == session.parent / "exports" and re.fullmatch(r"hbs-\d{8}-\d{6}", folder.name)
    assert (folder / "report.pdf").exists() and err == ""
    assert json.loads((folder / "results.json").read_text())["operator"] == "Ada"


def test_cli_export_to_dir_without_pdf(tmp_path, capsys):
    assert run(["export", str(SAMPLES / "dual_rb08.yaml"), "--to", str(tmp_path / "x"), "--no-pdf"]) == 0
    folder = Path(capsys.readouterr().out.strip())
    assert folder.parent == tmp_path / "x" and not (folder / "report.pdf").exists() and (folder / "report.html").exists()


def test_cli_export_without_a_renderer_fails_in_one_line(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(export_mod, "find_renderer", lambda name="pdf": None)
    assert run(["export", str(SAMPLES / "dual_rb08.yaml"), "--to", str(tmp_path)]) == 2
    out, err = capsys.readouterr()
    assert len(err.strip().splitlines()) == 1 and "report.pdf not written" in err and "--no-pdf" in err
    assert (Path(out.strip()) / "results.json").exists()


def test_cli_export_bad_session_is_one_line(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("format: basecal-session\nversion: 1\nrobots: [A, A]\n")
    assert run(["export", str(bad), "--to", str(tmp_path), "--no-pdf"]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "bad.yaml" in err and "duplicate robot name" in err
    assert not any(tmp_path.glob("bad-*"))


def test_cli_export_with_failed_calibration_exits_2_with_the_bundle(tmp_path, capsys):
    s = tmp_path / "s.yaml"
    text = (SAMPLES / "cell3_positioner.yaml").read_text()
    s.write_text(text.replace("- {label: H4", "- {enabled: false, label: H4").replace("- {label: H3", "- {enabled: false, label: H3"))
    assert run(["export", str(s), "--to", str(tmp_path / "out"), "--no-pdf"]) == 2
    out, err = capsys.readouterr()
    assert (Path(out.strip()) / "results.json").exists()
    assert "positioners[0].axes[1]: axis 'turn' needs at least 3 enabled touches, got 2" in err


def test_export_needs_no_qt_and_core_does_not_import_yaml_itself(tmp_path):
    code = textwrap.dedent(f"""
        import sys, importlib.abc
        class Block(importlib.abc.MetaPathFinder):
            def find_spec(self, name, path, target=None):
                if name.split('.')[0] in ('PySide6', 'pyqtgraph', 'calib_gui', 'shiboken6'):
                    raise ImportError('blocked: ' + name)
        sys.meta_path.insert(0, Block())
        from core.cli.main import run
        assert run(['export', 'sample_sessions/cell3_positioner.yaml', '--to', {str(tmp_path)!r}, '--no-pdf']) == 0
        print('exported without qt')
    """)
    proc = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "exported without qt" in proc.stdout
    for path in (ROOT / "core").rglob("*.py"):
        src = path.read_text()
        if path.parent.name != "io":  # core.io is the only yaml user
            assert not re.search(r"^\s*(import yaml|from yaml)", src, re.M), path
        assert not re.search(r"^\s*(import|from) (PySide6|calib_gui)", src, re.M), path


def test_export_error_is_a_basecal_error():
    assert issubclass(ExportError, BaseCalError)
