"""Synchronization rules: goal → method root tasks → … → functions on the agents' timelines.

Every token a rule requires is marked `<!>` (forced expansion): PLATINUm-style planners unify a
required token with an existing token of the same value when they can, and without the marker two
pallets of one type could share a decomposition, a function execution or an occupancy.

- goal value: one rule per method, CONTAINS [0, +INF] [0, +INF] each root task of the method;
- disjunctive task: one rule per feasible constituent, CONTAINS it;
- conjunctive task: CONTAINS every constituent, plus what its norms imply (see `norms`), one rule
  per alternative the sequential/parallel norms open;
- simple task: one rule per alternative assignment (see `assignment`), CONTAINS its function
  tokens on the agents' timelines, with the relation of its interaction modality;
- occupancy: a task that owns a position (see `locations`) adds `b_<position> <!> Busy` and puts
  each of its children (or function tokens) that uses the position DURING it.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

import soho
from compiler.assignment import Assignments, SimpleAlternative
from compiler.errors import short
from compiler.locations import LocationLine, Occupancy
from compiler.norms import Constraint, NormPlan
from planner.domain import (
    ANY_DISTANCE,
    Bounds,
    RelationKind,
    SynchronizationRule,
    TemporalRelation,
    TokenMarker,
    TokenSpec,
)

Iri = str
_FORCE = (TokenMarker.FORCE_EXPANSION,)
_CONTAINS = (ANY_DISTANCE, ANY_DISTANCE)
_DURING = (ANY_DISTANCE, ANY_DISTANCE)


@dataclass(frozen=True, slots=True)
class Ref:
    """Where a value lives: component, timeline, value name."""

    component: str
    timeline: str
    value: str


@dataclass(frozen=True, slots=True)
class TracedRule:
    """A rule and the ontology IRIs it came from (trigger first)."""

    rule: SynchronizationRule
    iris: tuple[Iri, ...]
    note: str


@dataclass
class RuleContext:
    """What the rule builder needs to name every token."""

    knowledge: soho.CellKnowledge
    assignments: Assignments
    locations: Mapping[Iri, LocationLine]
    goal_ref: Mapping[Iri, Ref]
    task_ref: Mapping[tuple[Iri, Iri], Ref]  # (goal, task) → level value
    function_ref: Mapping[tuple[Iri, Iri], Ref]  # (agent, function) → agent value
    children: Mapping[Iri, tuple[Iri, ...]]  # feasible constituents, sorted
    locations_of: Callable[[Iri], tuple[Iri, ...]]  # function → the locations it requires
    rules: list[TracedRule] = field(default_factory=list)


class _Body:
    """Accumulates the tokens and relations of one rule."""

    def __init__(self) -> None:
        self.tokens: list[TokenSpec] = []
        self.relations: list[TemporalRelation] = []

    def token(self, token_id: str, ref: Ref) -> str:
        self.tokens.append(TokenSpec(token_id, ref.component, ref.timeline, ref.value, (), _FORCE))
        return token_id

    def relate(
        self, kind: RelationKind, source: str | None, target: str, bounds: Sequence[Bounds]
    ) -> None:
        self.relations.append(TemporalRelation(kind, source, target, tuple(bounds)))

    def rule(self, trigger: Ref) -> SynchronizationRule:
        return SynchronizationRule(
            trigger.component,
            trigger.timeline,
            trigger.value,
            tuple(self.tokens),
            tuple(self.relations),
        )


def goal_rules(ctx: RuleContext, goal: Iri, methods: Sequence[soho.Method]) -> None:
    """Emit one rule per feasible method of `goal`."""
    for method in methods:
        roots = sorted(set(method.tasks))
        if not all(r in ctx.assignments.feasible for r in roots):
            continue
        body = _Body()
        for i, root in enumerate(roots):
            body.relate(
                RelationKind.CONTAINS,
                None,
                body.token(f"t{i}", ctx.task_ref[goal, root]),
                _CONTAINS,
            )
        ctx.rules.append(
            TracedRule(
                body.rule(ctx.goal_ref[goal]),
                (goal, method.iri, *roots),
                f"goal {short(goal)} by method {short(method.iri)}",
            )
        )


def disjunctive_rules(ctx: RuleContext, goal: Iri, task: Iri) -> None:
    """Emit one rule per feasible alternative of a disjunctive task."""
    for child in ctx.children[task]:
        body = _Body()
        body.relate(
            RelationKind.CONTAINS, None, body.token("t0", ctx.task_ref[goal, child]), _CONTAINS
        )
        ctx.rules.append(
            TracedRule(
                body.rule(ctx.task_ref[goal, task]),
                (task, child),
                f"alternative {short(child)}",
            )
        )


def conjunctive_rules(
    ctx: RuleContext, goal: Iri, task: Iri, norms: NormPlan, occupancy: Occupancy
) -> None:
    """Emit the rule(s) of a conjunctive task: all constituents, norms, owned occupancies."""
    children = ctx.children[task]
    ids = {child: f"t{i}" for i, child in enumerate(children)}
    owned = occupancy.owned.get(task, ())
    for k, alternative in enumerate(norms.alternatives):
        body = _Body()
        for child in children:
            body.relate(
                RelationKind.CONTAINS,
                None,
                body.token(ids[child], ctx.task_ref[goal, child]),
                _CONTAINS,
            )
        for constraint in (*norms.always, *alternative):
            _constrain(body, ids, constraint)
        for location in owned:
            line = ctx.locations[location]
            busy = body.token(f"b_{line.component}", Ref(line.component, line.timeline, "Busy"))
            for i in occupancy.users(children, location):
                body.relate(RelationKind.DURING, ids[children[i]], busy, _DURING)
        note = "all constituents"
        if len(norms.alternatives) > 1:
            note += f"; norm ordering {k + 1} of {len(norms.alternatives)}: " + (
                ", ".join(f"{short(c.source)} {c.kind} {short(c.target)}" for c in alternative)
                or "as the precedences"
            )
        ctx.rules.append(
            TracedRule(
                body.rule(ctx.task_ref[goal, task]),
                (task, *children, *norms.norms, *owned),
                note,
            )
        )


def simple_rules(ctx: RuleContext, goal: Iri, task: Iri, occupancy: Occupancy) -> None:
    """Emit one rule per alternative assignment of a simple task."""
    owned = occupancy.owned.get(task, ())
    for alternative in ctx.assignments.simple[task]:
        body = _Body()
        ids = []
        for i, use in enumerate(alternative.uses):
            ref = ctx.function_ref[use.agent.iri, use.function]
            ids.append(body.token(f"f{i}", ref))
            body.relate(RelationKind.CONTAINS, None, ids[-1], _CONTAINS)
        for link in alternative.links:
            body.relate(link.kind, ids[link.source], ids[link.target], link.bounds)
        for location in owned:
            line = ctx.locations[location]
            busy = body.token(f"b_{line.component}", Ref(line.component, line.timeline, "Busy"))
            for i, use in enumerate(alternative.uses):
                if location in ctx.locations_of(use.function):
                    body.relate(RelationKind.DURING, ids[i], busy, _DURING)
        ctx.rules.append(
            TracedRule(
                body.rule(ctx.task_ref[goal, task]),
                (task, *_alternative_iris(alternative), *alternative.norms, *owned),
                _assignment_note(alternative),
            )
        )


def _constrain(body: _Body, ids: Mapping[Iri, str], constraint: Constraint) -> None:
    body.relate(constraint.kind, ids[constraint.source], ids[constraint.target], constraint.bounds)


def _alternative_iris(alternative: SimpleAlternative) -> tuple[Iri, ...]:
    return tuple(x for use in alternative.uses for x in (use.function, use.agent.iri))


def _assignment_note(alternative: SimpleAlternative) -> str:
    parts = [f"{short(u.agent.iri)} performs {short(u.function)}" for u in alternative.uses]
    for link in alternative.links:
        parts.append(
            f"{short(alternative.uses[link.source].function)} {link.kind} "
            f"{short(alternative.uses[link.target].function)}"
        )
    return "; ".join(parts)
