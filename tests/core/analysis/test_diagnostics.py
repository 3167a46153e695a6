"""Diagnostics: bad touches are pointed at, the paper's solutions, geometry warnings, checks."""
from __future__ import annotations

import copy
import json
import math

import numpy as np
import pytest
from scipy.stats import chi2

import core
from core.analysis.diagnostics import OUTLIER_SIGMA, axis_plane_touches, diagnose, gaussian_z, solution_tables, touch_statistics
from core.model.session import Touch
from tests.support.synthetic import ROBOT_B_IN_A, hbs150_truth, pair_touches, spread_points
from tests.support.synthetic_extra import dual_session, noisy_checks, positioner_session


def _solve(s):
    r = core.solve(s)
    assert r.ok, r.errors
    return r


def _touch(d, where):
    return next(t for t in d.touches if t.where == where)


# -- outliers and leave-one-out --------------------------------------------------------------


@pytest.mark.parametrize("axis,index", [(0, 2), (1, 1), (0, 0)])
def test_an_injected_3mm_outlier_is_flagged_and_does_not_drag_the_fit(axis, index):
    s = positioner_session(np.random.default_rng(10 + index), 0.1)
    t = s.positioners[0].axes[axis].touches[index]
    direction = np.array([0.6, -0.48, 0.64])
    t.xyz = list(np.asarray(t.xyz) + 3.0 * direction / np.linalg.norm(direction))
    d = diagnose(s, _solve(s))
    where = f"positioners[0].axes[{axis}].touches[{index}]"
    bad = _touch(d, where)
    assert bad.outlier and bad.flag == "outlier"
    assert bad.normalised > OUTLIER_SIGMA
    assert bad.normalised == max(x.normalised for x in d.touches)
    # only the bad touch is flagged, although the error inflates every residual of its block
    assert [o.where for o in d.outliers] == [where]
    assert all(t.normalised_clean < OUTLIER_SIGMA for t in d.touches if t.where != where)
    # of all leave-one-out refits, the one without the bad touch explains the inconsistency
    assert min(d.touches, key=lambda t: t.loo["chi2"]).where == where
    assert bad.loo["p"] > 0.01
    # the fit from the robust start does not follow the outlier: leaving it out changes nothing
    assert bad.loo["shift"] < 1e-6
    assert d.deletions[0].outlier.where == where and d.verdict.state == "inconsistent"
    # disabling the outlier makes the session consistent again, with the same axes
    r_bad = _solve(s)
    t.enabled = False
    r_clean = _solve(s)
    d2 = diagnose(s, r_clean, loo="none")
    assert not d2.outliers and d2.consistency[0].verdict == "consistent" and d2.verdict.state == "consistent"
    for a, b in zip(r_bad.positioners[0][1].axes, r_clean.positioners[0][1].axes):
        assert np.allclose(a.origin, b.origin, atol=1e-6) and np.allclose(a.direction, b.direction, atol=1e-9)


def test_leave_one_out_shift_points_at_the_touch_the_frame_depends_on_most():
    """Without an outlier the biggest mover is a touch at the end of the arc (leverage), with a big shift."""
    s = positioner_session(np.random.default_rng(1), 0.1)
    d = diagnose(s, _solve(s))
    top = d.most_influential("positioners[0].")
    assert top.where in ("positioners[0].axes[0].touches[0]", "positioners[0].axes[0].touches[3]")
    assert top.loo["shift"] == max(t.loo["shift"] for t in d.touches)


def test_pair_outlier_is_flagged_and_does_not_drag_the_fit():
    rng = np.random.default_rng(21)
    s = dual_session(rng, 0.3, points=spread_points(7, rng))
    t = s.pairs[0].touches[4]
    t.master = list(np.asarray(t.master) + [2.5, -2.0, 1.0])
    d = diagnose(s, _solve(s))
    bad = _touch(d, "pairs[0].touches[4]")
    assert bad.outlier
    assert [o.where for o in d.outliers] == ["pairs[0].touches[4]"]
    assert min(d.touches, key=lambda t: t.loo["chi2"]).where == "pairs[0].touches[4]"
    assert bad.loo["shift"] < 1e-6  # the fit from the robust start does not follow the outlier


