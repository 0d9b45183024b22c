"""Compile and plan for the served knowledge: goal batch + worker → domain, problem, plan.

The compiler works on the frozen snapshot (no lock); the planner runs CP-SAT, which releases
the GIL, so a plan being searched does not stall the other requests.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass
from enum import StrEnum

import compiler
import soho
from kbservice.cell.knowledge import CellKnowledgeBase
from planner.domain import Domain
from planner.domain.plan import Plan, PlanToken, TokenKind

INSTRUCTION_NOTE = "instruction:"


class Objective(StrEnum):
    """What the planner optimizes (as `soho plan --objective`)."""

    MAKESPAN = "makespan"  # nominal cycle time
    ROBUST = "robust"  # cycle time with every uncertain duration at its worst
    RISK = "risk"  # collision risk first, then cycle time
    BALANCE = "balance"  # balanced idle time first, then cycle time


@dataclass(frozen=True, slots=True)
class BatchRequest:
    """A goal batch for one worker, with the cell's state."""

    worker: str  # IRI, local name, name or label
    goals: tuple[compiler.GoalRequest, ...]
    occupied: tuple[compiler.Occupancy, ...] = ()
    horizon_s: float | None = None

    def options(self) -> compiler.CompileOptions:
        """Return the compiler's options for this request."""
        return compiler.CompileOptions(
            state=compiler.CellState(self.occupied), horizon=self.horizon_s
        )


@dataclass(frozen=True, slots=True)
class Compiled:
    """A compilation for a resolved worker."""

    worker: soho.WorkerProfile
    result: compiler.CompilationResult
    seconds: float


@dataclass(frozen=True, slots=True)
class Planned:
    """A compiled batch and the plan found for it."""

    compiled: Compiled
    plan: Plan
    objective: Objective
    seconds: float


@dataclass(frozen=True, slots=True)
class PlannedTask:
    """One agent task of a plan, in seconds from the plan's start."""

    token: str
    component: str
    agent: str
    human: bool
    value: str
    function: str | None
    start_s: float
    end_s: float


class Planning:
    """Compiles with a `compiler.Compiler` per knowledge snapshot and plans with `planner`."""

    def __init__(self, knowledge: CellKnowledgeBase, *, time_limit_s: float) -> None:
        self._knowledge = knowledge
        self._time_limit_s = time_limit_s
        self._compiler: tuple[soho.CellKnowledge, compiler.Compiler] | None = None

    def _compiler_for(self, knowledge: soho.CellKnowledge) -> compiler.Compiler:
        cached = self._compiler
        if cached is None or cached[0] is not knowledge:
            cached = (knowledge, compiler.Compiler(knowledge))
            self._compiler = cached
        return cached[1]

    def compile(self, request: BatchRequest) -> Compiled:
        """Compile the batch for its worker (CompileError names what is wrong and the fix)."""
        catalog = self._knowledge.catalog()
        worker = catalog.worker(request.worker)
        started = time.perf_counter()
        result = self._compiler_for(catalog.knowledge).compile(
            request.goals, worker.iri, options=request.options()
        )
        return Compiled(worker, result, time.perf_counter() - started)

    def plan(
        self,
        request: BatchRequest,
        *,
        objective: Objective = Objective.MAKESPAN,
        time_limit_s: float | None = None,
    ) -> Planned:
        """Compile, then search a plan (at most the configured time limit)."""
        from planner.solve import Lexicographic, SolveOptions, solve
        from planner.solve import Objective as PlannerObjective

        compiled = self.compile(request)
        limit = min(time_limit_s or self._time_limit_s, self._time_limit_s)
        objectives: dict[Objective, PlannerObjective | Lexicographic] = {
            Objective.MAKESPAN: PlannerObjective.makespan(),
            Objective.ROBUST: PlannerObjective.robust(),
            Objective.RISK: Lexicographic((PlannerObjective.risk(), PlannerObjective.makespan())),
            Objective.BALANCE: Lexicographic(
                (PlannerObjective.idle_balance(), PlannerObjective.makespan())
            ),
        }
        started = time.perf_counter()
        plan = solve(
            compiled.result.domain,
            compiled.result.problem,
            objective=objectives[objective],
            options=SolveOptions(time_limit=limit),
        )
        return Planned(compiled, plan, objective, time.perf_counter() - started)


def agent_tasks(plan: Plan, domain: Domain, trace: compiler.Trace | None) -> list[PlannedTask]:
    """Return the worker's and the robot's tasks of a plan, by scheduled start; the function of
    each comes from the compiler's trace (else the domain's instruction notes)."""
    agents = {a.component: a for a in domain.annotations.agents}
    instructions = {
        n.key[len(INSTRUCTION_NOTE) :]: n.text
        for n in domain.annotations.notes
        if n.key.startswith(INSTRUCTION_NOTE)
    }
    unit, origin = domain.time_unit_seconds, plan.origin
    tasks = []
    for token in plan.tokens():
        agent = agents.get(token.component)
        if agent is None or token.kind not in (TokenKind.REQUIRED, TokenKind.GOAL):
            continue
        tasks.append(
            PlannedTask(
                token=token.id,
                component=token.component,
                agent=agent.agent,
                human=agent.kind.value == "human",
                value=token.value,
                function=_function(token, trace) or instructions.get(token.value),
                start_s=(token.scheduled_start - origin) * unit,
                end_s=(token.scheduled_end - origin) * unit,
            )
        )
    return sorted(tasks, key=lambda t: (t.start_s, t.component, t.token))


def _function(token: PlanToken, trace: compiler.Trace | None) -> str | None:
    if trace is None:
        return None
    try:
        iris = trace.iris_of(compiler.TraceKind.VALUE, f"{token.component}.{token.value}")
    except KeyError:
        return None
    return iris[0] if iris else None


def goal_requests(goals: Sequence[tuple[str, int]]) -> tuple[compiler.GoalRequest, ...]:
    """Return compiler requests for (goal, count) pairs."""
    return tuple(compiler.GoalRequest(goal, count=count) for goal, count in goals)
