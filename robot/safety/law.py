"""The ISO/TS 15066 speed-modulation law (design paper Eqs. 5-6), as pure scalar functions.

The same functions serve the planner's human-aware cost and the 500 Hz controller, so that both
slow the robot down for exactly the same reasons. Every function is total: any float input,
including NaN, infinities, negative separations and zero speeds, gives a defined, conservative
answer (a stop, or an infinite protective distance) instead of an exception or a NaN.

Derivation (docs/safety.md §2): with constant speeds, a reaction time T_r, then braking at a_s,

    S_p(v_r) = v_h (T_r + v_r/a_s) + v_r T_r + v_r²/(2 a_s) + C,

and S_p(v_max) = S solves to Eq. (6),

    v_max = sqrt(v_h² + (a_s T_r)² − 2 a_s (C − S)) − a_s T_r − v_h.

It is evaluated here in the algebraically equal form 2 a_s (S − S0) / (sqrt(…) + a_s T_r + v_h),
S0 = C + v_h T_r, which has no cancellation near S0, no division by zero above C, and is exactly
zero at S0.

When the full speed w of the robot point is known (not only its component v_r toward the worker),
the robot needs w/a_s to stop, not v_r/a_s; `robot_point_speed_mps` makes the law use it:

    S_p(v_r, w) = v_h (T_r + w/a_s) + v_r T_r + v_r w/(2 a_s) + C,

which equals the paper's S_p when w = v_r (head-on motion) and is larger otherwise. The closed-loop
tests show why it matters: with Eq. (6) alone a robot braking along an oblique path still
approaches the worker after she has reached C.
"""

from __future__ import annotations

import math

from robot.safety.parameters import SSMParameters


def protective_distance(
    robot_speed_mps: float,
    params: SSMParameters,
    *,
    robot_point_speed_mps: float | None = None,
) -> float:
    """Return S_p [m], the separation needed for a robot point approaching at `robot_speed_mps`.

    `robot_speed_mps` is the point's speed toward the worker (negative: moving away); a point that
    does not approach needs S0 = C + v_h·T_r. `robot_point_speed_mps` (|v|, >= the approach speed)
    sets the stopping time; by default the motion is taken as head-on. Non-finite input gives inf.
    """
    robot_speed_mps = float(robot_speed_mps)  # numpy scalars would warn on overflow
    if not math.isfinite(robot_speed_mps):
        return math.inf
    approach = max(robot_speed_mps, 0.0)
    if approach == 0.0:
        return params.zero_speed_separation_m
    speed = _point_speed(approach, robot_point_speed_mps)
    if not math.isfinite(speed):
        return math.inf
    a_s = params.max_deceleration_mps2
    t_r = params.reaction_time_s
    distance = (
        params.human_speed_mps * (t_r + speed / a_s)
        + approach * t_r
        + approach * speed / (2.0 * a_s)
        + params.intrusion_distance_m
    )
    return math.inf if math.isnan(distance) else distance  # 0·inf at absurd speeds


def max_relative_speed(separation_m: float, params: SSMParameters) -> float:
    """Return v_max [m/s] of Eq. (6) for a separation [m]: >= 0, zero at and below S0 = C + v_h·T_r.

    A non-finite separation is a sensing fault and gives 0.
    """
    separation_m = float(separation_m)
    if not math.isfinite(separation_m):
        return 0.0
    excess = separation_m - params.zero_speed_separation_m
    if excess <= 0.0:
        return 0.0
    a_s = params.max_deceleration_mps2
    reach = a_s * params.reaction_time_s + params.human_speed_mps
    radicand = (
        params.human_speed_mps**2
        + (a_s * params.reaction_time_s) ** 2
        - 2.0 * a_s * (params.intrusion_distance_m - separation_m)
    )
    denominator = math.sqrt(max(radicand, 0.0)) + reach
    v_max = 2.0 * a_s * excess / denominator
    return v_max if math.isfinite(v_max) and v_max > 0.0 else 0.0


def speed_override(
    separation_m: float,
    approach_speed_mps: float,
    params: SSMParameters,
    *,
    robot_point_speed_mps: float | None = None,
) -> float:
    """Return the speed override s in [0, 1] of Eq. (5), s = min(v_max / v_rh, 1).

    `separation_m` is S [m]; `approach_speed_mps` is v_rh, the robot point's *nominal* (unscaled)
    speed toward the worker [m/s]. Rules: S <= C gives 0; an approaching point (v_rh > 0) at
    S <= S0 gives 0; a point that does not approach (v_rh <= 0) above C gives 1; any NaN or
    infinite input gives 0. With `robot_point_speed_mps` (the point's full nominal speed |v|),
    the stopping time is |v|/a_s and s solves S_p(s·v_rh, s·|v|) = S (module docstring).
    """
    separation_m, approach_speed_mps = float(separation_m), float(approach_speed_mps)
    if not (math.isfinite(separation_m) and math.isfinite(approach_speed_mps)):
        return 0.0
    if separation_m <= params.intrusion_distance_m:
        return 0.0
    if approach_speed_mps <= 0.0:
        return 1.0
    if robot_point_speed_mps is None:
        ratio = max_relative_speed(separation_m, params) / approach_speed_mps
    else:
        ratio = _oblique_override(separation_m, approach_speed_mps, robot_point_speed_mps, params)
    if not ratio > 0.0:  # also catches NaN
        return 0.0
    return min(ratio, 1.0)


def ramp_limited(previous: float, target: float, elapsed_s: float, params: SSMParameters) -> float:
    """Return the override after `elapsed_s` [s]: decreases at once, increases ramp-limited."""
    previous, target, elapsed_s = float(previous), float(target), float(elapsed_s)
    if not (math.isfinite(previous) and math.isfinite(target) and math.isfinite(elapsed_s)):
        return 0.0
    ceiling = previous + params.ramp_up_per_s * max(elapsed_s, 0.0)
    return min(max(target, 0.0), ceiling, 1.0)


def _point_speed(approach_mps: float, robot_point_speed_mps: float | None) -> float:
    # |v| can never be below its own component toward the worker; a smaller value is a caller
    # error that must not make the law less conservative.
    if robot_point_speed_mps is None:
        return approach_mps
    speed = float(robot_point_speed_mps)
    if math.isnan(speed):
        return math.inf
    return max(speed, approach_mps)


def _oblique_override(
    separation_m: float, approach_mps: float, robot_point_speed_mps: float, params: SSMParameters
) -> float:
    # In the allowed point speed u = s·w and the cosine r = v/w (both well scaled, unlike v·w),
    # S_p = S reads  (r / 2a_s) u² + (v_h / a_s + r T_r) u − x = 0,  x = S − S0; its positive root
    # is written 2x / (B + sqrt(B² + 4 A x)) so that it is exact near x = 0.
    excess = separation_m - params.zero_speed_separation_m
    if excess <= 0.0:
        return 0.0
    speed = _point_speed(approach_mps, robot_point_speed_mps)
    if not math.isfinite(speed):
        return 0.0
    a_s = params.max_deceleration_mps2
    cosine = approach_mps / speed
    quadratic = cosine / (2.0 * a_s)
    linear = params.human_speed_mps / a_s + cosine * params.reaction_time_s
    denominator = linear + math.sqrt(linear * linear + 4.0 * quadratic * excess)
    if not (math.isfinite(denominator) and denominator > 0.0):
        return 0.0
    return 2.0 * excess / denominator / speed
