"""The package stays self-contained: numpy, scipy, the standard library, core.geometry.poses/transforms/errors and core.note."""
from __future__ import annotations

import ast
import sys
from pathlib import Path

import core.controllers

ALLOWED_CORE = {"core.geometry.poses", "core.geometry.transforms", "core.errors", "core.note"}


def test_only_allowed_imports():
    for path in Path(core.controllers.__file__).parent.glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                mods = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                if node.level:  # relative: inside the package
                    continue
                mods = [node.module or ""]
            else:
                continue
            for mod in mods:
                top = mod.split(".")[0]
                ok = mod in ALLOWED_CORE or top in ("numpy", "scipy", "__future__") or top in sys.stdlib_module_names
                assert ok, f"{path.name} imports {mod}"
