"""The calibration record as HTML.

:func:`build_report` returns a :class:`Report`: one HTML document whose
figures are ``<img src="NAME" width=.. height=..>`` references plus the figure
data (drawn by :mod:`core.export.figures`).  :meth:`Report.standalone_html`
embeds the figures (``report.html``); a renderer such as
``calib_gui.report_pdf`` adds them as resources of a ``QTextDocument`` and
prints it (``report.pdf``).  The HTML keeps to what QTextDocument
understands: tables, ``<style>`` with simple selectors,
``page-break-before``, no inline SVG, no flex or grid.
"""
from __future__ import annotations

import base64
import datetime as _dt
import html
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from core.analysis.diagnostics import AxisSolutions, LinkSolutions, solution_tables
from core.analysis.nominal import NominalCheck, checks_verdict, nominal_checks
from core.analysis.verdict import ExportVerdict
from core.export.figures import PAGE_WIDTH_PX, Figure, circle_figure, pair_figure, png_size, three_view_figure
from core.geometry.poses import convention_from_matrix
from core.model.paths import touch_label
from core.model.provenance import source_text
from core.model.session import Session
from core.present.numbers import display_length_digits as _length_digits
from core.present.numbers import fixed as _f
from core.present.numbers import plus_minus as _pm
from core.present.text import undetermined_sigmas
from core.solve import Results
from core.version import __version__

__all__ = ["MAX_LISTED_TOUCHES", "Figure", "Report", "build_report", "listed_touches", "circle_figure", "pair_figure", "png_size", "solutions_section", "three_view_figure"]


def _e(text: Any) -> str:
    return html.escape(str(text), quote=True)


# -- HTML --------------------------------------------------------------------------------------

_CSS = """
body { font-family: 'DejaVu Sans', Arial, sans-serif; font-size: 9pt; color: #111; }
h1 { font-size: 17pt; margin-bottom: 2pt; }
h2 { font-size: 13pt; margin-top: 12pt; margin-bottom: 4pt; color: #1f3f6a; }
h3 { font-size: 10.5pt; margin-top: 8pt; margin-bottom: 3pt; }
p { margin-top: 2pt; margin-bottom: 4pt; }
table.data { border-collapse: collapse; margin-bottom: 6pt; }
table.data th { background-color: #dfe6ee; font-weight: bold; font-size: 8pt; text-align: left; }
table.data td { font-size: 8pt; }
table.data td.caption { font-size: 10pt; font-weight: bold; background-color: #ffffff; border-style: none; }
table.wide { border-collapse: collapse; margin-bottom: 6pt; }
table.wide th { background-color: #dfe6ee; font-weight: bold; font-size: 7pt; text-align: left; }
table.wide td { font-size: 7pt; }
table.wide td.caption { font-size: 10pt; font-weight: bold; background-color: #ffffff; border-style: none; }
table.info td { font-size: 9.5pt; }
td.num { text-align: right; }
td.pass { background-color: #c8efc8; font-weight: bold; }
td.fail { background-color: #f6c0c0; font-weight: bold; }
td.na { background-color: #eeeeee; }
p.note { font-size: 8pt; color: #444; }
p.caption { font-size: 8pt; color: #444; margin-bottom: 10pt; }
"""


#: A data table of more columns than this is set in a smaller font (class ``wide``).
WIDE_COLUMNS = 10


def _table(head: Sequence[str], rows: Sequence[Sequence[Any]], num_cols: Sequence[int] = (), cls: str = "data",
           caption: str = "") -> str:
    """An HTML table; cells are text (escaped) or ``(text, css_class)`` tuples.

    ``caption`` is a title row in the table head, so that it never ends up alone at
    the foot of a page (QTextDocument has no keep-with-next) and repeats on the next.
    """
    if cls == "data" and len(head) > WIDE_COLUMNS:
        cls = "wide"  # a smaller font: at 8 pt a tracked pair's 11 columns broke "alignment" and 7-digit numbers mid-word
    out = [f'<table class="{cls}" border="1" cellspacing="0" cellpadding="3" width="100%">', "<thead>"]
    if caption:
        out.append(f'<tr><td class="caption" colspan="{len(head)}">{_e(caption)}</td></tr>')
    out += ["<tr>"] + [f"<th>{_e(h)}</th>" for h in head] + ["</tr></thead>"]
    for row in rows:
        out.append("<tr>")
        for i, cell in enumerate(row):
            text, c = cell if isinstance(cell, tuple) else (cell, "num" if i in num_cols else "")
            out.append(f'<td class="{c}">{_e(text)}</td>' if c else f"<td>{_e(text)}</td>")
        out.append("</tr>")
    out.append("</table>")
    return "\n".join(out)


