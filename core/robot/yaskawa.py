"""Yaskawa Motoman (DX100 / DX200 / YRC1000) over the High-Speed Ethernet Server (HSES, UDP 10040).

URL: ``yaskawa://HOST[:PORT]?robot=1&station=1&ppu=1000,1000`` (port 10040).

No client library: this module speaks the documented packet format itself
(Yaskawa, "DX100 Options - Instructions for High-Speed Ethernet Server
Function", HW1480958, sections 3.1-3.3; and Yaskawa's knowledge-base article
"High Speed Ethernet Server - Read Position Data"). Little-endian UDP packets:

* a 32-byte header: ``"YERC"``, ``uint16`` header size (32), ``uint16`` data
  size, ``uint8`` reserve (3), ``uint8`` division (1 = robot control),
  ``uint8`` ACK (0 request, 1 answer), ``uint8`` request id, ``uint32`` block
  number (0 in requests, 0x80000000 in a single answer), ``"99999999"``;
* request sub-header: ``uint16`` command, ``uint16`` instance, ``uint8``
  attribute, ``uint8`` service, 2 bytes padding; answer sub-header: ``uint8``
  service + 0x80, ``uint8`` status (0 = normal), ``uint8`` added-status size,
  padding, ``uint16`` added status (the error code), padding;
* command 0x75 "robot position data reading": instance 101..108 = robot R1..R8
  in cartesian **base** coordinates, 21..44 = station S1..S24 in pulses;
  service 0x01 (Get_Attribute_All, attribute 0) answers 13 ``int32``: data type
  (0 pulse, 16 base coordinate), form, tool number, user-coordinate number,
  extended form and the data of axes 1..8.

Units: cartesian X, Y, Z in 0.001 mm and Rx, Ry, Rz in 0.0001 deg (Yaskawa's
Rx, Ry, Rz: fixed X-Y-Z angles, :mod:`core.geometry.poses` ``yaskawa_rxyz``) - check
them on your controller before relying on them, they are not in the excerpts
quoted above. Station axes come in encoder pulses; ``ppu`` gives the pulses
per deg (rotary) or per mm (linear) of each station axis (controller
parameters), and the external axes are reported as ``S1``, ``S2``, ... in deg
or mm.
"""

from __future__ import annotations

import itertools
import socket
import struct
from typing import Any

import numpy as np
from numpy.typing import NDArray

from core.geometry.poses import matrix_from_convention
from core.note import Note, note_of, os_reason

from .base import (
    BadRobotURLError,
    MalformedAnswerError,
    RobotConnectError,
    RobotReading,
    ThreadedRobot,
)
from .urls import parse_robot_url

__all__ = [
    "HSES_PORT",
    "POSITION_COMMAND",
    "YaskawaRobot",
    "pack_request",
    "parse_answer",
    "yaskawa_position_to_transform",
]

HSES_PORT = 10040
POSITION_COMMAND = 0x75
GET_ATTRIBUTE_ALL = 0x01
_HEADER = struct.Struct("<4sHHBBBBI8s")
_REQ_SUB = struct.Struct("<HHBBH")
_ANS_SUB = struct.Struct("<BBBBHH")
MAGIC, RESERVE2 = b"YERC", b"99999999"


def pack_request(request_id: int, command: int, instance: int, attribute: int, service: int,
                 data: bytes = b"") -> bytes:
    """An HSES robot-control request packet."""
    head = _HEADER.pack(MAGIC, 32, len(data), 3, 1, 0, request_id & 0xFF, 0, RESERVE2)
    return head + _REQ_SUB.pack(command, instance, attribute, service, 0) + data


def parse_answer(packet: bytes, request_id: int, service: int) -> bytes:
    """The data part of an HSES answer to request ``request_id``.

    Raises
    ------
    ValueError
        Naming what is wrong: size, magic, not an answer, another request's
        answer, or a status other than normal (with the added status code).
    """
    if len(packet) < 32:
        raise ValueError(Note("answer of {0} bytes is shorter than the 32-byte header", len(packet)))
    magic, hsize, dsize, _, division, ack, rid, _block, _ = _HEADER.unpack_from(packet)
    if magic != MAGIC or hsize != 32:
        raise ValueError(Note("not an HSES answer (starts with {0!r})", packet[:4]))
    if ack != 1 or division != 1:
        raise ValueError(Note("not a robot-control answer (ACK {0}, division {1})", ack, division))
    if rid != request_id & 0xFF:
        raise ValueError(Note("answer to request {0}, expected {1}", rid, request_id & 0xFF))
    if len(packet) != 32 + dsize:
        raise ValueError(Note("answer has {0} data bytes, its header says {1}", len(packet) - 32, dsize))
    svc, status, _, _, added, _ = _ANS_SUB.unpack_from(packet, 24)
    if svc != (service | 0x80):
        raise ValueError(Note("answer to service 0x{0:02x}, expected 0x{1:02x}", svc & 0x7F, service))
    if status != 0:
        raise ValueError(Note("controller error: status 0x{0:02x}, added status 0x{1:04x}", status, added))
    return packet[32:]


