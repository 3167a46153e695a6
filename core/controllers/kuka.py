"""KUKA KR C4 / KSS 8: ``$config.dat`` bases and ``$machine.dat`` external kinematics.

Frames are ``{X ..,Y ..,Z ..,A ..,B ..,C ..}`` in mm and deg, rotation Rz(A) Ry(B) Rx(C)
(``kuka_abc``).  ``BASE_DATA`` and ``MACHINE_DEF[m].ROOT`` are relative to WORLD; the robot
sits at ``$ROBROOT`` in WORLD, so frames given in the robot base are composed with it.
A positioner is an external kinematic system ETk (``MECH_TYPE #EASYS`` for ET1 ...
``#EFSYS`` for ET6): its root is its first axis frame (``MACHINE_DEF[m].ROOT``, WORLD), the
chain ``$ETk_TA1KR`` (identity), ``$ETk_TA2A1``, ``$ETk_TA3A2`` and the flange ``$ETk_TFLA3``
(identity: the flange is the last axis frame).  A base carried by it is relative to that
flange and is linked to the kinematic by ``MACHINE_FRAME_DAT[n]={MACH_DEF_INDEX m,PARENT[] "name"}``
(``BASE_TYPE[n]=#BASE``; ``IPO_M_T`` has only ``#NONE``, ``#TCP``, ``#BASE``).  See docs/controllers.md.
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
    ControllerNameError,
    Entry,
    Frame,
    Namer,
    Positioner,
    check_transform,
    comment_text,
    fmt,
    found,
    header_lines,
    number_frames,
    unique_names,
)

DIGITS = 7  # mm and deg; the controller keeps REAL (float32, about 7 significant digits)
MAX_BASES = 32  # DECL FRAME BASE_DATA[32]
MAX_MACHINES = 16  # DECL MACHINE_DEF_T MACHINE_DEF[16]
# CHAR lengths in real files; a MACHINE_DEF NAME must also fit MACHINE_FRAME_DAT's PARENT[24] to be linked
NAME_LEN = {"BASE_NAME": 24, "ET_NAME": 20, "MACHINE": 24}
MECH_TYPES = ("#EASYS", "#EBSYS", "#ECSYS", "#EDSYS", "#EESYS", "#EFSYS")  # ET1..ET6
_STRING_CHARS = r" !#-:<-z|~"  # printable ASCII without " ; { }
_FORBIDDEN = '"'  # inside a ; comment only a line end ends it; quotes kept out for other readers


def frame_values(T: ArrayLike, lower: bool = False) -> str:
    """``X ..,Y ..,Z ..,A ..,B ..,C ..`` of a transform (mm, deg)."""
    T = check_transform(T)
    vals = list(T[:3, 3]) + convention_from_matrix("kuka_abc", T[:3, :3])
    letters = "xyzabc" if lower else "XYZABC"
    return ",".join(f"{k} {fmt(v, DIGITS)}" for k, v in zip(letters, vals))


def string_namer(kind: str) -> Namer:
    """Namer for the quoted names of ``kind`` (``BASE_NAME``, ``ET_NAME``, ``MACHINE``)."""
    return Namer(NAME_LEN[kind], allowed=_STRING_CHARS, first="", what=f"KUKA {kind}")


def _root(robroot: ArrayLike | None) -> Transform:
    return np.eye(4) if robroot is None else check_transform(robroot, "$ROBROOT")


def write_config_dat(frames: Sequence[Frame], robot: str, positioners: Sequence[Positioner] = (),
                     robroot: ArrayLike | None = None, first_machine: int = 2, header: Sequence[str] = (),
                     newline: str = "\r\n") -> str:
    """Lines for ``$config.dat``: ``BASE_DATA``/``BASE_NAME``/``BASE_TYPE``/``MACHINE_FRAME_DAT`` per
    frame and ``MACHINE_DEF`` per positioner (ET1, ET2... in order).

    Parameters
    ----------
    frames : bases; fixed ones in the robot base, carried ones in their positioner's flange
    robot : the robot whose controller loads the file (named in the header)
    positioners : external kinematics, axis frames in the robot base
    robroot : ``$ROBROOT`` of this robot (its base in WORLD), default identity
    first_machine : ``MACHINE_DEF`` index of the first positioner (1 is the robot itself)
    """
    root = _root(robroot)
    unique_names((p.name for p in positioners), Note("positioner"))
    carriers = {p.name: k for k, p in enumerate(positioners)}
    if not 2 <= first_machine <= MAX_MACHINES - len(positioners) + 1:
        raise ControllerNameError(Note("MACHINE_DEF[{0}] is out of range", first_machine), expected=Note("{0}..{1}", 2, MAX_MACHINES))
    mnames = string_namer("MACHINE")
    bnames = string_namer("BASE_NAME")
    out = header_lines(robot, [*header, "paste into KRC:\\R1\\System\\$config.dat (values relative to WORLD)"],
                       "; ", 200, _FORBIDDEN)
    for k, pos in enumerate(positioners):
        if not 1 <= len(pos.axes) <= 3:
            raise ValueError(f"positioner {pos.name!r}: a KUKA external kinematic has 1 to 3 axes")
        if k >= len(MECH_TYPES):
            raise ControllerNameError(Note("more than 6 external kinematics"), expected="ET1..ET6")
        a1 = root @ check_transform(pos.axes[0], f"{pos.name} axis 1")
        out.append(f"; positioner {comment_text(pos.name, 200)}")
        out.append(f'MACHINE_DEF[{first_machine + k}]={{NAME[] "{mnames.get(pos.name)}",COOP_KRC_INDEX 1,'
                   f'PARENT[] "WORLD",ROOT {{{frame_values(a1)}}},MECH_TYPE {MECH_TYPES[k]},GEOMETRY[] " "}}')
    for f, n in zip(frames, number_frames(frames, 1, MAX_BASES, "BASE_DATA")):
        T = check_transform(f.transform, f.name)
        if f.carrier:
            if f.carrier not in carriers:
                raise ValueError(f"frame {f.name!r}: no positioner {f.carrier!r}")
            k = carriers[f.carrier]
            link = f'MACH_DEF_INDEX {first_machine + k},PARENT[] "{mnames.get(f.carrier)}"'
        else:
            T = root @ T
            link = 'MACH_DEF_INDEX 0,PARENT[] "WORLD"'
        out += [f"; base {comment_text(f.name, 200)}", f"BASE_DATA[{n}]={{{frame_values(T)}}}",
                f'BASE_NAME[{n},]="{bnames.get(f.name)}"', f"BASE_TYPE[{n}]=#BASE", f'MACHINE_FRAME_DAT[{n}]={{{link},GEOMETRY[] " "}}']
    return newline.join(out) + newline


def write_machine_dat(positioners: Sequence[Positioner], robot: str, robroot: ArrayLike | None = None,
                      header: Sequence[str] = (), newline: str = "\r\n") -> str:
    """Lines for ``$machine.dat``: ``$EX_KIN``, and per positioner ETk ``$ETk_AX``, ``$ETk_NAME[]`` and the
    ``FRAME $ETk_TA1KR/TA2A1/TA3A2/TFLA3`` chain.  External axes E1, E2... are given out in order.

    Parameters
    ----------
    positioners : ET1, ET2... in order; 1 to 3 axes each, 6 external axes in all
    robot : the robot whose controller loads the file (named in the header)
    robroot : unused by the chain (relative frames); accepted so callers pass the same options
    header : more comment lines

    Raises
    ------
    ControllerNameError
        More than 6 kinematics or external axes, or a positioner name given twice.
    """
    enames = string_namer("ET_NAME")
    unique_names((p.name for p in positioners), Note("positioner"))
    out = header_lines(robot, [*header, "paste into KRC:\\R1\\Mada\\$machine.dat; ROOT is MACHINE_DEF in $config.dat"],
                       "; ", 200, _FORBIDDEN)
    kinds = ",".join(f"ET{k + 1} {MECH_TYPES[k] if k < len(positioners) else '#NONE'}" for k in range(6))
    if len(positioners) > 6:
        raise ControllerNameError(Note("more than 6 external kinematics"), expected="ET1..ET6")
    out.append(f"DECL EX_KIN $EX_KIN={{{kinds}}}")
    e = 1
    for k, pos in enumerate(positioners):
        et = f"$ET{k + 1}"
        axes = [check_transform(a, f"{pos.name} axis {i + 1}") for i, a in enumerate(pos.axes)]
        if not 1 <= len(axes) <= 3:
            raise ValueError(f"positioner {pos.name!r}: a KUKA external kinematic has 1 to 3 axes")
        if e + len(axes) - 1 > 6:
            raise ControllerNameError(Note("more than 6 external axes"), expected="E1..E6")
        tr = ",".join(f"TR_A{i + 1} {'#E' + str(e + i) if i < len(axes) else '#NONE'}" for i in range(3))
        e += len(axes)
        out += [f"; positioner {comment_text(pos.name, 200)}", f"DECL ET_AX {et}_AX={{{tr}}}", f'{et}_NAME[]="{enames.get(pos.name)}"',
                f"FRAME {et}_TA1KR={{{frame_values(np.eye(4))}}}"]
        for i, key in ((1, "TA2A1"), (2, "TA3A2")):
            if i < len(axes):
                out.append(f"FRAME {et}_{key}={{{frame_values(np.linalg.solve(axes[i - 1], axes[i]))}}}")
        out.append(f"FRAME {et}_TFLA3={{{frame_values(np.eye(4))}}}")
    return newline.join(out) + newline


def write_src(frames: Sequence[Frame], robot: str, program: str = "basecal_bases", robroot: ArrayLike | None = None,
              header: Sequence[str] = (), newline: str = "\r\n") -> str:
    """A KRL program that sets ``BASE_DATA[n]`` and ``BASE_NAME[n,]`` of fixed bases when run once
    (``$config.dat`` keeps them); a carried base needs ``MACHINE_FRAME_DAT`` and is refused here."""
    root = _root(robroot)
    ident = Namer(24, what="KRL program name").get(program)
    bnames = string_namer("BASE_NAME")
    out = ["&ACCESS RVP", "&REL 1", f"DEF {ident}( )"]
    out += header_lines(robot, [*header, "run once: sets BASE_DATA/BASE_NAME in $config.dat (WORLD-relative)"],
                        "; ", 200, _FORBIDDEN)
    for f, n in zip(frames, number_frames(frames, 1, MAX_BASES, "BASE_DATA")):
        if f.carrier:
            raise ValueError(f"frame {f.name!r} is carried by {f.carrier!r}: use write_config_dat")
        T = root @ check_transform(f.transform, f.name)
        out += [f"; base {comment_text(f.name, 200)}", f"BASE_DATA[{n}]={{{frame_values(T)}}}",
                f'BASE_NAME[{n},]="{bnames.get(f.name)}"']
    out.append("END")
    return newline.join(out) + newline


# -- reading -------------------------------------------------------------------------------------

_ASSIGN = re.compile(r"^[ \t]*(?:DECL[ \t]+)?(?:GLOBAL[ \t]+)?(?:(?P<type>[A-Za-z_]\w*)[ \t]+)?"
                     r"(?P<var>\$?[A-Za-z_]\w*)[ \t]*(?P<index>\[[^\]]*\])?[ \t]*=[ \t]*(?P<value>.*?)[ \t]*$")
_FRAME = re.compile(rf"^\s*X\s+(?P<x>{NUM})\s*,\s*Y\s+(?P<y>{NUM})\s*,\s*Z\s+(?P<z>{NUM})\s*,"
                    rf"\s*A\s+(?P<a>{NUM})\s*,\s*B\s+(?P<b>{NUM})\s*,\s*C\s+(?P<c>{NUM})\s*$", re.IGNORECASE)
_FRAME_VARS = re.compile(r"^(BASE_DATA|TOOL_DATA|\$ROBROOT|\$ERSYSROOT|\$ET[1-6]_T(?:A1KR|A2A1|A3A2|FLA3|PINFL))$", re.IGNORECASE)
_EXPECT = "{X n,Y n,Z n,A n,B n,C n}"


def _code_end(line: str) -> int:
    """Index where the ``;`` comment of a KRL line starts (outside strings), or ``len(line)``."""
    quoted = False
    for i, c in enumerate(line):
        if c == '"':
            quoted = not quoted
        elif c == ";" and not quoted:
            return i
    return len(line)


def _braced(value: str, what: str, file: str, lineno: int) -> tuple[int, int]:
    """Offsets of the inside of ``value``'s outer ``{...}``."""
    if not (value.startswith("{") and value.endswith("}")):
        raise ControllerFileError(Note("{0} is not a braced aggregate", what), file, lineno, _EXPECT)
    return 1, len(value) - 1


