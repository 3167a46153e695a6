"""A simulated cell (training mode and tests): robots, a tilt/turn positioner, the laser.

URL: ``sim://CELL?robot=A&seed=0&noise=0.02&tol=0.05`` (``CELL`` defaults to ``cell``).

The cell has a hidden true geometry (:attr:`SimCell.truth`), shaped like the
paper's HBS150 and perturbed by ``seed``: robot A's base is the world, robot B
stands opposite; the tilt axis is horizontal near (1054, *, -108) mm, the turn
axis ~124 mm above it; feature ``B`` sits on the tilt link (radius ~150 mm),
holes ``hole-1``..``hole-4`` on the plate (radius 120 mm, 90 deg apart).

Physics of a touch: a robot's **commanded** TCP is what its controller reports;
the **physical** pin is off by the robot's positioning error, drawn afresh
(Gaussian, ``noise`` mm per coordinate) at each :meth:`SimCell.move_to_feature`
or :meth:`SimCell.move_to` and kept while jogging. At a feature the pin is
seated (its depth along the hole axis set by contact), so a touch recorded on
ALIGNED is off by the positioning error along the axis and by that error plus
the landing point (within ``tol``) across it. The laser simulator
(:mod:`core.sensor.simulator`, opened as ``sim://CELL``, the same name) is fed the
offset of the physical pin of the robot that moved last from the nearest
feature's hole, in the hole's frame (z along the hole axis), so ``BEAM 1``
(ALIGNED) means the pin really is within ``tol`` of the hole axis.

All connections with the same cell name in one process share one
:class:`SimCell` (:func:`cell_for_url`), so a robot driver ``sim://cell?robot=B``
and a sensor ``sim://cell`` opened by the GUI see the same cell.
"""

from __future__ import annotations

import threading
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.geometry.transforms import invert, perpendicular_basis, rotation_about_line, unit
from core.note import Note, note_of
from core.sensor.simulator import board_for_url

from .base import (
    BadRobotURLError,
    RobotConnectError,
    RobotError,
    RobotLostError,
    RobotReading,
    ThreadedRobot,
)
from .urls import parse_robot_url

__all__ = ["DEFAULT_CELL", "CellTruth", "SimCell", "SimRobot", "cell_for_url", "forget_cells"]

DEFAULT_CELL = "cell"
SIM_FAULTS = (None, "silent", "drop", "refuse")
_DEFAULTS = {"seed": 0.0, "noise": 0.02, "tol": 0.05}
Vector = NDArray[np.float64]


def _rot(axis: Sequence[float], deg: float) -> NDArray[np.float64]:
    return rotation_about_line(np.zeros(3), np.asarray(axis, float), np.radians(deg))[:3, :3]


@dataclass(frozen=True)
class CellTruth:
    """The hidden geometry of a simulated cell (mm, in robot A's base = the world).

    Attributes
    ----------
    bases : dict of str to ndarray (4, 4)
        Each robot's base frame in the world.
    axis_points, axis_directions : tuple of ndarray
        A point and the unit direction of the tilt (0) and turn (1) axis lines at home.
    features : dict of str to (int, ndarray, ndarray)
        Feature name -> (link: 0 tilt, 1 plate; home point; home hole-axis direction).
    noise : float
        Robot positioning error, 1-sigma per coordinate (mm).
    tolerance : float
        Laser switching distance from the hole axis (mm).
    """

    bases: dict[str, NDArray[np.float64]]
    axis_points: tuple[Vector, Vector]
    axis_directions: tuple[Vector, Vector]
    features: dict[str, tuple[int, Vector, Vector]]
    noise: float
    tolerance: float
    seed: int

    def link_transform(self, link: int, joints_deg: Sequence[float]) -> NDArray[np.float64]:
        """World motion of positioner link ``link`` at ``joints_deg`` (tilt, turn) from home."""
        T = np.eye(4)
        for k in range(link + 1):
            T = T @ rotation_about_line(self.axis_points[k], self.axis_directions[k], np.radians(joints_deg[k]))
        return T

    def feature_pose(self, name: str, joints_deg: Sequence[float]) -> tuple[Vector, Vector]:
        """World position and hole-axis direction of feature ``name`` at ``joints_deg``."""
        link, home, axis = self.features[name]
        T = self.link_transform(link, joints_deg)
        return T[:3, :3] @ home + T[:3, 3], T[:3, :3] @ axis


