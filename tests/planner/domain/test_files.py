"""Domain and problem files: the format follows the suffix, errors name the file."""

from __future__ import annotations

from pathlib import Path

import pytest

from planner.domain import (
    DomainFormatError,
    read_domain_file,
    read_domain_file_with_warnings,
    read_problem_file,
    write_domain_file,
    write_problem_file,
)
from tests.planner.domain.examples import small_cell_domain, small_cell_problem


@pytest.mark.parametrize(
    ("domain_suffix", "problem_suffix"), [(".json", ".json"), (".ddl", ".pdl")]
)
def test_files_round_trip_in_both_formats(
    tmp_path: Path, domain_suffix: str, problem_suffix: str
) -> None:
    domain, problem = small_cell_domain(), small_cell_problem()
    domain_path = tmp_path / f"cell{domain_suffix}"
    problem_path = tmp_path / f"run{problem_suffix}"
    write_domain_file(domain, domain_path)
    write_problem_file(problem, domain, problem_path)
    assert read_domain_file(domain_path) == domain
    assert read_problem_file(problem_path, domain) == problem
    assert read_domain_file_with_warnings(domain_path).warnings == ()


def test_the_suffix_must_name_a_format(tmp_path: Path) -> None:
    with pytest.raises(DomainFormatError, match=r"must end in \.json or \.ddl, not \.txt"):
        read_domain_file(tmp_path / "cell.txt")
    with pytest.raises(DomainFormatError, match=r"must end in \.json or \.pdl"):
        write_problem_file(small_cell_problem(), small_cell_domain(), tmp_path / "p.ddl")


def test_unreadable_files_are_named(tmp_path: Path) -> None:
    missing = tmp_path / "missing.ddl"
    with pytest.raises(DomainFormatError) as caught:
        read_domain_file(missing)
    assert str(caught.value).startswith(f"{missing}: cannot read the file")
    latin = tmp_path / "latin.ddl"
    latin.write_bytes(b"DOMAIN caf\xe9 {}")
    with pytest.raises(DomainFormatError, match="not UTF-8 text"):
        read_domain_file(latin)


def test_a_byte_order_mark_is_tolerated(tmp_path: Path) -> None:
    path = tmp_path / "bom.ddl"
    path.write_text(
        "\ufeff" + "DOMAIN d { TEMPORAL_MODULE t = [0, 9], 100;\n"
        "COMP_TYPE SingletonStateVariable T (a()) { VALUE a() [1, 2] MEETS { } }\n"
        "COMPONENT C {FLEXIBLE t(primitive)} : T; }",
        encoding="utf-8",
    )
    assert read_domain_file(path).horizon == 9


def test_a_json_problem_is_checked_against_the_domain(tmp_path: Path) -> None:
    path = tmp_path / "run.json"
    write_problem_file(small_cell_problem(), small_cell_domain(), path)
    other = small_cell_domain()
    text = path.read_text().replace('"assemble"', '"disassemble"')
    path.write_text(text)
    with pytest.raises(
        DomainFormatError, match="disassemble, which domain small-cell does not declare"
    ):
        read_problem_file(path, other)
