"""LaserBuzz line protocol: message types, parsing, formatting and a line buffer.

The board and the host exchange ASCII lines terminated by LF (a CR before the LF
is tolerated, since Arduino's ``Serial.println`` sends CRLF). A line is at most
:data:`MAX_LINE_BYTES` bytes including its terminator. The full protocol is
described in ``docs/laserbuzz-protocol.md``.

Board to host::

    HELLO LASERBUZZ 1 fw=<text>     greeting after reset, and reply to VER?
    BEAM 0|1                        reply to BEAM?
    EVT BEAM 0|1                    sent on every change of the beam
    LEVEL <0-100>                   received light (optional; streamed)
    PONG                            reply to PING
    OK                              reply to BUZ / STREAM
    ERR <code> <text>               a command was not understood

Host to board: ``PING``, ``VER?``, ``BEAM?``, ``BUZ 0|1``, ``STREAM 0|1``.

``BEAM 1`` means the beam is received, i.e. the pin is aligned with the hole.

This module is pure: no I/O, no threads.
"""

from __future__ import annotations

from dataclasses import dataclass

from core.note import Note

__all__ = [
    "BAUDRATE",
    "MAX_LINE_BYTES",
    "PROTOCOL_NAME",
    "PROTOCOL_VERSION",
    "ProtocolError",
    "Hello",
    "Beam",
    "Level",
    "Pong",
    "Ok",
    "Err",
    "BoardMessage",
    "HostCommand",
    "LineBuffer",
    "parse_board_line",
    "parse_host_line",
    "format_board_message",
    "format_host_command",
    "encode_line",
]

#: Serial speed of the board (8 data bits, no parity, 1 stop bit).
BAUDRATE = 115200
#: Longest valid line in bytes, terminator included.
MAX_LINE_BYTES = 256
#: Word after HELLO that identifies the device.
PROTOCOL_NAME = "LASERBUZZ"
#: Protocol version this host speaks.
PROTOCOL_VERSION = 1

#: Commands the host may send, with whether they take a 0|1 argument.
HOST_COMMANDS: dict[str, bool] = {
    "PING": False,
    "VER?": False,
    "BEAM?": False,
    "BUZ": True,
    "STREAM": True,
}


class ProtocolError(ValueError):
    """A line that is valid ASCII but not a message of the protocol."""


@dataclass(frozen=True)
class Hello:
    """Greeting ``HELLO LASERBUZZ <version> fw=<firmware>``."""

    version: int
    firmware: str


@dataclass(frozen=True)
class Beam:
    """Beam state: ``BEAM 0|1`` (reply) or ``EVT BEAM 0|1`` (event)."""

    received: bool
    event: bool = False


@dataclass(frozen=True)
class Level:
    """Received light in percent, ``LEVEL <0-100>``."""

    percent: int


@dataclass(frozen=True)
class Pong:
    """Reply to ``PING``."""


@dataclass(frozen=True)
class Ok:
    """Acknowledgement of a setting command."""


@dataclass(frozen=True)
class Err:
    """Error reply ``ERR <code> <text>``."""

    code: int
    text: str


BoardMessage = Hello | Beam | Level | Pong | Ok | Err


@dataclass(frozen=True)
class HostCommand:
    """A host command: ``name`` such as ``"BUZ"`` and an optional 0/1 argument."""

    name: str
    arg: bool | None = None


def _parse_flag(text: str, line: str) -> bool:
    if text == "1":
        return True
    if text == "0":
        return False
    raise ProtocolError(Note("expected 0 or 1, got {0!r} in {1!r}", text, line))


def parse_board_line(line: str) -> BoardMessage:
    """Parse one line sent by the board (terminator already removed).

    Parameters
    ----------
    line : str
        The line without LF/CR.

    Returns
    -------
    BoardMessage
        One of :class:`Hello`, :class:`Beam`, :class:`Level`, :class:`Pong`,
        :class:`Ok`, :class:`Err`.

    Raises
    ------
    ProtocolError
        If the line is not a board message, with the reason.
    """
    words = line.split()
    if not words:
        raise ProtocolError(Note("empty line"))
    head = words[0]
    if head == "HELLO":
        if len(words) < 3 or words[1] != PROTOCOL_NAME:
            raise ProtocolError(Note("not a LaserBuzz greeting: {0!r}", line))
        try:
            version = int(words[2])
        except ValueError:
            raise ProtocolError(Note("bad protocol version {0!r} in {1!r}", words[2], line)) from None
        firmware = ""
        rest = line.split(None, 3)[3] if len(words) > 3 else ""
        if rest.startswith("fw="):
            firmware = rest[3:].strip()
        return Hello(version, firmware)
    if head == "BEAM" and len(words) == 2:
        return Beam(_parse_flag(words[1], line), event=False)
    if head == "EVT" and len(words) == 3 and words[1] == "BEAM":
        return Beam(_parse_flag(words[2], line), event=True)
    if head == "LEVEL" and len(words) == 2:
        try:
            percent = int(words[1])
        except ValueError:
            raise ProtocolError(Note("LEVEL needs an integer, got {0!r}", words[1])) from None
        if not 0 <= percent <= 100:
            raise ProtocolError(Note("LEVEL must be 0-100, got {0}", percent))
        return Level(percent)
    if line.strip() == "PONG":
        return Pong()
    if line.strip() == "OK":
        return Ok()
    if head == "ERR":
        parts = line.split(None, 2)
        try:
            code = int(parts[1]) if len(parts) > 1 else 0
        except ValueError:
            raise ProtocolError(Note("ERR needs a numeric code, got {0!r}", parts[1])) from None
        return Err(code, parts[2].strip() if len(parts) > 2 else "")
    raise ProtocolError(Note("unknown message {0!r}", line))


