"""Structural edits of a session as pure functions, so the GUI, the CLI and the Python API make the same edits.

Each function takes a :class:`~core.model.session.Session` and returns an
edited deep copy; the given session is never changed.  An edit the rules
refuse raises :class:`EditError` with the reason in the operator's words
(the GUI shows it on the status bar).  The rules:

- robot, positioner and axis names are non-empty; a positioner name is
  unique among positioners and robots, an axis name within its positioner;
- renaming a robot renames it everywhere it is used (positioners'
  ``measured_by``, pairs' master and slave, the world);
- a robot in use (by a positioner or a pair) cannot be removed;
- adding an axis gives every existing touch and check of that positioner a
  joint value 0 for it; removing one removes that joint value;
- a positioner has 1 to :data:`~core.model.session.MAX_AXES` axes;
- a pair joins two different robots.
"""
from __future__ import annotations

import copy
import math
from collections.abc import Callable, Sequence
from functools import wraps
from typing import Concatenate, ParamSpec

from core.note import Note

from .provenance import source_after
from .session import MAX_AXES, PAIR_METHODS, POSITIONER_FITS, Axis, Pair, Positioner, Session, Track

P = ParamSpec("P")
DEFAULT_AXES = ("tilt", "turn")


class EditError(ValueError):
    """An edit the session rules refuse; ``str()`` is the reason."""


def _on_copy(edit: Callable[Concatenate[Session, P], None]) -> Callable[Concatenate[Session, P], Session]:
    """Run ``edit`` on a deep copy of the session and return the copy."""
    @wraps(edit)
    def run(session: Session, *args: P.args, **kwargs: P.kwargs) -> Session:
        out = copy.deepcopy(session)
        edit(out, *args, **kwargs)
        return out
    return run


def unique_name(prefix: str, taken: Sequence[str], start: int = 1) -> str:
    """``prefix`` followed by the first number from ``start`` that makes a name not in ``taken``."""
    i = start
    while f"{prefix}{i}" in taken:
        i += 1
    return f"{prefix}{i}"


def check_name(name: str, taken: Sequence[str], what: str) -> None:
    """Refuse an empty name or one in ``taken`` (EditError)."""
    if not name:
        raise EditError(Note("the {0} name must not be empty", what))
    if name in taken:
        raise EditError(Note("there is already a {0} (or robot) named '{1}'", what, name))


# ---------------------------------------------------------------- session
@_on_copy
def set_name(s: Session, name: str) -> None:
    """The session's name (stripped)."""
    s.name = name.strip()


# ---------------------------------------------------------------- robots
@_on_copy
def add_robot(s: Session, name: str) -> None:
    """Append robot ``name``."""
    name = name.strip()
    check_name(name, s.robots, Note("robot"))
    s.robots.append(name)


@_on_copy
def rename_robot(s: Session, old: str, new: str) -> None:
    """Rename robot ``old`` to ``new`` everywhere it is used: positioners, pairs and the world."""
    new = new.strip()
    if old not in s.robots:
        raise EditError(Note("unknown robot '{0}'", old))
    check_name(new, [r for r in s.robots if r != old], Note("robot"))
    s.robots[s.robots.index(old)] = new
    for p in s.positioners:
        if p.measured_by == old:
            p.measured_by = new
    for q in s.pairs:
        q.master = new if q.master == old else q.master
        q.slave = new if q.slave == old else q.slave
    if s.world == old:
        s.world = new


@_on_copy
def remove_robot(s: Session, name: str) -> None:
    """Remove robot ``name`` (refused while a positioner or a pair uses it); the world falls back to the first robot."""
    if name not in s.robots:
        raise EditError(Note("unknown robot '{0}'", name))
    users = [f"positioner {p.name}" for p in s.positioners if p.measured_by == name]
    users += [f"pair {q.master}-{q.slave}" for q in s.pairs if name in (q.master, q.slave)]
    if users:
        raise EditError(Note("robot '{0}' is used by {1}: change or remove that first", name, ', '.join(users)))
    s.robots.remove(name)
    if s.world == name:
        s.world = None


