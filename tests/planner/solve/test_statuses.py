"""Statuses tell unsupported, infeasible, timeout, feasible, optimal and not controllable apart."""

from __future__ import annotations

import pytest

from planner.domain.errors import DomainError
from planner.domain.model import (
    Bounds,
    ParameterConstraint,
    ParameterOperator,
    Problem,
    RelationKind,
    StateVariable,
    Successor,
    SynchronizationRule,
    TemporalRelation,
    TimelineRole,
    TokenMarker,
    TokenSpec,
    Value,
)
from planner.domain.plan import Guarantee, PlanMetrics, PlanStatus
from planner.examples import assignment_family
from planner.solve import SolveOptions, solve
from planner.solve.synthesize import schedule_makespan_as_objective
from tests.planner.builders import U, agent, build, fact, functional, goal, rel, rule, spec

K = RelationKind


def test_unsupported_relations_and_parameters_are_listed_precisely() -> None:
    goal_sv = functional("Goal", ["g"])
    worker = StateVariable(
        "W",
        "tasks",
        TimelineRole.PRIMITIVE,
        (
            Value("Idle", Bounds(1, None), successors=(Successor("pick"),)),
            Value(
                "pick",
                Bounds(1, 5),
                successors=(Successor("Idle"),),
                parameter_types=("holes",),
                parameter_variables=("?h",),
            ),
        ),
        "WT",
    )
    bad = SynchronizationRule(
        "Goal",
        "tl",
        "g",
        (TokenSpec("d0", "W", "tasks", "pick", arguments=("?x",)),),
        (TemporalRelation(K.OVERLAPS, None, "d0", (Bounds(0, None),)),),
        parameter_constraints=(ParameterConstraint("?x", ParameterOperator.EQ, "h1"),),
    )
    domain, problem = build([goal_sv, worker], [bad], [goal("g0", goal_sv, "g")])
    plan = solve(domain, problem)
    assert plan.status is PlanStatus.UNSUPPORTED
    elements = {u.element for u in plan.unsupported}
    assert elements == {
        "value W.pick",
        "rule Goal.g#0",
        "token d0 of rule Goal.g#0",
        "relation trigger OVERLAPS d0 of rule Goal.g#0",
    }
    reasons = " ".join(u.reason for u in plan.unsupported)
    assert "Unknown temporal relation" in reasons and "parameter" in reasons
    assert not plan.timelines


def test_unreachable_unsupported_rules_do_not_matter() -> None:
    goal_sv = functional("Goal", ["g", "unused"])
    worker = agent("W", {"a": (2, 2)})
    rules = [
        rule(goal_sv, "g", [spec("x", worker, "a")], [rel(K.CONTAINS, None, "x")]),
        SynchronizationRule(
            "Goal",
            "tl",
            "unused",
            (TokenSpec("d0", "W", "tasks", "a"),),
            (TemporalRelation(K.OVERLAPS, None, "d0", (Bounds(0, None),)),),
        ),
    ]
    domain, problem = build([goal_sv, worker], rules, [goal("g0", goal_sv, "g")])
    assert solve(domain, problem).status is PlanStatus.OPTIMAL


def test_a_problem_naming_an_unknown_value_is_an_input_error() -> None:
    goal_sv = functional("Goal", ["g"])
    domain, _ = build([goal_sv], [], [goal("g0", goal_sv, "g")])
    wrong = Problem("P", "T", (goal("g0", functional("Goal", ["nope"]), "nope"),))
    with pytest.raises(DomainError, match="nope"):
        solve(domain, wrong)


def test_infeasible_is_proven_and_says_so() -> None:
    goal_sv = functional("Goal", ["g"])
    worker = agent("W", {"a": (30, 30)})
    rules = [rule(goal_sv, "g", [spec("x", worker, "a")], [rel(K.CONTAINS, None, "x")])]
    domain, problem = build([goal_sv, worker], rules, [goal("g0", goal_sv, "g")], horizon=20)
    plan = solve(domain, problem)
    assert plan.status is PlanStatus.INFEASIBLE
    assert plan.guarantee is Guarantee.NONE and plan.network is None


def test_recursion_that_cannot_close_within_the_unrolling_is_unsupported() -> None:
    goal_sv = functional("Goal", ["loop"])
    worker = agent("W", {"a": (2, 2)})
    # each loop needs a fresh loop strictly after it: it never terminates
    rules = [
        rule(
            goal_sv,
            "loop",
            [spec("again", goal_sv, "loop", TokenMarker.FORCE_EXPANSION), spec("x", worker, "a")],
            [rel(K.BEFORE, None, "again"), rel(K.CONTAINS, None, "x")],
        )
    ]
    domain, problem = build([goal_sv, worker], rules, [goal("g0", goal_sv, "loop")])
    plan = solve(domain, problem)
    assert plan.status is PlanStatus.UNSUPPORTED
    assert plan.unsupported[0].element == "rule Goal.loop#0"
    assert "recursive" in plan.unsupported[0].reason


