"""Plan a collision-free joint path with OMPL: a first path fast, then human-aware improvement.

The planner sees only callables (`PlanningCallbacks`): a validity test, optionally the separation
to the predicted worker and the tool point's position. Stages:

1. the straight line to the nearest valid goal, if it is free (often, between approach poses);
2. otherwise RRTConnect toward every valid goal at once (an OMPL `GoalStates`), then shortcutting;
3. optionally BIT* for `improve_time_s` with the human-aware objective (`HumanAwareObjective`),
   kept only if it beats the first path's human-aware cost.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from enum import StrEnum

import numpy as np
from numpy.typing import NDArray
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from robot.errors import PlanningError
from robot.motion.objective import (
    CachedSlowdown,
    HumanAwareObjective,
    Slowdown,
    path_cost,
    ssm_slowdown,
)
from robot.motion.space import JointSpace
from robot.ssm import SSMParameters

FloatArray = NDArray[np.float64]

#: Spacing (s, time metric) of the published tool-point path and of the cost evaluation.
_TCP_STEP_S = 0.05


class PlanStatus(StrEnum):
    """How a planning request ended."""

    SUCCESS = "success"
    INVALID_START = "invalid_start"  # the start configuration is in collision
    INVALID_GOAL = "invalid_goal"  # every goal configuration is in collision
    NO_PATH = "no_path"  # no path found within the budget
    CANCELLED = "cancelled"  # the caller asked to stop
    ERROR = "error"  # the planner failed (a crashed worker process, an exception)


@dataclass(frozen=True, slots=True)
class PlannerSettings:
    """Budgets and resolutions of one planning request (seconds unless stated)."""

    first_path_timeout_s: float = 1.0
    simplify_time_s: float = 0.02
    improve_time_s: float = 0.0
    resolution_s: float = 0.01  # largest time-metric step between validity checks on a motion
    nominal_speed_mps: float = 1.0  # assumed robot approach speed in the human-aware cost
    max_slowdown: float = 20.0  # cap of λ, so a path through the worker stays finite
    ssm: SSMParameters = field(default_factory=SSMParameters)


@dataclass(frozen=True, slots=True)
class MotionProblem:
    """Start (dof,) and candidate goals (k, dof) as tuples, so a request pickles cheaply."""

    start: tuple[float, ...]
    goals: tuple[tuple[float, ...], ...]

    @staticmethod
    def of(start: FloatArray, goals: FloatArray) -> MotionProblem:
        """Build a problem from arrays: start (dof,), goals (k, dof)."""
        goal_rows = np.atleast_2d(np.asarray(goals, dtype=np.float64))
        return MotionProblem(
            start=tuple(float(v) for v in np.asarray(start, dtype=np.float64)),
            goals=tuple(tuple(float(v) for v in row) for row in goal_rows),
        )


@dataclass(frozen=True, slots=True)
class PlanningCallbacks:
    """What the planner may ask about the world, as plain functions of a (dof,) configuration."""

    is_valid: Callable[[FloatArray], bool]
    separation: Callable[[FloatArray], float] | None = None  # metres to the predicted worker
    tcp_position: Callable[[FloatArray], FloatArray] | None = None  # (3,) metres


@dataclass(frozen=True, slots=True)
class MotionPlan:
    """The outcome of a planning request.

    `path` is (N, dof); `tcp_path` (M, 3) is the tool point along it for display; lengths and
    costs are in seconds of the time metric (cost = length × expected SSM slowdown).
    """

    status: PlanStatus
    path: FloatArray
    goal_index: int = -1
    planning_time_s: float = 0.0
    first_path_time_s: float = 0.0
    length_s: float = math.nan
    first_path_cost_s: float = math.nan
    cost_s: float = math.nan
    improved: bool = False
    tcp_path: FloatArray = field(default_factory=lambda: np.empty((0, 3)))
    message: str = ""

    @property
    def succeeded(self) -> bool:
        """Return whether a path was found."""
        return self.status is PlanStatus.SUCCESS


def plan_motion(
    space: JointSpace,
    problem: MotionProblem,
    callbacks: PlanningCallbacks,
    settings: PlannerSettings,
    *,
    cancel: Callable[[], bool] | None = None,
) -> MotionPlan:
    """Plan from `problem.start` to any of `problem.goals`; see the module docstring."""
    started = time.perf_counter()
    ou.setLogLevel(ou.LogLevel.LOG_WARN)  # OMPL's INFO lines would flood the cell's output
    start, goals = _checked(space, problem)
    if not callbacks.is_valid(start):
        return _failure(
            PlanStatus.INVALID_START, space, started, "the start configuration collides"
        )
    valid = [i for i, g in enumerate(goals) if callbacks.is_valid(g)]
    if not valid:
        return _failure(
            PlanStatus.INVALID_GOAL, space, started, "every goal configuration collides"
        )
    setup = _Setup(space, callbacks, settings)
    ordered = sorted(valid, key=lambda i: space.distance(start, goals[i]))
    path: FloatArray | None = None
    goal_index = ordered[0]
    if setup.motion_valid(start, goals[goal_index]):
        path = np.vstack([start, goals[goal_index]])
    else:
        found = setup.rrt_connect(start, goals[ordered], cancel=cancel)
        if found is None:
            status = PlanStatus.CANCELLED if cancel is not None and cancel() else PlanStatus.NO_PATH
            return _failure(
                status,
                space,
                started,
                f"RRTConnect found no path in {settings.first_path_timeout_s:.2f} s",
            )
        path, reached = found
        goal_index = ordered[reached]
    first_time = time.perf_counter() - started
    slowdown = _slowdown(callbacks, settings)
    first_cost = (
        path_cost(space, path, slowdown, step_s=_TCP_STEP_S)
        if slowdown
        else space.path_length(path)
    )
    cost = first_cost
    improved = False
    if slowdown is not None and settings.improve_time_s > 0.0 and not (cancel and cancel()):
        better = setup.improve(path[0], path[-1], slowdown, cancel=cancel)
        if better is not None:
            better_cost = path_cost(space, better, slowdown, step_s=_TCP_STEP_S)
            if better_cost < first_cost - 1e-9:
                path, cost, improved = better, better_cost, True
    tcp = _tcp_path(space, path, callbacks)
    return MotionPlan(
        status=PlanStatus.SUCCESS,
        path=path,
        goal_index=goal_index,
        planning_time_s=time.perf_counter() - started,
        first_path_time_s=first_time,
        length_s=space.path_length(path),
        first_path_cost_s=first_cost,
        cost_s=cost,
        improved=improved,
        tcp_path=tcp,
    )


class _Setup:
    """OMPL objects for one request (cheap to build; one per call keeps requests independent)."""

    def __init__(
        self, space: JointSpace, callbacks: PlanningCallbacks, settings: PlannerSettings
    ) -> None:
        self.space = space
        self.settings = settings
        self.dof = space.dof
        state_space = ob.RealVectorStateSpace(self.dof)
        bounds = ob.RealVectorBounds(self.dof)
        low = space.to_planning(np.array(space.lower))
        high = space.to_planning(np.array(space.upper))
        for i in range(self.dof):
            bounds.setLow(i, float(low[i]))
            bounds.setHigh(i, float(high[i]))
        state_space.setBounds(bounds)
        self.state_space = state_space
        self.si = ob.SpaceInformation(state_space)
        is_valid = callbacks.is_valid
        from_planning = space.from_planning
        dof = self.dof

        def check(state: ob.State) -> bool:
            return bool(is_valid(from_planning(np.array([state[i] for i in range(dof)]))))

        self._check = check  # keep a reference: OMPL holds only a borrowed one
        self.si.setStateValidityChecker(check)
        extent = self.si.getMaximumExtent()
        self.si.setStateValidityCheckingResolution(min(1.0, settings.resolution_s / extent))
        self.si.setup()

    def state(self, q: FloatArray) -> ob.State:
        state = self.si.allocState()
        x = self.space.to_planning(q)
        for i in range(self.dof):
            state[i] = float(x[i])
        return state

    def joints(self, state: ob.State) -> FloatArray:
        return self.space.from_planning(np.array([state[i] for i in range(self.dof)]))

    def motion_valid(self, a: FloatArray, b: FloatArray) -> bool:
        return bool(self.si.checkMotion(self.state(a), self.state(b)))

    def rrt_connect(
        self, start: FloatArray, goals: FloatArray, *, cancel: Callable[[], bool] | None
    ) -> tuple[FloatArray, int] | None:
        setup = og.SimpleSetup(self.si)
        goal = ob.GoalStates(self.si)
        for g in goals:
            goal.addState(self.state(g))
        setup.setStartState(self.state(start))
        setup.setGoal(goal)
        setup.setPlanner(og.RRTConnect(self.si))
        status = setup.solve(self._termination(self.settings.first_path_timeout_s, cancel))
        if not status or not setup.haveExactSolutionPath():
            return None
        if self.settings.simplify_time_s > 0.0:
            setup.simplifySolution(self.settings.simplify_time_s)
        solution = setup.getSolutionPath()
        path = np.vstack([self.joints(s) for s in solution.getStates()])
        path[0] = start
        reached = int(np.argmin([self.space.distance(path[-1], g) for g in goals]))
        path[-1] = goals[reached]
        return path, reached

    def improve(
        self,
        start: FloatArray,
        goal: FloatArray,
        slowdown: Slowdown,
        *,
        cancel: Callable[[], bool] | None,
    ) -> FloatArray | None:
        setup = og.SimpleSetup(self.si)
        objective = HumanAwareObjective(self.si, self.space, slowdown)
        setup.setOptimizationObjective(objective)
        setup.setStartAndGoalStates(self.state(start), self.state(goal))
        planner = og.BITstar(self.si)
        setup.setPlanner(planner)
        status = setup.solve(self._termination(self.settings.improve_time_s, cancel))
        if not status or not setup.haveExactSolutionPath():
            return None
        path = np.vstack([self.joints(s) for s in setup.getSolutionPath().getStates()])
        path[0], path[-1] = start, goal
        return path

    def _termination(
        self, budget_s: float, cancel: Callable[[], bool] | None
    ) -> ob.PlannerTerminationCondition:
        timed = ob.timedPlannerTerminationCondition(budget_s)
        if cancel is None:
            return timed
        return ob.plannerOrTerminationCondition(timed, ob.PlannerTerminationCondition(cancel))


def _slowdown(callbacks: PlanningCallbacks, settings: PlannerSettings) -> Slowdown | None:
    if callbacks.separation is None:
        return None
    return CachedSlowdown(
        ssm_slowdown(
            callbacks.separation,
            settings.ssm,
            nominal_speed_mps=settings.nominal_speed_mps,
            max_slowdown=settings.max_slowdown,
        )
    )


def _tcp_path(space: JointSpace, path: FloatArray, callbacks: PlanningCallbacks) -> FloatArray:
    if callbacks.tcp_position is None:
        return np.empty((0, 3))
    dense = space.interpolate(path, max_step_s=_TCP_STEP_S)
    return np.vstack([callbacks.tcp_position(q) for q in dense])


def _checked(space: JointSpace, problem: MotionProblem) -> tuple[FloatArray, FloatArray]:
    start = np.asarray(problem.start, dtype=np.float64)
    if not problem.goals:
        raise PlanningError("a motion problem needs at least one goal configuration")
    goals = np.asarray(problem.goals, dtype=np.float64)
    if start.shape != (space.dof,) or goals.ndim != 2 or goals.shape[1] != space.dof:
        raise PlanningError(
            f"start must be ({space.dof},) and goals (k, {space.dof}); "
            f"got {start.shape} and {goals.shape}"
        )
    if not space.contains(start):
        raise PlanningError(f"start {np.round(start, 4).tolist()} is outside the joint limits")
    for g in goals:
        if not space.contains(g):
            raise PlanningError(f"goal {np.round(g, 4).tolist()} is outside the joint limits")
    return start, goals


def _failure(status: PlanStatus, space: JointSpace, started: float, message: str) -> MotionPlan:
    return MotionPlan(
        status=status,
        path=np.empty((0, space.dof)),
        planning_time_s=time.perf_counter() - started,
        message=message,
    )
