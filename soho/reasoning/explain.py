"""Explain an inconsistency in terms a modeller can act on: which individuals, which axioms.

HermiT's command line says only "inconsistent"; we look for the usual causes ourselves: an
individual in two disjoint classes, a functional property with two different values, a literal
outside its property's datatype range, an individual of an unsatisfiable class.
"""

from __future__ import annotations

from collections.abc import Iterable

from soho.query.view import RDF_TYPE, GraphView, local_name
from soho.triples import Term

OWL = "http://www.w3.org/2002/07/owl#"
RDFS_SUBCLASS_OF = "http://www.w3.org/2000/01/rdf-schema#subClassOf"
RDFS_RANGE = "http://www.w3.org/2000/01/rdf-schema#range"
RDF_FIRST = "http://www.w3.org/1999/02/22-rdf-syntax-ns#first"
RDF_REST = "http://www.w3.org/1999/02/22-rdf-syntax-ns#rest"
RDF_NIL = "http://www.w3.org/1999/02/22-rdf-syntax-ns#nil"
XSD = "http://www.w3.org/2001/XMLSchema#"
_DECIMAL_FAMILY = frozenset(
    f"{XSD}{t}"
    for t in (
        "decimal",
        "integer",
        "int",
        "long",
        "short",
        "byte",
        "nonNegativeInteger",
        "positiveInteger",
        "nonPositiveInteger",
        "negativeInteger",
        "unsignedLong",
        "unsignedInt",
        "unsignedShort",
        "unsignedByte",
    )
) | {f"{OWL}real", f"{OWL}rational"}
_STRING_FAMILY = frozenset(
    {
        f"{XSD}string",
        f"{XSD}normalizedString",
        f"{XSD}token",
        f"{XSD}language",
        "http://www.w3.org/1999/02/22-rdf-syntax-ns#PlainLiteral",
        "http://www.w3.org/1999/02/22-rdf-syntax-ns#langString",
    }
)


def _family(datatype: str | None) -> str:
    """Return the OWL 2 value-space family of a datatype (values of different ones never match)."""
    if datatype is None or datatype in _STRING_FAMILY:
        return "string"
    if datatype in _DECIMAL_FAMILY:
        return "decimal"
    return datatype


def _range_admits(expected: str, datatype: str | None) -> bool:
    if expected in (f"{OWL}real", f"{OWL}rational", "http://www.w3.org/2000/01/rdf-schema#Literal"):
        return _family(datatype) == "decimal" or expected.endswith("Literal")
    return _family(expected) == _family(datatype)


def rdf_list(view: GraphView, head: Term) -> list[Term]:
    """Return the members of an RDF collection."""
    members, node, guard = [], head, 0
    while node != RDF_NIL and guard < 10_000:
        first = view.index.values(node, RDF_FIRST)
        if not first:
            break
        members.append(first[0])
        rest = view.index.values(node, RDF_REST)
        node = rest[0] if rest else RDF_NIL
        guard += 1
    return members


def disjoint_pairs(view: GraphView) -> set[tuple[Term, Term]]:
    """Return every pair of named classes declared disjoint (both orders)."""
    pairs: set[tuple[Term, Term]] = set()
    for subject, props in view.index.objects.items():
        for other, _ in props.get(f"{OWL}disjointWith", ()):
            pairs |= {(subject, other), (other, subject)}
        for members_head in view.index.values(subject, f"{OWL}members"):
            if f"{OWL}AllDisjointClasses" in view.index.values(subject, RDF_TYPE):
                members = rdf_list(view, members_head)
                pairs |= {(a, b) for a in members for b in members if a != b}
        for union_head in view.index.values(subject, f"{OWL}disjointUnionOf"):
            members = rdf_list(view, union_head)
            pairs |= {(a, b) for a in members for b in members if a != b}
    return {(a, b) for a, b in pairs if not a.startswith("_:") and not b.startswith("_:")}


def _individuals(view: GraphView) -> Iterable[Term]:
    for subject, props in view.index.objects.items():
        if subject.startswith("_:") or RDF_TYPE not in props:
            continue
        types = view.index.values(subject, RDF_TYPE)
        if any(t.startswith(OWL) and t != f"{OWL}NamedIndividual" for t in types):
            continue  # a class, property or axiom, not an individual
        yield subject