#: Touch tables longer than this list only the touches worth reading (the largest residuals and the
#: touches not used); every touch is in ``touches.csv`` beside the report.
MAX_LISTED_TOUCHES = 100
#: How many of the largest residuals a summarised table lists.
LISTED_LARGEST = 50


def listed_touches(residuals: Sequence[float | None], n: int) -> tuple[list[int], str]:
    """Which of ``n`` touches a touch table lists, in order, and the note saying what was left out.

    Up to :data:`MAX_LISTED_TOUCHES` touches are all listed (note ``""``).  A longer
    table lists the :data:`LISTED_LARGEST` largest residuals and every touch that
    has none (not used or incomplete), so a report of ten thousand touches stays
    readable and printable.
    """
    if n <= MAX_LISTED_TOUCHES:
        return list(range(n)), ""
    res = [residuals[i] if i < len(residuals) else None for i in range(n)]
    unused = [i for i, r in enumerate(res) if r is None]
    used = [i for i, r in enumerate(res) if r is not None]
    largest = sorted(used, key=lambda i: (-float(res[i]), i))[:LISTED_LARGEST]  # type: ignore[arg-type]
    keep = sorted(set(largest) | set(unused))
    note = (f"{n:,} touches: listed are the {len(largest)} with the largest residuals"
            + (f" and the {len(unused)} not used" if unused else "") + "; every touch is in touches.csv.")
    return keep, note


def _vec(v: Sequence[float], d: int) -> str:
    return "(" + ", ".join(_f(x, d) for x in v) + ")"


def _verdict(ok: bool | None) -> tuple[str, str]:
    return ("PASS", "pass") if ok else (("FAIL", "fail") if ok is False else ("n/a", "na"))


@dataclass(frozen=True)
class Report:
    """The record: an HTML document referencing ``figures`` by name."""

    title: str
    html: str
    figures: tuple[Figure, ...]

    def standalone_html(self) -> str:
        """The HTML with every figure embedded as a data URI (one file for a browser)."""
        by_name = {f.name: f for f in self.figures}

        def embed(m: re.Match[str]) -> str:
            f = by_name.get(html.unescape(m.group(1)))
            if f is None:
                return m.group(0)
            mime = "image/svg+xml" if f.kind == "svg" else "image/png"
            return f'src="data:{mime};base64,{base64.b64encode(f.data).decode("ascii")}"'

        return re.sub(r'src="([^"]+)"', embed, self.html)


