"""Positioner plans: the joint values (rotary: deg; linear: mm across the travel) each axis block is touched at,
and their predicted uncertainty from a noise-free session run through the normal fit."""
from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from core.calibration.positioner import calibrate_positioner
from core.errors import CalibrationError
from core.geometry.covariance import point_sigma, rotation_sigma
from core.geometry.transforms import perpendicular_basis, rotation_about_line, unit
from core.model.session import Axis, Positioner, Session, Touch, Units
from core.note import Note

from .layout import DEG, PositionerLayout


@dataclass(frozen=True)
class AxisPlan:
    """Touches of one axis block: the joint values (deg; mm across the travel of a linear axis) at which its feature(s) are touched.

    ``radius`` (mm) overrides the layout's feature distance from the axis
    (for a linear axis: the features' distance from its drawing line);
    ``features`` > 1 touches that many features, spread evenly around the axis,
    at every joint value.
    """

    angles: tuple[float, ...]
    radius: float | None = None
    features: int = 1


@dataclass(frozen=True)
class PositionerPlan:
    """A touch pattern for a positioner: one :class:`AxisPlan` per axis and the touch sigma (mm)."""

    name: str
    axes: tuple[AxisPlan, ...]
    sigma: float = 0.1

    def describe(self, layout: PositionerLayout | None = None) -> str:
        """``'4 over 90 deg; 5 over 1000 mm; sigma 0.1 mm'`` (mm for the linear axes of ``layout``)."""
        parts = []
        for k, a in enumerate(self.axes):
            span = (max(a.angles) - min(a.angles)) if a.angles else 0.0
            extra = f", r {a.radius:g}" if a.radius is not None else ""
            extra += f", {a.features} features" if a.features > 1 else ""
            unit_ = "mm" if layout is not None and layout.linear(k) else "deg"
            parts.append(f"{len(a.angles)} over {span:g} {unit_}{extra}")
        return "; ".join(parts) + f"; sigma {self.sigma:g} mm"


@dataclass(frozen=True)
class PositionerPrediction:
    """Predicted 1-sigma of every result of a positioner plan (mm and deg)."""

    name: str
    description: str
    axes: tuple[dict[str, float], ...]  # per axis: origin_across, origin_along, direction (deg), radius
    axis_names: tuple[str, ...]
    link_length: float | None = None
    axis_angle: float | None = None  # deg
    frame: dict[str, float] = field(default_factory=dict)  # axis-1 frame: rotation (deg), translation (mm)
    touches: int = 0

    def rows(self) -> list[tuple[str, float | None]]:
        """(label, value) for a side-by-side table."""
        out: list[tuple[str, float | None]] = [(Note("touches"), float(self.touches))]
        for name, s in zip(self.axis_names, self.axes):
            out += [(Note("{0} origin across (mm)", name), s.get("origin_across")),
                    (Note("{0} origin along (mm)", name), s.get("origin_along")),
                    (Note("{0} direction (deg)", name), s.get("direction"))]
            out += [(Note("{0} scale", name), s["scale"])] if "scale" in s else [(Note("{0} radius (mm)", name), s.get("radius"))]
        if self.link_length is not None:
            out += [(Note("link length (mm)"), self.link_length), (Note("axis angle (deg)"), self.axis_angle)]
        if self.frame:
            out += [(Note("frame rotation (deg)"), self.frame.get("rotation")),
                    (Note("frame translation (mm)"), self.frame.get("translation"))]
        return out

    def to_dict(self) -> dict:
        return {"name": self.name, "description": self.description, "touches": self.touches,
                "axes": {n: dict(s) for n, s in zip(self.axis_names, self.axes)},
                "link_length": self.link_length, "axis_angle": self.axis_angle, "frame": dict(self.frame)}


Block = list[tuple[tuple[float, ...], str]]  # (joint values in deg, mm for linear axes; feature name) per touch


def plan_blocks(layout: PositionerLayout, plan: PositionerPlan) -> tuple[PositionerLayout, list[Block]]:
    """The layout (with the plan's features added) and the touch blocks a plan produces.

    Axis ``k``'s touches are at joint value ``angle`` on axis k and 0 on the
    others, as in the paper's protocol.  A linear axis' values are distances
    (mm) across its travel.
    """
    n = len(layout.axis_names)
    if len(plan.axes) != n:
        raise CalibrationError(Note("plan '{0}' has {1} axis entries, the layout has {2} axes", plan.name, len(plan.axes), n))
    feats = dict(layout.features)
    blocks: list[Block] = []
    for k, ap in enumerate(plan.axes):
        ref = layout.feature_of_axis(k)
        u = unit(layout.directions[k])
        if ref is not None:
            home = layout.features[ref][1]
            o = layout.foot(k, home)
            radial = home - o
            r0 = float(np.linalg.norm(radial))
            d = radial / r0 if r0 > 1e-9 else perpendicular_basis(u)[0]
        else:
            o, d, r0 = layout.points[k], perpendicular_basis(u)[0], 100.0
        r = ap.radius if ap.radius is not None else r0
        if not (r > 0 or (layout.linear(k) and r == 0)):  # a linear axis' feature may sit on its drawing line
            raise CalibrationError(Note("plan '{0}': axis '{1}' feature radius must be positive, got {2:g}", plan.name, layout.axis_names[k], r))
        names = []
        for m in range(max(1, ap.features)):
            dm = rotation_about_line(np.zeros(3), u, 2 * math.pi * m / max(1, ap.features))[:3, :3] @ d
            name = f"{layout.axis_names[k]}:plan{m + 1}"
            feats[name] = (k, o + r * dm)
            names.append(name)
        block: Block = []
        for a in ap.angles:
            q = [0.0] * n
            q[k] = float(a)
            block += [(tuple(q), name) for name in names]
        blocks.append(block)
    return layout.replaced(features=feats), blocks


