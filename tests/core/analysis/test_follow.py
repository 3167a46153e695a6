"""The fit follows the diagnostics: a touch they name is left out of the reported fit, not kept there dragging it.

The ground truth is the fit of the same session with that touch disabled: leaving a touch out of a fit must give
exactly that fit, while the touch keeps its (large) residual in the tables.
"""
from __future__ import annotations

import copy

import numpy as np
import pytest

import core
from core.analysis.diagnostics import diagnose
from core.model.paths import SessionPath
from core.solve import fit_left_out, follow_diagnostics
from tests.support.synthetic_extra import as_typed, dual_session, positioner_session

H1, H2 = "positioners[0].axes[1].touches[0]", "positioners[0].axes[1].touches[1]"
B3 = "positioners[0].axes[0].touches[2]"
P2 = "pairs[0].touches[1]"


def _tens_slip(s, where: str, field: str, component: int):
    """``s`` with one typed value of the touch at ``where`` 10 mm too high (its tens digit one off)."""
    bad = copy.deepcopy(s)
    t = _touch(bad, where)
    values = list(getattr(t, field))
    values[component] = round(values[component] + 10.0, 3)
    setattr(t, field, values)
    return bad


def _touch(s, where: str):
    """The touch at session path ``where``."""
    return SessionPath.parse(where).resolve(s)


def _without(s, where: str):
    """``s`` with the touch at ``where`` disabled: the fit the reported one must equal once that touch is left out."""
    out = copy.deepcopy(s)
    _touch(out, where).enabled = False
    return out


def _same_axes(a, b) -> bool:
    return all(np.allclose(x.origin, y.origin, atol=1e-9) and np.allclose(x.direction, y.direction, atol=1e-12)
               for x, y in zip(a.axes, b.axes))


def test_a_positioner_fit_leaves_out_the_touch_the_diagnostics_name_not_the_one_its_robust_start_chose():
    """H2's Z typed 10 mm high on the paper's 4 turn touches: without H1 the rest fit a little better than without
    H2, so the robust start leaves H1 out and keeps the slip; the diagnostics name H2 (a tens digit explains it, no
    slip explains H1).  The reported fit is then the fit without H2, and H2 keeps its full residual."""
    clean = as_typed(positioner_session(np.random.default_rng(0), 0.1))
    bad = _tens_slip(clean, H2, "xyz", 2)
    assert fit_left_out(core.solve(bad), "positioners[0]") == (H1,)  # the robust start alone chooses the wrong one
    r = core.solve(bad, diagnostics=True)
    fit = r.positioners[0][1]
    assert fit.left_out == (H2,)
    assert _same_axes(fit, core.solve(_without(bad, H2)).positioners[0][1])
    assert fit.axes[1].residuals[1] > 5.0  # the slip stays in the tables, where the operator sees it
    d = r.diagnostics
    assert [o.where for o in d.outliers] == [H2] and d.verdict.state == "inconsistent"
    assert d.verdict.calibrations[0].suspect_labels == ("H2",)
    assert r.to_dict()["positioners"][0]["left_out"] == [H2]


def test_a_pair_fit_leaves_out_the_point_a_slip_explains_where_its_robust_start_saw_several_choices():
    """P2's master Z typed 10 mm high among the paper's 4 points: the rest fit without any one of P1..P4, so the
    robust start keeps the ordinary fit (dragged); a tens digit explains P2 and nothing explains the others, so the
    diagnostics name it, and the reported frame is that of P1, P3, P4."""
    clean = as_typed(dual_session(np.random.default_rng(1), 0.3))
    bad = _tens_slip(clean, P2, "master", 2)
    assert core.solve(bad).pairs[0].left_out == ()
    r = core.solve(bad, diagnostics=True)
    fit = r.pairs[0]
    assert fit.left_out == (P2,)
    assert np.allclose(fit.transform, core.solve(_without(bad, P2)).pairs[0].transform, atol=1e-12)
    assert fit.residuals[1] > 5.0
    dragged = core.solve(bad).pairs[0].transform
    truth = core.solve(_without(clean, P2)).pairs[0].transform
    assert np.linalg.norm(fit.transform[:3, 3] - truth[:3, 3]) < 1e-9 < np.linalg.norm(dragged[:3, 3] - truth[:3, 3])
    assert [o.where for o in r.diagnostics.outliers] == [P2]
    assert r.to_dict()["pairs"][0]["left_out"] == [P2] and "left_out" not in core.solve(clean).to_dict()["pairs"][0]


