"""How tasks fail: every result code from a real cause, stop requests, progress and paths."""

from __future__ import annotations

import dataclasses
import os
import signal
import threading
import time
from collections.abc import Callable

import numpy as np
import pytest

from robot.errors import LayoutError
from robot.execution.control import ControlSettings
from robot.motion.planner import PlannerSettings
from robot.motion.worker import PlanningWorker
from robot.scene.avatar import AvatarPose, avatar_motion_for
from robot.scene.layout import HumanTask, Pose, RobotTask, StationLayout, TaskKind, Vector3
from robot.skills.executor import RobotExecutor
from robot.skills.results import Progress, ProgressKind, ResultCode
from robot.skills.settings import ExecutorSettings
from robot.skills.steps import Tool

Make = Callable[..., RobotExecutor]


def test_preconditions_are_checked_before_anything_moves(make_executor: Make) -> None:
    executor = make_executor(pieces=[("P2", "0218")])
    start = executor.configuration
    cases = [
        (RobotTask("release_p1", TaskKind.RELEASE, "0218", location="P1"), "no piece at P1"),
        (RobotTask("place_p1", TaskKind.PLACE, "0218", location="P1"), "holds nothing"),
        (RobotTask("pick_p2", TaskKind.PICK, "0218", location="P2"), "occupied by a 0218"),
        (RobotTask("screw_box", TaskKind.SCREW, "0218", location="picking_box"), "is a box"),
        (RobotTask("screw_p1", TaskKind.SCREW, "0218", location="P1"), "no piece is mounted"),
        (RobotTask("release_p2", TaskKind.RELEASE, "1121", location="P2"), "is a 0218, not a 1121"),
        (RobotTask("pickplace", TaskKind.PICK_PLACE, "0218", start_location="P2"), "end_location"),
    ]
    for task, reason in cases:
        result = executor.execute(task)
        assert result.code is ResultCode.PRECONDITION_FAILED, task
        assert reason in result.message, (task, result.message)
        assert result.duration_s == 0.0
    assert executor.configuration == pytest.approx(start)


def test_a_missing_tool_is_a_failed_precondition(make_executor: Make) -> None:
    executor = make_executor(pieces=[("P1", "1121")], tools=frozenset({Tool.GRIPPER}))
    result = executor.execute(RobotTask("screw_p1", TaskKind.SCREW, "1121", location="P1"))
    assert result.code is ResultCode.PRECONDITION_FAILED
    assert "screwdriver is not fitted" in result.message


def test_places_the_station_does_not_have_raise(make_executor: Make) -> None:
    with pytest.raises(LayoutError, match="no position or box 'P7'"):
        make_executor().execute(RobotTask("pick_p7", TaskKind.PICK, "1121", location="P7"))


def test_an_unreachable_pallet_gives_no_ik(
    layout: StationLayout, planning_worker: PlanningWorker
) -> None:
    far = dataclasses.replace(layout.positions[1], pose=Pose(Vector3(1.10, 2.40, 0.75)))
    moved = dataclasses.replace(layout, positions=(layout.positions[0], far, *layout.positions[2:]))
    with RobotExecutor(moved, planner=planning_worker, pieces=[("P1", "1121")]) as executor:
        result = executor.execute(RobotTask("screw_p1", TaskKind.SCREW, "1121", location="P1"))
    assert result.code is ResultCode.NO_IK
    assert "no collision-free IK solution" in result.message


def test_a_piece_taken_away_before_the_grasp_is_a_grasp_failure(make_executor: Make) -> None:
    executor = make_executor(pieces=[("P1", "1122")])

    def snatch(event: Progress) -> None:
        if event.kind is ProgressKind.STEP_STARTED and event.step.startswith("close gripper"):
            executor.set_piece("P1", None)  # the worker took it meanwhile

    result = executor.execute(
        RobotTask("release_p1", TaskKind.RELEASE, "1122", location="P1"), progress=snatch
    )
    assert result.code is ResultCode.GRASP_FAILURE
    assert "closed on nothing" in result.message
    assert executor.scene.held is None


