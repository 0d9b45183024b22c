"""The speed-modulation law and the ramp, vectorised over numpy arrays.

Same rules and the same floating-point operations as `robot.safety.law` (the tests check that the
two agree), for simulations of many approaches at once and for evaluating planner costs along a
whole path.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from robot.safety.parameters import SSMParameters

FloatArray = NDArray[np.float64]


def max_relative_speed_batch(separation_m: ArrayLike, params: SSMParameters) -> FloatArray:
    """Return v_max [m/s] of Eq. (6) for each separation [m], shape of `separation_m`."""
    separation = np.asarray(separation_m, dtype=np.float64)
    a_s = params.max_deceleration_mps2
    reach = a_s * params.reaction_time_s + params.human_speed_mps
    with np.errstate(all="ignore"):
        excess = separation - params.zero_speed_separation_m
        radicand = (
            params.human_speed_mps**2
            + (a_s * params.reaction_time_s) ** 2
            - 2.0 * a_s * (params.intrusion_distance_m - separation)
        )
        v_max = 2.0 * a_s * excess / (np.sqrt(np.maximum(radicand, 0.0)) + reach)
    valid = np.isfinite(separation) & (excess > 0.0) & np.isfinite(v_max) & (v_max > 0.0)
    return np.where(valid, v_max, 0.0)


def speed_override_batch(
    separation_m: ArrayLike,
    approach_speed_mps: ArrayLike,
    params: SSMParameters,
    *,
    robot_point_speed_mps: ArrayLike | None = None,
) -> FloatArray:
    """Return the override s in [0, 1] for each (S [m], v_rh [m/s]) pair, broadcast together.

    Rules and arguments as `robot.safety.law.speed_override`.
    """
    separation = np.asarray(separation_m, dtype=np.float64)
    approach = np.asarray(approach_speed_mps, dtype=np.float64)
    separation, approach = np.broadcast_arrays(separation, approach)
    with np.errstate(all="ignore"):
        if robot_point_speed_mps is None:
            ratio = max_relative_speed_batch(separation, params) / approach
        else:
            ratio = _oblique_override_batch(
                separation, approach, np.asarray(robot_point_speed_mps, np.float64), params
            )
    finite = np.isfinite(separation) & np.isfinite(approach)
    above_intrusion = separation > params.intrusion_distance_m
    limited = np.where(ratio > 0.0, np.minimum(ratio, 1.0), 0.0)
    override = np.where(approach <= 0.0, 1.0, limited)
    return np.where(finite & above_intrusion, override, 0.0)


def ramp_limited_batch(
    previous: ArrayLike, target: ArrayLike, elapsed_s: ArrayLike, params: SSMParameters
) -> FloatArray:
    """Return the override after `elapsed_s` [s]: decreases at once, increases ramp-limited."""
    prev = np.asarray(previous, dtype=np.float64)
    tgt = np.asarray(target, dtype=np.float64)
    elapsed = np.asarray(elapsed_s, dtype=np.float64)
    with np.errstate(all="ignore"):
        ceiling = prev + params.ramp_up_per_s * np.maximum(elapsed, 0.0)
        ramped = np.minimum(np.minimum(np.maximum(tgt, 0.0), ceiling), 1.0)
    finite = np.isfinite(prev) & np.isfinite(tgt) & np.isfinite(elapsed)
    return np.where(finite, ramped, 0.0)


def _oblique_override_batch(
    separation: FloatArray,
    approach: FloatArray,
    robot_point_speed: FloatArray,
    params: SSMParameters,
) -> FloatArray:
    # Same root as robot.safety.law._oblique_override, element-wise.
    a_s = params.max_deceleration_mps2
    excess = separation - params.zero_speed_separation_m
    speed = np.where(np.isnan(robot_point_speed), np.inf, np.maximum(robot_point_speed, approach))
    cosine = approach / speed
    quadratic = cosine / (2.0 * a_s)
    linear = params.human_speed_mps / a_s + cosine * params.reaction_time_s
    denominator = linear + np.sqrt(linear * linear + 4.0 * quadratic * excess)
    valid = (excess > 0.0) & np.isfinite(speed) & np.isfinite(denominator) & (denominator > 0.0)
    return np.where(valid, 2.0 * excess / denominator / speed, 0.0)
