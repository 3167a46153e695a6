"""A mistyped number is found, named, suggested back, and never drags the fit."""
from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation
from scipy.stats import chi2

import core
from core.analysis.deletion import MARGIN_CHI2, QUANTILE, BlockDeletion, TouchDeletion, resolved_by_chi2, resolved_by_slip
from core.analysis.diagnostics import diagnose
from core.analysis.slips import slips, typed_text
from core.analysis.solutions import MAX_SOLUTIONS, solution_triples
from core.analysis.statistics import chi2_z
from core.analysis.typos import Suggestion, suggestions_for
from core.calibration.positioner import AxisModel, KnownAngleModel, collect_observations, feature_links
from core.calibration.robust_start import MAX_TRIPLES, candidate_triples
from core.cli.main import EXIT_INCONSISTENT, EXIT_OK, run
from core.model.session import Touch
from tests.support.synthetic import ROBOT_B_IN_A, hbs150_truth, pair_touches, spread_points
from tests.support.synthetic_extra import as_typed, dual_session, positioner_session

SAMPLES = Path(__file__).resolve().parents[3] / "sample_sessions"
B3 = "positioners[0].axes[0].touches[2]"


def b3_sign_slip():
    s = core.load_session(SAMPLES / "hbs150_paper.yaml")
    t = s.positioners[0].axes[0].touches[2]
    assert t.label == "B3" and t.xyz[2] == 40.221
    t.xyz = [t.xyz[0], t.xyz[1], -40.221]
    return s


# -- the paper's sample with B3's Z typed negative ---------------------------------------------


def test_b3_sign_slip_does_not_move_the_fit_and_is_named_and_suggested():
    s = b3_sign_slip()
    clean = core.load_session(SAMPLES / "hbs150_paper.yaml")
    r, r_clean = core.solve(s), core.solve(clean)
    tilt, tilt_clean = r.positioners[0][1].axes[0], r_clean.positioners[0][1].axes[0]
    # the fit is the one of the other touches: no wrong minimum, no drag
    assert tilt.origin[2] == pytest.approx(-107.7, abs=0.5)
    assert np.linalg.norm(tilt.origin - tilt_clean.origin) < 3 * tilt_clean.sigma["origin_across"] + 0.1
    assert tilt.residuals[2] == pytest.approx(80.2, abs=0.5)  # the mistyped touch keeps its full residual
    d = diagnose(s, r)
    assert [t.where for t in d.outliers] == [B3]
    bad = next(t for t in d.touches if t.where == B3)
    assert np.isfinite(bad.normalised) and bad.normalised > 100
    block = d.deletions[0]
    assert block.finding == "outlier" and block.outlier.label == "B3"
    assert block.outlier.chi2 <= chi2.ppf(QUANTILE, block.outlier.dof)
    assert all(not t.consistent for t in block.touches if t.where != B3)
    (sug,) = d.suggestions
    assert (sug.where, sug.field, sug.indices, sug.typed, sug.suggested, sug.kind) == (B3, "xyz", (2,), (-40.221,), (40.221,), "sign")
    assert abs(sug.predicted[0] - 40.221) < 3 * np.hypot(sug.sigma[0], 0.1)
    assert sug.text.startswith("B3 Z: typed -40.221, the other touches say 39.9") and sug.text.endswith(": sign slip?")
    assert d.verdict.state == "inconsistent" and d.verdict.needs_attention
    assert d.verdict.calibrations[0].suspect_labels == ("B3",)
    assert "B3 is the outlier" in d.verdict.line and "sign slip?" in d.verdict.line


def test_nothing_is_changed_by_a_suggestion():
    s = b3_sign_slip()
    before = copy.deepcopy(s)
    diagnose(s, core.solve(s))
    assert s == before


