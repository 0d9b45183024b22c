"""The syntax tree of a DDL/PDL file, as the parser reads it (before any mapping to the IR).

Every node keeps the character offset where it starts, so the builder can name the line and
column of anything it rejects. Numbers are `int`, or `±math.inf` for `INF`.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

Number = int | float  # an int, or ±math.inf for INF


@dataclass(frozen=True, slots=True)
class Range:
    """`[lower, upper]`."""

    lower: Number
    upper: Number
    offset: int


@dataclass(frozen=True, slots=True)
class ParValue:
    """A decision argument: `?x`, or `?x = 3` / `?x = h1` (an inline binding)."""

    variable: str
    binding: str | None
    offset: int


@dataclass(frozen=True, slots=True)
class Decision:
    """`<markers> name(args)`; `resource` marks REQUIREMENT/PRODUCTION/CONSUMPTION uses."""

    name: str
    markers: tuple[str, ...]
    arguments: tuple[ParValue, ...]
    resource: bool
    offset: int


@dataclass(frozen=True, slots=True)
class Constraint:
    """A parameter constraint with both sides in normal form (see `parser.normal_term`)."""

    left: str
    operator: str
    right: str
    offset: int


class ParTypeKind(StrEnum):
    """The two PAR_TYPE kinds."""

    NUMERIC = "NumericParameterType"
    ENUMERATION = "EnumerationParameterType"


@dataclass(frozen=True, slots=True)
class ParTypeDecl:
    """`PAR_TYPE kind name = [l, u];` or `= {a, b};`."""

    kind: ParTypeKind
    name: str
    lower: Number | None
    upper: Number | None
    values: tuple[str, ...]
    offset: int


@dataclass(frozen=True, slots=True)
class ValueSignature:
    """`name(T1, T2)` in a COMP_TYPE's signature."""

    name: str
    parameter_types: tuple[str, ...]
    offset: int


@dataclass(frozen=True, slots=True)
class ValueBlock:
    """`VALUE decision [l, u] MEETS { successors; constraints; }`."""

    decision: Decision
    duration: Range
    successors: tuple[Decision, ...]
    constraints: tuple[Constraint, ...]
    offset: int


class CompTypeKind(StrEnum):
    """COMP_TYPE kinds of the grammar."""

    SINGLETON = "SingletonStateVariable"
    GROUND = "SimpleGroundStateVariable"
    RENEWABLE = "RenewableResource"
    CONSUMABLE = "ConsumableResource"

    @property
    def resource(self) -> bool:
        """Return whether this is a resource type (not a state variable)."""
        return self in (CompTypeKind.RENEWABLE, CompTypeKind.CONSUMABLE)


@dataclass(frozen=True, slots=True)
class CompTypeDecl:
    """A COMP_TYPE: a state variable type (signature + value blocks) or a resource type."""

    kind: CompTypeKind
    name: str
    signature: tuple[ValueSignature, ...]
    blocks: tuple[ValueBlock, ...]
    capacities: tuple[Number, ...]
    offset: int


@dataclass(frozen=True, slots=True)
class TimelineDecl:
    """`FLEXIBLE name(params)` inside a COMPONENT."""

    keyword: str
    name: str
    parameters: tuple[str, ...]
    offset: int


@dataclass(frozen=True, slots=True)
class ComponentDecl:
    """`COMPONENT name { timelines } : Type;`."""

    name: str
    timelines: tuple[TimelineDecl, ...]
    type_name: str
    type_offset: int
    offset: int


@dataclass(frozen=True, slots=True)
class TokenVar:
    """`id <markers> Component.timeline.decision (AT start end duration)?`."""

    id: str
    markers: tuple[str, ...]
    component: str
    timeline: str
    decision: Decision
    at: tuple[Range, Range, Range] | None
    offset: int


@dataclass(frozen=True, slots=True)
class Relation:
    """`source? KIND ranges target`; `source=None` is the rule's trigger."""

    name: str
    source: str | None
    target: str
    ranges: tuple[Range, ...]
    offset: int
    target_offset: int


@dataclass(frozen=True, slots=True)
class RuleBlock:
    """`VALUE decision { elements }` inside a SYNCHRONIZE block."""

    trigger: Decision
    tokens: tuple[TokenVar, ...]
    relations: tuple[Relation, ...]
    constraints: tuple[Constraint, ...]
    offset: int


@dataclass(frozen=True, slots=True)
class SynchronizeDecl:
    """`SYNCHRONIZE Component.timeline { rules }`."""

    component: str
    timeline: str
    rules: tuple[RuleBlock, ...]
    offset: int


DomainElement = ParTypeDecl | CompTypeDecl | ComponentDecl | SynchronizeDecl


@dataclass(frozen=True, slots=True)
class DomainDecl:
    """`DOMAIN name { TEMPORAL_MODULE …; elements }`."""

    name: str
    temporal_range: Range
    elements: tuple[DomainElement, ...]
    offset: int


@dataclass(frozen=True, slots=True)
class ProblemDecl:
    """`PROBLEM name (DOMAIN d) { tokens; relations; constraints }`."""

    name: str
    domain: str
    tokens: tuple[TokenVar, ...]
    relations: tuple[Relation, ...]
    constraints: tuple[Constraint, ...]
    offset: int


@dataclass(frozen=True, slots=True)
class SourceFile:
    """A whole file: a domain, a problem, or a domain followed by a problem."""

    domain: DomainDecl | None
    problem: ProblemDecl | None
