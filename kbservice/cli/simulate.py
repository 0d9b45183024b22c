"""`soho simulate`: a headless shift of the cell on the simulated clock.

    soho simulate --worker anna --pallets 20 [--seed 3] [--generic] [--batch 2]

Load and reason the ontology; split the shift's pallets into batches (`--batch`, 2 by default,
as consecutive sessions of a cell); compile each batch for the worker (their own profile, or
with `--generic` one population-average profile with ω = 0.5, the one-size-fits-all baseline),
plan it and run it with a simulated worker whose true durations are drawn around their own
record (novices slower and more variable) and a robot stand-in sampling within its bounds.
Prints the cycle time, the idle time of each agent, the repairs and the profile error (how far
the durations the plans assumed are from the worker's true ones, before and after the shift's
records are learned; by default each batch is compiled with the records of the ones before).
The functions here are also what `bench/shift.py` runs.
"""

from __future__ import annotations

import argparse
import json
import math
import random
import statistics
import time
from collections import Counter
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from datetime import UTC, datetime
from pathlib import Path
from typing import TYPE_CHECKING

from kbservice.cli.main import EXIT_OK, CliError

if TYPE_CHECKING:
    import soho
    from compiler import CompilationResult
    from kbservice.cli.shift_report import BatchTimeline, TaskRecord
    from kbservice.robotics.wiring import StationShift
    from planner.domain.model import Domain, Problem
    from planner.domain.plan import Plan
    from planner.executive import AgentUsage, ExecutionResult, Replanner, TaskTruth

#: The bundled case study, simulated when no --ontology is given.
CASE_STUDY = Path(__file__).resolve().parents[2] / "ontologies" / "lus_cell.owl"

#: How far a worker's true mean strays from their recorded mean (lognormal σ), by level: a
#: novice's few, older records predict them least well.
TRUE_MEAN_DRIFT = {"novice": 0.08, "intermediate": 0.05, "expert": 0.03}
#: Coefficient of variation of one worker's executions of a function, by level (the case
#: study's histories: Anna 0.15, Bruno 0.08, Carla 0.03 within a 30-execution window).
EXECUTION_CV = {"novice": 0.15, "intermediate": 0.08, "expert": 0.04}


@dataclass(frozen=True, slots=True, kw_only=True)
class Faults:
    """Optional faults of a simulated shift (probabilities per task)."""

    mistakes: float = 0.0
    no_shows: float = 0.0
    robot_failures: float = 0.0
    start_delay_s: tuple[float, float] = (0.0, 1.0)
    no_show_timeout_s: float = 120.0


@dataclass(frozen=True, slots=True)
class PreparedShift:
    """A compiled and planned batch for one worker, reusable across seeds."""

    worker: str
    generic: bool
    compiled: CompilationResult
    plan: Plan
    solve_s: float
    goals: tuple[str, ...] = ()


