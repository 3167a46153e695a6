"""The editable session model: what an operator typed or loaded.

Plain (mutable) dataclasses; the GUI edits them through its table models and
:mod:`core.io.session_file` reads and writes them.  Values are in the session's
units (``units.length`` and ``units.angle``); ``None`` marks a value not
entered yet (a row being typed), which the solver skips with an error for the
calibration it belongs to.

Unknown keys found in a file are kept in each object's ``extra`` dict and
written back on save.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from core.errors import Problem
from core.note import Note

LENGTH_UNITS = {"mm": 1.0, "m": 1000.0}  # factor to mm
ANGLE_UNITS = {"deg": math.pi / 180.0, "rad": 1.0}  # factor to rad
ALIGNMENTS = ("laser", "visual")
#: Where a touch's values came from: ``source: controller`` in the file; absent (None) = typed; or the list of
#: the fields read from the controller (:mod:`core.model.provenance`).
TOUCH_SOURCES = ("controller", "typed")
POSITIONER_FITS = ("known_angles", "circle")
PAIR_METHODS = ("least_squares", "paper")
DEFAULT_TOUCH_SIGMA_MM = {"laser": 0.1, "visual": 0.3}
MAX_AXES = 6
AXIS_TYPES = ("rotary", "linear")  # a linear axis' joint value is a distance in units.length

Number = float | None


_FLOAT_TYPE = frozenset({float, int})


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


@dataclass
class Units:
    length: str = "mm"
    angle: str = "deg"

    @property
    def length_to_mm(self) -> float:
        return LENGTH_UNITS[self.length]

    @property
    def angle_to_rad(self) -> float:
        return ANGLE_UNITS[self.angle]


@dataclass
class Pose:
    """A pose typed by the user: position plus a rotation in one convention."""

    xyz: list[float]
    rotation_key: str = "matrix"  # one of core.geometry.poses.CONVENTIONS
    rotation: list[float] = field(default_factory=lambda: [1.0, 0, 0, 0, 1.0, 0, 0, 0, 1.0])
    extra: dict[str, Any] = field(default_factory=dict)


@dataclass
class Touch:
    """One TCP reading on a positioner feature at given joint values."""

    joints: list[Number]
    xyz: list[Number]
    alignment: str = "visual"
    label: str = ""
    enabled: bool = True
    feature: str | None = None
    aligned_at: str | None = None  # ISO time the laser reported alignment
    source: str | tuple[str, ...] | None = None  # "controller": read from the robot controller; None: typed (core.model.provenance)
    extra: dict[str, Any] = field(default_factory=dict)

    def is_complete(self) -> bool:
        """True when every joint value and coordinate is a finite number."""
        if len(self.xyz) != 3:
            return False
        values = (*self.joints, *self.xyz)
        if {*map(type, values)} <= _FLOAT_TYPE:  # the common case (plain numbers): type and finiteness checked in C
            return all(map(math.isfinite, values))
        return all(_is_number(v) for v in values)


@dataclass
class Axis:
    name: str
    touches: list[Touch] = field(default_factory=list)
    extra: dict[str, Any] = field(default_factory=dict)
    type: str = "rotary"  # one of AXIS_TYPES

    @property
    def linear(self) -> bool:
        return self.type == "linear"


@dataclass
class Positioner:
    name: str
    measured_by: str
    axes: list[Axis] = field(default_factory=list)
    fit: str = "known_angles"
    nominal: dict[str, float] = field(default_factory=dict)
    tcp: Pose | None = None
    checks: list[Touch] = field(default_factory=list)
    extra: dict[str, Any] = field(default_factory=dict)

    def joint_factors(self, units: Units) -> list[float]:
        """Per axis, the factor from the session's joint unit to the model's (rad, or length unit for linear axes)."""
        return [1.0 if a.linear else units.angle_to_rad for a in self.axes]

    def feature_of(self, axis_index: int, touch: Touch) -> str:
        """Feature name of ``touch`` (default: one feature per axis block)."""
        return touch.feature if touch.feature else f"{self.axes[axis_index].name}:feature"


@dataclass
class PairTouch:
    """The same physical point read on the master's and the slave's pendant."""

    master: list[Number]
    slave: list[Number]
    label: str = ""
    enabled: bool = True
    alignment: str = "visual"
    aligned_at: str | None = None
    source: str | tuple[str, ...] | None = None  # "controller": both readings from the controllers; None: typed (core.model.provenance)
    extra: dict[str, Any] = field(default_factory=dict)
    track: Number = None  # the slave's track value (length unit) when the slave rides a track

    def is_complete(self) -> bool:
        return all(len(p) == 3 and all(_is_number(v) for v in p) for p in (self.master, self.slave))


@dataclass
class TrackTouch:
    """A robot on a track touching one fixed point at a track value (length unit)."""

    track: Number
    xyz: list[Number]
    label: str = ""
    enabled: bool = True
    alignment: str = "visual"
    aligned_at: str | None = None
    source: str | tuple[str, ...] | None = None  # "controller": its X Y Z and track value read from the controller (core.model.provenance)
    extra: dict[str, Any] = field(default_factory=dict)

    def is_complete(self) -> bool:
        return _is_number(self.track) and len(self.xyz) == 3 and all(_is_number(v) for v in self.xyz)


@dataclass
class Track:
    """A linear 7th axis carrying ``robot``: touches of one fixed point at several track values."""

    robot: str
    touches: list[TrackTouch] = field(default_factory=list)
    extra: dict[str, Any] = field(default_factory=dict)


@dataclass
class Pair:
    master: str
    slave: str
    method: str = "least_squares"
    touches: list[PairTouch] = field(default_factory=list)
    checks: list[PairTouch] = field(default_factory=list)
    extra: dict[str, Any] = field(default_factory=dict)


@dataclass
class Session:
    robots: list[str] = field(default_factory=list)
    name: str = ""
    units: Units = field(default_factory=Units)
    touch_sigma: dict[str, float] = field(default_factory=dict)
    world: str | None = None
    positioners: list[Positioner] = field(default_factory=list)
    pairs: list[Pair] = field(default_factory=list)
    extra: dict[str, Any] = field(default_factory=dict)
    tracks: list[Track] = field(default_factory=list)

    def track_of(self, robot: str) -> Track | None:
        """The track carrying ``robot`` (None when it stands still)."""
        return next((t for t in self.tracks if t.robot == robot), None)

    def slave_rides_track(self, pair: Pair) -> bool:
        """Whether ``pair``'s slave rides a track: the session has a track for it, or a touch records a track value."""
        return self.track_of(pair.slave) is not None or any(t.track is not None for t in pair.touches)

    @property
    def world_robot(self) -> str | None:
        """The world frame's robot: ``world`` if set, else the first robot."""
        return self.world or (self.robots[0] if self.robots else None)

    def sigma(self, alignment: str) -> float:
        """1-sigma touch error (session length unit) for an alignment method."""
        if alignment in self.touch_sigma:
            return float(self.touch_sigma[alignment])
        return DEFAULT_TOUCH_SIGMA_MM.get(alignment, DEFAULT_TOUCH_SIGMA_MM["visual"]) / self.units.length_to_mm