def solutions_section(results: Results, solutions: Sequence[AxisSolutions], links: Sequence[LinkSolutions]) -> list[str]:
    """HTML of the paper's Tables I-III: one table per solved positioner that has solutions."""
    s = results.session
    L = s.units.length
    ld = _length_digits(s)
    out: list[str] = []
    for p_i, fit in results.positioners:
        axes = [a for a in solutions if a.where.startswith(f"positioners[{p_i}].")]
        if not axes:
            continue
        link = next((x for x in links if x.where == f"positioners[{p_i}]"), None)
        several = {a.axis for a in axes if len({so.feature for so in a.solutions}) > 1}
        head = ["solution"] + [f"origin {j + 1} '{a.axis}'" for j, a in enumerate(axes)] + ["touches"]
        head += ["link length"] if link else []
        rows: list[list[Any]] = []
        failed: list[str] = []
        for r in range(max(len(a.solutions) for a in axes)):
            row: list[Any] = [f"Solution {r + 1}"]
            touched = []
            for a in axes:
                so = a.solutions[r] if r < len(a.solutions) else None
                row.append("\u2013" if so is None else ("no circle", "na") if so.origin is None else _vec(so.origin, ld))
                if so is not None:
                    touched.append(",".join(so.labels) + (f" ({so.feature})" if a.axis in several else ""))
                    if so.error:
                        failed.append(f"{','.join(so.labels)}: {so.error}")
            row.append(" / ".join(touched))
            if link:
                row.append(_f(link.values[r], ld) if r < len(link.values) else "\u2013")
            rows.append(row)
        rows.append(["mean"] + [_vec(a.mean, ld) if a.mean else "\u2013" for a in axes] + [""]
                    + ([_f(link.average, ld)] if link else []))
        rows.append(["spread (RMS)"] + [_f(a.spread, ld) for a in axes] + [""] + ([_f(link.spread, ld)] if link else []))
        rows.append([("BaseCal fit", "pass")] + [_vec(a.fitted_origin, ld) if a.fitted_origin else "\u2013" for a in axes]
                    + ["all"] + ([_pm(link.fitted, link.fitted_sigma, ld)] if link else []))
        out.append(_table(head, rows, caption=f"Positioner {fit.name}"))
        if failed:
            out.append(f'<p class="note">No circle: {_e("; ".join(failed))}.</p>')
    if out:
        out.insert(0, "<h2>Three-touch solutions (as the paper's Tables I-III)</h2>")
        out.insert(1, f'<p class="note">Each row is the paper\'s construction on one subset of three touches of one '
                      f"feature of an axis: the centre of the circle through them (lower axes turned back to zero with the "
                      f"fitted lines). Solution i of axis 1 is paired with solution i of axis 2 for the link length: the "
                      f"distance of origin 2 from the line through origin 1 along the fitted axis-1 direction (the paper's "
                      f"Z difference of the origins, with the measured axis instead of the nominal one). The spread (RMS "
                      f"distance from the mean) shows what a single 3-point solution is worth; the last row is BaseCal's "
                      f"fit of all touches. Values in {L}.</p>")
    return out


@dataclass(frozen=True)
class _Units:
    """The session's units and the digits the report prints them with."""

    L: str  # length unit
    A: str  # angle unit
    ld: int  # length digits
    ad: int  # angle digits
    ang: float  # radians to the angle unit

    @classmethod
    def of(cls, s: Session) -> _Units:
        return cls(s.units.length, s.units.angle, _length_digits(s), 3 if s.units.angle == "deg" else 6, 1.0 / s.units.angle_to_rad)


def _header_section(s: Session, results: Results, u: _Units, cell: str, created: _dt.datetime, operator: str | None,
                    session_file: Path | None, checks: list[NominalCheck], verdict: ExportVerdict | None) -> list[str]:
    """The title and the info table, ending with the overall verdict."""
    L, A = u.L, u.A
    h: list[str] = []
    n_cal = len(s.positioners) + len(s.pairs)
    n_ok = len(results.positioners) + len(results.pairs)
    failed = [c for c in checks if c.passed is False]
    overall = ("FAIL", "fail") if results.errors or failed else ("PASS", "pass") if checks_verdict(checks) == "pass" else ("no checks defined", "na")
    h.append(f"<h1>Base-frame calibration record</h1><p><b>{_e(cell)}</b></p>")
    info = [
        ("Cell", cell), ("Session file", str(session_file) if session_file else "\u2013"),
        ("Date", created.astimezone().isoformat(sep=" ", timespec="seconds")),
        ("Operator", operator or "____________________________"),
        ("BaseCal", f"version {__version__}"), ("Units", f"lengths {L}, angles {A}"),
        ("World frame", f"base of robot {results.world}" if results.world else "\u2013"),
        ("Touch \u03c3", ", ".join(f"{k} {s.sigma(k):g} {L}" for k in ("laser", "visual"))),
        ("Calibrations", f"{n_ok} of {n_cal} solved; {len(results.errors)} errors, {len(results.warnings)} warnings; "
                         f"{len(checks) - len(failed)} of {len(checks)} nominal checks not failed"),
    ]
    h.append('<table class="info" border="0" cellspacing="0" cellpadding="2">')
    h += [f"<tr><td><b>{_e(k)}</b></td><td>{_e(v)}</td></tr>" for k, v in info]
    if verdict is not None and verdict.failed:
        overall = ("FAIL", "fail")
        h += [f"<tr><td><b>Verdict</b></td><td class=\"fail\">{_e(r)}</td></tr>" for r in (verdict.header, *verdict.reasons)]
    h.append(f'<tr><td><b>Result</b></td><td class="{overall[1]}">{overall[0]}</td></tr></table>')
    return h


