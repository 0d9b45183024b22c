"""What a controllability check returns: the guarantee, a witness if it fails, a network to run."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from enum import Enum
from functools import cached_property

from planner.temporal.distance import DistanceMatrix, FloatArray, floyd_warshall
from planner.temporal.network import Contingent, TemporalNetwork


class Controllability(Enum):
    """The strongest execution guarantee of a network with uncertainty, strongest first.

    STRONG: one fixed schedule of the controllable points works for every contingent duration.
    DYNAMIC: a schedule built during execution, reacting to observed durations, always works.
    PSEUDO: the requirements do not squeeze any contingent link (necessary, not sufficient).
    NONE: not even pseudo-controllable (or not consistent at all).
    """

    STRONG = "strong"
    DYNAMIC = "dynamic"
    PSEUDO = "pseudo"
    NONE = "none"


class EdgeKind(Enum):
    """How an edge of a (labelled) distance graph arises."""

    REQUIREMENT = "requirement"  # a requirement constraint's bound
    CONTINGENT = "contingent"  # a contingent link's bound read as a requirement
    LOWER_CASE = "lower-case"  # nature may choose the shortest duration
    UPPER_CASE = "upper-case"  # nature may choose the longest duration
    DERIVED = "derived"  # implied by the others (kept in the dispatchable network)


@dataclass(frozen=True, slots=True)
class WitnessEdge:
    """One step of a witness: `t[target] - t[source] <= weight`, and why."""

    source: str
    target: str
    weight: float
    kind: EdgeKind
    reason: str

    def __str__(self) -> str:
        weight = int(self.weight) if float(self.weight).is_integer() else self.weight
        return f"{self.source} → {self.target} ({weight}, {self.kind.value}: {self.reason})"


@dataclass(frozen=True, slots=True)
class Wait:
    """A conditional bound: `point` waits till t[activation] + delay unless `contingent` ended."""

    point: str
    activation: str
    contingent: str
    delay: float


@dataclass(frozen=True)
class DispatchableNetwork:
    """A dynamically controllable network in the form the dispatcher runs.

    `weights` holds every unconditional bound the DC check found: the requirements, the
    contingent bounds, the derived edges (`derived`, for reading) and the negative bounds of its
    propagation; `found_waits` the conditional waits it found. The closure (`distances`, O(n³))
    and the complete list of waits are computed on first use, so a caller that only wants the
    verdict does not pay for them.
    """

    network: TemporalNetwork
    derived: tuple[WitnessEdge, ...]
    weights: FloatArray = field(repr=False)  # (n, n) time units, inf where no bound
    found_waits: tuple[Wait, ...] = field(repr=False)

    @cached_property
    def distances(self) -> DistanceMatrix:
        """Return the all-pairs shortest distances of `weights`."""
        return DistanceMatrix.from_array(self.network.timepoints, floyd_warshall(self.weights))

    @cached_property
    def waits(self) -> tuple[Wait, ...]:
        """Return the waits of controllable points, strongest per (point, contingent link).

        Besides those found by the propagation, the upper-case rule on the closed graph: a point
        x executed before C needs t[x] >= t[A] + u - d(x, C), since C may end as late as A + u.
        """
        net = self.network
        closed = self.distances.matrix
        delays: dict[tuple[str, str], tuple[str, float]] = {}
        for wait in self.found_waits:
            key = (wait.point, wait.contingent)
            delays[key] = (wait.activation, max(wait.delay, delays.get(key, ("", -math.inf))[1]))
        controllable = [i for i, p in enumerate(net.timepoints) if not net.is_contingent(p)]
        for link in net.contingents:
            a, c = net.index(link.source), net.index(link.target)
            for x in controllable:
                if x != a:
                    key = (net.timepoints[x], link.target)
                    delay = link.upper - float(closed[x, c])
                    delays[key] = (link.source, max(delay, delays.get(key, ("", -math.inf))[1]))
        return tuple(
            Wait(point, activation, contingent, delay)
            for (point, contingent), (activation, delay) in delays.items()
            # only waits stronger than the unconditional bound x >= A - d(x, A) matter
            if delay > -float(closed[net.index(point), net.index(activation)])
        )


@dataclass(frozen=True)
class ControllabilityResult:
    """The outcome of one controllability check.

    `kind` is the property checked. When it does not hold, `witness` is the cycle of edges (or
    the squeezed links) responsible and `contingents` the contingent links involved;
    `explanation` says it in words. `schedule` is the static schedule of the controllable points
    when strongly controllable; `network` the dispatchable form when dynamically controllable.
    """

    controllable: bool
    kind: Controllability
    explanation: str
    witness: tuple[WitnessEdge, ...] = ()
    contingents: tuple[Contingent, ...] = ()
    schedule: Mapping[str, float] | None = field(default=None)
    network: DispatchableNetwork | None = field(default=None, repr=False)

    def __bool__(self) -> bool:
        return self.controllable
