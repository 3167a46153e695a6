"""The calibration record's 2-D figures, drawn with matplotlib as SVG.

matplotlib does what a report's plots need and a hand-written SVG writer does
badly: tick choice and tick labels, layout of panels and text, and a clean SVG
(with a PNG raster from the same figure when a renderer needs one).  It is
imported inside :func:`_canvas` only: the import costs about 0.3 s, which
``basecal solve`` and every command that writes no report must not pay.

Output is deterministic: fixed ``svg.hashsalt`` (the ids of clip paths),
text kept as ``<text>`` elements (``svg.fonttype: none``, so the labels stay
searchable) and no date in the metadata, so two exports of one session are
byte-identical.  Sizes are CSS px (1/96 in); the SVG keeps matplotlib's pt.

Figures: a 3-view projection (XY, XZ, YZ) of the cell as the "3-D snapshot"
when no picture is given; per positioner axis the fitted circle in the axis
plane with its touches (radial deviations magnified) and a bar chart of the
touch residuals; per robot pair a bar chart of its residuals.
"""
from __future__ import annotations

import html
import io
import math
import struct
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

import numpy as np

from core.analysis.diagnostics import axis_plane_touches
from core.geometry.transforms import apply, invert
from core.model.paths import touch_label
from core.model.session import Session
from core.solve import Results

PAGE_WIDTH_PX = 640  # usable width of an A4 page with 2 cm margins, in CSS px (1/96 in)
CSS_DPI = 96
COLORS = ("#1f5fa8", "#c0392b", "#27ae60", "#8e44ad", "#d35400", "#16a085")
TRIAD_COLORS = ("#d62728", "#2ca02c", "#1f77b4")  # robot base X, Y, Z
BAR, BAR_EDGE, GREY, NOTE = "#e67e22", "#a04000", "#999999", "#555555"
_RC = {
    "svg.hashsalt": "basecal-report",
    "svg.fonttype": "none",
    "text.parse_math": False,  # names typed by users go into titles: a '$' is a dollar sign, not mathtext
    "font.family": "DejaVu Sans",
    "font.size": 9,
    "axes.linewidth": 0.6,
    "axes.edgecolor": "#444444",
    "grid.color": "#e3e3e3",
    "grid.linewidth": 0.6,
    "xtick.labelsize": 7,
    "ytick.labelsize": 7,
    "xtick.major.size": 2.5,
    "ytick.major.size": 2.5,
    "xtick.major.width": 0.6,
    "ytick.major.width": 0.6,
    "axes.labelsize": 7.5,
    "path.simplify": False,
}


@dataclass(frozen=True)
class Figure:
    """A picture of the record: ``name`` is its resource name in the HTML, sizes in CSS px."""

    name: str
    kind: str  # "svg" or "png"
    data: bytes
    width: int
    height: int
    caption: str = ""

    def img(self) -> str:
        return f'<img src="{html.escape(self.name, quote=True)}" width="{self.width}" height="{self.height}">'


def png_size(data: bytes) -> tuple[int, int]:
    """(width, height) of a PNG image; raises ValueError if it is not one."""
    if len(data) < 24 or data[:8] != b"\x89PNG\r\n\x1a\n" or data[12:16] != b"IHDR":
        raise ValueError("snapshot is not a PNG image")
    return struct.unpack(">II", data[16:24])


# -- matplotlib plumbing -----------------------------------------------------------------------


@contextmanager
def _canvas(width: int, height: int) -> Iterator[Any]:
    """A matplotlib Figure of ``width`` x ``height`` CSS px under the report's rc settings (no pyplot)."""
    import matplotlib  # lazy: ~0.3 s of import that only report export pays
    from matplotlib.figure import Figure as MplFigure

    with matplotlib.rc_context(_RC):
        yield MplFigure(figsize=(width / CSS_DPI, height / CSS_DPI), dpi=CSS_DPI, facecolor="white")


def _svg(fig: Any) -> bytes:
    """The figure as SVG bytes, with no date in it (call inside :func:`_canvas`)."""
    buf = io.BytesIO()
    fig.savefig(buf, format="svg", metadata={"Date": None})
    return buf.getvalue()


