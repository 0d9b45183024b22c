"""SSMParameters: defaults, validation with actionable messages, S0."""

from __future__ import annotations

import dataclasses
import math

import pytest

from robot.safety import SafetyError, SSMParameterError, SSMParameters


def test_defaults_are_the_planner_parameter_set() -> None:
    params = SSMParameters()
    assert params.intrusion_distance_m == 0.15
    assert params.max_deceleration_mps2 == 2.5
    assert params.reaction_time_s == 0.15
    assert params.human_speed_mps == 1.6
    assert params.stale_after_s == 0.05
    assert params.ramp_up_per_s == 2.0


def test_zero_speed_separation_is_c_plus_human_travel_during_reaction() -> None:
    assert SSMParameters().zero_speed_separation_m == pytest.approx(0.39, abs=1e-12)


def test_parameters_are_frozen() -> None:
    with pytest.raises(dataclasses.FrozenInstanceError):
        SSMParameters().human_speed_mps = 0.0  # type: ignore[misc]


@pytest.mark.parametrize(
    ("field", "value", "hint"),
    [
        ("max_deceleration_mps2", 0.0, "stopping data"),
        ("max_deceleration_mps2", -2.5, "> 0"),
        ("intrusion_distance_m", -0.1, ">= 0"),
        ("reaction_time_s", math.nan, "finite"),
        ("human_speed_mps", -1.6, "1.6"),
        ("human_speed_mps", math.inf, "finite"),
        ("stale_after_s", 0.0, "> 0"),
        ("ramp_up_per_s", 0.0, "> 0"),
        ("reaction_time_s", True, "finite"),
    ],
)
def test_invalid_values_raise_an_error_naming_field_value_and_rule(
    field: str, value: float, hint: str
) -> None:
    with pytest.raises(SSMParameterError) as info:
        SSMParameters(**{field: value})
    message = str(info.value)
    assert f"SSMParameters.{field} = {value!r}" in message
    assert hint in message
    assert isinstance(info.value, SafetyError)
    assert isinstance(info.value, ValueError)


def test_degenerate_but_meaningful_values_are_accepted() -> None:
    params = SSMParameters(intrusion_distance_m=0.0, reaction_time_s=0.0, human_speed_mps=0.0)
    assert params.zero_speed_separation_m == 0.0
