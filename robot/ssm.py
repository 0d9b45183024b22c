"""The speed-and-separation monitoring API the robot layer uses, in one place.

The law, the sensor and the monitor belong to `robot.safety` (written separately). This module is
the thin adapter the rest of `robot` imports, so that the planner's human-aware cost and the
500 Hz controller use one implementation with one parameter set. Until `robot.safety` is merged it
holds a provisional implementation of exactly the API we call:

- `SSMParameters()` (defaults C 0.15 m, a_s 2.5 m/s², T_r 0.15 s, v_h 1.6 m/s),
- `speed_override(separation_m, approach_speed_mps, params) -> float` (Eqs. 5–6),
- `SeparationSensor(client, robot_body, robot_links, human_body).measure(joint_velocities)`,
- `SpeedMonitor(params).update(now_s, measurement | None) -> float` and `.report_overrun(now_s)`.

When `robot.safety` lands, replace the body of this module by imports from it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pybullet as pb
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
Point = tuple[float, float, float]


@dataclass(frozen=True)
class SSMParameters:
    """ISO/TS 15066 SSM parameters (SI units); the same set for planner cost and controller."""

    intrusion_distance_m: float = 0.15  # C
    max_deceleration_mps2: float = 2.5  # a_s
    reaction_time_s: float = 0.15  # T_r
    human_speed_mps: float = 1.6  # v_h
    stale_after_s: float = 0.05
    ramp_up_per_s: float = 2.0

    @property
    def zero_speed_separation_m(self) -> float:
        """Return S0 = C + v_h·T_r, where v_max of Eq. (6) reaches zero."""
        return self.intrusion_distance_m + self.human_speed_mps * self.reaction_time_s


def max_relative_speed(separation_m: float, params: SSMParameters) -> float:
    """Return v_max (m/s) of Eq. (6) for separation S (m); zero at and below S0; 0 for NaN."""
    if not math.isfinite(separation_m):
        return 0.0
    excess = separation_m - params.zero_speed_separation_m
    if excess <= 0.0:
        return 0.0
    a_s, t_r, v_h = params.max_deceleration_mps2, params.reaction_time_s, params.human_speed_mps
    radicand = (
        v_h * v_h + (a_s * t_r) ** 2 - 2.0 * a_s * (params.intrusion_distance_m - separation_m)
    )
    # 2 a_s (S − S0) / (√… + a_s T_r + v_h) is Eq. (6) without cancellation near S0.
    return 2.0 * a_s * excess / (math.sqrt(max(radicand, 0.0)) + a_s * t_r + v_h)


def speed_override(separation_m: float, approach_speed_mps: float, params: SSMParameters) -> float:
    """Return s = min(v_max / v_rh, 1) in [0, 1] (Eq. 5); S ≤ C or any NaN gives 0."""
    if not (math.isfinite(separation_m) and math.isfinite(approach_speed_mps)):
        return 0.0
    if separation_m <= params.intrusion_distance_m:
        return 0.0
    if approach_speed_mps <= 0.0:
        return 1.0
    ratio = max_relative_speed(separation_m, params) / approach_speed_mps
    return min(ratio, 1.0) if ratio > 0.0 else 0.0


@dataclass(frozen=True)
class SeparationMeasurement:
    """Shortest robot–worker distance (m) and how fast the robot's witness point closes it (m/s)."""

    distance_m: float
    approach_speed_mps: float
    robot_point: Point
    human_point: Point
    robot_link: int
    human_part: int
    time_s: float
    robot_point_speed_mps: float | None = None


