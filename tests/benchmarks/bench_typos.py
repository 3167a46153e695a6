"""Benchmark: a mistyped number must be found, named and never drag the fit.

    python tests/benchmarks/bench_typos.py [--sessions N] [--clean M] [--layout NAME ...]

Seeded sessions, each with ONE typo in one touch (values rounded to 3
decimals, as a pendant shows them):

* layouts: the paper's positioner protocol (4 touches per axis at 0.1 mm,
  tilt -30/0/30/60, turn 0/80/160/240 deg), and with a fifth touch per axis
  (tilt -30..90 and turn 0..280 deg, evenly spaced); a pair with the paper's 4 points
  and a pair with 6 spread points (0.3 mm on each pendant); a robot's track
  from its own touches (one point at track 0/500/../2000 mm, 0.1 mm; a typo
  in X Y Z or in the typed track value); and the two pairs again with the
  master's readings read from its controller (``source: [master]``: one robot
  connected to BaseCal, the other's pendant typed), so every typo is in the
  slave's readings; and the paper's positioner protocol with the one more
  touch per axis the guided mode offers on it ("positioner 4+4, guided": the
  unnamed-slip warning's further touch, 15 deg tilt and 120 deg turn), and
  the paper's 4 pair points with the one more the hidden-slip warning
  suggests (off their plane: "pair 4 + suggested point");
* typos: ``sign`` (one coordinate's sign), ``swap`` (two adjacent distinct
  digits), ``digit`` (the tens or hundreds digit one off: 10 or 100 mm),
  ``offset`` (the whole point moved 4-8 mm in a random direction).

Per layout and kind: how often the outlier list is exactly the mistyped
touch ("named"), over all typos and over the gross ones (>= 10 touch sigma:
a swap of the last two decimals is 0.009 mm and hides in the noise); how
often a gross one is among several candidates named together ("one of"),
how often another touch is named as an outlier ("wrong"), and how often the
calibration passes its test with the typo in it ("undet": what the other
touches cannot see, such as a slip normal to the plane of 4 pair points that
the rigid fit absorbs);
among the named ones, how often the reported fit is not dragged ("same fit":
it equals the fit of the clean session without that touch to 1 um); how
often the fit without the touch lies within 3 sigma of the clean fit; how
often "did you mean" gives back the value the operator meant ("recov": its
first suggestion; "or alt": among the alternatives offered with it), and
how often it suggests only something else ("false sugg": for offsets, where
no single value explains the touch, every suggestion is false).
Then ``M`` clean sessions per layout: how often any outlier is flagged (the
false-alarm rate; the test is at the 0.999 chi-square quantile per fit; a
reading's source does not enter it, so the "master read" layouts are left out).
"""
from __future__ import annotations

import argparse
import copy
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

import core  # noqa: E402
from core.analysis.diagnostics import diagnose  # noqa: E402
from core.analysis.slips import typed_text  # noqa: E402
from core.calibration.pairs import point_sigma  # noqa: E402
from core.model.provenance import read_fields  # noqa: E402
from core.model.session import Session, Track  # noqa: E402
from core.solve import follow_diagnostics  # noqa: E402
from tests.support.synthetic import TILT_ANGLES, TURN_ANGLES, paper_pair_points, spread_points  # noqa: E402
from tests.support.synthetic_extra import as_typed, dual_session, positioner_session  # noqa: E402
from tests.support.synthetic_linear import track_touches  # noqa: E402

KINDS = ("sign", "swap", "digit", "offset")
#: A typo is "gross" when it moves the reading by at least this many touch sigma (1 mm at 0.1 mm, 3 mm at 0.3 mm).
GROSS = 10.0
LAYOUTS = ("positioner 4+4", "pair 4 points", "pair 6 points", "track 5 touches", "positioner 5+5",
           "pair 4, master read", "pair 6, master read", "positioner 4+4, guided", "pair 4 + suggested point")
#: The layouts whose master readings come from the controller (no typo there, and none is suggested there).
MASTER_READ = ("pair 4, master read", "pair 6, master read")
#: The fifth touch per axis of "positioner 5+5": tilt -30..90, turn 0..280 deg (4 touches leave a slip along the axis
#: at one touch looking like one at another: any 3 of 4 points on a circle lie in a plane).
FIVE_TILT, FIVE_TURN = (-30.0, 0.0, 30.0, 60.0, 90.0), (0.0, 70.0, 140.0, 210.0, 280.0)


