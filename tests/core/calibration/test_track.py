"""Robots on tracks (core/calibration/track.py) against seeded synthetic tracks (tests/support/synthetic_linear.py)."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import core
from core.cli.main import run as cli_main
from core.export.report_html import build_report
from core.geometry.transforms import skew
from core.io.session_file import dumps_session, load_session, loads_session, save_session
from core.model.session import Session, Track
from core.present.text import summary
from tests.support.synthetic_linear import (
    B0_IN_A,
    C0_IN_A,
    TRACK_IN_A,
    b_in_a,
    stack_session,
    stage_truth,
    track_pair_touches,
    track_positioner_session,
    track_touches,
    two_on_one_track,
)

SAMPLES = Path(__file__).resolve().parents[3] / "sample_sessions"


def _session(sigma: float = 0.0, with_track: bool = True, seed: int = 0) -> Session:
    rng = np.random.default_rng(seed)
    s = Session(robots=["A", "B"], touch_sigma={"laser": 0.1, "visual": 0.3})
    if with_track:
        s.tracks = [Track("B", track_touches(rng, sigma))]
    s.pairs = [track_pair_touches(rng, sigma)]
    return s


@pytest.mark.parametrize("with_track", [True, False])
def test_exact_track_gives_base_at_zero_and_travel(with_track):
    res = core.solve(_session(0.0, with_track))
    assert res.ok, res.errors
    assert np.allclose(res.frames["B"], B0_IN_A, atol=1e-6)
    t = res.track("B")
    assert np.allclose(t.travel_in(res.frames["B"]), TRACK_IN_A, atol=1e-9)
    assert t.scale == pytest.approx(np.linalg.norm(TRACK_IN_A), abs=1e-9)
    assert np.allclose(res.frame_at("B", 1234.5), b_in_a(1234.5), atol=1e-6)
    assert all(v > 0 for v in t.sigma.values())


def test_track_touches_alone_give_the_travel_in_the_robots_base():
    s = _session(0.0)
    s.pairs = []
    res = core.solve(s)
    assert res.ok
    assert np.allclose(res.track("B").travel, B0_IN_A[:3, :3].T @ TRACK_IN_A, atol=1e-9)
    assert res.track("B").source == "track touches"


def test_results_document_and_summary_report_the_track():
    res = core.solve(track_positioner_session())
    doc = res.to_dict()["tracks"][0]
    assert doc["robot"] == "B" and doc["scale"] == pytest.approx(1.0005, abs=5e-4)
    assert np.allclose(doc["direction_in_world"], TRACK_IN_A / np.linalg.norm(TRACK_IN_A), atol=1e-3)
    assert "line position is not observable" in doc["note"]
    text = summary(res)
    assert "Track of B" in text and "scale" in text


def test_tracks_round_trip_through_the_file():
    s = track_positioner_session()
    text = dumps_session(s)
    assert "tracks:" in text and "track: 1000" in text
    back = loads_session(text)
    assert back.tracks[0].robot == "B" and len(back.tracks[0].touches) == 5
    assert [t.track for t in back.pairs[0].touches] == [t.track for t in s.pairs[0].touches]
    assert dumps_session(back) == text


def test_too_few_track_touches_is_an_error():
    s = _session(0.0)
    s.pairs = []
    s.tracks[0].touches = s.tracks[0].touches[:2]
    res = core.solve(s)
    assert [e.message for e in res.errors] == ["track of robot 'B' needs at least 3 enabled touches, got 2"]


def test_track_that_does_not_move_is_an_error():
    s = _session(0.0)
    s.pairs = []
    for t in s.tracks[0].touches:
        t.track = 500.0
    res = core.solve(s)
    assert res.errors[0].message == ("all touches of the track of robot 'B' are at one track value (500 mm): "
                                     "the track must move between touches")


def test_undetermined_track_in_a_pair_is_an_error():
    s = _session(0.0, with_track=False)
    for t in s.pairs[0].touches:
        t.track = 0.0
    res = core.solve(s)
    assert "the slave's track is not determined" in res.errors[0].message


def test_master_on_a_track_is_a_session_error():
    s = track_positioner_session()
    text = dumps_session(s).replace("robot: B", "robot: A")
    with pytest.raises(core.SessionError, match=r"pairs\[0\]\.master: robot 'A' rides a track: make it the slave"):
        loads_session(text)


def test_unknown_track_robot_is_a_session_error():
    text = dumps_session(track_positioner_session()).replace("robot: B", "robot: Z")
    with pytest.raises(core.SessionError, match=r"tracks\[0\]\.robot: unknown robot 'Z'"):
        loads_session(text)


def test_cli_where_moves_a_robot_on_its_track(tmp_path, capsys):
    path = tmp_path / "t.yaml"
    save_session(track_positioner_session(), path)
    res = core.solve(load_session(path))
    args = ["where", str(path), "--positioner", "HBS150", "--joints", "10", "20", "--point", "0", "0", "0", "--json"]
    assert cli_main(args + ["--track", "B", "1500"]) == 0
    doc = json.loads(capsys.readouterr().out)
    pw = np.array(doc["point"]["world_point"])
    expected = np.linalg.inv(res.frame_at("B", 1500.0)) @ np.append(pw, 1.0)
    assert np.allclose(doc["point"]["bases"]["B"], expected[:3], atol=1e-9)
    # B's base there, with the 1-sigma of its origin including the travel (hand-composed from the track fit)
    b0, fit = res.frames["B"], res.track("B")
    assert np.allclose(doc["tracks"]["B"]["origin"], b0[:3, 3] + 1500.0 * b0[:3, :3] @ fit.travel, atol=1e-9)
    G = np.hstack([-skew(doc["tracks"]["B"]["origin"]), np.eye(3)])
    assert doc["tracks"]["B"]["sigma"] == pytest.approx(np.sqrt(np.trace(G @ res.frame_cov_at("B", 1500.0) @ G.T)))
    assert doc["tracks"]["B"]["sigma"] > np.sqrt(np.trace(G @ res.frames_cov["B"] @ G.T))  # the travel adds to it
    assert cli_main(args[:-1] + ["--track", "B", "1500"]) == 0
    assert "B at 1500:" in capsys.readouterr().out
    assert cli_main(args + ["--track", "A", "10"]) == 2
    assert "robot 'A' is not on a solved track: it has no track value" in capsys.readouterr().err


def test_cli_fk_takes_linear_joint_values_in_the_length_unit(tmp_path, capsys):
    truth = stage_truth()
    path = tmp_path / "stage.yaml"
    save_session(stack_session(truth, np.random.default_rng(0), 0.0), path)
    assert cli_main(["fk", str(path), "--positioner", "STAGE", "--joints", "120", "35", "-40", "60", "--json"]) == 0
    T = np.array(json.loads(capsys.readouterr().out)["tcp"])
    fit = core.solve(load_session(path)).positioner("STAGE")
    home = np.linalg.inv(fit.tcp) @ np.append(truth.features["F4"][1], 1.0)  # F4 in the TCP frame
    assert np.allclose((T @ home)[:3], truth.locate("F4", [120.0, 35.0, -40.0, 60.0]), atol=1e-6)
    assert cli_main(["fk", str(path), "--positioner", "STAGE", "--joints", "120", "35", "-40", "60"]) == 0
    assert "at joints 120 mm 35 deg -40 mm 60 mm" in capsys.readouterr().out


def test_two_robots_on_one_track_and_a_positioner_close_their_loop_exactly():
    s = two_on_one_track(sigma=0.0, sigma_positioner=0.0)
    r = core.solve(s)
    assert r.ok and not r.warnings
    assert np.allclose(r.frames["B"], B0_IN_A, atol=1e-8) and np.allclose(r.frames["C"], C0_IN_A, atol=1e-8)
    (lp,) = r.loops
    assert set(lp.cycle) == {"A", "B", "C", "HBS150"} and lp.consistent and lp.displacement < 1e-8
    assert r.network.chi2 < 1e-12
    for robot in "BC":
        assert np.allclose(r.track(robot).travel_in(r.frames[robot]), TRACK_IN_A, atol=1e-9)


def test_two_robots_on_one_track_noisy_loop_is_consistent_and_frames_within_4_sigma():
    r = core.solve(two_on_one_track())
    assert r.ok
    assert all(lp.consistent for lp in r.loops) and r.network.p_value > 0.01
    for robot, T in (("B", B0_IN_A), ("C", C0_IN_A)):
        err = np.linalg.norm(r.frames[robot][:3, 3] - T[:3, 3])
        assert err < 4 * np.sqrt(np.trace(r.frames_cov[robot][3:, 3:]))


def test_track_values_left_out_break_the_loop():
    s = two_on_one_track()
    for t in s.pairs[0].touches:
        t.track = None
    r = core.solve(s)
    assert not all(lp.consistent for lp in r.loops)


def test_report_has_the_track_and_linear_axis_numbers():
    res = core.solve(track_positioner_session())
    html = build_report(res.session, res).standalone_html()
    assert "Tracks (the robot" in html and "1.000564" in html
    s = stack_session(stage_truth(), np.random.default_rng(0), 0.02)
    r2 = core.solve(s)
    assert "scale (mm/mm, linear axes)" in build_report(s, r2).standalone_html()


def _disabled(s: Session, where: str) -> Session:
    import copy

    out = copy.deepcopy(s)
    kind, i = where.split(".")[0], int(where.rsplit("[", 1)[1].rstrip("]"))
    (out.pairs[0] if kind.startswith("pairs") else out.tracks[0]).touches[i].enabled = False
    return out


@pytest.mark.parametrize(("where", "field", "typed"), [("pairs[0].touches[1]", "track", 100.0),
                                                        ("pairs[0].touches[3]", "master.0", -1423.01),
                                                        ("tracks[0].touches[2]", "xyz.0", -893.9),
                                                        ("tracks[0].touches[1]", "track", 50.0)])
def test_one_mistyped_touch_does_not_drag_a_tracked_pair(where, field, typed):
    """The reported base and travel are those of the fit without the mistyped touch, which keeps its full residual
    (before, a 1.8 m sign slip in a track touch's X moved every other track touch 357 mm off the fitted line)."""
    s = load_session(SAMPLES / "track_positioner.yaml")
    kind, i = where.split(".")[0], int(where.rsplit("[", 1)[1].rstrip("]"))
    t = (s.pairs[0] if kind.startswith("pairs") else s.tracks[0]).touches[i]
    if field == "track":
        meant, t.track = t.track, typed
    else:
        attr, c = field.split(".")
        meant = getattr(t, attr)[int(c)]
        getattr(t, attr)[int(c)] = typed
    bad, without = core.solve(s), core.solve(_disabled(s, where))
    assert bad.ok and without.ok
    fit, ref = bad.pairs[0], without.pairs[0]
    assert fit.transform == pytest.approx(ref.transform, abs=1e-9)
    assert bad.track("B").travel == pytest.approx(without.track("B").travel, abs=1e-12)
    assert fit.covariance == pytest.approx(ref.covariance, rel=1e-9, abs=1e-15)
    residual = (fit.residuals if kind.startswith("pairs") else bad.track("B").residuals)[i]
    others = [r for j, r in enumerate(fit.residuals) if r is not None and not (kind.startswith("pairs") and j == i)]
    assert max(others) < 2.0 and residual == pytest.approx(abs(meant - typed), rel=0.01)  # a track mm moves B 1.0005 mm
    assert fit.chi2 > ref.chi2 + 1000  # the chi-square counts the mistyped touch: the verdict stays inconsistent


def test_a_consistent_tracked_pair_is_the_plain_least_squares_fit():
    from core.calibration.track import calibrate_track_pair

    s = load_session(SAMPLES / "track_positioner.yaml")
    robust, _, _, _ = calibrate_track_pair(s.pairs[0], s, "pairs[0]", 0)
    plain, _, _, _ = calibrate_track_pair(s.pairs[0], s, "pairs[0]", 0, robust=False)
    assert np.array_equal(robust.transform, plain.transform) and robust.chi2 == plain.chi2


@pytest.mark.parametrize("where", ["pairs[0].touches[2]", "tracks[0].touches[2]"])
def test_one_mistyped_touch_of_a_tracked_pair_does_not_drag_the_cell(where):
    """Two robots on one track in a loop with a positioner: a sign slip in a pair touch or a track touch of A-B
    leaves every frame and its covariance those of the cell without that touch (the joint fit takes the touches
    the pair's robust fit kept, and the travel's gain from the same rows)."""
    bad_s = two_on_one_track()
    touch = (bad_s.pairs[0] if where.startswith("pairs") else bad_s.tracks[0]).touches[2]
    if where.startswith("pairs"):
        touch.master = [touch.master[0], -touch.master[1], touch.master[2]]
    else:
        touch.xyz = [-touch.xyz[0], touch.xyz[1], touch.xyz[2]]
    bad, ref = core.solve(bad_s), core.solve(_disabled(bad_s, where))
    assert bad.network is not None and bad.pairs[0].left_out == (where,)
    for name, T in ref.frames.items():
        assert bad.frames[name] == pytest.approx(T, abs=1e-9), name
        assert bad.network.frame_cov(name) == pytest.approx(ref.network.frame_cov(name), rel=1e-9, abs=1e-15), name
