"""Run CP-SAT on a planning model: anytime, seeded, reproducible, with progress reports."""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from enum import Enum
from typing import cast

from ortools.sat.python import cp_model

from planner.domain.plan import Incumbent
from planner.solve.balance import balanced_choices
from planner.solve.model import Literal, ObjectiveExpression, PlanningModel


@dataclass(frozen=True, slots=True)
class SolveOptions:
    """How hard and how to search.

    `time_limit` is wall-clock seconds for the whole request (all stages). One worker (the
    default) searches deterministically: the same input and seed give the same plan whenever the
    search ends by proof rather than by the time limit. With more workers, `deterministic`
    interleaves their strategies in fixed batches (reproducible, slower); without it they race
    (faster on hard instances, not reproducible).

    `deterministic_limit` caps the single worker's search in CP-SAT's deterministic time (units
    of work that do not depend on the machine's load); None gives `DETERMINISTIC_PER_SECOND`
    per second of `time_limit`. A search that stops at this cap, not at the wall-clock limit,
    is reproducible even when it is not proven optimal.
    """

    time_limit: float = 10.0
    deterministic_limit: float | None = None
    seed: int = 0
    workers: int = 1
    deterministic: bool = True
    max_recursion: int = 2
    max_candidates: int = 50_000
    repair: bool = True
    warmup: float = 0.1  # CP-SAT deterministic time of the single worker's warm-up phase


#: The least deterministic budget left after the warm-up for which the proof searches run
#: first (a time limit of 40 s or more): restarts without the LP, then the LP-based search.
#: Below it, objective lower-bound search and the portfolio share the budget, which settles
#: the generated families and the 1-3 pallet batches best.
PROOF_SEARCH_BUDGET = 8.0
#: CP-SAT's restarts without the LP relaxation (see `_sequential`).
RESTARTS = "quick_restart_no_lp"
#: The restarts' share of the budget left after the warm-up (Carla's batch needs ~90 units of
#: a 600 s limit's 120).
RESTART_SHARE = 0.8

#: Deterministic time per wall-clock second of the default single-worker budget: about what
#: CP-SAT does in a second on the 2-core benchmark machine under load (0.2–0.4 when idle), so the
#: deterministic cap, not the clock, usually ends the search.
DETERMINISTIC_PER_SECOND = 0.2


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


@dataclass(frozen=True, slots=True)
class Start:
    """A complete plan the search starts from, with its objective value (in the objective's
    integer units)."""

    assignment: Assignment
    value: int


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
        self.last_bound = 0.0  # nothing better known yet (objectives are not negative)

    def on_solution_callback(self) -> None:
        seconds = time.perf_counter() - self.started
        objective = self.objective_value / self.divisor
        bound = max(self.best_objective_bound / self.divisor, self.last_bound)
        self.last_objective, self.last_bound = objective, bound
        self.incumbents.append(Incumbent(seconds, objective, bound))
        if self.progress is not None:
            self.progress(Progress(seconds, objective, bound, self.stage))

    def given(self, value: int) -> None:
        """Record a plan the search was given (a start), as found now."""
        seconds = time.perf_counter() - self.started
        self.last_objective = value / self.divisor
        self.incumbents.append(Incumbent(seconds, self.last_objective, self.last_bound))
        if self.progress is not None:
            self.progress(Progress(seconds, self.last_objective, self.last_bound, self.stage))

    def on_bound(self, bound: float) -> None:
        # every phase's bound holds for the whole problem: report the best known, not a later
        # phase's weaker one
        if bound / self.divisor <= self.last_bound:
            return
        self.last_bound = bound / self.divisor
        if self.progress is not None:
            seconds = time.perf_counter() - self.started
            self.progress(Progress(seconds, self.last_objective, self.last_bound, self.stage))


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