def test_a_tiny_time_limit_gives_timeout_or_a_bounded_plan() -> None:
    domain, problem = assignment_family(100, seed=3)
    plan = solve(domain, problem, options=SolveOptions(time_limit=0.05))
    assert plan.status in (PlanStatus.TIMEOUT, PlanStatus.FEASIBLE)
    if plan.status is PlanStatus.TIMEOUT:
        assert not plan.timelines and plan.metrics.objective is None
    else:
        assert plan.metrics.bound is not None and plan.metrics.gap is not None


def test_a_squeezed_contingent_duration_is_not_controllable_with_the_reason() -> None:
    goal_sv = functional("Goal", ["g"], duration=Bounds(1, 12))
    worker = agent("W", {"a": (5, 15)}, controllability=U, nominal={"a": 8})
    rules = [rule(goal_sv, "g", [spec("x", worker, "a")], [rel(K.CONTAINS, None, "x")])]
    domain, problem = build([goal_sv, worker], rules, [goal("g0", goal_sv, "g")])
    plan = solve(domain, problem)
    assert plan.status is PlanStatus.NOT_CONTROLLABLE
    assert plan.guarantee is Guarantee.NONE
    assert "squeezed" in plan.guarantee_reason and "[5, 15]" in plan.guarantee_reason
    assert plan.timelines  # the plan is still there, for inspection


def test_an_uncontrollable_choice_is_repaired_with_worst_case_durations() -> None:
    goal_sv = functional("Goal", ["g"])
    worker = agent("W", {"quick": (2, 20)}, controllability=U, nominal={"quick": 3})
    robot = agent("R", {"steady": (8, 8)})
    rules = [
        rule(goal_sv, "g", [spec("x", worker, "quick")], [rel(K.CONTAINS, None, "x")]),
        rule(goal_sv, "g", [spec("x", robot, "steady")], [rel(K.CONTAINS, None, "x")]),
    ]
    domain, problem = build(
        [goal_sv, worker, robot],
        rules,
        [fact("f0", worker, "Idle"), fact("f1", robot, "Idle"), goal("g0", goal_sv, "g")],
        horizon=15,
    )
    plan = solve(domain, problem)
    # nominally the worker is faster (3 < 8), but starting at 1 may end at 1 + 15 > 15
    assert plan.status is PlanStatus.FEASIBLE
    assert plan.token("g0").rule == "Goal.g#1"
    assert any("repaired" in note for note in plan.notes)
    unrepaired = solve(domain, problem, options=SolveOptions(repair=False))
    assert unrepaired.status is PlanStatus.NOT_CONTROLLABLE


def test_a_hand_over_needs_reaction_so_the_guarantee_is_dynamic_not_strong() -> None:
    goal_sv = functional("Goal", ["g"])
    worker = agent("W", {"give": (3, 9)}, controllability=U, nominal={"give": 5})
    robot = agent("R", {"take": (2, 2)})
    rules = [
        rule(
            goal_sv,
            "g",
            [spec("x", worker, "give"), spec("y", robot, "take")],
            [rel(K.BEFORE, "x", "y", (0, 3))],  # the robot takes over within 3 of the end
        )
    ]
    domain, problem = build([goal_sv, worker, robot], rules, [goal("g0", goal_sv, "g")])
    plan = solve(domain, problem)
    assert plan.status is PlanStatus.OPTIMAL
    assert plan.guarantee is Guarantee.DYNAMIC
    assert "not strongly controllable" in plan.guarantee_reason


def test_a_schedule_that_ends_sooner_than_the_solver_said_gives_the_objective_and_the_gap() -> None:
    solver_said = PlanMetrics(makespan=2772, objective=2777.0, bound=2342.0, gap=435 / 2777)
    agreed = schedule_makespan_as_objective(solver_said)
    assert agreed.objective == 2772.0 and agreed.bound == 2342.0
    assert agreed.gap == pytest.approx(430 / 2772)
    as_said = PlanMetrics(makespan=416, objective=416.0, bound=416.0, gap=0.0)
    assert schedule_makespan_as_objective(as_said) == as_said


def test_every_solved_makespan_plan_reports_its_own_makespan_as_objective() -> None:
    domain, problem = assignment_family(10, seed=1)
    plan = solve(domain, problem, options=SolveOptions(time_limit=5))
    assert plan.metrics.objective == plan.metrics.makespan