def _axes(fig: Any, box: tuple[float, float, float, float], width: int, height: int) -> Any:
    """Axes at pixel box (x, y, w, h) measured from the top-left corner of the figure."""
    x, y, w, h = box
    return fig.add_axes((x / width, 1 - (y + h) / height, w / width, h / height))


def _equal_limits(lo: Sequence[float], hi: Sequence[float], w: float, h: float, pad: float) -> tuple[tuple[float, float], tuple[float, float]]:
    """x and y ranges covering lo..hi (padded) with one scale for both in a w x h px box."""
    (x0, y0), (x1, y1) = lo, hi
    sx, sy = x1 - x0, y1 - y0
    if sx <= 0:
        sx = max(abs(x0), sy, 1.0) * 0.2
        x0, x1 = x0 - sx / 2, x0 + sx / 2
    if sy <= 0:
        sy = max(abs(y0), sx, 1.0) * 0.2
        y0, y1 = y0 - sy / 2, y0 + sy / 2
    x0, x1, y0, y1 = x0 - pad * sx, x1 + pad * sx, y0 - pad * sy, y1 + pad * sy
    scale = max((x1 - x0) / w, (y1 - y0) / h)
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    return (cx - scale * w / 2, cx + scale * w / 2), (cy - scale * h / 2, cy + scale * h / 2)


def _title(fig: Any, text: str, height: int) -> None:
    fig.text(8 / PAGE_WIDTH_PX, 1 - 15 / height, text, fontsize=8.5, fontweight="bold", va="baseline")


def _note(fig: Any, x: float, y: float, text: str, width: int, height: int, **kw: Any) -> None:
    fig.text(x / width, 1 - y / height, text, fontsize=7, color=NOTE, va="baseline", **kw)


def _nice_factor(raw: float) -> float:
    """Largest 1-2-5 x 10^k not above ``raw`` (at least 1)."""
    if raw <= 1:
        return 1.0
    mag = 10.0 ** math.floor(math.log10(raw))
    return max(m * mag for m in (1.0, 2.0, 5.0) if m * mag <= raw)


#: Above this many touches a figure draws them in one go (one line collection, one marker set) and
#: without labels: ten thousand matplotlib artists take minutes to draw and make an unreadable figure.
MAX_DRAWN_ONE_BY_ONE = 40


def _many_deviations(ax: Any, phi: np.ndarray, dev: np.ndarray, r: float, factor: float) -> None:
    """The radial deviation of every touch as one set of segments and one set of markers."""
    c, sn = np.cos(phi), np.sin(phi)
    end = np.column_stack([(r + factor * dev) * c, (r + factor * dev) * sn])
    segments = np.stack([np.column_stack([r * c, r * sn]), end], axis=1)
    from matplotlib.collections import LineCollection  # lazy, as in _canvas: only report export pays the import

    ax.add_collection(LineCollection(segments, colors=BAR, linewidths=1.0, rasterized=True))
    ax.plot(end[:, 0], end[:, 1], "o", color=COLORS[0], markeredgewidth=0, markersize=2.0, linestyle="none", rasterized=True)


def bar_chart(ax: Any, labels: Sequence[str], values: Sequence[float | None], unit: str, sigma: float | None = None,
              title: str = "", width_px: float = 300) -> None:
    """Residual bars (None: 'not used', drawn as a grey x) with the touch sigma as a dashed line."""
    used = [v for v in values if v is not None]
    top = max(used + ([sigma] if sigma else []) + [1e-12]) * 1.18
    n = max(len(values), 1)
    xs = np.arange(len(values), dtype=float)
    heights = [0.0 if v is None else float(v) for v in values]
    if n > MAX_DRAWN_ONE_BY_ONE:  # one line per touch, all in one collection
        ax.vlines(xs, 0.0, heights, color=BAR, linewidth=max(0.3, min(1.5, 0.6 * width_px / n)), zorder=2, rasterized=True)
    else:
        bw = min(28.0, 0.62 * width_px / n) / (width_px / n)  # in bar slots
        ax.bar(xs, heights, bw, color=BAR, edgecolor=BAR_EDGE, linewidth=0.5, zorder=2)
    unused = [x for x, v in zip(xs, values) if v is None]
    if unused:
        ax.plot(unused, [0.035 * top] * len(unused), "x", color=GREY, markersize=6, markeredgewidth=1.2, zorder=3,
                clip_on=False)
    every = max(1, math.ceil(len(values) * 34 / width_px))
    ax.set_xticks(xs[::every], [str(labels[i]) for i in range(0, len(values), every)])
    ax.tick_params(axis="x", length=0)
    ax.set_xlim(-0.5, n - 0.5)
    ax.set_ylim(0.0, top)
    ax.grid(True, axis="y", zorder=0)
    ax.set_axisbelow(True)
    ax.set_title(f"{title} ({unit})" if title else unit, loc="left", fontsize=7.5, pad=4)
    if sigma:
        ax.axhline(sigma, color=COLORS[0], linewidth=1.0, linestyle=(0, (5, 3)), zorder=3)
        ax.set_title(f"dashed: touch \u03c3 = {sigma:.3g} {unit}", loc="right", fontsize=7, color=COLORS[0], pad=4)


