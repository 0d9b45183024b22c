"""SeparationSensor on a small real PyBullet scene: geometry distances, Jacobian approach speeds."""

from __future__ import annotations

import math
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pybullet
import pytest

from robot.safety import (
    SeparationMeasurement,
    SeparationSensor,
    SeparationSensorError,
    SpeedMonitor,
    SSMParameters,
    speed_override,
)
from tests.robot.safety.scene import (
    BASE_HEIGHT,
    LINK_RADIUS,
    PLANAR_ARM,
    TORSO_RADIUS,
    TRACK_ARM,
    add_worker,
    load_arm,
    move_worker,
    set_joints,
)

PARAMS = SSMParameters()  # C 0.15 m, S0 0.39 m
H = BASE_HEIGHT


@pytest.fixture
def client() -> Iterator[int]:
    cid = pybullet.connect(pybullet.DIRECT)
    yield cid
    if pybullet.isConnected(physicsClientId=cid):
        pybullet.disconnect(physicsClientId=cid)


def planar_scene(client: int, tmp_path: Path, worker_xy: tuple[float, float]) -> tuple[int, int]:
    arm = load_arm(client, tmp_path, PLANAR_ARM)
    worker = add_worker(client, (worker_xy[0], worker_xy[1], H))
    return arm, worker


def frame_origin_override(
    client: int, arm: int, links: list[int], worker_xy: tuple[float, float], omega_z: float
) -> float:
    """The original ssm_safety method: distances from link frame ORIGINS to the worker's axis.

    For a planar arm turning about the world z axis at `omega_z` [rad/s], the origin of each link
    moves at omega × r; the worker is a vertical capsule of radius TORSO_RADIUS.
    """
    lowest = 1.0
    for link in links:
        x, y, _ = pybullet.getLinkState(arm, link, physicsClientId=client)[4]
        dx, dy = worker_xy[0] - x, worker_xy[1] - y
        centre_distance = math.hypot(dx, dy)
        velocity = (-omega_z * y, omega_z * x)
        approach = (velocity[0] * dx + velocity[1] * dy) / centre_distance
        lowest = min(lowest, speed_override(centre_distance - TORSO_RADIUS, approach, PARAMS))
    return lowest


# --- geometry ------------------------------------------------------------------------------------


def test_distance_is_to_the_link_geometry_not_to_its_frame_origins(
    client: int, tmp_path: Path
) -> None:
    arm, worker = planar_scene(client, tmp_path, (0.3, 0.5))
    sensor = SeparationSensor(client, arm, [0, 1, 2], worker)
    pairs = sensor.measure_links([0.0, 0.0, 0.0], [0.0, 0.0, 0.0], 0.0)
    closest = pairs[0]
    assert closest.robot_link == 0
    assert closest.human_part == -1
    assert closest.distance_m == pytest.approx(0.5 - LINK_RADIUS - TORSO_RADIUS, abs=1e-9)
    assert closest.robot_point == pytest.approx((0.3, LINK_RADIUS, H), abs=1e-9)
    assert closest.human_point == pytest.approx((0.3, 0.5 - TORSO_RADIUS, H), abs=1e-9)
    assert [p.distance_m for p in pairs] == sorted(p.distance_m for p in pairs)
    # The frame origins nearest to the worker, (0, 0) and (0.6, 0), are 13 cm farther away.
    origin_distance = math.hypot(0.3, 0.5) - TORSO_RADIUS
    assert origin_distance - closest.distance_m > 0.13