def parse_host_line(line: str) -> HostCommand:
    """Parse one line sent by the host (used by simulators and fake boards).

    Raises
    ------
    ProtocolError
        If the line is not a host command.
    """
    words = line.split()
    if not words or words[0] not in HOST_COMMANDS:
        raise ProtocolError(Note("unknown command {0!r}", line))
    name = words[0]
    if HOST_COMMANDS[name]:
        if len(words) != 2:
            raise ProtocolError(Note("{0} needs one argument 0 or 1, got {1!r}", name, line))
        return HostCommand(name, _parse_flag(words[1], line))
    if len(words) != 1:
        raise ProtocolError(Note("{0} takes no argument, got {1!r}", name, line))
    return HostCommand(name)


def format_board_message(msg: BoardMessage) -> str:
    """Format a board message as a line without terminator."""
    if isinstance(msg, Hello):
        return f"HELLO {PROTOCOL_NAME} {msg.version} fw={msg.firmware}"
    if isinstance(msg, Beam):
        return f"{'EVT ' if msg.event else ''}BEAM {int(msg.received)}"
    if isinstance(msg, Level):
        return f"LEVEL {int(msg.percent)}"
    if isinstance(msg, Pong):
        return "PONG"
    if isinstance(msg, Ok):
        return "OK"
    if isinstance(msg, Err):
        return f"ERR {msg.code} {msg.text}".rstrip()
    raise TypeError(f"not a board message: {msg!r}")


def format_host_command(cmd: HostCommand) -> str:
    """Format a host command as a line without terminator."""
    if cmd.name not in HOST_COMMANDS:
        raise ValueError(Note("unknown command {0!r}", cmd.name))
    if HOST_COMMANDS[cmd.name]:
        if cmd.arg is None:
            raise ValueError(Note("{0} needs an argument 0 or 1", cmd.name))
        return f"{cmd.name} {int(cmd.arg)}"
    return cmd.name


def encode_line(line: str) -> bytes:
    """Encode a line for the wire: ASCII plus LF.

    Raises
    ------
    ValueError
        If the line is not ASCII, contains a line break, or is too long.
    """
    if "\n" in line or "\r" in line:
        raise ValueError(Note("line must not contain a line break: {0!r}", line))
    data = line.encode("ascii") + b"\n"
    if len(data) > MAX_LINE_BYTES:
        raise ValueError(Note("line is {0} bytes, at most {1} allowed", len(data), MAX_LINE_BYTES))
    return data


def _is_clean(data: bytes) -> bool:
    """True if every byte is printable ASCII or a tab."""
    return all(0x20 <= b < 0x7F or b == 0x09 for b in data)


class LineBuffer:
    """Split a byte stream into protocol lines.

    Partial lines are kept until their LF arrives. Lines longer than
    ``max_bytes`` (terminator included) and lines holding bytes other than
    printable ASCII (noise, a wrong baud rate, a bootloader) are dropped and
    counted. Empty lines are ignored silently.

    Parameters
    ----------
    max_bytes : int
        Longest accepted line, LF included.

    Attributes
    ----------
    overlong : int
        Number of lines dropped for length.
    garbage : int
        Number of lines dropped for non-ASCII or control bytes.
    """

    def __init__(self, max_bytes: int = MAX_LINE_BYTES) -> None:
        self.max_bytes = max_bytes
        self._partial = bytearray()
        self._discarding = False
        self.overlong = 0
        self.garbage = 0

    @property
    def pending(self) -> bytes:
        """Bytes of the incomplete last line."""
        return bytes(self._partial)

    def clear(self) -> None:
        """Forget the partial line (e.g. after a reconnect)."""
        self._partial.clear()
        self._discarding = False

    def feed(self, data: bytes) -> list[str]:
        """Add received bytes and return the complete, valid lines.

        Parameters
        ----------
        data : bytes
            Bytes as read from the port, in any chunking.

        Returns
        -------
        list of str
            Lines without terminator, in order.
        """
        lines: list[str] = []
        start = 0
        while True:
            nl = data.find(b"\n", start)
            chunk = data[start:] if nl < 0 else data[start:nl]
            if not self._discarding:
                self._partial += chunk
                # the LF itself counts towards the limit
                limit = self.max_bytes - 1
                if len(self._partial) > limit:
                    self._partial.clear()
                    self._discarding = True
                    self.overlong += 1
            if nl < 0:
                return lines
            start = nl + 1
            if self._discarding:
                self._discarding = False
                continue
            raw = bytes(self._partial)
            self._partial.clear()
            if raw.endswith(b"\r"):
                raw = raw[:-1]
            if not raw.strip():
                continue
            if not _is_clean(raw):
                self.garbage += 1
                continue
            lines.append(raw.decode("ascii"))