def test_solve_exits_3_with_the_verdict_last_and_0_when_consistent(tmp_path, capsys):
    path = tmp_path / "b3.yaml"
    core.save_session(b3_sign_slip(), path)
    assert run(["solve", str(path)]) == EXIT_INCONSISTENT == 3
    out = capsys.readouterr().out.strip().splitlines()
    assert out[-1].startswith("verdict: INCONSISTENT: HBS150: inconsistent (chi2 ")
    assert "B3 is the outlier" in out[-1]
    assert run(["solve", str(SAMPLES / "hbs150_paper.yaml")]) == EXIT_OK
    assert capsys.readouterr().out.strip().splitlines()[-1] == (
        "verdict: CONSISTENT: every calibration consistent with touch_sigma; nominal checks: pass")


def test_a_failed_nominal_check_exits_3(tmp_path, capsys):
    s = core.load_session(SAMPLES / "hbs150_paper.yaml")
    s.positioners[0].extra["tolerance"] = {"link_length": 1e-6}
    path = tmp_path / "tight.yaml"
    core.save_session(s, path)
    assert run(["solve", str(path)]) == EXIT_INCONSISTENT
    assert capsys.readouterr().out.strip().splitlines()[-1].endswith("nominal checks: fail")


# -- deletion diagnostics against brute-force refits from the true geometry ---------------------


def test_positioner_deletion_chi2_matches_refits_started_at_the_truth():
    s = positioner_session(np.random.default_rng(5), 0.1)
    t = s.positioners[0].axes[1].touches[2]
    t.xyz = [t.xyz[0] + 3.0, t.xyz[1], t.xyz[2]]  # 30 sigma in X
    d = diagnose(s, core.solve(s))
    truth = hbs150_truth()
    pos = s.positioners[0]
    by, _ = collect_observations(pos, s, "positioners[0]")
    for td in d.deletions[0].touches:
        k, i = (int(x.split("[")[1].rstrip("]")) for x in td.where.split(".")[1:])
        obs = [o for kk in (0, 1) for o in by[kk] if (o.block, o.index) != (k, i)]
        links = feature_links(obs, 2)
        axes = [AxisModel(truth.points[j], truth.directions[j]) for j in (0, 1)]
        model = KnownAngleModel(axes, {f: truth.features[f][1] for f in ("B", "hole-1")}, obs, links, [0, 1])
        sol = least_squares(model.residuals, model.x0(), jac=model.jacobian, method="lm", xtol=1e-12, ftol=1e-12)
        assert td.exact and td.dof == 3 * len(obs) - model.n_params
        assert td.chi2 == pytest.approx(2 * sol.cost, rel=1e-6, abs=1e-6), td.where
    assert d.deletions[0].outlier.where == "positioners[0].axes[1].touches[2]"


def test_pair_deletion_chi2_matches_independent_kabsch_without_each_point():
    s = dual_session(np.random.default_rng(7), 0.3, spread_points(6, np.random.default_rng(8)))
    meant = round(s.pairs[0].touches[4].master[0], 3)
    tens = int(typed_text(meant).split(".")[0][-2])
    s.pairs[0].touches[4].master[0] = meant + (20.0 if tens <= 7 else -20.0)  # the tens digit typed 2 off
    d = diagnose(s, core.solve(s))
    m = np.array([t.master for t in s.pairs[0].touches])
    sl = np.array([t.slave for t in s.pairs[0].touches])
    for i, td in enumerate(d.deletions[0].touches):
        keep = np.arange(6) != i
        R, _ = Rotation.align_vectors(m[keep] - m[keep].mean(0), sl[keep] - sl[keep].mean(0))
        res = (sl[keep] - sl[keep].mean(0)) @ R.as_matrix().T + m[keep].mean(0) - m[keep]
        assert td.chi2 == pytest.approx(np.sum(res**2) / (2 * 0.3**2), rel=1e-6)
    assert d.deletions[0].finding == "outlier" and d.outliers[0].where == "pairs[0].touches[4]"
    (sug,) = d.suggestions
    # B's X axis is antiparallel to A's: 20 mm off in master X is 20 mm off in slave X; both are offered
    offered = [(x.field, x.indices, x.kind, x.suggested[0]) for x in (sug,) + sug.alternatives]
    assert ("master", (0,), "digit", pytest.approx(meant)) in offered
    assert {f for f, *_ in offered} == {"master", "slave"} and "(or " in sug.text


