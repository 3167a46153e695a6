"""The export bundle's controller files, and the comparison of a calibration with a controller backup.

:func:`bundle_controller_files` writes, for each vendor and each robot controller, the files of
:func:`core.controllers.controller_files` (formats and where to load them: ``docs/controllers.md``):

* the frames of robot R's controller are in R's base: positioner axis frames (joint 0, Z = axis)
  of every positioner that can be placed relative to R, once per positioner even when several
  robots measured it (R's own measurement first, else the first placeable one), and, for the world
  robot, the other robots' bases;
* the positioners as KUKA external kinematics (``$config.dat`` ``MACHINE_DEF`` + ``$machine.dat``)
  and ABB ``SINGLE`` base frames, each with a frame on its flange (KUKA base linked to the
  kinematic, ABB coordinated ``wobjdata``);
* KUKA and ABB values relative to WORLD: composed with R's base in the world (``$ROBROOT``,
  ABB ``base_frame``) from the results' frames; FANUC, Yaskawa and UR values in R's base;
* translations in mm whatever the session's length unit; every header (not UFRAME.CND, which has
  no comments) names the controller's robot and each frame's 1-sigma.

Every frame written is also returned as a :class:`ControllerFrame` (file, key as the parser names
it, value as the file holds it), which is what :func:`compare_with_backup` matches a backup against.
"""
from __future__ import annotations

import datetime as _dt
import os
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from core.analysis.compare import Difference, FrameValue, difference, result_frames
from core.controllers import (
    VENDORS,
    BackupFile,
    ControllerFileError,
    Entry,
    Frame,
    Namer,
    Positioner,
    abb,
    controller_files,
    fanuc,
    kuka,
    read_backup,
    read_text,
    ur,
    yaskawa,
)
from core.controllers.backup import patch, unified_diff
from core.errors import BaseCalError
from core.geometry.transforms import Transform, invert
from core.note import Note

FOLDER = "controllers"
PATCHED = "backup-patched"
FORM_VENDOR = {"kuka": "kuka", "abb_moc": "abb", "abb_rapid": "abb", "fanuc": "fanuc", "fanuc_va": "fanuc",
               "yaskawa": "yaskawa", "ur": "ur"}
READ = {"kuka": kuka.read_entries, "abb_moc": abb.read_moc_entries, "abb_rapid": abb.read_module_entries,
        "fanuc": fanuc.read_entries, "yaskawa": yaskawa.read_entries, "ur": ur.read_entries}


@dataclass(frozen=True)
class ControllerFrame:
    """One frame as a controller file holds it (``transform`` in mm, in the file's own terms)."""

    vendor: str
    robot: str
    path: str  # bundle-relative file ("" = compared only, e.g. KUKA $ROBROOT)
    form: str  # the parser's form (kuka, abb_moc, abb_rapid, fanuc, yaskawa, ur)
    key: str  # as the parser names it: BASE_DATA[1], ROBOT/A, wobj ident, UFRAME[1], UFRAME 1...
    name: str  # BaseCal's name of the frame
    transform: Transform
    sigma_mm: float | None = None
    sigma_deg: float | None = None
    label: str = ""  # the name the file gives it (BASE_NAME, Yaskawa NAME...)

    def value(self) -> FrameValue:
        return FrameValue(self.name, self.robot, self.transform, self.sigma_mm, self.sigma_deg)


@dataclass
class _Plan:
    """What one robot's controller gets (mm, in that robot's base)."""

    robot: str
    base_in_world: Transform | None
    fixed: list[tuple[FrameValue, Transform]] = field(default_factory=list)
    positioners: list[tuple[str, list[FrameValue]]] = field(default_factory=list)
    base: FrameValue | None = None  # this robot's base in the world, with its sigma


