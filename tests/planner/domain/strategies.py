"""Hypothesis strategies for valid, DDL-writable planning domains and problems.

`domains()` covers every IR feature the formats must carry: all timeline roles, all
controllabilities on every role, types shared by several components, successors with
arguments, parameter types and constraints, rules with markers and relations of every kind
(with the right arity, from the trigger or between tokens), rules interleaved across
components, annotations with arbitrary text. Names include the awkward ones real files use
(hyphens, '@', lower-case relation words). The planner's tests may reuse these strategies.

Strategies are module-level objects and choices among drawn names go through `_pick`:
building a new strategy per draw (`st.sampled_from(names_so_far)`) costs more than the whole
round trip being tested.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TypeVar

from hypothesis import strategies as st

from planner.domain import (
    AgentKind,
    AgentTimeline,
    Annotation,
    Annotations,
    Bounds,
    Controllability,
    Domain,
    EnumerationParameterType,
    NumericParameterType,
    ParameterConstraint,
    ParameterOperator,
    ParameterType,
    Problem,
    ProblemToken,
    ProblemTokenKind,
    RelationKind,
    RiskEntry,
    StateVariable,
    Successor,
    SynchronizationRule,
    TemporalRelation,
    TimelineRole,
    TokenMarker,
    TokenSpec,
    Value,
    ValueRef,
    WorkerAnnotation,
)
from planner.domain.ddl.names import DDL_KEYWORDS

T = TypeVar("T")

_AWKWARD = ("meets", "before", "Idle", "goal", "fact", "primitive", "a-b", "x@y", "p0-p1-1121")
_LETTERS = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
_NAME_CHARS = _LETTERS + "0123456789_-@"
_INDEX = st.integers(0, 63)
_SMALL = st.integers(0, 3)


def _concat(first: str, rest: str) -> str:
    return first + rest


def _word(first: str, rest_size: int) -> st.SearchStrategy[str]:
    return st.builds(_concat, st.sampled_from(first), st.text(_NAME_CHARS, max_size=rest_size))


#: Names that never start with '_' (valid for every IR element, values included).
names = st.one_of(st.sampled_from(_AWKWARD), _word(_LETTERS, 7)).filter(
    lambda n: n not in DDL_KEYWORDS
)
#: Token ids may also start with '_'.
token_ids = st.one_of(names, _word("_", 6).filter(lambda n: len(n) > 1))
#: Parameter variables (`?x`).
variables = st.builds(_concat, st.just("?"), _word(_LETTERS + "_", 5))
_variable_lists = st.lists(variables, max_size=2).map(tuple)
_unique_names = st.lists(names, max_size=4, unique=True)
_markers = st.lists(st.sampled_from(list(TokenMarker)), max_size=2, unique=True).map(tuple)
_text = st.text(max_size=20)
_weights = st.floats(0, 10, allow_nan=False, allow_infinity=False)


def _pick(draw: st.DrawFn, items: Sequence[T]) -> T:
    return items[draw(_INDEX) % len(items)]


def _names(draw: st.DrawFn, *, at_least: int) -> list[str]:
    drawn = draw(_unique_names)
    extra = 0
    while len(drawn) < at_least:
        drawn.append(f"n{extra}-{len(drawn)}")
        extra += 1
    return drawn


@st.composite
def bounds(draw: st.DrawFn) -> Bounds:
    """Return [lower, upper]; upper is None (+INF) about a third of the time."""
    lower = draw(st.integers(0, 50))
    width = draw(st.integers(-30, 60))
    return Bounds(lower, None if width < 0 else lower + width)


def _product(number: int, variable: str) -> str:
    return f"{number}*{variable}"


_products = st.builds(_product, st.integers(-9, 9), variables)
_first_terms = st.one_of(
    variables, st.integers(-100, 100).map(str), st.sampled_from(["+INF", "-INF"]), _products
)
_later_terms = st.one_of(
    variables, st.integers(0, 100).map(str), st.builds(_product, st.integers(0, 9), variables)
)


@st.composite
def constraints(draw: st.DrawFn) -> ParameterConstraint:
    """Return a parameter constraint with both sides in the DDL normal form."""
    left = draw(st.one_of(variables, _products))
    operator = draw(st.sampled_from(list(ParameterOperator)))
    if draw(st.booleans()):
        right = draw(names)
    else:
        terms = [draw(_first_terms)]
        for _ in range(draw(_SMALL)):
            terms.append(f"{_pick(draw, ['+', '-'])} {draw(_later_terms)}")
        right = " ".join(terms)
    return ParameterConstraint(left, operator, right)


_constraint_lists = st.lists(constraints(), max_size=2).map(tuple)


@st.composite
def parameter_types(draw: st.DrawFn) -> tuple[ParameterType, ...]:
    """Return PAR_TYPEs with distinct names."""
    result: list[ParameterType] = []
    for name in draw(_unique_names)[:3]:
        if draw(st.booleans()):
            symbols = tuple(_names(draw, at_least=1))
            result.append(EnumerationParameterType(name, symbols))
        else:
            lower = draw(st.none() | st.integers(-100, 100))
            upper = draw(st.none() | st.integers(0, 1000))
            if lower is not None and upper is not None and upper < lower:
                lower, upper = upper, lower
            result.append(NumericParameterType(name, lower, upper))
    return tuple(result)


@st.composite
def _values(draw: st.DrawFn, type_names: list[str]) -> tuple[Value, ...]:
    value_names = _names(draw, at_least=1)
    values = []
    for name in value_names:
        duration = draw(bounds())
        nominal = None
        if draw(st.booleans()):
            top = duration.lower + 30 if duration.upper is None else duration.upper
            nominal = duration.lower + draw(_INDEX) % (top - duration.lower + 1)
        types: tuple[str, ...] = ()
        if type_names:
            types = tuple(_pick(draw, type_names) for _ in range(draw(_SMALL) % 3))
        variables_: tuple[str, ...] = ()
        if types and draw(st.booleans()):
            variables_ = tuple(draw(variables) for _ in types)
        successor_names = dict.fromkeys(_pick(draw, value_names) for _ in range(draw(_SMALL)))
        successors = tuple(Successor(s, draw(_variable_lists)) for s in successor_names)
        values.append(
            Value(
                name=name,
                duration=duration,
                controllability=draw(st.sampled_from(list(Controllability))),
                successors=successors,
                nominal=nominal,
                parameter_types=types,
                parameter_variables=variables_,
                transition_constraints=draw(_constraint_lists),
            )
        )
    return tuple(values)


@st.composite
def _state_variables(draw: st.DrawFn, type_names: list[str]) -> tuple[StateVariable, ...]:
    types = [(type_name, draw(_values(type_names))) for type_name in _names(draw, at_least=1)[:3]]
    result = []
    for component in _names(draw, at_least=1):
        type_name, values = _pick(draw, types)
        result.append(
            StateVariable(
                component=component,
                timeline=draw(names),
                role=draw(st.sampled_from(list(TimelineRole))),
                values=values,
                type_name=type_name,
            )
        )
    return tuple(result)


@st.composite
def relations(draw: st.DrawFn, ids: list[str], *, from_trigger: bool) -> TemporalRelation:
    """Return a relation of any kind between `ids` (or from the trigger), with its arity."""
    kind = draw(st.sampled_from(list(RelationKind)))
    source = None if from_trigger and draw(st.booleans()) else _pick(draw, ids)
    ranges = tuple(draw(bounds()) for _ in range(kind.arity))
    return TemporalRelation(kind, source, _pick(draw, ids), ranges)


@st.composite
def _rules(draw: st.DrawFn, svs: tuple[StateVariable, ...]) -> tuple[SynchronizationRule, ...]:
    rules = []
    for _ in range(draw(st.integers(0, 5))):
        sv = _pick(draw, svs)
        ids = draw(st.lists(token_ids, max_size=3, unique=True))
        tokens = []
        for token_id in ids:
            target = _pick(draw, svs)
            tokens.append(
                TokenSpec(
                    id=token_id,
                    component=target.component,
                    timeline=target.timeline,
                    value=_pick(draw, target.values).name,
                    arguments=draw(_variable_lists),
                    markers=draw(_markers),
                )
            )
        count = draw(_SMALL) if ids else 0
        rules.append(
            SynchronizationRule(
                component=sv.component,
                timeline=sv.timeline,
                value=_pick(draw, sv.values).name,
                tokens=tuple(tokens),
                relations=tuple(draw(relations(ids, from_trigger=True)) for _ in range(count)),
                trigger_arguments=draw(_variable_lists),
                trigger_markers=draw(_markers),
                parameter_constraints=draw(_constraint_lists),
            )
        )
    return tuple(rules)


_workers = st.builds(
    WorkerAnnotation,
    iri=_text,
    name=_text,
    expertise=st.sampled_from(["novice", "intermediate", "expert"]),
    uncertainty_index=st.sampled_from([0.8, 0.5, 0.2]) | _weights,
    handedness=st.sampled_from(["right", "left"]),
    instruction_detail=st.sampled_from(["plain", "extended"]),
    language=st.sampled_from(["en", "it", "de"]),
)


@st.composite
def annotations(draw: st.DrawFn, svs: tuple[StateVariable, ...]) -> Annotations:
    """Return annotations naming the domain's components, with arbitrary free text."""
    components = [sv.component for sv in svs]

    def ref() -> ValueRef:
        return ValueRef(_pick(draw, components), draw(names))

    return Annotations(
        agents=tuple(
            AgentTimeline(
                _pick(draw, components), draw(st.sampled_from(list(AgentKind))), draw(_text)
            )
            for _ in range(draw(_SMALL) % 3)
        ),
        risks=tuple(RiskEntry(ref(), ref(), draw(_weights)) for _ in range(draw(_SMALL) % 3)),
        worker=draw(st.none() | _workers),
        notes=tuple(Annotation(draw(_text), draw(_text)) for _ in range(draw(_SMALL) % 3)),
    )