def test_large_pair_uses_the_one_step_update_and_still_names_the_touch():
    rng = np.random.default_rng(11)
    s = dual_session(rng, 0.3, spread_points(60, rng))
    s.pairs[0].touches[17].slave[1] += 6.0
    d = diagnose(s, core.solve(s), loo="refit")
    block = d.deletions[0]
    assert not any(t.exact for t in block.touches)
    assert block.outlier is not None and block.outlier.where == "pairs[0].touches[17]"


# -- what the touches cannot tell ---------------------------------------------------------------


def test_a_slip_along_the_turn_axis_is_ambiguous_among_its_four_touches():
    """Any 3 of 4 touches define the plane the 4th is off: the data cannot say which one is bad.  (7.3 mm is
    no slip that tells: a units digit of H2 comes within 3 sigma, but such digits are 1 mm apart.)"""
    s = positioner_session(np.random.default_rng(3), 0.1)
    t = s.positioners[0].axes[1].touches[3]
    t.xyz = [t.xyz[0], t.xyz[1], t.xyz[2] + 7.3]  # the turn axis is nearly Z
    d = diagnose(s, core.solve(s))
    block = d.deletions[1] if len(d.deletions) > 1 else d.deletions[0]
    assert block.finding == "ambiguous"
    assert {c.label for c in block.candidates} == {"H1", "H2", "H3", "H4"}
    assert block.message().endswith("H1 or H2 or H3 or H4: touch one of them again")
    assert not d.outliers and {t.label for t in d.touches if t.flag == "one of"} == {"H1", "H2", "H3", "H4"}
    assert d.verdict.state == "inconsistent"


def test_a_tens_digit_slip_along_the_turn_axis_is_named_when_only_its_touch_is_explained_by_a_slip():
    """H2's Z typed 10 mm high (17.361 -> 27.361): without H1 or without H2 the rest fit, so the chi-square
    cannot choose; the other touches put H2's Z at 17.36, one tens digit from what was typed, while no
    single slip of H1's values comes as close to where they put H1: H2 is named, and the suggested
    correction gives the clean fit back."""
    def session():
        return positioner_session(np.random.default_rng(3), 0.1)

    s = session()
    t = s.positioners[0].axes[1].touches[1]
    meant = round(t.xyz[2], 3)
    assert f"{meant:.3f}" == "17.361"
    t.xyz = [t.xyz[0], t.xyz[1], meant + 10.0]
    d = diagnose(s, core.solve(s))
    block = d.deletions[0]
    assert {c.label for c in block.candidates} == {"H1", "H2"}  # the chi-square alone: either
    assert block.finding == "outlier" and block.outlier.label == "H2"
    assert block.message().endswith("H2 is the outlier: a typing slip explains it (without H1 the rest would fit too, "
                                    "but no slip explains them as well)")
    assert [o.label for o in d.outliers] == ["H2"] and not any(x.candidate for x in d.touches)
    assert d.verdict.calibrations[0].suspect_labels == ("H2",)
    (sug,) = d.suggestions
    assert sug.label == "H2" and sug.kind == "digit" and sug.suggested == pytest.approx((meant,)) and sug.telling
    s.positioners[0].axes[1].touches[1].xyz[2] = sug.suggested[0]  # the correction, as the GUI's button applies it
    clean = session()
    clean.positioners[0].axes[1].touches[1].xyz[2] = meant
    a, b = core.solve(s).positioners[0][1], core.solve(clean).positioners[0][1]
    assert np.allclose([x.origin for x in a.axes], [x.origin for x in b.axes], atol=1e-9)


def _suggestion(kind: str, typed: float, suggested: float, sigma: float, alternatives: tuple = ()) -> Suggestion:
    return Suggestion("p", "B1", "xyz", (2,), (typed,), (suggested,), (suggested,), (sigma,), kind, 1.0, "", alternatives)


