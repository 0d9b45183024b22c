"""Expand a problem's goals into a bounded AND/OR structure of candidate tokens.

Every goal and fact is a candidate. A candidate whose value has synchronization rules gets one
`Alternative` per distinct rule (OR), and each alternative one child candidate per token variable
of the rule (AND). The solver then decides which candidates are in the plan: a candidate is
*active* when the alternative that names it is chosen; an active candidate is either *fresh* (a
token of its own, which satisfies exactly one alternative of its value) or *merged* into another
fresh candidate of the same component and value (PLATINUm's unification).

The structure is a tree built breadth-first in domain order, so the same input always gives the
same candidates in the same order. Recursive rules are unrolled a bounded number of times; the
expansion records where it stopped, so the caller can say so instead of claiming optimality.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

from planner.domain.model import (
    Domain,
    Problem,
    ProblemToken,
    ProblemTokenKind,
    SynchronizationRule,
    TimelineRole,
    TokenMarker,
    TokenSpec,
)
from planner.domain.plan import TokenKind
from planner.solve.support import rules_by_trigger


@dataclass(slots=True)
class Alternative:
    """One rule applied to a candidate: its id and the candidate of each token variable."""

    rule_id: str
    rule: SynchronizationRule
    children: dict[str, int] = field(default_factory=dict)


@dataclass(slots=True)
class Candidate:
    """A token the plan may contain. Built once by `expand`, read-only afterwards."""

    index: int
    component: str
    timeline: str
    value: str
    role: TimelineRole
    kind: TokenKind
    problem_token: ProblemToken | None = None
    parent: int | None = None
    alternative: int | None = None  # index into the parent's alternatives
    spec: TokenSpec | None = None
    # ancestor candidate → the alternative it must choose for this candidate to be active
    choices: dict[int, int] = field(default_factory=dict)
    alternatives: list[Alternative] = field(default_factory=list)
    has_rules: bool = False
    expanded: bool = True
    can_be_fresh: bool = True
    merge_targets: list[int] = field(default_factory=list)

    @property
    def markers(self) -> tuple[TokenMarker, ...]:
        """Return the markers of the rule's token variable (none for goals and facts)."""
        return () if self.spec is None else self.spec.markers

    def descends_from(self, other: Candidate) -> bool:
        """Return whether `other` is an ancestor of this candidate."""
        return other.index in self.choices

    def excludes(self, other: Candidate) -> bool:
        """Return whether the two can never be active together (they need different choices)."""
        small, large = (self, other) if len(self.choices) <= len(other.choices) else (other, self)
        return any(large.choices.get(k, v) != v for k, v in small.choices.items())


@dataclass(slots=True)
class Expansion:
    """The candidates of a problem, with what the expansion had to leave out."""

    candidates: list[Candidate]
    truncated_rules: list[str] = field(default_factory=list)  # recursion unrolled no further
    duplicate_rules: list[tuple[str, str]] = field(default_factory=list)  # (dropped, kept)
    fact_rules: list[str] = field(default_factory=list)  # facts whose value has rules
    too_large: bool = False

    @property
    def truncated(self) -> bool:
        """Return whether some recursive rule was not unrolled further."""
        return bool(self.truncated_rules)


