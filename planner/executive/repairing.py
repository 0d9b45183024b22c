"""One repair: build the problem of the rest, plan it, and relax when that fails.

Relaxations, tried in turn when the rest cannot be planned as things stand (at most four):
redo finished tasks that bound a window that has closed (`ReplanError.redo`: a support that
ended before the work it supports), redo the finished tasks that bound the remaining work's
windows when the planner finds no plan (`ReplanRequest.bounded_by`), and withdraw the robot's
running tasks so that their work is planned again (a hold that will end before the person can
start).
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace

from planner.domain.plan import Plan, PlanStatus
from planner.executive.errors import ReplanError
from planner.executive.events import Reassignment
from planner.executive.replan import (
    ExecutedPrefix,
    FailedTask,
    Replanner,
    ReplanRequest,
    build_replan,
)
from planner.executive.running import RunningPlan
from planner.executive.tasks import PlanIndex


@dataclass(frozen=True, slots=True)
class RepairOutcome:
    """A repair's result: the request and plan (None if every attempt failed), the notes of
    the attempt that worked or the reasons each failed, the wall seconds it took, and the robot
    tasks withdrawn (tokens of the old plan)."""

    request: ReplanRequest | None
    plan: Plan | None
    notes: tuple[str, ...]
    failures: tuple[str, ...]
    latency_s: float
    withdrawn: tuple[str, ...]


def attempt_repair(
    running: RunningPlan,
    prefix: ExecutedPrefix,
    *,
    robot_tokens: Sequence[tuple[str, str]],
    replanner: Replanner,
    time_limit_s: float,
    overrun_extension: float,
    serial: int,
    retry_time_limit_s: float | None = None,
) -> RepairOutcome:
    """Plan the rest after `prefix`, relaxing as the module docstring says.

    `robot_tokens` are the (token, task id) pairs of the robot's running tasks. A planner that
    runs out of time before finding any plan is asked once more with `retry_time_limit_s`.
    """
    started = time.perf_counter()
    failures: list[str] = []
    extra: list[str] = []
    failed = list(prefix.failed)
    withdrawn = False
    limit, extended = time_limit_s, retry_time_limit_s is None
    for _ in range(6):  # the problem as it is, a longer search, then up to four relaxations
        try:
            request = build_replan(
                running.index,
                running.problem,
                replace(prefix, failed=tuple(failed)),
                overrun_extension=overrun_extension,
                serial=serial,
                version=running.version + 1,
            )
        except ReplanError as error:
            failures.append(str(error))
            redo = [t for t in error.redo if t not in {f.token for f in failed}]
            if not redo:
                break
            failed += [FailedTask(t, exclude=False) for t in redo]
            extra.append(
                f"{error}: the finished {', '.join(redo)} will be done again, since what must "
                "happen within it has not"
            )
            continue
        plan = replanner(request.domain, request.problem, time_limit=limit)
        if plan.status.has_plan and plan.network is not None:
            return RepairOutcome(
                request,
                plan,
                (*request.notes, *extra),
                tuple(failures),
                time.perf_counter() - started,
                tuple(token for token, _ in robot_tokens) if withdrawn else (),
            )
        detail = "; ".join(
            [f"{u.element}: {u.reason}" for u in plan.unsupported] + list(plan.notes[:3])
        )
        failures.append(
            f"the planner returned {plan.status.value} for the remaining goals"
            + (f" ({detail})" if detail else "")
        )
        if plan.status is PlanStatus.TIMEOUT and not extended:
            assert retry_time_limit_s is not None
            limit, extended = retry_time_limit_s, True
            extra.append(f"no plan within {time_limit_s:g} s: searched again for {limit:g} s")
            continue
        redo = [t for t in request.bounded_by if t not in {f.token for f in failed}]
        if redo:
            failed += [FailedTask(t, exclude=False) for t in redo]
            extra.append(
                f"no plan kept the finished {', '.join(redo)}, which bound the remaining work: "
                "they will be done again"
            )
            continue
        if withdrawn or not robot_tokens:
            break
        withdrawn = True
        failed += [FailedTask(token, exclude=False) for token, _ in robot_tokens]
        extra.append(
            "the rest could not be planned around the robot's running tasks "
            f"({', '.join(task for _, task in robot_tokens)}): they were withdrawn and their "
            "work planned again"
        )
    return RepairOutcome(None, None, (), tuple(failures), time.perf_counter() - started, ())


def reassignments(
    retry_of: Mapping[str, str], old: PlanIndex, new: RunningPlan
) -> tuple[Reassignment, ...]:
    """Return where the new plan puts the work of each failed task."""
    out = []
    for failed_token, new_root in retry_of.items():
        failed = old.tokens.get(failed_token)
        if failed is None:
            continue
        for token in new.descendant_tasks(new_root):
            out.append(
                Reassignment(
                    task_id=failed_token,
                    failed_component=failed.component,
                    failed_value=old.original_value(failed.component, failed.value),
                    component=token.component,
                    value=new.index.original_value(token.component, token.value),
                )
            )
    return tuple(out)
