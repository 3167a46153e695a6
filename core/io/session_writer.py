"""Writing session files: the session as plain data (:func:`session_to_dict`), as YAML text
(:func:`dumps_session`) and atomically to disk (:func:`save_session`); :func:`dumps_yaml` for
other plain documents (the results).  Reading is :mod:`core.io.session_file`.

Lists of numbers are written on one line (a touch per line), keys in the model's order,
floats in a form every YAML reader reads as floats.
"""
from __future__ import annotations

import copy
import os
from pathlib import Path
from typing import Any

import yaml

from core.io.atomic import write_atomic
from core.model.session import PairTouch, Session, Touch, TrackTouch
from core.note import Note

FORMAT = "basecal-session"
VERSION = 1


class _Flow(dict):
    """A mapping written on one line (touches)."""


class _FlowList(list):
    """A list written on one line (coordinates)."""


class _Dumper(getattr(yaml, "CSafeDumper", yaml.SafeDumper)):  # type: ignore[misc]
    """PyYAML's safe dumper over libyaml's C emitter where PyYAML was built with it (3x faster on large
    sessions; the same text: the representers below stay in Python), the pure-Python emitter otherwise."""


def _represent_float(dumper: yaml.SafeDumper, value: float) -> yaml.ScalarNode:
    text = repr(float(value))
    if "e" in text and "." not in text.split("e")[0]:
        text = text.replace("e", ".0e")  # 1e-05 -> 1.0e-05 so YAML 1.1 readers see a float
    return dumper.represent_scalar("tag:yaml.org,2002:float", text)


_Dumper.add_representer(float, _represent_float)
_Dumper.add_representer(_Flow, lambda d, v: d.represent_mapping("tag:yaml.org,2002:map", v.items(), flow_style=True))
_Dumper.add_representer(_FlowList, lambda d, v: d.represent_sequence("tag:yaml.org,2002:seq", v, flow_style=True))
_Dumper.add_representer(Note, lambda d, v: d.represent_str(str(v)))  # a message written into an export: its English text
_Dumper.ignore_aliases = lambda self, data: True  # type: ignore[method-assign]


def _num(v: float | None) -> float | int | None:
    if v is None:
        return None
    return int(v) if float(v).is_integer() and abs(v) < 1e15 else float(v)


def _touch_dict(t: Touch | PairTouch | TrackTouch) -> _Flow:
    d = _Flow()
    if t.label:
        d["label"] = t.label
    if isinstance(t, TrackTouch):
        d["track"] = _num(t.track)
        d["xyz"] = _FlowList(_num(v) for v in t.xyz)
    elif isinstance(t, Touch):
        d["joints"] = _FlowList(_num(v) for v in t.joints)
        d["xyz"] = _FlowList(_num(v) for v in t.xyz)
        if t.feature:
            d["feature"] = t.feature
    else:
        d["master"] = _FlowList(_num(v) for v in t.master)
        d["slave"] = _FlowList(_num(v) for v in t.slave)
        if t.track is not None:
            d["track"] = _num(t.track)
    if t.alignment != "visual":
        d["alignment"] = t.alignment
    if t.aligned_at:
        d["aligned_at"] = t.aligned_at
    source = getattr(t, "source", None)  # "controller", or the fields read (core.model.provenance)
    d.update({"source": source if isinstance(source, str) else _FlowList(source)} if source else {})
    if not t.enabled:
        d["enabled"] = False
    d.update(copy.deepcopy(t.extra))
    return d


def session_to_dict(s: Session) -> dict[str, Any]:
    """The session as plain values, in file order (flow markers for touches)."""
    d: dict[str, Any] = {"format": FORMAT, "version": VERSION}
    if s.name:
        d["name"] = s.name
    d["units"] = _Flow(length=s.units.length, angle=s.units.angle)
    if s.touch_sigma:
        d["touch_sigma"] = _Flow((k, _num(v)) for k, v in s.touch_sigma.items())
    d["robots"] = _FlowList(s.robots)
    if s.world:
        d["world"] = s.world
    if s.positioners:
        d["positioners"] = []
        for p in s.positioners:
            pd: dict[str, Any] = {"name": p.name, "measured_by": p.measured_by}
            if p.fit != "known_angles":
                pd["fit"] = p.fit
            pd["axes"] = [{"name": a.name, **({"type": a.type} if a.type != "rotary" else {}),
                           "touches": [_touch_dict(t) for t in a.touches], **copy.deepcopy(a.extra)} for a in p.axes]
            if p.nominal:
                pd["nominal"] = _Flow((k, _num(v)) for k, v in p.nominal.items())
            if p.tcp is not None:
                rot: Any = _FlowList(_num(v) for v in p.tcp.rotation)
                if p.tcp.rotation_key == "matrix":
                    rot = [_FlowList(_num(v) for v in p.tcp.rotation[i:i + 3]) for i in (0, 3, 6)]
                pd["tcp"] = {"xyz": _FlowList(_num(v) for v in p.tcp.xyz), "rotation": {p.tcp.rotation_key: rot}, **copy.deepcopy(p.tcp.extra)}
            if p.checks:
                pd["checks"] = [_touch_dict(t) for t in p.checks]
            pd.update(copy.deepcopy(p.extra))
            d["positioners"].append(pd)
    if s.pairs:
        d["pairs"] = []
        for q in s.pairs:
            qd: dict[str, Any] = {"master": q.master, "slave": q.slave}
            if q.method != "least_squares":
                qd["method"] = q.method
            qd["touches"] = [_touch_dict(t) for t in q.touches]
            if q.checks:
                qd["checks"] = [_touch_dict(t) for t in q.checks]
            qd.update(copy.deepcopy(q.extra))
            d["pairs"].append(qd)
    if s.tracks:
        d["tracks"] = [{"robot": t.robot, "touches": [_touch_dict(x) for x in t.touches], **copy.deepcopy(t.extra)} for t in s.tracks]
    d.update(copy.deepcopy(s.extra))
    return d


def dumps_session(s: Session, header: str = "") -> str:
    """The session as YAML text (``header`` lines are written as comments)."""
    body = yaml.dump(session_to_dict(s), Dumper=_Dumper, sort_keys=False, allow_unicode=True, width=120)
    comment = "".join(f"# {line}".rstrip() + "\n" for line in header.splitlines()) if header else ""
    return comment + body


def save_session(s: Session, path: str | os.PathLike[str], header: str = "") -> None:
    """Write the session atomically (:func:`core.io.atomic.write_atomic`): the old file stays intact if
    anything fails, and temporary files of an earlier save that was killed are removed first.

    Raises
    ------
    SessionError
        The folder is not writable, the disk is full, ...
    """
    write_atomic(Path(path), dumps_session(s, header))


def dumps_yaml(data: Any) -> str:
    """Plain data as YAML: lists of scalars on one line, keys in order, floats that any reader reads as floats."""

    def flow(v: Any) -> Any:
        if isinstance(v, dict):
            return {k: flow(x) for k, x in v.items()}
        if isinstance(v, list):
            if v and all(isinstance(x, (int, float, str, type(None))) and not isinstance(x, bool) for x in v):
                return _FlowList(v)
            return [flow(x) for x in v]
        return v

    return yaml.dump(flow(data), Dumper=_Dumper, sort_keys=False, allow_unicode=True, width=120)
