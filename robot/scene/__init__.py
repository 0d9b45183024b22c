"""The simulated cell: layout data, the robot model and its URDF, PyBullet worlds, the avatar."""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from robot.scene.avatar import (
        AvatarBody,
        AvatarPath,
        AvatarPose,
        avatar_motion_for,
        reach_pose,
        scripted_walk,
    )
    from robot.scene.collision import (
        ALLOWED_SELF_COLLISIONS,
        Contact,
    )
    from robot.scene.layout import (
        Box,
        Container,
        ContainerRole,
        HumanTask,
        LinearTrack,
        Obstacle,
        Pose,
        Position,
        RobotMount,
        RobotTask,
        StationLayout,
        TaskKind,
        Vector3,
        WorkerLane,
        Workpiece,
    )
    from robot.scene.planning_scene import (
        ScenePlanningFactory,
    )
    from robot.scene.render import (
        Camera,
        mark_path,
        render_rgb,
        write_png,
    )
    from robot.scene.robot_model import (
        UR10E,
        ArmSpec,
        GripperSpec,
        RobotModel,
        ScrewdriverSpec,
    )
    from robot.scene.simulation import (
        Simulation,
        SimulationMode,
    )
    from robot.scene.urdf import (
        robot_urdf,
    )
    from robot.scene.world import (
        CellWorld,
        HeldPiece,
        SceneState,
        WorldSpec,
    )

_EXPORTS = {
    "Box": "robot.scene.layout",
    "Container": "robot.scene.layout",
    "ContainerRole": "robot.scene.layout",
    "HumanTask": "robot.scene.layout",
    "LinearTrack": "robot.scene.layout",
    "Obstacle": "robot.scene.layout",
    "Pose": "robot.scene.layout",
    "Position": "robot.scene.layout",
    "RobotMount": "robot.scene.layout",
    "RobotTask": "robot.scene.layout",
    "StationLayout": "robot.scene.layout",
    "TaskKind": "robot.scene.layout",
    "Vector3": "robot.scene.layout",
    "WorkerLane": "robot.scene.layout",
    "Workpiece": "robot.scene.layout",
    "ArmSpec": "robot.scene.robot_model",
    "GripperSpec": "robot.scene.robot_model",
    "RobotModel": "robot.scene.robot_model",
    "ScrewdriverSpec": "robot.scene.robot_model",
    "UR10E": "robot.scene.robot_model",
    "robot_urdf": "robot.scene.urdf",
    "Simulation": "robot.scene.simulation",
    "SimulationMode": "robot.scene.simulation",
    "CellWorld": "robot.scene.world",
    "HeldPiece": "robot.scene.world",
    "SceneState": "robot.scene.world",
    "WorldSpec": "robot.scene.world",
    "ALLOWED_SELF_COLLISIONS": "robot.scene.collision",
    "Contact": "robot.scene.collision",
    "AvatarBody": "robot.scene.avatar",
    "AvatarPath": "robot.scene.avatar",
    "AvatarPose": "robot.scene.avatar",
    "avatar_motion_for": "robot.scene.avatar",
    "reach_pose": "robot.scene.avatar",
    "scripted_walk": "robot.scene.avatar",
    "ScenePlanningFactory": "robot.scene.planning_scene",
    "Camera": "robot.scene.render",
    "mark_path": "robot.scene.render",
    "render_rgb": "robot.scene.render",
    "write_png": "robot.scene.render",
}

__all__ = [
    "ALLOWED_SELF_COLLISIONS",
    "UR10E",
    "ArmSpec",
    "AvatarBody",
    "AvatarPath",
    "AvatarPose",
    "Box",
    "Camera",
    "CellWorld",
    "Contact",
    "Container",
    "ContainerRole",
    "GripperSpec",
    "HeldPiece",
    "HumanTask",
    "LinearTrack",
    "Obstacle",
    "Pose",
    "Position",
    "RobotModel",
    "RobotMount",
    "RobotTask",
    "ScenePlanningFactory",
    "SceneState",
    "ScrewdriverSpec",
    "Simulation",
    "SimulationMode",
    "StationLayout",
    "TaskKind",
    "Vector3",
    "WorkerLane",
    "Workpiece",
    "WorldSpec",
    "avatar_motion_for",
    "mark_path",
    "reach_pose",
    "render_rgb",
    "robot_urdf",
    "scripted_walk",
    "write_png",
]


def __getattr__(name: str) -> object:
    """Import exported names on first use (PEP 562)."""
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(module), name)
