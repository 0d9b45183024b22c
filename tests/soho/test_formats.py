"""Format detection and parse errors: every failure names the file, the line and the fix."""

from __future__ import annotations

from pathlib import Path

import pytest

from soho.errors import InputError
from soho.formats import OntologyFormat, detect_format, read_ontology_file

TURTLE = """@prefix ex: <http://example.org/> .
ex:a ex:p ex:b .
"""
RDF_XML = """<?xml version="1.0"?>
<rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#" xmlns:ex="http://example.org/">
  <rdf:Description rdf:about="http://example.org/a"><ex:p rdf:resource="http://example.org/b"/></rdf:Description>
</rdf:RDF>
"""
OWL_XML = """<?xml version="1.0"?>
<Ontology xmlns="http://www.w3.org/2002/07/owl#" ontologyIRI="http://example.org/o">
  <Declaration><Class IRI="http://example.org/A"/></Declaration>
  <SubClassOf><Class IRI="http://example.org/A"/><Class IRI="http://example.org/B"/></SubClassOf>
</Ontology>
"""
NTRIPLES = "<http://example.org/a> <http://example.org/p> <http://example.org/b> .\n"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        (TURTLE, OntologyFormat.TURTLE),
        (RDF_XML, OntologyFormat.RDF_XML),
        (OWL_XML, OntologyFormat.OWL_XML),
        (NTRIPLES, OntologyFormat.N_TRIPLES),
        ('{"@id": "http://example.org/a"}', OntologyFormat.JSON_LD),
        ("\ufeff" + TURTLE, OntologyFormat.TURTLE),
    ],
)
def test_format_is_detected_from_content(text: str, expected: OntologyFormat) -> None:
    assert detect_format(text, Path("x.owl")) is expected


@pytest.mark.parametrize(
    ("text", "name"),
    [(TURTLE, "a.owl"), (RDF_XML, "a.ttl"), (OWL_XML, "a.rdf"), (NTRIPLES, "a.xml")],
)
def test_every_syntax_parses_whatever_the_extension(tmp_path: Path, text: str, name: str) -> None:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    parsed = read_ontology_file(path)
    assert parsed.data and parsed.sha256


def _error(tmp_path: Path, content: bytes | str, name: str = "broken.owl") -> InputError:
    path = tmp_path / name
    if isinstance(content, str):
        path.write_text(content, encoding="utf-8")
    else:
        path.write_bytes(content)
    with pytest.raises(InputError) as caught:
        read_ontology_file(path)
    assert name in str(caught.value)
    return caught.value


def test_truncated_xml_reports_the_line(tmp_path: Path) -> None:
    error = _error(tmp_path, RDF_XML[: RDF_XML.index("</rdf:Description>")])
    assert error.line == 3
    assert "truncated" in str(error)


def test_turtle_syntax_error_reports_its_line(tmp_path: Path) -> None:
    error = _error(tmp_path, TURTLE + "ex:c ex:p \n ex:d ex:q ex:e .\n", "bad.ttl")
    assert error.line is not None and error.line >= 3
    assert "Turtle syntax error" in str(error)


def test_undeclared_xml_prefix_is_named(tmp_path: Path) -> None:
    error = _error(tmp_path, RDF_XML.replace('xmlns:ex="http://example.org/"', ""))
    assert "namespace prefix" in str(error)


@pytest.mark.parametrize(
    ("content", "phrase"),
    [
        (b"", "empty"),
        (b"   \n\t\n", "empty"),
        (b"\x89PNG\r\n\x1a\n\x00\x00", "PNG image"),
        (b"\x00\x01\x02binary", "binary"),
        ("name,duration\nmount,25\n", "unknown format"),
        (b"<?xml version='1.0'?><html><body/></html>", "root element is <html>"),
        ('{"@id": "x", broken', "broken JSON"),
        (
            b"<?xml version='1.0'?>\n<rdf:RDF xmlns:rdf='http://www.w3.org/1999/02/22-rdf-syntax-ns#'>"
            b"\xff\xfe</rdf:RDF>",
            "not valid UTF-8",
        ),
    ],
)
def test_unreadable_inputs_are_explained(tmp_path: Path, content: bytes | str, phrase: str) -> None:
    assert phrase in str(_error(tmp_path, content))


def test_a_folder_is_not_a_file(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="folder"):
        read_ontology_file(tmp_path)


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="no such file"):
        read_ontology_file(tmp_path / "absent.owl")


def test_huge_literal_is_refused(tmp_path: Path) -> None:
    huge = "x" * 1_000_001
    text = f'@prefix ex: <http://example.org/> .\nex:a ex:p "{huge}" .\n'
    error = _error(tmp_path, text, "h.ttl")
    assert "characters long" in str(error)