def guided_angles() -> tuple[tuple[float, ...], tuple[float, ...]]:
    """The paper's tilt and turn values and, per axis, the further touch the guided mode offers on them (the
    unnamed-slip warning's ``further_touch``, found on the noise-free paper geometry: 15 and 120 deg)."""
    s = positioner_session(np.random.default_rng(0), 1e-9)
    s.touch_sigma = {"laser": 0.1, "visual": 0.1}
    d = diagnose(s, core.solve(s), loo="none")
    extra = {w.where: w.further_touch for w in d.warnings if w.code == "unnamed_slip" and w.further_touch is not None}
    return (tuple(sorted(TILT_ANGLES + (extra["positioners[0].axes[0]"],))),
            tuple(sorted(TURN_ANGLES + (extra["positioners[0].axes[1]"],))))


def suggested_points() -> np.ndarray:
    """The paper's 4 pair points and the one more the hidden-slip warning suggests on them (off their plane), in
    the master's base, found on the noise-free paper geometry."""
    s = dual_session(np.random.default_rng(0), 1e-9)
    s.touch_sigma = {"laser": 0.3, "visual": 0.3}
    d = diagnose(s, core.solve(s), loo="none")
    (point,) = [w.further_point for w in d.warnings if w.code == "hidden_slip"]
    return np.vstack([paper_pair_points(), point])


def make_clean(layout: str, rng: np.random.Generator):
    if layout == "positioner 4+4":
        s = positioner_session(rng, 0.1)
    elif layout == "positioner 5+5":
        s = positioner_session(rng, 0.1, FIVE_TILT, FIVE_TURN)
    elif layout == "positioner 4+4, guided":
        s = positioner_session(rng, 0.1, *GUIDED)
    elif layout == "pair 4 + suggested point":
        s = dual_session(rng, 0.3, SUGGESTED_POINTS)
    elif layout in ("pair 4 points", "pair 4, master read"):
        s = dual_session(rng, 0.3)
    elif layout in ("pair 6 points", "pair 6, master read"):
        s = dual_session(rng, 0.3, spread_points(6, rng))
    else:
        s = Session(robots=["A", "B"], touch_sigma={"laser": 0.1, "visual": 0.3}, tracks=[Track("B", track_touches(rng, 0.1))])
    as_typed(s)
    for q in s.pairs:
        for t in q.touches:
            t.source = ("master",) if layout in MASTER_READ else None
    return s


#: "positioner 4+4, guided": the paper's touches and the one more per axis the guided mode offers on them.
GUIDED = guided_angles()
#: "pair 4 + suggested point": the paper's 4 pair points and the one more the hidden-slip warning suggests.
SUGGESTED_POINTS = suggested_points()


def touch_slots(s) -> list[tuple[str, object, str]]:
    """(session path, touch, field) of every touch."""
    out = []
    for p_i, p in enumerate(s.positioners):
        for k, a in enumerate(p.axes):
            out += [(f"positioners[{p_i}].axes[{k}].touches[{i}]", (p_i, k, i), "xyz") for i in range(len(a.touches))]
    for q_i, q in enumerate(s.pairs):
        out += [(f"pairs[{q_i}].touches[{i}]", (q_i, i), f) for i, t in enumerate(q.touches) for f in ("master", "slave")
                if f not in read_fields(t)]  # a value read from the controller is not mistyped
    for k, track in enumerate(s.tracks):
        out += [(f"tracks[{k}].touches[{i}]", ("track", k, i), f) for i in range(len(track.touches)) for f in ("xyz", "track")]
    return out


def get_touch(s, key):
    if key[0] == "track":
        return s.tracks[key[1]].touches[key[2]]
    return s.positioners[key[0]].axes[key[1]].touches[key[2]] if len(key) == 3 else s.pairs[key[0]].touches[key[1]]


def values(t, field: str) -> list[float]:
    """The typed numbers of a touch's field (a track value is one)."""
    v = getattr(t, field)
    return [v] if field == "track" else list(v)


def set_values(t, field: str, vals: list[float]) -> None:
    setattr(t, field, vals[0] if field == "track" else vals)


