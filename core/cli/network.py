"""``basecal where`` (coordinated motion) and ``basecal loops`` (loop closure of a cell).

    basecal where SESSION --positioner HBS150 --joints 30 80 --point X Y Z [--robot-tcp B X Y Z]
    basecal loops SESSION

Joint values are in the session's angle unit, points in its length unit.
Exit code 2 with a one-line message when the question cannot be answered
(positioner not solved or not connected, wrong joint count, ...).
"""
from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from core.cli.common import finite_float
from core.present.text import loops_text

EXIT_OK, EXIT_FAILED = 0, 2


def _fail(command: str, message: str) -> int:
    print(f"basecal {command}: {message}", file=sys.stderr)
    return EXIT_FAILED


def _solve(path: str, world: str | None):
    from core.calibration.cell import reexpress
    from core.io.session_file import load_session
    from core.solve import solve

    results = solve(load_session(path), diagnostics=True)  # the fits basecal solve and export report
    if world is not None and world != results.world:
        results = reexpress(results, world)
    return results


def _xyz(v) -> str:
    return "X {:11.3f}  Y {:11.3f}  Z {:11.3f}".format(*v)


def cmd_where(args: argparse.Namespace) -> int:
    import numpy as np

    from core.analysis.where import PLATE, WhereError, joints_to_model, robot_tcp, tracked_bases, where

    if args.point is None and args.robot_tcp is None:
        return _fail("where", "give --point X Y Z (on the plate) and/or --robot-tcp ROBOT X Y Z")
    tcp_robot, tcp_xyz = None, None
    if args.robot_tcp is not None:
        tcp_robot = args.robot_tcp[0]
        try:
            tcp_xyz = [float(v) for v in args.robot_tcp[1:]]
        except ValueError:
            return _fail("where", f"--robot-tcp: expected ROBOT X Y Z, got {' '.join(args.robot_tcp)}")
    try:
        results = _solve(args.session, args.world)
    except ValueError as exc:
        return _fail("where", str(exc))
    s = results.session
    L, A = s.units.length, s.units.angle
    q = joints_to_model(s, args.positioner, args.joints)
    tracks: dict[str, float] = {}
    for robot, value in args.track or []:
        try:
            tracks[robot] = float(value)
        except ValueError:
            return _fail("where", f"--track: expected ROBOT VALUE, got {robot} {value}")
    doc: dict[str, Any] = {"units": {"length": L, "angle": A}, "world": results.world}
    lines: list[str] = []
    try:
        if args.point is not None:
            w = where(results, args.positioner, q, args.point, args.point_in, args.via, tracks)
            doc["point"] = w.to_dict(1.0 / joints_to_model(s, args.positioner, np.ones(len(q))))
            where_txt = "on the plate (positioner TCP frame)" if args.point_in == PLATE else f"read in {args.point_in}'s base at home"
            lines.append(f"{w.positioner} at joints {' '.join(f'{j:g}' for j in args.joints)} {A} (kinematics measured by {w.via}); "
                         f"point ({', '.join(f'{v:g}' for v in args.point)}) {L} {where_txt}:")
            if args.point_in != PLATE:
                lines.append(f"  plate  {_xyz(w.plate)}")
            for r, v in w.bases.items():
                tag = f"{r} (world)" if r == results.world else r
                lines.append(f"  {tag:10s} {_xyz(v)}")
            for r, d in w.others.items():
                lines.append(f"  with {r}'s measurement of {w.positioner} instead: {d:.3f} {L} away")
        if tcp_robot is not None:
            pts = robot_tcp(results, tcp_robot, tcp_xyz, args.positioner, q, args.via, tracks)
            doc["robot_tcp"] = {"robot": tcp_robot, "xyz": tcp_xyz, "bases": {k: v.tolist() for k, v in pts.items()}}
            lines.append(f"{tcp_robot}'s TCP ({', '.join(f'{v:g}' for v in tcp_xyz)}) {L} in {tcp_robot}'s base (eq. 12):")
            for r, v in pts.items():
                tag = f"{args.positioner} plate" if r == PLATE else (f"{r} (world)" if r == results.world else r)
                lines.append(f"  {tag:13s} {_xyz(v)}")
        moved = tracked_bases(results, tracks)
        if moved:
            doc["tracks"] = {r: {"track": tracks[r], "origin": p.tolist(), "sigma": sg} for r, (p, sg) in moved.items()}
            lines.append(f"bases on tracks (origin in the world, 1-sigma with the track's travel; {L}):")
            for r, (p, sg) in moved.items():
                lines.append(f"  {r} at {tracks[r]:g}: {_xyz(p)}  +- {sg:.3f}")
    except WhereError as exc:
        return _fail("where", str(exc))
    print(json.dumps(doc, indent=2) if args.json else "\n".join(lines))
    return EXIT_OK


def cmd_loops(args: argparse.Namespace) -> int:
    try:
        results = _solve(args.session, args.world)
    except ValueError as exc:
        return _fail("loops", str(exc))
    if args.json:
        d = results.to_dict()
        print(json.dumps({k: d.get(k) for k in ("world", "frames", "loops", "network")}, indent=2))
    else:
        print(loops_text(results))
    loops = results.loops
    return EXIT_FAILED if loops is not None and loops.inconsistent else EXIT_OK


def add_subparser(subparsers) -> None:
    p = subparsers.add_parser("where", help="coordinated motion: a plate point (or a robot TCP) in every robot's base")
    p.add_argument("session", help="session file (.yaml)")
    p.add_argument("--positioner", required=True)
    p.add_argument("--joints", type=finite_float, nargs="+", required=True, help="joint values in the session's angle unit (length unit for linear axes)")
    p.add_argument("--point", type=finite_float, nargs=3, metavar=("X", "Y", "Z"), help="a point on the plate (positioner TCP frame)")
    p.add_argument("--point-in", default="plate", metavar="FRAME",
                   help="'plate' (default) or a robot: the point as read in that robot's base with the positioner at home")
    p.add_argument("--robot-tcp", nargs=4, metavar=("ROBOT", "X", "Y", "Z"), help="a robot's TCP position in its own base")
    p.add_argument("--world", help="express in this robot's base (default: the session's world)")
    p.add_argument("--via", metavar="ROBOT", help="use this robot's measurement of the positioner")
    p.add_argument("--track", nargs=2, action="append", metavar=("ROBOT", "VALUE"),
                   help="a robot on a track at this track value (length unit; default 0); repeatable")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_where)

    p = subparsers.add_parser("loops", help="loop closure and joint-fit residuals of a cell (exit 2 when a loop does not close)")
    p.add_argument("session", help="session file (.yaml)")
    p.add_argument("--world", help="express in this robot's base")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_loops)
