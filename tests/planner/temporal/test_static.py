"""Pseudo and strong controllability: textbook cases and agreement with the brute force."""

from __future__ import annotations

import math

import pytest
from hypothesis import HealthCheck, event, given, settings

from planner.temporal import (
    Controllability,
    TemporalNetwork,
    check_pseudo_controllability,
    check_strong_controllability,
    classify,
)
from tests.planner.temporal.brute_force import Spec, strongly_controllable
from tests.planner.temporal.strategies import network_of, specs


def test_squeezed_contingent_link_is_named_with_its_propagated_bounds() -> None:
    net = TemporalNetwork()
    net.add_contingent("start", "end", 10, 20)  # a person's task
    net.add_constraint("start", "robot", 0, 5)
    net.add_constraint("end", "robot", -12, 0)  # the robot within 12 before the person ends
    result = check_pseudo_controllability(net)
    assert not result.controllable and result.kind is Controllability.PSEUDO
    assert [(c.source, c.target) for c in result.contingents] == [("start", "end")]
    assert "squeezed to [10, 17]" in result.explanation


def test_inconsistent_network_is_not_pseudo_controllable() -> None:
    net = TemporalNetwork()
    net.add_constraint("a", "b", 3, 4)
    net.add_constraint("b", "a", 0, 1)
    result = check_pseudo_controllability(net)
    assert not result.controllable and "contradict" in result.explanation


def test_strong_schedule_works_for_every_duration() -> None:
    net = TemporalNetwork()
    net.add_constraint("origin", "human", 0, math.inf)
    net.add_contingent("human", "human_end", 4, 9)
    net.add_constraint("human_end", "robot", 1, math.inf)  # the robot goes after the person
    net.add_constraint("origin", "robot", 0, 15)
    result = check_strong_controllability(net)
    assert result.controllable and result.schedule is not None
    schedule = dict(result.schedule)
    assert schedule == {"origin": 0, "human": 0, "robot": 10}
    for duration in range(4, 10):
        assert schedule["robot"] - (schedule["human"] + duration) >= 1
    assert classify(net) is Controllability.STRONG


def test_not_strong_names_the_constraint_and_its_contingent_link() -> None:
    net = TemporalNetwork()
    net.add_contingent("A", "C", 1, 3)
    net.add_constraint("C", "X", 0, 1)
    result = check_strong_controllability(net)
    assert not result.controllable
    assert [(c.source, c.target) for c in result.contingents] == [("A", "C")]
    assert "X - C ∈ [0, 1] for every duration of A→C" in result.explanation


def test_schedule_without_origin_starts_at_zero() -> None:
    net = TemporalNetwork()
    net.add_constraint("a", "b", 2, 5)
    net.add_contingent("b", "c", 1, 2)
    net.add_constraint("c", "d", 0, 10)
    result = check_strong_controllability(net)
    assert result.schedule == {"a": 0, "b": 2, "d": 4}


@pytest.mark.parametrize("upper", [1, 2, 3])
def test_two_chained_links_widen_the_required_window(upper: int) -> None:
    # X must come within [0, upper] after the end of two chained tasks of total spread 2.
    net = TemporalNetwork()
    net.add_contingent("A", "B", 1, 2)
    net.add_contingent("B", "C", 1, 2)
    net.add_constraint("C", "X", 0, upper)
    # SC needs one x with 0 <= x - (d1 + d2) <= upper for all d1 + d2 in [2, 4]: upper >= 2.
    assert check_strong_controllability(net).controllable == (upper >= 2)


@pytest.mark.slow
@settings(
    max_examples=500,
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow],
)
@given(specs())
def test_sc_agrees_with_the_brute_force_enumeration(spec: Spec) -> None:
    expected = strongly_controllable(spec)
    event(f"strongly controllable: {expected}")
    result = check_strong_controllability(network_of(spec))
    assert result.controllable == expected, (spec, result.explanation)
