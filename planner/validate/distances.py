"""The validator's own reading of relations and of the plan's temporal network.

Written apart from the synthesis code on purpose: a validator that shared the solver's relation
table or shortest paths would share its bugs.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import NegativeCycleError, shortest_path

from planner.domain.model import Bounds, RelationKind
from planner.domain.plan import PlanNetwork

#: `A REL B` as distances `lower ≤ t[to] − t[from] ≤ upper`, points named "A.s", "A.e", "B.s",
#: "B.e"; `None` in place of bounds means "the relation's n-th range", 0 means exactly 0.
_TABLE: dict[RelationKind, tuple[tuple[str, str, int | None], ...]] = {
    RelationKind.MEETS: (("A.e", "B.s", 0),),
    RelationKind.MET_BY: (("B.e", "A.s", 0),),
    RelationKind.BEFORE: (("A.e", "B.s", None),),
    RelationKind.AFTER: (("B.e", "A.s", None),),
    RelationKind.EQUALS: (("A.s", "B.s", 0), ("A.e", "B.e", 0)),
    RelationKind.CONTAINS: (("A.s", "B.s", None), ("B.e", "A.e", None)),
    RelationKind.DURING: (("B.s", "A.s", None), ("A.e", "B.e", None)),
    RelationKind.STARTS_DURING: (("B.s", "A.s", None), ("A.s", "B.e", None)),
    RelationKind.ENDS_DURING: (("B.s", "A.e", None), ("A.e", "B.e", None)),
    RelationKind.START_START: (("A.s", "B.s", None),),
    RelationKind.END_END: (("A.e", "B.e", None),),
}


@dataclass(frozen=True, slots=True)
class PointDistance:
    """`lower ≤ t[to] − t[frm] ≤ upper` with points given as ("A"|"B", "s"|"e")."""

    frm: tuple[str, str]
    to: tuple[str, str]
    lower: int
    upper: int | None


def relation_distances(kind: RelationKind, bounds: tuple[Bounds, ...]) -> tuple[PointDistance, ...]:
    """Return the distances `A kind B` stands for; raise KeyError for an unsupported kind."""
    result = []
    ranges = iter(bounds)
    for frm, to, fixed in _TABLE[kind]:
        if fixed is None:
            b = next(ranges)
            lower, upper = b.lower, b.upper
        else:
            lower, upper = fixed, fixed
        a, p = frm.split(".")
        c, q = to.split(".")
        result.append(PointDistance((a, p), (c, q), lower, upper))
    return tuple(result)


class NetworkDistances:
    """All-pairs shortest distances of a plan's network (contingent links at their full range).

    `latest(x, y)` is the largest `t[y] − t[x]` any solution allows, `earliest(x, y)` the
    smallest; the network *entails* `lower ≤ t[y] − t[x] ≤ upper` when both stay inside.
    """

    def __init__(self, network: PlanNetwork) -> None:
        self.index = {name: i for i, name in enumerate(network.timepoints)}
        edges: dict[tuple[int, int], int] = {}

        def add(u: int, v: int, w: int) -> None:
            if (u, v) not in edges or w < edges[(u, v)]:
                edges[(u, v)] = w

        self.unknown: list[str] = []
        for source, target, lower, upper in [
            *((c.source, c.target, c.lower, c.upper) for c in network.constraints),
            *((c.source, c.target, c.lower, c.upper) for c in network.contingent),
        ]:
            if source not in self.index or target not in self.index:
                self.unknown += [p for p in (source, target) if p not in self.index]
                continue
            s, t = self.index[source], self.index[target]
            add(s, t, upper)
            add(t, s, -lower)
        size = len(network.timepoints)
        self.matrix: np.ndarray | None
        if not edges:
            self.matrix = np.full((size, size), np.inf)
            np.fill_diagonal(self.matrix, 0)
            return
        rows = np.array([u for u, _ in edges], dtype=np.int64)
        cols = np.array([v for _, v in edges], dtype=np.int64)
        graph = csr_matrix(
            (np.array(list(edges.values()), dtype=np.float64), (rows, cols)), (size, size)
        )
        try:
            self.matrix = np.asarray(shortest_path(graph, method="J", directed=True))
        except NegativeCycleError:
            self.matrix = None

    @property
    def consistent(self) -> bool:
        """Return whether the network has a solution."""
        return self.matrix is not None

    def has(self, point: str) -> bool:
        """Return whether the network has a time point of that name."""
        return point in self.index

    def latest(self, x: str, y: str) -> float:
        """Return the largest t[y] − t[x] the network allows (inf if unbounded)."""
        assert self.matrix is not None
        return float(self.matrix[self.index[x], self.index[y]])

    def earliest(self, x: str, y: str) -> float:
        """Return the smallest t[y] − t[x] the network allows (-inf if unbounded)."""
        assert self.matrix is not None
        return -float(self.matrix[self.index[y], self.index[x]])
