"""``basecal check``: uncertainty after touching (``basecal plan``, before touching, is :mod:`core.cli.plan`).

    basecal check cell.yaml --monte-carlo 10000 --working-point 1500 0 300

Loaded by :mod:`core.cli.main` (``SUBCOMMAND_MODULES``).
"""
from __future__ import annotations

import argparse
import json
import math
from typing import Any

import numpy as np

from core.analysis.planning import (
    format_table,
)
from core.cli.limits import MAX_MONTE_CARLO
from core.cli.main import exit_code, print_problems
from core.errors import CalibrationError
from core.geometry.covariance import point_sigma, rotation_sigma
from core.model.paths import SessionPath
from core.present.numbers import fixed

# -- check --------------------------------------------------------------------------------


def _g(v: float | None, digits: int = 3) -> str:
    """:func:`core.present.numbers.fixed`, with ``inf`` kept visible (a chi-square that cannot be normalised)."""
    return "inf" if v is not None and math.isinf(v) else fixed(v, digits)


def check_text(results: Any, diag: Any, mc: Any = None) -> str:
    """The ``basecal check`` report."""
    s = results.session
    out = [f"BaseCal check: {s.name or '(unnamed session)'}  (lengths {s.units.length}, angles {s.units.angle})"]
    cons = {c.where: c for c in diag.consistency}
    heads = ["linear", "residual-based"] + (["Monte Carlo"] if mc else [])
    out += _positioner_sigmas(results, cons, mc, heads)
    out += _pair_sigmas(results, diag, cons, mc, heads)
    out += _frame_sigmas(results, mc)
    out += _monte_carlo_lines(mc)
    out += _touch_lines(results, diag)
    out += _solution_lines(diag, s.units.length)
    out += _geometry_warning_lines(diag)
    out += _validation_lines(diag, s.units.length)
    if diag.suggestions:
        out.append("\nDid you mean (nothing was changed)")
        out += [f"  {x.where}: {x.text}" for x in diag.suggestions]
    out.append(f"\n(diagnostics {diag.seconds * 1000:.0f} ms, leave-one-out: {diag.loo})")
    if diag.verdict is not None:
        out.append(diag.verdict.line)
    return "\n".join(out)


def _positioner_sigmas(results: Any, cons: dict[str, Any], mc: Any, heads: list[str]) -> list[str]:
    """Per solved positioner: its sigmas (linear, residual-based, Monte Carlo) and its chi-square line."""
    s = results.session
    L, A = s.units.length, s.units.angle
    ang = 1.0 / s.units.angle_to_rad
    mc_pos = {(p["name"], p["measured_by"]): p for p in (mc.positioners if mc else ())}
    out: list[str] = []
    for idx, fit in results.positioners:
        where = str(SessionPath(positioner=idx))
        c = cons.get(where)
        out.append(f"\nPositioner {fit.name} (fit {fit.fit}, measured by {fit.measured_by})")
        m = mc_pos.get((fit.name, fit.measured_by))
        cols: list[list[tuple[str, float | None]]] = [[], [], []]
        for j, a in enumerate(fit.axes):
            for key, unit, conv in (("origin_across", L, 1.0), ("origin_along", L, 1.0), ("direction", A, ang), ("radius", L, 1.0)):
                lab = f"{a.name} {key.replace('_', ' ')} ({unit})"
                lin = a.sigma.get(key)
                cols[0].append((lab, None if lin is None else lin * conv))
                res = c.sigma_residual.get(a.name, {}).get(key) if c else None
                cols[1].append((lab, res))
                cols[2].append((lab, None if m is None else m["axes"][j]["sigma"].get(key, 0) * conv))
        for key, unit, conv in (("link_length", L, 1.0), ("axis_angle", A, ang)):
            if key in fit.sigma:
                lab = f"{key.replace('_', ' ')} ({unit})"
                cols[0].append((lab, fit.sigma[key] * conv))
                cols[1].append((lab, c.sigma_residual.get("positioner", {}).get(key) if c else None))
                cols[2].append((lab, None if m is None else m["sigma"].get(key, 0) * conv))
        if not fit.axes[0].sigma:
            out.append("  (no linear sigma for this fit mode)")
        out.append(_indent(format_table(list(zip(heads, cols[: len(heads)])))))
        if c is not None:
            out.append(_consistency_line(c, L))
        if m is not None and m["failed"]:
            out.append(f"  Monte Carlo: {m['failed']} of {mc.draws} draws did not converge and were left out")
    return out


