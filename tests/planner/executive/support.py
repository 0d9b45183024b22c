"""Helpers shared by the executive's tests: prefixes cut from a plan's schedule, token lookups."""

from __future__ import annotations

from collections.abc import Iterable

from planner.domain.model import Domain, Problem
from planner.domain.plan import ORIGIN, Plan, PlanToken
from planner.executive import ExecutedPrefix, FailedTask
from planner.solve import SolveOptions, solve


def descendants(plan: Plan, root: str) -> list[PlanToken]:
    """Return the tokens created, directly or not, by the rule of `root` (root first)."""
    tokens = list(plan.tokens())
    out = [plan.token(root)]
    frontier = [root]
    while frontier:
        parent = frontier.pop()
        for token in tokens:
            if token.parent == parent:
                out.append(token)
                frontier.append(token.id)
    return out


def find(plan: Plan, root: str, component: str, value: str) -> PlanToken:
    """Return the one token of `component.value` under `root`."""
    (token,) = [t for t in descendants(plan, root) if (t.component, t.value) == (component, value)]
    return token


def prefix_at(
    plan: Plan,
    cut: float,
    *,
    now: float | None = None,
    failed: Iterable[FailedTask] = (),
    overrunning: Iterable[str] = (),
) -> ExecutedPrefix:
    """Return the prefix of an execution that followed the schedule exactly until `cut`."""
    assert plan.network is not None
    times: dict[str, float] = {ORIGIN: float(plan.origin)}
    points = set(plan.network.timepoints)
    for token in plan.tokens():
        for point, at in (
            (token.start_point, token.scheduled_start),
            (token.end_point, token.scheduled_end),
        ):
            if point in points and at <= cut:
                times[point] = float(at)
    return ExecutedPrefix(
        now=cut if now is None else now,
        times=times,
        failed=tuple(failed),
        overrunning=frozenset(overrunning),
    )


def solver(domain: Domain, problem: Problem, *, time_limit: float = 10.0) -> Plan:
    """Return `planner.solve`'s plan: the planner and replanner of these tests."""
    return solve(domain, problem, options=SolveOptions(time_limit=time_limit))
