"""Repeated blocks of goals: found exactly, and tiled into a first plan the search builds on."""

from __future__ import annotations

from dataclasses import replace

import pytest

from planner.domain.model import Bounds, Problem, ProblemToken, ProblemTokenKind
from planner.solve.tiling import (
    BLOCK_MAX_SHARE,
    BLOCK_MIN_WORK,
    BLOCK_SHARE,
    block_share,
    repeated_block,
)


def _problem(values: list[str], **goal: object) -> Problem:
    facts = (
        ProblemToken("f0", ProblemTokenKind.FACT, "Worker", "tasks", "Idle", start=Bounds(0, 0)),
    )
    goals = tuple(
        ProblemToken(f"g{i}", ProblemTokenKind.GOAL, "Goal", "goals", v, **goal)  # type: ignore[arg-type]
        for i, v in enumerate(values)
    )
    return Problem("p", "d", facts + goals)


def test_the_shortest_repeated_block_is_found() -> None:
    assert repeated_block(_problem(["a", "b", "a", "b", "a", "b"])) == 2
    assert repeated_block(_problem(["a", "a", "a", "a"])) == 1
    assert repeated_block(_problem(["a", "b", "c", "a", "b", "c"])) == 3


def test_goals_that_do_not_repeat_whole_blocks_are_not_tiled() -> None:
    assert repeated_block(_problem(["a", "b", "a"])) is None
    assert repeated_block(_problem(["a", "b", "b", "a"])) is None
    assert repeated_block(_problem(["a"])) is None


def test_goals_tied_to_absolute_times_are_not_tiled() -> None:
    assert repeated_block(_problem(["a", "a"], end=Bounds(0, 100))) is None
    assert repeated_block(_problem(["a", "a"], start=Bounds(10, None))) is None
    late_fact = _problem(["a", "a"])
    fact = replace(late_fact.tokens[0], start=Bounds(5, 5))
    assert repeated_block(replace(late_fact, tokens=(fact, *late_fact.tokens[1:]))) is None


def test_the_block_gets_the_work_its_plan_needs_but_leaves_some_to_the_periodic_step() -> None:
    assert block_share(10.0) == BLOCK_SHARE  # long limits: the usual share is ≥ 1 unit
    assert block_share(1.44) * 1.44 == pytest.approx(BLOCK_MIN_WORK)  # a 10 s limit
    assert block_share(0.5) == BLOCK_MAX_SHARE  # too little for the block: most of it, not all
