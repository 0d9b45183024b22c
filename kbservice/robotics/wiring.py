"""Wire the simulated UR10e into a production session: the port, its clock, the worker's side."""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import Any

from compiler import Trace, TraceKind
from kbservice.robotics.layout import robot_catalog
from kbservice.robotics.station import StationRobotPort
from planner.domain import AgentKind
from planner.executive.events import (
    ExecutionEvent,
    TaskCompleted,
    TaskDispatched,
    TaskEvent,
    TaskStarted,
)
from soho import CellKnowledge


def scaled_schedule(
    now: Callable[[], float], wall_delay: Callable[[float], float]
) -> Callable[[float, Callable[[], None]], threading.Timer]:
    """Return a scheduler that runs callbacks at session-clock times, on timer threads."""

    def schedule(when: float, callback: Callable[[], None]) -> threading.Timer:
        timer = threading.Timer(wall_delay(when - now()), callback)
        timer.daemon = True
        timer.start()
        return timer

    return schedule


def station_port(knowledge: CellKnowledge, clock: Any) -> StationRobotPort:
    """Return the PyBullet robot's port for a session whose clock is `clock` (a ScaledClock)."""
    return StationRobotPort(
        robot_catalog(knowledge),
        now=clock.now,
        schedule=scaled_schedule(clock.now, clock.wall_delay),
    )


def follow_worker(port: StationRobotPort) -> Callable[[ExecutionEvent], None]:
    """Return an executive subscriber that keeps the station in step with the worker."""
    expected: dict[str, float] = {}

    def on_event(event: ExecutionEvent) -> None:
        if not isinstance(event, TaskEvent) or event.agent_kind is not AgentKind.HUMAN:
            return
        if isinstance(event, TaskDispatched):
            expected[event.task_id] = event.expected_s
        elif isinstance(event, TaskStarted):
            port.worker_started(event.function, expected.get(event.task_id, 0.0))
        elif isinstance(event, TaskCompleted):
            expected.pop(event.task_id, None)
            port.worker_completed(event.function)

    return on_event


def function_of(trace: Trace | None) -> Callable[[str, str], str | None] | None:
    """Return the executive's value → function IRI lookup from the compiler's trace."""
    if trace is None:
        return None

    def lookup(component: str, value: str) -> str | None:
        try:
            iris = trace.iris_of(TraceKind.VALUE, f"{component}.{value}")
        except KeyError:
            return None
        return iris[0] if iris else None

    return lookup
