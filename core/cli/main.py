"""The ``basecal`` command line.

Exit codes (:func:`exit_code`): 0 everything solved and consistent; 2 an input or
a calibration failed (the rest is still reported); 3 the numbers say something is
wrong: every calibration solved but one is inconsistent with ``touch_sigma`` (chi-square beyond its 0.999 quantile:
a bad touch, named in the verdict line) or fails a nominal check (``basecal diff``: a frame moved); 1 only for a
bug in BaseCal.
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import traceback
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from core.cli.common import finite_float
from core.errors import BaseCalError
from core.geometry.poses import CONVENTIONS
from core.version import __version__

EXIT_OK, EXIT_BUG, EXIT_FAILED, EXIT_INCONSISTENT = 0, 1, 2, 3


def exit_code(results: Any, diagnostics: Any = None) -> int:
    """2 when a calibration failed, 3 when one is inconsistent or fails a nominal check (its
    :class:`core.analysis.verdict.SessionVerdict` ``needs_attention``), else 0."""
    if results.errors:
        return EXIT_FAILED
    verdict = getattr(diagnostics, "verdict", None)
    return EXIT_INCONSISTENT if verdict is not None and verdict.needs_attention else EXIT_OK

#: Sub-command modules: each has ``add_subparser(subparsers)``; imported lazily-tolerant
#: so a missing optional part never breaks ``basecal solve``.
SUBCOMMAND_MODULES = ("core.cli.sensor", "core.cli.robot", "core.cli.export", "core.cli.plan", "core.cli.diagnostics",
                      "core.cli.network", "core.cli.diff")

#: The commands this module defines itself (``basecal solve FILE`` needs no other sub-command module).
BUILTIN_COMMANDS = ("solve", "fk")


def _write(text: str, output: str | None) -> None:
    """``text`` to ``-o FILE`` (a one-line BaseCalError when it cannot be written) or to standard output."""
    if output:
        try:
            Path(output).write_text(text + ("" if text.endswith("\n") else "\n"), encoding="utf-8")
        except OSError as exc:
            raise BaseCalError(f"{output}: cannot write the output: {exc.strerror or exc}") from None
    else:
        print(text)


def print_problems(file: str, session: Any, results: Any, slips: bool = True) -> None:
    """Calibration errors and warnings on standard error as ``FILE:LINE: path: problem``; with ``slips``
    also the unit slips the geometry shows (:mod:`core.analysis.units_check`)."""
    # with the loader and the solver the command has already imported
    from core.analysis.units_check import unit_slips
    from core.io.source_lines import located

    for e in results.errors:
        print(located(file, session, e.where, e.message), file=sys.stderr)
    for w in results.warnings:
        print(located(file, session, w.where, f"warning: {w.message}"), file=sys.stderr)
    for slip in unit_slips(session, results) if slips else ():
        print(located(file, session, slip.where, f"warning: {slip.message}"), file=sys.stderr)


def cmd_solve(args: argparse.Namespace) -> int:
    # the solver pulls in scipy (about 0.4 s): only the commands that solve pay for it
    from core.io.session_file import load_session
    from core.present.text import summary
    from core.solve import solve

    session = load_session(args.session)
    results = solve(session, diagnostics=True)
    diag = results.diagnostics
    if args.json:
        _write(json.dumps(results.to_dict(), indent=2), args.output)
    else:
        text = summary(results, args.convention)
        _write(text if diag is None or diag.verdict is None else f"{text}\n\n{diag.verdict.line}", args.output)
    print_problems(args.session, session, results)
    return exit_code(results, diag)


def cmd_fk(args: argparse.Namespace) -> int:
    import numpy as np

    from core.geometry.poses import format_pose

    # the solver pulls in scipy (about 0.4 s): only the commands that solve pay for it
    from core.io.session_file import load_session
    from core.solve import solve

    session = load_session(args.session)
    results = solve(session, diagnostics=True)  # the fit basecal solve and export report (it follows the diagnostics)
    matches = [(i, f) for i, f in results.positioners if f.name == args.positioner]
    if not matches:
        names = ", ".join(p.name for p in session.positioners) or "none"
        failed = [e for e in results.errors if e.where.startswith("positioners")]
        why = f" ({failed[0].message})" if failed and any(p.name == args.positioner for p in session.positioners) else f" (positioners: {names})"
        print(f"basecal fk: positioner '{args.positioner}' is not solved{why}", file=sys.stderr)
        return EXIT_FAILED
    idx, fit = matches[0]
    if len(args.joints) != len(session.positioners[idx].axes):
        print(f"basecal fk: {args.positioner} has {len(session.positioners[idx].axes)} axes, got {len(args.joints)} joint values", file=sys.stderr)
        return EXIT_FAILED
    q = np.asarray(args.joints, dtype=float) * np.array(session.positioners[idx].joint_factors(session.units))
    T = fit.forward_kinematics(q)
    if args.json:
        _write(json.dumps({"positioner": fit.name, "joints": args.joints, "base": fit.measured_by, "tcp": T.tolist()}, indent=2), None)
    else:
        axes = session.positioners[idx].axes
        if any(a.linear for a in axes):  # mixed units: one per joint
            joints = ' '.join(f'{j:g} {session.units.length if a.linear else session.units.angle}' for j, a in zip(args.joints, axes))
        else:
            joints = f"{' '.join(f'{j:g}' for j in args.joints)} {session.units.angle}"
        print(f"{fit.name} TCP at joints {joints}, in {fit.measured_by}'s base:")
        for row in T:
            print("  " + " ".join(f"{v:12.6f}" for v in row))
        print(f"  {format_pose(args.convention, T)}")
    return EXIT_OK


def build_parser(subcommands: bool = True) -> argparse.ArgumentParser:
    """The ``basecal`` parser; without ``subcommands`` only ``solve`` and ``fk`` (the modules of the others,
    sensor and robot drivers among them, are not imported: ``basecal solve`` starts faster)."""
    parser = argparse.ArgumentParser(prog="basecal", description="Base-frame calibration of multi-robot cells and positioners.")
    parser.add_argument("--version", action="version", version=f"basecal {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    conv = dict(choices=sorted(CONVENTIONS), default="kuka_abc", help="rotation convention of printed poses (default kuka_abc)")

    p = sub.add_parser("solve", help="solve a session and print the results")
    p.add_argument("session", help="session file (.yaml)")
    p.add_argument("--json", action="store_true", help="print the results document as JSON")
    p.add_argument("-o", "--output", help="write to this file instead of standard output")
    p.add_argument("--convention", **conv)
    p.set_defaults(func=cmd_solve)

    p = sub.add_parser("fk", help="positioner forward kinematics (paper eq. 8)")
    p.add_argument("session")
    p.add_argument("--positioner", required=True)
    p.add_argument("--joints", type=finite_float, nargs="+", required=True, help="joint values in the session's angle unit (length unit for linear axes)")
    p.add_argument("--json", action="store_true")
    p.add_argument("--convention", **conv)
    p.set_defaults(func=cmd_fk)

    import importlib

    for name in SUBCOMMAND_MODULES if subcommands else ():
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name != name:
                raise
            continue
        module.add_subparser(sub)
    return parser


def run(argv: Sequence[str] | None = None) -> int:
    """Parse ``argv`` and run the command; returns the exit code."""
    words = list(sys.argv[1:] if argv is None else argv)
    command = next((w for w in words if not w.startswith("-")), None)
    parser = build_parser(subcommands=command not in BUILTIN_COMMANDS)
    args = parser.parse_args(words)
    try:
        return int(args.func(args))
    except BaseCalError as exc:
        print(str(exc), file=sys.stderr)
        return EXIT_FAILED
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        return EXIT_OK
    except Exception as exc:  # a bug: say so in one line, details on request
        if os.environ.get("BASECAL_DEBUG"):
            traceback.print_exc()
        print(f"basecal: internal error ({type(exc).__name__}: {exc}); please report it (BASECAL_DEBUG=1 shows details)", file=sys.stderr)
        return EXIT_BUG


def main(argv: Sequence[str] | None = None) -> int:
    code = run(argv)
    sys.exit(code)


if __name__ == "__main__":
    main()
