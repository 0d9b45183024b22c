"""Pseudo-controllability and strong controllability of an STNU.

Pseudo-controllability (Morris & Muscettola) is what PLATINUm checks: the network is consistent
and its minimal network leaves every contingent link its full bounds. It is necessary for dynamic
controllability, not sufficient.

Strong controllability follows Vidal & Fargier (1999): write every contingent end as its
controllable root plus a sum of contingent durations; a requirement between two points then holds
for every duration iff the difference of their roots lies in the requirement's bounds shrunk by
the worst case of the durations on either side. The network is strongly controllable iff the
resulting STN over the controllable points is consistent, and any of its solutions (we return the
earliest) is a schedule that needs no observation at all.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from planner.temporal.distance import (
    DistanceGraph,
    FloatArray,
    describe_cycle,
    floyd_warshall,
    negative_cycle,
)
from planner.temporal.errors import InconsistentNetworkError
from planner.temporal.network import Contingent, TemporalNetwork
from planner.temporal.results import (
    Controllability,
    ControllabilityResult,
    EdgeKind,
    WitnessEdge,
)


def _fmt(value: float) -> str:
    return str(int(value)) if float(value).is_integer() else f"{value:g}"


def check_pseudo_controllability(net: TemporalNetwork) -> ControllabilityResult:
    """Return whether the network is consistent and squeezes no contingent link."""
    try:
        distances = net.minimal_network()
    except InconsistentNetworkError as error:
        return ControllabilityResult(
            controllable=False,
            kind=Controllability.PSEUDO,
            explanation=f"not pseudo-controllable: {error}",
        )
    squeezed: list[WitnessEdge] = []
    links: list[Contingent] = []
    for link in net.contingents:
        lower, upper = distances.interval(link.source, link.target)
        if lower > link.lower or upper < link.upper:
            links.append(link)
            squeezed.append(
                WitnessEdge(
                    link.source,
                    link.target,
                    upper,
                    EdgeKind.CONTINGENT,
                    f"{link} squeezed to [{_fmt(lower)}, {_fmt(upper)}] by the requirements",
                )
            )
    if links:
        return ControllabilityResult(
            controllable=False,
            kind=Controllability.PSEUDO,
            explanation=(
                "not pseudo-controllable: the requirements leave nature less room than the"
                " contingent links allow: "
                + "; ".join(edge.reason for edge in squeezed)
                + ". Widen the requirements or narrow the duration bounds"
            ),
            witness=tuple(squeezed),
            contingents=tuple(links),
        )
    return ControllabilityResult(
        controllable=True,
        kind=Controllability.PSEUDO,
        explanation="pseudo-controllable: consistent, and no contingent link is squeezed",
    )


@dataclass(frozen=True)
class _Chain:
    """A point as its controllable root plus the contingent links between the root and it."""

    root: str
    links: frozenset[Contingent]


def _chain(net: TemporalNetwork, point: str) -> _Chain:
    links: set[Contingent] = set()
    current = point
    link = net.contingent_ending_at(current)
    while link is not None:
        links.add(link)
        current = link.source
        link = net.contingent_ending_at(current)
    return _Chain(current, frozenset(links))


def check_strong_controllability(
    net: TemporalNetwork, *, origin: str | None = None
) -> ControllabilityResult:
    """Return whether one static schedule of the controllable points works for every duration.

    When it does, `schedule` holds the earliest such schedule: relative to `origin` (default: the
    point named "origin" if the network has a controllable one), otherwise shifted so that its
    earliest point is at 0.
    """
    chains = {point: _chain(net, point) for point in net.timepoints}
    roots = sorted({chain.root for chain in chains.values()}, key=net.index)
    index = {root: i for i, root in enumerate(roots)}
    sources: list[int] = []
    targets: list[int] = []
    weights: list[float] = []
    reasons: list[str] = []
    culprits: dict[str, tuple[Contingent, ...]] = {}
    for constraint in net.constraints:
        x, y = chains[constraint.source], chains[constraint.target]
        only_y, only_x = y.links - x.links, x.links - y.links
        # t[y] - t[x] = root difference + (durations only on y's side) - (only on x's side)
        min_spread = sum(link.lower for link in only_y) - sum(link.upper for link in only_x)
        max_spread = sum(link.upper for link in only_y) - sum(link.lower for link in only_x)
        involved = tuple(sorted(only_x | only_y, key=lambda link: net.index(link.target)))
        reason = str(constraint)
        if involved:
            reason += " for every duration of " + ", ".join(
                f"{link.source}→{link.target}" for link in involved
            )
        culprits[reason] = involved
        if constraint.upper < math.inf:
            sources.append(index[x.root])
            targets.append(index[y.root])
            weights.append(constraint.upper - max_spread)
            reasons.append(reason)
        if constraint.lower > -math.inf:
            sources.append(index[y.root])
            targets.append(index[x.root])
            weights.append(min_spread - constraint.lower)
            reasons.append(reason)
    graph = DistanceGraph(
        timepoints=tuple(roots),
        sources=np.array(sources, dtype=np.int64),
        targets=np.array(targets, dtype=np.int64),
        weights=np.array(weights, dtype=np.float64),
        reasons=tuple(reasons),
    )
    distances = floyd_warshall(graph.dense())
    if roots and float(np.min(np.diagonal(distances))) < 0:
        cycle = negative_cycle(graph)
        witness = tuple(
            WitnessEdge(
                roots[int(graph.sources[e])],
                roots[int(graph.targets[e])],
                float(graph.weights[e]),
                EdgeKind.REQUIREMENT,
                graph.reasons[e],
            )
            for e in cycle
        )
        involved = tuple(dict.fromkeys(link for e in cycle for link in culprits[graph.reasons[e]]))
        detail = describe_cycle(graph, cycle) if cycle else "a contradiction"
        return ControllabilityResult(
            controllable=False,
            kind=Controllability.STRONG,
            explanation=(
                "not strongly controllable: no fixed schedule of the controllable points survives"
                f" the worst cases of the contingent durations: {detail}"
            ),
            witness=witness,
            contingents=involved,
        )
    schedule = _earliest(roots, distances, origin)
    return ControllabilityResult(
        controllable=True,
        kind=Controllability.STRONG,
        explanation="strongly controllable: a fixed schedule of the controllable points works"
        " for every contingent duration",
        schedule=schedule,
    )


def _earliest(roots: list[str], distances: FloatArray, origin: str | None) -> dict[str, float]:
    if origin is None and "origin" in roots:
        origin = "origin"
    if origin is not None and origin in roots:
        o = roots.index(origin)
        lower = -distances[:, o]
        if np.all(np.isfinite(lower)):
            return {root: float(lower[i]) for i, root in enumerate(roots)}
    # No usable origin: the least schedule with every point at or after a virtual time 0,
    # t[x] = max(0, max_y -d(x, y)); the diagonal's zeros give the 0.
    lower = np.max(-distances, axis=1)
    return {root: float(lower[i]) for i, root in enumerate(roots)}
