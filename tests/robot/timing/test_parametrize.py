"""toppra timing: limits (with margin) hold on the executed samples, endpoints are exact, and a
spline that leaves the checked polyline is refitted or replaced by the exact polyline."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from robot.errors import TimingError
from robot.timing.parametrize import TimingMethod, TimingSettings, time_parametrize
from robot.timing.trajectory import TimedTrajectory, linear_segments, stretched

VMAX = np.array([1.0, 2.094, 2.094, 3.142, 3.142, 3.142, 3.142])
AMAX = np.array([2.0, 3.0, 3.0, 3.0, 5.0, 5.0, 5.0])


def _random_walk(seed: int, n: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.cumsum(rng.normal(0.0, 0.4, size=(n, 7)), axis=0)


def _distance_to_polyline(q: np.ndarray, polyline: np.ndarray) -> float:
    best = np.inf
    for a, b in itertools.pairwise(polyline):
        d = b - a
        t = np.clip(np.dot(q - a, d) / max(np.dot(d, d), 1e-12), 0.0, 1.0)
        best = min(best, float(np.linalg.norm(q - (a + t * d))))
    return best


@pytest.mark.parametrize("n", [2, 3, 6, 12])
def test_limits_hold_on_every_sample_and_the_ends_are_exact(n: int) -> None:
    waypoints = _random_walk(n, n)
    result = time_parametrize(waypoints, max_velocity=VMAX, max_acceleration=AMAX)
    trajectory = result.trajectory
    assert result.method is TimingMethod.SPLINE
    assert np.max(np.abs(trajectory.velocities) / VMAX) <= 1.0 + 1e-9
    assert np.max(np.abs(trajectory.accelerations) / AMAX) <= 1.0 + 1e-9
    assert trajectory.start == pytest.approx(waypoints[0])
    assert trajectory.end == pytest.approx(waypoints[-1])
    assert np.all(trajectory.velocities[0] == 0.0) and np.all(trajectory.velocities[-1] == 0.0)
    # Time-optimal: a limit is actually reached (toppra is not just slow).
    ratio = max(
        np.max(np.abs(trajectory.velocities) / VMAX),
        np.max(np.abs(trajectory.accelerations) / AMAX),
    )
    assert ratio > 0.9


def test_sampled_velocities_match_the_positions() -> None:
    trajectory = time_parametrize(
        _random_walk(3, 5), max_velocity=VMAX, max_acceleration=AMAX
    ).trajectory
    finite_difference = np.diff(trajectory.positions, axis=0) / trajectory.dt
    mean_velocity = (trajectory.velocities[1:] + trajectory.velocities[:-1]) / 2
    assert np.max(np.abs(finite_difference - mean_velocity)) < 0.02


def test_a_spline_leaving_the_polyline_is_refitted_then_replaced() -> None:
    corner = np.array([[0.0] * 7, [1.5] + [0.0] * 6, [1.5, 2.0] + [0.0] * 5])

    def near_polyline(tolerance: float):
        return lambda q: _distance_to_polyline(q, corner) <= tolerance

    loose = time_parametrize(
        corner, max_velocity=VMAX, max_acceleration=AMAX, is_valid=near_polyline(1.0)
    )
    assert loose.method is TimingMethod.SPLINE and loose.refits == 0
    medium = time_parametrize(
        corner, max_velocity=VMAX, max_acceleration=AMAX, is_valid=near_polyline(0.03)
    )
    assert medium.method is TimingMethod.DENSE_SPLINE and medium.refits == 1
    exact = time_parametrize(
        corner, max_velocity=VMAX, max_acceleration=AMAX, is_valid=near_polyline(1e-6)
    )
    assert exact.method is TimingMethod.LINEAR and exact.refits == 2
    assert all(_distance_to_polyline(q, corner) < 1e-9 for q in exact.trajectory.positions)
    assert exact.trajectory.duration >= loose.trajectory.duration


def test_linear_segments_stop_at_corners_within_limits() -> None:
    waypoints = _random_walk(9, 4)
    trajectory = linear_segments(waypoints, max_velocity=VMAX, max_acceleration=AMAX)
    assert np.max(np.abs(trajectory.velocities) / VMAX) <= 1.0 + 1e-9
    assert np.max(np.abs(trajectory.accelerations) / AMAX) <= 1.0 + 1e-9
    for corner in waypoints:
        distances = np.linalg.norm(trajectory.positions - corner, axis=1)
        index = int(np.argmin(distances))
        assert distances[index] < 1e-9
        assert np.allclose(trajectory.velocities[index], 0.0)


def test_stretching_slows_down_by_the_factor() -> None:
    trajectory = time_parametrize(
        _random_walk(4, 3), max_velocity=VMAX, max_acceleration=AMAX
    ).trajectory
    slow = stretched(trajectory, 2.0)
    assert slow.duration == pytest.approx(2.0 * trajectory.duration, abs=trajectory.dt)
    assert np.max(np.abs(slow.velocities)) == pytest.approx(
        np.max(np.abs(trajectory.velocities)) / 2, rel=0.02
    )
    assert slow.end == pytest.approx(trajectory.end)
    with pytest.raises(TimingError, match="≥ 1"):
        stretched(trajectory, 0.5)


def test_hold_and_state_lookup() -> None:
    q = np.arange(7.0)
    hold = TimedTrajectory.hold(q, 0.1)
    assert hold.duration == pytest.approx(0.1)
    position, velocity = hold.state_at(0.05)
    assert position == pytest.approx(q) and np.all(velocity == 0.0)
    moving = time_parametrize(
        np.vstack([q, q + 1.0]), max_velocity=VMAX, max_acceleration=AMAX
    ).trajectory
    middle, _ = moving.state_at(moving.duration / 2)
    assert middle == pytest.approx(q + 0.5, abs=0.02)
    assert moving.state_at(10.0)[0] == pytest.approx(q + 1.0)


def test_degenerate_and_malformed_inputs() -> None:
    q = np.zeros(7)
    result = time_parametrize(np.vstack([q, q]), max_velocity=VMAX, max_acceleration=AMAX)
    assert result.method is TimingMethod.STATIONARY and result.trajectory.duration == 0.0
    with pytest.raises(TimingError, match="matching the limits"):
        time_parametrize(np.zeros((3, 6)), max_velocity=VMAX, max_acceleration=AMAX)
    with pytest.raises(TimingError, match="positive"):
        time_parametrize(np.zeros((3, 7)), max_velocity=-VMAX, max_acceleration=AMAX)
    assert TimingSettings().margin == pytest.approx(0.05)
