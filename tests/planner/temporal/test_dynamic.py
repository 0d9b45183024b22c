"""Dynamic controllability: textbook networks, witnesses, and agreement with the brute force."""

from __future__ import annotations

import math

import pytest
from hypothesis import HealthCheck, event, given, settings

from planner.temporal import (
    Controllability,
    EdgeKind,
    TemporalNetwork,
    check_dynamic_controllability,
    check_pseudo_controllability,
    check_strong_controllability,
    classify,
)
from tests.planner.temporal.brute_force import Spec, dynamically_controllable
from tests.planner.temporal.strategies import network_of, specs


def reacting_to_the_end() -> TemporalNetwork:
    """DC, not SC: X must follow the person's end C within 1, so X waits and reacts."""
    net = TemporalNetwork()
    net.add_contingent("A", "C", 1, 3)
    net.add_constraint("C", "X", 0, 1)
    return net


def before_the_end() -> TemporalNetwork:
    """Pseudo-controllable, not DC: X must precede C by 1–2, but C's time is unknown then."""
    net = TemporalNetwork()
    net.add_contingent("A", "C", 1, 3)
    net.add_constraint("X", "C", 1, 2)
    return net


def morris_wait_example() -> TemporalNetwork:
    """DC only with a wait: B ∈ [C − 2, C + 1], so B waits for C or till A + 8 (Morris pattern)."""
    net = TemporalNetwork()
    net.add_contingent("A", "C", 1, 10)
    net.add_constraint("B", "C", -math.inf, 2)  # C at most 2 after B
    net.add_constraint("C", "B", -math.inf, 1)  # B at most 1 after C
    return net


def squeezed() -> TemporalNetwork:
    """Not even pseudo-controllable: a deadline 5 after A cuts the person's [2, 8]."""
    net = TemporalNetwork()
    net.add_contingent("A", "C", 2, 8)
    net.add_constraint("A", "C", 0, 5)
    return net


def test_reacting_to_an_observed_end_is_dynamic_not_strong() -> None:
    net = reacting_to_the_end()
    assert check_dynamic_controllability(net).controllable
    assert not check_strong_controllability(net).controllable
    assert classify(net) is Controllability.DYNAMIC


def test_pseudo_controllable_but_not_dynamic_names_the_contingent_link() -> None:
    net = before_the_end()
    result = check_dynamic_controllability(net)
    assert not result.controllable
    assert result.kind is Controllability.DYNAMIC
    assert [(c.source, c.target) for c in result.contingents] == [("A", "C")]
    assert sum(edge.weight for edge in result.witness) < 0
    assert result.witness[0].source == result.witness[-1].target  # a cycle
    assert "A→C" in result.explanation
    assert check_pseudo_controllability(net).controllable
    assert classify(net) is Controllability.PSEUDO


def test_a_wait_makes_morris_example_dynamic_and_the_wait_is_reported() -> None:
    result = check_dynamic_controllability(morris_wait_example())
    assert result.controllable and result.network is not None
    waits = {(w.point, w.activation, w.contingent): w.delay for w in result.network.waits}
    assert waits[("B", "A", "C")] == 8
    assert classify(morris_wait_example()) is Controllability.DYNAMIC


def test_a_squeezed_link_is_classified_none() -> None:
    net = squeezed()
    assert not check_dynamic_controllability(net).controllable
    assert not check_pseudo_controllability(net).controllable
    assert classify(net) is Controllability.NONE


def test_an_inconsistent_network_is_not_dynamically_controllable() -> None:
    net = TemporalNetwork()
    net.add_constraint("a", "b", 5, 10)
    net.add_constraint("b", "a", 0, 10)
    result = check_dynamic_controllability(net)
    assert not result.controllable
    assert "requirements contradict" in result.explanation
    assert all(edge.kind is EdgeKind.REQUIREMENT for edge in result.witness)


def test_no_contingent_link_means_dynamic_iff_consistent() -> None:
    net = TemporalNetwork()
    net.add_constraint("a", "b", 1, 3)
    net.add_constraint("b", "c", 1, 3)
    net.add_constraint("a", "c", 0, 4)
    assert check_dynamic_controllability(net).controllable
    assert classify(net) is Controllability.STRONG


def test_cross_links_of_two_people_morris_2014_figure() -> None:
    # Two contingent links whose ends must stay within 1 of each other: the second person
    # starting 2 after the first cannot be synchronised whatever either does.
    net = TemporalNetwork()
    net.add_contingent("A1", "C1", 1, 5)
    net.add_contingent("A2", "C2", 1, 5)
    net.add_constraint("A1", "A2", 0, 0)
    net.add_constraint("C1", "C2", -1, 1)
    result = check_dynamic_controllability(net)
    assert not result.controllable
    assert {(c.source, c.target) for c in result.contingents} == {("A1", "C1"), ("A2", "C2")}


def test_chained_contingent_links_are_dc_when_the_follower_reacts() -> None:
    net = TemporalNetwork()
    net.add_contingent("A", "C1", 1, 3)
    net.add_contingent("C1", "C2", 2, 4)  # the person's second task starts when the first ends
    net.add_constraint("C2", "R", 0, 1)  # the robot follows within 1
    net.add_constraint("A", "R", 0, 10)
    assert classify(net) is Controllability.DYNAMIC


def test_a_long_chain_is_processed_without_recursion_limits() -> None:
    net = TemporalNetwork()
    previous = "s0"
    for k in range(1, 1200):
        net.add_constraint(previous, f"s{k}", 1, 2)
        previous = f"s{k}"
    assert check_dynamic_controllability(net).controllable


@pytest.mark.slow
@settings(
    max_examples=500,
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow],
)
@given(specs())
def test_dc_agrees_with_the_brute_force_game(spec: Spec) -> None:
    expected = dynamically_controllable(spec)
    event(f"dynamically controllable: {expected}")
    result = check_dynamic_controllability(network_of(spec))
    assert result.controllable == expected, (spec, result.explanation)
    if not expected:  # the witness is a closed walk of negative length
        witness = result.witness
        assert sum(edge.weight for edge in witness) < 0
        assert all(
            a.target == b.source for a, b in zip(witness, witness[1:] + witness[:1], strict=True)
        )