@dataclass(frozen=True, slots=True, kw_only=True)
class ShiftReport:
    """What a simulated shift gave (times in seconds)."""

    worker: str
    worker_name: str
    generic: bool
    seed: int
    pallets: int
    batches: int
    status: str
    cause: str | None
    reason: str
    cycle_time_s: float
    planned_makespan_s: float | None
    usage: tuple[AgentUsage, ...]
    replans: int
    replan_kinds: tuple[str, ...]
    replan_latency_s: tuple[float, ...]
    profile_error: float
    profile_error_after: float | None
    records_written: int
    wall_s: float
    solve_s: float
    robot: str = "standin"
    safety_stops: int | None = None
    min_separation_m: float | None = None
    min_separation_moving_m: float | None = None  # while the robot moved
    tasks: tuple[TaskRecord, ...] = ()
    timelines: tuple[BatchTimeline, ...] = ()

    @property
    def executed_valid(self) -> bool:
        """Return whether the validator accepts every batch's executed timeline."""
        return all(t.executed_valid for t in self.timelines)

    @property
    def human_idle_s(self) -> float:
        """Return the idle seconds of the human agents."""
        return sum(u.idle_s for u in self.usage if u.kind.value == "human")

    @property
    def robot_idle_s(self) -> float:
        """Return the idle seconds of the robot agents."""
        return sum(u.idle_s for u in self.usage if u.kind.value == "robot")

    @property
    def speedup(self) -> float:
        """Return simulated seconds per wall-clock second."""
        return self.cycle_time_s / self.wall_s if self.wall_s > 0 else math.inf

    def to_dict(self) -> dict[str, object]:
        """Return the report as JSON-ready data."""
        return {
            "worker": self.worker,
            "worker_name": self.worker_name,
            "profile": "generic" if self.generic else "personalized",
            "seed": self.seed,
            "pallets": self.pallets,
            "batches": self.batches,
            "status": self.status,
            "cause": self.cause,
            "reason": self.reason,
            "cycle_time_s": round(self.cycle_time_s, 3),
            "planned_makespan_s": self.planned_makespan_s,
            "idle_s": {u.component: round(u.idle_s, 3) for u in self.usage},
            "busy_s": {u.component: round(u.busy_s, 3) for u in self.usage},
            "replans": self.replans,
            "replan_kinds": list(self.replan_kinds),
            "replan_latency_s": [round(x, 4) for x in self.replan_latency_s],
            "profile_error": round(self.profile_error, 4),
            "profile_error_after": None
            if self.profile_error_after is None
            else round(self.profile_error_after, 4),
            "records_written": self.records_written,
            "wall_s": round(self.wall_s, 3),
            "solve_s": round(self.solve_s, 3),
            "speedup": round(self.speedup, 1),
            "robot": self.robot,
            "safety_stops": self.safety_stops,
            "min_separation_m": None
            if self.min_separation_m is None
            else round(self.min_separation_m, 4),
            "min_separation_moving_m": None
            if self.min_separation_moving_m is None
            else round(self.min_separation_moving_m, 4),
            "tasks_completed": sum(t.outcome == "completed" for t in self.tasks),
            "executed_valid": self.executed_valid,
        }


# -- profiles and truths ---------------------------------------------------------------------


def generic_knowledge(knowledge: soho.CellKnowledge, worker: str) -> soho.CellKnowledge:
    """Return the knowledge with `worker`'s profile replaced by the population average.

    The average profile pools every worker's successful executions per function (so its means
    are the population's) and has the intermediate level, so Eq. (4) uses ω = 0.5.
    """
    import soho

    profile = knowledge.worker(worker)
    pooled: dict[str, list[soho.FunctionStatistics]] = {}
    for other in knowledge.workers:
        for stats in other.statistics:
            pooled.setdefault(stats.function, []).append(stats)
    average = []
    for function, entries in sorted(pooled.items()):
        count = sum(s.count for s in entries)
        if count == 0:
            continue
        mean = sum(s.mean * s.count for s in entries) / count
        # pooled variance: within-worker spread plus the spread between workers' means
        var = sum(s.count * (s.std**2 + (s.mean - mean) ** 2) for s in entries) / count
        success = sum(s.success_rate * s.count for s in entries) / count
        average.append(soho.FunctionStatistics(function, count, mean, math.sqrt(var), success))
    generic = replace(
        profile, expertise=soho.Expertise.INTERMEDIATE, statistics=tuple(average), performance=()
    )
    workers = tuple(generic if w.iri == profile.iri else w for w in knowledge.workers)
    return replace(knowledge, workers=workers)