@_on_copy
def set_world(s: Session, robot: str | None) -> None:
    """Make ``robot``'s base the world (None or "": the first robot)."""
    robot = robot or None
    if robot is not None and robot not in s.robots:
        raise EditError(Note("unknown robot '{0}'", robot))
    s.world = robot


# ---------------------------------------------------------------- positioners
@_on_copy
def add_positioner(s: Session, name: str = "", measured_by: str | None = None, axes: Sequence[str] = DEFAULT_AXES) -> None:
    """Append a positioner (default name ``P1``, ``P2``...; measured by the first robot, added as ``A`` if there is none)."""
    n = name.strip() or unique_name("P", [p.name for p in s.positioners])
    check_name(n, [p.name for p in s.positioners] + s.robots, Note("positioner"))
    if not s.robots:
        s.robots.append("A")
    by = measured_by or s.robots[0]
    s.positioners.append(Positioner(n, by, [Axis(a) for a in axes]))


@_on_copy
def remove_positioner(s: Session, index: int) -> None:
    """Remove positioner ``index``."""
    s.positioners.pop(index)


@_on_copy
def rename_positioner(s: Session, index: int, name: str) -> None:
    """Rename positioner ``index`` (unique among positioners and robots)."""
    name = name.strip()
    others = [p.name for i, p in enumerate(s.positioners) if i != index] + s.robots
    check_name(name, others, Note("positioner"))
    s.positioners[index].name = name


@_on_copy
def set_measured_by(s: Session, index: int, robot: str) -> None:
    """The robot that measures positioner ``index``."""
    if robot not in s.robots:
        raise EditError(Note("unknown robot '{0}'", robot))
    s.positioners[index].measured_by = robot


@_on_copy
def set_fit(s: Session, index: int, fit: str) -> None:
    """The fit of positioner ``index`` (one of :data:`~core.model.session.POSITIONER_FITS`)."""
    if fit not in POSITIONER_FITS:
        raise EditError(Note("unknown fit '{0}'", fit))
    s.positioners[index].fit = fit


@_on_copy
def set_nominal(s: Session, index: int, key: str, value: float | None) -> None:
    """Nominal value ``key`` of positioner ``index`` (None removes it)."""
    nominal = s.positioners[index].nominal
    if value is None:
        nominal.pop(key, None)
    else:
        nominal[key] = float(value)


@_on_copy
def set_tolerance(s: Session, index: int, key: str, value: float | None) -> None:
    """Tolerance of nominal check ``key`` (``positioners[i].tolerance.<key>``, kept in ``extra``); None removes it."""
    if value is not None and not (math.isfinite(value) and value > 0):
        raise EditError(Note("Tolerance {0}: must be a positive number, got {1:g}", key, value))
    pos = s.positioners[index]
    old = pos.extra.get("tolerance")
    tol = dict(old) if isinstance(old, dict) else {}
    if value is None:
        tol.pop(key, None)
    else:
        tol[key] = float(value)
    if tol:
        pos.extra["tolerance"] = tol
    else:
        pos.extra.pop("tolerance", None)


# ---------------------------------------------------------------- axes
@_on_copy
def add_axis(s: Session, index: int, name: str = "") -> None:
    """Append an axis to positioner ``index``; every existing touch and check gets joint value 0 for it (not read
    from a controller: a touch whose joints were read has them typed now, see :mod:`core.model.provenance`)."""
    pos = s.positioners[index]
    if len(pos.axes) >= MAX_AXES:
        raise EditError(Note("a positioner has at most {0} axes", MAX_AXES))
    n = name.strip() or unique_name("axis ", [a.name for a in pos.axes], start=len(pos.axes) + 1)
    check_name(n, [a.name for a in pos.axes], Note("axis"))
    for t in [t for a in pos.axes for t in a.touches] + pos.checks:
        t.joints.append(0.0)
        t.source = source_after(t, typed={"joints"})
    pos.axes.append(Axis(n))


