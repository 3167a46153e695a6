"""Benchmark: when a typo in the paper's protocol is found but not named, does the touch the verdict asks for name it?

    python tests/benchmarks/bench_hint.py [--sessions N] [--seed S]

With the paper's 4 touches per axis (or 4 pair points in one plane), a slip
along the axis (normal to the plane) leaves any 3 of them consistent: the
verdict names them together ("B1 or B2 or B3 or B4: touch one of them
again").  It then says what would tell which: one more touch of that axis at
the unnamed-slip warning's joint value, or one more point near the pair's
hidden-slip point ("...; one more touch of axis 'tilt' at 15 deg would tell
which").

Seeded as in ``bench_typos.py`` ("positioner 4+4, guided" and "pair 4 +
suggested point": the paper's touches plus the one the guided mode offers on
the noise-free geometry), with one typo among the paper's touches.  The
session without the extra touch is diagnosed (the paper's protocol, with
``follow_diagnostics`` as ``basecal solve`` and the GUI do); when its
verdict names several suspects, the extra touch, read without a typo, is
added, as the operator would once told, and the session diagnosed again.

Per layout and typo kind: the typos; how many left several suspects
("ambiguous"); how many of those verdicts say what would tell which
("hint"); how far the hint is from the extra touch made (the joint value's
difference in deg; the point's distance in mm: the hint is found on the
fit with the typo in it); and how often the verdict then names exactly the
mistyped touch ("named after").  Then, over the gross typos (>= 10 touch
sigma, as ``bench_typos.py`` counts them): how often the paper's protocol
names exactly the mistyped touch ("as typed", ``bench_typos.py``'s "named"
on other seeded sessions), and how often it does once the touch the verdict
asks for is added ("asked"); and the same for "did you mean" giving back the
value meant with its first suggestion ("recov", not for offsets).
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
from core.model.paths import SessionPath  # noqa: E402
from core.solve import follow_diagnostics  # noqa: E402
from tests.benchmarks.bench_typos import (  # noqa: E402
    GROSS,
    GUIDED,
    KINDS,
    SUGGESTED_POINTS,
    get_touch,
    make_clean,
    place_typo,
    touch_slots,
    values,
)
from tests.support.synthetic import TILT_ANGLES, TURN_ANGLES  # noqa: E402

LAYOUTS = ("positioner 4+4, guided", "pair 4 + suggested point")


def extra_touches(layout: str) -> list[tuple[int, ...]]:
    """The touch keys (as :func:`bench_typos.touch_slots` gives them) of the touches beyond the paper's protocol."""
    if layout == "pair 4 + suggested point":
        return [(0, len(SUGGESTED_POINTS) - 1)]
    return [(0, k, angles.index(next(a for a in angles if a not in paper)))
            for k, (angles, paper) in enumerate(zip(GUIDED, (TILT_ANGLES, TURN_ANGLES)))]


def without(s, keys: list[tuple[int, ...]]):
    """``s`` without the touches ``keys`` (deleted, not disabled: the paper's protocol as typed)."""
    out = copy.deepcopy(s)
    for key in sorted(keys, reverse=True):
        touches = out.pairs[key[0]].touches if len(key) == 2 else out.positioners[key[0]].axes[key[1]].touches
        del touches[key[-1]]
    return out


def diagnosed(s):
    r = core.solve(s)
    return follow_diagnostics(s, r, diagnose(s, r, loo="linear"))[1]