def test_follow_returns_the_same_answer_when_the_fit_already_agrees():
    """A clean session, and the paper's sample with B3's Z negated (the robust start leaves B3 out itself): nothing
    is fitted again."""
    clean = as_typed(positioner_session(np.random.default_rng(0), 0.1))
    bad = copy.deepcopy(clean)
    t = _touch(bad, B3)
    t.xyz = [t.xyz[0], t.xyz[1], -t.xyz[2]]
    for s in (clean, bad):
        r = core.solve(s)
        d = diagnose(s, r, loo="linear")
        assert follow_diagnostics(s, r, d) == (r, d)
    assert core.solve(bad).positioners[0][1].left_out == (B3,)
    assert core.solve(clean).positioners[0][1].left_out == ()


def test_leave_out_gives_the_fit_without_the_touch_and_keeps_its_residual():
    s = as_typed(positioner_session(np.random.default_rng(4), 0.1))
    r = core.solve(s, leave_out={B3})
    fit, ref = r.positioners[0][1], core.solve(_without(s, B3)).positioners[0][1]
    assert fit.left_out == (B3,) and _same_axes(fit, ref)
    assert fit.axes[0].residuals[2] is not None and ref.axes[0].residuals[2] is None
    assert fit.dof == ref.dof + 3 and fit.chi2 > ref.chi2  # judged on every touch, the one left out too
    q = as_typed(dual_session(np.random.default_rng(4), 0.3))
    pair, ref_p = core.solve(q, leave_out={P2}).pairs[0], core.solve(_without(q, P2)).pairs[0]
    assert pair.left_out == (P2,) and np.allclose(pair.transform, ref_p.transform, atol=1e-12)
    assert pair.residuals[1] is not None and ref_p.residuals[1] is None


def test_leave_out_is_ignored_where_the_rest_could_not_determine_the_fit():
    """Two of an axis' 4 touches, or two of a pair's 4 points, leave too few: the ordinary fit stays."""
    s = as_typed(positioner_session(np.random.default_rng(4), 0.1))
    both = {B3, "positioners[0].axes[0].touches[3]"}
    fit, ref = core.solve(s, leave_out=both).positioners[0][1], core.solve(s).positioners[0][1]
    assert fit.left_out == () and _same_axes(fit, ref)
    q = as_typed(dual_session(np.random.default_rng(4), 0.3))
    pair = core.solve(q, leave_out={P2, "pairs[0].touches[2]"}).pairs[0]
    assert pair.left_out == () and np.array_equal(pair.transform, core.solve(q).pairs[0].transform)


def test_the_report_marks_the_touch_left_out_of_the_fit():
    from core.export.report_html import build_report

    clean = as_typed(dual_session(np.random.default_rng(1), 0.3))
    bad = _tens_slip(clean, P2, "master", 2)
    r = core.solve(bad, diagnostics=True)
    html = build_report(bad, r).html
    rows = [row for row in (chunk.split("</tr>")[0] for chunk in html.split("<tr>")) if "(left out)" in row]
    assert len(rows) == 1 and f"{r.pairs[0].residuals[1]:.3f} (left out)" in rows[0] and ">P2<" in rows[0]
    assert html.count("the fit leaves this touch out (a gross error)") == 1  # the note under that table
    assert "(left out)" not in build_report(clean, core.solve(clean, diagnostics=True)).html


def test_a_tracked_pair_leaves_out_the_one_touch_named():
    """Robot B on a track: the pair fit without P3 (its slave reading, its track value and all) is the fit of the
    session with P3 disabled; two named touches are more than its robust fit leaves out, and change nothing."""
    from tests.support.synthetic_linear import track_positioner_session

    s = track_positioner_session()
    p3 = "pairs[0].touches[2]"
    fit = core.solve(s, leave_out={p3}).pairs[0]
    ref = core.solve(_without(s, p3)).pairs[0]
    assert fit.left_out == (p3,) and np.allclose(fit.transform, ref.transform, atol=1e-9)
    assert np.allclose(fit.slave_track, ref.slave_track, atol=1e-12) and fit.residuals[2] is not None
    two = core.solve(s, leave_out={p3, "pairs[0].touches[3]"}).pairs[0]
    assert two.left_out == () and np.array_equal(two.transform, core.solve(s).pairs[0].transform)


