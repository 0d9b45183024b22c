"""Eq. (4) personalization, its fallbacks and rounding, on the small station cell."""

from __future__ import annotations

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

import compiler
from compiler.durations import Estimate, round_half_up
from compiler.result import DurationSource
from planner.domain import Controllability
from tests.compiler.cells import iri, station


def _value(result: compiler.CompilationResult, component: str, function: str):  # type: ignore[no-untyped-def]
    estimate = next(
        e for e in result.durations if e.component == component and e.function == iri(function)
    )
    return result.domain.state_variable(component).value(estimate.value), estimate


def test_worker_bounds_follow_eq4_from_own_records() -> None:
    knowledge = station(
        novice={"f_screw_h": [40.0, 44.0, 45.0]}, expert={"f_screw_h": [20.0, 22.0]}
    ).build()
    novice = compiler.compile(knowledge, ["job"], "novice")
    expert = compiler.compile(knowledge, ["job"], "expert")
    value, estimate = _value(novice, "Worker", "f_screw_h")
    delta = (40 + 44 + 45) / 3  # 43.0
    assert estimate.source is DurationSource.OWN_RECORDS and estimate.records == 3
    assert estimate.omega == 0.8
    assert (
        (value.duration.lower, value.duration.upper)
        == (
            round_half_up(delta * 0.2),
            round_half_up(delta * 1.8),
        )
        == (9, 77)
    )
    assert value.nominal == 43
    assert value.controllability is Controllability.UNCONTROLLABLE
    value, estimate = _value(expert, "Worker", "f_screw_h")
    assert estimate.omega == 0.2
    assert (value.duration.lower, value.duration.upper, value.nominal) == (17, 25, 21)


def test_fallback_to_other_workers_pooled_mean_then_nominal() -> None:
    knowledge = station(
        novice={"f_screw_h": [40.0, 44.0, 45.0]}, expert={"f_screw_h": [20.0]}
    ).build()
    result = compiler.compile(knowledge, ["job"], "nobody")
    value, estimate = _value(result, "Worker", "f_screw_h")
    pooled = (40 + 44 + 45 + 20) / 4  # 37.25 over 4 executions
    assert estimate.source is DurationSource.OTHER_WORKERS and estimate.records == 4
    assert estimate.delta_s == pytest.approx(pooled)
    assert (value.duration.lower, value.duration.upper) == (7, 67)
    place, estimate = _value(result, "Worker", "f_place")
    assert estimate.source is DurationSource.NOMINAL and estimate.delta_s == 20.0
    assert (place.duration.lower, place.duration.upper, place.nominal) == (4, 36, 20)
    codes = [
        (d.code, d.iris[0]) for d in result.diagnostics if d.iris and d.iris[0].endswith("f_place")
    ]
    assert codes == [(compiler.DiagnosticCode.DURATION_FROM_NOMINAL, iri("f_place"))]
    assert any(
        d.code is compiler.DiagnosticCode.DURATION_FROM_OTHER_WORKERS
        and d.iris[0] == iri("f_screw_h")
        for d in result.diagnostics
    )


def test_robot_values_are_partially_controllable_nominal_plus_minus_uncertainty() -> None:
    result = compiler.compile(station().build(), ["job"], "novice")
    value, estimate = _value(result, "Cobot", "f_screw_r")
    assert (value.duration.lower, value.duration.upper, value.nominal) == (23, 27, 25)
    assert value.controllability is Controllability.PARTIALLY_CONTROLLABLE
    assert estimate.omega is None and estimate.spread_s == 2.0


def test_a_worker_without_expertise_uses_each_functions_relative_uncertainty() -> None:
    builder = station()
    builder.worker("unrated", None)
    builder.functions[iri("f_place")] = _with_performer(builder, "f_place", "unrated")
    builder.functions[iri("f_finish")] = _with_performer(builder, "f_finish", "unrated")
    builder.functions[iri("f_screw_h")] = _with_performer(builder, "f_screw_h", "unrated")
    result = compiler.compile(builder.build(), ["job"], "unrated")
    place, estimate = _value(result, "Worker", "f_place")
    assert estimate.omega == pytest.approx(4 / 20)  # hasDurationUncertainty / hasDuration
    assert (place.duration.lower, place.duration.upper) == (16, 24)
    assert any(d.code is compiler.DiagnosticCode.NO_EXPERTISE for d in result.diagnostics)


def test_time_unit_divides_and_rounds_half_up_never_truncating() -> None:
    result = compiler.compile(
        station().build(),
        ["job"],
        "novice",
        options=compiler.CompileOptions(time_unit_seconds=4.0),
    )
    value, _ = _value(result, "Cobot", "f_screw_r")
    # 23 s / 4 = 5.75 → 6; 27 s / 4 = 6.75 → 7; 25 / 4 = 6.25 → 6 (a truncating cast gives 5, 6)
    assert (value.duration.lower, value.duration.upper, value.nominal) == (6, 7, 6)
    assert result.domain.time_unit_seconds == 4.0


def test_a_given_horizon_clamps_upper_bounds_with_a_warning_and_rejects_impossible_ones() -> None:
    knowledge = station(novice={"f_screw_h": [100.0]}).build()
    result = compiler.compile(
        knowledge, ["job"], "novice", options=compiler.CompileOptions(horizon=150)
    )
    value, _ = _value(result, "Worker", "f_screw_h")
    assert value.duration.upper == 150 == result.domain.horizon
    assert any(d.code is compiler.DiagnosticCode.CLAMPED_TO_HORIZON for d in result.warnings())
    with pytest.raises(compiler.DurationError, match="longer than the horizon of 10"):
        compiler.compile(knowledge, ["job"], "novice", options=compiler.CompileOptions(horizon=10))


def test_a_function_without_duration_and_records_is_an_error_naming_it() -> None:
    builder = station()
    builder.function(
        "f_place", by=("novice", "expert", "nobody"), duration=None, start="p0", end="p1"
    )
    with pytest.raises(compiler.DurationError, match="f_place has no usable nominal duration"):
        compiler.compile(builder.build(), ["job"], "nobody")


@given(
    delta=st.floats(min_value=0.01, max_value=5000, allow_nan=False),
    omega=st.sampled_from([0.8, 0.5, 0.2]),
    unit=st.sampled_from([0.5, 1.0, 2.0, 10.0]),
)
def test_bounds_round_each_end_and_always_contain_the_nominal(
    delta: float, omega: float, unit: float
) -> None:
    bounds, nominal = Estimate(delta, omega * delta, omega, DurationSource.NOMINAL, 0).bounds(unit)
    assert bounds.lower >= 1
    assert bounds.upper is not None and bounds.lower <= nominal <= bounds.upper
    exact_upper = delta * (1 + omega) / unit
    assert abs(bounds.upper - exact_upper) <= 0.5 + 1e-6 or bounds.upper == bounds.lower
    if delta * (1 - omega) / unit >= 1:
        assert abs(bounds.lower - delta * (1 - omega) / unit) <= 0.5 + 1e-6


def test_round_half_up() -> None:
    assert [round_half_up(x) for x in (0.5, 1.5, 2.5, 2.4999999999, -0.5)] == [1, 2, 3, 3, 0]
    assert round_half_up(44.999) == 45 and math.isclose(round_half_up(10.49), 10)


def _with_performer(builder, function: str, agent: str):  # type: ignore[no-untyped-def]
    from dataclasses import replace

    import soho

    info = builder.functions[iri(function)]
    extra = soho.Performer(iri(agent), soho.AgentKind.HUMAN, soho.Provenance.ASSERTED)
    return replace(info, performers=(*info.performers, extra))