def find_clashes(view: GraphView, unsatisfiable: Iterable[Term] = ()) -> list[str]:
    """Return human-readable descriptions of the contradictions found in the asserted graph."""
    clashes: list[str] = []
    pairs = disjoint_pairs(view)
    universals = universal_restrictions(view)
    unsat = set(unsatisfiable)
    functional = set(view.index.subjects(RDF_TYPE, f"{OWL}FunctionalProperty"))
    for individual in sorted(_individuals(view)):
        direct = view.types(individual)
        closure: dict[Term, Term] = {}
        for t in direct:
            for sup in view.superclasses(t):
                closure.setdefault(sup, t)
        reported: set[frozenset[Term]] = set()
        for a, b in sorted(pairs):
            if a in closure and b in closure and frozenset((a, b)) not in reported:
                reported.add(frozenset((a, b)))
                clashes.append(
                    f"{local_name(individual)} is {_a(a)}{_via(closure[a], a)} and "
                    f"{_a(b)}{_via(closure[b], b)}, but {local_name(a)} and "
                    f"{local_name(b)} are disjoint"
                )
        clashes.extend(_universal_clashes(view, individual, set(closure), pairs, universals))
        for cls in sorted(unsat & set(closure)):
            clashes.append(
                f"{local_name(individual)} is {_a(cls)}, a class that can have no "
                "members (unsatisfiable)"
            )
        for prop in sorted(functional):
            values = {v.lexical for v in view.literals(individual, prop)} | set(
                view.index.values(individual, prop)
            )
            if len(values) > 1:
                clashes.append(
                    f"{local_name(individual)} has {len(values)} values for the functional "
                    f"property {local_name(prop)}: {', '.join(sorted(map(local_name, values)))}"
                )
        for prop, literals in view.index.literals.get(individual, {}).items():
            ranges = [r for r in view.index.values(prop, RDFS_RANGE) if not r.startswith("_:")]
            for value, _ in literals:
                for expected in ranges:
                    if not _range_admits(expected, value.datatype):
                        clashes.append(
                            f"{local_name(individual)} {local_name(prop)} {value.lexical!r}: the "
                            f"property's range is {local_name(expected)}, the value is typed "
                            f"{local_name(value.datatype or 'string')}, whose values are disjoint "
                            "from it in OWL 2"
                        )
    return clashes


def universal_restrictions(view: GraphView) -> dict[Term, list[tuple[Term, Term]]]:
    """Return, per named class C, the (property, filler) pairs of its `C ⊑ ∀ property.filler`."""
    found: dict[Term, list[tuple[Term, Term]]] = {}
    for cls, props in view.index.objects.items():
        if cls.startswith("_:"):
            continue
        for restriction, _ in props.get(RDFS_SUBCLASS_OF, ()):
            on = view.index.values(restriction, f"{OWL}onProperty")
            filler = view.index.values(restriction, f"{OWL}allValuesFrom")
            if on and filler and not filler[0].startswith("_:"):
                found.setdefault(cls, []).append((on[0], filler[0]))
    return found


def _universal_clashes(
    view: GraphView,
    individual: Term,
    closure: set[Term],
    pairs: set[tuple[Term, Term]],
    universals: dict[Term, list[tuple[Term, Term]]],
) -> list[str]:
    clashes = []
    inverse = {
        p: view.index.values(p, f"{OWL}inverseOf")
        for cls in closure
        for p, _ in universals.get(cls, ())
    }
    for cls in sorted(closure):
        for prop, filler in universals.get(cls, ()):
            values = set(view.index.values(individual, prop))
            for inv in inverse.get(prop, ()):
                values |= set(view.index.subjects(inv, individual))
            for value in sorted(values):
                value_types = view.all_types(value, asserted_only=True)
                for other in sorted(value_types):
                    if (filler, other) in pairs:
                        clashes.append(
                            f"{local_name(individual)} is {_a(cls)}, so every "
                            f"{local_name(prop)} value must be {_a(filler)}; but "
                            f"{local_name(value)} is {_a(other)}, and "
                            f"{local_name(filler)} and {local_name(other)} are disjoint"
                        )
    return clashes


def _a(term: Term) -> str:
    """Return the class's local name with its indefinite article ("a Cobot", "an Agent")."""
    name = local_name(term)
    return f"{'an' if name[:1].lower() in 'aeiou' else 'a'} {name}"


def _via(direct: Term, inferred: Term) -> str:
    return "" if direct == inferred else f" (as {_a(direct)})"