def test_the_middle_of_a_long_link_approaching_the_worker_stops_the_robot(
    client: int, tmp_path: Path
) -> None:
    omega = 2.0  # rad/s about z: the middle of link 0 (0.6 m) moves toward +y at 0.6 m/s
    arm, worker = planar_scene(client, tmp_path, (0.3, 1.2))
    sensor = SeparationSensor(client, arm, [0], worker)  # the long link alone
    geometry_stop = origin_stop = None
    for y in np.arange(1.2, 0.40, -0.005):
        move_worker(client, worker, (0.3, float(y), H))
        m = sensor.measure([0.0, 0.0, 0.0], [omega, 0.0, 0.0], 0.0)
        assert m is not None
        assert m.robot_point[0] == pytest.approx(0.3, abs=1e-6)  # the middle is the witness
        assert m.approach_speed_mps == pytest.approx(0.3 * omega, rel=1e-6)
        if geometry_stop is None and speed_override(m.distance_m, 0.3 * omega, PARAMS) == 0.0:
            geometry_stop = float(y)
        # The original ssm_safety method sees the link only at its two end frames.
        if origin_stop is None and frame_origin_override(client, arm, [0, 1], (0.3, y), omega) == 0:
            origin_stop = float(y)
    assert geometry_stop is not None
    assert origin_stop is not None
    # Ours stops when the link surface is S0 = 0.39 m from the worker's surface ...
    assert geometry_stop - LINK_RADIUS - TORSO_RADIUS == pytest.approx(0.39, abs=0.006)
    # ... the frame-origin method only when the worker has walked 14 cm further in.
    assert geometry_stop - origin_stop > 0.13


def test_the_pair_that_limits_speed_most_is_reported_not_just_the_closest(
    client: int, tmp_path: Path
) -> None:
    # Link 0 lies still 0.25 m from the worker; link 1 (turning about joint 1) is farther, 0.27 m,
    # but swings toward her: it, not the closest link, must govern.
    arm, worker = planar_scene(client, tmp_path, (0.15, 0.45))
    sensor = SeparationSensor(client, arm, [0, 1, 2], worker)
    q, dq = [0.0, math.pi / 2, -math.pi / 2], [0.0, 3.0, 0.0]
    pairs = sensor.measure_links(q, dq, 0.0)
    assert pairs[0].robot_link == 0
    assert pairs[0].approach_speed_mps == pytest.approx(0.0, abs=1e-12)
    assert speed_override(pairs[0].distance_m, pairs[0].approach_speed_mps, PARAMS) == 1.0
    governing = sensor.measure(q, dq, 0.0)
    assert governing is not None
    assert governing.robot_link in (1, 2)
    assert governing.distance_m > pairs[0].distance_m
    assert governing.approach_speed_mps > 0.5
    assert speed_override(governing.distance_m, governing.approach_speed_mps, PARAMS) == 0.0
    # The monitor fed with all pairs reaches the same decision.
    assert SpeedMonitor(PARAMS).evaluate(0.0, pairs).measurement == governing


def test_the_closest_worker_part_is_named(client: int, tmp_path: Path) -> None:
    arm = load_arm(client, tmp_path, PLANAR_ARM)
    worker = add_worker(client, (1.9, 0.0, H), forearm_m=0.3)  # forearm reaches toward -x
    sensor = SeparationSensor(client, arm, [0, 1, 2], worker)
    m = sensor.measure([0.0, 0.0, 0.0], [0.0, 0.0, 0.0], 0.0)
    assert m is not None
    assert m.human_part == 0
    assert m.robot_link == 2
    forearm_tip = 1.9 - (TORSO_RADIUS + 0.05 + 0.3 / 2) - (0.3 / 2 + 0.05)  # centre, half, cap
    assert m.distance_m == pytest.approx(forearm_tip - (1.2 + LINK_RADIUS), abs=1e-6)


def test_a_worker_beyond_max_range_is_still_measured(client: int, tmp_path: Path) -> None:
    arm, worker = planar_scene(client, tmp_path, (0.3, 6.0))
    sensor = SeparationSensor(client, arm, [0, 1, 2], worker, max_range_m=3.0)
    m = sensor.measure([0.0, 0.0, 0.0], [0.0, 0.0, 0.0], 0.0)
    assert m is not None
    assert m.distance_m == pytest.approx(6.0 - LINK_RADIUS - TORSO_RADIUS, abs=1e-6)


# --- velocity ------------------------------------------------------------------------------------


def _links_at(
    client: int, arm: int, sensor: SeparationSensor, q: np.ndarray, dq: np.ndarray
) -> tuple[SeparationMeasurement, ...]:
    set_joints(client, arm, q)  # needed when the sensor leaves the state alone
    return sensor.measure_links(list(q), list(dq), 0.0)


def _distance_of(
    client: int, arm: int, sensor: SeparationSensor, *, link: int, q: np.ndarray, dq: np.ndarray
) -> float:
    pairs = {p.robot_link: p for p in _links_at(client, arm, sensor, q, dq)}
    return pairs[link].distance_m


