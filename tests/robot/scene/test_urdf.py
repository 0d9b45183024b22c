"""The generated UR10e-on-track URDF: DH forward kinematics, limits, capsules, masses, padding."""

from __future__ import annotations

import math

import numpy as np
import pybullet as pb
import pytest

from robot.kinematics.ur import forward_kinematics
from robot.scene.layout import StationLayout
from robot.scene.robot_model import UR10E, RobotModel
from robot.scene.simulation import Simulation
from robot.scene.urdf import ARM_JOINTS, robot_urdf
from robot.scene.world import CellWorld, WorldSpec


def test_pybullet_forward_kinematics_equals_the_dh_equations(world: CellWorld) -> None:
    model = world.model
    rng = np.random.default_rng(7)
    tool0 = world.link_index["tool0"]
    for _ in range(50):
        q = np.r_[rng.uniform(0.0, 3.0), rng.uniform(-math.pi, math.pi, 6)]
        world.set_configuration(q)
        expected = model.base_transform(q[0]) @ forward_kinematics(model.arm.dh, q[1:])
        # PyBullet stores link frames in single precision.
        assert world.link_transform(tool0) == pytest.approx(expected, abs=2e-5)


def test_tool_points_sit_where_the_model_says(world: CellWorld) -> None:
    q = np.r_[1.2, world.model.preferred_posture()]
    world.set_configuration(q)
    flange = world.link_transform(world.link_index["tool0"])
    assert world.link_transform(world.gripper_tcp_link) == pytest.approx(
        flange @ world.model.gripper_tcp(), abs=2e-5
    )
    assert world.link_transform(world.screwdriver_tcp_link) == pytest.approx(
        flange @ world.model.screwdriver_tcp(), abs=2e-5
    )


def test_joint_limits_and_speeds_are_ur10e_data(world: CellWorld) -> None:
    client, robot = world.sim.client, world.robot
    track = pb.getJointInfo(robot, world.joint_indices[0], physicsClientId=client)
    assert track[2] == pb.JOINT_PRISMATIC
    assert (track[8], track[9], track[11]) == pytest.approx((0.0, 3.0, 1.0))
    for i, name in enumerate(ARM_JOINTS):
        info = pb.getJointInfo(robot, world.joint_indices[1 + i], physicsClientId=client)
        assert info[1].decode() == name
        assert info[2] == pb.JOINT_REVOLUTE
        limit = math.pi if name == "elbow_joint" else 2 * math.pi
        assert (info[8], info[9]) == pytest.approx((-limit, limit))
        speed = math.radians(120 if i < 2 else 180)
        assert info[11] == pytest.approx(speed)


def test_links_are_native_capsules_with_plausible_masses(world: CellWorld) -> None:
    client, robot = world.sim.client, world.robot
    for name, mass in zip(
        ("shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link"),
        UR10E.link_masses,
        strict=False,
    ):
        link = world.link_index[name]
        shapes = pb.getCollisionShapeData(robot, link, physicsClientId=client)
        assert shapes and all(shape[2] == pb.GEOM_CAPSULE for shape in shapes)
        assert pb.getDynamicsInfo(robot, link, physicsClientId=client)[0] == pytest.approx(mass)
    total = sum(
        pb.getDynamicsInfo(robot, world.link_index[n], physicsClientId=client)[0]
        for n in (
            "base_link",
            "shoulder_link",
            "upper_arm_link",
            "forearm_link",
            "wrist_1_link",
            "wrist_2_link",
            "wrist_3_link",
        )
    )
    assert 30.0 < total < 36.0  # UR10e: 33.5 kg


def test_padding_inflates_collision_shapes_only(layout: StationLayout) -> None:
    model = RobotModel(track=layout.track, mount=layout.mount)
    plain, padded = robot_urdf(model), robot_urdf(model, padding=0.01)
    with Simulation() as sim:
        a = sim.load_urdf_text(plain)
        b = sim.load_urdf_text(padded)
        link = 3  # upper arm
        radius_a = pb.getCollisionShapeData(a, link, physicsClientId=sim.client)[0][3][1]
        radius_b = pb.getCollisionShapeData(b, link, physicsClientId=sim.client)[0][3][1]
        assert radius_b - radius_a == pytest.approx(0.01)
        visual_a = pb.getVisualShapeData(a, physicsClientId=sim.client)
        visual_b = pb.getVisualShapeData(b, physicsClientId=sim.client)
        assert [v[3] for v in visual_a] == [v[3] for v in visual_b]


def test_padded_world_keeps_its_padding_out_of_the_separation(layout: StationLayout) -> None:
    model = RobotModel(track=layout.track, mount=layout.mount)
    with Simulation() as a, Simulation() as b:
        plain = CellWorld(a, WorldSpec(layout, model))
        padded = CellWorld(b, WorldSpec(layout, model, padding=0.02))
        # Equal up to box corners (a padded box is not rounded like a true offset surface).
        assert padded.separation() == pytest.approx(plain.separation(), abs=1e-3)
