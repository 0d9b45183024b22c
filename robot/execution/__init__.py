"""Trajectory execution at 500 Hz on simulated time under speed-and-separation monitoring."""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from robot.execution.control import (
        ControlLoop,
        ControlSettings,
        ExecutionReport,
        ExecutionStatus,
    )

_EXPORTS = {
    "ControlLoop": "robot.execution.control",
    "ControlSettings": "robot.execution.control",
    "ExecutionReport": "robot.execution.control",
    "ExecutionStatus": "robot.execution.control",
}

__all__ = [
    "ControlLoop",
    "ControlSettings",
    "ExecutionReport",
    "ExecutionStatus",
]


def __getattr__(name: str) -> object:
    """Import exported names on first use (PEP 562)."""
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(module), name)
