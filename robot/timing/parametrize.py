"""Time-optimal parametrisation with toppra, then a collision re-check of what will be executed.

toppra enforces its limits only at grid points (about 4 % overshoot between them was measured),
so the limits given to it are shrunk by `margin` (5 %). The cubic spline through the waypoints
leaves the collision-checked polyline, so the sampled trajectory is checked again, densely; if
it collides we refit on a denser copy of the polyline (the spline then hugs the segments), and
as a last resort follow the polyline exactly, stopping at each corner (`linear_segments`).
"""

from __future__ import annotations

import itertools
import logging
import time
from collections.abc import Callable
from dataclasses import dataclass
from enum import StrEnum

import numpy as np
import toppra as ta
import toppra.algorithm as ta_algorithm
import toppra.constraint as ta_constraint
from numpy.typing import NDArray

from robot.errors import TimingError
from robot.timing.trajectory import TimedTrajectory, linear_segments

FloatArray = NDArray[np.float64]

# toppra logs a warning for every failed parametrisation; we report those as results instead.
logging.getLogger("toppra").setLevel(logging.ERROR)


class TimingMethod(StrEnum):
    """Which fit produced the executed trajectory."""

    SPLINE = "spline"  # toppra on a spline through the (lightly densified) waypoints
    DENSE_SPLINE = "dense_spline"  # toppra on a spline through a densely subdivided polyline
    LINEAR = "linear"  # the exact polyline, stopping at each corner
    STATIONARY = "stationary"  # start equals goal


@dataclass(frozen=True, slots=True)
class TimingSettings:
    """Limits margin, fitting resolutions and the re-check step."""

    margin: float = 0.05  # fraction the limits are reduced by
    waypoint_step_s: float = 0.25  # largest time-metric gap between spline knots, first fit
    dense_step_s: float = 0.04  # the same for the safer re-fit
    check_step_s: float = 0.01  # re-check spacing along the trajectory (time metric)
    gridpoints_per_knot: int = 8
    dt: float = 0.002  # sampling period of the result (the 500 Hz control period)


@dataclass(frozen=True, slots=True)
class TimingResult:
    """The executed trajectory, the fit that produced it and what the re-checks found."""

    trajectory: TimedTrajectory
    method: TimingMethod
    refits: int  # fits rejected by the collision re-check
    compute_time_s: float


def time_parametrize(
    waypoints: FloatArray,
    *,
    max_velocity: FloatArray,
    max_acceleration: FloatArray,
    is_valid: Callable[[FloatArray], bool] | None = None,
    settings: TimingSettings | None = None,
) -> TimingResult:
    """Return the fastest trajectory along the (N, dof) `waypoints` within the (dof,) limits.

    `is_valid(q)` (optional) re-checks the sampled trajectory for collisions.
    """
    settings = settings or TimingSettings()
    started = time.perf_counter()
    points = np.asarray(waypoints, dtype=np.float64)
    vmax = np.asarray(max_velocity, dtype=np.float64)
    amax = np.asarray(max_acceleration, dtype=np.float64)
    if points.ndim != 2 or len(points) < 1 or not points.shape[1] == len(vmax) == len(amax):
        raise TimingError(
            f"waypoints must be (N, dof) matching the limits' length; got {points.shape}, "
            f"{vmax.shape}, {amax.shape}"
        )
    if np.any(vmax <= 0.0) or np.any(amax <= 0.0) or not 0.0 <= settings.margin < 1.0:
        raise TimingError("limits must be positive and the margin in [0, 1)")
    points = _without_repeats(points)
    if len(points) < 2:
        return TimingResult(
            TimedTrajectory.stationary(points[0], dt=settings.dt),
            TimingMethod.STATIONARY,
            0,
            time.perf_counter() - started,
        )
    v_lim = vmax * (1.0 - settings.margin)
    a_lim = amax * (1.0 - settings.margin)
    refits = 0
    for method, step in (
        (TimingMethod.SPLINE, settings.waypoint_step_s),
        (TimingMethod.DENSE_SPLINE, settings.dense_step_s),
    ):
        knots = _subdivide(points, vmax, step)
        trajectory = _toppra(knots, v_lim, a_lim, settings)
        if trajectory is None:
            continue
        if is_valid is None or _trajectory_valid(trajectory, vmax, is_valid, settings.check_step_s):
            return TimingResult(trajectory, method, refits, time.perf_counter() - started)
        refits += 1
    linear = linear_segments(points, max_velocity=v_lim, max_acceleration=a_lim, dt=settings.dt)
    return TimingResult(linear, TimingMethod.LINEAR, refits, time.perf_counter() - started)