def _plans(results: object) -> list[_Plan]:
    s = results.session  # type: ignore[attr-defined]
    mm = s.units.length_to_mm
    frames = {k: _mm(T, mm) for k, T in results.frames.items()}  # type: ignore[attr-defined]
    values = result_frames(results)
    world = results.world  # type: ignore[attr-defined]
    by_key = {v.key: v for v in values}
    fits = [f for _, f in results.positioners]  # type: ignore[attr-defined]
    robots = [r for r in s.robots if r in frames or any(f.measured_by == r for f in fits)]
    out = []
    for R in robots:
        W = frames.get(R)
        plan = _Plan(R, W if W is not None else (np.eye(4) if R == world else None), base=by_key.get((R, world)))
        if R == world:
            for r in s.robots:
                if r != world and r in frames:
                    v = by_key[(r, world)]
                    plan.fixed.append((v, v.transform))
        done: set[str] = set()
        for fit in sorted(fits, key=lambda f: f.measured_by != R):
            if fit.name in done:
                continue
            if fit.measured_by == R:
                to_R = np.eye(4)
            elif R in frames and fit.measured_by in frames:
                to_R = invert(frames[R]) @ frames[fit.measured_by]
            else:
                continue
            done.add(fit.name)
            axes = []
            for a in fit.axes:
                v = by_key[(f"{fit.name} {a.name}", fit.measured_by)]
                v = FrameValue(v.name, R, to_R @ v.transform, v.sigma_mm, v.sigma_deg)
                plan.fixed.append((v, v.transform))
                axes.append(v)
            if list(fit.axis_indices) == list(range(len(fit.axes))) and 1 <= len(axes) <= 3:
                plan.positioners.append((fit.name, axes))
        out.append(plan)
    return out


def _mm(T: Transform, mm: float) -> Transform:
    out = np.array(T, dtype=float)
    out[:3, 3] *= mm
    return out


def _sigma_line(v: FrameValue) -> str:
    if v.sigma_mm is None:
        return f"1-sigma of {v.name}: not known"
    return (f"1-sigma of {v.name}: {v.sigma_mm:.4f} mm at its origin, {v.sigma_deg:.4f} deg "
            f"(the larger of the propagated and the residual-based one)")


def bundle_controller_files(results: object, source: str, unit_note: str = "", when: _dt.datetime | None = None,
                            max_uframes: int = fanuc.MAX_UFRAMES, fail: Sequence[str] = ()) -> tuple[dict[str, str], list[ControllerFrame], list[str]]:
    """``({bundle-relative path: text}, frames written, warnings)`` for every vendor and robot controller.

    Parameters
    ----------
    results : :class:`core.solve.Results`
    source : one line naming the session and BaseCal version, for the headers
    unit_note : e.g. "session lengths are in m: converted", added to the headers
    when : FANUC CREATE/MODIFIED time
    max_uframes : FANUC user frames per group; frames beyond are left out with a warning
    fail : the FAIL lines of a calibration marked FAIL ("FAIL: inconsistent: ...; do not load"), put
        first in every header (made comment-safe like every header line)
    """
    ids = Namer(24, what="robot id")  # one per bundle: file names unique across it
    files: dict[str, str] = {}
    written: list[ControllerFrame] = []
    warnings: list[str] = []
    identity = np.eye(4)
    for plan in _plans(results):
        R = plan.robot
        W = plan.base_in_world
        head = list(fail) + [f"from {source}"] + ([unit_note] if unit_note else [])
        if W is None:
            head.append(f"robot {R}'s place in the world is not calibrated: values relative to its own base")
        sig = [_sigma_line(v) for v, _ in plan.fixed]
        world = str(results.world)  # type: ignore[attr-defined]
        if plan.base is not None and R != world:
            sig.insert(0, _sigma_line(plan.base))
        fixed = [Frame(v.name, T, n + 1) for n, (v, T) in enumerate(plan.fixed)]
        pos = [Positioner(name, tuple(a.transform for a in axes)) for name, axes in plan.positioners]
        flange = [Frame(f"{name} flange", identity, len(fixed) + k + 1, carrier=name) for k, (name, _) in enumerate(plan.positioners)]
        Wm = identity if W is None else W
        for vendor in VENDORS:
            opts: dict = {"header": head + sig}
            frames: list[Frame] = fixed
            if vendor == "kuka":
                frames, opts["robroot"] = fixed + flange, Wm
                opts["header"] = opts["header"] + [f"WORLD = the base of robot {world}; $ROBROOT of {R} used: "
                                                   f"{{{kuka.frame_values(Wm)}}}"]
            elif vendor == "abb":
                frames, opts["base_in_world"] = fixed + flange, Wm
            elif vendor == "fanuc":
                opts.update(when=when, max_uframes=max_uframes)
                if len(fixed) > max_uframes:
                    warnings.append(Note("FANUC {0}: {1} user frames, {2} frame(s) left out: {3}", R, max_uframes,
                                         len(fixed) - max_uframes, ", ".join(f.name for f in fixed[max_uframes:])))
                    frames = fixed[:max_uframes]
            elif vendor == "yaskawa":
                opts = {}
            if not frames and not pos and not (vendor == "abb" and plan.base is not None):
                continue  # nothing for this controller (an ABB MOC.cfg still carries the robot's base frame)
            robot_bases = [Frame(R, identity)] if vendor == "abb" else []
            out = controller_files(vendor, R, frames, pos if vendor in ("kuka", "abb") else (), robot_bases, namer=ids, **opts)
            for name, text in out.items():
                rel = f"{FOLDER}/{vendor}/{name}"
                files[rel] = text
                written += _frames_of(vendor, R, rel, name, text, frames, plan, Wm)
        if plan.base is not None:
            b = plan.base
            written.append(ControllerFrame("kuka", R, "", "kuka", "$ROBROOT", R, b.transform, b.sigma_mm, b.sigma_deg))
    return files, written, warnings


