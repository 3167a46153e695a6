"""One-click export: a results bundle in a new folder (never overwrites).

``export_bundle(session, results, dest_root, session_file)`` writes into a new
timestamped folder ``dest_root/<session stem>-YYYYmmdd-HHMMSS[-n]/``:

==========================  =========================================================
``results.yaml/.json``      the results document plus where it came from (session,
                            BaseCal version, time, operator), the paper-style
                            3-touch solutions (:func:`results_document`) and the
                            checks against nominals
``session.yaml``            the session exactly as solved
``touches.csv``             every touch (positioners, pairs, tracks) with its residual,
                            its track value and where its values came from (``source``:
                            typed, controller, or the fields read; UTF-8, decimal point,
                            units in the column names)
``frames.csv``              every frame as X, Y, Z and each vendor's rotation
``controllers/<vendor>/...`` files each robot's controller loads (:mod:`core.export.controller_files`)
``backup-patched/...``      with ``backup=``: the backup's files with only the calibrated
                            entries changed, and a ``.diff`` of each
``report.html``             the printable calibration record (:mod:`core.export.report_html`)
``report.pdf``              the same, rendered by the ``pdf`` entry point of group
                            ``basecal.report_renderers`` (BaseCal's is Qt-based)
==========================  =========================================================

The bundle is written into a staging folder beside it and renamed into place when
complete, so a failure (a full disk, a name too long) leaves nothing half-written, and
nothing that exists is ever overwritten.
"""
from __future__ import annotations

import datetime as _dt
import json
import math
import os
import shutil
import tempfile
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from importlib.metadata import entry_points
from pathlib import Path
from typing import Any

import numpy as np

from core.analysis.diagnostics import solution_tables
from core.analysis.nominal import nominal_checks
from core.analysis.units_check import unit_slips
from core.analysis.verdict import ExportVerdict, export_verdict
from core.controllers.track import track_axis, track_snippets
from core.errors import BaseCalError
from core.export.controller_files import (
    BackupComparison,
    bundle_controller_files,
    compare_with_backup,
    patched_backup,
)
from core.export.figures import png_size
from core.export.report_html import Report, build_report
from core.export.tables import FORMULA_START, csv_cell, frames_csv, touches_csv
from core.io.session_file import dumps_session, dumps_yaml, session_to_dict
from core.model.session import Session
from core.note import Note, os_reason
from core.present.text import undetermined_sigmas
from core.solve import Results
from core.version import __version__

__all__ = ["FORMULA_START", "ExportError", "ExportRefused", "ExportResult", "csv_cell", "export_bundle", "frames_csv",
           "results_document", "touches_csv"]

#: Entry-point group in which a package registers report renderers (name ``pdf``).
RENDERER_GROUP = "basecal.report_renderers"

PdfRenderer = Callable[["Report", Path], None]


@dataclass(frozen=True)
class ExportResult:
    """The new bundle folder, every file written in it, and what went wrong on the way."""

    folder: Path
    files: tuple[Path, ...]
    warnings: tuple[str, ...] = ()
    comparisons: tuple[BackupComparison, ...] = ()  # with ``backup=``: the backup against the calibration
    verdict: ExportVerdict = ExportVerdict("PASS")
    withheld: tuple[str, ...] = ()  # controller files not written (FAIL without ``force``), bundle-relative

    @property
    def controller_files_withheld(self) -> bool:
        return bool(self.withheld)


class ExportError(BaseCalError):
    """The bundle could not be written (the message names the folder)."""


class ExportRefused(ExportError):
    """``export_bundle(..., refuse=True)`` of a FAIL calibration: nothing was written.

    ``verdict`` (:class:`core.analysis.verdict.ExportVerdict`) says why; the caller may ask the
    user and export again with ``force=True``.
    """

    def __init__(self, verdict: ExportVerdict) -> None:
        super().__init__(f"export refused: the calibration is marked FAIL ({verdict.header}); "
                         f"export with force to write the controller files anyway")
        self.verdict = verdict


#: Staging folders are named ``.basecal-export-<random>.tmp`` beside the bundle; ones older than
#: this (an export killed half-way) are removed by the next export into the same folder.
STAGING_PREFIX, STAGING_SUFFIX = ".basecal-export-", ".tmp"
STALE_STAGING_S = 600.0
MAX_SAME_SECOND = 999  # -2 ... -999: beyond that the destination is not a place for bundles


