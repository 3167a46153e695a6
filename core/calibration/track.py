"""Robots on tracks: a linear 7th axis carrying a robot's base.

A robot on a track at track value ``t`` (session length unit) has its base at
``T(t) = Trans(t d_W) T0``: ``T0`` is its base at track zero and ``d_W`` the
track's travel per unit of track value in the world (direction ``d_W / |d_W|``,
scale ``|d_W|``: 1 for an exact track encoder).  In the robot's own base at
track zero the travel is ``d = R0^T d_W``; a point read by the robot at track
value ``t`` is at ``x + t d`` in its base at track zero.

* Track touches (the robot touching one fixed point at several track values)
  determine ``d``: ``x_i = P - t_i d`` (:func:`fit_track`, linear least squares).
* Pair touches whose slave rides a track record its track value
  (``PairTouch.track``): the slave base at track zero in the master's base and
  ``d`` are one maximum-likelihood fit (:func:`calibrate_track_pair`) over the
  pair touches and the track's own touches,
  ``m_k = R0 (s_k + t_k d) + p0``; its covariance is the inverse of the
  weighted Gauss-Newton normal matrix (Cramer-Rao bound at the solution).

A track's line position is not observable (a translation is the same along
every parallel line): only its direction and scale are reported.
"""
from __future__ import annotations

from collections.abc import Collection, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.spatial.transform import Rotation

from core.calibration.pairs import PairFit, calibrate_pair, usable_touches
from core.calibration.track_rows import TrackedPairRows, line_fit, residuals_jacobian, robust_line
from core.errors import CalibrationError, Problem
from core.geometry.covariance import point_sigma, rotation_sigma, trace_sigma
from core.geometry.transforms import Transform, Vector3, make_transform, unit
from core.model.session import Pair, Session, Track
from core.note import Note

MIN_TRACK_TOUCHES = 3


@dataclass(frozen=True)
class TrackFit:
    """A robot's track: travel per unit of track value in the robot's base at track zero.

    ``covariance`` is that of ``travel`` (3x3).  ``sigma``: ``direction`` (rad)
    and ``scale`` (1-sigma).  ``residuals`` per track touch (file order; None =
    not used) of the fit that produced it; ``source`` says which touches.
    """

    robot: str
    travel: Vector3
    covariance: NDArray[np.float64]
    residuals: tuple[float | None, ...] = ()
    source: str = "track touches"
    point: Vector3 | None = None  # the fixed point touched, in the robot's base at track zero
    cross: NDArray[np.float64] | None = None  # (6, 3): covariance of the pair's (omega, v) (master's base) with travel
    pair: int | None = None  # session index of the pair fitted together with the travel (``cross``)
    left_out: tuple[str, ...] = ()  # session paths of the own touches its robust fit left out (residuals still reported)

    @property
    def scale(self) -> float:
        return float(np.linalg.norm(self.travel))

    @property
    def direction(self) -> Vector3:
        return unit(self.travel)

    @property
    def sigma(self) -> dict[str, float]:
        return travel_sigma(self.travel, self.covariance)

    def base_at(self, base0: Transform, track: float) -> Transform:
        """The robot's base at track value ``track`` given its base ``base0`` at track zero (any frame)."""
        T = np.array(base0, dtype=np.float64, copy=True)
        T[:3, 3] += track * (T[:3, :3] @ self.travel)
        return T

    def travel_in(self, base0: Transform) -> Vector3:
        """The travel per unit of track value in the frame of ``base0`` (e.g. the world)."""
        return np.asarray(base0)[:3, :3] @ self.travel

    def covariance_at(self, base0: Transform, cov0: NDArray[np.float64], track: float,
                      cross: NDArray[np.float64] | None = None) -> NDArray[np.float64]:
        """Covariance (6x6, left perturbation ``(omega, v)`` in ``base0``'s frame) of the base at ``track``.

        First order: ``T(t) = [R0, p0 + t R0 d]``.  A left perturbation of the
        base at track zero moves ``T(t)`` by the same ``(omega, v)`` (the travel
        turns with the base); an error ``dd`` of the travel adds ``v += t R0 dd``.
        So ``C(t) = C0 + J C_d J^T + J X^T + X J^T`` with ``J = [0; t R0]``
        (6x3), ``C_d`` = :attr:`covariance` and ``X`` (6x3) the covariance of
        the base at track zero with the travel (``cross``, in the same frame;
        zero when not given).
        """
        J = np.zeros((6, 3))
        J[3:] = track * np.asarray(base0)[:3, :3]
        C = np.asarray(cov0, dtype=np.float64) + J @ self.covariance @ J.T
        if cross is not None:
            C = C + J @ cross.T + cross @ J.T
        return 0.5 * (C + C.T)


