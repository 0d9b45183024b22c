"""Write the URDF of the track-mounted UR10e with its gripper and screwdriver from `RobotModel`.

Joint origins come straight from the standard DH table: the link frame of joint i is DH frame i−1
turned by θi, so joint i+1 sits at (a_i, 0, d_i) with roll α_i. At zero angles the URDF therefore
coincides with the DH model, which the FK test checks. Links are capsules (PyBullet loads URDF
capsules as native capsules; cylinders would become convex meshes).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from xml.sax.saxutils import quoteattr

import numpy as np
from numpy.typing import NDArray

from robot.scene.robot_model import RobotModel

FloatArray = NDArray[np.float64]

#: Link names in URDF order; PyBullet link index = position in this tuple (the track is the base).
LINK_NAMES = (
    "carriage",
    "base_link",
    "shoulder_link",
    "upper_arm_link",
    "forearm_link",
    "wrist_1_link",
    "wrist_2_link",
    "wrist_3_link",
    "tool0",
    "finger_left",
    "finger_right",
    "gripper_tcp",
    "screwdriver_tcp",
)
ARM_JOINTS = (
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
)
TRACK_JOINT = "track_joint"
FINGER_JOINTS = ("finger_left_joint", "finger_right_joint")


@dataclass(frozen=True, slots=True)
class _Capsule:
    start: tuple[float, float, float]
    end: tuple[float, float, float]
    radius: float


@dataclass(frozen=True, slots=True)
class _BoxShape:
    centre: tuple[float, float, float]
    size: tuple[float, float, float]


_Shape = _Capsule | _BoxShape


def robot_urdf(model: RobotModel, *, padding: float = 0.0) -> str:
    """Return the URDF text of `model` (the track link is the root; load it with a fixed base).

    `padding` (metres) inflates every collision shape (not the visuals): planning on a padded
    model keeps that much clearance from obstacles.
    """
    arm = model.arm
    dh = arm.dh
    gripper = model.gripper
    tool = model.screwdriver
    carriage = model.carriage
    travel = model.track.travel
    height = model.mount.height
    parts: list[str] = ['<?xml version="1.0"?>', f'<robot name="{arm.name}_on_track">']
    parts.append(
        _link(
            "track",
            mass=0.0,
            padding=padding,
            shapes=[
                _BoxShape(
                    (travel / 2, 0.0, carriage.rail_height / 2),
                    (travel + carriage.pedestal_size, carriage.rail_width, carriage.rail_height),
                )
            ],
        )
    )
    pedestal_height = height - carriage.rail_height - arm.base_height
    parts.append(
        _link(
            "carriage",
            mass=carriage.mass,
            padding=padding,
            shapes=[
                _BoxShape(
                    (0.0, 0.0, carriage.rail_height + pedestal_height / 2),
                    (carriage.pedestal_size, carriage.pedestal_size, pedestal_height),
                )
            ],
        )
    )
    parts.append(
        _joint(
            TRACK_JOINT,
            "prismatic",
            "track",
            "carriage",
            axis=(1.0, 0.0, 0.0),
            limits=(0.0, travel, model.track.max_speed, 2000.0),
        )
    )
    parts.append(
        _link(
            "base_link",
            mass=arm.base_mass,
            padding=padding,
            shapes=[
                _BoxShape(
                    (0.0, 0.0, -arm.base_height / 2),
                    (2 * arm.base_radius, 2 * arm.base_radius, arm.base_height),
                )
            ],
        )
    )
    parts.append(
        _joint(
            "carriage_to_base",
            "fixed",
            "carriage",
            "base_link",
            xyz=(0.0, 0.0, height),
            rpy=(0.0, 0.0, model.mount.yaw),
        )
    )
    r = arm.link_radii
    link_shapes: list[list[_Shape]] = [
        # shoulder: the pan column, then the lift motor housing along joint 2's axis (link −y)
        [
            _Capsule((0.0, 0.0, 0.0), (0.0, 0.0, dh.d[0]), r[0]),
            _Capsule((0.0, 0.06, dh.d[0]), (0.0, -0.06, dh.d[0]), r[0]),
        ],
        [_Capsule((0.0, 0.0, 0.0), (dh.a[1], 0.0, 0.0), r[1])],  # upper arm
        [_Capsule((0.0, 0.0, 0.0), (dh.a[2], 0.0, 0.0), r[2])],  # forearm
        [_Capsule((0.0, 0.0, 0.0), (0.0, 0.0, dh.d[3]), r[3])],  # wrist 1 (lumped axis offsets)
        [_Capsule((0.0, 0.0, 0.0), (0.0, 0.0, dh.d[4]), r[4])],  # wrist 2
        [_Capsule((0.0, 0.0, 0.0), (0.0, 0.0, dh.d[5] - r[5]), r[5])],  # wrist 3 up to the flange
    ]
    parents = ("base_link", *LINK_NAMES[2:7])
    for i, joint in enumerate(ARM_JOINTS):
        child = LINK_NAMES[2 + i]
        parts.append(_link(child, mass=arm.link_masses[i], shapes=link_shapes[i], padding=padding))
        xyz = (0.0, 0.0, 0.0) if i == 0 else (dh.a[i - 1], 0.0, dh.d[i - 1])
        rpy = (0.0, 0.0, 0.0) if i == 0 else (dh.alpha[i - 1], 0.0, 0.0)
        parts.append(
            _joint(
                joint,
                "revolute",
                parents[i],
                child,
                xyz=xyz,
                rpy=rpy,
                limits=(arm.lower[i], arm.upper[i], arm.max_velocity[i], 330.0 if i < 2 else 54.0),
            )
        )
    palm_z = gripper.palm_offset + gripper.palm_size[2] / 2
    body_start = 0.03
    tool_shapes: list[_Shape] = [
        _Capsule((0.0, 0.0, 0.0), (0.0, 0.0, gripper.palm_offset - 0.01), 0.04),  # adapter
        _BoxShape((0.0, 0.0, palm_z), gripper.palm_size),
        _Capsule(
            (0.0, body_start + tool.body_radius, tool.height),
            (0.0, body_start + tool.body_length, tool.height),
            tool.body_radius,
        ),
        _Capsule(
            (0.0, body_start + tool.body_length, tool.height),
            (0.0, tool.tip_distance - tool.bit_radius, tool.height),
            tool.bit_radius,
        ),
    ]
    parts.append(_link("tool0", mass=gripper.mass + tool.mass, shapes=tool_shapes, padding=padding))
    parts.append(_joint("flange", "fixed", "wrist_3_link", "tool0", xyz=(0.0, 0.0, dh.d[5])))
    fx, fy, fz = gripper.finger_size
    finger_centre_z = gripper.finger_top + fz / 2
    for name, joint, sign in (
        ("finger_left", FINGER_JOINTS[0], 1.0),
        ("finger_right", FINGER_JOINTS[1], -1.0),
    ):
        parts.append(
            _link(
                name,
                mass=0.1,
                shapes=[_BoxShape((sign * fx / 2, 0.0, finger_centre_z), (fx, fy, fz))],
                padding=padding,
            )
        )
        parts.append(
            _joint(
                joint,
                "prismatic",
                "tool0",
                name,
                axis=(sign, 0.0, 0.0),
                limits=(0.0, gripper.max_opening / 2, gripper.finger_speed, 100.0),
            )
        )
    parts.append(_link("gripper_tcp", mass=0.0, shapes=[], padding=padding))
    parts.append(
        _joint(
            "gripper_tcp_joint", "fixed", "tool0", "gripper_tcp", xyz=(0.0, 0.0, gripper.tcp_depth)
        )
    )
    parts.append(_link("screwdriver_tcp", mass=0.0, shapes=[], padding=padding))
    parts.append(
        _joint(
            "screwdriver_tcp_joint",
            "fixed",
            "tool0",
            "screwdriver_tcp",
            xyz=(0.0, tool.tip_distance, tool.height),
            rpy=(-math.pi / 2, 0.0, 0.0),
        )
    )
    parts.append("</robot>")
    return "\n".join(parts) + "\n"


def _link(name: str, *, mass: float, shapes: list[_Shape], padding: float) -> str:
    lines = [f"  <link name={quoteattr(name)}>", _inertial(mass, shapes)]
    for shape in shapes:
        origin, geometry = _geometry(shape, 0.0)
        lines.append(f"    <visual>{origin}<geometry>{geometry}</geometry></visual>")
        origin, geometry = _geometry(shape, padding)
        lines.append(f"    <collision>{origin}<geometry>{geometry}</geometry></collision>")
    lines.append("  </link>")
    return "\n".join(lines)


def _joint(
    name: str,
    kind: str,
    parent: str,
    child: str,
    *,
    xyz: tuple[float, float, float] = (0.0, 0.0, 0.0),
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0),
    axis: tuple[float, float, float] = (0.0, 0.0, 1.0),
    limits: tuple[float, float, float, float] | None = None,
) -> str:
    lines = [
        f"  <joint name={quoteattr(name)} type={quoteattr(kind)}>",
        f"    <parent link={quoteattr(parent)}/><child link={quoteattr(child)}/>",
        f'    <origin xyz="{_fmt(xyz)}" rpy="{_fmt(rpy)}"/>',
    ]
    if kind != "fixed":
        lines.append(f'    <axis xyz="{_fmt(axis)}"/>')
    if limits is not None:
        low, high, velocity, effort = limits
        lines.append(
            f'    <limit lower="{low:.9g}" upper="{high:.9g}" velocity="{velocity:.9g}" '
            f'effort="{effort:.9g}"/>'
        )
    lines.append("  </joint>")
    return "\n".join(lines)


def _geometry(shape: _Shape, padding: float) -> tuple[str, str]:
    if isinstance(shape, _BoxShape):
        size = tuple(s + 2 * padding for s in shape.size)
        return f'<origin xyz="{_fmt(shape.centre)}"/>', f'<box size="{_fmt(size)}"/>'
    start, end = np.array(shape.start), np.array(shape.end)
    centre = (start + end) / 2
    length = float(np.linalg.norm(end - start))
    rpy = _rpy_z_to(end - start) if length > 0 else (0.0, 0.0, 0.0)
    origin = f'<origin xyz="{_fmt(tuple(centre))}" rpy="{_fmt(rpy)}"/>'
    radius = shape.radius + padding
    return origin, f'<capsule radius="{radius:.9g}" length="{length:.9g}"/>'


def _inertial(mass: float, shapes: list[_Shape]) -> str:
    """Return a plausible inertial block: a solid cylinder (or box) around the first shape."""
    if not shapes or mass <= 0.0:
        # Frames without geometry (tool points) and the fixed rail: a token inertia keeps PyBullet
        # from substituting 1 kg and warning.
        return (
            f'    <inertial><mass value="{max(mass, 1e-3):.9g}"/>'
            '<inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>'
        )
    shape = shapes[0]
    if isinstance(shape, _BoxShape):
        x, y, z = shape.size
        ixx, iyy, izz = (
            mass * (y * y + z * z) / 12,
            mass * (x * x + z * z) / 12,
            mass * (x * x + y * y) / 12,
        )
        origin = f'<origin xyz="{_fmt(shape.centre)}"/>'
    else:
        start, end = np.array(shape.start), np.array(shape.end)
        length = float(np.linalg.norm(end - start))
        radius = shape.radius
        ixx = iyy = mass * (3 * radius * radius + length * length) / 12
        izz = mass * radius * radius / 2
        rpy = _rpy_z_to(end - start) if length > 0 else (0.0, 0.0, 0.0)
        origin = f'<origin xyz="{_fmt(tuple((start + end) / 2))}" rpy="{_fmt(rpy)}"/>'
    return (
        f'    <inertial>{origin}<mass value="{mass:.9g}"/>'
        f'<inertia ixx="{ixx:.9g}" ixy="0" ixz="0" iyy="{iyy:.9g}" iyz="0" izz="{izz:.9g}"/>'
        "</inertial>"
    )


def _rpy_z_to(direction: FloatArray) -> tuple[float, float, float]:
    """Return roll-pitch-yaw that turns the local z axis onto `direction` (3,)."""
    x, y, z = (float(v) for v in direction / np.linalg.norm(direction))
    # Rz(yaw)·Ry(pitch) applied to z gives (cos yaw sin pitch, sin yaw sin pitch, cos pitch).
    pitch = math.acos(max(-1.0, min(1.0, z)))
    yaw = math.atan2(y, x) if math.hypot(x, y) > 1e-12 else 0.0
    return (0.0, pitch, yaw)


def _fmt(values: tuple[float, ...]) -> str:
    return " ".join(f"{v:.9g}" for v in values)
