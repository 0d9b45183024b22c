"""A vectorised closed loop: workers walking at a robot point that the SSM law slows down.

Kinematics are 3-D and point-like (capsule radii are part of C). Each 500 Hz tick:

1. the separation S and the robot point's nominal approach speed v_rh are measured exactly;
2. the package's law and ramp (`speed_override_batch`, `ramp_limited_batch`) give s;
3. the robot's drive, the worst case ISO/TS 15066 assumes, executes s·v_nom: an increase at
   once; a decrease only after the reaction time, holding its speed until then, and then braking
   at exactly a_s along its path (never harder) until it reaches the command;
4. then the worker walks at her speed (at most v_h) toward the robot point, stopping at C:
   walking into a robot at rest is not what SSM prevents, the robot's motion toward her is.

Reaction time: T_r counts from the measurement that last allowed the speed being held, so it
includes the control period: the drive starts braking T_r − dt after the tick that lowers the
command. While braking it follows each new, lower command without further delay.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from robot.safety import SSMParameters, ramp_limited_batch, speed_override_batch

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

FOLLOW, HOLD, BRAKE = 0, 1, 2


@dataclass(frozen=True)
class Approaches:
    """Initial conditions of N approaches; vectors are (N, 3) in metres, speeds (N,) in m/s."""

    robot_direction: FloatArray  # unit vector of the robot point's nominal motion
    robot_speed: FloatArray  # nominal speed |v| of the robot point
    worker_position: FloatArray  # the robot point starts at the origin
    worker_speed: FloatArray  # <= v_h
    pursuit: BoolArray  # True: heads at the robot's current position; False: a straight line
    start_at_allowed_speed: BoolArray  # True: moving at s·v_nom at t = 0; False: at rest
    head_on: BoolArray  # the robot's nominal motion points straight at the worker


@dataclass(frozen=True)
class Outcome:
    """What happened in each approach, shape (N,)."""

    min_separation_m: FloatArray
    #: Closest separation at the end of a tick in which the robot moved toward the worker.
    min_separation_approaching_m: FloatArray
    braked: BoolArray  # the drive braked at least once
    stopped_by_ssm: BoolArray  # the command reached s = 0 while the robot was moving


def _unit(vectors: FloatArray) -> FloatArray:
    return vectors / np.sqrt(np.einsum("ij,ij->i", vectors, vectors))[:, None]


def sample_approaches(
    count: int,
    seed: int,
    *,
    params: SSMParameters,
    max_robot_speed_mps: float = 3.0,
    head_on_only: bool = False,
) -> Approaches:
    """Draw `count` approaches: a third head-on, a third oblique toward, a third any direction."""
    rng = np.random.default_rng(seed)
    c = params.intrusion_distance_m
    toward_worker = _unit(rng.normal(size=(count, 3)))
    separation = rng.uniform(c, 3.0, size=count)
    worker_position = toward_worker * separation[:, None]
    kind = np.zeros(count, dtype=np.int64) if head_on_only else rng.integers(0, 3, size=count)
    anywhere = _unit(rng.normal(size=(count, 3)))
    # Oblique: a random direction flipped into the half-space that faces the worker.
    facing = np.einsum("ij,ij->i", anywhere, toward_worker)
    oblique = np.where((facing < 0.0)[:, None], -anywhere, anywhere)
    direction = np.select(
        [kind[:, None] == 0, kind[:, None] == 1], [toward_worker, oblique], default=anywhere
    )
    worker_speed = np.where(
        rng.random(count) < 0.5,
        params.human_speed_mps,
        rng.uniform(0, params.human_speed_mps, count),
    )
    return Approaches(
        robot_direction=direction,
        robot_speed=rng.uniform(0.0, max_robot_speed_mps, size=count),
        worker_position=worker_position,
        worker_speed=worker_speed,
        pursuit=rng.random(count) < 0.7,
        start_at_allowed_speed=rng.random(count) < 0.5,
        head_on=kind == 0,
    )


def simulate(
    approaches: Approaches,
    params: SSMParameters,
    *,
    law_params: SSMParameters | None = None,
    use_point_speed: bool = True,
    max_decrease_per_s: float | None = None,
    horizon_s: float = 3.0,
    tick_s: float = 0.002,
) -> Outcome:
    """Run every approach for `horizon_s` [s]; the world obeys `params`, the law `law_params`.

    `use_point_speed` feeds the law the point's full speed (as the sensor does); without it the
    law is the paper's Eq. (6) on the approach speed alone. `max_decrease_per_s` rate-limits
    decreases of s, as the original ssm_safety node does (a negative control).
    """
    law = law_params if law_params is not None else params
    n = approaches.robot_speed.shape[0]
    a_s, c = params.max_deceleration_mps2, params.intrusion_distance_m
    # Braking starts T_r after the measurement that licensed the speed being held, i.e.
    # T_r − dt after the tick whose measurement first asks for less.
    hold_ticks = round(params.reaction_time_s / tick_s) - 1
    robot = np.zeros((n, 3))
    worker = approaches.worker_position.copy()
    straight_heading = _unit(-worker)  # toward the robot's initial position
    nominal = approaches.robot_speed
    direction = approaches.robot_direction

    def measure() -> tuple[FloatArray, FloatArray, FloatArray]:
        gap = worker - robot
        separation = np.sqrt(np.einsum("ij,ij->i", gap, gap))
        toward = gap / separation[:, None]
        approach = nominal * np.einsum("ij,ij->i", direction, toward)
        return separation, toward, approach

    separation, toward, approach = measure()
    point_speed = nominal if use_point_speed else None
    target = speed_override_batch(separation, approach, law, robot_point_speed_mps=point_speed)
    override = np.where(approaches.start_at_allowed_speed, target, 0.0)
    speed = override * nominal
    mode = np.full(n, FOLLOW)
    brake_tick = np.zeros(n, dtype=np.int64)
    min_separation = separation.copy()
    min_approaching = np.full(n, np.inf)
    braked = np.zeros(n, dtype=bool)
    stopped_by_ssm = np.zeros(n, dtype=bool)

    for tick in range(round(horizon_s / tick_s)):
        separation, toward, approach = measure()
        np.minimum(min_separation, separation, out=min_separation)
        target = speed_override_batch(separation, approach, law, robot_point_speed_mps=point_speed)
        new_override = ramp_limited_batch(override, target, tick_s, law)
        if max_decrease_per_s is not None:
            new_override = np.maximum(new_override, override - max_decrease_per_s * tick_s)
        override = new_override
        command = override * nominal
        stopped_by_ssm |= (override == 0.0) & (speed > 0.0)

        # The drive: speed at the start and at the end of this tick's interval.
        start, end = speed.copy(), speed.copy()
        rising = (command >= speed) & (mode != BRAKE)
        start[rising] = end[rising] = command[rising]
        mode[rising] = FOLLOW
        onset = (mode == FOLLOW) & (command < speed)
        mode[onset], brake_tick[onset] = HOLD, tick + hold_ticks
        mode[(mode == HOLD) & (tick >= brake_tick)] = BRAKE
        braking = mode == BRAKE
        end[braking] = np.maximum(command[braking], speed[braking] - a_s * tick_s)
        caught_up = braking & (end <= command)
        mode[caught_up] = FOLLOW
        braked |= braking
        robot += direction * ((start + end) / 2.0 * tick_s)[:, None]
        speed = end

        # The worker moves after the robot within the tick, so that her stop at C never hides a
        # robot that moved in on her during the same tick.
        moved_toward = ((start > 0.0) | (end > 0.0)) & (approach > 0.0)
        separation, toward, _ = measure()
        np.minimum(min_separation, separation, out=min_separation)
        min_approaching[moved_toward] = np.minimum(
            min_approaching[moved_toward], separation[moved_toward]
        )
        heading = np.where(approaches.pursuit[:, None], -toward, straight_heading)
        step = np.minimum(approaches.worker_speed * tick_s, np.maximum(separation - c, 0.0))
        worker += heading * step[:, None]

    separation, _, _ = measure()
    np.minimum(min_separation, separation, out=min_separation)
    return Outcome(min_separation, min_approaching, braked, stopped_by_ssm)
