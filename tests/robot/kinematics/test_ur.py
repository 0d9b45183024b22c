"""UR kinematics: the DH forward map and the analytic inverse (all branches)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robot.errors import KinematicsError
from robot.kinematics.ur import (
    UR10E_DH,
    dh_transform,
    forward_kinematics,
    inverse_kinematics,
    nearest_within_limits,
)

joint_angles = st.lists(
    st.floats(min_value=-math.pi, max_value=math.pi, allow_nan=False), min_size=6, max_size=6
)


def _same_angles(a: np.ndarray, b: np.ndarray) -> bool:
    return bool(np.max(np.abs((a - b + math.pi) % (2 * math.pi) - math.pi)) < 1e-6)


def test_zero_pose_matches_the_dh_table_by_hand() -> None:
    # At θ = 0 the UR arm lies along −x: x = a2 + a3, y = −(d4 + d6), z = d1 − d5.
    flange = forward_kinematics(UR10E_DH, np.zeros(6))
    d, a = UR10E_DH.d, UR10E_DH.a
    assert flange[:3, 3] == pytest.approx([a[1] + a[2], -(d[3] + d[5]), d[0] - d[4]], abs=1e-12)
    assert flange[:3, :3] == pytest.approx(np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]]), abs=1e-12)


def test_dh_transform_is_rigid() -> None:
    t = dh_transform(0.3, 0.1, -0.5, math.pi / 2)
    assert t[:3, :3] @ t[:3, :3].T == pytest.approx(np.eye(3), abs=1e-12)
    assert np.linalg.det(t[:3, :3]) == pytest.approx(1.0)


@settings(max_examples=300, deadline=None)
@given(joint_angles)
def test_inverse_contains_the_configuration_that_made_the_pose(angles: list[float]) -> None:
    q = np.array(angles)
    pose = forward_kinematics(UR10E_DH, q)
    solutions = inverse_kinematics(UR10E_DH, pose, wrist_reference=q[5])
    assert len(solutions) >= 1
    for solution in solutions:  # every branch reaches the pose (to 1 µm/µrad at the singularity)
        assert forward_kinematics(UR10E_DH, solution) == pytest.approx(pose, abs=1e-6)
    if abs(math.sin(q[4])) > 1e-4:  # off the wrist singularity the branch is recovered
        assert any(_same_angles(s, q) for s in solutions)


def test_generic_pose_has_eight_distinct_branches() -> None:
    q = np.array([0.4, -1.1, 1.3, -0.7, 1.2, 0.5])
    solutions = inverse_kinematics(UR10E_DH, forward_kinematics(UR10E_DH, q))
    assert len(solutions) == 8
    for i in range(8):
        for j in range(i + 1, 8):
            assert not _same_angles(solutions[i], solutions[j])


def test_out_of_reach_pose_has_no_solution() -> None:
    pose = np.eye(4)
    pose[:3, 3] = (3.0, 0.0, 0.5)
    assert inverse_kinematics(UR10E_DH, pose).shape == (0, 6)


def test_malformed_target_is_rejected_with_its_shape() -> None:
    with pytest.raises(KinematicsError, match=r"\(4, 4\)"):
        inverse_kinematics(UR10E_DH, np.eye(3))
    with pytest.raises(KinematicsError, match="6 joint angles"):
        forward_kinematics(UR10E_DH, np.zeros(5))


def test_turns_are_chosen_within_limits_nearest_the_reference() -> None:
    lower = np.array([-2 * math.pi] * 2 + [-math.pi] + [-2 * math.pi] * 3)
    upper = -lower
    q = np.array([3.0, -3.0, 0.5, 0.1, 0.0, 3.1])
    reference = np.array([-3.0, 3.0, 0.5, 0.1, 0.0, -3.0])
    shifted = nearest_within_limits(q, reference, lower, upper)
    assert shifted is not None
    assert shifted == pytest.approx(
        [3.0 - 2 * math.pi, -3.0 + 2 * math.pi, 0.5, 0.1, 0.0, 3.1 - 2 * math.pi]
    )
    # With an elbow limited to ±1 rad, 2 rad has no whole-turn equivalent inside.
    narrow_lower, narrow_upper = lower.copy(), upper.copy()
    narrow_lower[2], narrow_upper[2] = -1.0, 1.0
    assert (
        nearest_within_limits(np.array([0, 0, 2.0, 0, 0, 0]), reference, narrow_lower, narrow_upper)
        is None
    )
