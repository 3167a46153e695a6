"""The :class:`core.note.Note` templates written in the core's sources, found by reading them (no import needed).

A Note's template is a string literal at the call (``Note("axis '{0}' ...", name)``),
a module-level string constant passed by name (or a variable set from such
constants, ``template = A if kind else B``), or one of the strings of a module
constant whose name ends in ``_TEXTS`` (a template chosen at run time).  A call whose template is anything else (an f-string, an expression) is
reported as *dynamic*: its template could not be listed for translation.

``python -m tests.support.note_templates`` rewrites :data:`CORE_NOTES` from the
core's sources; then run ``pyside6-lupdate`` and translate the new messages
(see :mod:`calib_gui.i18n`).
"""
from __future__ import annotations

import ast
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CORE = ROOT / "core"
#: The generated list of the templates for the translation tools (``python -m tests.support.note_templates``).
CORE_NOTES = ROOT / "calib_gui" / "core_notes.py"
#: Sources whose templates are listed beside the view that shows them (views/drawing.py, views/cell_graph.py).
LISTED_ELSEWHERE = {"core/present/scene.py", "core/present/cell_graph.py"}


@dataclass
class Found:
    """Templates by source file, and the calls whose template is not a literal (file:line)."""

    templates: dict[str, set[str]] = field(default_factory=dict)
    dynamic: list[str] = field(default_factory=list)

    def all(self) -> set[str]:
        return set().union(*self.templates.values()) if self.templates else set()


def _strings(node: ast.AST) -> list[str] | None:
    """The strings of a literal (a str, or a tuple / list / dict of them, nested); None when it is not one."""
    try:
        value = ast.literal_eval(node)
    except (ValueError, TypeError, SyntaxError):
        value = _concat(node)
        return None if value is None else [value]
    out: list[str] = []

    def walk(v: object) -> None:
        if isinstance(v, str):
            out.append(v)
        elif isinstance(v, (tuple, list)):
            for x in v:
                walk(x)
        elif isinstance(v, dict):
            for x in v.values():
                walk(x)

    walk(value)
    return out