def _pair_sigmas(results: Any, diag: Any, cons: dict[str, Any], mc: Any, heads: list[str]) -> list[str]:
    """Per solved pair: rotation and translation sigmas (also at the working point) and its chi-square line."""
    s = results.session
    L, A = s.units.length, s.units.angle
    ang = 1.0 / s.units.angle_to_rad
    mc_pair = {(q["master"], q["slave"]): q for q in (mc.pairs if mc else ())}
    out: list[str] = []
    for q in results.pairs:
        where = str(SessionPath(pair=q.index))
        c = cons.get(where)
        out.append(f"\nPair {q.master} <- {q.slave} ({q.method})")
        m = mc_pair.get((q.master, q.slave))
        rows = [("rotation (" + A + ")", q.sigma["rotation"] * ang, c.sigma_residual.get("rotation") if c else None,
                 None if m is None else m["sigma"]["rotation"] * ang),
                ("translation at centroid (" + L + ")", q.sigma["translation"], c.sigma_residual.get("translation") if c else None,
                 None if m is None else m["sigma"]["translation"])]
        if diag.working_point is not None:
            lin = diag.working_point_sigma.get(f"{q.master}-{q.slave}")
            sc = None if c is None or c.residual_sigma is None else lin * c.residual_sigma / c.touch_sigma
            rows.append((f"translation at working point ({L})", lin, sc, None if m is None else m["sigma"].get("working_point")))
        cols2 = [[(r[0], r[i + 1]) for r in rows] for i in range(3)]
        out.append(_indent(format_table(list(zip(heads, cols2[: len(heads)])))))
        if c is not None:
            out.append(_consistency_line(c, L))
    return out


def _frame_sigmas(results: Any, mc: Any) -> list[str]:
    """The world frames' rotation and translation sigmas (linear and Monte Carlo); nothing without frame covariances."""
    if not results.frames_cov:
        return []
    s = results.session
    L, A = s.units.length, s.units.angle
    ang = 1.0 / s.units.angle_to_rad
    out = [f"\nFrames in world {results.world} (1-sigma: rotation {A}, translation {L} at the frame origin)"]
    fcols: list[list[tuple[str, float | None]]] = [[], []]
    for name, cov in results.frames_cov.items():
        T = results.frames[name]
        fcols[0] += [(f"{name} rotation", rotation_sigma(cov) * ang), (f"{name} translation", point_sigma(cov, T[:3, 3]))]
        mf = mc.frames.get(name) if mc else None
        fcols[1] += [(f"{name} rotation", None if mf is None else mf["rotation"] * ang), (f"{name} translation", None if mf is None else mf["translation"])]
    out.append(_indent(format_table(list(zip(["linear", "Monte Carlo"][: 2 if mc else 1], fcols)))))
    return out


def _monte_carlo_lines(mc: Any) -> list[str]:
    if mc is None:
        return []
    return [f"\nMonte Carlo: {mc.draws} draws (seed {mc.seed}) in {mc.seconds:.2f} s"] + [f"  skipped: {sk}" for sk in mc.skipped]


def _touch_lines(results: Any, diag: Any) -> list[str]:
    """Every touch's residual, normalised residual and leave-one-out shift; the most influential touch; the outliers."""
    L, A = results.session.units.length, results.session.units.angle
    out = ["\nTouches (normalised = residual over its expected size after the fit; > 3 flags the touch)"]
    hdr = f"  {'touch':<36} {'label':<10} {'resid':>8} {'norm':>6} {'flag':<8} {'LOO shift':>9} {'LOO rot':>8}"
    out.append(hdr)
    for t in diag.touches:
        loo = t.loo or {}
        out.append(f"  {t.where:<36} {t.label:<10} {_g(t.residual):>8} {_g(t.normalised, 2):>6} {t.flag:<8} "
                   f"{_g(loo.get('shift')):>9} {_g(loo.get('rotation')):>8}" + (f"  ({t.loo_error})" if t.loo_error else "")
                   + (f"  (not measured: {loo['unmeasured']})" if "unmeasured" in loo else ""))
    for prefix, label in [(str(SessionPath(positioner=i)), f.name) for i, f in results.positioners] + [(str(SessionPath(pair=q.index)), f"{q.master}-{q.slave}") for q in results.pairs]:
        top = diag.most_influential(prefix + ".")
        if top is not None:
            out.append(f"  {label}: leaving out {top.label} moves the result most ({_g(top.loo['shift'])} {L}, {_g(top.loo['rotation'])} {A})")
    for t in diag.outliers:
        out.append(f"  OUTLIER {t.where} ({t.label}): {_g(t.normalised, 1)} sigma; disable it or touch it again")
    return out


