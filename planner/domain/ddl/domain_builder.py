"""DDL syntax tree → Domain, with PLATINUm's reading of the quirks of real files (DDL.md §1.4–1.6).

Declarations are kept as PLATINUm's `LinkedHashMap`s keep them: a re-declared COMPONENT,
COMP_TYPE or PAR_TYPE keeps its first position and takes its last content. SYNCHRONIZE blocks
for one timeline append. Every tolerated quirk is reported as a warning.
"""

from __future__ import annotations

import math
from functools import partial
from typing import Any

from planner.domain.ddl.context import BuildContext, constraints
from planner.domain.ddl.diagnostics import FormatWarningKind as W
from planner.domain.ddl.names import split_value_name, timeline_role
from planner.domain.ddl.parser import RELATIONS
from planner.domain.ddl.syntax import (
    ComponentDecl,
    CompTypeDecl,
    DomainDecl,
    ParTypeDecl,
    ParTypeKind,
    RuleBlock,
    SynchronizeDecl,
    TokenVar,
)
from planner.domain.ddl.type_builder import MappedType, TypeBuilder
from planner.domain.json_decode import DomainDecoder
from planner.domain.model import (
    Annotations,
    Domain,
    EnumerationParameterType,
    NumericParameterType,
    ParameterConstraint,
    ParameterType,
    StateVariable,
    SynchronizationRule,
    TemporalRelation,
    TimelineRole,
    TokenSpec,
)


def build_domain(
    decl: DomainDecl, comment: dict[str, Any] | None, ctx: BuildContext, *, comment_offset: int = 0
) -> Domain:
    """Return the domain `decl` declares; `comment` is the validated `@soho-cell` block."""
    return _DomainBuilder(decl, comment or {}, ctx, comment_offset).build()