def travel_sigma(travel: Vector3, cov: NDArray[np.float64]) -> dict[str, float]:
    """1-sigma of the direction (rad, across it) and the scale of a travel vector with covariance ``cov``."""
    s = float(np.linalg.norm(travel))
    u = travel / s
    P = np.eye(3) - np.outer(u, u)
    return {"direction": trace_sigma(P @ cov @ P) / s, "scale": float(np.sqrt(max(u @ cov @ u, 0.0)))}


def _track_rows(track: Track, session: Session, where: str) -> tuple[list[int], list[Problem]]:
    used, warnings = [], []
    for i, t in enumerate(track.touches):
        if not t.enabled:
            continue
        if not t.is_complete():
            warnings.append(Problem(f"{where}.touches[{i}]", Note("touch is incomplete and was left out of the fit"), "incomplete_touch"))
            continue
        used.append(i)
    return used, warnings


def fit_track(track: Track, session: Session, where: str, robust: bool = True, leave_out: Collection[str] = ()
              ) -> tuple[TrackFit | None, list[Problem], list[Problem]]:
    """The travel of ``track`` from its touches of one fixed point; returns (fit or None, errors, warnings).

    A weighted linear least-squares fit of ``x_i = P - t_i d``; when it fails
    its chi-square test and ``robust`` (the default), the fit without the one
    touch whose removal leaves the rest consistent
    (:func:`core.calibration.track_rows.robust_line`), or without the one touch
    of ``leave_out`` (session paths: the one the diagnostics name), when there
    is one: a mistyped touch keeps its full residual instead of dragging the travel.
    """
    used, warnings = _track_rows(track, session, where)
    if len(used) < MIN_TRACK_TOUCHES:
        return None, [Problem(where, Note("track of robot '{0}' needs at least {1} enabled touches, got {2}", track.robot, MIN_TRACK_TOUCHES, len(used)))], warnings
    q = np.array([track.touches[i].track for i in used], float)
    if np.ptp(q) < 1e-9:
        return None, [Problem(where, Note("all touches of the track of robot '{0}' are at one track value ({1:g} {2}): the track must move "
                                          "between touches", track.robot, q[0], session.units.length))], warnings
    x = np.array([track.touches[i].xyz for i in used], float)
    w = 1.0 / np.array([session.sigma(track.touches[i].alignment) for i in used])
    named = _only_named([f"{where}.touches[{i}]" for i in used], leave_out) if leave_out else None
    P, d, keep = robust_line(q, x, w, named) if robust else (*line_fit(q, x, w), np.ones(len(q), bool))
    res = np.linalg.norm(x - (P - q[:, None] * d), axis=1)
    A = np.column_stack([np.ones(int(keep.sum())), -q[keep]]) * w[keep, None]
    cov = np.linalg.inv(A.T @ A)[1, 1] * np.eye(3)
    values = dict(zip(used, res.tolist()))
    left_out = tuple(f"{where}.touches[{i}]" for i, k in zip(used, keep) if not k)
    return TrackFit(track.robot, d, cov, tuple(values.get(i) for i in range(len(track.touches))), "track touches", P,
                    left_out=left_out), [], warnings