def add_hint(pm: PlanningModel, assignment: Assignment, *, inactive: bool = True) -> None:
    """Hint the solver with a previous solution (it speeds up the next lexicographic stage).

    With `inactive` false the times of tokens outside the plan are left to the solver: an
    assignment built outside this model (a tiling) gives them values its constraints need not
    accept, and one wrong hinted value makes CP-SAT repair the whole hint.
    """
    model = pm.model
    model.clear_hints()  # type: ignore[no-untyped-call]
    hints: dict[int, tuple[cp_model.IntVar, int]] = {}  # shared variables are hinted once

    def hint(variable: cp_model.IntVar, value: int) -> None:
        hints.setdefault(variable.index, (variable, value))

    for entry, value in zip(pm.vars, assignment.candidates, strict=True):
        if inactive or value.active:
            hint(entry.start, value.start)
            hint(entry.end, value.end)
    for entry, value in zip(pm.vars, assignment.candidates, strict=True):
        for k, literal in enumerate(entry.rules):
            model.add_hint(literal, value.rule == k)
        for target, literal in entry.merges.items():
            model.add_hint(literal, value.merged_into == target)
    for variable, number in hints.values():
        model.add_hint(variable, number)


_OUTCOMES = {
    cp_model.OPTIMAL: Outcome.OPTIMAL,
    cp_model.FEASIBLE: Outcome.FEASIBLE,
    cp_model.INFEASIBLE: Outcome.INFEASIBLE,
}


def _solver(options: SolveOptions, time_limit: float, subsolver: str | None) -> cp_model.CpSolver:
    solver = cp_model.CpSolver()
    parameters = solver.parameters
    parameters.max_time_in_seconds = max(time_limit, 0.01)
    parameters.random_seed = options.seed
    parameters.num_workers = max(1, options.workers)
    if subsolver is not None:
        parameters.num_workers = 1
        parameters.subsolvers.append(subsolver)
    elif options.deterministic and options.workers > 1:
        parameters.interleave_search = True
    return solver


def _solve(pm: PlanningModel, solver: cp_model.CpSolver, recorder: _Recorder) -> _Result:
    solver.best_bound_callback = recorder.on_bound
    status = solver.solve(pm.model, recorder)
    if status == cp_model.MODEL_INVALID:
        problem = pm.model.validate()
        if problem:  # pragma: no cover - a bug in the model builder
            raise RuntimeError(f"internal error: CP-SAT rejected the model: {problem}")
        # A valid model CP-SAT's own presolve broke (its symmetry reasoning can build a postsolve
        # model whose domains overflow int64): this phase found nothing, the others go on.
        return Outcome.UNKNOWN, None, None, -math.inf
    outcome = _OUTCOMES.get(status, Outcome.UNKNOWN)
    if outcome in (Outcome.OPTIMAL, Outcome.FEASIBLE):
        return (
            outcome,
            read_assignment(solver, pm),
            round(solver.objective_value),
            solver.best_objective_bound,
        )
    return outcome, None, None, solver.best_objective_bound


_Result = tuple[Outcome, "Assignment | None", "int | None", float]


