"""The sensor's refusals (protocol lines, timer settings, the simulated geometry) are Notes: the English the CLI
prints, and templates the GUI translates."""

from __future__ import annotations

from core.sensor import LinkTimings, ProtocolError
from core.sensor.protocol import encode_line, parse_board_line, parse_host_line
from core.sensor.sim_physics import unit_vector
from tests.support.fake_translation import marked, raised_note

raised = raised_note


def test_protocol_errors_are_notes():
    msg = raised(ProtocolError, parse_board_line, "LEVEL 101")
    assert msg == "LEVEL must be 0-100, got 101"
    assert msg.translated(marked) == "<LEVEL must be 0-100, got 101>"
    msg = raised(ProtocolError, parse_host_line, "BUZ 2")
    assert msg == "expected 0 or 1, got '2' in 'BUZ 2'"
    assert msg.translated(marked) == "<expected 0 or 1, got '2' in 'BUZ 2'>"
    assert raised(ProtocolError, parse_board_line, "") == "empty line"
    assert raised(ValueError, encode_line, "x" * 300) == "line is 301 bytes, at most 256 allowed"


def test_timer_and_geometry_refusals_are_notes():
    msg = raised(ValueError, LinkTimings, 3.0, 0)
    assert msg == "ping_interval must be > 0, got 0"
    assert msg.translated(marked) == "<ping_interval must be > 0, got 0>"
    msg = raised(ValueError, LinkTimings, 3.0, 0.5, 2.0, 1.0)
    assert msg == "dead_after (1.0) must be >= stale_after (2.0)"
    assert msg.translated(marked) == "<dead_after (1.0) must be >= stale_after (2.0)>"
    assert raised(ValueError, unit_vector, (0.0, 0.0, 0.0)) == "hole axis direction must not be zero"
