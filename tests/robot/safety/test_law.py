"""The speed-modulation law: reference values, named edge cases, Hypothesis properties.

Floating-point note: v_max and s are evaluated in a cancellation-free form, but a quotient of two
increasing expressions can still step back by an ulp between adjacent inputs, so the monotonicity
properties allow 1e-12 (far below any physical effect: 1e-12 m/s).
"""

from __future__ import annotations

import math

import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from robot.safety import (
    SSMParameters,
    max_relative_speed,
    protective_distance,
    ramp_limited,
    speed_override,
)
from tests.robot.safety.strategies import (
    any_float,
    approach_speeds,
    finite,
    parameters,
    separations,
)

PLANNER = SSMParameters()  # C 0.15, a_s 2.5, T_r 0.15, v_h 1.6
#: The original ssm_safety node's runtime defaults (C 0.30, a_s 0.10, T_r 0.15), v_h as measured 0.
RUNTIME = SSMParameters(
    intrusion_distance_m=0.30, max_deceleration_mps2=0.10, reaction_time_s=0.15, human_speed_mps=0.0
)
MONOTONE_TOL = 1e-12


# --- reference values (MOTION.md §2.3, computed independently there) ------------------------------


@pytest.mark.parametrize(
    ("params", "separation", "expected"),
    [
        (PLANNER, 0.5, 0.135),
        (PLANNER, 1.0, 0.661),
        (PLANNER, 1.5, 1.099),
        (PLANNER, 2.0, 1.482),
        (RUNTIME, 0.5, 0.186),
        (RUNTIME, 1.0, 0.359),
        (RUNTIME, 1.5, 0.475),
        (RUNTIME, 2.0, 0.568),
    ],
)
def test_v_max_matches_the_reference_table(
    params: SSMParameters, separation: float, expected: float
) -> None:
    assert max_relative_speed(separation, params) == pytest.approx(expected, abs=5e-4)


def test_v_max_equals_the_papers_eq6_where_eq6_is_positive() -> None:
    a, t_r, v_h, c = 2.5, 0.15, 1.6, 0.15
    for separation in (0.4, 0.7, 1.38, 2.9):
        eq6 = math.sqrt(v_h**2 + (a * t_r) ** 2 - 2 * a * (c - separation)) - a * t_r - v_h
        assert max_relative_speed(separation, PLANNER) == pytest.approx(eq6, rel=1e-12)


def test_planner_set_reaches_one_metre_per_second_at_1_38_m() -> None:
    assert max_relative_speed(1.38, PLANNER) == pytest.approx(1.0, abs=2e-3)


def test_slope_at_s0_is_a_over_a_tr_plus_vh() -> None:
    s0, h = PLANNER.zero_speed_separation_m, 1e-7
    slope = max_relative_speed(s0 + h, PLANNER) / h
    assert slope == pytest.approx(2.5 / (2.5 * 0.15 + 1.6), rel=1e-5)  # 1.27 1/s


# --- named edge cases (MOTION.md §2.4) ------------------------------------------------------------


def test_zero_is_at_s0_not_at_c() -> None:
    s0 = PLANNER.zero_speed_separation_m
    assert max_relative_speed(s0, PLANNER) == 0.0
    assert max_relative_speed(0.3, PLANNER) == 0.0  # C < S < S0: Eq. 6 is negative, clamped
    assert max_relative_speed(math.nextafter(s0, 1.0), PLANNER) > 0.0


def test_inside_the_intrusion_distance_the_robot_stops_whatever_its_direction() -> None:
    for approach in (1.0, 0.0, -1.0):
        assert speed_override(0.15, approach, PLANNER) == 0.0
        assert speed_override(-0.2, approach, PLANNER) == 0.0


def test_negative_radicand_region_is_guarded() -> None:
    # v_h² + (a_s T_r)² + 2 a_s (S − C) < 0 for S < C − 0.39 m with the planner set.
    assert max_relative_speed(-5.0, PLANNER) == 0.0
    assert speed_override(-5.0, 1.0, PLANNER) == 0.0


def test_approaching_between_c_and_s0_stops() -> None:
    assert speed_override(0.3, 0.01, PLANNER) == 0.0


def test_moving_away_between_c_and_s0_keeps_full_speed() -> None:
    # Decided: a point that does not approach cannot close the gap by its own motion; stopping it
    # would only hold it in the worker's way. At S <= C it stops all the same.
    assert speed_override(0.3, -0.5, PLANNER) == 1.0
    assert speed_override(0.3, 0.0, PLANNER) == 1.0


def test_not_approaching_above_s0_is_full_speed_without_dividing_by_zero() -> None:
    assert speed_override(1.0, 0.0, PLANNER) == 1.0
    assert speed_override(1.0, -0.0, PLANNER) == 1.0
    assert speed_override(1.0, -3.0, PLANNER) == 1.0


@pytest.mark.parametrize(
    ("separation", "approach"),
    [
        (math.nan, 1.0),
        (1.0, math.nan),
        (math.inf, 1.0),
        (-math.inf, 1.0),
        (1.0, math.inf),
        (1.0, -math.inf),
    ],
)
def test_non_finite_inputs_stop(separation: float, approach: float) -> None:
    assert speed_override(separation, approach, PLANNER) == 0.0


