"""The slips of one typed value: every value an operator may have meant when typing ``v``.

A pendant shows a number, the operator types it, and one keystroke goes wrong:

=============  ==========================================================
``sign``       the sign typed wrong (``-40.221`` for ``40.221``)
``decimal``    the decimal point shifted (x10, x100, /10, /100)
``swap``       two adjacent digits swapped (``1082.76`` for ``1028.76``; ``198.3``
               for ``1098.3``: keyed ``0198.3``, and the leading zero dropped)
``digit``      one digit wrong (``1038.76`` for ``1028.76``: off by 10; ``80.9`` for
               ``780.9``: the leading 7 keyed as 0)
``columns``    two coordinates typed in each other's column (X and Y)
=============  ==========================================================

Which of them explains a touch the others disagree with is
:mod:`core.analysis.typos`' question; here are the candidates and how far
apart they lie (:func:`spacing`).
"""
from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]
#: A correction of a typed point: (kind, components, corrected values).
Candidate = tuple[str, tuple[int, ...], tuple[float, ...]]

#: Slip kinds in the order preferred when two give the same value (1000 typed as 100 or 10000 is a decimal point
#: shifted, not a leading zero swapped in).
KINDS = ("sign", "decimal", "swap", "digit", "columns")


def typed_text(v: float) -> str:
    """The number as the operator most likely typed it: shortest round-trip form, no trailing ``.0``."""
    text = repr(float(v))
    if "e" in text or "n" in text:
        return f"{v:.6f}".rstrip("0").rstrip(".")
    return text[:-2] if text.endswith(".0") else text


def slips(v: float) -> Iterator[tuple[str, float]]:
    """(kind, value) of every single slip that turns some intended value into the typed ``v`` (and back)."""
    text = typed_text(v)
    sign = "-" if text.startswith("-") else ""
    body = text.lstrip("-")
    if v != 0:
        yield "sign", -v
    pos = [i for i, ch in enumerate(body) if ch.isdigit()]
    for a, b in zip(pos, pos[1:]):
        if body[a] != body[b]:
            chars = list(body)
            chars[a], chars[b] = chars[b], chars[a]
            yield "swap", float(sign + "".join(chars))
    if body[0] in "123456789":  # "0198.3" keyed for 1098.3 reads 198.3: the swapped-in leading zero vanished
        yield "swap", float(sign + body[0] + "0" + body[1:])
    for a in pos:
        for d in "0123456789":
            if d != body[a]:
                yield "digit", float(sign + body[:a] + d + body[a + 1:])
    for d in "123456789":  # "080.9" keyed for 780.9 reads 80.9: a leading digit typed as 0 vanished
        yield "digit", float(sign + d + body)
    for f in (10.0, 100.0, 0.1, 0.01):
        yield "decimal", float(f"{v * f:.12g}")


def unique_slips(cands: list[Candidate]) -> list[Candidate]:
    """``(kind, indices, values)`` candidates without repeats of one correction (the kind first in :data:`KINDS` kept)."""
    seen: set[tuple[tuple[int, ...], tuple[float, ...]]] = set()
    out = []
    for kind, idx, vals in sorted(cands, key=lambda c: KINDS.index(c[0])):
        key = (idx, vals)
        if key not in seen:
            seen.add(key)
            out.append((kind, idx, vals))
    return out


def value_slips(v: float, index: int = 0) -> list[Candidate]:
    """Every slip of the one typed value ``v`` as a candidate correction of component ``index``."""
    return [(kind, (index,), (val,)) for kind, val in slips(float(v))]


def coordinate_slips(xyz: Array) -> list[Candidate]:
    """Every single-value slip and column swap of a typed point: (kind, indices, corrected values)."""
    out = [c for i in range(3) for c in value_slips(xyz[i], i)]
    for a, b in ((0, 1), (1, 2), (0, 2)):
        if xyz[a] != xyz[b]:
            out.append(("columns", (a, b), (float(xyz[b]), float(xyz[a]))))
    return unique_slips(out)


def spacing(kind: str, change: float) -> float:
    """How far a digit or swap candidate stands from the values a chance error would meet instead.

    A digit slip's candidates are one unit of its place apart (the place of
    ``change``); a swap has no neighbours (one per pair of digits: 587.257
    swaps to 857.257, 578.257, 582.757, 587.527 and 587.275, or 5087.257 for
    a lost leading zero, and nothing between), so only its distance from the
    typed value counts.
    """
    return abs(change) if kind == "swap" else place(change)


def place(change: float) -> float:
    """The decimal place value of a change (3.0 -> 1, 20 -> 10, 0.09 -> 0.01)."""
    a = abs(change)
    return 0.0 if a == 0 else 10.0 ** math.floor(math.log10(a) + 1e-9)
