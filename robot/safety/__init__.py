"""ISO/TS 15066 speed-and-separation monitoring: the law, the monitor and the PyBullet sensor.

One law (`speed_override`, Eqs. 5-6 of the design paper) serves the planner's human-aware cost and
the 500 Hz controller; `SSMParameters` is the one place for its parameters; `SpeedMonitor` makes it
fail-safe over time; `SeparationSensor` measures separation between link geometry and the worker.
See docs/safety.md.
"""

from robot.safety.batch import max_relative_speed_batch, ramp_limited_batch, speed_override_batch
from robot.safety.errors import SafetyError, SeparationSensorError, SSMParameterError
from robot.safety.law import max_relative_speed, protective_distance, ramp_limited, speed_override
from robot.safety.measurement import SeparationMeasurement
from robot.safety.monitor import MonitorDecision, MonitorReport, MonitorStatus, SpeedMonitor
from robot.safety.parameters import SSMParameters
from robot.safety.sensor import SeparationSensor

__all__ = [
    "MonitorDecision",
    "MonitorReport",
    "MonitorStatus",
    "SSMParameterError",
    "SSMParameters",
    "SafetyError",
    "SeparationMeasurement",
    "SeparationSensor",
    "SeparationSensorError",
    "SpeedMonitor",
    "max_relative_speed",
    "max_relative_speed_batch",
    "protective_distance",
    "ramp_limited",
    "ramp_limited_batch",
    "speed_override",
    "speed_override_batch",
]
