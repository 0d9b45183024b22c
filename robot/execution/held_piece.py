"""The held piece's separation from the worker, as one more SSM measurement.

The separation sensor watches the robot body's links; a piece in the gripper is a separate body
and can reach the worker first. Its closest point moves with the gripper's tool link, so its
velocity comes from that link's Jacobian at the piece's witness point.
"""

from __future__ import annotations

from collections.abc import Sequence

import pybullet as pb

from robot.scene.world import CellWorld
from robot.ssm import SeparationMeasurement

_IDENTITY = (0.0, 0.0, 0.0, 1.0)
_RANGE_M = 1.0e4


def held_piece_measurement(
    world: CellWorld,
    joint_positions: Sequence[float],
    joint_velocities: Sequence[float],
    time_s: float,
) -> SeparationMeasurement | None:
    """Return the held piece's closest pair to the avatar, or None with no piece or no avatar.

    Joint vectors cover the robot's movable joints in PyBullet order (nominal velocities).
    """
    held, avatar = world.held_body, world.avatar
    if held is None or avatar is None:
        return None
    client = world.sim.client
    rows = pb.getClosestPoints(held, avatar.body, _RANGE_M, physicsClientId=client)
    if not rows:
        return None
    row = min(rows, key=lambda r: float(r[8]))
    link = world.gripper_tcp_link
    state = pb.getLinkState(
        world.robot, link, computeForwardKinematics=True, physicsClientId=client
    )
    inverse_position, inverse_orientation = pb.invertTransform(state[4], state[5])
    local, _ = pb.multiplyTransforms(inverse_position, inverse_orientation, row[5], _IDENTITY)
    q = [float(v) for v in joint_positions]
    dq = [float(v) for v in joint_velocities]
    zeros = [0.0] * len(q)
    linear, _ = pb.calculateJacobian(
        world.robot, link, list(local), q, zeros, zeros, physicsClientId=client
    )
    velocity = [sum(a * b for a, b in zip(axis, dq, strict=True)) for axis in linear]
    normal = row[7]  # from the worker toward the piece
    approach = -sum(v * n for v, n in zip(velocity, normal, strict=True))
    speed = sum(v * v for v in velocity) ** 0.5
    return SeparationMeasurement(
        distance_m=float(row[8]),
        approach_speed_mps=approach,
        robot_point=tuple(row[5]),
        human_point=tuple(row[6]),
        robot_link=link,
        human_part=int(row[4]),
        time_s=time_s,
        robot_point_speed_mps=speed,
    )
