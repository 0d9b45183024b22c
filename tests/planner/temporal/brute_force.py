"""Exhaustive controllability oracles for tiny STNUs with integer bounds.

Independent of `planner.temporal`: they read a plain `Spec` and play the execution out on the
integer grid, sharing no code with the graph algorithms they check.

Why the integer grid is exact here (all bounds integers, every contingent lower bound >= 1, every
point within [0, horizon] of the origin, which is executed at 0):

* Strong controllability: the condition "for every duration vector the constraints hold" is
  linear in the durations, so it holds on the box [l, u]^k iff it holds at its integer corners,
  which the enumeration covers; and if some real schedule works, the reduced STN over the
  controllable points (integer weights) is consistent, so an integer schedule works too.
* Dynamic controllability: if a real strategy exists, the network has a dispatchable form with
  integer weights, and executing each point at the earliest time its window and waits allow only
  produces integers when the observed times are integers, so an integer strategy wins against
  integer nature. Conversely, if nature wins in real time, it wins by ending each contingent
  link at its lower or upper bound (the only choices the reductions that expose a semi-reducible
  negative cycle use), and those are integers. Nature moves first at each instant and the
  controller may react at the same instant (instantaneous reaction, as in Morris's semantics);
  with lower bounds >= 1 no contingent link can end at the instant it starts, so one
  nature-then-controller round per instant is the whole of an instant.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from functools import cache

import numpy as np


@dataclass(frozen=True)
class Spec:
    """A tiny STNU: point 0 is the origin; `links` are (activation, end, lower, upper)."""

    size: int
    links: tuple[tuple[int, int, int, int], ...]
    requirements: tuple[tuple[int, int, float, float], ...]  # (x, y, lo, hi): lo <= y - x <= hi
    horizon: int

    @property
    def ends(self) -> dict[int, tuple[int, int, int]]:
        return {c: (a, lo, hi) for a, c, lo, hi in self.links}

    @property
    def controllable(self) -> tuple[int, ...]:
        ends = self.ends
        return tuple(p for p in range(1, self.size) if p not in ends)


def _holds(spec: Spec, times: tuple[int, ...]) -> bool:
    for x, y, lo, hi in spec.requirements:
        if times[x] >= 0 and times[y] >= 0 and not (lo <= times[y] - times[x] <= hi):
            return False
    return True


def dynamically_controllable(spec: Spec) -> bool:
    """Decide DC by exhaustive search of the execution game on the integer grid."""
    ends = spec.ends
    controllable = spec.controllable
    requirements = spec.requirements

    def doomed(times: tuple[int, ...], now: int) -> bool:
        # An unexecuted point whose deadline after an executed one has passed can never be placed.
        for x, y, lo, hi in requirements:
            if times[x] >= 0 and times[y] < 0 and now > times[x] + hi:
                return True
            if times[y] >= 0 and times[x] < 0 and now > times[y] - lo:
                return True
        return False

    @cache
    def controller_wins(now: int, times: tuple[int, ...]) -> bool:
        """Nature moves at `now`, then the controller; True if the controller can force a win."""
        if all(t >= 0 for t in times):
            return True
        if now > spec.horizon or doomed(times, now):
            return False
        must, may = [], []
        for c, (a, lo, hi) in ends.items():
            if times[c] < 0 and times[a] >= 0:
                if times[a] + hi == now:
                    must.append(c)
                elif times[a] + lo <= now < times[a] + hi:
                    may.append(c)
        for size in range(len(may) + 1):
            for chosen in itertools.combinations(may, size):
                after = list(times)
                for c in (*must, *chosen):
                    after[c] = now
                observed = tuple(after)
                if not _holds(spec, observed) or not controller_reacts(now, observed):
                    return False
        return True

    def controller_reacts(now: int, times: tuple[int, ...]) -> bool:
        waiting = [p for p in controllable if times[p] < 0]
        for size in range(len(waiting) + 1):
            for chosen in itertools.combinations(waiting, size):
                after = list(times)
                for p in chosen:
                    after[p] = now
                executed = tuple(after)
                if _holds(spec, executed) and controller_wins(now + 1, executed):
                    return True
        return False

    start = tuple([0] + [-1] * (spec.size - 1))
    # The origin is executed at 0 by the controller; others may join it at 0.
    return controller_reacts(0, start)


def strongly_controllable(spec: Spec) -> bool:
    """Decide SC by trying every integer schedule against every integer duration vector."""
    controllable = spec.controllable
    schedules = list(itertools.product(range(spec.horizon + 1), repeat=len(controllable)))
    grid = np.array(schedules, dtype=float).reshape(len(schedules), len(controllable))
    outcomes = list(itertools.product(*(range(lo, hi + 1) for _, _, lo, hi in spec.links)))
    ok = np.ones(len(grid), dtype=bool)
    for outcome in outcomes:
        times: dict[int, np.ndarray] = {0: np.zeros(len(grid))}
        for k, p in enumerate(controllable):
            times[p] = grid[:, k]
        for (activation, end, _, _), duration in zip(spec.links, outcome, strict=True):
            assert activation in times, "links must be listed after the link that activates them"
            times[end] = times[activation] + duration
        for x, y, lo, hi in spec.requirements:
            difference = times[y] - times[x]
            ok &= (difference >= lo) & (difference <= hi)
        if not ok.any():
            return False
    return bool(ok.any())


def as_lists(spec: Spec) -> tuple[list[str], list[tuple[str, str, float, float]]]:
    """Return point names and requirement tuples with names, for building a network."""
    names = ["origin"] + [f"p{i}" for i in range(1, spec.size)]
    return names, [(names[x], names[y], lo, hi) for x, y, lo, hi in spec.requirements]


INF = math.inf
