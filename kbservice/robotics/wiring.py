"""Wire the simulated UR10e into a production session: the port, its clock, the worker's side."""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import Any

from compiler import Trace, TraceKind
from kbservice.robotics.layout import robot_catalog
from kbservice.robotics.station import RobotProcess, StationLog, StationRobotPort
from planner.domain import AgentKind
from planner.executive.clock import SimulatedClock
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


class LiveStation:
    """The PyBullet station of a live session: its process is started (and has loaded the
    station) before the session clock starts, so the first task does not pay for it."""

    def __init__(self, knowledge: CellKnowledge) -> None:
        self.catalog = robot_catalog(knowledge)
        self._process = RobotProcess(self.catalog.layout)
        self._process.wait_ready()  # one that never comes up fails its first task, reported

    def port(self, clock: Any) -> StationRobotPort:
        """Return the robot port on `clock` (a ScaledClock): reports paced on the wall clock,
        the robot process called from a thread of its own so the executive never waits."""
        return StationRobotPort(
            self.catalog,
            process=self._process,
            now=clock.now,
            schedule=scaled_schedule(clock.now, clock.wall_delay),
            background=True,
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


class StationShift:
    """The simulated station over a whole simulated shift: one robot process whose world (pieces,
    pallets, nuts) carries over from batch to batch, and a port per batch on that batch's clock."""

    def __init__(self, knowledge: CellKnowledge, *, process: RobotProcess | None = None) -> None:
        self.catalog = robot_catalog(knowledge)
        self._process = process or RobotProcess(self.catalog.layout)
        self.logs: list[StationLog] = []

    def port(self, clock: SimulatedClock) -> StationRobotPort:
        """Return the robot port of one batch run on `clock`."""
        port = StationRobotPort(
            self.catalog, now=clock.now, schedule=clock.call_at, process=self._process
        )
        self.logs.append(port.log)
        return port

    @property
    def min_separation_m(self) -> float:
        """Return the smallest robot–worker separation of the shift (metres; inf if never near)."""
        return min((log.min_separation_m for log in self.logs), default=float("inf"))

    @property
    def min_separation_moving_m(self) -> float:
        """Return the smallest separation while the robot moved (metres; inf if never near)."""
        return min((log.min_separation_moving_m for log in self.logs), default=float("inf"))

    @property
    def safety_stops(self) -> int:
        """Return the shift's speed-and-separation stops."""
        return sum(log.safety_stops for log in self.logs)

    def close(self) -> None:
        """End the robot process."""
        self._process.close()

    def __enter__(self) -> StationShift:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
