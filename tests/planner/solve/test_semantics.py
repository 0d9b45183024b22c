"""Plans respect PLATINUm's semantics: unary timelines, unification, markers, windows, horizon."""

from __future__ import annotations

from dataclasses import replace

from planner.domain.model import Bounds, Problem, RelationKind, TimelineRole, TokenMarker
from planner.domain.plan import PlanStatus, TokenKind
from planner.examples import lus_domain
from planner.solve import SolveOptions, solve
from planner.validate import validate_plan
from tests.planner.builders import (
    U,
    agent,
    build,
    fact,
    free_timeline,
    functional,
    goal,
    position,
    rel,
    rule,
    spec,
)

K = RelationKind
FAST = SolveOptions(time_limit=10)


def _two_tasks(
    marker: tuple[TokenMarker, ...] = (), *, with_fact: bool = True, second: str = "W"
) -> tuple:
    goal_sv = functional("Goal", ["g"])
    worker = agent("W", {"a": (3, 3), "b": (4, 4)})
    robot = agent("R", {"b": (4, 4)})
    other = worker if second == "W" else robot
    place = position("P")
    rules = [
        rule(
            goal_sv,
            "g",
            [
                spec("x", worker, "a"),
                spec("y", other, "b"),
                spec("p", place, "Busy", *marker),
                spec("q", place, "Busy", *marker),
            ],
            [rel(K.CONTAINS, None, "x"), rel(K.DURING, "x", "p"), rel(K.DURING, "y", "q")],
        )
    ]
    tokens = [goal("g0", goal_sv, "g")]
    if with_fact:
        tokens = [fact("f0", worker, "Idle"), fact("f1", place, "Free"), *tokens]
    svs = [goal_sv, worker, place] if second == "W" else [goal_sv, worker, robot, place]
    return build(svs, rules, tokens)


def test_one_agent_does_one_thing_at_a_time_with_idle_between() -> None:
    domain, problem = _two_tasks()
    plan = solve(domain, problem, options=FAST)
    assert plan.status is PlanStatus.OPTIMAL
    worker = [t for t in plan.timeline("W").tokens]
    assert [t.value for t in worker] == ["Idle", "a", "Idle", "b"] or [t.value for t in worker] == [
        "Idle",
        "b",
        "Idle",
        "a",
    ]
    # the initial fact lasts ≥ 1, each task is followed by Idle ≥ 1: 1 + 3 + 1 + 4
    assert plan.metrics.makespan == 9
    assert worker[0].kind is TokenKind.FACT
    assert validate_plan(domain, problem, plan).valid


def test_busy_tokens_unify_when_allowed_so_both_tasks_share_the_position() -> None:
    # worker and robot work in parallel at one position only if one Busy token holds both
    domain, problem = _two_tasks(second="R")
    plan = solve(domain, problem, options=FAST)
    assert plan.metrics.makespan == 5  # Free ≥ 1, then both tasks at once
    busy = [t for t in plan.timeline("P").tokens if t.value == "Busy"]
    assert len(busy) == 1
    assert len(busy[0].unified) == 1  # the second requirement is satisfied by the same token
    assert {busy[0].origin.spec, busy[0].unified[0].spec} == {"p", "q"}  # type: ignore[union-attr]


def test_force_expansion_gives_each_task_its_own_busy_token() -> None:
    domain, problem = _two_tasks((TokenMarker.FORCE_EXPANSION,), second="R")
    plan = solve(domain, problem, options=FAST)
    assert plan.metrics.makespan == 9  # the tasks take turns at the position: 1 + 3 + 1 + 4
    busy = [t for t in plan.timeline("P").tokens if t.value == "Busy"]
    assert len(busy) == 2 and all(not t.unified for t in busy)
    free = [t for t in plan.timeline("P").tokens if t.value == "Free" and t.kind is TokenKind.FILL]
    assert len(free) == 1  # Busy → Free → Busy
    assert validate_plan(domain, problem, plan).valid


def test_force_unification_needs_an_existing_token() -> None:
    goal_sv = functional("Goal", ["g"])
    worker = agent("W", {"a": (3, 3)})
    place = position("P")
    rules = [
        rule(
            goal_sv,
            "g",
            [spec("x", worker, "a"), spec("p", place, "Busy", TokenMarker.FORCE_UNIFICATION)],
            [rel(K.DURING, "x", "p")],
        )
    ]
    busy_fact = fact("f1", place, "Busy")
    domain, problem = build([goal_sv, worker, place], rules, [busy_fact, goal("g0", goal_sv, "g")])
    plan = solve(domain, problem, options=FAST)
    assert plan.status is PlanStatus.OPTIMAL
    assert plan.token("f1").unified[0].spec == "p"
    assert validate_plan(domain, problem, plan).valid
    without = build([goal_sv, worker, place], rules, [goal("g0", goal_sv, "g")])
    assert solve(*without, options=FAST).status is PlanStatus.INFEASIBLE