def _sequential(
    pm: PlanningModel,
    objective: ObjectiveExpression,
    options: SolveOptions,
    time_limit: float,
    recorder: _Recorder,
    *,
    start: Start | None = None,
) -> _Result:
    """Run the single-worker phases (see `run_stage`); return the best result."""
    begun = time.perf_counter()

    def remaining() -> float:
        return time_limit - (time.perf_counter() - begun)

    budget = (
        options.deterministic_limit
        if options.deterministic_limit is not None
        else DETERMINISTIC_PER_SECOND * time_limit
    )
    spent = 0.0

    def work(solver: cp_model.CpSolver) -> float:
        """Deterministic time left after `solver`'s run (each phase's cap is a share of it)."""
        nonlocal spent
        spent += solver.response_proto.deterministic_time
        return max(budget - spent, 0.0)

    if start is not None:
        return _from_start(
            pm,
            objective,
            options=options,
            start=start,
            remaining=remaining,
            budget=budget,
            recorder=recorder,
        )
    warmup = _solver(options, time_limit, "no_lp")
    warmup.parameters.max_deterministic_time = min(options.warmup, budget)
    best = _solve(pm, warmup, recorder)
    left = work(warmup)
    constructed = best[0] is Outcome.UNKNOWN
    if constructed and remaining() > 0.01 and left > 0:
        first, result = _first_plan(pm, options, 0.5 * remaining(), recorder, work=0.5 * left)
        best = _merge(best, result)
        left = work(first)
        if best[1] is not None:
            add_hint(pm, best[1])  # the later phases start from the constructed plan
    # Phases: (subsolver, symmetry level, share of the time left). On models the warm-up solves,
    # given a budget for them, two proof searches go first. Restarts without the LP (CP-SAT's
    # `quick_restart_no_lp`) prove the case study's 4-pallet batches — Anna's in 1.5
    # deterministic units, Bruno's in 3, Carla's in ~90 — where the LP's bound stalls a few
    # units below the optimum (Carla: 410 against 416; the LP-based search had not closed it in
    # 11 minutes); the LP-based search then raises the bound of what they leave open. Objective
    # lower-bound search proves assignment-like optima, and CP-SAT's portfolio (with
    # large-neighbourhood search) improves what is left. Models too large for the warm-up skip
    # the proof searches (they neither improve their constructed plan nor bound it well). The
    # portfolio goes first on models with more unification choices than candidates, where
    # lower-bound search stalls.
    merges = sum(len(v.merges) for v in pm.vars)
    proofs: list[tuple[str | None, int, float]] = [
        ("objective_lb_search", 4, 0.5),
        (None, 2, 1.0),
    ]
    if not constructed and left >= PROOF_SEARCH_BUDGET:
        proofs[:0] = [(RESTARTS, 2, RESTART_SHARE), ("default_lp", 2, 0.8)]
    if merges > len(pm.vars):
        proofs = [(None, 2, 0.5), ("objective_lb_search", 4, 1.0)]
    # each phase is capped by the best plan so far; the caps stay for the later phases, which
    # then search below it too, and are lifted when the stage ends
    caps: list[cp_model.Constraint] = []
    try:
        for subsolver, symmetry, fraction in proofs:
            if best[0] in (Outcome.OPTIMAL, Outcome.INFEASIBLE) or remaining() <= 0.01 or left <= 0:
                break
            bounding = None
            if (
                subsolver == RESTARTS
            ):  # their own bound stays far below: the LP's, on the other core
                bounding = _bound_beside(
                    pm,
                    objective,
                    time_limit=fraction * remaining(),
                    work=fraction * left,
                    options=options,
                    recorder=recorder,
                )
            if best[2] is not None:
                caps.append(pm.model.add(objective.expr <= best[2]))
            proof = _solver(options, fraction * remaining(), subsolver)
            proof.parameters.max_deterministic_time = fraction * left
            proof.parameters.symmetry_level = symmetry
            if subsolver is None:  # CP-SAT's portfolio (LP, no-LP, LNS…) interleaved in one thread
                proof.parameters.interleave_search = True
            result = _solve(pm, proof, recorder)
            left = work(proof)
            if result[0] is Outcome.INFEASIBLE and best[1] is not None:
                result = (Outcome.OPTIMAL, None, None, float(best[2] or 0))  # best is optimal
            best = _merge(best, result)
            if bounding is not None:
                best = _with_bound(best, bounding)
            if best[2] is not None and best[3] >= best[2]:
                best = (Outcome.OPTIMAL, *best[1:])
    finally:
        for cap in caps:
            _lift(cap)  # the model's next search (a later stage, a Pareto point) starts afresh
    return best


#: CP-SAT deterministic time for the LP bound computed beside the search from a complete plan
#: (a 20-pallet shift: its root LP, bound 2 342, in ~0.5 units, ~2 s here).
START_BOUND_WORK = 1.0


