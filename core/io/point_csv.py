"""Point files: positioner touches from CSV (the paper's "load a data file directly").

Format (one touch per line)::

    label,tilt,turn,x,y,z
    ,deg,deg,mm,mm,mm          <- optional units line
    B1,-30,0,1169.39,145.69,-11.808

* the header names the columns: ``label`` first, then one column per joint
  (any names), then ``x, y, z``; optional ``alignment``, ``enabled`` and
  ``feature`` columns may follow, in any order;
* units come from a units line (label cell empty or ``units``) or from
  brackets in the header (``x [mm]``, ``tilt [deg]``); values are converted
  to the session's units when those are given;
* the delimiter is a comma, a semicolon or a tab (taken from the header);
  with a semicolon or tab a decimal comma is accepted, and the Unicode minus
  (U+2212) always is;
* blank lines and lines starting with ``#`` are skipped.

Every problem raises :class:`~core.errors.SessionError` as
``file.csv:LINE: column: problem``.  :func:`parse_number` is the one number
parser for typed and pasted text (the GUI uses it too).
"""
from __future__ import annotations

import csv
import io
import os
import re
from pathlib import Path

from core.errors import SessionError
from core.model.session import ALIGNMENTS, ANGLE_UNITS, LENGTH_UNITS, Touch, Units
from core.note import Note, os_reason

_NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")
_BRACKET = re.compile(r"^(.*?)\s*[\[(]\s*([^\])]*?)\s*[\])]\s*$")
_OPTIONAL = ("alignment", "enabled", "feature")
_TRUE = {"1", "true", "yes", "y", "on", "x"}
_FALSE = {"0", "false", "no", "n", "off", ""}


def parse_number(text: str, decimal_comma: bool = True) -> float:
    """A finite float from typed text: ``-1.5``, ``\u22121,5``, ``2e3``, `` +7 ``.

    Parameters
    ----------
    text : str
        The text as typed or pasted.
    decimal_comma : bool
        Accept ``,`` as the decimal mark (when it cannot be a delimiter).

    Raises
    ------
    ValueError
        With a short reason (``'abc' is not a number``); empty text,
        ``nan``, ``inf`` and thousands separators are refused.
    """
    raw = text
    t = text.strip().replace("\u2212", "-").replace("\u00a0", "").replace(" ", "")
    if not t:
        raise ValueError(Note("missing value"))
    if decimal_comma and "," in t:
        if "." in t or t.count(",") > 1:
            raise ValueError(Note("'{0}' is not a number (use one decimal mark, no thousands separators)", raw.strip()))
        t = t.replace(",", ".")
    if not _NUMBER.match(t):
        raise ValueError(Note("'{0}' is not a number", raw.strip()))
    value = float(t)
    if value != value or value in (float("inf"), float("-inf")):
        raise ValueError(Note("'{0}' is not a finite number", raw.strip()))
    return value


def _split_unit(cell: str) -> tuple[str, str | None]:
    """``'x [mm]'`` -> ``('x', 'mm')``; ``'x'`` -> ``('x', None)``."""
    m = _BRACKET.match(cell.strip())
    if m:
        return m.group(1).strip(), m.group(2).strip() or None
    return cell.strip(), None


def _delimiter(header: str) -> str:
    if "\t" in header:
        return "\t"
    if ";" in header:
        return ";"
    return ","


