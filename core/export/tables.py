"""The bundle's CSV tables: ``touches.csv`` (every touch with its residual) and ``frames.csv`` (every
frame as X, Y, Z and each vendor's rotation), UTF-8, decimal point, units in the column names, and no
cell a spreadsheet would run as a formula (:func:`csv_cell`).
"""
from __future__ import annotations

import csv
import io

import numpy as np

from core.calibration.track import slave_at_track_zero
from core.geometry.covariance import point_sigma, rotation_sigma
from core.geometry.poses import convention_from_matrix
from core.geometry.transforms import Transform, apply
from core.model.provenance import source_text
from core.present.numbers import MISSING_CELL, data_length_digits, fixed
from core.solve import Results


def _num(v: float | None, digits: int) -> str:
    """A CSV cell: :func:`core.present.numbers.fixed` with an empty cell for a missing value."""
    return fixed(v, digits, MISSING_CELL)


def touches_csv(results: Results) -> str:
    """Every positioner, pair and track touch (and check) with its residual, in the session's units: the track
    value of a pair touch whose slave rides a track and of a track's own touch, and where its values came from
    (``source``: ``typed``, ``controller`` or the fields read, :func:`core.model.provenance.source_text`).
    ``used`` is ``yes``, ``no`` (not in the fit: disabled, incomplete, or a check) or ``left out`` (a gross
    error the fit left out: its residual is to the fit of the others, :attr:`Results.left_out`)."""
    s = results.session
    L, A = s.units.length, s.units.angle
    ld = data_length_digits(s)
    n_j = max([len(p.axes) for p in s.positioners] or [0])
    head = (["kind", "calibration", "base", "n", "label", "enabled", "used", "alignment", "feature"]
            + [f"j{k + 1} ({A})" for k in range(n_j)]
            + [f"x ({L})", f"y ({L})", f"z ({L})", f"slave x ({L})", f"slave y ({L})", f"slave z ({L})", f"residual ({L})", f"track ({L})",
               "source"])
    rows: list[list[str]] = []
    gone = results.left_out

    def used(r: float | None, where: str) -> str:
        return "left out" if r is not None and where in gone else _yn(r is not None)

    fits = {i: f for i, f in results.positioners}
    for p_i, pos in enumerate(s.positioners):
        fit = fits.get(p_i)
        for k, axis in enumerate(pos.axes):
            axis_fit = fit.axis_fit(k) if fit is not None else None
            res: tuple = axis_fit.residuals if axis_fit is not None else ()
            for i, t in enumerate(axis.touches):
                r = res[i] if i < len(res) else None
                joints = [_num(v, 6) for v in t.joints] + [""] * (n_j - len(t.joints))
                rows.append(["positioner", f"{pos.name}/{axis.name}", pos.measured_by, str(i + 1), t.label, _yn(t.enabled),
                             used(r, f"positioners[{p_i}].axes[{k}].touches[{i}]"), t.alignment, pos.feature_of(k, t)] + joints[:n_j]
                            + [_num(v, ld) for v in t.xyz] + ["", "", "", _num(r, ld), "", source_text(t)])
        for i, t in enumerate(pos.checks):
            joints = [_num(v, 6) for v in t.joints] + [""] * (n_j - len(t.joints))
            rows.append(["positioner check", pos.name, pos.measured_by, str(i + 1), t.label, _yn(t.enabled), "no",
                         t.alignment, t.feature or ""] + joints[:n_j] + [_num(v, ld) for v in t.xyz] + ["", "", "", "", "", source_text(t)])
    pair_fits = {q.index: q for q in results.pairs}
    for q_i, pair in enumerate(s.pairs):
        fit = pair_fits.get(q_i)
        for kind, touches in (("pair", pair.touches), ("pair check", pair.checks)):
            for i, t in enumerate(touches):
                if kind == "pair":
                    r = fit.residuals[i] if fit is not None and i < len(fit.residuals) else None
                elif fit is not None and t.is_complete():
                    r = float(np.linalg.norm(apply(fit.transform, slave_at_track_zero(fit, np.asarray(t.slave, float), t.track))
                                             - np.asarray(t.master, float)))
                else:
                    r = None
                rows.append([kind, f"{pair.master}-{pair.slave}", f"{pair.master} (master) / {pair.slave} (slave)", str(i + 1),
                             t.label, _yn(t.enabled), used(r, f"pairs[{q_i}].touches[{i}]") if kind == "pair" else "no", t.alignment, ""]
                            + [""] * n_j
                            + [_num(v, ld) for v in t.master] + [_num(v, ld) for v in t.slave]
                            + [_num(r, ld), _num(t.track, ld), source_text(t)])
    for k, track in enumerate(s.tracks):
        fit_t = results.track(track.robot)
        res_t: tuple = fit_t.residuals if fit_t is not None else ()
        for i, t in enumerate(track.touches):
            r = res_t[i] if i < len(res_t) else None
            rows.append(["track", f"track of {track.robot}", track.robot, str(i + 1), t.label, _yn(t.enabled),
                         used(r, f"tracks[{k}].touches[{i}]"),
                         t.alignment, ""] + [""] * n_j + [_num(v, ld) for v in t.xyz] + ["", "", "", _num(r, ld), _num(t.track, ld),
                                                                                     source_text(t)])
    return _csv([head] + rows)