@pytest.mark.parametrize(
    "set_robot_state", [True, False], ids=["twist-of-the-set-state", "jacobian"]
)
def test_approach_speed_and_point_speed_match_finite_differences(
    client: int, tmp_path: Path, set_robot_state: bool
) -> None:
    arm = load_arm(client, tmp_path, TRACK_ARM)
    worker = add_worker(client, (0.9, 0.8, H + 0.2))
    sensor = SeparationSensor(client, arm, [0, 1, 2], worker, set_robot_state=set_robot_state)
    rng = np.random.default_rng(7)
    h = 1e-3  # s: the state moves by h·dq (PyBullet computes in single precision)
    checked = 0
    for _ in range(12):
        q = np.array([rng.uniform(0.0, 0.5), rng.uniform(-1.5, 1.5), rng.uniform(-1.0, 1.0)])
        dq = rng.uniform(-2.0, 2.0, size=3)
        for m in _links_at(client, arm, sensor, q, dq):
            if m.robot_link == 0 and abs(dq[0]) < 1e-3:
                continue
            closing = -(
                _distance_of(client, arm, sensor, link=m.robot_link, q=q + h * dq, dq=dq)
                - _distance_of(client, arm, sensor, link=m.robot_link, q=q - h * dq, dq=dq)
            ) / (2 * h)
            assert m.approach_speed_mps == pytest.approx(closing, rel=1e-3, abs=1e-3)
            assert m.robot_point_speed_mps is not None
            assert m.robot_point_speed_mps == pytest.approx(
                _material_point_speed(
                    client, arm, link=m.robot_link, point=m.robot_point, q=q, dq=dq, h=h
                ),
                rel=1e-3,
                abs=1e-3,
            )
            assert m.robot_point_speed_mps >= abs(m.approach_speed_mps) - 1e-12
            checked += 1
        # measure()'s short cuts pick the same pair as the monitor does from all pairs.
        pairs = _links_at(client, arm, sensor, q, dq)
        assert sensor.measure(list(q), list(dq), 0.0) == (
            SpeedMonitor(PARAMS).evaluate(0.0, pairs).measurement
        )
    assert checked >= 30


def _material_point_speed(
    client: int,
    arm: int,
    *,
    link: int,
    point: tuple[float, float, float],
    q: np.ndarray,
    dq: np.ndarray,
    h: float,
) -> float:
    """Speed [m/s] of the point fixed to `link` at `point` (world, at q), by central differences."""
    set_joints(client, arm, q)
    com_pos, com_orn = pybullet.getLinkState(
        arm, link, computeForwardKinematics=1, physicsClientId=client
    )[:2]
    inv_pos, inv_orn = pybullet.invertTransform(com_pos, com_orn)
    local = pybullet.multiplyTransforms(inv_pos, inv_orn, point, (0, 0, 0, 1))[0]
    ends = []
    for sign in (1.0, -1.0):
        set_joints(client, arm, q + sign * h * dq)
        pos, orn = pybullet.getLinkState(
            arm, link, computeForwardKinematics=1, physicsClientId=client
        )[:2]
        ends.append(np.array(pybullet.multiplyTransforms(pos, orn, local, (0, 0, 0, 1))[0]))
    return float(np.linalg.norm(ends[0] - ends[1]) / (2 * h))


def test_moving_away_is_a_negative_approach_speed(client: int, tmp_path: Path) -> None:
    arm, worker = planar_scene(client, tmp_path, (0.3, 0.6))
    sensor = SeparationSensor(client, arm, [0], worker)
    m = sensor.measure([0.0, 0.0, 0.0], [-1.0, 0.0, 0.0], 0.0)
    assert m is not None
    assert m.approach_speed_mps == pytest.approx(-0.3, rel=1e-6)
    assert m.robot_point_speed_mps == pytest.approx(math.hypot(0.3, LINK_RADIUS), rel=1e-6)


# --- state handling and failures -----------------------------------------------------------------