class _DomainBuilder:
    def __init__(
        self, decl: DomainDecl, comment: dict[str, Any], ctx: BuildContext, comment_offset: int
    ) -> None:
        self.comment_offset = comment_offset
        self.decl = decl
        self.comment = comment
        self.ctx = ctx
        self.par_types: dict[str, ParTypeDecl] = {}
        self.comp_types: dict[str, CompTypeDecl] = {}
        self.components: dict[str, ComponentDecl] = {}
        self.synchronizes: list[SynchronizeDecl] = []

    def build(self) -> Domain:
        origin, horizon = self._temporal_module()
        self._collect()
        parameter_types = tuple(self._parameter_type(d) for d in self.par_types.values())
        roles = {name: self._role(c) for name, c in self.components.items()}
        type_builder = TypeBuilder(
            self.ctx,
            self.par_types,
            self.comment.get("values", {}),
            self.comment_offset,
            written_by_us=bool(self.comment),
        )
        types = {
            name: type_builder.build(
                decl, {roles[c] for c, comp in self.components.items() if comp.type_name == name}
            )
            for name, decl in self.comp_types.items()
        }
        type_builder.report_stale_metadata()
        used = {comp.type_name for comp in self.components.values()}
        for name, decl in self.comp_types.items():
            if name not in used:
                self.ctx.warn(
                    W.UNUSED_TYPE,
                    name,
                    f"COMP_TYPE {name} is used by no COMPONENT; the IR has no standalone types, "
                    "so it is not kept",
                    decl.offset,
                )
        state_variables = tuple(
            self._state_variable(comp, roles[name], types) for name, comp in self.components.items()
        )
        index = {sv.component: sv for sv in state_variables}
        rules = [rule for sync in self.synchronizes for rule in self._rules(sync, index, types)]
        annotations = Annotations()
        if "annotations" in self.comment:
            annotations = DomainDecoder(self.ctx.source, "@soho-cell $").annotations(
                self.comment["annotations"], ("annotations",)
            )
        return self.ctx.build(
            self.decl.offset,
            lambda: Domain(
                name=self.decl.name,
                horizon=horizon,
                state_variables=state_variables,
                rules=self._ordered(rules),
                parameter_types=parameter_types,
                annotations=annotations,
                origin=origin,
                time_unit_seconds=float(self.comment.get("time_unit_seconds", 1.0)),
            ),
        )

    # -- declarations -------------------------------------------------------------------------

    def _temporal_module(self) -> tuple[int, int]:
        interval = self.decl.temporal_range
        if math.isinf(interval.lower) or math.isinf(interval.upper):
            raise self.ctx.error(
                interval.offset,
                "the temporal module's range [origin, horizon] must be finite, e.g. [0, 1000]",
            )
        origin, horizon = int(interval.lower), int(interval.upper)
        if horizon <= origin:
            raise self.ctx.error(
                interval.offset, f"the horizon {horizon} must exceed the origin {origin}"
            )
        return origin, horizon

    def _collect(self) -> None:
        for element in self.decl.elements:
            if isinstance(element, ParTypeDecl):
                self._declare(self.par_types, element, W.REDECLARED_PARAMETER_TYPE, "PAR_TYPE")
            elif isinstance(element, CompTypeDecl):
                if element.kind.resource:
                    raise self.ctx.error(
                        element.offset,
                        f"resources are not supported yet: COMP_TYPE {element.kind.value} "
                        f"{element.name} declares a resource, which the planning IR does not "
                        "model; model it as a state variable or remove it",
                    )
                self._declare(self.comp_types, element, W.REDECLARED_TYPE, "COMP_TYPE")
            elif isinstance(element, ComponentDecl):
                self._declare(self.components, element, W.REDECLARED_COMPONENT, "COMPONENT")
            else:
                self.synchronizes.append(element)

    def _declare(self, table: dict[str, Any], element: Any, kind: W, keyword: str) -> None:
        previous = table.get(element.name)
        if previous is not None:
            line, _ = self.ctx.tokens.position(previous.offset)
            self.ctx.warn(
                kind,
                element.name,
                f"{keyword} {element.name} is declared again (first on line {line}); the last "
                "declaration wins, in the first one's place, as in PLATINUm",
                element.offset,
            )
        table[element.name] = element  # an existing key keeps its place, like LinkedHashMap

    def _parameter_type(self, decl: ParTypeDecl) -> ParameterType:
        if decl.kind is ParTypeKind.ENUMERATION:
            return self.ctx.build(
                decl.offset, lambda: EnumerationParameterType(decl.name, decl.values)
            )
        lower, upper = decl.lower, decl.upper
        assert lower is not None and upper is not None
        if lower == math.inf or upper == -math.inf:
            raise self.ctx.error(
                decl.offset, f"PAR_TYPE {decl.name}: the interval must be [lower, upper]"
            )
        return self.ctx.build(
            decl.offset,
            lambda: NumericParameterType(
                decl.name,
                None if math.isinf(lower) else int(lower),
                None if math.isinf(upper) else int(upper),
            ),
        )

    def _role(self, comp: ComponentDecl) -> TimelineRole:
        if len(comp.timelines) != 1:
            raise self.ctx.error(
                comp.offset,
                f"COMPONENT {comp.name} declares {len(comp.timelines)} timelines; the IR holds "
                "exactly one per component: declare one FLEXIBLE timeline",
            )
        return timeline_role(comp.timelines[0].parameters)

    # -- component types ----------------------------------------------------------------------

    def _state_variable(
        self, comp: ComponentDecl, role: TimelineRole, types: dict[str, MappedType]
    ) -> StateVariable:
        found = types.get(comp.type_name)
        if found is None:
            raise self.ctx.error(
                comp.type_offset,
                f"COMPONENT {comp.name} has type {comp.type_name}, which no COMP_TYPE declares; "
                f"use one of {', '.join(self.comp_types) or '(none declared)'}",
            )
        if not found.values:
            raise self.ctx.error(
                comp.type_offset, f"COMP_TYPE {comp.type_name} has no values with a VALUE block"
            )
        return self.ctx.build(
            comp.offset,
            lambda: StateVariable(
                component=comp.name,
                timeline=comp.timelines[0].name,
                role=role,
                values=found.values,
                type_name=comp.type_name,
            ),
        )

    # -- synchronizations ---------------------------------------------------------------------

    def _rules(
        self, sync: SynchronizeDecl, index: dict[str, StateVariable], types: dict[str, MappedType]
    ) -> list[SynchronizationRule]:
        sv = self._component(sync.component, sync.timeline, sync.offset, index)
        names = types[sv.type_name].names
        return [self._rule(sv, names, rule, index, types) for rule in sync.rules]

    def _component(
        self, component: str, timeline: str, offset: int, index: dict[str, StateVariable]
    ) -> StateVariable:
        sv = index.get(component)
        if sv is None:
            raise self.ctx.error(
                offset,
                f"{component}.{timeline} names component {component}, which no COMPONENT "
                "declares; declare it or fix the name",
            )
        if timeline != sv.timeline:
            self.ctx.warn(
                W.TIMELINE_MISMATCH,
                component,
                f"{component}.{timeline}: {component}'s timeline is {sv.timeline}; PLATINUm "
                f"ignores timeline names here, so {sv.timeline} is used",
                offset,
            )
        return sv

    def _value_name(
        self, sv: StateVariable, names: dict[str, str], ddl_name: str, offset: int
    ) -> str:
        if ddl_name in names:
            return names[ddl_name]
        ir_name, contingent = split_value_name(ddl_name)
        hint = ""
        other = ir_name if contingent else "_" + ddl_name
        if other in names:
            hint = f" (did you mean {other}? '_' marks a contingent value and is part of its name)"
        raise self.ctx.error(
            offset,
            f"{sv.component} has no value {ddl_name}{hint}; its values are {', '.join(names)}",
        )

    def _rule(
        self,
        sv: StateVariable,
        names: dict[str, str],
        rule: RuleBlock,
        index: dict[str, StateVariable],
        types: dict[str, MappedType],
    ) -> SynchronizationRule:
        trigger = rule.trigger
        self.ctx.reject_resource(trigger)
        value = self._value_name(sv, names, trigger.name, trigger.offset)
        bindings: list[ParameterConstraint] = []
        trigger_arguments = self.ctx.arguments(trigger, bindings)
        tokens: list[TokenSpec] = []
        for token in rule.tokens:
            if any(t.id == token.id for t in tokens):
                raise self.ctx.error(
                    token.offset,
                    f"token id {token.id} is declared twice in the rule on {sv.component}."
                    f"{trigger.name}; rename one",
                )
            tokens.append(self._token(token, index, types, bindings))
        ids = [t.id for t in tokens]
        relations = []
        for relation in rule.relations:
            for end, offset in (
                (relation.source, relation.offset),
                (relation.target, relation.target_offset),
            ):
                if end is not None and end not in ids:
                    raise self.ctx.error(
                        offset,
                        f"{relation.name} names token {end}, which the rule on {sv.component}."
                        f"{trigger.name} does not declare; declared: {', '.join(ids) or 'none'}",
                    )
            kind = RELATIONS[relation.name.upper()]
            bounds = tuple(
                self.ctx.bounds(r, f"the {kind.value} distance") for r in relation.ranges
            )
            relations.append(
                self.ctx.build(
                    relation.offset,
                    partial(TemporalRelation, kind, relation.source, relation.target, bounds),
                )
            )
        return self.ctx.build(
            rule.offset,
            lambda: SynchronizationRule(
                component=sv.component,
                timeline=sv.timeline,
                value=value,
                tokens=tuple(tokens),
                relations=tuple(relations),
                trigger_arguments=trigger_arguments,
                trigger_markers=self.ctx.markers(trigger.markers, trigger.offset),
                parameter_constraints=tuple(bindings) + constraints(rule.constraints),
            ),
        )

    def _token(
        self,
        token: TokenVar,
        index: dict[str, StateVariable],
        types: dict[str, MappedType],
        bindings: list[ParameterConstraint],
    ) -> TokenSpec:
        if token.at is not None:
            raise self.ctx.error(
                token.offset,
                f"token {token.id}: AT time windows are for problems, not rules; express the "
                "window as a relation with the trigger",
            )
        self.ctx.reject_resource(token.decision)
        sv = self._component(token.component, token.timeline, token.offset, index)
        value = self._value_name(
            sv, types[sv.type_name].names, token.decision.name, token.decision.offset
        )
        return self.ctx.build(
            token.offset,
            lambda: TokenSpec(
                id=token.id,
                component=sv.component,
                timeline=sv.timeline,
                value=value,
                arguments=self.ctx.arguments(token.decision, bindings),
                markers=self.ctx.markers(token.markers, token.offset),
            ),
        )

    def _ordered(self, rules: list[SynchronizationRule]) -> tuple[SynchronizationRule, ...]:
        order = self.comment.get("rule_order")
        if order is None:
            return tuple(rules)
        if sorted(order) != list(range(len(rules))):
            self.ctx.warn(
                W.STALE_METADATA,
                "rule_order",
                f"the @soho-cell rule_order does not fit the {len(rules)} rules of the file; "
                "the rules keep the file's order",
                self.comment_offset,
            )
            return tuple(rules)
        return tuple(rules[k] for k in order)
