"""The 500 Hz control loop on simulated time, scaled by speed-and-separation monitoring.

Each tick (dt = 2 ms of simulated time): move the avatar along its path, put the robot at the
trajectory's point τ, measure the separation and the witness point's approach speed (nominal,
unscaled velocity q̇(τ)), ask the monitor for the override s, check contacts, then advance
τ ← τ + s·dt. The robot thus follows the planned path exactly, only slower or stopped.

Python on a shared VM cannot promise wall-clock deadlines, which is why time is simulated. The
loop still measures each tick's compute time and counts overruns of the 2 ms budget, and by
default treats an overrun as a fault (the monitor stops the robot for that tick). Compute time is
the control thread's CPU time, not wall time: what a tick would cost on a dedicated controller
core, unaffected by other processes competing for this machine (which would otherwise make the
simulated outcome depend on the host's load).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from enum import StrEnum

import numpy as np
from numpy.typing import NDArray

from robot.execution.held_piece import held_piece_measurement
from robot.scene.avatar import AvatarPath
from robot.scene.collision import Contact
from robot.scene.world import CellWorld
from robot.ssm import SeparationMeasurement, SeparationSensor, SpeedMonitor, SSMParameters
from robot.timing.trajectory import TimedTrajectory

FloatArray = NDArray[np.float64]


class ExecutionStatus(StrEnum):
    """How one trajectory's execution ended."""

    COMPLETED = "completed"
    STOPPED = "stopped"  # a stop was requested; the robot halted where it was
    COLLISION = "collision"  # a contact with an obstacle (not the worker) was detected
    TIMEOUT = "timeout"  # held up (slowed or stopped) longer than allowed


#: How far the speed override must move before a change is reported (see ExecutionReport).
OVERRIDE_REPORT_STEP = 0.25
#: A standstill shorter than this is not reported: the monitor ramps every motion up from zero.
MIN_REPORTED_STOP_S = 0.25


def _lasting(changes: list[tuple[float, float]]) -> tuple[tuple[float, float], ...]:
    """Return the override changes without the standstills shorter than MIN_REPORTED_STOP_S."""
    kept = []
    for i, (t, override) in enumerate(changes):
        following = changes[i + 1][0] if i + 1 < len(changes) else math.inf
        if override <= 0.0 and following - t < MIN_REPORTED_STOP_S:
            continue
        kept.append((t, override))
    return tuple(kept)


@dataclass(frozen=True, slots=True)
class ControlSettings:
    """Rate, budget and limits of the control loop."""

    rate_hz: float = 500.0
    tick_budget_s: float = 0.002  # CPU time allowed per tick
    overrun_is_fault: bool = True  # an overrun stops the robot for that tick (fail-safe)
    check_contacts: bool = True
    max_wait_s: float = 30.0  # simulated time beyond nominal before giving up (TIMEOUT)
    record_every: int = 10  # ticks between recorded tool-point samples


@dataclass(frozen=True, slots=True)
class ExecutionReport:
    """What happened while executing one trajectory (times are simulated seconds)."""

    status: ExecutionStatus
    start_time_s: float
    duration_s: float
    nominal_duration_s: float
    ticks: int
    overruns: int
    min_separation_m: float
    safety_stops: int  # times the override fell to 0 while the robot still had to move
    stopped_time_s: float
    mean_override: float
    contacts: tuple[Contact, ...]
    worker_contacts: int  # ticks on which the robot touched the worker avatar
    final_configuration: FloatArray
    tcp_path: FloatArray = field(default_factory=lambda: np.empty((0, 3)))
    max_tick_s: float = 0.0  # the longest tick's compute (CPU) time
    mean_tick_s: float = 0.0  # the mean tick compute (CPU) time
    # (s from the start, override) whenever the override moved by OVERRIDE_REPORT_STEP or
    # stopped or resumed: what the worker's display shows, without a sample per tick
    # the least separation measured while the robot was moving (m): what SSM must keep above C
    min_separation_moving_m: float = math.inf
    override_changes: tuple[tuple[float, float], ...] = ()

    @property
    def end_time_s(self) -> float:
        """Return the simulated time at which execution ended."""
        return self.start_time_s + self.duration_s


