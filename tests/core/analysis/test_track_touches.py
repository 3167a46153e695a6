"""Diagnostics of a track fitted from its own touches (core/analysis/track_touches.py, typos.track_suggestion),
against seeded synthetic tracks and brute-force refits written out here with numpy."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import core
from core.analysis.diagnose import diagnose
from core.analysis.typos import slips
from core.io.session_file import load_session
from core.model.session import Session, Track
from tests.support.synthetic_linear import track_touches

SIGMA = 0.1  # laser touches
SAMPLES = Path(__file__).resolve().parents[3] / "sample_sessions"


def track_session(seed: int) -> Session:
    """Robot B touching one fixed point at track 0, 500 .. 2000 mm (5 touches at sigma 0.1), typed to 3 decimals."""
    rng = np.random.default_rng(seed)
    s = Session(robots=["A", "B"], touch_sigma={"laser": SIGMA, "visual": 0.3})
    s.tracks = [Track("B", track_touches(rng, SIGMA))]
    for t in s.tracks[0].touches:
        t.xyz = [round(v, 3) for v in t.xyz]
    return s


def brute_chi2(touches, leave_out: int | None = None) -> float:
    """chi2 of the line fit x = P - q d through the touches (one left out), by numpy's lstsq."""
    keep = [t for i, t in enumerate(touches) if i != leave_out]
    q = np.array([t.track for t in keep], float)
    x = np.array([t.xyz for t in keep], float)
    A = np.column_stack([np.ones_like(q), -q])
    coef, *_ = np.linalg.lstsq(A, x, rcond=None)
    return float(np.sum((x - A @ coef) ** 2) / SIGMA**2)


def test_leave_one_out_and_the_touch_statistics_are_the_brute_force_refits():
    s = track_session(3)
    s.tracks[0].touches[2].xyz[1] += 0.8  # a moderate error: every touch's statistic is worth checking
    d = diagnose(s, core.solve(s))
    mine = [t for t in d.touches if t.where.startswith("tracks[0].")]
    assert [t.where for t in mine] == [f"tracks[0].touches[{i}]" for i in range(5)]
    total = brute_chi2(s.tracks[0].touches)
    assert d.consistency[0].chi2 == pytest.approx(total, rel=1e-9) and d.consistency[0].dof == 9
    for i, t in enumerate(mine):
        without = brute_chi2(s.tracks[0].touches, leave_out=i)
        assert t.loo["chi2"] == pytest.approx(without, rel=1e-9) and t.loo["dof"] == 6
        assert t.chi2 == pytest.approx(total - without, rel=1e-7)  # linear: the deletion statistic is exact
    assert max(mine, key=lambda t: t.chi2).label == "T3"


def test_clean_tracks_are_consistent():
    flagged = 0
    for seed in range(200):
        s = track_session(seed)
        d = diagnose(s, core.solve(s))
        (v,) = d.verdicts
        assert v.where == "tracks[0]" and v.name == "track of B"
        flagged += v.state != "consistent" or any(t.outlier for t in d.touches)
    assert flagged <= 3  # chi-square beyond its 0.999 quantile: 0.2 expected in 200


@pytest.mark.parametrize("kind", ["sign", "swap", "digit", "decimal"])
@pytest.mark.parametrize("field", ["xyz", "track"])
def test_a_mistyped_value_is_named_and_the_suggestion_types_it_back(kind, field):
    rng = np.random.default_rng(11)
    named = recovered = tried = 0
    for seed in range(40):
        s = track_session(seed)
        i = int(rng.integers(0, 5))
        t = s.tracks[0].touches[i]
        c = int(rng.integers(0, 3))
        typed = t.track if field == "track" else t.xyz[c]
        cands = [v for k, v in slips(typed) if k == kind and abs(v - typed) > 5]
        if not cands:
            continue  # e.g. no sign slip of track 0
        wrong = cands[int(rng.integers(len(cands)))]
        if field == "track":
            t.track = wrong
        else:
            t.xyz[c] = wrong
        tried += 1
        d = diagnose(s, core.solve(s))
        (v,) = d.verdicts
        assert v.state == "inconsistent"
        named += v.suspects == (f"tracks[0].touches[{i}]",)
        recovered += any(x.where == f"tracks[0].touches[{i}]" and x.field == field and x.suggested[0] == typed
                         for x in d.suggestions)
    assert tried >= 25 and named == tried
    # a track digit slip moves the point along the travel (about -Y here): a Y slip often explains it as well,
    # and both are offered, the track value not always first
    assert recovered >= (0.75 if (field, kind) == ("track", "digit") else 0.9) * tried


def test_a_track_fitted_with_its_pair_is_judged_with_the_pair():
    s = load_session(SAMPLES / "track_positioner.yaml")  # the pair touches record track values: one joint fit
    d = diagnose(s, core.solve(s))
    assert not any(t.where.startswith("tracks[") for t in d.touches)
    assert not any(v.where.startswith("tracks[") for v in d.verdicts)