def test_only_a_coarse_slip_tells_which_of_several_candidates_is_meant():
    """A units-digit change is one of ten values 1 mm apart: at 0.2 mm sigma a touch off by 4-8 mm for
    another reason meets one of them by chance; a tens digit (10 mm apart: 50 sigma) seldom does."""
    assert not _suggestion("digit", 23.4, 27.4, 0.2).telling  # place 1 mm = 5 sigma
    assert _suggestion("digit", 23.4, 33.4, 0.2).telling  # place 10 mm = 50 sigma
    assert not _suggestion("digit", 23.4, 33.4, 0.6).telling  # 10 mm = 17 sigma
    assert _suggestion("sign", -23.4, 23.4, 5.0).telling  # one candidate value, whatever the sigma
    assert _suggestion("swap", 582.757, 587.257, 0.5).telling  # one swap per pair of digits: no neighbours 1 mm apart
    assert _suggestion("sign", -23.4, 23.4, 0.2, (_suggestion("digit", 23.4, 33.4, 0.2),)).telling  # an alternative that tells
    assert not _suggestion("sign", -23.4, 23.4, 0.2, (_suggestion("digit", 23.4, 27.4, 0.2),)).telling  # one that does not


def test_a_slip_resolves_an_ambiguous_block_only_when_it_explains_one_candidate_clearly_best():
    def td(i: int, chi2: float = 5.0) -> TouchDeletion:
        return TouchDeletion(f"t{i}", f"H{i}", chi2, 7, 24.3, True)

    block = BlockDeletion("positioners[0]", "P", 900.0, 10, 29.6, tuple(td(i) for i in range(1, 5)))
    assert block.finding == "ambiguous"
    assert resolved_by_slip(block, {"t2": (1.0, True)}, 8.0).outlier.label == "H2"
    assert resolved_by_slip(block, {"t2": (1.0, False)}, 8.0) == block  # explained, but by a slip that does not tell
    assert resolved_by_slip(block, {"t2": (1.0, True), "t3": (8.5, True)}, 8.0) == block  # H3 only 7.5 worse: either
    assert resolved_by_slip(block, {"t2": (1.0, True), "t3": (9.5, True)}, 8.0).outlier.label == "H2"  # 8.5 worse
    assert resolved_by_slip(block, {"t2": (1.0, True), "t3": (9.5, False)}, 8.0).outlier.label == "H2"
    assert resolved_by_slip(block, {"t2": (9.5, True), "t3": (1.0, False)}, 8.0) == block  # the best does not tell
    assert resolved_by_slip(block, {"x": (1.0, True)}, 8.0) == block  # not a candidate
    uneven = BlockDeletion("positioners[0]", "P", 900.0, 10, 29.6, (td(1, 1.0), td(2, 12.0)))  # the rest's chi-square counts
    assert resolved_by_slip(uneven, {"t1": (4.0, True), "t2": (1.0, True)}, 8.0).outlier.label == "H1"
    one = BlockDeletion("positioners[0]", "P", 900.0, 10, 29.6, (td(1), td(2, 100.0)))
    assert resolved_by_slip(one, {"t2": (1.0, True)}, 8.0).outlier.label == "H1"  # named by the chi-square: unchanged
    # a candidate no slip explains competes when the rest fit without it clearly better than the slip's cost
    bare = BlockDeletion("positioners[0]", "P", 900.0, 10, 29.6, (td(1, 1.5), td(2, 12.0)))
    assert resolved_by_slip(bare, {"t2": (1.0, True)}, 8.0) == bare  # 13.0 against 1.5: H1 is 10 times likelier
    assert resolved_by_slip(bare, {"t2": (1.0, True)}, 8.0).outlier is None
    near = BlockDeletion("positioners[0]", "P", 900.0, 10, 29.6, (td(1, 6.0), td(2, 12.0)))
    assert resolved_by_slip(near, {"t2": (1.0, True)}, 8.0).outlier.label == "H2"  # 13.0 against 6.0: the slip decides


