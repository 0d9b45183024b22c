"""The one documented place for the speed-and-separation monitoring parameters.

Defaults are the parameter set of the SHAREWORK human-aware planner cost (C 0.15 m, a_s 2.5 m/s²,
T_r 0.15 s, v_h 1.6 m/s); see docs/safety.md for their sources and for how to replace them with a
cell's measured values.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from types import MappingProxyType

from robot.safety.errors import SSMParameterError

#: Why each parameter must lie in its range, quoted in the error a user sees.
_RULES: MappingProxyType[str, tuple[bool, str]] = MappingProxyType(
    {
        "intrusion_distance_m": (
            True,
            "C (intrusion distance incl. sensor uncertainty Z_d + Z_r) must be a finite "
            "length >= 0 m",
        ),
        "max_deceleration_mps2": (
            False,
            "a_s (the robot's deceleration toward the worker) must be finite and > 0 m/s²; "
            "take it from the robot's published or measured stopping data",
        ),
        "reaction_time_s": (
            True,
            "T_r (sensing + processing + controller latency, incl. one control period) must be "
            "a finite time >= 0 s",
        ),
        "human_speed_mps": (
            True,
            "v_h (the worker's speed toward the robot) must be finite and >= 0 m/s; use "
            "ISO 13855's K = 1.6 m/s when it is not measured, never 0",
        ),
        "stale_after_s": (
            False,
            "the age beyond which an observation is stale must be finite and > 0 s",
        ),
        "ramp_up_per_s": (
            False,
            "the ramp-up rate of the speed override must be finite and > 0 per second",
        ),
    }
)


@dataclass(frozen=True)
class SSMParameters:
    """Parameters of ISO/TS 15066 speed-and-separation monitoring (Eqs. 5-6 of the design paper).

    All values are SI: metres, seconds, m/s, m/s². `ramp_up_per_s` is in override units (0..1)
    per second. Decreases of the override are never rate-limited.
    """

    intrusion_distance_m: float = 0.15  # C, including the sensor uncertainties Z_d + Z_r
    max_deceleration_mps2: float = 2.5  # a_s
    reaction_time_s: float = 0.15  # T_r
    human_speed_mps: float = 1.6  # v_h (ISO 13855 K when not measured)
    stale_after_s: float = 0.05  # observation age beyond which it is treated as missing
    ramp_up_per_s: float = 2.0  # max increase rate of s (decreases are immediate)

    def __post_init__(self) -> None:
        for field in fields(self):
            value = getattr(self, field.name)
            zero_allowed, rule = _RULES[field.name]
            valid = (
                isinstance(value, int | float)
                and not isinstance(value, bool)
                and math.isfinite(value)
                and (value >= 0.0 if zero_allowed else value > 0.0)
            )
            if not valid:
                raise SSMParameterError(
                    f"SSMParameters.{field.name} = {value!r} is invalid: {rule}."
                )

    @property
    def zero_speed_separation_m(self) -> float:
        """S0 = C + v_h·T_r: the separation at and below which an approaching robot must stop."""
        return self.intrusion_distance_m + self.human_speed_mps * self.reaction_time_s
