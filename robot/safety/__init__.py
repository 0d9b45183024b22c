"""ISO/TS 15066 speed-and-separation monitoring: the law, the monitor and the PyBullet sensor.

One law (`speed_override`, Eqs. 5-6 of the design paper) serves the planner's human-aware cost and
the 500 Hz controller; `SSMParameters` is the one place for its parameters. See docs/safety.md.
"""

from robot.safety.errors import SafetyError, SeparationSensorError, SSMParameterError
from robot.safety.law import max_relative_speed, protective_distance, ramp_limited, speed_override
from robot.safety.parameters import SSMParameters

__all__ = [
    "SSMParameterError",
    "SSMParameters",
    "SafetyError",
    "SeparationSensorError",
    "max_relative_speed",
    "protective_distance",
    "ramp_limited",
    "speed_override",
]
