"""The geometry warnings' linearised prediction against the planner's noise-free refit.

:func:`core.analysis.planning.predict_blocks` fits the noise-free touches of a plan
(start estimate, Levenberg-Marquardt, covariance at the solution);
:func:`core.analysis.geometry_warnings.linearised_prediction` takes the covariance at
the layout's own parameters.  Noise-free touches are fitted exactly by the layout, so
both must agree to the refit's convergence tolerance, for rotary and linear axes.
"""
from __future__ import annotations

import numpy as np
import pytest

from core.analysis.geometry_warnings import linearised_prediction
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