def _toppra(
    knots: FloatArray, v_lim: FloatArray, a_lim: FloatArray, settings: TimingSettings
) -> TimedTrajectory | None:
    v_full = v_lim / (1.0 - settings.margin)
    a_full = a_lim / (1.0 - settings.margin)
    # Path parameter: cumulative time-metric length, normalised to [0, 1].
    lengths = np.linalg.norm(np.diff(knots, axis=0) / v_lim, axis=1)
    ss = np.r_[0.0, np.cumsum(lengths)]
    ss /= ss[-1]
    if len(knots) == 2:
        # A straight segment: a cubic through two points is the line itself.
        knots = np.vstack([knots[0], (knots[0] + knots[1]) / 2, knots[1]])
        ss = np.array([0.0, 0.5, 1.0])
    path = ta.SplineInterpolator(ss, knots)
    constraints = [
        ta_constraint.JointVelocityConstraint(np.c_[-v_lim, v_lim]),
        ta_constraint.JointAccelerationConstraint(np.c_[-a_lim, a_lim]),
    ]
    gridpoints = np.linspace(0.0, 1.0, max(100, settings.gridpoints_per_knot * len(knots)))
    try:
        algorithm = ta_algorithm.TOPPRA(
            constraints, path, gridpoints=gridpoints, parametrizer="ParametrizeConstAccel"
        )
        result = algorithm.compute_trajectory(0.0, 0.0)
    except (ValueError, RuntimeError, np.linalg.LinAlgError):
        return None
    if result is None:
        return None
    duration = float(result.duration)
    stretch = 1.0
    for _ in range(2):
        # Between toppra's grid points the limits can be exceeded by a few per cent (beyond the
        # margin on long paths); slowing time by f divides speeds by f and accelerations by f².
        steps = max(1, int(np.ceil(duration * stretch / settings.dt - 1e-9)))
        times = np.minimum(np.arange(steps + 1) * settings.dt / stretch, duration)
        positions = np.asarray(result(times), dtype=np.float64)
        velocities = np.asarray(result(times, 1), dtype=np.float64) / stretch
        accelerations = np.asarray(result(times, 2), dtype=np.float64) / stretch**2
        excess = max(
            float(np.max(np.abs(velocities) / v_full)),
            float(np.sqrt(np.max(np.abs(accelerations) / a_full))),
        )
        if excess <= 1.0:
            break
        stretch *= excess * 1.001
    positions[0], positions[-1] = knots[0], knots[-1]
    velocities[0] = velocities[-1] = 0.0
    return TimedTrajectory(
        dt=settings.dt, positions=positions, velocities=velocities, accelerations=accelerations
    )


def _trajectory_valid(
    trajectory: TimedTrajectory,
    speeds: FloatArray,
    is_valid: Callable[[FloatArray], bool],
    step_s: float,
) -> bool:
    positions = trajectory.positions
    # Check samples no more than `step_s` apart in the time metric (always the last one).
    gaps = np.linalg.norm(np.diff(positions, axis=0) / speeds, axis=1)
    travelled = np.r_[0.0, np.cumsum(gaps)]
    marks = np.unique(np.searchsorted(travelled, np.arange(0.0, travelled[-1], step_s)))
    indices = np.unique(np.r_[marks, len(positions) - 1])
    return all(is_valid(positions[i]) for i in indices)


def _subdivide(points: FloatArray, speeds: FloatArray, step_s: float) -> FloatArray:
    out = [points[0]]
    for a, b in itertools.pairwise(points):
        n = max(1, int(np.ceil(float(np.linalg.norm((b - a) / speeds)) / step_s)))
        out.extend(a + (b - a) * (k / n) for k in range(1, n + 1))
    return np.vstack(out)


def _without_repeats(points: FloatArray) -> FloatArray:
    keep = [0]
    for i in range(1, len(points)):
        if np.max(np.abs(points[i] - points[keep[-1]])) > 1e-9:
            keep.append(i)
    return points[keep]
