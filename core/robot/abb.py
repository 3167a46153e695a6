"""ABB IRC5 (RobotWare 6) over Robot Web Services with the ``abb-robot-client`` library.

URL: ``abb://HOST[:PORT]?mechunit=ROB_1&tool=tool0&wobj=wobj0&coordinate=Base&user=..&password=..``
(port 80; user ``Default User`` / ``robotics`` unless given).

The driver reads ``GET /rw/motionsystem/mechunits/{mechunit}/robtarget?tool=..&wobj=..&coordinate=..``:
``x, y, z`` in mm, the orientation as quaternion ``q1..q4`` (q1 the scalar part)
and the external axes ``eax_a..eax_f`` (deg for rotary, mm for linear axes;
``9E9`` - sent as ``8.999999e+09`` - marks an unused axis, reported as None).

``coordinate=Base`` (the default) gives the TCP in the robot's base frame; with
a work object other than ``wobj0``, use ``coordinate=Wobj`` deliberately.

ABB's Robot Web Services manual names the external axes of this resource
``eax_a``..``eax_f``; ``abb-robot-client`` 0.4's ``get_robtarget`` reads
``eaxa``..``eaxf`` instead. The driver uses ``get_robtarget`` and, when the
controller answers with the documented names, parses the same answer itself.
RobotWare 7 (RWS 2.0: HTTPS, other media types) is not supported by
``abb-robot-client`` 0.4.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
from numpy.typing import NDArray

from core.geometry.poses import matrix_from_convention
from core.note import Note, note_of

from .base import (
    BadRobotURLError,
    MalformedAnswerError,
    RobotConnectError,
    RobotError,
    RobotLostError,
    RobotReading,
    ThreadedRobot,
    require_extra,
)
from .net import probe_port
from .urls import parse_robot_url

__all__ = ["EAX_NAMES", "UNUSED_AXIS", "ABBRobot", "abb_external_axes", "abb_robtarget_to_transform"]

EAX_NAMES = ("eax_a", "eax_b", "eax_c", "eax_d", "eax_e", "eax_f")
#: RAPID's "no axis" value is 9E9; anything this large means unused.
UNUSED_AXIS = 8.9e9


def abb_robtarget_to_transform(xyz: Any, quaternion: Any) -> NDArray[np.float64]:
    """4x4 transform (mm) from a robtarget's ``trans`` (mm) and ``rot`` ``[q1, q2, q3, q4]`` (q1 scalar).

    Raises
    ------
    ValueError
        Not 3 + 4 finite numbers, or a zero quaternion.
    """
    t = np.asarray(xyz, dtype=np.float64).reshape(-1)
    q = np.asarray(quaternion, dtype=np.float64).reshape(-1)
    if t.size != 3 or not np.all(np.isfinite(t)):
        raise ValueError(Note("position: expected 3 finite numbers, got {0}", list(t)))
    if q.size != 4 or not np.all(np.isfinite(q)):
        raise ValueError(Note("orientation: expected 4 finite numbers q1..q4, got {0}", list(q)))
    n = float(np.linalg.norm(q))
    if abs(n - 1.0) > 1e-3:
        raise ValueError(Note("orientation: quaternion norm is {0:.6f}, not 1", n))
    T = np.eye(4)
    T[:3, :3] = matrix_from_convention("abb_quat", q)
    T[:3, 3] = t
    return T


def abb_external_axes(values: Any) -> dict[str, float | None]:
    """``{'eax_a': .., ..}`` from six values; 9E9 (unused) becomes None."""
    v = np.asarray(values, dtype=np.float64).reshape(-1)
    if v.size != 6 or not np.all(np.isfinite(v)):
        raise ValueError(Note("external axes: expected 6 finite numbers, got {0}", list(v)))
    return {name: (None if abs(x) >= UNUSED_AXIS else float(x)) for name, x in zip(EAX_NAMES, v)}


def _state_values(state: Mapping[str, Any]) -> tuple[list[Any], list[Any], list[Any]]:
    """trans, rot, eax from an ``ms-robtargets`` state (documented or library key names)."""
    missing = [k for k in ("x", "y", "z", "q1", "q2", "q3", "q4") if k not in state]
    if missing:
        raise ValueError(Note("robtarget answer lacks '{0}'", missing[0]))
    eax = []
    for name in EAX_NAMES:
        key = name if name in state else name.replace("_", "")
        if key not in state:
            raise ValueError(Note("robtarget answer lacks '{0}'", name))
        eax.append(state[key])
    return [state[k] for k in "xyz"], [state[k] for k in ("q1", "q2", "q3", "q4")], eax


class ABBRobot(ThreadedRobot):
    """ABB controller over RWS 1.0 (RobotWare 6), polled with ``abb-robot-client``."""

    CONTROLLER = "ABB"

    def __init__(self, url: str, **kwargs: Any) -> None:
        super().__init__(url, **kwargs)
        parsed = parse_robot_url(url)
        if parsed.scheme != "abb":
            raise BadRobotURLError(url, Note("expected an abb:// URL"), self.CONTROLLER)
        parsed.check_options({"mechunit", "tool", "wobj", "coordinate", "user", "password"})
        self.host, self.port = parsed.host, int(parsed.port or 80)
        self.mechunit = parsed.option("mechunit", "ROB_1")
        self.tool = parsed.option("tool", "tool0")
        self.wobj = parsed.option("wobj", "wobj0")
        self.coordinate = parsed.option("coordinate", "Base")
        if self.coordinate not in ("Base", "World", "Wobj", "Tool"):
            raise BadRobotURLError(url, Note("option 'coordinate': use Base, World, Wobj or Tool, got {0!r}", self.coordinate),
                                   self.CONTROLLER)
        self._user = parsed.option("user", "Default User")
        self._password = parsed.option("password", "robotics")
        # Imported here, not at module level: abb-robot-client (and requests) is
        # the optional extra ``basecal[abb]``; the base install stays light.
        self._rws: Any = require_extra("abb_robot_client.rws", "abb", url, self.CONTROLLER)
        self._requests: Any = require_extra("requests", "abb", url, self.CONTROLLER)
        self._client: Any = None

    @property
    def base_url(self) -> str:
        return f"http://{self.host}:{self.port}"

    def _open(self) -> None:
        probe_port(self, self.host, self.port, self.io_timeout, Note("is Robot Web Services reachable (WAN port)?"))
        client = self._rws.RWS(self.base_url, self._user, self._password)
        # abb-robot-client sends its requests without a timeout; give its
        # session one, so a silent controller cannot block the driver thread.
        timeout = self.io_timeout
        session = client._session
        plain_request = session.request

        def request_with_timeout(method: str, url: str, **kw: Any) -> Any:
            kw.setdefault("timeout", timeout)
            return plain_request(method, url, **kw)

        session.request = request_with_timeout
        self._client = client

    def _resource(self) -> str:
        return (f"rw/motionsystem/mechunits/{self.mechunit}/robtarget"
                f"?tool={self.tool}&wobj={self.wobj}&coordinate={self.coordinate}")

    def _poll(self) -> RobotReading | None:
        req = self._requests
        client = self._client
        try:
            try:
                target = client.get_robtarget(self.mechunit, self.tool, self.wobj, self.coordinate)
                trans, rot, eax = target.trans, target.rot, target.extax
            except KeyError:
                # the documented key names (eax_a..): parse the same resource ourselves
                doc = client._do_get(self._resource())
                state = doc["_embedded"]["_state"][0]
                if state.get("_type") != "ms-robtargets":
                    raise ValueError(Note("expected an ms-robtargets answer, got {0!r}", state.get('_type'))) from None
                trans, rot, eax = _state_values(state)
        except req.exceptions.Timeout:
            return None
        except req.exceptions.ConnectionError as exc:
            raise self.error(RobotLostError, Note("RWS connection lost ({0})", type(exc).__name__)) from None
        except self._rws.ABBException as exc:
            raise self.error(RobotError, Note("RWS error {0}: {1}", exc.code, exc)) from None
        except (ValueError, KeyError, IndexError, TypeError) as exc:
            raise self.error(MalformedAnswerError, Note("malformed robtarget answer: {0}", note_of(exc))) from None
        except Exception as exc:  # noqa: BLE001 - abb-robot-client raises bare Exception for HTTP errors
            text = str(exc)
            if "401" in text:
                raise self.error(RobotConnectError, Note("RWS refused the login (user/password?)")) from None
            raise self.error(RobotError, Note("RWS: {0}", text)) from None
        try:
            T = abb_robtarget_to_transform(np.asarray(trans, dtype=float), np.asarray(rot, dtype=float))
            axes = abb_external_axes(np.asarray(eax, dtype=float))
        except ValueError as exc:
            raise self.error(MalformedAnswerError, Note("malformed robtarget: {0}", note_of(exc))) from None
        return self.reading(T, axes)

    def _close(self) -> None:
        client, self._client = self._client, None
        if client is not None:
            client._session.close()