def _concat(node: ast.AST) -> str | None:
    """``"a" + "b"`` of string literals."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return node.value
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Add):
        a, b = _concat(node.left), _concat(node.right)
        return None if a is None or b is None else a + b
    return None


def _module_texts(tree: ast.Module) -> tuple[dict[str, str], list[str]]:
    """Module-level string constants by name, and the strings of the ``*_TEXTS`` constants."""
    consts: dict[str, str] = {}
    texts: list[str] = []
    for node in tree.body:
        targets = node.targets if isinstance(node, ast.Assign) else [node.target] if isinstance(node, ast.AnnAssign) and node.value else []
        value = getattr(node, "value", None)
        for t in targets:
            if not isinstance(t, ast.Name) or value is None:
                continue
            if t.id.endswith("_TEXTS"):
                texts += [s for s in _resolved_strings(value, consts) if "{" in s or s.strip()]
            else:
                s = _concat(value)
                if s is not None:
                    consts[t.id] = s
    return consts, texts


def _resolved_strings(node: ast.AST, consts: dict[str, str]) -> list[str]:
    """Strings of a ``*_TEXTS`` value, whose parts may name earlier string constants (``"{0}: " + _LOOP``)."""
    class Inline(ast.NodeTransformer):
        def visit_Name(self, n: ast.Name) -> ast.AST:  # noqa: N802 - ast's name
            return ast.Constant(consts[n.id]) if n.id in consts else n

    node = ast.fix_missing_locations(Inline().visit(ast.parse(ast.unparse(node), mode="eval").body))

    class Fold(ast.NodeTransformer):
        def visit_BinOp(self, n: ast.BinOp) -> ast.AST:  # noqa: N802 - ast's name
            self.generic_visit(n)
            s = _concat(n)
            return ast.Constant(s) if s is not None else n

    return _strings(Fold().visit(node)) or []


def _chosen_from(tree: ast.Module, name: str, consts: dict[str, str]) -> set[str]:
    """The module string constants a variable is assigned from (``template = A if kind else B``)."""
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Assign) and any(isinstance(t, ast.Name) and t.id == name for t in node.targets):
            out |= {consts[n.id] for n in ast.walk(node.value) if isinstance(n, ast.Name) and n.id in consts}
    return out


def note_templates(root: Path = CORE) -> Found:
    """Every Note template in the ``.py`` files under ``root``."""
    found = Found()
    for path in sorted(root.rglob("*.py")):
        text = path.read_text(encoding="utf-8")
        if "Note(" not in text:
            continue
        tree = ast.parse(text)
        consts, texts = _module_texts(tree)
        mine = set(texts)
        for node in ast.walk(tree):
            if not (isinstance(node, ast.Call) and getattr(node.func, "id", getattr(node.func, "attr", "")) == "Note" and node.args):
                continue
            first = node.args[0]
            s = _concat(first)
            if s is None and isinstance(first, ast.Name) and first.id in consts:
                s = consts[first.id]
            if s is not None:
                mine.add(s)
            elif isinstance(first, ast.Name) and (chosen := _chosen_from(tree, first.id, consts)):
                mine |= chosen
            elif not texts:  # a template chosen at run time must come from a *_TEXTS constant
                found.dynamic.append(f"{path.relative_to(root.parent)}:{node.lineno}")
        if mine:
            found.templates[str(path.relative_to(root.parent))] = mine
    return found


def _literal(text: str) -> str:
    """A double-quoted Python literal of ``text``, non-ASCII escaped (the sources stay ASCII)."""
    out = []
    for ch in text:
        if ch in '"\\':
            out.append("\\" + ch)
        elif ch == "\n":
            out.append("\\n")
        elif ch == "\t":
            out.append("\\t")
        elif ord(ch) > 126:
            out.append(f"\\u{ord(ch):04x}")
        else:
            out.append(ch)
    return '"' + "".join(out) + '"'


def core_notes_source(found: Found) -> str:
    """The text of :data:`CORE_NOTES` for ``found``."""
    lines = ['"""The templates of the texts the core makes as :class:`core.note.Note` (messages, verdicts, kinds), for translation.',
             "",
             "Generated by ``python -m tests.support.note_templates`` from the core's sources; listed with ``QT_TR_NOOP``",
             "so that ``pyside6-lupdate`` collects them into the .ts files.  The GUI shows a core text with",
             ":func:`calib_gui.core_text.shown`.  ``tests/gui/test_core_notes.py`` fails on a template missing from this",
             "list (or listed but no longer used).  The scene's notes and the loop lines are listed beside their views",
             "(:data:`calib_gui.views.drawing.CORE_NOTES`, :data:`calib_gui.views.cell_graph.CORE_LOOP_TEXTS`).",
             '"""',
             "from __future__ import annotations",
             "",
             "from .tr import QT_TR_NOOP",
             "",
             '__all__ = ["CORE_TEMPLATES"]',
             "",
             "#: Source file of the core -> the templates of the Notes it makes.",
             "CORE_TEMPLATES: dict[str, tuple[str, ...]] = {"]
    for path in sorted(found.templates):
        if path in LISTED_ELSEWHERE:
            continue
        lines.append(f'    "{path}": (')
        lines += [f"        QT_TR_NOOP({_literal(t)})," for t in sorted(found.templates[path])]
        lines.append("    ),")
    lines.append("}")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    templates = note_templates()
    if templates.dynamic:
        raise SystemExit(f"templates that are not literals: {templates.dynamic}")
    CORE_NOTES.write_text(core_notes_source(templates), encoding="utf-8")
    print(f"{CORE_NOTES}: {sum(len(v) for k, v in templates.templates.items() if k not in LISTED_ELSEWHERE)} templates")
