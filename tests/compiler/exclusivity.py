"""A checker for the argument that two pallets never occupy one position at once.

The argument, from the rules alone (no planner):
1. every token a rule requires is `<!>` (forced expansion), so each goal token (pallet) expands
   into its own tokens: no token of one pallet's expansion is shared with another's;
2. on every expansion path from a goal value to a function that requires position L, exactly
   one rule creates a `<!>` Busy token of L, and the path's token in that rule lies DURING it,
   while every deeper token is CONTAINED by its rule's trigger: so the function lies inside that
   pallet's own occupancy of L;
3. L's timeline is primitive (unary): two distinct Busy tokens on it never overlap.
So the occupancies of L by two pallets are distinct tokens of a unary timeline, and never
overlap, in any valid plan. `violations` returns every way a domain breaks 1 or 2.
"""

from __future__ import annotations

from collections.abc import Callable

from planner.domain import Domain, RelationKind, TimelineRole, TokenMarker


def violations(domain: Domain, location: str, requires: Callable[[str, str], bool]) -> list[str]:
    """Return why the domain does not guarantee exclusive occupancy of component `location`.

    `requires(component, value)` says whether an agent value's function needs the location.
    """
    found: list[str] = []
    if domain.state_variable(location).role is not TimelineRole.PRIMITIVE:
        found.append(f"{location} is not a unary (primitive) timeline")
    rules: dict[tuple[str, str], list] = {}  # type: ignore[type-arg]
    for rule in domain.rules:
        rules.setdefault((rule.component, rule.value), []).append(rule)
    agents = {a.component for a in domain.annotations.agents}
    seen: set[tuple[str, str, bool]] = set()

    def explore(component: str, value: str, covered: bool, path: str) -> None:
        key = (component, value, covered)
        if key in seen:
            return
        seen.add(key)
        for k, rule in enumerate(rules.get((component, value), [])):
            where = f"{path} > {component}.{value}#{k}"
            busy = [t.id for t in rule.tokens if t.component == location and t.value == "Busy"]
            if busy and covered:
                found.append(f"{where}: a second occupancy of {location} inside the first")
            contained = {
                r.target
                for r in rule.relations
                if r.kind is RelationKind.CONTAINS and r.source is None
            }
            during = {(r.source, r.target) for r in rule.relations if r.kind is RelationKind.DURING}
            for token in rule.tokens:
                if TokenMarker.FORCE_EXPANSION not in token.markers:
                    found.append(f"{where}: token {token.id} may unify with another pallet's")
                if token.value == "Busy":  # an occupancy (of this or another position)
                    continue
                if token.id not in contained:
                    found.append(f"{where}: token {token.id} is not contained by the trigger")
                inside = covered or any((token.id, b) in during for b in busy)
                if token.component in agents:
                    if requires(token.component, token.value) and not inside:
                        found.append(
                            f"{where}: {token.component}.{token.value} needs {location} but "
                            "lies in no occupancy of its own pallet"
                        )
                else:
                    explore(token.component, token.value, inside, where)

    goal_values = {(t.component, t.value) for t in _goal_triggers(domain)}
    for component, value in sorted(goal_values):
        explore(component, value, False, "goal")
    return found


def _goal_triggers(domain: Domain):  # type: ignore[no-untyped-def]
    return [r for r in domain.rules if r.component == "Goal"]
