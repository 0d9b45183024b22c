"""The planning worker process: answers, survives bad requests, and its crashes stay contained."""

from __future__ import annotations

import os
import signal
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
import pytest

from robot.motion.planner import MotionProblem, PlannerSettings, PlanningCallbacks, PlanStatus
from robot.motion.space import JointSpace
from robot.motion.worker import PlanningWorker

SPACE = JointSpace(lower=(0.0, 0.0), upper=(4.0, 4.0), max_velocity=(1.0, 1.0))
PROBLEM = MotionProblem.of(np.array([0.5, 0.5]), np.array([[3.5, 0.5]]))


def _gap_wall(q: np.ndarray) -> bool:
    return not (1.8 <= q[0] <= 2.2 and not 3.2 <= q[1] <= 3.6)


def _closed_wall(q: np.ndarray) -> bool:
    return not (1.8 <= q[0] <= 2.2)


@dataclass(frozen=True)
class WallFactory:
    """Picklable: builds the toy callbacks in the child process."""

    closed: bool = False
    delay_s: float = 0.0
    fail: bool = False

    def build(self, cache: dict[object, object]) -> PlanningCallbacks:
        cache["builds"] = int(cache.get("builds", 0)) + 1  # type: ignore[call-overload]
        if self.delay_s:
            time.sleep(self.delay_s)
        if self.fail:
            raise ValueError("the scene could not be built")
        return PlanningCallbacks(is_valid=_closed_wall if self.closed else _gap_wall)


@pytest.fixture(scope="module")
def worker() -> Iterator[PlanningWorker]:
    with PlanningWorker(seed=11, deadline_slack_s=1.0) as w:
        yield w


def test_the_worker_plans_in_another_process(worker: PlanningWorker) -> None:
    plan = worker.plan(SPACE, WallFactory(), PROBLEM, PlannerSettings())
    assert plan.status is PlanStatus.SUCCESS
    assert worker.pid is not None and worker.pid != os.getpid()
    assert plan.path[-1] == pytest.approx([3.5, 0.5])


def test_an_exception_in_a_request_is_an_error_and_the_worker_lives_on(
    worker: PlanningWorker,
) -> None:
    worker.start()
    pid = worker.pid
    plan = worker.plan(SPACE, WallFactory(fail=True), PROBLEM, PlannerSettings())
    assert plan.status is PlanStatus.ERROR
    assert "could not be built" in plan.message
    assert worker.pid == pid and worker.alive
    assert worker.plan(SPACE, WallFactory(), PROBLEM, PlannerSettings()).succeeded


def test_a_killed_worker_gives_an_error_and_the_next_request_works(worker: PlanningWorker) -> None:
    worker.start()
    victim = worker.pid
    assert victim is not None
    killer = threading.Timer(0.3, os.kill, args=(victim, signal.SIGKILL))
    killer.start()
    plan = worker.plan(SPACE, WallFactory(delay_s=3.0), PROBLEM, PlannerSettings())
    killer.join()
    assert plan.status is PlanStatus.ERROR
    assert "died" in plan.message
    assert plan.planning_time_s < 2.5
    after = worker.plan(SPACE, WallFactory(), PROBLEM, PlannerSettings())
    assert after.status is PlanStatus.SUCCESS
    assert worker.pid != victim


def test_a_hung_request_is_cut_off_at_its_deadline(worker: PlanningWorker) -> None:
    settings = PlannerSettings(first_path_timeout_s=0.1, simplify_time_s=0.0)
    plan = worker.plan(SPACE, WallFactory(delay_s=4.0), PROBLEM, settings)
    assert plan.status is PlanStatus.ERROR
    assert "deadline" in plan.message
    assert plan.planning_time_s < 3.0
    assert worker.plan(SPACE, WallFactory(), PROBLEM, PlannerSettings()).succeeded


def test_cancel_ends_a_running_request(worker: PlanningWorker) -> None:
    worker.start()
    canceller = threading.Timer(0.3, worker.cancel)
    canceller.start()
    started = time.perf_counter()
    plan = worker.plan(
        SPACE, WallFactory(closed=True), PROBLEM, PlannerSettings(first_path_timeout_s=5.0)
    )
    canceller.join()
    assert plan.status is PlanStatus.CANCELLED
    assert time.perf_counter() - started < 2.0
