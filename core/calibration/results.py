"""The results of solving a session: every fit, the cell's frames, and what later stages add.

:class:`Results` is a frozen value.  The calibration stages fill every field
when :func:`core.solve.solve` builds it; a later stage adds its part through a
method that returns a copy (:meth:`Results.with_diagnostics`), never by
mutating it.  :meth:`Results.to_dict` is the results document (primitives
only, lengths and angles in session units).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

from core.calibration.network import LoopReport, NetworkFit, loops_to_dict, network_to_dict
from core.calibration.pairs import PairFit
from core.calibration.positioner import PositionerFit
from core.calibration.track import TrackFit
from core.errors import Problem
from core.geometry.covariance import adjoint, point_sigma, rotation_sigma
from core.geometry.transforms import Transform, as_list
from core.model.session import Session


class DocumentSection(Protocol):
    """A later stage's result that writes its own section of the results document.

    :class:`core.analysis.diagnostics.Diagnostics` is one; it is named by this
    protocol because the analysis layer sits above the calibration layer.
    """

    def to_dict(self, results: Any = None) -> dict[str, Any]: ...


RESULTS_FORMAT = "basecal-results"
RESULTS_VERSION = 1


@dataclass(frozen=True)
class Results:
    """Everything solved from a session (lengths in session units, angles in rad)."""

    session: Session
    positioners: tuple[tuple[int, PositionerFit], ...]  # (session index, fit)
    pairs: tuple[PairFit, ...]
    frames: dict[str, Transform]  # robots and positioners (axis-1 frame) in the world
    frames_cov: dict[str, NDArray[np.float64]]
    world: str | None
    errors: tuple[Problem, ...] = ()
    warnings: tuple[Problem, ...] = ()
    network: NetworkFit | None = None  # the joint fit, when the cell has redundancy
    loops: LoopReport | None = None  # the loop closures, when the cell has redundancy
    diagnostics: DocumentSection | None = None  # core.analysis.diagnostics.Diagnostics, see with_diagnostics
    tracks: tuple[TrackFit, ...] = ()  # robots on tracks (their frames are their bases at track zero)

    def track(self, robot: str) -> TrackFit | None:
        """The track fit of ``robot`` (None when it is not on a solved track)."""
        return next((t for t in self.tracks if t.robot == robot), None)

    def frame_at(self, name: str, track: float = 0.0) -> Transform:
        """``name``'s frame in the world; for a robot on a track, at track value ``track`` (length unit)."""
        fit = self.track(name)
        if fit is None:
            if track != 0.0:
                raise KeyError(f"'{name}' is not on a solved track")
            return self.frames[name]
        return fit.base_at(self.frames[name], track)

    def frame_cov_at(self, name: str, track: float = 0.0) -> NDArray[np.float64]:
        """Covariance (6x6, left perturbation in the world) of :meth:`frame_at`: the track's travel uncertainty included.

        The frame's covariance at track zero (tree or joint fit) plus the
        travel's, with their correlation: from the joint fit
        (:meth:`core.calibration.network.NetworkFit.track_cov`), or in a tree
        from the pair the travel was fitted with
        (:meth:`core.calibration.track.TrackFit.covariance_at`).
        """
        fit = self.track(name)
        cov0 = self.frames_cov.get(name, np.zeros((6, 6)))
        if fit is None:
            if track != 0.0:
                raise KeyError(f"'{name}' is not on a solved track")
            return cov0
        cross = None
        pair = next((p for p in self.pairs if p.index == fit.pair), None) if fit.pair is not None else None
        net = self.network
        if net is not None and name in net.track_cross and name in net.order and self.world in net.order:
            cross = net.track_cov(name, name, self.world)  # the joint fit's own correlation
        elif fit.cross is not None and pair is not None and pair.slave == name and name != self.world and pair.master in self.frames:
            cross = adjoint(self.frames[pair.master]) @ fit.cross
        return fit.covariance_at(self.frames[name], cov0, track, cross)

    def with_diagnostics(self, diagnostics: DocumentSection) -> Results:
        """These results with the diagnostics of a later stage (:func:`core.analysis.diagnostics.diagnose`).

        Results are frozen: this returns a copy (``dataclasses.replace``) and
        leaves ``self`` as it is.
        """
        return replace(self, diagnostics=diagnostics)

    @property
    def ok(self) -> bool:
        return not self.errors

    @property
    def left_out(self) -> frozenset[str]:
        """Session paths of the touches the positioner, pair and track fits left out (a gross slip: they keep their residual)."""
        return (frozenset(w for _, p in self.positioners for w in p.left_out) | {w for q in self.pairs for w in q.left_out}
                | {w for t in self.tracks for w in t.left_out})

    def positioner(self, name: str, measured_by: str | None = None) -> PositionerFit:
        for _, p in self.positioners:
            if p.name == name and (measured_by is None or p.measured_by == measured_by):
                return p
        raise KeyError(f"positioner '{name}' was not solved")

    def pair(self, master: str, slave: str) -> PairFit:
        for p in self.pairs:
            if (p.master, p.slave) == (master, slave):
                return p
        raise KeyError(f"pair {master}-{slave} was not solved")

    def to_dict(self) -> dict[str, Any]:
        """The results document (JSON/YAML-ready primitives), lengths and angles in session units."""
        s = self.session
        ang = 1.0 / s.units.angle_to_rad  # rad -> session angle unit
        doc: dict[str, Any] = {
            "format": RESULTS_FORMAT, "version": RESULTS_VERSION, "session": s.name,
            "units": {"length": s.units.length, "angle": s.units.angle}, "world": self.world,
            "positioners": [], "pairs": [], "frames": {}, "frames_sigma": {},
        }
        for idx, p in self.positioners:
            axes = []
            for a in p.axes:
                ad = {"name": a.name, "origin": a.origin.tolist(), "direction": a.direction.tolist(),
                      "frame": as_list(a.frame), "radius": a.radius, "rms": _f(a.rms), "max": _f(a.max),
                      "residuals": list(a.residuals)}
                if a.linear:  # the line position of a linear axis is not observable: origin = feature at joint zero
                    del ad["radius"]
                    ad.update(type="linear", scale=a.scale, origin_is="feature at joint zero (a linear axis' line is not observable)")
                if a.sigma:
                    ad["sigma"] = {k: (v * ang if k == "direction" else v) for k, v in a.sigma.items()}
                axes.append(ad)
            pd: dict[str, Any] = {"name": p.name, "measured_by": p.measured_by, "fit": p.fit, "axes": axes}
            if p.link_length is not None:
                pd.update(link_length=p.link_length, axis_angle=p.axis_angle * ang, common_normal=p.common_normal)
            elif p.axis_angle is not None:
                pd.update(axis_angle=p.axis_angle * ang)
            if p.sigma:
                pd["sigma"] = {k: (v * ang if k == "axis_angle" else v) for k, v in p.sigma.items()}
            pd["tcp"] = as_list(p.tcp)
            session_pos = s.positioners[idx]
            if session_pos.nominal:
                pd["nominal"] = {}
                for key, nominal in session_pos.nominal.items():
                    actual = {"link_length": p.link_length, "axis_angle": None if p.axis_angle is None else p.axis_angle * ang,
                              "common_normal": p.common_normal}.get(key)
                    entry: dict[str, Any] = {"nominal": nominal}
                    if actual is not None:
                        entry["deviation"] = actual - nominal
                    pd["nominal"][key] = entry
            if p.chi2 is not None:
                pd["chi2"], pd["dof"] = p.chi2, p.dof
            if p.left_out:  # touches left out of the fit (a gross slip), by session path; their residuals are listed
                pd["left_out"] = list(p.left_out)
            doc["positioners"].append(pd)
        for q in self.pairs:
            doc["pairs"].append({
                "master": q.master, "slave": q.slave, "method": q.method, "transform": as_list(q.transform),
                "rms": _f(q.rms), "max": _f(q.max), "residuals": list(q.residuals),
                "sigma": {"rotation": q.sigma["rotation"] * ang, "translation": q.sigma["translation"]},
                "chi2": q.chi2, "dof": q.dof, **({"left_out": list(q.left_out)} if q.left_out else {}),
            })
        for name, T in self.frames.items():
            doc["frames"][name] = as_list(T)
            cov = self.frames_cov.get(name)
            if cov is not None:
                doc["frames_sigma"][name] = {
                    "rotation": rotation_sigma(cov) * ang,
                    "translation": point_sigma(cov, T[:3, 3]),
                }
        if self.tracks:
            doc["tracks"] = [track_to_dict(t, self.frames.get(t.robot), ang) for t in self.tracks]
        doc["warnings"] = [{"code": w.code or "warning", "where": w.where, "message": w.message} for w in self.warnings]
        doc["errors"] = [{"where": e.where, "message": e.message} for e in self.errors]
        if self.loops is not None:
            doc["loops"] = loops_to_dict(self.loops, ang)
        if self.network is not None:
            doc["network"] = network_to_dict(self.network, ang)
        if self.diagnostics is not None:
            doc["diagnostics"] = self.diagnostics.to_dict(self)
        return doc


def track_to_dict(t: TrackFit, base0: Transform | None, ang: float) -> dict[str, Any]:
    """A track in the results document: travel in the robot's base and, once placed, in the world."""
    sg = t.sigma
    d: dict[str, Any] = {"robot": t.robot, "source": t.source, "direction_in_robot": t.direction.tolist(), "scale": t.scale,
                         "sigma": {"direction": sg["direction"] * ang, "scale": sg["scale"]}, "residuals": list(t.residuals),
                         "note": "the robot's frame is its base at track zero; the track's line position is not observable"}
    if t.left_out:  # own touches left out of the fit (a gross slip), by session path
        d["left_out"] = list(t.left_out)
    if base0 is not None:
        d["direction_in_world"] = unit_list(t.travel_in(base0))
        d["base_at_track_zero"] = as_list(base0)
    return d


def unit_list(v: NDArray[np.float64]) -> list[float]:
    return (v / np.linalg.norm(v)).tolist()


def _f(v: float) -> float | None:
    return None if v is None or not math.isfinite(v) else float(v)
