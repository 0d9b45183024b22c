"""The vectorised law and ramp agree exactly with the scalar ones they mirror."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from robot.safety import (
    SSMParameters,
    max_relative_speed,
    max_relative_speed_batch,
    ramp_limited,
    ramp_limited_batch,
    speed_override,
    speed_override_batch,
)
from tests.robot.safety.strategies import any_float, approach_speeds, parameters, separations

samples = st.lists(st.tuples(separations | any_float, approach_speeds | any_float), max_size=30)


@given(params=parameters, pairs=samples, oblique=st.booleans(), ratio=st.floats(1.0, 4.0))
def test_batch_override_equals_the_scalar_law_element_by_element(
    params: SSMParameters, pairs: list[tuple[float, float]], oblique: bool, ratio: float
) -> None:
    separation = np.array([p[0] for p in pairs], dtype=np.float64)
    approach = np.array([p[1] for p in pairs], dtype=np.float64)
    with np.errstate(over="ignore"):  # huge inputs are part of the test
        speed = np.abs(approach) * ratio if oblique else None
    batch = speed_override_batch(separation, approach, params, robot_point_speed_mps=speed)
    scalar = [
        speed_override(s, v, params, robot_point_speed_mps=None if speed is None else float(w))
        for s, v, w in zip(
            separation, approach, speed if speed is not None else approach, strict=True
        )
    ]
    np.testing.assert_array_equal(batch, np.array(scalar, dtype=np.float64))
    np.testing.assert_array_equal(
        max_relative_speed_batch(separation, params),
        np.array([max_relative_speed(s, params) for s in separation], dtype=np.float64),
    )


@given(
    params=parameters,
    rows=st.lists(
        st.tuples(st.floats(0, 1), st.floats(-1, 2) | any_float, st.floats(0, 1)), max_size=30
    ),
)
def test_batch_ramp_equals_the_scalar_ramp(
    params: SSMParameters, rows: list[tuple[float, float, float]]
) -> None:
    table = np.array(rows, dtype=np.float64).reshape(-1, 3)
    previous, target, elapsed = table[:, 0], table[:, 1], table[:, 2]
    expected = [ramp_limited(p, t, e, params) for p, t, e in rows]
    np.testing.assert_array_equal(
        ramp_limited_batch(previous, target, elapsed, params), np.array(expected, dtype=np.float64)
    )


def test_batch_broadcasts_a_scalar_approach_over_separations() -> None:
    params = SSMParameters()
    out = speed_override_batch(np.array([0.1, 0.39, 1.0, math.nan]), 1.0, params)
    assert out.shape == (4,)
    assert out[0] == out[1] == out[3] == 0.0
    assert 0.0 < out[2] < 1.0
