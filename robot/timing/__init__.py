"""Time parametrisation (toppra) of joint paths, pre-sampled for the control loop."""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from robot.timing.parametrize import (
        TimingMethod,
        TimingResult,
        TimingSettings,
        time_parametrize,
    )
    from robot.timing.trajectory import (
        TimedTrajectory,
        linear_segments,
        stretched,
    )

_EXPORTS = {
    "TimingMethod": "robot.timing.parametrize",
    "TimingResult": "robot.timing.parametrize",
    "TimingSettings": "robot.timing.parametrize",
    "time_parametrize": "robot.timing.parametrize",
    "TimedTrajectory": "robot.timing.trajectory",
    "linear_segments": "robot.timing.trajectory",
    "stretched": "robot.timing.trajectory",
}

__all__ = [
    "TimedTrajectory",
    "TimingMethod",
    "TimingResult",
    "TimingSettings",
    "linear_segments",
    "stretched",
    "time_parametrize",
]


def __getattr__(name: str) -> object:
    """Import exported names on first use (PEP 562)."""
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(module), name)