# -- the figures -------------------------------------------------------------------------------


def _length_digits(session: Session) -> int:
    return 3 + round(math.log10(session.units.length_to_mm))


def circle_figure(results: Results, pos_index: int, fit: Any, j: int, name: str) -> Figure:
    """Axis ``j`` of a positioner fit: its circle in the axis plane with the touches, and the residual bars."""
    s = results.session
    pos = s.positioners[pos_index]
    k = fit.axis_indices[j]
    a = fit.axes[j]
    L, ld = s.units.length, _length_digits(s)
    on_feature = [(i, p) for i, feat, p in axis_plane_touches(pos, fit, j, s) if feat == a.feature]
    idx = [i for i, _ in on_feature]
    local = apply(invert(a.frame), np.array([p for _, p in on_feature])) if on_feature else np.zeros((0, 3))
    rho = np.hypot(local[:, 0], local[:, 1])
    phi = np.arctan2(local[:, 1], local[:, 0])
    r = float(a.radius)
    dev = rho - r
    maxdev = float(np.max(np.abs(dev))) if len(dev) else 0.0
    factor = _nice_factor(0.25 * r / maxdev) if maxdev > 0 else 1.0
    W, H = PAGE_WIDTH_PX, 305
    deg = "\u00b0" if s.units.angle == "deg" else " rad"
    with _canvas(W, H) as fig:
        _title(fig, f"{fit.name} \u00b7 axis {k + 1} '{a.name}': circle in the axis plane, r = {r:.{ld}f} {L}", H)
        ax = _axes(fig, (58, 40, 215, 215), W, H)
        lim = 1.3 * r if r > 0 else 1.0
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.grid(True, zorder=0)
        ax.set_axisbelow(True)
        ax.set_xlabel(f"frame X ({L})", labelpad=2)
        ax.set_ylabel(f"frame Y ({L})", labelpad=2)
        t = np.linspace(0, 2 * np.pi, 181)
        ax.plot(r * np.cos(t), r * np.sin(t), color="#555555", linewidth=1.0)
        ax.plot([0], [0], "+", color="black", markersize=8, markeredgewidth=1.0)
        ax.plot([0, 0.45 * r], [0, 0], color="#888888", linewidth=0.8, linestyle=(0, (3, 2)))
        ax.annotate("X", (0.45 * r, 0), xytext=(2, 2), textcoords="offset points", fontsize=7, color="#666666")
        many = len(phi) > MAX_DRAWN_ONE_BY_ONE
        if many:
            _many_deviations(ax, phi, dev, r, factor)
        else:
            for i, (ph, d) in enumerate(zip(phi, dev)):
                c, sn = math.cos(ph), math.sin(ph)
                end = ((r + factor * d) * c, (r + factor * d) * sn)
                ax.plot([r * c, end[0]], [r * sn, end[1]], color=BAR, linewidth=1.6, solid_capstyle="butt")
                ax.plot([end[0]], [end[1]], "o", color=COLORS[0], markeredgecolor="white", markeredgewidth=0.6, markersize=5.5)
                t_i = pos.axes[k].touches[idx[i]]
                lab = f"{touch_label(t_i, idx[i])} ({float(t_i.joints[k]):g}{deg})"
                ha = "left" if c > 0.35 else ("right" if c < -0.35 else "center")
                ax.annotate(lab, end, xytext=(10 * c, 10 * sn), textcoords="offset points", fontsize=7, ha=ha, va="center",
                            annotation_clip=False)
        unlabelled = f"; {len(phi):,} touches, not labelled" if many else ""
        _note(fig, 8, 297, f"feature '{a.feature}'; radial deviations drawn \u00d7{factor:g}{unlabelled}", W, H)
        res = list(a.residuals)
        labels = [touch_label(t_, i) for i, t_ in enumerate(pos.axes[k].touches)]
        sig = [s.sigma(t_.alignment) for t_, v in zip(pos.axes[k].touches, res) if v is not None]
        bar_chart(_axes(fig, (370, 40, 255, 200), W, H), labels, res, L, float(np.mean(sig)) if sig else None, "residual", 255)
        _note(fig, 370, 275, f"RMS {a.rms:.{ld}f}, max {a.max:.{ld}f} {L} (3-D distance to the fit)", W, H)
        data = _svg(fig)
    return Figure(name, "svg", data, W, H, f"Positioner {fit.name}, axis '{a.name}': touches on the fitted circle and their residuals.")


