"""The basecal command line: outputs, exit codes, one-line errors."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import core
from core.cli.main import run

ROOT = Path(__file__).resolve().parents[3]
SAMPLES = ROOT / "sample_sessions"


def basecal(*args, cwd=ROOT):
    return subprocess.run([sys.executable, "-m", "core.cli", *map(str, args)], cwd=cwd, capture_output=True, text=True, timeout=120)


@pytest.mark.parametrize("name", ["hbs150_paper.yaml", "dual_rb08.yaml", "cell3_positioner.yaml"])
def test_solve_json_prints_the_results_document(name):
    out = basecal("solve", SAMPLES / name, "--json")
    assert out.returncode == 0, out.stderr
    doc = json.loads(out.stdout)
    expected = core.solve(core.load_session(SAMPLES / name)).to_dict()
    assert doc["format"] == "basecal-results" and doc["version"] == 1
    assert doc["units"] == {"length": "mm", "angle": "deg"}
    assert set(doc) >= {"session", "world", "positioners", "pairs", "frames", "warnings", "errors"}
    assert np.allclose(doc["frames"][doc["world"]], np.eye(4))
    for a, b in zip(doc["positioners"], expected["positioners"]):
        assert a["link_length"] == pytest.approx(b["link_length"])
        for ax in a["axes"]:
            assert set(ax) >= {"name", "origin", "direction", "frame", "radius", "rms", "max", "residuals", "sigma"}
    for q in doc["pairs"]:
        assert set(q) >= {"master", "slave", "method", "transform", "rms", "max", "residuals"}


def test_solve_summary_and_output_file(tmp_path):
    out = basecal("solve", SAMPLES / "hbs150_paper.yaml")
    assert out.returncode == 0
    assert "link length" in out.stdout and "+/-" in out.stdout
    target = tmp_path / "r.json"
    assert basecal("solve", SAMPLES / "dual_rb08.yaml", "--json", "-o", target).returncode == 0
    assert json.loads(target.read_text())["pairs"][0]["slave"] == "B"


def test_bad_file_gives_one_line_and_exit_2(tmp_path):
    bad = tmp_path / "cell.yaml"
    bad.write_text("format: basecal-session\nversion: 1\nrobots: [A]\npositioners:\n  - {name: P, measured_by: Q, axes: []}\n")
    out = basecal("solve", bad)
    assert out.returncode == 2
    assert out.stderr.strip() == "cell.yaml:5: positioners[0].measured_by: unknown robot 'Q' (measured_by; robots are: A)"
    assert out.stdout == ""


def test_missing_file_exit_2():
    out = basecal("solve", "nope.yaml")
    assert out.returncode == 2 and out.stderr.strip() == "nope.yaml: no such file"


def test_failed_calibration_exit_2_and_rest_reported(tmp_path):
    s = core.load_session(SAMPLES / "cell3_positioner.yaml")
    s.pairs[1].touches = s.pairs[1].touches[:2]
    path = tmp_path / "partial.yaml"
    core.save_session(s, path)
    out = basecal("solve", path, "--json")
    assert out.returncode == 2
    doc = json.loads(out.stdout)
    assert doc["errors"][0]["where"] == "pairs[1]"
    assert "B" in doc["frames"] and "C" not in doc["frames"]
    assert "pairs[1]: pair B-C needs at least 3 enabled touches" in out.stderr


def test_fk_command():
    out = basecal("fk", SAMPLES / "hbs150_paper.yaml", "--positioner", "HBS150", "--joints", "30", "80", "--json")
    assert out.returncode == 0, out.stderr
    T = np.array(json.loads(out.stdout)["tcp"])
    s = core.load_session(SAMPLES / "hbs150_paper.yaml")
    expected = core.solve(s).positioner("HBS150").forward_kinematics(np.radians([30, 80]))
    assert np.allclose(T, expected)


@pytest.mark.parametrize("args, message", [
    (["--positioner", "NOPE", "--joints", "1", "2"], "positioner 'NOPE' is not solved (positioners: HBS150)"),
    (["--positioner", "HBS150", "--joints", "1"], "HBS150 has 2 axes, got 1 joint values"),
])
def test_fk_errors(args, message):
    out = basecal("fk", SAMPLES / "hbs150_paper.yaml", *args)
    assert out.returncode == 2 and message in out.stderr and "Traceback" not in out.stderr


def test_version_and_bug_exit_code(monkeypatch, capsys):
    with pytest.raises(SystemExit) as info:
        run(["--version"])
    assert info.value.code == 0 and core.__version__ in capsys.readouterr().out

    def broken(session, **kwargs):
        raise ZeroDivisionError("boom")

    monkeypatch.setattr(sys.modules["core.solve"], "solve", broken)
    assert run(["solve", str(SAMPLES / "dual_rb08.yaml")]) == 1
    err = capsys.readouterr().err
    assert "internal error (ZeroDivisionError: boom)" in err and "Traceback" not in err


def test_solve_imports_no_other_command_module_and_help_lists_every_command():
    """``basecal solve`` builds only its own parser: the sensor, robot, export... command modules (and the
    drivers they import) are not loaded; ``basecal --help`` still names every command."""
    code = ("import sys; from core.cli.main import SUBCOMMAND_MODULES, run; "
            f"rc = run(['solve', {str(SAMPLES / 'hbs150_paper.yaml')!r}]); "
            "print('LOADED', [m for m in SUBCOMMAND_MODULES if m in sys.modules], rc)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert out.stdout.strip().splitlines()[-1] == "LOADED [] 0", out.stderr
    helped = basecal("--help")
    for command in ("solve", "fk", "export", "plan", "check", "sensor", "robot", "where", "loops", "diff"):
        assert command in helped.stdout