def test_clean_sessions_have_no_outliers_and_chance_peaks_are_only_suspects():
    flagged = 0
    for seed in range(40):
        s = positioner_session(np.random.default_rng(seed), 0.1)
        d = diagnose(s, _solve(s), loo="none")
        flagged += len(d.outliers)
    assert flagged <= 1  # at most a chance hit in 320 clean touches


def test_normalised_residual_is_chi_square_with_three_dof_under_the_null():
    rng = np.random.default_rng(5)
    stats = []
    for _ in range(150):
        s = positioner_session(rng, 0.3)
        d = diagnose(s, _solve(s), loo="none")
        stats += [t.chi2 for t in d.touches]
        assert all(t.dof == 3 for t in d.touches)
    stats = np.array(stats)
    assert np.mean(stats) == pytest.approx(3.0, rel=0.08)
    assert 0.03 <= np.mean(chi2.sf(stats, 3) < 0.05) <= 0.075


def test_touch_statistic_equals_the_leave_one_out_prediction_error():
    """r_i^T (I - H_ii)^-1 r_i equals the squared error of predicting touch i from a fit without it (linear model)."""
    rng = np.random.default_rng(0)
    J = rng.standard_normal((12, 5))
    y = rng.standard_normal(12)
    x = np.linalg.lstsq(J, y, rcond=None)[0]
    r = J @ x - y
    stats = touch_statistics(J, r)
    for i in range(4):
        keep = np.r_[0:3 * i, 3 * i + 3:12]
        xi = np.linalg.lstsq(J[keep], y[keep], rcond=None)[0]
        e = y[3 * i:3 * i + 3] - J[3 * i:3 * i + 3] @ xi
        V = np.eye(3) + J[3 * i:3 * i + 3] @ np.linalg.inv(J[keep].T @ J[keep]) @ J[3 * i:3 * i + 3].T
        assert stats[i][0] == pytest.approx(e @ np.linalg.solve(V, e), rel=1e-9)
        assert stats[i][1] == 3


def test_linear_leave_one_out_approximates_the_refit():
    s = core.load_session("sample_sessions/cell3_positioner.yaml")
    r = _solve(s)
    a, b = diagnose(s, r, loo="refit"), diagnose(s, r, loo="linear")
    for x, y in zip(a.touches, b.touches):
        assert x.where == y.where
        assert y.loo["shift"] == pytest.approx(x.loo["shift"], rel=0.1, abs=0.01)
        assert y.loo["rotation"] == pytest.approx(x.loo["rotation"], rel=0.1, abs=0.005)


def test_leave_one_out_reports_when_the_fit_needs_the_touch():
    s = positioner_session(np.random.default_rng(1), 0.1, tilt=(-30.0, 0.0, 30.0))
    d = diagnose(s, _solve(s))
    t = _touch(d, "positioners[0].axes[0].touches[1]")
    assert t.loo is None and "at least 3" in t.loo_error
    assert t.normalised is not None  # still testable: the turn block and the model constrain it


def test_gaussian_z():
    assert gaussian_z(0.0027) == pytest.approx(3.0, abs=0.01)
    assert gaussian_z(0.0) == math.inf


# -- the paper's solutions (Tables I-III) ------------------------------------------------------


def test_solutions_are_every_3_touch_subset_and_exact_on_noise_free_touches():
    truth = hbs150_truth()
    s = positioner_session(np.random.default_rng(0), 1e-9, tilt=(-30.0, 0.0, 30.0, 45.0, 60.0))
    s.touch_sigma = {"laser": 0.1, "visual": 0.1}
    d = diagnose(s, _solve(s), loo="none")
    tilt, turn = d.solutions
    assert (tilt.axis, len(tilt.solutions)) == ("tilt", math.comb(5, 3))
    assert (turn.axis, len(turn.solutions)) == ("turn", math.comb(4, 3))
    assert tilt.solutions[0].labels == ("B1", "B2", "B3")
    for k, sol in enumerate([tilt, turn]):
        for so in sol.solutions:
            np.testing.assert_allclose(so.origin, truth.foot(k, truth.features["B" if k == 0 else "hole-1"][1]), atol=1e-6)
            assert so.off_axis < 1e-6
    link = d.links[0]
    assert len(link.values) == 4
    assert all(v == pytest.approx(truth.link_length(), abs=1e-6) for v in link.values)