def check_destination(dest_root: Path) -> Path:
    """``dest_root`` made ready for a bundle (created when missing), or a one-line ExportError.

    A dangling symbolic link (an unmounted share, a moved folder) is named as such instead of
    being retried forever.
    """
    if dest_root.is_symlink() and not dest_root.exists():
        raise ExportError(Note("{0}: cannot create export folder: it is a link to {1!r}, which does not exist (share not mounted?)", dest_root, os.readlink(dest_root)))
    try:
        dest_root.mkdir(parents=True, exist_ok=True)
    except FileExistsError:
        raise ExportError(Note("{0}: cannot create export folder: it exists and is not a folder", dest_root)) from None
    except OSError as exc:
        raise ExportError(Note("{0}: cannot create export folder: {1}", dest_root, os_reason(exc))) from None
    if not dest_root.is_dir():
        raise ExportError(Note("{0}: cannot create export folder: it exists and is not a folder", dest_root))
    return dest_root


def _remove_stale_staging(dest_root: Path, now: float) -> None:
    """Delete our own staging folders left by an interrupted export (only by name, only old ones)."""
    for old in dest_root.glob(f"{STAGING_PREFIX}*{STAGING_SUFFIX}"):
        try:
            if old.is_dir() and not old.is_symlink() and now - old.stat().st_mtime > STALE_STAGING_S:
                shutil.rmtree(old)
        except OSError:
            pass  # someone else's problem folder: leave it


def staging_folder(dest_root: Path) -> Path:
    """A new, empty staging folder inside ``dest_root`` (which must exist)."""
    _remove_stale_staging(dest_root, time.time())
    try:
        return Path(tempfile.mkdtemp(prefix=STAGING_PREFIX, suffix=STAGING_SUFFIX, dir=dest_root))
    except OSError as exc:
        raise ExportError(Note("{0}: cannot create export folder: {1}", dest_root, os_reason(exc))) from None


def publish(staging: Path, dest_root: Path, stem: str, now: _dt.datetime) -> Path:
    """Rename the finished staging folder to ``stem-YYYYmmdd-HHMMSS`` (``-2``, ``-3``... if taken).

    The rename is atomic: a reader sees either no bundle or the whole one.  An existing
    folder of that name is never replaced (even an empty one).
    """
    base = f"{stem}-{now:%Y%m%d-%H%M%S}"
    for n in range(1, MAX_SAME_SECOND + 1):
        folder = dest_root / (base if n == 1 else f"{base}-{n}")
        if os.path.lexists(folder):
            continue
        try:
            os.rename(staging, folder)
        except OSError as exc:
            if os.path.lexists(folder):
                continue  # taken between the check and the rename
            raise ExportError(Note("{0}: cannot create export folder: {1}", folder, os_reason(exc))) from None
        return folder
    raise ExportError(Note("{0}: cannot create export folder: {1} bundles named {2} already exist", dest_root, MAX_SAME_SECOND, base))


def find_renderer(name: str = "pdf") -> PdfRenderer | None:
    """The renderer registered as ``name`` in entry-point group :data:`RENDERER_GROUP`, or None.

    Raises whatever loading the entry point raises (e.g. ImportError when Qt is missing).
    """
    for ep in entry_points(group=RENDERER_GROUP):
        if ep.name == name:
            return ep.load()
    return None


# -- documents --------------------------------------------------------------------------------


def _clean(value: Any) -> Any:
    """Plain JSON/YAML values: numpy to Python, NaN and infinities to None."""
    if isinstance(value, dict):
        return {str(k): _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    if isinstance(value, np.ndarray):
        return _clean(value.tolist())
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value) if math.isfinite(value) else None
    return value


def results_document(session: Session, results: Results, session_file: Path | None = None, *,
                     operator: str | None = None, now: _dt.datetime | None = None) -> dict:
    """The results document plus where it came from (BaseCal version, time, session, operator),
    the paper-style 3-touch solutions and the checks against nominals.

    The solutions (Tables I-III, :func:`core.analysis.diagnostics.solution_tables`) are
    written once: when ``results`` carries diagnostics (``solve(session,
    diagnostics=True)``, as ``basecal export`` does) they are its
    ``diagnostics.solutions`` and ``diagnostics.link_solutions``; otherwise
    the same two lists, computed by :mod:`core.analysis.diagnostics`, form the key
    ``paper_solutions``.
    """

    now = now or _dt.datetime.now()
    doc = results.to_dict()
    doc["basecal_version"] = __version__
    doc["exported_at"] = now.astimezone().isoformat(timespec="seconds")
    doc["session_file"] = str(session_file) if session_file else None
    doc["operator"] = operator
    if not isinstance(doc.get("diagnostics"), dict) or "solutions" not in doc["diagnostics"]:
        sols, links = solution_tables(session, results)
        doc["paper_solutions"] = {"solutions": [x.to_dict() for x in sols], "link_solutions": [x.to_dict() for x in links]}
    doc["nominal_checks"] = [c.to_dict() for c in nominal_checks(results)[0]]
    doc["session_data"] = json.loads(json.dumps(session_to_dict(session)))
    _mark_undetermined(doc, results)
    return _clean(doc)


