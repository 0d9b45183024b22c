"""Objectives: nominal and robust cycle time, collision risk, idle balance, sums, lexicographic,
and the ε-constraint Pareto front of cycle time vs risk."""

from __future__ import annotations

import itertools

import pytest

from planner.domain.model import RelationKind
from planner.domain.plan import PlanStatus
from planner.errors import PlannerError
from planner.examples import EXPERT, lus_domain
from planner.solve import DurationMode, Lexicographic, Objective, SolveOptions, solve, solve_pareto
from planner.validate import validate_plan
from tests.planner.builders import U, agent, build, functional, goal, rel, rule, spec

K = RelationKind


def _worker_or_robot() -> tuple:
    goal_sv = functional("Goal", ["g"])
    worker = agent("W", {"quick": (2, 20)}, controllability=U, nominal={"quick": 3})
    robot = agent("R", {"steady": (8, 8)})
    rules = [
        rule(goal_sv, "g", [spec("x", worker, "quick")], [rel(K.CONTAINS, None, "x")]),
        rule(goal_sv, "g", [spec("x", robot, "steady")], [rel(K.CONTAINS, None, "x")]),
    ]
    return build([goal_sv, worker, robot], rules, [goal("g0", goal_sv, "g")])


def test_nominal_makespan_trusts_the_expected_duration_robust_the_worst_case() -> None:
    domain, problem = _worker_or_robot()
    nominal = solve(domain, problem, objective=Objective.makespan())
    robust = solve(domain, problem, objective=Objective.robust())
    assert nominal.token("g0").rule == "Goal.g#0"  # the worker: 3 expected
    assert (nominal.metrics.makespan, nominal.metrics.worst_case_makespan) == (3, 20)
    assert robust.token("g0").rule == "Goal.g#1"  # the robot: 8 whatever happens
    assert (robust.metrics.makespan, robust.metrics.worst_case_makespan) == (8, 8)
    assert robust.objective == "robust makespan" and robust.metrics.objective == 8


@pytest.fixture(scope="module")
def lus() -> tuple:
    return lus_domain(2, worker=EXPERT)


def test_the_risk_objective_avoids_risky_overlaps(lus: tuple) -> None:
    domain, problem = lus
    fastest = solve(domain, problem)
    safest = solve(domain, problem, objective=Objective.risk())
    assert fastest.metrics.risk > 0
    assert safest.status is PlanStatus.OPTIMAL
    assert safest.metrics.risk == 0 == safest.metrics.objective
    assert validate_plan(domain, problem, safest).valid


def test_lexicographic_keeps_the_first_stage_optimum(lus: tuple) -> None:
    domain, problem = lus
    plan = solve(domain, problem, objective=Lexicographic((Objective.risk(), Objective.makespan())))
    front = solve_pareto(domain, problem)
    safest = front.points[-1]
    assert plan.status is PlanStatus.OPTIMAL
    assert plan.metrics.risk == safest.risk == 0
    assert plan.metrics.makespan == safest.makespan  # the shortest plan without risk
    assert plan.objective == "lexicographic(risk, makespan)"


def test_weighted_sums_trade_cycle_time_for_risk(lus: tuple) -> None:
    domain, problem = lus
    plain = solve(domain, problem)
    careful = solve(domain, problem, objective=Objective.weighted(makespan=1, risk=10))
    assert careful.metrics.risk < plain.metrics.risk
    assert careful.metrics.makespan is not None and plain.metrics.makespan is not None
    assert careful.metrics.makespan >= plain.metrics.makespan
    assert careful.metrics.objective == pytest.approx(
        careful.metrics.makespan + 10 * careful.metrics.risk
    )


def test_idle_balance_evens_out_busy_time(lus: tuple) -> None:
    domain, problem = lus
    fastest = solve(domain, problem)
    balanced = solve(domain, problem, objective=Objective.idle_balance())

    def spread(plan: object) -> int:
        busy = [a.busy for a in plan.metrics.idle]  # type: ignore[attr-defined]
        return max(busy) - min(busy)

    assert spread(balanced) <= spread(fastest)
    assert balanced.metrics.objective == spread(balanced)


def test_the_pareto_front_is_non_dominated_and_proven(lus: tuple) -> None:
    domain, problem = lus
    front = solve_pareto(domain, problem, options=SolveOptions(time_limit=30))
    points = [(p.makespan, p.risk) for p in front.points]
    assert len(points) >= 3
    assert points[0][0] == solve(domain, problem).metrics.makespan  # starts at the fastest plan
    assert points[-1][1] == 0  # ends at the safest
    for (m1, r1), (m2, r2) in itertools.pairwise(points):
        assert m1 < m2 and r1 > r2  # each step buys less risk with more time
    assert all(p.proven and p.plan.status is PlanStatus.OPTIMAL for p in front.points)
    assert all(validate_plan(domain, problem, p.plan).valid for p in front.points)
    assert '"kind": "pareto_front"' in front.to_json(timings=False)


def test_a_front_whose_fastest_plan_needs_a_search_reaches_the_safest_plan() -> None:
    # three pallets: the first point's makespan search runs capped phases; those caps, left on
    # the model (OR-Tools ignored the write that lifted them), held every later point to the
    # first makespan, and the front stopped after 4 of its 6 points (at risk 0.6)
    domain, problem = lus_domain(3)
    front = solve_pareto(domain, problem, options=SolveOptions(time_limit=30))
    points = [(p.makespan, p.risk) for p in front.points]
    assert points[-1][1] == 0 and len(points) >= 6
    for (m1, r1), (m2, r2) in itertools.pairwise(points):
        assert m1 < m2 and r1 > r2


def test_objective_options_are_checked() -> None:
    with pytest.raises(PlannerError, match="weight must be > 0"):
        Objective.weighted(makespan=-1)
    with pytest.raises(PlannerError, match="one duration mode"):
        Lexicographic((Objective.makespan(), Objective.robust()))
    assert Objective.weighted(makespan=2, risk=1, durations=DurationMode.WORST_CASE).describe() == (
        "2*makespan + risk (worst_case)"
    )
