"""The worker avatar: capsules for legs, torso, head and arms that walk the lane and reach in.

The avatar is a PyBullet multibody: the legs are the base, the torso leans about the hip (joint
about the avatar's x axis), the head is fixed to the torso and each arm swings at its shoulder.
It walks along the worker's side of the table (the layout's `WorkerLane`) and reaches into
positions; `avatar_motion_for` turns a human task into a timed path of poses.
"""

from __future__ import annotations

import bisect
import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import pybullet as pb

from robot.errors import LayoutError
from robot.scene.layout import Container, HumanTask, Position, StationLayout, Vector3
from robot.scene.simulation import Simulation

_HIP = 0.90  # metres above the floor
_SHOULDER_ABOVE_HIP = 0.50
_SHOULDER_HALF_WIDTH = 0.21
_MAX_LEAN = math.radians(35.0)


@dataclass(frozen=True, slots=True)
class AvatarGeometry:
    """Capsule sizes of the avatar (metres)."""

    leg_radius: float = 0.14
    torso_radius: float = 0.17
    head_radius: float = 0.11
    arm_radius: float = 0.05
    arm_length: float = 0.62  # shoulder to fingertips


@dataclass(frozen=True, slots=True)
class AvatarPose:
    """Where the avatar stands (m), where it faces (yaw, rad), its lean and arm swing (rad)."""

    x: float
    y: float
    yaw: float = -math.pi / 2  # facing −y: from the worker's lane toward the table and track
    lean: float = 0.0  # forward torso pitch about the hip
    arm_pitch: float = 0.0  # 0 hanging down, π/2 straight forward


@dataclass(frozen=True, slots=True)
class AvatarKeyframe:
    """The avatar's pose at time `t` (seconds)."""

    t: float
    pose: AvatarPose


@dataclass(frozen=True, slots=True)
class AvatarPath:
    """A timed path of avatar poses, linearly interpolated between keyframes."""

    keyframes: tuple[AvatarKeyframe, ...]

    def __post_init__(self) -> None:
        if not self.keyframes:
            raise LayoutError("an avatar path needs at least one keyframe")
        times = [k.t for k in self.keyframes]
        if any(b < a for a, b in itertools.pairwise(times)):
            raise LayoutError("avatar keyframes must be in time order")

    @property
    def start_time(self) -> float:
        """Return the time (s) of the first keyframe."""
        return self.keyframes[0].t

    @property
    def end_time(self) -> float:
        """Return the time (s) of the last keyframe."""
        return self.keyframes[-1].t

    def pose_at(self, t: float) -> AvatarPose:
        """Return the pose at time `t` (s); before the start and after the end it holds still."""
        frames = self.keyframes
        if t <= frames[0].t:
            return frames[0].pose
        if t >= frames[-1].t:
            return frames[-1].pose
        index = bisect.bisect_right([k.t for k in frames], t)
        before, after = frames[index - 1], frames[index]
        span = after.t - before.t
        w = 0.0 if span <= 0.0 else (t - before.t) / span
        a, b = before.pose, after.pose
        return AvatarPose(
            x=a.x + w * (b.x - a.x),
            y=a.y + w * (b.y - a.y),
            yaw=a.yaw + w * _angle_difference(b.yaw, a.yaw),
            lean=a.lean + w * (b.lean - a.lean),
            arm_pitch=a.arm_pitch + w * (b.arm_pitch - a.arm_pitch),
        )

    def speed_at(self, t: float) -> float:
        """Return the walking speed (m/s, horizontal) at time `t` (s)."""
        frames = self.keyframes
        if t <= frames[0].t or t >= frames[-1].t:
            return 0.0
        index = bisect.bisect_right([k.t for k in frames], t)
        before, after = frames[index - 1], frames[index]
        span = after.t - before.t
        if span <= 0.0:
            return 0.0
        return math.hypot(after.pose.x - before.pose.x, after.pose.y - before.pose.y) / span

    def shifted(self, offset_s: float) -> AvatarPath:
        """Return the same path starting `offset_s` seconds later."""
        return AvatarPath(tuple(AvatarKeyframe(k.t + offset_s, k.pose) for k in self.keyframes))