def test_functional_tokens_may_overlap() -> None:
    goal_sv = functional("Goal", ["g", "h"])
    worker = agent("W", {"a": (5, 5), "b": (5, 5)})
    robot = agent("R", {"c": (5, 5)})
    rules = [
        rule(goal_sv, "g", [spec("x", worker, "a")], [rel(K.CONTAINS, None, "x")]),
        rule(goal_sv, "h", [spec("x", robot, "c")], [rel(K.CONTAINS, None, "x")]),
    ]
    domain, problem = build(
        [goal_sv, worker, robot], rules, [goal("g0", goal_sv, "g"), goal("g1", goal_sv, "h")]
    )
    plan = solve(domain, problem, options=FAST)
    g0, g1 = plan.token("g0"), plan.token("g1")
    assert g0.scheduled_start < g1.scheduled_end and g1.scheduled_start < g0.scheduled_end
    assert plan.metrics.makespan == 5


def test_goal_windows_and_the_horizon_are_respected() -> None:
    goal_sv = functional("Goal", ["g"])
    worker = free_timeline("W", {"a": (4, 4)})
    rules = [rule(goal_sv, "g", [spec("x", worker, "a")], [rel(K.EQUALS, None, "x")])]
    domain, problem = build(
        [goal_sv, worker], rules, [goal("g0", goal_sv, "g", start=Bounds(10, 20))], horizon=30
    )
    plan = solve(domain, problem, options=FAST)
    assert plan.token("g0").scheduled_start == 10
    assert plan.token("g0").start == Bounds(10, 20)  # the plan keeps its window
    late = build(
        [goal_sv, worker], rules, [goal("g0", goal_sv, "g", start=Bounds(28, 30))], horizon=30
    )
    assert solve(*late, options=FAST).status is PlanStatus.INFEASIBLE


def test_a_deadline_on_a_goal_whose_end_is_shared_with_its_last_task_is_kept() -> None:
    # a goal's end is its last task's end (one solver variable for both, planner.solve.aliases):
    # the goal's own window must still bind it; it was ignored (OR-Tools reads a proto field's
    # domain[-1] wrongly), the solver then returned a plan ending after the deadline and the
    # plan's assembly failed on it
    domain, problem = lus_domain(2)
    first_end = 31  # the earliest either pallet can be finished (place, unmount, mount, finish)

    def with_deadline(deadline: int) -> Problem:
        g0 = replace(problem.goals[0], end=Bounds(0, deadline))
        return replace(problem, tokens=tuple(g0 if t.id == g0.id else t for t in problem.tokens))

    met = with_deadline(first_end)
    plan = solve(domain, met, options=FAST)
    assert plan.status.has_plan and validate_plan(domain, met, plan).valid
    assert plan.token("g0").scheduled_end <= first_end
    assert solve(domain, with_deadline(first_end - 1), options=FAST).status is PlanStatus.INFEASIBLE


def test_alternatives_pick_exactly_one_rule() -> None:
    goal_sv = functional("Goal", ["g"])
    worker = agent("W", {"slow": (9, 9)})
    robot = agent("R", {"fast": (4, 4)})
    rules = [
        rule(goal_sv, "g", [spec("x", worker, "slow")], [rel(K.CONTAINS, None, "x")]),
        rule(goal_sv, "g", [spec("x", robot, "fast")], [rel(K.CONTAINS, None, "x")]),
    ]
    domain, problem = build([goal_sv, worker, robot], rules, [goal("g0", goal_sv, "g")])
    plan = solve(domain, problem, options=FAST)
    assert plan.token("g0").rule == "Goal.g#1"
    assert [t.value for t in plan.tokens() if t.kind is TokenKind.REQUIRED] == ["fast"]


def test_external_timeline_tokens_must_unify_with_facts() -> None:
    goal_sv = functional("Goal", ["g"])
    world = free_timeline("Env", {"sunny": (1, None)}, role=TimelineRole.EXTERNAL)
    worker = agent("W", {"a": (2, 2)})
    rules = [
        rule(
            goal_sv,
            "g",
            [spec("x", worker, "a"), spec("w", world, "sunny")],
            [rel(K.DURING, "x", "w")],
        )
    ]
    observed = fact("f0", world, "sunny", end=Bounds(0, 50))
    domain, problem = build([goal_sv, world, worker], rules, [observed, goal("g0", goal_sv, "g")])
    plan = solve(domain, problem, options=FAST)
    assert plan.status is PlanStatus.OPTIMAL
    assert plan.token("f0").unified
    assert solve(*build([goal_sv, world, worker], rules, [goal("g0", goal_sv, "g")])).status is (
        PlanStatus.INFEASIBLE
    )


