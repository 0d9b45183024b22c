"""Checks on the shape of the task graph, reported exactly like SHACL violations.

They are graph algorithms (cycle detection, sibling tests) that SHACL can only express as one SPARQL
query per focus node, which pySHACL runs slowly; here each is one pass over the reasoned view.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator

import networkx as nx

from soho.model import Severity
from soho.query.view import GraphView, constituents, local_name
from soho.validation.report import Violation
from soho.vocab import DUL, SOHO

#: A function that returns where an IRI is written: (file, line).
Locator = Callable[[str], tuple[str | None, int | None]]


def structural_violations(view: GraphView, locate: Locator) -> Iterator[Violation]:
    """Yield Violations for cycles, misplaced or detached norms and missing instructions."""

    def violation(
        severity: Severity,
        rule: str,
        focus: str,
        message: str,
        hint: str,
        *,
        path: str | None = None,
        value: str | None = None,
    ) -> Violation:
        file, line = locate(focus)
        return Violation(severity, focus, path, rule, message, hint, value, file, line)

    graph = nx.DiGraph()
    for node in view.instances_of_any(
        (SOHO.ProductionTask, SOHO.ProductionMethod, SOHO.ProductionGoal)
    ):
        for child in constituents(view, node):
            graph.add_edge(node, child)
    for cycle in sorted(sorted(c) for c in nx.simple_cycles(graph)):
        yield violation(
            Severity.ERROR,
            "DecompositionAcyclic/Cycle",
            cycle[0],
            "the decomposition is cyclic: " + " → ".join(local_name(n) for n in [*cycle, cycle[0]]),
            "remove the dul:hasConstituent link that leads back to an ancestor",
            path=DUL.hasConstituent,
        )

    for norm in view.instances(SOHO.PrecedenceConstraint):
        parents = view.index.subjects(DUL.isDescribedBy, norm) + view.objects(norm, DUL.describes)
        if not parents:
            yield violation(
                Severity.ERROR,
                "NormAttached/Detached",
                norm,
                "the norm describes no task, so nothing applies it",
                "link the complex task it constrains to it with dul:isDescribedBy",
            )
            continue
        first = view.object(norm, SOHO.isFirstTask)
        second = view.object(norm, SOHO.isSecondTask)
        if first is None or second is None:
            continue  # reported by the PrecedenceTasks shape
        if not any({first, second} <= set(constituents(view, p)) for p in parents):
            yield violation(
                Severity.ERROR,
                "PrecedenceSiblings/NotSiblings",
                norm,
                f"the norm orders {local_name(first)} and {local_name(second)}, which are not "
                f"both constituents of {', '.join(local_name(p) for p in parents)}, the task it "
                "describes",
                "attach the norm (dul:isDescribedBy) to the complex task whose constituents it "
                "orders, or fix isFirstTask/isSecondTask",
                value=first,
            )
    for function in view.instances(SOHO.HumanFunction):
        languages = {
            prop: {(v.language or "").lower().split("-")[0] for v in view.literals(function, prop)}
            for prop in (SOHO.hasPlainInstruction, SOHO.hasExtendedInstruction)
        }
        if not all("en" in found for found in languages.values()):
            yield violation(
                Severity.WARNING,
                "HumanFunctionInstructions/MissingEnglish",
                function,
                "no English plain and extended instructions for this human function",
                'add soho:hasPlainInstruction and soho:hasExtendedInstruction with xml:lang="en" '
                "(the worker interface shows them)",
            )
