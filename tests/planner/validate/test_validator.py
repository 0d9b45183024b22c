"""The independent validator rejects deliberately broken plans, each with a precise violation."""

from __future__ import annotations

from dataclasses import replace

import pytest

from planner.domain.model import Domain, Problem, RelationKind
from planner.domain.plan import (
    NetworkConstraint,
    Plan,
    PlanStatus,
    PlanTimeline,
    PlanToken,
    TokenKind,
)
from planner.examples import lus_domain
from planner.solve import solve
from planner.validate import ViolationKind, validate_plan
from tests.planner.builders import U, agent, build, fact, functional, goal, rel, rule, spec

K = RelationKind


@pytest.fixture(scope="module")
def cell() -> tuple[Domain, Problem, Plan]:
    """A worker task BEFORE a robot task, then another worker task: solved and valid."""
    goal_sv = functional("Goal", ["g"])
    worker = agent("W", {"prep": (4, 10), "check": (2, 6)}, controllability=U)
    robot = agent("R", {"weld": (5, 5)})
    rules = [
        rule(
            goal_sv,
            "g",
            [spec("a", worker, "prep"), spec("b", robot, "weld"), spec("c", worker, "check")],
            [rel(K.BEFORE, "a", "b"), rel(K.BEFORE, "b", "c"), rel(K.CONTAINS, None, "a")],
        )
    ]
    domain, problem = build(
        [goal_sv, worker, robot],
        rules,
        [fact("f0", worker, "Idle"), fact("f1", robot, "Idle"), goal("g0", goal_sv, "g")],
    )
    plan = solve(domain, problem)
    assert plan.status is PlanStatus.OPTIMAL
    return domain, problem, plan


def _value(plan: Plan, value: str) -> PlanToken:
    return next(t for t in plan.tokens() if t.value == value)


def _edit(plan: Plan, token_id: str, **changes: object) -> Plan:
    timelines = tuple(
        PlanTimeline(
            t.component,
            t.timeline,
            t.role,
            tuple(replace(x, **changes) if x.id == token_id else x for x in t.tokens),  # type: ignore[arg-type]
        )
        for t in plan.timelines
    )
    return replace(plan, timelines=timelines)


def _drop(plan: Plan, token_id: str) -> Plan:
    timelines = tuple(
        PlanTimeline(
            t.component, t.timeline, t.role, tuple(x for x in t.tokens if x.id != token_id)
        )
        for t in plan.timelines
    )
    return replace(plan, timelines=timelines)


def test_the_solved_plan_is_valid(cell: tuple[Domain, Problem, Plan]) -> None:
    domain, problem, plan = cell
    report = validate_plan(domain, problem, plan)
    assert report.valid, report.violations
    assert report.checked_relations == 3
    assert report.summary().startswith("valid")


def test_a_plan_read_back_from_json_is_still_valid(cell: tuple[Domain, Problem, Plan]) -> None:
    domain, problem, plan = cell
    assert validate_plan(domain, problem, Plan.from_json(plan.to_json())).valid


def test_overlap_on_a_unary_timeline_is_found(cell: tuple[Domain, Problem, Plan]) -> None:
    domain, problem, plan = cell
    prep, check = _value(plan, "prep"), _value(plan, "check")
    # move `check` back onto `prep` on the worker's timeline
    broken = _edit(
        plan,
        check.id,
        scheduled_start=prep.scheduled_start + 1,
        scheduled_end=prep.scheduled_start + 1 + (check.scheduled_end - check.scheduled_start),
    )
    overlaps = validate_plan(domain, problem, broken).of_kind(ViolationKind.OVERLAP)
    assert overlaps, "an overlap on W must be reported"
    message = overlaps[0].message
    assert "W is unary" in message and prep.id in message and check.id in message


def test_a_missing_decomposition_token_is_found(cell: tuple[Domain, Problem, Plan]) -> None:
    domain, problem, plan = cell
    weld = _value(plan, "weld")
    violations = validate_plan(domain, problem, _drop(plan, weld.id)).of_kind(
        ViolationKind.MISSING_TOKEN
    )
    assert len(violations) == 1
    assert violations[0].rule == "Goal.g#0" and violations[0].token == "g0"
    assert "needs token b (R.weld)" in violations[0].message


