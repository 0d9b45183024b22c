"""The robot as data: a UR10e (published DH, limits, masses) on a linear track with its auxiliaries.

The joint vector everywhere in the robot layer is (track metres, θ1…θ6 radians): 7 values, track
first. The end effector carries a parallel-jaw gripper (two prismatic fingers closing along the
flange x axis) and a screwdriver whose spindle points along the flange y axis, so the robot turns
its wrist to use one or the other; each has its own tool point (TCP).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from robot.kinematics.ur import UR10E_DH, DHParameters
from robot.scene.layout import LinearTrack, RobotMount

FloatArray = NDArray[np.float64]

_DEG = math.pi / 180.0


@dataclass(frozen=True, slots=True)
class ArmSpec:
    """A six-joint UR arm: DH geometry, limits (rad), speeds (rad/s), masses (kg), radii (m)."""

    name: str
    dh: DHParameters
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    max_velocity: tuple[float, ...]
    max_acceleration: tuple[float, ...]  # assumed: UR does not publish joint accelerations
    link_masses: tuple[float, ...]  # shoulder, upper arm, forearm, wrist 1, wrist 2, wrist 3
    link_radii: tuple[float, ...]  # capsule radius per link, same order
    base_mass: float
    base_radius: float
    base_height: float


#: UR10e: DH and masses from Universal Robots' published data (UR ROS2 description, BSD-3);
#: ±360° on every joint except the elbow, limited to ±180° as UR's own description does for
#: planning; 120°/s base and shoulder, 180°/s elsewhere.
UR10E = ArmSpec(
    name="ur10e",
    dh=UR10E_DH,
    lower=(-2 * math.pi, -2 * math.pi, -math.pi, -2 * math.pi, -2 * math.pi, -2 * math.pi),
    upper=(2 * math.pi, 2 * math.pi, math.pi, 2 * math.pi, 2 * math.pi, 2 * math.pi),
    max_velocity=(120 * _DEG, 120 * _DEG, 180 * _DEG, 180 * _DEG, 180 * _DEG, 180 * _DEG),
    max_acceleration=(3.0, 3.0, 3.0, 5.0, 5.0, 5.0),
    link_masses=(7.369, 13.051, 3.989, 2.1, 1.98, 0.615),
    link_radii=(0.075, 0.065, 0.055, 0.05, 0.05, 0.045),
    base_mass=4.0,
    base_radius=0.09,
    base_height=0.06,
)


@dataclass(frozen=True, slots=True)
class GripperSpec:
    """A parallel jaw on the flange: palm, two fingers along flange x, TCP between the tips."""

    palm_size: tuple[float, float, float] = (0.16, 0.06, 0.04)  # metres
    palm_offset: float = 0.03  # flange → palm top (adapter plate), metres
    finger_size: tuple[float, float, float] = (0.012, 0.03, 0.09)  # x thickness, y width, z length
    max_opening: float = 0.14  # metres between the inner finger faces
    tcp_depth: float = 0.14  # flange → grasp point along flange z, metres
    clearance: float = 0.012  # metres added to the piece width when opening for a grasp
    finger_speed: float = 0.1  # m/s per finger
    mass: float = 1.0  # kg

    @property
    def finger_top(self) -> float:
        """Return the z (flange frame, metres) where the fingers leave the palm."""
        return self.palm_offset + self.palm_size[2]

    @property
    def tip_below_tcp(self) -> float:
        """Return how far (m) the fingertips reach beyond the grasp point."""
        return self.finger_top + self.finger_size[2] - self.tcp_depth


@dataclass(frozen=True, slots=True)
class ScrewdriverSpec:
    """A power screwdriver on the palm, spindle along flange +y; its TCP is the bit tip."""

    body_radius: float = 0.025
    body_length: float = 0.16  # metres, from the palm side along +y
    bit_radius: float = 0.006
    bit_length: float = 0.04
    height: float = 0.05  # spindle axis z in the flange frame, metres
    mass: float = 1.2  # kg
    screw_time_s: float = 2.0  # tightening or loosening one nut

    @property
    def tip_distance(self) -> float:
        """Return the bit tip's distance from the flange axis (metres)."""
        return 0.03 + self.body_length + self.bit_length


@dataclass(frozen=True, slots=True)
class CarriageSpec:
    """The rail and the pedestal that carries the arm (collision boxes)."""

    rail_width: float = 0.30
    rail_height: float = 0.10
    pedestal_size: float = 0.28
    mass: float = 40.0


@dataclass(frozen=True, slots=True)
class RobotModel:
    """A UR arm on a linear track with a gripper and a screwdriver."""

    track: LinearTrack
    mount: RobotMount
    arm: ArmSpec = UR10E
    gripper: GripperSpec = GripperSpec()
    screwdriver: ScrewdriverSpec = ScrewdriverSpec()
    carriage: CarriageSpec = CarriageSpec()

    @property
    def dof(self) -> int:
        """Return 7: the track and six arm joints."""
        return 7

    @property
    def lower(self) -> FloatArray:
        """Return the (7,) lower limits: track metres, then radians."""
        return np.array([0.0, *self.arm.lower])

    @property
    def upper(self) -> FloatArray:
        """Return the (7,) upper limits: track metres, then radians."""
        return np.array([self.track.travel, *self.arm.upper])

    @property
    def max_velocity(self) -> FloatArray:
        """Return the (7,) speed limits: m/s for the track, rad/s for the joints."""
        return np.array([self.track.max_speed, *self.arm.max_velocity])

    @property
    def max_acceleration(self) -> FloatArray:
        """Return the (7,) acceleration limits: m/s² for the track, rad/s² for the joints."""
        return np.array([self.track.max_acceleration, *self.arm.max_acceleration])

    def base_transform(self, track_position: float) -> FloatArray:
        """Return the (4, 4) cell→arm-base transform with the carriage at `track_position` (m)."""
        yaw = self.track.yaw
        c, s = math.cos(yaw), math.sin(yaw)
        origin = np.array(self.track.start.as_tuple())
        transform = np.eye(4)
        total = yaw + self.mount.yaw
        transform[:3, :3] = _rot_z(total)
        transform[:3, 3] = origin + track_position * np.array([c, s, 0.0])
        transform[2, 3] += self.mount.height
        return transform

    def gripper_tcp(self) -> FloatArray:
        """Return the (4, 4) flange→grasp-point transform (z along the fingers)."""
        tcp = np.eye(4)
        tcp[2, 3] = self.gripper.tcp_depth
        return tcp

    def screwdriver_tcp(self) -> FloatArray:
        """Return the (4, 4) flange→bit-tip transform (its z along the spindle, flange +y)."""
        tcp = np.eye(4)
        tcp[:3, :3] = _rot_x(-math.pi / 2)
        tcp[:3, 3] = (0.0, self.screwdriver.tip_distance, self.screwdriver.height)
        return tcp

    def preferred_posture(self) -> FloatArray:
        """Return the (6,) arm posture (radians) IK prefers: elbow up, tool down, toward +y."""
        # Shoulder pan points the arm at the table (+y, given the DH arm lies along −x at θ1 = 0),
        # shoulder lifted, elbow bent up, wrist pointing the tool down.
        return np.array([-math.pi / 2, -math.pi / 2, math.pi / 2, -math.pi / 2, -math.pi / 2, 0.0])


def _rot_z(angle: float) -> FloatArray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _rot_x(angle: float) -> FloatArray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