def true_durations(
    profile: soho.WorkerProfile,
    population: Sequence[soho.WorkerProfile],
    functions: Sequence[str],
    *,
    seed: int,
) -> dict[str, TaskTruth]:
    """Return the worker's true duration distribution of each function, seeded.

    The true mean is the worker's recorded mean (the population's where they have none) times a
    lognormal drift; the spread of executions grows as expertise falls (`EXECUTION_CV`). Each
    function has its own seeded draw, so a function's truth does not depend on the batch.
    """
    from planner.executive import TaskTruth

    level = profile.expertise.value if profile.expertise is not None else "intermediate"
    truths = {}
    for function in sorted(functions):
        rng = random.Random(f"truth:{profile.iri}:{function}:{seed}")
        own = profile.statistics_for(function)
        if own is not None and own.count:
            mean = own.mean
        else:
            means = [s.mean for w in population if (s := w.statistics_for(function)) and s.count]
            if not means:
                continue
            mean = statistics.fmean(means)
        drift = math.exp(rng.gauss(0.0, TRUE_MEAN_DRIFT[level]))
        truths[function] = TaskTruth(mean * drift, EXECUTION_CV[level])
    return truths


def profile_error(compiled: Sequence[CompilationResult], truths: Mapping[str, TaskTruth]) -> float:
    """Return the mean relative error, over the worker's functions, of the durations the plans
    assumed (δ of Eq. 4) against the worker's true means."""
    deltas: dict[str, float] = {}
    for result in compiled:
        for e in result.durations:
            if e.omega is not None and e.function in truths:
                deltas.setdefault(e.function, e.delta_s)
    errors = [abs(d - truths[f].mean_s) / truths[f].mean_s for f, d in deltas.items()]
    return statistics.fmean(errors) if errors else 0.0


def worker_functions(compiled: CompilationResult) -> list[str]:
    """Return the function IRIs of the worker's values in a compiled domain."""
    return sorted({e.function for e in compiled.durations if e.omega is not None})


# -- planning and running ----------------------------------------------------------------------


def default_solver() -> Replanner:
    """Return `planner.solve` as a `Replanner` (the makespan objective, seed 0)."""
    from planner.solve import SolveOptions, solve

    def replan(domain: Domain, problem: Problem, *, time_limit: float) -> Plan:
        return solve(domain, problem, options=SolveOptions(time_limit=time_limit))

    return replan


def find_worker(knowledge: soho.CellKnowledge, name: str) -> soho.WorkerProfile:
    """Return the worker with this IRI, local name or (case-insensitive) name."""
    try:
        return knowledge.worker(name)
    except KeyError:
        matches = [w for w in knowledge.workers if w.name.casefold() == name.casefold()]
        if len(matches) == 1:
            return matches[0]
        known = ", ".join(f"{w.name} ({w.iri.rsplit('#', 1)[-1]})" for w in knowledge.workers)
        raise CliError(
            f"no worker {name!r} in the knowledge base", hint=f"name one of: {known}"
        ) from None


def batch(knowledge: soho.CellKnowledge, pallets: int, goals: Sequence[str] = ()) -> list[str]:
    """Return `pallets` goal names: `goals` (or every goal of the cell) repeated in turn."""
    names = list(goals) or [g.iri for g in knowledge.goals]
    if not names:
        raise CliError("the ontology has no production goal to simulate")
    return [names[k % len(names)] for k in range(pallets)]


def prepare_shift(
    knowledge: soho.CellKnowledge,
    worker: str,
    goals: Sequence[str],
    *,
    generic: bool = False,
    solver: Replanner | None = None,
    time_limit_s: float = 10.0,
) -> PreparedShift:
    """Compile and plan a batch for `worker` (their own profile, or the generic one)."""
    import compiler

    profile = find_worker(knowledge, worker)
    source = generic_knowledge(knowledge, profile.iri) if generic else knowledge
    try:
        compiled = compiler.compile(source, list(goals), profile.iri)
    except compiler.CompileError as error:
        raise CliError(error.reason, hint=error.hint) from None
    solve = solver or default_solver()
    started = time.perf_counter()
    plan = solve(compiled.domain, compiled.problem, time_limit=time_limit_s)
    elapsed = time.perf_counter() - started
    if not plan.status.has_plan:
        raise CliError(
            f"no plan for {len(goals)} pallet(s) of {profile.name}: the planner returned "
            f"{plan.status.value} in {elapsed:.1f} s",
            hint="give the planner more time (--time-limit) or simulate fewer pallets",
        )
    return PreparedShift(profile.iri, generic, compiled, plan, elapsed, tuple(goals))