def test_solutions_spread_like_the_paper_and_table_three_averages():
    s = core.load_session("sample_sessions/hbs150_paper.yaml")
    r = _solve(s)
    d = diagnose(s, r, loo="none")
    tilt = d.solutions[0]
    # the single triples scatter far more than BaseCal's fitted sigma (the paper's tables, in numbers)
    assert tilt.spread > 3 * r.positioners[0][1].axes[0].sigma["origin_across"]
    link = d.links[0]
    assert link.average == pytest.approx(np.mean(link.values))
    assert link.nominal == 125
    # hand check of one solution: circle_three_points on B1, B2, B3 of the file
    from core.geometry.fitting import circle_three_points

    pts = [np.array(t.xyz) for t in s.positioners[0].axes[0].touches[:3]]
    np.testing.assert_allclose(tilt.solutions[0].origin, circle_three_points(*pts).center)


def test_table_three_is_measured_across_the_fitted_axis_1():
    """Link value i: distance of turn centre i from the line through tilt centre i along the FITTED tilt direction."""
    from core.geometry.fitting import circle_three_points

    s = core.load_session("sample_sessions/hbs150_paper.yaml")
    r = _solve(s)
    fit = r.positioners[0][1]
    sols, (link,) = solution_tables(s, r)
    tilt, turn = s.positioners[0].axes
    o1 = circle_three_points(*[np.array(t.xyz) for t in tilt.touches[:3]]).center  # B1 B2 B3, all at turn 0
    o2 = circle_three_points(*[np.array(t.xyz) for t in turn.touches[:3]]).center  # H1 H2 H3, all at tilt 0
    u = fit.axes[0].direction
    d = o2 - o1
    assert link.values[0] == pytest.approx(float(np.linalg.norm(d - (d @ u) * u)), abs=1e-9)
    assert link.direction == pytest.approx(tuple(u))
    assert link.spread == pytest.approx(float(np.std(link.values)))
    # the noisy triples scatter around BaseCal's fit of all touches, and so do their link lengths
    assert abs(link.average - fit.link_length) < 3 * link.spread


def test_touches_at_a_turned_lower_axis_are_turned_back_before_the_circle():
    truth = hbs150_truth()
    s = positioner_session(np.random.default_rng(3), 1e-9)
    s.touch_sigma = {"laser": 0.1, "visual": 0.1}
    turn = s.positioners[0].axes[1]
    turn.touches = [Touch([30.0, b], list(truth.locate("hole-1", [30.0, b])), label=f"H{i + 1}", feature="hole-1")
                    for i, b in enumerate((0.0, 80.0, 160.0, 240.0))]
    r = _solve(s)
    fit = r.positioners[0][1]
    home = [(i, f, p) for i, f, p in axis_plane_touches(s.positioners[0], fit, 1, s)]
    assert [(i, f) for i, f, _ in home] == [(0, "hole-1"), (1, "hole-1"), (2, "hole-1"), (3, "hole-1")]
    for (_, _, p), b in zip(home, (0.0, 80.0, 160.0, 240.0)):
        np.testing.assert_allclose(p, truth.locate("hole-1", [0.0, b]), atol=1e-6)
    sols, (link,) = solution_tables(s, r)
    for so in sols[1].solutions:
        np.testing.assert_allclose(so.origin, truth.foot(1, truth.locate("hole-1", [0.0, 0.0])), atol=1e-6)
    assert link.values == pytest.approx([truth.link_length()] * 4, abs=1e-6)


def same_name_twice(rng: np.random.Generator):
    """The HBS150 measured by A and, as a second positioner of the same name, by B, whose turn
    touches sit 2 mm higher along the turn axis: B's first link is 2 mm longer."""
    s = positioner_session(rng, 0.1)
    s.robots = ["A", "B"]
    by_b = copy.deepcopy(s.positioners[0])
    by_b.measured_by = "B"
    for t in by_b.axes[1].touches:
        t.xyz = [t.xyz[0], t.xyz[1], t.xyz[2] + 2.0]
    s.positioners.append(by_b)
    return s