def mistype(v: float, kind: str, rng: np.random.Generator) -> float | None:
    """The value typed instead of ``v`` by one slip of ``kind`` (None: this value has no such slip)."""
    text = typed_text(v)
    body = text.lstrip("-")
    sign = "-" if text.startswith("-") else ""
    if kind == "sign":
        return -v if v != 0 else None
    digits = [i for i, ch in enumerate(body) if ch.isdigit()]
    if kind == "swap":
        pairs = [(a, b) for a, b in zip(digits, digits[1:]) if body[a] != body[b]]
        if not pairs:
            return None
        a, b = pairs[rng.integers(len(pairs))]
        chars = list(body)
        chars[a], chars[b] = chars[b], chars[a]
        return float(sign + "".join(chars))
    if kind == "digit":
        point = body.index(".") if "." in body else len(body)
        places = [point - 2, point - 1 - 2] if point >= 3 else [point - 2] if point >= 2 else []  # tens, hundreds
        places = [i for i in places if i >= 0]
        if not places:
            return None
        i = places[rng.integers(len(places))]
        d = int(body[i])
        new = d + 1 if d < 9 and (d == 0 or rng.random() < 0.5) else d - 1
        if i == 0 and new == 0:
            new = d + 1 if d < 9 else d - 1
        return float(sign + body[:i] + str(new) + body[i + 1:])
    raise ValueError(kind)


def place_typo(clean, kind: str, rng: np.random.Generator, slots: list | None = None):
    """``clean`` with one slip of ``kind`` in one value of a touch drawn from ``slots`` (default: every typed one):
    (the session with it, its session path, touch key, field, the values typed)."""
    slots = touch_slots(clean) if slots is None else slots
    for _ in range(50):
        where, key, field = slots[rng.integers(len(slots))]
        bad = copy.deepcopy(clean)
        t = get_touch(bad, key)
        vals = values(t, field)
        if kind == "offset" and field == "track":
            continue  # an offset moves a point, not a track value
        if kind == "offset":
            u = rng.normal(size=3)
            vals = [round(float(v), 3) for v in np.asarray(vals) + rng.uniform(4, 8) * u / np.linalg.norm(u)]
            comp = None
        else:
            comp = int(rng.integers(len(vals)))
            typed = mistype(vals[comp], kind, rng)
            if typed is None or abs(typed - vals[comp]) < 1e-9:
                continue
            vals[comp] = typed
        set_values(t, field, vals)
        return bad, where, key, field, vals
    raise RuntimeError("no typo could be placed")


def one_session(layout: str, kind: str, rng: np.random.Generator) -> dict:
    clean = make_clean(layout, rng)
    bad, where, key, field, vals = place_typo(clean, kind, rng)
    original = values(get_touch(clean, key), field)
    size = float(np.linalg.norm(np.asarray(vals) - np.asarray(original)))
    sigma = clean.sigma(get_touch(clean, key).alignment)
    r = core.solve(bad)
    r, d = follow_diagnostics(bad, r, diagnose(bad, r, loo="linear"))  # as basecal solve and the GUI do
    named = [o.where for o in d.outliers] == [where]
    one_of = not named and any(t.where == where and t.candidate for t in d.touches)
    wrong = any(o.where != where for o in d.outliers)
    undetected = all(b.finding == "consistent" for b in d.deletions)
    # the fit of the clean session without that touch, and the clean fit
    without = copy.deepcopy(clean)
    get_touch(without, key).enabled = False
    r_wo, r_clean = core.solve(without), core.solve(clean)
    dragged, within = _compare(r, r_wo, r_clean)
    sug = [x for x in d.suggestions if x.where == where]

    def restores(x) -> bool:
        return x.field == field and all(abs(original[i] - v) < 1e-9 for i, v in zip(x.indices, x.suggested))

    recovered = bool(sug) and restores(sug[0])
    recovered_any = bool(sug) and any(restores(x) for x in (sug[0],) + sug[0].alternatives)
    return {"named": named, "one_of": one_of, "wrong": wrong, "undetected": undetected, "not_dragged": named and not dragged, "within": within, "recovered": recovered,
            "recovered_any": recovered_any, "suggested": bool(sug), "inconsistent": d.verdict.state == "inconsistent", "gross": size >= GROSS * sigma}


