"""How the executor moves: plan, time and execute each move, on the simulated clock.

`MotionRunner` owns the control loop and the clock. A planned move goes to the planning backend
(with the padded world's spec, the scene state and the predicted worker), is timed by toppra and
re-checked where it was planned, then executed under SSM; a straight move is solved along its
line, timed, capped in tool speed and executed with the contacts it may make.
"""

from __future__ import annotations

import dataclasses
import math
import threading
import time
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from robot.execution.control import ControlLoop, ExecutionReport, ExecutionStatus
from robot.motion.backend import PlannerBackend
from robot.motion.planner import MotionPlan, MotionProblem, PlanStatus
from robot.motion.space import JointSpace
from robot.scene.avatar import AvatarPath, AvatarPose
from robot.scene.collision import Contact
from robot.scene.planning_scene import ScenePlanningFactory
from robot.scene.robot_model import RobotModel
from robot.scene.world import CellWorld, WorldSpec
from robot.skills.ik import tool_pose_at
from robot.skills.reach import ReachOption
from robot.skills.results import ResultCode, SkillResult
from robot.skills.settings import ExecutorSettings
from robot.skills.straight import straight_path
from robot.timing.parametrize import time_parametrize
from robot.timing.trajectory import TimedTrajectory, stretched

FloatArray = NDArray[np.float64]
Pairs = list[tuple[int, int, int, int]]


@dataclass(slots=True)
class Telemetry:
    """What one task's steps produced so far (results, paths, safety figures)."""

    skills: list[SkillResult] = field(default_factory=list)
    tcp: list[FloatArray] = field(default_factory=list)
    planned: list[FloatArray] = field(default_factory=list)
    min_separation: float = math.inf
    min_separation_moving: float = math.inf
    safety_stops: int = 0
    overruns: int = 0
    collisions: tuple[Contact, ...] = ()


class StepFailed(Exception):  # noqa: N818 (control flow inside the skills, carrying a result)
    """A step ended with a result code other than SUCCESS."""

    def __init__(self, code: ResultCode, message: str) -> None:
        super().__init__(message)
        self.code = code
        self.message = message


