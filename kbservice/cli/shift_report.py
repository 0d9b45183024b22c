"""What `soho simulate --report DIR` writes: every executed task, the plans, their Gantt charts
and the shift's figures (cycle time, safety stops, minimum separation), checked against the plan.

The task records come from the executive's events (one subscriber per batch); the robot's
figures from the station's log when the PyBullet robot ran. The executed timeline of each batch
is rebuilt from the executive's executed time points and checked by the independent validator,
so a report says whether what happened is a timeline the domain allows.
"""

from __future__ import annotations

import csv
import json
import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from planner.executive.events import (
    ExecutionEvent,
    TaskCompleted,
    TaskDispatched,
    TaskFailed,
)

if TYPE_CHECKING:
    from kbservice.robotics.station import StationLog
    from planner.domain.model import Domain, Problem
    from planner.domain.plan import Plan
    from planner.executive import ExecutionResult


@dataclass(frozen=True, slots=True, kw_only=True)
class TaskRecord:
    """One task as it ran: who, what, when (seconds since its batch began), how it ended."""

    batch: int
    task_id: str
    agent_kind: str
    agent: str
    value: str
    function: str | None
    requested_s: float
    started_s: float | None
    ended_s: float
    duration_s: float
    planned_lower_s: float
    planned_upper_s: float | None
    outcome: str  # completed | failed:<kind>
    code: str = ""
    safety_stops: int = 0
    min_separation_m: float | None = None
    planning_s: float | None = None


@dataclass
class TaskRecorder:
    """An executive subscriber that keeps a `TaskRecord` per task outcome of one batch."""

    batch: int
    records: list[TaskRecord] = field(default_factory=list)
    _dispatched: dict[str, TaskDispatched] = field(default_factory=dict)

    def __call__(self, event: ExecutionEvent) -> None:
        if isinstance(event, TaskDispatched):
            self._dispatched[event.task_id] = event
        elif isinstance(event, TaskCompleted):
            self._add(event, "completed", event.started_s, event.duration_s, event.result_code)
        elif isinstance(event, TaskFailed):
            self._add(event, f"failed:{event.failure.value}", None, None, event.code)

    def _add(
        self,
        event: TaskCompleted | TaskFailed,
        outcome: str,
        started_s: float | None,
        duration_s: float | None,
        code: str,
    ) -> None:
        dispatched = self._dispatched.get(event.task_id)
        requested = dispatched.time_s if dispatched is not None else event.time_s
        begun = started_s if started_s is not None else requested
        self.records.append(
            TaskRecord(
                batch=self.batch,
                task_id=event.task_id,
                agent_kind=event.agent_kind.value,
                agent=event.agent,
                value=event.value,
                function=event.function,
                requested_s=requested,
                started_s=started_s,
                ended_s=event.time_s,
                duration_s=duration_s if duration_s is not None else event.time_s - begun,
                planned_lower_s=dispatched.lower_s if dispatched is not None else 0.0,
                planned_upper_s=dispatched.upper_s if dispatched is not None else None,
                outcome=outcome,
                code=code,
            )
        )

    def with_robot(self, log: StationLog) -> list[TaskRecord]:
        """Return the records with the robot process's figures on the robot's tasks."""
        from dataclasses import replace

        summaries = dict(log.executed)  # a retried task: its last attempt
        out = []
        for record in self.records:
            found = summaries.get(record.task_id) if record.agent_kind == "robot" else None
            if found is None:
                out.append(record)
                continue
            separation = found.min_separation_m
            out.append(
                replace(
                    record,
                    safety_stops=found.safety_stops,
                    min_separation_m=None if math.isinf(separation) else separation,
                    planning_s=found.planning_time_s,
                )
            )
        return out


@dataclass(frozen=True, slots=True)
class BatchTimeline:
    """A batch's plan, as planned and as executed, with the validator's verdict on the latter."""

    number: int
    goals: tuple[str, ...]
    domain: Domain
    problem: Problem
    planned: Plan
    executed: Plan
    violations: tuple[str, ...]

    @property
    def executed_valid(self) -> bool:
        """Return whether the validator accepts the executed timeline."""
        return not self.violations


def batch_timeline(
    number: int, goals: Sequence[str], planned: Plan, result: ExecutionResult
) -> BatchTimeline:
    """Return the batch's planned and executed plans; the executed one checked by the validator."""
    from planner.validate import validate_plan

    executed = result.executed_plan()
    problem = result.final_problem
    assert problem is not None
    report = validate_plan(result.final_domain, problem, executed, observed=True)
    violations = tuple(str(v) for v in report.violations)
    if not result.completed:
        violations = ()  # a stopped batch's remainder never ran: nothing to hold it to
    return BatchTimeline(
        number, tuple(goals), result.final_domain, problem, planned, executed, violations
    )


def write_report(
    directory: Path,
    summary: dict[str, object],
    tasks: Sequence[TaskRecord],
    timelines: Sequence[BatchTimeline],
) -> list[Path]:
    """Write the report files into `directory` (created); return their paths.

    `report.json` (the summary, every task, the validator's verdict per batch), `tasks.csv`,
    per batch `plan-N.json` (as planned), `executed-N.json`, and the Gantt charts `plan-N.svg`
    and `executed-N.svg`.
    """
    from planner.domain.plan import write_plan_file
    from planner.gantt import write_gantt

    directory.mkdir(parents=True, exist_ok=True)
    written = []
    for timeline in timelines:
        n = timeline.number + 1
        for name, plan in (("plan", timeline.planned), ("executed", timeline.executed)):
            json_path = directory / f"{name}-{n}.json"
            write_plan_file(plan, json_path)
            svg_path = write_gantt(plan, directory / f"{name}-{n}.svg", domain=timeline.domain)
            written += [json_path, svg_path]
    rows = [asdict(t) for t in tasks]
    csv_path = directory / "tasks.csv"
    with csv_path.open("w", newline="", encoding="utf-8") as out:
        writer = csv.DictWriter(out, fieldnames=list(TaskRecord.__dataclass_fields__))
        writer.writeheader()
        writer.writerows(rows)
    document = {
        **summary,
        "batches": [
            {
                "number": t.number + 1,
                "goals": list(t.goals),
                "plan": f"plan-{t.number + 1}.json",
                "executed": f"executed-{t.number + 1}.json",
                "executed_valid": t.executed_valid,
                "violations": list(t.violations),
            }
            for t in timelines
        ],
        "tasks": rows,
    }
    json_path = directory / "report.json"
    json_path.write_text(
        json.dumps(document, indent=2, ensure_ascii=False, default=_finite), encoding="utf-8"
    )
    return [json_path, csv_path, *written]


def _finite(value: object) -> object:
    raise TypeError(f"not JSON serializable: {type(value).__name__}")
