"""The worker avatar: its capsules, its pose, and the timed paths of human tasks."""

from __future__ import annotations

import itertools
import math

import pybullet as pb
import pytest

from robot.errors import LayoutError
from robot.scene.avatar import (
    AvatarKeyframe,
    AvatarPath,
    AvatarPose,
    avatar_motion_for,
    reach_pose,
    scripted_walk,
)
from robot.scene.layout import HumanTask, StationLayout, Vector3
from robot.scene.world import CellWorld


def _hand(world: CellWorld, arm_link: int) -> tuple[float, float, float]:
    """Return the fingertip end of an arm capsule (its frame z points from hand to shoulder)."""
    assert world.avatar is not None
    state = pb.getLinkState(
        world.avatar.body, arm_link, computeForwardKinematics=True, physicsClientId=world.sim.client
    )
    rotation = pb.getMatrixFromQuaternion(state[5])
    length = world.avatar.geometry.arm_length
    down = (-rotation[2] * length, -rotation[5] * length, -rotation[8] * length)
    return (state[4][0] + down[0], state[4][1] + down[1], state[4][2] + down[2])


def test_the_avatar_is_made_of_capsules(world: CellWorld) -> None:
    assert world.avatar is not None
    body, client = world.avatar.body, world.sim.client
    for link in world.avatar.link_indices:
        shapes = pb.getCollisionShapeData(body, link, physicsClientId=client)
        assert shapes and shapes[0][2] == pb.GEOM_CAPSULE


def test_a_reach_pose_puts_the_hands_on_the_target(world: CellWorld, layout: StationLayout) -> None:
    assert world.avatar is not None
    target = Vector3(1.10, 0.95, 0.97)  # above P1, reached from the lane
    pose = reach_pose(1.10, layout.worker_lane.y, target, world.avatar.geometry)
    assert pose.lean > 0.0 and pose.arm_pitch > 0.5
    world.set_avatar(pose)
    for arm in (2, 3):
        hand = _hand(world, arm)
        assert math.dist((1.10, hand[1], hand[2]), target.as_tuple()) < 0.05
        assert abs(hand[0] - 1.10) < 0.25  # left and right hands either side of the target


def test_the_avatar_faces_the_table_from_the_lane(world: CellWorld, layout: StationLayout) -> None:
    world.set_avatar(AvatarPose(x=1.5, y=layout.worker_lane.y, arm_pitch=math.pi / 2))
    hand = _hand(world, 2)
    assert hand[1] < layout.worker_lane.y - 0.4  # arms straight out point toward the table (−y)


def test_a_human_task_walks_reaches_and_works(layout: StationLayout) -> None:
    task = HumanTask("pickplace_p0p3", locations=("P0", "P3"), duration_s=12.0)
    start = AvatarPose(x=1.5, y=layout.worker_lane.y)
    path = avatar_motion_for(task, layout, start=start, start_time=5.0)
    assert path.start_time == 5.0
    assert path.end_time == pytest.approx(17.0)
    assert path.pose_at(5.0) == start
    # Walking speed is the lane's: 1.2 m to P0 takes 1 s.
    at_p0 = path.pose_at(6.0)
    assert at_p0.x == pytest.approx(0.30) and at_p0.lean == 0.0
    assert max(path.speed_at(t / 10) for t in range(50, 170)) == pytest.approx(
        layout.worker_lane.walking_speed
    )
    assert any(
        path.pose_at(t / 10).arm_pitch > 0.5 and abs(path.pose_at(t / 10).x - 0.30) < 1e-9
        for t in range(60, 90)
    )
    assert path.pose_at(20.0).x == pytest.approx(2.70)  # ends standing at P3


def test_a_worker_standing_back_walks_up_to_the_table_never_faster_than_walking(
    layout: StationLayout,
) -> None:
    lane = layout.worker_lane
    task = HumanTask("pickplace_p0p3", locations=("P0", "P3"), duration_s=12.0)
    at_p0 = avatar_motion_for(task, layout).pose_at(0.0)
    back = AvatarPose(x=at_p0.x, y=lane.y + 0.8)  # stepped back, right in front of P0
    path = avatar_motion_for(task, layout, start=back, start_time=5.0)
    frames = path.keyframes
    for before, after in itertools.pairwise(frames):
        step = math.hypot(after.pose.x - before.pose.x, after.pose.y - before.pose.y)
        assert step <= lane.walking_speed * (after.t - before.t) + 1e-9, (before, after)
    assert path.pose_at(5.0) == back and path.end_time == pytest.approx(17.0)


def test_scripted_walks_and_path_validation() -> None:
    walk = scripted_walk([(0.0, 1.5), (3.0, 1.5), (3.0, 0.9)], speed=1.5)
    assert walk.end_time == pytest.approx(2.4)
    assert walk.pose_at(1.0).x == pytest.approx(1.5)
    assert walk.shifted(1.0).pose_at(2.0).x == pytest.approx(1.5)
    with pytest.raises(LayoutError, match="time order"):
        AvatarPath((AvatarKeyframe(1.0, AvatarPose(0, 0)), AvatarKeyframe(0.5, AvatarPose(1, 0))))
    with pytest.raises(LayoutError, match="positive"):
        scripted_walk([(0.0, 0.0), (1.0, 0.0)], speed=0.0)
    with pytest.raises(LayoutError, match="no location"):
        avatar_motion_for(HumanTask("idle", locations=(), duration_s=1.0), None)  # type: ignore[arg-type]