class MotionRunner:
    """Plans, times and executes the moves of one robot in its worlds."""

    def __init__(
        self,
        *,
        model: RobotModel,
        world: CellWorld,
        planning_world: CellWorld,
        planner: PlannerBackend,
        settings: ExecutorSettings,
    ) -> None:
        self.model = model
        self.world = world
        self.planning_world = planning_world
        self.planner = planner
        self.settings = settings
        self.space = JointSpace(tuple(model.lower), tuple(model.upper), tuple(model.max_velocity))
        layout, padding = world.layout, settings.planning_padding_m
        self._planner_spec = WorldSpec(layout, model, padding, with_avatar=True)
        self._fallback_spec = WorldSpec(layout, model, 0.0, with_avatar=True)
        self.control = ControlLoop(world, params=settings.ssm, settings=settings.control)
        self.clock_s = 0.0
        self.stop_event = threading.Event()
        self.worker_path: AvatarPath | None = None

    def plan_to(self, options: list[ReachOption]) -> tuple[ReachOption, MotionPlan, bool]:
        """Plan to any option's approach configuration; also say whether padding was kept."""
        goals = np.vstack([o.approach for o in options])
        problem = MotionProblem.of(self.world.configuration, goals)
        prediction = self._predicted_worker()
        plan = self._request(self._planner_spec, problem, prediction)
        padded = True
        if plan.status is PlanStatus.INVALID_START:
            # Stopped close to something: leave with the true geometry, no padding.
            plan = self._request(self._fallback_spec, problem, prediction)
            padded = False
        if plan.status is PlanStatus.CANCELLED or self.stop_event.is_set():
            raise StepFailed(ResultCode.STOPPED, "stopped while planning")
        if not plan.succeeded:
            detail = plan.message or plan.status.value
            raise StepFailed(ResultCode.NO_PATH, f"planner: {detail}")
        return options[plan.goal_index], plan, padded

    def _request(
        self, spec: WorldSpec, problem: MotionProblem, prediction: AvatarPose | None
    ) -> MotionPlan:
        factory = ScenePlanningFactory(spec=spec, state=self.world.state, worker=prediction)
        settings = self.settings.planner
        if self.worker_path is not None:
            improve = max(settings.improve_time_s, self.settings.improve_with_worker_s)
            settings = dataclasses.replace(settings, improve_time_s=improve)
        return self.planner.plan(self.space, factory, problem, settings)

    def straight(
        self,
        name: str,
        displacement: FloatArray,
        flange_to_tool: FloatArray,
        allow: Pairs,
        telemetry: Telemetry,
    ) -> None:
        wall = time.perf_counter()
        path = straight_path(
            self.model,
            self.world,
            self.world.configuration,
            displacement,
            flange_to_tool,
            allow=allow,
        )
        if path is None:
            raise StepFailed(
                ResultCode.NO_IK, "the straight move has no continuous collision-free IK branch"
            )
        self.execute_straight(
            name, path, flange_to_tool, allow, telemetry, planning_time=time.perf_counter() - wall
        )

    def execute_straight(
        self,
        name: str,
        path: FloatArray,
        flange_to_tool: FloatArray,
        allow: Pairs,
        telemetry: Telemetry,
        *,
        planning_time: float = 0.0,
    ) -> None:
        trajectory = self._timed(path, allow)
        # Cap the tool-point speed: time-optimal joint motion would rush the last centimetres.
        points = np.array(
            [tool_pose_at(self.model, q, flange_to_tool)[:3, 3] for q in trajectory.positions[::5]]
        )
        if len(points) > 1:
            peak = float(np.max(np.linalg.norm(np.diff(points, axis=0), axis=1))) / (
                5 * trajectory.dt
            )
            if peak > self.settings.straight_speed_mps:
                trajectory = stretched(trajectory, peak / self.settings.straight_speed_mps)
        self._execute(name, trajectory, allow, telemetry, planning_time=planning_time)

    def follow(
        self,
        name: str,
        path: FloatArray,
        allow: Pairs,
        telemetry: Telemetry,
        *,
        planning_time: float,
        padded: bool,
    ) -> None:
        # A planned path is re-checked where it was planned: in the padded world, so a spline
        # that cuts into the clearance is refitted before it can graze anything.
        world = self.planning_world if padded else self.world
        trajectory = self._timed(path, allow, world=world)
        self._execute(name, trajectory, allow, telemetry, planning_time=planning_time)

    def _timed(
        self, path: FloatArray, allow: Pairs, *, world: CellWorld | None = None
    ) -> TimedTrajectory:
        """Time `path`, re-checking the fitted trajectory in `world` (default: true geometry)."""
        world = world or self.world
        saved = world.configuration

        def free(q: FloatArray) -> bool:
            return world.collision_free(q)

        try:
            with world.allowing(allow):
                result = time_parametrize(
                    path,
                    max_velocity=self.model.max_velocity,
                    max_acceleration=self.model.max_acceleration,
                    is_valid=free,
                    settings=self.settings.timing,
                )
        finally:
            world.set_configuration(saved)
        return result.trajectory

    def _execute(
        self,
        name: str,
        trajectory: TimedTrajectory,
        allow: Pairs,
        telemetry: Telemetry,
        *,
        planning_time: float = 0.0,
    ) -> ExecutionReport:
        with self.world.allowing(allow):
            report = self.control.run(
                trajectory,
                start_time_s=self.clock_s,
                avatar_path=self.worker_path,
                stop_requested=self.stop_event.is_set,
            )
        self.clock_s = report.end_time_s
        self.planning_world.set_configuration(report.final_configuration)
        telemetry.tcp.append(report.tcp_path)
        telemetry.min_separation = min(telemetry.min_separation, report.min_separation_m)
        telemetry.min_separation_moving = min(
            telemetry.min_separation_moving, report.min_separation_moving_m
        )
        telemetry.safety_stops += report.safety_stops
        telemetry.overruns += report.overruns
        code = {
            ExecutionStatus.COMPLETED: ResultCode.SUCCESS,
            ExecutionStatus.STOPPED: ResultCode.STOPPED,
            ExecutionStatus.COLLISION: ResultCode.COLLISION,
            ExecutionStatus.TIMEOUT: ResultCode.TIMEOUT,
        }[report.status]
        message = ""
        if report.status is ExecutionStatus.COLLISION:
            telemetry.collisions += report.contacts
            message = "; ".join(c.describe() for c in report.contacts)
        elif report.status is ExecutionStatus.TIMEOUT:
            message = (
                f"held up by the worker for more than {self.settings.control.max_wait_s:.0f} s"
            )
        elif report.status is ExecutionStatus.STOPPED:
            message = "stop requested"
        telemetry.skills.append(
            SkillResult(
                name,
                code,
                report.duration_s,
                planning_time_s=planning_time,
                message=message,
                min_separation_m=report.min_separation_m,
                safety_stops=report.safety_stops,
                override_changes=report.override_changes,
            )
        )
        if code is not ResultCode.SUCCESS:
            raise StepFailed(code, message)
        return report

    def dwell(self, name: str, duration_s: float, telemetry: Telemetry) -> None:
        trajectory = TimedTrajectory.hold(
            self.world.configuration, duration_s, dt=self.settings.timing.dt
        )
        self._execute(name, trajectory, [], telemetry)

    def _predicted_worker(self) -> AvatarPose | None:
        if self.world.avatar is None:
            return None
        if self.worker_path is not None:
            return self.worker_path.pose_at(self.clock_s + self.settings.prediction_horizon_s)
        return self.world.avatar.pose
