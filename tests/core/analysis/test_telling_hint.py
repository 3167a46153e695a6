"""An ambiguous verdict says what would tell which: the warning's further touch (a positioner axis) or point (a pair).

With the paper's 4 touches per axis, a slip along the axis in one touch leaves any 3 of them consistent, and
with 4 pair points in one plane a slip normal to it does the same: the verdict names them together.  The
ground truth for "would tell which" is the clean sample's own fit: the touch or point the verdict asks for,
read where that fit puts it, is added, and the verdict must then name exactly the touch that was mistyped.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import core
from core.io.session_file import load_session
from core.model.session import PairTouch, Touch
from tests.support.synthetic_extra import feature_at

SAMPLE = Path(__file__).resolve().parents[3] / "sample_sessions"


def _verdict(s, where: str):
    return next(v for v in core.solve(s, diagnostics=True).diagnostics.verdicts if v.where == where)


def test_a_slip_along_the_tilt_axis_asks_for_the_touch_that_names_it():
    clean = load_session(SAMPLE / "hbs150_paper.yaml")
    fit = core.solve(clean).positioners[0][1]
    s = load_session(SAMPLE / "hbs150_paper.yaml")
    b1 = s.positioners[0].axes[0].touches[0]
    b1.xyz = [b1.xyz[0], round(b1.xyz[1] + 10.0, 3), b1.xyz[2]]  # B1's Y (along the tilt axis) a tens digit off
    v = _verdict(s, "positioners[0]")
    assert v.suspect_labels == ("B1", "B2", "B3", "B4")
    assert "B1 or B2 or B3 or B4: touch one of them again; one more touch of axis 'tilt' at 15 deg would tell which" in v.message
    p = feature_at(fit, b1.feature or "B", [15.0, 0.0])  # where the clean fit puts that touch
    s.positioners[0].axes[0].touches.append(Touch(joints=[15.0, 0.0], xyz=p, label="B5", alignment=b1.alignment,
                                                  feature=b1.feature))
    v = _verdict(s, "positioners[0]")
    assert v.suspect_labels == ("B1",) and "would tell which" not in v.message


@pytest.mark.parametrize("k", [0, 3])
def test_a_slip_normal_to_the_pairs_plane_asks_for_the_point_that_names_it(k):
    clean = load_session(SAMPLE / "dual_rb08.yaml")
    T = core.solve(clean).pairs[0].transform
    s = load_session(SAMPLE / "dual_rb08.yaml")
    t = s.pairs[0].touches[k]
    t.master = [t.master[0], t.master[1], round(t.master[2] + 10.0, 3)]  # its master Z a tens digit off
    v = _verdict(s, "pairs[0]")
    assert v.suspect_labels == ("P1", "P2", "P3", "P4")
    d = core.solve(s, diagnostics=True).diagnostics
    (w,) = [x for x in d.warnings if x.code == "hidden_slip"]
    near = ", ".join(f"{c:.0f}" for c in w.further_point)
    assert f"touch one of them again; one more point near ({near}) in A's base would tell which" in v.message
    assert v.telling.point == w.further_point and v.telling.axis is None
    m = np.round(np.asarray(w.further_point), 3)
    slave = np.round(np.linalg.solve(T[:3, :3], m - T[:3, 3]), 3)  # what B reads there, by the clean fit
    s.pairs[0].touches.append(PairTouch(master=list(m), slave=list(slave), label="P5", alignment=t.alignment))
    v = _verdict(s, "pairs[0]")
    assert v.suspect_labels == (t.label,) and "would tell which" not in v.message


def test_a_named_outlier_and_a_consistent_calibration_get_no_hint():
    s = load_session(SAMPLE / "hbs150_paper.yaml")
    assert "would tell which" not in _verdict(s, "positioners[0]").message
    b3 = s.positioners[0].axes[0].touches[2]
    b3.xyz = [b3.xyz[0], b3.xyz[1], -b3.xyz[2]]  # the B3 sign slip: named on its own
    v = _verdict(s, "positioners[0]")
    assert v.suspect_labels == ("B3",) and "would tell which" not in v.message


def test_the_touch_that_tells_is_found_when_the_dragged_geometry_is_below_the_warning():
    """A seeded 4 + 4 session (bench_hint's) with H2's Z a tens digit high: the fit the slip tilts leaves a slip
    of 9.4 mm unnamed on the turn axis, under the warning's 10 mm, so no unnamed-slip warning is given; the
    verdict still names all four turn touches, and still says which touch would tell (the warning's choice,
    :func:`further_touch`, whatever the size).  Typed where the fit without H2 puts it, it names H2."""
    from tests.support.synthetic_extra import as_typed, positioner_session

    s = as_typed(positioner_session(np.random.default_rng(0), 0.1))
    tilt = [[1169.316, 145.624, -11.771], [1106.011, 145.47, 32.91], [1028.603, 145.25, 40.237], [958.256, 145.16, 7.559]]
    turn = [[1172.466, 11.812, 17.029], [1073.337, 129.731, 27.42], [939.811, 52.541, 17.501], [992.569, -92.364, 17.005]]
    for axis, typed in zip(s.positioners[0].axes, (tilt, turn)):
        for t, xyz in zip(axis.touches, typed):
            t.xyz = xyz
    d = core.solve(s, diagnostics=True).diagnostics
    assert not [w for w in d.warnings if w.where == "positioners[0].axes[1]"]
    v = d.verdicts[0]
    assert v.suspect_labels == ("H1", "H2", "H3", "H4")
    assert (v.telling.axis, v.telling.joint) == ("positioners[0].axes[1]", 120.0)
    assert "one more touch of axis 'turn' at 120 deg would tell which" in v.message
    assert v.to_dict()["telling"] == {"text": v.telling.text, "axis": "positioners[0].axes[1]", "joint": 120.0}
    h2 = s.positioners[0].axes[1].touches[1]
    h2.enabled = False
    fit = core.solve(s).positioners[0][1]
    h2.enabled = True
    p = feature_at(fit, h2.feature, [0.0, 120.0])
    s.positioners[0].axes[1].touches.append(Touch(joints=[0.0, 120.0], xyz=p, label="H5", alignment=h2.alignment,
                                                  feature=h2.feature))
    v = _verdict(s, "positioners[0]")
    assert v.suspect_labels == ("H2",) and v.telling is None
