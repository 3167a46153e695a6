"""Through-beam physics of the simulated board: where the pin is relative to the hole, and what light arrives.

Pure functions of positions in mm, so they can be checked on their own; the
board (:class:`core.sensor.simulator.SimulatedBoard`) calls them under its lock.

The received light (:func:`received_light`) has two parts, as behind a real
hole lit by a laser:

* the beam's **halo**, a spot as wide as the hole: the receiver gets the part
  of it that passes the hole, i.e. the overlap of two equal discs of diameter
  ``capture`` whose centres are ``d`` apart,
  ``(2 / pi) * (acos(u) - u * sqrt(1 - u**2))`` with ``u = d / capture``.
  It falls smoothly and almost linearly (about 4 percentage points per 0.1 mm)
  from everything on the axis to nothing at the capture range;
* the beam's bright **core**, ``1 / (1 + (d / tolerance)**2)``, a few hundredths
  of a millimetre wide: the part the board's comparator switches on (``BEAM``),
  which gives the last fraction of a millimetre its sharp peak.

The halo carries :data:`HALO_SHARE` of the light. With the defaults (tolerance
0.05 mm, capture 3 mm) the level reads 100 % on the axis, 93 % at the switching
point, 88 % at 0.1 mm, 71 % at 0.5 mm, 53 % at 1 mm, 20 % at 2 mm, 1 % at 2.9 mm
and 0 from 3 mm on; no 0.1 mm jog changes it by more than 12 points, and from
2.9 mm inwards every 0.1 mm jog changes it by at least one.
"""

from __future__ import annotations

import math

from core.note import Note

__all__ = ["DEFAULT_CAPTURE", "HALO_SHARE", "halo_fraction", "offset_from_axis", "point_off_axis", "received_light",
           "unit_vector", "Vec3"]

Vec3 = tuple[float, float, float]

#: Capture range in mm: the pin offset from which no light arrives.
DEFAULT_CAPTURE = 3.0
#: Share of the received light in the wide halo (the rest is the core).
HALO_SHARE = 0.9


def unit_vector(v: Vec3) -> Vec3:
    """``v`` scaled to length 1.

    Raises
    ------
    ValueError
        If ``v`` is zero.
    """
    norm = math.sqrt(sum(a * a for a in v))
    if norm == 0.0:
        raise ValueError(Note("hole axis direction must not be zero"))
    return (v[0] / norm, v[1] / norm, v[2] / norm)


def point_off_axis(hole: Vec3, axis: Vec3, distance: float) -> Vec3:
    """A point ``distance`` mm from the axis through ``hole`` along the unit vector ``axis``."""
    # any unit vector perpendicular to the axis
    ref = (1.0, 0.0, 0.0) if abs(axis[0]) < 0.9 else (0.0, 1.0, 0.0)
    dot = sum(r * a for r, a in zip(ref, axis))
    perp = tuple(r - dot * a for r, a in zip(ref, axis))
    n = math.sqrt(sum(p * p for p in perp))
    return tuple(h + distance * p / n for h, p in zip(hole, perp))  # type: ignore[return-value]


def offset_from_axis(pin: Vec3, hole: Vec3, axis: Vec3) -> float:
    """Distance in mm of ``pin`` from the axis through ``hole`` along the unit vector ``axis``."""
    d = [p - h for p, h in zip(pin, hole)]
    along = sum(a * b for a, b in zip(d, axis))
    perp = [x - along * a for x, a in zip(d, axis)]
    return math.sqrt(sum(x * x for x in perp))


def halo_fraction(offset: float, capture: float) -> float:
    """Overlap of two equal discs of diameter ``capture`` whose centres are ``offset`` apart, as a fraction of one."""
    u = offset / capture
    if u >= 1.0:
        return 0.0
    return (2.0 / math.pi) * (math.acos(u) - u * math.sqrt(1.0 - u * u))


def received_light(offset: float, tolerance: float, capture: float = DEFAULT_CAPTURE) -> float:
    """Received light in percent for a pin ``offset`` mm off the hole axis (see the module docstring).

    Parameters
    ----------
    offset : float
        Distance of the pin from the hole axis in mm (>= 0).
    tolerance : float
        Width of the beam's core in mm (> 0): the switching distance of ``BEAM``.
    capture : float
        Capture range in mm (> 0): from this offset on no light arrives.

    Returns
    -------
    float
        100 on the axis, falling monotonically to (rounded) 0 at ``capture``, where only
        the far tail of the core is left (0.003 % with the defaults).
    """
    r = offset / tolerance
    core = 1.0 / (1.0 + r * r)
    halo = halo_fraction(offset, capture)
    return 100.0 * ((1.0 - HALO_SHARE) * core + HALO_SHARE * halo)
