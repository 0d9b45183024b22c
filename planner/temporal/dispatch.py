"""Real-time execution of a dynamically controllable network (for the executive).

The dispatcher keeps the all-pairs distances of the dispatchable network (requirements, contingent
bounds and the edges the DC check derived) plus one reference point for absolute time. Executing
a point or observing a contingent end fixes its time: two edges added by the O(n²) incremental
update of `distance.tighten`, never a new O(n³) closure.

A controllable point is *enabled* at time `now` when every point that must come first has
happened (a negative distance to it; for a contingent end, a non-positive one, since its end must
be observed before anyone reacts to it), `now` lies in its window, and its waits are over: a wait
`(x, A, C, δ)` holds x back until A + δ unless C has already ended, which is how the strategy
reacts to a person finishing early or late (Morris, Muscettola & Vidal 2001). Any choice among the
enabled points and times keeps the remaining network executable; an observation outside its
contingent bounds raises `ObservationOutOfBoundsError`, the signal to replan.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from types import MappingProxyType

import numpy as np

from planner.temporal.distance import FloatArray, tighten
from planner.temporal.dynamic import check_dynamic_controllability
from planner.temporal.errors import (
    DispatchError,
    NotControllableError,
    ObservationOutOfBoundsError,
)
from planner.temporal.network import TemporalNetwork
from planner.temporal.results import DispatchableNetwork, Wait


def _fmt(value: float) -> str:
    if math.isinf(value):
        return "+inf" if value > 0 else "-inf"
    return str(int(value)) if float(value).is_integer() else f"{value:g}"


class Dispatcher:
    """Say what may be executed when, as time passes and contingent ends are observed.

    Times are absolute, in the network's units (for example seconds on the executive's clock);
    the first execution anchors the network in time.
    """

    def __init__(self, network: TemporalNetwork | DispatchableNetwork) -> None:
        if isinstance(network, TemporalNetwork):
            result = check_dynamic_controllability(network)
            if result.network is None:
                raise NotControllableError(f"cannot dispatch this network: {result.explanation}")
            network = result.network
        self._net = network.network
        names = self._net.timepoints
        n = len(names)
        self._names = names
        self._index = {name: i for i, name in enumerate(names)}
        self._zero = n  # the reference point: absolute time 0
        matrix: FloatArray = np.full((n + 1, n + 1), math.inf)
        matrix[:n, :n] = network.distances.matrix
        matrix[n, n] = 0.0
        self._d = matrix
        self._contingent = np.array([self._net.is_contingent(p) for p in names], dtype=bool)
        self._pending = np.ones(n, dtype=bool)  # not yet executed or observed
        self._times: dict[str, float] = {}
        self._now = -math.inf
        self._waits: dict[str, list[Wait]] = {}
        for wait in network.waits:
            self._waits.setdefault(wait.point, []).append(wait)

    # -- queries --------------------------------------------------------------------------------

    @property
    def executed(self) -> Mapping[str, float]:
        """Return the time of every point executed or observed so far."""
        return MappingProxyType(self._times)

    @property
    def finished(self) -> bool:
        """Return whether every point has been executed or observed."""
        return not bool(self._pending.any())

    def awaited(self) -> list[str]:
        """Return the contingent ends whose activation happened and whose end is not yet seen."""
        out = []
        for link in self._net.contingents:
            if link.source in self._times and link.target not in self._times:
                out.append(link.target)
        return out

    def window(self, point: str) -> tuple[float, float]:
        """Return [earliest, latest] absolute time of a point now, waits included."""
        i = self._point(point)
        if point in self._times:
            return (self._times[point], self._times[point])
        lower = -float(self._d[i, self._zero])
        upper = float(self._d[self._zero, i])
        for wait in self._waits.get(point, ()):
            if wait.activation in self._times and wait.contingent not in self._times:
                lower = max(lower, self._times[wait.activation] + wait.delay)
        return (lower, upper)

    def enabled(self, now: float) -> list[str]:
        """Return the controllable points that may be executed at time `now`, in network order."""
        return [p for p in self._candidates() if self._blocker(p, now) is None]

    def blocked(self, now: float, limit: int = 5) -> list[tuple[str, str]]:
        """Return up to `limit` pending controllable points with why each cannot happen at `now`
        (for a stall's message), and the contingent ends still awaited."""
        out = [(p, reason) for p in self._candidates() if (reason := self._blocker(p, now))]
        # a point's own window is the root of a stall; the points waiting on others follow it
        out.sort(key=lambda item: item[1].endswith("must happen first"))
        out += [
            (p, "a contingent end not observed yet")
            for i, p in enumerate(self._names)
            if self._pending[i] and self._contingent[i]
        ]
        return out[:limit]

    def missed(self, now: float) -> list[tuple[str, float]]:
        """Return the pending controllable points whose window closed before `now`, each with
        the latest time it had."""
        latest = ((p, self.window(p)[1]) for p in self._candidates())
        return [(p, upper) for p, upper in latest if upper < now]

    def pending_before(self, point: str) -> set[str]:
        """Return the pending points that must happen no later than `point`."""
        i = self._index[point]
        row = self._d[i, : self._zero]
        first = self._pending & (row <= 0)
        first[i] = False
        return {self._names[j] for j in np.flatnonzero(first)}

    def next_deadline(self) -> float:
        """Return the latest time by which some pending controllable point must be executed."""
        deadlines = [self.window(p)[1] for p in self._candidates()]
        return min(deadlines, default=math.inf)

    # -- events ---------------------------------------------------------------------------------

    def execute(self, point: str, time: float) -> None:
        """Record that the executive started/executed a controllable point at `time`."""
        i = self._point(point)
        if self._contingent[i]:
            raise DispatchError(
                f"{point!r} ends a contingent link: it is observed (observe), not executed"
            )
        self._check_clock(point, time)
        reason = self._blocker(point, time)
        if reason is not None:
            raise DispatchError(f"cannot execute {point!r} at {_fmt(time)}: {reason}")
        self._fix(i, time)

    def observe(self, point: str, time: float) -> None:
        """Record that a contingent end was observed at `time`; raises if outside its bounds."""
        i = self._point(point)
        link = self._net.contingent_ending_at(point)
        if link is None:
            raise DispatchError(f"{point!r} is controllable: execute it, it is not observed")
        if point in self._times:
            raise DispatchError(f"{point!r} was already observed at {_fmt(self._times[point])}")
        if link.source not in self._times:
            raise DispatchError(
                f"{point!r} observed before its activation {link.source!r} happened; execute or"
                f" observe {link.source!r} first"
            )
        self._check_clock(point, time)
        start = self._times[link.source]
        earliest, latest = start + link.lower, start + link.upper
        if not earliest <= time <= latest:
            raise ObservationOutOfBoundsError(
                f"{point!r} observed at {_fmt(time)}, {_fmt(time - start)} after {link.source!r},"
                f" outside its contingent bounds [{_fmt(link.lower)}, {_fmt(link.upper)}]"
                f" (absolute [{_fmt(earliest)}, {_fmt(latest)}]): the plan's duration model no"
                " longer holds; replan from the executed prefix",
                point=point,
                time=time,
                earliest=earliest,
                latest=latest,
            )
        self._fix(i, time)

    # -- internals ------------------------------------------------------------------------------

    def _point(self, point: str) -> int:
        try:
            return self._index[point]
        except KeyError:
            raise DispatchError(f"unknown time point {point!r}") from None

    def _candidates(self) -> list[str]:
        return [
            p for i, p in enumerate(self._names) if self._pending[i] and not self._contingent[i]
        ]

    def _check_clock(self, point: str, time: float) -> None:
        if math.isnan(time) or time < self._now:
            raise DispatchError(
                f"{point!r} at {_fmt(time)}: time runs forward; the last event was at"
                f" {_fmt(self._now)}"
            )

    def _blocker(self, point: str, now: float) -> str | None:
        """Return why `point` may not be executed at `now`, or None if it may."""
        i = self._index[point]
        if point in self._times:
            return f"it was already executed at {_fmt(self._times[point])}"
        row = self._d[i, : self._zero]
        first = self._pending & ((row < 0) | (self._contingent & (row <= 0)))
        first[i] = False
        if first.any():
            names = [self._names[j] for j in np.flatnonzero(first)[:5]]
            return f"{', '.join(names)} must happen first"
        for wait in self._waits.get(point, ()):
            if wait.activation not in self._times and wait.delay > 0:
                return f"{wait.activation!r} must happen first"
        lower, upper = self.window(point)
        if now < lower:
            return f"its window opens at {_fmt(lower)}"
        if now > upper:
            return f"its window closed at {_fmt(upper)}"
        return None

    def _fix(self, i: int, time: float) -> None:
        if not (tighten(self._d, self._zero, i, time) and tighten(self._d, i, self._zero, -time)):
            raise DispatchError(
                f"{self._names[i]!r} at {_fmt(time)} contradicts the events so far; the"
                " network was not dispatchable as given"
            )
        self._pending[i] = False
        self._times[self._names[i]] = float(time)
        self._now = max(self._now, float(time))
