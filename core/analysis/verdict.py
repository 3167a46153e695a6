"""The verdict of every calibration and of the session: consistent, inconsistent or failed, plus the nominal checks.

* ``failed``: the calibration could not be solved (``results.errors``);
* ``inconsistent``: it solved, but its chi-square is beyond the
  :data:`core.analysis.deletion.QUANTILE` quantile: the touches disagree more
  than ``touch_sigma`` allows; the deletion diagnostics name the suspect
  (or the suspects, when several could explain it);
* ``consistent``: within that quantile (or nothing redundant to test it
  with: ``untestable`` says so).

The nominal checks (:func:`core.analysis.nominal.nominal_checks`) add
``pass``, ``fail`` or ``no checks defined``.  The session verdict is the
worst of its calibrations; :attr:`SessionVerdict.line` is the one line
``basecal solve`` prints last, and :attr:`SessionVerdict.needs_attention`
is what makes it exit with code 3.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from core.analysis.deletion import BlockDeletion
from core.analysis.nominal import NominalCheck, checks_verdict
from core.analysis.typos import Suggestion
from core.note import Note, join_notes


@dataclass(frozen=True)
class Telling:
    """What would tell which of several suspect touches is off: one more touch of a positioner axis, or one
    more pair point (said after the suspects in the verdict's message)."""

    text: str
    axis: str | None = None  # positioners[i].axes[k]: the axis to touch once more ...
    joint: float | None = None  # ... at this joint value (deg)
    point: tuple[float, float, float] | None = None  # a pair: the point to touch too (the master's base, session length unit)

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"text": self.text}
        if self.axis is not None:
            out.update(axis=self.axis, joint=self.joint)
        if self.point is not None:
            out["point"] = list(self.point)
        return out


@dataclass(frozen=True)
class CalibrationVerdict:
    """The verdict of one positioner or pair (``where`` = ``positioners[i]`` / ``pairs[i]``)."""

    where: str
    name: str
    state: str  # consistent | inconsistent | failed
    chi2: float | None
    dof: int
    limit: float | None  # the chi-square quantile the fit is tested against
    suspects: tuple[str, ...]  # session paths of the touch(es) that can explain an inconsistency
    suspect_labels: tuple[str, ...]
    nominal: str  # pass | fail | no checks defined
    message: str
    suggestions: tuple[Suggestion, ...] = ()
    testable: bool = True  # False: no redundant touches, "consistent" only because nothing can be tested
    telling: Telling | None = None  # several suspects: the touch or point that would tell which

    def to_dict(self) -> dict[str, Any]:
        extra = {} if self.telling is None else {"telling": self.telling.to_dict()}
        return {"where": self.where, "name": self.name, "state": self.state, "chi2": self.chi2, "dof": self.dof,
                "limit": self.limit, "suspects": list(self.suspects), "suspect_labels": list(self.suspect_labels),
                "nominal": self.nominal, "message": self.message, "testable": self.testable,
                "suggestions": [s.to_dict() for s in self.suggestions], **extra}


@dataclass(frozen=True)
class SessionVerdict:
    """The worst of the calibrations' verdicts, and the nominal checks of the session."""

    state: str  # consistent | inconsistent | failed (no calibration at all: "nothing solved")
    nominal: str  # pass | fail | no checks defined
    calibrations: tuple[CalibrationVerdict, ...]

    @property
    def needs_attention(self) -> bool:
        """A calibration solved but is inconsistent, or a nominal check failed (``basecal solve`` exits 3)."""
        return any(c.state == "inconsistent" for c in self.calibrations) or self.nominal == "fail"

    @property
    def line(self) -> str:
        """``verdict: INCONSISTENT: HBS150: B3 is the outlier ...; nominal checks: pass``."""
        bad = [c for c in self.calibrations if c.state != "consistent"]
        what = "; ".join(c.message for c in bad) if bad else "every calibration consistent with touch_sigma"
        return f"verdict: {self.state.upper()}: {what}; nominal checks: {self.nominal}"

    def to_dict(self) -> dict[str, Any]:
        return {"state": self.state, "nominal": self.nominal, "needs_attention": self.needs_attention, "line": self.line,
                "calibrations": [c.to_dict() for c in self.calibrations]}


def calibration_verdict(block: BlockDeletion, nominal: Sequence[NominalCheck], suggestions: Sequence[Suggestion],
                        telling: Telling | None = None) -> CalibrationVerdict:
    """The verdict of one solved calibration from its deletion diagnostics (``telling``: what would tell which
    of several suspects is off, said after them)."""
    f = block.finding
    cands = block.suspects if f in ("outlier", "ambiguous") else ()
    state = "inconsistent" if f in ("outlier", "ambiguous", "several bad touches") else "consistent"
    mine = [s for s in suggestions if any(s.where == c.where for c in cands)]
    msg = block.message()
    if telling is not None:
        msg = Note("{0}; {1}", msg, telling.text)
    if mine:
        msg = Note("{0}; did you mean: {1}", msg, join_notes([s.text for s in mine], "; "))
    nv = checks_verdict(list(nominal))
    if nv == "fail":
        msg = Note("{0}; nominal check failed: {1}", msg, ", ".join(c.key for c in nominal if c.passed is False))
    return CalibrationVerdict(block.where, block.name, state, block.chi2, block.dof, block.limit, tuple(c.where for c in cands),
                              tuple(c.label for c in cands), nv, msg, tuple(mine), f != "untestable", telling)


