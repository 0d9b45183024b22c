"""PDL syntax tree → Problem, resolved against the domain it is for (DDL.md §1.4, PDL)."""

from __future__ import annotations

from functools import partial
from typing import Any

from planner.domain.ddl.context import BuildContext, constraints
from planner.domain.ddl.diagnostics import FormatWarningKind as W
from planner.domain.ddl.names import ddl_value_name, split_value_name
from planner.domain.ddl.parser import RELATIONS
from planner.domain.ddl.syntax import ProblemDecl, TokenVar
from planner.domain.model import (
    Bounds,
    Domain,
    ParameterConstraint,
    Problem,
    ProblemToken,
    ProblemTokenKind,
    StateVariable,
    TemporalRelation,
    TokenMarker,
)


def build_problem(
    decl: ProblemDecl, domain: Domain, comment: dict[str, Any] | None, ctx: BuildContext
) -> Problem:
    """Return the problem `decl` declares for `domain`; `comment` is the `@soho-cell` block."""
    if decl.domain != domain.name:
        ctx.warn(
            W.DOMAIN_NAME_MISMATCH,
            decl.domain,
            f"the problem is for DOMAIN {decl.domain}, but it is read with domain "
            f"{domain.name}; the names are kept as written",
            decl.offset,
        )
    index = {sv.component: sv for sv in domain.state_variables}
    bindings: list[ParameterConstraint] = []
    tokens: list[ProblemToken] = []
    for token in decl.tokens:
        if any(t.id == token.id for t in tokens):
            raise ctx.error(token.offset, f"token id {token.id} is declared twice; rename one")
        tokens.append(_token(token, domain, index, bindings, ctx))
    kinds = {t.id: t.kind for t in tokens}
    relations = []
    for relation in decl.relations:
        assert relation.source is not None  # the parser requires it in problems
        for end, offset in (
            (relation.source, relation.offset),
            (relation.target, relation.target_offset),
        ):
            if end not in kinds:
                raise ctx.error(
                    offset,
                    f"{relation.name} names {end}, which is not a token of the problem; "
                    f"declared: {', '.join(kinds) or 'none'}",
                )
            if kinds[end] is ProblemTokenKind.FACT:
                ctx.warn(
                    W.NON_GOAL_RELATION,
                    end,
                    f"{relation.name} names fact {end}; PLATINUm resolves problem relations "
                    "against goals only and will reject it",
                    offset,
                )
        kind = RELATIONS[relation.name.upper()]
        bounds = tuple(ctx.bounds(r, f"the {kind.value} distance") for r in relation.ranges)
        relations.append(
            ctx.build(
                relation.offset,
                partial(TemporalRelation, kind, relation.source, relation.target, bounds),
            )
        )
    horizon = (comment or {}).get("horizon")
    return ctx.build(
        decl.offset,
        lambda: Problem(
            name=decl.name,
            domain=decl.domain,
            tokens=tuple(tokens),
            relations=tuple(relations),
            parameter_constraints=tuple(bindings) + constraints(decl.constraints),
            horizon=horizon,
        ),
    )


def _token(
    token: TokenVar,
    domain: Domain,
    index: dict[str, StateVariable],
    bindings: list[ParameterConstraint],
    ctx: BuildContext,
) -> ProblemToken:
    markers = ctx.markers(token.markers, token.offset)
    if markers not in ((TokenMarker.FACT,), (TokenMarker.GOAL,)):
        raise ctx.error(
            token.offset,
            f"token {token.id} must be a fact or a goal: write {token.id} <fact> … or "
            f"{token.id} <goal> …",
        )
    kind = ProblemTokenKind.FACT if markers[0] is TokenMarker.FACT else ProblemTokenKind.GOAL
    ctx.reject_resource(token.decision)
    sv = index.get(token.component)
    if sv is None:
        raise ctx.error(
            token.offset,
            f"{token.id} names component {token.component}, which domain {domain.name} does "
            f"not declare; use one of {', '.join(index)}",
        )
    if token.timeline != sv.timeline:
        ctx.warn(
            W.TIMELINE_MISMATCH,
            sv.component,
            f"{token.component}.{token.timeline}: {sv.component}'s timeline is {sv.timeline}; "
            f"PLATINUm ignores timeline names here, so {sv.timeline} is used",
            token.offset,
        )
    value = _value_name(sv, token, ctx)
    if token.at is None:
        window = Bounds(domain.origin, None)
        start, end, duration = window, window, Bounds(1, None)
    else:
        start, end, duration = (
            ctx.bounds(r, f"{token.id}'s {what} window")
            for r, what in zip(token.at, ("start", "end", "duration"), strict=True)
        )
    return ctx.build(
        token.offset,
        lambda: ProblemToken(
            id=token.id,
            kind=kind,
            component=sv.component,
            timeline=sv.timeline,
            value=value,
            start=start,
            end=end,
            duration=duration,
            arguments=ctx.arguments(token.decision, bindings),
        ),
    )


def _value_name(sv: StateVariable, token: TokenVar, ctx: BuildContext) -> str:
    written = token.decision.name
    names = {ddl_value_name(v): v.name for v in sv.values}
    if written in names:
        return names[written]
    ir_name, contingent = split_value_name(written)
    other = ir_name if contingent else "_" + written
    hint = (
        f" (did you mean {other}? '_' marks a contingent value and is part of its name)"
        if other in names
        else ""
    )
    raise ctx.error(
        token.decision.offset,
        f"{sv.component} has no value {written}{hint}; its values are {', '.join(names)}",
    )