def test_the_command_line_reports_and_exports_the_fit_without_the_named_touch(tmp_path, capsys):
    """``basecal solve --json``, ``basecal check --json`` and ``basecal fk`` give the frame or axes without the
    touch the verdict names, as the export does."""
    import json

    from core.cli.main import EXIT_INCONSISTENT, run

    clean = as_typed(dual_session(np.random.default_rng(1), 0.3))
    path = tmp_path / "p2.yaml"
    core.save_session(_tens_slip(clean, P2, "master", 2), path)
    meant = core.solve(_without(core.load_session(path), P2)).pairs[0].transform
    assert run(["solve", str(path), "--json"]) == EXIT_INCONSISTENT
    (doc,) = [json.loads(capsys.readouterr().out)]
    assert doc["pairs"][0]["left_out"] == [P2] and np.allclose(doc["pairs"][0]["transform"], meant, atol=1e-9)
    run(["check", str(path), "--json"])
    doc = json.loads(capsys.readouterr().out)
    assert doc["results"]["pairs"][0]["left_out"] == [P2] and doc["diagnostics"]["outliers"] == [P2]
    pos = tmp_path / "h2.yaml"
    bad = _tens_slip(as_typed(positioner_session(np.random.default_rng(0), 0.1)), H2, "xyz", 2)
    core.save_session(bad, pos)
    fit = core.solve(_without(bad, H2)).positioners[0][1]
    run(["fk", str(pos), "--positioner", "HBS150", "--joints", "30", "45", "--json"])
    tcp = np.array(json.loads(capsys.readouterr().out)["tcp"])
    dragged = core.solve(bad).positioners[0][1].forward_kinematics(np.radians([30.0, 45.0]))
    expected = fit.forward_kinematics(np.radians([30.0, 45.0]))
    assert np.allclose(tcp, expected, atol=1e-9) and not np.allclose(tcp, dragged, atol=1e-3)


def test_a_track_from_its_own_touches_leaves_out_the_one_touch_named():
    from core.model.session import Session, Track
    from tests.support.synthetic_linear import track_touches

    s = Session(robots=["A", "B"], touch_sigma={"laser": 0.1, "visual": 0.3},
                tracks=[Track("B", track_touches(np.random.default_rng(5), 0.1))])
    t3 = "tracks[0].touches[2]"
    fit = core.solve(s, leave_out={t3}).track("B")
    without = copy.deepcopy(s)
    without.tracks[0].touches[2].enabled = False
    ref = core.solve(without).track("B")
    assert fit.left_out == (t3,) and np.allclose(fit.travel, ref.travel, atol=1e-12)
    assert fit.residuals[2] is not None and ref.residuals[2] is None
    assert core.solve(s, leave_out={t3}).to_dict()["tracks"][0]["left_out"] == [t3]
    assert core.solve(s).track("B").left_out == () and "left_out" not in core.solve(s).to_dict()["tracks"][0]


def test_leaving_out_a_touch_is_measured_against_the_fit_as_reported():
    """The reported fit leaves H2 out; leaving out B1 as well moves it as leaving out B1 moves the fit of the session
    without H2 (0.35 deg), not as the refit without B1 alone, which keeps H2's slip and turns 3.8 deg.  The deletion
    test still judges the rest with H2 in it."""
    clean = as_typed(positioner_session(np.random.default_rng(0), 0.1))
    bad = _tens_slip(clean, H2, "xyz", 2)
    d = core.solve(bad, diagnostics=True).diagnostics
    without_h2 = _without(bad, H2)
    ref = diagnose(without_h2, core.solve(without_h2), loo="refit")
    for k in range(4):
        where = f"positioners[0].axes[0].touches[{k}]"
        mine, theirs = (next(t for t in x.touches if t.where == where) for x in (d, ref))
        assert mine.loo["rotation"] == pytest.approx(theirs.loo["rotation"], abs=1e-9)
        assert mine.loo["shift"] == pytest.approx(theirs.loo["shift"], abs=1e-9)
        assert mine.loo["chi2"] > 1000  # the deletion test: without B1 the rest, H2 among them, is still inconsistent
    assert max(t.loo["rotation"] for t in d.touches if t.where.startswith("positioners[0].axes[0]")) < 1.0


