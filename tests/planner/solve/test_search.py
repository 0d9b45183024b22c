"""The search's constructive first plan: balanced alternatives, a serial schedule by goal."""

from __future__ import annotations

import time

from planner.domain.plan import PlanStatus
from planner.examples import assignment_family, lus_domain
from planner.solve import solve
from planner.solve.balance import balanced_choices
from planner.solve.expansion import expand
from planner.solve.model import build_model
from planner.solve.objectives import DurationMode
from planner.solve.search import Outcome, SolveOptions, _first_plan, _Recorder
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
