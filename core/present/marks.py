"""Where one more touch is asked for: the touch or point to mark in the 3-D scene (no Qt).

Three offers ask the operator for one more touch, and the panels show each as a
text and a button:

* a verdict that names several suspects asks for the touch that tells which
  (:attr:`core.analysis.verdict.CalibrationVerdict.telling`): one more touch of
  a positioner axis at a joint value, or one more pair point;
* a consistent pair whose points lie in one plane, so that a tens digit typed
  normal to it would pass unseen, is offered one more point off that plane
  (the ``hidden_slip`` geometry warning: :func:`offered_point`);
* in the guided mode, a positioner whose touches agree but could not name a
  typo (the paper's 4 per axis: the ``unnamed_slip`` warning) is offered one
  more touch that would (:func:`offered_touch`).

The guided mode also asks for each touch of its plan in turn: the row of the
step it shows, until its reading is typed.

:func:`wanted_touches` lists the first two as :class:`Wanted` (the guided mode
adds its own); :func:`wanted_position` says where each one is.  A pair's point
is where it was suggested (in the master's base).  A positioner's touch is
where its fit puts the axis' feature at that joint value (paper eq. 8).  The
other joints take the values of the axis' first touch, as in the row that the
button adds; a row's are its own.  The fit is the one on screen, and a slip may
drag it, so the mark is only as close as that fit: it shows where to jog, and
the readings typed are what the pendant shows there.
:func:`core.present.scene.build_scene` draws each one as a target with a
label.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from core.analysis.geometry_warnings import GeometryWarning, joint_text
from core.errors import CalibrationError
from core.geometry.transforms import Vector3
from core.model.paths import SessionPath
from core.model.session import Session
from core.note import Note
from core.solve import Results

__all__ = ["Wanted", "offered_point", "offered_touch", "wanted_position", "wanted_touches"]

BAD = ("inconsistent", "failed")


@dataclass(frozen=True)
class Wanted:
    """One more touch asked for: of positioner axis ``where`` (``positioners[i].axes[k]``) at ``joint`` (deg); the
    touch of row ``where`` (``positioners[i].axes[k].touches[j]``: its readings still to type, at its joint
    values); or of pair ``where`` (``pairs[q]``) at ``point`` (the master's base, session length unit)."""

    where: str
    joint: float | None = None
    point: tuple[float, float, float] | None = None

    @property
    def owner(self) -> str:
        """The positioner or pair it is asked for (``positioners[i]``, ``pairs[q]``; '' when ``where`` is no path)."""
        try:
            path = SessionPath.parse(self.where)
        except ValueError:
            return ""
        if path.positioner is not None:
            return str(SessionPath(positioner=path.positioner))
        return str(SessionPath(pair=path.pair)) if path.pair is not None else ""


def offered_point(session: Session, diagnostics: Any, q: int) -> GeometryWarning | None:
    """The hidden-slip warning whose point pair ``q`` is offered: only once every enabled point is typed and while
    the pair is not inconsistent (an inconsistent pair's verdict asks for the point that tells which); else None."""
    if diagnostics is None or not 0 <= q < len(session.pairs):
        return None
    if any(t.enabled and not t.is_complete() for t in session.pairs[q].touches):
        return None
    where = str(SessionPath(pair=q))
    if any(v.where == where and v.state in BAD for v in diagnostics.verdicts):
        return None
    return next((w for w in diagnostics.warnings if w.where == where and w.code == "hidden_slip" and w.further_point), None)


def offered_touch(session: Session, diagnostics: Any, p: int) -> tuple[int, float] | None:
    """(axis, joint value in deg) of the one more touch positioner ``p`` is offered, once every enabled touch is
    typed: when its verdict is inconsistent or failed, the touch that tells which suspect is off (the verdict's
    telling; None when there is none); while its touches agree, the unnamed-slip warning's further touch (one that
    would name a typo the paper's 4 touches per axis cannot); else None.  The guided mode offers it."""
    if diagnostics is None or not 0 <= p < len(session.positioners):
        return None
    pos = session.positioners[p]
    if any(t.enabled and not t.is_complete() for a in pos.axes for t in a.touches):
        return None
    where = str(SessionPath(positioner=p))
    verdict = next((v for v in diagnostics.verdicts if v.where == where), None)
    if verdict is not None and verdict.state in BAD:
        told = verdict.telling
        k = SessionPath.parse(told.axis).axis if told is not None and told.axis is not None else None
        return None if k is None or told.joint is None else (k, told.joint)
    for w in diagnostics.warnings:
        path = SessionPath.parse(w.where) if w.code == "unnamed_slip" and w.further_touch is not None else None
        if path is not None and path.positioner == p and path.axis is not None and path.axis < len(pos.axes):
            return path.axis, w.further_touch
    return None


def wanted_touches(session: Session, diagnostics: Any) -> tuple[Wanted, ...]:
    """Every touch ``diagnostics`` ask for: the verdicts' telling touches, then the pairs' offered points (the
    guided mode adds its own step or :func:`offered_touch`: ``calib_gui.tabs.guided``)."""
    if diagnostics is None:
        return ()
    out = [Wanted(v.telling.axis or v.where, v.telling.joint, v.telling.point)
           for v in diagnostics.verdicts if v.state in BAD and v.telling is not None]
    for q in range(len(session.pairs)):
        w = offered_point(session, diagnostics, q)
        if w is not None:
            out.append(Wanted(w.where, point=w.further_point))
    return tuple(out)


def wanted_position(session: Session, results: Results, wanted: Wanted) -> tuple[str, Vector3, Note] | None:
    """(the robot whose base it is in, where, its label) of ``wanted``: a pair's point in the master's base, a
    positioner's touch in its measuring robot's base; None when it cannot be placed (the axis or pair is gone
    or not solved, the axis has no complete touch to take the other joints from, the row's joint values are not
    all typed)."""
    try:
        path = SessionPath.parse(wanted.where)
    except ValueError:
        return None
    if path.pair is not None:
        if path.pair >= len(session.pairs) or wanted.point is None:
            return None
        return session.pairs[path.pair].master, np.asarray(wanted.point, float), Note("touch here")
    if path.positioner is None or path.axis is None or path.positioner >= len(session.positioners):
        return None
    pos = session.positioners[path.positioner]
    fit = dict(results.positioners).get(path.positioner)
    if fit is None or path.axis >= len(pos.axes):
        return None
    axis = pos.axes[path.axis]
    factors = np.asarray(pos.joint_factors(session.units))
    if path.touch is not None:  # a row: at its own joint values
        row = axis.touches[path.touch] if path.touch < len(axis.touches) else None
        if row is None or len(row.joints) != len(pos.axes) or not all(isinstance(v, (int, float)) and math.isfinite(v) for v in row.joints):
            return None
        feature: str | None = pos.feature_of(path.axis, row)
        q = np.asarray(row.joints, float) * factors
        text = Note("touch {0} here", row.label) if row.label else Note("touch here")
    else:
        if axis.linear or wanted.joint is None:  # a telling touch is a joint angle (further_touch: rotary axes only)
            return None
        ref = next((t for t in axis.touches if t.is_complete() and len(t.joints) == len(pos.axes)), None)
        feature = pos.feature_of(path.axis, ref) if ref is not None else None
        q = np.asarray(ref.joints, float) * factors if ref is not None else np.zeros(len(pos.axes))
        q[path.axis] = math.radians(wanted.joint)
        text = Note("touch at {0} {1}", axis.name, joint_text(wanted.joint, session))
    home = fit.features.get(feature) if feature is not None else None
    if home is None:
        return None
    q[_feature_link(pos, feature, path.axis) + 1:] = 0.0  # the axes beyond the feature's link do not move it
    H = np.eye(4)
    H[:3, 3] = home
    try:
        xyz = fit.forward_kinematics(q, tcp=H)[:3, 3]
    except CalibrationError:  # another axis at a non-zero joint value is not fitted
        return None
    return pos.measured_by, xyz, text


def _feature_link(pos: Any, feature: str, k: int) -> int:
    """The link ``feature`` is fixed to, as the fit takes it (:func:`core.calibration.positioner.feature_links`: the
    highest axis whose value varies among its typed touches), and at least axis ``k``, whose touch is asked for."""
    n = len(pos.axes)
    rows = [t.joints for i, a in enumerate(pos.axes) for t in a.touches
            if t.enabled and t.is_complete() and len(t.joints) == n and pos.feature_of(i, t) == feature]
    q = np.asarray(rows, float).reshape(len(rows), n)
    varying = [j for j in range(n) if len(rows) and np.ptp(q[:, j]) > 1e-9]
    return max([k, *varying])