def test_contingent_durations_become_contingent_links_at_their_full_bounds() -> None:
    goal_sv = functional("Goal", ["g"])
    worker = agent("W", {"a": (4, 12)}, controllability=U, nominal={"a": 8})
    rules = [rule(goal_sv, "g", [spec("x", worker, "a")], [rel(K.CONTAINS, None, "x")])]
    domain, problem = build([goal_sv, worker], rules, [goal("g0", goal_sv, "g")])
    plan = solve(domain, problem, options=FAST)
    token = next(t for t in plan.tokens() if t.value == "a")
    assert token.scheduled_end - token.scheduled_start == 8  # nominal in the schedule
    assert plan.network is not None
    (link,) = plan.network.contingent
    assert (link.lower, link.upper, link.token) == (4, 12, token.id)
    assert plan.metrics.makespan == 8 and plan.metrics.worst_case_makespan == 12


def test_a_required_idle_token_orders_its_timeline_with_a_circuit() -> None:
    # a break the rule asks for is a real token of a filler value: consecutive gaps then differ
    # from gaps through other tokens, so the timeline is ordered by successor literals
    goal_sv = functional("Goal", ["g"])
    worker = agent("W", {"a": (3, 3), "b": (4, 4)})
    rules = [
        rule(
            goal_sv,
            "g",
            [spec("x", worker, "a"), spec("rest", worker, "Idle"), spec("y", worker, "b")],
            [rel(K.MEETS, "x", "rest"), rel(K.MEETS, "rest", "y"), rel(K.CONTAINS, None, "x")],
        )
    ]
    domain, problem = build(
        [goal_sv, worker], rules, [fact("f0", worker, "Idle"), goal("g0", goal_sv, "g")]
    )
    from planner.solve.expansion import expand
    from planner.solve.model import build_model
    from planner.solve.objectives import DurationMode

    model = build_model(
        domain,
        problem,
        expand(domain, problem),
        durations=DurationMode.NOMINAL,
        with_risk=False,
        with_loads=False,
    )
    assert model.circuits == ["W"]
    plan = solve(domain, problem, options=FAST)
    assert plan.status is PlanStatus.OPTIMAL
    assert [t.value for t in plan.timeline("W").tokens] == ["Idle", "a", "Idle", "b"]
    assert plan.metrics.makespan == 1 + 3 + 1 + 4
    assert validate_plan(domain, problem, plan).valid


def test_tasks_fit_around_facts_later_on_their_timeline() -> None:
    """Facts at fixed times mid-timeline (a replan's executed tasks, another batch's tokens)
    join the timeline's no-overlap: the planned tasks keep clear of them with legal gaps."""
    from dataclasses import replace as _replace

    from planner.domain.model import ProblemToken, ProblemTokenKind
    from tests.planner.executive.cells import WORKER, station

    domain, problem = station(2)
    busy = [
        ProblemToken(
            f"busy{i}",
            ProblemTokenKind.FACT,
            WORKER,
            "tasks",
            "place",
            start=Bounds(s, s),
            end=Bounds(s + 10, s + 10),
            duration=Bounds(10, 10),
        )
        for i, s in enumerate((5, 40, 75))
    ]
    problem = _replace(problem, tokens=(*problem.facts, *busy, *problem.goals))
    plan = solve(domain, problem, options=SolveOptions(time_limit=10))
    assert plan.status.has_plan  # (repaired: fixed facts leave contingent tasks no slack)
    assert validate_plan(domain, problem, plan).valid
    worker = [t for t in plan.timeline(WORKER).tokens if t.kind is TokenKind.REQUIRED]
    for token in worker:
        for s in (5, 40, 75):
            assert token.scheduled_end < s or token.scheduled_start > s + 10, (token.id, s)


def test_a_hold_until_released_ends_as_soon_as_what_it_holds_allows() -> None:
    """A controllable hold around one task is planned no longer than needed: as long as the
    task when that is longer than the hold's least duration, else its least duration."""
    from tests.planner.executive.cells import COBOT, WORKER, supportive

    for inspect, expected in (((12, 14, 16), 14), ((4, 8, 14), 10)):
        domain, problem = supportive(until_released=True, hold=(10, 11, 12), inspect=inspect)
        plan = solve(domain, problem, options=SolveOptions(time_limit=10))
        assert plan.status is PlanStatus.OPTIMAL
        assert validate_plan(domain, problem, plan).valid
        (hold,) = [t for t in plan.timeline(COBOT).tokens if t.value == "hold"]
        (held,) = [t for t in plan.timeline(WORKER).tokens if t.value == "inspect"]
        assert hold.scheduled_end - hold.scheduled_start == expected
        assert hold.scheduled_start <= held.scheduled_start
        assert held.scheduled_end <= hold.scheduled_end