def one_session(layout: str, kind: str, rng: np.random.Generator) -> dict:
    clean = make_clean(layout, rng)
    extra = extra_touches(layout)
    slots = [x for x in touch_slots(clean) if x[1] not in extra]
    bad, where, key, field, vals = place_typo(clean, kind, rng, slots)
    original = values(get_touch(clean, key), field)
    size = float(np.linalg.norm(np.asarray(vals) - np.asarray(original)))
    if len(key) == 3:  # a positioner touch: its path in the session without the extra ones (one per axis, at the end of none)
        shift = sum(1 for e in extra if e[1] == key[1] and e[2] < key[2])
        where_paper = f"positioners[0].axes[{key[1]}].touches[{key[2] - shift}]"
    else:
        where_paper = where
    paper = without(bad, extra)
    d = diagnosed(paper)
    (v,) = [x for x in d.verdicts if where_paper.startswith(x.where + ".")]
    sigma = clean.sigma(get_touch(clean, key).alignment)
    out = {"ambiguous": v.state == "inconsistent" and len(v.suspects) > 1 and where_paper in v.suspects, "size": size,
           "gross": size >= GROSS * sigma, "named": [o.where for o in d.outliers] == [where_paper], "named_after": False}

    def recovered(diag, at: str) -> bool:
        """The first "did you mean" for the touch at ``at`` gives back the value meant."""
        sug = [x for x in diag.suggestions if x.where == at]
        return bool(sug) and sug[0].field == field and all(abs(original[i] - v) < 1e-9 for i, v in zip(sug[0].indices, sug[0].suggested))

    out["recovered"] = out["recovered_after"] = recovered(d, where_paper)
    if not out["ambiguous"]:
        return out
    t = v.telling
    out["hint"] = t is not None and "would tell which" in v.message
    if t is None:
        return out
    if t.point is not None:
        made = np.asarray(bad.pairs[0].touches[extra[0][1]].master, float)
        out["off"] = float(np.linalg.norm(np.asarray(t.point) - made))
    else:
        k = SessionPath.parse(t.axis).axis
        (e,) = [x for x in extra if x[1] == k]
        out["off"] = abs(t.joint - bad.positioners[0].axes[k].touches[e[2]].joints[k])
        bad = without(bad, [x for x in extra if x[1] != k])  # only the touch the hint asked for
    after = diagnosed(bad)
    out["named_after"] = [o.where for o in after.outliers] == [where]
    out["recovered_after"] = recovered(after, where)
    if not out["named_after"] and "--verbose" in sys.argv:
        print(f"  not named: {kind} {where} {size:.3f} mm off; after: {[o.where for o in after.outliers]}; "
              f"{next(x for x in after.verdicts if x.where == v.where).message[:160]}")
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sessions", type=int, default=200, help="sessions per layout and typo kind (default 200)")
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--verbose", action="store_true", help="print each ambiguous typo the hinted touch did not name")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    print(f"{'':<26} {'':<7} {'':>4} {'':>9} {'':>6} {'':>14} {'':>11} {'gross':>5} {'named':>8} {'named':>8} {'recov':>8} {'recov':>8}")
    print(f"{'layout':<26} {'typo':<7} {'n':>4} {'ambiguous':>9} {'hint':>6} {'hint off (max)':>14} {'named after':>11} "
          f"{'n':>5} {'as typed':>8} {'asked':>8} {'as typed':>8} {'asked':>8}")
    for li, layout in enumerate(LAYOUTS):
        unit = "mm" if layout.startswith("pair") else "deg"
        for ki, kind in enumerate(KINDS):
            rng = np.random.default_rng([args.seed, 7, li, ki])
            rows = [one_session(layout, kind, rng) for _ in range(args.sessions)]
            amb = [r for r in rows if r["ambiguous"]]
            hinted = [r for r in amb if r.get("hint")]
            off = max((r["off"] for r in hinted), default=float("nan"))
            named = f"{100 * sum(r['named_after'] for r in hinted) / len(hinted):.1f}%" if hinted else "-"
            hint = f"{100 * len(hinted) / len(amb):.1f}%" if amb else "-"
            gross = [r for r in rows if r["gross"]]
            as_typed = f"{100 * sum(r['named'] for r in gross) / len(gross):.1f}%" if gross else "-"
            asked = f"{100 * sum(r['named'] or r['named_after'] for r in gross) / len(gross):.1f}%" if gross else "-"
            rec, rec_asked = ("-", "-") if kind == "offset" or not gross else (
                f"{100 * sum(r['recovered'] for r in gross) / len(gross):.1f}%",
                f"{100 * sum(r['recovered_after'] for r in gross) / len(gross):.1f}%")
            print(f"{layout:<26} {kind:<7} {len(rows):>4} {len(amb):>9} {hint:>6} {off:>10.3g} {unit:<3} {named:>11} "
                  f"{len(gross):>5} {as_typed:>8} {asked:>8} {rec:>8} {rec_asked:>8}")
    print(f"\n{time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
