"""Where the tools go: grasp, place, nut and bracket poses computed from the layout.

Every target is offered in several tool yaws (the gripper is symmetric under a half turn, the
screwdriver under any turn about its spindle); the skill layer keeps the ones it can reach
without collision. Poses are (4, 4) in the cell frame with the tool's z axis pointing down.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from robot.errors import LayoutError
from robot.scene.layout import Container, Position, StationLayout, Vector3, Workpiece
from robot.scene.robot_model import GripperSpec
from robot.scene.world import HeldPiece
from robot.skills.ik import tool_down_pose

FloatArray = NDArray[np.float64]

_QUARTER_TURNS = (0.0, math.pi / 2, math.pi, -math.pi / 2)


@dataclass(frozen=True, slots=True)
class ToolTarget:
    """A tool pose (4, 4) and, for grasps, the gripper opening (m) it needs beforehand."""

    pose: FloatArray
    opening: float | None = None


def support_point(place: Position | Container) -> Vector3:
    """Return the centre (m) of the surface pieces rest on at `place`."""
    p = place.pose.position
    return Vector3(p.x, p.y, place.support_height)


def rest_point(position: Position, workpiece: Workpiece) -> Vector3:
    """Return the centre (m) of the rest surface of `workpiece`'s pallet at `position`."""
    if workpiece.rest_offset is None:
        raise LayoutError(f"the {workpiece.name} pallet has no rest (Workpiece.rest_offset)")
    return position.pose.transform_point(workpiece.rest_offset)


def _surface(layout: StationLayout, location: str, workpiece: Workpiece, rest: bool) -> Vector3:
    if rest:
        return rest_point(layout.position(location), workpiece)
    return support_point(layout.place(location))


def grasp_targets(
    layout: StationLayout,
    location: str,
    workpiece: Workpiece,
    gripper: GripperSpec,
    *,
    rest: bool = False,
) -> list[ToolTarget]:
    """Return gripper poses that grasp `workpiece` resting at `location` (or its rest), 4 yaws."""
    place = layout.place(location)
    surface = _surface(layout, location, workpiece, rest)
    offset = _rotate(workpiece.grasp_offset, place.pose.yaw)
    point = np.array([surface.x + offset.x, surface.y + offset.y, surface.z + offset.z])
    size = workpiece.shape.size
    targets = []
    for turn in _QUARTER_TURNS:
        # Fingers close along the tool x axis: across the piece's x for 0 and π, its y otherwise.
        across = size.x if abs(math.sin(turn)) < 0.5 else size.y
        opening = across + gripper.clearance
        if opening <= gripper.max_opening:
            targets.append(ToolTarget(tool_down_pose(point, place.pose.yaw + turn), opening))
    return targets


def place_targets(
    layout: StationLayout,
    location: str,
    workpiece: Workpiece,
    held: HeldPiece,
    *,
    rest: bool = False,
) -> list[ToolTarget]:
    """Return gripper poses that set the held piece down at `location` or on its rest.

    Both half-turns of the piece are offered.
    """
    place = layout.place(location)
    surface = _surface(layout, location, workpiece, rest)
    centre = np.array([surface.x, surface.y, surface.z + workpiece.shape.size.z / 2])
    piece_to_tcp = np.linalg.inv(held.transform())
    targets = []
    for turn in (0.0, math.pi):
        piece = np.eye(4)
        piece[:3, :3] = _rot_z(place.pose.yaw + turn)
        piece[:3, 3] = centre
        targets.append(ToolTarget(piece @ piece_to_tcp))
    return targets


def nut_targets(
    layout: StationLayout, location: str, workpiece: Workpiece, *, yaws: int = 8
) -> list[ToolTarget]:
    """Return screwdriver poses with the bit tip on the pallet's nut, spindle down."""
    place = layout.position(location)
    nut = place.pose.transform_point(workpiece.screw_point)
    point = np.array(nut.as_tuple())
    return [ToolTarget(tool_down_pose(point, 2 * math.pi * k / yaws)) for k in range(yaws)]


def bracket_targets(
    layout: StationLayout, location: str, workpiece: Workpiece
) -> list[ToolTarget] | None:
    """Return closed-gripper poses at the locking bracket, or None if the type has none."""
    if workpiece.bracket_point is None:
        return None
    place = layout.position(location)
    point = np.array(place.pose.transform_point(workpiece.bracket_point).as_tuple())
    return [
        ToolTarget(tool_down_pose(point, place.pose.yaw + turn), 0.0) for turn in _QUARTER_TURNS
    ]


def seat_targets(
    layout: StationLayout, location: str, workpiece: Workpiece, gripper: GripperSpec, *, gap: float
) -> list[ToolTarget]:
    """Return closed-gripper poses with the fingertips `gap` (m) above the piece's top."""
    place = layout.place(location)
    surface = support_point(place)
    z = surface.z + workpiece.shape.size.z + gripper.tip_below_tcp + gap
    point = np.array([surface.x, surface.y, z])
    return [
        ToolTarget(tool_down_pose(point, place.pose.yaw + turn), 0.0) for turn in _QUARTER_TURNS
    ]


def bracket_stroke(layout: StationLayout, location: str, workpiece: Workpiece) -> FloatArray:
    """Return the bracket push stroke (3,) in the cell frame (zero if the type has none)."""
    if workpiece.bracket_push is None:
        return np.zeros(3)
    place = layout.position(location)
    return np.array(_rotate(workpiece.bracket_push, place.pose.yaw).as_tuple())


def approach_vector(place: Position | Container) -> FloatArray:
    """Return the approach offset (3,) of a place, in the cell frame."""
    return np.array(place.approach_offset.as_tuple())


def held_piece_for(tcp_pose: FloatArray, piece_pose: FloatArray, workpiece: str) -> HeldPiece:
    """Return the held piece for a grasp: the piece pose in the TCP frame, both (4, 4)."""
    relative = np.linalg.inv(tcp_pose) @ piece_pose
    return HeldPiece(workpiece, tuple(float(v) for v in relative.flatten()))


def _rotate(v: Vector3, yaw: float) -> Vector3:
    c, s = math.cos(yaw), math.sin(yaw)
    return Vector3(c * v.x - s * v.y, s * v.x + c * v.y, v.z)


def _rot_z(angle: float) -> FloatArray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