def pair_figure(results: Results, q: Any, name: str) -> Figure:
    """Residual bars of a robot pair."""
    s = results.session
    pair = s.pairs[q.index]
    L, ld = s.units.length, _length_digits(s)
    W, H = PAGE_WIDTH_PX, 200
    with _canvas(W, H) as fig:
        _title(fig, f"Pair {q.master} \u2190 {q.slave} ({q.method}): residual of each touch", H)
        labels = [touch_label(t, i) for i, t in enumerate(pair.touches)]
        sig = [math.sqrt(2) * s.sigma(t.alignment) for t, v in zip(pair.touches, q.residuals) if v is not None]
        bar_chart(_axes(fig, (58, 40, 540, 120), W, H), labels, list(q.residuals), L, float(np.mean(sig)) if sig else None,
                  "residual", 540)
        _note(fig, 58, 192, f"RMS {q.rms:.{ld}f}, max {q.max:.{ld}f} {L}; the touch \u03c3 here is \u221a2 \u00d7 "
              "the per-pendant \u03c3 (each point is read on both pendants)", W, H)
        data = _svg(fig)
    return Figure(name, "svg", data, W, H, f"Pair {q.master}-{q.slave}: distance between each master point and the mapped slave point.")


def _cell_geometry(results: Results) -> tuple[list[tuple[str, np.ndarray]], list[np.ndarray], list[tuple[str, np.ndarray, np.ndarray, float, int]]]:
    """Robot bases, touches and positioner axis lines (label, origin, direction, radius, axis index) in the world."""
    s = results.session
    robots = [(r, results.frames[r]) for r in s.robots if r in results.frames]
    touches: list[np.ndarray] = []
    axes: list[tuple[str, np.ndarray, np.ndarray, float, int]] = []
    for p_i, fit in results.positioners:
        W = results.frames.get(fit.measured_by)
        if W is None:
            continue
        for axis in s.positioners[p_i].axes:
            touches += [apply(W, np.asarray(t.xyz, float)) for t in axis.touches if t.is_complete()]
        for j, a in enumerate(fit.axes):
            F = W @ a.frame
            axes.append((f"{fit.name} {a.name}", F[:3, 3], F[:3, 2], a.radius, j))
    for q in results.pairs:
        W = results.frames.get(q.master)
        if W is not None:
            touches += [apply(W, np.asarray(t.master, float)) for t in s.pairs[q.index].touches if t.is_complete()]
    return robots, touches, axes


