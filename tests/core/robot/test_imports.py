"""core.robot stays light and independent: no Qt, no client library at import, only allowed core modules."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import core.robot

ALLOWED_CORE = {"core.geometry.poses", "core.geometry.transforms", "core.errors", "core.note", "core.sensor", "core.sensor.simulator"}
THIRD_PARTY_OK = {"numpy", "scipy", "serial"}
PACKAGE = Path(core.robot.__file__).parent


def test_only_allowed_imports_at_module_level():
    stdlib = set(sys.stdlib_module_names)
    for path in sorted(PACKAGE.glob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in tree.body:  # module level only: drivers import their client lazily
            names: list[str] = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names = [node.module]
            for name in names:
                top = name.split(".")[0]
                if top == "core":
                    assert name in ALLOWED_CORE, f"{path.name} imports {name}"
                elif top != "__future__":
                    assert top in stdlib or top in THIRD_PARTY_OK, f"{path.name} imports {name}"


def test_importing_does_not_load_qt_or_client_libraries():
    code = ("import sys, core.robot, core.cli.robot, core.robot.sim, core.robot.ur, core.robot.abb, "
            "core.robot.kuka, core.robot.yaskawa; "
            "print(' '.join(m for m in ('PySide6', 'rtde_receive', 'abb_robot_client', 'py_openshowvar', 'requests') "
            "if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60, check=False,
                         cwd=PACKAGE.parent.parent)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == ""
