"""What the separation sensor reports for one (robot link, worker part) pair at one instant."""

from __future__ import annotations

from dataclasses import dataclass

Point = tuple[float, float, float]


@dataclass(frozen=True)
class SeparationMeasurement:
    """The separation between a robot link's geometry and the worker, and how fast it closes.

    `distance_m` is the shortest distance [m] between the link's collision geometry and the
    worker's capsules (negative when they overlap). `approach_speed_mps` is v_rh [m/s]: the
    nominal (unscaled) velocity of the robot's witness point projected on the direction toward
    the worker, positive when approaching. The worker's own approach is not in it: the law bounds
    it by v_h. `robot_point` and `human_point` are the witness points in world coordinates [m];
    `robot_link` and `human_part` are PyBullet link indices (-1: the base). `time_s` is when the
    scene was observed. `robot_point_speed_mps` is the witness point's full nominal speed |v|
    [m/s] when known; the law then takes the stopping time from it (robot.safety.law).
    """

    distance_m: float
    approach_speed_mps: float
    robot_point: Point
    human_point: Point
    robot_link: int
    human_part: int
    time_s: float
    robot_point_speed_mps: float | None = None
