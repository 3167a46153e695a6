"""The geometry warning of a positioner axis whose touches cannot name a slip of one typed coordinate.

Ground truth: exact deletion refits (the diagnostics' leave-one-out with a fresh robust start) of seeded
noise-free sessions with a slip put in by hand, against the linearised sizes the warning reports.
"""
from __future__ import annotations

import numpy as np
import pytest

import core
from core.analysis.deletion import MARGIN_CHI2
from core.analysis.diagnostics import diagnose
from core.analysis.geometry_warnings import NAMED_SLIP_MM, positioner_warnings
from core.analysis.plan_information import PlanInformation
from core.analysis.planning import PositionerLayout, blocks_of
from tests.support.synthetic_extra import positioner_session

SIGMA = 0.1
FIVE_TILT = (-30.0, 0.0, 15.0, 30.0, 60.0)  # the paper's tilt values and the touch the warning suggests


def _noise_free(tilt=(-30.0, 0.0, 30.0, 60.0)):
    s = positioner_session(np.random.default_rng(1), 1e-9, tilt)
    s.touch_sigma = {"laser": SIGMA, "visual": SIGMA}
    return s


def _warnings(s):
    fit = core.solve(s).positioners[0][1]
    return {w.where: w for w in positioner_warnings(s.positioners[0], 0, fit, s) if w.code == "unnamed_slip"}


def test_the_papers_four_touches_per_axis_are_warned_with_the_touch_to_add():
    warns = _warnings(_noise_free())
    tilt, turn = warns["positioners[0].axes[0]"], warns["positioners[0].axes[1]"]
    assert tilt.message.startswith("axis 'tilt': a slip of up to ")
    assert " in the Y of B1 or B2 or B3 or B4 (a tens or hundreds digit) is found but cannot be named: " in tilt.message
    assert " in the Z of H1 or H2 or H3 or H4 " in turn.message  # the turn axis is nearly the robot's Z
    assert tilt.current > 100 and turn.current > 100  # the plane of 4 points on a circle checks them only weakly
    assert "touch at 15 deg too (if the axis reaches it)" in tilt.message
    assert tilt.predicted < NAMED_SLIP_MM and turn.predicted < NAMED_SLIP_MM
    assert tilt.further_touch == 15.0 and tilt.to_dict()["further_touch"] == 15.0  # what the guided mode offers to add
    assert f"touch at {turn.further_touch:g} deg too" in turn.message


def test_five_touches_per_axis_are_not_warned():
    assert not _warnings(_noise_free(FIVE_TILT)).get("positioners[0].axes[0]")


@pytest.mark.parametrize("factor, named", [(1.25, True), (0.8, False)])
def test_the_reported_size_is_where_the_exact_deletions_start_to_name_the_touch(factor, named):
    """With the fifth touch the warning asks for, the worst slip it reports (a tilt touch's Y) is named by a
    chi-square margin of 8 from about that size on: checked with exact refits at 1.25 and 0.8 times it."""
    s = _noise_free(FIVE_TILT)
    fit = core.solve(s).positioners[0][1]
    layout = PositionerLayout.from_fit(fit, [a.name for a in fit.axes])
    sizes = PlanInformation(layout, blocks_of(s.positioners[0], s), SIGMA).named_slip(0)
    t, c = np.unravel_index(np.nanargmax(sizes), sizes.shape)
    assert c == 1 and 1.0 < sizes[t, c] < NAMED_SLIP_MM  # Y: along the tilt axis
    touch = s.positioners[0].axes[0].touches[t]
    touch.xyz[c] += factor * sizes[t, c]
    block = diagnose(s, core.solve(s), loo="refit").deletions[0]
    mine = next(d for d in block.touches if d.where.endswith(f"axes[0].touches[{t}]"))
    margin = min(d.chi2 for d in block.touches if d is not mine and d.checked) - mine.chi2
    assert (margin >= MARGIN_CHI2) == named
    assert margin == pytest.approx(MARGIN_CHI2 * factor**2, rel=0.15)


def test_a_joint_value_reads_to_a_tenth_of_a_degree_or_in_the_sessions_unit():
    """The guide, the verdict and the status line all write a further touch's joint value with ``joint_text``: a
    midpoint keeps its half degree (the row typed for it says 22.5), a whole value has no decimals."""
    from core.analysis.geometry_warnings import joint_text

    s = _noise_free()
    assert [joint_text(v, s) for v in (15.0, 22.5, 119.96, -0.04, -30.0)] == [
        "15 deg", "22.5 deg", "120 deg", "0 deg", "-30 deg"]
    s.units.angle = "rad"
    assert joint_text(15.0, s) == f"{np.radians(15.0):.3g} rad" == "0.262 rad"
