"""Which values of a touch were read from the robot controller, and which were typed.

A touch's ``source`` says it, per field of the touch:

* ``None`` (absent in the file, or ``typed``): every value was typed by hand;
* ``"controller"``: every value was read from the controller (the GUI's *Record touch*);
* a tuple of field names (``("master",)``, ``("xyz",)``): those were read, the others typed.

The fields are those a Record fills: a positioner touch's ``xyz`` and ``joints`` (the joints
only when the positioner's axes are mapped to the controller's external axes), a pair
touch's ``master`` and ``slave`` (each side read on its own robot's controller) and a
tracked slave's ``track`` value, a track touch's ``xyz`` and ``track``.  A value typed
over a read one makes its field typed again (:func:`source_after`), and so does an axis added to
a positioner (its joint value was not read: :func:`core.model.edits.add_axis`): the mark never
claims a hand-typed value.  A value read from the controller cannot hold a typing slip, so
the "did you mean" suggestions (:mod:`core.analysis.typos`) are not tried on it.
"""
from __future__ import annotations

from typing import Any

from core.model.session import PairTouch, Touch, TrackTouch

#: A touch's ``source``: None (typed), "controller" (every field read) or the fields read.
Source = str | tuple[str, ...] | None
#: Every field name a ``source`` may list, in the order it is written.
FIELD_ORDER = ("xyz", "joints", "master", "slave", "track")


def touch_fields(touch: Any) -> tuple[str, ...]:
    """The fields of ``touch`` a Record may read: "controller" means all of them.

    A pair touch's ``track`` counts only when it has a track value (the slave rides a track).
    """
    if isinstance(touch, PairTouch):
        return ("master", "slave") + (("track",) if touch.track is not None else ())
    if isinstance(touch, TrackTouch):
        return ("xyz", "track")
    if isinstance(touch, Touch):
        return ("xyz", "joints")
    raise TypeError(f"not a touch: {type(touch).__name__}")


def field_of(name: str) -> str:
    """The provenance field of a value named as the GUI names it: ``xyz.1`` -> ``xyz``, ``track`` -> ``track``;
    other names (``label``, ``enabled``) are "" (they are no readings)."""
    head = name.split(".", 1)[0]
    return head if head in FIELD_ORDER else ""


def read_fields(touch: Any) -> frozenset[str]:
    """The fields of ``touch`` whose values were read from the controller."""
    s = getattr(touch, "source", None)
    if s is None:
        return frozenset()
    if s == "controller":
        return frozenset(touch_fields(touch))
    return frozenset(s)


def all_read(touch: Any) -> bool:
    """Whether every value of ``touch`` was read from the controller (none can hold a typing slip)."""
    return set(touch_fields(touch)) <= read_fields(touch)


def split_fields(touch: Any) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(the fields of ``touch`` read from the controller, those typed), each in :data:`FIELD_ORDER`."""
    read = read_fields(touch)
    return tuple(f for f in FIELD_ORDER if f in read), tuple(f for f in touch_fields(touch) if f not in read)


def normal_source(touch: Any, read: frozenset[str] | set[str], also: frozenset[str] | set[str] = frozenset()) -> Source:
    """The ``source`` value for ``touch`` with the fields ``read`` from the controller (the shortest form).

    ``also``: fields the touch has besides :func:`touch_fields` (a track value being set on a pair touch).
    """
    read = set(read) & set(FIELD_ORDER)
    if not read:
        return None
    if set(touch_fields(touch)) | set(also) <= read:
        return "controller"
    return tuple(f for f in FIELD_ORDER if f in read)


def source_after(touch: Any, read: set[str] | frozenset[str] = frozenset(), typed: set[str] | frozenset[str] = frozenset()) -> Source:
    """``touch``'s ``source`` after the fields ``read`` were read from the controller and ``typed`` typed by hand
    (either may be a field the touch has no value in yet, as a pair touch's ``track``)."""
    return normal_source(touch, (read_fields(touch) - set(typed)) | set(read), set(read) | set(typed))


def source_text(touch: Any) -> str:
    """``controller``, ``typed`` or the fields read, e.g. ``controller: master`` (the rest typed)."""
    s = getattr(touch, "source", None)
    if s is None:
        return "typed"
    if s == "controller":
        return "controller"
    return "controller: " + ", ".join(s)
