"""Run CP-SAT on a planning model: anytime, seeded, reproducible, with progress reports."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from enum import Enum

from ortools.sat.python import cp_model

from planner.domain.plan import Incumbent
from planner.solve.model import ObjectiveExpression, PlanningModel


@dataclass(frozen=True, slots=True)
class SolveOptions:
    """How hard and how to search.

    `time_limit` is wall-clock seconds for the whole request (all stages). One worker (the
    default) searches deterministically: the same input and seed give the same plan whenever the
    search ends by proof rather than by the time limit. With more workers, `deterministic`
    interleaves their strategies in fixed batches (reproducible, slower); without it they race
    (faster on hard instances, not reproducible).
    """

    time_limit: float = 10.0
    seed: int = 0
    workers: int = 1
    deterministic: bool = True
    max_recursion: int = 2
    max_candidates: int = 50_000
    repair: bool = True


@dataclass(frozen=True, slots=True)
class Progress:
    """A progress report: seconds since the solve began, the incumbent (None yet), the bound."""

    seconds: float
    objective: float | None
    bound: float
    stage: str


ProgressCallback = Callable[[Progress], None]


class Outcome(Enum):
    """How one solver run ended."""

    OPTIMAL = "optimal"
    FEASIBLE = "feasible"
    INFEASIBLE = "infeasible"
    UNKNOWN = "unknown"


@dataclass(frozen=True, slots=True)
class CandidateValue:
    """A candidate's values in a solution."""

    active: bool
    fresh: bool
    rule: int | None  # the chosen alternative, for fresh candidates with rules
    merged_into: int | None
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class Assignment:
    """A solution of the planning model, read out of the solver."""

    candidates: tuple[CandidateValue, ...]
    makespan: int


@dataclass(slots=True)
class StageResult:
    """The result of one solver run."""

    outcome: Outcome
    objective: float | None
    objective_int: int | None
    bound: float
    assignment: Assignment | None
    seconds: float
    first_solution_seconds: float | None
    incumbents: list[Incumbent] = field(default_factory=list)


class _Recorder(cp_model.CpSolverSolutionCallback):
    def __init__(
        self, divisor: int, started: float, stage: str, progress: ProgressCallback | None
    ) -> None:
        super().__init__()
        self.divisor = divisor
        self.started = started
        self.stage = stage
        self.progress = progress
        self.incumbents: list[Incumbent] = []
        self.last_objective: float | None = None

    def on_solution_callback(self) -> None:
        seconds = time.perf_counter() - self.started
        objective = self.objective_value / self.divisor
        bound = self.best_objective_bound / self.divisor
        self.last_objective = objective
        self.incumbents.append(Incumbent(seconds, objective, bound))
        if self.progress is not None:
            self.progress(Progress(seconds, objective, bound, self.stage))

    def on_bound(self, bound: float) -> None:
        if self.progress is not None:
            seconds = time.perf_counter() - self.started
            self.progress(Progress(seconds, self.last_objective, bound / self.divisor, self.stage))


def read_assignment(solver: cp_model.CpSolver, pm: PlanningModel) -> Assignment:
    """Return the solver's current solution of `pm`."""
    values = []
    for entry in pm.vars:
        active = bool(solver.boolean_value(entry.active))
        fresh = bool(solver.boolean_value(entry.fresh))
        rule = next((k for k, lit in enumerate(entry.rules) if solver.boolean_value(lit)), None)
        merged = next((t for t, lit in entry.merges.items() if solver.boolean_value(lit)), None)
        values.append(
            CandidateValue(
                active=active,
                fresh=fresh,
                rule=rule if fresh else None,
                merged_into=merged if active and not fresh else None,
                start=solver.value(entry.start),
                end=solver.value(entry.end),
            )
        )
    return Assignment(tuple(values), solver.value(pm.makespan))


def add_hint(pm: PlanningModel, assignment: Assignment) -> None:
    """Hint the solver with a previous solution (it speeds up the next lexicographic stage)."""
    model = pm.model
    model.clear_hints()  # type: ignore[no-untyped-call]
    for entry, value in zip(pm.vars, assignment.candidates, strict=True):
        model.add_hint(entry.start, value.start)
        model.add_hint(entry.end, value.end)
        for k, literal in enumerate(entry.rules):
            model.add_hint(literal, value.rule == k)
        for target, literal in entry.merges.items():
            model.add_hint(literal, value.merged_into == target)


def run_stage(
    pm: PlanningModel,
    objective: ObjectiveExpression,
    *,
    time_limit: float,
    options: SolveOptions,
    started: float,
    stage: str,
    progress: ProgressCallback | None,
) -> StageResult:
    """Minimize `objective` on `pm` within `time_limit` seconds."""
    pm.model.minimize(objective.expr)
    solver = cp_model.CpSolver()
    parameters = solver.parameters
    parameters.max_time_in_seconds = max(time_limit, 0.01)
    parameters.random_seed = options.seed
    parameters.num_workers = max(1, options.workers)
    if options.deterministic and options.workers > 1:
        parameters.interleave_search = True
    recorder = _Recorder(objective.divisor, started, stage, progress)
    solver.best_bound_callback = recorder.on_bound
    begun = time.perf_counter()
    status = solver.solve(pm.model, recorder)
    seconds = time.perf_counter() - begun
    outcome = {
        cp_model.OPTIMAL: Outcome.OPTIMAL,
        cp_model.FEASIBLE: Outcome.FEASIBLE,
        cp_model.INFEASIBLE: Outcome.INFEASIBLE,
    }.get(status, Outcome.UNKNOWN)
    if status == cp_model.MODEL_INVALID:  # pragma: no cover - a bug in the model builder
        raise RuntimeError(f"internal error: CP-SAT rejected the model: {pm.model.validate()}")
    has_solution = outcome in (Outcome.OPTIMAL, Outcome.FEASIBLE)
    objective_int = round(solver.objective_value) if has_solution else None
    first = recorder.incumbents[0].seconds if recorder.incumbents else None
    return StageResult(
        outcome=outcome,
        objective=None if objective_int is None else objective_int / objective.divisor,
        objective_int=objective_int,
        bound=solver.best_objective_bound / objective.divisor,
        assignment=read_assignment(solver, pm) if has_solution else None,
        seconds=seconds,
        first_solution_seconds=first,
        incumbents=recorder.incumbents,
    )