def _mark_undetermined(doc: dict, results: Results) -> None:
    """Sigmas that are not real uncertainties (:func:`core.present.text.undetermined_sigmas`) become
    null, with ``sigma_undetermined: {key: reason}`` beside them."""
    bad = undetermined_sigmas(results)
    where = {i: n for n, (i, _f) in enumerate(results.positioners)}
    pair_at = {q.index: n for n, q in enumerate(results.pairs)}
    for key, why in bad.items():
        if key[0] == "axis":
            item = doc["positioners"][where[key[1]]]["axes"][key[2]]
        elif key[0] == "positioner":
            item = doc["positioners"][where[key[1]]]
        else:
            item = doc["pairs"][pair_at[key[1]]]
        sig = item.get("sigma") or {}
        keys = list(sig) if key[0] == "axis" else list(why)  # an axis's sigmas share one fit: all or none
        for k in keys:
            sig[k] = None
        item["sigma_undetermined"] = {k: why.get(k, next(iter(why.values()))) for k in keys}


# -- the bundle -------------------------------------------------------------------------------


class _Writer:
    """Creates files exclusively inside the bundle folder and remembers them."""

    def __init__(self, folder: Path) -> None:
        self.folder = folder
        self.files: list[Path] = []

    def text(self, rel: str, text: str) -> Path:
        return self.bytes(rel, text.encode("utf-8"))

    def bytes(self, rel: str, data: bytes) -> Path:
        path = self.folder / rel
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            with open(path, "xb") as fh:
                fh.write(data)
        except OSError as exc:
            raise ExportError(Note("{0}: cannot write export: {1}", path, os_reason(exc))) from None
        self.files.append(path)
        return path


def export_bundle(session: Session, results: Results, dest_root: str | os.PathLike[str],
                  session_file: str | os.PathLike[str] | None = None, *, operator: str | None = None,
                  pdf: bool = True, pdf_renderer: PdfRenderer | None = None, snapshot_png: bytes | None = None,
                  now: _dt.datetime | None = None, backup: Sequence[str | os.PathLike[str]] = (),
                  backup_robot: str | None = None, backup_map: Mapping[str, str] | None = None,
                  force: bool = False, refuse: bool = False) -> ExportResult:
    """Write the bundle into a new folder under ``dest_root`` (see the module docstring).

    A calibration marked FAIL (:func:`core.analysis.verdict.export_verdict`: an inconsistent fit,
    a loop that does not close, a unit slip) is written with FAIL in the record (results.yaml/json
    ``export_verdict``, the report) and in every controller file's header.  Without ``force`` its
    controller files are withheld and the rest of the bundle is still written
    (``ExportResult.withheld`` lists them): an integrator who exports a failing calibration needs the
    record to find out why (the residuals, the suspect touch, the "did you mean"), while the files a
    controller loads are what does the harm; refusing the whole export would lose that record.
    With ``refuse=True`` (the GUI, which asks first) a FAIL raises :class:`ExportRefused` before
    anything is written instead.  ``results`` should carry diagnostics (``solve(session,
    diagnostics=True)``); without them only loops and unit slips can mark it FAIL.

    Parameters
    ----------
    operator : name for the record; default the session's extra key ``operator``
    pdf : False skips report.pdf (report.html is always written)
    pdf_renderer : ``callable(report, path)``; default the ``pdf`` entry point of
        :data:`RENDERER_GROUP`.  No renderer, or one that fails, leaves the PDF out
        with a warning in the result.
    snapshot_png : a 3-D picture of the cell for the record (else a 3-view projection)
    now : the export time (folder name, timestamps)
    backup : controller backup files or folders: compared with the calibration
        (:func:`core.export.controller_files.compare_with_backup`, in ``ExportResult.comparisons``)
        and written patched under ``backup-patched/``
    backup_robot, backup_map : whose controller the backup is from, ``{new: old}`` frame pairs

    Raises
    ------
    ExportError
        The folder or a file could not be written.
    ExportRefused
        ``refuse=True`` and the calibration is marked FAIL (nothing is written).
    ControllerFileError
        A backup file cannot be read (nothing is written then).
    """
    now = now or _dt.datetime.now()
    comparisons = tuple(compare_with_backup(results, list(backup), backup_robot, backup_map)) if backup else ()
    sf = Path(session_file) if session_file else None
    if operator is None and isinstance(session.extra.get("operator"), str):
        operator = session.extra["operator"]
    verdict = export_verdict(results, unit_slips(session, results))
    if verdict.failed and refuse and not force:
        raise ExportRefused(verdict)
    root = check_destination(Path(dest_root))
    staging = staging_folder(root)
    try:
        result = _write_bundle(session, results, _Writer(staging), sf, operator, pdf, pdf_renderer, snapshot_png, now,
                               comparisons, verdict, force)
        folder = publish(staging, root, sf.stem if sf else "session", now)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)  # a failed export leaves nothing behind
        raise
    return ExportResult(folder, tuple(folder / p.relative_to(staging) for p in result.files), result.warnings, comparisons,
                        verdict, result.withheld)


