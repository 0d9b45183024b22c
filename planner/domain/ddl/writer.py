"""Write the IR as PLATINUm DDL/PDL, laid out like the reference files (tabs, one block each).

One COMP_TYPE per distinct type, one SYNCHRONIZE block per timeline (rules grouped by component
in order of first use), contingent values with the `_` prefix. What DDL cannot say goes into
the leading `// @soho-cell {…}` comment block, which PLATINUm skips and `read_ddl` restores.
"""

from __future__ import annotations

from planner.domain.canonical_json import JsonValue
from planner.domain.ddl.comment_block import format_comment_block
from planner.domain.ddl.names import ROLE_PARAMETER, ddl_value_name, default_controllability
from planner.domain.ddl.writability import check_domain, check_problem
from planner.domain.json_encode import SCHEMA_VERSION, encode_annotations
from planner.domain.model import (
    Annotations,
    Bounds,
    Domain,
    EnumerationParameterType,
    ParameterConstraint,
    Problem,
    ProblemToken,
    StateVariable,
    SynchronizationRule,
    TemporalRelation,
    TimelineRole,
    TokenMarker,
    TokenSpec,
)

_TAB = "\t"


def write_ddl(domain: Domain) -> str:
    """Return `domain` as DDL text; raise DomainFormatError if DDL cannot spell it exactly."""
    check_domain(domain)
    grouped = _grouped_rule_indices(domain.rules)
    comment = _domain_comment(domain, grouped)
    heading = (
        f"Planning domain {domain.name} (PLATINUm DDL v3), written by soho-cell.\n"
        "// PLATINUm skips the @soho-cell block below; it holds what DDL cannot express."
    )
    out = [format_comment_block(comment, heading=heading), f"DOMAIN {domain.name} {{\n"]
    out.append(
        f"\n{_TAB}TEMPORAL_MODULE temporal_module = [{domain.origin}, {domain.horizon}], 100;\n"
    )
    if domain.parameter_types:
        out.append("\n")
        for parameter_type in domain.parameter_types:
            if isinstance(parameter_type, EnumerationParameterType):
                symbols = ", ".join(parameter_type.values)
                out.append(
                    f"{_TAB}PAR_TYPE EnumerationParameterType {parameter_type.name} = "
                    f"{{{symbols}}};\n"
                )
            else:
                lower = "-INF" if parameter_type.lower is None else str(parameter_type.lower)
                upper = "+INF" if parameter_type.upper is None else str(parameter_type.upper)
                out.append(
                    f"{_TAB}PAR_TYPE NumericParameterType {parameter_type.name} = "
                    f"[{lower}, {upper}];\n"
                )
    written: set[str] = set()
    for sv in domain.state_variables:
        if sv.type_name not in written:
            written.add(sv.type_name)
            out.append(_comp_type(sv))
    out.append("\n")
    for sv in domain.state_variables:
        out.append(
            f"{_TAB}COMPONENT {sv.component} {{FLEXIBLE {sv.timeline}"
            f"({ROLE_PARAMETER[sv.role]})}} : {sv.type_name};\n"
        )
    index = {sv.component: sv for sv in domain.state_variables}
    start = 0
    for component, count in _blocks(domain.rules, grouped):
        rules = [domain.rules[k] for k in grouped[start : start + count]]
        start += count
        out.append(_synchronize(index[component], rules, index))
    out.append("}\n")
    return "".join(out)


def write_pdl(problem: Problem, domain: Domain) -> str:
    """Return `problem` as PDL text for `domain`; raise DomainFormatError if PDL cannot say it."""
    check_problem(problem, domain)
    comment: dict[str, JsonValue] = {"schema_version": SCHEMA_VERSION, "horizon": problem.horizon}
    heading = f"Planning problem {problem.name} (PLATINUm PDL), written by soho-cell."
    out = [
        format_comment_block(comment, heading=heading),
        f"PROBLEM {problem.name} (DOMAIN {problem.domain}) {{\n",
    ]
    index = {sv.component: sv for sv in domain.state_variables}
    if problem.tokens:
        out.append("\n")
        out.extend(f"{_TAB}{_problem_token(t, index[t.component])};\n" for t in problem.tokens)
    if problem.relations:
        out.append("\n")
        out.extend(f"{_TAB}{_relation(r)};\n" for r in problem.relations)
    if problem.parameter_constraints:
        out.append("\n")
        out.extend(f"{_TAB}{_constraint(c)};\n" for c in problem.parameter_constraints)
    out.append("}\n")
    return "".join(out)


# -- the @soho-cell block -------------------------------------------------------------------------