def test_nan_robot_point_speed_stops() -> None:
    assert speed_override(1.0, 0.5, PLANNER, robot_point_speed_mps=math.nan) == 0.0


def test_full_speed_when_the_approach_is_within_v_max() -> None:
    assert speed_override(2.0, 1.4, PLANNER) == 1.0
    assert speed_override(2.0, max_relative_speed(2.0, PLANNER), PLANNER) == 1.0


def test_override_is_v_max_over_v_rh_when_too_fast() -> None:
    assert speed_override(1.0, 2.0, PLANNER) == pytest.approx(0.661 / 2.0, abs=5e-4)


def test_limits_without_human_motion_and_reaction_time() -> None:
    params = SSMParameters(human_speed_mps=0.0, reaction_time_s=0.0)
    for separation in (0.2, 1.0, 3.0):
        expected = math.sqrt(2 * 2.5 * (separation - 0.15))
        assert max_relative_speed(separation, params) == pytest.approx(expected, rel=1e-12)


def test_protective_distance_edge_values() -> None:
    assert protective_distance(0.0, PLANNER) == pytest.approx(0.39)
    assert protective_distance(-1.0, PLANNER) == pytest.approx(0.39)
    assert protective_distance(math.nan, PLANNER) == math.inf
    assert protective_distance(1.0, PLANNER, robot_point_speed_mps=math.inf) == math.inf
    # head-on 1 m/s: 1.6 (0.15 + 0.4) + 0.15 + 0.2 + 0.15 = 1.38 m
    assert protective_distance(1.0, PLANNER) == pytest.approx(1.38)


def test_oblique_motion_needs_more_distance_than_head_on() -> None:
    head_on = protective_distance(1.0, PLANNER)
    oblique = protective_distance(1.0, PLANNER, robot_point_speed_mps=2.0)
    # stopping from 2 m/s takes 0.8 s, not 0.4 s: 0.64 m more worker travel, 0.2 m more robot.
    assert oblique == pytest.approx(head_on + 1.6 * 0.4 + 0.2)
    assert speed_override(1.5, 1.0, PLANNER, robot_point_speed_mps=2.0) < speed_override(
        1.5, 1.0, PLANNER
    )


def test_a_point_speed_below_its_approach_speed_is_treated_as_head_on() -> None:
    assert speed_override(1.0, 2.0, PLANNER, robot_point_speed_mps=0.5) == pytest.approx(
        speed_override(1.0, 2.0, PLANNER), rel=1e-12
    )


# --- properties (MOTION.md §2.5) ------------------------------------------------------------------


@given(params=parameters, extra=finite(0.0, 10.0))
def test_round_trip_protective_distance_of_v_max_is_the_separation(
    params: SSMParameters, extra: float
) -> None:
    separation = params.zero_speed_separation_m + extra
    v_max = max_relative_speed(separation, params)
    assert protective_distance(v_max, params) == pytest.approx(separation, rel=1e-9, abs=1e-15)


@given(params=parameters, extra=finite(1e-6, 10.0), approach=finite(1e-3, 10.0), ratio=finite(1, 5))
def test_round_trip_with_oblique_motion(
    params: SSMParameters, extra: float, approach: float, ratio: float
) -> None:
    separation = params.zero_speed_separation_m + extra
    speed = approach * ratio
    s = speed_override(separation, approach, params, robot_point_speed_mps=speed)
    assume(s < 1.0)
    reached = protective_distance(s * approach, params, robot_point_speed_mps=s * speed)
    assert reached == pytest.approx(separation, rel=1e-9)


@given(
    params=parameters,
    separation=any_float,
    approach=any_float,
    speed=st.none() | any_float,
)
def test_override_is_in_unit_interval_for_any_input(
    params: SSMParameters, separation: float, approach: float, speed: float | None
) -> None:
    s = speed_override(separation, approach, params, robot_point_speed_mps=speed)
    assert 0.0 <= s <= 1.0  # also false for NaN
    v = max_relative_speed(separation, params)
    assert 0.0 <= v < math.inf
    assert not math.isnan(protective_distance(approach, params, robot_point_speed_mps=speed))


@given(
    params=parameters,
    separation=separations,
    approach=approach_speeds,
    ratio=st.none() | finite(1.0, 5.0),
)
def test_stop_exactly_when_approaching_within_s0(
    params: SSMParameters, separation: float, approach: float, ratio: float | None
) -> None:
    speed = None if ratio is None else abs(approach) * ratio
    s = speed_override(separation, approach, params, robot_point_speed_mps=speed)
    if separation <= params.intrusion_distance_m:
        assert s == 0.0
    else:
        stops = separation <= params.zero_speed_separation_m and approach > 0.0
        assert (s == 0.0) == stops


