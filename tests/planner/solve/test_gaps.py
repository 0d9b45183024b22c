"""Legal gaps between consecutive tokens, and the fill paths that realize them."""

from __future__ import annotations

import pytest

from planner.domain.model import Bounds, StateVariable, Successor, TimelineRole, Value
from planner.errors import PlannerError
from planner.solve.gaps import FillStep, IntervalSet, TransitionGaps
from tests.planner.builders import agent, position


def test_interval_set_normalizes_and_merges_adjacent_integers() -> None:
    assert IntervalSet.of([(5, 7), (1, 2), (3, 3), (9, 8)]).intervals == ((1, 3), (5, 7))
    shifted = IntervalSet.of([(0, 0), (4, 5)]).shift(1, 2, limit=6)
    assert shifted.intervals == ((1, 2), (5, 6))
    assert shifted.contains(6) and not shifted.contains(3)


def test_agent_tasks_need_an_idle_of_at_least_one_between_them() -> None:
    gaps = TransitionGaps(agent("W", {"a": (2, 5), "b": (3, 3)}), 100, frozenset({"Idle"}))
    assert gaps.gaps("a", "b").is_interval(1, 100)
    assert gaps.gaps("a", "a").is_interval(1, 100)
    assert gaps.gaps("Idle", "a").intervals == ((0, 0),)  # only a direct transition
    assert gaps.fill_path("a", "b", 7) == (FillStep("Idle", 7),)
    assert gaps.fill_path("Idle", "a", 0) == ()


def test_without_filler_restriction_tasks_can_fill_gaps() -> None:
    closure = TransitionGaps(agent("W", {"a": (2, 5)}), 100)
    # Idle → a → Idle → a: a gap of 2 to 100 can pass through another task
    assert closure.gaps("Idle", "a").intervals == ((0, 0), (3, 100))


def test_location_busy_busy_needs_a_free_between() -> None:
    gaps = TransitionGaps(position("P"), 50, frozenset({"Free"}))
    assert gaps.gaps("Busy", "Busy").is_interval(1, 50)
    assert gaps.gaps("Free", "Busy").intervals == ((0, 0),)
    assert gaps.gaps("Busy", "Free").intervals == ((0, 0),)


def test_bounded_intermediate_values_give_non_convex_gaps() -> None:
    sv = StateVariable(
        "M",
        "tl",
        TimelineRole.PRIMITIVE,
        (
            Value("run", Bounds(1, 9), successors=(Successor("setup"),)),
            Value("setup", Bounds(3, 4), successors=(Successor("run"), Successor("setup"))),
        ),
        "MT",
    )
    gaps = TransitionGaps(sv, 20, frozenset({"setup"}))
    # one setup (3–4), two (6–8), three (9–12), then everything up to 20
    assert gaps.gaps("run", "run").intervals == ((3, 4), (6, 20))
    path = gaps.fill_path("run", "run", 7)
    assert [s.value for s in path] == ["setup", "setup"]
    assert sum(s.duration for s in path) == 7
    assert all(3 <= s.duration <= 4 for s in path)
    with pytest.raises(PlannerError, match="fills a gap of 5"):
        gaps.fill_path("run", "run", 5)


def test_unreachable_value_has_no_legal_gap() -> None:
    sv = StateVariable(
        "M",
        "tl",
        TimelineRole.PRIMITIVE,
        (Value("a", Bounds(1, 2)), Value("b", Bounds(1, 2), successors=(Successor("a"),))),
        "MT",
    )
    gaps = TransitionGaps(sv, 20)
    assert gaps.gaps("a", "b").empty
    assert gaps.gaps("b", "a").intervals == ((0, 0),)
