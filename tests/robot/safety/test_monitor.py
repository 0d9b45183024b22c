"""SpeedMonitor: fail-safe rules, immediate decreases, ramped increases, records."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import pytest
from hypothesis import given
from hypothesis import strategies as st

from robot.safety import (
    MonitorStatus,
    SeparationMeasurement,
    SpeedMonitor,
    SSMParameters,
    ramp_limited,
    speed_override,
)
from tests.robot.safety.strategies import approach_speeds, finite, separations

PARAMS = SSMParameters()
TICK = 0.002  # s, the 500 Hz control period


def reading(
    distance_m: float, approach_mps: float, time_s: float, speed_mps: float | None = None
) -> SeparationMeasurement:
    return SeparationMeasurement(
        distance_m=distance_m,
        approach_speed_mps=approach_mps,
        robot_point=(0.0, 0.0, 0.0),
        human_point=(distance_m, 0.0, 0.0),
        robot_link=3,
        human_part=0,
        time_s=time_s,
        robot_point_speed_mps=speed_mps,
    )


def at_full_speed(monitor: SpeedMonitor, *, until_s: float = 1.0) -> float:
    """Drive the monitor with a far worker until it reaches s = 1; return the time reached."""
    t = 0.0
    while t <= until_s:
        monitor.update(t, reading(3.0, 0.5, t))
        t += TICK
    assert monitor.override == 1.0
    return t


def test_starts_stopped_and_ramps_up_at_the_configured_rate() -> None:
    monitor = SpeedMonitor(PARAMS)
    assert monitor.update(0.0, reading(3.0, 0.0, 0.0)) == 0.0
    assert monitor.update(TICK, reading(3.0, 0.0, TICK)) == pytest.approx(2.0 * TICK)
    assert monitor.update(0.25, reading(3.0, 0.0, 0.25)) == pytest.approx(0.5)
    assert monitor.update(0.5, reading(3.0, 0.0, 0.5)) == pytest.approx(1.0)
    assert monitor.last_decision is not None
    assert monitor.last_decision.status is MonitorStatus.FREE


def test_decreases_apply_at_once() -> None:
    monitor = SpeedMonitor(PARAMS)
    t = at_full_speed(monitor)
    expected = speed_override(1.0, 2.0, PARAMS)
    assert monitor.update(t, reading(1.0, 2.0, t)) == expected
    assert monitor.last_decision is not None
    assert monitor.last_decision.status is MonitorStatus.LIMITED
    assert monitor.update(t + TICK, reading(0.3, 2.0, t + TICK)) == 0.0
    assert monitor.last_decision.status is MonitorStatus.PROTECTIVE_STOP


@pytest.mark.parametrize(
    ("make", "status"),
    [
        (lambda t: None, MonitorStatus.NO_DATA),
        (lambda t: (), MonitorStatus.NO_DATA),
        (lambda t: reading(3.0, 0.0, t - 0.051), MonitorStatus.STALE),
        (lambda t: reading(math.nan, 0.0, t), MonitorStatus.INVALID),
        (lambda t: reading(3.0, math.inf, t), MonitorStatus.INVALID),
        (lambda t: reading(3.0, 0.0, math.nan), MonitorStatus.INVALID),
        (lambda t: reading(3.0, 0.5, t, math.nan), MonitorStatus.INVALID),
        (lambda t: reading(3.0, 0.0, t + 0.001), MonitorStatus.CLOCK_FAULT),
        (lambda t: [reading(3.0, 0.0, t), reading(2.0, 0.0, t - 1.0)], MonitorStatus.STALE),
    ],
)
def test_faults_stop_the_robot_at_once(
    make: Callable[[float], SeparationMeasurement | Sequence[SeparationMeasurement] | None],
    status: MonitorStatus,
) -> None:
    monitor = SpeedMonitor(PARAMS)
    t = at_full_speed(monitor)
    decision = monitor.evaluate(t, make(t))
    assert decision.override == 0.0
    assert decision.status is status
    report = monitor.report()
    assert report.stop_events == 1
    counts = {
        MonitorStatus.NO_DATA: report.no_data_ticks,
        MonitorStatus.STALE: report.stale_ticks,
        MonitorStatus.INVALID: report.invalid_ticks,
        MonitorStatus.CLOCK_FAULT: report.clock_faults,
    }
    assert counts[status] == 1
    assert sum(counts.values()) == 1


def test_an_observation_exactly_stale_after_s_old_is_still_used() -> None:
    params = SSMParameters(stale_after_s=0.0625)  # binary-exact, so the age is exact too
    monitor = SpeedMonitor(params)
    at_full_speed(monitor)
    assert monitor.update(2.0, reading(3.0, 0.0, 2.0 - 0.0625)) == 1.0
    assert monitor.update(2.0, reading(3.0, 0.0, math.nextafter(2.0 - 0.0625, 0.0))) == 0.0


def test_time_running_backwards_stops_then_ramps_from_the_new_time() -> None:
    monitor = SpeedMonitor(PARAMS)
    t = at_full_speed(monitor)
    assert monitor.update(t - 0.5, reading(3.0, 0.0, t - 0.5)) == 0.0
    assert monitor.last_decision is not None
    assert monitor.last_decision.status is MonitorStatus.CLOCK_FAULT
    assert monitor.update(t - 0.5 + TICK, reading(3.0, 0.0, t - 0.5 + TICK)) == pytest.approx(
        2.0 * TICK
    )


def test_an_overrun_stops_its_tick_and_the_ramp_restarts() -> None:
    monitor = SpeedMonitor(PARAMS)
    t = at_full_speed(monitor)
    monitor.report_overrun(t)
    assert monitor.override == 0.0
    assert monitor.update(t, reading(3.0, 0.0, t)) == 0.0
    assert monitor.last_decision is not None
    assert monitor.last_decision.status is MonitorStatus.OVERRUN
    assert monitor.update(t + TICK, reading(3.0, 0.0, t + TICK)) == pytest.approx(2.0 * TICK)
    report = monitor.report()
    assert report.overruns == 1
    assert report.stop_events == 1


def test_the_pair_with_the_lowest_override_governs() -> None:
    monitor = SpeedMonitor(PARAMS)
    t = at_full_speed(monitor)
    still_close = reading(0.5, 0.0, t)  # closest, but not approaching: s = 1
    fast_far = reading(1.0, 2.0, t)  # farther, approaching fast: s < 1
    decision = monitor.evaluate(t, [still_close, fast_far])
    assert decision.measurement is fast_far
    assert decision.override == speed_override(1.0, 2.0, PARAMS)
    assert monitor.report().min_separation_m == 0.5


def test_among_equal_overrides_the_closest_pair_is_reported() -> None:
    monitor = SpeedMonitor(PARAMS)
    t = at_full_speed(monitor)
    far, near = reading(2.0, 0.0, t), reading(1.5, 0.0, t)
    assert monitor.evaluate(t, [far, near]).measurement is near


def test_the_oblique_law_is_used_when_the_point_speed_is_known() -> None:
    monitor = SpeedMonitor(PARAMS)
    t = at_full_speed(monitor)
    s = monitor.update(t, reading(1.5, 1.0, t, 2.0))
    assert s == speed_override(1.5, 1.0, PARAMS, robot_point_speed_mps=2.0)
    assert s < speed_override(1.5, 1.0, PARAMS)


def test_report_counts_stops_and_the_closest_approach() -> None:
    monitor = SpeedMonitor(PARAMS)
    t = at_full_speed(monitor)
    monitor.update(t, reading(0.2, 1.0, t))
    monitor.update(t + TICK, reading(0.25, 1.0, t + TICK))
    for k in range(2, 300):
        monitor.update(t + k * TICK, reading(3.0, 0.0, t + k * TICK))
    monitor.update(t + 300 * TICK, None)
    report = monitor.report()
    assert report.stop_events == 2
    assert report.min_separation_m == 0.2
    assert report.min_separation_time_s == t
    assert report.no_data_ticks == 1
    assert report.ticks == round(t / TICK) + 301


step = st.one_of(
    st.tuples(separations, approach_speeds, st.just(0.0)),  # fresh
    st.tuples(separations, approach_speeds, finite(0.0, 0.2)),  # possibly stale
    st.none(),
)


@given(
    steps=st.lists(st.tuples(finite(0.0, 0.05), step), min_size=1, max_size=60),
    oblique=st.booleans(),
)
def test_monitor_is_the_law_composed_with_the_ramp(
    steps: list[tuple[float, tuple[float, float, float] | None]], oblique: bool
) -> None:
    monitor = SpeedMonitor(PARAMS)
    now, previous, last = 0.0, 0.0, None
    for elapsed, sample in steps:
        now += elapsed
        if sample is None:
            target, measurement = 0.0, None
        else:
            distance, approach, age = sample
            speed = abs(approach) * 1.5 if oblique else None
            measurement = reading(distance, approach, now - age, speed)
            fresh = now - measurement.time_s <= PARAMS.stale_after_s
            law = speed_override(distance, approach, PARAMS, robot_point_speed_mps=speed)
            target = law if fresh else 0.0
        s = monitor.update(now, measurement)
        expected = 0.0 if last is None else ramp_limited(previous, target, now - last, PARAMS)
        assert s == expected
        assert 0.0 <= s <= min(target, 1.0)
        if last is not None:
            assert s - previous <= PARAMS.ramp_up_per_s * (now - last) + 1e-12
            if target <= previous:
                assert s == target  # decreases immediate
        previous, last = s, now
