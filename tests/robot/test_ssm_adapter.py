"""The SSM API the robot layer relies on (robot.ssm), whichever implementation is behind it."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robot.scene.avatar import AvatarPose
from robot.scene.world import CellWorld
from robot.ssm import (
    SeparationMeasurement,
    SeparationSensor,
    SpeedMonitor,
    SSMParameters,
    speed_override,
)

PARAMS = SSMParameters()


def test_the_law_stops_inside_s0_and_frees_far_away() -> None:
    s0 = PARAMS.intrusion_distance_m + PARAMS.human_speed_mps * PARAMS.reaction_time_s
    assert speed_override(s0 - 1e-6, 0.5, PARAMS) == 0.0
    assert speed_override(PARAMS.intrusion_distance_m, -1.0, PARAMS) == 0.0  # S ≤ C: stop
    assert speed_override(3.0, 1.0, PARAMS) == 1.0
    assert speed_override(1.0, -0.5, PARAMS) == 1.0  # moving away
    assert speed_override(math.nan, 0.5, PARAMS) == 0.0
    values = [speed_override(d, 1.0, PARAMS) for d in np.linspace(0.0, 3.0, 61)]
    assert values == sorted(values)


def _measurement(distance: float, t: float) -> SeparationMeasurement:
    return SeparationMeasurement(distance, 1.0, (0, 0, 0), (1, 0, 0), 3, 0, t)


def test_the_monitor_is_fail_safe_and_ramps_up() -> None:
    monitor = SpeedMonitor(PARAMS)
    assert monitor.update(0.0, _measurement(3.0, 0.0)) == 0.0  # starts stopped
    assert monitor.update(0.1, _measurement(3.0, 0.1)) == pytest.approx(0.2)  # ramps at 2/s
    for k in range(2, 10):
        monitor.update(0.1 * k, _measurement(3.0, 0.1 * k))
    assert monitor.update(1.0, _measurement(3.0, 1.0)) == 1.0
    assert monitor.update(1.002, None) == 0.0  # no worker data: stop at once
    monitor.update(2.0, _measurement(3.0, 2.0))
    assert monitor.update(2.002, _measurement(3.0, 1.5)) == 0.0  # stale
    near = [_measurement(3.0, 3.0), _measurement(0.2, 3.0)]
    assert monitor.update(3.0, near) == 0.0  # the worst pair wins


def test_the_sensor_sees_link_geometry_and_the_approach_speed(world: CellWorld) -> None:
    assert world.avatar is not None
    world.set_avatar(AvatarPose(x=1.5, y=1.5))
    sensor = SeparationSensor(
        world.sim.client, world.robot, world.collision_links, world.avatar.body
    )
    q = np.r_[0.4, world.model.preferred_posture()]
    movable = world.movable_indices
    slots = [movable.index(j) for j in world.joint_indices]
    positions = np.zeros(len(movable))
    positions[slots] = q
    velocity = np.zeros(len(movable))
    velocity[slots[0]] = 0.5  # the carriage drives toward her at 0.5 m/s
    world.set_configuration(q)
    m = sensor.measure(positions.tolist(), velocity.tolist(), 0.0)
    assert m is not None and 0.3 < m.distance_m < 2.0
    # Finite difference: the distance shrinks at about the approach speed.
    h = 0.01
    ahead = positions.copy()
    ahead[slots[0]] += 0.5 * h
    world.set_configuration(np.asarray(ahead)[slots])
    later = sensor.measure(ahead.tolist(), velocity.tolist(), h)
    assert later is not None
    assert (m.distance_m - later.distance_m) / h == pytest.approx(m.approach_speed_mps, abs=0.05)
    assert m.approach_speed_mps > 0.1
