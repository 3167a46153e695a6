"""The entry point of the diagnostics: ``diagnose(session, results)`` -> :class:`Diagnostics`.

It gathers, for every solved positioner, pair and track fitted from its own
touches (:mod:`core.analysis.track_touches`): per-touch statistics and
leave-one-out (:mod:`core.analysis.outliers`), the paper's solution tables
(:mod:`core.analysis.solutions`), the chi-square consistency
(:mod:`core.analysis.statistics`), geometry warnings
(:mod:`core.analysis.geometry_warnings`) and validation checks
(:mod:`core.analysis.checks`).  Values are in the session's units.
"""
from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from core.analysis.checks import CheckResult, pair_checks, positioner_checks
from core.analysis.deletion import BlockDeletion, block_deletion, resolved_by_chi2, resolved_by_slip
from core.analysis.geometry_warnings import GeometryWarning, further_touch, joint_text, pair_warnings, point_text, positioner_warnings
from core.analysis.nominal import nominal_checks
from core.analysis.outliers import pair_touches, positioner_touches
from core.analysis.solutions import AxisSolutions, LinkSolutions, solution_tables
from core.analysis.statistics import Consistency, TouchDiagnostic, consistency, pair_used, positioner_consistency, rms_sigma
from core.analysis.track_touches import own_track_fits, track_consistency, track_touches
from core.analysis.typos import MARGIN_CHI2, Suggestion, suggestions_for
from core.analysis.verdict import CalibrationVerdict, SessionVerdict, Telling, calibration_verdict, failed_verdict, session_verdict
from core.calibration.pairs import point_sigma
from core.model.paths import SessionPath
from core.model.session import Session
from core.note import Note


@dataclass(frozen=True)
class Diagnostics:
    """Everything :func:`diagnose` found (session units)."""

    touches: tuple[TouchDiagnostic, ...]
    solutions: tuple[AxisSolutions, ...]
    links: tuple[LinkSolutions, ...]
    consistency: tuple[Consistency, ...]
    warnings: tuple[GeometryWarning, ...]
    checks: tuple[CheckResult, ...]
    working_point: tuple[float, float, float] | None = None
    working_point_sigma: dict[str, float] = field(default_factory=dict)  # pair "master-slave" -> sigma
    seconds: float = 0.0
    loo: str = "refit"
    deletions: tuple[BlockDeletion, ...] = ()
    suggestions: tuple[Suggestion, ...] = ()
    verdicts: tuple[CalibrationVerdict, ...] = ()
    verdict: SessionVerdict | None = None
    joint_tracks: dict[str, str] = field(default_factory=dict)  # "tracks[k]" -> "pairs[q]" it was fitted with

    @property
    def outliers(self) -> list[TouchDiagnostic]:
        return [t for t in self.touches if t.outlier]

    def calibration_of(self, where: str) -> str:
        """The calibration (``positioners[0]``, ``pairs[1]``, ``tracks[0]``) the touch at ``where`` is judged in: a
        track's touches are its pair's when the two were fitted together (see :func:`joint_track_owners`)."""
        return calibration_of(where, self.joint_tracks)

    def touches_of(self, calibration: str) -> list[TouchDiagnostic]:
        """The touches judged in ``calibration`` (a pair's include its slave's track touches fitted with it)."""
        return [t for t in self.touches if calibration_of(t.where, self.joint_tracks) == calibration]

    def most_influential(self, prefix: str = "") -> TouchDiagnostic | None:
        """The touch whose removal moves the results most (by ``loo['shift']``), among paths starting with ``prefix``
        (touches whose influence could not be measured, ``loo['unmeasured']``, and those the reported fit left
        out, ``loo['left_out']``, are not candidates)."""
        cands = [t for t in self.touches if t.loo is not None and "shift" in t.loo and not t.loo.get("left_out")
                 and t.where.startswith(prefix)]
        return max(cands, key=lambda t: t.loo["shift"], default=None)

    def to_dict(self, results: Any = None) -> dict[str, Any]:
        """Primitives for the results document (``results`` is accepted for :meth:`Results.to_dict`)."""
        return {
            "touches": [t.to_dict() for t in self.touches], "outliers": [t.where for t in self.outliers],
            "solutions": [s.to_dict() for s in self.solutions], "link_solutions": [s.to_dict() for s in self.links],
            "consistency": [c.to_dict() for c in self.consistency], "geometry_warnings": [w.to_dict() for w in self.warnings],
            "checks": [c.to_dict() for c in self.checks],
            "working_point": None if self.working_point is None else list(self.working_point),
            "working_point_sigma": dict(self.working_point_sigma), "seconds": self.seconds, "loo": self.loo,
            "deletions": [d.to_dict() for d in self.deletions], "suggestions": [x.to_dict() for x in self.suggestions],
            "verdict": None if self.verdict is None else self.verdict.to_dict(),
        }


