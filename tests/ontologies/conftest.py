"""Shared helpers for the ontology tests: paths, fresh owlready2 worlds, a HermiT check."""

from __future__ import annotations

import shutil
from collections.abc import Iterable
from pathlib import Path

import owlready2
import pytest
import rdflib

from tests.conftest import ONTOLOGIES

SOHO = rdflib.Namespace("http://pst.istc.cnr.it/ontologies/2019/01/soho#")
DUL = rdflib.Namespace("http://www.loa-cnr.it/ontologies/DUL.owl#")
LUS = rdflib.Namespace("https://soho-cell.org/ontologies/lus_cell#")
# A plain namespace: rdflib's closed XSD namespace warns when pytest inspects module globals.
XSD = rdflib.Namespace("http://www.w3.org/2001/XMLSchema#")
TBOX_IRI = "https://soho-cell.org/ontologies/soho"
CELL_IRI = "https://soho-cell.org/ontologies/lus_cell"
TBOX = ONTOLOGIES / "soho.owl"
CELL = ONTOLOGIES / "lus_cell.owl"

needs_java = pytest.mark.skipif(shutil.which("java") is None, reason="no Java runtime for HermiT")


def parse(*paths: Path) -> rdflib.Graph:
    """Return one rdflib graph of the files, each parsed in the format rdflib guesses."""
    graph = rdflib.Graph()
    for path in paths:
        graph.parse(path, format=rdflib.util.guess_format(str(path)))
    return graph


def load_world(*paths: Path, tbox: bool = True) -> owlready2.World:
    """Load the files into a fresh World, offline: the TBox is loaded first under its own IRI."""
    world = owlready2.World()
    if tbox:
        with TBOX.open("rb") as stream:
            world.get_ontology(TBOX_IRI).load(fileobj=stream)
    for path in paths:
        with path.open("rb") as stream:
            world.get_ontology(path.resolve().as_uri()).load(fileobj=stream)
    return world


def is_consistent(world: owlready2.World) -> bool:
    """Return whether HermiT finds the world consistent."""
    try:
        owlready2.sync_reasoner_hermit(world, infer_property_values=False, debug=0)
    except owlready2.OwlReadyInconsistentOntologyError:
        return False
    return True


def rows(graph: rdflib.Graph, query: str) -> list[tuple[rdflib.term.Node, ...]]:
    """Return the rows of a SPARQL query with the soho/DUL/lus prefixes bound."""
    result = graph.query(query, initNs={"soho": SOHO, "dul": DUL, "lus": LUS})
    return [tuple(row) for row in result]  # type: ignore[arg-type]


def lit(node: object) -> rdflib.Literal:
    """Return `node` as a literal, failing the test when it is not one."""
    assert isinstance(node, rdflib.Literal), node
    return node


def iri(node: object) -> rdflib.URIRef:
    """Return `node` as an IRI, failing the test when it is not one."""
    assert isinstance(node, rdflib.URIRef), node
    return node


def local_names(nodes: Iterable[rdflib.term.Node]) -> set[str]:
    """Return the local names of IRIs (after '#')."""
    return {str(node).rsplit("#", 1)[-1] for node in nodes}
