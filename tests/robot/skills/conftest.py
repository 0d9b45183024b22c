"""Executors of the case-study station sharing one planning worker process."""

from __future__ import annotations

from collections.abc import Callable, Iterator

import pytest

from robot.motion.worker import PlanningWorker
from robot.scene.layout import StationLayout
from robot.skills.executor import RobotExecutor
from robot.skills.steps import Tool

ALL_TOOLS = frozenset({Tool.GRIPPER, Tool.SCREWDRIVER})


@pytest.fixture(scope="session")
def planning_worker() -> Iterator[PlanningWorker]:
    """One planning process for the whole session (it starts in about a second)."""
    with PlanningWorker(seed=5) as worker:
        yield worker


@pytest.fixture
def make_executor(
    layout: StationLayout, planning_worker: PlanningWorker
) -> Iterator[Callable[..., RobotExecutor]]:
    """Return a factory of executors (closed after the test) that plan in the shared worker."""
    made: list[RobotExecutor] = []

    def make(**options: object) -> RobotExecutor:
        executor = RobotExecutor(layout, planner=planning_worker, **options)  # type: ignore[arg-type]
        made.append(executor)
        return executor

    yield make
    for executor in made:
        executor.close()
