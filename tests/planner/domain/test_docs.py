"""docs/domain-formats.md stays true: its examples are what the code reads and writes."""

from __future__ import annotations

import re

from planner.domain import (
    domain_from_json,
    domain_to_json,
    problem_from_json,
    problem_to_json,
    read_ddl,
    read_pdl,
    write_ddl,
    write_pdl,
)
from tests.conftest import REPO


def _blocks(language: str) -> list[str]:
    text = (REPO / "docs" / "domain-formats.md").read_text(encoding="utf-8")
    return re.findall(rf"```{language}\n(.*?)```", text, flags=re.DOTALL)


def test_the_documented_examples_are_what_the_code_writes() -> None:
    domain_json, problem_json = _blocks("json")
    (domain_ddl,) = _blocks("ddl")
    (problem_pdl,) = _blocks("pdl")
    domain = domain_from_json(domain_json)
    problem = problem_from_json(problem_json)
    assert domain_to_json(domain) == domain_json
    assert problem_to_json(problem) == problem_json
    assert write_ddl(domain) == domain_ddl
    assert write_pdl(problem, domain) == problem_pdl
    assert read_ddl(domain_ddl) == domain
    assert read_pdl(problem_pdl, domain) == problem