class SeparationSensor:
    """Closest points between the robot's link geometry and the worker's capsules, plus Jacobian."""

    def __init__(
        self,
        client: int,
        robot_body: int,
        robot_links: Sequence[int],
        human_body: int,
        *,
        max_distance_m: float = 10.0,
    ) -> None:
        self._client = client
        self._robot = robot_body
        self._links = set(robot_links)
        self._human = human_body
        self._max_distance = max_distance_m
        self._movable = [
            i
            for i in range(pb.getNumJoints(robot_body, physicsClientId=client))
            if pb.getJointInfo(robot_body, i, physicsClientId=client)[2] != pb.JOINT_FIXED
        ]

    def measure(
        self, joint_velocities: Sequence[float], *, now_s: float = 0.0
    ) -> SeparationMeasurement:
        """Return the separation for the current robot state and nominal joint velocities.

        `joint_velocities` has one entry per movable joint of the robot body, in PyBullet order.
        """
        points = pb.getClosestPoints(
            self._robot, self._human, self._max_distance, physicsClientId=self._client
        )
        best = None
        for point in points:
            if point[3] in self._links and (best is None or point[8] < best[8]):
                best = point
        if best is None:
            return SeparationMeasurement(math.inf, 0.0, (0, 0, 0), (0, 0, 0), -1, -1, now_s)
        robot_point = np.array(best[5])
        human_point = np.array(best[6])
        link = int(best[3])
        velocity = self._point_velocity(link, robot_point, joint_velocities)
        direction = human_point - robot_point
        norm = float(np.linalg.norm(direction))
        if norm > 1e-9:
            approach = float(velocity @ direction) / norm
        else:
            # Touching or overlapping: any motion counts as approaching.
            approach = float(np.linalg.norm(velocity))
        return SeparationMeasurement(
            distance_m=float(best[8]),
            approach_speed_mps=approach,
            robot_point=(float(robot_point[0]), float(robot_point[1]), float(robot_point[2])),
            human_point=(float(human_point[0]), float(human_point[1]), float(human_point[2])),
            robot_link=link,
            human_part=int(best[4]),
            time_s=now_s,
            robot_point_speed_mps=float(np.linalg.norm(velocity)),
        )

    def _point_velocity(
        self, link: int, point: FloatArray, joint_velocities: Sequence[float]
    ) -> FloatArray:
        if link < 0:
            return np.zeros(3)
        client = self._client
        state = pb.getLinkState(
            self._robot, link, computeForwardKinematics=True, physicsClientId=client
        )
        inverse_position, inverse_orientation = pb.invertTransform(state[4], state[5])
        local, _ = pb.multiplyTransforms(
            inverse_position, inverse_orientation, point.tolist(), (0, 0, 0, 1)
        )
        positions = [
            pb.getJointState(self._robot, j, physicsClientId=client)[0] for j in self._movable
        ]
        zeros = [0.0] * len(positions)
        linear, _ = pb.calculateJacobian(
            self._robot, link, list(local), positions, zeros, zeros, physicsClientId=client
        )
        return np.asarray(linear) @ np.asarray(joint_velocities, dtype=np.float64)


class SpeedMonitor:
    """Fail-safe monitor: starts stopped, stale/missing data or an overrun give 0, ramps up."""

    def __init__(self, params: SSMParameters) -> None:
        self._params = params
        self._override = 0.0
        self._last_time: float | None = None

    @property
    def params(self) -> SSMParameters:
        """Return the parameters applied."""
        return self._params

    def update(self, now_s: float, measurement: SeparationMeasurement | None) -> float:
        """Return the override for the tick at `now_s` (s)."""
        if measurement is None or now_s - measurement.time_s > self._params.stale_after_s:
            target = 0.0
        else:
            target = speed_override(
                measurement.distance_m, measurement.approach_speed_mps, self._params
            )
        if self._last_time is None or now_s < self._last_time:
            override = 0.0
        else:
            ceiling = self._override + self._params.ramp_up_per_s * (now_s - self._last_time)
            override = min(target, ceiling, 1.0)
        self._override = max(override, 0.0)
        self._last_time = now_s
        return self._override

    def report_overrun(self, now_s: float) -> None:
        """Record a tick overrun at `now_s`: the override drops to 0 at once."""
        self._override = 0.0
        self._last_time = now_s
