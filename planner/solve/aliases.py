"""Shared time points: a container that is the hull of its contents shares their variables.

`compaction` finds containers (functional tokens, Busy tokens a process lies DURING) that may as
well be exactly the hull of what they contain: start = the minimum of some terms, end = the
maximum. Often one term is always the minimum (the first task of a chain of BEFOREs starts first;
a CONTAINS of a single child starts with it), which the rule instances' temporal networks show
statically. Then the container's start *is* that term's start, and the two can share one solver
variable instead of being linked by a min-equality.

Sharing is also sound between tokens that are never in one plan together: the children of two
alternatives of a choice. So a disjunctive task (the worker's or the cobot's execution), every
level above it, and the whole chain down to the agent token share one start variable — the
classic compact model of a flexible job shop (one start per operation, optional intervals per
resource). Every constraint on a token is enforced by its presence, so an absent token's
variables are free to follow a present one's.

Ends are shared only between tokens that are present together (a container with one way to be
satisfied and its last content), so two alternatives of different durations never share both
their start and their end.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from planner.solve.bounds import shortest_distances
from planner.solve.compaction import Hull, Term
from planner.solve.expansion import Alternative, Candidate
from planner.solve.relations import Point, Role, distances


@dataclass(frozen=True, slots=True)
class HullEquality:
    """Under alternative `key` (None: the container has no rules), a hull point equals `term`."""

    candidate: int
    key: int | None
    term: Term


@dataclass(slots=True)
class Aliases:
    """Which candidate's variable each candidate's start and end use, and the hull equalities.

    `start[i]`/`end[i]` name the representative candidate whose variable candidate i shares
    (itself when not shared). Hull points not implied by sharing but with a dominating term are
    posted as equalities (`start_equal`, `end_equal`); the rest keep their min/max form.
    """

    start: list[int]
    end: list[int]
    start_equal: list[HullEquality] = field(default_factory=list)
    end_equal: list[HullEquality] = field(default_factory=list)
    start_done: set[tuple[int, int | None]] = field(default_factory=set)
    end_done: set[tuple[int, int | None]] = field(default_factory=set)
    _start_members: dict[int, list[int]] = field(default_factory=dict)
    _end_members: dict[int, list[int]] = field(default_factory=dict)

    def shares_start(self, index: int) -> bool:
        """Return whether the candidate's start variable is shared with another candidate."""
        return len(self._start_members.get(self.start[index], ())) > 1

    def shares_end(self, index: int) -> bool:
        """Return whether the candidate's end variable is shared with another candidate."""
        return len(self._end_members.get(self.end[index], ())) > 1

    def members(self, representative: int, *, start: bool) -> list[int]:
        """Return the candidates sharing `representative`'s start (or end) variable."""
        table = self._start_members if start else self._end_members
        return table.get(representative, [representative])

    def index(self) -> None:
        """Group the candidates by representative (call once the tables are final)."""
        self._start_members = _groups(self.start)
        self._end_members = _groups(self.end)


def _groups(table: list[int]) -> dict[int, list[int]]:
    groups: dict[int, list[int]] = {}
    for i, r in enumerate(table):
        groups.setdefault(r, []).append(i)
    return groups


class _UnionFind:
    def __init__(self, size: int) -> None:
        self.parent = list(range(size))

    def find(self, i: int) -> int:
        root = i
        while self.parent[root] != root:
            root = self.parent[root]
        while self.parent[i] != root:
            self.parent[i], i = root, self.parent[i]
        return root

    def union(self, a: int, b: int) -> None:
        ra, rb = self.find(a), self.find(b)
        if ra != rb:  # the smaller index represents the class: deterministic, and parents first
            self.parent[max(ra, rb)] = min(ra, rb)

    def table(self) -> list[int]:
        return [self.find(i) for i in range(len(self.parent))]


def _node(slot: dict[int, int], candidate: int, point: Point) -> int:
    return 2 * slot[candidate] + (point is Point.END)


