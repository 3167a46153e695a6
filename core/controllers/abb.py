"""ABB IRC5 / OmniCore: ``SYSPAR/MOC.cfg`` base frames and a RAPID module of ``wobjdata``.

MOC.cfg: first line ``MOC:CFG_1.0:<major>:<minor>::``, ``#`` lines between sections, a
section ``ROBOT:`` / ``SINGLE:`` then a blank line, instances ``-name "..." -attr value``
indented 6 spaces, ``\\`` continues an instance on the next line, a blank line between
instances; attributes at their default are left out.  Base frames are in **metres**,
orientation a quaternion ``u0..u3`` (u0 scalar), relative to WORLD.

RAPID: ``MODULE name ... ENDMODULE``; ``TASK PERS wobjdata w:=[robhold,ufprog,"ufmec",
[[x,y,z],[q1,q2,q3,q4]],[[x,y,z],[q1..q4]]];`` in **mm**, q1 scalar.  A fixed user frame is
``[FALSE,TRUE,"",[[uframe]],[[0,0,0],[1,0,0,0]]]``; a frame on a positioner is coordinated:
``[FALSE,FALSE,"STN1",[[0,0,0],[1,0,0,0]],[[oframe]]]`` with the object frame relative to the
unit.  See docs/controllers.md.
"""
from __future__ import annotations

import re
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from core.geometry.poses import convention_from_matrix, matrix_from_convention
from core.geometry.transforms import Transform, make_transform
from core.note import Note

from .common import (
    NUM,
    ControllerFileError,
    Entry,
    Frame,
    Namer,
    Positioner,
    check_transform,
    comment_text,
    fmt,
    found,
    header_lines,
    line_of,
    newline_of,
    unique_names,
)

MM_DIGITS = 6
M_DIGITS = 10
Q_DIGITS = 10
IDENT_LEN = 32  # RAPID identifiers and MOC instance names
_ATTRS = ("base_frame_pos_x", "base_frame_pos_y", "base_frame_pos_z",
          "base_frame_orient_u0", "base_frame_orient_u1", "base_frame_orient_u2", "base_frame_orient_u3")
_DEFAULTS = dict(zip(_ATTRS, (0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0)))
_CFG_FORBIDDEN = '\\"'  # a trailing backslash would continue the line
_INDENT = "      "


def namer() -> Namer:
    """Namer for RAPID identifiers and MOC instance names (ASCII letters, digits, ``_``, 32 characters)."""
    return Namer(IDENT_LEN, what="ABB identifier")


def _base_values(T: Transform) -> dict[str, str]:
    q = convention_from_matrix("abb_quat", T[:3, :3])
    vals = [fmt(v / 1000.0, M_DIGITS) for v in T[:3, 3]] + [fmt(v, Q_DIGITS) for v in q]
    return dict(zip(_ATTRS, vals))


def _instance(name: str, T: Transform) -> list[str]:
    """An instance, default attributes left out, wrapped with ``\\`` continuations."""
    parts = [f'-name "{name}"'] + [f"-{k} {v}" for k, v in _base_values(T).items() if float(v) != _DEFAULTS[k]]
    lines, cur = [], ""
    for p in parts:
        if cur and len(_INDENT + cur + " " + p) > 78:
            lines.append(_INDENT + cur + "\\")
            cur = p
        else:
            cur = f"{cur} {p}" if cur else p
    return lines + [_INDENT + cur]


def write_moc(robot: str, robots: Sequence[Frame] = (), positioners: Sequence[Positioner] = (),
              base_in_world: ArrayLike | None = None, version: tuple[int, int] = (6, 0),
              header: Sequence[str] = (), newline: str = "\r\n") -> str:
    """A MOC.cfg with the ``ROBOT`` base frames of ``robots`` (``Frame.name`` = ROBOT instance, e.g.
    ``ROB_2``) and a ``SINGLE`` base frame per positioner axis (names from ``Positioner.singles``,
    else ``<unit>_<k>``).  Frames are given in the robot base; ``base_in_world`` is that base in
    WORLD (default identity).  Load it with "Load parameters", "replace duplicates".

    Parameters
    ----------
    robot : the robot whose controller loads the file (named in the header)
    robots : ROBOT base frames, mm; ``Frame.name`` is the instance name
    positioners : a SINGLE base frame per axis, mm
    base_in_world : this robot's base in WORLD
    version : the ``MOC:CFG_1.0:<major>:<minor>::`` numbers of the controller's RobotWare
    """
    W = np.eye(4) if base_in_world is None else check_transform(base_in_world, "base_in_world")
    names = namer()
    unique_names(f.name for f in robots)
    unique_names((p.name for p in positioners), Note("positioner"))
    out = [f"MOC:CFG_1.0:{version[0]}:{version[1]}::"]
    rows = [(names.get(f.name), f.name, W @ check_transform(f.transform, f.name)) for f in robots]
    singles = []
    for p in positioners:
        unit = names.get(p.unit or p.name)
        for k, A in enumerate(p.axes):
            s = p.singles[k] if k < len(p.singles) else (unit if len(p.axes) == 1 else f"{unit}_{k + 1}")
            singles.append((names.get(s), f"{p.name} axis {k + 1}", W @ check_transform(A, f"{p.name} axis {k + 1}")))
    legend = [f"{ident} = {real}" for ident, real, _ in rows + singles]
    out += header_lines(robot, [*header, "metres, quaternion u0..u3 (u0 scalar), relative to WORLD", *legend],
                        "# ", 200, _CFG_FORBIDDEN)
    if rows:
        out += ["#", "ROBOT:", ""]
        for k, (ident, _, T) in enumerate(rows):
            out += ([""] if k else []) + _instance(ident, T)
    if singles:
        out += ["#", "SINGLE:", ""]
        for k, (s, _, T) in enumerate(singles):
            out += ([""] if k else []) + _instance(s, T)
    out.append("#")
    return newline.join(out) + newline