def test_the_chi_square_names_one_of_several_candidates_only_when_the_rest_fit_clearly_best_without_it():
    def td(i: int, chi2: float, dof: int = 3) -> TouchDeletion:
        return TouchDeletion(f"t{i}", f"P{i}", chi2, dof, 16.3, True)

    def block(*touches: TouchDeletion) -> BlockDeletion:
        return BlockDeletion("pairs[0]", "A-B", 400.0, 6, 22.5, touches)

    clear = resolved_by_chi2(block(td(1, 14.2), td(2, 1.2), td(3, 14.1)))
    assert clear.finding == "outlier" and clear.outlier.label == "P2" and clear.best == "t2"
    assert clear.message().endswith("P2 is the outlier (without it chi2 1.2 / 3 dof; without P1 or P3 the rest would fit too, "
                                    "but with chi2 14.1 or more)")
    close = block(td(1, 9.1), td(2, 1.2), td(3, 14.1))  # P1 only 7.9 worse: either
    assert MARGIN_CHI2 == 8.0 and resolved_by_chi2(close) == close and close.finding == "ambiguous"
    mixed = block(td(1, 14.2), td(2, 1.2, dof=4))  # left out with different degrees of freedom: not compared
    assert resolved_by_chi2(mixed) == mixed
    one = block(td(1, 1.2), td(2, 100.0))  # named by the test alone: unchanged
    assert resolved_by_chi2(one) == one and one.outlier.label == "P1" and one.best is None
    # a slip explaining P2 does not outweigh the rest fitting 10.8 better without P1 (resolved_by_slip gives way)
    slipped = resolved_by_slip(block(td(1, 1.2), td(2, 12.0)), {"t2": (1.0, True)}, MARGIN_CHI2)
    assert slipped.outlier is None and resolved_by_chi2(slipped).outlier.label == "P1"


def test_a_point_moved_mostly_out_of_the_paper_plane_is_named_when_the_rest_fit_clearly_best_without_it():
    """P3's master reading 6 mm off, mostly normal to the plane of the paper's 4 points: without P2, P3 or P4
    the rest pass the test, so the test alone names all three; but the rest fit without P3 with a chi-square
    13 lower (an independent Kabsch fit says the same): P3 is named, and no other touch."""
    s = dual_session(np.random.default_rng(4), 0.3)
    s.pairs[0].touches[2].master = list(np.asarray(s.pairs[0].touches[2].master) + [1.5, 1.0, 5.5])
    d = diagnose(s, core.solve(s))
    block = d.deletions[0]
    m = np.array([t.master for t in s.pairs[0].touches])
    sl = np.array([t.slave for t in s.pairs[0].touches])

    def without(i: int) -> float:
        keep = np.arange(4) != i
        R, _ = Rotation.align_vectors(m[keep] - m[keep].mean(0), sl[keep] - sl[keep].mean(0))
        res = (sl[keep] - sl[keep].mean(0)) @ R.as_matrix().T + m[keep].mean(0) - m[keep]
        return float(np.sum(res**2) / (2 * 0.3**2))

    limit = chi2.ppf(QUANTILE, 3)
    assert sorted(i for i in range(4) if without(i) <= limit) == [1, 2, 3]  # the test alone: P2, P3 or P4
    assert min(without(1), without(3)) - without(2) > MARGIN_CHI2
    assert {c.label for c in block.candidates} == {"P2", "P3", "P4"}
    assert block.finding == "outlier" and block.outlier.label == "P3"
    assert [o.where for o in d.outliers] == ["pairs[0].touches[2]"] and not any(t.candidate for t in d.touches)
    assert d.verdict.calibrations[0].suspect_labels == ("P3",)