def synthetic_positioner(layout: PositionerLayout, blocks: Sequence[Block], sigma: float, fit: str = "known_angles",
                         alignment: str = "laser") -> tuple[Positioner, Session]:
    """The noise-free session (mm, deg) a set of touch blocks would produce on ``layout``."""
    axes = []
    to_model = np.array([1.0 if layout.linear(k) else DEG for k in range(len(layout.axis_names))])
    for k, block in enumerate(blocks):
        xyz: list[list[float]] = [[]] * len(block)
        for f in dict.fromkeys(f for _, f in block):  # one batch per feature, in the block's order
            rows = [i for i, (_, g) in enumerate(block) if g == f]
            q = np.array([[float(v) for v in block[i][0]] for i in rows]).reshape(len(rows), -1)
            for i, x in zip(rows, layout.locate_many(f, q * to_model).tolist()):
                xyz[i] = x
        touches = [Touch(list(q), xyz[i], alignment=alignment, label=f"{layout.axis_names[k]}{i + 1}", feature=f)
                   for i, (q, f) in enumerate(block)]
        axes.append(Axis(layout.axis_names[k], touches, type="linear" if layout.linear(k) else "rotary"))
    pos = Positioner(layout.name, "robot", axes, fit=fit)
    session = Session(robots=["robot"], units=Units("mm", "deg"), touch_sigma={alignment: float(sigma)}, positioners=[pos])
    return pos, session


def predict_blocks(layout: PositionerLayout, blocks: Sequence[Block], sigma: float, name: str = "plan",
                   description: str = "", fit: str = "known_angles") -> PositionerPrediction:
    """Predicted sigma (mm, deg) of the touch blocks ``blocks`` on ``layout``.

    Raises
    ------
    CalibrationError
        If the blocks cannot determine an axis (too few joint values, ...).
    """
    if not sigma > 0:
        raise CalibrationError(Note("plan '{0}': touch sigma must be positive, got {1:g}", name, sigma))
    pos, session = synthetic_positioner(layout, blocks, sigma, fit)
    result, errors, _ = calibrate_positioner(pos, session, "plan")
    if errors or result is None:
        raise CalibrationError(Note("plan '{0}': {1}", name, errors[0].message if errors else Note("cannot be solved")))
    if len(result.axes) != len(blocks):
        raise CalibrationError(Note("plan '{0}': only {1} of {2} axes can be solved", name, len(result.axes), len(blocks)))
    if not result.axes[0].sigma:
        raise CalibrationError(Note("plan '{0}': fit '{1}' reports no uncertainty", name, fit))
    axes = tuple({k: (v / DEG if k == "direction" else v) for k, v in a.sigma.items()} for a in result.axes)
    frame: dict[str, float] = {}
    if result.frame_covariances:
        C = result.frame_covariances[0]
        frame = {"rotation": rotation_sigma(C) / DEG,
                 "translation": point_sigma(C, result.axes[0].origin)}
    ll = result.sigma.get("link_length")
    ang = result.sigma.get("axis_angle")
    return PositionerPrediction(name, description, axes, tuple(a.name for a in result.axes), ll,
                                None if ang is None else ang / DEG, frame, sum(len(b) for b in blocks))


def predict_positioner(layout: PositionerLayout, plan: PositionerPlan) -> PositionerPrediction:
    """Predicted sigma of a positioner plan on a layout (see :func:`plan_blocks`)."""
    lay, blocks = plan_blocks(layout, plan)
    return predict_blocks(lay, blocks, plan.sigma, plan.name, plan.describe(layout))


def block_touches(pos: Positioner, k: int) -> list[Touch]:
    """The touches of axis ``k`` that :func:`blocks_of` takes: enabled, complete, a joint value for every axis."""
    return [t for t in pos.axes[k].touches if t.enabled and t.is_complete() and len(t.joints) == len(pos.axes)]


def blocks_of(pos: Positioner, session: Session) -> list[Block]:
    """The enabled, complete touches of a session's positioner as blocks (joints in deg; mm for linear axes)."""
    to_deg = session.units.angle_to_rad / DEG
    f = [session.units.length_to_mm if a.linear else to_deg for a in pos.axes]
    return [[(tuple(float(v) * fk for v, fk in zip(t.joints, f)), pos.feature_of(k, t)) for t in block_touches(pos, k)]
            for k in range(len(pos.axes))]
