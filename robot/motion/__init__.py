"""Motion planning with OMPL over callables, a time-based joint metric and a human-aware cost."""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from robot.motion.backend import (
        InProcessPlanner,
        PlannerBackend,
    )
    from robot.motion.objective import (
        HumanAwareObjective,
        path_cost,
        ssm_slowdown,
    )
    from robot.motion.planner import (
        MotionPlan,
        MotionProblem,
        PlannerSettings,
        PlanningCallbacks,
        PlanStatus,
        plan_motion,
    )
    from robot.motion.space import (
        JointSpace,
    )
    from robot.motion.worker import (
        CallbacksFactory,
        PlanningWorker,
    )

_EXPORTS = {
    "JointSpace": "robot.motion.space",
    "MotionPlan": "robot.motion.planner",
    "MotionProblem": "robot.motion.planner",
    "PlanStatus": "robot.motion.planner",
    "PlannerSettings": "robot.motion.planner",
    "PlanningCallbacks": "robot.motion.planner",
    "plan_motion": "robot.motion.planner",
    "HumanAwareObjective": "robot.motion.objective",
    "path_cost": "robot.motion.objective",
    "ssm_slowdown": "robot.motion.objective",
    "CallbacksFactory": "robot.motion.worker",
    "PlanningWorker": "robot.motion.worker",
    "InProcessPlanner": "robot.motion.backend",
    "PlannerBackend": "robot.motion.backend",
}

__all__ = [
    "CallbacksFactory",
    "HumanAwareObjective",
    "InProcessPlanner",
    "JointSpace",
    "MotionPlan",
    "MotionProblem",
    "PlanStatus",
    "PlannerBackend",
    "PlannerSettings",
    "PlanningCallbacks",
    "PlanningWorker",
    "path_cost",
    "plan_motion",
    "ssm_slowdown",
]


def __getattr__(name: str) -> object:
    """Import exported names on first use (PEP 562)."""
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(module), name)