def failed_verdict(where: str, name: str, message: str) -> CalibrationVerdict:
    return CalibrationVerdict(where, name, "failed", None, 0, None, (), (), "no checks defined", Note("{0}: failed: {1}", name, message))


def session_verdict(calibrations: Sequence[CalibrationVerdict], nominal: Sequence[NominalCheck]) -> SessionVerdict:
    """The worst state among ``calibrations`` (failed > inconsistent > consistent) and the nominal verdict."""
    states = {c.state for c in calibrations}
    state = ("failed" if "failed" in states else "inconsistent" if "inconsistent" in states
             else "consistent" if states else "nothing solved")
    return SessionVerdict(state, checks_verdict(list(nominal)), tuple(calibrations))


# -- the verdict an export is marked with ----------------------------------------------------------


@dataclass(frozen=True)
class ExportVerdict:
    """PASS or FAIL of a whole export: FAIL when a calibration is inconsistent, a loop does not close
    or a unit slip is detected (:mod:`core.analysis.units_check`).

    ``header`` is the line every controller file's header carries on FAIL ("inconsistent: residuals
    2,018 mm against 0.3 expected; do not load"); ``reasons`` one line per finding.
    """

    state: str  # PASS | FAIL
    reasons: tuple[str, ...] = ()
    header: str = ""
    unit_slips: tuple[str, ...] = ()  # the reasons that are unit slips (also in ``reasons``)

    @property
    def failed(self) -> bool:
        return self.state == "FAIL"

    @property
    def header_lines(self) -> tuple[str, ...]:
        """The FAIL lines of a controller file's header (none on PASS): the header, then each unit slip."""
        if not self.failed:
            return ()
        return (f"FAIL: {self.header}",) + tuple(f"FAIL: {m}" for m in self.unit_slips if m not in self.header)

    def to_dict(self) -> dict[str, Any]:
        return {"state": self.state, "reasons": list(self.reasons), "header": self.header or None}


def _grouped(v: float) -> str:
    """2018.4 -> ``2,018``; small values keep 3 significant digits (0.3, 0.0123)."""
    return f"{v:,.0f}" if abs(v) >= 100 else f"{v:.3g}"


def export_verdict(results: Any, unit_slips: Sequence[Any] = ()) -> ExportVerdict:
    """The export verdict of solved ``results`` (with diagnostics: ``solve(session, diagnostics=True)``).

    ``unit_slips`` are :class:`core.analysis.units_check.UnitSlip` (their messages become reasons).
    """
    L = results.session.units.length
    reasons: list[str] = []
    worst: tuple[float, float] | None = None  # (residual-implied sigma, touch sigma) of the worst inconsistent fit
    diag = getattr(results, "diagnostics", None)
    verdict = getattr(diag, "verdict", None)
    cons = {c.where: c for c in getattr(diag, "consistency", ())}
    for c in verdict.calibrations if verdict is not None else ():
        if c.state != "inconsistent":
            continue
        reasons.append(c.message)
        k = cons.get(c.where)
        if k is not None and k.residual_sigma is not None and (worst is None or k.residual_sigma / k.touch_sigma > worst[0] / worst[1]):
            worst = (k.residual_sigma, k.touch_sigma)
    loops = getattr(results, "loops", None)
    bad_loops = [lp for lp in loops.loops if not lp.consistent] if loops is not None else []
    for lp in bad_loops:
        walk = " -> ".join(lp.cycle + (lp.cycle[0],))
        reasons.append(Note("loop {0} does not close: {1} {2} at the working point (expected {3}; chi2 {4:.1f} / {5} dof)",
                            walk, _grouped(lp.displacement), L, _grouped(lp.expected_displacement), lp.chi2, lp.dof))
    reasons += [s.message for s in unit_slips]
    if not reasons:
        return ExportVerdict("PASS")
    if worst is not None:
        head = Note("inconsistent: residuals {0} {1} against {2} expected; do not load", _grouped(worst[0]), L, _grouped(worst[1]))
    elif bad_loops:
        lp = max(bad_loops, key=lambda x: x.displacement)
        head = Note("inconsistent: loop misses by {0} {1} against {2} expected; do not load", _grouped(lp.displacement), L,
                    _grouped(lp.expected_displacement))
    else:
        head = Note("inconsistent: {0}; do not load", reasons[0])
    return ExportVerdict("FAIL", tuple(reasons), head, tuple(s.message for s in unit_slips))