class _Networks:
    """Small temporal networks of rule instances, for dominance between hull terms."""

    def __init__(self, candidates: list[Candidate], least: list[int], most: list[int]) -> None:
        self.candidates = candidates
        self.least = least
        self.most = most
        self.cache: dict[tuple[object, ...], np.ndarray | None] = {}

    def _instances(self, c: Candidate, key: int | None) -> list[tuple[Candidate, Alternative]]:
        found = []
        if c.parent is not None:
            parent = self.candidates[c.parent]
            assert c.alternative is not None
            found.append((parent, parent.alternatives[c.alternative]))
        if key is not None:
            found.append((c, c.alternatives[key]))
        return found

    def matrix(self, c: Candidate, key: int | None) -> tuple[dict[int, int], np.ndarray] | None:
        """Return the slots of the points involved and their shortest-distance matrix."""
        instances = self._instances(c, key)
        members: list[int] = [c.index]
        for trigger, alternative in instances:
            members += [trigger.index, *alternative.children.values()]
        members = list(dict.fromkeys(members))
        slot = {index: i for i, index in enumerate(members)}
        # the instances' rules and where c sits in them fix the network's shape
        signature = (
            tuple(id(alternative.rule) for _, alternative in instances),
            None if c.spec is None else c.spec.id,
            key,
            tuple((self.least[i], self.most[i]) for i in members),
        )
        if signature in self.cache:
            found = self.cache[signature]
            return None if found is None else (slot, found)
        edges: dict[tuple[int, int], int] = {}

        def add(u: int, v: int, weight: int) -> None:  # t[v] − t[u] ≤ weight
            if (u, v) not in edges or weight < edges[(u, v)]:
                edges[(u, v)] = weight

        for index in members:
            s, e = _node(slot, index, Point.START), _node(slot, index, Point.END)
            add(s, e, self.most[index])
            add(e, s, -self.least[index])
        for trigger, alternative in instances:
            for relation in alternative.rule.relations:
                ends = {
                    Role.A: trigger.index
                    if relation.source is None
                    else alternative.children[relation.source],
                    Role.B: alternative.children[relation.target],
                }
                for dist in distances(relation.kind, relation.bounds):
                    x = _node(slot, ends[dist.frm[0]], dist.frm[1])
                    y = _node(slot, ends[dist.to[0]], dist.to[1])
                    if dist.upper is not None:
                        add(x, y, dist.upper)
                    add(y, x, -dist.lower)
        matrix = shortest_distances(2 * len(members), edges)
        self.cache[signature] = matrix
        return None if matrix is None else (slot, matrix)


def _dominator(
    terms: list[Term], slot: dict[int, int], d: np.ndarray, *, lowest: bool
) -> Term | None:
    """Return the term that is always the smallest (`lowest`) or largest, if one is."""
    for a in terms:
        ta = _node(slot, a.candidate, a.point)
        ok = True
        for b in terms:
            if b is a:
                continue
            tb = _node(slot, b.candidate, b.point)
            # lowest: t[a] + off_a ≤ t[b] + off_b always, i.e. max(t[a] − t[b]) ≤ off_b − off_a
            ok = d[tb, ta] <= b.offset - a.offset if lowest else d[ta, tb] <= a.offset - b.offset
            if not ok:
                break
        if ok:
            return a
    return None


def find_aliases(
    candidates: list[Candidate],
    hulls: list[Hull],
    *,
    least: list[int],
    most: list[int],
) -> Aliases:
    """Return the shared start/end variables and the hull equalities (see the module doc)."""
    networks = _Networks(candidates, least, most)
    starts = _UnionFind(len(candidates))
    ends = _UnionFind(len(candidates))
    result = Aliases(start=[], end=[])
    for hull in hulls:
        c = candidates[hull.candidate]
        low: dict[int | None, Term] = {}
        high: dict[int | None, Term] = {}
        for key in hull.starts:
            found = networks.matrix(c, key)
            if found is None:
                continue
            slot, d = found
            first = _dominator(hull.starts[key], slot, d, lowest=True)
            last = _dominator(hull.ends[key], slot, d, lowest=False)
            if first is not None and first.point is Point.START and first.offset == 0:
                low[key] = first
            if last is not None and last.point is Point.END and last.offset == 0:
                high[key] = last
        if len(low) == len(hull.starts) and _exclusive(candidates, low):
            for term in low.values():
                starts.union(c.index, term.candidate)
            result.start_done.update((c.index, key) for key in low)
        else:
            result.start_equal += [HullEquality(c.index, k, t) for k, t in low.items()]
        if len(high) == len(hull.ends) and len({t.candidate for t in high.values()}) == 1:
            ends.union(c.index, next(iter(high.values())).candidate)
            result.end_done.update((c.index, key) for key in high)
        else:
            result.end_equal += [HullEquality(c.index, k, t) for k, t in high.items()]
    result.start = starts.table()
    result.end = ends.table()
    result.index()
    return result


def _exclusive(candidates: list[Candidate], terms: dict[int | None, Term]) -> bool:
    """Return whether the distinct term candidates can never be in one plan together."""
    distinct = list(dict.fromkeys(t.candidate for t in terms.values()))
    return all(
        candidates[a].excludes(candidates[b])
        for i, a in enumerate(distinct)
        for b in distinct[i + 1 :]
    )
