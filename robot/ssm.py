"""The speed-and-separation monitoring API the robot layer uses, from `robot.safety`.

One import point for every module of `robot` (planner cost, control loop, held-piece pair), so
that the planner's human-aware cost and the 500 Hz controller use one law with one parameter
set: `SSMParameters`, `speed_override`, `SeparationMeasurement`, `SeparationSensor` and the
fail-safe `SpeedMonitor` (see docs/safety.md).
"""

from robot.safety import (
    SeparationMeasurement,
    SeparationSensor,
    SpeedMonitor,
    SSMParameters,
    speed_override,
)

__all__ = [
    "SSMParameters",
    "SeparationMeasurement",
    "SeparationSensor",
    "SpeedMonitor",
    "speed_override",
]