def _from_start(
    pm: PlanningModel,
    objective: ObjectiveExpression,
    *,
    options: SolveOptions,
    start: Start,
    remaining: Callable[[], float],
    budget: float,
    recorder: _Recorder,
) -> _Result:
    """Improve and bound a complete plan (a large model's tiled plan): the warm-up and the
    constructive search would spend the time rebuilding what is given. CP-SAT's portfolio
    (neighbourhood search) improves it while its LP-heavy search bounds it on the other core."""
    recorder.given(start.value)
    best: _Result = (Outcome.FEASIBLE, start.assignment, start.value, -math.inf)
    bounding = _bound_beside(
        pm, objective, time_limit=remaining(), work=budget, options=options, recorder=recorder
    )
    add_hint(pm, start.assignment)
    cap = pm.model.add(objective.expr <= start.value)
    solver = _solver(options, remaining(), None)
    solver.parameters.max_deterministic_time = budget
    solver.parameters.symmetry_level = 2
    solver.parameters.interleave_search = True
    result = _solve(pm, solver, recorder)
    _lift(cap)
    if result[0] is Outcome.INFEASIBLE:  # nothing better than the start exists
        result = (Outcome.OPTIMAL, None, None, float(start.value))
    return _with_bound(_merge(best, result), bounding)


def _bound_beside(
    pm: PlanningModel,
    objective: ObjectiveExpression,
    *,
    time_limit: float,
    work: float,
    options: SolveOptions,
    recorder: _Recorder,
) -> BackgroundBound:
    """Start the LP bound of `objective` on the other core, with at most `START_BOUND_WORK` of
    `work`; each improvement is reported to the progress as found."""
    return BackgroundBound(
        pm,
        objective,
        time_limit=time_limit,
        deterministic_limit=min(START_BOUND_WORK, work),
        options=options,
        report=recorder.on_bound,
    )


def _with_bound(best: _Result, bounding: BackgroundBound) -> _Result:
    """Merge the background bound into `best` (ending its search if `best` is proven already);
    a bound that reaches the plan's value proves it optimal."""
    if best[0] is Outcome.OPTIMAL:
        bounding.stop()
    outcome, assignment, value, bound = best
    bound = max(bound, bounding.result())
    if value is not None and bound >= value:
        outcome = Outcome.OPTIMAL
    return outcome, assignment, value, bound


def _lift(cap: cp_model.Constraint) -> None:
    """Remove the upper bound of a linear constraint `expr <= v` (a search's cap).

    Not `domain[-1]`: OR-Tools' proto fields ignore a write at a negative index (and read one
    wrongly), so the cap stayed and held the model's later searches to that value."""
    domain = cap.proto.linear.domain
    domain[len(domain) - 1] = 2**62


def _first_plan(
    pm: PlanningModel,
    options: SolveOptions,
    time_limit: float,
    recorder: _Recorder,
    *,
    balanced: bool = True,
    work: float | None = None,
) -> tuple[cp_model.CpSolver, _Result]:
    """Look for any plan with a constructive search: a list schedule at earliest starts.

    The search follows a decision strategy (each choice's alternative, then each start at its
    earliest) with light presolve; large compiled batches get their first plan this way in
    seconds where the general searches may find none within the time limit. The alternatives are
    those of `balanced_choices` (loads spread over positions and agents), or with `balanced`
    false the first of each choice.
    """
    model = pm.model
    if balanced:
        choices = balanced_choices(pm.expansion.candidates, pm.least)
        literals = [cast(cp_model.IntVar, pm.vars[i].rules[k]) for i, k in choices.items()]
    else:
        literals = [cast(cp_model.IntVar, lit) for entry in pm.vars for lit in entry.rules]
    model.add_decision_strategy(literals, cp_model.CHOOSE_FIRST, cp_model.SELECT_MAX_VALUE)
    for group in _by_root(pm):
        model.add_decision_strategy(group, cp_model.CHOOSE_LOWEST_MIN, cp_model.SELECT_MIN_VALUE)
    solver = _solver(options, time_limit, "fixed")
    solver.parameters.stop_after_first_solution = True
    solver.parameters.cp_model_probing_level = 0
    solver.parameters.symmetry_level = 0
    if work is not None:
        solver.parameters.max_deterministic_time = work
    try:
        return solver, _solve(pm, solver, recorder)
    finally:
        model.proto.search_strategy.clear()  # the other phases search their own way


