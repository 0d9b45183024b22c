"""Inverse kinematics of the track-mounted arm: every analytic branch at sampled track positions.

For a tool pose we sample carriage positions around the target, solve the UR's closed form (up to
eight branches each), shift every joint by whole turns into its limits nearest the preferred
posture, and rank the candidates by closeness to the preferred configuration (time metric),
with a smaller weight on closeness to where the robot is now. Collision filtering is the
caller's (it owns the world).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from robot.kinematics.ur import forward_kinematics, inverse_kinematics, nearest_within_limits
from robot.scene.robot_model import RobotModel

FloatArray = NDArray[np.float64]


@dataclass(frozen=True, slots=True)
class IKSettings:
    """Track sampling and ranking of IK candidates."""

    track_span: float = 0.9  # metres either side of the preferred carriage position
    track_samples: int = 13
    current_weight: float = 0.5  # weight of "close to now" against "close to preferred"


def tool_down_pose(point: FloatArray, yaw: float) -> FloatArray:
    """Return a (4, 4) tool pose at `point` (3,) m with its z axis down and x at `yaw` (rad)."""
    c, s = math.cos(yaw), math.sin(yaw)
    pose = np.eye(4)
    pose[:3, 0] = (c, s, 0.0)
    pose[:3, 1] = (s, -c, 0.0)  # z × x with z = (0, 0, −1)
    pose[:3, 2] = (0.0, 0.0, -1.0)
    pose[:3, 3] = point
    return pose


def flange_for_tool(tool_pose: FloatArray, flange_to_tool: FloatArray) -> FloatArray:
    """Return the (4, 4) flange pose that puts the tool frame at `tool_pose`."""
    flange: FloatArray = tool_pose @ np.linalg.inv(flange_to_tool)
    return flange


def tool_pose_at(model: RobotModel, q: FloatArray, flange_to_tool: FloatArray) -> FloatArray:
    """Return the (4, 4) cell-frame tool pose for the (7,) configuration `q` (pure DH, no sim)."""
    pose: FloatArray = (
        model.base_transform(float(q[0]))
        @ forward_kinematics(model.arm.dh, np.asarray(q[1:], dtype=np.float64))
        @ flange_to_tool
    )
    return pose


def preferred_track_position(model: RobotModel, target_x_along_track: float) -> float:
    """Return the carriage position (m) that puts the preferred posture's flange at the target."""
    flange = forward_kinematics(model.arm.dh, model.preferred_posture())
    base = model.base_transform(0.0)
    reach = (base[:3, :3] @ flange[:3, 3])[:2]
    c, s = math.cos(model.track.yaw), math.sin(model.track.yaw)
    along = reach[0] * c + reach[1] * s
    return float(min(max(target_x_along_track - along, 0.0), model.track.travel))


def ik_candidates(
    model: RobotModel,
    tool_pose: FloatArray,
    flange_to_tool: FloatArray,
    *,
    current: FloatArray,
    settings: IKSettings | None = None,
    track_position: float | None = None,
) -> FloatArray:
    """Return (M, 7) configurations putting the tool at `tool_pose`, best first.

    With `track_position` (m) the carriage stays there (for straight moves); otherwise positions
    around the preferred one are sampled, plus the current one.
    """
    settings = settings or IKSettings()
    flange_world = flange_for_tool(tool_pose, flange_to_tool)
    start = model.track.start
    c, s = math.cos(model.track.yaw), math.sin(model.track.yaw)
    along = (flange_world[0, 3] - start.x) * c + (flange_world[1, 3] - start.y) * s
    preferred_track = preferred_track_position(model, along)
    if track_position is not None:
        tracks = np.array([track_position])
    else:
        offsets = np.linspace(-settings.track_span, settings.track_span, settings.track_samples)
        tracks = np.unique(
            np.clip(np.r_[preferred_track + offsets, current[0]], 0.0, model.track.travel)
        )
    posture = model.preferred_posture()
    lower, upper = np.array(model.arm.lower), np.array(model.arm.upper)
    candidates: list[FloatArray] = []
    for t in tracks:
        base = model.base_transform(float(t))
        local = np.linalg.inv(base) @ flange_world
        for solution in inverse_kinematics(model.arm.dh, local, wrist_reference=float(current[6])):
            reference = posture if track_position is None else np.asarray(current[1:])
            shifted = nearest_within_limits(solution, reference, lower, upper)
            if shifted is not None:
                candidates.append(np.r_[t, shifted])
    if not candidates:
        return np.empty((0, 7))
    found = np.vstack(candidates)
    preferred = np.r_[preferred_track, posture]
    speeds = model.max_velocity
    score = np.linalg.norm((found - preferred) / speeds, axis=1) + settings.current_weight * (
        np.linalg.norm((found - current) / speeds, axis=1)
    )
    ordered: FloatArray = found[np.argsort(score, kind="stable")]
    return ordered