@st.composite
def domains(draw: st.DrawFn) -> Domain:
    """Return a valid domain that DDL can spell exactly."""
    par_types = draw(parameter_types())
    svs = draw(_state_variables([t.name for t in par_types]))
    origin = draw(st.integers(0, 10))
    return Domain(
        name=draw(names),
        horizon=draw(st.integers(origin + 1, origin + 5000)),
        state_variables=svs,
        rules=draw(_rules(svs)),
        parameter_types=par_types,
        annotations=draw(st.just(Annotations()) | annotations(svs)),
        origin=origin,
        time_unit_seconds=draw(st.just(1.0) | st.floats(1e-3, 1e3)),
    )


@st.composite
def problems(draw: st.DrawFn, domain: Domain) -> Problem:
    """Return a valid problem over `domain`'s state variables."""
    ids = draw(st.lists(token_ids, max_size=4, unique=True))
    tokens = []
    for token_id in ids:
        sv = _pick(draw, domain.state_variables)
        tokens.append(
            ProblemToken(
                id=token_id,
                kind=draw(st.sampled_from(list(ProblemTokenKind))),
                component=sv.component,
                timeline=sv.timeline,
                value=_pick(draw, sv.values).name,
                start=draw(bounds()),
                end=draw(bounds()),
                duration=draw(bounds()),
                arguments=draw(_variable_lists),
            )
        )
    count = draw(_SMALL) if ids else 0
    return Problem(
        name=draw(names),
        domain=domain.name,
        tokens=tuple(tokens),
        relations=tuple(draw(relations(ids, from_trigger=False)) for _ in range(count)),
        parameter_constraints=draw(_constraint_lists),
        horizon=draw(st.none() | st.integers(1, 10_000)),
    )


@st.composite
def domains_and_problems(draw: st.DrawFn) -> tuple[Domain, Problem]:
    """Return a domain and a problem over it."""
    domain = draw(domains())
    return domain, draw(problems(domain))
