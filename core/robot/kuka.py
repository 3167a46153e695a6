"""KUKA KR C4 (KSS 8) over KUKAVARPROXY (TCP 7000) with the ``py-openshowvar`` library.

URL: ``kuka://HOST[:PORT]?var=$POS_ACT`` (port 7000; ``var`` defaults to ``$POS_ACT``).

``$POS_ACT`` is an E6POS structure, sent as text such as
``{E6POS: X 1054.2,Y 145.5,Z -107.7,A 90.0,B 0.0,C 180.0,S 2,T 35,E1 -30.0,E2 0.0,E3 0.0,...}``:
X, Y, Z in mm in the **current base** ($BASE; use BASE 0 / $WORLD-aligned
robroot for the robot's own base) with the current tool, A, B, C in deg in
KUKA's convention (``Rz(A) Ry(B) Rx(C)``), S/T the posture bits and
E1..E6 the external axes (deg for rotary, mm for linear axes).
:func:`parse_kuka_struct` reads that form and the ``$AXIS_ACT`` (E6AXIS)
form robustly: any case, any spacing, exponents, no type prefix.
"""

from __future__ import annotations

import re
from typing import Any

import numpy as np
from numpy.typing import NDArray

from core.geometry.poses import matrix_from_convention
from core.note import Note, note_of, os_reason

from .base import (
    BadRobotURLError,
    MalformedAnswerError,
    RobotLostError,
    RobotReading,
    ThreadedRobot,
    require_extra,
)
from .net import probe_port
from .urls import parse_robot_url

__all__ = ["KukaRobot", "kuka_external_axes", "kuka_pose_to_transform", "parse_kuka_struct"]

_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_FIELD = re.compile(rf"^\s*([A-Za-z_$][A-Za-z0-9_]*)\s+({_NUMBER})\s*$")


def parse_kuka_struct(text: str | bytes) -> tuple[str, dict[str, float]]:
    """``(type name, {field: value})`` from a KRL structure value.

    ``"{E6POS: X 1.0,Y 2,Z 3E1,A 0,B 0,C 0,S 6,T 27,E1 5}"`` gives
    ``("E6POS", {"X": 1.0, ..., "E1": 5.0})``; field names are upper-cased and
    the type name is optional (``"{X 1, Y 2}"`` gives ``("", ...)``).

    Raises
    ------
    ValueError
        Naming what is wrong: no braces, a field that is not ``NAME number``,
        a duplicate field.
    """
    if isinstance(text, bytes):
        text = text.decode("latin-1")
    s = text.strip().rstrip("\x00").strip()
    if not (s.startswith("{") and s.endswith("}")):
        raise ValueError(Note("expected a KRL structure in braces, got {0!r}", s[:60]))
    body = s[1:-1].strip()
    type_name = ""
    m = re.match(r"^([A-Za-z_][A-Za-z0-9_]*)\s*:", body)
    if m:
        type_name = m.group(1).upper()
        body = body[m.end():]
    fields: dict[str, float] = {}
    for part in body.split(","):
        if not part.strip():
            continue
        fm = _FIELD.match(part)
        if fm is None:
            raise ValueError(Note("cannot read field {0!r} (expected NAME number)", part.strip()[:40]))
        name = fm.group(1).upper()
        if name in fields:
            raise ValueError(Note("field {0} appears twice", name))
        fields[name] = float(fm.group(2))
    if not fields:
        raise ValueError(Note("the structure has no fields"))
    return type_name, fields


def kuka_pose_to_transform(fields: dict[str, float]) -> NDArray[np.float64]:
    """4x4 transform (mm) from the X, Y, Z (mm), A, B, C (deg) fields of a FRAME/POS/E6POS.

    Raises
    ------
    ValueError
        A field missing (naming it) or not finite.
    """
    missing = [k for k in ("X", "Y", "Z", "A", "B", "C") if k not in fields]
    if missing:
        raise ValueError(Note("no {0} in the pose (fields: {1})", missing[0], ', '.join(fields) or Note("none")))
    values = np.array([fields[k] for k in ("X", "Y", "Z", "A", "B", "C")], dtype=np.float64)
    if not np.all(np.isfinite(values)):
        raise ValueError(Note("pose values must be finite"))
    T = np.eye(4)
    T[:3, :3] = matrix_from_convention("kuka_abc", values[3:])
    T[:3, 3] = values[:3]
    return T


