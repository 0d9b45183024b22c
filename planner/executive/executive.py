"""The executive: run a flexible plan against the worker and the robot, adapt, replan.

Dispatch follows the plan's temporal network (`planner.temporal.Dispatcher`): every controllable
time point is executed as early as the network allows; the start of an agent task is also a
request to that agent's port, and its end is taken from the port's report (observed for a
contingent duration, executed at the report for a controllable one). Functional and location
tokens follow from the network. A report inside the plan's bounds lets the rest of the plan slide;
only a report (or a silence) outside them triggers a repair: replanning from the executed prefix
(`planner.executive.replan`). A stop halts the robot first, then everything else.
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from planner.domain.model import AgentKind, Domain, Problem
from planner.domain.plan import ContingentLink, Plan, PlanToken
from planner.executive.errors import PlanNotExecutableError, ReplanError, SimulationStalledError
from planner.executive.events import (
    AgentUsage,
    EventBus,
    ExecutionEvent,
    FailureKind,
    FeedbackIgnored,
    Reassignment,
    Replanned,
    RobotHalted,
    ShiftFinished,
    ShiftStarted,
    ShiftStopped,
    StopCause,
    TaskCompleted,
    TaskDispatched,
    TaskFailed,
    TaskProgress,
    TaskStarted,
    TrajectoryPlanned,
)
from planner.executive.feedback import HumanSink, Inbox, Report, ReportKind, RobotSink
from planner.executive.ports import (
    Clock,
    HumanPort,
    HumanTaskRequest,
    RobotPort,
    RobotResult,
    RobotTaskRequest,
)
from planner.executive.replan import (
    ExecutedPrefix,
    FailedTask,
    Replanner,
    ReplanRequest,
    build_replan,
)
from planner.executive.results import (
    ExecutionResult,
    ExecutionSnapshot,
    ExecutionStatus,
    ExecutiveOptions,
    ReplanRecord,
    TaskView,
)
from planner.executive.tasks import DerivedValue, PlanIndex
from planner.temporal import (
    DispatchableNetwork,
    Dispatcher,
    DispatchError,
    NotControllableError,
    TemporalError,
    TemporalNetwork,
    Wait,
)

_EPS = 1e-6


@dataclass
class _Task:
    """An agent task requested from a port (mutable: the loop's own bookkeeping)."""

    task_id: str
    token: str
    component: str
    agent: str
    kind: AgentKind
    value: str
    function: str | None
    requested_at: float  # clock seconds
    started_at: float | None = None
    completed_at: float | None = None  # a completion held until the lower bound
    hold_until_u: float | None = None
    overruns: int = 0


@dataclass
class _Repair:
    failure: FailureKind
    task_id: str
    failed: list[FailedTask] = field(default_factory=list)
    overrunning: set[str] = field(default_factory=set)
    ended: dict[str, float] = field(default_factory=dict)  # end points known to have happened


@dataclass(frozen=True, slots=True)
class _Stop:
    cause: StopCause
    reason: str
    source: str
    halted_at: float


def _network(plan: Plan) -> TemporalNetwork:
    """Return the plan's network (requirements and contingent links)."""
    if plan.network is None:
        raise PlanNotExecutableError(
            f"plan for {plan.problem} ({plan.status.value}) has no temporal network: only a plan "
            "with tokens (optimal, feasible) can be executed"
        )
    net = TemporalNetwork(plan.network.timepoints)
    for c in plan.network.constraints:
        net.add_constraint(c.source, c.target, c.lower, c.upper)
    for link in plan.network.contingent:
        net.add_contingent(link.source, link.target, link.lower, link.upper)
    return net


@dataclass(frozen=True)
class _PlainNetwork(DispatchableNetwork):
    """A dispatchable form without waits: they come from dynamic controllability, which this
    network lacks (a wait could then contradict a deadline and block the plan for good)."""

    @property
    def waits(self) -> tuple[Wait, ...]:
        return ()


def _without_guarantee(net: TemporalNetwork) -> DispatchableNetwork:
    """Return the network in dispatchable form with no controllability reasoning: distances of
    the plain STN (contingent links as requirements), contingent ends still observed."""
    graph = net.distance_graph()
    n = len(net)
    weights = np.full((n, n), math.inf)
    np.fill_diagonal(weights, 0.0)
    np.minimum.at(weights, (graph.sources, graph.targets), graph.weights)
    return _PlainNetwork(network=net, derived=(), weights=weights, found_waits=())


#: The guarantee announced for a plan dispatched without a controllability guarantee.
AS_SIMPLE_NETWORK = (
    "none: not dynamically controllable ({reason}); dispatched on its simple temporal network, "
    "so an observation it cannot absorb triggers a repair"
)


def _dispatcher(plan: Plan, *, accept_uncontrollable: bool) -> tuple[Dispatcher, str]:
    """Return a dispatcher for the plan and the guarantee it runs with."""
    net = _network(plan)
    try:
        return Dispatcher(net), plan.guarantee.value
    except NotControllableError as error:
        if not accept_uncontrollable:
            raise PlanNotExecutableError(
                f"plan for {plan.problem} cannot be dispatched: {error}"
            ) from error
        if not net.is_consistent():
            raise PlanNotExecutableError(
                f"plan for {plan.problem} cannot be dispatched: its temporal network is "
                "inconsistent"
            ) from error
        reason = str(error).removeprefix("cannot dispatch this network: ")
        return Dispatcher(_without_guarantee(net)), AS_SIMPLE_NETWORK.format(reason=reason)


class Executive:
    """Run one shift: a plan, its domain and problem, the ports, a clock and a replanner.

    `run()` blocks until every goal is done or the shift stops; `request_stop` may be called from
    any thread. Subscribe to `bus` for the event stream.
    """

    def __init__(
        self,
        plan: Plan,
        domain: Domain,
        problem: Problem,
        *,
        human: HumanPort,
        robot: RobotPort,
        clock: Clock,
        replanner: Replanner,
        options: ExecutiveOptions | None = None,
        bus: EventBus | None = None,
    ) -> None:
        if not plan.status.has_plan:
            raise PlanNotExecutableError(
                f"plan for {plan.problem} has status {plan.status.value}: nothing to execute"
            )
        self.options = options or ExecutiveOptions()
        self.bus = bus or EventBus()
        self._human, self._robot, self._clock = human, robot, clock
        self._replanner = replanner
        self._plan, self._domain, self._problem = plan, domain, problem
        self._derived: dict[tuple[str, str], DerivedValue] = {}
        self._index = PlanIndex(plan, domain)
        self._dispatcher, self._guarantee = _dispatcher(
            plan, accept_uncontrollable=self.options.accept_uncontrollable
        )
        self._links: dict[str, ContingentLink] = {}
        self._index_links(plan)
        self._inbox = Inbox(clock)
        self._human_sink = HumanSink(self._inbox)
        self._robot_sink = RobotSink(self._inbox)
        self._version = 1
        self._seq = 0
        self._t0 = 0.0
        self._u0 = float(plan.origin)
        self._unit = domain.time_unit_seconds
        self._last_u = -math.inf
        self._tasks: dict[str, _Task] = {}
        self._task_of_token: dict[str, str] = {}
        self._busy: dict[str, float] = {}
        self._counts: dict[str, int] = {}
        self._completed = 0
        self._replans: list[ReplanRecord] = []
        self._repair: _Repair | None = None
        self._serial = 0
        self._no_shows: dict[str, int] = {}
        self._failures: dict[tuple[str, str], int] = {}
        self._stop_lock = threading.Lock()
        self._stop: _Stop | None = None
        self._running = False
        self._finished = False
        self._snapshot_lock = threading.Lock()
        self._snapshot = ExecutionSnapshot(1, 0.0, (), (), 0, 0, False)

    # -- public ---------------------------------------------------------------------------------

    @property
    def plan(self) -> Plan:
        """Return the plan being executed (the latest version)."""
        return self._plan

    @property
    def plan_version(self) -> int:
        """Return the version of the plan being executed (1, then +1 per replan)."""
        return self._version

    def running_tasks(self) -> tuple[str, ...]:
        """Return the ids of tasks requested and not yet over."""
        return tuple(self._tasks)

    def snapshot(self) -> ExecutionSnapshot:
        """Return the state as of the loop's last step (safe from any thread)."""
        with self._snapshot_lock:
            return self._snapshot

    def request_stop(self, reason: str, *, source: str = "supervisor") -> None:
        """Stop the shift: the robot halts at once (in the caller's thread), then the rest."""
        self._halt(StopCause.REQUESTED, reason, source)

    def run(self) -> ExecutionResult:
        """Execute the plan until every goal is done or the shift stops; return the outcome."""
        if self._running or self._finished:
            raise PlanNotExecutableError("this executive has already run; create a new one")
        self._running = True
        self._t0 = self._clock.now()
        self._start_plan(self._u0)
        makespan = self._plan.metrics.makespan
        self._publish(
            ShiftStarted,
            domain=self._domain.name,
            problem=self._problem.name,
            guarantee=self._guarantee,
            planned_makespan_s=None if makespan is None else makespan * self._unit,
            agent_tasks=sum(1 for t in self._plan.tokens() if self._index.is_task(t)),
            time_unit_s=self._unit,
        )
        try:
            return self._loop()
        finally:
            self._running = False
            self._finished = True

    def _stopping(self) -> bool:
        return self._stop is not None

    # -- time -----------------------------------------------------------------------------------

    def _units(self, clock_s: float) -> float:
        return self._u0 + (clock_s - self._t0) / self._unit

    def _seconds(self, units: float) -> float:
        """Return clock seconds of a plan time."""
        return self._t0 + (units - self._u0) * self._unit

    def _since_start(self, clock_s: float) -> float:
        return clock_s - self._t0

    def _now_u(self) -> float:
        return max(self._units(self._clock.now()), self._last_u)

    # -- events ---------------------------------------------------------------------------------

    def _publish(self, cls: type[ExecutionEvent], **fields: Any) -> None:
        self._seq += 1
        event = cls(
            seq=self._seq,
            time_s=self._since_start(self._clock.now()),
            plan_version=self._version,
            **fields,
        )
        self.bus.publish(event)

    def _task_fields(self, task: _Task) -> dict[str, Any]:
        return {
            "task_id": task.task_id,
            "token": task.token,
            "component": task.component,
            "agent": task.agent,
            "agent_kind": task.kind,
            "value": task.value,
            "function": task.function,
        }

    # -- the loop -------------------------------------------------------------------------------

    def _loop(self) -> ExecutionResult:
        while True:
            if self._stopping():
                return self._stopped()
            self._inbox.wakeup.clear()
            for report in self._inbox.drain():
                self._handle(report)
                if self._stopping():
                    break
            if self._stopping():
                continue
            if self._repair is None:
                self._check_timers()
            if self._repair is not None:
                self._do_repair()
                continue
            self._dispatch(self._now_u())
            if self._stopping() or self._repair is not None:
                continue
            if self._dispatcher.finished and not self._tasks:
                return self._finish()
            self._take_snapshot()
            wake = self._next_wake()
            if math.isinf(wake) and not self._tasks:
                self._halt(
                    StopCause.STALLED,
                    "no time point can be executed and no task is open: the plan cannot go on",
                    "executive",
                )
                continue
            try:
                self._clock.wait(wake, self._inbox.wakeup)
            except SimulationStalledError as error:
                self._halt(StopCause.STALLED, str(error), "executive")

    # -- dispatching ----------------------------------------------------------------------------

    def _start_plan(self, origin_u: float) -> None:
        """Anchor a new plan at `origin_u` and execute what happens at its origin."""
        net = self._plan.network
        assert net is not None
        self._dispatcher.execute(net.origin, origin_u)
        self._last_u = origin_u
        self._dispatch(origin_u, tasks=False)

    def _dispatch(self, now_u: float, *, tasks: bool = True) -> None:
        """Execute every enabled point at `now_u`; task starts become port requests."""
        index = self._index
        refused: set[str] = set()
        progress = True
        while progress and not self._stopping() and self._repair is None:
            progress = False
            for point in self._dispatcher.enabled(now_u):
                if point in refused:
                    continue
                token_id = index.point_of_token.get(point)
                token = index.tokens.get(token_id) if token_id is not None else None
                request = False
                if token is not None and token.id in self._task_of_token:
                    if point == token.end_point:
                        continue  # the port reports this end
                elif token is not None and index.is_task(token) and point == token.start_point:
                    if not tasks:
                        continue
                    request = True
                try:
                    self._execute(point, now_u)
                except DispatchError:
                    refused.add(point)  # another execution at this instant closed its window
                    progress = True
                    break
                progress = True
                if request:
                    assert token is not None
                    self._request(token, now_u)
                    break  # the request may change what is enabled (or stop the shift)

    def _execute(self, point: str, now_u: float) -> None:
        time_u = max(now_u, self._last_u)
        self._dispatcher.execute(point, time_u)
        self._last_u = time_u

    def _observe(self, point: str, time_u: float) -> None:
        time_u = max(time_u, self._last_u)
        self._dispatcher.observe(point, time_u)
        self._last_u = time_u

    def _request(self, token: PlanToken, now_u: float) -> None:
        index = self._index
        agent = index.agents[token.component]
        value = index.original_value(token.component, token.value)
        task_id = f"v{self._version}-{token.id}"
        function = index.instruction_key(token.component, token.value)
        task = _Task(
            task_id=task_id,
            token=token.id,
            component=token.component,
            agent=agent.agent,
            kind=agent.kind,
            value=value,
            function=function,
            requested_at=self._seconds(now_u),
        )
        self._tasks[task_id] = task
        self._task_of_token[token.id] = task_id
        bounds = self._duration_bounds(token)
        latest = self._dispatcher.window(token.end_point)[1]
        expected_s = index.value(token).expected_duration * self._unit
        lower_s = bounds[0] * self._unit
        upper_s = None if math.isinf(bounds[1]) else bounds[1] * self._unit
        request_type = HumanTaskRequest if agent.kind is AgentKind.HUMAN else RobotTaskRequest
        request = request_type(
            task_id=task_id,
            token=token.id,
            component=token.component,
            agent=agent.agent,
            value=value,
            function=function,
            plan_version=self._version,
            requested_s=self._since_start(task.requested_at),
            expected_s=expected_s,
            bounds_s=(lower_s, upper_s),
            latest_end_s=None if math.isinf(latest) else self._since_start(self._seconds(latest)),
        )
        self._publish(
            TaskDispatched,
            **self._task_fields(task),
            expected_s=expected_s,
            lower_s=lower_s,
            upper_s=upper_s,
        )
        try:
            if agent.kind is AgentKind.HUMAN:
                assert isinstance(request, HumanTaskRequest)
                self._human.request(request, self._human_sink)
            else:
                assert isinstance(request, RobotTaskRequest)
                self._robot.request(request, self._robot_sink)
        except Exception as error:
            self._halt(
                StopCause.PORT_ERROR,
                f"the {agent.kind.value} port raised on task {task_id}: "
                f"{type(error).__name__}: {error}",
                "executive",
            )

    def _index_links(self, plan: Plan) -> None:
        links = plan.network.contingent if plan.network is not None else ()
        self._links = {link.target: link for link in links}

    def _duration_bounds(self, token: PlanToken) -> tuple[float, float]:
        """Return a task's duration bounds in plan units (contingent link or value bounds)."""
        link = self._links.get(token.end_point)
        if link is not None:
            return float(link.lower), float(link.upper)
        upper = token.duration.upper
        return float(token.duration.lower), math.inf if upper is None else float(upper)

    # -- timers ---------------------------------------------------------------------------------

    def _deadlines(self, task: _Task) -> tuple[float | None, float | None, float | None]:
        """Return a task's no-show deadline (clock s), overrun deadline and release time (units)."""
        token = self._index.tokens[task.token]
        no_show = None
        if task.kind is AgentKind.HUMAN and task.started_at is None and task.completed_at is None:
            no_show = task.requested_at + self.options.no_show_timeout_s
        overrun = None
        # A worker who has not started is waited for until the no-show timeout, not the bound.
        if task.completed_at is None and (task.kind is AgentKind.ROBOT or no_show is None):
            overrun = self._latest_end(token)
            if math.isinf(overrun):
                overrun = None
        return no_show, overrun, task.hold_until_u

    def _latest_end(self, token: PlanToken) -> float:
        """Return the latest time (units) the plan allows a running task's end."""
        start_u = self._dispatcher.executed.get(token.start_point)
        if start_u is None:
            return math.inf
        if self._contingent(token.end_point):
            return start_u + self._duration_bounds(token)[1]
        return self._dispatcher.window(token.end_point)[1]

    def _earliest_end(self, token: PlanToken) -> float:
        """Return the earliest time (units) the plan accepts a running task's end."""
        start_u = self._dispatcher.executed[token.start_point]
        if self._contingent(token.end_point):
            return start_u + self._duration_bounds(token)[0]
        return self._dispatcher.window(token.end_point)[0]

    def _contingent(self, point: str) -> bool:
        """Return whether the dispatcher observes `point` (the end of a contingent link)."""
        return point in self._links

    def _orphan_contingents(self) -> list[tuple[str, float]]:
        """Return contingent ends nobody reports (facts, external timelines) with their due time."""
        out = []
        executed = self._dispatcher.executed
        for link in self._links.values():
            token_id = self._index.point_of_token.get(link.target)
            if link.target in executed or link.source not in executed:
                continue
            if token_id is not None and token_id in self._task_of_token:
                continue
            token = self._index.tokens.get(token_id) if token_id is not None else None
            expected = (
                float(token.scheduled_end - token.scheduled_start)
                if token is not None
                else float(link.lower)
            )
            expected = min(max(expected, link.lower), link.upper)
            out.append((link.target, executed[link.source] + expected))
        return out

    def _check_timers(self) -> None:
        now = self._clock.now()
        now_u = self._now_u()
        for task in list(self._tasks.values()):
            no_show, overrun, hold = self._deadlines(task)
            if hold is not None and now_u + _EPS >= hold:
                token = self._index.tokens[task.token]
                if not self._waits_for_others(token, now_u):
                    self._end_task(task, max(hold, self._last_u))
                continue
            if no_show is not None and now + _EPS >= no_show:
                self._fail(task, FailureKind.NO_SHOW, "", "the worker did not start the task")
                return
            if overrun is not None and now_u >= overrun + _EPS:
                self._overrun(task)
                return
        for point, due in self._orphan_contingents():
            if now_u + _EPS >= due:
                self._observe(point, due)

    def _next_wake(self) -> float:
        wake = math.inf
        now_u = self._now_u()
        for task in self._tasks.values():
            no_show, overrun, hold = self._deadlines(task)
            if no_show is not None:
                wake = min(wake, no_show)
            if overrun is not None:
                wake = min(wake, self._seconds(overrun + 2 * _EPS))
            if hold is not None and hold > now_u + _EPS:
                wake = min(wake, self._seconds(hold))
        for _, due in self._orphan_contingents():
            wake = min(wake, self._seconds(due))
        executed = self._dispatcher.executed
        awaiting = {self._index.tokens[t.token].end_point for t in self._tasks.values()}
        net = self._plan.network
        for point in net.timepoints if net is not None else ():
            if point in executed or point in awaiting or point in self._links:
                continue
            lower = self._dispatcher.window(point)[0]
            if lower > now_u + _EPS and not math.isinf(lower):
                wake = min(wake, self._seconds(lower))
        return wake

    # -- reports --------------------------------------------------------------------------------

    def _handle(self, report: Report) -> None:
        task = self._tasks.get(report.task_id)
        if task is None:
            if not (report.kind is ReportKind.OUTCOME and report.result is RobotResult.CANCELLED):
                self._publish(
                    FeedbackIgnored,
                    task_id=report.task_id,
                    report=report.kind.value,
                    reason="the task is not open (finished, withdrawn or unknown)",
                )
            return
        kind = report.kind
        if kind is ReportKind.STARTED:
            if task.started_at is None:
                task.started_at = report.stamp
                self._publish(
                    TaskStarted,
                    **self._task_fields(task),
                    delay_s=report.stamp - task.requested_at,
                )
        elif kind is ReportKind.PROGRESS:
            self._publish(TaskProgress, **self._task_fields(task), fraction=report.fraction)
        elif kind is ReportKind.TRAJECTORY:
            assert report.trajectory is not None
            self._publish(
                TrajectoryPlanned, **self._task_fields(task), trajectory=report.trajectory
            )
        elif kind is ReportKind.COMPLETED:
            self._complete(task, report, accuracy=report.accuracy, code="")
        elif kind is ReportKind.FAILED:
            self._fail(task, FailureKind.HUMAN_FAILURE, "", report.reason)
        elif kind is ReportKind.CANNOT_DO:
            self._fail(task, FailureKind.CANNOT_DO, "", report.reason)
        elif kind is ReportKind.OUTCOME:
            if report.result is RobotResult.SUCCEEDED:
                self._complete(task, report, accuracy=None, code=report.code)
            elif report.result is RobotResult.CANCELLED:
                return
            else:
                self._fail(
                    task,
                    FailureKind.ROBOT_FAILURE,
                    report.code,
                    report.reason or f"the robot reported {report.result}",
                    robot_result=report.result,
                )

    def _complete(self, task: _Task, report: Report, *, accuracy: float | None, code: str) -> None:
        if task.completed_at is not None:
            self._publish(
                FeedbackIgnored,
                task_id=task.task_id,
                report=report.kind.value,
                reason="the task was already reported complete",
            )
            return
        token = self._index.tokens[task.token]
        stamp_u = max(self._units(report.stamp), self._last_u)
        earliest, latest = self._earliest_end(token), self._latest_end(token)
        started = task.started_at if task.started_at is not None else task.requested_at
        if task.kind is AgentKind.ROBOT:
            started = task.requested_at
            duration = (
                report.measured_s
                if report.measured_s is not None
                else report.stamp - task.requested_at
            )
        else:
            duration = report.stamp - started
        within = stamp_u <= latest + _EPS
        task.completed_at = report.stamp
        self._busy[task.component] = self._busy.get(task.component, 0.0) + max(0.0, duration)
        self._counts[task.component] = self._counts.get(task.component, 0) + 1
        self._completed += 1
        self._failures.pop((task.component, task.value), None)
        if task.kind is AgentKind.HUMAN:
            self._no_shows.pop(task.agent, None)
        self._publish(
            TaskCompleted,
            **self._task_fields(task),
            requested_s=self._since_start(task.requested_at),
            started_s=self._since_start(started),
            duration_s=duration,
            within_bounds=within,
            accuracy=accuracy,
            result_code=code,
        )
        if not within:
            # It ended after its bound (the overrun timer fires first unless the report raced it).
            self._begin_repair(FailureKind.OVERRUN, task)
            assert self._repair is not None
            self._repair.ended[token.end_point] = stamp_u
            self._close(task)
            return
        if stamp_u + _EPS < earliest or self._waits_for_others(token, stamp_u):
            task.hold_until_u = max(earliest, stamp_u)  # held until the plan can take it
            return
        self._end_task(task, stamp_u)

    def _waits_for_others(self, token: PlanToken, now_u: float) -> bool:
        """Return whether a controllable end must wait for other points (a simple-network plan)."""
        if self._contingent(token.end_point):
            return False
        return token.end_point not in self._dispatcher.enabled(now_u)

    def _end_task(self, task: _Task, time_u: float) -> None:
        token = self._index.tokens[task.token]
        try:
            if self._contingent(token.end_point):
                self._observe(token.end_point, time_u)
            else:
                self._execute(token.end_point, time_u)
        except DispatchError:
            # The end no longer fits the network (a bound passed meanwhile): repair from here.
            self._begin_repair(FailureKind.OVERRUN, task)
            assert self._repair is not None
            self._repair.ended[token.end_point] = max(time_u, self._last_u)
            self._close(task)
            return
        self._close(task)

    def _close(self, task: _Task) -> None:
        self._tasks.pop(task.task_id, None)
        if self._task_of_token.get(task.token) == task.task_id:
            del self._task_of_token[task.token]

    def _fail(
        self,
        task: _Task,
        failure: FailureKind,
        code: str,
        message: str,
        *,
        robot_result: RobotResult | None = None,
    ) -> None:
        self._publish(
            TaskFailed,
            **self._task_fields(task),
            failure=failure,
            code=code,
            message=message,
            robot_result=robot_result,
        )
        if failure is FailureKind.NO_SHOW:
            self._cancel(task, "the worker did not start it in time")
            missed = self._no_shows.get(task.agent, 0) + 1
            self._no_shows[task.agent] = missed
            if missed >= self.options.max_consecutive_no_shows:
                self._close(task)
                self._halt(
                    StopCause.WORKER_ABSENT,
                    f"the worker {task.agent} did not start {missed} requested tasks in a row "
                    f"(last: {task.value}, after {self.options.no_show_timeout_s:g} s each)",
                    "executive",
                )
                return
        elif failure is not FailureKind.CANNOT_DO:
            key = (task.component, task.value)
            self._failures[key] = self._failures.get(key, 0) + 1
            if self._failures[key] > self.options.max_consecutive_failures:
                self._close(task)
                self._halt(
                    StopCause.TASK_ABANDONED,
                    f"{task.value} on {task.component} failed {self._failures[key]} times in a "
                    f"row (last: {code or failure.value}: {message})",
                    "executive",
                )
                return
        self._begin_repair(failure, task)
        assert self._repair is not None
        self._repair.failed.append(
            FailedTask(task.token, exclude=failure in self.options.exclude_on)
        )
        self._close(task)

    def _overrun(self, task: _Task) -> None:
        task.overruns += 1
        token = self._index.tokens[task.token]
        upper = self._duration_bounds(token)[1]
        self._publish(
            TaskFailed,
            **self._task_fields(task),
            failure=FailureKind.OVERRUN,
            code="",
            message=f"still running past its upper bound ({upper * self._unit:g} s)",
            robot_result=None,
        )
        if task.overruns > self.options.max_overruns_per_task:
            self._halt(
                StopCause.TASK_ABANDONED,
                f"{task.value} on {task.component} overran its bound {task.overruns} times",
                "executive",
            )
            return
        self._begin_repair(FailureKind.OVERRUN, task)
        assert self._repair is not None
        self._repair.overrunning.add(task.token)

    def _cancel(self, task: _Task, reason: str) -> None:
        try:
            if task.kind is AgentKind.HUMAN:
                self._human.cancel(task.task_id, reason=reason)
            else:
                self._robot.cancel(task.task_id, reason=reason)
        except Exception as error:
            self._halt(
                StopCause.PORT_ERROR,
                f"the {task.kind.value} port raised cancelling {task.task_id}: {error}",
                "executive",
            )

    # -- repair ---------------------------------------------------------------------------------

    def _begin_repair(self, failure: FailureKind, task: _Task) -> None:
        if self._repair is None:
            self._repair = _Repair(failure, task.task_id)

    def _do_repair(self) -> None:
        repair = self._repair
        assert repair is not None
        self._repair = None
        if len(self._replans) >= self.options.max_replans:
            self._halt(
                StopCause.REPLAN_LIMIT,
                f"{len(self._replans)} repairs so far, the limit is {self.options.max_replans}",
                "executive",
            )
            return
        now_u = self._now_u()
        times = dict(self._dispatcher.executed)
        times.update(repair.ended)
        for task in list(self._tasks.values()):
            if task.completed_at is not None:  # held early completions: they are over
                times[self._index.tokens[task.token].end_point] = now_u
                self._close(task)
        prefix = ExecutedPrefix(
            now=now_u,
            times=times,
            failed=tuple(repair.failed),
            overrunning=frozenset(repair.overrunning),
        )
        # Relaxations, when the rest cannot be planned as things stand: redo finished tasks that
        # bound a window that has closed (a support that ended before the work it supports),
        # and withdraw the robot's running tasks to plan their work again.
        failed_tokens = {f.token for f in repair.failed}
        robot_tasks = [
            t
            for t in self._tasks.values()
            if t.kind is AgentKind.ROBOT and t.token not in failed_tokens
        ]
        started = time.perf_counter()
        outcome: tuple[ReplanRequest, Plan] | None = None
        failures: list[str] = []
        extra: list[str] = []
        failed = list(prefix.failed)
        withdrawn = False
        for _ in range(4):  # the problem as it is, then up to three relaxations
            attempt = replace(prefix, failed=tuple(failed))
            try:
                request = build_replan(
                    self._index,
                    self._problem,
                    attempt,
                    overrun_extension=self.options.overrun_extension,
                    serial=self._serial,
                    version=self._version + 1,
                )
            except ReplanError as error:
                failures.append(str(error))
                redo = [t for t in error.redo if t not in {f.token for f in failed}]
                if not redo:
                    break
                failed += [FailedTask(t, exclude=False) for t in redo]
                extra.append(
                    f"{error}: the finished {', '.join(redo)} will be done again, since what "
                    "must happen within it has not"
                )
                continue
            plan = self._replanner(
                request.domain, request.problem, time_limit=self.options.replan_time_limit_s
            )
            if plan.status.has_plan and plan.network is not None:
                outcome = (request, plan)
                break
            detail = "; ".join(
                [f"{u.element}: {u.reason}" for u in plan.unsupported] + list(plan.notes[:3])
            )
            failures.append(
                f"the planner returned {plan.status.value} for the remaining goals"
                + (f" ({detail})" if detail else "")
            )
            if withdrawn or not robot_tasks:
                break
            withdrawn = True
            failed += [FailedTask(t.token, exclude=False) for t in robot_tasks]
            extra.append(
                "the rest could not be planned around the robot's running tasks "
                f"({', '.join(t.task_id for t in robot_tasks)}): they were withdrawn and their "
                "work planned again"
            )
        latency = time.perf_counter() - started
        notes: tuple[str, ...] = ()
        if outcome is not None:
            request, plan = outcome
            self._serial = request.next_serial
            notes = (*request.notes, *extra)
            if withdrawn:
                for task in robot_tasks:
                    self._cancel(task, "the plan changed: this work is planned again")
                    self._close(task)
        self._replans.append(
            ReplanRecord(
                version=self._version + 1,
                failure=repair.failure,
                task_id=repair.task_id,
                time_s=self._since_start(self._clock.now()),
                latency_s=latency,
                status=outcome[1].status.value if outcome is not None else "none",
                notes=notes or tuple(failures),
            )
        )
        if outcome is None:
            self._halt(
                StopCause.REPLAN_FAILED,
                f"after {repair.failure.value} of {repair.task_id}: " + " / ".join(failures),
                "executive",
            )
            return
        request, plan = outcome
        try:
            dispatcher, guarantee = _dispatcher(
                plan, accept_uncontrollable=self.options.accept_uncontrollable
            )
        except (PlanNotExecutableError, TemporalError) as error:
            self._halt(StopCause.REPLAN_FAILED, str(error), "executive")
            return
        old_index = self._index
        for derived in request.derived:
            self._derived[(derived.component, derived.name)] = derived
        self._plan, self._domain, self._problem = plan, request.domain, request.problem
        self._index = PlanIndex(plan, request.domain, derived=self._derived)
        self._dispatcher, self._guarantee = dispatcher, guarantee
        self._index_links(plan)
        self._version += 1
        kept: list[str] = []
        task_of_token: dict[str, str] = {}
        for new_id, old_id in request.running.items():
            task_id = self._task_of_token.get(old_id)
            if task_id is not None and new_id in self._index.tokens:
                self._tasks[task_id].token = new_id
                task_of_token[new_id] = task_id
                kept.append(task_id)
        for task_id in [t for t in self._tasks if t not in kept]:
            self._cancel(self._tasks[task_id], "the plan changed")
            del self._tasks[task_id]
        self._task_of_token = task_of_token
        self._start_plan(float(request.origin))
        makespan = plan.metrics.makespan
        self._publish(
            Replanned,
            previous_version=self._version - 1,
            failure=repair.failure,
            task_id=repair.task_id,
            latency_s=latency,
            status=plan.status.value,
            planned_makespan_s=None if makespan is None else makespan * self._unit,
            kept_running=tuple(kept),
            reposted=tuple(sorted(request.reposted)),
            reassigned=self._reassignments(request.retry_of, old_index),
            notes=notes,
            guarantee=self._guarantee,
        )

    def _reassignments(
        self, retry_of: Mapping[str, str], old_index: PlanIndex
    ) -> tuple[Reassignment, ...]:
        out = []
        for failed_token, new_root in retry_of.items():
            failed = old_index.tokens.get(failed_token)
            if failed is None:
                continue
            for token in self._descendant_tasks(new_root):
                out.append(
                    Reassignment(
                        task_id=f"{failed_token}",
                        failed_component=failed.component,
                        failed_value=old_index.original_value(failed.component, failed.value),
                        component=token.component,
                        value=self._index.original_value(token.component, token.value),
                    )
                )
        return tuple(out)

    def _descendant_tasks(self, root: str) -> list[PlanToken]:
        out, stack = [], [root]
        while stack:
            token_id = stack.pop()
            token = self._index.tokens.get(token_id)
            if token is None:
                continue
            if self._index.is_task(token):
                out.append(token)
            stack.extend(self._index.children.get(token_id, ()))
        return out

    def _take_snapshot(self, *, finished: bool = False) -> None:
        index, dispatcher = self._index, self._dispatcher

        def view(token: PlanToken, start_u: float, task_id: str | None) -> TaskView:
            latest = dispatcher.window(token.end_point)[1]
            return TaskView(
                token=token.id,
                component=token.component,
                agent=index.agents[token.component].agent,
                value=index.original_value(token.component, token.value),
                function=index.instruction_key(token.component, token.value),
                start_s=self._since_start(self._seconds(start_u)),
                latest_end_s=None
                if math.isinf(latest)
                else self._since_start(self._seconds(latest)),
                task_id=task_id,
            )

        running = tuple(
            view(
                index.tokens[task.token],
                self._units(task.requested_at),
                task.task_id,
            )
            for task in self._tasks.values()
        )
        upcoming = sorted(
            (
                view(token, dispatcher.window(token.start_point)[0], None)
                for token in index.tokens.values()
                if index.is_task(token) and token.start_point not in dispatcher.executed
            ),
            key=lambda v: (v.start_s, v.token),
        )
        snapshot = ExecutionSnapshot(
            plan_version=self._version,
            time_s=self._since_start(self._clock.now()),
            running=running,
            upcoming=tuple(upcoming),
            replans=len(self._replans),
            tasks_completed=self._completed,
            finished=finished,
        )
        with self._snapshot_lock:
            self._snapshot = snapshot

    # -- ending ---------------------------------------------------------------------------------

    def _halt(self, cause: StopCause, reason: str, source: str) -> None:
        with self._stop_lock:
            if self._stop is not None or self._finished:
                return
            # Safety first: the robot stops before anything else happens.
            try:
                self._robot.halt()
            finally:
                self._stop = _Stop(cause, reason, source, self._clock.now())
        self._inbox.wakeup.set()

    def _usage(self, end: float) -> tuple[AgentUsage, ...]:
        cycle = max(0.0, end - self._t0)
        out = []
        for agent in self._domain.annotations.agents:
            busy = min(self._busy.get(agent.component, 0.0), cycle)
            out.append(
                AgentUsage(
                    component=agent.component,
                    kind=agent.kind,
                    agent=agent.agent,
                    busy_s=busy,
                    idle_s=cycle - busy,
                    tasks=self._counts.get(agent.component, 0),
                )
            )
        return tuple(out)

    def _finish(self) -> ExecutionResult:
        end = self._clock.now()
        usage = self._usage(end)
        cycle = end - self._t0
        self._publish(
            ShiftFinished,
            cycle_time_s=cycle,
            usage=usage,
            replans=len(self._replans),
            tasks_completed=self._completed,
        )
        return self._result(
            ExecutionStatus.COMPLETED, None, "every goal was achieved", cycle, usage
        )

    def _stopped(self) -> ExecutionResult:
        stop = self._stop
        assert stop is not None
        self._publish(RobotHalted, cause=stop.cause, halted_s=self._since_start(stop.halted_at))
        for task in list(self._tasks.values()):
            try:
                if task.kind is AgentKind.HUMAN:
                    self._human.cancel(task.task_id, reason=f"the shift stopped: {stop.reason}")
                else:
                    self._robot.cancel(task.task_id, reason=f"the shift stopped: {stop.reason}")
            except Exception:  # the shift is ending; a port that fails to cancel changes nothing
                pass
            self._close(task)
        usage = self._usage(stop.halted_at)
        cycle = stop.halted_at - self._t0
        self._publish(
            ShiftStopped,
            cause=stop.cause,
            reason=stop.reason,
            source=stop.source,
            usage=usage,
            replans=len(self._replans),
            tasks_completed=self._completed,
        )
        return self._result(ExecutionStatus.STOPPED, stop.cause, stop.reason, cycle, usage)

    def _result(
        self,
        status: ExecutionStatus,
        cause: StopCause | None,
        reason: str,
        cycle: float,
        usage: tuple[AgentUsage, ...],
    ) -> ExecutionResult:
        self._finished = True
        self._take_snapshot(finished=True)
        return ExecutionResult(
            status=status,
            cause=cause,
            reason=reason,
            cycle_time_s=cycle,
            usage=usage,
            replans=tuple(self._replans),
            tasks_completed=self._completed,
            plan_version=self._version,
            final_plan=self._plan,
            final_domain=self._domain,
            executed=dict(self._dispatcher.executed),
            subscriber_errors=self.bus.errors,
        )
