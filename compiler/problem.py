"""The planning problem: initial facts from the cell's state, one goal token per pallet, and the
horizon derived from them.

Facts: every agent timeline starts Idle (`AT [0, 0] [0, +INF]`); every binary location starts Free,
or Busy when the cell state says something outside the batch holds it (until its `until` time, or
the whole horizon). Goals: one `<goal>` token per pallet on the goal timeline, its start no earlier
than the pallet's release and its end no later than its deadline.

Horizon (unless given): H = r + Σ_pallets W(goal) + 1, where r is the latest release or
occupancy end, and W is the serial worst case of one pallet: a function token weighs its upper
bound + 1 (the Idle gap after it), a simple task the heaviest of its alternatives, a disjunctive
task its heaviest constituent, a conjunctive task the sum of its constituents, a goal its heaviest
method. Doing every pallet one after the other with every duration at its upper bound fits in H,
so H never cuts off a plan; it is raised to the latest deadline if that is later.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import soho
from compiler.assignment import AgentLine, Assignments
from compiler.errors import RequestError, short
from compiler.locations import LocationLine
from compiler.naming import NameScope, identifier
from compiler.options import GoalRequest, Occupancy
from planner.domain import (
    ANY_DISTANCE,
    Bounds,
    Problem,
    ProblemToken,
    ProblemTokenKind,
)

Iri = str


@dataclass(frozen=True, slots=True)
class Pallet:
    """One goal instance of the batch."""

    token: str
    goal: soho.Goal
    request: GoalRequest


def pallets_of(requests: Sequence[tuple[GoalRequest, soho.Goal]]) -> tuple[Pallet, ...]:
    """Return one pallet per requested count, in request order, with distinct token ids."""
    scope = NameScope()
    named = [identifier(r.pallet) for r, _ in requests if r.pallet is not None]
    duplicates = sorted({n for n in named if named.count(n) > 1})
    if duplicates:
        raise RequestError(
            f"pallet ids {duplicates} are requested twice",
            hint="give every pallet of the batch its own id",
        )
    for name in named:
        scope.allocate(name)
    pallets = []
    counter = 0
    for request, goal in requests:
        if request.pallet is not None:
            pallets.append(Pallet(identifier(request.pallet), goal, request))
            continue
        for _ in range(request.count):
            while f"g{counter}" in named:
                counter += 1
            pallets.append(Pallet(scope.allocate(f"g{counter}"), goal, request))
            counter += 1
    return tuple(pallets)


class WorstCase:
    """The serial worst-case duration W (time units) of each task of one goal."""

    def __init__(
        self,
        knowledge: soho.CellKnowledge,
        assignments: Assignments,
        order: tuple[Iri, ...],
        children: Mapping[Iri, tuple[Iri, ...]],
        upper: Mapping[tuple[Iri, Iri], int],  # (agent, function) → upper bound
    ) -> None:
        self.weight: dict[Iri, int] = {}
        for iri in reversed(order):
            kind = knowledge.tasks[iri].kind
            if kind is soho.TaskKind.SIMPLE:
                self.weight[iri] = max(
                    sum(upper[u.agent.iri, u.function] + 1 for u in alternative.uses)
                    for alternative in assignments.simple[iri]
                )
            elif kind is soho.TaskKind.DISJUNCTIVE:
                self.weight[iri] = max(self.weight[c] for c in children[iri])
            else:
                self.weight[iri] = sum(self.weight[c] for c in children[iri])

    def of_goal(self, methods: Sequence[soho.Method], feasible: set[Iri]) -> int:
        """Return W of a goal: its heaviest feasible method."""
        return max(
            sum(self.weight[t] for t in set(m.tasks))
            for m in methods
            if all(t in feasible for t in m.tasks)
        )


def derive_horizon(
    pallets: Sequence[Pallet],
    weights: Mapping[Iri, int],
    occupied: Sequence[Occupancy],
    unit_s: float,
) -> int:
    """Return H (time units) as the module docstring states."""
    start = max(
        [p.request.release for p in pallets] + [o.until or 0.0 for o in occupied], default=0.0
    )
    horizon = math.ceil(start / unit_s) + sum(weights[p.goal.iri] for p in pallets) + 1
    deadlines = [p.request.deadline for p in pallets if p.request.deadline is not None]
    if deadlines:
        horizon = max(horizon, math.ceil(max(deadlines) / unit_s))
    return horizon


def build_problem(
    *,
    name: str,
    domain: str,
    pallets: Sequence[Pallet],
    goal_values: Mapping[Iri, str],
    goal_component: tuple[str, str],
    agents: Sequence[AgentLine],
    locations: Sequence[LocationLine],
    occupied: Mapping[Iri, Occupancy],
    horizon: int,
    unit_s: float,
) -> tuple[Problem, list[tuple[str, tuple[Iri, ...], str]]]:
    """Return the problem and, per token, the IRIs it stands for and a note (for the trace)."""
    tokens: list[ProblemToken] = []
    traced: list[tuple[str, tuple[Iri, ...], str]] = []
    scope = NameScope(tuple(p.token for p in pallets))
    for agent in agents:
        token = scope.allocate(f"idle_{agent.component}")
        tokens.append(_fact(token, agent.component, agent.timeline, "Idle", ANY_DISTANCE))
        traced.append((token, (agent.iri,), f"{short(agent.iri)} is idle at the start"))
    for line in locations:
        held = occupied.get(line.location.iri)
        if held is None:
            token = scope.allocate(f"free_{line.component}")
            tokens.append(_fact(token, line.component, line.timeline, "Free", ANY_DISTANCE))
            traced.append((token, (line.location.iri,), f"{line.location.label} is free"))
            continue
        until = horizon if held.until is None else min(horizon, math.ceil(held.until / unit_s))
        token = scope.allocate(f"busy_{line.component}")
        tokens.append(_fact(token, line.component, line.timeline, "Busy", Bounds.exactly(until)))
        traced.append(
            (
                token,
                (line.location.iri,),
                f"{line.location.label} is held by something outside the batch until {until}",
            )
        )
    component, timeline = goal_component
    for pallet in pallets:
        request = pallet.request
        start = Bounds(math.ceil(request.release / unit_s), None)
        end = (
            ANY_DISTANCE
            if request.deadline is None
            else Bounds(0, math.floor(request.deadline / unit_s))
        )
        tokens.append(
            ProblemToken(
                pallet.token,
                ProblemTokenKind.GOAL,
                component,
                timeline,
                goal_values[pallet.goal.iri],
                start=start,
                end=end,
            )
        )
        traced.append(
            (
                pallet.token,
                (pallet.goal.iri,),
                f"pallet {pallet.token}: {pallet.goal.name}",
            )
        )
    return Problem(name, domain, tuple(tokens), horizon=horizon), traced


def _fact(token: str, component: str, timeline: str, value: str, end: Bounds) -> ProblemToken:
    return ProblemToken(
        token, ProblemTokenKind.FACT, component, timeline, value, start=Bounds.exactly(0), end=end
    )
