"""Which gaps between two consecutive tokens of a primitive timeline legal transitions can fill.

Between a token of value u and the next token of value w, the gap `w.start − u.end` must be the
total duration of a path u → x1 → … → xk → w in the transition graph T (k = 0 means w ∈ T(u) and
a gap of 0), each xi lasting a duration in D(xi). `TransitionGaps` computes that set exactly, as
a union of integer intervals clipped to the horizon, and finds a concrete path for a given gap.

Every such set is closed under composition (a fill for u..v, then v, then a fill for v..w is a
fill for u..w), so requiring a legal gap between *every* ordered pair of tokens is the same as
requiring it between consecutive ones: the solver can post pairwise constraints.
"""

from __future__ import annotations

import heapq
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from planner.domain.model import Bounds, Domain, Problem, StateVariable, Value
from planner.errors import PlannerError

#: More intervals than this in one gap set means a pathological transition graph.
MAX_INTERVALS = 256
#: Longest fill path (number of intermediate values) the planner will insert.
MAX_FILL_LENGTH = 64


@dataclass(frozen=True, slots=True)
class IntervalSet:
    """A union of disjoint, sorted, non-adjacent closed integer intervals."""

    intervals: tuple[tuple[int, int], ...] = ()

    @classmethod
    def of(cls, pairs: Iterable[tuple[int, int]]) -> IntervalSet:
        """Return the normalized union of `pairs` (empty pairs, lo > hi, are dropped)."""
        ordered = sorted((lo, hi) for lo, hi in pairs if lo <= hi)
        merged: list[tuple[int, int]] = []
        for lo, hi in ordered:
            if merged and lo <= merged[-1][1] + 1:
                merged[-1] = (merged[-1][0], max(merged[-1][1], hi))
            else:
                merged.append((lo, hi))
        return cls(tuple(merged))

    @property
    def empty(self) -> bool:
        """Return whether the set has no element."""
        return not self.intervals

    @property
    def minimum(self) -> int:
        """Return the smallest element; the set must not be empty."""
        return self.intervals[0][0]

    def union(self, other: IntervalSet) -> IntervalSet:
        """Return the union of both sets."""
        return IntervalSet.of(self.intervals + other.intervals)

    def shift(self, lower: int, upper: int, *, limit: int) -> IntervalSet:
        """Return {a + d : a in self, lower ≤ d ≤ upper}, clipped to [0, limit]."""
        return IntervalSet.of((lo + lower, min(hi + upper, limit)) for lo, hi in self.intervals)

    def intersect(self, lower: int, upper: int) -> IntervalSet:
        """Return the part of the set inside [lower, upper]."""
        return IntervalSet.of((max(lo, lower), min(hi, upper)) for lo, hi in self.intervals)

    def contains(self, value: int) -> bool:
        """Return whether `value` is in the set."""
        return any(lo <= value <= hi for lo, hi in self.intervals)

    def is_interval(self, lower: int, upper: int) -> bool:
        """Return whether the set is exactly [lower, upper]."""
        return self.intervals == ((lower, upper),)

    def flat(self) -> list[int]:
        """Return [lo0, hi0, lo1, hi1, …] (the form CP-SAT's Domain.FromFlatIntervals takes)."""
        return [bound for pair in self.intervals for bound in pair]


def clamp_duration(duration: Bounds, horizon: int) -> tuple[int, int]:
    """Return a value's duration bounds with the upper bound clamped to `horizon`.

    A lower bound beyond the horizon stays: the result is then empty (lower > upper), since no
    token of that value fits.
    """
    upper = horizon if duration.upper is None else min(duration.upper, horizon)
    return duration.lower, upper


def filler_values(domain: Domain, problem: Problem, sv: StateVariable) -> frozenset[str]:
    """Return the values that may fill gaps on `sv`.

    They are the controllable values that trigger no rule and that no rule or goal asks for:
    pure "nothing happens" states such as Idle or Free. A timeline without such a value falls
    back to those its facts start in, then to every controllable value without rules.
    """
    requested = {(s.component, s.value) for rule in domain.rules for s in rule.tokens}
    requested |= {(g.component, g.value) for g in problem.goals}
    quiet = [
        v.name
        for v in sv.values
        if not v.controllability.contingent and not domain.rules_for(sv.component, v.name)
    ]
    fillers = [name for name in quiet if (sv.component, name) not in requested]
    if not fillers:  # the rest state is what the timeline starts in
        starts = {f.value for f in problem.facts if f.component == sv.component}
        fillers = [name for name in quiet if name in starts]
    return frozenset(fillers or quiet)