def test_a_violated_before_is_found_with_its_numbers(cell: tuple[Domain, Problem, Plan]) -> None:
    domain, problem, plan = cell
    prep, weld = _value(plan, "prep"), _value(plan, "weld")
    early = prep.scheduled_end - 2  # the robot starts 2 before the worker's task ends
    broken = _edit(plan, weld.id, scheduled_start=early, scheduled_end=early + 5)
    relations = validate_plan(domain, problem, broken).of_kind(ViolationKind.RELATION)
    assert len(relations) == 1
    violation = relations[0]
    assert violation.relation is not None and "BEFORE" in violation.relation
    assert f"{prep.id}.end → {weld.id}.start is -2, not in [0, +INF]" in violation.message


def test_a_squeezed_contingent_duration_is_found(cell: tuple[Domain, Problem, Plan]) -> None:
    domain, problem, plan = cell
    prep = _value(plan, "prep")
    assert plan.network is not None
    squeeze = NetworkConstraint(prep.start_point, prep.end_point, 4, 7, "a deadline on prep")
    network = replace(plan.network, constraints=(*plan.network.constraints, squeeze))
    contingent = validate_plan(domain, problem, replace(plan, network=network)).of_kind(
        ViolationKind.CONTINGENT
    )
    assert len(contingent) == 1
    assert "squeezes its contingent duration [4, 10] to [4, 7]" in contingent[0].message


def test_a_network_without_the_order_is_not_enforced(cell: tuple[Domain, Problem, Plan]) -> None:
    domain, problem, plan = cell
    assert plan.network is not None
    kept = tuple(c for c in plan.network.constraints if not c.reason.startswith(("order", "g0")))
    broken = replace(plan, network=replace(plan.network, constraints=kept))
    report = validate_plan(domain, problem, broken)
    kinds = {v.kind for v in report.violations}
    assert ViolationKind.NOT_ENFORCED in kinds
    assert any("W is unary, but the network lets" in v.message for v in report.violations)


def test_a_wrong_rule_a_bad_transition_and_the_horizon_are_found(
    cell: tuple[Domain, Problem, Plan],
) -> None:
    domain, problem, plan = cell
    wrong_rule = _edit(plan, "g0", rule="Goal.g#7")
    assert validate_plan(domain, problem, wrong_rule).of_kind(ViolationKind.MISSING_RULE)
    prep = _value(plan, "prep")
    # drop the Idle that separates prep from what follows and glue the next token to it
    fills = [t for t in plan.timeline("W").tokens if t.kind is TokenKind.FILL]
    glued = _drop(plan, fills[0].id)
    nxt = next(t for t in glued.timeline("W").tokens if t.scheduled_start >= prep.scheduled_end)
    glued = _edit(
        glued,
        nxt.id,
        scheduled_start=prep.scheduled_end,
        scheduled_end=prep.scheduled_end + (nxt.scheduled_end - nxt.scheduled_start),
    )
    transitions = validate_plan(domain, problem, glued).of_kind(ViolationKind.TRANSITION)
    assert any("is not a successor of prep" in v.message for v in transitions)
    late = _edit(plan, prep.id, scheduled_end=500)
    assert validate_plan(domain, problem, late).of_kind(ViolationKind.HORIZON)


def test_a_plan_without_tokens_is_reported_as_such(cell: tuple[Domain, Problem, Plan]) -> None:
    domain, problem, _ = cell
    empty = Plan(domain.name, problem.name, PlanStatus.INFEASIBLE, "makespan", 0, 100)
    (violation,) = validate_plan(domain, problem, empty).violations
    assert violation.kind is ViolationKind.NO_PLAN


def test_case_study_plans_validate() -> None:
    domain, problem = lus_domain(2)
    plan = solve(domain, problem)
    report = validate_plan(domain, problem, plan)
    assert report.valid, report.violations[:3]