def kuka_external_axes(fields: dict[str, float]) -> dict[str, float | None]:
    """``{'E1': .., ...}`` in axis order from an E6POS/E6AXIS (KUKA has no "unused" marker)."""
    names = sorted((k for k in fields if re.fullmatch(r"E\d+", k)), key=lambda k: int(k[1:]))
    return {k: fields[k] for k in names}


class KukaRobot(ThreadedRobot):
    """KUKA controller through KUKAVARPROXY, polling ``$POS_ACT`` with ``py-openshowvar``."""

    CONTROLLER = "KUKA"

    def __init__(self, url: str, **kwargs: Any) -> None:
        super().__init__(url, **kwargs)
        parsed = parse_robot_url(url)
        if parsed.scheme != "kuka":
            raise BadRobotURLError(url, Note("expected a kuka:// URL"), self.CONTROLLER)
        parsed.check_options({"var"})
        self.host, self.port = parsed.host, int(parsed.port or 7000)
        self.variable = parsed.option("var", "$POS_ACT")
        if not re.fullmatch(r"\$?[A-Za-z_][A-Za-z0-9_]*", self.variable):
            raise BadRobotURLError(url, Note("option 'var': not a KRL variable name: {0!r}", self.variable), self.CONTROLLER)
        # Imported here, not at module level: py-openshowvar is the optional
        # extra ``basecal[kuka]``; the base install stays light.
        self._osv: Any = require_extra("py_openshowvar", "kuka", url, self.CONTROLLER)
        self._client: Any = None

    def _open(self) -> None:
        # py-openshowvar connects in its constructor without a timeout and hides
        # a refused connection: probe first so the reason is clear and quick.
        probe_port(self, self.host, self.port, self.io_timeout,
                   Note("is KUKAVARPROXY running on the controller, port 7000 open?"))
        client = self._osv.openshowvar(self.host, self.port)
        client.sock.settimeout(self.io_timeout)
        try:
            client.sock.getpeername()
        except OSError:
            client.close()
            raise self.error(RobotLostError, Note("KUKAVARPROXY closed the connection at once")) from None
        self._client = client

    def _poll(self) -> RobotReading | None:
        try:
            value = self._client.read(self.variable, debug=False)
        except TimeoutError:
            return None
        except OSError as exc:
            raise self.error(RobotLostError, Note("KUKAVARPROXY connection lost ({0})", os_reason(exc))) from None
        except Exception as exc:  # noqa: BLE001 - py-openshowvar lets struct.error through on a short answer
            if getattr(self._client, "rsp", None) == b"":
                raise self.error(RobotLostError, Note("KUKAVARPROXY closed the connection")) from None
            raise self.error(MalformedAnswerError, Note("cannot decode the KUKAVARPROXY answer ({0})", exc)) from None
        if value is None:
            rsp = getattr(self._client, "rsp", None)
            if rsp == b"":
                raise self.error(RobotLostError, Note("KUKAVARPROXY closed the connection"))
            raise self.error(MalformedAnswerError, Note("KUKAVARPROXY did not confirm reading {0} (unknown variable or answer to another request)", self.variable))
        try:
            type_name, fields = parse_kuka_struct(value)
            if type_name in ("E6AXIS", "AXIS") or (not {"X", "Y", "Z"} & set(fields) and "A1" in fields):
                raise ValueError(Note("{0} is a joint value ({1}), not a pose; read $POS_ACT",
                                      self.variable, type_name or Note("axis")))
            T = kuka_pose_to_transform(fields)
        except ValueError as exc:
            raise self.error(MalformedAnswerError, Note("{0}: {1}", self.variable, note_of(exc))) from None
        return self.reading(T, kuka_external_axes(fields))

    def _close(self) -> None:
        client, self._client = self._client, None
        if client is not None:
            client.close()
