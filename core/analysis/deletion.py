"""Deletion diagnostics: which single touch, left out, makes a calibration consistent.

For each used touch of a calibration (a positioner or a pair) the fit is
redone without it, from a fresh start (the robust start of
:mod:`core.calibration.robust_start` included), and the chi-square of the
remaining touches is tested against its :data:`QUANTILE` quantile:

* the whole fit is consistent: nothing to name;
* exactly one touch's removal makes the rest consistent: it is THE outlier;
* several could each explain it: they are named together ("B3 or B4: touch
  one of them again"), with two exceptions.  When a single slip of one
  typed value (:mod:`core.analysis.typos`) explains one of them clearly
  better than any slip explains the others, that one is the outlier
  (:func:`resolved_by_slip`): a corrected digit that brings a touch back
  to within 3 sigma of where the others put it is evidence the chi-square
  cannot give, since any 3 of 4 points on a circle (or in a plane) agree.
  Else, when the rest fit clearly best without one of them (a chi-square
  :data:`MARGIN_CHI2` below every other candidate's: a likelihood ratio of
  about 55 between "this touch is wrong" and "that one is"), that one is
  the outlier (:func:`resolved_by_chi2`): the others pass the test, but
  only just, as a point moved 6 mm mostly within the plane of 4 pair
  points leaves the rest fitting loosely without any other point;
* none does, but exactly one touch's removal leaves the rest as the robust
  fit keeps touches (:func:`core.calibration.robust_start.kept_consistent`:
  within the 1 - 1e-6 quantile, the touch gross even against the rest's own
  scatter): it is the outlier, and the rest is still inconsistent, just over
  the test (by chance in 1 of 1000 sessions, or a second, smaller error): a
  780 mm sign slip among 6 pair points whose other 5 gave chi2 29.1 on 9
  dof, against 27.9, was "no single touch explains it";
* none does: more than one touch is bad (the iterative data snooping of
  :func:`core.analysis.statistics.snoop` then names the worst ones).

A touch whose removal leaves nothing redundant (its fit has no degree of
freedom, or cannot be solved) cannot be tested: it is "unchecked".

Cost: exact refits only for blocks of at most
:data:`core.analysis.outliers.EXACT_MAX` touches;
beyond that the one-step update ``chi2 - r_i^T (I - H_ii)^+ r_i`` (the hat
matrix diagonal block of each touch, computed per touch from the parameter
covariance: no n x n matrix), so the cost stays linear in the touches.
The chi-square values come from the leave-one-out entries of
:func:`core.analysis.outliers.positioner_touches` / ``pair_touches``.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

from core.analysis.statistics import TouchDiagnostic
from core.calibration import chi2 as chi2_dist
from core.calibration.robust_start import kept_consistent
from core.note import Note, join_notes

#: A fit is consistent when its chi-square is within this quantile (false-alarm rate 1 - QUANTILE per fit).
QUANTILE = 0.999
#: Among several candidates, one is named when its hypothesis beats every other's by this much chi-square
#: (a likelihood ratio of exp(8 / 2), about 55): by its slip (:func:`resolved_by_slip`) or by the chi-square of
#: the rest without it (:func:`resolved_by_chi2`).
MARGIN_CHI2 = 8.0


def chi2_limit(dof: int, quantile: float = QUANTILE) -> float | None:
    """The ``quantile`` of chi-square with ``dof`` degrees of freedom (None for dof < 1)."""
    return float(chi2_dist.ppf(quantile, dof)) if dof >= 1 else None


@dataclass(frozen=True)
class TouchDeletion:
    """The fit of a calibration without one touch."""

    where: str
    label: str
    chi2: float | None  # chi-square of the other touches (None: the fit without it cannot be solved)
    dof: int
    limit: float | None  # the QUANTILE quantile for dof
    exact: bool  # True: refitted; False: one-step update
    error: str | None = None

    @property
    def checked(self) -> bool:
        """False when leaving it out leaves no redundancy (or no solution): the touch cannot be tested."""
        return self.chi2 is not None and self.limit is not None

    @property
    def consistent(self) -> bool | None:
        return None if not self.checked else bool(self.chi2 <= self.limit)  # type: ignore[operator]

    def to_dict(self) -> dict[str, Any]:
        return {"where": self.where, "label": self.label, "chi2": self.chi2, "dof": self.dof, "limit": self.limit,
                "exact": self.exact, "checked": self.checked, "consistent": self.consistent, "error": self.error}


@dataclass(frozen=True)
class BlockDeletion:
    """Deletion diagnostics of one calibration (``where`` = ``positioners[i]`` or ``pairs[i]``)."""

    where: str
    name: str
    chi2: float
    dof: int
    limit: float | None
    touches: tuple[TouchDeletion, ...]
    slip: str | None = None  # among several candidates, the one a typing slip explains best (see resolved_by_slip)
    best: str | None = None  # among several candidates, the one without which the rest fit clearly best (resolved_by_chi2)

    @property
    def consistent(self) -> bool | None:
        """The whole fit within its QUANTILE quantile (None: no redundancy to test)."""
        return None if self.limit is None else bool(self.chi2 <= self.limit)

    @property
    def candidates(self) -> tuple[TouchDeletion, ...]:
        """The touches whose removal alone makes an inconsistent fit consistent (empty when it is consistent)."""
        if self.consistent is not False:
            return ()
        return tuple(t for t in self.touches if t.consistent)

    @property
    def gross(self) -> TouchDeletion | None:
        """When no touch's removal makes an inconsistent fit consistent: the only touch whose removal leaves the
        rest as the robust fit keeps touches (:func:`core.calibration.robust_start.kept_consistent`: just over the
        test, with the touch gross against the rest's own scatter), else None."""
        if self.consistent is not False or self.candidates:
            return None
        near = [t for t in self.touches if t.checked and kept_consistent(t.chi2, t.dof, self.chi2 - t.chi2)]  # type: ignore[arg-type,operator]
        return near[0] if len(near) == 1 else None

    @property
    def outlier(self) -> TouchDeletion | None:
        """THE outlier: the only touch whose removal makes the rest consistent, or among several
        the only one a typing slip explains, or the one without which the rest fit clearly best;
        with none, the :attr:`gross` one."""
        c = self.candidates
        if len(c) == 1:
            return c[0]
        if not c:
            return self.gross
        return next((t for t in c if t.where in (self.slip, self.best)), None)

    @property
    def suspects(self) -> tuple[TouchDeletion, ...]:
        """The touch(es) to look at: the outlier, else every candidate (empty when consistent or none explains it)."""
        o = self.outlier
        return (o,) if o is not None else self.candidates

    @property
    def unchecked(self) -> tuple[TouchDeletion, ...]:
        return tuple(t for t in self.touches if not t.checked)

    @property
    def finding(self) -> str:
        """``consistent``, ``untestable``, ``outlier``, ``ambiguous`` or ``several bad touches``."""
        if self.consistent is None:
            return "untestable"
        if self.consistent:
            return "consistent"
        n = len(self.candidates)
        return "outlier" if self.outlier is not None else "ambiguous" if n > 1 else "several bad touches"

    def message(self) -> str:
        """One line for people, e.g. ``B3 or B4: touch one of them again``."""
        f = self.finding
        if f == "consistent":
            return Note("{0}: consistent (chi2 {1:.1f} / {2} dof, limit {3:.1f})", self.name, self.chi2, self.dof, self.limit)
        if f == "untestable":
            return Note("{0}: no redundant touches: the fit cannot be tested", self.name)
        head = Note("{0}: inconsistent (chi2 {1:.1f} / {2} dof, limit {3:.1f})", self.name, self.chi2, self.dof, self.limit)
        if f == "outlier":
            t = self.outlier
            assert t is not None
            others = [c for c in self.candidates if c is not t]
            if others and t.where != self.slip:
                return Note("{0}: {1} is the outlier (without it chi2 {2:.1f} / {3} dof; without {4} the rest would fit too, "
                            "but with chi2 {5:.1f} or more)", head, t.label, t.chi2, t.dof,
                            join_notes([c.label for c in others], " or "), min(c.chi2 for c in others))  # type: ignore[type-var]
            if others:
                others = join_notes([c.label for c in others], " or ")
                return Note("{0}: {1} is the outlier: a typing slip explains it (without {2} the rest would fit too, but no slip "
                            "explains them as well)", head, t.label, others)
            if not t.consistent:
                return Note("{0}: {1} is the outlier, but without it the rest is still inconsistent (chi2 {2:.1f} / {3} dof, "
                            "limit {4:.1f}): another touch may be off too, or touch_sigma is too small", head, t.label, t.chi2, t.dof,
                            t.limit)
            return Note("{0}: {1} is the outlier (without it chi2 {2:.1f} / {3} dof)", head, t.label, t.chi2, t.dof)
        if f == "ambiguous":
            return Note("{0}: {1}: touch one of them again", head, join_notes([t.label for t in self.candidates], " or "))
        return Note("{0}: no single touch explains it (more than one bad touch, or touch_sigma too small)", head)

    def to_dict(self) -> dict[str, Any]:
        return {"where": self.where, "name": self.name, "chi2": self.chi2, "dof": self.dof, "limit": self.limit,
                "consistent": self.consistent, "finding": self.finding, "message": self.message(),
                "candidates": [t.where for t in self.candidates], "slip": self.slip, "best": self.best, "outlier": None if self.outlier is None else self.outlier.where,
                "unchecked": [t.where for t in self.unchecked], "touches": [t.to_dict() for t in self.touches]}


def block_deletion(where: str, name: str, chi2: float, dof: int, touches: Sequence[TouchDiagnostic]) -> BlockDeletion:
    """Deletion diagnostics of one calibration from its touches' leave-one-out entries.

    ``touches`` are the :class:`~core.analysis.statistics.TouchDiagnostic` of
    the calibration; their ``loo`` dicts carry ``chi2`` and ``dof`` of the fit
    without them (exact refits, or the one-step update when ``loo['exact']``
    is False).  Without ``loo`` (``diagnose(..., loo="none")``) the one-step
    update is taken from the touch's own statistic.
    """
    out = []
    for t in touches:
        if t.loo is not None:
            c2, d2, exact = t.loo.get("chi2"), int(t.loo.get("dof", dof - t.dof)), bool(t.loo.get("exact", True))
        elif t.loo_error is None and t.chi2 is not None:  # no leave-one-out computed: the one-step update
            c2, d2, exact = max(chi2 - t.chi2, 0.0), dof - t.dof, False
        else:
            c2, d2, exact = None, dof - 3, True
        if t.unchecked:
            c2 = None
        out.append(TouchDeletion(t.where, t.label, None if c2 is None else float(c2), d2, chi2_limit(d2), exact, t.loo_error))
    return BlockDeletion(where, name, float(chi2), int(dof), chi2_limit(dof), tuple(out))


def resolved_by_slip(block: BlockDeletion, slips: Mapping[str, tuple[float, bool]], margin: float) -> BlockDeletion:
    """``block`` with its outlier named when it is ambiguous and a slip explains one candidate clearly best.

    ``slips`` maps the session path of each touch a "did you mean"
    suggestion exists for (:func:`core.analysis.typos.suggestions_for`) to
    (the suggestion's chi-square, whether it tells:
    :attr:`core.analysis.typos.Suggestion.telling`).  Each explained
    candidate's hypothesis "this touch was mistyped so" costs the
    chi-square of the others without it plus that of its corrected value;
    the cheapest is named when its slip tells and every other explained
    candidate costs at least ``margin`` more (a likelihood ratio of
    exp(margin / 2)).  A candidate no slip explains competes only when the
    rest fit without it clearly better (by ``margin``) than that cheapest
    slip's cost: a slip is a sharper hypothesis than "wrong by any amount",
    but not sharp enough to outweigh a likelihood ratio of exp(margin / 2)
    the other way.  Otherwise the block is returned as it is.
    """
    if block.finding != "ambiguous":
        return block
    cost = sorted((t.chi2 + slips[t.where][0], t.where) for t in block.candidates if t.where in slips and t.chi2 is not None)
    if not cost or not slips[cost[0][1]][1] or (len(cost) > 1 and cost[1][0] - cost[0][0] < margin):
        return block
    bare = [t.chi2 for t in block.candidates if t.where not in slips and t.chi2 is not None]
    if bare and min(bare) + margin <= cost[0][0]:
        return block
    return replace(block, slip=cost[0][1])


def resolved_by_chi2(block: BlockDeletion, margin: float = MARGIN_CHI2) -> BlockDeletion:
    """``block`` with its outlier named when it is ambiguous and the rest fit clearly best without one candidate.

    Each candidate's hypothesis "this touch is wrong, by any amount" leaves
    the others with the chi-square of the fit without it; with equal degrees
    of freedom, the cheapest is named when every other candidate's costs at
    least ``margin`` more (a likelihood ratio of exp(margin / 2)).  Apply it
    after :func:`resolved_by_slip`: a slip that tells is the sharper
    evidence.  Otherwise (candidates left out with different degrees of
    freedom, or two within ``margin``) the block is returned as it is.
    """
    if block.finding != "ambiguous":
        return block
    c = sorted(block.candidates, key=lambda t: t.chi2)  # type: ignore[arg-type,return-value]
    if len({t.dof for t in c}) > 1 or c[1].chi2 - c[0].chi2 < margin:  # type: ignore[operator]
        return block
    return replace(block, best=c[0].where)