def test_table_three_of_positioners_with_the_same_name_stays_apart():
    s = same_name_twice(np.random.default_rng(4))
    sols, links = solution_tables(s, _solve(s))
    assert [a.where for a in sols] == [f"positioners[{i}].axes[{k}]" for i in (0, 1) for k in (0, 1)]
    assert [x.where for x in links] == ["positioners[0]", "positioners[1]"]
    assert np.subtract(links[1].values, links[0].values) == pytest.approx([2.0] * 4, abs=0.01)


def test_collinear_triple_is_reported_not_raised():
    s = positioner_session(np.random.default_rng(2), 0.1)
    t = s.positioners[0].axes[1].touches
    t.append(copy.deepcopy(t[0]))
    t[-1].label = "H1 again"
    t[-1].joints = [0.0, 1e-3]  # same point: the triple H1, H1 again, X is degenerate only with itself
    t.append(copy.deepcopy(t[0]))
    t[-1].label = "H1 third"
    t[-1].joints = [0.0, 2e-3]
    d = diagnose(s, _solve(s), loo="none")
    turn = d.solutions[1]
    assert len(turn.solutions) == math.comb(6, 3)
    bad = [so for so in turn.solutions if so.error]
    assert bad and all("collinear" in so.error for so in bad)


# -- geometry warnings ---------------------------------------------------------------------------


def test_no_geometry_warning_for_the_paper_plan_but_the_slips_its_four_touches_per_axis_and_pair_points_hide():
    for name in ("hbs150_paper", "cell3_positioner"):
        s = core.load_session(f"sample_sessions/{name}.yaml")
        warns = diagnose(s, _solve(s), loo="none").warnings
        assert [(w.code, w.where) for w in warns] == [("unnamed_slip", f"positioners[0].axes[{k}]") for k in (0, 1)]
    s = core.load_session("sample_sessions/dual_rb08.yaml")  # the paper's P1..P4, within 0.2 mm of one plane
    (w,) = diagnose(s, _solve(s), loo="none").warnings
    assert w.code == "hidden_slip" and w.where == "pairs[0]" and w.current > 10.0 and w.predicted < 5.0
    assert "along Z" in w.message


def _kabsch_chi2(slave, master, sigma: float) -> float:
    """Chi-square of an independent rigid fit (scipy's Kabsch, equal weights)."""
    from scipy.spatial.transform import Rotation

    R, _ = Rotation.align_vectors(master - master.mean(0), slave - slave.mean(0))
    res = (slave - slave.mean(0)) @ R.as_matrix().T + master.mean(0) - master
    return float(np.sum(res**2) / sigma**2)


def test_the_hidden_slip_is_the_largest_one_an_independent_fit_cannot_see():
    from core.analysis.deletion import chi2_limit
    from core.analysis.geometry_warnings import hidden_slip

    s = core.load_session("sample_sessions/dual_rb08.yaml")
    r = _solve(s)
    (w,) = diagnose(s, r, loo="none").warnings
    T = r.pairs[0].transform
    x = np.array([t.slave for t in s.pairs[0].touches]) @ T[:3, :3].T + T[:3, 3]  # noise-free in A's base
    sigma = np.sqrt(2.0) * s.sigma("visual")
    limit = chi2_limit(6)
    (size, i, u), *_ = hidden_slip(x, np.full(4, sigma), limit)
    assert size == pytest.approx(w.current, abs=1e-9) and abs(u[2]) > 0.99

    def chi2_with(dz: float, pts=x) -> float:
        m = pts.copy()
        m[i, 2] += dz
        return _kabsch_chi2(pts, m, sigma)

    assert chi2_with(size - 0.2) < limit < chi2_with(size + 0.2)
    assert chi2_with(10.0) < limit  # a tens digit of that Z typed wrong: unseen
    # with the suggested point about 335 mm above the plane, the same 10 mm slip is seen
    five = np.vstack([x, x.mean(0) + [0.0, 0.0, float(np.max(np.linalg.norm(x - x.mean(0), axis=1)))]])
    assert chi2_with(10.0, five) > chi2_limit(9)


def test_no_hidden_slip_warning_for_six_spread_pair_points():
    rng = np.random.default_rng(12)
    s = dual_session(rng, 0.3, spread_points(6, rng))
    assert diagnose(s, _solve(s), loo="none").warnings == ()


