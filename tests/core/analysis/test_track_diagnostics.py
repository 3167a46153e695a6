"""Diagnostics of a pair whose slave rides a track: every touch is judged under the fit's own model
(the slave's readings moved by its fitted travel), against brute-force refits and seeded slips.

Before, the per-touch statistics, leave-one-out refits, "did you mean" and the pair checks used the
rigid model: on ``track_positioner.yaml`` the touches taken at track 1000 and 2000 read 1000 and
2000 mm residuals (480 and 760 sigma) and leaving any touch out moved the frame by about a metre.
"""
from __future__ import annotations

import copy
import csv
import io
from pathlib import Path

import numpy as np
import pytest

import core
from core.analysis.diagnostics import diagnose
from core.calibration.track import calibrate_track_pair
from core.export.tables import touches_csv
from core.model.session import PairTouch

SAMPLE = Path(__file__).resolve().parents[3] / "sample_sessions" / "track_positioner.yaml"


def _pair_diag(d, q: int = 0):
    return [t for t in d.touches if t.where.startswith(f"pairs[{q}].")]


def test_each_tracked_touch_has_the_residual_of_the_fit_and_a_plain_normalised_residual():
    s = core.load_session(SAMPLE)
    r = core.solve(s)
    fit = r.pairs[0]
    assert fit.slave_track is not None
    d = diagnose(s, r, loo="refit")
    touches = _pair_diag(d)
    assert len(touches) == 6
    for t in touches:
        i = int(t.where.rsplit("[", 1)[1].rstrip("]"))
        assert t.residual == pytest.approx(fit.residuals[i], abs=1e-9)  # the fit's own residual, travel included
        assert t.normalised < 3 and not t.outlier and not t.suspect
    assert d.deletions[1].finding == "consistent" and d.verdict.state == "consistent"


def test_leaving_a_tracked_touch_out_refits_with_the_track_as_a_brute_force_refit_does():
    s = core.load_session(SAMPLE)
    r = core.solve(s)
    d = diagnose(s, r, loo="refit")
    for t in _pair_diag(d):
        i = int(t.where.rsplit("[", 1)[1].rstrip("]"))
        trial = copy.deepcopy(s.pairs[0])
        trial.touches[i].enabled = False
        brute, _, errors, _ = calibrate_track_pair(trial, s, "pairs[0]", 0)
        assert not errors
        assert t.loo["chi2"] == pytest.approx(brute.chi2, rel=1e-9)
        assert t.loo["dof"] == brute.dof
        moved = np.linalg.norm(brute.transform[:3, 3] - r.pairs[0].transform[:3, 3])
        assert moved < 2.0  # millimetres, not the metre the rigid refit gave
        assert t.loo["shift"] < 2.0


def test_a_tens_digit_slip_in_a_reading_taken_down_the_track_is_named_and_suggested_back():
    s = core.load_session(SAMPLE)
    t = s.pairs[0].touches[1]
    assert t.track == 1000 and t.slave[0] == 958.403
    t.slave = [968.403, t.slave[1], t.slave[2]]  # one digit off: 958 -> 968
    d = diagnose(s, core.solve(s), loo="refit")
    block = next(b for b in d.deletions if b.where == "pairs[0]")
    assert block.finding == "outlier" and block.outlier.label == "P2"
    assert [o.label for o in d.outliers] == ["P2"]
    (sug,) = [x for x in d.suggestions if x.where == "pairs[0].touches[1]"]
    assert sug.field == "slave" and sug.indices == (0,) and sug.suggested == pytest.approx((958.403,))


@pytest.mark.parametrize(("typed", "kind"), [(100.0, "decimal"), (2000.0, "digit"), (-1000.0, "sign"), (10000.0, "decimal")])
def test_a_slip_in_a_pair_touch_s_track_value_is_suggested_back(typed, kind):
    """P2 was read at track 1000; its typed track value moves the slave's base along the fitted travel, and the
    other touches say where along it P2 was taken (the test's truth: the value the sample file holds)."""
    s = core.load_session(SAMPLE)
    t = s.pairs[0].touches[1]
    assert t.label == "P2" and t.track == 1000.0
    t.track = typed
    d = diagnose(s, core.solve(s))
    assert [o.label for o in d.outliers] == ["P2"]
    (sug,) = [x for x in d.suggestions if x.where == "pairs[0].touches[1]"]
    assert (sug.field, sug.indices, sug.typed, sug.suggested, sug.kind) == ("track", (0,), (typed,), (1000.0,), kind)
    assert sug.predicted[0] == pytest.approx(1000.0, abs=3 * sug.sigma[0]) and 0.1 < sug.sigma[0] < 2.0
    assert sug.text.startswith(f"P2 track: typed {typed:g}, the other touches say ")


def test_a_check_taken_down_the_track_is_predicted_at_its_track_value():
    s = core.load_session(SAMPLE)
    p3 = s.pairs[0].touches[2]
    s.pairs[0].checks = [PairTouch(list(p3.master), list(p3.slave), label="K1", track=p3.track)]
    r = core.solve(s)
    d = diagnose(s, r)
    (check,) = [c for c in d.checks if c.where == "pairs[0].checks[0]"]
    assert check.distance == pytest.approx(r.pairs[0].residuals[2], abs=1e-9)  # the same point as touch P3 (track 2000)
    row = next(row for row in csv.DictReader(io.StringIO(touches_csv(r))) if row["kind"] == "pair check")
    assert float(row["residual (mm)"]) == pytest.approx(r.pairs[0].residuals[2], abs=1e-3)
