"""Short straight tool moves (approach, retreat, push): IK along a line, carriage held still.

The tool point moves along a straight segment with a fixed orientation; every centimetre is
solved analytically, keeping the branch nearest the previous step (a jump means the line crosses
a singularity or a limit, and the move is refused). Each step is collision-checked in the
true-geometry world, allowing only the contacts the caller names (fingers around the piece to
grasp, the held piece on its support).
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np
from numpy.typing import NDArray

from robot.scene.robot_model import RobotModel
from robot.scene.world import CellWorld
from robot.skills.ik import ik_candidates, tool_pose_at

FloatArray = NDArray[np.float64]

#: Largest joint change (rad) allowed between two 1 cm steps of a straight move.
MAX_JOINT_STEP = 0.25


def straight_path(
    model: RobotModel,
    world: CellWorld,
    start: FloatArray,
    displacement: FloatArray,
    flange_to_tool: FloatArray,
    *,
    allow: Iterable[tuple[int, int, int, int]] = (),
    step_m: float = 0.01,
) -> FloatArray | None:
    """Return the (N, 7) joint path moving the tool by `displacement` (3,) m, or None.

    None means no continuous IK branch exists along the line or some step collides.
    """
    begin = tool_pose_at(model, start, flange_to_tool)
    distance = float(np.linalg.norm(displacement))
    steps = max(1, math.ceil(distance / step_m))
    path = [np.asarray(start, dtype=np.float64)]
    saved = world.configuration
    try:
        with world.allowing(list(allow)):
            for k in range(1, steps + 1):
                target = begin.copy()
                target[:3, 3] = begin[:3, 3] + displacement * (k / steps)
                previous = path[-1]
                candidates = ik_candidates(
                    model, target, flange_to_tool, current=previous, track_position=float(start[0])
                )
                if len(candidates) == 0:
                    return None
                jumps = np.max(np.abs(candidates - previous), axis=1)
                best = int(np.argmin(jumps))
                if jumps[best] > MAX_JOINT_STEP or not world.collision_free(candidates[best]):
                    return None
                path.append(candidates[best])
    finally:
        world.set_configuration(saved)
    return np.vstack(path)


def path_valid(
    world: CellWorld, path: FloatArray, *, allow: Iterable[tuple[int, int, int, int]] = ()
) -> bool:
    """Return whether every configuration of the (N, 7) path is free (given the allowances)."""
    saved = world.configuration
    try:
        with world.allowing(list(allow)):
            return all(world.collision_free(q) for q in path)
    finally:
        world.set_configuration(saved)
