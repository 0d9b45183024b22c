"""Closed-world validation of a reasoned knowledge base with SHACL shapes (pySHACL)."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import rdflib
from rdflib.namespace import SH

from soho.formats import line_of_iri
from soho.model import Severity
from soho.query.view import GraphView, local_name
from soho.sources import SourceSet
from soho.validation.report import ValidationReport, Violation
from soho.validation.structure import structural_violations

HINT = rdflib.Namespace("https://soho-cell.org/shapes/hint#")


def shapes_graph() -> rdflib.Graph:
    """Return the bundled SHACL shapes."""
    graph = rdflib.Graph()
    text = resources.files("soho.validation").joinpath("shapes.ttl").read_text(encoding="utf-8")
    graph.parse(data=text, format="turtle")
    return graph


_SEVERITY = {SH.Violation: Severity.ERROR, SH.Warning: Severity.WARNING, SH.Info: Severity.INFO}


def validate_graph(
    data: rdflib.Graph, sources: SourceSet, view: GraphView | None = None
) -> ValidationReport:
    """Validate a reasoned data graph; locate each violation in the source files where possible.

    With the graph's `view`, the structural checks of `structure.py` run too.
    """
    import pyshacl

    shapes = shapes_graph()
    _, results, _ = pyshacl.validate(
        data,
        shacl_graph=shapes,
        inference="none",
        advanced=True,
        allow_warnings=True,
        abort_on_first=False,
    )
    assert isinstance(results, rdflib.Graph)
    violations = []
    for result in results.subjects(rdflib.RDF.type, SH.ValidationResult):
        violations.append(_violation(results, shapes, result, sources))
    if view is not None:
        violations.extend(structural_violations(view, lambda iri: _locate(iri, sources)))
    violations.sort(
        key=lambda v: (v.severity is not Severity.ERROR, v.file or "", v.line or 0, v.focus, v.rule)
    )
    return ValidationReport(tuple(dict.fromkeys(violations)))


def _violation(
    results: rdflib.Graph, shapes: rdflib.Graph, result: rdflib.term.Node, sources: SourceSet
) -> Violation:
    focus = str(results.value(result, SH.focusNode))
    path = results.value(result, SH.resultPath)
    component = results.value(result, SH.sourceConstraintComponent)
    shape = results.value(result, SH.sourceShape)
    severity_node = results.value(result, SH.resultSeverity)
    severity = (
        _SEVERITY.get(severity_node, Severity.ERROR)
        if isinstance(severity_node, rdflib.URIRef)
        else Severity.ERROR
    )
    value = results.value(result, SH.value)
    message = str(results.value(result, SH.resultMessage) or "")
    hint = _hint(shapes, shape)
    constraint = local_name(str(component)).removesuffix("ConstraintComponent")
    rule = f"{_shape_name(shapes, shape)}/{constraint}"
    file, line = _locate(focus, sources)
    return Violation(
        severity=severity,
        focus=focus,
        path=str(path) if isinstance(path, rdflib.URIRef) else None,
        rule=rule,
        message=message,
        hint=hint,
        value=None if value is None else str(value),
        file=file,
        line=line,
    )


def _hint(shapes: rdflib.Graph, shape: rdflib.term.Node | None) -> str:
    if shape is None:
        return ""
    direct = shapes.value(shape, HINT.fix)
    if direct is not None:
        return str(direct)
    for sparql in shapes.objects(shape, SH.sparql):
        found = shapes.value(sparql, HINT.fix)
        if found is not None:
            return str(found)
    return ""


def _shape_name(shapes: rdflib.Graph, shape: rdflib.term.Node | None) -> str:
    if isinstance(shape, rdflib.URIRef):
        return local_name(str(shape))
    if shape is not None:
        for parent in shapes.subjects(SH.property, shape):
            if isinstance(parent, rdflib.URIRef):
                return local_name(str(parent))
    return "shape"


def _locate(iri: str, sources: SourceSet) -> tuple[str | None, int | None]:
    for source in sources.sources:
        line = line_of_iri(source.text, iri)
        if line is not None:
            return str(source.path), line
    return None, None


def format_location(file: str | None, line: int | None) -> str:
    """Return "file:line" (or what is known of it) for messages."""
    if file is None:
        return ""
    return f"{Path(file).name}:{line}" if line else Path(file).name
