"""Benchmark of the cell network (issue 7): chaining vs direct pair vs joint fit, loop tests, speed.

    python tests/benchmarks/bench_network.py [--seeds N]

1. Seeded three-robot cells (A-B, B-C, C-A measured, 4 touches per pair on a
   tetrahedron 140 mm from its centre along each axis, 0.3 mm on each pendant):
   error of B's base in A's, at working points 1 m from the A-B touches (RMS
   over 50 directions), for chaining A-C-B (paper eq. 14), the direct pair
   A-B, and the joint fit; with the 1-sigma predicted by each covariance.
2. Loop test in clean cells: mean chi-square (6 expected) and false alarms.
3. Four robots, all six pairs, one pair's slave readings shifted rigidly by
   5 mm (random direction): how often the cycles through it are flagged and
   the pair is named.
4. Median solve time of the sample cells.

Exit code 1 when the joint fit does not beat both chaining and the direct pair.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

import core  # noqa: E402
from core.calibration.cell import compose_with_cov, invert_with_cov  # noqa: E402
from core.calibration.pairs import point_sigma  # noqa: E402
from core.geometry.transforms import apply, invert  # noqa: E402
from core.io.session_file import load_session  # noqa: E402
from tests.support.synthetic_cells import SIX_PAIRS, cell3_loop, cell4_six_pairs, triangle_cell  # noqa: E402

SPREAD = 140.0
DISTANCE = 1000.0


def accuracy(seeds: int) -> tuple[dict[str, float], dict[str, float]]:
    rng = np.random.default_rng(0)
    dirs = rng.normal(size=(50, 3))
    dirs /= np.linalg.norm(dirs, axis=1)[:, None]
    err: dict[str, list[float]] = {"chained A-C-B": [], "direct A-B": [], "joint fit": []}
    pred: dict[str, list[float]] = {k: [] for k in err}
    for seed in range(seeds):
        s, truth = triangle_cell(seed, spread=SPREAD)
        r = core.solve(s)
        ab, bc, ca = r.pair("A", "B"), r.pair("B", "C"), r.pair("C", "A")
        # chaining as the paper does (eq. 14): B in A = (A in C)^-1 (C in B)^-1
        T_c, C_c = invert_with_cov(ca.transform, ca.covariance)
        T_cb, C_cb = invert_with_cov(bc.transform, bc.covariance)
        T_chain, C_chain = compose_with_cov(T_c, C_c, T_cb, C_cb)
        est = {"chained A-C-B": (T_chain, C_chain), "direct A-B": (ab.transform, ab.covariance),
               "joint fit": (r.frames["B"], r.frames_cov["B"])}
        centre = np.array([t.master for t in s.pairs[0].touches]).mean(axis=0)
        w = centre + DISTANCE * dirs
        true = truth.bases["B"]
        for k, (T, C) in est.items():
            d = apply(T @ invert(true), w) - w
            err[k].append(float(np.mean(np.sum(d**2, axis=1))))
            pred[k].append(float(np.mean([point_sigma(C, x) ** 2 for x in w])))
    return ({k: float(np.sqrt(np.mean(v))) for k, v in err.items()},
            {k: float(np.sqrt(np.mean(v))) for k, v in pred.items()})


def clean_loops(seeds: int) -> list[tuple[str, int, float, int]]:
    rows = []
    for label, make in (("3 robots + positioner (2 loops)", cell3_loop), ("4 robots, 6 pairs (3 loops)", cell4_six_pairs)):
        chi2, alarms, n = [], 0, 0
        for seed in range(seeds):
            r = core.solve(make(seed)[0])
            for lp in r.loops:
                chi2.append(lp.chi2)
                alarms += not lp.consistent
                n += 1
        rows.append((label, n, float(np.mean(chi2)), alarms))
    return rows


def blunders(seeds: int) -> dict[str, int]:
    rng = np.random.default_rng(7)
    out = {"cases": 0, "flags_exact": 0, "any_flag": 0, "named_right": 0, "named_wrong": 0, "not_named": 0}
    for m, sl in SIX_PAIRS:
        for seed in range(1000, 1000 + seeds):
            d = rng.normal(size=3)
            d *= 5.0 / np.linalg.norm(d)
            r = core.solve(cell4_six_pairs(seed, shift={(m, sl): d})[0])
            loops = r.loops
            flagged = [lp.cycle for lp in loops if not lp.consistent]
            through = [lp.cycle for lp in loops if any(loops.links[i].label == f"{m}-{sl}" for i in lp.links)]
            named = [lk.label for lk in loops.suspects]
            out["cases"] += 1
            out["flags_exact"] += flagged == through
            out["any_flag"] += bool(flagged)
            if not named:
                out["not_named"] += 1
            elif named == [f"{m}-{sl}"]:
                out["named_right"] += 1
            else:
                out["named_wrong"] += 1
    return out


def timing() -> list[tuple[str, float, float | None]]:
    rows = []
    for name in ("cell3_loop.yaml", "cell4_six_pairs.yaml", "cell3_positioner.yaml"):
        s = load_session(ROOT / "sample_sessions" / name)
        core.solve(s)
        ts, net = [], None
        for _ in range(21):
            t = time.perf_counter()
            r = core.solve(s)
            ts.append(time.perf_counter() - t)
            net = r.network
        rows.append((name, 1000 * float(np.median(ts)), None if net is None else 1000 * net.seconds))
    return rows


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=500)
    args = ap.parse_args()
    t0 = time.perf_counter()
    err, pred = accuracy(args.seeds)
    print(f"1. B's base in A's, error at {DISTANCE / 1000:g} m from the A-B touches (RMS over seeds and 50 directions)")
    print(f"   {args.seeds} seeded cells, 4 touches per pair (tetrahedron, {SPREAD:g} mm), 0.3 mm per pendant reading")
    print(f"   {'method':16s} {'error mm':>9s} {'predicted 1-sigma mm':>21s}")
    for k in err:
        print(f"   {k:16s} {err[k]:9.3f} {pred[k]:21.3f}")
    ok = err["joint fit"] < err["direct A-B"] and err["joint fit"] < err["chained A-C-B"]
    print(f"   joint fit beats both: {'yes' if ok else 'NO'}")
    n = max(args.seeds // 5, 20)
    print(f"\n2. Loop test in clean cells ({n} seeds each, alarm at chi2 > 0.999 quantile, 6 dof)")
    print(f"   {'cell':34s} {'loops':>6s} {'mean chi2':>10s} {'false alarms':>13s}")
    for label, count, mean, alarms in clean_loops(n):
        print(f"   {label:34s} {count:6d} {mean:10.2f} {alarms:13d}")
    b = blunders(max(args.seeds // 25, 10))
    c = b["cases"]
    print(f"\n3. Four robots, six pairs, one pair's slave readings shifted rigidly by 5 mm (random direction), {c} cases")
    print(f"   some loop flagged: {b['any_flag']}/{c}; exactly the cycles through that pair: {b['flags_exact']}/{c}")
    print(f"   suspect named right: {b['named_right']}/{c}; named wrong: {b['named_wrong']}/{c}; not named (cannot tell): {b['not_named']}/{c}")
    print("\n4. Solve time (whole solve: positioners, pairs, joint fit, loops; median of 21)")
    for name, ms, net_ms in timing():
        extra = f" (joint fit {net_ms:.1f} ms)" if net_ms is not None else " (tree)"
        print(f"   {name:24s} {ms:7.1f} ms{extra}")
    print(f"\n(benchmark ran {time.perf_counter() - t0:.1f} s)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
