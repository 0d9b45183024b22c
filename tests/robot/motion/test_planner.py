"""OMPL planning through plain callables: a 2-D toy world, no simulator involved."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robot.errors import PlanningError
from robot.motion.objective import path_cost, ssm_slowdown
from robot.motion.planner import (
    MotionProblem,
    PlannerSettings,
    PlanningCallbacks,
    PlanStatus,
    plan_motion,
)
from robot.motion.space import JointSpace
from robot.ssm import SSMParameters

SPACE = JointSpace(lower=(0.0, 0.0), upper=(4.0, 4.0), max_velocity=(1.0, 1.0))


def wall_with_gap(q: np.ndarray) -> bool:
    """Free except a wall at x ∈ [1.8, 2.2] with a gap at y ∈ [3.2, 3.6]."""
    x, y = q
    return not (1.8 <= x <= 2.2 and not 3.2 <= y <= 3.6)


def wall_with_gap_shrunk(q: np.ndarray, margin: float) -> bool:
    x, y = q
    in_wall = 1.8 + margin <= x <= 2.2 - margin and not 3.2 - margin <= y <= 3.6 + margin
    return not in_wall


def segments_free(path: np.ndarray, valid, step: float = 0.005) -> bool:
    dense = SPACE.interpolate(path, max_step_s=step)
    return all(valid(q) for q in dense)


def test_straight_line_is_taken_when_free() -> None:
    plan = plan_motion(
        SPACE,
        MotionProblem.of(np.array([0.5, 0.5]), np.array([[3.5, 0.5]])),
        PlanningCallbacks(is_valid=lambda q: True),
        PlannerSettings(),
    )
    assert plan.status is PlanStatus.SUCCESS
    assert len(plan.path) == 2
    assert plan.length_s == pytest.approx(3.0)


def test_rrt_connect_finds_the_gap_and_the_path_is_valid() -> None:
    plan = plan_motion(
        SPACE,
        MotionProblem.of(np.array([0.5, 0.5]), np.array([[3.5, 0.5]])),
        PlanningCallbacks(is_valid=wall_with_gap),
        PlannerSettings(first_path_timeout_s=2.0, simplify_time_s=0.05),
    )
    assert plan.status is PlanStatus.SUCCESS
    assert plan.path[0] == pytest.approx([0.5, 0.5])
    assert plan.path[-1] == pytest.approx([3.5, 0.5])
    # Motions are checked every `resolution_s`, so a corner may be clipped by less than that:
    # densely sampled, the path stays out of the wall shrunk by one resolution step.
    assert segments_free(plan.path, lambda q: wall_with_gap_shrunk(q, 0.01))
    assert plan.length_s > 6.3  # via the gap: at least 3.0 + 0.4 + 3.0
    assert plan.first_path_time_s <= plan.planning_time_s


def test_any_goal_of_the_set_may_be_reached() -> None:
    goals = np.array([[3.5, 0.5], [3.5, 3.9]])
    blocked_low = lambda q: wall_with_gap(q) and not (q[0] > 3.0 and q[1] < 1.0 and q[0] > 3.4)  # noqa: E731
    plan = plan_motion(
        SPACE,
        MotionProblem.of(np.array([0.5, 3.4]), goals),
        PlanningCallbacks(is_valid=blocked_low),
        PlannerSettings(),
    )
    assert plan.status is PlanStatus.SUCCESS
    assert plan.goal_index == 1
    assert plan.path[-1] == pytest.approx(goals[1])


def test_invalid_start_and_goals_are_reported() -> None:
    problem = MotionProblem.of(np.array([2.0, 1.0]), np.array([[3.5, 0.5]]))
    plan = plan_motion(SPACE, problem, PlanningCallbacks(wall_with_gap), PlannerSettings())
    assert plan.status is PlanStatus.INVALID_START
    problem = MotionProblem.of(np.array([0.5, 0.5]), np.array([[2.0, 1.0], [2.1, 0.2]]))
    plan = plan_motion(SPACE, problem, PlanningCallbacks(wall_with_gap), PlannerSettings())
    assert plan.status is PlanStatus.INVALID_GOAL
    assert not plan.succeeded and plan.path.shape == (0, 2)


def test_unreachable_goal_gives_no_path_within_the_budget() -> None:
    closed = lambda q: not (1.8 <= q[0] <= 2.2)  # noqa: E731 (a wall with no gap)
    plan = plan_motion(
        SPACE,
        MotionProblem.of(np.array([0.5, 0.5]), np.array([[3.5, 0.5]])),
        PlanningCallbacks(closed),
        PlannerSettings(first_path_timeout_s=0.2),
    )
    assert plan.status is PlanStatus.NO_PATH
    assert plan.planning_time_s < 1.5


def test_cancel_stops_the_search() -> None:
    closed = lambda q: not (1.8 <= q[0] <= 2.2)  # noqa: E731
    plan = plan_motion(
        SPACE,
        MotionProblem.of(np.array([0.5, 0.5]), np.array([[3.5, 0.5]])),
        PlanningCallbacks(closed),
        PlannerSettings(first_path_timeout_s=5.0),
        cancel=lambda: True,
    )
    assert plan.status is PlanStatus.CANCELLED
    assert plan.planning_time_s < 1.0


def test_malformed_requests_raise_with_the_shapes() -> None:
    with pytest.raises(PlanningError, match=r"start must be \(2,\)"):
        plan_motion(
            SPACE,
            MotionProblem((0.0,), ((1.0, 1.0),)),
            PlanningCallbacks(lambda q: True),
            PlannerSettings(),
        )
    with pytest.raises(PlanningError, match="outside the joint limits"):
        plan_motion(
            SPACE,
            MotionProblem((0.0, 5.0), ((1.0, 1.0),)),
            PlanningCallbacks(lambda q: True),
            PlannerSettings(),
        )
    with pytest.raises(PlanningError, match="at least one goal"):
        plan_motion(
            SPACE,
            MotionProblem((0.0, 0.0), ()),
            PlanningCallbacks(lambda q: True),
            PlannerSettings(),
        )


def worker_near_the_straight_line(q: np.ndarray) -> float:
    """Separation (m) from a 'worker' standing at (2, 1) in the toy plane."""
    return math.dist((float(q[0]), float(q[1])), (2.0, 1.0))


def test_human_aware_improvement_detours_around_the_worker() -> None:
    problem = MotionProblem.of(np.array([0.2, 1.0]), np.array([[3.8, 1.0]]))
    callbacks = PlanningCallbacks(is_valid=lambda q: True, separation=worker_near_the_straight_line)
    plain = plan_motion(SPACE, problem, callbacks, PlannerSettings())
    improved = plan_motion(SPACE, problem, callbacks, PlannerSettings(improve_time_s=1.0))
    assert plain.status is improved.status is PlanStatus.SUCCESS
    assert len(plain.path) == 2  # the straight line through the worker
    assert improved.improved
    assert improved.cost_s < 0.8 * plain.cost_s
    assert improved.length_s > plain.length_s  # it pays length to keep away
    closest = min(
        worker_near_the_straight_line(q) for q in SPACE.interpolate(improved.path, max_step_s=0.01)
    )
    assert closest > 0.6


def test_human_aware_cost_is_never_below_the_length() -> None:
    rng = np.random.default_rng(5)
    slowdown = ssm_slowdown(
        worker_near_the_straight_line, SSMParameters(), nominal_speed_mps=1.0, max_slowdown=20.0
    )
    for _ in range(50):
        path = rng.uniform(0.0, 4.0, size=(4, 2))
        cost = path_cost(SPACE, path, slowdown, step_s=0.05)
        assert cost >= SPACE.path_length(path) - 1e-12
        assert cost <= 20.0 * SPACE.path_length(path) + 1e-9


def test_time_metric_weighs_joints_by_their_speed() -> None:
    space = JointSpace(lower=(0.0, -6.0), upper=(3.0, 6.0), max_velocity=(1.0, 2.0))
    assert space.distance(np.array([0.0, 0.0]), np.array([1.0, 0.0])) == pytest.approx(1.0)
    assert space.distance(np.array([0.0, 0.0]), np.array([0.0, 2.0])) == pytest.approx(1.0)
    with pytest.raises(PlanningError, match="positive"):
        JointSpace(lower=(0.0,), upper=(1.0,), max_velocity=(0.0,))
