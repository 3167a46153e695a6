"""Controller backups in, patched backups out.

Files are read as bytes and decoded as Latin-1 (one character per byte), so a patched copy
differs from the original only in the replaced numbers: line endings, headers, comments,
order and any non-ASCII bytes stay as they were.
"""
from __future__ import annotations

import difflib
import os
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike

from core.geometry.transforms import Transform
from core.note import Note

from . import abb, fanuc, kuka, ur, yaskawa
from .common import (
    ControllerFileError,
    Entry,
    NoFramesError,
    newline_of,
    rotation_difference_deg,
)

#: vendor form -> reader(text, file) -> entries
READERS: dict[str, Callable[[str, str], list[Entry]]] = {
    "kuka": kuka.read_entries, "abb_moc": abb.read_moc_entries, "abb_rapid": abb.read_module_entries,
    "fanuc": fanuc.read_entries, "fanuc_va": fanuc.read_sysframe_entries, "yaskawa": yaskawa.read_entries, "ur": ur.read_entries,
}
#: how a frame number is named in each form (``3`` -> ``BASE_DATA[3]``)
NUMBER_KEYS = {"kuka": "BASE_DATA[{}]", "fanuc": "UFRAME[{}]", "fanuc_va": "UFRAME[{}]", "yaskawa": "UFRAME {}"}


def detect(name: str, text: str) -> str | None:
    """The form of a file from its name and content (``None`` = not a file BaseCal reads)."""
    low = os.path.basename(name).lower()
    head = text.lstrip()[:4000]
    if low.endswith(".cfg") and head.startswith("MOC:CFG_"):
        return "abb_moc"
    if low.endswith((".mod", ".modx", ".sys", ".prg")) and "MODULE" in head.upper():
        return "abb_rapid"
    if low.endswith(".va") and "$MNUFRAME" in text:
        return "fanuc_va"
    if low.endswith(".ls") and head.startswith("/PROG"):
        return "fanuc"
    if low.endswith(".cnd") and "//UFRAME" in head:
        return "yaskawa"
    if low.endswith((".script", ".urscript")):
        return "ur"
    if low.endswith((".dat", ".src")) and any(k in head.upper() for k in ("DEFDAT", "BASE_DATA", "$ET", "$ROBROOT")):
        return "kuka"
    return None


@dataclass
class BackupFile:
    """One controller file: ``text`` is its bytes decoded as Latin-1; ``entries`` its frames."""

    path: str
    form: str
    text: str
    entries: list[Entry]

    def frames(self) -> dict[str, Transform]:
        """``{key: T}`` (mm)."""
        return {e.key: e.transform for e in self.entries}


def read_text(path: str | os.PathLike, text: str | None = None, form: str | None = None) -> BackupFile:
    """Read one controller file (or ``text`` under that name); the form is detected when not given."""
    path = str(path)
    if text is None:
        text = Path(path).read_bytes().decode("latin-1")
    form = form or detect(path, text)
    if form is None:
        raise ControllerFileError(Note("not a controller file BaseCal reads"), path, None,
                                  Note("$config.dat/$machine.dat, MOC.cfg, a RAPID module, a TP .LS, UFRAME.CND or a .script"))
    if form not in READERS:
        raise ValueError(f"unknown form {form!r} (use one of {', '.join(READERS)})")
    return BackupFile(path, form, text, READERS[form](text, path))


def read_backup(paths: str | os.PathLike | Iterable[str | os.PathLike]) -> list[BackupFile]:
    """Every controller file in a backup folder (walked) or a list of files.  In a folder, files of
    other kinds and files with no frame (motion programs...) are passed over; a named file that is
    not a controller file, or has no frame, is an error."""
    if isinstance(paths, (str, os.PathLike)) and Path(paths).is_dir():
        out = []
        for root, _dirs, files in sorted(os.walk(paths)):
            for name in sorted(files):
                full = os.path.join(root, name)
                text = Path(full).read_bytes().decode("latin-1")
                if detect(full, text):
                    try:
                        out.append(read_text(full, text))
                    except NoFramesError:
                        continue
        return out
    if isinstance(paths, (str, os.PathLike)):
        paths = [paths]
    return [read_text(p) for p in paths]


def _find(file: BackupFile, key: str | int) -> Entry | None:
    if isinstance(key, int):
        if file.form not in NUMBER_KEYS:
            raise ValueError(f"{file.path}: frames of a {file.form} file are named, not numbered")
        key = NUMBER_KEYS[file.form].format(key)
    for e in file.entries:
        if e.key.upper() == key.upper():
            return e
    for e in file.entries:
        if e.label and e.label.strip().upper() == key.upper():
            return e
    return None


