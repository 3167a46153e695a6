"""The samples' results documents, exports and ``basecal solve`` text against committed files.

The expected files in ``tests/golden/`` were written by ``python -m tests.golden.make_golden``
before the code was reorganised; a change that is meant to alter them re-runs that script
and says so in its commit.  The export time is fixed, so no timestamp needs masking.

The text must be the same; a number may differ in its last digits (relative 1e-6), and the network
fit's count of function evaluations may differ: another numpy, SciPy or BLAS build rounds the fits'
last bits differently, which is not a change of the method.  Moving from the builds the files were
written with to numpy 2.4.6 with SciPy 1.17.1 changed 913 numbers, most in the 12th significant
digit; the most, 2.4e-8 relative, is the radius sigma of a positioner axis (a finite-difference
Jacobian of the derived quantities); and one more evaluation of cell3_loop's network fit.
"""
from __future__ import annotations

import math
import re
from pathlib import Path

import pytest

from tests.golden.make_golden import GOLDEN, SAMPLES, export_files

SAMPLE_FILES = sorted(SAMPLES.glob("*.yaml"))
#: A decimal number with a fraction or an exponent (integers such as counts and frame numbers compare as text).
NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+)(?:[eE][-+]?\d+)?|[-+]?\d+[eE][-+]?\d+")
REL_TOL = 1e-6
#: The network fit's count of evaluations (results.json / results.yaml): the last step's convergence test may go
#: either way when the last bits move.
EVALUATIONS = re.compile(r'^(\s*"?evaluations"?: )\d+', re.M)


def differences(actual: str, expected: str) -> list[str]:
    """Where ``actual`` differs from ``expected``: text outside the numbers exactly, numbers beyond :data:`REL_TOL`
    (the :data:`EVALUATIONS` counts are left out)."""
    actual, expected = EVALUATIONS.sub(r"\1n", actual), EVALUATIONS.sub(r"\1n", expected)
    parts_a, parts_e = NUMBER.split(actual), NUMBER.split(expected)
    if parts_a != parts_e:
        line = next(i for i, (a, e) in enumerate(zip(actual.splitlines() + [""], expected.splitlines() + [""]))
                    if NUMBER.split(a) != NUMBER.split(e))
        return [f"line {line + 1}: {actual.splitlines()[line:line + 1]} != {expected.splitlines()[line:line + 1]}"]
    return [f"{a} != {e}" for a, e in zip(NUMBER.findall(actual), NUMBER.findall(expected))
            if not math.isclose(float(a), float(e), rel_tol=REL_TOL, abs_tol=REL_TOL)]


def test_the_comparison_sees_text_and_numbers():
    assert differences("x 1.0000000001 y", "x 1.0 y") == []
    assert differences("x 1.00001 y", "x 1.0 y") == ["1.00001 != 1.0"]
    assert differences('  "evaluations": 6,\n  "chi2": 3.1', '  "evaluations": 5,\n  "chi2": 3.1') == []
    assert differences('  "evaluations": 6,\n  "chi2": 3.2', '  "evaluations": 5,\n  "chi2": 3.1') == ["3.2 != 3.1"]
    assert differences("x 1.0 z", "x 1.0 y") != []
    assert differences("UFRAME 3", "UFRAME 4") != []  # integers are text
    assert differences("a\nb 1.5e-3", "a\nb 0.0015") == []


@pytest.mark.parametrize("sample", SAMPLE_FILES, ids=lambda p: p.stem)
def test_exports_match_the_committed_expectations(sample: Path) -> None:
    expected_dir = GOLDEN / sample.stem
    expected = {str(p.relative_to(expected_dir)): p.read_bytes() for p in expected_dir.rglob("*") if p.is_file()}
    actual = export_files(sample)
    assert sorted(actual) == sorted(expected)
    for rel, data in actual.items():
        assert not (found := differences(data.decode(), expected[rel].decode())), f"{sample.stem}/{rel} differs: {found[:5]}"