def _compare(r, r_wo, r_clean) -> tuple[bool, bool]:
    """(reported fit differs from the fit without the touch by > 1 um / 1e-6 rad, fit without it within 3 sigma of the clean fit)."""
    if r.tracks and not r.positioners and not r.pairs:
        f, g, c = (x.track("B") for x in (r, r_wo, r_clean))
        span = 2000.0  # the base at the track's far end, as the diagnostics report a track's change
        dragged = np.linalg.norm(f.travel - g.travel) * span > 1e-3 or np.linalg.norm(f.point - g.point) > 1e-3
        return dragged, bool(np.linalg.norm(g.travel - c.travel) <= 3 * np.sqrt(np.trace(g.covariance)))
    if r.positioners:
        f, g, c = r.positioners[0][1], r_wo.positioners[0][1], r_clean.positioners[0][1]
        dragged = any(np.linalg.norm(a.origin - b.origin) > 1e-3 or np.linalg.norm(a.direction - b.direction) > 1e-6 for a, b in zip(f.axes, g.axes))
        within = all(_across(b, cc) <= 3 * b.sigma["origin_across"] for b, cc in zip(g.axes, c.axes))
        return dragged, within
    f, g, c = r.pairs[0], r_wo.pairs[0], r_clean.pairs[0]
    D = f.transform @ np.linalg.inv(g.transform)
    dragged = np.linalg.norm(D[:3, 3] + D[:3, :3] @ g.centroid - g.centroid) > 1e-3
    E = g.transform @ np.linalg.inv(c.transform)
    moved = np.linalg.norm(E[:3, :3] @ c.centroid + E[:3, 3] - c.centroid)
    # the sigma where the shift is measured: g.sigma["translation"] is at g's own centroid, and 3 of the paper's
    # 4 points leave a rotation sigma of about 0.7 deg, which doubles the sigma at the 4 points' centroid
    return dragged, bool(moved <= 3 * point_sigma(g.covariance, c.centroid))


def _across(a, b) -> float:
    d = a.origin - b.origin
    return float(np.linalg.norm(d - (d @ b.direction) * b.direction))


def clean_alarms(layout: str, n: int, rng: np.random.Generator) -> tuple[int, int]:
    flagged = inconsistent = 0
    for _ in range(n):
        s = make_clean(layout, rng)
        d = diagnose(s, core.solve(s), loo="linear")
        flagged += bool(d.outliers)
        inconsistent += d.verdict.state == "inconsistent"
    return flagged, inconsistent


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sessions", type=int, default=100, help="sessions per layout and typo kind (default 100)")
    ap.add_argument("--clean", type=int, default=1000, help="clean sessions per layout for the false-alarm rate (default 1000)")
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--layout", action="append", choices=LAYOUTS, help="only this layout (repeat for more; default all)")
    args = ap.parse_args(argv)
    chosen = args.layout or LAYOUTS
    t0 = time.perf_counter()
    print("all: every seeded typo; gross: those moving the reading by >= 10 touch sigma (the rest hide in the noise)")
    print(f"{'layout':<22} {'typo':<7} {'n':>4} {'named':>6} {'gross':>6} {'named':>6} {'one of':>6} {'wrong':>6} {'undet':>6} "
          f"{'same fit':>8} {'<=3sig':>6} {'recov':>6} {'recov':>6} {'false':>6}")
    print(f"{'':<22} {'':<7} {'':>4} {'all':>6} {'n':>6} {'gross':>6} {'gross':>6} {'gross':>6} {'gross':>6} {'named':>8} {'gross':>6} "
          f"{'gross':>6} {'or alt':>6} {'sugg':>6}")
    for li, layout in enumerate(LAYOUTS):
        if layout not in chosen:
            continue
        for ki, kind in enumerate(KINDS):
            rng = np.random.default_rng([args.seed, li, ki])
            rows = [one_session(layout, kind, rng) for _ in range(args.sessions)]
            n = len(rows)

            gross = [r for r in rows if r["gross"]]
            named = [r for r in gross if r["named"]]

            def pct(rs: list[dict], key: str) -> str:
                return f"{100 * sum(r[key] for r in rs) / len(rs):.1f}%" if rs else "-"

            rec = pct(gross, "recovered") if kind != "offset" else "-"
            rec_any = pct(gross, "recovered_any") if kind != "offset" else "-"
            false = f"{100 * sum(r['suggested'] and not r['recovered_any'] for r in rows) / n:.1f}%"
            print(f"{layout:<22} {kind:<7} {n:>4} {pct(rows, 'named'):>6} {len(gross):>6} {pct(gross, 'named'):>6} {pct(gross, 'one_of'):>6} "
                  f"{pct(gross, 'wrong'):>6} {pct(gross, 'undetected'):>6} {pct(named, 'not_dragged'):>8} {pct(gross, 'within'):>6} {rec:>6} {rec_any:>6} {false:>6}")
    print(f"\nclean sessions ({args.clean} per layout): outlier flags / inconsistent verdicts (expected about 0.1% each)")
    for li, layout in enumerate(x for x in LAYOUTS if x not in MASTER_READ):
        if layout not in chosen:
            continue
        f, i = clean_alarms(layout, args.clean, np.random.default_rng([args.seed, 99, li]))
        print(f"  {layout:<22} {f:>4} flagged ({100 * f / args.clean:.2f}%), {i:>4} inconsistent ({100 * i / args.clean:.2f}%)")
    print(f"\n{time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