class ControlLoop:
    """Executes timed trajectories in a world, with one persistent speed monitor."""

    def __init__(
        self,
        world: CellWorld,
        *,
        params: SSMParameters | None = None,
        settings: ControlSettings | None = None,
    ) -> None:
        self.world = world
        self.params = params or SSMParameters()
        self.settings = settings or ControlSettings()
        self.monitor = SpeedMonitor(self.params)
        self._sensor: SeparationSensor | None = None
        if world.avatar is not None:
            self._sensor = SeparationSensor(
                world.sim.client,
                world.robot,
                world.collision_links,
                world.avatar.body,
                params=self.params,
            )
        self._last_override = 0.0  # the monitor starts stopped
        movable = world.movable_indices
        self._slots = [movable.index(j) for j in world.joint_indices]
        self._finger_slots = [movable.index(j) for j in world.finger_indices]
        self._positions = np.zeros(len(movable))
        self._velocity = np.zeros(len(movable))

    def run(
        self,
        trajectory: TimedTrajectory,
        *,
        start_time_s: float,
        avatar_path: AvatarPath | None = None,
        stop_requested: Callable[[], bool] | None = None,
    ) -> ExecutionReport:
        """Execute `trajectory` from simulated time `start_time_s`; see the module docstring."""
        settings = self.settings
        world = self.world
        dt = 1.0 / settings.rate_hz
        nominal = trajectory.duration
        deadline = start_time_s + nominal + settings.max_wait_s
        t = start_time_s
        tau = 0.0
        ticks = overruns = stops = worker_contacts = 0
        stopped_time = override_sum = max_tick = tick_sum = 0.0
        min_separation = math.inf
        min_moving = math.inf  # … while the robot moved (the worker may walk up to it at rest)
        previous_override = self._last_override
        overran = False
        tcp: list[FloatArray] = []
        changes: list[tuple[float, float]] = []
        contacts: tuple[Contact, ...] = ()
        status = ExecutionStatus.COMPLETED
        self._positions[self._finger_slots] = world.finger_positions()
        while True:
            tick_started = time.thread_time()
            if stop_requested is not None and stop_requested():
                status = ExecutionStatus.STOPPED
                break
            if avatar_path is not None:
                world.set_avatar(avatar_path.pose_at(t))
            q, qd = trajectory.state_at(tau)
            world.set_configuration(q)
            if self._sensor is not None:
                self._positions[self._slots] = q
                self._velocity[self._slots] = qd
                positions, velocities = self._positions.tolist(), self._velocity.tolist()
                measurement = self._sensor.measure(positions, velocities, t)
                measurements: list[SeparationMeasurement] | None = None
                if measurement is not None:
                    measurements = [measurement]
                    held = held_piece_measurement(world, positions, velocities, t)
                    if held is not None:
                        measurements.append(held)
                    closest = min(m.distance_m for m in measurements)
                    min_separation = min(min_separation, closest)
                    if previous_override > 0.0 and np.any(qd):  # the robot was moving
                        min_moving = min(min_moving, closest)
                    if closest <= 0.0:
                        worker_contacts += 1
                # No measurement (worker unobserved) reaches the monitor as None: a stop.
                override = self.monitor.update(t, measurements)
            else:
                override = 1.0  # no worker in this world: nothing to monitor
            if settings.check_contacts:
                found = world.contacts(first_only=True)
                if found:
                    contacts = tuple(found)
                    status = ExecutionStatus.COLLISION
                    break
            if ticks % settings.record_every == 0:
                tcp.append(world.link_transform(world.gripper_tcp_link)[:3, 3])
            if (
                not changes
                or abs(override - changes[-1][1]) >= OVERRIDE_REPORT_STEP
                or (override <= 0.0) != (changes[-1][1] <= 0.0)
                or (override >= 1.0) != (changes[-1][1] >= 1.0)  # back to (or off) full speed
            ):
                changes.append((t - start_time_s, override))
            remaining = nominal - tau
            if override <= 0.0 and remaining > 0.0:
                stopped_time += dt
                if previous_override > 0.0 and not overran:
                    stops += 1  # a stop the law asked for (overrun stops are counted apart)
            previous_override = override
            override_sum += override
            ticks += 1
            if remaining <= 1e-12:
                break
            tau = min(tau + override * dt, nominal)
            t += dt
            if t > deadline:
                status = ExecutionStatus.TIMEOUT
                break
            elapsed = time.thread_time() - tick_started
            max_tick = max(max_tick, elapsed)
            tick_sum += elapsed
            overran = elapsed > settings.tick_budget_s
            if overran:
                overruns += 1
                if settings.overrun_is_fault:
                    self.monitor.report_overrun(t)
                    previous_override = 0.0
        tcp.append(world.link_transform(world.gripper_tcp_link)[:3, 3])
        self._last_override = previous_override
        return ExecutionReport(
            status=status,
            start_time_s=start_time_s,
            duration_s=t - start_time_s,
            nominal_duration_s=nominal,
            ticks=ticks,
            overruns=overruns,
            min_separation_m=min_separation,
            min_separation_moving_m=min_moving,
            safety_stops=stops,
            stopped_time_s=stopped_time,
            mean_override=override_sum / ticks if ticks else 0.0,
            contacts=contacts,
            worker_contacts=worker_contacts,
            final_configuration=world.configuration,
            tcp_path=np.vstack(tcp),
            max_tick_s=max_tick,
            mean_tick_s=tick_sum / ticks if ticks else 0.0,
            override_changes=_lasting(changes),
        )