def _domain_comment(domain: Domain, grouped: list[int]) -> dict[str, JsonValue]:
    comment: dict[str, JsonValue] = {
        "schema_version": SCHEMA_VERSION,
        "time_unit_seconds": float(domain.time_unit_seconds),
    }
    values: dict[str, JsonValue] = {}
    for type_name, svs in _types(domain).items():
        external = all(sv.role is TimelineRole.EXTERNAL for sv in svs)
        entries: dict[str, JsonValue] = {}
        for value in svs[0].values:
            entry: dict[str, JsonValue] = {}
            default = default_controllability(
                contingent=value.controllability.contingent, external=external
            )
            if value.controllability is not default:
                entry["controllability"] = value.controllability.value
            if value.nominal is not None:
                entry["nominal"] = value.nominal
            if entry:
                entries[value.name] = entry
        if entries:
            values[type_name] = entries
    if values:
        comment["values"] = values
    order = [0] * len(grouped)
    for position, rule_index in enumerate(grouped):
        order[rule_index] = position
    if order != list(range(len(order))):
        rule_order: list[JsonValue] = [*order]
        comment["rule_order"] = rule_order
    if domain.annotations != Annotations():
        comment["annotations"] = encode_annotations(domain.annotations)
    return comment


def _types(domain: Domain) -> dict[str, list[StateVariable]]:
    types: dict[str, list[StateVariable]] = {}
    for sv in domain.state_variables:
        types.setdefault(sv.type_name, []).append(sv)
    return types


def _grouped_rule_indices(rules: tuple[SynchronizationRule, ...]) -> list[int]:
    """Return rule indices grouped by component (first-use order), stable within a group."""
    groups: dict[str, list[int]] = {}
    for k, rule in enumerate(rules):
        groups.setdefault(rule.component, []).append(k)
    return [k for group in groups.values() for k in group]


def _blocks(rules: tuple[SynchronizationRule, ...], grouped: list[int]) -> list[tuple[str, int]]:
    blocks: list[tuple[str, int]] = []
    for k in grouped:
        component = rules[k].component
        if blocks and blocks[-1][0] == component:
            blocks[-1] = (component, blocks[-1][1] + 1)
        else:
            blocks.append((component, 1))
    return blocks


# -- pieces ---------------------------------------------------------------------------------------


def _bounds(bounds: Bounds) -> str:
    return str(bounds)


def _call(name: str, arguments: tuple[str, ...]) -> str:
    return f"{name}({', '.join(arguments)})"


def _constraint(constraint: ParameterConstraint) -> str:
    return f"{constraint.left} {constraint.operator.value} {constraint.right}"


def _markers(markers: tuple[TokenMarker, ...]) -> str:
    return f"<{', '.join(m.value for m in markers)}> " if markers else ""


def _comp_type(sv: StateVariable) -> str:
    names = {v.name: ddl_value_name(v) for v in sv.values}
    signature = ", ".join(_call(names[v.name], v.parameter_types) for v in sv.values)
    out = [f"\n{_TAB}COMP_TYPE SingletonStateVariable {sv.type_name} ({signature}) {{\n"]
    for value in sv.values:
        out.append(
            f"\n{_TAB * 2}VALUE {_call(names[value.name], value.parameter_variables)} "
            f"{_bounds(value.duration)}\n{_TAB * 2}MEETS {{\n"
        )
        out.extend(f"{_TAB * 3}{_call(names[s.value], s.arguments)};\n" for s in value.successors)
        out.extend(f"{_TAB * 3}{_constraint(c)};\n" for c in value.transition_constraints)
        out.append(f"{_TAB * 2}}}\n")
    out.append(f"{_TAB}}}\n")
    return "".join(out)


def _synchronize(
    sv: StateVariable, rules: list[SynchronizationRule], index: dict[str, StateVariable]
) -> str:
    out = [f"\n{_TAB}SYNCHRONIZE {sv.component}.{sv.timeline} {{\n"]
    for rule in rules:
        trigger = ddl_value_name(sv.value(rule.value))
        out.append(
            f"\n{_TAB * 2}VALUE {_markers(rule.trigger_markers)}"
            f"{_call(trigger, rule.trigger_arguments)} {{\n"
        )
        out.extend(f"{_TAB * 3}{_token(t, index[t.component])};\n" for t in rule.tokens)
        out.extend(f"{_TAB * 3}{_relation(r)};\n" for r in rule.relations)
        out.extend(f"{_TAB * 3}{_constraint(c)};\n" for c in rule.parameter_constraints)
        out.append(f"{_TAB * 2}}}\n")
    out.append(f"{_TAB}}}\n")
    return "".join(out)


def _token(token: TokenSpec, sv: StateVariable) -> str:
    value = ddl_value_name(sv.value(token.value))
    return (
        f"{token.id} {_markers(token.markers)}{sv.component}.{sv.timeline}."
        f"{_call(value, token.arguments)}"
    )


def _relation(relation: TemporalRelation) -> str:
    parts = [] if relation.source is None else [relation.source]
    parts.append(relation.kind.value)
    parts.extend(_bounds(b) for b in relation.bounds)
    parts.append(relation.target)
    return " ".join(parts)


def _problem_token(token: ProblemToken, sv: StateVariable) -> str:
    value = ddl_value_name(sv.value(token.value))
    return (
        f"{token.id} <{token.kind.value}> {sv.component}.{sv.timeline}."
        f"{_call(value, token.arguments)} AT {_bounds(token.start)} {_bounds(token.end)} "
        f"{_bounds(token.duration)}"
    )
