"""Choosing how to reach a target: approach configurations whose straight move in is feasible.

For each tool target (yaws) we take the approach pose (target + approach vector), enumerate IK
candidates best first, keep those free in the padded planning world, and of those the ones whose
straight move to the target is continuous and free in the true world. The planner then gets the
surviving approach configurations as its goal set.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from robot.scene.robot_model import RobotModel
from robot.scene.world import CellWorld
from robot.skills.ik import IKSettings, ik_candidates
from robot.skills.straight import straight_path
from robot.skills.targets import ToolTarget

FloatArray = NDArray[np.float64]

#: IK candidates examined per target before giving up on it (they are sorted best first).
_CANDIDATES_PER_TARGET = 24


@dataclass(frozen=True, slots=True)
class ReachOption:
    """One way to reach a target: approach configuration (7,), straight path in (N, 7)."""

    approach: FloatArray
    straight: FloatArray
    target: ToolTarget


@dataclass(frozen=True, slots=True)
class ReachSearch:
    """The options found and how much was tried (for a NO_IK message)."""

    options: tuple[ReachOption, ...]
    targets: int
    configurations: int


def find_reach_options(
    model: RobotModel,
    planning_world: CellWorld,
    world: CellWorld,
    targets: list[ToolTarget],
    *,
    approach: FloatArray,
    flange_to_tool: FloatArray,
    current: FloatArray,
    allow: Iterable[tuple[int, int, int, int]],
    ik: IKSettings,
    per_target: int = 1,
    limit: int = 4,
) -> ReachSearch:
    """Return up to `limit` reach options, at most `per_target` per target, nearest first."""
    allowed = list(allow)
    options: list[ReachOption] = []
    tried = 0
    saved_plan = planning_world.configuration
    saved_true = world.configuration
    try:
        for target in targets:
            if target.opening is not None:
                planning_world.set_gripper(target.opening)
                world.set_gripper(target.opening)
            approach_pose = target.pose.copy()
            approach_pose[:3, 3] = target.pose[:3, 3] + approach
            candidates = ik_candidates(
                model, approach_pose, flange_to_tool, current=current, settings=ik
            )
            found = 0
            for q in candidates[:_CANDIDATES_PER_TARGET]:
                tried += 1
                if not planning_world.collision_free(q):
                    continue
                path = straight_path(model, world, q, -approach, flange_to_tool, allow=allowed)
                if path is None:
                    continue
                options.append(ReachOption(approach=q, straight=path, target=target))
                found += 1
                if found >= per_target:
                    break
    finally:
        planning_world.set_configuration(saved_plan)
        world.set_configuration(saved_true)
        planning_world.set_gripper(planning_world.state.gripper_opening)
        world.set_gripper(world.state.gripper_opening)
    speeds = model.max_velocity
    options.sort(key=lambda o: float(np.linalg.norm((o.approach - current) / speeds)))
    return ReachSearch(tuple(options[:limit]), len(targets), tried)
