"""Reading session files (YAML, format ``basecal-session``); writing is :mod:`core.io.session_writer`
(re-exported here).

With the writer, the only module that imports yaml.  Files are read from PyYAML's node graph
(``yaml.compose``), never with ``yaml.load``, so that

* every error names the file, line and field
  (``cell.yaml:14: positioners[0].axes[1].touches[2].xyz: expected 3 numbers``),
* anchors/aliases and duplicate keys are refused,
* plain scalars follow YAML 1.2's core schema: ``1e3`` is a number, ``012``
  is twelve, ``no`` is the string "no" and ``1:30`` is a string.

Files are composed with libyaml's C parser when PyYAML has it (``yaml.CSafeLoader``:
about 1.2 ms per touch less than the pure-Python composer; its nodes keep their line
numbers too), else with the pure-Python one; a document either refuses is composed
again by the pure-Python parser, so error messages are the same on both paths.
Touches in the writer's own one-line form are not composed at all: :mod:`core.io.dense_touches`
reads them from the text (10,000 touches per axis: load 1.1 s -> 0.2-0.3 s CPU), and the
document is read again from its nodes alone whenever that reading is not complete and clean.
Before parsing, :mod:`core.io.safe_read` bounds the cost: regular files only, a size
limit, no binary data, a nesting limit.

Saving (:mod:`core.io.session_writer`) is atomic: a temp file in the same folder, fsync, ``os.replace``.
"""
from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

import yaml

from core.errors import SessionError
from core.io.dense_touches import DenseTouches, scan
from core.io.safe_read import check_text, read_limited
from core.io.session_nodes import MAP_TAG, SEQ_TAG, STR_TAG, NodeReader, scalar
from core.io.session_writer import FORMAT, VERSION, dumps_session, dumps_yaml, save_session, session_to_dict  # noqa: F401 - the file API in one place
from core.io.source_lines import SourceLines
from core.model.session import (
    Session,
)
from core.note import Note
from core.runtime import collector_paused

#: Migrations from older format versions: ``{old_version: function(raw dict) -> raw dict of old_version + 1}``.
MIGRATIONS: dict[int, Callable[[dict[str, Any]], dict[str, Any]]] = {}

class _Untyped:
    """Composer mix-in: untagged nodes get the generic tag.  :func:`scalar` types plain
    scalars itself (YAML 1.2 core schema), so PyYAML's per-scalar regex resolution
    (YAML 1.1) would be wasted time."""

    def resolve(self, kind: type, value: Any, implicit: Any) -> str:
        return STR_TAG if kind is yaml.ScalarNode else SEQ_TAG if kind is yaml.SequenceNode else MAP_TAG


class _PureLoader(_Untyped, yaml.SafeLoader):
    pass


_PURE: type = _PureLoader
_FAST: type = type("_LibyamlLoader", (_Untyped, yaml.CSafeLoader), {}) if getattr(yaml, "__with_libyaml__", False) else _PureLoader
_loader: type = _FAST


def use_libyaml(enabled: bool = True) -> bool:
    """Compose with libyaml (``True``, the default when PyYAML has it) or the pure-Python parser.

    Returns whether libyaml was in use before.  Falls back to pure Python when
    PyYAML was built without libyaml.
    """
    global _loader
    before = _loader is not _PURE
    _loader = _FAST if enabled else _PURE
    return before


def libyaml_available() -> bool:
    """True when PyYAML was built with libyaml."""
    return _FAST is not _PURE


