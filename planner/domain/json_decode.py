"""Schema-valid JSON values → IR, with every IR validation failure pinned to its JSON path.

The input has already passed the committed schema, so shapes and types are right here; what
remains are the IR's own rules (bounds order, references between elements, duplicates), which
are checked where the element is built so the error names its path.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

from planner.domain.errors import DomainError, DomainFormatError
from planner.domain.json_schema import json_path
from planner.domain.model import (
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

T = TypeVar("T")
Parts = tuple[str | int, ...]
Json = Any  # a schema-valid JSON value; its shape is guaranteed by the schema, not by the type


class _Decoder:
    def __init__(self, source: Path | str | None, root: str) -> None:
        self.source = source
        self.root = root

    def fail(self, path: Parts, message: str) -> DomainFormatError:
        return DomainFormatError(
            message, path=self.source, json_path=json_path(path, root=self.root)
        )

    def build(self, path: Parts, factory: Callable[[], T]) -> T:
        try:
            return factory()
        except DomainFormatError:
            raise
        except DomainError as error:
            raise self.fail(path, str(error)) from None

    def bounds(self, data: Json, path: Parts) -> Bounds:
        return self.build(path, lambda: Bounds(data[0], data[1]))

    def constraints(self, data: Json, path: Parts) -> tuple[ParameterConstraint, ...]:
        return tuple(
            ParameterConstraint(c["left"], ParameterOperator(c["operator"]), c["right"])
            for c in data
        )

    def relations(self, data: Json, path: Parts) -> tuple[TemporalRelation, ...]:
        return tuple(self.relation(r, (*path, i)) for i, r in enumerate(data))

    def relation(self, data: Json, path: Parts) -> TemporalRelation:
        bounds = tuple(
            self.bounds(b, (*path, "bounds", j)) for j, b in enumerate(data.get("bounds", []))
        )
        return self.build(
            path,
            lambda: TemporalRelation(
                RelationKind(data["kind"]), data.get("source"), data["target"], bounds
            ),
        )


class DomainDecoder(_Decoder):
    """Build a Domain (or its annotations) from schema-valid JSON values."""

    def domain(self, data: Json) -> Domain:
        """Return the domain of a schema-valid domain document."""
        parameter_types = tuple(
            self.parameter_type(t, ("parameter_types", i))
            for i, t in enumerate(data.get("parameter_types", []))
        )
        state_variables = tuple(
            self.state_variable(sv, ("state_variables", i))
            for i, sv in enumerate(data["state_variables"])
        )
        self._check_components(state_variables)
        index = {sv.component: sv for sv in state_variables}
        rules = tuple(
            self.rule(r, ("rules", i), index) for i, r in enumerate(data.get("rules", []))
        )
        annotations = self.annotations(data.get("annotations", {}), ("annotations",))
        return self.build(
            (),
            lambda: Domain(
                name=data["name"],
                horizon=data["horizon"],
                state_variables=state_variables,
                rules=rules,
                parameter_types=parameter_types,
                annotations=annotations,
                origin=data.get("origin", 0),
                time_unit_seconds=float(data.get("time_unit_seconds", 1.0)),
            ),
        )

    def parameter_type(self, data: Json, path: Parts) -> ParameterType:
        """Return a PAR_TYPE."""
        if data["kind"] == "enumeration":
            return self.build(
                path, lambda: EnumerationParameterType(data["name"], tuple(data["values"]))
            )
        return self.build(
            path,
            lambda: NumericParameterType(data["name"], data.get("lower"), data.get("upper")),
        )

    def state_variable(self, data: Json, path: Parts) -> StateVariable:
        """Return a state variable with its values."""
        values = tuple(self.value(v, (*path, "values", i)) for i, v in enumerate(data["values"]))
        names = [v.name for v in values]
        for i, name in enumerate(names):
            if name in names[:i]:
                raise self.fail(
                    (*path, "values", i, "name"),
                    f"value {name!r} is declared twice in {data['component']}; remove one",
                )
        for i, value in enumerate(values):
            for j, successor in enumerate(value.successors):
                if successor.value not in names:
                    raise self.fail(
                        (*path, "values", i, "successors", j, "value"),
                        f"successor {successor.value!r} of {value.name!r} is not a value of "
                        f"{data['component']}; use one of {', '.join(names)}",
                    )
        return self.build(
            path,
            lambda: StateVariable(
                component=data["component"],
                timeline=data["timeline"],
                role=TimelineRole(data["role"]),
                values=values,
                type_name=data["type_name"],
            ),
        )

    def value(self, data: Json, path: Parts) -> Value:
        """Return a value with its duration, controllability and successors."""
        return self.build(
            path,
            lambda: Value(
                name=data["name"],
                duration=self.bounds(data["duration"], (*path, "duration")),
                controllability=Controllability(data.get("controllability", "c")),
                successors=tuple(
                    Successor(s["value"], tuple(s.get("arguments", [])))
                    for s in data.get("successors", [])
                ),
                nominal=data.get("nominal"),
                parameter_types=tuple(data.get("parameter_types", [])),
                parameter_variables=tuple(data.get("parameter_variables", [])),
                transition_constraints=self.constraints(
                    data.get("transition_constraints", []), (*path, "transition_constraints")
                ),
            ),
        )

    def _check_components(self, state_variables: tuple[StateVariable, ...]) -> None:
        by_type: dict[str, StateVariable] = {}
        for i, sv in enumerate(state_variables):
            if any(other.component == sv.component for other in state_variables[:i]):
                raise self.fail(
                    ("state_variables", i, "component"),
                    f"component {sv.component!r} is declared twice; rename or remove one",
                )
            other = by_type.setdefault(sv.type_name, sv)
            if other.values != sv.values:
                raise self.fail(
                    ("state_variables", i, "values"),
                    f"component {sv.component} has type {sv.type_name} like {other.component} "
                    "but different values; give it its own type_name or the same values",
                )

    def rule(self, data: Json, path: Parts, index: dict[str, StateVariable]) -> SynchronizationRule:
        """Return a synchronization rule whose references are checked against `index`."""
        self._check_reference(index, data, path, "trigger")
        tokens = []
        for i, t in enumerate(data["tokens"]):
            self._check_reference(index, t, (*path, "tokens", i), f"token {t['id']}")
            tokens.append(
                TokenSpec(
                    id=t["id"],
                    component=t["component"],
                    timeline=t["timeline"],
                    value=t["value"],
                    arguments=tuple(t.get("arguments", [])),
                    markers=tuple(TokenMarker(m) for m in t.get("markers", [])),
                )
            )
        relations = self.relations(data["relations"], (*path, "relations"))
        ids = [t.id for t in tokens]
        for i, relation in enumerate(relations):
            for end in ("source", "target"):
                token_id = getattr(relation, end)
                if token_id is not None and token_id not in ids:
                    raise self.fail(
                        (*path, "relations", i, end),
                        f"token {token_id!r} is not declared in this rule; declare it in "
                        f"tokens or use one of {ids}",
                    )
        return self.build(
            path,
            lambda: SynchronizationRule(
                component=data["component"],
                timeline=data["timeline"],
                value=data["value"],
                tokens=tuple(tokens),
                relations=relations,
                trigger_arguments=tuple(data.get("trigger_arguments", [])),
                trigger_markers=tuple(TokenMarker(m) for m in data.get("trigger_markers", [])),
                parameter_constraints=self.constraints(
                    data.get("parameter_constraints", []), (*path, "parameter_constraints")
                ),
            ),
        )

    def _check_reference(
        self, index: dict[str, StateVariable], data: Json, path: Parts, what: str
    ) -> None:
        sv = index.get(data["component"])
        if sv is None:
            raise self.fail(
                (*path, "component"),
                f"the {what} names component {data['component']!r}, which no state variable "
                f"declares; use one of {', '.join(index)}",
            )
        if sv.timeline != data["timeline"]:
            raise self.fail(
                (*path, "timeline"),
                f"the {what} names timeline {data['timeline']!r}, but {sv.component}'s "
                f"timeline is {sv.timeline!r}",
            )
        if not sv.has_value(data["value"]):
            raise self.fail(
                (*path, "value"),
                f"the {what} names value {data['value']!r}, which {sv.component} does not "
                f"have; use one of {', '.join(v.name for v in sv.values)}",
            )

    def annotations(self, data: Json, path: Parts) -> Annotations:
        """Return the annotations object."""
        worker = data.get("worker")
        return Annotations(
            agents=tuple(
                AgentTimeline(a["component"], AgentKind(a["kind"]), a["agent"])
                for a in data.get("agents", [])
            ),
            risks=tuple(
                self.risk(r, (*path, "risks", i)) for i, r in enumerate(data.get("risks", []))
            ),
            worker=None
            if worker is None
            else self.build(
                (*path, "worker"),
                lambda: WorkerAnnotation(
                    iri=worker["iri"],
                    name=worker["name"],
                    expertise=worker["expertise"],
                    uncertainty_index=float(worker["uncertainty_index"]),
                    handedness=worker.get("handedness", "right"),
                    instruction_detail=worker.get("instruction_detail", "plain"),
                    language=worker.get("language", "en"),
                ),
            ),
            notes=tuple(Annotation(n["key"], n["text"]) for n in data.get("notes", [])),
        )

    def risk(self, data: Json, path: Parts) -> RiskEntry:
        """Return a risk entry."""
        return self.build(
            path,
            lambda: RiskEntry(
                ValueRef(data["human"]["component"], data["human"]["value"]),
                ValueRef(data["robot"]["component"], data["robot"]["value"]),
                float(data["risk"]),
            ),
        )


class ProblemDecoder(_Decoder):
    """Build a Problem from schema-valid JSON values."""

    def problem(self, data: Json) -> Problem:
        """Return the problem of a schema-valid problem document."""
        tokens = tuple(self.token(t, ("tokens", i)) for i, t in enumerate(data["tokens"]))
        ids = [t.id for t in tokens]
        for i, token_id in enumerate(ids):
            if token_id in ids[:i]:
                raise self.fail(
                    ("tokens", i, "id"), f"token id {token_id!r} is used twice; rename one"
                )
        relations = self.relations(data.get("relations", []), ("relations",))
        for i, relation in enumerate(relations):
            for end in ("source", "target"):
                if getattr(relation, end) not in ids:
                    raise self.fail(
                        ("relations", i, end),
                        f"{getattr(relation, end)!r} is not a token of the problem; use one "
                        f"of {ids}",
                    )
        return self.build(
            (),
            lambda: Problem(
                name=data["name"],
                domain=data["domain"],
                tokens=tokens,
                relations=relations,
                parameter_constraints=self.constraints(
                    data.get("parameter_constraints", []), ("parameter_constraints",)
                ),
                horizon=data.get("horizon"),
            ),
        )

    def token(self, data: Json, path: Parts) -> ProblemToken:
        """Return a fact or goal."""
        start = self.bounds(data.get("start", [0, None]), (*path, "start"))
        end = self.bounds(data.get("end", [0, None]), (*path, "end"))
        duration = self.bounds(data.get("duration", [1, None]), (*path, "duration"))
        return self.build(
            path,
            lambda: ProblemToken(
                id=data["id"],
                kind=ProblemTokenKind(data["kind"]),
                component=data["component"],
                timeline=data["timeline"],
                value=data["value"],
                start=start,
                end=end,
                duration=duration,
                arguments=tuple(data.get("arguments", [])),
            ),
        )