def diagnose(session: Session, results: Any, working_point: Sequence[float] | None = None, loo: str = "refit") -> Diagnostics:
    """Diagnostics of every solved positioner and pair of ``results``, and of every track fitted from its own touches.

    Parameters
    ----------
    session : Session
        The session that was solved.
    results : core.solve.Results
    working_point : sequence of 3 floats, optional
        A point (each pair's master base, session length unit) where each
        pair's translation sigma is also reported.
    loo : {"refit", "linear", "none"}
        Leave-one-out: refit without each touch (exact), the one-step linear
        update (cheap, for live recompute), or skip it.  Blocks of more than
        :data:`core.analysis.outliers.EXACT_MAX` touches always get the
        one-step update; an inconsistent smaller block is refitted exactly
        even with ``linear`` (the deletion diagnostics need it).

    Returns
    -------
    Diagnostics
        Besides the per-touch statistics: ``deletions`` (one
        :class:`~core.analysis.deletion.BlockDeletion` per calibration),
        ``suggestions`` (:class:`~core.analysis.typos.Suggestion` for the
        touches the deletions name), ``verdicts`` and ``verdict``
        (:mod:`core.analysis.verdict`).
    """
    if loo not in ("refit", "linear", "none"):
        raise ValueError(f"loo must be 'refit', 'linear' or 'none', got {loo!r}")
    t0 = time.perf_counter()
    touches: list[TouchDiagnostic] = []
    sols, links = solution_tables(session, results, reuse=False)
    cons: list[Consistency] = []
    warns: list[GeometryWarning] = []
    checks: list[CheckResult] = []
    for idx, fit in results.positioners:
        pos = session.positioners[idx]
        touches += positioner_touches(pos, idx, fit, session, loo)
        cons.append(positioner_consistency(pos, idx, fit, session))
        warns += positioner_warnings(pos, idx, fit, session)
        checks += positioner_checks(pos, idx, fit, session)
    wp_sigma: dict[str, float] = {}
    wp = None if working_point is None else np.asarray(working_point, float)
    ang = 1.0 / session.units.angle_to_rad
    owner = joint_track_owners(session, results)
    for fit in results.pairs:
        pair = session.pairs[fit.index]
        # a track's own touches are judged with the one pair its travel was reported from (a slave in two tracked pairs)
        touches += [t for t in pair_touches(pair, fit, session, loo) if calibration_of(t.where, owner) == f"pairs[{fit.index}]"]
        used = pair_used(pair)
        sig = rms_sigma([session.sigma(pair.touches[i].alignment) for i in used])
        cons.append(consistency(f"pairs[{fit.index}]", f"{fit.master}-{fit.slave}", fit.chi2, fit.dof, sig,
                                 {"rotation": fit.sigma["rotation"] * ang, "translation": fit.sigma["translation"]}))
        warns += pair_warnings(pair, fit, session)
        checks += pair_checks(pair, fit, session)
        if wp is not None:
            wp_sigma[f"{fit.master}-{fit.slave}"] = point_sigma(fit.covariance, wp)
    for k, track, fit_t, least_squares in own_track_fits(session, results):
        touches += track_touches(track, k, least_squares, session, loo)
        cons.append(track_consistency(track, k, fit_t, least_squares, session))
    touches, deletions, suggestions, verdicts = findings(session, results, touches, cons, owner, warns)
    nominal = nominal_checks(results)[0]
    return Diagnostics(tuple(touches), sols, links, tuple(cons), tuple(warns), tuple(checks),
                       None if wp is None else tuple(float(v) for v in wp), wp_sigma, time.perf_counter() - t0, loo,  # type: ignore[arg-type]
                       tuple(deletions), tuple(suggestions), tuple(verdicts), session_verdict(verdicts, nominal), owner)


def joint_track_owners(session: Session, results: Any) -> dict[str, str]:
    """``{"tracks[k]": "pairs[q]"}`` for every track fitted together with pair ``q`` (its pair touches record track
    values): its own touches are judged with that pair's calibration."""
    out = {}
    for k, track in enumerate(session.tracks):
        fit = results.track(track.robot)
        if fit is not None and fit.pair is not None and fit.point is not None:
            out[f"tracks[{k}]"] = f"pairs[{fit.pair}]"
    return out


def calibration_of(where: str, owners: dict[str, str]) -> str:
    """The calibration a touch at session path ``where`` belongs to (``positioners[0]``, ``pairs[1]``, ``tracks[0]``)."""
    top = where.split(".", 1)[0]
    return owners.get(top, top)


