"""Domain annotations: the agents' timelines, the human–robot risk table, the worker's profile
and the instruction key (function IRI) of every worker value."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import soho
from compiler.assignment import AgentLine
from compiler.options import RiskModel
from compiler.prepared import Prepared
from planner.domain import (
    AgentKind,
    AgentTimeline,
    Annotation,
    Annotations,
    RiskEntry,
    WorkerAnnotation,
)

Iri = str
INSTRUCTION_KEY = "instruction:"


def build_annotations(
    *,
    prepared: Prepared,
    worker: soho.WorkerProfile,
    omega: float,  # the worker's ω (the mean of the ω used when the level is unknown)
    agents: Sequence[AgentLine],
    values: Mapping[Iri, Mapping[Iri, str]],  # agent → function → value name
    model: RiskModel,
) -> Annotations:
    """Return the annotations of a compiled domain."""
    timelines = tuple(
        AgentTimeline(
            a.component,
            AgentKind.HUMAN if a.kind is soho.AgentKind.HUMAN else AgentKind.ROBOT,
            a.iri,
        )
        for a in agents
    )
    humans = [a for a in agents if a.kind is soho.AgentKind.HUMAN]
    robots = [a for a in agents if a.kind is soho.AgentKind.ROBOT]
    risks: list[RiskEntry] = []
    # Risk depends only on the two functions' locations: group robot values by them.
    groups: list[tuple[str, tuple[Iri, ...], tuple[str, ...]]] = []
    for robot in robots:
        by_place: dict[tuple[Iri, ...], list[str]] = {}
        for f, v in sorted(values[robot.iri].items(), key=_by_value):
            by_place.setdefault(prepared.locations(f), []).append(v)
        groups.extend((robot.component, place, tuple(names)) for place, names in by_place.items())
    by_location: dict[Iri, list[int]] = {}
    for index, (_, place, _) in enumerate(groups):
        for location in place:
            by_location.setdefault(location, []).append(index)
    for human in humans:
        for f_human, v_human in sorted(values[human.iri].items(), key=_by_value):
            # only robot values at or near the human value's locations can carry a risk
            candidates = sorted(
                {
                    index
                    for location in prepared.locations(f_human)
                    for close in prepared.near(location, model.radius_m)
                    for index in by_location.get(close, ())
                }
            )
            robot_side = tuple(groups[i] for i in candidates)
            risks.extend(prepared.risk_row(human.component, f_human, v_human, robot_side, model))
    prefs = worker.preferences
    profile = WorkerAnnotation(
        iri=worker.iri,
        name=worker.name,
        expertise=worker.expertise.value if worker.expertise else "unknown",
        uncertainty_index=omega,
        handedness=prefs.handedness.value,
        instruction_detail=prefs.instruction_detail.value,
        language=prefs.language,
    )
    notes = tuple(
        Annotation(f"{INSTRUCTION_KEY}{value}", function)
        for human in humans
        for function, value in sorted(values[human.iri].items(), key=_by_value)
    )
    return Annotations(agents=timelines, risks=tuple(risks), worker=profile, notes=notes)


def _by_value(item: tuple[Iri, str]) -> str:
    return item[1]
