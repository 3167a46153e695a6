"""Session paths: where in a session a problem, a diagnostic or an edit is.

The text form is the one every message and results document uses:
``positioners[0]``, ``positioners[0].axes[1]``, ``positioners[0].axes[1].touches[2]``,
``positioners[0].checks[1]``, ``pairs[2]``, ``pairs[2].touches[3]``, ``pairs[2].checks[0]``,
``tracks[0]``, ``tracks[0].touches[4]`` (a robot's fixed-point touches at several track values).
:class:`SessionPath` is that text as a value: build it from indices, ``str()`` it, parse it
back (:meth:`SessionPath.parse`, or :meth:`SessionPath.split` for a path followed by a field
such as ``.joints``), and walk a session to the object it names (:meth:`SessionPath.resolve`).
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from .session import Session

_PATH = re.compile(
    r"(?:positioners\[(?P<p>\d+)\](?:\.axes\[(?P<a>\d+)\](?:\.touches\[(?P<t>\d+)\])?|\.checks\[(?P<pc>\d+)\])?"
    r"|pairs\[(?P<q>\d+)\](?:\.touches\[(?P<qt>\d+)\]|\.checks\[(?P<qc>\d+)\])?"
    r"|tracks\[(?P<k>\d+)\](?:\.touches\[(?P<kt>\d+)\])?)"
)


def _opt(value: str | None) -> int | None:
    return None if value is None else int(value)


@dataclass(frozen=True)
class SessionPath:
    """A positioner, axis, touch, check, pair or track of a session, by index.

    Exactly one of ``positioner``, ``pair`` and ``track`` is set; ``axis`` only with a
    positioner; ``touch`` with an axis, a pair or a track; ``check`` with a positioner
    or a pair (never with ``touch``).
    """

    positioner: int | None = None
    axis: int | None = None
    touch: int | None = None
    pair: int | None = None
    check: int | None = None
    track: int | None = None

    def __post_init__(self) -> None:
        if sum(v is not None for v in (self.positioner, self.pair, self.track)) != 1:
            raise ValueError("a session path names one positioner, pair or track")
        if self.track is not None and self.check is not None:
            raise ValueError("a track has touches, not checks")
        if self.axis is not None and self.positioner is None:
            raise ValueError("an axis path needs a positioner")
        if self.touch is not None and self.check is not None:
            raise ValueError("a session path names a touch or a check, not both")
        if self.positioner is not None and self.touch is not None and self.axis is None:
            raise ValueError("a positioner touch path needs an axis")
        if self.check is not None and self.axis is not None:
            raise ValueError("checks belong to a positioner, not to an axis")
        for name in ("positioner", "axis", "touch", "pair", "check", "track"):
            value = getattr(self, name)
            if value is not None and value < 0:
                raise ValueError(f"session path {name} index must be >= 0, got {value}")

    # ------------------------------------------------------------ building
    def with_touch(self, touch: int) -> SessionPath:
        """The path of touch ``touch`` of this axis, pair or track."""
        return SessionPath(self.positioner, self.axis, touch, self.pair, track=self.track)

    def with_check(self, check: int) -> SessionPath:
        """The path of check ``check`` of this positioner or pair."""
        return SessionPath(self.positioner, None, None, self.pair, check)

    def with_axis(self, axis: int) -> SessionPath:
        """The path of axis ``axis`` of this positioner."""
        return SessionPath(self.positioner, axis)

    @property
    def top(self) -> SessionPath:
        """The positioner, pair or track this path is in."""
        return SessionPath(self.positioner, pair=self.pair, track=self.track)

    @property
    def parent(self) -> SessionPath | None:
        """One level up (a touch's axis, pair or track, an axis's positioner); None for a positioner, pair or track."""
        if self.touch is not None:
            return SessionPath(self.positioner, self.axis, pair=self.pair, track=self.track)
        if self.check is not None or self.axis is not None:
            return self.top
        return None

    # ------------------------------------------------------------ text
    def __str__(self) -> str:
        if self.positioner is not None:
            text = f"positioners[{self.positioner}]"
            if self.axis is not None:
                text += f".axes[{self.axis}]"
        elif self.pair is not None:
            text = f"pairs[{self.pair}]"
        else:
            text = f"tracks[{self.track}]"
        if self.touch is not None:
            text += f".touches[{self.touch}]"
        if self.check is not None:
            text += f".checks[{self.check}]"
        return text

    @classmethod
    def split(cls, text: str) -> tuple[SessionPath, str] | None:
        """The longest session path at the start of ``text`` and what follows it (``".joints"``), or None."""
        m = _PATH.match(text)
        if m is None:
            return None
        g = m.groupdict()
        if g["p"] is not None:
            path = cls(int(g["p"]), _opt(g["a"]), _opt(g["t"]), check=_opt(g["pc"]))
        elif g["q"] is not None:
            path = cls(pair=int(g["q"]), touch=_opt(g["qt"]), check=_opt(g["qc"]))
        else:
            path = cls(track=int(g["k"]), touch=_opt(g["kt"]))
        return path, text[m.end():]

    @classmethod
    def parse(cls, text: str) -> SessionPath:
        """The path ``text`` names exactly; ValueError when it is not a session path."""
        found = cls.split(text)
        if found is None or found[1]:
            raise ValueError(f"not a session path: '{text}' (expected e.g. positioners[0].axes[1].touches[2] or pairs[0])")
        return found[0]

    # ------------------------------------------------------------ walking
    def resolve(self, session: Session) -> Any:
        """The positioner, axis, touch, check, pair or track of ``session`` this path names (IndexError when it has none)."""
        if self.positioner is not None:
            pos = session.positioners[self.positioner]
            if self.check is not None:
                return pos.checks[self.check]
            if self.axis is None:
                return pos
            axis = pos.axes[self.axis]
            return axis if self.touch is None else axis.touches[self.touch]
        if self.track is not None:
            track = session.tracks[self.track]
            return track if self.touch is None else track.touches[self.touch]
        pair = session.pairs[self.pair]  # type: ignore[index]
        if self.check is not None:
            return pair.checks[self.check]
        return pair if self.touch is None else pair.touches[self.touch]

    def contains(self, other: SessionPath) -> bool:
        """Whether ``other`` is this path or lies under it."""
        p: SessionPath | None = other
        while p is not None:
            if p == self:
                return True
            p = p.parent
        return False


_LAST_PART = re.compile(r"(\.[^.\[\]]+|\[\d+\])$")


def parent_field(path: str) -> str:
    """A field path one step up: ``positioners[0].axes[1].name`` -> ``positioners[0].axes[1]`` -> ``positioners[0].axes``
    -> ``positioners[0]`` -> ``positioners`` -> ``""``."""
    up = _LAST_PART.sub("", path)
    return "" if up == path else up


def positioner_path(positioner: int, axis: int | None = None, touch: int | None = None) -> SessionPath:
    """``positioners[p]``, ``positioners[p].axes[a]`` or ``positioners[p].axes[a].touches[t]``."""
    return SessionPath(positioner, axis, touch)


def pair_path(pair: int, touch: int | None = None) -> SessionPath:
    """``pairs[q]`` or ``pairs[q].touches[t]``."""
    return SessionPath(pair=pair, touch=touch)


def track_path(track: int, touch: int | None = None) -> SessionPath:
    """``tracks[k]`` or ``tracks[k].touches[t]``."""
    return SessionPath(track=track, touch=touch)


__all__ = ["SessionPath", "pair_path", "parent_field", "positioner_path", "track_path"]


def touch_label(touch: Any, index: int) -> str:
    """The label shown for touch ``index`` (0-based) of a block: its own, or ``#n``."""
    return touch.label or f"#{index + 1}"
