"""Options of a simulated LaserBuzz board and their ``sim://`` URL syntax.

Every option is checked when the URL is parsed; a bad one raises
:class:`ValueError` with one line naming it (``sim option 'tol': must be >= 0,
got '-1'``). The options are listed in :mod:`core.sensor.simulator`.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from urllib.parse import parse_qs, urlsplit

from core.note import Note

from .sim_physics import DEFAULT_CAPTURE, Vec3

__all__ = ["FAULT_MODES", "MAX_SIM_COORDINATE", "SimOptions", "Vec3"]

#: Fault modes understood by the ``fault`` URL option.
FAULT_MODES = ("garbage", "silent", "nohello", "noreset")
#: Simulated coordinates (mm) beyond this are refused: a typo, not a cell.
MAX_SIM_COORDINATE = 1e6


def _vec(text: str, name: str) -> Vec3:
    parts = text.split(",")
    if len(parts) != 3:
        raise ValueError(Note("sim option {0!r}: expected x,y,z, got {1!r}", name, text))
    try:
        x, y, z = (float(p) for p in parts)
    except ValueError:
        raise ValueError(Note("sim option {0!r}: expected 3 numbers, got {1!r}", name, text)) from None
    if not all(math.isfinite(v) and abs(v) <= MAX_SIM_COORDINATE for v in (x, y, z)):
        raise ValueError(Note("sim option {0!r}: expected 3 finite numbers within +-{1:g} mm, got {2!r}", name, MAX_SIM_COORDINATE, text))
    if name == "axis" and x == y == z == 0.0:
        raise ValueError(Note("sim option {0!r}: the hole axis direction must not be zero, got {1!r}", name, text))
    return (x, y, z)


def _float(text: str, name: str, minimum: float = 0.0) -> float:
    try:
        value = float(text)
    except ValueError:
        raise ValueError(Note("sim option {0!r}: expected a number, got {1!r}", name, text)) from None
    if not math.isfinite(value):
        raise ValueError(Note("sim option {0!r}: expected a finite number, got {1!r}", name, text))
    if not value >= minimum:
        raise ValueError(Note("sim option {0!r}: must be >= {1:g}, got {2!r}", name, minimum, text))
    return value


def _firmware(text: str) -> str:
    """The simulated firmware name: what the board sends in HELLO, so one short token."""
    if not re.fullmatch(r"[A-Za-z0-9._+-]{1,32}", text):
        raise ValueError(Note("sim option 'fw': expected 1-32 letters, digits or . _ + -, got {0!r}", text[:40]))
    return text


@dataclass(frozen=True)
class SimOptions:
    """Options of a simulated board, usually parsed from a ``sim://`` URL."""

    name: str = ""
    beam: bool = False
    tolerance: float = 0.05
    pin: Vec3 | None = None
    hole: Vec3 = (0.0, 0.0, 0.0)
    axis: Vec3 = (0.0, 0.0, 1.0)
    firmware: str = "sim-1.0"
    reset_delay: float = 0.0
    fault: str | None = None
    unplug_after: float | None = None
    replug_after: float = 0.5
    capture: float = DEFAULT_CAPTURE

    @classmethod
    def from_url(cls, url: str) -> SimOptions:
        """Parse ``sim://NAME?opt=value&...``.

        Raises
        ------
        ValueError
            On a wrong scheme, an unknown option or a bad value, naming it.
        """
        parts = urlsplit(url)
        if parts.scheme.lower() != "sim":
            raise ValueError(Note("expected a sim:// URL, got {0!r}", url))
        kw: dict[str, object] = {"name": parts.netloc + parts.path.rstrip("/")}
        for key, values in parse_qs(parts.query, keep_blank_values=True).items():
            value = values[-1]
            if key == "beam":
                if value not in ("0", "1"):
                    raise ValueError(Note("sim option 'beam': expected 0 or 1, got {0!r}", value))
                kw["beam"] = value == "1"
            elif key == "tol":
                kw["tolerance"] = _float(value, key)
                if kw["tolerance"] == 0:
                    raise ValueError(Note("sim option 'tol': must be > 0"))
            elif key == "capture":
                capture = _float(value, key, minimum=-math.inf)
                if not capture > 0:
                    raise ValueError(Note("sim option 'capture': must be > 0 mm (the offset from which no light arrives), got {0!r}", value))
                kw["capture"] = capture
            elif key in ("pin", "hole", "axis"):
                kw[key] = _vec(value, key)
            elif key == "fw":
                kw["firmware"] = _firmware(value)
            elif key == "reset":
                kw["reset_delay"] = _float(value, key)
            elif key == "fault":
                if value not in FAULT_MODES:
                    raise ValueError(
                        Note("sim option 'fault': expected one of {0}, got {1!r}", ', '.join(FAULT_MODES), value)
                    )
                kw["fault"] = value
            elif key == "unplug":
                kw["unplug_after"] = _float(value, key)
            elif key == "replug":
                kw["replug_after"] = _float(value, key)
            else:
                raise ValueError(Note("unknown sim option {0!r}", key))
        return cls(**kw)  # type: ignore[arg-type]
