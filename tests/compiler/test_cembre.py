"""SHAREWORK's cembre v0.6 for all three goals: the decomposition of the original generator's
DDL (prod_knowledge_cembre_v0.6.ddl) without its defects."""

from __future__ import annotations

from collections import Counter

import pytest

import compiler
import soho
from planner.domain import Domain, RelationKind, read_ddl_with_warnings, write_ddl
from tests.conftest import reference_file

pytestmark = [pytest.mark.needs_java, pytest.mark.needs_reference]


@pytest.fixture(scope="module")
def compiled(cembre: soho.CellKnowledge) -> compiler.CompilationResult:
    return compiler.compile(cembre, [g.iri for g in cembre.goals], "worker")


def _levels(domain: Domain, goal: str) -> list[int]:
    return [
        len(sv.values) - 1  # without Idle
        for sv in domain.state_variables
        if sv.component.startswith(f"Production_{goal}_L")
    ]


def _decomposition(
    domain: Domain,
) -> Counter[tuple[str, frozenset[str], frozenset[tuple[str, str]]]]:
    found: Counter[tuple[str, frozenset[str], frozenset[tuple[str, str]]]] = Counter()
    for rule in domain.rules:
        names = {t.id: t.value for t in rule.tokens}
        contained = frozenset(
            names[r.target]
            for r in rule.relations
            if r.kind is RelationKind.CONTAINS and r.source is None
        )
        before = frozenset(
            (names[r.source], names[r.target])
            for r in rule.relations
            if r.kind is RelationKind.BEFORE and r.source is not None
        )
        found[rule.value, contained, before] += 1
    return found


def test_levels_components_and_values_have_the_reference_numbers(
    compiled: compiler.CompilationResult,
) -> None:
    domain = compiled.domain
    assert _levels(domain, "goal_a1653") == [1, 3, 13, 12]
    assert _levels(domain, "goal_a1652") == [1, 3, 13, 16]
    assert _levels(domain, "goal_a1610") == [1, 3, 13, 16]
    components = [sv.component for sv in domain.state_variables]
    assert len(components) == len(set(components)) == 19
    assert len(domain.state_variable("Worker").values) - 1 == 39
    assert len(domain.state_variable("Cobot").values) - 1 == 22
    assert {sv.component for sv in domain.state_variables if sv.component.startswith("p")} == {
        "p0",
        "p1",
        "p2",
        "p3",
    }


def test_126_distinct_rules_each_emitted_once_matching_the_reference_decomposition(
    compiled: compiler.CompilationResult,
) -> None:
    domain = compiled.domain
    assert len(domain.rules) == len(set(domain.rules)) == 126
    ours = _decomposition(domain)
    assert set(ours.values()) == {1}
    text = reference_file("platinum/prod_knowledge_cembre_v0.6.ddl").read_text(encoding="utf-8")
    reference = read_ddl_with_warnings(text).domain
    assert len(reference.rules) == 177  # with its 51 duplicates
    assert set(ours) == set(_decomposition(reference))
    befores = sum(1 for r in domain.rules for x in r.relations if x.kind is RelationKind.BEFORE)
    assert befores == 48  # one per precedence norm, never `null BEFORE null`


def test_bounds_equal_the_reference_where_there_is_nothing_to_personalize(
    compiled: compiler.CompilationResult,
) -> None:
    # cembre's worker has no expertise level and no records: δ = nominal, ω = u / δ, so the
    # bounds are the ontology's 15 ± 5 (the reference's [10, 20]); the robot's 23 ± 3 → [20, 26]
    worker = compiled.domain.state_variable("Worker")
    robot = compiled.domain.state_variable("Cobot")
    assert Counter(str(v.duration) for v in worker.values if v.name != "Idle") == {"[10, 20]": 39}
    assert Counter(str(v.duration) for v in robot.values if v.name != "Idle") == {"[20, 26]": 22}
    codes = Counter(d.code for d in compiled.diagnostics)
    assert codes[compiler.DiagnosticCode.NO_EXPERTISE] == 1
    assert codes[compiler.DiagnosticCode.DURATION_FROM_NOMINAL] == 39


def test_two_runs_are_byte_identical(cembre: soho.CellKnowledge) -> None:
    goals = [g.iri for g in cembre.goals]
    first = write_ddl(compiler.compile(cembre, goals, "worker").domain)
    assert first == write_ddl(compiler.compile(cembre, list(reversed(goals)), "worker").domain)
    assert first.count("COMPONENT ") == 19