def make_truth(seed: int, noise: float, tolerance: float) -> CellTruth:
    """The HBS150-shaped cell for ``seed`` (deviations of a few mm and tenths of a degree)."""
    rng = np.random.default_rng(seed)
    tilt_p = np.array([1054.0, 145.5, -107.7]) + rng.normal(0, 2.0, 3)
    tilt_u = unit(np.array([0.0, -1.0, 0.0]) + rng.normal(0, 0.004, 3))
    turn_p = np.array([1052.6, 11.7, 16.6]) + rng.normal(0, 1.0, 3)
    turn_u = unit(np.array([0.0, 0.0, 1.0]) + rng.normal(0, 0.003, 3))
    e1, e2 = perpendicular_basis(turn_u)
    features: dict[str, tuple[int, Vector, Vector]] = {
        "B": (0, tilt_p + np.array([52.0, 0.0, 140.7]) + rng.normal(0, 0.5, 3), turn_u.copy()),
    }
    plate = turn_p + 0.4 * turn_u
    for i in range(4):
        a = np.radians(90.0 * i) + rng.normal(0, 0.01)
        features[f"hole-{i + 1}"] = (1, plate + 120.0 * (np.cos(a) * e1 + np.sin(a) * e2), turn_u.copy())
    B = np.eye(4)
    B[:3, :3] = _rot([0, 0, 1], 178.0 + rng.normal(0, 0.5)) @ _rot([1, 0, 0], rng.normal(0, 0.3)) \
        @ _rot([0, 1, 0], rng.normal(0, 0.3))
    B[:3, 3] = np.array([2400.0, 150.0, 5.0]) + rng.normal(0, 5.0, 3)
    return CellTruth({"A": np.eye(4), "B": B}, (tilt_p, turn_p), (tilt_u, turn_u), features,
                     float(noise), float(tolerance), int(seed))


@dataclass
class _RobotState:
    commanded: Vector  # TCP in the world (what the controller reports, via its base)
    error: Vector = field(default_factory=lambda: np.zeros(3))  # physical pin = commanded + error


#: Pin pointing down in the world (tool z = -world z).
TOOL_ROTATION = np.diag([1.0, -1.0, -1.0])