def pair_readings(pair: Pair, rows: Sequence[int]) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Master and slave readings (K, 3) of the touches ``rows`` of ``pair``, and their track values (0 where none)."""
    m = np.array([pair.touches[i].master for i in rows], float).reshape(-1, 3)
    s = np.array([pair.touches[i].slave for i in rows], float).reshape(-1, 3)
    return m, s, np.array([pair.touches[i].track or 0.0 for i in rows], float)


def pair_uses_track(pair: Pair) -> bool:
    """True when any of the pair's touches records the slave's track value."""
    return any(t.track is not None for t in pair.touches)


def calibrate_track_pair(pair: Pair, session: Session, where: str, index: int = 0, robust: bool = True,
                         leave_out: Collection[str] = ()) -> tuple[PairFit | None, TrackFit | None, list[Problem], list[Problem]]:
    """Fit a pair whose slave rides a track: (pair fit at track zero, track fit, errors, warnings).

    Uses the pair touches (each with its track value; a missing value counts
    as 0) and the slave's track touches if the session has them.  When the
    fit fails its chi-square test and ``robust`` (the default), the fit
    without the one touch that explains it is reported
    (:meth:`core.calibration.track_rows.TrackedPairRows.robust`): a mistyped
    touch keeps its full residual instead of dragging the base and the
    travel.  ``chi2`` and the residuals cover every touch; the covariance
    those the fit keeps.  ``leave_out``: session paths of touches (the
    pair's or its track's) the diagnostics name (:func:`core.solve.follow_diagnostics`); when it names
    one of them and the rest still determine the fit, that one is left out instead.
    """
    errors: list[Problem] = []
    warnings: list[Problem] = []
    used, skipped = usable_touches(pair, where)
    warnings += skipped
    if len(used) < 3:
        errors.append(Problem(where, Note("pair {0}-{1} needs at least 3 enabled touches, got {2} (a rigid transform needs 3 non-collinear "
                                          "points)", pair.master, pair.slave, len(used))))
        return None, None, errors, warnings
    if pair.method != "least_squares":
        errors.append(Problem(f"{where}.method", Note("pair {0}-{1}: a slave on a track needs method least_squares", pair.master, pair.slave)))
        return None, None, errors, warnings
    m, s, tq = pair_readings(pair, used)
    ws = 1.0 / (np.sqrt(2.0) * np.array([session.sigma(pair.touches[i].alignment) for i in used]))
    track = session.track_of(pair.slave)
    trk_used: list[int] = []
    if track is not None:
        trk_used, w2 = _track_rows(track, session, f"tracks[{session.tracks.index(track)}]")
        warnings += w2
    tk = np.array([track.touches[i].track for i in trk_used], float) if track else np.zeros(0)
    xk = np.array([track.touches[i].xyz for i in trk_used], float).reshape(-1, 3) if track else np.zeros((0, 3))
    wk = 1.0 / np.array([session.sigma(track.touches[i].alignment) for i in trk_used]) if track else np.zeros(0)
    has_point = len(trk_used) >= 2 and np.ptp(tk) > 1e-9
    if not has_point and np.ptp(tq) < 1e-9:
        errors.append(Problem(where, Note("pair {0}-{1}: the slave's track is not determined: touch at 2 or more track values, or add a "
                                          "'tracks' entry for robot '{1}'", pair.master, pair.slave)))
        return None, None, errors, warnings
    rows = TrackedPairRows(m, s, tq, ws, tk, xk, wk, has_point)
    try:
        T, d, P = rows.solve()
    except CalibrationError as exc:
        errors.append(Problem(where, exc.message))
        return None, None, errors, warnings
    npar = 9 + (3 if has_point else 0)
    dof = 3 * len(used) + (3 * len(trk_used) if has_point else 0) - npar
    keep = np.ones(len(used) + (len(trk_used) if has_point else 0), bool)
    if robust:
        named = _only_named(_row_paths(where, used, trk_used, track, session)[:len(keep)], leave_out) if leave_out else None
        # one gross error must not drag the base or the travel
        T, d, P, keep = rows.robust(T, d, P, dof, named)
    r, J = rows.residuals(T, d, P)
    Jk = J[np.repeat(keep, 3)]  # the covariance is that of the touches the fit keeps
    N = Jk.T @ Jk
    col = np.linalg.norm(Jk, axis=0)
    sv = np.linalg.svd(Jk / np.where(col > 0, col, 1.0), compute_uv=False)
    if np.min(col) == 0 or sv[-1] < 1e-8 * sv[0]:
        errors.append(Problem(where, Note("pair {0}-{1}: the touches do not determine the slave's base and its track", pair.master, pair.slave)))
        return None, None, errors, warnings
    cov = np.linalg.inv(N)
    chi2 = float(r @ r)
    pred = (s + tq[:, None] * d) @ T[:3, :3].T + T[:3, 3]
    res = dict(zip(used, np.linalg.norm(pred - m, axis=1).tolist()))
    centroid = m.mean(axis=0)
    c6 = cov[:6, :6]
    fit = PairFit(pair.master, pair.slave, pair.method, T, tuple(res.get(i) for i in range(len(pair.touches))), centroid, c6,
                  chi2, dof, {"rotation": rotation_sigma(c6), "translation": point_sigma(c6, centroid)}, index, d,
                  P if has_point else None, _left_out(keep, where, used, trk_used, track, session))
    trk_res: tuple[float | None, ...] = ()
    if track is not None and has_point:
        rv = dict(zip(trk_used, np.linalg.norm(xk - (P - tk[:, None] * d), axis=1).tolist()))
        trk_res = tuple(rv.get(i) for i in range(len(track.touches)))
    source = "pair touches" + (" and track touches" if has_point else "")
    return fit, TrackFit(pair.slave, d, cov[6:9, 6:9], trk_res, source, P if has_point else None, cov[:6, 6:9], index), errors, warnings


def _left_out(keep: NDArray[np.bool_], where: str, used: list[int], trk_used: list[int], track: Track | None,
              session: Session) -> tuple[str, ...]:
    """Session paths of the touches the robust fit left out (``keep``: the pair's used touches, then the track's)."""
    return tuple(p for p, k in zip(_row_paths(where, used, trk_used, track, session), keep) if not k)


def _only_named(paths: Sequence[str], leave_out: Collection[str]) -> int | None:
    """The index of the one path of ``paths`` in ``leave_out`` (these fits leave out one touch at most), else None."""
    named = [j for j, p in enumerate(paths) if p in leave_out]
    return named[0] if len(named) == 1 else None


def _row_paths(where: str, used: list[int], trk_used: list[int], track: Track | None, session: Session) -> list[str]:
    """Session paths of a tracked pair fit's touches: the pair's used touches, then its track's."""
    paths = [f"{where}.touches[{i}]" for i in used]
    if track is not None:
        paths += [f"tracks[{session.tracks.index(track)}].touches[{i}]" for i in trk_used]
    return paths