def _frames_of(vendor: str, R: str, rel: str, name: str, text: str, frames: Sequence[Frame], plan: _Plan,
               W: Transform) -> list[ControllerFrame]:
    """The frames of one written file, read back with its parser (keys and labels as a backup has them)."""
    values = {v.name: v for v, _ in plan.fixed}
    for pname, _axes in plan.positioners:
        values[f"{pname} flange"] = FrameValue(f"{pname} flange", R, np.eye(4), None, None)
    if name.endswith(".src"):
        return []
    form = {"kuka": "kuka", "fanuc": "fanuc", "yaskawa": "yaskawa", "ur": "ur"}.get(vendor) or (
        "abb_moc" if name.endswith(".cfg") else "abb_rapid")
    entries = READ[form](text, rel)
    expected: list[tuple[str, Transform, FrameValue | None]] = []  # (name, value in the file's terms, sigma source)
    if form == "kuka" and name.endswith("config.dat"):
        expected += [(f"{p} root", W @ axes[0].transform, axes[0]) for p, axes in plan.positioners]
        expected += [(f.name, f.transform if f.carrier else W @ f.transform, values[f.name]) for f in frames]
    elif form == "kuka":
        for p, axes in plan.positioners:
            expected += [(f"{p} ET TA1KR", np.eye(4), None)]
            expected += [(f"{p} ET {k}", np.linalg.solve(axes[k - 1].transform, axes[k].transform), axes[k]) for k in range(1, len(axes))]
            expected += [(f"{p} ET TFLA3", np.eye(4), None)]
    elif form == "abb_moc":
        expected += [(R, W, plan.base)] + [(a.name, W @ a.transform, a) for _, axes in plan.positioners for a in axes]
    elif form == "abb_rapid":
        expected += [(f.name, f.transform if f.carrier else W @ f.transform, values[f.name]) for f in frames]
    else:
        expected += [(f.name, f.transform, values[f.name]) for f in frames]
    if len(entries) != len(expected):
        raise BaseCalError(Note("{0}: read back {1} frames, wrote {2}", rel, len(entries), len(expected)))
    out = []
    for e, (fname, T, v) in zip(entries, expected):
        if np.max(np.abs(e.transform - T)) > 1e-3:
            raise BaseCalError(Note("{0}:{1}: {2} reads back differently from what was written", rel, e.line, e.key))
        out.append(ControllerFrame(vendor, R, rel, form, e.key, fname, T, v.sigma_mm if v else None,
                                   v.sigma_deg if v else None, e.label))
    return out


# -- a controller backup against the calibration -------------------------------------------------


@dataclass(frozen=True)
class FrameMatch:
    """A frame of the calibration and the backup's entry it was matched with (None: not in the backup)."""

    frame: ControllerFrame
    entry: Entry | None
    how: str  # "number", "name", "map", ""
    difference: Difference | None


@dataclass(frozen=True)
class BackupComparison:
    """One backup file against the calibration: matched frames, and what matched nothing."""

    file: BackupFile
    relative: str  # path inside the backup (used under backup-patched/)
    robot: str
    matches: tuple[FrameMatch, ...]
    unmatched_backup: tuple[Entry, ...]

    @property
    def matched(self) -> tuple[FrameMatch, ...]:
        return tuple(m for m in self.matches if m.entry is not None)


