"""IR → JSON values of the canonical form (schema 1.0): fixed key order, declaration order kept.

Every field is written, defaults included, so one domain has exactly one canonical text. Floats
are written as floats even when the IR holds an int, for the same reason.
"""

from __future__ import annotations

from planner.domain.canonical_json import JsonValue
from planner.domain.model import (
    AgentTimeline,
    Annotation,
    Annotations,
    Bounds,
    Domain,
    EnumerationParameterType,
    ParameterConstraint,
    ParameterType,
    Problem,
    ProblemToken,
    RiskEntry,
    StateVariable,
    Successor,
    SynchronizationRule,
    TemporalRelation,
    TokenSpec,
    Value,
    ValueRef,
    WorkerAnnotation,
)

#: The version of the canonical JSON form (and of the `@soho-cell` DDL comment block).
SCHEMA_VERSION = "1.0"


def encode_domain(domain: Domain) -> dict[str, JsonValue]:
    """Return the canonical JSON object of `domain`."""
    return {
        "schema_version": SCHEMA_VERSION,
        "name": domain.name,
        "origin": domain.origin,
        "horizon": domain.horizon,
        "time_unit_seconds": float(domain.time_unit_seconds),
        "parameter_types": [encode_parameter_type(t) for t in domain.parameter_types],
        "state_variables": [_state_variable(sv) for sv in domain.state_variables],
        "rules": [_rule(rule) for rule in domain.rules],
        "annotations": encode_annotations(domain.annotations),
    }


def encode_problem(problem: Problem) -> dict[str, JsonValue]:
    """Return the canonical JSON object of `problem`."""
    return {
        "schema_version": SCHEMA_VERSION,
        "name": problem.name,
        "domain": problem.domain,
        "horizon": problem.horizon,
        "tokens": [_problem_token(t) for t in problem.tokens],
        "relations": [_relation(r) for r in problem.relations],
        "parameter_constraints": [encode_constraint(c) for c in problem.parameter_constraints],
    }


def encode_bounds(bounds: Bounds) -> list[JsonValue]:
    """Return `[lower, upper]`, `null` standing for +INF."""
    return [bounds.lower, bounds.upper]


def encode_constraint(constraint: ParameterConstraint) -> dict[str, JsonValue]:
    """Return a parameter constraint as `{left, operator, right}`."""
    return {
        "left": constraint.left,
        "operator": constraint.operator.value,
        "right": constraint.right,
    }


def encode_parameter_type(parameter_type: ParameterType) -> dict[str, JsonValue]:
    """Return a PAR_TYPE, tagged by `kind`."""
    if isinstance(parameter_type, EnumerationParameterType):
        return {
            "kind": "enumeration",
            "name": parameter_type.name,
            "values": list(parameter_type.values),
        }
    return {
        "kind": "numeric",
        "name": parameter_type.name,
        "lower": parameter_type.lower,
        "upper": parameter_type.upper,
    }


def encode_annotations(annotations: Annotations) -> dict[str, JsonValue]:
    """Return the annotations object (agents, risks, worker, notes)."""
    return {
        "agents": [_agent(a) for a in annotations.agents],
        "risks": [_risk(r) for r in annotations.risks],
        "worker": None if annotations.worker is None else _worker(annotations.worker),
        "notes": [_note(n) for n in annotations.notes],
    }


def _state_variable(sv: StateVariable) -> dict[str, JsonValue]:
    return {
        "component": sv.component,
        "timeline": sv.timeline,
        "role": sv.role.value,
        "type_name": sv.type_name,
        "values": [_value(v) for v in sv.values],
    }


def _value(value: Value) -> dict[str, JsonValue]:
    return {
        "name": value.name,
        "duration": encode_bounds(value.duration),
        "controllability": value.controllability.value,
        "nominal": value.nominal,
        "parameter_types": list(value.parameter_types),
        "parameter_variables": list(value.parameter_variables),
        "successors": [_successor(s) for s in value.successors],
        "transition_constraints": [encode_constraint(c) for c in value.transition_constraints],
    }


def _successor(successor: Successor) -> dict[str, JsonValue]:
    return {"value": successor.value, "arguments": list(successor.arguments)}


def _rule(rule: SynchronizationRule) -> dict[str, JsonValue]:
    return {
        "component": rule.component,
        "timeline": rule.timeline,
        "value": rule.value,
        "trigger_arguments": list(rule.trigger_arguments),
        "trigger_markers": [m.value for m in rule.trigger_markers],
        "tokens": [_token(t) for t in rule.tokens],
        "relations": [_relation(r) for r in rule.relations],
        "parameter_constraints": [encode_constraint(c) for c in rule.parameter_constraints],
    }


def _token(token: TokenSpec) -> dict[str, JsonValue]:
    return {
        "id": token.id,
        "component": token.component,
        "timeline": token.timeline,
        "value": token.value,
        "arguments": list(token.arguments),
        "markers": [m.value for m in token.markers],
    }


def _relation(relation: TemporalRelation) -> dict[str, JsonValue]:
    return {
        "kind": relation.kind.value,
        "source": relation.source,
        "target": relation.target,
        "bounds": [encode_bounds(b) for b in relation.bounds],
    }


def _problem_token(token: ProblemToken) -> dict[str, JsonValue]:
    return {
        "id": token.id,
        "kind": token.kind.value,
        "component": token.component,
        "timeline": token.timeline,
        "value": token.value,
        "arguments": list(token.arguments),
        "start": encode_bounds(token.start),
        "end": encode_bounds(token.end),
        "duration": encode_bounds(token.duration),
    }


def _value_ref(ref: ValueRef) -> dict[str, JsonValue]:
    return {"component": ref.component, "value": ref.value}


def _agent(agent: AgentTimeline) -> dict[str, JsonValue]:
    return {"component": agent.component, "kind": agent.kind.value, "agent": agent.agent}


def _risk(risk: RiskEntry) -> dict[str, JsonValue]:
    return {
        "human": _value_ref(risk.human),
        "robot": _value_ref(risk.robot),
        "risk": float(risk.risk),
    }


def _worker(worker: WorkerAnnotation) -> dict[str, JsonValue]:
    return {
        "iri": worker.iri,
        "name": worker.name,
        "expertise": worker.expertise,
        "uncertainty_index": float(worker.uncertainty_index),
        "handedness": worker.handedness,
        "instruction_detail": worker.instruction_detail,
        "language": worker.language,
    }


def _note(note: Annotation) -> dict[str, JsonValue]:
    return {"key": note.key, "text": note.text}
