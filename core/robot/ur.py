"""Universal Robots over RTDE (port 30004) with the ``ur-rtde`` library's receive interface.

URL: ``ur://HOST`` (options: ``freq`` = RTDE output frequency in Hz, default 25).
``ur-rtde`` always uses port 30004; a port in the URL is rejected rather than
ignored. Only the receive interface is used: no program has to run on the
robot and remote control need not be enabled.

Units at the edge: RTDE ``actual_TCP_pose`` is ``[x, y, z, rx, ry, rz]`` in
metres and a rotation vector in rad (in the robot's base frame, for the active
TCP); :func:`ur_pose_to_transform` makes it mm and a rotation matrix.
``actual_q`` (rad) is reported as robot joints in deg. A UR controller has no
external axes: its six joint values are the arm's own, so positioner joint
values must come from elsewhere (typed, or from the positioner's controller).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from core.geometry.poses import matrix_from_convention
from core.note import Note, note_of

from .base import (
    BadRobotURLError,
    MalformedAnswerError,
    RobotConnectError,
    RobotLostError,
    RobotReading,
    ThreadedRobot,
    require_extra,
)
from .net import probe_port
from .urls import parse_robot_url

__all__ = ["RTDE_PORT", "RTDE_VARIABLES", "URRobot", "ur_pose_to_transform"]

RTDE_PORT = 30004
#: The output recipe the driver asks for (RTDE field names).
RTDE_VARIABLES = ["timestamp", "actual_TCP_pose", "actual_q"]


def ur_pose_to_transform(pose: Sequence[float]) -> NDArray[np.float64]:
    """4x4 transform (mm) from a UR pose ``[x, y, z, rx, ry, rz]`` (m, rotation vector in rad).

    Raises
    ------
    ValueError
        Not six finite numbers.
    """
    p = np.asarray(pose, dtype=np.float64).reshape(-1)
    if p.size != 6 or not np.all(np.isfinite(p)):
        raise ValueError(Note("expected 6 finite numbers [x,y,z,rx,ry,rz], got {0}", list(p)))
    T = np.eye(4)
    T[:3, :3] = matrix_from_convention("ur_rotvec", p[3:])
    T[:3, 3] = p[:3] * 1000.0
    return T


class URRobot(ThreadedRobot):
    """UR controller over RTDE (``ur-rtde``'s ``RTDEReceiveInterface``).

    ``ur-rtde`` receives in its own thread; this driver polls its cache and
    treats an unchanged controller time stamp as "nothing new" (so a silent
    controller goes ``stale``, then ``fault``), and ``isConnected() == False``
    as a dropped connection.
    """

    CONTROLLER = "UR"

    def __init__(self, url: str, **kwargs: Any) -> None:
        super().__init__(url, **kwargs)
        parsed = parse_robot_url(url)
        if parsed.scheme != "ur":
            raise BadRobotURLError(url, Note("expected a ur:// URL"), self.CONTROLLER)
        parsed.check_options({"freq"})
        if parsed.port != RTDE_PORT:
            raise BadRobotURLError(url, Note("ur-rtde always connects to port {0}; remove ':{1}'", RTDE_PORT, parsed.port),
                                   self.CONTROLLER)
        self.host = parsed.host
        self.frequency = parsed.float_option("freq", 25.0, minimum=1.0)
        # Imported here, not at module level: ur-rtde is the optional extra
        # ``basecal[ur]`` (a compiled wheel), and the base install stays light.
        self._rtde: Any = require_extra("rtde_receive", "ur", url, self.CONTROLLER)
        self._client: Any = None
        self._last_stamp: float | None = None

    def _open(self) -> None:
        self._last_stamp = None
        # ur-rtde's constructor holds the GIL while it connects and shakes hands,
        # so a dead address would freeze the whole program: probe the port first
        # with a timeout (fast, clear errors for refused / unreachable).
        probe_port(self, self.host, RTDE_PORT, self.io_timeout, Note("is the controller on and RTDE reachable?"))
        try:
            self._client = self._rtde.RTDEReceiveInterface(self.host, self.frequency, list(RTDE_VARIABLES))
        except RuntimeError as exc:
            text = " ".join(str(exc).split())
            if "refused" in text.lower():
                raise self.error(RobotConnectError, Note("connection refused on port {0}", RTDE_PORT)) from None
            raise self.error(RobotConnectError, Note("cannot connect to RTDE port {0} ({1})", RTDE_PORT, text)) from None

    def _poll(self) -> RobotReading | None:
        client = self._client
        try:
            if not client.isConnected():
                raise self.error(RobotLostError, Note("RTDE connection lost"))
            stamp = float(client.getTimestamp())
            pose = list(client.getActualTCPPose())
            q = list(client.getActualQ())
        except RuntimeError as exc:
            raise self.error(RobotLostError, Note("RTDE read failed ({0})", exc)) from None
        if self._last_stamp is not None and stamp == self._last_stamp:
            return None
        self._last_stamp = stamp
        try:
            T = ur_pose_to_transform(pose)
        except ValueError as exc:
            raise self.error(MalformedAnswerError, Note("actual_TCP_pose: {0}", note_of(exc))) from None
        joints = tuple(float(np.degrees(v)) for v in q) if len(q) == 6 else ()
        return self.reading(T, {}, joints=joints, controller_time=stamp)

    def _close(self) -> None:
        client, self._client = self._client, None
        if client is not None:
            client.disconnect()
