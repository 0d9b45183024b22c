"""Static lower bounds on token durations, read from the rules' distance constraints.

A functional token that CONTAINS a chain of tasks lasts at least as long as the chain; a Busy
token a process lies DURING lasts at least as long as the process. CP-SAT does not infer such
differences from bounds propagation, so without them its no-overlap reasoning sees a position's
Busy tokens as 1 unit long and its lower bounds stay weak. Each rule instance is a small simple
temporal network (trigger, token variables, relations, duration bounds); its shortest paths give
the least duration of each token in that rule, bottom-up (children first) then top-down.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planner.solve.expansion import Alternative, Candidate
from planner.solve.relations import Point, Role, distances

INFEASIBLE = 2**62


@dataclass(frozen=True, slots=True)
class DurationBounds:
    """Per candidate its least duration; per (candidate, alternative) the trigger's least one.

    A least duration of INFEASIBLE means the candidate (or alternative) cannot be in a plan.
    """

    least: list[int]
    alternatives: dict[tuple[int, int], int]


def rule_matrix(
    trigger: Candidate,
    alternative: Alternative,
    least: list[int],
    most: list[int],
) -> tuple[dict[int, int], np.ndarray] | None:
    """Return the rule instance's points (2·slot start, 2·slot+1 end) and shortest distances.

    `matrix[u, v]` is the largest `t[v] − t[u]` the instance allows; None if it is inconsistent.
    """
    members = [trigger.index, *alternative.children.values()]
    slot = {index: i for i, index in enumerate(dict.fromkeys(members))}
    size = 2 * len(slot)
    edges: dict[tuple[int, int], int] = {}

    def add(u: int, v: int, weight: int) -> None:  # t[v] − t[u] ≤ weight
        if (u, v) not in edges or weight < edges[(u, v)]:
            edges[(u, v)] = weight

    for index, i in slot.items():
        add(2 * i, 2 * i + 1, most[index])
        add(2 * i + 1, 2 * i, -least[index])
    for relation in alternative.rule.relations:
        ends = {
            Role.A: trigger.index
            if relation.source is None
            else alternative.children[relation.source],
            Role.B: alternative.children[relation.target],
        }
        for d in distances(relation.kind, relation.bounds):
            x = 2 * slot[ends[d.frm[0]]] + (d.frm[1] is Point.END)
            y = 2 * slot[ends[d.to[0]]] + (d.to[1] is Point.END)
            if d.upper is not None:
                add(x, y, d.upper)
            add(y, x, -d.lower)
    matrix = shortest_distances(size, edges)
    return None if matrix is None else (slot, matrix)


def shortest_distances(size: int, edges: dict[tuple[int, int], int]) -> np.ndarray | None:
    """Return all-pairs shortest distances of a small graph (None: a negative cycle).

    Floyd–Warshall on a dense matrix: the rule instances have a few dozen points, where this is
    much faster than a sparse solver's setup.
    """
    d = np.full((size, size), np.inf)
    np.fill_diagonal(d, 0.0)
    for (u, v), weight in edges.items():
        d[u, v] = min(d[u, v], weight)
    for k in range(size):
        np.minimum(d, d[:, k : k + 1] + d[k : k + 1, :], out=d)
    if (np.diagonal(d) < 0).any():
        return None
    return d


def _rule_bounds(
    trigger: Candidate,
    alternative: Alternative,
    least: list[int],
    most: list[int],
) -> dict[int, int] | None:
    """Return the least duration of each token of the rule instance; None if inconsistent."""
    found = rule_matrix(trigger, alternative, least, most)
    if found is None:
        return None
    slot, matrix = found
    return {index: int(-matrix[2 * i + 1, 2 * i]) for index, i in slot.items()}


def least_durations(
    candidates: list[Candidate], lower: list[int], upper: list[int]
) -> DurationBounds:
    """Return static least durations given each candidate's own duration bounds."""
    least = list(lower)
    alternatives: dict[tuple[int, int], int] = {}
    # rule instances repeat (one per pallet, per alternative): same rule, same bounds, same answer
    cache: dict[tuple[int, tuple[tuple[int, int], ...]], tuple[int, ...] | None] = {}

    def bounds_of(c: Candidate, alternative: Alternative) -> dict[int, int] | None:
        members = list(dict.fromkeys([c.index, *alternative.children.values()]))
        key = (id(alternative.rule), tuple((least[i], upper[i]) for i in members))
        if key not in cache:
            found = _rule_bounds(c, alternative, least, upper)
            cache[key] = None if found is None else tuple(found[i] for i in members)
        values = cache[key]
        return None if values is None else dict(zip(members, values, strict=True))

    def visit(c: Candidate, *, update_children: bool) -> None:
        per_alternative = []
        for k, alternative in enumerate(c.alternatives):
            found = bounds_of(c, alternative)
            if found is None:
                per_alternative.append(INFEASIBLE)
                alternatives[(c.index, k)] = INFEASIBLE
                continue
            per_alternative.append(found[c.index])
            alternatives[(c.index, k)] = max(found[c.index], alternatives.get((c.index, k), 0))
            if update_children:
                for child in alternative.children.values():
                    least[child] = max(least[child], found[child])
        if per_alternative and c.can_be_fresh and not c.merge_targets:
            least[c.index] = max(least[c.index], min(per_alternative))

    for c in reversed(candidates):
        visit(c, update_children=False)
    for c in candidates:
        visit(c, update_children=True)
    return DurationBounds(least, alternatives)


@dataclass(frozen=True, slots=True)
class Margins:
    """Per candidate, least times around it in any plan that contains it.

    `head[i]`: from the origin to its start; `tail[i]`: from its end to the makespan (the latest
    end of a goal or rule token). A timeline's tokens all lie between its smallest head and its
    smallest tail, which strengthens its load bound (the cobot waits for the first placing and
    the last finishing is the worker's).
    """

    head: list[int]
    tail: list[int]


def margins(
    candidates: list[Candidate], least: list[int], upper: list[int], origin: int
) -> Margins:
    """Return each candidate's head and tail, propagated down the rule instances."""
    head = [0] * len(candidates)
    tail = [0] * len(candidates)
    cache: dict[tuple[int, tuple[tuple[int, int], ...]], tuple[dict[int, int], np.ndarray] | None]
    cache = {}
    for c in candidates:
        token = c.problem_token
        if token is not None:
            head[c.index] = max(0, token.start.lower - origin)
    for c in candidates:  # parents come before their children
        for alternative in c.alternatives:
            members = list(dict.fromkeys([c.index, *alternative.children.values()]))
            key = (id(alternative.rule), tuple((least[i], upper[i]) for i in members))
            if key not in cache:
                cache[key] = rule_matrix(c, alternative, least, upper)
            found = cache[key]
            if found is None:
                continue
            matrix = found[1]
            slot = {index: i for i, index in enumerate(members)}
            me = slot[c.index]
            for child in alternative.children.values():
                i = slot[child]
                after_start = -matrix[2 * i, 2 * me]  # least t[child.s] − t[c.s]
                before_end = -matrix[2 * me + 1, 2 * i + 1]  # least t[c.e] − t[child.e]
                if np.isfinite(after_start):
                    head[child] = max(head[child], int(head[c.index] + after_start))
                if np.isfinite(before_end):
                    tail[child] = max(tail[child], int(tail[c.index] + before_end))
    return Margins(head, tail)
