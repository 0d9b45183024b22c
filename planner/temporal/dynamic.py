"""Dynamic controllability: Morris's O(n³) algorithm (CPAIOR 2014), with a witness when it fails.

The labelled distance graph of an STNU has, besides the ordinary edges of the requirements and of
the contingent bounds, for each contingent link (A, l, u, C) a lower-case edge A→C of weight l
("nature may finish at l") and an upper-case edge C→A of weight −u ("nature may finish at u").
The network is dynamically controllable iff that graph has no semi-reducible negative cycle.

Morris's algorithm finds one by back-propagating from every *negative node* (a node with an
incoming negative edge): a Dijkstra search backwards over non-negative edges, started from the
negative edges into the source, that stops along each path as soon as its length becomes
non-negative and records that length as a new ordinary edge into the source. A negative node met
on the way is processed first, recursively; meeting a node that is still being processed, or the
source itself at a negative distance, closes a semi-reducible negative cycle. A lower-case edge
may not follow the upper-case edge of its own link (it is "unsuitable"); since the search keeps
one distance per node, we keep the best distance per node and the best one whose first edge has a
different label, which is exactly what the unsuitability test needs.

The recursion is run as a stack of generators, so deep networks never hit Python's recursion limit.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Generator
from dataclasses import dataclass, field

import numpy as np

from planner.temporal.network import Constraint, Contingent, TemporalNetwork
from planner.temporal.results import (
    Controllability,
    ControllabilityResult,
    DispatchableNetwork,
    EdgeKind,
    Wait,
    WitnessEdge,
)

_NEW, _ANCESTOR, _TERMINATED = 0, 1, 2
_ORDINARY_LABEL = -1
#: Witness cycles longer than this are cut (a derived edge then stands for its path).
_MAX_WITNESS_EDGES = 400


def _fmt(value: float) -> str:
    return str(int(value)) if float(value).is_integer() else f"{value:g}"


@dataclass(frozen=True, slots=True)
class _Edge:
    source: int
    target: int
    weight: float
    kind: EdgeKind
    reason: str
    link: int = -1  # contingent link index for lower/upper-case and contingent edges
    path: tuple[int, ...] = ()  # derived edges: the edges they summarise, in path order


@dataclass
class _Failure:
    closing: int  # the node whose processing the cycle returns to
    segments: list[list[int]] = field(default_factory=list)
    closed: bool = False


class _Morris:
    """The labelled distance graph and the state of one run of the algorithm."""

    def __init__(self, net: TemporalNetwork) -> None:
        self.net = net
        self.names = net.timepoints
        n = len(self.names)
        self.edges: list[_Edge] = []
        self.in_ordinary: list[dict[int, int]] = [{} for _ in range(n)]  # target: {source: edge}
        self.lower_in: list[int] = [-1] * n  # contingent end: its lower-case edge
        self.upper_in: list[list[int]] = [[] for _ in range(n)]  # activation: upper-case edges
        self.links = net.contingents
        self.status = [_NEW] * n
        # (node, source, distance < 0, label) of every negative path found: ordinary bounds
        # (label -1) or waits (label k) that the dispatchable form needs.
        self.negative_paths: list[tuple[int, int, float, int]] = []
        for constraint in net.constraints:
            self._add_bounds(constraint, kind=EdgeKind.REQUIREMENT, link=-1)
        for k, link in enumerate(self.links):
            a, c = net.index(link.source), net.index(link.target)
            self._add_bounds(link, kind=EdgeKind.CONTINGENT, link=k)
            self.lower_in[c] = self._new_edge(
                _Edge(
                    a,
                    c,
                    float(link.lower),
                    EdgeKind.LOWER_CASE,
                    f"{link.target} may end as early as {_fmt(link.lower)} after {link.source}",
                    k,
                )
            )
            self.upper_in[a].append(
                self._new_edge(
                    _Edge(
                        c,
                        a,
                        -float(link.upper),
                        EdgeKind.UPPER_CASE,
                        f"{link.target} may end as late as {_fmt(link.upper)} after {link.source}",
                        k,
                    )
                )
            )

    # -- graph ----------------------------------------------------------------------------------

    def _new_edge(self, edge: _Edge) -> int:
        self.edges.append(edge)
        return len(self.edges) - 1

    def _add_bounds(self, bound: Constraint | Contingent, *, kind: EdgeKind, link: int) -> None:
        a, b = self.net.index(bound.source), self.net.index(bound.target)
        if bound.upper < math.inf:
            self._add_ordinary(_Edge(a, b, float(bound.upper), kind, str(bound), link))
        if bound.lower > -math.inf:
            self._add_ordinary(_Edge(b, a, -float(bound.lower), kind, str(bound), link))

    def _add_ordinary(self, edge: _Edge) -> None:
        existing = self.in_ordinary[edge.target].get(edge.source)
        if existing is None or edge.weight < self.edges[existing].weight:
            self.in_ordinary[edge.target][edge.source] = self._new_edge(edge)

    def is_negative(self, node: int) -> bool:
        if any(self.edges[e].weight < 0 for e in self.upper_in[node]):
            return True
        return any(self.edges[e].weight < 0 for e in self.in_ordinary[node].values())

    # -- the algorithm --------------------------------------------------------------------------

    def run(self) -> _Failure | None:
        for node in range(len(self.names)):
            if self.status[node] == _NEW and self.is_negative(node):
                failure = self._drive(node)
                if failure is not None:
                    return failure
        return None

    def _drive(self, start: int) -> _Failure | None:
        """Run backprop(start) and the recursive calls it asks for, on an explicit stack."""
        stack = [self._backprop(start)]
        reply: _Failure | None = None
        fresh = True  # the generator on top has not started yet
        while stack:
            try:
                request = next(stack[-1]) if fresh else stack[-1].send(reply)
            except StopIteration as stop:
                stack.pop()
                reply, fresh = stop.value, False
                continue
            if self.status[request] == _ANCESTOR:
                reply, fresh = _Failure(closing=request), False
            elif self.status[request] == _TERMINATED:
                reply, fresh = None, False
            else:
                stack.append(self._backprop(request))
                fresh = True
        return reply

    def _backprop(self, source: int) -> Generator[int, _Failure | None, _Failure | None]:
        """Back-propagate from a negative node; yield a node to have it processed first.

        The search runs over (node, label) states: label -1 for paths that start with an
        ordinary edge, k for paths that start with the upper-case edge of contingent link k.
        """
        self.status[source] = _ANCESTOR
        edges = self.edges
        distance_of: dict[tuple[int, int], float] = {}
        done: set[tuple[int, int]] = set()
        seen: set[int] = set()  # nodes with a processed state
        via: dict[tuple[int, int], int] = {}
        heap: list[tuple[float, int, int, int, int]] = []
        counter = 0

        def relax(node: int, distance: float, label: int, edge: int) -> None:
            nonlocal counter
            if distance < distance_of.get((node, label), math.inf):
                distance_of[node, label] = distance
                counter += 1
                heapq.heappush(heap, (distance, counter, node, label, edge))

        for e in self.in_ordinary[source].values():
            if edges[e].weight < 0:
                relax(edges[e].source, edges[e].weight, _ORDINARY_LABEL, e)
        for e in self.upper_in[source]:
            relax(edges[e].source, edges[e].weight, edges[e].link, e)

        while heap:
            distance, _, node, label, edge = heapq.heappop(heap)
            if (node, label) in done:
                continue
            done.add((node, label))
            via[node, label] = edge
            first = node not in seen
            seen.add(node)
            if distance >= 0:
                # Non-negative: an ordinary edge into the source (after label removal).
                if node != source:
                    self._add_derived(node, source, distance, via, label)
                continue
            if node == source:
                failure = _Failure(closing=source, closed=True)
                failure.segments.append(self._path(via, node, label, source))
                self.status[source] = _NEW
                return failure
            self.negative_paths.append((node, source, distance, label))
            if first and self.is_negative(node) and self.status[node] != _TERMINATED:
                reply = yield node
                if reply is not None:
                    if not reply.closed:
                        reply.segments.append(self._path(via, node, label, source))
                        reply.closed = reply.closing == source
                    return reply
            for previous, e in list(self.in_ordinary[node].items()):
                weight = edges[e].weight
                if weight >= 0:
                    relax(previous, distance + weight, label, e)
            lower = self.lower_in[node]
            if lower >= 0:
                activation, link = edges[lower].source, edges[lower].link
                if not (activation == source and label == link):  # unsuitable otherwise
                    relax(activation, distance + edges[lower].weight, label, lower)
        self.status[source] = _TERMINATED
        return None

    def _path(
        self, via: dict[tuple[int, int], int], node: int, label: int, source: int
    ) -> list[int]:
        path: list[int] = []
        current = node
        while True:
            e = via[current, label]
            path.append(e)
            current = self.edges[e].target
            if current == source or len(path) > len(self.names) + 1:
                return path

    def _add_derived(
        self, source: int, target: int, weight: float, via: dict[tuple[int, int], int], label: int
    ) -> None:
        existing = self.in_ordinary[target].get(source)
        if existing is not None and self.edges[existing].weight <= weight:
            return
        path = self._path(via, source, label, target)
        self._add_ordinary(
            _Edge(
                source,
                target,
                weight,
                EdgeKind.DERIVED,
                "implied by the dynamic-controllability propagation",
                path=tuple(path),
            )
        )

    # -- results --------------------------------------------------------------------------------

    def expand(self, edge_ids: list[int]) -> list[int]:
        """Replace derived edges by the original edges they summarise (bounded)."""
        out: list[int] = []
        pending = list(reversed(edge_ids))
        while pending and len(out) < _MAX_WITNESS_EDGES:
            e = pending.pop()
            path = self.edges[e].path
            if path:
                pending.extend(reversed(path))
            else:
                out.append(e)
        out.extend(reversed(pending))
        return out

    def witness(self, edge_ids: list[int]) -> tuple[WitnessEdge, ...]:
        return tuple(
            WitnessEdge(
                self.names[self.edges[e].source],
                self.names[self.edges[e].target],
                self.edges[e].weight,
                self.edges[e].kind,
                self.edges[e].reason,
            )
            for e in edge_ids
        )

    def dispatchable(self) -> DispatchableNetwork:
        """Return the dispatchable form: every unconditional bound found, and the waits.

        Besides the ordinary and derived edges, the negative paths of the propagation are bounds
        too: unconditional ones when they start with an ordinary edge (or their wait is no
        longer than the link's lower bound, so the label can be removed), waits otherwise.
        """
        n = len(self.names)
        matrix = np.full((n, n), math.inf)
        np.fill_diagonal(matrix, 0.0)
        for target, incoming in enumerate(self.in_ordinary):
            for source, e in incoming.items():
                matrix[source, target] = min(matrix[source, target], self.edges[e].weight)
        waits: list[Wait] = []
        for node, source, distance, label in self.negative_paths:
            if label == _ORDINARY_LABEL or -distance <= self.links[label].lower:
                matrix[node, source] = min(matrix[node, source], distance)
            elif not self.net.is_contingent(self.names[node]):
                link = self.links[label]
                waits.append(Wait(self.names[node], link.source, link.target, -distance))
        return DispatchableNetwork(
            network=self.net.copy(),
            derived=self.derived(),
            weights=matrix,
            found_waits=tuple(waits),
        )

    def derived(self) -> tuple[WitnessEdge, ...]:
        return self.witness(
            [
                e
                for incoming in self.in_ordinary
                for e in incoming.values()
                if self.edges[e].kind is EdgeKind.DERIVED
            ]
        )


def check_dynamic_controllability(net: TemporalNetwork) -> ControllabilityResult:
    """Return whether the network is dynamically controllable (Morris 2014, O(n³)).

    When it is, `network` is its dispatchable form for `Dispatcher`; when not, `witness` is a
    semi-reducible negative cycle and `contingents` the contingent links on it.
    """
    morris = _Morris(net)
    failure = morris.run()
    if failure is None:
        dispatchable = morris.dispatchable()
        return ControllabilityResult(
            controllable=True,
            kind=Controllability.DYNAMIC,
            explanation="dynamically controllable: executing it while observing the contingent"
            " ends always meets every requirement",
            network=dispatchable,
        )
    cycle = [e for segment in failure.segments for e in segment]
    expanded = morris.expand(cycle)
    witness = morris.witness(expanded)
    involved: dict[Contingent, None] = {}
    for e in expanded:
        if morris.edges[e].link >= 0 and morris.edges[e].kind in (
            EdgeKind.LOWER_CASE,
            EdgeKind.UPPER_CASE,
            EdgeKind.CONTINGENT,
        ):
            involved[morris.links[morris.edges[e].link]] = None
    total = sum(morris.edges[e].weight for e in cycle)
    points = [edge.source for edge in witness] + ([witness[0].source] if witness else [])
    steps = "; ".join(dict.fromkeys(edge.reason for edge in witness))
    if involved:
        who = ", ".join(f"{link.source}→{link.target}" for link in involved)
        lead = (
            f"not dynamically controllable: nature can choose durations of {who} that no"
            " execution strategy can accommodate"
        )
    else:
        lead = "not dynamically controllable: the requirements contradict each other"
    return ControllabilityResult(
        controllable=False,
        kind=Controllability.DYNAMIC,
        explanation=(
            f"{lead}; the cycle {' → '.join(points)} has length {_fmt(total)} < 0, from: {steps}."
            " Widen a requirement on the cycle or narrow a contingent duration"
        ),
        witness=witness,
        contingents=tuple(involved),
    )