def _positioners_section(results: Results, u: _Units) -> list[str]:
    """The Results heading, then per solved positioner its axes with sigmas and its link length."""
    L, A, ld, ad, ang = u.L, u.A, u.ld, u.ad, u.ang
    h: list[str] = []
    h.append("<h2>Results</h2>")
    h.append(f'<p class="note">All values in {L} and {A}, \u00b1 one standard deviation (1\u03c3) propagated from the touch '
             f"uncertainties. Poses: X, Y, Z and KUKA A, B, C = Rz(A) Ry(B) Rx(C) in {A}; frames.csv has every vendor's form.</p>")
    bad = undetermined_sigmas(results)
    for p_i, fit in results.positioners:
        why = {**{f"axis {a.name}": next(iter(bad[("axis", p_i, k)].values())) for k, a in enumerate(fit.axes)
                  if ("axis", p_i, k) in bad},
               **{k.replace("_", " "): r for k, r in bad.get(("positioner", p_i), {}).items()}}
        sgs = [{} if ("axis", p_i, k) in bad else (a.sigma or {}) for k, a in enumerate(fit.axes)]
        rows = [
            [f"origin ({L})"] + [_vec(a.origin, ld) for a in fit.axes],
            [f"\u03c3 origin across / along the axis ({L})"] + [f"{_f(g.get('origin_across'), ld)} / {_f(g.get('origin_along'), ld)}" for g in sgs],
            ["direction (unit vector)"] + [_vec(a.direction, 6) for a in fit.axes],
            [f"\u03c3 direction ({A})"] + [_f(None if "direction" not in g else g["direction"] * ang, ad) for g in sgs],
            [f"radius ({L})" + (f" / scale ({L}/{L}, linear axes)" if any(a.linear for a in fit.axes) else "")]
            + [_pm(a.scale, g.get("scale"), 6) if a.linear else _pm(a.radius, g.get("radius"), ld) for a, g in zip(fit.axes, sgs)],
            [f"touch residual RMS / max ({L})"] + [f"{_f(a.rms, ld)} / {_f(a.max, ld)}" for a in fit.axes],
        ]
        h.append(_table(["axis"] + [f"{fit.axis_indices[j] + 1}: {a.name}" for j, a in enumerate(fit.axes)], rows, caption=f"Positioner {fit.name} (measured by {fit.measured_by}, fit {fit.fit})"))
        if why:
            h.append('<p class="note fail">\u03c3 undetermined: ' + "; ".join(f"{_e(k)}: {_e(r)}" for k, r in why.items()) + "</p>")
        if fit.link_length is not None:
            sg = {k: v for k, v in (fit.sigma or {}).items() if k not in bad.get(("positioner", p_i), {})}
            h.append(_table(["link length", "axis angle", "common normal", "\u03c7\u00b2 / dof"], [[
                f"{_pm(fit.link_length, sg.get('link_length'), ld)} {L}",
                f"{_pm(fit.axis_angle * ang, None if sg.get('axis_angle') is None else sg['axis_angle'] * ang, ad)} {A}",
                f"{_f(fit.common_normal, ld)} {L}",
                f"{_f(fit.chi2, 2)} / {fit.dof}" if fit.chi2 is not None else "\u2013"]]))
            h.append('<p class="note">Link length: distance of the axis-2 origin from axis line 1 (the paper\'s Table III); '
                     "common normal: shortest distance between the two axis lines; \u03c7\u00b2 / dof near 1 means the touches "
                     "scatter as much as their \u03c3 says.</p>")
    return h


def _checks_section(checks: list[NominalCheck], u: _Units) -> list[str]:
    """The checks against nominals (nothing when there are none)."""
    if not checks:
        return []
    ld = u.ld
    rows = [[c.positioner, c.key, _f(c.nominal, ld), _pm(c.actual, c.sigma, ld), _f(c.deviation, ld), c.criterion,
             _verdict(c.passed)] for c in checks]
    return [_table(["positioner", "quantity", "nominal", "actual \u00b1 1\u03c3", "deviation", "criterion", "verdict"], rows, (2, 3, 4), caption="Checks against nominals")]