@dataclass(frozen=True)
class TrackGain:
    """First-order sensitivity of a tracked pair's travel estimate to its readings' noise.

    ``gain`` (3, R): the travel's error is ``gain @ e`` for whitened residual
    noise ``e`` of the fit's rows: 3 per used pair touch first (in the
    master's base, the order of the pair's usable touches), then 3 per used
    track touch.  ``gain @ gain.T`` is the travel covariance.
    """

    robot: str
    gain: NDArray[np.float64]
    pair_rows: int


def track_pair_rows(pair: Pair, fit: PairFit, session: Session, kept_only: bool = False
                    ) -> tuple[list[int], list[int], NDArray[np.float64], NDArray[np.float64]]:
    """(used pair touches, used track touches, whitened residuals, Jacobian) of ``pair`` under the model of
    ``fit`` (fitted with its slave's track by :func:`calibrate_track_pair`), at the fit's solution.

    Rows: 3 per used pair touch (in the master's base, in that order), then 3
    per used touch of the slave's track (none when they do not fix its point);
    columns (omega, v, d[, P]).  ``kept_only``: without the touches the fit's
    robust start left out (:attr:`PairFit.left_out`).
    """
    used, _ = usable_touches(pair, "")
    if kept_only:
        used = [i for i in used if f"pairs[{fit.index}].touches[{i}]" not in fit.left_out]
    d0 = np.asarray(fit.slave_track, float)
    m, s, tq = pair_readings(pair, used)
    ws = 1.0 / (np.sqrt(2.0) * np.array([session.sigma(pair.touches[i].alignment) for i in used]))
    track = session.track_of(pair.slave)
    trk_used = _track_rows(track, session, "")[0] if track is not None else []
    if kept_only and track is not None:
        k = session.tracks.index(track)
        trk_used = [i for i in trk_used if f"tracks[{k}].touches[{i}]" not in fit.left_out]
    tk = np.array([track.touches[i].track for i in trk_used], float) if track else np.zeros(0)
    has_point = len(trk_used) >= 2 and np.ptp(tk) > 1e-9
    xk = np.array([track.touches[i].xyz for i in trk_used], float).reshape(-1, 3) if has_point else np.zeros((0, 3))
    wk = 1.0 / np.array([session.sigma(track.touches[i].alignment) for i in trk_used]) if has_point else np.zeros(0)
    P = np.zeros(3)
    if has_point and fit.track_point is not None:
        P = np.asarray(fit.track_point, float)
    elif has_point:
        P = np.average(xk + tk[:, None] * d0, axis=0, weights=wk**2)  # the fixed point at the fitted travel
    else:
        tk, trk_used = np.zeros(0), []
    r, J = residuals_jacobian(fit.transform, d0, P, m, s, tq, ws, tk, xk, wk, has_point)
    return used, trk_used, r, J