def _rows(text: str, delimiter: str) -> list[tuple[int, list[str]]]:
    out = []
    for lineno, line in enumerate(text.splitlines(), start=1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        cells = next(csv.reader(io.StringIO(line), delimiter=delimiter, skipinitialspace=True))
        out.append((lineno, [c.strip() for c in cells]))
    return out


class _Columns:
    """Column layout read from the header line."""

    def __init__(self, cells: list[str], file: str, line: int) -> None:
        names, units = zip(*(_split_unit(c) for c in cells)) if cells else ((), ())
        self.file = file
        self.names = [n for n in names]
        self.units: list[str | None] = list(units)
        self.unit_lines = [line] * len(self.names)
        low = [n.lower() for n in self.names]
        if not low or low[0] != "label":
            raise SessionError(Note("header: the first column must be 'label' (expected label,joint...,x,y,z)"), file, line)
        try:
            ix = next(i for i in range(len(low) - 2) if low[i:i + 3] == ["x", "y", "z"])
        except StopIteration:
            raise SessionError(Note("header: columns x, y, z not found (expected label,joint...,x,y,z)"), file, line) from None
        self.joints = list(range(1, ix))
        self.xyz = [ix, ix + 1, ix + 2]
        self.optional: dict[str, int] = {}
        for i in range(ix + 3, len(low)):
            if low[i] not in _OPTIONAL:
                raise SessionError(Note("header: unknown column '{0}' after x, y, z (allowed: {1})", self.names[i], ', '.join(_OPTIONAL)), file, line)
            if low[i] in self.optional:
                raise SessionError(Note("header: column '{0}' appears twice", self.names[i]), file, line)
            self.optional[low[i]] = i
        dup = {n for n in low[1:ix] if low[1:ix].count(n) > 1}
        if dup:
            raise SessionError(Note("header: joint column '{0}' appears twice", sorted(dup)[0]), file, line)

    def apply_units_line(self, cells: list[str], file: str, line: int) -> None:
        for i, cell in enumerate(cells[1:len(self.units)], start=1):
            unit = cell.strip("[] ") or None
            if unit is None:
                continue
            if self.units[i] not in (None, unit):
                raise SessionError(Note("unit '{0}' contradicts the header's '{1}'", unit, self.units[i]), file, line, self.names[i])
            self.units[i] = unit
            self.unit_lines[i] = line

    def check_units(self) -> None:
        def fail(i: int, problem: str) -> SessionError:
            return SessionError(problem, self.file, self.unit_lines[i], self.names[i])
        for i in self.joints:
            if self.units[i] is not None and self.units[i] not in ANGLE_UNITS:
                raise fail(i, Note("unknown angle unit '{0}' (use {1})", self.units[i], ' or '.join(ANGLE_UNITS)))
        for i in self.xyz:
            if self.units[i] is not None and self.units[i] not in LENGTH_UNITS:
                raise fail(i, Note("unknown length unit '{0}' (use {1})", self.units[i], ' or '.join(LENGTH_UNITS)))
        for name, i in self.optional.items():
            if self.units[i] is not None:
                raise fail(i, Note("column '{0}' takes no unit", name))


def _is_units_line(cells: list[str]) -> bool:
    """An empty (or 'units') label cell and no numbers: a units line such as ``,deg,deg,mm,mm,mm``."""
    if cells and cells[0].lower() not in ("", "units", "unit", "[]"):
        return False
    rest = [c for c in cells[1:] if c.strip()]
    for c in rest:
        try:
            parse_number(c)
            return False
        except ValueError:
            pass
    return bool(rest)


def parse_point_csv(text: str, file: str = "<csv>", n_joints: int | None = None, units: Units | None = None) -> list[Touch]:
    """Touches from CSV text.

    Parameters
    ----------
    text : str
        File contents.
    file : str
        Name used in error messages.
    n_joints : int, optional
        Number of joint columns required (the positioner's axis count).
    units : Units, optional
        Session units to convert to (when the file states its units).

    Returns
    -------
    list of Touch

    Raises
    ------
    SessionError
        ``file:LINE: column: problem`` for the first bad line or cell.
    """
    text = text.lstrip("\ufeff")
    first = next((ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")), None)
    if first is None:
        raise SessionError(Note("file is empty (expected a header line label,joint...,x,y,z)"), file, None)
    delim = _delimiter(first)
    rows = _rows(text, delim)
    head_line, head = rows[0]
    cols = _Columns(head, file, head_line)
    if n_joints is not None and len(cols.joints) != n_joints:
        names = ", ".join(cols.names[i] for i in cols.joints) or "none"
        raise SessionError(Note("header: expected {0} joint columns (one per axis), got {1} ({2})", n_joints, len(cols.joints), names), file, head_line)
    body = rows[1:]
    if body and _is_units_line(body[0][1]):
        cols.apply_units_line(body[0][1], file, body[0][0])
        body = body[1:]
    cols.check_units()
    scale = [1.0] * len(cols.names)
    if units is not None:
        for i in cols.joints:
            if cols.units[i]:
                scale[i] = ANGLE_UNITS[cols.units[i]] / units.angle_to_rad
        for i in cols.xyz:
            if cols.units[i]:
                scale[i] = LENGTH_UNITS[cols.units[i]] / units.length_to_mm
    comma = delim != ","
    touches: list[Touch] = []
    for lineno, cells in body:
        if len(cells) != len(cols.names):
            raise SessionError(Note("expected {0} columns ({1!r}-separated), got {2}", len(cols.names), delim, len(cells)), file, lineno)

        def number(i: int) -> float:
            try:
                value = parse_number(cells[i], decimal_comma=comma)
                return value if scale[i] == 1.0 else float(f"{value * scale[i]:.15g}")
            except ValueError as exc:
                raise SessionError(str(exc), file, lineno, cols.names[i]) from None

        touch = Touch(joints=[number(i) for i in cols.joints], xyz=[number(i) for i in cols.xyz], label=cells[0])
        if "alignment" in cols.optional:
            value = cells[cols.optional["alignment"]].lower() or "visual"
            if value not in ALIGNMENTS:
                raise SessionError(Note("expected {0}, got '{1}'", ' or '.join(ALIGNMENTS), value), file, lineno, "alignment")
            touch.alignment = value
        if "enabled" in cols.optional:
            value = cells[cols.optional["enabled"]].lower()
            if value not in _TRUE | _FALSE:
                raise SessionError(Note("expected true or false, got '{0}'", value), file, lineno, "enabled")
            touch.enabled = value in _TRUE or value == ""
        if "feature" in cols.optional and cells[cols.optional["feature"]]:
            touch.feature = cells[cols.optional["feature"]]
        touches.append(touch)
    if not touches:
        raise SessionError(Note("no touches after the header"), file, head_line)
    return touches


def load_point_csv(path: str | os.PathLike[str], n_joints: int | None = None, units: Units | None = None) -> list[Touch]:
    """Touches from a CSV file (see :func:`parse_point_csv`); errors name the file's base name."""
    p = Path(path)
    try:
        data = p.read_bytes()
    except FileNotFoundError:
        raise SessionError(Note("no such file"), p.name) from None
    except IsADirectoryError:
        raise SessionError(Note("is a folder, not a point file"), p.name) from None
    except OSError as exc:
        raise SessionError(Note("cannot read: {0}", os_reason(exc)), p.name) from None
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError:
        text = data.decode("cp1252", errors="replace")  # spreadsheet exports on Windows
    return parse_point_csv(text, p.name, n_joints, units)
