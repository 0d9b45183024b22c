"""Time parsing, loading and reasoning over the bundled ontologies (figures for docs/benchmarks).

Run from the repository root: .venv/bin/python bench/ontology_load.py [--repeat N] [--with-nominals]
"""

from __future__ import annotations

import argparse
import io
import statistics
import time
from collections.abc import Callable
from pathlib import Path

import owlready2
import rdflib
from rdflib.namespace import OWL, RDF

ROOT = Path(__file__).resolve().parents[1]
TBOX = ROOT / "ontologies" / "soho.owl"
CELL = ROOT / "ontologies" / "lus_cell.owl"
TBOX_IRI = "https://soho-cell.org/ontologies/soho"
SOHO = rdflib.Namespace("http://pst.istc.cnr.it/ontologies/2019/01/soho#")


def seconds(action: Callable[[], object], repeat: int) -> tuple[float, float]:
    """Return the median and the minimum wall time of `action` in seconds."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        action()
        times.append(time.perf_counter() - start)
    return statistics.median(times), min(times)


def parse(path: Path) -> rdflib.Graph:
    graph = rdflib.Graph()
    graph.parse(path, format="xml")
    return graph


def load_world() -> owlready2.World:
    world = owlready2.World()
    with TBOX.open("rb") as stream:
        world.get_ontology(TBOX_IRI).load(fileobj=stream)
    with CELL.open("rb") as stream:
        world.get_ontology(CELL.as_uri()).load(fileobj=stream)
    return world


def world_of(graph: rdflib.Graph) -> owlready2.World:
    world = owlready2.World()
    data = io.BytesIO(graph.serialize(format="nt", encoding="utf-8"))
    world.get_ontology("urn:soho-cell:bench").load(fileobj=data, format="ntriples")
    return world


def hermit(world: owlready2.World) -> None:
    owlready2.sync_reasoner_hermit(world, infer_property_values=False, debug=0)


def with_nominals() -> rdflib.Graph:
    """The TBox and the cell, plus ExpertiseLevel ≡ {novice, intermediate, expert}."""
    graph = parse(TBOX) + parse(CELL)
    for triple in list(graph.triples((None, OWL.imports, None))):
        graph.remove(triple)
    one_of = rdflib.BNode()
    items = rdflib.BNode()
    rdflib.collection.Collection(graph, items, [SOHO.expert, SOHO.intermediate, SOHO.novice])
    graph.add((one_of, RDF.type, OWL.Class))
    graph.add((one_of, OWL.oneOf, items))
    graph.add((SOHO.ExpertiseLevel, OWL.equivalentClass, one_of))
    return graph


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument(
        "--with-nominals",
        action="store_true",
        help="also time HermiT with an owl:oneOf closure on ExpertiseLevel (slow)",
    )
    args = parser.parse_args()
    cell = parse(CELL)
    print(
        f"soho.owl {TBOX.stat().st_size / 1024:.0f} KiB, {len(parse(TBOX))} triples; "
        f"lus_cell.owl {CELL.stat().st_size / 1024:.0f} KiB, {len(cell)} triples"
    )
    rows = [
        ("rdflib parse soho.owl", lambda: parse(TBOX)),
        ("rdflib parse lus_cell.owl", lambda: parse(CELL)),
        ("owlready2 load both into a fresh World", load_world),
        ("HermiT consistency, TBox + case study", lambda: hermit(load_world())),
    ]
    print(f"{'step':<48} {'median s':>9} {'min s':>7}   (repeat {args.repeat})")
    for label, action in rows:
        median, fastest = seconds(action, args.repeat)
        print(f"{label:<48} {median:9.2f} {fastest:7.2f}")
    if args.with_nominals:
        graph = with_nominals()
        median, fastest = seconds(lambda: hermit(world_of(graph)), 1)
        print(
            f"{'HermiT with ExpertiseLevel = {…} (not shipped)':<48} {median:9.2f} {fastest:7.2f}"
        )


if __name__ == "__main__":
    main()
