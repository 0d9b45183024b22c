"""The 500 Hz control loop on simulated time: nominal speed, SSM slow-downs and stops,
stop requests, contacts and the fail-safe handling of tick overruns."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robot.execution.control import ControlLoop, ControlSettings, ExecutionStatus
from robot.scene.avatar import AvatarPose, scripted_walk
from robot.scene.world import CellWorld
from robot.ssm import SSMParameters
from robot.timing.parametrize import time_parametrize
from robot.timing.trajectory import TimedTrajectory

FAR = AvatarPose(x=8.0, y=4.0)


def _sweep(world: CellWorld) -> TimedTrajectory:
    """Carriage from 0.5 m to 2.5 m, arm in its preferred posture (tool 1.34 m up at y 0.69)."""
    posture = world.model.preferred_posture()
    path = np.vstack([np.r_[0.5, posture], np.r_[2.5, posture]])
    return time_parametrize(
        path, max_velocity=world.model.max_velocity, max_acceleration=world.model.max_acceleration
    ).trajectory


def _warm(loop: ControlLoop, world: CellWorld) -> float:
    """Bring the monitor to full speed (it starts stopped) and return the clock."""
    report = loop.run(TimedTrajectory.hold(world.configuration, 1.0), start_time_s=0.0)
    return report.end_time_s


def test_with_the_worker_far_away_the_robot_runs_at_nominal_speed(world: CellWorld) -> None:
    world.set_avatar(FAR)
    trajectory = _sweep(world)
    world.set_configuration(trajectory.start)
    loop = ControlLoop(world, settings=ControlSettings(overrun_is_fault=False))
    clock = _warm(loop, world)
    report = loop.run(trajectory, start_time_s=clock)
    assert report.status is ExecutionStatus.COMPLETED
    assert report.duration_s == pytest.approx(trajectory.duration, abs=0.005)
    assert report.mean_override == pytest.approx(1.0, abs=1e-3)
    assert report.safety_stops == 0
    assert [s for _, s in report.override_changes][-1] == pytest.approx(1.0, abs=1e-3)
    assert all(s > 0 for _, s in report.override_changes)  # the ramp-up is not a stop
    assert report.ticks == pytest.approx(trajectory.duration / 0.002, abs=2)
    assert report.final_configuration == pytest.approx(trajectory.end)
    assert report.tcp_path[-1][0] - report.tcp_path[0][0] == pytest.approx(2.0, abs=1e-3)


def test_a_worker_beside_the_path_stops_the_robot_before_the_protective_distance(
    world: CellWorld,
) -> None:
    params = SSMParameters()
    world.set_avatar(AvatarPose(x=2.0, y=1.25))  # beside the path near its end
    trajectory = _sweep(world)
    world.set_configuration(trajectory.start)
    loop = ControlLoop(
        world, params=params, settings=ControlSettings(overrun_is_fault=False, max_wait_s=2.0)
    )
    report = loop.run(trajectory, start_time_s=_warm(loop, world))
    assert report.status is ExecutionStatus.TIMEOUT
    # v_max falls to zero at S0 = C + v_h·T_r: the robot creeps toward S0 and never passes it.
    assert report.mean_override < 0.5
    assert report.min_separation_m > params.zero_speed_separation_m - 0.01
    assert report.final_configuration[0] < 2.5  # it never finished the sweep
    assert report.worker_contacts == 0


def test_the_robot_slows_near_the_worker_and_finishes_when_she_leaves(world: CellWorld) -> None:
    trajectory = _sweep(world)
    world.set_configuration(trajectory.start)
    loop = ControlLoop(world, settings=ControlSettings(overrun_is_fault=False))
    clock = _warm(loop, world)
    # She stands beside the path for a while, then walks off along the lane at 1.2 m/s.
    leave = scripted_walk([(2.0, 1.25), (2.0, 1.25), (2.0, 3.5)], speed=1.2, start_time=clock + 2.5)
    report = loop.run(trajectory, start_time_s=clock, avatar_path=leave)
    assert report.status is ExecutionStatus.COMPLETED
    assert report.duration_s > trajectory.duration + 0.5
    assert report.mean_override < 0.9
    assert report.final_configuration == pytest.approx(trajectory.end)
    # the display's record: slowed (and held) while she stood there, full speed once she left
    times = [t for t, _ in report.override_changes]
    assert times == sorted(times) and times[-1] <= report.duration_s
    assert min(s for _, s in report.override_changes) < 0.5
    assert report.override_changes[-1][1] == pytest.approx(1.0, abs=0.1)


def test_a_stop_request_halts_the_motion_at_once(world: CellWorld) -> None:
    world.set_avatar(FAR)
    trajectory = _sweep(world)
    world.set_configuration(trajectory.start)
    loop = ControlLoop(world)
    ticks = iter(range(10**6))
    report = loop.run(trajectory, start_time_s=0.0, stop_requested=lambda: next(ticks) >= 300)
    assert report.status is ExecutionStatus.STOPPED
    assert report.ticks == 300
    assert 0.5 < report.final_configuration[0] < 2.5  # it had moved, and stopped where it was


def test_an_unexpected_obstacle_is_a_collision(world: CellWorld) -> None:
    world.set_avatar(FAR)
    trajectory = _sweep(world)
    world.set_configuration(trajectory.start)
    tool = world.link_transform(world.gripper_tcp_link)[:3, 3]
    world.sim.add_boxes([((0.0, 0.0, 0.0), (0.1, 0.4, 0.4))], position=(1.5, tool[1], tool[2]))
    report = ControlLoop(world).run(trajectory, start_time_s=0.0)
    assert report.status is ExecutionStatus.COLLISION
    assert report.contacts and report.contacts[0].first.startswith("robot:")
    assert report.tcp_path[-1][0] < 1.45  # halted at the box's face


def test_every_overrun_is_a_stop_when_overruns_are_faults(world: CellWorld) -> None:
    world.set_avatar(FAR)
    trajectory = _sweep(world)
    world.set_configuration(trajectory.start)
    settings = ControlSettings(tick_budget_s=0.0, max_wait_s=0.2)  # every tick "overruns"
    report = ControlLoop(world, settings=settings).run(trajectory, start_time_s=0.0)
    assert report.status is ExecutionStatus.TIMEOUT
    assert report.overruns >= report.ticks - 1
    assert report.final_configuration == pytest.approx(trajectory.start)  # never moved


def test_without_an_avatar_there_is_nothing_to_monitor(layout, model) -> None:
    from robot.scene.simulation import Simulation
    from robot.scene.world import WorldSpec

    with Simulation() as sim:
        world = CellWorld(sim, WorldSpec(layout, model, with_avatar=False))
        trajectory = _sweep(world)
        world.set_configuration(trajectory.start)
        report = ControlLoop(world, settings=ControlSettings(overrun_is_fault=False)).run(
            trajectory, start_time_s=0.0
        )
        assert report.status is ExecutionStatus.COMPLETED
        assert math.isinf(report.min_separation_m)
        assert report.duration_s == pytest.approx(trajectory.duration, abs=0.005)