def track_pair_gain(fit: PairFit, session: Session) -> TrackGain:
    """The :class:`TrackGain` of a pair fitted with its slave's track (:func:`calibrate_track_pair`), at its solution."""
    pair = session.pairs[fit.index]
    used, _, _, J = track_pair_rows(pair, fit, session, kept_only=True)  # the rows of the network's tie
    return TrackGain(pair.slave, -np.linalg.pinv(J)[6:9], 3 * len(used))


def slave_at_track_zero(fit: PairFit, slave: NDArray[np.float64], track: Any) -> NDArray[np.float64]:
    """Slave readings (..., 3) taken at track values ``track`` (one per reading, or one for all; None where a
    touch records none, which counts as 0, as in the fit) moved to the slave's base at track zero (as is
    without a track: ``fit.slave_track`` None)."""
    if fit.slave_track is None:
        return slave
    t = np.nan_to_num(np.asarray(track if track is not None else 0.0, dtype=float))  # None entries: nan, then 0
    return slave + t[..., None] * np.asarray(fit.slave_track, float)


def refit_pair(pair: Pair, fit: PairFit, session: Session, where: str, index: int) -> tuple[PairFit | None, list[Problem]]:
    """``pair`` (a changed copy of the one ``fit`` solved) fitted with the same model: with the slave's
    track when ``fit`` has one, else the rigid fit: (fit or None, errors)."""
    if fit.slave_track is not None:
        new, _, errors, _ = calibrate_track_pair(pair, session, where, index)
    else:
        new, errors, _ = calibrate_pair(pair, session, where, index)
    return new, errors