def _pairs_section(results: Results, u: _Units) -> list[str]:
    """The robot pairs' transforms with sigmas and residuals (nothing without pairs)."""
    if not results.pairs:
        return []
    L, A, ld, ad, ang = u.L, u.A, u.ld, u.ad, u.ang
    rows = []
    for q in results.pairs:
        v = [float(x) for x in q.transform[:3, 3]] + convention_from_matrix("kuka_abc", q.transform[:3, :3])
        rows.append([f"{q.master} \u2190 {q.slave}", q.method] + [_f(x, ld) for x in v[:3]] + [_f(x * (1 if A == "deg" else math.pi / 180), ad) for x in v[3:]]
                    + [_f(q.sigma["translation"], ld), _f(q.sigma["rotation"] * ang, ad), _f(q.rms, ld), _f(q.max, ld)])
    return [_table(["pair", "method", "X", "Y", "Z", "A", "B", "C", f"\u03c3 t ({L})", f"\u03c3 r ({A})", "RMS", "max"], rows,
                   tuple(range(2, 12)), caption="Robot pairs (the slave's base in the master's base)"),
            '<p class="note">\u03c3 t is at the centroid of the touches; RMS and max are the touch residuals.</p>']


def _network_section(results: Results, u: _Units) -> list[str]:
    """The cell network: tracks (robots on tracks: the robot's frame is its base at track zero), then the frames in the world."""
    L, A, ld, ad, ang = u.L, u.A, u.ld, u.ad, u.ang
    h: list[str] = []
    if results.tracks:
        rows = [[t.robot, t.source, _vec(t.travel_in(results.frames[t.robot]) / t.scale, 6) if t.robot in results.frames else "\u2013",
                 _f(t.sigma["direction"] * ang, ad + 1), _pm(t.scale, t.sigma["scale"], 6)] for t in results.tracks]
        h.append(_table(["robot", "from", "direction in the world", f"\u03c3 direction ({A})", f"scale ({L}/{L})"], rows, (3, 4),
                        caption="Tracks (the robot's frame is its base at track zero; a track's line position is not observable)"))
    if results.frames:
        rows = []
        frames_sigma = results.to_dict()["frames_sigma"]
        for name, T in results.frames.items():
            v = [float(x) for x in T[:3, 3]] + convention_from_matrix("kuka_abc", T[:3, :3])
            sg = frames_sigma.get(name, {})
            rows.append([name] + [_f(x, ld) for x in v[:3]] + [_f(x * (1 if A == "deg" else math.pi / 180), ad) for x in v[3:]]
                        + [_f(sg.get("translation"), ld), _f(sg.get("rotation"), ad)])
        h.append(_table(["frame", "X", "Y", "Z", "A", "B", "C", f"\u03c3 t ({L})", f"\u03c3 r ({A})"], rows, tuple(range(1, 9)), caption=f"Frames in the world ({results.world}'s base)"))
        h.append('<p class="note">A positioner\'s frame here is its axis-1 frame (Z = axis 1, X toward the touched feature at '
                 "joint value 0); \u03c3 t is at the frame origin.</p>")
    return h


def _problems_section(results: Results) -> list[str]:
    """The solve's warnings and errors, or 'None.'."""
    problems = [(("error", "fail"), e.where, e.message) for e in results.errors]
    problems += [(("warning", "na"), w.where, w.message) for w in results.warnings]
    return ["<h2>Warnings and errors</h2>", _table(["", "where", "message"], problems) if problems else "<p>None.</p>"]


def _figures(results: Results, snapshot_png: bytes | None) -> list[Figure]:
    """The cell (the 3-D snapshot, else three views), each fitted axis's circle, each pair's residuals."""
    figures: list[Figure] = []
    if snapshot_png is not None:
        w, hh = png_size(snapshot_png)
        dw = min(PAGE_WIDTH_PX, w)
        figures.append(Figure("snapshot.png", "png", snapshot_png, dw, max(1, round(hh * dw / w)), "3-D view of the cell."))
    else:
        fig = three_view_figure(results, "cell-3view.svg")
        if fig is not None:
            figures.append(fig)
    for p_i, fit in results.positioners:
        for j in range(len(fit.axes)):
            figures.append(circle_figure(results, p_i, fit, j, f"circle-{p_i}-{j}.svg"))
    for q in results.pairs:
        figures.append(pair_figure(results, q, f"pair-{q.index}.svg"))
    return figures


