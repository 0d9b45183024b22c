"""Where planning runs: in a worker process (default) or in the caller's process.

Both satisfy `PlannerBackend`; the in-process one exists for benchmarks and for callers that
accept the crash risk (and for environments that cannot spawn processes).
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from robot.motion.planner import MotionPlan, MotionProblem, PlannerSettings, plan_motion
from robot.motion.space import JointSpace
from robot.motion.worker import CallbacksFactory


class PlannerBackend(Protocol):
    """Something that answers planning requests."""

    def plan(
        self,
        space: JointSpace,
        factory: CallbacksFactory,
        problem: MotionProblem,
        settings: PlannerSettings,
    ) -> MotionPlan:
        """Return a plan (never raises for planning failures: they are statuses)."""
        ...

    def cancel(self) -> None:
        """Ask a running request to stop early."""
        ...

    def close(self) -> None:
        """Release the backend's resources."""
        ...


@runtime_checkable
class _Closable(Protocol):
    def close(self) -> None: ...


class InProcessPlanner:
    """Plans in the calling process, caching what factories build between requests."""

    def __init__(self) -> None:
        self._cache: dict[object, object] = {}
        self._cancelled = False

    def plan(
        self,
        space: JointSpace,
        factory: CallbacksFactory,
        problem: MotionProblem,
        settings: PlannerSettings,
    ) -> MotionPlan:
        """Build the callbacks here and plan."""
        self._cancelled = False
        callbacks = factory.build(self._cache)
        return plan_motion(space, problem, callbacks, settings, cancel=lambda: self._cancelled)

    def cancel(self) -> None:
        """Stop the running request at the planner's next check."""
        self._cancelled = True

    def close(self) -> None:
        """Close whatever the factories built (simulations)."""
        for value in self._cache.values():
            if isinstance(value, _Closable):
                value.close()
        self._cache.clear()