def _by_root(pm: PlanningModel) -> list[list[cp_model.IntVar]]:
    """Return the start variables grouped by the goal or fact each candidate descends from, in
    the problem's order: scheduled one group after the other, each goal's tokens fit around the
    earlier goals' (a serial schedule generation scheme, one job at a time)."""
    candidates = pm.expansion.candidates
    root = list(range(len(candidates)))
    for c in candidates:
        if c.parent is not None:
            root[c.index] = root[c.parent]
    groups: dict[int, list[cp_model.IntVar]] = {}
    seen: set[int] = set()
    for c in candidates:
        start = pm.vars[c.index].start
        if start.index not in seen:  # shared variables once, with the first sharer's goal
            seen.add(start.index)
            groups.setdefault(root[c.index], []).append(start)
    return list(groups.values())


def _merge(best: _Result, new: _Result) -> _Result:
    """Combine two phases: the better plan, the higher bound, the stronger verdict."""
    outcome, assignment, value, bound = best
    if new[1] is not None and (value is None or (new[2] is not None and new[2] <= value)):
        assignment, value = new[1], new[2]
    bound = max(bound, new[3]) if value is not None or new[1] is not None else new[3]
    if new[0] in (Outcome.OPTIMAL, Outcome.INFEASIBLE):
        outcome = new[0]
    elif assignment is not None:
        outcome = Outcome.FEASIBLE
    return outcome, assignment, value, bound


def complete(
    pm: PlanningModel, assignment: Assignment, *, time_limit: float, options: SolveOptions
) -> Assignment | None:
    """Return the solution of `pm` that keeps the plan of `assignment` (its choices and the
    times of its tokens), the rest filled in by the solver, or None if `pm` does not accept it.

    A plan built outside the model (a tiling) is checked this way by the model itself, and
    comes back complete and consistent, a solution the search can start from.
    """
    add_hint(pm, assignment, inactive=False)
    pm.model.add_hint(pm.makespan, assignment.makespan)  # the plan's own, not any above it
    solver = _solver(options, time_limit, "fixed")
    solver.parameters.fix_variables_to_their_hinted_value = True
    solver.parameters.stop_after_first_solution = True
    recorder = _Recorder(1, time.perf_counter(), "check", None)
    try:
        return _solve(pm, solver, recorder)[1]
    finally:
        pm.model.clear_hints()  # type: ignore[no-untyped-call]