def _flagged(touches: list[TouchDiagnostic], block: BlockDeletion) -> list[TouchDiagnostic]:
    """The outlier flags of one calibration's touches from its deletion diagnostics.

    The unique explaining touch is the outlier; several candidates are each
    flagged 'one of' and none is called the outlier; with no single touch
    explaining it the data-snooping flags stay; a consistent fit flags nothing.
    """
    f = block.finding
    cands = {t.where for t in block.suspects}
    if f == "several bad touches":
        return touches
    out = []
    for t in touches:
        flags = (f == "outlier" and t.where in cands, f == "ambiguous" and t.where in cands, t.suspect and f != "consistent")
        # a touch whose flags do not change is kept as it is (a replace per touch is most of the cost at 10,000 touches)
        same = flags == (t.outlier, t.candidate, t.suspect)
        out.append(t if same else replace(t, outlier=flags[0], candidate=flags[1], suspect=flags[2]))
    return out


def findings(session: Session, results: Any, touches: list[TouchDiagnostic], cons: list[Consistency],
             owners: dict[str, str], warnings: Sequence[GeometryWarning] = ()
             ) -> tuple[list[TouchDiagnostic], list[BlockDeletion], list[Suggestion], list[CalibrationVerdict]]:
    """Deletion diagnostics, outlier flags, "did you mean" suggestions and the verdict of every calibration
    (``owners``: :func:`joint_track_owners`; ``warnings``: the geometry warnings, whose further touch or point
    an ambiguous verdict names, :func:`telling`)."""
    nominal = nominal_checks(results)[0]
    out_t: list[TouchDiagnostic] = []
    deletions: list[BlockDeletion] = []
    suggestions: list[Suggestion] = []
    verdicts: list[CalibrationVerdict] = []
    for c in cons:
        mine = [t for t in touches if calibration_of(t.where, owners) == c.where]
        block = block_deletion(c.where, c.name, c.chi2, c.dof, mine)
        sug = suggestions_for(session, results, [t.where for t in block.candidates or block.suspects])
        block = resolved_by_chi2(resolved_by_slip(block, {x.where: (x.chi2, x.telling) for x in sug}, MARGIN_CHI2))
        sug = [x for x in sug if x.where in {t.where for t in block.suspects}]
        deletions.append(block)
        out_t += _flagged(mine, block)
        suggestions += sug
        name = c.name
        tells = telling(session, results, c.where, [t.where for t in block.suspects], warnings) if block.finding == "ambiguous" else None
        verdicts.append(calibration_verdict(block, [n for n in nominal if c.where.startswith("positioners") and n.positioner == name], sug,
                                            tells))
    solved = {c.where for c in cons}
    for e in results.errors:
        top = e.where.split(".")[0]
        if top not in solved and top not in {v.where for v in verdicts}:
            verdicts.append(failed_verdict(top, _calibration_name(session, top), e.message))
    return out_t, deletions, suggestions, verdicts


def telling(session: Session, results: Any, where: str, suspects: Sequence[str],
            warnings: Sequence[GeometryWarning]) -> Telling | None:
    """What would tell which of several ``suspects`` (session paths) of calibration ``where`` is off, or None.

    A pair: the point of its hidden-slip warning (4 points in one plane let any of them take a slip normal to
    it).  A positioner whose suspects are touches of one axis: one more touch of that axis where it would name
    a tens digit (:func:`~core.analysis.geometry_warnings.further_touch`; 4 touches let any 3 fit along it).
    """
    if len(suspects) < 2:
        return None
    path = SessionPath.parse(where)
    if path.pair is not None:
        w = next((w for w in warnings if w.code == "hidden_slip" and w.where == where and w.further_point is not None), None)
        if w is None or w.further_point is None:
            return None
        text = Note("one more point near ({0}) in {1}'s base would tell which", point_text(w.further_point),
                    session.pairs[path.pair].master)
        return Telling(text, point=w.further_point)
    axes = {SessionPath.parse(x).axis for x in suspects}
    fit = next((f for i, f in results.positioners if i == path.positioner), None)
    if fit is None or len(axes) != 1 or None in axes:
        return None
    (k,) = axes
    pos = session.positioners[path.positioner]  # type: ignore[index]
    deg = further_touch(pos, path.positioner, fit, session, k)  # type: ignore[arg-type]
    if deg is None:
        return None
    text = Note("one more touch of axis '{0}' at {1} would tell which", pos.axes[k].name, joint_text(deg, session))
    return Telling(text, axis=str(SessionPath(positioner=path.positioner, axis=k)), joint=deg)


def _calibration_name(session: Session, where: str) -> str:
    kind, _, rest = where.partition("[")
    try:
        i = int(rest.rstrip("]"))
        if kind == "positioners":
            return session.positioners[i].name
        if kind == "pairs":
            return f"{session.pairs[i].master}-{session.pairs[i].slave}"
    except (ValueError, IndexError):
        pass
    return where
