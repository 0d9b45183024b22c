"""The hostile-input manifest is complete and well-formed, so the CLI test can trust it."""

from __future__ import annotations

import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from tests.ontologies.conftest import TBOX, TBOX_IRI
from tests.ontologies.hostile import (
    HOSTILE,
    MIB,
    HostileCase,
    check_manifest,
    load_manifest,
    materialize,
)

# The kinds of input the corpus must cover (the brief's list), by the file that covers each.
REQUIRED = {
    "truncated XML": "truncated.owl",
    "a PNG renamed .owl": "png_renamed.owl",
    "a CSV": "table.csv",
    "JSON-LD with broken JSON": "broken.jsonld",
    "an empty file": "empty.owl",
    "binary garbage": "garbage.bin",
    "an undeclared namespace prefix": "undeclared_prefix.owl",
    "a duplicate rdf:ID": "duplicate_rdf_id.owl",
    "a huge literal": "huge_literal.ttl",
    "a cyclic hasConstituent decomposition": "cyclic_decomposition.ttl",
    "a disjunctive task with one branch": "disjunction_one_branch.ttl",
    "a function without duration": "function_without_duration.ttl",
    "xsd:long durations": "duration_xsd_long.ttl",
    "a negative duration": "negative_duration.ttl",
    "an individual both Human and Cobot": "inconsistent_human_cobot.ttl",
    "a disjointness clash": "inconsistent_goal_is_task.ttl",
    "a missing import": "missing_import.ttl",
    "a goal without method": "goal_without_method.ttl",
    "a worker without expertise level": "worker_without_expertise.ttl",
    "a worker with two expertise levels": "worker_two_expertise_levels.ttl",
    "a location without pose": "location_without_pose.ttl",
    "a norm between tasks of different parents": "norm_across_parents.ttl",
    "a norm with a missing second task": "norm_missing_second_task.ttl",
    "a pick-and-place without end location": "pickplace_without_end.ttl",
    "a function nobody can perform": "function_nobody_can_perform.ttl",
    "a function with two procedure names": "two_procedure_names.ttl",
    "malformed OWL/XML": "malformed.owx",
    "Turtle with a syntax error on a known line": "syntax_error.ttl",
    "N-Triples with a bad IRI": "bad_iri.nt",
    "a BOM and CRLF, otherwise valid": "bom_crlf.owl",
    "a directory passed as a file": "directory.owl",
    "a non-UTF-8 file": "latin1_undeclared.owl",
}


@pytest.fixture(scope="module")
def cases() -> tuple[HostileCase, ...]:
    return load_manifest()


def test_the_manifest_is_complete_and_sound(cases: tuple[HostileCase, ...]) -> None:
    assert check_manifest(cases) == []
    assert len(cases) >= 35


def test_every_required_kind_of_input_is_covered(cases: tuple[HostileCase, ...]) -> None:
    listed = {case.name for case in cases}
    missing = {kind: name for kind, name in REQUIRED.items() if name not in listed}
    assert missing == {}


def test_every_exit_code_and_stage_occurs(cases: tuple[HostileCase, ...]) -> None:
    assert {case.exit for case in cases} == {0, 1, 2}
    assert {case.fails_at for case in cases} == {"", "read", "reason", "validate"}
    assert sum(case.exit == 0 for case in cases) >= 5  # valid controls and warnings
    assert sum(case.fails_at == "reason" for case in cases) >= 3


def test_missing_imports_are_warnings_not_crashes(cases: tuple[HostileCase, ...]) -> None:
    case = next(c for c in cases if c.name == "missing_import.ttl")
    assert case.exit == 0
    assert "owl:imports" in case.contains


def test_syntax_errors_promise_the_line(cases: tuple[HostileCase, ...]) -> None:
    with_line = {c.name for c in cases if c.line is not None}
    assert {"syntax_error.ttl", "bad_iri.nt", "truncated.owl", "malformed.owx"} <= with_line


def test_the_catalog_maps_the_tbox_to_our_file() -> None:
    catalog = ET.parse(HOSTILE / "catalog-v001.xml").getroot()
    uris = {
        element.get("name"): element.get("uri")
        for element in catalog.iter("{urn:oasis:names:tc:entity:xmlns:xml:catalog}uri")
    }
    assert (HOSTILE / str(uris[TBOX_IRI])).resolve() == TBOX.resolve()


def test_generated_inputs_are_written_at_test_time(
    cases: tuple[HostileCase, ...], tmp_path: Path
) -> None:
    (case,) = [c for c in cases if c.generated]
    path = materialize(case, tmp_path)
    assert path.parent == tmp_path and path.name == case.name
    literal_mib = case.generated["literal_mib"]
    assert isinstance(literal_mib, int)
    assert path.stat().st_size > literal_mib * MIB
    base = (HOSTILE / str(case.generated["base"])).read_text(encoding="utf-8")
    with path.open(encoding="utf-8") as stream:
        assert stream.read(len(base)) == base
    committed = next(c for c in cases if not c.generated)
    assert materialize(committed, tmp_path) == HOSTILE / committed.name


def test_check_manifest_finds_what_is_wrong(cases: tuple[HostileCase, ...], tmp_path: Path) -> None:
    """The checks above can fail: a doctored copy of the corpus is reported."""
    folder = tmp_path / "hostile"
    shutil.copytree(HOSTILE, folder)
    (folder / "stray.owl").write_text("", encoding="utf-8")
    (folder / "empty.owl").unlink()
    doctored = tuple(
        HostileCase(c.file, 3, c.fails_at, c.contains, c.problem, c.tell, c.generated)
        if c.name == "table.csv"
        else c
        for c in cases
        if c.name != "bad_iri.nt"
    )
    doctored += (HostileCase("png_renamed.owl", 0, "read", ("x", "renamed"), "p", "t"),)
    problems = "\n".join(check_manifest(doctored, folder))
    assert "stray.owl: in the folder but not in the manifest" in problems
    assert "bad_iri.nt: in the folder but not in the manifest" in problems
    assert "empty.owl: listed but missing" in problems
    assert "table.csv: exit 3" in problems
    assert "png_renamed.owl: listed twice" in problems
    assert "png_renamed.owl: fails_at 'read' does not fit exit 0" in problems
    assert "png_renamed.owl: the first phrase of contains must be the file name" in problems
    assert "png_renamed.owl: ['renamed'] would be satisfied by the file name alone" in problems
