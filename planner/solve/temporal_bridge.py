"""The one place where plan synthesis meets the temporal-network package.

Synthesis needs four things from a plan's network: whether it is consistent, each time point's
window, the earliest schedule for given contingent durations, and the controllability guarantee.
Windows and schedules are single-source shortest paths from the origin (cheap, sparse); the
guarantee comes from `planner.temporal`: strong, then dynamic (Morris), then pseudo.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import NegativeCycleError, shortest_path

from planner.domain.plan import Guarantee, PlanNetwork
from planner.temporal import (
    TemporalNetwork,
    check_dynamic_controllability,
    check_pseudo_controllability,
    check_strong_controllability,
)

#: Whether this module checks dynamic controllability (it does, through planner.temporal).
DYNAMIC_CHECKS = True


@dataclass(frozen=True, slots=True)
class GuaranteeResult:
    """The strongest guarantee checked, and why no stronger one holds (or was not checked)."""

    guarantee: Guarantee
    dynamic_checked: bool
    reason: str


def _edges(
    network: PlanNetwork, fixed: Mapping[str, int] | None = None
) -> tuple[dict[str, int], dict[tuple[int, int], int]]:
    """Return point indices and the distance graph (u → v weight w: t[v] − t[u] ≤ w)."""
    index = {name: i for i, name in enumerate(network.timepoints)}
    edges: dict[tuple[int, int], int] = {}

    def add(u: int, v: int, weight: int) -> None:
        key = (u, v)
        if key not in edges or weight < edges[key]:
            edges[key] = weight

    def constrain(source: str, target: str, lower: int, upper: int) -> None:
        s, t = index[source], index[target]
        add(s, t, upper)
        add(t, s, -lower)

    for c in network.constraints:
        constrain(c.source, c.target, c.lower, c.upper)
    for link in network.contingent:
        if fixed is not None and link.token in fixed:
            constrain(link.source, link.target, fixed[link.token], fixed[link.token])
        else:
            constrain(link.source, link.target, link.lower, link.upper)
    return index, edges


def _distances(
    size: int, edges: dict[tuple[int, int], int], sources: list[int] | None = None
) -> np.ndarray | None:
    """Return shortest distances (from `sources`, or all pairs); None if a negative cycle."""
    if not edges:
        return np.zeros((size if sources is None else len(sources), size))
    rows = np.fromiter((u for u, _ in edges), dtype=np.int64, count=len(edges))
    cols = np.fromiter((v for _, v in edges), dtype=np.int64, count=len(edges))
    weights = np.fromiter(edges.values(), dtype=np.float64, count=len(edges))
    graph = csr_matrix((weights, (rows, cols)), shape=(size, size))
    try:
        result = shortest_path(graph, method="J", directed=True, indices=sources)
    except NegativeCycleError:
        return None
    return np.asarray(result)


def point_windows(network: PlanNetwork) -> dict[str, tuple[int, int]] | None:
    """Return each time point's [earliest, latest] distance from the origin; None if inconsistent.

    Contingent links count as their full [lower, upper] range (the plan's envelope).
    """
    index, edges = _edges(network)
    size = len(network.timepoints)
    origin = index[network.origin]
    reverse = {(v, u): w for (u, v), w in edges.items()}
    forward = _distances(size, edges, [origin])
    backward = _distances(size, reverse, [origin])
    if forward is None or backward is None:
        return None
    windows: dict[str, tuple[int, int]] = {}
    for name, i in index.items():
        windows[name] = (int(-backward[0][i]), int(forward[0][i]))
    return windows


def earliest_times(network: PlanNetwork, fixed: Mapping[str, int]) -> dict[str, int] | None:
    """Return each point's earliest time (distance from the origin) with contingent durations
    fixed per token in `fixed` (the others over their ranges); None if that is inconsistent."""
    index, edges = _edges(network, fixed)
    reverse = {(v, u): w for (u, v), w in edges.items()}
    backward = _distances(len(network.timepoints), reverse, [index[network.origin]])
    if backward is None:
        return None
    return {name: int(-backward[0][i]) for name, i in index.items()}


def to_temporal_network(network: PlanNetwork) -> TemporalNetwork:
    """Return the plan's network as a `planner.temporal` STNU."""
    net = TemporalNetwork(network.timepoints)
    for c in network.constraints:
        net.add_constraint(c.source, c.target, c.lower, c.upper)
    for link in network.contingent:
        net.add_contingent(link.source, link.target, link.lower, link.upper)
    return net


def check_guarantee(network: PlanNetwork) -> GuaranteeResult:
    """Return the strongest controllability guarantee of `network`, strong first.

    The reason says why no stronger guarantee holds (each failed check's own explanation).
    """
    net = to_temporal_network(network)
    strong = check_strong_controllability(net)
    if strong.controllable:
        return GuaranteeResult(Guarantee.STRONG, True, strong.explanation)
    dynamic = check_dynamic_controllability(net)
    if dynamic.controllable:
        return GuaranteeResult(
            Guarantee.DYNAMIC, True, f"{dynamic.explanation}; {strong.explanation}"
        )
    pseudo = check_pseudo_controllability(net)
    if pseudo.controllable:
        return GuaranteeResult(Guarantee.PSEUDO, True, dynamic.explanation)
    return GuaranteeResult(Guarantee.NONE, True, pseudo.explanation)
