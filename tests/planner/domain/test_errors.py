"""DomainFormatError names where the problem is, in every form a location can take."""

from __future__ import annotations

from pathlib import Path

from planner.domain import DomainError, DomainFormatError


def test_file_line_and_column_prefix_the_message() -> None:
    error = DomainFormatError("expected ';'", path="cell.ddl", line=12, column=5)
    assert str(error) == "cell.ddl:12:5: expected ';'"
    assert (error.path, error.line, error.column, error.reason) == (
        Path("cell.ddl"),
        12,
        5,
        "expected ';'",
    )
    assert isinstance(error, DomainError)


def test_a_line_without_a_file_is_still_shown() -> None:
    assert str(DomainFormatError("bad", line=3, column=1)) == "line 3, column 1: bad"
    assert str(DomainFormatError("bad", line=3)) == "line 3: bad"


def test_json_path_follows_the_file() -> None:
    error = DomainFormatError("too short", path="d.json", json_path="$.rules[0].tokens")
    assert str(error) == "d.json: $.rules[0].tokens: too short"
    assert error.json_path == "$.rules[0].tokens"
    assert str(DomainFormatError("x", json_path="$")) == "$: x"


def test_no_location_leaves_the_message_alone() -> None:
    assert str(DomainFormatError("bad")) == "bad"
    assert str(DomainFormatError("bad", path="f.ddl")) == "f.ddl: bad"