def track_pair_draws(fit: PairFit, session: Session, n: int, rng: np.random.Generator,
                     iterations: int = 10) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Parametric bootstrap of a pair whose slave rides a track: ``n`` refits of noisy copies of its touches.

    The fitted model predicts the true points (master and slave readings at
    the ML point, each track touch at ``P - t d``); every draw adds each
    reading's sigma and is refitted by the same Gauss-Newton as
    :func:`calibrate_track_pair`, started at the estimate.  Returns the
    slave's base at track zero in the master's base (n, 4, 4), its travel
    ``d`` (n, 3) and the converged mask (n,).
    """
    pair = session.pairs[fit.index]
    used, _ = usable_touches(pair, "")
    T0, d0 = fit.transform, np.asarray(fit.slave_track, float)
    m, s, tq = pair_readings(pair, used)
    sig = np.array([session.sigma(pair.touches[i].alignment) for i in used])
    R0, p0 = T0[:3, :3], T0[:3, 3]
    x = 0.5 * (m + (s + tq[:, None] * d0) @ R0.T + p0)  # ML true points in the master's base
    xs = (x - p0) @ R0 - tq[:, None] * d0
    track = session.track_of(pair.slave)
    trk_used = _track_rows(track, session, "")[0] if track is not None else []
    tk = np.array([track.touches[i].track for i in trk_used], float) if track else np.zeros(0)
    wk = 1.0 / np.array([session.sigma(track.touches[i].alignment) for i in trk_used]) if track else np.zeros(0)
    has_point = len(trk_used) >= 2 and np.ptp(tk) > 1e-9
    if has_point:
        xk0 = np.array([track.touches[i].xyz for i in trk_used], float)
        A = np.column_stack([np.ones(len(tk)), -tk]) * wk[:, None]
        P0 = np.linalg.lstsq(A, (xk0 + tk[:, None] * d0) * wk[:, None], rcond=None)[0][0]  # the fixed point at the fitted travel
    else:
        tk, wk, P0 = np.zeros(0), np.zeros(0), np.zeros(3)
    ws = 1.0 / (np.sqrt(2.0) * sig)
    Ts = np.empty((n, 4, 4))
    ds = np.empty((n, 3))
    ok = np.zeros(n, dtype=bool)
    for b in range(n):
        mb = x + rng.standard_normal(x.shape) * sig[:, None]
        sb = xs + rng.standard_normal(x.shape) * sig[:, None]
        xkb = (P0 - tk[:, None] * d0) + rng.standard_normal((len(tk), 3)) / wk[:, None] if has_point else np.zeros((0, 3))
        T, d, P = T0.copy(), d0.copy(), P0.copy()
        for _ in range(iterations):
            r, J = residuals_jacobian(T, d, P, mb, sb, tq, ws, tk, xkb, wk, has_point)
            step = np.linalg.lstsq(J, -r, rcond=None)[0]
            T = make_transform(Rotation.from_rotvec(step[:3]).as_matrix(), step[3:6]) @ T
            d = d + step[6:9]
            if has_point:
                P = P + step[9:12]
            if np.max(np.abs(step)) < 1e-10:
                ok[b] = True
                break
        Ts[b], ds[b] = T, d
    return Ts, ds, ok


def calibrate_tracks(session: Session, leave_out: Collection[str] = ()) -> tuple[dict[str, TrackFit], list[Problem], list[Problem]]:
    """Every track of ``session`` from its own touches: ({robot: fit}, errors, warnings); ``leave_out`` as :func:`fit_track`'s.

    A track whose robot is the slave of a pair with track values is refitted
    with that pair (:func:`calibrate_track_pair`); its own touches alone may
    then be too few, so such tracks report no error here.
    """
    fits: dict[str, TrackFit] = {}
    errors: list[Problem] = []
    warnings: list[Problem] = []
    with_pair = {p.slave for p in session.pairs if pair_uses_track(p)}
    for i, track in enumerate(session.tracks):
        fit, e, w = fit_track(track, session, f"tracks[{i}]", leave_out=leave_out)
        warnings += w
        if fit is not None:
            fits[track.robot] = fit
        elif track.robot not in with_pair:
            errors += e
    return fits, errors, warnings