def test_a_touch_the_reported_fit_cannot_do_without_has_no_influence_shown():
    """With H2 left out, H1, H3 and H4 are the turn axis' only 3 touches: without any of them as well it cannot be
    solved, so their influence on the reported fit is not measured (the refit without one of them alone keeps H2's
    slip and turned 3.8 deg, and "leaving out H4 moves the result most" named a good touch).  Their deletion
    chi-square, which the deletion test needs, is that of the rest with H2 in it, and "moves the result most" is
    taken among the touches that were measured."""
    clean = as_typed(positioner_session(np.random.default_rng(0), 0.1))
    bad = _tens_slip(clean, H2, "xyz", 2)
    d = core.solve(bad, diagnostics=True).diagnostics
    turn = [t for t in d.touches if t.where.startswith("positioners[0].axes[1]")]
    for t in turn:
        if t.where == H2:
            assert t.loo["shift"] == pytest.approx(0.0, abs=1e-9) and t.loo["left_out"]  # already out: nothing moves
            continue
        assert "shift" not in t.loo and "rotation" not in t.loo
        assert "H2" in t.loo["unmeasured"] and t.loo_error is None
        alone = core.solve(_without(bad, t.where))  # the deletion test's fit: without it, H2 kept
        assert t.loo["chi2"] == pytest.approx(alone.positioners[0][1].chi2, rel=1e-6)
    assert d.most_influential("positioners[0].").where.startswith("positioners[0].axes[0]")


def test_a_point_the_reported_pair_fit_cannot_do_without_has_no_influence_shown():
    """The same for a pair of the paper's 4 points with P2 left out: 2 points cannot fix a frame."""
    clean = as_typed(dual_session(np.random.default_rng(1), 0.3))
    bad = _tens_slip(clean, P2, "master", 2)
    d = core.solve(bad, diagnostics=True).diagnostics
    others = [t for t in d.touches if t.where.startswith("pairs[0]") and t.where != P2]
    assert len(others) == 3 and all("unmeasured" in t.loo and "shift" not in t.loo for t in others)
    for t in others:  # the deletion test's fit: without it, P2 kept
        assert t.loo["chi2"] == pytest.approx(core.solve(_without(bad, t.where)).pairs[0].chi2, rel=1e-6)
    assert d.most_influential("pairs[0].") is None  # P2 is out already: leaving it out moves nothing


def test_touches_csv_says_which_touch_the_fit_left_out():
    import csv
    import io

    from core.export.tables import touches_csv

    clean = as_typed(dual_session(np.random.default_rng(1), 0.3))
    bad = _tens_slip(clean, P2, "master", 2)
    rows = list(csv.DictReader(io.StringIO(touches_csv(core.solve(bad, diagnostics=True)))))
    assert [r["used"] for r in rows if r["kind"] == "pair"] == ["yes", "left out", "yes", "yes"]
    assert float(rows[1]["residual (mm)"]) > 5.0
    assert [r["used"] for r in csv.DictReader(io.StringIO(touches_csv(core.solve(clean))))] == ["yes"] * 4


def test_a_cell_follows_the_touch_named_in_one_of_its_pairs():
    """The six-pair cell with the paper's 4 points per pair, one master Z typed 10 mm high: the pair's robust start
    keeps all 4 (the rest fit without any one), so every frame placed through that pair was dragged; the diagnostics
    name the touch, and with the fit following them every robot's frame is that of the cell without it."""
    from pathlib import Path

    s = core.load_session(Path(__file__).resolve().parents[3] / "sample_sessions" / "cell4_six_pairs.yaml")
    for pair in s.pairs:
        pair.touches = pair.touches[:4]
    where = "pairs[1].touches[1]"
    t = s.pairs[1].touches[1]
    t.master = [t.master[0], t.master[1], round(t.master[2] + 10.0, 3)]
    plain, followed = core.solve(s), core.solve(s, diagnostics=True)
    without = copy.deepcopy(s)
    without.pairs[1].touches[1].enabled = False
    clean = core.solve(without)
    assert plain.pairs[1].left_out == () and followed.pairs[1].left_out == (where,)
    assert [o.where for o in followed.diagnostics.outliers] == [where]
    assert all(np.allclose(followed.frames[k], clean.frames[k], atol=1e-9) for k in clean.frames)
    assert max(np.abs(plain.frames[k] - clean.frames[k]).max() for k in clean.frames) > 1e-3
