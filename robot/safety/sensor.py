"""Separation between the robot's link geometry and the worker's capsules, from PyBullet.

Distances are between collision GEOMETRY (PyBullet closest points), not between link frame
origins: the middle of a long link is as visible as its ends. The approach speed is that of the
robot's witness point: from the link's twist (one batched call) when the sensor sets the joint
state itself, from the link Jacobian at that point otherwise.
"""

from __future__ import annotations

import math
import operator
from collections.abc import Sequence
from typing import Any

import pybullet

from robot.safety.errors import SeparationSensorError
from robot.safety.law import speed_override
from robot.safety.measurement import Point, SeparationMeasurement
from robot.safety.parameters import SSMParameters

#: Radius of the second closest-point query made when nothing is within max_range_m, so that a
#: far worker is still measured (never reported as missing, which would stop the robot).
_FAR_RANGE_M = 1.0e4
_MOVABLE_JOINTS = (pybullet.JOINT_REVOLUTE, pybullet.JOINT_PRISMATIC)
_IDENTITY = (0.0, 0.0, 0.0, 1.0)
#: One row of pybullet.getClosestPoints or getLinkStates (untyped in PyBullet).
_ClosestRow = tuple[Any, ...]
#: A watched link's closest pair: distance [m], approach speed [m/s], point speed [m/s], the row.
_Pair = tuple[float, float, float, _ClosestRow]


