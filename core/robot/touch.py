"""A session touch from a controller reading (independent of Qt and of the session model)."""

from __future__ import annotations

import datetime as _dt
from collections.abc import Mapping, Sequence
from typing import Any

from core.note import Note

from .base import RobotError, RobotReading

__all__ = ["record_touch"]


def record_touch(
    robot_reading: RobotReading,
    positioner_axes_map: Sequence[str | int] | Mapping[str, str | int],
    *,
    alignment: str = "laser",
    aligned_at: str | None = None,
) -> dict[str, Any]:
    """The fields of a session touch read from the controller.

    Parameters
    ----------
    robot_reading : RobotReading
        The controller reading taken at the touch.
    positioner_axes_map : sequence or mapping
        Which external axis gives each positioner joint, in the positioner's
        axis order: names (``"E1"``, ``"eax_a"``) or indices into
        ``robot_reading.external_axes``; a mapping ``{axis name: external axis}``
        keeps its order and also names the axes. Empty for a positioner whose
        joint values are not on this controller (then ``joints`` is empty and
        must be filled in by hand).
    alignment : str
        ``"laser"`` (recorded on ALIGNED) or ``"visual"``.
    aligned_at : str, optional
        ISO time the laser reported alignment (default: the reading's time).

    Returns
    -------
    dict
        ``xyz`` (mm, robot base), ``joints`` (deg / mm as the controller
        reports them), ``rotation`` (3x3 list), ``alignment``, ``aligned_at``,
        ``source: "controller"``, ``controller``, ``url``, ``read_at`` (ISO time)
        and ``external_axes`` (the names used).

    Raises
    ------
    RobotError
        A mapped external axis that the controller does not report, or reports
        as unused (ABB 9E9), naming it.
    """
    axes = robot_reading.external_axes
    names = list(axes)
    if isinstance(positioner_axes_map, Mapping):
        wanted = list(positioner_axes_map.values())
        labels = list(positioner_axes_map.keys())
    else:
        wanted = list(positioner_axes_map)
        labels = []
    used: list[str] = []
    joints: list[float] = []
    for entry in wanted:
        if isinstance(entry, int) and not isinstance(entry, bool):
            if not 0 <= entry < len(names):
                raise RobotError(robot_reading.url, _no_axis(str(entry), robot_reading), robot_reading.controller)
            name = names[entry]
        else:
            name = str(entry)
            if name not in axes:
                match = [n for n in names if n.lower() == name.lower()]
                if not match:
                    raise RobotError(robot_reading.url, _no_axis(name, robot_reading), robot_reading.controller)
                name = match[0]
        value = axes[name]
        if value is None:
            raise RobotError(robot_reading.url, Note("external axis {0} is not in use on this controller", name),
                             robot_reading.controller)
        used.append(name)
        joints.append(float(value))
    read_at = _dt.datetime.fromtimestamp(robot_reading.received_at, _dt.timezone.utc).isoformat()
    touch: dict[str, Any] = {
        "xyz": [float(v) for v in robot_reading.xyz],
        "joints": joints,
        "rotation": robot_reading.rotation.tolist(),
        "alignment": alignment,
        "aligned_at": aligned_at or read_at,
        "source": "controller",
        "controller": robot_reading.controller,
        "url": robot_reading.url,
        "read_at": read_at,
        "external_axes": used,
    }
    if labels:
        touch["axes"] = labels
    return touch


def _no_axis(name: str, reading: RobotReading) -> str:
    if not reading.external_axes:
        if reading.controller == "UR":
            return Note("the controller reports no external axes, so there is no '{0}' (a UR arm has no external axes: type "
                        "the positioner joints)", name)
        return Note("the controller reports no external axes, so there is no '{0}'", name)
    return Note("no external axis '{0}' (the controller reports {1})", name, ', '.join(reading.external_axes))
