"""Run a robot function end to end in simulation: decompose, check, plan, time, execute.

`RobotExecutor` owns two worlds: the true-geometry one the robot "really" moves in (contacts,
separation, the avatar) and a padded one for choosing collision-free goal configurations; the
motion planner builds its own padded world in a worker process from the same data. Time is
simulated: `clock_s` advances with execution at the control rate, while planning takes wall-clock
time only (reported separately).
"""

from __future__ import annotations

import dataclasses
import math
import threading
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

import numpy as np
import pybullet as pb
from numpy.typing import NDArray

from robot.execution.control import ControlLoop, ControlSettings, ExecutionReport, ExecutionStatus
from robot.motion.backend import InProcessPlanner, PlannerBackend
from robot.motion.planner import MotionPlan, MotionProblem, PlannerSettings, PlanStatus
from robot.motion.space import JointSpace
from robot.motion.worker import PlanningWorker
from robot.scene.avatar import AvatarPath, AvatarPose
from robot.scene.collision import Contact
from robot.scene.layout import RobotTask, StationLayout
from robot.scene.planning_scene import ScenePlanningFactory
from robot.scene.robot_model import RobotModel
from robot.scene.simulation import Simulation, SimulationMode
from robot.scene.world import CellWorld, HeldPiece, SceneState, WorldSpec
from robot.skills.ik import IKSettings, tool_pose_at
from robot.skills.reach import ReachOption, find_reach_options
from robot.skills.results import (
    Progress,
    ProgressKind,
    ResultCode,
    RobotTaskResult,
    SkillResult,
)
from robot.skills.steps import (
    Fasten,
    Grasp,
    Hold,
    PreconditionFailed,
    Purpose,
    Push,
    Reach,
    Release,
    Retreat,
    Step,
    Stroke,
    SymbolicState,
    Tool,
    check_preconditions,
    decompose,
    describe,
)
from robot.skills.straight import straight_path
from robot.skills.targets import (
    approach_vector,
    bracket_stroke,
    bracket_targets,
    grasp_targets,
    held_piece_for,
    nut_targets,
    place_targets,
    seat_targets,
)
from robot.ssm import SSMParameters
from robot.timing.parametrize import TimingSettings, time_parametrize
from robot.timing.trajectory import TimedTrajectory, stretched

FloatArray = NDArray[np.float64]
ProgressCallback = Callable[[Progress], None]
Pairs = list[tuple[int, int, int, int]]

#: Tolerances of the grasp check: the piece must sit between the fingers, this close to centre.
_GRASP_LATERAL_TOLERANCE = 0.01
_GRASP_VERTICAL_TOLERANCE = 0.015


@dataclass(frozen=True, slots=True)
class ExecutorSettings:
    """Everything tunable about task execution."""

    planner: PlannerSettings = field(default_factory=PlannerSettings)
    timing: TimingSettings = field(default_factory=TimingSettings)
    control: ControlSettings = field(default_factory=ControlSettings)
    ik: IKSettings = field(default_factory=IKSettings)
    ssm: SSMParameters = field(default_factory=SSMParameters)
    planning_padding_m: float = 0.01  # clearance the planner keeps from obstacles
    goal_candidates: int = 4  # approach configurations handed to the planner per reach
    tool_approach_m: float = 0.10  # straight approach above a nut or a bracket
    straight_speed_mps: float = 0.25  # tool-point speed cap on straight moves
    prediction_horizon_s: float = 1.0  # the planner's worker prediction looks this far ahead
    hold_s: float = 5.0  # how long a stabilize task holds when the task does not say
    seat_press_m: float = 0.01  # press stroke seating a piece (pallet types without a bracket)
    unseat_lift_m: float = 0.02  # lift that frees a piece from its seat (no bracket)
    use_worker_process: bool = True  # plan in a crash-isolated process
    #: BIT* human-aware improvement per planned move while a worker is at work (a worker path
    #: was given); `planner.improve_time_s` applies otherwise. Wall-clock seconds.
    improve_with_worker_s: float = 0.3


@dataclass(slots=True)
class _Telemetry:
    skills: list[SkillResult] = field(default_factory=list)
    tcp: list[FloatArray] = field(default_factory=list)
    planned: list[FloatArray] = field(default_factory=list)
    min_separation: float = math.inf
    safety_stops: int = 0
    overruns: int = 0
    collisions: tuple[Contact, ...] = ()