class SeparationSensor:
    """Measures, per robot link, the closest point to the worker and its approach speed.

    `robot_links` are the PyBullet link indices watched (-1 is the base, assumed fixed). Joint
    vectors passed to `measure` cover the robot's movable (revolute and prismatic) joints in
    joint-index order, as PyBullet's Jacobian expects. With `set_robot_state` (the default), each
    call first puts the robot at the given joint positions and velocities (kinematic playback);
    without it, the caller guarantees that the body already is at those positions. `params`
    decides which pair `measure` reports: the one that limits the speed most; pass the monitor's.
    """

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
        if not pybullet.isConnected(physicsClientId=client_id):
            raise SeparationSensorError(
                f"PyBullet client {client_id} is not connected; pass the id returned by "
                "pybullet.connect() of the scene that holds the robot and the worker."
            )
        if not (math.isfinite(max_range_m) and max_range_m > 0.0):
            raise SeparationSensorError(
                f"max_range_m = {max_range_m!r}: the closest-point query radius must be a finite "
                "distance > 0 m."
            )
        if robot_body == human_body:
            raise SeparationSensorError(
                f"robot_body and human_body are both body {robot_body}; pass the worker avatar's "
                "body id as human_body."
            )
        num_joints = _num_joints(client_id, robot_body, "robot_body")
        _num_joints(client_id, human_body, "human_body")
        links = tuple(robot_links)
        if not links:
            raise SeparationSensorError(
                f"robot_links is empty for robot body {robot_body}: list the link indices whose "
                "geometry must keep its distance to the worker."
            )
        invalid = [link for link in links if not -1 <= link < num_joints]
        if invalid or len(set(links)) != len(links):
            raise SeparationSensorError(
                f"robot_links {list(links)} of robot body {robot_body}: each index must be unique "
                f"and within -1..{num_joints - 1} (-1 is the base)."
            )
        self._client = client_id
        self._robot = robot_body
        self._human = human_body
        self._links = links
        self._link_set = frozenset(links)
        self._max_range_m = max_range_m
        self._params = params if params is not None else SSMParameters()
        self._set_state = set_robot_state
        self._movable = _movable_joints(client_id, robot_body, num_joints)
        self._moving_links = [link for link in links if link != -1]

    @property
    def degrees_of_freedom(self) -> int:
        """Return the length of the joint vectors `measure` expects."""
        return len(self._movable)

    @property
    def robot_links(self) -> tuple[int, ...]:
        """Return the watched robot link indices."""
        return self._links

    def measure(
        self, joint_positions: Sequence[float], joint_velocities: Sequence[float], time_s: float
    ) -> SeparationMeasurement | None:
        """Return the governing pair at `time_s` [s], or None when the worker cannot be measured.

        `joint_positions` [rad or m] and `joint_velocities` [rad/s or m/s], shape (dof,), are the
        robot's state on its *nominal* trajectory: the velocities before speed scaling, so that
        s·v_rh is the commanded approach speed. The governing pair is the (link, worker part) pair
        with the lowest speed override under the sensor's `params`; among equal ones, the closest.
        """
        pairs = self._checked_pairs(joint_positions, joint_velocities)
        if not pairs:
            return None
        params, intrusion = self._params, self._params.intrusion_distance_m
        governing, lowest = pairs[0], math.inf
        for pair in pairs:  # closest first, so the first of equal overrides is the closest
            distance, approach, speed, _ = pair
            if -math.inf < approach <= 0.0 and intrusion < distance < math.inf:
                s = 1.0  # the law's rule for a point that does not approach, without the call
            else:
                s = speed_override(distance, approach, params, robot_point_speed_mps=speed)
            if s < lowest:
                governing, lowest = pair, s
                if s <= 0.0:
                    break  # nothing farther can govern a stop at a closer pair
        return _measurement(governing, time_s)

    def measure_links(
        self, joint_positions: Sequence[float], joint_velocities: Sequence[float], time_s: float
    ) -> tuple[SeparationMeasurement, ...]:
        """Return one measurement per watched link (its closest worker part), closest first.

        Arguments as `measure`. Empty when the worker cannot be measured (non-finite joint
        values, a body missing from the simulation, a worker without collision geometry).
        """
        pairs = self._checked_pairs(joint_positions, joint_velocities)
        return tuple(_measurement(pair, time_s) for pair in pairs)

    def _checked_pairs(
        self, joint_positions: Sequence[float], joint_velocities: Sequence[float]
    ) -> list[_Pair]:
        q = [float(x) for x in joint_positions]
        dq = [float(x) for x in joint_velocities]
        dof = len(self._movable)
        if len(q) != dof or len(dq) != dof:
            raise SeparationSensorError(
                f"robot body {self._robot} has {dof} movable joints (indices {list(self._movable)})"
                f" but got {len(q)} positions and {len(dq)} velocities; pass one value per "
                "revolute or prismatic joint, in joint-index order."
            )
        if not all(math.isfinite(x) for x in q) or not all(math.isfinite(x) for x in dq):
            return []
        try:
            return self._pairs(q, dq)
        except pybullet.error:
            # The simulation lost a body or the connection: the worker is unobserved, which the
            # monitor turns into a stop.
            return []

    def _pairs(self, q: list[float], dq: list[float]) -> list[_Pair]:
        client, robot = self._client, self._robot
        if self._set_state and q:
            pybullet.resetJointStatesMultiDof(
                robot,
                self._movable,
                targetValues=[[x] for x in q],
                targetVelocities=[[x] for x in dq],
                physicsClientId=client,
            )
        closest = self._closest_rows(self._max_range_m) or self._closest_rows(_FAR_RANGE_M)
        twists = self._link_twists() if self._set_state and closest else {}
        zeros = [0.0] * len(q)
        pairs: list[_Pair] = []
        for link, row in closest.items():
            if link == -1 or not q:
                vx = vy = vz = 0.0  # a fixed base
            elif twists:
                vx, vy, vz = _point_velocity_from_twist(twists[link], row[5])
            else:
                vx, vy, vz = self._point_velocity_from_jacobian(link, row[5], q, dq, zeros)
            nx, ny, nz = row[7]  # contactNormalOnB: from the worker (B) toward the robot (A)
            approach = -(vx * nx + vy * ny + vz * nz)
            pairs.append((row[8], approach, math.sqrt(vx * vx + vy * vy + vz * vz), row))
        pairs.sort(key=_distance_of_pair)
        return pairs

    def _link_twists(self) -> dict[int, _ClosestRow]:
        # One call for every watched link; valid because the joint velocities were just set to
        # the nominal ones. Items 0, 6, 7: centre of mass, its linear velocity, angular velocity.
        moving = self._moving_links
        if not moving:
            return {}
        states = pybullet.getLinkStates(
            self._robot,
            moving,
            computeLinkVelocity=1,
            computeForwardKinematics=1,
            physicsClientId=self._client,
        )
        return dict(zip(moving, states, strict=True))

    def _closest_rows(self, distance_m: float) -> dict[int, _ClosestRow]:
        rows = pybullet.getClosestPoints(
            self._robot, self._human, distance_m, physicsClientId=self._client
        )
        watched = self._link_set
        best: dict[int, _ClosestRow] = {}
        for row in rows or ():
            link = row[3]
            if link in watched and (link not in best or row[8] < best[link][8]):
                best[link] = row
        return best

    def _point_velocity_from_jacobian(
        self, link: int, point: Point, q: list[float], dq: list[float], zeros: list[float]
    ) -> tuple[float, float, float]:
        state = pybullet.getLinkState(
            self._robot, link, computeForwardKinematics=1, physicsClientId=self._client
        )
        # calculateJacobian takes the point in the URDF link frame (items 4-5 of the link
        # state), not in the centre-of-mass frame its documentation speaks of: checked against
        # finite differences in tests/robot/safety/test_sensor.py.
        inv_pos, inv_orn = pybullet.invertTransform(state[4], state[5])
        local, _ = pybullet.multiplyTransforms(inv_pos, inv_orn, point, _IDENTITY)
        linear, _ = pybullet.calculateJacobian(
            self._robot, link, local, q, dq, zeros, physicsClientId=self._client
        )
        vx, vy, vz = (sum(map(operator.mul, row, dq)) for row in linear)
        return (vx, vy, vz)