def _yn(v: bool) -> str:
    return "yes" if v else "no"


#: A spreadsheet runs a cell that starts with one of these as a formula (``=HYPERLINK(...)``).
FORMULA_START = ("=", "+", "-", "@", "\t", "\r")


def csv_cell(text: str) -> str:
    """``text`` safe for a spreadsheet: a cell that would start a formula gets a leading apostrophe.

    Numbers (``-12.5``) are left alone; only text such as a label ``=HYPERLINK(...)`` or
    ``-cmd`` is prefixed, which spreadsheets show as the text itself (OWASP, "CSV Injection").
    A carriage return becomes a line feed (see below).
    """
    if text.startswith(FORMULA_START):
        try:
            float(text)
        except ValueError:
            text = "'" + text
    # a bare CR is not quoted by the csv writer (its line ends are "\n") yet ends the row in a spreadsheet,
    # so the text after it would start a cell of its own: written as a quoted line break instead
    return text.replace("\r\n", "\n").replace("\r", "\n")


def _csv(rows: list[list[str]]) -> str:
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerows([[csv_cell(c) for c in row] for row in rows])
    return buf.getvalue()


def frames_csv(results: Results) -> str:
    """Every frame (world frames, axis frames, pair transforms, positioner TCPs) as X, Y, Z and each
    vendor's rotation values; lengths in the session unit, 1-sigma where known."""
    s = results.session
    L = s.units.length
    ld = data_length_digits(s)
    ang = 1.0 / s.units.angle_to_rad
    head = ["frame", "kind", "in", f"X ({L})", f"Y ({L})", f"Z ({L})",
            "KUKA A (deg)", "KUKA B (deg)", "KUKA C (deg)", "FANUC W (deg)", "FANUC P (deg)", "FANUC R (deg)",
            "Yaskawa Rx (deg)", "Yaskawa Ry (deg)", "Yaskawa Rz (deg)", "ABB q1", "ABB q2", "ABB q3", "ABB q4",
            "UR rx (rad)", "UR ry (rad)", "UR rz (rad)", f"sigma translation ({L})", f"sigma rotation ({s.units.angle})"]
    rows: list[list[str]] = []

    def row(name: str, kind: str, base: str, T: Transform, cov: np.ndarray | None) -> None:
        rot = []
        for conv, d in (("kuka_abc", 6), ("fanuc_wpr", 6), ("yaskawa_rxyz", 6), ("abb_quat", 9), ("ur_rotvec", 9)):
            rot += [_num(v, d) for v in convention_from_matrix(conv, T[:3, :3])]
        sig = ["", ""]
        if cov is not None:
            sig = [_num(point_sigma(cov, T[:3, 3]), ld), _num(rotation_sigma(cov) * ang, 6)]
        rows.append([name, kind, base] + [_num(v, ld) for v in T[:3, 3]] + rot + sig)

    # a positioner's world frame is its axis-1 row below when its robot is the world: listed once
    measured_in_world = {f.name for _, f in results.positioners if f.measured_by == results.world}
    pos_names = {f.name for _, f in results.positioners}
    for name, T in results.frames.items():
        is_positioner = name in pos_names and name not in s.robots
        if is_positioner and name in measured_in_world:
            continue
        row(name, "positioner axis 1" if is_positioner else "robot base", str(results.world), T, results.frames_cov.get(name))
    for _, fit in results.positioners:
        for j, a in enumerate(fit.axes):
            cov = fit.frame_covariances[j] if j < len(fit.frame_covariances) else None
            row(f"{fit.name} {a.name}", f"positioner axis {fit.axis_indices[j] + 1}", fit.measured_by, a.frame, cov)
        row(f"{fit.name} tcp", "positioner tcp (home)", fit.measured_by, fit.tcp, None)
    for q in results.pairs:
        row(f"{q.slave} base", f"pair {q.master}-{q.slave}", q.master, q.transform, q.covariance)
    return _csv([head] + rows)
