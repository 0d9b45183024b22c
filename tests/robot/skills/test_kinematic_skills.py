"""Targets from the layout, track IK candidates and straight moves, against the DH model."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robot.scene.layout import StationLayout
from robot.scene.robot_model import RobotModel
from robot.scene.world import CellWorld, HeldPiece
from robot.skills.ik import ik_candidates, preferred_track_position, tool_down_pose, tool_pose_at
from robot.skills.straight import straight_path
from robot.skills.targets import grasp_targets, nut_targets, place_targets


def test_grasp_points_sit_at_the_grasp_offset_above_the_support(
    layout: StationLayout, model: RobotModel
) -> None:
    piece = layout.workpiece("1122")
    targets = grasp_targets(layout, "P1", piece, model.gripper)
    assert len(targets) == 4
    for target in targets:
        assert target.pose[:3, 3] == pytest.approx((1.10, 0.85, 0.87 + 0.07 + 0.02))
        assert target.pose[:3, 2] == pytest.approx((0.0, 0.0, -1.0))  # tool pointing down
    openings = sorted({round(t.opening or 0, 4) for t in targets})
    assert openings == [pytest.approx(0.10 + model.gripper.clearance)]
    in_box = grasp_targets(layout, "picking_box", layout.workpiece("1121"), model.gripper)
    assert in_box[0].pose[2, 3] == pytest.approx(0.76 + 0.04 + 0.02)
    # 1121 is 16 cm long: wider than the jaw opens, so only the two grasps across its 10 cm remain.
    assert len(in_box) == 2
    assert {round(t.opening or 0, 3) for t in in_box} == {round(0.10 + 0.012, 3)}


def test_nut_targets_put_the_bit_on_the_screw_point(layout: StationLayout) -> None:
    targets = nut_targets(layout, "P2", layout.workpiece("0218"))
    assert len(targets) == 8
    assert all(t.pose[:3, 3] == pytest.approx((1.90 + 0.15, 0.85, 0.87)) for t in targets)


def test_place_targets_reproduce_the_resting_pose(layout: StationLayout) -> None:
    piece = layout.workpiece("1121")
    relative = np.diag([1.0, -1.0, -1.0, 1.0])
    relative[2, 3] = 0.02
    held = HeldPiece("1121", tuple(relative.flatten()))
    for target in place_targets(layout, "P2", piece, held):
        resting = target.pose @ held.transform()
        assert resting[:3, 3] == pytest.approx((1.90, 0.85, 0.87 + 0.04))
        assert abs(resting[2, 2]) == pytest.approx(1.0)


def test_every_ik_candidate_reaches_the_pose_within_limits(model: RobotModel) -> None:
    pose = tool_down_pose(np.array([1.10, 0.85, 1.26]), 0.3)
    current = np.r_[1.0, model.preferred_posture()]
    candidates = ik_candidates(model, pose, model.gripper_tcp(), current=current)
    assert len(candidates) > 20  # many branches at many carriage positions
    assert np.all(candidates >= model.lower - 1e-9) and np.all(candidates <= model.upper + 1e-9)
    for q in candidates:
        assert tool_pose_at(model, q, model.gripper_tcp()) == pytest.approx(pose, abs=1e-6)
    # Best first: the first is closer to the preferred configuration than the last.
    preferred = np.r_[preferred_track_position(model, 1.10), model.preferred_posture()]
    speeds = model.max_velocity
    first, last = (
        np.linalg.norm((c - preferred) / speeds) for c in (candidates[0], candidates[-1])
    )
    assert first < last
    held = ik_candidates(model, pose, model.gripper_tcp(), current=current, track_position=0.9)
    assert len(held) >= 1 and np.all(held[:, 0] == 0.9)


def test_straight_moves_follow_the_line_and_refuse_collisions(
    world: CellWorld, model: RobotModel
) -> None:
    pose = tool_down_pose(np.array([1.10, 0.85, 1.26]), 0.0)
    q = ik_candidates(model, pose, model.gripper_tcp(), current=world.configuration)[0]
    down = straight_path(model, world, q, np.array([0.0, 0.0, -0.25]), model.gripper_tcp())
    assert down is not None and len(down) == 26
    tips = np.array([tool_pose_at(model, c, model.gripper_tcp())[:3, 3] for c in down])
    assert np.max(np.abs(tips[:, :2] - [1.10, 0.85])) < 1e-6
    assert tips[-1][2] == pytest.approx(1.01)
    assert np.all(down[:, 0] == q[0])  # the carriage holds still
    assert (
        straight_path(model, world, q, np.array([0.0, 0.0, -0.45]), model.gripper_tcp()) is None
    )  # into the pallet
    assert world.configuration == pytest.approx(np.r_[0.0, model.preferred_posture()])  # restored
    assert math.isfinite(float(np.sum(down)))