def _distance_of_pair(pair: _Pair) -> float:
    return pair[0]


def _measurement(pair: _Pair, time_s: float) -> SeparationMeasurement:
    distance, approach, speed, row = pair
    return SeparationMeasurement(
        distance_m=distance,
        approach_speed_mps=approach,
        robot_point=row[5],
        human_point=row[6],
        robot_link=row[3],
        human_part=row[4],
        time_s=time_s,
        robot_point_speed_mps=speed,
    )


def _point_velocity_from_twist(state: _ClosestRow, point: Point) -> tuple[float, float, float]:
    """Return v_com + ω × (point − com) [m/s] from a getLinkStates row with velocities."""
    cx, cy, cz = state[0]
    vx, vy, vz = state[6]
    wx, wy, wz = state[7]
    rx, ry, rz = point[0] - cx, point[1] - cy, point[2] - cz
    return (vx + wy * rz - wz * ry, vy + wz * rx - wx * rz, vz + wx * ry - wy * rx)


def _num_joints(client_id: int, body: int, role: str) -> int:
    try:
        pybullet.getBodyInfo(body, physicsClientId=client_id)  # raises for an unknown body
        return int(pybullet.getNumJoints(body, physicsClientId=client_id))
    except pybullet.error as exc:
        raise SeparationSensorError(
            f"{role} {body} is not a body of PyBullet client {client_id} ({exc}); pass the id "
            "returned by loadURDF/createMultiBody."
        ) from exc


def _movable_joints(client_id: int, body: int, num_joints: int) -> tuple[int, ...]:
    movable = []
    for joint in range(num_joints):
        info = pybullet.getJointInfo(body, joint, physicsClientId=client_id)
        kind = info[2]
        if kind in _MOVABLE_JOINTS:
            movable.append(joint)
        elif kind != pybullet.JOINT_FIXED:
            raise SeparationSensorError(
                f"joint {joint} ({info[1].decode()}) of robot body {body} is spherical or planar; "
                "the separation sensor supports revolute, prismatic and fixed joints only."
            )
    return tuple(movable)
