"""The dispatcher: random executions of DC networks never violate a constraint; bad inputs raise."""

from __future__ import annotations

import math
import random

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from planner.temporal import (
    Dispatcher,
    DispatchError,
    NotControllableError,
    ObservationOutOfBoundsError,
    TemporalNetwork,
    check_dynamic_controllability,
)
from tests.planner.temporal.brute_force import Spec
from tests.planner.temporal.strategies import network_of, specs


def run(
    net: TemporalNetwork, rng: random.Random, *, step: float, eagerness: float, until: float = 100
) -> dict:
    """Execute `net` on a clock of `step`; nature draws durations, the executive picks at random.

    The executive executes a random enabled point with probability `eagerness` at each instant,
    and always a point whose window closes now.
    """
    result = check_dynamic_controllability(net)
    assert result.network is not None
    dispatcher = Dispatcher(result.network)
    durations = {}
    for link in net.contingents:
        raw = rng.choice([link.lower, link.upper, rng.uniform(link.lower, link.upper)])
        durations[link.target] = min(max(round(raw / step) * step, link.lower), link.upper)
    now = 0.0
    while not dispatcher.finished:
        assert now <= until, f"stuck: {dict(dispatcher.executed)}"
        for end in dispatcher.awaited():
            link = net.contingent_ending_at(end)
            assert link is not None
            if dispatcher.executed[link.source] + durations[end] <= now + 1e-9:
                dispatcher.observe(end, now)
        while enabled := dispatcher.enabled(now):
            due = [p for p in enabled if dispatcher.window(p)[1] <= now + 1e-9]
            if due:
                dispatcher.execute(due[0], now)
            elif rng.random() < eagerness:
                dispatcher.execute(rng.choice(enabled), now)
            else:
                break
        assert dispatcher.next_deadline() >= now
        now += step
    return dict(dispatcher.executed)


@pytest.mark.slow
@settings(
    max_examples=300,
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)
@given(specs(), st.randoms(use_true_random=False), st.sampled_from([1.0, 0.5]), st.floats(0.1, 1))
def test_random_executions_of_dc_networks_meet_every_constraint(
    spec: Spec, rng: random.Random, step: float, eagerness: float
) -> None:
    net = network_of(spec)
    assume(check_dynamic_controllability(net).controllable)
    times = run(net, rng, step=step, eagerness=eagerness)
    for c in net.constraints:
        assert c.lower - 1e-9 <= times[c.target] - times[c.source] <= c.upper + 1e-9, (c, times)
    for link in net.contingents:
        assert link.lower - 1e-9 <= times[link.target] - times[link.source] <= link.upper + 1e-9


def person_then_robot() -> TemporalNetwork:
    net = TemporalNetwork()
    net.add_constraint("origin", "human", 0, 5)
    net.add_contingent("human", "human_end", 4, 9)
    net.add_constraint("human_end", "robot", 0, 2)  # the robot reacts within 2
    return net


def test_enabled_points_windows_and_reaction_to_an_observed_end() -> None:
    dispatcher = Dispatcher(person_then_robot())
    assert dispatcher.enabled(0) == ["origin", "human"]  # human may start with the origin
    dispatcher.execute("origin", 0)
    assert dispatcher.window("human") == (0, 5)
    dispatcher.execute("human", 1)
    assert dispatcher.awaited() == ["human_end"]
    assert dispatcher.enabled(3) == []  # the robot waits for the person
    dispatcher.observe("human_end", 7.5)
    assert dispatcher.window("robot") == (7.5, 9.5)
    assert dispatcher.enabled(8) == ["robot"]
    dispatcher.execute("robot", 8)
    assert dispatcher.finished


def test_an_observation_outside_its_bounds_raises_for_replanning() -> None:
    dispatcher = Dispatcher(person_then_robot())
    dispatcher.execute("origin", 0)
    dispatcher.execute("human", 0)
    with pytest.raises(ObservationOutOfBoundsError) as raised:
        dispatcher.observe("human_end", 12)
    error = raised.value
    assert (error.point, error.time, error.earliest, error.latest) == ("human_end", 12, 4, 9)
    assert "replan" in str(error)
    with pytest.raises(ObservationOutOfBoundsError):
        dispatcher.observe("human_end", 3)


def test_waits_hold_a_point_back_until_the_contingent_end_or_the_delay() -> None:
    net = TemporalNetwork()
    net.add_contingent("A", "C", 1, 10)
    net.add_constraint("B", "C", -math.inf, 2)
    net.add_constraint("C", "B", -math.inf, 1)
    dispatcher = Dispatcher(net)
    dispatcher.execute("A", 0)
    assert dispatcher.window("B")[0] == 8 and dispatcher.enabled(7) == []
    assert dispatcher.enabled(8) == ["B"]
    dispatcher.observe("C", 4)  # the person finished early: B may go now
    assert dispatcher.enabled(4) == ["B"]


@pytest.mark.parametrize(
    ("action", "message"),
    [
        (lambda d: d.execute("human_end", 1), "observed"),
        (lambda d: d.observe("robot", 1), "controllable"),
        (lambda d: d.observe("human_end", 1), "before its activation"),
        (lambda d: d.execute("robot", 0), "must happen first"),
        (lambda d: d.execute("nobody", 0), "unknown time point"),
        (lambda d: d.execute("human", 9), "window closed at 5"),
    ],
)
def test_wrong_events_are_refused_with_the_reason(action, message: str) -> None:
    dispatcher = Dispatcher(person_then_robot())
    dispatcher.execute("origin", 0)
    with pytest.raises(DispatchError, match=message):
        action(dispatcher)


def test_time_runs_forward() -> None:
    dispatcher = Dispatcher(person_then_robot())
    dispatcher.execute("origin", 3)
    with pytest.raises(DispatchError, match="time runs forward"):
        dispatcher.execute("human", 2)


def test_a_network_that_is_not_dc_is_refused() -> None:
    net = TemporalNetwork()
    net.add_contingent("A", "C", 1, 3)
    net.add_constraint("X", "C", 1, 2)
    with pytest.raises(NotControllableError, match="not dynamically controllable"):
        Dispatcher(net)
