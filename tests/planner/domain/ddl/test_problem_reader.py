"""PDL → Problem: facts and goals, windows, relations, bindings, resolved against the domain."""

from __future__ import annotations

import pytest

from planner.domain import (
    ANY_DISTANCE,
    Bounds,
    Domain,
    DomainFormatError,
    FormatWarningKind,
    ParameterConstraint,
    ParameterOperator,
    ProblemTokenKind,
    RelationKind,
    read_pdl,
    read_pdl_with_warnings,
)
from tests.planner.domain.examples import small_cell_domain


@pytest.fixture
def domain() -> Domain:
    return small_cell_domain()


def _problem(body: str) -> str:
    return f"PROBLEM p (DOMAIN small-cell) {{\n{body}\n}}\n"


def test_tokens_windows_relations_and_bindings(domain: Domain) -> None:
    problem = read_pdl(
        _problem(
            "  f0 <fact> Worker.operations.Idle() AT [0, 0] [0, +INF] [1, +INF];\n"
            "  g0 <goal> Cobot.tasks._screw(?h = h2);\n"
            "  g1 <goal> Goal.goals.assemble() AT [5, 50] [10, + INF] [1, 20];\n"
            "  g0 before [0, +INF] g1;\n"
            "  ?h != h1;"
        ),
        domain,
    )
    f0, g0, g1 = problem.tokens
    assert (f0.kind, f0.value, f0.start, f0.end) == (
        ProblemTokenKind.FACT,
        "Idle",
        Bounds(0, 0),
        Bounds(0, None),
    )
    assert (g0.kind, g0.value, g0.arguments) == (ProblemTokenKind.GOAL, "screw", ("?h",))
    assert (g0.start, g0.end, g0.duration) == (ANY_DISTANCE, ANY_DISTANCE, Bounds(1, None))
    assert (g1.start, g1.end, g1.duration) == (Bounds(5, 50), Bounds(10, None), Bounds(1, 20))
    (relation,) = problem.relations
    assert (relation.kind, relation.source, relation.target) == (RelationKind.BEFORE, "g0", "g1")
    assert problem.parameter_constraints == (
        ParameterConstraint("?h", ParameterOperator.EQ, "h2"),
        ParameterConstraint("?h", ParameterOperator.NE, "h1"),
    )
    assert (problem.name, problem.domain, problem.horizon) == ("p", "small-cell", None)


def test_quirks_warn(domain: Domain) -> None:
    reading = read_pdl_with_warnings(
        "PROBLEM p (DOMAIN other) {\n"
        "  f0 <fact> p1.p1.Free();\n"
        "  g0 <goal> Goal.goals.assemble();\n"
        "  f0 BEFORE [0, +INF] g0;\n"
        "}",
        domain,
        source="p.pdl",
    )
    assert [w.kind for w in reading.warnings] == [
        FormatWarningKind.DOMAIN_NAME_MISMATCH,
        FormatWarningKind.TIMELINE_MISMATCH,
        FormatWarningKind.NON_GOAL_RELATION,
    ]
    assert [w.line for w in reading.warnings] == [1, 2, 4]
    assert reading.problem.tokens[0].timeline == "p1_state"
    assert reading.problem.domain == "other"


@pytest.mark.parametrize(
    ("body", "line", "fragment"),
    [
        ("  g0 Goal.goals.assemble();", 2, "must be a fact or a goal"),
        ("  g0 <goal, !> Goal.goals.assemble();", 2, "must be a fact or a goal"),
        ("  g0 <goal> Robot.tasks.Idle();", 2, "names component Robot, which domain small-cell"),
        ("  g0 <goal> Cobot.tasks.screw();", 2, "Cobot has no value screw (did you mean _screw?"),
        ("  g0 <goal> Goal.goals.assemble();\n  g0 <fact> Goal.goals.Idle();", 3, "declared twice"),
        ("  g0 <goal> Goal.goals.assemble();\n  g0 MEETS g9;", 3, "g9, which is not a token"),
        ("  g0 <goal> Goal.goals.assemble() AT [0, 1] [5, 2] [1, 2];", 2, "upper bound is below"),
        ("  g0 <goal> Goal.goals.assemble();\n  BEFORE [0, 1] g0;", 3, "expected a token"),
    ],
)
def test_malformed_problems_fail_at_the_right_line(
    domain: Domain, body: str, line: int, fragment: str
) -> None:
    with pytest.raises(DomainFormatError) as caught:
        read_pdl(_problem(body), domain, source="p.pdl")
    assert caught.value.line == line, str(caught.value)
    assert fragment in caught.value.reason


def test_a_domain_file_is_not_a_problem(domain: Domain) -> None:
    with pytest.raises(DomainFormatError, match="holds a DOMAIN but no PROBLEM"):
        read_pdl("DOMAIN d { TEMPORAL_MODULE t = [0, 10], 100; }", domain)