def validate_session(session: Session) -> list[Problem]:
    """Semantic checks across the session: one :class:`~core.errors.Problem` per finding (``where`` = field path).

    Structural checks (types, numbers) happen while reading a file; these are
    the ones that need the whole session: names, references, joint counts.
    """
    problems: list[Problem] = []
    robots = session.robots
    seen: set[str] = set()

    def check_name(path: str, name: str) -> None:
        if not name.strip() or not name.isprintable():
            problems.append(Problem(path, Note("a name must be one line of visible text, got {0!r}", name)))

    for i, r in enumerate(robots):
        check_name(f"robots[{i}]", r)
        if r in seen:
            problems.append(Problem(f"robots[{i}]", Note("duplicate robot name '{0}'", r)))
        seen.add(r)
    if session.units.length not in LENGTH_UNITS:
        problems.append(Problem("units.length", Note("unknown length unit '{0}' (use mm or m)", session.units.length)))
    if session.units.angle not in ANGLE_UNITS:
        problems.append(Problem("units.angle", Note("unknown angle unit '{0}' (use deg or rad)", session.units.angle)))
    for key, value in session.touch_sigma.items():
        if key not in ALIGNMENTS:
            problems.append(Problem(f"touch_sigma.{key}", Note("unknown alignment method '{0}' (use laser or visual)", key)))
        elif not (_is_number(value) and value > 0):
            problems.append(Problem(f"touch_sigma.{key}", Note("must be a positive number, got {0!r}", value)))

    def check_robot(path: str, name: str, what: str) -> None:
        if name not in seen:
            problems.append(Problem(path, Note("unknown robot '{0}' ({1}; robots are: {2})", name, what, ', '.join(robots) or Note("none"))))

    if session.world is not None:
        check_robot("world", session.world, "world")
    names: set[tuple[str, str]] = set()
    for p, pos in enumerate(session.positioners):
        base = f"positioners[{p}]"
        check_name(f"{base}.name", pos.name)
        check_robot(f"{base}.measured_by", pos.measured_by, "measured_by")
        if (pos.name, pos.measured_by) in names:
            problems.append(Problem(f"{base}.name", Note("duplicate positioner '{0}' measured by '{1}'", pos.name, pos.measured_by)))
        if pos.name in seen:
            problems.append(Problem(f"{base}.name", Note("positioner name '{0}' is also a robot name", pos.name)))
        names.add((pos.name, pos.measured_by))
        if not 1 <= len(pos.axes) <= MAX_AXES:
            problems.append(Problem(f"{base}.axes", Note("a positioner has 1 to {0} axes, got {1}", MAX_AXES, len(pos.axes))))
        if pos.fit not in POSITIONER_FITS:
            problems.append(Problem(f"{base}.fit", Note("unknown fit '{0}' (use {1})", pos.fit, ' or '.join(POSITIONER_FITS))))
        axis_names: set[str] = set()
        for a, axis in enumerate(pos.axes):
            check_name(f"{base}.axes[{a}].name", axis.name)
            if axis.type not in AXIS_TYPES:
                problems.append(Problem(f"{base}.axes[{a}].type", Note("unknown axis type '{0}' (use rotary or linear)", axis.type)))
            if axis.name in axis_names:
                problems.append(Problem(f"{base}.axes[{a}].name", Note("duplicate axis name '{0}'", axis.name)))
            axis_names.add(axis.name)
            for t, touch in enumerate(axis.touches):
                if len(touch.joints) != len(pos.axes):
                    problems.append(Problem(
                        f"{base}.axes[{a}].touches[{t}].joints",
                        Note("expected {0} joint values (one per axis), got {1}", len(pos.axes), len(touch.joints)),
                    ))
        for c, touch in enumerate(pos.checks):
            if len(touch.joints) != len(pos.axes):
                problems.append(Problem(f"{base}.checks[{c}].joints", Note("expected {0} joint values, got {1}", len(pos.axes), len(touch.joints))))
    carried: set[str] = set()
    for i, track in enumerate(session.tracks):
        check_robot(f"tracks[{i}].robot", track.robot, "robot on the track")
        if track.robot in carried:
            problems.append(Problem(f"tracks[{i}].robot", Note("robot '{0}' is on two tracks", track.robot)))
        carried.add(track.robot)
    for q, pair in enumerate(session.pairs):
        base = f"pairs[{q}]"
        check_robot(f"{base}.master", pair.master, "master")
        check_robot(f"{base}.slave", pair.slave, "slave")
        if pair.master == pair.slave:
            problems.append(Problem(f"{base}.slave", Note("master and slave are the same robot '{0}'", pair.master)))
        if pair.master in carried:
            problems.append(Problem(f"{base}.master", Note("robot '{0}' rides a track: make it the slave of the pair (track values are recorded for the slave)", pair.master)))
        if pair.method not in PAIR_METHODS:
            problems.append(Problem(f"{base}.method", Note("unknown method '{0}' (use {1})", pair.method, ' or '.join(PAIR_METHODS))))
    return problems
