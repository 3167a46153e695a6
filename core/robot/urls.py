"""Robot URLs: ``ur://host``, ``abb://host:port?tool=..``, ``kuka://host``, ``yaskawa://host``, ``sim://cell?robot=A``.

``core.robot.connect.open_robot`` picks the driver from the scheme; drivers import their
client library lazily, so an unknown or missing one fails with a one-line
:class:`~core.robot.base.RobotError`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from urllib.parse import parse_qs, urlsplit

from core.note import Note

from .base import BadRobotURLError

__all__ = ["SCHEMES", "RobotURL", "parse_robot_url"]

#: scheme -> (controller name, default port)
SCHEMES: dict[str, tuple[str, int | None]] = {
    "ur": ("UR", 30004),
    "abb": ("ABB", 80),
    "kuka": ("KUKA", 7000),
    "yaskawa": ("Yaskawa", 10040),
    "sim": ("sim", None),
}


#: A URL option (tool, work object, user...) longer than this is a typo or an attack, not a name.
MAX_OPTION_CHARS = 64


@dataclass(frozen=True)
class RobotURL:
    """A parsed robot URL."""

    url: str
    scheme: str
    host: str
    port: int | None
    options: dict[str, str] = field(default_factory=dict)

    @property
    def controller(self) -> str:
        return SCHEMES[self.scheme][0]

    def option(self, name: str, default: str) -> str:
        return self.options.get(name, default)

    def float_option(self, name: str, default: float, minimum: float = 0.0) -> float:
        text = self.options.get(name)
        if text is None:
            return default
        try:
            value = float(text)
        except ValueError:
            raise BadRobotURLError(self.url, Note("option '{0}': expected a number, got {1!r}", name, text), self.controller) from None
        if not value >= minimum:
            raise BadRobotURLError(self.url, Note("option '{0}': must be >= {1:g}, got {2}", name, minimum, text), self.controller)
        return value

    def check_options(self, allowed: set[str]) -> None:
        unknown = sorted(set(self.options) - allowed)
        if unknown:
            raise BadRobotURLError(
                self.url,
                Note("unknown option '{0}' (allowed: {1})", unknown[0], ', '.join(sorted(allowed)) or 'none'),
                self.controller,
            )


def parse_robot_url(url: str) -> RobotURL:
    """Split a robot URL; raise :class:`BadRobotURLError` naming what is wrong."""
    text = (url or "").strip()
    if not text:
        raise BadRobotURLError("<empty>", Note("robot URL must not be empty"))
    parts = urlsplit(text)
    scheme = parts.scheme.lower()
    if scheme not in SCHEMES:
        raise BadRobotURLError(
            text, Note("unknown controller scheme '{0}' (use {1})", parts.scheme or '(none)', ', '.join(s + '://' for s in SCHEMES))
        )
    controller, default_port = SCHEMES[scheme]
    try:
        port = parts.port
    except ValueError:
        raise BadRobotURLError(text, Note("port must be a number 0-65535"), controller) from None
    host = parts.hostname or ""
    if scheme == "sim":
        host = (parts.netloc + parts.path).strip("/")
        port = None
    if not host:
        raise BadRobotURLError(text, Note("missing host name"), controller)
    if not host.isprintable() or any(c.isspace() for c in host):
        raise BadRobotURLError(repr(text)[1:-1], Note("host name {0!r}: expected one word of visible characters", host), controller)
    options: dict[str, str] = {}
    for key, values in parse_qs(parts.query, keep_blank_values=True).items():
        value = values[-1]
        if not (key + value).isprintable() or len(value) > MAX_OPTION_CHARS:
            shown = value if len(value) <= 40 else value[:40] + "..."
            raise BadRobotURLError(repr(text[:120])[1:-1], Note("option '{0}': expected at most {1} visible characters, got {2!r}", key, MAX_OPTION_CHARS, shown), controller)
        options[key] = value
    return RobotURL(text, scheme, host, port if port is not None else default_port, options)