def test_a_slip_that_would_explain_another_touch_does_not_outweigh_a_much_better_fit_without_this_one():
    """P3's slave reading 5.3 mm off, mostly normal to the paper's plane (a bad contact, no typo).  Without P2
    the rest pass the test too, and two swapped digits of P2's slave Z (290.438 for 294.038) would bring P2
    within 3 sigma of where the others put it; but the rest fit without P3 with a chi-square 14 lower, a
    likelihood ratio of about 1000: P3 is named, and nothing is suggested for P2."""
    s = dual_session(np.random.default_rng(64), 0.3)
    for t in s.pairs[0].touches:
        t.master, t.slave = [round(v, 3) for v in t.master], [round(v, 3) for v in t.slave]
    p3 = s.pairs[0].touches[2]
    p3.slave = [round(v, 3) for v in np.asarray(p3.slave) + [2.4, 0.2, 4.7]]
    r = core.solve(s)
    d = diagnose(s, r)
    block = d.deletions[0]
    assert {c.label: round(c.chi2) for c in block.candidates} == {"P2": 15, "P3": 1}
    (p2,) = suggestions_for(s, r, ["pairs[0].touches[1]"])  # the slip the test alone would have named P2 by
    assert p2.kind == "swap" and p2.typed == (290.438,) and p2.telling
    assert block.outlier.label == "P3" and [o.label for o in d.outliers] == ["P3"]
    assert not any(x.label == "P2" for x in d.suggestions)


def test_a_touch_nothing_else_checks_is_unchecked_not_inf_sigma():
    s = positioner_session(np.random.default_rng(4), 0.1)
    # the only touch of a second feature: its home is fitted to it exactly (leverage 1)
    s.positioners[0].axes[1].touches.append(Touch([0.0, 40.0], [1100.0, 60.0, 30.0], alignment="laser", label="X1", feature="hole-2"))
    d = diagnose(s, core.solve(s))
    x1 = next(t for t in d.touches if t.label == "X1")
    assert x1.flag == "unchecked" and x1.normalised is None and not x1.outlier
    assert not next(t for t in d.deletions[0].touches if t.label == "X1").checked


# -- pieces ------------------------------------------------------------------------------------


def test_gross_errors_have_a_finite_normalised_residual():
    assert chi2_z(14.156, 3) == pytest.approx(3.0, abs=1e-3)
    assert 170 < chi2_z(366022.0, 3) < 190
    assert np.isfinite(chi2_z(1e12, 3))


def test_slips_of_a_typed_value():
    assert typed_text(40.221) == "40.221" and typed_text(30.0) == "30"
    got = set(slips(1028.76))
    assert ("sign", -1028.76) in got
    assert ("swap", 1082.76) in got and ("swap", 1028.67) in got and ("swap", 1027.86) in got
    assert ("digit", 1038.76) in got and ("digit", 1128.76) in got
    assert ("decimal", 102.876) in got and ("decimal", 10287.6) in got
    assert ("swap", 1098.297) in set(slips(198.297))  # keyed "0198.297": the leading zero vanished
    assert ("swap", -50.3) in set(slips(-5.3)) and not any(v == 50.3 for _, v in slips(0.53))
    assert ("digit", 780.925) in set(slips(80.925)) and ("digit", 80.925) in set(slips(780.925))  # "080.925": 7 keyed as 0


def test_candidate_triples_stay_bounded_for_big_blocks():
    assert len(candidate_triples(np.arange(4.0))) == 4
    big = candidate_triples(np.linspace(0, 1, 10000))
    assert 0 < len(big) <= MAX_TRIPLES and all(len(set(t)) == 3 for t in big)


def test_clean_sessions_keep_the_ordinary_fit_exactly():
    s = core.load_session(SAMPLES / "cell3_positioner.yaml")
    r = core.solve(s)
    d = diagnose(s, r)
    assert d.verdict.state == "consistent" and not d.outliers and not d.suggestions


def test_a_pair_with_a_typo_in_the_paper_pattern_is_named():
    rng = np.random.default_rng(21)
    s = dual_session(rng, 0.3)
    s.pairs[0].touches = pair_touches(ROBOT_B_IN_A, spread_points(4, rng), rng, 0.3)
    s.pairs[0].touches[1].master[1] = -s.pairs[0].touches[1].master[1]
    d = diagnose(s, core.solve(s))
    assert [t.where for t in d.outliers] == ["pairs[0].touches[1]"]
    assert d.suggestions and d.suggestions[0].kind == "sign"


