"""The session file's YAML nodes turned into the session model, with a line number in every error.

:class:`NodeReader` walks PyYAML's node graph (``yaml.compose``), never ``yaml.load``: each
scalar is typed by YAML 1.2's core schema (:func:`scalar`: ``1e3`` a number, ``012`` twelve,
``no`` and ``1:30`` text), aliases and duplicate keys are refused, and every problem is a
:class:`~core.errors.SessionError` naming file, line and field.  :mod:`core.io.session_file`
composes the nodes (with limits) and calls it.
"""
from __future__ import annotations

import math
import re
from typing import Any

import yaml

from core.errors import SessionError
from core.geometry.poses import _SIZES as ROTATION_SIZES
from core.io.dense_touches import DenseTouches
from core.io.session_writer import FORMAT, VERSION
from core.model.paths import parent_field
from core.model.provenance import Source, normal_source, touch_fields
from core.model.session import (
    ALIGNMENTS,
    ANGLE_UNITS,
    AXIS_TYPES,
    LENGTH_UNITS,
    TOUCH_SOURCES,
    Axis,
    Pair,
    PairTouch,
    Pose,
    Positioner,
    Session,
    Touch,
    Track,
    TrackTouch,
    Units,
    validate_session,
)
from core.note import Note

_HEX = re.compile(r"0x[0-9a-fA-F]+$")
_FLOAT = re.compile(r"[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?$")
_INF = re.compile(r"[-+]?\.(inf|Inf|INF)$")
_NAN = re.compile(r"\.(nan|NaN|NAN)$")
_PLAIN_TAGS = frozenset(f"tag:yaml.org,2002:{t}" for t in ("str", "int", "float", "bool", "null", "timestamp"))


#: An integer literal longer than this is read as a float (infinite beyond 1e308): Python refuses to
#: convert more than 4,300 digits, and a float cannot hold an integer beyond 1e308.
MAX_INT_DIGITS = 400
_SURROGATE = re.compile("[\ud800-\udfff]")


def _shown(text: str, limit: int = 40) -> str:
    """``text`` for a one-line message: long values cut (``1111...1111 (5000 characters)``)."""
    return text if len(text) <= limit else f"{text[:16]}...{text[-8:]} ({len(text)} characters)"


def _as_number(value: int) -> int | float:
    """An integer too large for a float becomes an infinity (a number no check can overflow on)."""
    return value if -1e308 <= value <= 1e308 else (math.inf if value > 0 else -math.inf)


def scalar(node: yaml.Node) -> Any:
    """Value of a scalar node under YAML 1.2 core-schema rules (a list/mapping node: itself)."""
    if not isinstance(node, yaml.ScalarNode):
        return node
    text = node.value
    if node.style or node.tag not in _PLAIN_TAGS:  # plain style: None from the pure-Python parser, "" from libyaml
        return text  # quoted (or explicitly tagged): a string
    m = _FLOAT.match(text)  # first, as most values are numbers; an integer is a float without point and exponent
    if m:
        if m.group(2) is None and m.group(3) is None and not m.group(1).startswith("."):
            return _as_number(int(text)) if len(text) <= MAX_INT_DIGITS else float(text)
        return float(text)
    if text in ("", "~", "null", "Null", "NULL"):
        return None
    if text in ("true", "True", "TRUE"):
        return True
    if text in ("false", "False", "FALSE"):
        return False
    if _HEX.match(text):
        return _as_number(int(text, 16)) if len(text) <= MAX_INT_DIGITS else math.inf
    if _INF.match(text):
        return -math.inf if text.startswith("-") else math.inf
    if _NAN.match(text):
        return math.nan
    return text


