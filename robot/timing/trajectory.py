"""A time-parametrised joint trajectory, pre-sampled for the 500 Hz control loop.

Evaluating a toppra trajectory costs ~10 µs per scalar call, so trajectories are sampled once on a
fixed grid (default 2 ms) and the control loop interpolates linearly between samples.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from robot.errors import TimingError

FloatArray = NDArray[np.float64]


@dataclass(frozen=True, slots=True)
class TimedTrajectory:
    """Samples every `dt` seconds: positions, velocities, accelerations, each (K, dof)."""

    dt: float
    positions: FloatArray
    velocities: FloatArray
    accelerations: FloatArray

    @property
    def duration(self) -> float:
        """Return the duration in seconds."""
        return (len(self.positions) - 1) * self.dt

    @property
    def start(self) -> FloatArray:
        """Return the (dof,) first configuration."""
        first: FloatArray = self.positions[0]
        return first

    @property
    def end(self) -> FloatArray:
        """Return the (dof,) last configuration."""
        last: FloatArray = self.positions[-1]
        return last

    def state_at(self, t: float) -> tuple[FloatArray, FloatArray]:
        """Return (position, velocity), each (dof,), at time `t` (s), held at the ends."""
        if t <= 0.0:
            return self.positions[0], self.velocities[0]
        last = len(self.positions) - 1
        u = t / self.dt
        i = min(int(u), last - 1) if last > 0 else 0
        if last == 0 or u >= last:
            return self.positions[-1], self.velocities[-1]
        w = u - i
        q = self.positions[i] + w * (self.positions[i + 1] - self.positions[i])
        v = self.velocities[i] + w * (self.velocities[i + 1] - self.velocities[i])
        return q, v

    @staticmethod
    def hold(q: FloatArray, duration_s: float, *, dt: float = 0.002) -> TimedTrajectory:
        """Return a trajectory resting at `q` (dof,) for `duration_s` seconds (a tool action)."""
        steps = max(0, math.ceil(duration_s / dt - 1e-9))
        points = np.repeat(np.asarray(q, dtype=np.float64)[None, :], steps + 1, axis=0)
        zeros = np.zeros_like(points)
        return TimedTrajectory(dt=dt, positions=points, velocities=zeros, accelerations=zeros)

    @staticmethod
    def stationary(q: FloatArray, *, dt: float = 0.002) -> TimedTrajectory:
        """Return a zero-length trajectory resting at `q` (dof,)."""
        point = np.asarray(q, dtype=np.float64)[None, :]
        zeros = np.zeros_like(point)
        return TimedTrajectory(dt=dt, positions=point, velocities=zeros, accelerations=zeros)


def linear_segments(
    waypoints: FloatArray,
    *,
    max_velocity: FloatArray,
    max_acceleration: FloatArray,
    dt: float = 0.002,
) -> TimedTrajectory:
    """Return a trajectory that follows the (N, dof) polyline exactly, stopping at each corner.

    Each segment is a synchronised trapezoidal (or triangular) profile within the (dof,) limits.
    Slower than a spline, but it never leaves the segments the planner checked.
    """
    points = np.asarray(waypoints, dtype=np.float64)
    if points.ndim != 2 or len(points) < 1:
        raise TimingError(f"waypoints must be (N, dof) with N ≥ 1, got shape {points.shape}")
    vmax = np.asarray(max_velocity, dtype=np.float64)
    amax = np.asarray(max_acceleration, dtype=np.float64)
    if np.any(vmax <= 0.0) or np.any(amax <= 0.0):
        raise TimingError("velocity and acceleration limits must be positive")
    positions = [points[:1]]
    velocities = [np.zeros((1, points.shape[1]))]
    accelerations = [np.zeros((1, points.shape[1]))]
    for a, b in itertools.pairwise(points):
        delta = b - a
        moving = np.abs(delta) > 1e-12
        if not np.any(moving):
            continue
        # Path parameter u in [0, 1]: u' ≤ min v_i/|Δ_i|, u'' ≤ min a_i/|Δ_i|.
        u_vel = float(np.min(vmax[moving] / np.abs(delta[moving])))
        u_acc = float(np.min(amax[moving] / np.abs(delta[moving])))
        t_ramp = u_vel / u_acc
        if u_acc * t_ramp * t_ramp >= 1.0:  # triangular: never reaches u_vel
            t_ramp = math.sqrt(1.0 / u_acc)
            u_peak = u_acc * t_ramp
            t_cruise = 0.0
        else:
            u_peak = u_vel
            t_cruise = (1.0 - u_acc * t_ramp * t_ramp) / u_peak
        total = 2 * t_ramp + t_cruise
        # Stretch the segment to a whole number of grid steps (factor f ≥ 1): samples land on
        # the grid exactly, and speeds (÷f) and accelerations (÷f²) only get smaller.
        steps = max(1, math.ceil(total / dt - 1e-9))
        stretch = steps * dt / total
        times = np.arange(1, steps + 1, dtype=np.float64) * (dt / stretch)
        u, ud, udd = _trapezoid(times, t_ramp, t_cruise, u_acc, u_peak)
        positions.append(a + np.outer(u, delta))
        velocities.append(np.outer(ud / stretch, delta))
        accelerations.append(np.outer(udd / stretch**2, delta))
    return TimedTrajectory(
        dt=dt,
        positions=np.vstack(positions),
        velocities=np.vstack(velocities),
        accelerations=np.vstack(accelerations),
    )


def _trapezoid(
    t: FloatArray, t_ramp: float, t_cruise: float, acc: float, peak: float
) -> tuple[FloatArray, FloatArray, FloatArray]:
    u = np.empty_like(t)
    ud = np.empty_like(t)
    udd = np.empty_like(t)
    up = t <= t_ramp
    cruise = (t > t_ramp) & (t <= t_ramp + t_cruise)
    down = t > t_ramp + t_cruise
    u[up] = 0.5 * acc * t[up] ** 2
    ud[up] = acc * t[up]
    udd[up] = acc
    u_ramp = 0.5 * acc * t_ramp**2
    u[cruise] = u_ramp + peak * (t[cruise] - t_ramp)
    ud[cruise] = peak
    udd[cruise] = 0.0
    remaining = 2 * t_ramp + t_cruise - t[down]
    u[down] = 1.0 - 0.5 * acc * remaining**2
    ud[down] = acc * remaining
    udd[down] = -acc
    return np.clip(u, 0.0, 1.0), ud, udd


def stretched(trajectory: TimedTrajectory, factor: float) -> TimedTrajectory:
    """Return `trajectory` played `factor` (≥ 1) times slower, on the same sample grid.

    Speeds divide by the factor and accelerations by its square, so limits stay respected.
    """
    if factor < 1.0 or not math.isfinite(factor):
        raise TimingError(f"a stretch factor must be finite and ≥ 1, got {factor}")
    if factor == 1.0 or len(trajectory.positions) < 2:
        return trajectory
    dt = trajectory.dt
    duration = trajectory.duration * factor
    steps = max(1, math.ceil(duration / dt - 1e-9))
    source = np.minimum(np.arange(steps + 1) * dt / factor, trajectory.duration)
    grid = np.arange(len(trajectory.positions)) * dt

    def resample(values: FloatArray) -> FloatArray:
        return np.column_stack(
            [np.interp(source, grid, values[:, j]) for j in range(values.shape[1])]
        )

    positions = resample(trajectory.positions)
    positions[-1] = trajectory.positions[-1]
    return TimedTrajectory(
        dt=dt,
        positions=positions,
        velocities=resample(trajectory.velocities) / factor,
        accelerations=resample(trajectory.accelerations) / factor**2,
    )
