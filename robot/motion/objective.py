"""The human-aware cost: path length (time metric) × the expected SSM slowdown along it.

λ(q) = 1 / s(q) ≥ 1, where s is the speed override the controller will apply at q given the
predicted worker position (same law, same parameters, `robot.ssm`). A path's cost is
Σ |Δx| · λ̄ over its segments, which is never below its length: the length stays an admissible
heuristic, so OMPL's informed samplers and BIT*'s pruning remain correct.

OMPL 2.x Python bindings dispatch a Python `motionCost` override but never a `stateCost` one, and
`PathLengthOptimizationObjective.motionCostHeuristic` forwards to `motionCost` in C++; so we
subclass the path-length objective and override both, the heuristic returning the plain length.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray
from ompl import base as ob

from robot.motion.space import JointSpace
from robot.ssm import SSMParameters, speed_override

FloatArray = NDArray[np.float64]
Slowdown = Callable[[FloatArray], float]

#: Samples of λ per second of (time-metric) edge length, and the cap per edge.
_SAMPLES_PER_SECOND = 4.0
_MAX_EDGE_SAMPLES = 8
_CACHE_LIMIT = 200_000


def ssm_slowdown(
    separation: Callable[[FloatArray], float],
    params: SSMParameters,
    *,
    nominal_speed_mps: float,
    max_slowdown: float,
) -> Slowdown:
    """Return λ(q) = 1 / s(S(q), v_nominal), capped at `max_slowdown` (≥ 1).

    `separation(q)` is the distance (m) from the robot at q to the predicted worker; the robot's
    approach speed is taken as `nominal_speed_mps` (the worst case: heading straight at her).
    """
    floor = 1.0 / max_slowdown

    def slowdown(q: FloatArray) -> float:
        s = speed_override(separation(q), nominal_speed_mps, params)
        return 1.0 / max(s, floor)

    return slowdown


class CachedSlowdown:
    """Memoise λ per configuration: OMPL asks for the same states many times."""

    def __init__(self, slowdown: Slowdown) -> None:
        self._slowdown = slowdown
        self._cache: dict[tuple[float, ...], float] = {}
        self.evaluations = 0

    def __call__(self, q: FloatArray) -> float:
        key = tuple(float(v) for v in q)
        value = self._cache.get(key)
        if value is None:
            if len(self._cache) > _CACHE_LIMIT:
                self._cache.clear()
            value = self._slowdown(np.asarray(q, dtype=np.float64))
            self._cache[key] = value
            self.evaluations += 1
        return value


def path_cost(space: JointSpace, path: FloatArray, slowdown: Slowdown, *, step_s: float) -> float:
    """Return the human-aware cost (s) of an (N, dof) path, λ sampled every `step_s` (s)."""
    dense = space.interpolate(path, max_step_s=step_s)
    if len(dense) < 2:
        return 0.0
    lam = np.array([slowdown(q) for q in dense])
    lengths = np.linalg.norm(np.diff(dense, axis=0) / space.speeds, axis=1)
    return float(np.sum(lengths * (lam[:-1] + lam[1:]) / 2.0))


class HumanAwareObjective(ob.PathLengthOptimizationObjective):  # type: ignore[misc]
    """OMPL objective: motion cost = length × mean λ along the motion; heuristic = length."""

    def __init__(self, si: ob.SpaceInformation, space: JointSpace, slowdown: Slowdown) -> None:
        super().__init__(si)
        self._si = si
        self._space = space
        self._slowdown = slowdown
        self._dof = space.dof

    def motionCost(self, s1: ob.State, s2: ob.State) -> ob.Cost:  # noqa: N802 (OMPL's name)
        """Return the edge's length times the mean slowdown sampled along it."""
        length = self._si.distance(s1, s2)
        a = self._joints(s1)
        b = self._joints(s2)
        samples = min(_MAX_EDGE_SAMPLES, max(2, math.ceil(length * _SAMPLES_PER_SECOND) + 1))
        total = 0.0
        for k in range(samples):
            total += self._slowdown(a + (b - a) * (k / (samples - 1)))
        return ob.Cost(length * total / samples)

    def motionCostHeuristic(self, s1: ob.State, s2: ob.State) -> ob.Cost:  # noqa: N802
        """Return the plain length: an admissible lower bound because λ ≥ 1."""
        return ob.Cost(self._si.distance(s1, s2))

    def _joints(self, state: ob.State) -> FloatArray:
        return self._space.from_planning(np.array([state[i] for i in range(self._dof)]))