def test_an_obstacle_appearing_after_planning_is_a_collision(make_executor: Make) -> None:
    executor = make_executor()
    placed: list[int] = []

    def drop_box(event: Progress) -> None:
        if event.kind is ProgressKind.PATH_PLANNED and not placed and event.tcp_path is not None:
            middle = event.tcp_path[len(event.tcp_path) // 2]
            placed.append(
                executor.world.sim.add_boxes([((0, 0, 0), (0.3, 0.3, 0.3))], position=tuple(middle))
            )

    result = executor.execute(
        RobotTask("pick_p1", TaskKind.PICK, "1121", location="P1"), progress=drop_box
    )
    assert result.code is ResultCode.COLLISION
    assert result.collisions and "touches body" in result.collisions[0].describe()
    assert result.skills[-1].code is ResultCode.COLLISION


def test_a_worker_in_the_way_for_too_long_is_a_timeout(
    layout: StationLayout, planning_worker: PlanningWorker
) -> None:
    settings = ExecutorSettings(control=ControlSettings(max_wait_s=1.0))
    box = layout.place("picking_box").pose.position
    # She leans over the picking box: the robot must not come down into it.
    worker = AvatarPose(x=box.x, y=1.05, lean=0.6, arm_pitch=1.2)
    with RobotExecutor(
        layout, planner=planning_worker, settings=settings, worker=worker
    ) as executor:
        result = executor.execute(RobotTask("pick_p1", TaskKind.PICK, "1121", location="P1"))
    assert result.code is ResultCode.TIMEOUT
    assert result.min_separation_m > 0.15  # C: the robot kept its distance


def test_a_stop_request_halts_the_running_motion(make_executor: Make) -> None:
    executor = make_executor()
    started = threading.Event()

    def mark(event: Progress) -> None:
        if event.kind is ProgressKind.PATH_PLANNED:
            started.set()

    stopper = threading.Thread(
        target=lambda: (started.wait(30), time.sleep(0.05), executor.request_stop())
    )
    stopper.start()
    result = executor.execute(
        RobotTask("pick_p1", TaskKind.PICK, "1121", location="P1"), progress=mark
    )
    stopper.join()
    assert result.code is ResultCode.STOPPED
    assert result.skills[-1].code is ResultCode.STOPPED
    # The stop was for that task only: the next one runs (the gripper is empty, it was stopped
    # on its way to the box).
    again = executor.execute(RobotTask("pick_p2", TaskKind.PICK, "1121", location="P2"))
    assert again.code is ResultCode.SUCCESS, again.message


def test_a_crashed_planner_is_no_path_and_the_next_task_plans_again(layout: StationLayout) -> None:
    slow = ExecutorSettings(planner=PlannerSettings(improve_time_s=3.0))
    with (
        PlanningWorker(seed=3) as worker,
        RobotExecutor(layout, planner=worker, settings=slow) as executor,
    ):
        worker.start()

        def kill_soon(event: Progress) -> None:
            if event.kind is ProgressKind.STEP_STARTED and event.index == 1 and worker.pid:
                threading.Timer(0.4, os.kill, args=(worker.pid, signal.SIGKILL)).start()

        result = executor.execute(
            RobotTask("pick_p1", TaskKind.PICK, "1121", location="P1"), progress=kill_soon
        )
        assert result.code is ResultCode.NO_PATH
        assert "died" in result.message
        executor.settings = ExecutorSettings()
        again = executor.execute(RobotTask("pick_p1", TaskKind.PICK, "1121", location="P1"))
        assert again.code is ResultCode.SUCCESS, again.message
        assert worker.restarts == 1


def test_progress_reports_steps_and_publishes_planned_paths(make_executor: Make) -> None:
    executor = make_executor(pieces=[("P2", "1121")])
    events: list[Progress] = []
    result = executor.execute(
        RobotTask("screw_p2", TaskKind.SCREW, "1121", location="P2"), progress=events.append
    )
    assert result.code is ResultCode.SUCCESS
    kinds = [e.kind for e in events]
    assert kinds[0] is ProgressKind.TASK_STARTED and kinds[-1] is ProgressKind.TASK_FINISHED
    assert kinds.count(ProgressKind.STEP_STARTED) == 3  # reach nut, tighten, retreat
    planned = [e for e in events if e.kind is ProgressKind.PATH_PLANNED]
    assert len(planned) == 1 and planned[0].tcp_path is not None
    path = planned[0].tcp_path
    assert path.shape[1] == 3
    assert path[0] == pytest.approx(result.trajectory[0], abs=2e-3)  # starts at the tool point
    finished = [e.result for e in events if e.kind is ProgressKind.STEP_FINISHED]
    assert [r.name for r in finished if r] == [s.name for s in result.skills]
    times = [e.time_s for e in events]
    assert times == sorted(times)


def test_the_robot_works_beside_a_moving_worker(make_executor: Make, layout: StationLayout) -> None:
    executor = make_executor(pieces=[("P2", "1122")])
    human = HumanTask("pickplace_p0p3", locations=("P0", "P3"), duration_s=14.0)
    path = avatar_motion_for(human, layout)
    result = executor.execute(
        RobotTask("release_p2", TaskKind.RELEASE, "1122", location="P2"), worker_path=path
    )
    assert result.code is ResultCode.SUCCESS, result.message
    assert np.isfinite(result.min_separation_m) and result.min_separation_m > 0.15
