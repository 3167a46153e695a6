"""The geometry warnings' linearised prediction against the planner's noise-free refit.

:func:`core.analysis.planning.predict_blocks` fits the noise-free touches of a plan
(start estimate, Levenberg-Marquardt, covariance at the solution);
:func:`core.analysis.plan_information.linearised_prediction` takes the covariance at
the layout's own parameters.  Noise-free touches are fitted exactly by the layout, so
both must agree to the refit's convergence tolerance, for rotary and linear axes.
"""
from __future__ import annotations

import numpy as np
import pytest

from core.analysis.plan_information import PlanInformation, linearised_prediction
from core.analysis.planning import PositionerLayout, blocks_of, predict_blocks
from core.errors import CalibrationError
from core.solve import solve
from tests.support.synthetic_extra import positioner_session
from tests.support.synthetic_linear import STAGE_VALUES, stack_session, stage_truth


def _layout_and_blocks(session):
    fit = solve(session).positioners[0][1]
    pos = session.positioners[0]
    layout = PositionerLayout.from_fit(fit, [a.name for a in fit.axes]).scaled(session.units.length_to_mm)
    return layout, blocks_of(pos, session)


@pytest.mark.parametrize("session", [
    positioner_session(np.random.default_rng(3), 0.1, tilt=(0.0, 7.0, 14.0, 20.0)),
    positioner_session(np.random.default_rng(5), 0.1, tilt=tuple(np.linspace(-30.0, 60.0, 40)), turn=tuple(np.linspace(0.0, 240.0, 40))),
    stack_session(stage_truth(), np.random.default_rng(3), 0.05, {"linear": (0.0, 10.0, 20.0, 30.0, 40.0),
                                                                   "rotary": tuple(STAGE_VALUES["rotary"])}),
], ids=["short-arc", "dense", "linear-stage"])
def test_the_linearised_prediction_is_the_noise_free_refit(session) -> None:
    layout, blocks = _layout_and_blocks(session)
    for bl in (blocks, [b + [b[0]] for b in blocks]):  # the plan, and the plan with a touch repeated per axis
        fast = linearised_prediction(layout, bl, 0.07)
        refit = predict_blocks(layout, bl, 0.07).axes
        assert len(fast) == len(refit) == len(blocks)
        for a, b in zip(fast, refit):
            assert sorted(a) == sorted(b)
            for key in a:
                assert a[key] == pytest.approx(b[key], rel=1e-6), key


def test_blocks_that_cannot_determine_an_axis_are_refused_as_the_fit_refuses_them() -> None:
    layout, blocks = _layout_and_blocks(positioner_session(np.random.default_rng(3), 0.1))
    two_values = [blocks[0][:2], blocks[1]]
    with pytest.raises(CalibrationError, match="axis 'tilt' needs at least 3 enabled touches, got 2"):
        linearised_prediction(layout, two_values, 0.1)
    with pytest.raises(CalibrationError, match="axis 'tilt' needs at least 3 enabled touches, got 2"):
        predict_blocks(layout, two_values, 0.1)


def _assert_same(a, b, rel):
    assert len(a) == len(b)
    for x, y in zip(a, b):
        assert sorted(x) == sorted(y)
        for key in x:
            assert x[key] == pytest.approx(y[key], rel=rel), key


def test_a_touch_added_or_moved_is_predicted_as_the_changed_plan() -> None:
    layout, blocks = _layout_and_blocks(positioner_session(np.random.default_rng(5), 0.1, tilt=(-30.0, 0.0, 2.0, 60.0)))
    plan = PlanInformation(layout, blocks, 0.1)
    _assert_same(plan.predict(), linearised_prediction(layout, blocks, 0.1), 1e-12)
    (q, f) = blocks[0][0]
    at_90 = ((90.0,) + q[1:], f)
    _assert_same(plan.predict(0, [at_90]), linearised_prediction(layout, [blocks[0] + [at_90], blocks[1]], 0.1), 1e-9)
    moved = [t for i, t in enumerate(blocks[0]) if i != 2] + [at_90]  # the touch at 2 deg moved to 90 deg
    _assert_same(plan.predict(0, [at_90], remove=2), linearised_prediction(layout, [moved, blocks[1]], 0.1), 1e-9)
    # the refit agrees with the moved plan too (and the move helps the tilt axis' origin)
    refit = predict_blocks(layout, [moved, blocks[1]], 0.1).axes
    assert plan.predict(0, [at_90], remove=2)[0]["origin_across"] == pytest.approx(refit[0]["origin_across"], rel=1e-6)
    assert refit[0]["origin_across"] < plan.predict()[0]["origin_across"]


def test_moving_a_touch_onto_another_joint_value_can_leave_a_block_unsolvable() -> None:
    layout, blocks = _layout_and_blocks(positioner_session(np.random.default_rng(3), 0.1, tilt=(0.0, 30.0, 60.0)))
    plan = PlanInformation(layout, blocks, 0.1)
    (q, f) = blocks[0][0]
    with pytest.raises(CalibrationError, match="axis 'tilt' needs touches at 3 or more different tilt values, got 2"):
        plan.predict(0, [((30.0,) + q[1:], f)], remove=2)


def test_a_touch_that_ties_its_feature_to_another_link_is_predicted_anew() -> None:
    layout, blocks = _layout_and_blocks(positioner_session(np.random.default_rng(5), 0.1))
    plan = PlanInformation(layout, blocks, 0.1)
    (q, f) = blocks[0][0]
    turned = ((q[0], 45.0), f)  # tilt's feature touched with the turn axis at 45 deg: it moves with the turn table now
    assert plan.links[f] == 0
    full = linearised_prediction(layout, [blocks[0] + [turned], blocks[1]], 0.1)
    _assert_same(plan.predict(0, [turned]), full, 1e-12)
    assert full[0]["origin_across"] != pytest.approx(plan.predict(0, [((q[0], 0.0), f)])[0]["origin_across"], rel=1e-6)