class AvatarBody:
    """The avatar's PyBullet body in one simulation."""

    def __init__(self, sim: Simulation, *, geometry: AvatarGeometry | None = None) -> None:
        self._sim = sim
        self.geometry = geometry or AvatarGeometry()
        self.body = _create_avatar(sim, self.geometry)
        self.pose = AvatarPose(x=0.0, y=0.0)

    @property
    def link_indices(self) -> tuple[int, ...]:
        """Return the avatar's link indices for distance queries (base −1 included)."""
        return (-1, 0, 1, 2, 3)

    def set_pose(self, pose: AvatarPose) -> None:
        """Move the avatar to `pose`."""
        client = self._sim.client
        # The avatar faces its local +y; turn it so that +y points along `pose.yaw`.
        self._sim.set_yaw_pose(self.body, (pose.x, pose.y, 0.0), pose.yaw - math.pi / 2)
        # Joint order: torso lean, head (fixed), left arm, right arm.
        pb.resetJointState(self.body, 0, pose.lean, physicsClientId=client)
        pb.resetJointState(self.body, 2, pose.arm_pitch, physicsClientId=client)
        pb.resetJointState(self.body, 3, pose.arm_pitch, physicsClientId=client)
        self.pose = pose


def reach_pose(x: float, y: float, target: Vector3, geometry: AvatarGeometry) -> AvatarPose:
    """Return a pose standing at (x, y) that points both hands at `target` (lean, then arms)."""
    horizontal = math.hypot(target.x - x, target.y - y)
    yaw = math.atan2(target.y - y, target.x - x)
    best = AvatarPose(x=x, y=y, yaw=yaw)
    best_error = math.inf
    # Lean as little as needed: scan lean angles, aim the arm at the target, keep the best reach.
    for step in range(36):
        lean = _MAX_LEAN * step / 35
        shoulder_forward = _SHOULDER_ABOVE_HIP * math.sin(lean)
        shoulder_z = _HIP + _SHOULDER_ABOVE_HIP * math.cos(lean)
        dx = horizontal - shoulder_forward
        dz = target.z - shoulder_z
        distance = math.hypot(dx, dz)
        # The arm's world angle from hanging is pitch − lean (the lean tips it backward).
        pitch = math.atan2(dx, -dz) + lean
        error = abs(distance - geometry.arm_length)
        if distance <= geometry.arm_length:
            return AvatarPose(x=x, y=y, yaw=yaw, lean=lean, arm_pitch=pitch)
        if error < best_error:
            best, best_error = AvatarPose(x=x, y=y, yaw=yaw, lean=lean, arm_pitch=pitch), error
    return best


def avatar_motion_for(
    task: HumanTask,
    layout: StationLayout,
    *,
    start: AvatarPose | None = None,
    start_time: float = 0.0,
    geometry: AvatarGeometry | None = None,
) -> AvatarPath:
    """Return the timed path of a worker doing `task`: walk to each location, reach in, work.

    The worker walks the lane at its walking speed; whatever time the task's duration leaves
    after walking is split evenly into reaching and working at each location.
    """
    if not task.locations:
        raise LayoutError(f"human task {task.function!r} names no location to work at")
    geometry = geometry or AvatarGeometry()
    lane = layout.worker_lane
    targets = [_work_point(layout.place(name)) for name in task.locations]
    current = start or AvatarPose(x=min(max(targets[0].x, lane.x_min), lane.x_max), y=lane.y)
    walk_time = 0.0
    previous = (current.x, current.y)
    for target in targets:
        x = _lane_x(target, lane.x_min, lane.x_max)
        # the whole step counts, into the lane too: a worker standing back from the table at the
        # right x still walks up to it (a path that jumped there let her teleport at the robot)
        walk_time += math.hypot(x - previous[0], lane.y - previous[1]) / lane.walking_speed
        previous = (x, lane.y)
    work_time = max(task.duration_s - walk_time, 0.0) / len(targets)
    reach_time = min(0.6, work_time / 3)
    frames = [AvatarKeyframe(start_time, current)]
    t = start_time
    for target in targets:
        x = _lane_x(target, lane.x_min, lane.x_max)
        stand = AvatarPose(x=x, y=lane.y)
        t += math.hypot(x - frames[-1].pose.x, lane.y - frames[-1].pose.y) / lane.walking_speed
        frames.append(AvatarKeyframe(t, stand))
        reach = reach_pose(x, lane.y, target, geometry)
        t += reach_time
        frames.append(AvatarKeyframe(t, reach))
        t += max(work_time - 2 * reach_time, 0.0)
        frames.append(AvatarKeyframe(t, reach))
        t += reach_time
        frames.append(AvatarKeyframe(t, stand))
    return AvatarPath(tuple(frames))


