"""The robot layer's exceptions: one root, subclasses by concern.

Outcomes of robot work (no IK, no path, a collision, a stop) are *results* with a status code, not
exceptions; these exceptions mean the input or the environment is wrong and someone must fix it.
"""

from __future__ import annotations


class RobotError(Exception):
    """Root of every exception raised by the robot package."""


class LayoutError(RobotError):
    """The station layout is inconsistent (a missing location, a zero-size box, a bad track)."""


class SimulationError(RobotError):
    """PyBullet refused an operation (a body failed to load, the client is disconnected)."""


class KinematicsError(RobotError):
    """A kinematic input is malformed (wrong shape, not a rigid transform)."""


class PlanningError(RobotError):
    """A motion-planning request is malformed (start out of bounds, no goals, bad budget)."""


class TimingError(RobotError):
    """A path cannot be time-parametrised (fewer than two waypoints, non-positive limits)."""
