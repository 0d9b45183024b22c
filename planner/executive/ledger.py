"""What a shift has done so far: busy time and task counts per agent, repairs, and the
consecutive failures that end a shift when they pass the options' limits."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

from planner.domain.model import AgentTimeline
from planner.executive.events import AgentUsage
from planner.executive.results import ReplanRecord
from planner.executive.running import OpenTask


@dataclass
class ShiftLedger:
    """Counters of one shift (the executive's loop is their only writer)."""

    busy_s: dict[str, float] = field(default_factory=dict)
    tasks: dict[str, int] = field(default_factory=dict)
    completed: int = 0
    replans: list[ReplanRecord] = field(default_factory=list)
    no_shows: dict[str, int] = field(default_factory=dict)  # consecutive, per worker
    failures: dict[tuple[str, str], int] = field(default_factory=dict)  # consecutive, per value

    def task_done(self, task: OpenTask, duration_s: float) -> None:
        """Count a completed task; it ends its agent's and its value's runs of failures."""
        self.busy_s[task.component] = self.busy_s.get(task.component, 0.0) + max(0.0, duration_s)
        self.tasks[task.component] = self.tasks.get(task.component, 0) + 1
        self.completed += 1
        self.failures.pop((task.component, task.value), None)
        self.no_shows.pop(task.agent, None)

    def no_show(self, task: OpenTask) -> int:
        """Count a missed task; return the worker's run of missed tasks."""
        self.no_shows[task.agent] = self.no_shows.get(task.agent, 0) + 1
        return self.no_shows[task.agent]

    def failure(self, task: OpenTask) -> int:
        """Count a failure of the task's value on its agent; return the run of failures."""
        key = (task.component, task.value)
        self.failures[key] = self.failures.get(key, 0) + 1
        return self.failures[key]

    def usage(self, agents: Iterable[AgentTimeline], cycle_s: float) -> tuple[AgentUsage, ...]:
        """Return busy and idle seconds of each agent over a cycle of `cycle_s` seconds."""
        out = []
        for agent in agents:
            busy = min(self.busy_s.get(agent.component, 0.0), max(0.0, cycle_s))
            out.append(
                AgentUsage(
                    component=agent.component,
                    kind=agent.kind,
                    agent=agent.agent,
                    busy_s=busy,
                    idle_s=max(0.0, cycle_s) - busy,
                    tasks=self.tasks.get(agent.component, 0),
                )
            )
        return tuple(out)