def _compose_with(loader: type, text: str, file: str) -> yaml.Node:
    try:
        if "&" in text or "*" in text:  # only then can there be anchors or aliases: look at the events
            for event in yaml.parse(text, Loader=loader):
                if isinstance(event, yaml.AliasEvent) or getattr(event, "anchor", None):
                    raise SessionError(Note("anchors and aliases (&, *) are not allowed in session files"), file, event.start_mark.line + 1)
        root = yaml.compose(text, Loader=loader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        msg = (exc.problem or exc.context or "invalid YAML").strip()
        raise SessionError(Note("invalid YAML: {0}", msg), file, mark.line + 1 if mark else None) from None
    except yaml.YAMLError as exc:
        raise SessionError(Note("invalid YAML: {0}", str(exc).splitlines()[0]), file, None) from None
    except RecursionError:
        raise SessionError(Note("invalid YAML: nested too deeply"), file, None) from None
    return root


def _compose(text: str | bytes, file: str) -> yaml.Node:
    """The document's node graph, refusing aliases; YAML errors become one-line SessionErrors.

    Size, binary data and nesting are checked first (:func:`core.io.safe_read.check_text`).
    """
    return _compose_checked(check_text(text, file), file)


def _compose_checked(text: str, file: str) -> yaml.Node:
    if _loader is _PURE:
        return _compose_with(_PURE, text, file)
    try:
        return _compose_with(_loader, text, file)
    except SessionError:
        # libyaml words its errors differently: let the pure-Python parser say what is wrong.
        return _compose_with(_PURE, text, file)


def loads_session(text: str | bytes, file: str = "<session>") -> Session:
    """Parse session text.  Raises :class:`SessionError` (one line) on any problem.

    Touches in the writer's own form are read from the text (:mod:`core.io.dense_touches`);
    whenever that reading is not complete and clean, the text is read again from its nodes alone.
    """
    with collector_paused():
        text = check_text(text, file)
        dense = scan(text)
        if dense is not None:
            try:
                session = _read(_compose_with(_loader, dense.text, file), file, dense)
            except SessionError:
                session = None
            if session is not None and dense.all_taken:
                return session
        return _read(_compose_checked(text, file), file, None)


def _read(root: yaml.Node | None, file: str, dense: DenseTouches | None) -> Session:
    if root is None:
        raise SessionError(Note("file is empty (expected a BaseCal session)"), file, 1)
    reader = NodeReader(file, dense)
    session = reader.session(_migrate(reader, root, file))
    # not a field, never written back (line_of); the fields of touches read from the text are looked up when asked for
    session._lines = SourceLines(reader.lines, dense.source, reader.dense_at) if dense else reader.lines  # type: ignore[attr-defined]
    del root, reader  # freed by reference counting now, so the collection that follows need not walk them
    return session


def load_plain_yaml(path: str | os.PathLike[str], what: str = "a YAML document") -> tuple[Any, dict[str, int]]:
    """Plain values of a small YAML file (same rules as sessions) and the line of each field path.

    For other BaseCal inputs (e.g. plan layouts) so that they report ``FILE:LINE: field``
    the same way; raises :class:`SessionError`.
    """
    p = Path(path)
    root = _compose(read_limited(p), p.name)
    if root is None:
        raise SessionError(Note("file is empty (expected {0})", what), p.name, 1)
    reader = NodeReader(p.name)
    return reader.plain(root, ""), reader.lines


def _migrate(reader: NodeReader, root: yaml.Node, file: str) -> yaml.Node:
    """Bring an older file to the current version (none exist yet: v1 is the first)."""
    if not isinstance(root, yaml.MappingNode):
        return root
    fields = {k.value: v for k, v in root.value if isinstance(k, yaml.ScalarNode)}
    vnode = fields.get("version")
    version = scalar(vnode) if isinstance(vnode, yaml.ScalarNode) else None
    if not isinstance(version, int) or isinstance(version, bool) or version >= VERSION or version < 1:
        return root
    raw = reader.plain(root, "")
    while raw.get("version", VERSION) < VERSION:
        step = MIGRATIONS.get(raw["version"])
        if step is None:
            raise SessionError(Note("no migration from version {0}", raw['version']), file, vnode.start_mark.line + 1, "version")
        raw = step(raw)
    return yaml.compose(yaml.safe_dump(raw, sort_keys=False), Loader=yaml.SafeLoader)


def load_session(path: str | os.PathLike[str]) -> Session:
    """Read a session file.  Raises :class:`SessionError` naming file, line and field."""
    p = Path(path)
    return loads_session(read_limited(p), p.name)


# -- writing -------------------------------------------------------------------