def test_the_sensor_puts_the_robot_at_the_given_state(client: int, tmp_path: Path) -> None:
    arm, worker = planar_scene(client, tmp_path, (0.3, 0.5))
    sensor = SeparationSensor(client, arm, [0, 1, 2], worker)
    sensor.measure([0.4, -0.2, 0.1], [0.5, 0.0, -0.5], 1.0)
    state = pybullet.getJointStates(arm, [0, 1, 2], physicsClientId=client)
    assert [s[0] for s in state] == pytest.approx([0.4, -0.2, 0.1])
    assert [s[1] for s in state] == pytest.approx([0.5, 0.0, -0.5])


def test_without_set_robot_state_the_body_is_left_where_it_is(client: int, tmp_path: Path) -> None:
    arm, worker = planar_scene(client, tmp_path, (0.3, 0.5))
    set_joints(client, arm, [0.0, 0.0, 0.0])
    sensor = SeparationSensor(client, arm, [0], worker, set_robot_state=False)
    m = sensor.measure([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], 0.5)
    assert m is not None
    assert m.time_s == 0.5
    assert m.distance_m == pytest.approx(0.30, abs=1e-9)
    assert m.approach_speed_mps == pytest.approx(0.3, rel=1e-6)
    assert pybullet.getJointState(arm, 0, physicsClientId=client)[1] == 0.0


def test_non_finite_joint_values_give_no_measurement(client: int, tmp_path: Path) -> None:
    arm, worker = planar_scene(client, tmp_path, (0.3, 0.5))
    sensor = SeparationSensor(client, arm, [0, 1, 2], worker)
    assert sensor.measure([0.0, math.nan, 0.0], [0.0, 0.0, 0.0], 0.0) is None
    assert sensor.measure([0.0, 0.0, 0.0], [0.0, math.inf, 0.0], 0.0) is None


def test_a_removed_worker_gives_no_measurement(client: int, tmp_path: Path) -> None:
    arm, worker = planar_scene(client, tmp_path, (0.3, 0.5))
    sensor = SeparationSensor(client, arm, [0, 1, 2], worker)
    pybullet.removeBody(worker, physicsClientId=client)
    assert sensor.measure([0.0, 0.0, 0.0], [0.0, 0.0, 0.0], 0.0) is None


def test_a_lost_simulation_gives_no_measurement(client: int, tmp_path: Path) -> None:
    arm, worker = planar_scene(client, tmp_path, (0.3, 0.5))
    sensor = SeparationSensor(client, arm, [0, 1, 2], worker)
    pybullet.disconnect(physicsClientId=client)
    assert sensor.measure([0.0, 0.0, 0.0], [0.0, 0.0, 0.0], 0.0) is None
    assert sensor.measure_links([0.0, 0.0, 0.0], [0.0, 0.0, 0.0], 0.0) == ()


def test_joint_vectors_of_the_wrong_length_are_rejected(client: int, tmp_path: Path) -> None:
    arm, worker = planar_scene(client, tmp_path, (0.3, 0.5))
    sensor = SeparationSensor(client, arm, [0, 1, 2], worker)
    assert sensor.degrees_of_freedom == 3
    with pytest.raises(SeparationSensorError, match="3 movable joints"):
        sensor.measure([0.0, 0.0], [0.0, 0.0], 0.0)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"robot_links": []}, "robot_links is empty"),
        ({"robot_links": [0, 3]}, "within -1..2"),
        ({"robot_links": [0, 0]}, "unique"),
        ({"max_range_m": 0.0}, "max_range_m"),
        ({"max_range_m": math.nan}, "max_range_m"),
        ({"human_body": 99}, "human_body 99 is not a body"),
        ({"robot_body": 99}, "robot_body 99 is not a body"),
        ({"client_id": 99}, "client 99 is not connected"),
        ({"human_body": "robot"}, "both body"),
    ],
)
def test_bad_set_up_is_rejected_with_an_actionable_message(
    client: int, tmp_path: Path, change: dict[str, object], message: str
) -> None:
    arm, worker = planar_scene(client, tmp_path, (0.3, 0.5))
    arguments: dict[str, object] = {
        "client_id": client,
        "robot_body": arm,
        "robot_links": [0, 1, 2],
        "human_body": worker,
    }
    arguments.update(change)
    if arguments["human_body"] == "robot":
        arguments["human_body"] = arm
    with pytest.raises(SeparationSensorError, match=message):
        SeparationSensor(**arguments)  # type: ignore[arg-type]
