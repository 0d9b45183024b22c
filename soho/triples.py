"""Read an owlready2 world's quadstore directly (SQL), and convert between it and rdflib.

We read the quads table instead of owlready2's Python object layer: it is an order of magnitude
faster, and the object layer breaks on individuals with several inferred types (the pilot files'
robot, inferred Human and Cobot, makes owlready2 raise in `FusionClass`).
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

import rdflib
from rdflib.term import Node

Term = str  # an IRI, or "_:n" for a blank node


@dataclass(frozen=True, slots=True)
class LiteralValue:
    """A literal: its Python value, lexical form, datatype IRI (or None) and language tag."""

    value: object
    lexical: str
    datatype: str | None
    language: str | None


@dataclass
class TripleIndex:
    """Subject-indexed snapshot of a world's triples, each tagged with the graph it lives in."""

    objects: dict[Term, dict[Term, list[tuple[Term, str]]]] = field(
        default_factory=lambda: defaultdict(lambda: defaultdict(list))
    )
    literals: dict[Term, dict[Term, list[tuple[LiteralValue, str]]]] = field(
        default_factory=lambda: defaultdict(lambda: defaultdict(list))
    )
    inverse: dict[Term, dict[Term, list[Term]]] = field(
        default_factory=lambda: defaultdict(lambda: defaultdict(list))
    )

    def add_object(self, s: Term, p: Term, o: Term, graph: str) -> None:
        """Record the triple (s, p, o) with an IRI or blank node object."""
        self.objects[s][p].append((o, graph))
        self.inverse[o][p].append(s)

    def add_literal(self, s: Term, p: Term, value: LiteralValue, graph: str) -> None:
        """Record the triple (s, p, literal)."""
        self.literals[s][p].append((value, graph))

    def values(self, s: Term, p: Term) -> list[Term]:
        """Return the IRI/blank objects of (s, p, ·), deduplicated, in insertion order."""
        return list(dict.fromkeys(o for o, _ in self.objects.get(s, {}).get(p, ())))

    def values_with_graph(self, s: Term, p: Term) -> list[tuple[Term, str]]:
        """Return (object, graph) pairs of (s, p, ·)."""
        return list(self.objects.get(s, {}).get(p, ()))

    def subjects(self, p: Term, o: Term) -> list[Term]:
        """Return the subjects of (·, p, o), deduplicated."""
        return list(dict.fromkeys(self.inverse.get(o, {}).get(p, ())))

    def literal_values(self, s: Term, p: Term) -> list[LiteralValue]:
        """Return the literals of (s, p, ·), deduplicated by lexical form, datatype and language."""
        seen: dict[tuple[str, str | None, str | None], LiteralValue] = {}
        for value, _ in self.literals.get(s, {}).get(p, ()):
            seen.setdefault((value.lexical, value.datatype, value.language), value)
        return list(seen.values())


def _lexical(value: object) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    return str(value)


def iter_world_quads(world: Any) -> Iterator[tuple[str, Term, Term, Term | LiteralValue]]:
    """Yield (graph IRI, subject, predicate, object) for every quad of an owlready2 world."""
    graph = world.graph
    iris: dict[int, str] = dict(graph.execute("SELECT storid, iri FROM resources"))
    contexts: dict[int, str] = dict(graph.execute("SELECT c, iri FROM ontologies"))

    def term(storid: int) -> Term:
        return f"_:b{-storid}" if storid < 0 else iris.get(storid, f"urn:owlready2:{storid}")

    for c, s, p, o, d in graph.execute("SELECT c, s, p, o, d FROM quads"):
        context = contexts.get(c, f"urn:owlready2:graph:{c}")
        if d is None:
            yield context, term(s), term(p), term(o)
        else:
            language = d[1:] if isinstance(d, str) and d.startswith("@") else None
            datatype = (
                None if language is not None else (iris.get(d) if isinstance(d, int) else None)
            )
            yield context, term(s), term(p), LiteralValue(o, _lexical(o), datatype, language)


