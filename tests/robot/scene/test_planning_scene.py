"""The planner's view of the cell: picklable recipe, padded world, callables only."""

from __future__ import annotations

import pickle

import numpy as np
import pytest

from robot.motion.backend import InProcessPlanner
from robot.motion.planner import MotionProblem, PlannerSettings, PlanStatus
from robot.motion.space import JointSpace
from robot.scene.avatar import AvatarPose
from robot.scene.layout import StationLayout
from robot.scene.planning_scene import ScenePlanningFactory
from robot.scene.robot_model import RobotModel
from robot.scene.world import SceneState, WorldSpec
from robot.skills.ik import tool_pose_at


def _factory(
    layout: StationLayout, model: RobotModel, worker: AvatarPose | None
) -> ScenePlanningFactory:
    spec = WorldSpec(layout, model, padding=0.01)
    return ScenePlanningFactory(
        spec=spec, state=SceneState(pieces=(("P1", "1121"),)), worker=worker
    )


def test_the_recipe_pickles_and_builds_one_world_per_spec(
    layout: StationLayout, model: RobotModel
) -> None:
    factory = _factory(layout, model, AvatarPose(x=1.5, y=1.5))
    copy = pickle.loads(pickle.dumps(factory))
    assert copy == factory
    cache: dict[object, object] = {}
    first = copy.build(cache)
    second = copy.build(cache)
    assert len(cache) == 1
    q = np.r_[1.0, model.preferred_posture()]
    assert first.is_valid(q) and second.is_valid(q)
    assert first.separation is not None and 0.5 < first.separation(q) < 2.0
    assert first.tcp_position is not None
    assert first.tcp_position(q)[2] > 1.0
    for value in cache.values():
        value.close()  # type: ignore[attr-defined]


def test_no_worker_means_no_human_aware_cost(layout: StationLayout, model: RobotModel) -> None:
    cache: dict[object, object] = {}
    callbacks = _factory(layout, model, None).build(cache)
    assert callbacks.separation is None
    for value in cache.values():
        value.close()  # type: ignore[attr-defined]


def test_a_station_move_plans_in_process(layout: StationLayout, model: RobotModel) -> None:
    space = JointSpace(tuple(model.lower), tuple(model.upper), tuple(model.max_velocity))
    start = np.r_[0.8, model.preferred_posture()]
    goal = np.r_[2.2, model.preferred_posture()]
    goal[1] += 0.6
    planner = InProcessPlanner()
    try:
        plan = planner.plan(
            space,
            _factory(layout, model, AvatarPose(x=1.5, y=1.5)),
            MotionProblem.of(start, goal[None, :]),
            PlannerSettings(improve_time_s=0.3),
        )
    finally:
        planner.close()
    assert plan.status is PlanStatus.SUCCESS
    assert plan.tcp_path.shape[1] == 3 and len(plan.tcp_path) >= 2
    assert plan.cost_s >= plan.length_s
    # The published tool path starts and ends where the DH model puts the gripper.
    assert plan.tcp_path[0] == pytest.approx(
        tool_pose_at(model, start, model.gripper_tcp())[:3, 3], abs=1e-4
    )
    assert plan.tcp_path[-1] == pytest.approx(
        tool_pose_at(model, goal, model.gripper_tcp())[:3, 3], abs=1e-4
    )