def _figures_section(figures: Sequence[Figure]) -> list[str]:
    return ["<h2>Figures</h2>"] + [f"<p>{f.img()}</p><p class=\"caption\">{_e(f.caption)}</p>" for f in figures]


#: What a touch table's note says of a residual marked "(left out)".
LEFT_OUT_NOTE = "(left out): the fit leaves this touch out (a gross error); its residual is to the fit of the others."


def _listed(residuals: Sequence[float | None], touches: Sequence[Any], prefix: str, gone: frozenset[str]
            ) -> tuple[list[tuple[int, Any, float | None, bool]], str]:
    """The touches a touch table lists (:func:`listed_touches`) as (index, touch, residual or None, whether the fit
    left it out: its path ``{prefix}.touches[i]`` is in ``gone``), and the table's note."""
    listed, note = listed_touches(residuals, len(touches))
    rows = [(i, touches[i], residuals[i] if i < len(residuals) else None, f"{prefix}.touches[{i}]" in gone) for i in listed]
    if any(row[3] for row in rows):
        note = f"{note} {LEFT_OUT_NOTE}" if note else LEFT_OUT_NOTE
    return rows, note


def _residual_cell(r: float | None, digits: int, left_out: bool) -> Any:
    """A touch's residual: ``not used`` when it is not in the fit, marked when the fit left it out (a gross error)."""
    if r is None:
        return ("not used", "na")
    return f"{_f(r, digits)} (left out)" if left_out else _f(r, digits)


def _noted(table: str, note: str) -> list[str]:
    """A touch table and the note saying which touches it leaves out (none when it lists them all)."""
    return [table] + ([f'<p class="note">{_e(note)}</p>'] if note else [])


def _positioner_touch_tables(s: Session, results: Results, u: _Units) -> list[str]:
    """One table per positioner axis: joints, position, feature, alignment, source and residual of each listed touch."""
    L, A, ld, ad = u.L, u.A, u.ld, u.ad
    h: list[str] = []
    fits = dict(results.positioners)
    gone = results.left_out
    for p_i, pos in enumerate(s.positioners):
        fit = fits.get(p_i)
        for k, axis in enumerate(pos.axes):
            axis_fit = fit.axis_fit(k) if fit is not None else None
            listed, note = _listed(axis_fit.residuals if axis_fit is not None else (), axis.touches,
                                   f"positioners[{p_i}].axes[{k}]", gone)
            rows = [[touch_label(t, i)] + [_f(v, ad) for v in t.joints] + [_f(v, ld) for v in t.xyz]
                    + [t.feature or "", t.alignment, source_text(t), _residual_cell(r, ld, out)] for i, t, r, out in listed]
            h += _noted(_table(["touch"] + [f"j{n + 1} ({A})" for n in range(len(pos.axes))] + [f"x ({L})", f"y ({L})", f"z ({L})",
                                                                                                 "feature", "alignment", "source", f"residual ({L})"],
                               rows, tuple(range(1, len(pos.axes) + 4)) + (len(pos.axes) + 7,),
                               caption=f"{pos.name} axis {k + 1} '{axis.name}' (touches in {pos.measured_by}'s base)"), note)
    return h


