"""Diagnostics of a track fitted from its own touches (core/analysis/track_touches.py, typos.track_suggestion),
against seeded synthetic tracks and brute-force refits written out here with numpy."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation

import core
from core.analysis.diagnose import diagnose
from core.analysis.slips import slips
from core.io.session_file import load_session
from core.model.session import Session, Track
from tests.support.synthetic_linear import B0_IN_A, track_touches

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


@pytest.mark.parametrize("seed", range(5))
def test_a_mistyped_track_touch_does_not_drag_the_travel(seed):
    """The reported travel is that of the other touches; the mistyped one keeps its full residual and is named."""
    s = track_session(seed)
    t = s.tracks[0].touches[3]
    meant = t.xyz[0]
    t.xyz[0] = -meant  # a sign slip
    fit = core.solve(s).track("B")
    s_without = track_session(seed)
    s_without.tracks[0].touches[3].enabled = False
    ref = core.solve(s_without).track("B")
    assert fit.travel == pytest.approx(ref.travel, abs=1e-12) and fit.point == pytest.approx(ref.point, abs=1e-9)
    assert fit.covariance == pytest.approx(ref.covariance, rel=1e-12)
    assert fit.residuals[3] == pytest.approx(2 * abs(meant), rel=1e-3)
    assert max(r for i, r in enumerate(fit.residuals) if i != 3) < 0.5
    d = diagnose(s, core.solve(s))
    assert [o.where for o in d.outliers] == ["tracks[0].touches[3]"]
    assert d.suggestions[0].kind == "sign" and d.suggestions[0].suggested == (meant,)


def joint_chi2(session: Session, leave_out: int) -> float:
    """chi2 of the pair A-B and B's track fitted together (``m = R (s + t d) + p`` and ``x = P - t d``), track touch
    ``leave_out`` left out, by scipy's least_squares on those equations written out here."""
    pair, track = session.pairs[0], session.tracks[0]
    m = np.array([t.master for t in pair.touches], float)
    sl = np.array([t.slave for t in pair.touches], float)
    tq = np.array([t.track for t in pair.touches], float)
    w_pair = 1.0 / (np.sqrt(2.0) * np.array([session.sigma(t.alignment) for t in pair.touches]))
    keep = [t for i, t in enumerate(track.touches) if i != leave_out]
    x = np.array([t.xyz for t in keep], float)
    tk = np.array([t.track for t in keep], float)
    w_trk = 1.0 / np.array([session.sigma(t.alignment) for t in keep])

    def residuals(v: np.ndarray) -> np.ndarray:
        R, p, d, P = Rotation.from_rotvec(v[:3]).as_matrix(), v[3:6], v[6:9], v[9:12]
        return np.concatenate([(((sl + tq[:, None] * d) @ R.T + p - m) * w_pair[:, None]).ravel(),
                               ((P - tk[:, None] * d - x) * w_trk[:, None]).ravel()])

    d0 = (x[-1] - x[0]) / (tk[0] - tk[-1])
    start = np.concatenate([Rotation.from_matrix(B0_IN_A[:3, :3]).as_rotvec(), B0_IN_A[:3, 3], d0, x[0] + tk[0] * d0])
    sol = least_squares(residuals, start, method="lm", xtol=1e-14, ftol=1e-14, gtol=1e-14)
    return float(np.sum(sol.fun**2))


def test_a_track_fitted_with_its_pair_has_its_own_touches_judged_with_the_pair():
    s = load_session(SAMPLES / "track_positioner.yaml")  # the pair touches record track values: one joint fit
    d = diagnose(s, core.solve(s))
    assert not any(v.where.startswith("tracks[") for v in d.verdicts)  # no calibration of its own
    mine = {t.where: t for t in d.touches if t.where.startswith("tracks[0].")}
    assert sorted(mine) == [f"tracks[0].touches[{i}]" for i in range(5)]
    block = next(b for b in d.deletions if b.where == "pairs[0]")
    assert {t.where for t in block.touches} >= set(mine) and block.finding == "consistent"
    for i in range(5):
        assert mine[f"tracks[0].touches[{i}]"].loo["chi2"] == pytest.approx(joint_chi2(s, i), rel=1e-6)


@pytest.mark.parametrize(("i", "field", "slip"), [(2, 0, "sign"), (3, 1, "digit"), (1, "track", "decimal"), (4, 2, "swap")])
def test_a_slip_in_a_track_touch_fitted_with_its_pair_is_named_as_that_touch_not_blamed_on_the_pair(i, field, slip):
    """Before, the joint fit's chi-square rose and the pair's touches were named ("several bad touches")."""
    s = load_session(SAMPLES / "track_positioner.yaml")
    t = s.tracks[0].touches[i]
    meant = t.track if field == "track" else t.xyz[field]
    typed = next(v for k, v in slips(meant) if k == slip and abs(v - meant) > 5)
    if field == "track":
        t.track = typed
    else:
        t.xyz[field] = typed
    r = core.solve(s)
    d = diagnose(s, r)
    assert [o.where for o in d.outliers] == [f"tracks[0].touches[{i}]"]
    shown = {t.where: t.residual for t in d.touches if t.where.startswith("tracks[0].")}  # as the track table shows them
    assert shown == pytest.approx({f"tracks[0].touches[{j}]": v for j, v in enumerate(r.track("B").residuals)}, abs=1e-9)
    (v,) = [v for v in d.verdicts if v.where == "pairs[0]"]
    assert v.state == "inconsistent" and v.suspects == (f"tracks[0].touches[{i}]",)
    (sug,) = [x for x in d.suggestions if x.where == f"tracks[0].touches[{i}]"]
    restored = [sug, *sug.alternatives]
    assert any(x.field == ("track" if field == "track" else "xyz") and x.suggested == (meant,) for x in restored)
