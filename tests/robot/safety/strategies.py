"""Hypothesis strategies shared by the safety tests: physically meaningful parameter ranges."""

from __future__ import annotations

from hypothesis import strategies as st

from robot.safety import SSMParameters


def finite(low: float, high: float) -> st.SearchStrategy[float]:
    """Floats in [low, high], no NaN, no subnormals (distances below 1e-308 m mean nothing)."""
    return st.floats(low, high, allow_nan=False, allow_infinity=False, allow_subnormal=False)


#: Parameter sets around the cell's, including the degenerate v_h = 0, T_r = 0 and C = 0.
parameters = st.builds(
    SSMParameters,
    intrusion_distance_m=finite(0.0, 1.0),
    max_deceleration_mps2=finite(0.05, 20.0),
    reaction_time_s=finite(0.0, 1.0),
    human_speed_mps=finite(0.0, 3.0),
)
#: Separations [m], including negative ones (overlapping geometry).
separations = finite(-10.0, 10.0)
#: Robot point speeds toward the worker [m/s], negative when moving away.
approach_speeds = finite(-10.0, 10.0)
#: Any float at all, for the "no input breaks the law" properties.
any_float = st.floats(allow_nan=True, allow_infinity=True)