def _units_and_tenths_swapped(v: float) -> float:
    text = f"{v:.3f}"  # ...U.T..
    return float(text[:-5] + text[-3] + "." + text[-5] + text[-2:])


def test_a_units_and_tenths_swap_is_suggested_back_although_the_units_place_is_finer_than_the_noise():
    """587.257 keyed as 582.757 moves the reading 4.5 mm: the units place (1 mm) is under 4 sigma of the
    prediction at 0.3 mm per pendant, so digit slips there are not tried, but the swap has no neighbours."""
    rng = np.random.default_rng(5)
    s = dual_session(rng, 0.3, spread_points(6, rng))
    for t in s.pairs[0].touches:
        t.master = [round(float(v), 3) for v in t.master]
        t.slave = [round(float(v), 3) for v in t.slave]
    i, c, meant, typed = next((i, c, v, _units_and_tenths_swapped(v)) for i, t in enumerate(s.pairs[0].touches)
                              for c, v in enumerate(t.master) if abs(_units_and_tenths_swapped(v) - v) > 4.4)
    assert 4.4 < abs(typed - meant) < 8.2  # 0.9 x (units - tenths)
    s.pairs[0].touches[i].master[c] = typed
    d = diagnose(s, core.solve(s))
    assert [t.where for t in d.outliers] == [f"pairs[0].touches[{i}]"]
    sug = d.suggestions[0]
    assert sug.kind == "swap" and (sug.field, sug.indices, sug.suggested) == ("master", (c,), (meant,))


def test_a_gross_slip_is_left_out_and_named_when_the_rest_is_only_just_over_the_test():
    """P2's slave Y typed with the wrong sign (270 mm off) while the other 5 points' noise puts their own
    fit just over its 0.999 test (1 session in 1000 by chance): the robust fit still leaves P2 out (the rest must
    agree within the 1 - 1e-6 quantile, not 0.999), the diagnostics name P2 and say the rest is still
    inconsistent, and the sign is suggested back.  Before, the fit kept P2 and "no single touch" explained it."""
    rng = np.random.default_rng(4)
    s = dual_session(rng, 0.3, spread_points(6, rng))
    Ti = np.linalg.inv(ROBOT_B_IN_A)
    rest = [t for i, t in enumerate(s.pairs[0].touches) if i != 1]

    def without_p2() -> float:
        w = copy.deepcopy(s)
        w.pairs[0].touches[1].enabled = False
        return core.solve(w).pairs[0].chi2

    k = np.sqrt(33.0 / without_p2())  # scale the others' noise: their chi2 goes as its square
    for t in rest:
        m_true = np.asarray(t.master)  # each point's true master position is where the master read it, less noise
        s_true = (Ti @ np.append(m_true, 1.0))[:3]
        t.slave = list(s_true + k * (np.asarray(t.slave) - s_true))
    c2, dof = without_p2(), 9
    assert chi2.ppf(QUANTILE, dof) < c2 < chi2.ppf(1 - 1e-6, dof)  # just over the test
    p2 = s.pairs[0].touches[1]
    meant = p2.slave[1]
    p2.slave[1] = -meant
    assert abs(2 * meant) > 250
    r = core.solve(s)
    assert r.pairs[0].left_out == ("pairs[0].touches[1]",)
    w = copy.deepcopy(s)
    w.pairs[0].touches[1].enabled = False
    assert np.allclose(r.pairs[0].transform, core.solve(w).pairs[0].transform, atol=1e-9)  # not dragged
    d = diagnose(s, r)
    block = d.deletions[0]
    assert block.finding == "outlier" and block.outlier.label == "P2" and not block.candidates
    assert "P2 is the outlier, but without it the rest is still inconsistent (chi2 " in block.message()
    assert [o.label for o in d.outliers] == ["P2"] and d.verdict.state == "inconsistent"
    (sug,) = d.suggestions
    assert (sug.field, sug.kind, sug.suggested) == ("slave", "sign", (meant,))


# -- values read from the controller hold no typing slip ----------------------------------------