def _transform(body: str, what: str, file: str, lineno: int) -> Transform:
    m = _FRAME.match(body)
    if not m:
        raise ControllerFileError(Note("{0}: cannot read {1!r} as a frame", what, body.strip()[:60]), file, lineno, _EXPECT)
    x, y, z, a, b, c = (float(m.group(k)) for k in "xyzabc")
    return make_transform(matrix_from_convention("kuka_abc", [a, b, c]), [x, y, z])


def read_entries(text: str, file: str = "<text>") -> list[Entry]:
    """Every frame of a ``$config.dat`` / ``$machine.dat`` (or a fragment): ``BASE_DATA[n]``,
    ``TOOL_DATA[n]``, ``MACHINE_DEF[n].ROOT``, ``$ROBROOT``, ``$ERSYSROOT``, ``$ETk_TA1KR``... and any
    ``FRAME x=`` declaration.  ``LOAD_DATA`` (mass, ``CM {..}``, ``J {..}``) is not a frame and is skipped.
    Labels come from ``BASE_NAME[n,]``, ``TOOL_NAME[n,]``, ``MACHINE_DEF NAME[]`` and ``$ETk_NAME[]``."""
    entries: list[Entry] = []
    labels: dict[str, str] = {}
    offset = 0
    for lineno, raw in enumerate(text.splitlines(keepends=True), start=1):
        line_start, offset = offset, offset + len(raw)
        line = raw.rstrip("\r\n")
        code = line[: _code_end(line)]
        m = _ASSIGN.match(code)
        if not m or not m.group("var"):
            continue
        var = m.group("var").upper()
        index = re.sub(r"\s+", "", m.group("index") or "")
        typ = (m.group("type") or "").upper()
        value = m.group("value")
        vstart = line_start + m.start("value")
        name = re.fullmatch(r'"([^"]*)"', value)
        if var in ("BASE_NAME", "TOOL_NAME") and name:
            labels[f"{var[:4]}_DATA{index.replace(',]', ']')}"] = name.group(1).strip()
            continue
        if re.fullmatch(r"\$ET[1-6]_NAME", var) and name:
            labels[var[:4]] = name.group(1).strip()
            continue
        key = var + index
        if var == "MACHINE_DEF":
            root = re.search(r"\bROOT\s*\{([^}]*)\}", value, re.IGNORECASE)
            if not root:
                raise ControllerFileError(Note("{0} has no ROOT frame", key), file, lineno, "MACHINE_DEF[n]={NAME[] ..,ROOT {X ..}}")
            T = _transform(root.group(1), f"{key}.ROOT", file, lineno)
            label = re.search(r'NAME\[\]\s*"([^"]*)"', value, re.IGNORECASE)
            entries.append(Entry(f"{key}.ROOT", T, lineno, vstart + root.start(1), vstart + root.end(1),
                                 label.group(1).strip() if label else "", file))
            continue
        if var == "LOAD_DATA" or not (_FRAME_VARS.match(var) or typ == "FRAME"):
            continue
        if typ not in ("", "FRAME"):
            continue  # e.g. DECL LOAD x=..., not a frame
        a, b = _braced(value, key, file, lineno)
        T = _transform(value[a:b], key, file, lineno)
        entries.append(Entry(key, T, lineno, vstart + a, vstart + b, "", file))
    out = []
    for e in entries:
        label = labels.get(e.key) or labels.get(e.key[:4] if e.key.startswith("$ET") else "", "") or e.label
        out.append(Entry(e.key, e.transform, e.line, e.start, e.end, label, e.file))
    return found(out, file, Note("{0}, MACHINE_DEF, $ROBROOT or FRAME $ETk_.. lines", "BASE_DATA[n]={X ..}"))


