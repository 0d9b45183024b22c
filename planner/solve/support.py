"""What the planner supports: everything else is listed, element by element, as UNSUPPORTED.

Only the part of the domain a plan could use is checked: the values reachable from the problem's
goals and facts through synchronization rules, and the transitions of their state variables. A
domain may contain unsupported rules it never reaches.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable

from planner.domain.model import (
    Domain,
    Problem,
    ProblemTokenKind,
    SynchronizationRule,
    TimelineRole,
    TokenMarker,
)
from planner.domain.plan import UnsupportedElement


def rules_by_trigger(
    domain: Domain,
) -> dict[tuple[str, str], list[tuple[str, SynchronizationRule]]]:
    """Return each trigger's alternatives with their ids (as `Domain.rule_ids()` gives them)."""
    table: dict[tuple[str, str], list[tuple[str, SynchronizationRule]]] = {}
    for rule_id, rule in domain.rule_ids():
        table.setdefault((rule.component, rule.value), []).append((rule_id, rule))
    return table


def reachable_values(domain: Domain, problem: Problem) -> list[tuple[str, str]]:
    """Return (component, value) pairs reachable from the problem's tokens, in discovery order."""
    seen: dict[tuple[str, str], None] = {}
    queue: deque[tuple[str, str]] = deque()
    for token in problem.tokens:
        key = (token.component, token.value)
        if key not in seen:
            seen[key] = None
            queue.append(key)
    while queue:
        component, value = queue.popleft()
        for rule in domain.rules_for(component, value):
            for spec in rule.tokens:
                key = (spec.component, spec.value)
                if key not in seen:
                    seen[key] = None
                    queue.append(key)
    return list(seen)


def find_unsupported(domain: Domain, problem: Problem) -> tuple[UnsupportedElement, ...]:
    """Return every element the plan could use that the planner does not support."""
    found: dict[tuple[str, str], None] = {}

    def add(element: str, reason: str) -> None:
        found.setdefault((element, reason), None)

    triggers = rules_by_trigger(domain)
    reachable = reachable_values(domain, problem)
    components = {component for component, _ in reachable}
    for component, value_name in reachable:
        sv = domain.state_variable(component)
        value = sv.value(value_name)
        if value.parameter_types or value.parameter_variables:
            add(
                f"value {component}.{value_name}",
                f"has parameters ({', '.join(value.parameter_types) or 'untyped'}); the planner "
                "does not solve parameter constraints: drop them or ground the value into one "
                "value per parameter combination",
            )
        for rule_id, rule in triggers.get((component, value_name), []):
            _check_rule(rule_id, rule, add)
    for component in sorted(components, key=[sv.component for sv in domain.state_variables].index):
        sv = domain.state_variable(component)
        if sv.role is not TimelineRole.PRIMITIVE:
            continue
        for value in sv.values:
            if value.transition_constraints:
                text = "; ".join(
                    f"{c.left} {c.operator.value} {c.right}" for c in value.transition_constraints
                )
                add(
                    f"transition {component}.{value.name}",
                    f"its MEETS block carries parameter constraints ({text})",
                )
            if any(s.arguments for s in value.successors):
                add(
                    f"transition {component}.{value.name}",
                    "its successors pass parameter arguments",
                )
            if value.parameter_types and (component, value.name) not in reachable:
                add(
                    f"value {component}.{value.name}",
                    "has parameters and may fill gaps on a primitive timeline the plan uses",
                )
    for token in problem.tokens:
        if token.arguments:
            add(
                f"problem token {token.id}",
                f"has parameter arguments ({', '.join(token.arguments)})",
            )
        sv = domain.state_variable(token.component)
        if token.kind is ProblemTokenKind.GOAL and sv.role is TimelineRole.EXTERNAL:
            add(
                f"goal {token.id}",
                f"lies on external timeline {token.component}; the planner does not model "
                "observations, so it cannot achieve goals there",
            )
    for constraint in problem.parameter_constraints:
        add(
            f"problem parameter constraint {constraint.left} {constraint.operator.value} "
            f"{constraint.right}",
            "the planner does not solve parameter constraints",
        )
    for relation in problem.relations:
        if not relation.kind.planner_supported:
            add(
                f"problem relation {relation.source} {relation.kind.value} {relation.target}",
                'PLATINUm gives this relation no meaning ("Unknown temporal relation"); use one '
                "of MEETS, MET-BY, BEFORE, AFTER, EQUALS, CONTAINS, DURING, STARTS-DURING, "
                "ENDS-DURING, START-START, END-END",
            )
    return tuple(UnsupportedElement(element, reason) for element, reason in found)


def _check_rule(rule_id: str, rule: SynchronizationRule, add: Callable[[str, str], None]) -> None:
    element = f"rule {rule_id}"
    if rule.trigger_arguments:
        add(element, f"its trigger binds parameters ({', '.join(rule.trigger_arguments)})")
    if rule.trigger_markers:
        add(element, "its trigger carries markers, which have no planning meaning")
    if rule.parameter_constraints:
        text = "; ".join(
            f"{c.left} {c.operator.value} {c.right}" for c in rule.parameter_constraints
        )
        add(element, f"it has parameter constraints ({text}); the planner does not solve them")
    for spec in rule.tokens:
        if spec.arguments:
            add(
                f"token {spec.id} of rule {rule_id}",
                f"passes parameter arguments ({', '.join(spec.arguments)})",
            )
        bad = [m for m in spec.markers if m in (TokenMarker.FACT, TokenMarker.GOAL)]
        if bad:
            add(
                f"token {spec.id} of rule {rule_id}",
                f"is marked <{bad[0].value}>, which only problems may use",
            )
        if TokenMarker.FORCE_EXPANSION in spec.markers and TokenMarker.FORCE_UNIFICATION in (
            spec.markers
        ):
            add(
                f"token {spec.id} of rule {rule_id}",
                "is marked both <!> (never unify) and <?> (must unify)",
            )
    for relation in rule.relations:
        if not relation.kind.planner_supported:
            add(
                f"relation {relation.source or 'trigger'} {relation.kind.value} "
                f"{relation.target} of rule {rule_id}",
                'PLATINUm gives this relation no meaning ("Unknown temporal relation"); use one '
                "of MEETS, MET-BY, BEFORE, AFTER, EQUALS, CONTAINS, DURING, STARTS-DURING, "
                "ENDS-DURING, START-START, END-END",
            )
