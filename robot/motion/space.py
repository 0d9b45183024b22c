"""The planning space: joint vectors scaled by their speed limits, so distance is time.

A configuration q (track metres, joints radians) maps to x = q / v_max (seconds at full speed).
Euclidean distance in x is a time-based metric that weighs a metre of track against a radian of
shoulder by what each costs to move, and OMPL's informed samplers, which assume a Euclidean
space, stay valid because the space *is* Euclidean in x.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from robot.errors import PlanningError

FloatArray = NDArray[np.float64]


@dataclass(frozen=True, slots=True)
class JointSpace:
    """Joint limits (lower, upper) and speed limits, one entry per degree of freedom."""

    lower: tuple[float, ...]
    upper: tuple[float, ...]
    max_velocity: tuple[float, ...]  # m/s or rad/s per joint, > 0

    def __post_init__(self) -> None:
        n = len(self.lower)
        if n == 0 or len(self.upper) != n or len(self.max_velocity) != n:
            raise PlanningError(
                "JointSpace needs equal-length, non-empty lower, upper and max_velocity tuples"
            )
        if any(v <= 0.0 for v in self.max_velocity):
            raise PlanningError(f"every max_velocity must be positive, got {self.max_velocity}")
        if any(lo >= hi for lo, hi in zip(self.lower, self.upper, strict=True)):
            raise PlanningError(
                f"lower limits must be below upper limits: {self.lower} {self.upper}"
            )

    @property
    def dof(self) -> int:
        """Return the number of degrees of freedom."""
        return len(self.lower)

    @property
    def speeds(self) -> FloatArray:
        """Return the (dof,) speed limits."""
        return np.array(self.max_velocity)

    def to_planning(self, q: FloatArray) -> FloatArray:
        """Return the planning coordinates x = q / v_max (seconds) of a (dof,) or (N, dof) array."""
        scaled: FloatArray = np.asarray(q, dtype=np.float64) / self.speeds
        return scaled

    def from_planning(self, x: FloatArray) -> FloatArray:
        """Return joint values q = x · v_max of planning coordinates (dof,) or (N, dof)."""
        joints: FloatArray = np.asarray(x, dtype=np.float64) * self.speeds
        return joints

    def distance(self, a: FloatArray, b: FloatArray) -> float:
        """Return the time-metric distance (s) between two (dof,) configurations."""
        return float(np.linalg.norm((np.asarray(b) - np.asarray(a)) / self.speeds))

    def path_length(self, path: FloatArray) -> float:
        """Return the time-metric length (s) of an (N, dof) piecewise-linear path."""
        points = np.asarray(path, dtype=np.float64)
        if len(points) < 2:
            return 0.0
        return float(np.sum(np.linalg.norm(np.diff(points, axis=0) / self.speeds, axis=1)))

    def contains(self, q: FloatArray, *, tolerance: float = 1e-9) -> bool:
        """Return whether the (dof,) configuration `q` is within the limits."""
        values = np.asarray(q, dtype=np.float64)
        return bool(
            values.shape == (self.dof,)
            and np.all(values >= np.array(self.lower) - tolerance)
            and np.all(values <= np.array(self.upper) + tolerance)
        )

    def interpolate(self, path: FloatArray, *, max_step_s: float) -> FloatArray:
        """Return the (M, dof) path with points inserted so no step exceeds `max_step_s` (s)."""
        points = np.asarray(path, dtype=np.float64)
        if len(points) < 2:
            return points.copy()
        out = [points[0]]
        for a, b in itertools.pairwise(points):
            steps = max(1, int(np.ceil(self.distance(a, b) / max_step_s)))
            for k in range(1, steps + 1):
                out.append(a + (b - a) * (k / steps))
        return np.vstack(out)