@dataclass(frozen=True, slots=True)
class BatchRun:
    """One batch executed: the executive's result, wall seconds, records learned, its tasks and
    its planned and executed timelines."""

    result: ExecutionResult
    wall_s: float
    records: int
    tasks: tuple[TaskRecord, ...]
    timeline: BatchTimeline


def run_prepared_shift(
    prepared: PreparedShift,
    kb: soho.KnowledgeBase,
    truths: Mapping[str, TaskTruth],
    *,
    seed: int,
    faults: Faults | None = None,
    solver: Replanner | None = None,
    replan_time_limit_s: float = 3.0,
    learn: bool = False,
    log: Path | None = None,
    station: StationShift | None = None,
    number: int = 0,
) -> BatchRun:
    """Run one planned batch on the simulated clock with a simulated worker and a robot: the
    PyBullet station's (`station`) or a stand-in sampling within the plan's bounds."""
    from kbservice.cli.shift_report import TaskRecorder, batch_timeline
    from kbservice.learning import PerformanceLearner
    from kbservice.robotics.wiring import follow_worker, function_of
    from planner.executive import (
        ExecutionLog,
        Executive,
        ExecutiveOptions,
        RobotBehaviour,
        SimulatedClock,
        SimulatedRobot,
        SimulatedWorker,
        WorkerBehaviour,
    )

    faults = faults or Faults()
    compiled = prepared.compiled
    clock = SimulatedClock()
    human = SimulatedWorker(
        clock,
        WorkerBehaviour(
            truths=truths,
            start_delay_s=faults.start_delay_s,
            mistake_probability=faults.mistakes,
            no_show_probability=faults.no_shows,
        ),
        seed=seed,
    )
    station_port = station.port(clock) if station is not None else None
    robot = station_port or SimulatedRobot(
        clock, RobotBehaviour(failure_probability=faults.robot_failures), seed=seed + 1
    )
    executive = Executive(
        prepared.plan,
        compiled.domain,
        compiled.problem,
        human=human,
        robot=robot,
        clock=clock,
        replanner=solver or default_solver(),
        options=ExecutiveOptions(
            no_show_timeout_s=faults.no_show_timeout_s, replan_time_limit_s=replan_time_limit_s
        ),
        function_of=function_of(compiled.trace),
    )
    recorder = TaskRecorder(number)
    executive.bus.subscribe(recorder)
    if station_port is not None:
        executive.bus.subscribe(follow_worker(station_port))
    learner = None
    if learn:
        learner = PerformanceLearner(
            kb, shift_start=datetime.now(UTC), function_of=function_of(compiled.trace)
        )
        executive.bus.subscribe(learner)
    execution_log = ExecutionLog(log) if log is not None else None
    if execution_log is not None:
        executive.bus.subscribe(execution_log)
    started = time.perf_counter()
    try:
        result = executive.run()
    finally:
        if execution_log is not None:
            execution_log.close()
    wall = time.perf_counter() - started
    records = 0 if learner is None else sum(r.record is not None for r in learner.records)
    tasks = recorder.with_robot(station_port.log) if station_port else recorder.records
    timeline = batch_timeline(number, prepared.goals, prepared.plan, result)
    return BatchRun(result, wall, records, tuple(tasks), timeline)


