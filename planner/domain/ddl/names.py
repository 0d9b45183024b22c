"""How IR names, roles and controllability are spelled in DDL, shared by reader and writer.

Keeping the reader's defaults and the writer's encoding in one place is what makes
IR → DDL → IR lossless: the writer records in the `@soho-cell` block exactly what differs from
what the reader would infer.
"""

from __future__ import annotations

from planner.domain.model import Controllability, RelationKind, TimelineRole, Value

#: DDL marks values with contingent durations by this prefix (PLATINUm: `!startsWith("_")`).
CONTINGENT_PREFIX = "_"

#: Literal tokens of PLATINUm's ANTLR grammar (ddl3.g); its lexer will not read them as names,
#: so the writer refuses them as names (our reader, which reads keywords in context, would not).
DDL_KEYWORDS = frozenset(
    {
        "DOMAIN",
        "TEMPORAL_MODULE",
        "PAR_TYPE",
        "NumericParameterType",
        "EnumerationParameterType",
        "COMP_TYPE",
        "SingletonStateVariable",
        "SimpleGroundStateVariable",
        "RenewableResource",
        "ConsumableResource",
        "VALUE",
        "COMPONENT",
        "FLEXIBLE",
        "BOUNDED",
        "ESTA_LIGHT",
        "ESTA_LIGHT_MAX_CONSUMPTION",
        "SYNCHRONIZE",
        "REQUIREMENT",
        "PRODUCTION",
        "CONSUMPTION",
        "AT",
        "INF",
        "PROBLEM",
        "c",
        "u",
        *(kind.value for kind in RelationKind),
    }
)

#: Timeline parameter written for each role; the reader maps the first two back, the rest to
#: PRIMITIVE, as PLATINUm's `addStateVariable` does.
ROLE_PARAMETER = {
    TimelineRole.EXTERNAL: "uncontrollable",
    TimelineRole.FUNCTIONAL: "functional",
    TimelineRole.PRIMITIVE: "primitive",
}


def ddl_value_name(value: Value) -> str:
    """Return the value's DDL name: `_name` when its duration is contingent."""
    prefix = CONTINGENT_PREFIX if value.controllability.contingent else ""
    return prefix + value.name


def split_value_name(ddl_name: str) -> tuple[str, bool]:
    """Return (IR name, contingent) of a DDL value name: one leading `_` marks contingency."""
    if ddl_name.startswith(CONTINGENT_PREFIX):
        return ddl_name[len(CONTINGENT_PREFIX) :], True
    return ddl_name, False


def timeline_role(parameters: tuple[str, ...]) -> TimelineRole:
    """Return the role PLATINUm gives a timeline with these parameters."""
    if "uncontrollable" in parameters:
        return TimelineRole.EXTERNAL
    if "functional" in parameters:
        return TimelineRole.FUNCTIONAL
    return TimelineRole.PRIMITIVE


def default_controllability(*, contingent: bool, external: bool) -> Controllability:
    """Return how the reader reads a value when the `@soho-cell` block says nothing.

    PLATINUm's executive dispatches the start of `_` values and observes their end
    (PARTIALLY_CONTROLLABLE) and observes everything on external timelines (UNCONTROLLABLE).
    `external` means every component of the value's type is external.
    """
    if external:
        return Controllability.UNCONTROLLABLE
    if contingent:
        return Controllability.PARTIALLY_CONTROLLABLE
    return Controllability.CONTROLLABLE