@given(params=parameters, a=separations, b=separations, approach=approach_speeds)
def test_override_is_non_decreasing_in_separation(
    params: SSMParameters, a: float, b: float, approach: float
) -> None:
    near, far = sorted((a, b))
    for speed in (None, abs(approach) * 1.7):
        low = speed_override(near, approach, params, robot_point_speed_mps=speed)
        high = speed_override(far, approach, params, robot_point_speed_mps=speed)
        assert high >= low - MONOTONE_TOL
    assert max_relative_speed(far, params) >= max_relative_speed(near, params) * (1 - MONOTONE_TOL)


def _with(params: SSMParameters, **changes: float) -> SSMParameters:
    values = {
        "intrusion_distance_m": params.intrusion_distance_m,
        "max_deceleration_mps2": params.max_deceleration_mps2,
        "reaction_time_s": params.reaction_time_s,
        "human_speed_mps": params.human_speed_mps,
    }
    values.update(changes)
    return SSMParameters(**values)


#: Ranges of the parameters the override must not increase with.
CAUTION_RANGES = {
    "human_speed_mps": finite(0.0, 3.0),
    "reaction_time_s": finite(0.0, 1.0),
    "intrusion_distance_m": finite(0.0, 1.0),
}


@pytest.mark.parametrize("field", sorted(CAUTION_RANGES))
@given(data=st.data(), params=parameters, separation=separations, approach=approach_speeds)
def test_override_is_non_increasing_in_v_h_t_r_and_c(
    field: str, data: st.DataObject, params: SSMParameters, separation: float, approach: float
) -> None:
    strategy = CAUTION_RANGES[field]
    small, large = sorted((data.draw(strategy), data.draw(strategy)))
    cautious, bold = _with(params, **{field: large}), _with(params, **{field: small})
    for speed in (None, abs(approach) * 2.0):
        s_cautious = speed_override(separation, approach, cautious, robot_point_speed_mps=speed)
        s_bold = speed_override(separation, approach, bold, robot_point_speed_mps=speed)
        assert s_cautious <= s_bold + MONOTONE_TOL
    assert max_relative_speed(separation, cautious) <= max_relative_speed(separation, bold) * (
        1 + MONOTONE_TOL
    )


@given(params=parameters, separation=separations, a=finite(0.05, 20), b=finite(0.05, 20))
def test_v_max_increases_with_deceleration_exactly_above_s0(
    params: SSMParameters, separation: float, a: float, b: float
) -> None:
    weak, strong = sorted((a, b))
    v_weak = max_relative_speed(separation, _with(params, max_deceleration_mps2=weak))
    v_strong = max_relative_speed(separation, _with(params, max_deceleration_mps2=strong))
    if separation > params.zero_speed_separation_m:
        assert v_strong >= v_weak * (1 - MONOTONE_TOL)
        assert v_weak > 0.0
    else:
        assert v_weak == v_strong == 0.0


@given(params=parameters, separation=separations, approach=approach_speeds, a=finite(0, 5))
def test_override_is_non_increasing_in_robot_point_speed(
    params: SSMParameters, separation: float, approach: float, a: float
) -> None:
    slow, fast = abs(approach) + a, abs(approach) + 2 * a
    s_slow = speed_override(separation, approach, params, robot_point_speed_mps=slow)
    s_fast = speed_override(separation, approach, params, robot_point_speed_mps=fast)
    assert s_fast <= s_slow + MONOTONE_TOL


@given(
    params=parameters,
    separation=separations,
    approach=approach_speeds,
    ratio=st.none() | finite(1.0, 5.0),
)
def test_commanded_approach_never_exceeds_v_max(
    params: SSMParameters, separation: float, approach: float, ratio: float | None
) -> None:
    speed = None if ratio is None else abs(approach) * ratio
    s = speed_override(separation, approach, params, robot_point_speed_mps=speed)
    v_max = max_relative_speed(separation, params)
    assert s * approach <= v_max * (1 + 1e-12) + 1e-15


@given(params=parameters, extra=finite(1e-6, 10.0), fraction=finite(1e-6, 1.0))
def test_full_speed_whenever_the_approach_is_within_v_max(
    params: SSMParameters, extra: float, fraction: float
) -> None:
    separation = params.zero_speed_separation_m + extra
    approach = fraction * max_relative_speed(separation, params)
    assume(approach > 0.0)
    assert speed_override(separation, approach, params) == 1.0


# --- ramp -----------------------------------------------------------------------------------------


@given(previous=finite(0, 1), target=finite(0, 1), elapsed=finite(0, 1))
def test_ramp_applies_decreases_at_once_and_limits_increases(
    previous: float, target: float, elapsed: float
) -> None:
    s = ramp_limited(previous, target, elapsed, PLANNER)
    if target <= previous:
        assert s == target
    else:
        assert previous <= s <= target
        assert s == min(target, previous + 2.0 * elapsed)


def test_ramp_is_fail_safe_on_non_finite_input() -> None:
    assert ramp_limited(math.nan, 1.0, 0.002, PLANNER) == 0.0
    assert ramp_limited(0.5, math.nan, 0.002, PLANNER) == 0.0
    assert ramp_limited(0.5, 1.0, math.inf, PLANNER) == 0.0
    assert ramp_limited(0.5, 1.0, -1.0, PLANNER) == 0.5  # time never ramps backwards
