"""Simple temporal networks with uncertainty (STNU): time points, requirements, contingent links.

Time points are named by strings and created on first mention. A requirement constraint
`lower <= t[target] - t[source] <= upper` is the planner's to satisfy; a contingent link
`t[target] - t[source] ∈ [lower, upper]` is a duration nature chooses (a person's task), observed
when its end happens. Seen as a plain STN (`is_consistent`, `minimal_network`, `bounds`), a
contingent link is read as a requirement with the same bounds.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from planner.temporal.distance import (
    DistanceGraph,
    DistanceMatrix,
    has_negative_cycle,
    minimal_distances,
    raise_inconsistent,
)
from planner.temporal.errors import TemporalError

#: Time in the network's units: ints from the planner, floats from observed durations.
Time = int | float


def _check_number(what: str, value: float) -> None:
    if isinstance(value, bool) or not isinstance(value, int | float) or math.isnan(value):
        raise TemporalError(f"{what}: bound {value!r} is not a number; use an int or a float")


def _fmt(value: float) -> str:
    if math.isinf(value):
        return "+inf" if value > 0 else "-inf"
    return str(int(value)) if float(value).is_integer() else f"{value:g}"


@dataclass(frozen=True, slots=True)
class Constraint:
    """Requirement link: `lower <= t[target] - t[source] <= upper` (±inf for no bound)."""

    source: str
    target: str
    lower: float
    upper: float

    def __post_init__(self) -> None:
        what = f"constraint {self.source}→{self.target}"
        _check_number(what, self.lower)
        _check_number(what, self.upper)
        if self.source == self.target:
            raise TemporalError(f"{what}: a constraint needs two different time points")
        if self.lower == math.inf or self.upper == -math.inf or self.lower > self.upper:
            raise TemporalError(
                f"{what} [{_fmt(self.lower)}, {_fmt(self.upper)}]: the lower bound must not exceed"
                " the upper bound, nor be +inf; swap or correct the bounds"
            )

    def __str__(self) -> str:
        return f"{self.target} - {self.source} ∈ [{_fmt(self.lower)}, {_fmt(self.upper)}]"


@dataclass(frozen=True, slots=True)
class Contingent:
    """Contingent link: nature sets t[target] - t[source] in [lower, upper], finite, lower >= 0."""

    source: str
    target: str
    lower: float
    upper: float

    def __post_init__(self) -> None:
        what = f"contingent link {self.source}→{self.target}"
        _check_number(what, self.lower)
        _check_number(what, self.upper)
        if self.source == self.target:
            raise TemporalError(f"{what}: the activation and the end must be different points")
        if not (0 <= self.lower <= self.upper < math.inf):
            raise TemporalError(
                f"{what} [{_fmt(self.lower)}, {_fmt(self.upper)}]: contingent durations need"
                " 0 <= lower <= upper < inf; give the task a finite worst case"
            )

    def __str__(self) -> str:
        return (
            f"{self.target} - {self.source} ∈ [{_fmt(self.lower)}, {_fmt(self.upper)}] (contingent)"
        )


class TemporalNetwork:
    """An STNU over named time points; build it with `add_constraint` and `add_contingent`."""

    def __init__(self, timepoints: Iterable[str] = ()) -> None:
        self._points: list[str] = []
        self._index: dict[str, int] = {}
        self._constraints: list[Constraint] = []
        self._contingents: list[Contingent] = []
        self._by_target: dict[str, Contingent] = {}
        self._minimal: DistanceMatrix | None = None
        for name in timepoints:
            self.add_timepoint(name)

    # -- building -------------------------------------------------------------------------------

    def add_timepoint(self, name: str) -> None:
        """Add a time point (no effect if it exists)."""
        if not isinstance(name, str) or not name:
            raise TemporalError(f"time point name {name!r}: use a non-empty string")
        if name not in self._index:
            self._index[name] = len(self._points)
            self._points.append(name)
            self._minimal = None

    def add_constraint(self, source: str, target: str, lower: float, upper: float) -> None:
        """Require `lower <= t[target] - t[source] <= upper`; ±inf leaves a side open."""
        constraint = Constraint(source, target, lower, upper)
        self.add_timepoint(source)
        self.add_timepoint(target)
        self._constraints.append(constraint)
        self._minimal = None

    def add_contingent(self, source: str, target: str, lower: float, upper: float) -> None:
        """Declare that nature sets `t[target] - t[source]` within [lower, upper]."""
        link = Contingent(source, target, lower, upper)
        if target in self._by_target:
            raise TemporalError(
                f"contingent link {source}→{target}: {target!r} already ends the contingent link"
                f" {self._by_target[target].source}→{target}; a point can end only one; add a"
                " requirement between the two instead"
            )
        ancestor: str | None = source
        while ancestor is not None:
            if ancestor == target:
                raise TemporalError(
                    f"contingent link {source}→{target}: it closes a cycle of contingent links"
                    " (each would have to end before it starts); remove one of them"
                )
            parent = self._by_target.get(ancestor)
            ancestor = None if parent is None else parent.source
        self.add_timepoint(source)
        self.add_timepoint(target)
        self._contingents.append(link)
        self._by_target[target] = link
        self._minimal = None

    def copy(self) -> TemporalNetwork:
        """Return an independent copy."""
        other = TemporalNetwork(self._points)
        other._constraints = list(self._constraints)
        other._contingents = list(self._contingents)
        other._by_target = dict(self._by_target)
        other._minimal = self._minimal
        return other

    # -- views ----------------------------------------------------------------------------------

    @property
    def timepoints(self) -> tuple[str, ...]:
        """Return the time points in insertion order."""
        return tuple(self._points)

    @property
    def constraints(self) -> tuple[Constraint, ...]:
        """Return the requirement constraints in insertion order."""
        return tuple(self._constraints)

    @property
    def contingents(self) -> tuple[Contingent, ...]:
        """Return the contingent links in insertion order."""
        return tuple(self._contingents)

    def contingent_ending_at(self, point: str) -> Contingent | None:
        """Return the contingent link whose end is `point`, if any."""
        return self._by_target.get(point)

    def is_contingent(self, point: str) -> bool:
        """Return whether `point` is the end of a contingent link (observed, not scheduled)."""
        return point in self._by_target

    def index(self, point: str) -> int:
        """Return the position of a time point in `timepoints`."""
        try:
            return self._index[point]
        except KeyError:
            raise TemporalError(
                f"unknown time point {point!r}; add it with add_timepoint or a constraint"
            ) from None

    def __len__(self) -> int:
        return len(self._points)

    def __repr__(self) -> str:
        return (
            f"TemporalNetwork({len(self._points)} points, {len(self._constraints)} constraints,"
            f" {len(self._contingents)} contingent links)"
        )

    # -- STN reasoning --------------------------------------------------------------------------

    def distance_graph(self) -> DistanceGraph:
        """Return the STN distance graph (contingent links read as requirements)."""
        sources: list[int] = []
        targets: list[int] = []
        weights: list[float] = []
        reasons: list[str] = []
        links: list[Constraint | Contingent] = [*self._constraints, *self._contingents]
        for link in links:
            a, b = self._index[link.source], self._index[link.target]
            if link.upper < math.inf:
                sources.append(a)
                targets.append(b)
                weights.append(float(link.upper))
                reasons.append(str(link))
            if link.lower > -math.inf:
                sources.append(b)
                targets.append(a)
                weights.append(-float(link.lower))
                reasons.append(str(link))
        return DistanceGraph(
            timepoints=tuple(self._points),
            sources=np.array(sources, dtype=np.int64),
            targets=np.array(targets, dtype=np.int64),
            weights=np.array(weights, dtype=np.float64),
            reasons=tuple(reasons),
        )

    def is_consistent(self) -> bool:
        """Return whether some schedule satisfies every constraint (contingents as requirements)."""
        if self._minimal is not None:
            return True
        return not has_negative_cycle(self.distance_graph())

    def minimal_network(self) -> DistanceMatrix:
        """Return all-pairs shortest distances; raise `InconsistentNetworkError` naming a cycle."""
        if self._minimal is None:
            self._minimal = minimal_distances(self.distance_graph())
        return self._minimal

    def bounds(self, origin: str) -> dict[str, tuple[float, float]]:
        """Return [earliest, latest] of every point relative to `origin` (±inf when unbounded)."""
        distances = self.minimal_network()
        o = distances.index(origin)
        return {
            name: (-float(distances.matrix[i, o]), float(distances.matrix[o, i]))
            for i, name in enumerate(distances.timepoints)
        }

    def earliest_schedule(self, origin: str) -> dict[str, float]:
        """Return the earliest consistent time of every point, `origin` at 0.

        Raises `InconsistentNetworkError` if no schedule exists and `TemporalError` if some point
        has no lower bound relative to `origin`.
        """
        schedule = {name: lower for name, (lower, _) in self.bounds(origin).items()}
        unbounded = [name for name, time in schedule.items() if time == -math.inf]
        if unbounded:
            raise TemporalError(
                f"no earliest schedule from {origin!r}: {', '.join(unbounded[:10])} may be"
                f" arbitrarily early; add constraints such as add_constraint({origin!r}, point,"
                " 0, inf)"
            )
        return schedule


def check_consistency(network: TemporalNetwork) -> None:
    """Raise `InconsistentNetworkError` naming a negative cycle if the network has no schedule."""
    graph = network.distance_graph()
    if has_negative_cycle(graph):
        raise_inconsistent(graph)