class SimCell:
    """A simulated cell: the scripted-operator API plus what the drivers read.

    Thread-safe. Lengths in mm, joint values in deg.
    """

    def __init__(self, name: str = DEFAULT_CELL, seed: int = 0, noise: float = 0.02, tol: float = 0.05) -> None:
        self.name = name
        self.truth = make_truth(seed, noise, tol)
        self._rng = np.random.default_rng(seed + 1_000_003)
        self._lock = threading.RLock()
        self._joints = [0.0, 0.0]
        self._robots = {r: _RobotState(self.truth.bases[r][:3, 3] + np.array([0.0, 0.0, 1200.0]))
                        for r in self.truth.bases}
        self._active = "A"
        self._faults: dict[str, str | None] = {r: None for r in self._robots}
        self.readings = 0

    @property
    def sensor_url(self) -> str:
        """The ``sim://`` URL of this cell's laser sensor (open it with the sensor driver)."""
        return f"sim://{self.name}"

    @property
    def robots(self) -> list[str]:
        return list(self._robots)

    @property
    def features(self) -> list[str]:
        return list(self.truth.features)

    @property
    def joints(self) -> list[float]:
        """Positioner joint values (tilt, turn) in deg."""
        with self._lock:
            return list(self._joints)

    def _robot(self, robot: str) -> _RobotState:
        if robot not in self._robots:
            raise KeyError(Note("cell '{0}' has no robot '{1}' (robots: {2})", self.name, robot, ', '.join(self._robots)))
        return self._robots[robot]

    # -------------------------------------------------------- operator API
    def set_joints(self, *joints: float | Sequence[float]) -> None:
        """Turn the positioner: ``set_joints(tilt, turn)`` or ``set_joints([tilt, turn])`` (deg)."""
        values = list(joints[0]) if len(joints) == 1 and isinstance(joints[0], (list, tuple, np.ndarray)) \
            else list(joints)
        if len(values) != 2 or not all(np.isfinite(values)):
            raise ValueError(Note("expected 2 finite joint values (tilt, turn), got {0}", values))
        with self._lock:
            self._joints = [float(v) for v in values]
            self._update_laser()

    def move_to(self, robot: str, xyz_base: ArrayLike) -> None:
        """Move ``robot``'s TCP to ``xyz_base`` (mm, in its base); a new positioning error."""
        with self._lock:
            st = self._robot(robot)
            B = self.truth.bases[robot]
            st.commanded = B[:3, :3] @ np.asarray(xyz_base, float) + B[:3, 3]
            st.error = self._rng.normal(0.0, self.truth.noise, 3)
            self._active = robot
            self._update_laser()

    def move_to_feature(self, robot: str, feature: str, offset: ArrayLike = (0.0, 0.0, 0.0), *,
                        seated: bool = True) -> None:
        """Move ``robot``'s TCP to ``feature`` (at the current joints) plus ``offset`` (mm, in its base).

        ``seated`` (default): the pin is lowered until its shoulder rests on the
        feature, so the *physical* depth along the hole axis is the offset's and the
        controller's reading carries the positioning error there too (as in a real touch).
        """
        with self._lock:
            point, axis = self.feature_pose(robot, feature)
            self.move_to(robot, point + np.asarray(offset, float))
            if seated:
                st = self._robots[robot]
                u = unit(self.truth.bases[robot][:3, :3] @ axis)
                st.commanded = st.commanded - (st.error @ u) * u
                self._update_laser()

    def jog(self, robot: str, dxyz: ArrayLike) -> None:
        """Jog ``robot``'s TCP by ``dxyz`` (mm, in its base); the positioning error stays."""
        with self._lock:
            st = self._robot(robot)
            st.commanded = st.commanded + self.truth.bases[robot][:3, :3] @ np.asarray(dxyz, float)
            self._active = robot
            self._update_laser()

    def feature_pose(self, robot: str, feature: str) -> tuple[Vector, Vector]:
        """Nominal position and hole-axis direction of ``feature`` at the current joints, in ``robot``'s base.

        What an operator knows to set up a jog frame; the truth, without the robot's error.
        """
        with self._lock:
            if feature not in self.truth.features:
                raise KeyError(Note("cell '{0}' has no feature '{1}' (features: {2})", self.name, feature,
                                    ', '.join(self.features)))
            p, u = self.truth.feature_pose(feature, self._joints)
            Bi = invert(self.truth.bases[robot])
            return Bi[:3, :3] @ p + Bi[:3, 3], Bi[:3, :3] @ u

    def pin_offset(self, robot: str | None = None) -> tuple[str, Vector]:
        """Nearest feature and the physical pin's offset from it in the hole frame (z = hole axis)."""
        with self._lock:
            st = self._robot(robot or self._active)
            pin = st.commanded + st.error
            best: tuple[float, str, Vector] | None = None
            for name in self.truth.features:
                p, u = self.truth.feature_pose(name, self._joints)
                d = float(np.linalg.norm(pin - p))
                if best is None or d < best[0]:
                    e1, e2 = perpendicular_basis(u)
                    H = np.column_stack([e1, e2, unit(u)])
                    best = (d, name, H.T @ (pin - p))
            assert best is not None
            return best[1], best[2]

    def _update_laser(self) -> None:
        board = board_for_url(self.sensor_url)
        board.tolerance = self.truth.tolerance
        _, offset = self.pin_offset()
        board.move_to(*offset)

    def set_fault(self, robot: str, fault: str | None) -> None:
        """Make ``robot``'s controller misbehave (training the fault display).

        ``"silent"``: it stops answering (the connection goes stale, then fault);
        ``"drop"``: the next read fails as a dropped connection (then it reconnects);
        ``"refuse"``: connecting fails; None: back to normal.
        """
        if fault not in SIM_FAULTS:
            raise ValueError(Note("unknown fault {0!r} (use {1})", fault, ', '.join(str(f) for f in SIM_FAULTS)))
        with self._lock:
            self._robot(robot)
            self._faults[robot] = fault

    def fault(self, robot: str) -> str | None:
        """The fault set for ``robot`` (see :meth:`set_fault`)."""
        with self._lock:
            return self._faults[robot]

    # -------------------------------------------------------- driver side
    def read(self, robot: str) -> tuple[NDArray[np.float64], dict[str, float | None]]:
        """What ``robot``'s controller reports: TCP (4x4, mm, in its base) and external axes E1, E2 (deg)."""
        with self._lock:
            st = self._robot(robot)
            Bi = invert(self.truth.bases[robot])
            T = np.eye(4)
            T[:3, :3] = Bi[:3, :3] @ TOOL_ROTATION
            T[:3, 3] = Bi[:3, :3] @ st.commanded + Bi[:3, 3]
            self.readings += 1
            return T, {"E1": self._joints[0], "E2": self._joints[1]}


