"""The search's constructive first plan: balanced alternatives, a serial schedule by goal."""

from __future__ import annotations

import time
from dataclasses import replace

from ortools.sat.python import cp_model

from planner.domain.plan import PlanStatus
from planner.examples import assignment_family, lus_domain
from planner.solve import solve
from planner.solve.balance import balanced_choices
from planner.solve.expansion import expand
from planner.solve.model import build_model
from planner.solve.objectives import DurationMode, Objective
from planner.solve.search import (
    Outcome,
    Progress,
    SolveOptions,
    Start,
    _bound_beside,
    _first_plan,
    _lift,
    _Recorder,
    _with_bound,
    complete,
    run_stage,
)
from planner.validate import validate_plan


def _model(pallets: int):  # type: ignore[no-untyped-def]
    domain, problem = lus_domain(pallets)
    expansion = expand(domain, problem)
    pm = build_model(
        domain, problem, expansion, durations=DurationMode.NOMINAL, with_risk=False, with_loads=True
    )
    pm.model.minimize(pm.makespan)
    return pm


def _positions(pm, choices: dict[int, int]) -> list[str]:  # type: ignore[no-untyped-def]
    """Return the process each goal's choice picked (process_p1 or process_p2)."""
    candidates = pm.expansion.candidates
    picked = []
    for index, k in choices.items():
        c = candidates[index]
        if c.component == "Goal":
            (child,) = c.alternatives[k].children.values()
            picked.append(candidates[child].value)
    return picked


def test_balanced_choices_spread_the_pallets_over_both_positions() -> None:
    pm = _model(4)
    choices = balanced_choices(pm.expansion.candidates, pm.least)
    assert sorted(_positions(pm, choices)) == ["process_p1"] * 2 + ["process_p2"] * 2
    # the first alternative everywhere would put all four on P1
    first = {i: 0 for i in choices}
    assert _positions(pm, first) == ["process_p1"] * 4


def test_the_balanced_first_plan_is_shorter_than_the_first_alternatives() -> None:
    makespans = {}
    for balanced in (True, False):
        pm = _model(4)
        recorder = _Recorder(1, time.perf_counter(), "first", None)
        _, (outcome, assignment, value, _) = _first_plan(
            pm, SolveOptions(), 5.0, recorder, balanced=balanced
        )
        assert outcome is Outcome.FEASIBLE and assignment is not None and value is not None
        makespans[balanced] = value
    assert makespans[True] < makespans[False]


def test_a_search_stopped_by_its_deterministic_limit_is_reproducible() -> None:
    # a 50-task instance is not proven within 0.2 units of CP-SAT's deterministic time: the cap,
    # not the wall clock, ends the search, so the same plan comes back whatever the load
    domain, problem = assignment_family(50, seed=1, hold_positions=True)
    options = SolveOptions(time_limit=60, deterministic_limit=0.2)
    first = solve(domain, problem, options=options)
    second = solve(domain, problem, options=options)
    assert first.status is PlanStatus.FEASIBLE
    assert first.to_json(timings=False) == second.to_json(timings=False)
    assert validate_plan(domain, problem, first).valid


def _solved(pallets: int):  # type: ignore[no-untyped-def]
    pm = _model(pallets)
    recorder = _Recorder(1, time.perf_counter(), "first", None)
    _, (_, assignment, _, _) = _first_plan(pm, SolveOptions(), 5.0, recorder)
    assert assignment is not None
    return pm, assignment


def test_a_plan_built_outside_the_model_is_checked_and_completed_by_it() -> None:
    pm, assignment = _solved(2)
    # what a tiling gives the tokens outside the plan is arbitrary: it must not matter
    scrambled = replace(
        assignment,
        candidates=tuple(
            v if v.active else replace(v, start=v.start + 7, end=v.end + 3)
            for v in assignment.candidates
        ),
    )
    completed = complete(pm, scrambled, time_limit=5.0, options=SolveOptions())
    assert completed is not None and completed.makespan == assignment.makespan
    # the makespan is the plan's, not anything above it the model would allow
    longer = replace(assignment, makespan=assignment.makespan + 50)
    stretched = complete(pm, longer, time_limit=5.0, options=SolveOptions())
    assert stretched is not None and stretched.makespan == assignment.makespan + 50
    kept = [(v.start, v.end) for v in completed.candidates if v.active]
    assert kept == [(v.start, v.end) for v in assignment.candidates if v.active]


def test_a_plan_the_model_does_not_accept_is_refused() -> None:
    pm, assignment = _solved(2)
    active = [i for i, v in enumerate(assignment.candidates) if v.active and v.end > v.start]
    values = list(assignment.candidates)
    squeezed = values[active[-1]]
    values[active[-1]] = replace(squeezed, end=squeezed.start)  # a task of no duration
    broken = replace(assignment, candidates=tuple(values))
    assert complete(pm, broken, time_limit=5.0, options=SolveOptions()) is None


def test_a_search_from_a_complete_plan_bounds_it_and_never_returns_worse() -> None:
    pm, assignment = _solved(4)
    value = assignment.makespan - pm.origin
    result = run_stage(
        pm,
        pm.objective(Objective.makespan()),
        time_limit=5.0,
        options=SolveOptions(time_limit=5.0),
        started=time.perf_counter(),
        stage="makespan",
        progress=None,
        start=Start(assignment, value),
    )
    assert result.assignment is not None and result.objective is not None
    assert result.objective <= value
    assert 0 < result.bound <= result.objective
    # the start counts as the first plan, found when the search began
    assert result.incumbents[0].objective == value and result.first_solution_seconds is not None


def test_the_bound_computed_beside_a_search_is_reported_as_found_and_can_prove_a_plan() -> None:
    pm, assignment = _solved(4)
    objective = pm.objective(Objective.makespan())
    reports: list[Progress] = []
    recorder = _Recorder(1, time.perf_counter(), "makespan", reports.append)
    value = assignment.makespan - pm.origin
    recorder.given(value)
    bounding = _bound_beside(
        pm, objective, time_limit=5.0, work=1.0, options=SolveOptions(), recorder=recorder
    )
    # a plan whose value the bound reaches is optimal; one above it stays feasible
    for claimed, proven in ((0, True), (10**6, False)):
        best = _with_bound((Outcome.FEASIBLE, assignment, claimed, 0.0), bounding)
        assert (best[0] is Outcome.OPTIMAL) is proven and best[3] > 0
    # the progress had the bound as it was found, with the incumbent given
    assert reports[-1].bound == best[3] and reports[-1].objective == value


def test_a_lifted_cap_no_longer_bounds_the_objective() -> None:
    # the phases cap the objective at the best plan so far and lift the cap after; a cap left in
    # place (OR-Tools ignores a write to a proto field's domain[-1]) held the model's next search
    # (a tiled block made periodic) to the block's own makespan
    model = cp_model.CpModel()
    x = model.new_int_var(0, 100, "x")
    cap = model.add(x <= 5)
    _lift(cap)
    model.maximize(x)
    solver = cp_model.CpSolver()
    assert solver.solve(model) == cp_model.OPTIMAL and solver.value(x) == 100
