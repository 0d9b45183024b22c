"""Each supported relation means exactly its DDL distance constraints (DDL.md §1.3).

One domain per relation: a goal whose rule asks for token `a` (exactly 2 long) on one primitive
timeline and token `b` (3 to 6 long) on another, related by the relation under test. The optimal
makespan is worked out by hand for each; the independent validator must accept the plan.
"""

from __future__ import annotations

import pytest

from planner.domain.model import RelationKind
from planner.domain.plan import PlanStatus
from planner.solve import SolveOptions, solve
from planner.validate import validate_plan
from tests.planner.builders import build, free_timeline, functional, goal, rel, rule, spec

K = RelationKind
CASES = [
    # (kind, source, target, bounds, optimal makespan or None if infeasible, why)
    (K.MEETS, "a", "b", (), 5, "b starts when a ends: 2 + 3"),
    (K.MET_BY, "a", "b", (), 5, "a starts when b ends: 3 + 2"),
    (K.BEFORE, "a", "b", ((3, 4),), 8, "b starts 3 after a: 2 + 3 + 3"),
    (K.AFTER, "a", "b", ((3, 4),), 8, "a starts 3 after b: 3 + 3 + 2"),
    (K.EQUALS, "a", "b", (), None, "a lasts 2, b at least 3: they cannot coincide"),
    (K.CONTAINS, "a", "b", ((1, 2), (1, 3)), None, "a (2 long) cannot hold b with margins"),
    (K.CONTAINS, "b", "a", ((1, 2), (1, 3)), 4, "b holds a with 1 before and 1 after: 1+2+1"),
    (K.DURING, "a", "b", ((1, 2), (1, 3)), 4, "a during b, 1 after its start, 1 before its end"),
    (K.STARTS_DURING, "a", "b", ((1, 2), (1, 3)), 3, "a starts 1 into b; b (≥ 3) ends by a.s+3"),
    (K.ENDS_DURING, "a", "b", ((1, 2), (1, 3)), 3, "a ends 2 into b, b ends 1 later"),
    (K.START_START, "a", "b", ((4, 5),), 7, "b starts 4 after a starts: 4 + 3"),
    (K.END_END, "a", "b", ((4, 5),), 6, "b ends 4 after a ends: 2 + 4"),
]


@pytest.mark.parametrize("case", CASES, ids=lambda c: f"{c[1]} {c[0].value} {c[2]}")
def test_relation_semantics(
    case: tuple[RelationKind, str, str, tuple[tuple[int, int | None], ...], int | None, str],
) -> None:
    kind, source, target, bounds, expected, why = case
    goal_sv = functional("Goal", ["g"])
    left = free_timeline("A", {"x": (2, 2)})
    right = free_timeline("B", {"y": (3, 6)})
    domain, problem = build(
        [goal_sv, left, right],
        [
            rule(
                goal_sv,
                "g",
                [spec("a", left, "x"), spec("b", right, "y")],
                [rel(kind, source, target, *bounds)],
            )
        ],
        [goal("g0", goal_sv, "g")],
        horizon=50,
    )
    plan = solve(domain, problem, options=SolveOptions(time_limit=10))
    if expected is None:
        assert plan.status is PlanStatus.INFEASIBLE, why
        return
    assert plan.status is PlanStatus.OPTIMAL, why
    assert plan.metrics.makespan == expected, why
    report = validate_plan(domain, problem, plan)
    assert report.valid, report.violations


def test_relation_from_the_trigger_constrains_the_trigger_token() -> None:
    goal_sv = functional("Goal", ["g"])
    left = free_timeline("A", {"x": (2, 2)})
    domain, problem = build(
        [goal_sv, left],
        [rule(goal_sv, "g", [spec("a", left, "x")], [rel(K.BEFORE, None, "a", (5, 5))])],
        [goal("g0", goal_sv, "g")],
        horizon=50,
    )
    plan = solve(domain, problem)
    g0, a = plan.token("g0"), next(t for t in plan.tokens() if t.value == "x")
    assert a.scheduled_start - g0.scheduled_end == 5
    assert plan.metrics.makespan == 1 + 5 + 2