_CELLS: dict[str, SimCell] = {}
_CELLS_LOCK = threading.Lock()


def cell_for_url(url: str) -> SimCell:
    """The cell named by ``sim://NAME?seed=..&noise=..&tol=..``, created on first use.

    Raises
    ------
    BadRobotURLError
        A bad option, or options that contradict the existing cell of that name.
    """
    parsed = parse_robot_url(url)
    if parsed.scheme != "sim":
        raise BadRobotURLError(url, Note("expected a sim:// URL"), "sim")
    parsed.check_options({"robot", "seed", "noise", "tol"})
    given = {k: parsed.float_option(k, _DEFAULTS[k]) for k in _DEFAULTS if k in parsed.options}
    if "tol" in given and given["tol"] <= 0:
        raise BadRobotURLError(url, Note("option 'tol': must be > 0"), "sim")
    if "seed" in given and given["seed"] != int(given["seed"]):
        raise BadRobotURLError(url, Note("option 'seed': must be a whole number"), "sim")
    with _CELLS_LOCK:
        cell = _CELLS.get(parsed.host)
        if cell is None:
            opts = {**_DEFAULTS, **given}
            cell = SimCell(parsed.host, int(opts["seed"]), opts["noise"], opts["tol"])
            _CELLS[parsed.host] = cell
            return cell
    have = {"seed": float(cell.truth.seed), "noise": cell.truth.noise, "tol": cell.truth.tolerance}
    for key, value in given.items():
        if value != have[key]:
            raise BadRobotURLError(url, Note("cell '{0}' already exists with {1}={2:g}", parsed.host, key, have[key]), "sim")
    return cell


def forget_cells() -> None:
    """Drop all simulated cells (tests use it for isolation)."""
    with _CELLS_LOCK:
        _CELLS.clear()


class SimRobot(ThreadedRobot):
    """A robot of a simulated cell: ``sim://CELL?robot=A``; external axes E1 = tilt, E2 = turn."""

    CONTROLLER = "sim"

    def __init__(self, url: str, **kwargs: Any) -> None:
        super().__init__(url, **kwargs)
        parsed = parse_robot_url(url)
        self.cell = cell_for_url(url)
        self.robot = parsed.option("robot", "A")
        if self.robot not in self.cell.robots:
            raise BadRobotURLError(url, Note("option 'robot': cell '{0}' has robots {1}, not {2!r}", self.cell.name, ', '.join(self.cell.robots), self.robot), self.CONTROLLER)

    def _open(self) -> None:
        if self.cell.fault(self.robot) == "refuse":
            raise self.error(RobotConnectError, Note("connection refused (simulated)"))

    def _poll(self) -> RobotReading | None:
        fault = self.cell.fault(self.robot)
        if fault == "silent":
            return None
        if fault == "drop":
            self.cell.set_fault(self.robot, None)
            raise self.error(RobotLostError, Note("connection lost (simulated)"))
        try:
            T, axes = self.cell.read(self.robot)
        except KeyError as exc:
            raise self.error(RobotError, note_of(exc)) from None  # str() of a KeyError would quote it
        return self.reading(T, axes)