def simulate_shift(
    kb: soho.KnowledgeBase,
    worker: str,
    goals: Sequence[str],
    *,
    seed: int,
    batch_size: int = 2,
    generic: bool = False,
    faults: Faults | None = None,
    solver: Replanner | None = None,
    time_limit_s: float = 10.0,
    replan_time_limit_s: float = 3.0,
    learn: bool = False,
    log: Path | None = None,
    plans: dict[tuple[str, bool, tuple[str, ...]], PreparedShift] | None = None,
    station: StationShift | None = None,
) -> ShiftReport:
    """Simulate a shift: the pallets in batches of `batch_size` (0: all at once), each batch
    compiled, planned and run after the previous one, as a cell's sessions would be.

    With `learn`, each batch's records go into `kb` and the next batch is compiled with them.
    Without, `plans` (if given) caches the planned batches across calls, since the same batch
    gives the same plan.
    """
    import compiler

    knowledge = kb.knowledge()
    profile = find_worker(knowledge, worker)
    size = batch_size if batch_size > 0 else len(goals)
    batches = [tuple(goals[k : k + size]) for k in range(0, len(goals), size)]
    population = knowledge.workers
    truths: dict[str, TaskTruth] = {}
    compiled: list[CompilationResult] = []
    runs: list[BatchRun] = []
    solve_s = 0.0
    planned_s = 0.0
    for number, goal_batch in enumerate(batches):
        key = (profile.iri, generic, goal_batch)
        prepared = None if learn or plans is None else plans.get(key)
        if prepared is None:
            prepared = prepare_shift(
                kb.knowledge(),
                profile.iri,
                goal_batch,
                generic=generic,
                solver=solver,
                time_limit_s=time_limit_s,
            )
            solve_s += prepared.solve_s
            if plans is not None and not learn:
                plans[key] = prepared
        compiled.append(prepared.compiled)
        truths.update(
            true_durations(profile, population, worker_functions(prepared.compiled), seed=seed)
        )
        makespan = prepared.plan.metrics.makespan
        planned_s += (makespan or 0) * prepared.compiled.domain.time_unit_seconds
        run = run_prepared_shift(
            prepared,
            kb,
            truths,
            seed=seed * 1000 + number,
            faults=faults,
            solver=solver,
            replan_time_limit_s=replan_time_limit_s,
            learn=learn,
            log=log,
            station=station,
            number=number,
        )
        runs.append(run)
        if not run.result.completed:
            break
    after = None
    if learn:
        updated = kb.knowledge()
        source = generic_knowledge(updated, profile.iri) if generic else updated
        after = profile_error(
            [compiler.compile(source, list(b), profile.iri) for b in dict.fromkeys(batches)],
            truths,
        )
    last = runs[-1].result
    usage: dict[str, AgentUsage] = {}
    for run in runs:
        for u in run.result.usage:
            seen = usage.get(u.component)
            usage[u.component] = (
                u
                if seen is None
                else replace(
                    seen,
                    busy_s=seen.busy_s + u.busy_s,
                    idle_s=seen.idle_s + u.idle_s,
                    tasks=seen.tasks + u.tasks,
                )
            )
    return ShiftReport(
        worker=profile.iri,
        worker_name=profile.name,
        generic=generic,
        seed=seed,
        pallets=len(goals),
        batches=len(batches),
        status=last.status.value,
        cause=None if last.cause is None else last.cause.value,
        reason=last.reason,
        cycle_time_s=sum(r.result.cycle_time_s for r in runs),
        planned_makespan_s=planned_s,
        usage=tuple(usage.values()),
        replans=sum(len(r.result.replans) for r in runs),
        replan_kinds=tuple(x.failure.value for r in runs for x in r.result.replans),
        replan_latency_s=tuple(x.latency_s for r in runs for x in r.result.replans),
        profile_error=profile_error(compiled, truths),
        profile_error_after=after,
        records_written=sum(r.records for r in runs),
        wall_s=sum(r.wall_s for r in runs),
        solve_s=solve_s,
        robot="standin" if station is None else "station",
        safety_stops=None if station is None else station.safety_stops,
        min_separation_m=None
        if station is None or math.isinf(station.min_separation_m)
        else station.min_separation_m,
        min_separation_moving_m=None
        if station is None or math.isinf(station.min_separation_moving_m)
        else station.min_separation_moving_m,
        tasks=tuple(t for r in runs for t in r.tasks),
        timelines=tuple(r.timeline for r in runs),
    )


