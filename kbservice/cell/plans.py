"""Plans made for the cell: planned, stored with their domain, problem and trace, read back."""

from __future__ import annotations

import threading
from collections import OrderedDict
from dataclasses import dataclass

import compiler
from kbservice.cell.planning import BatchRequest, Objective, PlannedTask, Planning, agent_tasks
from kbservice.store.plans import PlanStore, StoredPlan
from planner.domain import (
    Domain,
    Problem,
    domain_from_json,
    domain_to_json,
    problem_from_json,
    problem_to_json,
)
from planner.domain.plan import Plan


@dataclass(frozen=True, slots=True)
class LoadedPlan:
    """A stored plan with its parsed plan, domain, problem and trace."""

    stored: StoredPlan
    plan: Plan
    domain: Domain
    problem: Problem
    trace: compiler.Trace | None
    tasks: tuple[PlannedTask, ...]


class PlanBook:
    """Make plans (`Planning`), keep them (`PlanStore`), read them back (a few kept parsed)."""

    def __init__(self, planning: Planning, store: PlanStore, *, keep_parsed: int = 16) -> None:
        self._planning = planning
        self._store = store
        self._parsed: OrderedDict[str, LoadedPlan] = OrderedDict()
        self._gantt: OrderedDict[str, str] = OrderedDict()
        self._keep = keep_parsed
        self._lock = threading.Lock()

    def create(
        self,
        batch: BatchRequest,
        *,
        goals: tuple[tuple[str, int], ...],
        objective: Objective,
        time_limit_s: float | None,
        created_by: str,
    ) -> tuple[StoredPlan, Plan, list[PlannedTask], float]:
        """Compile and plan the batch, store the outcome (even without a plan), return it."""
        planned = self._planning.plan(batch, objective=objective, time_limit_s=time_limit_s)
        result = planned.compiled.result
        stored = self._store.add(
            created_by=created_by,
            worker_iri=planned.compiled.worker.iri,
            goals=goals,
            status=planned.plan.status.value,
            objective=objective.value,
            plan_json=planned.plan.to_json(),
            domain_json=domain_to_json(result.domain),
            problem_json=problem_to_json(result.problem),
            trace_json=result.trace.to_json(),
            solve_seconds=planned.seconds,
        )
        tasks = agent_tasks(planned.plan, result.domain, result.trace)
        self._remember(
            LoadedPlan(
                stored, planned.plan, result.domain, result.problem, result.trace, tuple(tasks)
            )
        )
        return stored, planned.plan, tasks, result.domain.time_unit_seconds

    def load(self, plan_id: str) -> LoadedPlan:
        """Return a stored plan, parsed (NotFoundError for an unknown id)."""
        with self._lock:
            cached = self._parsed.get(plan_id)
            if cached is not None:
                self._parsed.move_to_end(plan_id)
                return cached
        stored = self._store.get(plan_id)
        domain = domain_from_json(stored.domain_json)
        trace = compiler.Trace.from_json(stored.trace_json) if stored.trace_json else None
        plan = Plan.from_json(stored.plan_json)
        loaded = LoadedPlan(
            stored,
            plan,
            domain,
            problem_from_json(stored.problem_json),
            trace,
            tuple(agent_tasks(plan, domain, trace)),
        )
        self._remember(loaded)
        return loaded

    def get(self, plan_id: str) -> tuple[StoredPlan, Plan, list[PlannedTask], float]:
        """Return what `create` returned for this plan."""
        loaded = self.load(plan_id)
        return loaded.stored, loaded.plan, list(loaded.tasks), loaded.domain.time_unit_seconds

    def gantt(self, plan_id: str) -> str:
        """Return the plan's Gantt chart as SVG (drawn once)."""
        from planner.gantt import render_gantt

        with self._lock:
            cached = self._gantt.get(plan_id)
        if cached is not None:
            return cached
        loaded = self.load(plan_id)
        svg = str(render_gantt(loaded.plan, domain=loaded.domain))
        with self._lock:
            self._gantt[plan_id] = svg
            while len(self._gantt) > self._keep:
                self._gantt.popitem(last=False)
        return svg

    def _remember(self, loaded: LoadedPlan) -> None:
        with self._lock:
            self._parsed[loaded.stored.id] = loaded
            while len(self._parsed) > self._keep:
                self._parsed.popitem(last=False)
