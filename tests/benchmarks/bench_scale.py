"""Scale benchmark: load and solve times against the size of a session, start-up, refusing a hostile file.

    python tests/benchmarks/bench_scale.py [--runs 7] [--max-n 10000]

1. A positioner with N touches per axis spread over the paper's arcs (tilt
   -30..60 deg, turn 0..240 deg; noise 0.1 mm), N = 4 ... 10,000: times of
   ``load_session``, ``solve(session)`` (no diagnostics) and
   ``solve(session, diagnostics=True)`` (what ``basecal solve`` runs:
   per-touch statistics, leave-one-out, deletions, solutions, warnings), and
   the ratios t(N) / t(N / 4) of load + solve and of the diagnostic solve:
   4 means linear.
2. A network of 32 robots with 64 pairs (a ring plus chords i -> i + 5),
   5 touches per pair: load, joint fit and loop closures (``solve``).
3. ``basecal solve sample_sessions/hbs150_paper.yaml`` (subprocess) next to
   ``python -c "import numpy, yaml, scipy.optimize"``, the floor any command pays.
4. A 10 kB file of nested brackets and one of 100,000 ``[``: time to be refused.

What is measured, and why.  Each time is the *least* of ``--runs`` runs of
the *CPU time* of the process (``time.process_time``: every thread; the
child's user + system time from ``getrusage`` for the subprocesses), with
the wall time of the same runs beside it for information.  On the shared
development machine other processes only ever add to a run's time (they take
the core, evict the caches, ...), never subtract from it, so the least of
several runs is the best estimate of the cost itself (the practice of
Python's ``timeit``: "the min() of the result vector is the lowest value the
machine can run the code at; higher values are typically caused by other
processes interfering"); a median keeps half of that noise, and single runs
of the ratio swung from 4.1 to 6.1 here.  CPU time rather than wall time:
the wall time of a run also counts the time other processes held the core
(up to 2x here).  The repetitions are interleaved: each round runs every case
once (load, solve, diagnostic solve of every N, the network, the CLI, its floor,
the nested files), then the next round, so a drift of the machine's load hits
every case alike instead of biasing one ratio.  CPU time is not immune to the
load either: OpenBLAS' helper threads spin while they wait for work, longer
when the cores are contended (the network's joint fit: 0.32 s CPU of which
0.08 s on helper threads, against 0.18-0.24 s with ``OPENBLAS_NUM_THREADS=1``,
on the loaded machine).  The
cyclic garbage collector stays on, as it is for a user (``solve`` and
``load_session`` pause it while they run; the collection they owe then starts
as they return, in the timed call).

Prints a table and, per target, its value and "met" or "missed"; exit code 1
when a target is missed.  Not a test: nothing here runs in the test suite.
"""
from __future__ import annotations

import argparse
import resource
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

import core  # noqa: E402
from core.errors import SessionError  # noqa: E402
from core.io import session_file  # noqa: E402
from tests.support.synthetic import pose  # noqa: E402
from tests.support.synthetic_cells import make_pairs  # noqa: E402
from tests.support.synthetic_extra import positioner_session  # noqa: E402

SIZES = (4, 64, 256, 1024, 4096, 10_000)
TARGETS = {"positioner 10,000 load+solve (s)": 1.0, "ratio from N=256": 5.0, "diagnostics ratio from N=256": 5.0, "network load+solve (s)": 1.0,
           "CLI / import floor": 1.5, "nested 10 kB refused (s)": 0.5}


def timed(fn) -> tuple[float, float]:
    """(wall, CPU) seconds of one call of ``fn``; CPU is ``time.process_time`` (all threads of this process)."""
    w0, c0 = time.perf_counter(), time.process_time()
    fn()
    return time.perf_counter() - w0, time.process_time() - c0


def least(samples: list[tuple[float, float]]) -> tuple[float, float]:
    """The least wall and the least CPU time of a list of (wall, CPU) runs."""
    return min(w for w, _ in samples), min(c for _, c in samples)