def parse(text: str, file: str = "<text>") -> dict[str, Transform]:
    """``{key: T}`` of :func:`read_entries` (translations in mm)."""
    return {e.key: e.transform for e in read_entries(text, file)}


def chain(frames: dict[str, Transform], machine_index: int, et: int, robroot: ArrayLike | None = None,
          axes: int = 3) -> list[Transform]:
    """The first ``axes`` axis frames of ETk in the robot base, from parsed ``MACHINE_DEF``/``$ETk`` frames."""
    try:
        T = frames[f"MACHINE_DEF[{machine_index}].ROOT"] @ frames[f"$ET{et}_TA1KR"]
    except KeyError as exc:
        raise ControllerFileError(Note("missing {0}", exc.args[0]), expected=Note("MACHINE_DEF ROOT and $ETk_TA1KR")) from None
    out = [T]
    for key in ("TA2A1", "TA3A2")[: axes - 1]:
        rel = frames.get(f"$ET{et}_{key}")
        if rel is None:
            break
        T = T @ rel
        out.append(T)
    inv = np.linalg.inv(_root(robroot))
    return [inv @ A for A in out]


def patch_value(entry: Entry, old: str, T: ArrayLike) -> str:
    """The new text for ``entry``'s span (``old``): same letter case as the file."""
    return frame_values(T, lower=old.lstrip()[:1].islower())
