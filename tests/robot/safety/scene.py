"""Small PyBullet scenes for the sensor tests: a capsule arm written as URDF, a capsule worker."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import pybullet

LINK_RADIUS = 0.05  # m
BASE_HEIGHT = 0.5  # m, height of the first joint above the world origin
TORSO_RADIUS = 0.15  # m
TORSO_LENGTH = 1.0  # m, cylinder part of the torso capsule


@dataclass(frozen=True)
class ArmJoint:
    """One joint and the capsule link after it; the link runs along its local x axis."""

    kind: str  # "revolute" or "prismatic"
    axis: tuple[float, float, float]
    link_length_m: float


PLANAR_ARM = (
    ArmJoint("revolute", (0, 0, 1), 0.6),
    ArmJoint("revolute", (0, 0, 1), 0.3),
    ArmJoint("revolute", (0, 0, 1), 0.3),
)
#: A track (prismatic along x) then two revolute joints about different axes, like a cobot on rails.
TRACK_ARM = (
    ArmJoint("prismatic", (1, 0, 0), 0.2),
    ArmJoint("revolute", (0, 0, 1), 0.6),
    ArmJoint("revolute", (0, 1, 0), 0.4),
)


def arm_urdf(joints: Sequence[ArmJoint]) -> str:
    """Return the URDF of a serial capsule arm on a fixed base; centres of mass mid-link."""
    inertia = '<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>'
    lines = [
        '<?xml version="1.0"?>',
        '<robot name="capsule_arm">',
        f'<link name="base"><inertial><mass value="0"/>{inertia}</inertial></link>',
    ]
    parent, offset = "base", (0.0, 0.0, BASE_HEIGHT)
    for index, joint in enumerate(joints):
        length, name = joint.link_length_m, f"link{index}"
        middle = f"{length / 2} 0 0"
        lines.append(
            f'<link name="{name}">'
            f'<inertial><origin xyz="{middle}"/><mass value="1"/>{inertia}</inertial>'
            f'<collision><origin xyz="{middle}" rpy="0 {math.pi / 2} 0"/>'
            f'<geometry><capsule radius="{LINK_RADIUS}" length="{length}"/></geometry>'
            "</collision></link>"
        )
        limits = '<limit lower="-3.2" upper="3.2" effort="100" velocity="5"/>'
        lines.append(
            f'<joint name="joint{index}" type="{joint.kind}"><parent link="{parent}"/>'
            f'<child link="{name}"/><origin xyz="{offset[0]} {offset[1]} {offset[2]}"/>'
            f'<axis xyz="{joint.axis[0]} {joint.axis[1]} {joint.axis[2]}"/>{limits}</joint>'
        )
        parent, offset = name, (length, 0.0, 0.0)
    lines.append("</robot>")
    return "\n".join(lines)


def load_arm(client: int, directory: Path, joints: Sequence[ArmJoint] = PLANAR_ARM) -> int:
    """Write the arm's URDF into `directory`, load it with a fixed base, return its body id."""
    path = directory / "capsule_arm.urdf"
    path.write_text(arm_urdf(joints), encoding="utf-8")
    return int(pybullet.loadURDF(str(path), useFixedBase=True, physicsClientId=client))


def add_worker(client: int, position: tuple[float, float, float], *, forearm_m: float = 0.0) -> int:
    """Add a worker: a vertical torso capsule at `position` [m], optionally a forearm along -x."""
    torso = pybullet.createCollisionShape(
        pybullet.GEOM_CAPSULE, radius=TORSO_RADIUS, height=TORSO_LENGTH, physicsClientId=client
    )
    if forearm_m <= 0.0:
        return int(
            pybullet.createMultiBody(0, torso, basePosition=position, physicsClientId=client)
        )
    forearm = pybullet.createCollisionShape(
        pybullet.GEOM_CAPSULE, radius=0.05, height=forearm_m, physicsClientId=client
    )
    along_x = pybullet.getQuaternionFromEuler((0.0, math.pi / 2, 0.0))
    return int(
        pybullet.createMultiBody(
            0,
            torso,
            basePosition=position,
            linkMasses=[0],
            linkCollisionShapeIndices=[forearm],
            linkVisualShapeIndices=[-1],
            linkPositions=[(-(TORSO_RADIUS + forearm_m / 2 + 0.05), 0.0, 0.0)],
            linkOrientations=[along_x],
            linkInertialFramePositions=[(0.0, 0.0, 0.0)],
            linkInertialFrameOrientations=[(0.0, 0.0, 0.0, 1.0)],
            linkParentIndices=[0],
            linkJointTypes=[pybullet.JOINT_FIXED],
            linkJointAxis=[(0.0, 0.0, 1.0)],
            physicsClientId=client,
        )
    )


def move_worker(client: int, worker: int, position: tuple[float, float, float]) -> None:
    """Put the worker's torso at `position` [m], upright."""
    pybullet.resetBasePositionAndOrientation(
        worker, position, (0.0, 0.0, 0.0, 1.0), physicsClientId=client
    )


def set_joints(client: int, body: int, q: Sequence[float]) -> None:
    """Put the arm at joint positions `q` (one per joint; every arm joint is movable)."""
    for joint, value in enumerate(q):
        pybullet.resetJointState(body, joint, value, physicsClientId=client)