def test_short_arc_warning_with_its_predicted_gain():
    s = positioner_session(np.random.default_rng(3), 0.1, tilt=(0.0, 7.0, 14.0, 20.0))
    d = diagnose(s, _solve(s), loo="none")
    w = [w for w in d.warnings if w.code == "short_arc"]
    assert len(w) == 1 and w[0].where == "positioners[0].axes[0]"
    assert w[0].current == pytest.approx(_solve(s).positioners[0][1].axes[0].sigma["origin_across"], rel=0.1)
    assert w[0].predicted < w[0].current / 3
    assert "touch at 120 deg too" in w[0].message and "drops from" in w[0].message
    # the prediction is honest: actually touching at 120 deg gives that sigma
    s2 = positioner_session(np.random.default_rng(3), 0.1, tilt=(0.0, 7.0, 14.0, 20.0, 120.0))
    assert _solve(s2).positioners[0][1].axes[0].sigma["origin_across"] == pytest.approx(w[0].predicted, rel=0.1)


def test_small_radius_and_close_joint_values_warnings():
    truth = hbs150_truth()
    o = truth.foot(0, truth.features["B"][1])
    truth.features["B"] = (0, o + 30.0 * (truth.features["B"][1] - o) / 150.0)
    s = positioner_session(np.random.default_rng(4), 0.1, tilt=(-30.0, 0.0, 2.0, 60.0), truth=truth)
    d = diagnose(s, _solve(s), loo="none")
    codes = {w.code: w for w in d.warnings}
    assert set(codes) == {"small_radius", "close_joint_values", "unnamed_slip"}  # 4 touches per axis: see test_unnamed_slip
    # the direction's lever arm is the radius: 30 -> 150 mm gives ~5x smaller direction sigma
    assert codes["small_radius"].quantity == "direction"
    assert codes["small_radius"].predicted == pytest.approx(codes["small_radius"].current / 5, rel=0.25)
    assert "0 deg and 2 deg" in codes["close_joint_values"].message
    assert codes["close_joint_values"].predicted < codes["close_joint_values"].current


def test_collinear_pair_warning():
    rng = np.random.default_rng(6)
    line = np.array([[900.0 + 100 * i, 2.0 * (-1) ** i, 300.0] for i in range(5)])
    s = dual_session(rng, 0.3, points=line)
    d = diagnose(s, _solve(s), loo="none")
    (w,) = d.warnings
    assert w.code == "collinear_points" and w.where == "pairs[0]"
    assert w.predicted < w.current / 5
    assert "nearly on one line" in w.message


# -- checks ----------------------------------------------------------------------------------


def test_positioner_checks_predicted_vs_measured():
    truth = hbs150_truth()
    rng = np.random.default_rng(8)
    s = positioner_session(rng, 0.1)
    s.positioners[0].checks = noisy_checks(truth, rng, 0.1)
    d = diagnose(s, _solve(s), loo="none")
    labels = [c.label for c in d.checks]
    # B checks are predicted from B's fitted home; the candle's first touch is its reference
    assert labels == ["B@-15", "B@45", "candle@20,0", "candle@0,90", "candle@40,200"]
    for c in d.checks:
        assert c.distance < 5 * c.predicted_sigma
        assert c.predicted_sigma > 0.1 * math.sqrt(3) * 0.99  # at least the check touch's own noise
    assert [c.reference for c in d.checks][2:] == ["candle@0,0"] * 3
    # predicted point is where the true feature is (within the predicted spread)
    for c in d.checks[:2]:
        q = [float(c.label.split("@")[1]), 0.0]
        assert np.linalg.norm(np.array(c.predicted) - truth.locate("B", q)) < 4 * c.predicted_sigma


def test_a_wrong_check_touch_stands_out():
    truth = hbs150_truth()
    rng = np.random.default_rng(9)
    s = positioner_session(rng, 0.1)
    s.positioners[0].checks = noisy_checks(truth, rng, 0.1)
    s.positioners[0].checks[1].xyz = list(np.asarray(s.positioners[0].checks[1].xyz) + [0.0, 0.0, 2.0])
    d = diagnose(s, _solve(s), loo="none")
    assert d.checks[1].normalised > 5 and d.checks[1].distance == pytest.approx(2.0, abs=0.5)
    assert d.checks[0].normalised < 3


