"""``basecal diff OLD NEW``: two calibrations of the same cell, frame by frame.

``OLD`` and ``NEW`` are session files or results documents (``results.yaml``/``results.json`` of
an export bundle, which carry the session they were solved from: it is solved again).  Every
robot base (in the world robot's base) and positioner axis frame (in the measuring robot's base)
is printed side by side: translation difference (mm) and rotation difference (deg), each in units
of the difference's sigma (sqrt(old^2 + new^2) of the two results' 1-sigma), and the verdict
``unchanged within 2 sigma`` / ``moved 2.3 mm, 7.0 sigma`` (:mod:`core.analysis.compare`).

Exit codes: 0 every frame unchanged within 2 sigma; 3 a frame moved (the numbers say something
is wrong); 2 an input could not be read or is not the same cell.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from core.errors import BaseCalError

EXIT_OK, EXIT_FAILED, EXIT_MOVED = 0, 2, 3


def load_results(path: str) -> Any:
    """Solve a session file, or the session inside a results document; one-line BaseCalError otherwise."""
    # the solver pulls in scipy (about 0.4 s): only the commands that solve pay for it
    from core.io.session_file import dumps_yaml, load_plain_yaml, load_session, loads_session
    from core.solve import solve

    p = Path(path)
    if p.suffix.lower() == ".json":
        try:
            doc = json.loads(p.read_text(encoding="utf-8"))
        except OSError as exc:
            raise BaseCalError(f"{path}: cannot read: {exc.strerror or exc}") from None
        except (ValueError, UnicodeDecodeError) as exc:
            raise BaseCalError(f"{path}: not a JSON results document ({exc})") from None
    else:
        doc, _ = load_plain_yaml(p, "a session or a results document")
    if isinstance(doc, dict) and "session_data" in doc:
        if not isinstance(doc["session_data"], dict):
            raise BaseCalError(f"{path}: session_data: expected the session the results were solved from")
        session = loads_session(dumps_yaml(doc["session_data"]), f"{p.name} (session_data)")
    elif isinstance(doc, dict) and ("frames" in doc and "format" in doc):
        raise BaseCalError(f"{path}: a results document without session_data (export it again with this BaseCal)")
    else:
        session = load_session(p)
    return solve(session, diagnostics=True)  # the fits basecal solve and export report (they follow the diagnostics)


def format_diff(comparison: Any) -> str:
    """The side-by-side table of a :class:`core.analysis.compare.Comparison`."""
    lines = [f"{'frame':24s} {'in':6s} {'d mm':>10s} {'sigma':>7s} {'d deg':>9s} {'sigma':>7s}  verdict"]
    for d in comparison.differences:
        kt, kr = d.translation_sigmas, d.rotation_sigmas
        lines.append(f"{d.name:24s} {d.base:6s} {d.translation_mm:10.4f} {'' if kt is None else f'{kt:.1f}':>7s} "
                     f"{d.rotation_deg:9.5f} {'' if kr is None else f'{kr:.1f}':>7s}  {d.verdict}")
    for name, base in comparison.only_old:
        lines.append(f"{name:24s} {base:6s} only in OLD")
    for name, base in comparison.only_new:
        lines.append(f"{name:24s} {base:6s} only in NEW")
    moved = comparison.moved
    lines.append(f"{len(moved)} of {len(comparison.differences)} frames moved" + (": " + ", ".join(d.name for d in moved) if moved else ""))
    return "\n".join(lines)


def cmd_diff(args: argparse.Namespace) -> int:
    from core.analysis.compare import compare_frames, result_frames
    from core.errors import BaseCalError

    old, new = load_results(args.old), load_results(args.new)
    if sorted(old.session.robots) != sorted(new.session.robots):
        raise BaseCalError(f"{args.new}: not the same cell as {args.old} (robots {', '.join(new.session.robots)} "
                           f"against {', '.join(old.session.robots)})")
    comparison = compare_frames(result_frames(old), result_frames(new))
    print(format_diff(comparison))
    return EXIT_MOVED if comparison.moved else EXIT_OK


def add_subparser(subparsers: argparse._SubParsersAction) -> None:
    """Add ``diff`` to the ``basecal`` command line."""
    p = subparsers.add_parser("diff", help="compare two calibrations of the same cell frame by frame (exit 3 if a frame moved)")
    p.add_argument("old", help="session file or results.yaml/.json of the earlier calibration")
    p.add_argument("new", help="session file or results.yaml/.json of the later calibration")
    p.set_defaults(func=cmd_diff)