def _write_bundle(session: Session, results: Results, out: _Writer, sf: Path | None, operator: str | None, pdf: bool,
                  pdf_renderer: PdfRenderer | None, snapshot_png: bytes | None, now: _dt.datetime,
                  comparisons: Sequence[BackupComparison] = (), verdict: ExportVerdict = ExportVerdict("PASS"),
                  force: bool = False) -> ExportResult:
    """Every file of the bundle into ``out`` (the staging folder)."""
    warnings: list[str] = []
    doc = results_document(session, results, sf, operator=operator, now=now)
    withhold = verdict.failed and not force
    doc["export_verdict"] = _clean({**verdict.to_dict(), "controller_files": "withheld" if withhold else
                                    "written despite FAIL (forced)" if verdict.failed else "written"})
    warnings += nominal_checks(results)[1]
    out.text("results.json", json.dumps(doc, indent=2, allow_nan=False, ensure_ascii=False) + "\n")
    out.text("results.yaml", dumps_yaml(doc))
    out.text("session.yaml", dumps_session(session, header=f"as exported by BaseCal {doc['basecal_version']} on {doc['exported_at']}"
                                           + (f" from {sf}" if sf else "")))
    out.text("touches.csv", touches_csv(results))
    out.text("frames.csv", frames_csv(results))
    source = f"session '{session.name or (sf.name if sf else 'unnamed')}'" + (f" ({sf.name})" if sf else "") + \
        f", BaseCal {doc['basecal_version']}, {doc['exported_at']}"
    mm = session.units.length_to_mm
    note = "" if mm == 1.0 else f"session lengths are in {session.units.length}: converted to mm"
    files, _written, notes = bundle_controller_files(results, source, note, when=now,
                                                     fail=verdict.header_lines)
    warnings += notes
    if withhold:
        warnings.append(Note("controller files withheld: the calibration is marked FAIL ({0}); {1} file(s) not written (force "
                             "writes them with the FAIL header)", verdict.header, len(files)))
    else:
        for rel, text in files.items():
            out.text(rel, text)
    if comparisons:
        patched, notes = patched_backup(comparisons)
        warnings += notes
        for rel, text in patched.items():
            out.bytes(rel, text.encode("latin-1"))
    for t in results.tracks:  # robots on tracks: base at track zero (mm) and travel, in the world
        if t.robot in results.frames and results.world is not None:
            base0 = np.array(results.frames[t.robot], dtype=float)
            base0[:3, 3] *= mm
            for path, text in track_snippets(track_axis(t.robot, base0, t.travel_in(results.frames[t.robot])), results.world):
                out.text(path, text)
    if snapshot_png is not None:
        try:
            png_size(snapshot_png)
        except ValueError as exc:
            warnings.append(Note("snapshot ignored: {0}", exc))
            snapshot_png = None
    report = build_report(session, results, operator=operator, created=now, session_file=sf, snapshot_png=snapshot_png,
                          verdict=verdict if verdict.failed else None)
    out.text("report.html", report.standalone_html())
    if pdf:
        warnings += _render_pdf(report, out, pdf_renderer)
    return ExportResult(out.folder, tuple(out.files), tuple(warnings), verdict=verdict,
                        withheld=tuple(sorted(files)) if withhold else ())


def _render_pdf(report: Report, out: _Writer, renderer: PdfRenderer | None) -> list[str]:
    path = out.folder / "report.pdf"
    if renderer is None:
        try:
            renderer = find_renderer("pdf")
        except Exception as exc:  # a broken plug-in must not lose the rest of the bundle
            return [Note("report.pdf not written: the PDF renderer could not be loaded ({0}: {1})", type(exc).__name__, exc)]
        if renderer is None:
            return [Note("report.pdf not written: no PDF renderer installed (entry point 'pdf' in group {0}); report.html "
                         "has the same record", RENDERER_GROUP)]
    try:
        renderer(report, path)
    except Exception as exc:
        if path.exists():
            path.unlink()
        return [Note("report.pdf not written: {0}: {1}", type(exc).__name__, exc)]
    if not path.exists() or path.stat().st_size == 0:
        if path.exists():
            path.unlink()
        return [Note("report.pdf not written: the renderer produced no file")]
    out.files.append(path)
    return []
