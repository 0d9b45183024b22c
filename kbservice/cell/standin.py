"""The robot's stand-in for live sessions: each task takes a duration sampled within the plan's
bounds on the session clock, then succeeds. The PyBullet robot replaces it (issue 9)."""

from __future__ import annotations

import random
import threading

from kbservice.cell.clock import ScaledClock
from planner.executive import RobotFeedback, RobotResult, RobotTaskRequest


class StandInRobot:
    """A `RobotPort` on a `ScaledClock`: timers report each task's outcome."""

    def __init__(self, clock: ScaledClock, *, seed: int = 0) -> None:
        self._clock = clock
        self._rng = random.Random(seed)
        self._lock = threading.Lock()
        self._timers: dict[str, tuple[threading.Timer, RobotFeedback]] = {}

    def duration_of(self, task: RobotTaskRequest) -> float:
        """Return a duration (clock seconds) within the task's bounds, most likely near its
        expected value. The upper tenth of the bounds is left out: a timer fires a little late,
        and a sped-up clock turns that lateness into seconds."""
        lower, upper = task.bounds_s
        high = upper if upper is not None else max(lower, task.expected_s) * 1.2
        high = max(lower, high - 0.1 * (high - lower))
        mode = min(max(task.expected_s, lower), high)
        with self._lock:
            return self._rng.triangular(lower, high, mode)

    def request(self, task: RobotTaskRequest, feedback: RobotFeedback) -> None:
        """Start the task: its outcome is reported after the sampled duration."""
        duration = self.duration_of(task)

        def done() -> None:
            with self._lock:
                if self._timers.pop(task.task_id, None) is None:
                    return  # cancelled or halted meanwhile
            feedback.outcome(task.task_id, RobotResult.SUCCEEDED, code="OK", measured_s=duration)

        timer = threading.Timer(self._clock.wall_delay(duration), done)
        timer.daemon = True
        with self._lock:
            self._timers[task.task_id] = (timer, feedback)
        timer.start()

    def cancel(self, task_id: str, *, reason: str) -> None:
        """Withdraw a task that has not finished."""
        with self._lock:
            entry = self._timers.pop(task_id, None)
        if entry is not None:
            entry[0].cancel()

    def halt(self) -> None:
        """Stop every motion now; running tasks end in a protective stop."""
        with self._lock:
            running, self._timers = self._timers, {}
        for task_id, (timer, feedback) in running.items():
            timer.cancel()
            feedback.outcome(task_id, RobotResult.PROTECTIVE_STOP, code="HALT", message="halted")
