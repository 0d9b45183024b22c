"""The AND/OR candidate structure: alternatives, unification targets, markers, recursion."""

from __future__ import annotations

from planner.domain.model import RelationKind, TokenMarker
from planner.domain.plan import TokenKind
from planner.solve.expansion import expand
from tests.planner.builders import agent, build, fact, functional, goal, position, rel, rule, spec

K = RelationKind


def _cell(marker: tuple[TokenMarker, ...] = ()) -> tuple:
    goal_sv = functional("Goal", ["g", "job"])
    worker = agent("W", {"a": (2, 2), "b": (3, 3)})
    place = position("P")
    rules = [
        rule(goal_sv, "g", [spec("j1", goal_sv, "job"), spec("j2", goal_sv, "job")], []),
        rule(
            goal_sv,
            "job",
            [spec("d0", worker, "a"), spec("p", place, "Busy", *marker)],
            [rel(K.CONTAINS, None, "d0"), rel(K.DURING, "d0", "p")],
        ),
        rule(
            goal_sv,
            "job",
            [spec("d0", worker, "b"), spec("p", place, "Busy", *marker)],
            [rel(K.CONTAINS, None, "d0"), rel(K.DURING, "d0", "p")],
        ),
    ]
    return build(
        [goal_sv, worker, place], rules, [fact("f0", place, "Free"), goal("g0", goal_sv, "g")]
    )


def test_facts_come_first_then_goals_then_breadth_first_children() -> None:
    domain, problem = _cell()
    expansion = expand(domain, problem)
    kinds = [c.kind for c in expansion.candidates[:2]]
    assert kinds == [TokenKind.FACT, TokenKind.GOAL]
    g = expansion.candidates[1]
    assert [a.rule_id for a in g.alternatives] == ["Goal.g#0"]
    job = expansion.candidates[g.alternatives[0].children["j1"]]
    assert [a.rule_id for a in job.alternatives] == ["Goal.job#0", "Goal.job#1"]
    # 2 facts/goals + 2 jobs + 2 jobs × 2 alternatives × 2 tokens
    assert len(expansion.candidates) == 2 + 2 + 8


def test_busy_tokens_may_unify_within_compatible_choices_only() -> None:
    domain, problem = _cell()
    candidates = expand(domain, problem).candidates
    busy = [c for c in candidates if c.value == "Busy"]
    assert len(busy) == 4
    first_job_alt0, first_job_alt1 = busy[0], busy[1]
    # alternatives of one job exclude each other: never unified
    assert first_job_alt1.index not in first_job_alt0.merge_targets
    assert first_job_alt0.index not in first_job_alt1.merge_targets
    # a later candidate unifies with an earlier one (one canonical representative)
    assert busy[2].merge_targets == [busy[0].index, busy[1].index]
    assert busy[0].merge_targets == []


def test_force_expansion_removes_unification_targets() -> None:
    domain, problem = _cell((TokenMarker.FORCE_EXPANSION,))
    candidates = expand(domain, problem).candidates
    assert all(not c.merge_targets for c in candidates if c.value == "Busy")
    # the two jobs are unmarked: the second may unify with the first (PLATINUm semantics)
    jobs = [c for c in candidates if c.value == "job"]
    assert jobs[1].merge_targets == [jobs[0].index]


def test_force_unification_forbids_a_fresh_token() -> None:
    domain, problem = _cell((TokenMarker.FORCE_UNIFICATION,))
    candidates = expand(domain, problem).candidates
    busy = [c for c in candidates if c.value == "Busy"]
    assert all(not c.can_be_fresh for c in busy)
    assert all(c.merge_targets == [] for c in busy)  # only fresh-capable targets count


def test_duplicate_rules_count_as_one_alternative() -> None:
    goal_sv = functional("Goal", ["g"])
    worker = agent("W", {"a": (2, 2)})
    twin = rule(goal_sv, "g", [spec("d0", worker, "a")], [rel(K.CONTAINS, None, "d0")])
    domain, problem = build([goal_sv, worker], [twin, twin], [goal("g0", goal_sv, "g")])
    expansion = expand(domain, problem)
    assert len(expansion.candidates[0].alternatives) == 1
    assert expansion.duplicate_rules == [("Goal.g#1", "Goal.g#0")]


def test_recursive_rules_are_unrolled_a_bounded_number_of_times() -> None:
    goal_sv = functional("Goal", ["loop"])
    domain, problem = build(
        [goal_sv],
        [rule(goal_sv, "loop", [spec("again", goal_sv, "loop")], [rel(K.CONTAINS, None, "again")])],
        [goal("g0", goal_sv, "loop")],
    )
    expansion = expand(domain, problem, max_recursion=3)
    # the value occurs three times on the chain; the fourth occurrence is not expanded
    assert len(expansion.candidates) == 4
    assert expansion.truncated and expansion.truncated_rules == ["Goal.loop#0"]
    last = expansion.candidates[-1]
    assert not last.expanded and not last.can_be_fresh
    # the unexpanded one may still unify with an ancestor, closing the loop
    assert last.merge_targets == [0, 1, 2]


def test_expansion_stops_when_too_large() -> None:
    domain, problem = _cell()
    assert expand(domain, problem, max_candidates=5).too_large