def _solution_lines(diag: Any, L: str) -> list[str]:
    """The paper's 3-touch solutions (Tables I/II) and link lengths per solution pair (Table III)."""
    if not diag.solutions:
        return []
    out = ["\nThe paper's 3-touch solutions (Tables I/II): circle centre of every 3 touches"]
    for sol in diag.solutions:
        out.append(f"  {sol.positioner} axis {sol.axis}: {len(sol.solutions)} solutions, spread {_g(sol.spread)} {L}; "
                   f"fitted origin ({', '.join(f'{v:.3f}' for v in sol.fitted_origin)})")
        for k, so in enumerate(sol.solutions):
            if so.origin is None:
                out.append(f"    {k + 1:>2}. {'+'.join(so.labels):<14} {so.error}")
            else:
                out.append(f"    {k + 1:>2}. {'+'.join(so.labels):<14} ({', '.join(f'{v:.3f}' for v in so.origin)})  r {so.radius:.3f}  "
                           f"off the fitted axis {so.off_axis:.3f}")
    for ls in diag.links:
        vals = ", ".join(_g(v) for v in ls.values)
        out.append(f"  {ls.positioner} first link length per solution pair (Table III): {vals}; average {_g(ls.average)}"
                   f"; BaseCal {_g(ls.fitted)} +/- {_g(ls.fitted_sigma)}" + (f"; nominal {ls.nominal:g}" if ls.nominal is not None else ""))
    return out


def _geometry_warning_lines(diag: Any) -> list[str]:
    if not diag.warnings:
        return []
    return ["\nGeometry warnings"] + [f"  {w.where}: {w.message}" for w in diag.warnings]


def _validation_lines(diag: Any, L: str) -> list[str]:
    """The validation checks: each touch not used in the fit, predicted against measured."""
    if not diag.checks:
        return []
    out = ["\nValidation checks (touches not used in the fit)"]
    for c in diag.checks:
        if c.predicted is None:
            out.append(f"  {c.where} {c.label}: {c.error}")
        elif c.predicted_sigma is None:
            out.append(f"  {c.where} {c.label}: predicted ({', '.join(f'{v:.3f}' for v in c.predicted)}), "
                       f"measured {_g(c.distance)} {L} away (no sigma for this fit)")
        else:
            out.append(f"  {c.where} {c.label}: predicted ({', '.join(f'{v:.3f}' for v in c.predicted)}), measured {_g(c.distance)} {L} "
                       f"away; expected {_g(c.predicted_sigma)} {L} RMS ({_g(c.normalised, 1)} sigma)"
                       + (f", from {c.reference}" if c.reference else ""))
    return out


def _consistency_line(c: Any, L: str) -> str:
    if c.p_upper is None:
        return f"  chi-square: {c.chi2:.2f} at dof {c.dof}: {c.verdict}"
    res = f"; residual-based touch sigma {c.residual_sigma:.3f} {L}" if c.residual_sigma is not None else ""
    return (f"  chi-square {c.chi2:.2f} at dof {c.dof}: p = {c.p_upper:.3g} (upper tail), {c.verdict}; "
            f"touch_sigma {c.touch_sigma:.3f} {L}{res}")


def _indent(text: str) -> str:
    return "\n".join("  " + line for line in text.splitlines())


def cmd_check(args: argparse.Namespace) -> int:
    from core.analysis.diagnostics import diagnose

    # the solver pulls in scipy (about 0.4 s): only the commands that solve pay for it
    from core.io.session_file import load_session
    from core.solve import follow_diagnostics, solve

    if args.monte_carlo is not None and not 10 <= args.monte_carlo <= MAX_MONTE_CARLO:  # limits before work
        raise CalibrationError(f"--monte-carlo needs at least 10 draws, got {args.monte_carlo}" if args.monte_carlo < 10 else
                               f"--monte-carlo {args.monte_carlo:,}: the limit is {MAX_MONTE_CARLO:,} draws")
    session = load_session(args.session)
    results = solve(session)
    results, diag = follow_diagnostics(session, results, diagnose(session, results, args.working_point, loo=args.loo))
    mc = None
    if args.monte_carlo:
        from core.analysis.montecarlo import monte_carlo

        mc = monte_carlo(results, args.monte_carlo, args.seed, args.working_point)
    if args.json:
        doc = {"diagnostics": diag.to_dict(results), "results": results.to_dict()}
        if mc is not None:
            doc["monte_carlo"] = mc.to_dict(results)
        print(json.dumps(doc, indent=2, default=_json_default))
    else:
        print(check_text(results, diag, mc))
    print_problems(args.session, session, results)
    return exit_code(results, diag)


def _json_default(v: Any) -> Any:
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, (np.floating, np.integer)):
        return v.item()
    raise TypeError(f"not JSON serialisable: {type(v).__name__}")


def add_subparser(subparsers: Any) -> None:
    """Register ``basecal check``."""
    p = subparsers.add_parser("check", help="uncertainty, outliers, leave-one-out, the paper's solutions and warnings of a session")
    p.add_argument("session", help="session file (.yaml)")
    p.add_argument("--monte-carlo", type=int, metavar="N", help="also estimate every sigma from N simulated sessions")
    p.add_argument("--seed", type=int, default=0, help="Monte Carlo seed (default 0)")
    p.add_argument("--working-point", type=float, nargs=3, metavar=("X", "Y", "Z"),
                   help="report each pair's translation sigma at this point (master's base, session units)")
    p.add_argument("--loo", choices=("refit", "linear", "none"), default="refit", help="leave-one-out method (default refit)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_check)