@dataclass(frozen=True)
class Comparison:
    """A frame of the backup against its new value: ``None`` differences when it is not in the backup."""

    key: str
    translation_mm: float | None
    rotation_deg: float | None
    sigmas: float | None
    verdict: str


def _verdict(dt: float, dr: float, sigma_mm: float | None, sigma_deg: float | None) -> tuple[float | None, str]:
    ratios = ([dt / sigma_mm] if sigma_mm else []) + ([dr / sigma_deg] if sigma_deg else [])
    rot = f", {dr:.2f} deg" if dr >= 0.005 else ""
    if ratios:
        k = max(ratios)
        return k, "unchanged within 2 sigma" if k <= 2.0 else f"moved {dt:.1f} mm{rot}, {k:.0f} sigma"
    if dt < 1e-6 and dr < 1e-6:
        return None, "unchanged"
    return None, f"moved {dt:.1f} mm{rot}"


def compare(file: BackupFile, new: Mapping[str | int, ArrayLike], sigma_mm: float | None = None,
            sigma_deg: float | None = None) -> list[Comparison]:
    """Each new frame against the backup's: translation difference (mm), rotation difference (deg),
    their ratio to the 1-sigma values when given, and a verdict such as ``moved 2.3 mm, 7 sigma``.
    New frames are in the file's own terms (KUKA ``BASE_DATA`` in WORLD, ...)."""
    for s in (sigma_mm, sigma_deg):
        if s is not None and not s > 0:
            raise ValueError("sigma must be > 0")
    out = []
    for key, T in new.items():
        e = _find(file, key)
        if e is None:
            out.append(Comparison(str(key), None, None, None, "not in the backup"))
            continue
        T = np.asarray(T, dtype=np.float64)
        dt = float(np.linalg.norm(T[:3, 3] - e.transform[:3, 3]))
        dr = rotation_difference_deg(e.transform, T)
        k, verdict = _verdict(dt, dr, sigma_mm, sigma_deg)
        out.append(Comparison(e.key, dt, dr, k, verdict))
    return out


def _replacements(file: BackupFile, e: Entry, T: ArrayLike) -> list[tuple[int, int, str]]:
    old = file.text[e.start:e.end]
    if file.form == "kuka":
        return [(e.start, e.end, kuka.patch_value(e, old, T))]
    if file.form == "abb_moc":
        return [(e.start, e.end, abb.patch_moc_instance(old, T, newline_of(file.text)))]
    if file.form == "abb_rapid":
        return [(e.start, e.end, abb.patch_wobj_value(T))]
    if file.form == "fanuc_va":
        raise ControllerFileError(Note("SYSFRAME.VA is a listing the controller does not load (it loads SYSFRAME.SV)"),
                                  file.path, e.line, Note("a TP program from fanuc.write_program to set the frames"))
    if file.form == "fanuc":
        if not e.parts:
            raise ControllerFileError(Note("{0} is not set element by element; cannot patch it in place", e.key), file.path,
                                      e.line, Note("PR[m,1..6]=value lines"))
        return [(a, b, v) for (a, b), v in zip(e.parts, fanuc.patch_parts(T))]
    if file.form == "yaskawa":
        return [(e.start, e.end, yaskawa.buser(T))]
    return [(e.start, e.end, ur.pose(T))]


def patch(file: BackupFile, new: Mapping[str | int, ArrayLike]) -> str:
    """The file's text with only the entries in ``new`` changed (every other character identical).

    Parameters
    ----------
    file : a file from :func:`read_text` / :func:`read_backup`
    new : ``{key, label or number: 4x4 in mm}`` in the file's own terms

    Raises
    ------
    ControllerFileError
        A key that is not in the file, a FANUC register that is not set element by element, or a
        ``SYSFRAME.VA`` (a listing, not loadable).
    """
    edits: list[tuple[int, int, str]] = []
    for key, T in new.items():
        e = _find(file, key)
        if e is None:
            raise ControllerFileError(Note("no frame {0!r} to patch", key), file.path, None,
                                      ", ".join(x.key for x in file.entries) or Note("a frame in the file"))
        edits += _replacements(file, e, T)
    text = file.text
    for a, b, v in sorted(edits, reverse=True):
        text = text[:a] + v + text[b:]
    return text


def write_patched(file: BackupFile, new: Mapping[str | int, ArrayLike], path: str | os.PathLike) -> str:
    """:func:`patch` written to ``path`` (Latin-1, bytes as read); returns the patched text."""
    text = patch(file, new)
    Path(path).write_bytes(text.encode("latin-1"))
    return text


def unified_diff(original: str, patched: str, name: str = "file") -> str:
    """A unified diff of two texts (line endings kept as they are)."""
    return "".join(difflib.unified_diff(original.splitlines(keepends=True), patched.splitlines(keepends=True),
                                        f"a/{name}", f"b/{name}"))
