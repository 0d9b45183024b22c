"""The executive: run a flexible plan against the worker and the robot, adapt, replan.

Dispatch follows the plan's temporal network (`planner.temporal.Dispatcher`): every controllable
time point is executed as early as the network allows; the start of an agent task is also a
request to that agent's port, and its end is taken from the port's report (observed for a
contingent duration, executed at the report for a controllable one). Functional and location
tokens follow from the network. A report inside the plan's bounds lets the rest of the plan slide;
only a report (or a silence) outside them triggers a repair: replanning from the executed prefix
(`planner.executive.replan`, `planner.executive.repairing`). A stop halts the robot first, then
everything else.
"""

from __future__ import annotations

import math
import threading
from dataclasses import dataclass
from typing import Any

from planner.domain.model import AgentKind, Domain, Problem
from planner.domain.plan import Plan, PlanToken
from planner.executive.errors import PlanNotExecutableError, SimulationStalledError
from planner.executive.events import (
    AgentUsage,
    EventBus,
    ExecutionEvent,
    FailureKind,
    FeedbackIgnored,
    Replanned,
    RobotHalted,
    RobotStatusChanged,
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
from planner.executive.ledger import ShiftLedger
from planner.executive.ports import (
    Clock,
    HumanPort,
    HumanTaskRequest,
    RobotPort,
    RobotResult,
)
from planner.executive.repairing import attempt_repair, reassignments
from planner.executive.replan import ExecutedPrefix, FailedTask, Replanner
from planner.executive.results import (
    ExecutionResult,
    ExecutionSnapshot,
    ExecutionStatus,
    ExecutiveOptions,
    ReplanRecord,
)
from planner.executive.running import OpenTask, PendingRepair, RunningPlan, ShiftTime
from planner.executive.tasks import DerivedValue, FunctionOf
from planner.temporal import DispatchError, TemporalError

_EPS = 1e-6


@dataclass(frozen=True, slots=True)
class _Stop:
    cause: StopCause
    reason: str
    source: str
    halted_at: float


#: A task that keeps reporting (a robot slowed or held by speed-and-separation monitoring says
#: what it is doing) is late, not stuck: it may overrun this many times the limit before it is
#: abandoned.
OVERRUNS_WITH_PROGRESS = 4


class Executive:
    """Run one shift: a plan, its domain and problem, the ports, a clock and a replanner.

    `run()` blocks until every goal is done or the shift stops; `request_stop` may be called from
    any thread. Subscribe to `bus` for the event stream. `function_of` maps an agent value
    (component, value) to its function IRI where the domain's instruction notes do not (the
    compiler's trace does it for robot values too), so every request names its function.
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
        function_of: FunctionOf | None = None,
    ) -> None:
        if not plan.status.has_plan:
            raise PlanNotExecutableError(
                f"plan for {plan.problem} has status {plan.status.value}: nothing to execute"
            )
        self.options = options or ExecutiveOptions()
        self.bus = bus or EventBus()
        self._human, self._robot, self._clock = human, robot, clock
        self._replanner = replanner
        self._function_of = function_of
        self._derived: dict[tuple[str, str], DerivedValue] = {}
        self._run = RunningPlan(
            plan,
            domain,
            problem,
            version=1,
            derived=self._derived,
            accept_uncontrollable=self.options.accept_uncontrollable,
            function_of=function_of,
        )
        self._inbox = Inbox(clock)
        self._human_sink = HumanSink(self._inbox)
        self._robot_sink = RobotSink(self._inbox)
        self._seq = 0
        self._time = ShiftTime(0.0, float(plan.origin), domain.time_unit_seconds)
        self._last_u = -math.inf
        self._tasks: dict[str, OpenTask] = {}
        self._task_of_token: dict[str, str] = {}
        self._ledger = ShiftLedger()
        self._repair: PendingRepair | None = None
        self._serial = 0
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
        return self._run.plan

    @property
    def plan_version(self) -> int:
        """Return the version of the plan being executed (1, then +1 per replan)."""
        return self._run.version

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
        run = self._run
        self._time = ShiftTime(self._clock.now(), float(run.plan.origin), self._time.unit_s)
        self._start_plan(float(run.plan.origin))
        makespan = run.plan.metrics.makespan
        self._publish(
            ShiftStarted,
            domain=run.domain.name,
            problem=run.problem.name,
            guarantee=run.guarantee,
            planned_makespan_s=None if makespan is None else makespan * self._time.unit_s,
            agent_tasks=sum(1 for t in run.plan.tokens() if run.index.is_task(t)),
            time_unit_s=self._time.unit_s,
        )
        try:
            return self._loop()
        finally:
            self._running = False
            self._finished = True

    # -- helpers --------------------------------------------------------------------------------

    def _stopping(self) -> bool:
        return self._stop is not None

    def _since_start(self, clock_s: float) -> float:
        return self._time.since_start(clock_s)

    def _now_u(self) -> float:
        return max(self._time.units(self._clock.now()), self._last_u)

    def _publish(self, cls: type[ExecutionEvent], **fields: Any) -> None:
        self._seq += 1
        event = cls(
            seq=self._seq,
            time_s=self._since_start(self._clock.now()),
            plan_version=self._run.version,
            **fields,
        )
        self.bus.publish(event)

    def _task_fields(self, task: OpenTask) -> dict[str, Any]:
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
            if self._run.dispatcher.finished and not self._tasks:
                return self._finish()
            self._take_snapshot()
            wake = self._next_wake()
            if math.isinf(wake) and not self._tasks:
                if self._missed():
                    continue
                waiting = "; ".join(
                    f"{point}: {reason}"
                    for point, reason in self._run.dispatcher.blocked(self._now_u())
                )
                self._halt(
                    StopCause.STALLED,
                    "no time point can be executed and no task is open: the plan cannot go on"
                    + (f" (waiting: {waiting})" if waiting else ""),
                    "executive",
                )
                continue
            try:
                self._clock.wait(wake, self._inbox.wakeup)
            except SimulationStalledError as error:
                self._halt(StopCause.STALLED, str(error), "executive")

    # -- dispatching ----------------------------------------------------------------------------

    def _start_plan(self, origin_u: float) -> None:
        """Anchor the plan at `origin_u` and execute what happens at its origin."""
        net = self._run.plan.network
        assert net is not None
        self._run.dispatcher.execute(net.origin, origin_u)
        self._last_u = origin_u
        # Only what must happen at the origin happens there; the rest waits for the loop, at the
        # clock's now. A replanned origin is behind the clock by the replan's latency, and a point
        # executed there would pin what is rigidly tied to it (a task's start that meets a fact's
        # end) to an instant already gone: the plan could not go on.
        self._dispatch(origin_u, tasks=False, due_only=True)

    def _dispatch(self, now_u: float, *, tasks: bool = True, due_only: bool = False) -> None:
        """Execute every enabled point at `now_u` (with `due_only`, those that cannot be later);
        task starts become port requests."""
        index, dispatcher = self._run.index, self._run.dispatcher
        refused: set[str] = set()
        progress = True
        while progress and not self._stopping() and self._repair is None:
            progress = False
            # ends a port reports: what must not precede them waits for the report (executing
            # it now would force a controllable task's end to this instant)
            awaited = {
                index.tokens[t.token].end_point
                for t in self._tasks.values()
                if t.token in index.tokens
            }
            for point in dispatcher.enabled(now_u):
                if (
                    point in refused
                    or (point not in awaited and awaited & dispatcher.pending_before(point))
                    or (due_only and dispatcher.window(point)[1] > now_u + _EPS)
                ):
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
        self._run.dispatcher.execute(point, time_u)
        self._last_u = time_u

    def _observe(self, point: str, time_u: float) -> None:
        time_u = max(time_u, self._last_u)
        self._run.dispatcher.observe(point, time_u)
        self._last_u = time_u

    def _request(self, token: PlanToken, now_u: float) -> None:
        run = self._run
        agent = run.index.agents[token.component]
        value = run.index.original_value(token.component, token.value)
        task = OpenTask(
            task_id=f"v{run.version}-{token.id}",
            token=token.id,
            component=token.component,
            agent=agent.agent,
            kind=agent.kind,
            value=value,
            function=run.index.instruction_key(token.component, token.value),
            requested_at=self._time.seconds(now_u),
            until_released=run.holds_until_released(token, agent.kind),
        )
        self._tasks[task.task_id] = task
        self._task_of_token[token.id] = task.task_id
        request = run.request_for(token, task, self._time)
        self._publish(
            TaskDispatched,
            **self._task_fields(task),
            expected_s=request.expected_s,
            lower_s=request.bounds_s[0],
            upper_s=request.bounds_s[1],
        )
        try:
            if isinstance(request, HumanTaskRequest):
                self._human.request(request, self._human_sink)
            else:
                self._robot.request(request, self._robot_sink)
        except Exception as error:
            self._halt(
                StopCause.PORT_ERROR,
                f"the {agent.kind.value} port raised on task {task.task_id}: "
                f"{type(error).__name__}: {error}",
                "executive",
            )

    def _missed(self) -> bool:
        """Begin a repair if a point's window passed unexecuted (the executive fell behind: a
        slow replan, a loaded machine); a replan from now is better than a stalled shift."""
        now_u = self._now_u()
        missed = self._run.dispatcher.missed(now_u - _EPS)
        if not missed:
            return False
        closed = ", ".join(f"{point} (by {upper:g})" for point, upper in missed[:3])
        self._repair = PendingRepair(
            FailureKind.MISSED,
            "",
            cause=f"the executive fell behind: {closed} passed unexecuted at {now_u:g}",
        )
        return True

    # -- timers ---------------------------------------------------------------------------------

    def _deadlines(self, task: OpenTask) -> tuple[float | None, float | None, float | None]:
        return self._run.deadlines(task, self.options.no_show_timeout_s)

    def _check_timers(self) -> None:
        now, now_u = self._clock.now(), self._now_u()
        for task in list(self._tasks.values()):
            if self._run.release_due(task, now_u):
                self._release(task)
            no_show, overrun, hold = self._deadlines(task)
            if hold is not None and now_u + _EPS >= hold:
                token = self._run.index.tokens[task.token]
                if not self._run.waits_for_others(token, now_u):
                    self._end_task(task, max(hold, self._last_u))
                continue
            if no_show is not None and now + _EPS >= no_show:
                self._fail(task, FailureKind.NO_SHOW, "", "the worker did not start the task")
                return
            if overrun is not None and now_u >= overrun + _EPS:
                self._overrun(task)
                return
        for point, due in self._run.orphan_contingents(self._task_of_token):
            if now_u + _EPS >= due:
                self._observe(point, due)

    def _release(self, task: OpenTask) -> None:
        """End a robot's hold: what it supported is over (the robot then reports its outcome)."""
        task.released = True
        try:
            self._robot.release(task.task_id)
        except Exception as error:
            self._halt(
                StopCause.PORT_ERROR,
                f"the robot port raised on releasing task {task.task_id}: "
                f"{type(error).__name__}: {error}",
                "executive",
            )

    def _next_wake(self) -> float:
        wake, now_u, seconds = math.inf, self._now_u(), self._time.seconds
        for task in self._tasks.values():
            if task.until_released and not task.released and task.token in self._run.index.tokens:
                token = self._run.index.tokens[task.token]
                if token.start_point in self._run.dispatcher.executed:
                    earliest = self._run.earliest_end(token)
                    if earliest > now_u + _EPS:
                        wake = min(wake, seconds(earliest))
            no_show, overrun, hold = self._deadlines(task)
            if no_show is not None:
                wake = min(wake, no_show)
            if overrun is not None:
                wake = min(wake, seconds(overrun + 2 * _EPS))
            if hold is not None and hold > now_u + _EPS:
                wake = min(wake, seconds(hold))
        for _, due in self._run.orphan_contingents(self._task_of_token):
            wake = min(wake, seconds(due))
        awaiting = {self._run.index.tokens[t.token].end_point for t in self._tasks.values()}
        opening = self._run.next_opening(now_u, awaiting)
        return min(wake, seconds(opening)) if not math.isinf(opening) else wake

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
                    TaskStarted, **self._task_fields(task), delay_s=report.stamp - task.requested_at
                )
        elif kind is ReportKind.PROGRESS:
            task.reported = True
            self._publish(TaskProgress, **self._task_fields(task), fraction=report.fraction)
        elif kind is ReportKind.TRAJECTORY:
            assert report.trajectory is not None
            self._publish(
                TrajectoryPlanned, **self._task_fields(task), trajectory=report.trajectory
            )
        elif kind is ReportKind.STATUS:
            assert report.activity is not None
            task.reported = True
            self._publish(
                RobotStatusChanged,
                **self._task_fields(task),
                activity=report.activity,
                location=report.location,
                speed_override=report.speed_override,
                step=report.step,
            )
        elif kind is ReportKind.COMPLETED:
            self._complete(task, report, accuracy=report.accuracy, code="")
        elif kind is ReportKind.FAILED:
            self._fail(task, FailureKind.HUMAN_FAILURE, "", report.reason)
        elif kind is ReportKind.CANNOT_DO:
            self._fail(task, FailureKind.CANNOT_DO, "", report.reason)
        elif report.result is RobotResult.SUCCEEDED:
            self._complete(task, report, accuracy=None, code=report.code)
        elif report.result is not RobotResult.CANCELLED:
            self._fail(
                task,
                FailureKind.ROBOT_FAILURE,
                report.code,
                report.reason or f"the robot reported {report.result}",
                robot_result=report.result,
            )

    def _complete(
        self, task: OpenTask, report: Report, *, accuracy: float | None, code: str
    ) -> None:
        if task.completed_at is not None:
            self._publish(
                FeedbackIgnored,
                task_id=task.task_id,
                report=report.kind.value,
                reason="the task was already reported complete",
            )
            return
        run = self._run
        token = run.index.tokens[task.token]
        stamp_u = max(self._time.units(report.stamp), self._last_u)
        earliest, latest = run.earliest_end(token), run.latest_end(token)
        if task.kind is AgentKind.ROBOT:
            started = task.requested_at
            duration = report.stamp - started if report.measured_s is None else report.measured_s
        else:
            started = task.started_at if task.started_at is not None else task.requested_at
            duration = report.stamp - started
        within = stamp_u <= latest + _EPS
        task.completed_at = report.stamp
        self._ledger.task_done(task, duration)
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
            self._begin_repair(FailureKind.OVERRUN, task).ended[token.end_point] = stamp_u
            self._close(task)
            return
        if stamp_u + _EPS < earliest or run.waits_for_others(token, stamp_u):
            task.hold_until_u = max(earliest, stamp_u)  # held until the plan can take it
            return
        self._end_task(task, stamp_u)

    def _end_task(self, task: OpenTask, time_u: float) -> None:
        token = self._run.index.tokens[task.token]
        try:
            if self._run.contingent(token.end_point):
                self._observe(token.end_point, time_u)
            else:
                self._execute(token.end_point, time_u)
        except DispatchError:
            # The end no longer fits the network (a plan without a controllability guarantee,
            # or a bound that passed meanwhile): repair from here.
            repair = self._begin_repair(FailureKind.UNABSORBED, task)
            repair.ended[token.end_point] = max(time_u, self._last_u)
        self._close(task)

    def _close(self, task: OpenTask) -> None:
        self._tasks.pop(task.task_id, None)
        if self._task_of_token.get(task.token) == task.task_id:
            del self._task_of_token[task.token]

    def _fail(
        self,
        task: OpenTask,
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
            missed = self._ledger.no_show(task)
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
            failures = self._ledger.failure(task)
            if failures > self.options.max_consecutive_failures:
                self._close(task)
                self._halt(
                    StopCause.TASK_ABANDONED,
                    f"{task.value} on {task.component} failed {failures} times in a "
                    f"row (last: {code or failure.value}: {message})",
                    "executive",
                )
                return
        repair = self._begin_repair(failure, task)
        repair.failed.append(FailedTask(task.token, exclude=failure in self.options.exclude_on))
        self._close(task)

    def _overrun(self, task: OpenTask) -> None:
        task.overruns += 1
        if not task.reported:
            task.silent_overruns += 1
        task.reported = False
        upper = self._run.duration_bounds(self._run.index.tokens[task.token])[1]
        self._publish(
            TaskFailed,
            **self._task_fields(task),
            failure=FailureKind.OVERRUN,
            code="",
            message=f"still running past its upper bound ({upper * self._time.unit_s:g} s)",
            robot_result=None,
        )
        limit = self.options.max_overruns_per_task
        if task.silent_overruns > limit or task.overruns > OVERRUNS_WITH_PROGRESS * limit:
            self._halt(
                StopCause.TASK_ABANDONED,
                f"{task.value} on {task.component} overran its bound {task.overruns} times"
                + ("" if task.silent_overruns > limit else " while still reporting progress"),
                "executive",
            )
            return
        self._begin_repair(FailureKind.OVERRUN, task).overrunning.add(task.token)

    def _cancel(self, task: OpenTask, reason: str) -> None:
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

    def _begin_repair(self, failure: FailureKind, task: OpenTask) -> PendingRepair:
        if self._repair is None:
            self._repair = PendingRepair(failure, task.task_id)
        return self._repair

    def _do_repair(self) -> None:
        repair, self._repair = self._repair, None
        assert repair is not None
        done = len(self._ledger.replans)
        if done >= self.options.max_replans:
            self._halt(
                StopCause.REPLAN_LIMIT,
                f"{done} repairs so far, the limit is {self.options.max_replans}",
                "executive",
            )
            return
        run, now_u = self._run, self._now_u()
        times = dict(run.dispatcher.executed)
        times.update(repair.ended)
        for task in list(self._tasks.values()):
            if task.completed_at is not None:  # completions held for the plan: they are over
                times[run.index.tokens[task.token].end_point] = now_u
                self._close(task)
        failed_tokens = {f.token for f in repair.failed}
        robot_tasks = [
            t
            for t in self._tasks.values()
            if t.kind is AgentKind.ROBOT and t.token not in failed_tokens
        ]
        outcome = attempt_repair(
            run,
            ExecutedPrefix(
                now=now_u,
                times=times,
                failed=tuple(repair.failed),
                overrunning=frozenset(repair.overrunning),
            ),
            robot_tokens=[(t.token, t.task_id) for t in robot_tasks],
            replanner=self._replanner,
            time_limit_s=self.options.replan_time_limit_s,
            overrun_extension=self.options.overrun_extension,
            serial=self._serial,
            retry_time_limit_s=self.options.replan_retry_time_limit_s,
        )
        request, plan = outcome.request, outcome.plan
        self._ledger.replans.append(
            ReplanRecord(
                version=run.version + 1,
                failure=repair.failure,
                task_id=repair.task_id,
                time_s=self._since_start(self._clock.now()),
                latency_s=outcome.latency_s,
                status=plan.status.value if plan is not None else "none",
                notes=(repair.cause,) * bool(repair.cause) + (outcome.notes or outcome.failures),
            )
        )
        if request is None or plan is None:
            self._halt(
                StopCause.REPLAN_FAILED,
                f"after {repair.failure.value} of {repair.task_id}: "
                + " / ".join(outcome.failures),
                "executive",
            )
            return
        for task in robot_tasks:
            if task.token in outcome.withdrawn:
                self._cancel(task, "the plan changed: this work is planned again")
                self._close(task)
        self._serial = request.next_serial
        for derived in request.derived:
            self._derived[(derived.component, derived.name)] = derived
        try:
            new = RunningPlan(
                plan,
                request.domain,
                request.problem,
                version=run.version + 1,
                derived=self._derived,
                accept_uncontrollable=self.options.accept_uncontrollable,
                function_of=self._function_of,
            )
        except (PlanNotExecutableError, TemporalError) as error:
            self._halt(StopCause.REPLAN_FAILED, str(error), "executive")
            return
        self._run = new
        kept: list[str] = []
        task_of_token: dict[str, str] = {}
        for new_id, old_id in request.running.items():
            task_id = self._task_of_token.get(old_id)
            if task_id is not None and new_id in new.index.tokens:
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
            previous_version=run.version,
            failure=repair.failure,
            task_id=repair.task_id,
            latency_s=outcome.latency_s,
            status=plan.status.value,
            planned_makespan_s=None if makespan is None else makespan * self._time.unit_s,
            kept_running=tuple(kept),
            reposted=tuple(sorted(request.reposted)),
            reassigned=reassignments(request.retry_of, run.index, new),
            notes=(repair.cause,) * bool(repair.cause) + outcome.notes,
            guarantee=new.guarantee,
        )

    # -- ending ---------------------------------------------------------------------------------

    def _take_snapshot(self, *, finished: bool = False) -> None:
        running, upcoming = self._run.views(self._tasks.values(), self._time)
        snapshot = ExecutionSnapshot(
            plan_version=self._run.version,
            time_s=self._since_start(self._clock.now()),
            running=running,
            upcoming=upcoming,
            replans=len(self._ledger.replans),
            tasks_completed=self._ledger.completed,
            finished=finished,
        )
        with self._snapshot_lock:
            self._snapshot = snapshot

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
        return self._ledger.usage(self._run.domain.annotations.agents, self._since_start(end))

    def _finish(self) -> ExecutionResult:
        end = self._clock.now()
        usage, cycle = self._usage(end), self._since_start(end)
        self._publish(
            ShiftFinished,
            cycle_time_s=cycle,
            usage=usage,
            replans=len(self._ledger.replans),
            tasks_completed=self._ledger.completed,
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
        usage, cycle = self._usage(stop.halted_at), self._since_start(stop.halted_at)
        self._publish(
            ShiftStopped,
            cause=stop.cause,
            reason=stop.reason,
            source=stop.source,
            usage=usage,
            replans=len(self._ledger.replans),
            tasks_completed=self._ledger.completed,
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
            replans=tuple(self._ledger.replans),
            tasks_completed=self._ledger.completed,
            plan_version=self._run.version,
            final_plan=self._run.plan,
            final_domain=self._run.domain,
            final_problem=self._run.problem,
            executed=dict(self._run.dispatcher.executed),
            subscriber_errors=self.bus.errors,
        )