def three_view_figure(results: Results, name: str) -> Figure | None:
    """XY, XZ and YZ projections of the cell in the world: robot bases, positioner axes, touches."""
    if not results.frames:
        return None
    L = results.session.units.length
    robots, touches, axes = _cell_geometry(results)
    pts = np.array([T[:3, 3] for _, T in robots] + [o for _, o, _, _, _ in axes] + touches).reshape(-1, 3)
    extent = float(np.max(np.ptp(pts, axis=0))) if len(pts) > 1 else 1.0
    extent = extent or 1.0
    tri = 0.09 * extent
    lo, hi = pts.min(axis=0) - tri, pts.max(axis=0) + tri
    tp = np.array(touches).reshape(-1, 3)
    W, H = PAGE_WIDTH_PX, 580
    views = (("XY (top view)", 0, 1, (55, 52)), ("XZ (front view)", 0, 2, (375, 52)), ("YZ (side view)", 1, 2, (55, 328)))
    with _canvas(W, H) as fig:
        _title(fig, f"The cell in the world frame ({results.world}'s base): three projections", H)
        for title, u, v, (bx, by) in views:
            bw, bh = 225, 210
            ax = _axes(fig, (bx, by, bw, bh), W, H)
            xl, yl = _equal_limits((lo[u], lo[v]), (hi[u], hi[v]), bw, bh, 0.06)
            ax.set_xlim(*xl)
            ax.set_ylim(*yl)
            ax.grid(True, zorder=0)
            ax.set_axisbelow(True)
            ax.set_xlabel(f"{'XYZ'[u]} ({L})", labelpad=2)
            ax.set_title(f"{title}: {'XYZ'[v]} ({L})", loc="left", fontsize=7.5, pad=4)
            if len(tp):
                # Thousands of vector markers make a slow, heavy SVG: many touches are drawn as a bitmap layer.
                ax.plot(tp[:, u], tp[:, v], "o", color="#9aa5b1", markersize=2.4, markeredgewidth=0,
                        rasterized=len(tp) > MAX_DRAWN_ONE_BY_ONE * 10)
            for _label, o, d, rad, j in axes:
                half = max(1.2 * rad, 0.07 * extent)
                a0, a1 = o - half * d, o + half * d
                ax.plot([a0[u], a1[u]], [a0[v], a1[v]], color=COLORS[3 + j % 3], linewidth=1.8)
                ax.plot([o[u]], [o[v]], "o", color=COLORS[3 + j % 3], markersize=4, markeredgewidth=0)
            px = bw / (xl[1] - xl[0])  # px per length unit, the same on both axes
            placed: list[tuple[float, float]] = []
            for r, T in robots:
                o = T[:3, 3]
                for c, col in enumerate(TRIAD_COLORS):
                    e = o + tri * T[:3, c]
                    ax.plot([o[u], e[u]], [o[v], e[v]], color=col, linewidth=1.5, solid_capstyle="butt")
                ax.plot([o[u]], [o[v]], "o", color="black", markersize=3.6, markeredgewidth=0)
                lx, ly = o[u] * px + 5, -o[v] * px + 12  # label position in px, y down
                while any(abs(lx - a_) < 8 * max(len(r), 1) + 8 and abs(ly - b_) < 11 for a_, b_ in placed):
                    ly += 11  # labels of bases that project onto each other go one under the other
                placed.append((lx, ly))
                ax.annotate(r, (o[u], o[v]), xytext=(0.75 * (lx - o[u] * px), -0.75 * (ly + o[v] * px)),
                            textcoords="offset points", fontsize=7.5, fontweight="bold", va="baseline")
        _legend(fig, axes, tri, L, W, H)
        data = _svg(fig)
    return Figure(name, "svg", data, W, H, "3-view projection of the cell (no 3-D picture was given).")


def _legend(fig: Any, axes: Sequence[tuple[str, Any, Any, float, int]], tri: float, L: str, W: int, H: int) -> None:
    """The 3-view figure's legend in the free fourth quadrant."""
    from matplotlib.lines import Line2D  # matplotlib is already loaded by _canvas

    items = [(c, f"robot base {n} axis") for c, n in zip(TRIAD_COLORS, "XYZ")]
    items += [(COLORS[3 + j % 3], f"axis line {label}") for label, _, _, _, j in axes]
    handles = [Line2D([], [], color=c, linewidth=1.8) for c, _ in items]
    handles.append(Line2D([], [], color="#9aa5b1", marker="o", linestyle="", markersize=3, markeredgewidth=0))
    texts = [t for _, t in items] + ["touches (positioner and\nmaster-side pair touches)"]
    fig.legend(handles, texts, loc="upper left", bbox_to_anchor=(380 / W, 1 - 335 / H), frameon=False, fontsize=7,
               title="Legend", title_fontproperties={"weight": "bold", "size": 7.5}, alignment="left")
    _note(fig, 385, 560, f"triad length {tri:.0f} {L}; axis lines drawn \u00b11.2 radius", W, H)
