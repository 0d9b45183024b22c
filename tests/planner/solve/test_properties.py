"""Property tests: whatever the solver returns as a plan, the independent validator accepts."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from planner.domain.model import RelationKind
from planner.domain.plan import PlanStatus
from planner.examples import assignment_family
from planner.solve import Objective, SolveOptions, solve
from planner.validate import validate_plan
from tests.planner.builders import U, agent, build, fact, functional, goal, rel, rule, spec

SUPPORTED = [k for k in RelationKind if k.planner_supported]
OPTIONS = SolveOptions(time_limit=5)


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    tasks=st.integers(min_value=2, max_value=12),
    seed=st.integers(min_value=0, max_value=10_000),
    hold=st.booleans(),
    either=st.floats(min_value=0.0, max_value=1.0),
)
def test_generated_assignment_plans_validate(
    tasks: int, seed: int, hold: bool, either: float
) -> None:
    domain, problem = assignment_family(
        tasks, seed=seed, hold_positions=hold, either_share=either, chain_length=3
    )
    plan = solve(domain, problem, options=OPTIONS)
    assert plan.status in (PlanStatus.OPTIMAL, PlanStatus.FEASIBLE)
    report = validate_plan(domain, problem, plan)
    assert report.valid, report.violations[:3]


@st.composite
def relation_domains(draw: st.DrawFn) -> tuple:
    goal_sv = functional("Goal", ["g"])
    worker = agent("W", {"a": (2, 6), "b": (1, 4)}, controllability=U, nominal={"a": 4, "b": 2})
    robot = agent("R", {"c": (3, 3), "d": (1, 9)})
    names = {"x": (worker, "a"), "y": (worker, "b"), "z": (robot, "c"), "w": (robot, "d")}
    relations = []
    for _ in range(draw(st.integers(min_value=1, max_value=4))):
        kind = draw(st.sampled_from(SUPPORTED))
        source = draw(st.sampled_from([None, "x", "y", "z", "w"]))
        target = draw(st.sampled_from(["x", "y", "z", "w"]))
        if source == target:
            continue
        bounds = []
        for _ in range(kind.arity):
            low = draw(st.integers(min_value=0, max_value=6))
            high = draw(st.one_of(st.none(), st.integers(min_value=low, max_value=low + 12)))
            bounds.append((low, high))
        relations.append(rel(kind, source, target, *bounds))
    specs = [spec(k, sv, v) for k, (sv, v) in names.items()]
    return build(
        [goal_sv, worker, robot],
        [rule(goal_sv, "g", specs, relations)],
        [fact("f0", worker, "Idle"), fact("f1", robot, "Idle"), goal("g0", goal_sv, "g")],
        horizon=80,
    )


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(case=relation_domains(), robust=st.booleans())
def test_any_plan_with_random_relations_validates(case: tuple, robust: bool) -> None:
    domain, problem = case
    objective = Objective.robust() if robust else Objective.makespan()
    plan = solve(domain, problem, objective=objective, options=OPTIONS)
    assert plan.status in (
        PlanStatus.OPTIMAL,
        PlanStatus.FEASIBLE,
        PlanStatus.INFEASIBLE,
        PlanStatus.NOT_CONTROLLABLE,
    )
    if plan.status.has_plan:
        report = validate_plan(domain, problem, plan)
        # a NOT_CONTROLLABLE plan may squeeze a contingent duration; nothing else may fail
        allowed = {"contingent"} if plan.status is PlanStatus.NOT_CONTROLLABLE else set()
        assert {v.kind.value for v in report.violations} <= allowed, report.violations[:3]