class NodeChecks:
    """Checks and converts single nodes (mappings, lists, numbers, text, choices), reporting ``FILE:LINE: field``.

    ``lines`` records the line of every path seen, for errors found later (:meth:`line_of`).
    """

    def __init__(self, file: str) -> None:
        self.file = file
        self.lines: dict[str, int] = {}

    def line_of(self, path: str) -> int | None:
        """The line of ``path``, else of its nearest parent seen; None if none was."""
        while path:
            if path in self.lines:
                return self.lines[path]
            path = parent_field(path)
        return None

    def fail(self, node: yaml.Node | None, path: str, problem: str) -> SessionError:
        line = node.start_mark.line + 1 if node is not None else self.lines.get(path)
        return SessionError(problem, self.file, line, path)

    def valid_text(self, node: yaml.Node, path: str, value: str) -> str:
        """``value`` unless it holds a lone surrogate (``"\\ud800"``: not text any file or terminal can hold)."""
        bad = _SURROGATE.search(value)
        if bad:
            raise self.fail(node, path, Note("invalid text: lone surrogate \\u{0:04x} (not a Unicode character)", ord(bad.group())))
        return value

    def plain(self, node: yaml.Node, path: str) -> Any:
        """Any node converted to plain Python values (for ``extra`` keys)."""
        self.lines.setdefault(path, node.start_mark.line + 1)
        if isinstance(node, yaml.ScalarNode):
            value = scalar(node)
            return self.valid_text(node, path, value) if isinstance(value, str) else value
        if isinstance(node, yaml.SequenceNode):
            return [self.plain(n, f"{path}[{i}]") for i, n in enumerate(node.value)]
        return {k: self.plain(v, f"{path}.{k}") for k, (_, v) in self.mapping(node, path).items()}

    def mapping(self, node: yaml.Node, path: str) -> dict[str, tuple[yaml.Node, yaml.Node]]:
        if not isinstance(node, yaml.MappingNode):
            raise self.fail(node, path, Note("expected a mapping (key: value), got {0}", self._describe(node)))
        self.lines.setdefault(path, node.start_mark.line + 1)
        out: dict[str, tuple[yaml.Node, yaml.Node]] = {}
        for knode, vnode in node.value:
            if not isinstance(knode, yaml.ScalarNode):
                raise self.fail(knode, path, Note("keys must be plain names"))
            key = self.valid_text(knode, path, str(knode.value))
            if key in out:
                raise self.fail(knode, f"{path}.{key}" if path else key, Note("duplicate key"))
            out[key] = (knode, vnode)
            self.lines[f"{path}.{key}" if path else key] = vnode.start_mark.line + 1
        return out

    def sequence(self, node: yaml.Node, path: str) -> list[yaml.Node]:
        if not isinstance(node, yaml.SequenceNode):
            raise self.fail(node, path, Note("expected a list, got {0}", self._describe(node)))
        for i, n in enumerate(node.value):
            self.lines[f"{path}[{i}]"] = n.start_mark.line + 1
        return list(node.value)

    @staticmethod
    def _describe(node: yaml.Node) -> str:
        if isinstance(node, yaml.ScalarNode):
            return repr(node.value)
        return "a mapping" if isinstance(node, yaml.MappingNode) else "a list"

    def number(self, node: yaml.Node, path: str, allow_none: bool = False) -> float | None:
        value = scalar(node) if isinstance(node, yaml.ScalarNode) else node
        if value is None and allow_none:
            return None
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            shown = _shown(repr(value)) if isinstance(value, (str, bool)) or value is None else self._describe(node)
            raise self.fail(node, path, Note("expected a number, got {0}", shown))
        if not math.isfinite(value):
            raise self.fail(node, path, Note("must be a finite number, got {0}", _shown(node.value)))
        return float(value)

    def numbers(self, node: yaml.Node, path: str, count: int | None, what: str = Note("numbers"), allow_none: bool = False) -> list[Any]:
        """A list of finite numbers; ``allow_none`` admits ``null`` (a value not entered yet)."""
        if not isinstance(node, yaml.SequenceNode):
            raise self.fail(node, path, Note("expected {0} {1}, got {2}", count, what, self._describe(node)) if count
                            else Note("expected a list of {0}, got {1}", what, self._describe(node)))
        if count is not None and len(node.value) != count:
            raise self.fail(node, path, Note("expected {0} {1}, got {2}", count, what, len(node.value)))
        out = []
        for i, n in enumerate(node.value):
            v = scalar(n) if isinstance(n, yaml.ScalarNode) else None
            if v is None and allow_none and isinstance(n, yaml.ScalarNode):
                out.append(None)
                continue
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                shown = _shown(repr(v)) if isinstance(n, yaml.ScalarNode) else self._describe(n)
                raise self.fail(n, path, Note("expected {0} {1}, got {2}", count, what, shown) if count
                                else Note("expected {0}, got {1}", what, shown))
            if not math.isfinite(v):
                raise self.fail(n, path, Note("value {0} must be a finite number, got {1}", i + 1, _shown(n.value)))
            out.append(float(v))
        return out

    def text(self, node: yaml.Node, path: str) -> str:
        if not isinstance(node, yaml.ScalarNode):
            raise self.fail(node, path, Note("expected text, got {0}", self._describe(node)))
        v = scalar(node)
        if v is None:
            raise self.fail(node, path, Note("must not be empty"))
        return self.valid_text(node, path, str(node.value))

    def boolean(self, node: yaml.Node, path: str) -> bool:
        v = scalar(node) if isinstance(node, yaml.ScalarNode) else None
        if not isinstance(v, bool):
            raise self.fail(node, path, Note("expected true or false, got {0}", self._describe(node)))
        return v

    def choice(self, node: yaml.Node, path: str, options: tuple[str, ...] | list[str] | dict) -> str:
        v = self.text(node, path)
        if v not in options:
            raise self.fail(node, path, Note("expected one of {0}, got '{1}'", ', '.join(options), v))
        return v


