"""Small constructors for hand-built test domains (IR only, no files)."""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from planner.domain.model import (
    ANY_DISTANCE,
    Bounds,
    Controllability,
    Domain,
    Problem,
    ProblemToken,
    ProblemTokenKind,
    RelationKind,
    StateVariable,
    Successor,
    SynchronizationRule,
    TemporalRelation,
    TimelineRole,
    TokenMarker,
    TokenSpec,
    Value,
)

AT_LEAST_ONE = Bounds(1, None)
C, PC, U = (
    Controllability.CONTROLLABLE,
    Controllability.PARTIALLY_CONTROLLABLE,
    Controllability.UNCONTROLLABLE,
)


def agent(
    component: str,
    tasks: dict[str, tuple[int, int | None]],
    *,
    controllability: Controllability = C,
    nominal: dict[str, int] | None = None,
    timeline: str = "tasks",
) -> StateVariable:
    """Return a primitive timeline whose tasks alternate with Idle [1, +INF]."""
    nominal = nominal or {}
    idle = Value("Idle", Bounds(1, None), successors=tuple(Successor(t) for t in tasks))
    values = tuple(
        Value(
            name,
            Bounds(lo, hi),
            controllability,
            successors=(Successor("Idle"),),
            nominal=nominal.get(name),
        )
        for name, (lo, hi) in tasks.items()
    )
    return StateVariable(
        component, timeline, TimelineRole.PRIMITIVE, (idle, *values), f"{component}T"
    )


def free_timeline(
    component: str,
    values: dict[str, tuple[int, int | None]],
    *,
    role: TimelineRole = TimelineRole.PRIMITIVE,
    controllability: Controllability = C,
) -> StateVariable:
    """Return a timeline whose values may follow each other in any order (self-loops too)."""
    names = tuple(values)
    return StateVariable(
        component,
        "tl",
        role,
        tuple(
            Value(n, Bounds(lo, hi), controllability, successors=tuple(Successor(m) for m in names))
            for n, (lo, hi) in values.items()
        ),
        f"{component}T",
    )


def position(component: str) -> StateVariable:
    """Return a Free/Busy location timeline, both [1, +INF]."""
    return StateVariable(
        component,
        "state",
        TimelineRole.PRIMITIVE,
        (
            Value("Free", Bounds(1, None), successors=(Successor("Busy"),)),
            Value("Busy", Bounds(1, None), successors=(Successor("Free"),)),
        ),
        "PosT",
    )


def functional(
    component: str, values: Iterable[str], *, duration: Bounds = AT_LEAST_ONE
) -> StateVariable:
    """Return a functional timeline with the given values."""
    return StateVariable(
        component,
        "tl",
        TimelineRole.FUNCTIONAL,
        tuple(Value(v, duration) for v in values),
        f"{component}T",
    )


def spec(token_id: str, sv: StateVariable, value: str, *markers: TokenMarker) -> TokenSpec:
    """Return a rule token variable on `sv`."""
    return TokenSpec(token_id, sv.component, sv.timeline, value, markers=markers)


def rel(
    kind: RelationKind, source: str | None, target: str, *bounds: tuple[int, int | None]
) -> TemporalRelation:
    """Return a relation; bounds default to [0, +INF] for each range the kind takes."""
    ranges = tuple(Bounds(lo, hi) for lo, hi in bounds) or tuple(
        ANY_DISTANCE for _ in range(kind.arity)
    )
    return TemporalRelation(kind, source, target, ranges)


def rule(
    sv: StateVariable,
    value: str,
    tokens: Sequence[TokenSpec],
    relations: Sequence[TemporalRelation],
) -> SynchronizationRule:
    """Return a synchronization rule on `sv`'s `value`."""
    return SynchronizationRule(sv.component, sv.timeline, value, tuple(tokens), tuple(relations))


def goal(token_id: str, sv: StateVariable, value: str, **windows: Bounds) -> ProblemToken:
    """Return a goal token."""
    return ProblemToken(
        token_id, ProblemTokenKind.GOAL, sv.component, sv.timeline, value, **windows
    )  # type: ignore[arg-type]


def fact(token_id: str, sv: StateVariable, value: str, **windows: Bounds) -> ProblemToken:
    """Return a fact token (starting at 0 unless told otherwise)."""
    windows.setdefault("start", Bounds(0, 0))
    return ProblemToken(
        token_id, ProblemTokenKind.FACT, sv.component, sv.timeline, value, **windows
    )  # type: ignore[arg-type]


def build(
    state_variables: Sequence[StateVariable],
    rules: Sequence[SynchronizationRule],
    tokens: Sequence[ProblemToken],
    *,
    horizon: int = 100,
    **domain_fields: object,
) -> tuple[Domain, Problem]:
    """Return a domain and its problem."""
    domain = Domain("T", horizon, tuple(state_variables), tuple(rules), **domain_fields)  # type: ignore[arg-type]
    return domain, Problem("P", "T", tuple(tokens))
