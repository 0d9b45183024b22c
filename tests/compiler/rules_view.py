"""Read compiled rules as (source, KIND, target) triples over task and function names."""

from __future__ import annotations

from planner.domain import Domain, SynchronizationRule


def rules_of(domain: Domain, value: str) -> list[SynchronizationRule]:
    """Return the alternative rules whose trigger value is `value` (any component)."""
    return [r for r in domain.rules if r.value == value]


def relations(rule: SynchronizationRule) -> set[tuple[str, str, str, str]]:
    """Return the rule's relations as (source value, kind, bounds, target value); the trigger
    is named by its own value."""
    names = {t.id: t.value for t in rule.tokens}
    return {
        (
            rule.value if r.source is None else names[r.source],
            r.kind.value,
            " ".join(str(b) for b in r.bounds),
            names[r.target],
        )
        for r in rule.relations
    }


def kinds(rule: SynchronizationRule, kind: str) -> set[tuple[str, str]]:
    """Return (source, target) value pairs of the relations of one kind."""
    return {(s, t) for s, k, _, t in relations(rule) if k == kind}