class NodeReader(NodeChecks):
    """Walks the node graph into the session model (see :class:`NodeChecks` for the single values)."""

    def __init__(self, file: str, dense: DenseTouches | None = None) -> None:
        super().__init__(file)
        self.dense = dense  # touches read from the text (core.io.dense_touches), each behind a ``~`` placeholder
        self.dense_at: dict[str, int] = {}  # path of each such touch -> its offset in the text (lines of its fields)

    def extra(self, fields: dict[str, tuple[yaml.Node, yaml.Node]], known: set[str], path: str) -> dict[str, Any]:
        return {k: self.plain(v, f"{path}.{k}" if path else k) for k, (_, v) in fields.items() if k not in known}

    def require(self, fields: dict, key: str, node: yaml.Node, path: str) -> yaml.Node:
        if key not in fields:
            raise self.fail(node, path, Note("missing required key '{0}'", key))
        return fields[key][1]

    def touch(self, node: yaml.Node, path: str) -> Touch:
        if self.dense is not None and node.value == "~" and not node.style:
            hit = self.dense.take(node.start_mark.line, node.start_mark.column)
            if hit is not None:
                self.lines.setdefault(path, node.start_mark.line + 1)
                self.dense_at[path] = hit[1]
                return hit[0]
        f = self.mapping(node, path)
        known = {"joints", "xyz", "alignment", "label", "enabled", "feature", "aligned_at", "source"}
        touch = Touch(
            joints=self.numbers(self.require(f, "joints", node, path), f"{path}.joints", None, Note("joint values"), allow_none=True),
            xyz=self.numbers(self.require(f, "xyz", node, path), f"{path}.xyz", 3, allow_none=True),
        )
        self._touch_common(touch, f, path)
        touch.feature = self.text(f["feature"][1], f"{path}.feature") if "feature" in f else None
        touch.extra = self.extra(f, known, path)
        return touch

    def _touch_common(self, touch: Touch | PairTouch | TrackTouch, f: dict, path: str) -> None:
        if "alignment" in f:
            touch.alignment = self.choice(f["alignment"][1], f"{path}.alignment", ALIGNMENTS)
        if "label" in f:
            touch.label = "" if scalar(f["label"][1]) is None else self.text(f["label"][1], f"{path}.label")
        if "enabled" in f:
            touch.enabled = self.boolean(f["enabled"][1], f"{path}.enabled")
        if "aligned_at" in f:
            touch.aligned_at = self.text(f["aligned_at"][1], f"{path}.aligned_at")
        if "source" in f and hasattr(touch, "source"):
            touch.source = self.source(f["source"][1], f"{path}.source", touch)

    def source(self, node: yaml.Node, path: str, touch: Touch | PairTouch | TrackTouch) -> Source:
        """``controller``, ``typed`` (the default, kept as None) or a list of the fields read (core.model.provenance)."""
        if not isinstance(node, yaml.SequenceNode):
            return {"typed": None}.get(v := self.choice(node, path, TOUCH_SOURCES), v)
        allowed = ("master", "slave", "track") if isinstance(touch, PairTouch) else touch_fields(touch)
        read = {self.choice(n, f"{path}[{i}]", allowed) for i, n in enumerate(self.sequence(node, path))}
        return normal_source(touch, read, read)

    def pair_touch(self, node: yaml.Node, path: str) -> PairTouch:
        f = self.mapping(node, path)
        touch = PairTouch(
            master=self.numbers(self.require(f, "master", node, path), f"{path}.master", 3, allow_none=True),
            slave=self.numbers(self.require(f, "slave", node, path), f"{path}.slave", 3, allow_none=True),
        )
        self._touch_common(touch, f, path)
        if "track" in f and scalar(f["track"][1]) is not None:
            touch.track = self.number(f["track"][1], f"{path}.track")
        touch.extra = self.extra(f, {"master", "slave", "alignment", "label", "enabled", "aligned_at", "track", "source"}, path)
        return touch

    def track_touch(self, node: yaml.Node, path: str) -> TrackTouch:
        f = self.mapping(node, path)
        touch = TrackTouch(
            track=self.number(self.require(f, "track", node, path), f"{path}.track", allow_none=True),
            xyz=self.numbers(self.require(f, "xyz", node, path), f"{path}.xyz", 3, allow_none=True),
        )
        self._touch_common(touch, f, path)
        touch.extra = self.extra(f, {"track", "xyz", "alignment", "label", "enabled", "aligned_at", "source"}, path)
        return touch

    def track(self, node: yaml.Node, path: str) -> Track:
        f = self.mapping(node, path)
        track = Track(robot=self.text(self.require(f, "robot", node, path), f"{path}.robot"))
        if "touches" in f and scalar_is_none(f["touches"][1]) is False:
            track.touches = [self.track_touch(n, f"{path}.touches[{i}]") for i, n in enumerate(self.sequence(f["touches"][1], f"{path}.touches"))]
        track.extra = self.extra(f, {"robot", "touches"}, path)
        return track

    def pose(self, node: yaml.Node, path: str) -> Pose:
        f = self.mapping(node, path)
        pose = Pose(xyz=self.numbers(self.require(f, "xyz", node, path), f"{path}.xyz", 3))
        if "rotation" in f:
            rnode = f["rotation"][1]
            rf = self.mapping(rnode, f"{path}.rotation")
            if len(rf) != 1:
                raise self.fail(rnode, f"{path}.rotation", Note("give exactly one of {0}, got {1}", ', '.join(ROTATION_SIZES), len(rf)))
            (key, (_, vnode)), = rf.items()
            if key not in ROTATION_SIZES:
                raise self.fail(rnode, f"{path}.rotation", Note("unknown rotation convention '{0}' (use one of {1})", key, ', '.join(ROTATION_SIZES)))
            rpath = f"{path}.rotation.{key}"
            if key == "matrix" and isinstance(vnode, yaml.SequenceNode) and len(vnode.value) == 3:
                values = [v for i, row in enumerate(vnode.value) for v in self.numbers(row, f"{rpath}[{i}]", 3)]
            else:
                values = self.numbers(vnode, rpath, ROTATION_SIZES[key])
            from core.geometry.poses import matrix_from_convention  # local: poses imports scipy

            try:
                matrix_from_convention(key, values)
            except ValueError as exc:
                raise self.fail(vnode, rpath, str(exc).split(": ", 1)[-1]) from None
            if key == "abb_quat":
                n = math.sqrt(sum(v * v for v in values))
                values = [v / n for v in values]
            pose.rotation_key, pose.rotation = key, values
        pose.extra = self.extra(f, {"xyz", "rotation"}, path)
        return pose

    def axis(self, node: yaml.Node, path: str) -> Axis:
        f = self.mapping(node, path)
        axis = Axis(name=self.text(self.require(f, "name", node, path), f"{path}.name"))
        if "type" in f:
            axis.type = self.choice(f["type"][1], f"{path}.type", AXIS_TYPES)
        if "touches" in f and scalar_is_none(f["touches"][1]) is False:
            axis.touches = [self.touch(n, f"{path}.touches[{i}]") for i, n in enumerate(self.sequence(f["touches"][1], f"{path}.touches"))]
        axis.extra = self.extra(f, {"name", "type", "touches"}, path)
        return axis

    def positioner(self, node: yaml.Node, path: str) -> Positioner:
        f = self.mapping(node, path)
        pos = Positioner(
            name=self.text(self.require(f, "name", node, path), f"{path}.name"),
            measured_by=self.text(self.require(f, "measured_by", node, path), f"{path}.measured_by"),
        )
        axes_node = self.require(f, "axes", node, path)
        pos.axes = [self.axis(n, f"{path}.axes[{i}]") for i, n in enumerate(self.sequence(axes_node, f"{path}.axes"))]
        if "fit" in f:
            pos.fit = self.text(f["fit"][1], f"{path}.fit")
        if "nominal" in f and scalar_is_none(f["nominal"][1]) is False:
            nf = self.mapping(f["nominal"][1], f"{path}.nominal")
            pos.nominal = {k: float(self.number(v, f"{path}.nominal.{k}")) for k, (_, v) in nf.items()}  # type: ignore[arg-type]
        if "tcp" in f and scalar_is_none(f["tcp"][1]) is False:
            pos.tcp = self.pose(f["tcp"][1], f"{path}.tcp")
        if "checks" in f and scalar_is_none(f["checks"][1]) is False:
            pos.checks = [self.touch(n, f"{path}.checks[{i}]") for i, n in enumerate(self.sequence(f["checks"][1], f"{path}.checks"))]
        pos.extra = self.extra(f, {"name", "measured_by", "axes", "fit", "nominal", "tcp", "checks"}, path)
        return pos

    def pair(self, node: yaml.Node, path: str) -> Pair:
        f = self.mapping(node, path)
        pair = Pair(
            master=self.text(self.require(f, "master", node, path), f"{path}.master"),
            slave=self.text(self.require(f, "slave", node, path), f"{path}.slave"),
        )
        if "method" in f:
            pair.method = self.text(f["method"][1], f"{path}.method")
        if "touches" in f and scalar_is_none(f["touches"][1]) is False:
            pair.touches = [self.pair_touch(n, f"{path}.touches[{i}]") for i, n in enumerate(self.sequence(f["touches"][1], f"{path}.touches"))]
        if "checks" in f and scalar_is_none(f["checks"][1]) is False:
            pair.checks = [self.pair_touch(n, f"{path}.checks[{i}]") for i, n in enumerate(self.sequence(f["checks"][1], f"{path}.checks"))]
        pair.extra = self.extra(f, {"master", "slave", "method", "touches", "checks"}, path)
        return pair

    def session(self, root: yaml.Node) -> Session:
        f = self.mapping(root, "")
        fmt = scalar(f["format"][1]) if "format" in f and isinstance(f["format"][1], yaml.ScalarNode) else None
        if fmt != FORMAT:
            node = f["format"][1] if "format" in f else root
            raise self.fail(node, "format", Note("not a BaseCal session (expected 'format: {0}')", FORMAT))
        if "version" not in f:
            raise self.fail(root, "version", Note("missing required key 'version'"))
        vnode = f["version"][1]
        version = scalar(vnode) if isinstance(vnode, yaml.ScalarNode) else None
        if isinstance(version, bool) or not isinstance(version, int) or version < 1:
            raise self.fail(vnode, "version", Note("expected a whole number >= 1, got {0}", _shown(vnode.value) if isinstance(vnode, yaml.ScalarNode) else '?'))
        if version > VERSION:
            raise self.fail(vnode, "version", Note("version {0} was made by a newer BaseCal (this one reads up to {1}); please update BaseCal", version, VERSION))
        s = Session()
        if "name" in f:
            s.name = "" if scalar(f["name"][1]) is None else self.text(f["name"][1], "name")
        if "units" in f:
            uf = self.mapping(f["units"][1], "units")
            s.units = Units(
                length=self.choice(uf["length"][1], "units.length", tuple(LENGTH_UNITS)) if "length" in uf else "mm",
                angle=self.choice(uf["angle"][1], "units.angle", tuple(ANGLE_UNITS)) if "angle" in uf else "deg",
            )
            unknown = set(uf) - {"length", "angle"}
            if unknown:
                key = sorted(unknown)[0]
                raise self.fail(uf[key][0], f"units.{key}", Note("unknown unit kind (units has length and angle)"))
        if "touch_sigma" in f:
            sf = self.mapping(f["touch_sigma"][1], "touch_sigma")
            for k, (knode, v) in sf.items():
                if k not in ALIGNMENTS:
                    raise self.fail(knode, f"touch_sigma.{k}", Note("unknown alignment method '{0}' (use laser or visual)", k))
                value = self.number(v, f"touch_sigma.{k}")
                if value is None or value <= 0:
                    raise self.fail(v, f"touch_sigma.{k}", Note("must be a positive number, got {0}", v.value))
                s.touch_sigma[k] = value
        s.robots = [self.text(n, f"robots[{i}]") for i, n in enumerate(self.sequence(self.require(f, "robots", root, ""), "robots"))]
        if "world" in f and scalar(f["world"][1]) is not None:
            s.world = self.text(f["world"][1], "world")
        if "positioners" in f and scalar_is_none(f["positioners"][1]) is False:
            s.positioners = [self.positioner(n, f"positioners[{i}]") for i, n in enumerate(self.sequence(f["positioners"][1], "positioners"))]
        if "pairs" in f and scalar_is_none(f["pairs"][1]) is False:
            s.pairs = [self.pair(n, f"pairs[{i}]") for i, n in enumerate(self.sequence(f["pairs"][1], "pairs"))]
        if "tracks" in f and scalar_is_none(f["tracks"][1]) is False:
            s.tracks = [self.track(n, f"tracks[{i}]") for i, n in enumerate(self.sequence(f["tracks"][1], "tracks"))]
        s.extra = self.extra(f, {"format", "version", "name", "units", "touch_sigma", "robots", "world", "positioners", "pairs", "tracks"}, "")
        for p in validate_session(s):
            raise SessionError(p.message, self.file, self.line_of(p.where), p.where)
        return s


def scalar_is_none(node: yaml.Node) -> bool:
    return isinstance(node, yaml.ScalarNode) and scalar(node) is None


STR_TAG, SEQ_TAG, MAP_TAG = "tag:yaml.org,2002:str", "tag:yaml.org,2002:seq", "tag:yaml.org,2002:map"


