"""A reference implementation of the rules R1–R3 of docs/ontology.md over an asserted rdflib graph.

The package executes these rules itself; the tests use this small version to check that the case
study is consistent once they have run, and that every function has a performer.
"""

from __future__ import annotations

import rdflib
from rdflib.namespace import RDF, RDFS

from tests.ontologies.conftest import DUL, SOHO

_RANK: dict[rdflib.term.Node | None, int] = {SOHO.novice: 0, SOHO.intermediate: 1, SOHO.expert: 2}


class _Kinds:
    """Which SOHO classes each node belongs to, through asserted types and the subclass closure."""

    def __init__(self, graph: rdflib.Graph) -> None:
        self._graph = graph
        self._supers: dict[rdflib.term.Node, set[rdflib.term.Node | None]] = {}

    def is_a(self, node: rdflib.term.Node, cls: rdflib.URIRef) -> bool:
        for kind in self._graph.objects(node, RDF.type):
            if kind not in self._supers:
                self._supers[kind] = set(self._graph.transitive_objects(kind, RDFS.subClassOf))
            if cls in self._supers[kind]:
                return True
        return False


def apply_rules(graph: rdflib.Graph, *, check_kinds: bool = True) -> rdflib.Graph:
    """Return a copy of `graph` with canPerform/canBePerformedBy, hasTarget, canBeAssignedTo added.

    With `check_kinds=False`, R1 ignores function and agent kinds and expertise (SOHO's rule S1).
    """
    out = rdflib.Graph()
    for triple in graph:
        out.add(triple)
    kinds = _Kinds(graph)
    typed = set(graph.subjects(RDF.type, None))
    agents = {a for a in typed if kinds.is_a(a, SOHO.AutonomousAgent)}
    functions = {f for f in typed if kinds.is_a(f, SOHO.Function)}
    for function in functions:
        needed = set(graph.objects(function, SOHO.requiresCapability))
        if not needed:
            continue
        human_function = kinds.is_a(function, SOHO.HumanFunction)
        robot_function = kinds.is_a(function, SOHO.RobotFunction)
        minimum = graph.value(function, SOHO.requiresExpertiseLevel)
        for agent in agents:
            if not needed <= set(graph.objects(agent, SOHO.hasCapability)):
                continue
            if check_kinds:
                human = kinds.is_a(agent, SOHO.Human)
                if (human_function and not human) or (
                    robot_function and not kinds.is_a(agent, SOHO.Cobot)
                ):
                    continue
                if minimum is not None:
                    level = graph.value(agent, SOHO.hasExpertiseLevel)
                    if _RANK.get(level, -1) < _RANK.get(minimum, 99):
                        continue
            out.add((agent, SOHO.canPerform, function))
            out.add((function, SOHO.canBePerformedBy, agent))
    for task in {t for t in typed if kinds.is_a(t, SOHO.SimpleTask)}:
        parts = set(graph.objects(task, DUL.hasConstituent))
        task_functions = parts & functions
        objects = {p for p in parts - task_functions if kinds.is_a(p, SOHO.ProductionObject)}
        for function in task_functions:
            for obj in objects:
                out.add((function, SOHO.hasTarget, obj))
            for agent in out.objects(function, SOHO.canBePerformedBy):
                out.add((task, SOHO.canBeAssignedTo, agent))
    return out
