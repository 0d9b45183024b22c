"""What skills and tasks report: result codes, per-step results, progress events."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import StrEnum

import numpy as np
from numpy.typing import NDArray

from robot.scene.collision import Contact
from robot.scene.layout import RobotTask

FloatArray = NDArray[np.float64]


class ResultCode(StrEnum):
    """How a skill or a task ended."""

    SUCCESS = "success"
    NO_IK = "no_ik"  # no collision-free joint solution for a target pose
    NO_PATH = "no_path"  # the motion planner found no path (or its worker failed)
    COLLISION = "collision"  # a contact with an obstacle during execution
    GRASP_FAILURE = "grasp_failure"  # the gripper closed on nothing, or off the piece
    TIMEOUT = "timeout"  # held up by the worker (SSM stops) longer than allowed
    STOPPED = "stopped"  # a stop was requested
    PRECONDITION_FAILED = "precondition_failed"  # the state does not allow the task


@dataclass(frozen=True, slots=True)
class SkillResult:
    """One step of a task: its code, simulated duration and planning effort."""

    name: str
    code: ResultCode
    duration_s: float  # simulated
    planning_time_s: float = 0.0  # wall clock, motion planning and IK
    message: str = ""
    min_separation_m: float = math.inf
    safety_stops: int = 0
    location: str = ""  # the place the step works at (layout name)
    moving: bool = False  # a planned transit between places (else work at `location`)
    override_changes: tuple[tuple[float, float], ...] = ()  # (s from the step's start, override)


@dataclass(frozen=True, slots=True)
class RobotTaskResult:
    """A robot function executed end to end (durations are simulated seconds)."""

    task: RobotTask
    code: ResultCode
    duration_s: float
    planning_time_s: float
    skills: tuple[SkillResult, ...]
    trajectory: FloatArray = field(default_factory=lambda: np.empty((0, 3)))  # executed TCP (M, 3)
    planned_paths: tuple[FloatArray, ...] = ()  # each planned move's TCP path (K, 3)
    min_separation_m: float = math.inf
    min_separation_moving_m: float = math.inf  # while the robot moved
    safety_stops: int = 0
    overruns: int = 0
    collisions: tuple[Contact, ...] = ()
    message: str = ""

    @property
    def succeeded(self) -> bool:
        """Return whether the task completed."""
        return self.code is ResultCode.SUCCESS


class ProgressKind(StrEnum):
    """Events a task execution emits."""

    TASK_STARTED = "task_started"
    STEP_STARTED = "step_started"
    PATH_PLANNED = "path_planned"  # carries the planned TCP path for display
    STEP_FINISHED = "step_finished"
    TASK_FINISHED = "task_finished"


@dataclass(frozen=True, slots=True)
class Progress:
    """One progress event of a running task."""

    kind: ProgressKind
    task: RobotTask
    step: str = ""
    index: int = 0  # step number, 1-based (0 for task events)
    count: int = 0  # number of steps
    time_s: float = 0.0  # simulated clock
    tcp_path: FloatArray | None = None
    result: SkillResult | None = None