def parse_map(items: Iterable[str]) -> dict[str, str]:
    """``["NEW=OLD", ...]`` (``--map``) as ``{NEW: OLD}``; a malformed item is a one-line error."""
    out = {}
    for item in items:
        new, sep, old = item.partition("=")
        if not sep or not new.strip() or not old.strip():
            raise BaseCalError(Note("--map {0!r}: expected NEW=OLD (a frame name or key of the calibration = a key or name in the backup)", item))
        out[new.strip()] = old.strip()
    return out


def _backup_files(paths: Sequence[str | os.PathLike]) -> list[tuple[BackupFile, str]]:
    out: list[tuple[BackupFile, str]] = []
    for p in paths:
        p = Path(p)
        if p.is_dir():
            files = read_backup(p)
            if not files:
                raise ControllerFileError(Note("no controller file with frames in this folder"), str(p), None,
                                          Note("$config.dat, MOC.cfg, a RAPID module, a TP .LS, UFRAME.CND or a .script"))
            out += [(f, os.path.relpath(f.path, p).replace(os.sep, "/")) for f in files]
        elif not p.exists():
            raise ControllerFileError(Note("no such file or folder"), str(p))
        else:
            out.append((read_text(p), p.name))
    return out


def _family(key: str, form: str) -> str:
    """What kind of entry a key is (``BASE_DATA``, ``$ET``, ``SINGLE``...): a frame of the calibration is
    reported missing only from a file that holds entries of its kind."""
    if form in ("abb_rapid", "ur"):
        return form
    k = key.upper()
    return "$ET" if k.startswith("$ET") else re.split(r"[\[/ ]", k)[0]


def _label_eq(a: str, b: str) -> bool:
    return bool(a.strip()) and a.strip().upper() == b.strip().upper()


def _which_robot(file: BackupFile, rel: str, candidates: list[str], robot: str | None) -> str:
    if robot is not None:
        if robot not in candidates:
            raise BaseCalError(Note("{0}: robot {1!r} has no {2} frames (robots: {3})", file.path, robot, FORM_VENDOR[file.form], ', '.join(candidates)))
        return robot
    if len(candidates) == 1:
        return candidates[0]
    parts = {x.upper() for x in Path(file.path).parts}
    named = [r for r in candidates if r.upper() in parts]
    if len(named) == 1:
        return named[0]
    raise BaseCalError(Note("{0}: whose controller is this backup from? give --robot (robots: {1})", file.path, ', '.join(candidates)))


def compare_with_backup(results: object, paths: Sequence[str | os.PathLike], robot: str | None = None,
                        mapping: Mapping[str, str] | None = None,
                        frames: Sequence[ControllerFrame] | None = None) -> list[BackupComparison]:
    """Each backup file's current frames against the new calibration.

    Frames are matched by the name the file gives them (``BASE_NAME``, Yaskawa ``NAME``, RAPID/UR
    identifier), then by the number/key BaseCal's writer assigns (``BASE_DATA[n]``, ``UFRAME[n]``,
    ``UFRAME n``, ``SINGLE/<unit>``...); ``mapping`` ``{new frame name or key: backup key or name}``
    pairs the others.  Nothing else is guessed: entries that matched nothing are listed.

    Parameters
    ----------
    results : :class:`core.solve.Results`
    paths : backup files and/or folders (walked)
    robot : whose controller the backup is from, when the cell has several robots of that vendor
        and the path does not name one
    frames : the frames written (default: computed as the bundle does)

    Raises
    ------
    ControllerFileError
        A file that cannot be read (``file:line: problem``).
    BaseCalError
        A ``--map`` target not in the file, or a backup whose robot cannot be told.
    """
    mapping = dict(mapping or {})
    if frames is None:
        frames = bundle_controller_files(results, "comparison")[1]
    out = []
    for file, rel in _backup_files(paths):
        vendor = FORM_VENDOR[file.form]
        form = "fanuc" if file.form == "fanuc_va" else file.form
        mine = [f for f in frames if f.vendor == vendor and f.form == form]
        robots = list(dict.fromkeys(f.robot for f in mine))
        if not robots:
            raise BaseCalError(Note("{0}: the calibration has no frame for a {1} {2} file", file.path, vendor, file.form))
        R = _which_robot(file, rel, robots, robot)
        mine = [f for f in mine if f.robot == R]
        used: set[int] = set()
        matches = []
        for f in mine:
            e, how = None, ""
            target = mapping.get(f.name, mapping.get(f.key))
            cands = [(i, x) for i, x in enumerate(file.entries) if i not in used]
            if target is not None:
                e = next((x for i, x in cands if x.key.upper() == target.upper() or _label_eq(x.label, target)), None)
                if e is None:
                    raise BaseCalError(Note("{0}: --map {1}={2}: no frame {2!r} in the file (frames: {3})", file.path, f.name, target, ', '.join(x.key for x in file.entries)))
                how = "map"
            else:
                e = next((x for i, x in cands if _label_eq(x.label, f.name) or (f.label and _label_eq(x.label, f.label))), None)
                how = "name" if e is not None else ""
                if e is None:
                    e = next((x for i, x in cands if x.key.upper() == f.key.upper()), None)
                    how = "number" if e is not None else ""
            if e is not None:
                used.add(file.entries.index(e))
            if e is None and _family(f.key, f.form) not in {_family(x.key, f.form) for x in file.entries}:
                continue  # a frame this kind of file does not hold (e.g. BASE_DATA in $machine.dat)
            d = difference(e.transform, f.value()) if e is not None else None
            matches.append(FrameMatch(f, e, how, d))
        rest = tuple(x for i, x in enumerate(file.entries) if i not in used)
        out.append(BackupComparison(file, rel, R, tuple(matches), rest))
    return out