def child_time(cmd: list[str]) -> tuple[float, float]:
    """(wall, CPU) seconds of a subprocess; CPU is its user + system time (``getrusage``)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def measure(cases: dict[str, Callable[[], tuple[float, float]]], runs: int) -> dict[str, tuple[float, float]]:
    """Least (wall, CPU) of every case over ``runs`` rounds, each round running every case once in turn
    (interleaved, so that a drift of the machine's load hits every case alike)."""
    samples: dict[str, list[tuple[float, float]]] = {k: [] for k in cases}
    for _ in range(runs):
        for k, fn in cases.items():
            samples[k].append(fn())
    return {k: least(v) for k, v in samples.items()}


def positioner_file(n: int, folder: Path) -> Path:
    s = positioner_session(np.random.default_rng(n), 0.1, tuple(np.linspace(-30.0, 60.0, n)), tuple(np.linspace(0.0, 240.0, n)))
    path = folder / f"positioner_{n}.yaml"
    core.save_session(s, path)
    return path


def network_file(folder: Path, robots: int = 32, chord: int = 5) -> Path:
    names = [f"R{i:02d}" for i in range(robots)]
    rng = np.random.default_rng(32)
    bases = {}
    for i, r in enumerate(names):  # a ring of robots 2.5 m from the centre, each turned toward it
        a = 2 * np.pi * i / robots
        bases[r] = pose([0.3 * rng.normal(), 0.3 * rng.normal(), np.degrees(a) + 180.0], [2500.0 * np.cos(a), 2500.0 * np.sin(a), 0.0])
    world = np.linalg.inv(bases[names[0]])
    bases = {r: world @ T for r, T in bases.items()}
    edges = [(names[i], names[(i + 1) % robots]) for i in range(robots)] + [(names[i], names[(i + chord) % robots]) for i in range(robots)]
    s = core.Session(robots=names, name=f"{robots} robots, {len(edges)} pairs (synthetic)", touch_sigma={"laser": 0.1, "visual": 0.3},
                     pairs=make_pairs(edges, rng, 0.3, bases, n=5))
    path = folder / "network_32.yaml"
    core.save_session(s, path)
    return path


def positioner_cases(folder: Path, max_n: int) -> tuple[dict[int, Path], dict[str, Callable[[], tuple[float, float]]]]:
    """The session files per N and the cases that time their load, solve and solve with diagnostics."""
    paths = {n: positioner_file(n, folder) for n in SIZES if n <= max_n}
    cases: dict[str, Callable[[], tuple[float, float]]] = {}
    for n, path in paths.items():
        session = core.load_session(path)
        r = core.solve(session, diagnostics=True)  # also warms every code path up
        assert r.ok, r.errors
        cases[f"load {n}"] = lambda path=path: timed(lambda: core.load_session(path))
        cases[f"solve {n}"] = lambda session=session: timed(lambda: core.solve(session))
        cases[f"diag {n}"] = lambda session=session: timed(lambda: core.solve(session, diagnostics=True))
    return paths, cases


def positioner_table(paths: dict[int, Path], t: dict[str, tuple[float, float]]) -> list[tuple]:
    """Rows (N, file kB, load wall, load CPU, solve wall, solve CPU, CPU ratio of load + solve to the previous row
    normalised to 4x N, diagnostic solve wall, its CPU, its CPU ratio) from the measured times ``t``."""
    rows = []
    prev = None
    for n, path in paths.items():
        (wl, cl), (ws, cs), (wd, cd) = t[f"load {n}"], t[f"solve {n}"], t[f"diag {n}"]
        # t(4N) / t(N), from the previous row by a power law when the step is not 4 (4096 -> 10,000)
        ratio = ratio_d = None
        if prev:
            ratio = ((cl + cs) / prev[1]) ** (np.log(4) / np.log(n / prev[0]))
            ratio_d = (cd / prev[2]) ** (np.log(4) / np.log(n / prev[0]))
        rows.append((n, path.stat().st_size / 1e3, wl, cl, ws, cs, ratio, wd, cd, ratio_d))
        prev = (n, cl + cs, cd)
    return rows


def positioner_targets(rows: list[tuple]) -> list[tuple[str, str, bool]]:
    """(target, measured value, met) of the positioner targets."""
    out = []
    last = rows[-1]
    if last[0] == 10_000:
        t = last[3] + last[5]
        out.append(("positioner, 10,000 touches per axis: load + solve < 1 s CPU", f"{t:.2f} s",
                    t < TARGETS["positioner 10,000 load+solve (s)"]))
    for key, col, what in (("ratio from N=256", 6, "load + solve"), ("diagnostics ratio from N=256", 9, "solve with diagnostics")):
        ratios = [(row[0], row[col]) for row in rows if row[0] >= 1024 and row[col] is not None]
        if ratios:
            worst = max(r for _, r in ratios)
            out.append((f"{what}: t(4N)/t(N) <= 5 from N = 256 upwards", ", ".join(f"{r:.1f} at {n}" for n, r in ratios),
                        worst <= TARGETS[key]))
    return out


def refusal(text: str) -> tuple[float, float]:
    """(wall, CPU) seconds for ``text`` to be refused."""
    def attempt() -> None:
        try:
            core.loads_session(text, "nested.yaml")
        except SessionError:
            return
        raise AssertionError("the nested file was accepted")

    return timed(attempt)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--max-n", type=int, default=10_000)
    args = ap.parse_args(argv)
    parser = "libyaml (yaml.CSafeLoader)" if session_file.libyaml_available() else "pure-Python PyYAML (no libyaml)"
    print(f"BaseCal {core.__version__}, Python {sys.version.split()[0]}, session parser: {parser}; "
          f"least of {args.runs} interleaved runs, CPU time (process_time) checked, wall time beside it\n")
    sample = ROOT / "sample_sessions" / "hbs150_paper.yaml"
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        paths, cases = positioner_cases(folder, args.max_n)
        net_path = network_file(folder)
        network = core.load_session(net_path)
        r = core.solve(network)
        assert r.ok, r.errors
        n_loops = len(r.loops.loops) if r.loops is not None else 0
        cases["network load"] = lambda: timed(lambda: core.load_session(net_path))
        cases["network solve"] = lambda: timed(lambda: core.solve(network))
        cases["cli"] = lambda: child_time([sys.executable, "-m", "core.cli", "solve", str(sample)])
        cases["floor"] = lambda: child_time([sys.executable, "-c", "import numpy, yaml, scipy.optimize"])
        cases["nested"] = lambda: refusal("[" * 10_000)
        cases["deep"] = lambda: refusal("[" * 100_000)
        t = measure(cases, args.runs)
        rows = positioner_table(paths, t)
    targets = positioner_targets(rows)
    print("1. Positioner, N touches per axis (2 axes): load_session + solve (no diagnostics), and solve(diagnostics=True); ms, wall / CPU")
    print(f"{'N':>7} {'file kB':>8} {'load':>15} {'solve':>15} {'load+solve':>15} {'us/touch':>9} {'t(4N)/t(N)':>11}"
          f" {'solve+diagnostics':>19} {'t(4N)/t(N)':>11}")
    for n, kb, wl, cl, ws, cs, ratio, wd, cd, ratio_d in rows:
        pair = lambda w, c: f"{1e3 * w:7.1f} /{1e3 * c:6.1f}"  # noqa: E731
        r_text = f"{ratio:11.1f}" if ratio is not None else f"{'':>11}"
        rd_text = f"{ratio_d:11.1f}" if ratio_d is not None else f"{'':>11}"
        print(f"{n:7d} {kb:8.0f} {pair(wl, cl)} {pair(ws, cs)} {pair(wl + ws, cl + cs)} {1e6 * (cl + cs) / (2 * n):9.1f} {r_text}"
              f" {1e3 * wd:9.1f} /{1e3 * cd:8.1f} {rd_text}")
    print("   (least of each step; t(4N)/t(N) of the CPU load+solve time and of the CPU solve(diagnostics=True) time; 4 is linear;"
          " 4096 -> 10,000 scaled to a 4x step)\n")

    (wl, cl), (ws, cs) = t["network load"], t["network solve"]
    print("2. Network: 32 robots, 64 pairs (ring + chords), 5 touches per pair; wall / CPU")
    print(f"   load {1e3 * wl:.1f} / {1e3 * cl:.1f} ms, joint fit + loops (solve) {1e3 * ws:.1f} / {1e3 * cs:.1f} ms, "
          f"total {1e3 * (wl + ws):.1f} / {1e3 * (cl + cs):.1f} ms; {n_loops} independent loops tested\n")
    targets.append(("network, 32 robots with 64 pairs: load + joint fit + loops < 1 s CPU", f"{cl + cs:.2f} s",
                    cl + cs < TARGETS["network load+solve (s)"]))

    (w_cli, c_cli), (w_floor, c_floor) = t["cli"], t["floor"]
    print("3. Start-up: basecal solve sample_sessions/hbs150_paper.yaml (subprocess); s, wall / CPU")
    print(f"   basecal solve {w_cli:.3f} / {c_cli:.3f}; python -c 'import numpy, yaml, scipy.optimize' {w_floor:.3f} / {c_floor:.3f}; "
          f"ratio {w_cli / w_floor:.2f} / {c_cli / c_floor:.2f}\n")
    targets.append(("basecal solve on the paper sample <= 1.5 x the import floor (CPU)", f"{c_cli / c_floor:.2f} x",
                    c_cli / c_floor <= TARGETS["CLI / import floor"]))

    t_nested, t_deep = t["nested"][1], t["deep"][1]
    print("4. Hostile input refused (CPU)")
    print(f"   10 kB of nested '[': {1e3 * t_nested:.2f} ms; 100,000 nested '[': {1e3 * t_deep:.2f} ms\n")
    targets.append(("10 kB of nested brackets refused < 0.5 s", f"{1e3 * t_nested:.2f} ms", t_nested < TARGETS["nested 10 kB refused (s)"]))

    print("Targets")
    for what, value, ok in targets:
        print(f"  {'met   ' if ok else 'MISSED'}  {what}: {value}")
    missed = sum(not ok for _, _, ok in targets)
    print("all targets met" if not missed else f"{missed} target(s) missed")
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
