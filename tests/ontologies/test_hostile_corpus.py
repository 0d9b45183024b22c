"""The hostile corpus says true things.

Every expectation of the manifest is checked against the real parsers (rdflib, expat, owlready2,
json) and the real reasoner (HermiT), independently of the CLI.
"""

from __future__ import annotations

import io
import json
import re
import xml.parsers.expat
from pathlib import Path

import owlready2
import pytest
import rdflib
from rdflib.namespace import OWL, RDF

from tests.ontologies.conftest import TBOX, TBOX_IRI, is_consistent, needs_java
from tests.ontologies.hostile import HOSTILE, HostileCase, load_manifest

CASES = load_manifest()
PARSED = [c for c in CASES if c.fails_at in ("", "validate", "reason")]
WITH_LINE = [c for c in CASES if c.line is not None]
UNREADABLE = [c for c in CASES if c.fails_at == "read" and c.line is None and not c.generated]


def _ids(cases: list[HostileCase]) -> list[str]:
    return [c.name for c in cases]


def _format(path: Path) -> str:
    """Guess the RDF syntax from the content, as a careful loader would."""
    head = path.read_bytes()[:200].lstrip(b"\xef\xbb\xbf").lstrip()
    return "xml" if head.startswith(b"<") else "turtle"


def _parse(path: Path) -> rdflib.Graph:
    graph = rdflib.Graph()
    graph.parse(path, format=_format(path))
    return graph


def _expat_accepts(path: Path) -> bool:
    """Return whether bare expat reads the file as XML.

    Run this before rdflib on untrusted XML: rdflib needs minutes to give up on billion_laughs.owl
    (it accumulates entity-expanded text in small chunks), bare expat refuses it in milliseconds.
    """
    parser = xml.parsers.expat.ParserCreate()
    try:
        parser.Parse(path.read_bytes(), True)
    except xml.parsers.expat.ExpatError:
        return False
    return True


def _error_line(path: Path) -> int | None:
    """Return the line the parser reports for a broken file (or the line it chokes on)."""
    suffix = path.suffix
    try:
        if suffix == ".jsonld":
            json.loads(path.read_text(encoding="utf-8"))
        elif suffix == ".owx":
            owlready2.World().get_ontology("urn:soho-cell:test:owx").load(
                fileobj=io.BytesIO(path.read_bytes()), format="owlxml"
            )
        elif suffix == ".nt":
            rdflib.Graph().parse(path, format="nt")
        else:
            _parse(path)
    except json.JSONDecodeError as error:
        return error.lineno
    except Exception as error:  # each parser raises its own type; the message has the position
        message = str(error)
        if suffix == ".nt":  # rdflib's N-Triples parser quotes the bad line but not its number
            bad = message.split("Invalid line: ", 1)[1].strip()
            lines = path.read_text(encoding="utf-8").splitlines()
            return next(i for i, line in enumerate(lines, 1) if line.endswith(bad))
        match = re.search(r"at line (\d+)|:(\d+):\d+:|line (\d+), column", message)
        assert match, message
        return int(next(g for g in match.groups() if g))
    return None


@pytest.mark.parametrize("case", WITH_LINE, ids=_ids(WITH_LINE))
def test_the_promised_line_is_where_the_parser_fails(case: HostileCase) -> None:
    assert _error_line(HOSTILE / case.name) == case.line


@pytest.mark.parametrize("case", UNREADABLE, ids=_ids(UNREADABLE))
def test_inputs_that_fail_at_read_give_no_ontology_to_a_naive_parser(case: HostileCase) -> None:
    path = HOSTILE / case.name
    if case.name == "external_entity.owl":
        # rdflib drops the external entity silently: the file parses, so refusing it is policy.
        text = path.read_text(encoding="utf-8")
        assert re.search(r'<!ENTITY \w+ SYSTEM "file:', text)
        graph = _parse(path)
        assert not any("root:" in str(o) for o in graph.objects())
        return
    if path.is_file() and _format(path) == "xml" and not _expat_accepts(path):
        return  # refused by the XML parser itself
    try:
        graph = rdflib.Graph().parse(path, format=rdflib.util.guess_format(str(path)) or "xml")
    except Exception:
        return  # the parser refuses it
    assert (None, RDF.type, OWL.Ontology) not in graph  # parsed into nothing usable


@pytest.mark.parametrize("case", PARSED, ids=_ids(PARSED))
def test_inputs_past_reading_parse_and_import_the_tbox(case: HostileCase) -> None:
    graph = _parse(HOSTILE / case.name)
    (onto,) = graph.subjects(RDF.type, OWL.Ontology)
    assert rdflib.URIRef(TBOX_IRI) in set(graph.objects(onto, OWL.imports))


@needs_java
@pytest.mark.needs_java
@pytest.mark.slow
@pytest.mark.parametrize("case", PARSED, ids=_ids(PARSED))
def test_hermit_agrees_with_the_stage_each_case_fails_at(case: HostileCase) -> None:
    graph = _parse(HOSTILE / case.name)
    for triple in list(graph.triples((None, OWL.imports, None))):
        graph.remove(triple)  # the TBox is loaded below; other imports are unreachable anyway
    world = owlready2.World()
    with TBOX.open("rb") as stream:
        world.get_ontology(TBOX_IRI).load(fileobj=stream)
    data = io.BytesIO(graph.serialize(format="nt", encoding="utf-8"))
    world.get_ontology(f"urn:soho-cell:test:{case.name}").load(fileobj=data, format="ntriples")
    assert is_consistent(world) == (case.fails_at != "reason")
