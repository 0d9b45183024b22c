"""The real safety property: under the law, a robot never brings itself within C of a worker.

10,000 seeded 3-D approaches (tests/robot/safety/closed_loop.py describes the model), then
negative controls that show the same harness does catch unsafe laws.
"""

from __future__ import annotations

import numpy as np

from robot.safety import SSMParameters
from tests.robot.safety.closed_loop import sample_approaches, simulate

PARAMS = SSMParameters()
C = PARAMS.intrusion_distance_m
FLOAT_SLACK = 1e-9  # m


def test_ten_thousand_approaches_never_fall_below_c() -> None:
    approaches = sample_approaches(10_000, seed=20240601, params=PARAMS)
    outcome = simulate(approaches, PARAMS)
    worst = int(np.argmin(outcome.min_separation_m))
    assert outcome.min_separation_m[worst] >= C - FLOAT_SLACK, (
        f"approach {worst} reached {outcome.min_separation_m[worst]:.6f} m < C = {C} m"
    )
    # Not vacuous: most approaches made the SSM brake or stop the robot, and the law is tight,
    # not merely timid: robots still moved toward their worker within a millimetre of C.
    assert outcome.braked.mean() > 0.5
    assert outcome.stopped_by_ssm.sum() > 3_000
    closest_robot_motion = outcome.min_separation_approaching_m
    assert closest_robot_motion.min() >= C - FLOAT_SLACK
    assert (closest_robot_motion < C + 1e-3).sum() > 100


def test_eq6_is_exact_for_head_on_motion() -> None:
    approaches = sample_approaches(1_000, seed=7, params=PARAMS, head_on_only=True)
    outcome = simulate(approaches, PARAMS, use_point_speed=False)
    assert outcome.min_separation_m.min() >= C - FLOAT_SLACK
    assert outcome.min_separation_m.min() - C < 1e-6


# --- negative controls: the harness catches unsafe laws (1,000 approaches each) -------------------


def _intrusions(outcome_min_separation: np.ndarray, depth_m: float) -> int:
    return int((outcome_min_separation < C - depth_m).sum())


def test_eq6_alone_lets_an_obliquely_braking_robot_intrude() -> None:
    # The paper's law on the approach component alone assumes the robot stops in v_rh/a_s; braking
    # along an oblique path takes |v|/a_s, during which the worker keeps coming. This is why the
    # sensor reports the point's full speed and the monitor uses it. (88 intrusions, up to 3 mm.)
    approaches = sample_approaches(1_000, seed=11, params=PARAMS)
    outcome = simulate(approaches, PARAMS, use_point_speed=False)
    assert _intrusions(outcome.min_separation_m, FLOAT_SLACK) > 40
    intruded = outcome.min_separation_m < C - FLOAT_SLACK
    assert not np.any(intruded & approaches.head_on)


def test_assuming_a_standing_worker_is_unsafe() -> None:
    # The original ssm_safety node defaults v_h to 0. (361 approaches end over 1 cm inside C.)
    approaches = sample_approaches(1_000, seed=11, params=PARAMS)
    outcome = simulate(approaches, PARAMS, law_params=SSMParameters(human_speed_mps=0.0))
    assert _intrusions(outcome.min_separation_m, 0.01) > 200


def test_rate_limited_braking_is_unsafe() -> None:
    # The original ssm_safety node lowers s by at most 2 per second. (78 over 1 mm, up to 32 mm.)
    approaches = sample_approaches(1_000, seed=11, params=PARAMS)
    outcome = simulate(approaches, PARAMS, max_decrease_per_s=2.0)
    assert _intrusions(outcome.min_separation_m, 1e-3) > 40


def test_a_drive_slower_than_the_assumed_reaction_time_intrudes() -> None:
    # T_r must cover the whole latency: 20 ms more in the world than in the law. (251 intrusions.)
    approaches = sample_approaches(1_000, seed=11, params=PARAMS)
    slower_world = SSMParameters(reaction_time_s=PARAMS.reaction_time_s + 0.02)
    outcome = simulate(approaches, slower_world, law_params=PARAMS)
    assert _intrusions(outcome.min_separation_m, FLOAT_SLACK) > 120