class BackgroundBound:
    """CP-SAT's LP-based search for a lower bound of an objective, on a copy of a model, in a
    thread: on a second core it bounds a large problem while the caller builds its plan (CP-SAT
    releases the interpreter while it solves)."""

    def __init__(
        self,
        pm: PlanningModel,
        objective: ObjectiveExpression,
        *,
        time_limit: float,
        deterministic_limit: float,
        options: SolveOptions,
        report: Callable[[float], None] | None = None,
    ) -> None:
        model = cp_model.CpModel()
        model.proto.copy_from(pm.model.proto)
        model.clear_hints()  # type: ignore[no-untyped-call]
        model.proto.clear_objective()
        model.minimize(objective.expr)  # the copy keeps the variables' indices
        self._model = model
        self._solver = _solver(options, time_limit, "max_lp")
        self._solver.parameters.max_deterministic_time = max(deterministic_limit, 0.0)
        self._bound = -math.inf
        self._report = report
        if report is not None:  # each improvement as found, for the progress reports
            self._solver.best_bound_callback = report
        self._thread = threading.Thread(target=self._run, name="lp-bound", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        try:
            status = self._solver.solve(self._model)
        except Exception:  # a bound is optional: the plan stands without one
            return
        if status != cp_model.MODEL_INVALID:
            self._bound = self._solver.best_objective_bound
            # the final bound need not have come by the callback
            if self._report is not None and math.isfinite(self._bound):
                self._report(self._bound)

    def stop(self) -> None:
        """End the search now (the plan was proven optimal otherwise)."""
        self._solver.stop_search()

    def result(self) -> float:
        """Wait for the search to end (its limits) and return its bound, in the objective's
        integer units (-inf if none)."""
        self._thread.join()
        return self._bound


@dataclass(frozen=True, slots=True)
class SubsolverRun:
    """What one subsolver run found (None: nothing within its limits) and the deterministic
    time it took."""

    assignment: Assignment | None
    work: float


def run_subsolver(
    pm: PlanningModel,
    objective: ObjectiveExpression,
    *,
    subsolver: str,
    time_limit: float,
    deterministic_limit: float,
    options: SolveOptions,
    assumptions: Sequence[Literal] = (),
    first_solution: bool = False,
) -> SubsolverRun:
    """Minimize `objective` with one of CP-SAT's subsolvers alone, from the model's hint, with
    `assumptions` (literals) held true for this run only; return the best solution found, if
    any (for refinements such as making a block periodic); with `first_solution`, the first."""
    pm.model.minimize(objective.expr)
    solver = _solver(options, time_limit, subsolver)
    solver.parameters.max_deterministic_time = max(deterministic_limit, 0.0)
    solver.parameters.stop_after_first_solution = first_solution
    recorder = _Recorder(objective.divisor, time.perf_counter(), subsolver, None)
    pm.model.clear_assumptions()
    pm.model.add_assumptions(assumptions)
    try:
        assignment = _solve(pm, solver, recorder)[1]
    finally:
        pm.model.clear_assumptions()
    return SubsolverRun(assignment, solver.response_proto.deterministic_time)


def run_stage(
    pm: PlanningModel,
    objective: ObjectiveExpression,
    *,
    time_limit: float,
    options: SolveOptions,
    started: float,
    stage: str,
    progress: ProgressCallback | None,
    start: Start | None = None,
) -> StageResult:
    """Minimize `objective` on `pm` within `time_limit` seconds.

    With one worker the search runs in deterministic phases: a short warm-up without the LP
    relaxation (`SolveOptions.warmup`, in CP-SAT's deterministic time: it finds good plans fast
    and settles small problems), a constructive first plan if there is none yet, then phases
    capped by the best plan: when the warm-up found a plan and at least `PROOF_SEARCH_BUDGET`
    deterministic units are left, restarts without the LP (80 % of them) and CP-SAT's LP-based
    search (80 % of the rest); then objective lower-bound search (with CP-SAT's symmetry
    reasoning in search, which identical pallets need; half of what is left) and CP-SAT's
    portfolio interleaved in the one thread (the rest). Each phase's share is taken both of the
    wall-clock time and of the deterministic budget (`SolveOptions.deterministic_limit`). More
    workers run the portfolio in parallel. A `start` (a complete plan built outside the search,
    a tiling say, with its objective value in the objective's integer units) replaces the
    warm-up and the first plan: LP-based search bounds it, the portfolio improves it
    (`_from_start`).
    """
    pm.model.minimize(objective.expr)
    recorder = _Recorder(objective.divisor, started, stage, progress)
    begun = time.perf_counter()
    if options.workers > 1:
        if start is not None:
            add_hint(pm, start.assignment)
            recorder.given(start.value)
        best = _solve(pm, _solver(options, time_limit, None), recorder)
        if start is not None:
            best = _merge((Outcome.FEASIBLE, start.assignment, start.value, -math.inf), best)
    else:
        best = _sequential(pm, objective, options, time_limit, recorder, start=start)
    outcome, assignment, value, bound = best
    if outcome is Outcome.OPTIMAL and value is not None:
        bound = value
    seconds = time.perf_counter() - begun
    first = recorder.incumbents[0].seconds if recorder.incumbents else None
    return StageResult(
        outcome=outcome,
        objective=None if value is None else value / objective.divisor,
        objective_int=value,
        bound=bound / objective.divisor,
        assignment=assignment,
        seconds=seconds,
        first_solution_seconds=first,
        incumbents=recorder.incumbents,
    )