def build_index(world: Any) -> TripleIndex:
    """Return a TripleIndex over every quad of `world`."""
    index = TripleIndex()
    for context, s, p, o in iter_world_quads(world):
        if isinstance(o, LiteralValue):
            index.add_literal(s, p, o, context)
        else:
            index.add_object(s, p, o, context)
    return index


def _to_node(term: Term, blanks: dict[str, rdflib.BNode]) -> Node:
    if term.startswith("_:"):
        return blanks.setdefault(term, rdflib.BNode())
    return rdflib.URIRef(term)


def to_rdflib_literal(value: LiteralValue) -> rdflib.Literal:
    """Return the rdflib literal (xsd:string as a plain literal, as RDF 1.1 equates them)."""
    if value.language:
        return rdflib.Literal(value.lexical, lang=value.language)
    if value.datatype and not value.datatype.endswith("#string"):
        return rdflib.Literal(value.lexical, datatype=rdflib.URIRef(value.datatype))
    return rdflib.Literal(value.lexical)


def world_to_graph(world: Any, *, exclude_graphs: Iterable[str] = ()) -> rdflib.Graph:
    """Copy a world's triples (all graphs but the excluded ones) into a new rdflib graph."""
    excluded = set(exclude_graphs)
    graph = rdflib.Graph()
    blanks: dict[str, rdflib.BNode] = {}
    for context, s, p, o in iter_world_quads(world):
        if context in excluded:
            continue
        obj = to_rdflib_literal(o) if isinstance(o, LiteralValue) else _to_node(o, blanks)
        graph.add((_to_node(s, blanks), rdflib.URIRef(p), obj))
    return graph


XSD = "http://www.w3.org/2001/XMLSchema#"
_NT_ESCAPES = str.maketrans({"\\": "\\\\", '"': '\\"', "\n": "\\n", "\r": "\\r", "\t": "\\t"})


def ntriples_term(term: Term | LiteralValue) -> str:
    """Return an IRI, blank node or literal in N-Triples syntax."""
    if isinstance(term, LiteralValue):
        text = '"' + term.lexical.translate(_NT_ESCAPES) + '"'
        if term.language:
            return f"{text}@{term.language}"
        if term.datatype:
            return f"{text}^^<{term.datatype}>"
        return text
    if term.startswith("_:"):
        return term
    return f"<{term}>"


def graph_quads(world: Any, graph_iri: str) -> Iterator[tuple[Term, Term, Term | LiteralValue]]:
    """Yield the triples of one graph (owlready2 ontology) of the world."""
    wanted = graph_iri.rstrip("#/")
    for context, s, p, o in iter_world_quads(world):
        if context.rstrip("#/") == wanted:
            yield s, p, o


def write_triples(
    world: Any, graph_iri: str, triples: Sequence[tuple[str, str, str | LiteralValue]]
) -> None:
    """Add triples to one graph of the world through owlready2's quadstore API (O(1) each)."""
    ontology = world.get_ontology(graph_iri)
    for s, p, o in triples:
        subject, predicate = world._abbreviate(s), world._abbreviate(p)
        if isinstance(o, LiteralValue):
            if o.language:
                datatype: int | str = f"@{o.language}"
            else:
                datatype = world._abbreviate(o.datatype or f"{XSD}string")
            value = o.value if isinstance(o.value, int | float) else o.lexical
            ontology._add_data_triple_spod(subject, predicate, value, datatype)
        else:
            ontology._add_obj_triple_spo(subject, predicate, world._abbreviate(o))


def delete_values(world: Any, graph_iri: str, subject: str, props: set[str]) -> None:
    """Delete the values of `props` on `subject` in one graph of the world."""
    ontology = world.get_ontology(graph_iri)
    s = world._abbreviate(subject)
    for prop in props:
        p = world._abbreviate(prop)
        ontology._del_obj_triple_spo(s, p, None)
        ontology._del_data_triple_spod(s, p, None, None)