def scripted_walk(
    waypoints: Sequence[tuple[float, float]], *, speed: float, start_time: float = 0.0
) -> AvatarPath:
    """Return a path walking through (x, y) waypoints (m) at `speed` (m/s), facing the table."""
    if speed <= 0.0:
        raise LayoutError(f"walking speed must be positive, got {speed} m/s")
    frames = [AvatarKeyframe(start_time, AvatarPose(x=waypoints[0][0], y=waypoints[0][1]))]
    t = start_time
    for (x0, y0), (x1, y1) in itertools.pairwise(waypoints):
        t += math.hypot(x1 - x0, y1 - y0) / speed
        frames.append(AvatarKeyframe(t, AvatarPose(x=x1, y=y1)))
    return AvatarPath(tuple(frames))


def _work_point(place: Position | Container) -> Vector3:
    """Return where hands go: the centre of the piece's resting surface, 10 cm above."""
    p = place.pose.position
    return Vector3(p.x, p.y, place.support_height + 0.10)


def _lane_x(target: Vector3, low: float, high: float) -> float:
    return min(max(target.x, low), high)


def _angle_difference(a: float, b: float) -> float:
    return (a - b + math.pi) % (2 * math.pi) - math.pi


def _create_avatar(sim: Simulation, geometry: AvatarGeometry) -> int:
    client = sim.client
    skin = [0.95, 0.75, 0.55, 1.0]
    cloth = [0.20, 0.35, 0.75, 1.0]

    def capsule(radius: float, length: float, rgba: list[float], z: float) -> tuple[int, int]:
        # A capsule along the link's z axis, its centre `z` metres from the link origin.
        collision = pb.createCollisionShape(
            pb.GEOM_CAPSULE,
            radius=radius,
            height=length,
            collisionFramePosition=[0.0, 0.0, z],
            physicsClientId=client,
        )
        # Drawn as a cylinder with two spheres: TinyRenderer tessellates capsules very coarsely.
        visual = pb.createVisualShapeArray(
            shapeTypes=[pb.GEOM_CYLINDER, pb.GEOM_SPHERE, pb.GEOM_SPHERE],
            radii=[radius, radius, radius],
            lengths=[length, 0.0, 0.0],
            rgbaColors=[rgba, rgba, rgba],
            visualFramePositions=[
                [0.0, 0.0, z],
                [0.0, 0.0, z - length / 2],
                [0.0, 0.0, z + length / 2],
            ],
            physicsClientId=client,
        )
        return collision, visual

    leg_length = _HIP - 2 * geometry.leg_radius
    legs = capsule(geometry.leg_radius, max(leg_length, 0.01), cloth, _HIP / 2)
    torso_top = _SHOULDER_ABOVE_HIP + 0.05
    torso_length = torso_top - 2 * geometry.torso_radius
    torso = capsule(geometry.torso_radius, max(torso_length, 0.01), cloth, torso_top / 2)
    head = capsule(geometry.head_radius, 0.04, skin, 0.0)
    arm_length = geometry.arm_length - 2 * geometry.arm_radius
    arm = capsule(geometry.arm_radius, arm_length, skin, -geometry.arm_length / 2)
    identity = [0.0, 0.0, 0.0, 1.0]
    # Avatar frame: x to its right, y forward (it faces +y before the base yaw), z up.
    body = pb.createMultiBody(
        baseMass=0.0,
        baseCollisionShapeIndex=legs[0],
        baseVisualShapeIndex=legs[1],
        basePosition=[0.0, 0.0, 0.0],
        baseInertialFramePosition=[0.0, 0.0, 0.0],
        baseInertialFrameOrientation=identity,
        linkMasses=[30.0, 5.0, 4.0, 4.0],
        linkCollisionShapeIndices=[torso[0], head[0], arm[0], arm[0]],
        linkVisualShapeIndices=[torso[1], head[1], arm[1], arm[1]],
        linkPositions=[
            [0.0, 0.0, _HIP],
            [0.0, 0.0, _SHOULDER_ABOVE_HIP + 0.05 + geometry.head_radius + 0.04],
            [-_SHOULDER_HALF_WIDTH, 0.0, _SHOULDER_ABOVE_HIP],
            [_SHOULDER_HALF_WIDTH, 0.0, _SHOULDER_ABOVE_HIP],
        ],
        linkOrientations=[identity] * 4,
        linkInertialFramePositions=[[0.0, 0.0, 0.0]] * 4,
        linkInertialFrameOrientations=[identity] * 4,
        linkParentIndices=[0, 1, 1, 1],
        linkJointTypes=[pb.JOINT_REVOLUTE, pb.JOINT_FIXED, pb.JOINT_REVOLUTE, pb.JOINT_REVOLUTE],
        # Lean about −x tips the torso toward +y (forward); arms about +x swing forward.
        linkJointAxis=[[-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [1.0, 0.0, 0.0]],
        physicsClientId=client,
    )
    if body < 0:
        raise LayoutError("PyBullet refused to create the worker avatar")
    return int(body)
