"""Distance graphs and all-pairs shortest paths for simple temporal networks.

A constraint `lower <= t[b] - t[a] <= upper` is the pair of edges a→b (weight `upper`) and b→a
(weight `-lower`); an edge i→j of weight w means `t[j] - t[i] <= w`. The network is consistent
iff this graph has no negative cycle, and the shortest distance d(i, j) is then the tightest
implied upper bound on `t[j] - t[i]` (Dechter, Meiri & Pearl 1991).

Dense all-pairs distances use Floyd–Warshall vectorised with numpy (n ≤ a few hundred points, one
O(n²) numpy step per pivot); consistency alone uses a vectorised Bellman–Ford on the sparse edge
list, which stops as soon as no distance improves. Both are measured in `bench/temporal.py`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from planner.temporal.errors import InconsistentNetworkError, TemporalError

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


@dataclass(frozen=True)
class DistanceGraph:
    """The edge list of a distance graph; `reasons[k]` says which constraint edge k comes from."""

    timepoints: tuple[str, ...]
    sources: IntArray  # (m,)
    targets: IntArray  # (m,)
    weights: FloatArray  # (m,) time units
    reasons: tuple[str, ...]  # (m,)

    @property
    def size(self) -> int:
        """Return the number of time points."""
        return len(self.timepoints)

    def dense(self) -> FloatArray:
        """Return the (n, n) weight matrix: least weight per pair, 0 diagonal, inf if no edge."""
        n = self.size
        matrix = np.full((n, n), math.inf)
        np.minimum.at(matrix, (self.sources, self.targets), self.weights)
        diagonal = np.arange(n)
        matrix[diagonal, diagonal] = np.minimum(matrix[diagonal, diagonal], 0.0)
        return matrix


def floyd_warshall(weights: FloatArray) -> FloatArray:
    """Return all-pairs shortest distances of an (n, n) weight matrix (negative diagonal: cycle)."""
    distances = np.array(weights, dtype=np.float64, copy=True)
    n = distances.shape[0]
    through = np.empty_like(distances)
    for k in range(n):
        np.add.outer(distances[:, k], distances[k, :], out=through)
        np.minimum(distances, through, out=distances)
        if distances[k, k] < 0:
            break  # a negative cycle through k: the remaining pivots cannot repair it
    return distances


def has_negative_cycle(graph: DistanceGraph) -> bool:
    """Return whether the graph has a negative cycle (vectorised Bellman–Ford, virtual source)."""
    n = graph.size
    if n == 0 or graph.weights.size == 0:
        return False
    potential = np.zeros(n)
    for _ in range(n + 1):
        candidate = potential[graph.sources] + graph.weights
        improved = potential.copy()
        np.minimum.at(improved, graph.targets, candidate)
        if np.array_equal(improved, potential):
            return False
        potential = improved
    return True


def negative_cycle(graph: DistanceGraph) -> list[int]:
    """Return the edge indices of one negative cycle, in path order, or [] when there is none."""
    n = graph.size
    distance = [0.0] * n
    predecessor = [-1] * n  # edge index that last improved each node
    edges = list(
        zip(graph.sources.tolist(), graph.targets.tolist(), graph.weights.tolist(), strict=True)
    )
    last_improved = -1
    for _ in range(n + 1):
        last_improved = -1
        for index, (source, target, weight) in enumerate(edges):
            if distance[source] + weight < distance[target]:
                distance[target] = distance[source] + weight
                predecessor[target] = index
                last_improved = target
        if last_improved < 0:
            return []
    # Walking n predecessors back from a node still improving lands on the cycle itself.
    node = last_improved
    for _ in range(n):
        if predecessor[node] < 0:
            return []
        node = edges[predecessor[node]][0]
    cycle: list[int] = []
    current = node
    while len(cycle) <= n:
        edge = predecessor[current]
        cycle.append(edge)
        current = edges[edge][0]
        if current == node:
            break
    cycle.reverse()
    return cycle


def describe_cycle(graph: DistanceGraph, cycle: Sequence[int]) -> str:
    """Return a readable account of a cycle of edges: points, total weight and the constraints."""
    names = graph.timepoints
    points = [names[int(graph.sources[e])] for e in cycle] + [names[int(graph.sources[cycle[0]])]]
    total = float(sum(graph.weights[e] for e in cycle))
    reasons = "; ".join(dict.fromkeys(graph.reasons[e] for e in cycle))
    return f"the cycle {' → '.join(points)} sums to {_fmt(total)} < 0, from: {reasons}"


def _fmt(value: float) -> str:
    return str(int(value)) if float(value).is_integer() else f"{value:g}"


@dataclass(frozen=True)
class DistanceMatrix:
    """All-pairs shortest distances of a consistent network: `matrix[i, j]` bounds t[j] - t[i]."""

    timepoints: tuple[str, ...]
    matrix: FloatArray  # (n, n) time units; read-only
    _index: Mapping[str, int] = field(repr=False, compare=False)

    @classmethod
    def from_array(cls, timepoints: Sequence[str], matrix: FloatArray) -> DistanceMatrix:
        """Wrap an (n, n) distance array (copied and made read-only)."""
        frozen = np.array(matrix, dtype=np.float64, copy=True)
        frozen.setflags(write=False)
        names = tuple(timepoints)
        return cls(names, frozen, {name: i for i, name in enumerate(names)})

    def index(self, point: str) -> int:
        """Return the row/column of a time point."""
        try:
            return self._index[point]
        except KeyError:
            raise TemporalError(
                f"unknown time point {point!r}: the network has {len(self.timepoints)} points"
                f" ({', '.join(self.timepoints[:8])}{', …' if len(self.timepoints) > 8 else ''})"
            ) from None

    def distance(self, source: str, target: str) -> float:
        """Return the tightest upper bound on t[target] - t[source] (inf when unbounded)."""
        return float(self.matrix[self.index(source), self.index(target)])

    def interval(self, source: str, target: str) -> tuple[float, float]:
        """Return the tightest [lower, upper] on t[target] - t[source]."""
        i, j = self.index(source), self.index(target)
        return (-float(self.matrix[j, i]), float(self.matrix[i, j]))


def minimal_distances(graph: DistanceGraph) -> DistanceMatrix:
    """Return the APSP matrix of a graph, raising `InconsistentNetworkError` on a negative cycle."""
    distances = floyd_warshall(graph.dense())
    if graph.size and float(np.min(np.diagonal(distances))) < 0:
        raise_inconsistent(graph)
    return DistanceMatrix.from_array(graph.timepoints, distances)


def raise_inconsistent(graph: DistanceGraph) -> None:
    """Raise `InconsistentNetworkError` naming a negative cycle of the graph."""
    cycle = negative_cycle(graph)
    points = tuple(graph.timepoints[int(graph.sources[e])] for e in cycle)
    detail = describe_cycle(graph, cycle) if cycle else "a negative cycle"
    raise InconsistentNetworkError(
        f"the temporal constraints contradict each other: {detail}; relax one of these bounds",
        cycle=points,
    )


def tighten(distances: FloatArray, source: int, target: int, weight: float) -> bool:
    """Add edge source→target to an (n, n) APSP matrix in place, in O(n²); False if inconsistent.

    On False the matrix is left unchanged.
    """
    if weight >= distances[source, target]:
        return True
    if distances[target, source] + weight < 0:
        return False
    through = distances[:, source, None] + weight + distances[None, target, :]
    np.minimum(distances, through, out=distances)
    return True
