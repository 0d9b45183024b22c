"""Kinematics of the UR arm from its DH table: forward map and all-branch analytic inverse."""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from robot.kinematics.ur import (
        UR10E_DH,
        DHParameters,
        forward_kinematics,
        inverse_kinematics,
        link_frames,
    )

_EXPORTS = {
    "DHParameters": "robot.kinematics.ur",
    "UR10E_DH": "robot.kinematics.ur",
    "forward_kinematics": "robot.kinematics.ur",
    "inverse_kinematics": "robot.kinematics.ur",
    "link_frames": "robot.kinematics.ur",
}

__all__ = [
    "UR10E_DH",
    "DHParameters",
    "forward_kinematics",
    "inverse_kinematics",
    "link_frames",
]


def __getattr__(name: str) -> object:
    """Import exported names on first use (PEP 562)."""
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(module), name)