def _pair_touch_tables(s: Session, results: Results, u: _Units) -> list[str]:
    """One table per pair: master and slave readings (and the slave's track value when it rides a track),
    alignment, source and residual of each listed touch."""
    L, ld = u.L, u.ld
    h: list[str] = []
    pair_fits = {q.index: q for q in results.pairs}
    gone = results.left_out
    for q_i, pair in enumerate(s.pairs):
        fit_q = pair_fits.get(q_i)
        tracked = any(t.track is not None for t in pair.touches)
        listed, note = _listed(fit_q.residuals if fit_q is not None else (), pair.touches, f"pairs[{q_i}]", gone)
        rows = [[touch_label(t, i)] + [_f(v, ld) for v in t.master] + [_f(v, ld) for v in t.slave]
                + ([_f(t.track, ld)] if tracked else []) + [t.alignment, source_text(t), _residual_cell(r, ld, out)]
                for i, t, r, out in listed]
        head = (["touch", f"{pair.master} x", f"{pair.master} y", f"{pair.master} z", f"{pair.slave} x", f"{pair.slave} y",
                 f"{pair.slave} z"] + ([f"{pair.slave} track ({L})"] if tracked else []) + ["alignment", "source", f"residual ({L})"])
        h += _noted(_table(head, rows, (1, 2, 3, 4, 5, 6) + ((7, 10) if tracked else (9,)),
                           caption=f"Pair {pair.master} \u2190 {pair.slave} ({pair.method}): master and slave readings"), note)
    return h


def _track_touch_tables(s: Session, results: Results, u: _Units) -> list[str]:
    """One table per track: track value, position, alignment, source and residual of each listed touch."""
    L, ld = u.L, u.ld
    h: list[str] = []
    gone = results.left_out
    for k, track in enumerate(s.tracks):
        fit_t = results.track(track.robot)
        listed, note = _listed(fit_t.residuals if fit_t is not None else (), track.touches, f"tracks[{k}]", gone)
        rows = [[touch_label(t, i), _f(t.track, ld)] + [_f(v, ld) for v in t.xyz] + [t.alignment, source_text(t), _residual_cell(r, ld, out)]
                for i, t, r, out in listed]
        h += _noted(_table(["touch", f"track ({L})", f"x ({L})", f"y ({L})", f"z ({L})", "alignment", "source", f"residual ({L})"],
                           rows, (1, 2, 3, 4, 7), caption=f"Track of {track.robot}: one fixed point read in {track.robot}'s base"), note)
    return h


def _sign_off_section(operator: str | None) -> list[str]:
    return ["<h2>Sign-off</h2>",
            '<table class="info" border="0" cellspacing="0" cellpadding="6" width="100%">'
            f"<tr><td>Operator: {_e(operator or '')} ____________________</td><td>Signature: ____________________</td>"
            "<td>Date: ______________</td></tr></table>"]


def build_report(session: Session, results: Results, *, operator: str | None = None, created: _dt.datetime | None = None,
                 session_file: Path | None = None, snapshot_png: bytes | None = None,
                 solutions: tuple[Sequence[AxisSolutions], Sequence[LinkSolutions]] | None = None,
                 checks: list[NominalCheck] | None = None, verdict: ExportVerdict | None = None) -> Report:
    """The printable calibration record of ``results`` (see the module docstring).

    ``solutions`` are the paper's Tables I-III as (axis solutions, link
    solutions); default :func:`core.analysis.diagnostics.solution_tables` (those of
    ``results``' diagnostics when it has them).  ``verdict``: a FAIL
    :class:`core.analysis.verdict.ExportVerdict` marks the record FAIL with its reasons.
    """
    s = session
    created = created or _dt.datetime.now()
    u = _Units.of(s)
    solutions = solution_tables(session, results) if solutions is None else solutions
    checks = nominal_checks(results)[0] if checks is None else checks
    cell = s.name or (session_file.stem if session_file else "(unnamed session)")
    figures = _figures(results, snapshot_png)
    h = _header_section(s, results, u, cell, created, operator, session_file, checks, verdict)
    h += _positioners_section(results, u)
    h += _checks_section(checks, u)
    h += _pairs_section(results, u)
    h += _network_section(results, u)
    h += _problems_section(results)
    h += solutions_section(results, *solutions)
    h += _figures_section(figures)
    h.append("<h2>Touches</h2>")
    h += _positioner_touch_tables(s, results, u)
    h += _pair_touch_tables(s, results, u)
    h += _track_touch_tables(s, results, u)
    h += _sign_off_section(operator)
    title = f"Calibration record - {cell}"
    doc = (f'<!DOCTYPE html>\n<html><head><meta charset="utf-8"><title>{_e(title)}</title><style>{_CSS}</style></head>\n'
           f"<body>\n" + "\n".join(h) + "\n</body></html>\n")
    return Report(title, doc, tuple(figures))
