"""What a point table cell is: its column, its colours and marks, and how its text is formatted and parsed."""
from __future__ import annotations

import re
from dataclasses import dataclass

from PySide6.QtCore import QModelIndex, QPersistentModelIndex, Qt
from PySide6.QtGui import QColor

from calib_gui.tr import QT_TR_NOOP, tr
from core.model.session import ALIGNMENTS

#: Without diagnostics, a residual larger than this many touch sigmas is highlighted as unusually large.
OUTLIER_SIGMAS = 3.5
MISSING_BG = QColor("#fff1c2")
INVALID_BG = QColor("#ffd0d0")
OUTLIER_BG = QColor("#ff9e9e")
SUSPECT_BG = QColor("#ffd8a8")
#: Marks in the residual cell (never colour alone).
OUTLIER_MARK = "\u26a0"
SUSPECT_MARK = "?"
#: ``data(index, SOURCE_ROLE)``: ``"controller"`` (recorded from the robot), ``"typed"`` or the fields read
#: (``"controller: master"``: :func:`core.model.provenance.source_text`); the mark beside its row number.
SOURCE_ROLE = Qt.ItemDataRole.UserRole + 7
SOURCE_MARK = "\u2699"
DISABLED_FG = QColor("#8a8a8a")
_TRUE = {"1", "true", "yes", "y", "on", "x", "\u2713", "\u2714"}
_FALSE = {"0", "false", "no", "n", "off"}

Index = QModelIndex | QPersistentModelIndex


@dataclass(frozen=True)
class Column:
    """One table column: the touch field it shows, its title and unit, and its kind."""

    key: str  # field for get_field/set_field, or "residual"
    title: str
    unit: str = ""
    kind: str = "number"  # number | text | alignment | enabled | residual

    @property
    def header(self) -> str:
        return f"{self.title} [{self.unit}]" if self.unit else self.title

    @property
    def editable(self) -> bool:
        return self.kind in ("number", "text", "alignment")

    @property
    def coordinate(self) -> bool:
        """An X, Y or Z of a point (``xyz.1``, ``master.0``...), not a joint value or a track value."""
        return self.kind == "number" and self.key.split(".")[0] in ("xyz", "master", "slave")


def format_number(value: float | None) -> str:
    """A stored value as the operator typed it: ``30``, ``1053.92``, ``-0.5``; ``""`` for missing."""
    if value is None:
        return ""
    if float(value).is_integer() and abs(value) < 1e15:
        return str(int(value))
    return repr(float(value))


def parse_bool(text: str) -> bool:
    t = text.strip().lower()
    if t in _TRUE:
        return True
    if t in _FALSE:
        return False
    raise ValueError(tr("'{0}' is not yes/no (use 1/0, true/false, yes/no)").format(text.strip()))


def parse_alignment(text: str) -> str:
    t = text.strip().lower()
    matches = [a for a in ALIGNMENTS if t and a.startswith(t)]
    if len(matches) != 1:
        raise ValueError(tr("'{0}' is not an alignment (use laser or visual; 'l' or 'v' is enough)").format(text.strip()))
    return matches[0]


def split_clipboard(text: str) -> list[list[str]]:
    """Rows of cells from spreadsheet text: tab-, else semicolon-, else comma-separated.

    A single line with one comma and no other delimiter is one number with a
    decimal comma (``1,5``), not two cells.
    """
    lines = text.replace("\r\n", "\n").replace("\r", "\n").split("\n")
    while lines and not lines[-1].strip():
        lines.pop()
    if not lines:
        return []
    if "\t" in text:
        delim: str | None = "\t"
    elif ";" in text:
        delim = ";"
    elif "," in text and not (len(lines) == 1 and lines[0].count(",") == 1 and re.fullmatch(r"\s*[-+\u2212]?\d*,\d+\s*", lines[0])):
        delim = ","
    else:
        delim = None
    return [[c.strip() for c in (line.split(delim) if delim else [line])] for line in lines]


#: Header tooltips by column kind.
COLUMN_HELP = {
    "number": QT_TR_NOOP("Type a number: decimal comma and \u2212 are accepted; Delete clears"),
    "text": QT_TR_NOOP("A name for the touch (free text)"),
    "alignment": QT_TR_NOOP("laser (confirmed by the sensor) or visual; type l or v"),
    "enabled": QT_TR_NOOP("Untick to leave the touch out of the fit (Space toggles)"),
    "residual": QT_TR_NOOP("Distance between the touch and the fitted model"),
}


__all__ = ["COLUMN_HELP", "DISABLED_FG", "INVALID_BG", "MISSING_BG", "OUTLIER_BG", "OUTLIER_MARK", "OUTLIER_SIGMAS", "SUSPECT_BG", "SUSPECT_MARK", "Column", "Index", "format_number", "parse_alignment", "parse_bool", "split_clipboard"]