def patched_backup(comparisons: Sequence[BackupComparison]) -> tuple[dict[str, str], list[str]]:
    """``({backup-patched/<relative path>: text, ... .diff: unified diff}, notes)``: copies of the backup
    files with only the matched (calibrated) entries changed, Latin-1 text as read."""
    files: dict[str, str] = {}
    notes: list[str] = []
    for c in comparisons:
        new = {m.entry.key: m.frame.transform for m in c.matched if m.entry is not None}
        if not new:
            notes.append(Note("{0}: nothing matched, not patched", c.file.path))
            continue
        if c.file.form == "fanuc_va":
            notes.append(Note("{0}: compared only (SYSFRAME.VA is a listing; load the TP program from the bundle)", c.file.path))
            continue
        for m in c.matched:
            if m.how == "number" and m.entry is not None and m.entry.label and not _label_eq(m.entry.label, m.frame.name):
                notes.append(Note("{0}:{1}: {2} {3!r} is patched with {4} (matched by number: check it is that frame, or --map "
                                  "another)", c.file.path, m.entry.line, m.entry.key, m.entry.label, m.frame.name))
        try:
            text = patch(c.file, new)
        except ControllerFileError as exc:
            notes.append(Note("not patched: {0}", exc))
            continue
        rel = f"{PATCHED}/{c.relative}"
        n = 2
        while rel in files:
            rel, n = f"{PATCHED}/{c.relative}-{n}", n + 1
        files[rel] = text
        files[rel + ".diff"] = unified_diff(c.file.text, text, c.relative)
    return files, notes


def format_comparisons(comparisons: Sequence[BackupComparison]) -> str:
    """The printed comparison: per file, per frame current and new value, differences, sigma ratios, verdict."""
    lines = []
    for c in comparisons:
        lines.append(f"{c.file.path} (controller of robot {c.robot}):")
        for m in c.matches:
            f = m.frame
            if m.entry is None or m.difference is None:
                lines.append(f"  {f.name} ({f.key}): not in the backup")
                continue
            d = m.difference
            kt, kr = d.translation_sigmas, d.rotation_sigmas
            cur = " ".join(f"{v:.3f}" for v in m.entry.transform[:3, 3])
            new = " ".join(f"{v:.3f}" for v in f.transform[:3, 3])
            lines.append(f"  {f.name} = {m.entry.key}{(' ' + repr(m.entry.label)) if m.entry.label else ''} (by {m.how}): "
                         f"current [{cur}] new [{new}] mm; "
                         f"{d.translation_mm:.3f} mm{f' ({kt:.1f} sigma)' if kt is not None else ''}, "
                         f"{d.rotation_deg:.4f} deg{f' ({kr:.1f} sigma)' if kr is not None else ''}: {d.verdict}")
        for e in c.unmatched_backup:
            lines.append(f"  {e.key}{(' ' + repr(e.label)) if e.label else ''} (line {e.line}): matches no calibrated frame (--map NEW=OLD)")
    return "\n".join(lines)