@_on_copy
def remove_axis(s: Session, index: int, axis: int) -> None:
    """Remove axis ``axis`` of positioner ``index`` and its joint value from every remaining touch and check."""
    pos = s.positioners[index]
    if len(pos.axes) <= 1:
        raise EditError(Note("a positioner needs at least one axis"))
    pos.axes.pop(axis)
    for t in [t for a in pos.axes for t in a.touches] + pos.checks:
        if axis < len(t.joints):
            t.joints.pop(axis)


@_on_copy
def rename_axis(s: Session, index: int, axis: int, name: str) -> None:
    """Rename axis ``axis`` of positioner ``index`` (unique within the positioner)."""
    name = name.strip()
    pos = s.positioners[index]
    check_name(name, [a.name for i, a in enumerate(pos.axes) if i != axis], Note("axis"))
    pos.axes[axis].name = name


# ---------------------------------------------------------------- pairs
@_on_copy
def add_pair(s: Session, master: str | None = None, slave: str | None = None) -> None:
    """Append a pair (default: the first robot and the first robot not yet paired with it)."""
    if len(s.robots) < 2:
        raise EditError(Note("a pair needs two robots: add a robot first"))
    m = master or s.robots[0]
    taken = {(q.master, q.slave) for q in s.pairs}
    sl = slave or next((r for r in s.robots if r != m and (m, r) not in taken), None)
    if sl is None:
        raise EditError(Note("every robot is already paired with {0}", m))
    if m == sl:
        raise EditError(Note("master and slave must be different robots"))
    s.pairs.append(Pair(m, sl))


@_on_copy
def remove_pair(s: Session, index: int) -> None:
    """Remove pair ``index``."""
    s.pairs.pop(index)


@_on_copy
def set_pair_robots(s: Session, index: int, master: str, slave: str) -> None:
    """Master and slave of pair ``index`` (two different robots)."""
    if master == slave:
        raise EditError(Note("master and slave must be different robots"))
    s.pairs[index].master, s.pairs[index].slave = master, slave


@_on_copy
def set_pair_method(s: Session, index: int, method: str) -> None:
    """Method of pair ``index`` (one of :data:`~core.model.session.PAIR_METHODS`)."""
    if method not in PAIR_METHODS:
        raise EditError(Note("unknown method '{0}'", method))
    s.pairs[index].method = method



@_on_copy
def set_rides_track(s: Session, robot: str, on: bool) -> None:
    """Declare ``robot`` on a track (an empty ``tracks`` entry: its pair touches then record track values)
    or standing still (its track entry and the track values of the pairs it is the slave of removed).

    A track with touches of its own is not removed (EditError): delete them first.
    """
    if robot not in s.robots:
        raise EditError(f"no robot named '{robot}'")
    track = s.track_of(robot)
    if on:
        led = next((p for p in s.pairs if p.master == robot), None)
        if led is not None:
            raise EditError(f"robot {robot} is the master of pair {led.master}-{led.slave}: a robot on a track must be "
                            f"the slave of its pairs (its track values are recorded with the slave's readings)")
        if track is None and not any(p.slave == robot and s.slave_rides_track(p) for p in s.pairs):
            s.tracks.append(Track(robot))
        return
    if track is not None and track.touches:
        raise EditError(f"robot {robot}'s track has {len(track.touches)} touches of its own: remove them from the file first")
    s.tracks = [t for t in s.tracks if t.robot != robot]
    for p in s.pairs:
        if p.slave == robot:
            for t in (*p.touches, *p.checks):
                t.track = None


__all__ = [
    "DEFAULT_AXES", "EditError", "add_axis", "add_pair", "add_positioner", "add_robot", "check_name", "remove_axis",
    "remove_pair", "remove_positioner", "remove_robot", "rename_axis", "rename_positioner", "rename_robot",
    "set_fit", "set_measured_by", "set_name", "set_nominal", "set_pair_method", "set_pair_robots", "set_rides_track",
    "set_tolerance",
    "set_world", "unique_name",
]