def _pose(T: Transform) -> str:
    x, y, z = (fmt(v, MM_DIGITS) for v in T[:3, 3])
    q = ",".join(fmt(v, Q_DIGITS) for v in convention_from_matrix("abb_quat", T[:3, :3]))
    return f"[[{x},{y},{z}],[{q}]]"


_IDENTITY = "[[0,0,0],[1,0,0,0]]"


def write_module(frames: Sequence[Frame], robot: str, module: str = "BaseCalFrames",
                 positioners: Sequence[Positioner] = (), base_in_world: ArrayLike | None = None,
                 header: Sequence[str] = (), newline: str = "\r\n") -> str:
    """A RAPID module with a ``TASK PERS wobjdata`` per frame: a fixed user frame (in WORLD) for a frame
    without carrier, a coordinated work object (``ufmec`` = the positioner's unit) for a carried one.

    Parameters
    ----------
    frames : fixed ones in the robot base, carried ones in their positioner's unit frame, mm
    robot : the robot whose controller loads the module (named in its comments)
    module : module name (made a RAPID identifier)
    positioners : the positioners named as carriers (their ``unit`` is the ufmec)
    base_in_world : the robot base in WORLD (user frames are in WORLD)
    """
    W = np.eye(4) if base_in_world is None else check_transform(base_in_world, "base_in_world")
    names = namer()
    unique_names(f.name for f in frames)
    unique_names((p.name for p in positioners), Note("positioner"))
    units = {p.name: p.unit or p.name for p in positioners}
    out = [f"MODULE {names.get(module)}"]
    out += header_lines(robot, [*header, "mm, quaternion q1..q4 (q1 scalar)"], "    ! ", 200, "")
    for f in frames:
        T = check_transform(f.transform, f.name)
        ident = names.get(f.name)
        out.append(f"    ! {comment_text(f.name, 200)}")
        if f.carrier:
            if f.carrier not in units:
                raise ValueError(f"frame {f.name!r}: no positioner {f.carrier!r}")
            data = f'[FALSE,FALSE,"{names.get(units[f.carrier])}",{_IDENTITY},{_pose(T)}]'
        else:
            data = f'[FALSE,TRUE,"",{_pose(W @ T)},{_IDENTITY}]'
        out.append(f"    TASK PERS wobjdata {ident}:={data};")
    out.append("ENDMODULE")
    return newline.join(out) + newline


# -- reading -------------------------------------------------------------------------------------

_POSE = rf"\[\s*\[\s*({NUM})\s*,\s*({NUM})\s*,\s*({NUM})\s*\]\s*,\s*\[\s*({NUM})\s*,\s*({NUM})\s*,\s*({NUM})\s*,\s*({NUM})\s*\]\s*\]"
_WOBJ_HEAD = re.compile(r"\b(?:PERS|CONST|VAR)\s+wobjdata\s+([A-Za-z]\w*)\s*:=", re.IGNORECASE)
_WOBJ = re.compile(rf"\s*\[\s*(TRUE|FALSE)\s*,\s*(TRUE|FALSE)\s*,\s*\"([^\"]*)\"\s*,\s*(?P<u>{_POSE})\s*,\s*(?P<o>{_POSE})\s*\]\s*;",
                   re.IGNORECASE)


def _blank_comments(text: str, mark: str) -> str:
    """``text`` with comments (from ``mark`` outside strings to line end) replaced by spaces: offsets kept."""
    out, quoted, comment = [], False, False
    for c in text:
        if c in "\r\n":
            quoted = comment = False
        elif comment:
            c = " "
        elif c == '"':
            quoted = not quoted
        elif c == mark and not quoted:
            comment, c = True, " "
        out.append(c)
    return "".join(out)


def _pose_T(groups: Sequence[str], scale: float = 1.0) -> Transform:
    v = [float(g) for g in groups]
    return make_transform(matrix_from_convention("abb_quat", v[3:]), np.array(v[:3]) * scale)


