"""The executive's ports: how it talks to the worker, the robot and time.

The executive never imports the interface, the robot or the service: they satisfy these
`typing.Protocol`s. A port receives a request together with a feedback sink and reports on that
sink, from any thread; the executive stamps every report with its clock when it arrives.

Times in requests are seconds on the executive's clock, measured from the start of the shift.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from enum import StrEnum
from typing import Protocol, runtime_checkable


@dataclass(frozen=True, slots=True, kw_only=True)
class TaskRequest:
    """What an agent is asked to do: one agent token of the plan.

    `task_id` is stable across replans (a task still running when the plan changes keeps it).
    `value` is the planned value (the original one when the plan used a derived remainder value),
    `function` its instruction key (the function IRI from the domain's `instruction:` notes), or
    None when the domain has none. `expected_s` is the nominal duration, `bounds_s` the duration
    bounds the plan allows (upper None = unbounded), `latest_end_s` when the plan expects it done
    at the latest (None = no limit).
    """

    task_id: str
    token: str
    component: str
    agent: str
    value: str
    function: str | None
    plan_version: int
    requested_s: float
    expected_s: float
    bounds_s: tuple[float, float | None]
    latest_end_s: float | None


@dataclass(frozen=True, slots=True, kw_only=True)
class HumanTaskRequest(TaskRequest):
    """A task for a worker: the interface shows the instructions of `function`."""


@dataclass(frozen=True, slots=True, kw_only=True)
class RobotTaskRequest(TaskRequest):
    """A task for a robot: its skill is named by `value` (and `function`, when traced).

    `until_released`: the task has no end of its own (a controllable value without an upper
    bound, such as holding a piece while the worker inspects it): the robot does its skill up to
    the hold and keeps holding until `RobotPort.release`; it then lets go and reports its outcome.
    """

    until_released: bool = False


class RobotResult(StrEnum):
    """How a robot task ended."""

    SUCCEEDED = "succeeded"
    FAILED = "failed"  # the skill could not achieve its goal (grasp lost, part missing, …)
    PLANNING_FAILED = "planning_failed"  # no collision-free motion was found
    PROTECTIVE_STOP = "protective_stop"  # stopped by speed-and-separation monitoring or a halt
    CANCELLED = "cancelled"  # the executive withdrew the task


class RobotActivity(StrEnum):
    """What the robot is doing within a task (for the worker's awareness)."""

    MOVING = "moving"  # travelling between positions
    WORKING = "working"  # at a position: grasping, fastening, holding, pressing
    STOPPED = "stopped"  # held at zero speed by speed-and-separation monitoring


@dataclass(frozen=True, slots=True)
class PlannedTrajectory:
    """A robot motion for display: `times_s` (N,) seconds from its start, `positions` (N, dof)
    joint positions in radians (metres for prismatic joints), in the order of `joints`."""

    joints: tuple[str, ...]
    times_s: tuple[float, ...]
    positions: tuple[tuple[float, ...], ...]


class HumanFeedback(Protocol):
    """What a worker's device reports about a requested task (callable from any thread)."""

    def started(self, task_id: str) -> None:
        """Report that the worker began the task."""

    def completed(self, task_id: str, *, accuracy: float | None = None) -> None:
        """Report that the worker finished the task (accuracy 0..1 when measured)."""

    def failed(self, task_id: str, *, reason: str) -> None:
        """Report that the task went wrong (a mistake): it has to be done again."""

    def cannot_do(self, task_id: str, *, reason: str) -> None:
        """Report that the worker cannot do this task: someone else must, if anyone can."""


class RobotFeedback(Protocol):
    """What a robot reports about a requested task (callable from any thread)."""

    def progress(self, task_id: str, fraction: float) -> None:
        """Report progress in [0, 1]."""

    def trajectory(self, task_id: str, trajectory: PlannedTrajectory) -> None:
        """Report the motion the robot is about to execute (for display)."""

    def status(
        self,
        task_id: str,
        activity: RobotActivity,
        *,
        location: str | None = None,
        speed_override: float = 1.0,
        step: str = "",
    ) -> None:
        """Report what the robot is doing now: its activity, where (a location IRI), the speed
        override in [0, 1] that speed-and-separation monitoring applies, the skill step."""

    def outcome(
        self,
        task_id: str,
        result: RobotResult,
        *,
        code: str = "",
        measured_s: float | None = None,
        message: str = "",
    ) -> None:
        """Report how the task ended, the result code and the measured duration (seconds)."""


@runtime_checkable
class HumanPort(Protocol):
    """The worker side: the interface (every device of the worker) or a simulated worker."""

    def request(self, task: HumanTaskRequest, feedback: HumanFeedback) -> None:
        """Ask the worker to do `task`; report on `feedback`. Must return promptly."""

    def cancel(self, task_id: str, *, reason: str) -> None:
        """Withdraw a requested task (after a replan or a stop); later reports are ignored."""


@runtime_checkable
class RobotPort(Protocol):
    """The robot side: skills on the PyBullet robot, a real controller, or a simulated stand-in."""

    def request(self, task: RobotTaskRequest, feedback: RobotFeedback) -> None:
        """Start `task`; report on `feedback`. Must return promptly."""

    def cancel(self, task_id: str, *, reason: str) -> None:
        """Withdraw a task that has not finished (after a replan)."""

    def release(self, task_id: str) -> None:
        """End the hold of an `until_released` task (it then finishes and reports its outcome).

        Must return promptly; a release of a task that is not holding (not yet there, finished,
        unknown) is ignored, and one that arrives before the hold ends it as soon as it begins.
        """

    def halt(self) -> None:
        """Stop all motion now (a protective stop). Callable from any thread; must not block."""


@runtime_checkable
class Clock(Protocol):
    """Time for the executive: seconds, monotone; a wall clock or a simulated one."""

    def now(self) -> float:
        """Return the current time in seconds."""

    def wait(self, until: float, wakeup: threading.Event) -> None:
        """Return once `now() >= until` or `wakeup` is set (`until` may be +inf)."""
