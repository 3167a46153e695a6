"""Touches read straight from the text, without YAML nodes, when they are in the writer's own form.

A 10,000-touch-per-axis session is 20,000 lines such as::

    - {label: B1, joints: [-30, 0], xyz: [1169.40, 145.67, -11.97], feature: B, alignment: laser}

Composing them into YAML nodes (13 nodes a touch) and walking the nodes cost about 0.9 s
of the 1.1 s its load took (``python tests/benchmarks/bench_scale.py``).  :func:`scan` finds
the items of that exact form with one regular expression, converts all their numbers in
one call, and puts a placeholder (``~``, the same line count) in their place, so that the
composer sees one scalar per touch.  :class:`~core.io.session_nodes.NodeReader` takes a
placeholder's touch where a positioner touch is read, and records the same line of each
field that it would have recorded from the nodes.

The form accepted is narrow on purpose: keys ``label``, ``joints``, ``xyz``, ``feature``,
``alignment`` in the writer's order, names of letters, digits, ``_ . -`` that YAML reads as
text, finite numbers that YAML 1.2 reads as numbers (:func:`core.io.session_nodes.scalar`),
no quotes, comments or tabs, the writer's line breaks (after ``{``, ``[`` or ``,``, indented
further than the ``-``).  Anything else stays YAML and is read from its nodes.  The result is
used only when every placeholder was read as a positioner touch and the document had no error;
otherwise the original text is read again the ordinary way, so that a file is accepted,
converted and refused, with the same messages, exactly as without this module.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field

import numpy as np

from core.model.session import Touch
from core.note import Note

#: A number as :func:`~core.io.session_nodes.scalar` reads it (``_FLOAT``), except a negative zero
#: written as an integer (``-0``): YAML reads that as the integer 0, ``float()`` as -0.0.
_NUM = r"(?!-0+(?![.0-9eE]))[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
_BREAK = r"(?:\n(?P=ind)  +)?"  # the emitter may break the line after '{' or '[' ...
_SEP = r",(?: |\n(?P=ind)  +)"  # ... and after ','
_NAME = r"[A-Za-z_][A-Za-z0-9_.\-]*"  # plain text in flow context (not a number, bool or null: see _NULLS)
_ITEM = re.compile(
    rf"^(?P<ind> *)- (?P<open>\{{){_BREAK}"
    rf"(?:label: (?P<label>{_NAME}){_SEP})?"
    rf"joints: (?P<jv>\[){_BREAK}(?P<joints>{_NUM}(?:{_SEP}{_NUM})*)\]{_SEP}"
    rf"xyz: (?P<xv>\[){_BREAK}(?P<xyz>{_NUM}{_SEP}{_NUM}{_SEP}{_NUM})\]"
    rf"(?:{_SEP}feature: (?P<feature>{_NAME}))?"
    rf"(?:{_SEP}alignment: (?P<alignment>laser|visual))?"
    r"\}$",
    re.MULTILINE,
)
#: Plain names YAML reads as null (a label ``null`` is an empty label, a feature ``null`` an error).
_NULLS = frozenset({"null", "Null", "NULL"})
#: Line breaks YAML counts besides ``\n``: with any of them the placeholders' lines could shift.
_OTHER_BREAKS = ("\r", "\x85", "\u2028", "\u2029")
#: The fields of a touch, in file order, with the group that starts each value.
_FIELDS = (("label", "label"), ("joints", "jv"), ("xyz", "xv"), ("feature", "feature"), ("alignment", "alignment"))


@dataclass
class DenseTouches:
    """The text with placeholders and the touches they stand for.

    ``touches[line]`` is ``(column, touch, offset)`` for the placeholder on 0-based ``line``:
    ``offset`` is where the touch's line starts in the original ``source`` (:func:`field_lines`).
    """

    text: str
    source: str
    touches: dict[int, tuple[int, Touch, int]] = field(default_factory=dict)

    def take(self, line: int, column: int) -> tuple[Touch, int] | None:
        """The touch and offset of the placeholder at (0-based) ``line`` and ``column``, once; None if there is none."""
        hit = self.touches.get(line)
        if hit is None or hit[0] != column:
            return None
        del self.touches[line]
        return hit[1], hit[2]

    @property
    def all_taken(self) -> bool:
        return not self.touches


def field_lines(source: str, offset: int, line: int) -> dict[str, int]:
    """``{field: line}`` of the touch read from ``source`` at ``offset`` (starting on 1-based ``line``):
    the line of each value, as :class:`~core.io.session_nodes.NodeReader` records it from nodes."""
    m = _ITEM.match(source, offset)
    if m is None:
        raise ValueError(Note("no touch of the writer's form at offset {0}", offset))
    return {name: line + source.count("\n", offset, m.start(g)) for name, g in _FIELDS if m.start(g) >= 0}


def scan(text: str) -> DenseTouches | None:
    """Placeholders for the touches of the writer's form (module docstring); None when there are none
    or when the text has line breaks other than ``\\n``."""
    if "joints: [" not in text or any(c in text for c in _OTHER_BREAKS):
        return None
    found = [(m.start(), m.start("open"), m.end(), *m.group("label", "joints", "xyz", "feature", "alignment")) for m in _ITEM.finditer(text)]
    found = [f for f in found if f[6] not in _NULLS]  # a feature YAML reads as null: let the reader report it
    if not found:
        return None
    counts = [f[4].count(",") + 1 for f in found]
    joints = np.array(",".join([f[4] for f in found]).split(","), dtype=np.float64)
    xyz = np.array(",".join([f[5] for f in found]).split(","), dtype=np.float64)
    if not (np.isfinite(joints).all() and np.isfinite(xyz).all()):
        return None  # 1e999: the reader says which value is not finite
    joint_values, xyz_values = joints.tolist(), xyz.tolist()
    out = DenseTouches("", text)
    touches = out.touches
    pieces, pos, line, j0, k = [], 0, 0, 0, 0
    count = text.count
    for (offset, start, end, label, _, _, feature, alignment), n in zip(found, counts):
        line += count("\n", pos, start)
        breaks = count("\n", start, end)
        touches[line] = (start - offset, Touch(
            joints=joint_values[j0:j0 + n], xyz=xyz_values[k:k + 3], alignment=alignment or "visual",
            label="" if label is None or label in _NULLS else label, feature=feature), offset)
        j0 += n
        k += 3
        pieces += (text[pos:start], "~\n" if breaks == 1 else "~" + "\n" * breaks)
        pos = end
        line += breaks
    pieces.append(text[pos:])
    out.text = "".join(pieces)
    return out

__all__ = ["DenseTouches", "field_lines", "scan"]
