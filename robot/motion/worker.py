"""Motion planning in a separate process that may crash without taking the caller down.

OMPL's optimising planners with Python objectives have segfaulted in testing; a segfault in the
cell's process would stop the cell. `PlanningWorker` runs `plan_motion` in a child started with
the *spawn* method. Requests carry a picklable `CallbacksFactory` that builds the validity and
cost callables inside the child (there it builds its own PyBullet world, and may cache it between
requests). If the child dies or exceeds its deadline the caller gets an ERROR plan, and the next
request starts a fresh child.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import os
import time
from dataclasses import dataclass
from multiprocessing.connection import Connection
from multiprocessing.context import SpawnProcess
from multiprocessing.synchronize import Event
from typing import Protocol

import numpy as np
from ompl import util as ou

from robot.motion.planner import (
    MotionPlan,
    MotionProblem,
    PlannerSettings,
    PlanningCallbacks,
    PlanStatus,
    plan_motion,
)
from robot.motion.space import JointSpace

#: Seconds allowed on top of the planner's own budgets before the child is declared hung.
_DEADLINE_SLACK_S = 5.0
_START_TIMEOUT_S = 60.0


class CallbacksFactory(Protocol):
    """Builds the planner's callables inside the worker process (must be picklable)."""

    def build(self, cache: dict[object, object]) -> PlanningCallbacks:
        """Return the callbacks; `cache` persists between requests in the same process."""
        ...


@dataclass(frozen=True, slots=True)
class _Request:
    request_id: int
    space: JointSpace
    factory: CallbacksFactory
    problem: MotionProblem
    settings: PlannerSettings


@dataclass(frozen=True, slots=True)
class _Reply:
    request_id: int
    plan: MotionPlan | None
    error: str = ""


class PlanningWorker:
    """A planning process owned by the caller; close it when done (or use `with`)."""

    def __init__(
        self, *, seed: int | None = None, deadline_slack_s: float = _DEADLINE_SLACK_S
    ) -> None:
        self._context = mp.get_context("spawn")
        self._seed = seed
        self._slack = deadline_slack_s
        self._process: SpawnProcess | None = None
        self._connection: Connection | None = None
        self._cancel: Event | None = None
        self._next_id = 0
        self.restarts = 0

    @property
    def pid(self) -> int | None:
        """Return the child's process id, or None when no child is running."""
        return self._process.pid if self._process is not None else None

    @property
    def alive(self) -> bool:
        """Return whether the child process is running."""
        return self._process is not None and self._process.is_alive()

    def start(self) -> None:
        """Start the child if it is not running (requests start it on demand too)."""
        if self.alive:
            return
        self._discard()
        parent, child = self._context.Pipe(duplex=True)
        cancel = self._context.Event()
        process = self._context.Process(
            target=_serve, args=(child, cancel, self._seed), name="soho-motion-planner", daemon=True
        )
        process.start()
        child.close()
        if not parent.poll(_START_TIMEOUT_S) or parent.recv() != "ready":
            process.kill()
            raise RuntimeError("the planning worker did not start within 60 s")
        self._process, self._connection, self._cancel = process, parent, cancel

    def plan(
        self,
        space: JointSpace,
        factory: CallbacksFactory,
        problem: MotionProblem,
        settings: PlannerSettings,
    ) -> MotionPlan:
        """Plan in the child; a crash or a hang gives an ERROR plan instead of an exception."""
        started = time.perf_counter()
        try:
            self.start()
        except (OSError, RuntimeError, EOFError) as error:
            return _error_plan(space, started, f"planning worker failed to start: {error}")
        assert self._connection is not None and self._cancel is not None
        self._cancel.clear()
        self._next_id += 1
        request = _Request(self._next_id, space, factory, problem, settings)
        budget = settings.first_path_timeout_s + settings.simplify_time_s + settings.improve_time_s
        deadline = budget + self._slack
        try:
            self._connection.send(request)
            while True:
                if self._connection.poll(0.05):
                    reply = self._connection.recv()
                    if isinstance(reply, _Reply) and reply.request_id == request.request_id:
                        break
                    continue
                if not self.alive:
                    return self._crashed(space, started, "the planning worker process died")
                if time.perf_counter() - started > deadline:
                    self._discard()
                    return _error_plan(
                        space,
                        started,
                        f"the planning worker exceeded its {deadline:.1f} s deadline",
                    )
        except (EOFError, OSError, BrokenPipeError):
            return self._crashed(space, started, "the planning worker process died (pipe closed)")
        if reply.plan is None:
            return _error_plan(space, started, f"planning failed in the worker: {reply.error}")
        return reply.plan

    def cancel(self) -> None:
        """Ask a running request to stop early (it returns CANCELLED)."""
        if self._cancel is not None:
            self._cancel.set()

    def close(self) -> None:
        """Stop the child process."""
        if self._connection is not None:
            with contextlib.suppress(OSError, BrokenPipeError):
                self._connection.send(None)
        if self._process is not None:
            self._process.join(timeout=2.0)
        self._discard()

    def __enter__(self) -> PlanningWorker:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _crashed(self, space: JointSpace, started: float, message: str) -> MotionPlan:
        code = None
        if self._process is not None:
            self._process.join(timeout=1.0)
            code = self._process.exitcode
        self._discard()
        self.restarts += 1
        suffix = f" (exit code {code})" if code is not None else ""
        return _error_plan(space, started, message + suffix)

    def _discard(self) -> None:
        if self._process is not None and self._process.is_alive():
            self._process.kill()
            self._process.join(timeout=2.0)
        if self._connection is not None:
            self._connection.close()
        self._process = None
        self._connection = None
        self._cancel = None


def _error_plan(space: JointSpace, started: float, message: str) -> MotionPlan:
    return MotionPlan(
        status=PlanStatus.ERROR,
        path=np.empty((0, space.dof)),
        planning_time_s=time.perf_counter() - started,
        message=message,
    )


def _serve(connection: Connection, cancel: Event, seed: int | None) -> None:
    """Child main loop: answer requests until the parent sends None or goes away."""
    if seed is not None:
        ou.RNG.setSeed(seed)  # once per process, before any planner exists
    cache: dict[object, object] = {}
    connection.send("ready")
    while True:
        try:
            request = connection.recv()
        except (EOFError, OSError):
            break
        if request is None:
            break
        try:
            callbacks = request.factory.build(cache)
            plan = plan_motion(
                request.space,
                request.problem,
                callbacks,
                request.settings,
                cancel=cancel.is_set,
            )
            reply = _Reply(request.request_id, plan)
        except Exception as error:  # report, keep serving: one bad request must not kill us
            reply = _Reply(request.request_id, None, f"{type(error).__name__}: {error}")
        try:
            connection.send(reply)
        except (OSError, BrokenPipeError):
            break
    connection.close()
    # nanobind reports "leaked instances" at interpreter exit; skip the noisy teardown.
    os._exit(0)
