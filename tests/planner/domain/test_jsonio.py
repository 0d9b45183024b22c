"""The canonical JSON form: its shape, its schema, and errors that name the JSON path."""

from __future__ import annotations

import json
from typing import Any

import pytest
from jsonschema import Draft202012Validator

from planner.domain import (
    Bounds,
    Controllability,
    DomainFormatError,
    SchemaName,
    domain_from_json,
    domain_to_json,
    problem_from_json,
    problem_to_json,
    schema_text,
)
from tests.planner.domain.examples import small_cell_domain, small_cell_problem


def _domain_document() -> dict[str, Any]:
    return json.loads(domain_to_json(small_cell_domain()))


def _error(document: dict[str, Any], *, problem: bool = False) -> DomainFormatError:
    read = problem_from_json if problem else domain_from_json
    with pytest.raises(DomainFormatError) as caught:
        read(json.dumps(document), source="cell.json")
    return caught.value


def test_example_round_trips_and_is_canonical() -> None:
    domain = small_cell_domain()
    text = domain_to_json(domain)
    assert domain_from_json(text) == domain
    assert domain_to_json(domain_from_json(text)) == text
    document = json.loads(text)
    assert list(document) == [
        "schema_version",
        "name",
        "origin",
        "horizon",
        "time_unit_seconds",
        "parameter_types",
        "state_variables",
        "rules",
        "annotations",
    ]
    assert document["schema_version"] == "1.0"
    worker = document["state_variables"][1]
    assert worker["values"][1]["duration"] == [10, 20]
    assert worker["values"][1]["controllability"] == "u"
    assert worker["values"][0]["duration"] == [1, None]
    assert document["rules"][0]["relations"][0]["bounds"] == [[0, None], [0, None]]


def test_optional_fields_take_their_defaults() -> None:
    text = json.dumps(
        {
            "schema_version": "1.0",
            "name": "tiny",
            "horizon": 100,
            "state_variables": [
                {
                    "component": "R",
                    "timeline": "tasks",
                    "role": "primitive",
                    "type_name": "RT",
                    "values": [{"name": "Idle", "duration": [1, None]}],
                }
            ],
        }
    )
    domain = domain_from_json(text)
    value = domain.state_variables[0].values[0]
    assert (domain.origin, domain.time_unit_seconds, domain.rules) == (0, 1.0, ())
    assert value.controllability is Controllability.CONTROLLABLE
    assert value.duration == Bounds(1, None)


def test_problem_round_trips() -> None:
    problem = small_cell_problem()
    text = problem_to_json(problem)
    assert problem_from_json(text) == problem
    assert json.loads(text)["horizon"] == 600


@pytest.mark.parametrize("name", list(SchemaName))
def test_committed_schemas_are_valid_draft_2020_12(name: SchemaName) -> None:
    schema = json.loads(schema_text(name))
    Draft202012Validator.check_schema(schema)
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    assert schema["properties"]["schema_version"]["const"] == "1.0"


def test_reversed_bounds_name_their_json_path() -> None:
    document = _domain_document()
    document["state_variables"][1]["values"][1]["duration"] = [20, 10]
    error = _error(document)
    assert error.json_path == "$.state_variables[1].values[1].duration"
    assert "upper bound is below the lower bound" in str(error)
    assert str(error).startswith("cell.json: $.state_variables[1].values[1].duration: ")


def test_schema_violations_name_path_and_fix() -> None:
    document = _domain_document()
    document["state_variables"][3]["values"][0]["duration"] = [1]
    error = _error(document)
    assert error.json_path == "$.state_variables[3].values[0].duration"
    assert "too short" in error.reason

    document = _domain_document()
    document["state_variables"][0]["values"][0]["controlability"] = "u"
    error = _error(document)
    assert error.json_path == "$.state_variables[0].values[0]"
    assert "'controlability' was unexpected" in error.reason
    assert "allowed: controllability" in error.reason

    document = _domain_document()
    document["state_variables"][0]["role"] = "robotic"
    error = _error(document)
    assert error.json_path == "$.state_variables[0].role"
    assert "is not one of" in error.reason

    document = _domain_document()
    del document["state_variables"][0]["type_name"]
    assert "'type_name' is a required property; add it" in _error(document).reason


def test_contingency_prefix_in_a_json_value_name_is_explained() -> None:
    document = _domain_document()
    document["state_variables"][1]["values"][1]["name"] = "_pickplace"
    error = _error(document)
    assert error.json_path == "$.state_variables[1].values[1].name"
    assert "set controllability instead" in error.reason


def test_reference_errors_name_the_element() -> None:
    document = _domain_document()
    document["rules"][0]["tokens"][1]["value"] = "unscrew"
    error = _error(document)
    assert error.json_path == "$.rules[0].tokens[1].value"
    assert "Cobot does not have" in error.reason

    document = _domain_document()
    document["rules"][0]["relations"][2]["target"] = "d9"
    assert _error(document).json_path == "$.rules[0].relations[2].target"

    document = _domain_document()
    document["rules"][0]["relations"][2]["bounds"] = []
    error = _error(document)
    assert error.json_path == "$.rules[0].relations[2]"
    assert "takes 1 distance ranges, got 0" in error.reason

    document = _domain_document()
    document["state_variables"][2]["component"] = "Worker"
    assert _error(document).json_path == "$.state_variables[2].component"

    document = _domain_document()
    document["state_variables"][3]["type_name"] = "WorkerType"
    error = _error(document)
    assert error.json_path == "$.state_variables[3].values"
    assert "give it its own type_name" in error.reason


def test_problem_errors_name_the_element() -> None:
    document = json.loads(problem_to_json(small_cell_problem()))
    document["tokens"][3]["end"] = [5, 2]
    assert _error(document, problem=True).json_path == "$.tokens[3].end"

    document = json.loads(problem_to_json(small_cell_problem()))
    document["relations"] = [
        {"kind": "BEFORE", "source": "g0", "target": "g1", "bounds": [[0, None]]}
    ]
    assert _error(document, problem=True).json_path == "$.relations[0].target"

    document["relations"][0]["source"] = None
    assert _error(document, problem=True).json_path == "$.relations[0].source"


@pytest.mark.parametrize(
    ("version", "fragment"),
    [
        ("2.0", "newer than the 1.0 this soho-cell reads; upgrade soho-cell"),
        ("1.1", "newer than the 1.0"),
        ("0.9", "schema version 0.9 is unknown"),
        ("one", "is not a version number"),
        (1.0, "is not a version number"),
    ],
)
def test_unknown_versions_are_rejected_with_what_to_do(version: object, fragment: str) -> None:
    document = _domain_document()
    document["schema_version"] = version
    error = _error(document)
    assert fragment in error.reason
    assert error.json_path == "$.schema_version"


def test_missing_version_and_non_objects_are_rejected() -> None:
    document = _domain_document()
    del document["schema_version"]
    assert 'add "schema_version": "1.0"' in _error(document).reason
    with pytest.raises(DomainFormatError, match=r"\$: a domain document is a JSON object"):
        domain_from_json("[1, 2]")


def test_invalid_json_names_line_and_column() -> None:
    with pytest.raises(DomainFormatError) as caught:
        domain_from_json('{\n  "name": "x",\n  oops\n}', source="bad.json")
    assert (caught.value.line, caught.value.column) == (3, 3)
    assert str(caught.value).startswith("bad.json:3:3: not valid JSON")
