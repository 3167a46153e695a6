"""Errors of the robot connections: one line, naming the controller and its address."""

from __future__ import annotations

from core.errors import BaseCalError
from core.note import Note

__all__ = [
    "BadRobotURLError",
    "MalformedAnswerError",
    "MissingExtraError",
    "RobotConnectError",
    "RobotError",
    "RobotLostError",
    "RobotSilentError",
    "RobotTimeoutError",
    "require_extra",
]


class RobotError(BaseCalError):
    """A robot-controller problem; the one-line message names controller and address.

    Attributes
    ----------
    url : str
        The connection URL (``ur://host``, ``abb://host:port``, ``sim://cell``...).
    controller : str
        ``"UR"``, ``"ABB"``, ``"KUKA"``, ``"sim"``; empty when unknown.
    reason : str
        The problem without the prefix.
    """

    def __init__(self, url: str, reason: str, controller: str = "") -> None:
        self.url = url
        self.controller = controller
        one_line = " ".join(str(reason).split())
        self.reason = reason if isinstance(reason, Note) and reason == one_line else one_line  # a Note stays one (translatable)
        super().__init__(str(self))

    def __str__(self) -> str:
        where = f"{self.controller} {self.url}" if self.controller else self.url
        return f"{where}: {self.reason}"


class BadRobotURLError(RobotError, ValueError):
    """The URL or one of its options is invalid."""


class MissingExtraError(RobotError):
    """The client library of a controller is not installed (an optional extra)."""


class RobotConnectError(RobotError):
    """The controller could not be reached (refused, unreachable, name unknown)."""


class RobotLostError(RobotError):
    """The connection dropped while reading."""


class RobotSilentError(RobotError, TimeoutError):
    """The controller stopped answering for ``dead_after`` seconds."""


class RobotTimeoutError(RobotError, TimeoutError):
    """:meth:`ThreadedRobot.read` got no fresh reading within its timeout."""


class MalformedAnswerError(RobotError):
    """The controller answered something that cannot be understood; says what."""


def require_extra(module: str, extra: str, url: str, controller: str) -> object:
    """Import ``module`` or raise :class:`MissingExtraError` naming the extra to install.

    Drivers call this from their constructor, so importing :mod:`core.robot`
    never needs a controller's client library.
    """
    import importlib

    try:
        return importlib.import_module(module)
    except ImportError as exc:
        raise MissingExtraError(
            url,
            Note("the {0} client library is not installed ({1}); install it with: pip install 'basecal[{2}]'", controller, exc.name or module, extra),
            controller,
        ) from None