@dataclass(frozen=True, slots=True)
class FillStep:
    """One intermediate value of a fill path and the duration it takes at the schedule."""

    value: str
    duration: int


class TransitionGaps:
    """The legal gap sets G(u, w) of one state variable, within a horizon of `span` time units.

    Only `fillers` may stand between two tokens: the planner fills gaps with controllable values
    that trigger no rule (Idle, Free), never with a task value nobody asked for.
    """

    def __init__(
        self, state_variable: StateVariable, span: int, fillers: frozenset[str] | None = None
    ) -> None:
        self.state_variable = state_variable
        self.span = span
        self.fillers = (
            frozenset(v.name for v in state_variable.values) if fillers is None else fillers
        )
        self._values = {v.name: v for v in state_variable.values}
        self._durations = {v.name: clamp_duration(v.duration, span) for v in state_variable.values}
        self._predecessors: dict[str, list[str]] = {v.name: [] for v in state_variable.values}
        for value in state_variable.values:
            for successor in dict.fromkeys(value.successor_names):
                self._predecessors[successor].append(value.name)
        self._reach: dict[str, dict[str, IntervalSet]] = {}
        self._gaps: dict[tuple[str, str], IntervalSet] = {}
        self._least: dict[str, dict[str, int]] = {}

    def least_gap_among(self, values: set[str]) -> int:
        """Return the smallest legal gap between two tokens of `values` (0 if none is legal)."""
        sets = (self.gaps(u, w) for u in values for w in values)
        return min((g.minimum for g in sets if not g.empty), default=0)

    def _reachable(self, source: str) -> dict[str, IntervalSet]:
        """Return, per value x, the total durations of paths source → … → x (x's included)."""
        cached = self._reach.get(source)
        if cached is not None:
            return cached
        reach: dict[str, IntervalSet] = {}
        frontier: list[str] = []
        for successor in self._next(source):
            lower, upper = self._durations[successor]
            reach[successor] = IntervalSet.of([(lower, upper)]).intersect(0, self.span)
            frontier.append(successor)
        while frontier:
            current = frontier.pop(0)
            for successor in self._next(current):
                lower, upper = self._durations[successor]
                grown = reach[current].shift(lower, upper, limit=self.span)
                before = reach.get(successor, IntervalSet())
                after = before.union(grown)
                if after != before:
                    if len(after.intervals) > MAX_INTERVALS:
                        raise PlannerError(
                            f"state variable {self.state_variable.component}: the durations "
                            f"reachable through transitions from {source!r} form more than "
                            f"{MAX_INTERVALS} separate intervals; give the intermediate values "
                            "wider duration bounds"
                        )
                    reach[successor] = after
                    if successor not in frontier:
                        frontier.append(successor)
        self._reach[source] = reach
        return reach

    def _next(self, value: str) -> list[str]:
        """Return the successors of `value` that may fill a gap."""
        return [s for s in dict.fromkeys(self._values[value].successor_names) if s in self.fillers]

    def gaps(self, before: str, after: str) -> IntervalSet:
        """Return G(before, after): the gaps legal transitions can fill between the two values."""
        key = (before, after)
        cached = self._gaps.get(key)
        if cached is not None:
            return cached
        parts: list[tuple[int, int]] = []
        if after in self._values[before].successor_names:
            parts.append((0, 0))
        reach = self._reachable(before)
        for predecessor in self._predecessors[after]:
            if predecessor in reach and predecessor in self.fillers:
                parts.extend(reach[predecessor].intervals)
        result = IntervalSet.of(parts).intersect(0, self.span)
        self._gaps[key] = result
        return result

    def least_gap(self, before: str, after: str) -> int | None:
        """Return the smallest gap legal between the two values (None: no path at all).

        Shortest paths over the values' least durations: much cheaper than `gaps`, and enough
        to show that two gap tables agree when one of them is already an unbounded interval.
        """
        if after in self._values[before].successor_names:
            return 0
        least = self._least.get(before)
        if least is None:
            least = {}
            queue = [(self._durations[s][0], s) for s in self._next(before)]
            heapq.heapify(queue)
            while queue:
                total, value = heapq.heappop(queue)
                if value in least:
                    continue
                least[value] = total
                for successor in self._next(value):
                    if successor not in least:
                        heapq.heappush(queue, (total + self._durations[successor][0], successor))
            self._least[before] = least
        found = [least[p] for p in self._predecessors[after] if p in least and p in self.fillers]
        return min(found, default=None)

    def agrees_with(self, other: TransitionGaps, before: str, after: str) -> bool:
        """Return whether both tables allow the same gaps between the two values.

        `other` must allow at least what this one does (a table with more fillers); when this
        one already allows every gap from its minimum to the horizon and `other` allows none
        smaller, they agree without computing `other`'s sets.
        """
        mine = self.gaps(before, after)
        if not mine.empty and mine.is_interval(mine.minimum, self.span):
            least = other.least_gap(before, after)
            if least is not None and least >= mine.minimum:
                return True
        return mine == other.gaps(before, after)

    def fill_path(self, before: str, after: str, gap: int) -> tuple[FillStep, ...]:
        """Return the shortest path of intermediate values whose durations sum to `gap`.

        Raise PlannerError when no legal path of at most MAX_FILL_LENGTH values exists (the
        solver only produces gaps in `gaps(before, after)`, so this signals a bug).
        """
        if gap == 0 and after in self._values[before].successor_names:
            return ()
        # layers[k][x]: sums of paths before → x1 … xk = x (x's duration included).
        layers: list[dict[str, IntervalSet]] = []
        layer: dict[str, IntervalSet] = {}
        for successor in self._next(before):
            lower, upper = self._durations[successor]
            layer[successor] = IntervalSet.of([(lower, upper)]).intersect(0, self.span)
        for _ in range(MAX_FILL_LENGTH):
            layers.append(layer)
            for last in self._predecessors[after]:
                if last in layer and last in self.fillers and layer[last].contains(gap):
                    return self._backtrack(layers, last, gap)
            following: dict[str, IntervalSet] = {}
            for current, sums in layer.items():
                for successor in self._next(current):
                    lower, upper = self._durations[successor]
                    grown = sums.shift(lower, upper, limit=self.span)
                    following[successor] = following.get(successor, IntervalSet()).union(grown)
            if not following:
                break
            layer = following
        raise PlannerError(
            f"state variable {self.state_variable.component}: no transition path of at most "
            f"{MAX_FILL_LENGTH} values fills a gap of {gap} between {before!r} and {after!r}"
        )

    def _backtrack(
        self, layers: Sequence[dict[str, IntervalSet]], last: str, gap: int
    ) -> tuple[FillStep, ...]:
        steps: list[FillStep] = []
        remaining = gap
        current = last
        for depth in range(len(layers) - 1, -1, -1):
            lower, upper = self._durations[current]
            if depth == 0:
                steps.append(FillStep(current, remaining))
                break
            # choose a predecessor y and a duration d of `current` with remaining − d ∈ sums(y)
            chosen: tuple[str, int] | None = None
            for previous in self._predecessors[current]:
                if previous not in self.fillers:
                    continue
                sums = layers[depth - 1].get(previous)
                if sums is None:
                    continue
                window = sums.intersect(remaining - upper, remaining - lower)
                if not window.empty:
                    chosen = (previous, window.intervals[-1][1])
                    break
            if chosen is None:  # pragma: no cover - the forward pass guarantees a predecessor
                raise PlannerError(f"internal error: cannot rebuild a fill path for gap {gap}")
            previous, prefix = chosen
            steps.append(FillStep(current, remaining - prefix))
            remaining = prefix
            current = previous
        return tuple(reversed(steps))

    def path_bounds(self, steps: Sequence[FillStep]) -> tuple[int, int]:
        """Return the total [lower, upper] duration of a fill path."""
        lower = sum(self._durations[s.value][0] for s in steps)
        upper = min(sum(self._durations[s.value][1] for s in steps), self.span)
        return lower, upper

    def duration(self, value: str) -> tuple[int, int]:
        """Return a value's clamped duration bounds."""
        return self._durations[value]

    def value(self, name: str) -> Value:
        """Return the value called `name`."""
        return self._values[name]