class _StepFailed(Exception):  # noqa: N818 (internal control flow carrying a result)
    def __init__(self, code: ResultCode, message: str) -> None:
        super().__init__(message)
        self.code = code
        self.message = message


class RobotExecutor:
    """Executes `RobotTask`s in a simulated station; one task at a time."""

    def __init__(
        self,
        layout: StationLayout,
        *,
        model: RobotModel | None = None,
        settings: ExecutorSettings | None = None,
        planner: PlannerBackend | None = None,
        mode: SimulationMode = SimulationMode.DIRECT,
        pieces: Iterable[tuple[str, str]] = (),
        tight: Iterable[str] = (),
        tools: frozenset[Tool] = frozenset({Tool.GRIPPER, Tool.SCREWDRIVER}),
        worker: AvatarPose | None = None,
        held: str | None = None,
    ) -> None:
        self.layout = layout
        self.model = model or RobotModel(track=layout.track, mount=layout.mount)
        self.settings = settings or ExecutorSettings()
        self.space = JointSpace(
            tuple(self.model.lower), tuple(self.model.upper), tuple(self.model.max_velocity)
        )
        self._sim = Simulation(mode=mode)
        self._planning_sim = Simulation()
        self.world = CellWorld(self._sim, WorldSpec(layout, self.model))
        padding = self.settings.planning_padding_m
        self.planning_world = CellWorld(
            self._planning_sim, WorldSpec(layout, self.model, padding, with_avatar=False)
        )
        self._planner_spec = WorldSpec(layout, self.model, padding, with_avatar=True)
        self._fallback_spec = WorldSpec(layout, self.model, 0.0, with_avatar=True)
        self._owns_planner = planner is None
        self.planner: PlannerBackend = planner or (
            PlanningWorker() if self.settings.use_worker_process else InProcessPlanner()
        )
        self.control = ControlLoop(
            self.world, params=self.settings.ssm, settings=self.settings.control
        )
        self.clock_s = 0.0
        self._tight = {layout.place(t).name for t in tight}
        self._tools = tools
        self._stop = threading.Event()
        self._worker_path: AvatarPath | None = None
        if worker is not None:
            self.world.set_avatar(worker)
        scene = SceneState()
        for location, workpiece in pieces:
            scene = scene.with_piece(layout.place(location).name, layout.workpiece(workpiece).name)
        if held is not None:
            grasp, opening = self._nominal_grasp(held)
            scene = scene.holding(grasp, opening=opening)
        self._apply(scene)
        self._last_reach: tuple[Purpose, FloatArray, Pairs] | None = None

    # -- public API ------------------------------------------------------------------------

    @property
    def scene(self) -> SceneState:
        """Return the current scene state (pieces, held piece, gripper)."""
        return self.world.state

    @property
    def symbolic_state(self) -> SymbolicState:
        """Return what the preconditions see."""
        return SymbolicState(
            pieces=dict(self.world.state.pieces),
            held=self.world.state.held.workpiece if self.world.state.held else None,
            tight=frozenset(self._tight),
            tools=self._tools,
        )

    @property
    def configuration(self) -> FloatArray:
        """Return the robot's (7,) joint vector."""
        return self.world.configuration

    def set_piece(self, location: str, workpiece: str | None) -> None:
        """Tell the executor a piece was put at (or taken from) `location` by someone else."""
        name = self.layout.place(location).name
        piece = self.layout.workpiece(workpiece).name if workpiece is not None else None
        self._apply(self.world.state.with_piece(name, piece))

    def set_worker(self, pose: AvatarPose) -> None:
        """Place the worker avatar (between tasks)."""
        self.world.set_avatar(pose)

    def request_stop(self) -> None:
        """Stop the running task: the motion halts at the next control tick (thread-safe)."""
        self._stop.set()
        self.planner.cancel()

    def close(self) -> None:
        """Release the simulations and the planning process."""
        if self._owns_planner:
            self.planner.close()
        self._sim.close()
        self._planning_sim.close()

    def __enter__(self) -> RobotExecutor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def execute(
        self,
        task: RobotTask,
        *,
        worker_path: AvatarPath | None = None,
        progress: ProgressCallback | None = None,
    ) -> RobotTaskResult:
        """Run `task` to completion or failure; see the module docstring."""
        self._stop.clear()
        self._worker_path = worker_path
        started_clock = self.clock_s
        telemetry = _Telemetry()
        emit = progress or (lambda _event: None)
        emit(Progress(ProgressKind.TASK_STARTED, task, time_s=self.clock_s))
        try:
            steps = decompose(task, self.layout, self.symbolic_state)
            check_preconditions(steps, self.layout, self.symbolic_state)
        except PreconditionFailed as failure:
            return self._finish(
                task,
                code=ResultCode.PRECONDITION_FAILED,
                message=str(failure),
                started_clock=started_clock,
                telemetry=telemetry,
                emit=emit,
            )
        code, message = ResultCode.SUCCESS, ""
        for index, step in enumerate(steps, start=1):
            name = describe(step)
            if self._stop.is_set():
                code, message = ResultCode.STOPPED, f"stopped before '{name}'"
                break
            emit(
                Progress(
                    ProgressKind.STEP_STARTED,
                    task,
                    step=name,
                    index=index,
                    count=len(steps),
                    time_s=self.clock_s,
                )
            )
            before = len(telemetry.skills)

            def planned(path: FloatArray, step_name: str = name, number: int = index) -> None:
                emit(
                    Progress(
                        ProgressKind.PATH_PLANNED,
                        task,
                        step=step_name,
                        index=number,
                        count=len(steps),
                        time_s=self.clock_s,
                        tcp_path=path,
                    )
                )

            try:
                self._run(step, telemetry, planned)
            except _StepFailed as failure:
                code, message = failure.code, f"{name}: {failure.message}"
                if (
                    len(telemetry.skills) == before
                    or telemetry.skills[-1].code is ResultCode.SUCCESS
                ):
                    telemetry.skills.append(
                        SkillResult(name, failure.code, 0.0, message=failure.message)
                    )
            for result in telemetry.skills[before:]:
                emit(
                    Progress(
                        ProgressKind.STEP_FINISHED,
                        task,
                        step=result.name,
                        index=index,
                        count=len(steps),
                        time_s=self.clock_s,
                        result=result,
                    )
                )
            if code is not ResultCode.SUCCESS:
                break
        return self._finish(
            task,
            code=code,
            message=message,
            started_clock=started_clock,
            telemetry=telemetry,
            emit=emit,
        )

    # -- steps -------------------------------------------------------------------------------

    def _run(
        self, step: Step, telemetry: _Telemetry, planned: Callable[[FloatArray], None]
    ) -> None:
        match step:
            case Reach():
                self._reach(step, telemetry, planned)
            case Retreat():
                self._retreat(step, telemetry)
            case Push():
                self._push(step, telemetry)
            case Grasp():
                self._grasp(step, telemetry)
            case Hold():
                seconds = step.seconds if step.seconds is not None else self.settings.hold_s
                self._dwell(describe(step), seconds, telemetry)
            case Release():
                self._release(step, telemetry)
            case Fasten():
                duration = self.model.screwdriver.screw_time_s
                self._dwell(describe(step), duration, telemetry)
                if step.tighten:
                    self._tight.add(step.location)
                else:
                    self._tight.discard(step.location)

    def _reach(
        self, step: Reach, telemetry: _Telemetry, planned: Callable[[FloatArray], None]
    ) -> None:
        layout = self.layout
        place = layout.place(step.location)
        piece = layout.workpiece(step.workpiece)
        allow: Pairs = []
        if step.purpose is Purpose.GRASP:
            if self.world.state.piece_at(place.name) != piece.name:
                # The picking box supplies raw pieces of any type (preconditions allowed only
                # that case).
                self._apply(self.world.state.with_piece(place.name, piece.name))
            targets = grasp_targets(layout, place.name, piece, self.model.gripper)
            body = self.world.piece_body(place.name)
            if body is not None:
                allow = self.world.gripper_pairs(body)
            approach = approach_vector(place)
        elif step.purpose is Purpose.PLACE:
            held = self.world.state.held
            assert held is not None  # checked by the preconditions
            targets = place_targets(layout, place.name, piece, held)
            if self.world.held_body is not None:
                allow = [(self.world.held_body, -1, self.world.support_body(place.name), -1)]
            approach = approach_vector(place)
        elif step.purpose is Purpose.NUT:
            targets = nut_targets(layout, place.name, piece)
            tool_link = self.world.link_index["tool0"]
            allow = [(self.world.robot, tool_link, self.world.support_body(place.name), -1)]
            approach = np.array([0.0, 0.0, self.settings.tool_approach_m])
        elif step.purpose is Purpose.SEAT:
            gap = self.settings.seat_press_m
            targets = seat_targets(layout, place.name, piece, self.model.gripper, gap=gap)
            body = self.world.piece_body(place.name)
            if body is not None:
                allow = self.world.gripper_pairs(body)
            approach = np.array([0.0, 0.0, self.settings.tool_approach_m])
        else:
            found = bracket_targets(layout, place.name, piece)
            assert found is not None  # decomposition only adds a push if a bracket exists
            targets = found
            approach = np.array([0.0, 0.0, self.settings.tool_approach_m])
        flange_to_tool = (
            self.model.screwdriver_tcp()
            if step.tool is Tool.SCREWDRIVER
            else self.model.gripper_tcp()
        )
        wall = time.perf_counter()
        search = find_reach_options(
            self.model,
            self.planning_world,
            self.world,
            targets,
            approach=approach,
            flange_to_tool=flange_to_tool,
            current=self.world.configuration,
            allow=allow,
            ik=self.settings.ik,
            limit=self.settings.goal_candidates,
        )
        ik_time = time.perf_counter() - wall
        name = f"move to {place.name} {step.purpose.value} approach pose"
        if not search.options:
            raise _StepFailed(
                ResultCode.NO_IK,
                f"no collision-free IK solution with a free straight approach "
                f"({search.targets} tool yaws, {search.configurations} configurations tried)",
            )
        opening = search.options[0].target.opening
        options = [o for o in search.options if o.target.opening == opening]
        if opening is not None and abs(opening - self.world.state.gripper_opening) > 1e-6:
            self._set_gripper(opening, telemetry)
        chosen, plan, padded = self._plan_to(options)
        planned(plan.tcp_path)
        telemetry.planned.append(plan.tcp_path)
        self._follow(
            name,
            plan.path,
            [],
            telemetry,
            planning_time=ik_time + plan.planning_time_s,
            padded=padded,
        )
        self._execute_straight(
            f"approach {step.purpose.value} at {place.name}",
            chosen.straight,
            flange_to_tool,
            allow,
            telemetry,
        )
        self._last_reach = (step.purpose, approach, allow)

    def _plan_to(self, options: list[ReachOption]) -> tuple[ReachOption, MotionPlan, bool]:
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
        if plan.status is PlanStatus.CANCELLED or self._stop.is_set():
            raise _StepFailed(ResultCode.STOPPED, "stopped while planning")
        if not plan.succeeded:
            detail = plan.message or plan.status.value
            raise _StepFailed(ResultCode.NO_PATH, f"planner: {detail}")
        return options[plan.goal_index], plan, padded

    def _request(
        self, spec: WorldSpec, problem: MotionProblem, prediction: AvatarPose | None
    ) -> MotionPlan:
        factory = ScenePlanningFactory(spec=spec, state=self.world.state, worker=prediction)
        settings = self.settings.planner
        if self._worker_path is not None:
            improve = max(settings.improve_time_s, self.settings.improve_with_worker_s)
            settings = dataclasses.replace(settings, improve_time_s=improve)
        return self.planner.plan(self.space, factory, problem, settings)

    def _retreat(self, step: Retreat, telemetry: _Telemetry) -> None:
        if self._last_reach is None:
            raise _StepFailed(ResultCode.PRECONDITION_FAILED, "nothing to retreat from")
        purpose, approach, _ = self._last_reach
        tool = self.model.screwdriver_tcp() if purpose is Purpose.NUT else self.model.gripper_tcp()
        allow: Pairs = []
        place = self.layout.place(step.location)
        if self.world.held_body is not None:
            allow.append((self.world.held_body, -1, self.world.support_body(place.name), -1))
        body = self.world.piece_body(place.name)
        if body is not None:
            allow.extend(self.world.gripper_pairs(body))
        if purpose is Purpose.NUT:
            allow.append(
                (
                    self.world.robot,
                    self.world.link_index["tool0"],
                    self.world.support_body(place.name),
                    -1,
                )
            )
        self._straight(describe(step), approach, tool, allow, telemetry)

    def _straight(
        self,
        name: str,
        displacement: FloatArray,
        flange_to_tool: FloatArray,
        allow: Pairs,
        telemetry: _Telemetry,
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
            raise _StepFailed(
                ResultCode.NO_IK, "the straight move has no continuous collision-free IK branch"
            )
        self._execute_straight(
            name, path, flange_to_tool, allow, telemetry, planning_time=time.perf_counter() - wall
        )

    def _execute_straight(
        self,
        name: str,
        path: FloatArray,
        flange_to_tool: FloatArray,
        allow: Pairs,
        telemetry: _Telemetry,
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

    def _follow(
        self,
        name: str,
        path: FloatArray,
        allow: Pairs,
        telemetry: _Telemetry,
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
        telemetry: _Telemetry,
        *,
        planning_time: float = 0.0,
    ) -> ExecutionReport:
        with self.world.allowing(allow):
            report = self.control.run(
                trajectory,
                start_time_s=self.clock_s,
                avatar_path=self._worker_path,
                stop_requested=self._stop.is_set,
            )
        self.clock_s = report.end_time_s
        self.planning_world.set_configuration(report.final_configuration)
        telemetry.tcp.append(report.tcp_path)
        telemetry.min_separation = min(telemetry.min_separation, report.min_separation_m)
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
            )
        )
        if code is not ResultCode.SUCCESS:
            raise _StepFailed(code, message)
        return report

    def _dwell(self, name: str, duration_s: float, telemetry: _Telemetry) -> None:
        trajectory = TimedTrajectory.hold(
            self.world.configuration, duration_s, dt=self.settings.timing.dt
        )
        self._execute(name, trajectory, [], telemetry)

    def _set_gripper(self, opening: float, telemetry: _Telemetry) -> None:
        travel = abs(opening - self.world.state.gripper_opening)
        self._dwell(
            f"open gripper to {opening * 1000:.0f} mm",
            travel / (2 * self.model.gripper.finger_speed),
            telemetry,
        )
        self._apply(self.world.state.holding(self.world.state.held, opening=opening))

    def _push(self, step: Push, telemetry: _Telemetry) -> None:
        place = self.layout.place(step.location)
        allow: Pairs = []
        if step.stroke is Stroke.BRACKET:
            stroke = bracket_stroke(self.layout, place.name, self.layout.workpiece(step.workpiece))
        elif step.stroke is Stroke.PRESS:
            stroke = np.array([0.0, 0.0, -self.settings.seat_press_m])
            body = self.world.piece_body(place.name)
            if body is not None:
                allow = self.world.gripper_pairs(body)
        else:
            lift = self.settings.unseat_lift_m
            stroke = np.array([0.0, 0.0, lift if step.stroke is Stroke.LIFT else -lift])
            if self.world.held_body is not None:
                allow = [(self.world.held_body, -1, self.world.support_body(place.name), -1)]
        self._straight(describe(step), stroke, self.model.gripper_tcp(), allow, telemetry)

    def _grasp(self, step: Grasp, telemetry: _Telemetry) -> None:
        name = describe(step)
        place = self.layout.place(step.location)
        piece = self.layout.workpiece(step.workpiece)
        opening = self.world.state.gripper_opening
        speed = 2 * self.model.gripper.finger_speed  # the jaw closes with both fingers
        body = self.world.piece_body(place.name)
        if body is None:
            self._dwell(name, opening / speed, telemetry)
            self._apply(self.world.state.holding(None, opening=0.0))
            raise _StepFailed(
                ResultCode.GRASP_FAILURE, f"the gripper closed on nothing at {place.name}"
            )
        tcp = self.world.link_transform(self.world.gripper_tcp_link)
        piece_pose = self._body_pose(body)
        local = np.linalg.inv(tcp) @ piece_pose
        # The piece's extent along the closing axis (the tool x axis).
        size = np.array(piece.shape.size.as_tuple())
        across = float(np.abs(local[0, :3]) @ size)
        self._dwell(name, max(opening - across, 0.0) / speed, telemetry)
        # The tool z axis points down: the piece centre lies this far along it from the TCP.
        expected_depth = piece.grasp_offset.z - piece.shape.size.z / 2
        lateral = math.hypot(local[0, 3], local[1, 3])
        if (
            lateral > _GRASP_LATERAL_TOLERANCE
            or abs(local[2, 3] - expected_depth) > _GRASP_VERTICAL_TOLERANCE
            or across > opening
        ):
            raise _StepFailed(
                ResultCode.GRASP_FAILURE,
                f"the piece at {place.name} is not between the fingers (centre at "
                f"{np.round(local[:3, 3] * 1000).tolist()} mm from the tool point, "
                f"{across * 1000:.0f} mm wide for a {opening * 1000:.0f} mm opening)",
            )
        held = held_piece_for(tcp, piece_pose, piece.name)
        self._apply(self.world.state.with_piece(place.name, None).holding(held, opening=across))

    def _release(self, step: Release, telemetry: _Telemetry) -> None:
        name = describe(step)
        place = self.layout.place(step.location)
        held = self.world.state.held
        if held is None:
            raise _StepFailed(ResultCode.PRECONDITION_FAILED, "nothing to release")
        piece = self.layout.workpiece(held.workpiece)
        opening = min(
            self.world.state.gripper_opening + self.model.gripper.clearance,
            self.model.gripper.max_opening,
        )
        self._dwell(
            name, self.model.gripper.clearance / (2 * self.model.gripper.finger_speed), telemetry
        )
        boxes = {c.name for c in self.layout.containers}
        state = self.world.state.holding(None, opening=opening)
        if place.name not in boxes:
            state = state.with_piece(place.name, piece.name)
        self._apply(state)

    # -- helpers -----------------------------------------------------------------------------

    def _body_pose(self, body: int) -> FloatArray:
        client = self.world.sim.client
        position, orientation = pb.getBasePositionAndOrientation(body, physicsClientId=client)
        pose = np.eye(4)
        pose[:3, :3] = np.array(pb.getMatrixFromQuaternion(orientation)).reshape(3, 3)
        pose[:3, 3] = position
        return pose

    def _nominal_grasp(self, workpiece: str) -> tuple[HeldPiece, float]:
        """Return a piece held as a yaw-0 grasp would hold it, and the gripper opening."""
        piece = self.layout.workpiece(workpiece)
        depth = piece.grasp_offset.z - piece.shape.size.z / 2
        relative = np.diag([1.0, -1.0, -1.0, 1.0])  # piece axes seen from a tool pointing down
        relative[2, 3] = depth
        return HeldPiece(piece.name, tuple(relative.flatten())), piece.shape.size.x

    def _predicted_worker(self) -> AvatarPose | None:
        if self.world.avatar is None:
            return None
        if self._worker_path is not None:
            return self._worker_path.pose_at(self.clock_s + self.settings.prediction_horizon_s)
        return self.world.avatar.pose

    def _apply(self, state: SceneState) -> None:
        self.world.apply(state)
        self.planning_world.apply(state)

    def _finish(
        self,
        task: RobotTask,
        *,
        code: ResultCode,
        message: str,
        started_clock: float,
        telemetry: _Telemetry,
        emit: ProgressCallback,
    ) -> RobotTaskResult:
        result = RobotTaskResult(
            task=task,
            code=code,
            duration_s=self.clock_s - started_clock,
            planning_time_s=sum(s.planning_time_s for s in telemetry.skills),
            skills=tuple(telemetry.skills),
            trajectory=np.vstack(telemetry.tcp) if telemetry.tcp else np.empty((0, 3)),
            planned_paths=tuple(telemetry.planned),
            min_separation_m=telemetry.min_separation,
            safety_stops=telemetry.safety_stops,
            overruns=telemetry.overruns,
            collisions=telemetry.collisions,
            message=message,
        )
        emit(Progress(ProgressKind.TASK_FINISHED, task, time_s=self.clock_s, result=None))
        return result
