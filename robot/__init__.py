"""The robot layer: a simulated UR10e on a linear track in the case-study station.

Scene (PyBullet world built from plain layout data, the UR10e URDF we generate, the worker avatar),
skills (each robot function kind as a sequence of steps), motion (OMPL in a crash-isolated
process, human-aware cost), timing (toppra) and execution (500 Hz on simulated time under
speed-and-separation monitoring). `robot` imports no other project package: the cell service maps
the knowledge base's answers onto `StationLayout` and `RobotTask`.

    executor = RobotExecutor(layout)                       # layout: a StationLayout
    task = RobotTask("f_pick_1121_p1_robot", TaskKind.PICK, "1121", location="P1")
    result = executor.execute(task)
    result.code, result.duration_s, result.trajectory      # ResultCode, simulated s, (M, 3) TCP

Names are loaded lazily, so `import robot.scene.layout` stays cheap (toppra alone takes 2 s).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from robot.errors import (
        KinematicsError,
        LayoutError,
        PlanningError,
        RobotError,
        SimulationError,
        TimingError,
    )
    from robot.execution.control import (
        ControlSettings,
    )
    from robot.motion.planner import (
        MotionPlan,
        PlannerSettings,
        PlanStatus,
    )
    from robot.motion.worker import (
        PlanningWorker,
    )
    from robot.scene.avatar import (
        AvatarPath,
        AvatarPose,
        avatar_motion_for,
        scripted_walk,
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
    from robot.scene.render import (
        Camera,
        render_rgb,
        write_png,
    )
    from robot.scene.robot_model import (
        UR10E,
        RobotModel,
    )
    from robot.scene.simulation import (
        Simulation,
        SimulationMode,
    )
    from robot.skills.executor import (
        RobotExecutor,
    )
    from robot.skills.results import (
        Progress,
        ProgressKind,
        ResultCode,
        RobotTaskResult,
        SkillResult,
    )
    from robot.skills.settings import (
        ExecutorSettings,
    )
    from robot.skills.steps import (
        Tool,
    )
    from robot.ssm import (
        SSMParameters,
    )
    from robot.timing.parametrize import (
        TimingSettings,
    )

_EXPORTS = {
    "KinematicsError": "robot.errors",
    "LayoutError": "robot.errors",
    "PlanningError": "robot.errors",
    "RobotError": "robot.errors",
    "SimulationError": "robot.errors",
    "TimingError": "robot.errors",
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
    "RobotModel": "robot.scene.robot_model",
    "UR10E": "robot.scene.robot_model",
    "Simulation": "robot.scene.simulation",
    "SimulationMode": "robot.scene.simulation",
    "AvatarPath": "robot.scene.avatar",
    "AvatarPose": "robot.scene.avatar",
    "avatar_motion_for": "robot.scene.avatar",
    "scripted_walk": "robot.scene.avatar",
    "Camera": "robot.scene.render",
    "render_rgb": "robot.scene.render",
    "write_png": "robot.scene.render",
    "MotionPlan": "robot.motion.planner",
    "PlanStatus": "robot.motion.planner",
    "PlannerSettings": "robot.motion.planner",
    "PlanningWorker": "robot.motion.worker",
    "ExecutorSettings": "robot.skills.settings",
    "RobotExecutor": "robot.skills.executor",
    "Progress": "robot.skills.results",
    "ProgressKind": "robot.skills.results",
    "ResultCode": "robot.skills.results",
    "RobotTaskResult": "robot.skills.results",
    "SkillResult": "robot.skills.results",
    "Tool": "robot.skills.steps",
    "ControlSettings": "robot.execution.control",
    "TimingSettings": "robot.timing.parametrize",
    "SSMParameters": "robot.ssm",
}

__all__ = [
    "UR10E",
    "AvatarPath",
    "AvatarPose",
    "Box",
    "Camera",
    "Container",
    "ContainerRole",
    "ControlSettings",
    "ExecutorSettings",
    "HumanTask",
    "KinematicsError",
    "LayoutError",
    "LinearTrack",
    "MotionPlan",
    "Obstacle",
    "PlanStatus",
    "PlannerSettings",
    "PlanningError",
    "PlanningWorker",
    "Pose",
    "Position",
    "Progress",
    "ProgressKind",
    "ResultCode",
    "RobotError",
    "RobotExecutor",
    "RobotModel",
    "RobotMount",
    "RobotTask",
    "RobotTaskResult",
    "SSMParameters",
    "Simulation",
    "SimulationError",
    "SimulationMode",
    "SkillResult",
    "StationLayout",
    "TaskKind",
    "TimingError",
    "TimingSettings",
    "Tool",
    "Vector3",
    "WorkerLane",
    "Workpiece",
    "avatar_motion_for",
    "render_rgb",
    "scripted_walk",
    "write_png",
]


def __getattr__(name: str) -> object:
    """Import exported names on first use (PEP 562)."""
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(module), name)