# -- the command -------------------------------------------------------------------------------


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add `soho simulate`."""
    parser = subparsers.add_parser(
        "simulate",
        help="run a headless shift on the simulated clock with a simulated worker",
        description="Compile a batch of pallets for a worker, plan it and run it with the "
        "executive on the simulated clock: the worker's true durations are drawn around their "
        "own record (novices slower and more variable), the robot's within its bounds. Prints "
        "cycle time, idle time per agent, repairs and profile error. --generic plans with one "
        "population-average profile and ω = 0.5 (the one-size-fits-all baseline). Exit 0 when "
        "the shift ran (completed or stopped with a reason), 2 on bad input.",
    )
    parser.add_argument(
        "--ontology",
        action="append",
        type=Path,
        metavar="FILE",
        help=f"ontology files (default: the bundled case study, {CASE_STUDY.name})",
    )
    parser.add_argument("--catalog", type=Path, help="a Protégé catalog-v001.xml")
    parser.add_argument("--cache-dir", type=Path, help="reasoning cache folder")
    parser.add_argument("--worker", required=True, metavar="W", help="worker IRI, name or label")
    parser.add_argument("--pallets", type=int, default=4, metavar="N", help="pallets (default 4)")
    parser.add_argument(
        "--goal", action="append", default=[], metavar="G", help="goal(s) to cycle through"
    )
    parser.add_argument("--seed", type=int, default=0, metavar="S", help="seed (default 0)")
    parser.add_argument(
        "--batch",
        type=int,
        default=2,
        metavar="N",
        help="plan N pallets at a time, one batch after the other (default 2; 0: all at once)",
    )
    parser.add_argument(
        "--generic", action="store_true", help="plan with the population-average profile"
    )
    parser.add_argument("--mistakes", type=float, default=0.0, metavar="P")
    parser.add_argument("--no-shows", type=float, default=0.0, metavar="P")
    parser.add_argument("--robot-failures", type=float, default=0.0, metavar="P")
    parser.add_argument("--time-limit", type=float, default=10.0, metavar="S", help="planner, s")
    parser.add_argument(
        "--replan-time-limit", type=float, default=3.0, metavar="S", help="per repair, s"
    )
    parser.add_argument(
        "--no-learn",
        dest="learn",
        action="store_false",
        help="do not learn from the shift (by default its records go into this run's in-memory "
        "knowledge base, and the profile error is given again after them)",
    )
    parser.add_argument("--log", type=Path, metavar="FILE", help="execution log (JSON lines)")
    parser.add_argument(
        "--robot",
        choices=("station", "standin"),
        default="station",
        help="station: the simulated UR10e (PyBullet, motion planning, speed-and-separation "
        "monitoring, the worker's avatar) in its own process (default); standin: durations "
        "sampled within the plan's bounds (fast)",
    )
    parser.add_argument(
        "--report",
        type=Path,
        metavar="DIR",
        help="write the report there: report.json, tasks.csv, each batch's plan and executed "
        "timeline (JSON) and their Gantt charts (SVG)",
    )
    parser.add_argument("--json", action="store_true", help="print the report as JSON")
    parser.set_defaults(handler=run_simulate)


def run_simulate(args: argparse.Namespace) -> int:
    """Run the shift and print its report."""
    import soho

    if args.pallets < 1:
        raise CliError(f"--pallets {args.pallets} must be at least 1", hint="simulate 1 or more")
    for name in ("mistakes", "no_shows", "robot_failures"):
        if not 0.0 <= getattr(args, name) <= 1.0:
            raise CliError(f"--{name.replace('_', '-')} {getattr(args, name)} is not in [0, 1]")
    files = args.ontology or [CASE_STUDY]
    kb = soho.load(files, catalog=args.catalog, cache_dir=args.cache_dir)
    kb.reason()
    knowledge = kb.knowledge()
    profile = find_worker(knowledge, args.worker)
    if args.batch < 0:
        raise CliError(f"--batch {args.batch} must be 0 (all at once) or more")
    station = None
    if args.robot == "station":
        from kbservice.robotics.layout import LayoutMappingError
        from kbservice.robotics.wiring import StationShift

        try:
            station = StationShift(knowledge)
        except LayoutMappingError as error:
            raise CliError(
                f"the robot cannot be simulated in this cell: {error}",
                hint="complete the geometry the message names, or run with --robot standin",
            ) from None
    try:
        goals = batch(knowledge, args.pallets, args.goal)
        report = simulate_shift(
            kb,
            profile.iri,
            goals,
            seed=args.seed,
            batch_size=args.batch,
            generic=args.generic,
            faults=Faults(
                mistakes=args.mistakes, no_shows=args.no_shows, robot_failures=args.robot_failures
            ),
            time_limit_s=args.time_limit,
            replan_time_limit_s=args.replan_time_limit,
            learn=args.learn,
            log=args.log,
            station=station,
        )
    except KeyError as error:
        raise CliError(str(error).strip("'\"")) from None
    finally:
        if station is not None:
            station.close()
    if args.report is not None:
        from kbservice.cli.shift_report import write_report

        write_report(args.report, report.to_dict(), report.tasks, report.timelines)
    if args.json:
        print(json.dumps(report.to_dict(), indent=2, ensure_ascii=False))
    else:
        print(_text(report))
    return EXIT_OK


def _text(report: ShiftReport) -> str:
    profile = "generic (population average, ω 0.5)" if report.generic else "personalized"
    lines = [
        f"shift of {report.pallets} pallet(s) in {report.batches} batch(es) for "
        f"{report.worker_name}, {profile} profile, seed {report.seed}: {report.status}"
        + (f" ({report.cause}: {report.reason})" if report.cause else ""),
        f"  cycle time        {report.cycle_time_s:9.1f} s  "
        f"(planned {report.planned_makespan_s:.0f} s)",
    ]
    for usage in report.usage:
        lines.append(
            f"  idle {usage.component:<12} {usage.idle_s:9.1f} s  (busy {usage.busy_s:.1f} s, "
            f"{usage.tasks} tasks)"
        )
    latency = (
        f", latency median {statistics.median(report.replan_latency_s):.2f} s"
        if report.replan_latency_s
        else ""
    )
    kinds = ", ".join(f"{n} {k}" for k, n in sorted(Counter(report.replan_kinds).items()))
    lines.append(
        f"  replans           {report.replans:9d}" + (f" ({kinds})" if kinds else "") + latency
    )
    error = f"  profile error     {100 * report.profile_error:8.1f} %"
    if report.profile_error_after is not None:
        error += (
            f"  → {100 * report.profile_error_after:.1f} % after learning "
            f"{report.records_written} records"
        )
    lines.append(error)
    if report.robot == "station":

        def metres(value: float | None) -> str:
            return "never near" if value is None else f"{value:.3f} m"

        lines.append(
            f"  robot (PyBullet)  {report.safety_stops or 0:9d} safety stops, minimum separation "
            f"{metres(report.min_separation_moving_m)} while moving "
            f"({metres(report.min_separation_m)} at rest too)"
        )
    lines.append(
        "  executed timeline "
        + ("accepted by the validator" if report.executed_valid else "REJECTED by the validator")
    )
    lines.append(
        f"  simulated in {report.wall_s:.2f} s wall ({report.speedup:.0f}× real time), "
        f"planning {report.solve_s:.2f} s"
    )
    return "\n".join(lines)