def yaskawa_position_to_transform(values: Any) -> NDArray[np.float64]:
    """4x4 transform (mm) from the 8 axis values of a base-coordinate answer (0.001 mm, 0.0001 deg)."""
    v = np.asarray(values, dtype=np.float64).reshape(-1)
    if v.size < 6:
        raise ValueError(Note("expected at least 6 axis values, got {0}", v.size))
    T = np.eye(4)
    T[:3, :3] = matrix_from_convention("yaskawa_rxyz", v[3:6] * 1e-4)
    T[:3, 3] = v[:3] * 1e-3
    return T


class YaskawaRobot(ThreadedRobot):
    """Yaskawa controller polled with HSES command 0x75 (robot cartesian; optional station pulses)."""

    CONTROLLER = "Yaskawa"

    def __init__(self, url: str, **kwargs: Any) -> None:
        super().__init__(url, **kwargs)
        parsed = parse_robot_url(url)
        if parsed.scheme != "yaskawa":
            raise BadRobotURLError(url, Note("expected a yaskawa:// URL"), self.CONTROLLER)
        parsed.check_options({"robot", "station", "ppu"})
        self.host, self.port = parsed.host, int(parsed.port or HSES_PORT)
        self.robot_group = self._int_option(parsed.option("robot", "1"), "robot", 1, 8)
        station = parsed.options.get("station")
        self.station = None if station is None else self._int_option(station, "station", 1, 24)
        self.ppu: list[float] = []
        if self.station is not None:
            text = parsed.options.get("ppu")
            if not text:
                raise BadRobotURLError(url, Note("option 'ppu' (pulses per deg or mm of each station axis) is required with 'station'"), self.CONTROLLER)
            try:
                self.ppu = [float(p) for p in text.split(",")]
            except ValueError:
                raise BadRobotURLError(url, Note("option 'ppu': expected numbers separated by commas, got {0!r}", text),
                                       self.CONTROLLER) from None
            if not 1 <= len(self.ppu) <= 8 or not all(p > 0 for p in self.ppu):
                raise BadRobotURLError(url, Note("option 'ppu': 1 to 8 positive numbers"), self.CONTROLLER)
        self._sock: socket.socket | None = None
        self._ids = itertools.count(1)

    def _int_option(self, text: str, name: str, low: int, high: int) -> int:
        try:
            value = int(text)
        except ValueError:
            value = -1
        if not low <= value <= high:
            raise BadRobotURLError(self.url, Note("option '{0}': expected {1}..{2}, got {3!r}", name, low, high, text), self.CONTROLLER)
        return value

    def _open(self) -> None:
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            sock.connect((self.host, self.port))  # connected UDP: a closed port shows as "refused"
        except OSError as exc:
            sock.close()
            raise self.error(RobotConnectError, Note("cannot reach UDP port {0} ({1})", self.port, os_reason(exc))) from None
        sock.settimeout(self.io_timeout)
        self._sock = sock

    def _ask(self, instance: int) -> list[int] | None:
        """The 13 values of a 0x75 answer for ``instance``; None on a timeout."""
        assert self._sock is not None
        rid = next(self._ids) & 0xFF
        try:
            self._sock.send(pack_request(rid, POSITION_COMMAND, instance, 0, GET_ATTRIBUTE_ALL))
            for _ in range(16):  # skip a few late answers to earlier requests, not forever
                packet = self._sock.recv(2048)
                try:
                    data = parse_answer(packet, rid, GET_ATTRIBUTE_ALL)
                except ValueError as exc:
                    if "answer to request" in str(exc):
                        continue  # a late answer to an earlier request
                    raise self.error(MalformedAnswerError, Note("HSES 0x75 instance {0}: {1}", instance, note_of(exc))) from None
                break
            else:
                return None
        except TimeoutError:
            return None
        except ConnectionRefusedError:
            raise self.error(RobotConnectError, Note("no HSES server on UDP port {0} (is the High-Speed Ethernet Server function enabled?)", self.port)) from None
        if len(data) != 52:
            raise self.error(MalformedAnswerError, Note("HSES 0x75 instance {0}: expected 52 data bytes, got {1}", instance, len(data)))
        return list(struct.unpack("<13i", data))

    def _poll(self) -> RobotReading | None:
        robot = self._ask(100 + self.robot_group)
        if robot is None:
            return None
        if robot[0] != 16:
            raise self.error(MalformedAnswerError, Note("robot R{0}: data type {1}, expected 16 (base coordinates)", self.robot_group, robot[0]))
        axes: dict[str, float | None] = {}
        if self.station is not None:
            station = self._ask(20 + self.station)
            if station is None:
                return None
            if station[0] != 0:
                raise self.error(MalformedAnswerError, Note("station S{0}: data type {1}, expected 0 (pulses)", self.station, station[0]))
            axes = {f"S{i + 1}": station[5 + i] / ppu for i, ppu in enumerate(self.ppu)}
        return self.reading(yaskawa_position_to_transform(robot[5:13]), axes)

    def _close(self) -> None:
        sock, self._sock = self._sock, None
        if sock is not None:
            sock.close()
