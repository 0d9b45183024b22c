"""The speed-and-separation monitoring API the robot layer uses, in one place.

The law, the sensor and the monitor belong to `robot.safety` (written separately, branch `ssm`).
This module is the thin adapter the rest of `robot` imports, so that the planner's human-aware
cost and the 500 Hz controller use one implementation with one parameter set. Until
`robot.safety` is merged it holds a provisional implementation with exactly the signatures of
`robot.safety` that we call:

- `SSMParameters()` (C 0.15 m, a_s 2.5 m/s², T_r 0.15 s, v_h 1.6 m/s, stale 0.05 s, ramp 2 /s),
- `speed_override(separation_m, approach_speed_mps, params, *, robot_point_speed_mps=None)`,
- `SeparationMeasurement(distance_m, approach_speed_mps, robot_point, human_point, robot_link,
  human_part, time_s, robot_point_speed_mps=None)`,
- `SeparationSensor(client_id, robot_body, robot_links, human_body, *, max_range_m, params,
  set_robot_state).measure(joint_positions, joint_velocities, time_s) -> measurement | None`,
- `SpeedMonitor(params).update(now_s, measurement | measurements | None) -> float`,
  `.report_overrun(now_s)`.

When `robot.safety` lands, replace the body of this module by
`from robot.safety import SSMParameters, SeparationMeasurement, SeparationSensor, SpeedMonitor,
speed_override` (the provisional law ignores `robot_point_speed_mps`; robot.safety uses it).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import pybullet as pb

Point = tuple[float, float, float]

_FAR_RANGE_M = 1.0e4
_IDENTITY = (0.0, 0.0, 0.0, 1.0)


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


def speed_override(
    separation_m: float,
    approach_speed_mps: float,
    params: SSMParameters,
    *,
    robot_point_speed_mps: float | None = None,
) -> float:
    """Return s = min(v_max / v_rh, 1) in [0, 1] (Eq. 5); S ≤ C or any NaN gives 0."""
    del robot_point_speed_mps  # the provisional law is the paper's head-on form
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
    """Shortest robot–worker distance (m) and how fast the robot's witness point closes it."""

    distance_m: float
    approach_speed_mps: float
    robot_point: Point
    human_point: Point
    robot_link: int
    human_part: int
    time_s: float
    robot_point_speed_mps: float | None = None