def test_a_slip_is_not_suggested_in_a_reading_taken_from_the_controller():
    """The slave's X of P3 typed 10 mm high (1446.595 -> 1456.595).  The slave's base is turned 178 deg about
    the master's Z, so a 10 mm slip in the master's X explains P3 as well: the master's is suggested first,
    the slave's as an alternative.  With the master's reading marked as read from the controller, only the
    slave's is tried, and it is the value meant."""
    def session():
        rng = np.random.default_rng(11)
        return as_typed(dual_session(rng, 0.3, spread_points(6, rng)))

    s = session()
    t = s.pairs[0].touches[2]
    assert t.slave[0] == 1446.595
    t.slave[0] = 1456.595
    d = diagnose(s, core.solve(s))
    assert [o.label for o in d.outliers] == ["P3"]
    (sug,) = d.suggestions
    assert (sug.field, sug.indices) == ("master", (0,)) and [(a.field, a.suggested) for a in sug.alternatives] == [("slave", (1446.595,))]
    t.source = ("master",)
    d = diagnose(s, core.solve(s))
    (sug,) = d.suggestions
    assert (sug.field, sug.indices, sug.suggested, sug.alternatives) == ("slave", (0,), (1446.595,), ())
    assert sug.text.startswith("P3 slave X: typed 1456.595, the other touches say ")
    t.source = "controller"  # both readings from the controllers: nothing was typed, P3 is still named
    d = diagnose(s, core.solve(s))
    assert [o.label for o in d.outliers] == ["P3"] and not d.suggestions


def test_a_slip_along_the_turn_axis_is_named_when_the_other_touches_were_read_from_the_controller():
    """H4's Z typed 10 mm low (17.012 -> 7.012), along the turn axis: any 3 of the 4 touches fit, and a tens
    digit of H1's Z would explain the rest as well, so the four are named together.  With H1..H3 read from the
    controller, no slip explains them and H4's does: H4 is named, and its correction gives the clean fit."""
    def session():
        return as_typed(positioner_session(np.random.default_rng(3), 0.1))

    s = session()
    touches = s.positioners[0].axes[1].touches
    assert touches[3].xyz[2] == 17.012
    touches[3].xyz[2] = 7.012
    block = diagnose(s, core.solve(s)).deletions[0]
    assert block.finding == "ambiguous" and {c.label for c in block.candidates} == {"H1", "H2", "H3", "H4"}
    for t in touches[:3]:
        t.source = "controller"
    d = diagnose(s, core.solve(s))
    assert d.deletions[0].finding == "outlier" and [o.label for o in d.outliers] == ["H4"]
    (sug,) = d.suggestions
    assert (sug.label, sug.kind, sug.suggested) == ("H4", "digit", (17.012,))
    touches[3].xyz[2] = sug.suggested[0]
    a, b = core.solve(s).positioners[0][1], core.solve(session()).positioners[0][1]
    assert np.allclose([x.origin for x in a.axes], [x.origin for x in b.axes], atol=1e-9)


def test_a_typo_in_one_pair_of_a_network_is_named_as_that_touch_not_as_a_bad_pair():
    s = core.load_session(SAMPLES / "cell4_six_pairs.yaml")
    t = s.pairs[1].touches[2]
    t.master = [t.master[0], -t.master[1], t.master[2]]
    r = core.solve(s, diagnostics=True)
    loops = r.loops
    assert not loops.inconsistent  # the pair's fit does not follow the typo, so no loop blames the pair
    d = r.diagnostics
    assert [o.where for o in d.outliers] == ["pairs[1].touches[2]"]
    assert d.verdict.state == "inconsistent" and d.verdict.calibrations[1].suspects == ("pairs[1].touches[2]",)
    assert d.suggestions[0].kind == "sign" and d.suggestions[0].field == "master"


def test_solution_tables_stay_linear_for_big_blocks():
    assert solution_triples(4) == [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)]  # the paper's tables, in touch order
    assert len(solution_triples(10)) == 120 and 0 < len(solution_triples(5000)) <= MAX_SOLUTIONS
