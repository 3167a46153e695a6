"""Touch planning: the uncertainty a touch pattern will give, before anyone touches anything.

A *layout* is the cell's geometry (axis lines and feature positions of a
positioner, or where the shared points of a robot pair are); a *plan* is what
the operator will do (joint values, feature radii, touch sigma).  A prediction
builds the noise-free session the plan would produce and runs the normal
calibration code on it (:func:`core.calibration.positioner.calibrate_positioner`,
:func:`core.calibration.pairs.calibrate_pair`); at noise-free data the reported covariance
``sigma^2 (J^T J)^-1`` is the Cramer-Rao bound of the maximum-likelihood fit.

Lengths are in mm and angles in degrees here (the planning unit system);
predictions report sigma in mm and degrees.
"""
from __future__ import annotations

from .layout import DEG, LINEAR, ROTARY, PositionerLayout
from .pairs import (
    ONE_METRE_MM,
    PairPlan,
    PairPrediction,
    at_distance_sigma,
    fitzpatrick_tre,
    pair_pattern,
    predict_pair,
    rotation_condition,
)
from .positioner import (
    AxisPlan,
    Block,
    PositionerPlan,
    PositionerPrediction,
    block_touches,
    blocks_of,
    plan_blocks,
    predict_blocks,
    predict_positioner,
    synthetic_positioner,
)
from .specs import compare, format_table, parse_angles, parse_plan
from .tracks import TrackPlan, TrackPrediction, predict_track

__all__ = [
    "DEG", "LINEAR", "ONE_METRE_MM", "ROTARY",
    "AxisPlan", "Block", "PairPlan", "PairPrediction", "PositionerLayout", "PositionerPlan", "PositionerPrediction",
    "at_distance_sigma", "block_touches", "blocks_of", "compare", "fitzpatrick_tre", "format_table", "pair_pattern", "parse_angles",
    "parse_plan", "plan_blocks", "predict_blocks", "predict_pair", "predict_positioner", "rotation_condition",
    "synthetic_positioner", "TrackPlan", "TrackPrediction", "predict_track",
]