def test_check_sigma_is_honest_over_trials():
    truth = hbs150_truth()
    rng = np.random.default_rng(10)
    stats = []
    for _ in range(120):
        s = positioner_session(rng, 0.2)
        s.positioners[0].checks = noisy_checks(truth, rng, 0.2)
        d = diagnose(s, _solve(s), loo="none")
        stats += [c.p for c in d.checks]
    assert 0.02 <= np.mean(np.array(stats) < 0.05) <= 0.09


def test_pair_checks_predicted_vs_measured():
    rng = np.random.default_rng(11)
    s = dual_session(rng, 0.3)
    s.pairs[0].checks = pair_touches(ROBOT_B_IN_A, spread_points(3, rng), rng, 0.3, prefix="C")
    s.pairs[0].checks[2].master = list(np.asarray(s.pairs[0].checks[2].master) + [3.0, 0, 0])
    d = diagnose(s, _solve(s), loo="none")
    assert [c.label for c in d.checks] == ["C1", "C2", "C3"]
    assert d.checks[0].normalised < 3.5 and d.checks[1].normalised < 3.5
    assert d.checks[2].normalised > 4


# -- document, working point, cost --------------------------------------------------------------


def test_diagnostics_document_is_json_and_fits_in_results():

    s = core.load_session("sample_sessions/cell3_positioner.yaml")
    r = _solve(s)
    d = diagnose(s, r, working_point=[1500.0, 0.0, 300.0])
    doc = r.with_diagnostics(d).to_dict()
    text = json.dumps(doc)
    back = json.loads(text)["diagnostics"]
    assert len(back["touches"]) == 8 + 5 + 5
    assert back["working_point_sigma"]["A-B"] == pytest.approx(r.pair("A", "B").point_sigma(np.array([1500.0, 0, 300])))
    assert {c["where"] for c in back["consistency"]} == {"positioners[0]", "pairs[0]", "pairs[1]"}


def test_diagnose_rejects_an_unknown_leave_one_out_mode():
    s = core.load_session("sample_sessions/dual_rb08.yaml")
    with pytest.raises(ValueError, match="loo must be"):
        diagnose(s, _solve(s), loo="fast")


def test_paper_method_pair_leave_one_out_needs_four_points():
    s = core.load_session("sample_sessions/dual_rb08.yaml")
    s.pairs[0].method = "paper"
    d = diagnose(s, _solve(s))
    assert all(t.loo is None and "at least 4" in t.loo_error for t in d.touches)


def test_circle_fit_diagnostics_use_the_approximate_normalisation():
    s = positioner_session(np.random.default_rng(12), 0.1, fit="circle", tilt=(-30.0, 0.0, 30.0, 60.0, 90.0))
    t = s.positioners[0].axes[0].touches[2]
    t.xyz = list(np.asarray(t.xyz) + [0.0, 2.0, 0.0])  # out of the circle's plane
    d = diagnose(s, _solve(s), loo="none")
    bad = _touch(d, "positioners[0].axes[0].touches[2]")
    assert bad.approximate and bad.outlier
    assert d.consistency[0].dof == (2 * 5 - 6) + (2 * 4 - 6)


def test_the_point_a_hidden_slip_warning_suggests_is_off_the_plane_and_hides_no_tens_digit_once_touched():
    """The paper's 4 pair points (noise-free): the warning's point is the one its text names, 335 mm off their plane
    along Z; touched too, no slip of a tens digit hides any more (no warning)."""
    from tests.support.synthetic import paper_pair_points
    from tests.support.synthetic_extra import dual_session

    def warnings(points=None):
        s = dual_session(np.random.default_rng(0), 1e-9, points)
        s.touch_sigma = {"laser": 0.3, "visual": 0.3}
        return [w for w in diagnose(s, _solve(s), loo="none").warnings if w.code == "hidden_slip"]

    (w,) = warnings()
    x, y, z = w.further_point
    assert f"near ({x:.0f}, {y:.0f}, {z:.0f}) in A's base" in w.message and w.to_dict()["further_point"] == [x, y, z]
    assert z - 300.0 == pytest.approx(335.0, abs=1.0)  # the paper's points lie at Z 300 mm
    assert warnings(np.vstack([paper_pair_points(), w.further_point])) == []