def read_module_entries(text: str, file: str = "<text>") -> list[Entry]:
    """Every ``wobjdata`` of a RAPID module: the user frame of a fixed one (``ufmec`` empty), the object
    frame of a coordinated one (label = its ``ufmec``).  Key = the data's name."""
    code = _blank_comments(text, "!")
    out = []
    for head in _WOBJ_HEAD.finditer(code):
        m = _WOBJ.match(code, head.end())
        if not m:
            raise ControllerFileError(Note("wobjdata {0} cannot be read", head.group(1)), file, line_of(text, head.start()),
                                      '[bool,bool,"unit",[[x,y,z],[q1,q2,q3,q4]],[[x,y,z],[q1,q2,q3,q4]]];')
        part = "o" if m.group(3) else "u"
        groups = re.match(_POSE, m.group(part)).groups()
        out.append(Entry(head.group(1), _pose_T(groups), line_of(text, head.start()), m.start(part), m.end(part),
                         m.group(3), file))
    return found(out, file, "PERS wobjdata name:=[...];")


def _instances(text: str, file: str) -> list[tuple[str, str, int, int, str, int]]:
    """(section, name, start, end, joined attribute text, line) of every instance of a cfg file."""
    lines = text.splitlines(keepends=True)
    if not lines or not re.match(r"^[A-Z]+:CFG_\d+\.\d+:", lines[0]):
        raise ControllerFileError(Note("not a cfg file"), file, 1, Note("a first line like MOC:CFG_1.0:6:0::"))
    section, pos, cur = "", len(lines[0]), None
    found = []

    def close() -> None:
        if cur:
            found.append(cur)

    for lineno, raw in enumerate(lines[1:], start=2):
        start, pos = pos, pos + len(raw)
        line = raw.rstrip("\r\n")
        if cur and cur[-1]:  # previous line ended with a backslash: this one continues the instance
            joined = cur[4] + " " + line.strip().rstrip("\\")
            cur = (cur[0], cur[1], cur[2], start + len(line), joined, cur[5], line.rstrip().endswith("\\"))
            continue
        close()
        cur = None
        stripped = line.strip()
        if not stripped or stripped.startswith("#"):
            continue
        if re.fullmatch(r"[A-Z_0-9]+:", stripped):
            section = stripped[:-1]
            continue
        m = re.match(r'\s*-name\s+"([^"]*)"', line)
        if not m:
            raise ControllerFileError(Note("cannot read {0!r}", stripped[:40]), file, lineno, Note('-name "..." or a SECTION: line'))
        cont = line.rstrip().endswith("\\")
        cur = (section, m.group(1), start + len(line) - len(line.lstrip()), start + len(line),
               line.strip().rstrip("\\"), lineno, cont)
    close()
    return [(s, n, a, b, j, ln) for s, n, a, b, j, ln, _ in found]


def read_moc_entries(text: str, file: str = "<text>") -> list[Entry]:
    """Base frames of the ``ROBOT`` and ``SINGLE`` instances of a MOC.cfg (absent attributes at their
    default); key ``ROBOT/ROB_1``, ``SINGLE/STN1``; translation back in mm."""
    out = []
    for section, name, a, b, joined, lineno in _instances(text, file):
        if section not in ("ROBOT", "SINGLE"):
            continue
        vals = dict(_DEFAULTS)
        for k, v in re.findall(r"-(base_frame_\w+)\s+(\S+)", joined):
            if k in vals:
                if not re.fullmatch(NUM, v):
                    raise ControllerFileError(Note("-{0} of {1!r} is {2!r}", k, name, v), file, lineno, Note("a number"))
                vals[k] = float(v)
        q = [vals[k] for k in _ATTRS[3:]]
        if np.linalg.norm(q) < 1e-9:
            raise ControllerFileError(Note("base frame of {0!r} has a zero quaternion", name), file, lineno, Note("u0..u3 not all 0"))
        T = _pose_T([vals[k] for k in _ATTRS], 1000.0)
        out.append(Entry(f"{section}/{name}", T, lineno, a, b, name, file))
    return found(out, file, Note("ROBOT: or SINGLE: instances"))


def patch_moc_instance(old: str, T: ArrayLike, newline: str) -> str:
    """``old`` instance text with its base frame set to ``T`` (mm): present attributes get the new value
    in place, missing ones that are not at their default are appended on a continuation line."""
    new = _base_values(check_transform(T))
    text, missing = old, []
    for k, v in new.items():
        pat = re.compile(rf"(-{k}\s+)({NUM})")
        if pat.search(text):
            text = pat.sub(lambda m, v=v: m.group(1) + v, text, count=1)
        elif float(v) != _DEFAULTS[k]:
            missing.append(f"-{k} {v}")
    if missing:
        text = text.rstrip() + "\\" + newline + _INDENT + " ".join(missing)
    return text


def patch_wobj_value(T: ArrayLike) -> str:
    """A ``[[x,y,z],[q1,q2,q3,q4]]`` pose (mm)."""
    return _pose(check_transform(T))


__all__ = ["newline_of", "read_moc_entries", "read_module_entries", "write_moc", "write_module"]
