"""Dominance: a container token may as well be exactly the hull of the tokens it contains.

A functional token that CONTAINS its subtasks (or a Busy token a process lies DURING) can start
anywhere before them and end anywhere after them; every such placement is equally valid, and the
slack hides the plan's real precedences from CP-SAT's scheduling reasoning. Shrinking the token
to the hull of its contents keeps every plan valid and never lengthens it, *provided* no
constraint minds the shrinking: every relation that pushes on the token's start from before, or on
its end from after, must be unbounded that way, its duration must fit the hull, nothing unifies
with it, and gaps next to it (on a primitive timeline) may grow. This module finds such tokens
and the terms whose minimum (start) and maximum (end) they equal.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from planner.domain.model import Domain, Problem, TemporalRelation, TimelineRole
from planner.domain.plan import TokenKind
from planner.solve.expansion import Candidate
from planner.solve.gaps import TransitionGaps
from planner.solve.relations import Point, Role, distances


@dataclass(frozen=True, slots=True)
class Term:
    """`t[point of candidate] + offset` bounds the hull (start ≤ term, or end ≥ term)."""

    candidate: int
    point: Point
    offset: int


@dataclass(slots=True)
class Hull:
    """The terms a compactable candidate's start is the minimum of and its end the maximum of.

    `starts[k]`/`ends[k]` hold for alternative k (key None: a candidate without rules).
    """

    candidate: int
    starts: dict[int | None, list[Term]] = field(default_factory=dict)
    ends: dict[int | None, list[Term]] = field(default_factory=dict)


@dataclass(slots=True)
class _Pushes:
    """What the relations touching one candidate say about shrinking it."""

    starts: list[Term] = field(default_factory=list)  # start ≤ term
    ends: list[Term] = field(default_factory=list)  # end ≥ term
    blocked: bool = False
    inner: set[int] = field(default_factory=set)  # tokens that bound both its start and end


def _push(
    pushes: _Pushes, me: int, relation: TemporalRelation, ends: dict[Role, int], span: int
) -> None:
    for d in distances(relation.kind, relation.bounds):
        x, y = ends[d.frm[0]], ends[d.to[0]]
        unbounded = d.upper is None or d.upper >= span
        if x == me and y == me:
            pushes.blocked = True  # a token related to itself: leave it alone
            continue
        if x == me and d.frm[1] is Point.START:  # t[y] − start ∈ [l, u]: start ≤ t[y] − l
            pushes.starts.append(Term(y, d.to[1], -d.lower))
        elif x == me:  # t[y] − end ∈ [l, u]: shrinking the end widens it
            pushes.blocked |= not unbounded
        if y == me and d.to[1] is Point.END:  # end − t[x] ∈ [l, u]: end ≥ t[x] + l
            pushes.ends.append(Term(x, d.frm[1], d.lower))
        elif y == me:  # start − t[x] ∈ [l, u]: a later start widens it
            pushes.blocked |= not unbounded


def _rule_pushes(candidate: Candidate, k: int, me: int, span: int, pushes: _Pushes) -> None:
    alternative = candidate.alternatives[k]
    for relation in alternative.rule.relations:
        ends = {
            Role.A: candidate.index
            if relation.source is None
            else alternative.children[relation.source],
            Role.B: alternative.children[relation.target],
        }
        if me in ends.values():
            _push(pushes, me, relation, ends, span)


def _inner(pushes: _Pushes) -> set[int]:
    starts = {t.candidate for t in pushes.starts if t.point is Point.START and t.offset <= 0}
    ends = {t.candidate for t in pushes.ends if t.point is Point.END and t.offset >= 0}
    return starts & ends


def find_hulls(
    domain: Domain,
    problem: Problem,
    candidates: list[Candidate],
    *,
    least: list[int],
    gaps: dict[str, TransitionGaps],
    free_facts: set[int],
    span: int,
) -> list[Hull]:
    """Return the compactable candidates with their hull terms."""
    agents = {a.component for a in domain.annotations.agents}
    related = {r.source for r in problem.relations} | {r.target for r in problem.relations}
    merge_targets = {t for c in candidates for t in c.merge_targets}
    by_component: dict[str, list[Candidate]] = {}
    for candidate in candidates:
        by_component.setdefault(candidate.component, []).append(candidate)
    growable: dict[tuple[str, str], bool] = {}
    hulls = []
    for c in candidates:
        value = domain.state_variable(c.component).value(c.value)
        if (
            c.kind is TokenKind.FACT
            or c.merge_targets
            or c.index in merge_targets
            or value.controllability.contingent
            or c.component in agents
            or not c.can_be_fresh
            or c.role is TimelineRole.EXTERNAL
        ):
            continue
        token = c.problem_token
        if token is not None and (
            token.id in related
            or token.start.upper is not None
            or token.end.lower > domain.origin
            or token.start.lower > domain.origin
        ):
            continue
        if c.role is TimelineRole.PRIMITIVE:
            key = (c.component, c.value)
            if key not in growable:
                growable[key] = gaps_may_grow(c, by_component[c.component], gaps, free_facts)
            if not growable[key]:
                continue
        context = _Pushes()
        if c.parent is not None:
            assert c.alternative is not None
            _rule_pushes(candidates[c.parent], c.alternative, c.index, span, context)
        if context.blocked:
            continue
        hull = Hull(c.index)
        options: list[int | None] = list(range(len(c.alternatives))) if c.alternatives else [None]
        for k in options:
            pushes = _Pushes(list(context.starts), list(context.ends), context.blocked)
            if k is not None:
                _rule_pushes(c, k, c.index, span, pushes)
            inner = _inner(pushes)
            # the hull must contain a whole token at least as long as the token's own minimum
            if pushes.blocked or not any(least[i] >= value.duration.lower for i in inner):
                break
            hull.starts[k] = pushes.starts
            hull.ends[k] = pushes.ends
        else:
            hulls.append(hull)
    return hulls


def gaps_may_grow(
    c: Candidate, others: list[Candidate], gaps: dict[str, TransitionGaps], free: set[int]
) -> bool:
    """Return whether gaps next to `c` (or any token of its value) may grow on its timeline.

    `others` are the candidates of c's component.
    """
    table = gaps.get(c.component)
    if table is None:
        return False
    checked: set[str] = set()
    for other in others:
        if other.kind is TokenKind.FACT:
            if other.index in free:
                continue
            return False
        if other.value in checked:
            continue  # the same gap sets as a token already checked
        checked.add(other.value)
        for before, after in ((other.value, c.value), (c.value, other.value)):
            legal = table.gaps(before, after)
            if legal.empty or legal.intervals[-1][1] < table.span or len(legal.intervals) > 1:
                return False
    return True
