"""Robot functions as skill sequences, and the executor that runs them end to end."""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from robot.skills.executor import (
        RobotExecutor,
    )
    from robot.skills.ik import (
        IKSettings,
        ik_candidates,
        tool_down_pose,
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
        Purpose,
        Step,
        Stroke,
        Tool,
        check_preconditions,
        decompose,
        describe,
    )

_EXPORTS = {
    "ExecutorSettings": "robot.skills.settings",
    "RobotExecutor": "robot.skills.executor",
    "Progress": "robot.skills.results",
    "ProgressKind": "robot.skills.results",
    "ResultCode": "robot.skills.results",
    "RobotTaskResult": "robot.skills.results",
    "SkillResult": "robot.skills.results",
    "Purpose": "robot.skills.steps",
    "Step": "robot.skills.steps",
    "Stroke": "robot.skills.steps",
    "Tool": "robot.skills.steps",
    "check_preconditions": "robot.skills.steps",
    "decompose": "robot.skills.steps",
    "describe": "robot.skills.steps",
    "IKSettings": "robot.skills.ik",
    "ik_candidates": "robot.skills.ik",
    "tool_down_pose": "robot.skills.ik",
}

__all__ = [
    "ExecutorSettings",
    "IKSettings",
    "Progress",
    "ProgressKind",
    "Purpose",
    "ResultCode",
    "RobotExecutor",
    "RobotTaskResult",
    "SkillResult",
    "Step",
    "Stroke",
    "Tool",
    "check_preconditions",
    "decompose",
    "describe",
    "ik_candidates",
    "tool_down_pose",
]


def __getattr__(name: str) -> object:
    """Import exported names on first use (PEP 562)."""
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(module), name)