def expand(
    domain: Domain,
    problem: Problem,
    *,
    max_recursion: int = 2,
    max_candidates: int = 50_000,
) -> Expansion:
    """Return the candidate structure of `problem`'s goals and facts.

    A value may reappear on one ancestor chain at most `max_recursion` times before its
    candidate is no longer expanded (it may then only unify with an existing token). Expansion
    stops with `too_large` once `max_candidates` candidates exist.
    """
    triggers = rules_by_trigger(domain)
    roles = {sv.component: sv.role for sv in domain.state_variables}
    timelines = {sv.component: sv.timeline for sv in domain.state_variables}
    result = Expansion(candidates=[])
    candidates = result.candidates
    unique_rules: dict[tuple[str, str], list[tuple[str, SynchronizationRule]]] = {}

    def rules_of(component: str, value: str) -> list[tuple[str, SynchronizationRule]]:
        key = (component, value)
        cached = unique_rules.get(key)
        if cached is None:
            cached = []
            for rule_id, rule in triggers.get(key, []):
                twin = next((kept for kept, other in cached if other == rule), None)
                if twin is None:
                    cached.append((rule_id, rule))
                else:
                    result.duplicate_rules.append((rule_id, twin))
            unique_rules[key] = cached
        return cached

    for token in problem.facts + problem.goals:
        kind = TokenKind.FACT if token.kind is ProblemTokenKind.FACT else TokenKind.GOAL
        candidates.append(
            Candidate(
                index=len(candidates),
                component=token.component,
                timeline=timelines[token.component],
                value=token.value,
                role=roles[token.component],
                kind=kind,
                problem_token=token,
            )
        )
    queue = deque(range(len(candidates)))
    while queue:
        current = candidates[queue.popleft()]
        alternatives = rules_of(current.component, current.value)
        current.has_rules = bool(alternatives)
        if not alternatives:
            continue
        if current.kind is TokenKind.FACT:
            result.fact_rules.append(f"{current.component}.{current.value}")
            current.has_rules = False  # facts are given, not expanded (as in PLATINUm)
            continue
        if _repetitions(candidates, current) > max_recursion:
            current.expanded = False
            result.truncated_rules.extend(rule_id for rule_id, _ in alternatives)
            continue
        for k, (rule_id, rule) in enumerate(alternatives):
            alternative = Alternative(rule_id=rule_id, rule=rule)
            for spec in rule.tokens:
                child = Candidate(
                    index=len(candidates),
                    component=spec.component,
                    timeline=spec.timeline,
                    value=spec.value,
                    role=roles[spec.component],
                    kind=TokenKind.REQUIRED,
                    parent=current.index,
                    alternative=k,
                    spec=spec,
                    choices={**current.choices, current.index: k},
                )
                candidates.append(child)
                alternative.children[spec.id] = child.index
                queue.append(child.index)
            current.alternatives.append(alternative)
        if len(candidates) > max_candidates:
            result.too_large = True
            return result
    _decide_freshness(candidates)
    _find_merge_targets(candidates)
    return result


def _repetitions(candidates: list[Candidate], candidate: Candidate) -> int:
    """Return how often the candidate's (component, value) occurs on its ancestor chain."""
    count = 0
    node: Candidate | None = candidate
    while node is not None:
        if node.component == candidate.component and node.value == candidate.value:
            count += 1
        node = None if node.parent is None else candidates[node.parent]
    return count


def _decide_freshness(candidates: list[Candidate]) -> None:
    for candidate in candidates:
        if candidate.kind is not TokenKind.REQUIRED:
            continue
        # <?> must unify; external tokens come from the environment, not from the plan; an
        # unexpanded recursive candidate has no rule to satisfy as a token of its own.
        candidate.can_be_fresh = not (
            TokenMarker.FORCE_UNIFICATION in candidate.markers
            or candidate.role is TimelineRole.EXTERNAL
            or not candidate.expanded
        )


def _can_merge_into(s: Candidate, t: Candidate) -> bool:
    return (
        s.kind is TokenKind.REQUIRED
        and TokenMarker.FORCE_EXPANSION not in s.markers
        and t.can_be_fresh
        and not t.descends_from(s)
        and not s.excludes(t)
    )


def _find_merge_targets(candidates: list[Candidate]) -> None:
    """Give each rule candidate the candidates it may unify with.

    For values without rules the unified token is the same whichever member is fresh, so a
    candidate only unifies with earlier ones (or with any, if it cannot be fresh itself): each
    set of unified candidates has one canonical representative, which removes symmetric choices.
    """
    groups: dict[tuple[str, str], list[Candidate]] = {}
    for candidate in candidates:
        groups.setdefault((candidate.component, candidate.value), []).append(candidate)
    for group in groups.values():
        if len(group) < 2:
            continue
        for s in group:
            if s.kind is not TokenKind.REQUIRED or TokenMarker.FORCE_EXPANSION in s.markers:
                continue
            for t in group:
                if t is s or not _can_merge_into(s, t):
                    continue
                if not s.has_rules and t.index > s.index and _can_merge_into(t, s):
                    continue  # t unifies with s instead: the same token, one representative
                s.merge_targets.append(t.index)