class SeparationSensor:
    """Closest points between the robot's link geometry and the worker's capsules, with Jacobian."""

    def __init__(
        self,
        client_id: int,
        robot_body: int,
        robot_links: Sequence[int],
        human_body: int,
        *,
        max_range_m: float = 3.0,
        params: SSMParameters | None = None,
        set_robot_state: bool = True,
    ) -> None:
        self._client = client_id
        self._robot = robot_body
        self._links = frozenset(robot_links)
        self._human = human_body
        self._range = max_range_m
        self._params = params or SSMParameters()
        self._set_state = set_robot_state
        self._movable = [
            i
            for i in range(pb.getNumJoints(robot_body, physicsClientId=client_id))
            if pb.getJointInfo(robot_body, i, physicsClientId=client_id)[2] != pb.JOINT_FIXED
        ]

    def measure(
        self, joint_positions: Sequence[float], joint_velocities: Sequence[float], time_s: float
    ) -> SeparationMeasurement | None:
        """Return the pair that limits the speed most, or None if the worker cannot be measured."""
        q = [float(v) for v in joint_positions]
        dq = [float(v) for v in joint_velocities]
        if not all(math.isfinite(v) for v in (*q, *dq)):
            return None
        if self._set_state:
            pb.resetJointStatesMultiDof(
                self._robot,
                self._movable,
                targetValues=[[v] for v in q],
                targetVelocities=[[v] for v in dq],
                physicsClientId=self._client,
            )
        rows = self._closest(self._range) or self._closest(_FAR_RANGE_M)
        moving = sorted({int(r[3]) for r in rows if int(r[3]) >= 0})
        twists: dict[int, tuple[Any, ...]] = {}
        if self._set_state and moving:
            # One batched call: valid because the nominal joint velocities were just set.
            states = pb.getLinkStates(
                self._robot,
                moving,
                computeLinkVelocity=1,
                computeForwardKinematics=1,
                physicsClientId=self._client,
            )
            twists = dict(zip(moving, states, strict=True))
        best: SeparationMeasurement | None = None
        lowest = math.inf
        for row in sorted(rows, key=lambda r: float(r[8])):
            link = int(row[3])
            if link < 0:
                velocity = (0.0, 0.0, 0.0)
            elif twists:
                velocity = _twist_velocity(twists[link], row[5])
            else:
                velocity = self._point_velocity(link, row[5], q, dq)
            normal = row[7]  # from the worker (B) toward the robot (A)
            approach = -sum(v * n for v, n in zip(velocity, normal, strict=True))
            speed = math.sqrt(sum(v * v for v in velocity))
            s = speed_override(float(row[8]), approach, self._params)
            if s < lowest:
                lowest = s
                best = SeparationMeasurement(
                    float(row[8]), approach, row[5], row[6], link, int(row[4]), time_s, speed
                )
                if s <= 0.0:
                    break
        return best

    def _closest(self, distance: float) -> list[tuple[Any, ...]]:
        rows = pb.getClosestPoints(self._robot, self._human, distance, physicsClientId=self._client)
        best: dict[int, tuple[Any, ...]] = {}
        for row in rows or ():
            link = row[3]
            if link in self._links and (link not in best or row[8] < best[link][8]):
                best[link] = row
        return list(best.values())

    def _point_velocity(
        self, link: int, point: Point, q: list[float], dq: list[float]
    ) -> tuple[float, float, float]:
        if link < 0:
            return (0.0, 0.0, 0.0)
        state = pb.getLinkState(
            self._robot, link, computeForwardKinematics=True, physicsClientId=self._client
        )
        inverse_position, inverse_orientation = pb.invertTransform(state[4], state[5])
        local, _ = pb.multiplyTransforms(inverse_position, inverse_orientation, point, _IDENTITY)
        zeros = [0.0] * len(q)
        linear, _ = pb.calculateJacobian(
            self._robot, link, list(local), q, zeros, zeros, physicsClientId=self._client
        )
        vx, vy, vz = (sum(a * b for a, b in zip(row, dq, strict=True)) for row in linear)
        return (vx, vy, vz)


def _twist_velocity(state: tuple[Any, ...], point: Point) -> tuple[float, float, float]:
    """Return v_com + ω × (point − com) (m/s) from a getLinkStates row with velocities."""
    cx, cy, cz = state[0]
    vx, vy, vz = state[6]
    wx, wy, wz = state[7]
    rx, ry, rz = point[0] - cx, point[1] - cy, point[2] - cz
    return (vx + wy * rz - wz * ry, vy + wz * rx - wx * rz, vz + wx * ry - wy * rx)


class SpeedMonitor:
    """Fail-safe monitor: starts stopped; missing or stale data and overruns give 0; ramps up."""

    def __init__(self, params: SSMParameters) -> None:
        self._params = params
        self._override = 0.0
        self._last_time: float | None = None

    @property
    def params(self) -> SSMParameters:
        """Return the parameters applied."""
        return self._params

    @property
    def override(self) -> float:
        """Return the override of the last tick."""
        return self._override

    def update(
        self,
        now_s: float,
        measurement: SeparationMeasurement | Sequence[SeparationMeasurement] | None,
    ) -> float:
        """Return the override for the tick at `now_s` (s); several pairs: the lowest wins."""
        if measurement is None:
            pairs: Sequence[SeparationMeasurement] = ()
        elif isinstance(measurement, SeparationMeasurement):
            pairs = (measurement,)
        else:
            pairs = measurement
        if not pairs or any(now_s - m.time_s > self._params.stale_after_s for m in pairs):
            target = 0.0
        else:
            target = min(
                speed_override(m.distance_m, m.approach_speed_mps, self._params) for m in pairs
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
