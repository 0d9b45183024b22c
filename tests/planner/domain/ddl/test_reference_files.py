"""Every SHAREWORK DDL/PDL file reads into the IR with the facts DDL.md and SOHO.md §6 state."""

from __future__ import annotations

from collections import Counter
from functools import cache
from pathlib import Path

import pytest

from planner.domain import (
    Bounds,
    Controllability,
    Domain,
    DomainReading,
    EnumerationParameterType,
    FormatWarningKind,
    NumericParameterType,
    ParameterConstraint,
    ParameterOperator,
    ProblemTokenKind,
    RelationKind,
    TimelineRole,
    domain_from_json,
    domain_to_json,
    read_ddl,
    read_domain_file_with_warnings,
    read_pdl,
    read_problem_file_with_warnings,
    write_ddl,
    write_pdl,
)
from tests.conftest import reference_file

pytestmark = pytest.mark.needs_reference

DOMAINS = ["prod_knowledge_cembre_v0.6.ddl", "hrc_cembre_v1.3.ddl", "hrc_goizper_v2.0.ddl"]
PAIRS = [
    ("hrc_cembre_v1.3.ddl", "hrc_cembre_v1.3.pdl"),
    ("hrc_goizper_v2.0.ddl", "hrc_goizper.pdl"),
]


@cache
def _reading(name: str) -> DomainReading:
    return read_domain_file_with_warnings(_path(name))


def _path(name: str) -> Path:
    return reference_file(f"platinum/{name}")


def _relations(domain: Domain) -> Counter[RelationKind]:
    return Counter(r.kind for rule in domain.rules for r in rule.relations)


def test_prod_knowledge_maps_as_soho_md_section_6_counts() -> None:
    reading = _reading("prod_knowledge_cembre_v0.6.ddl")
    domain = reading.domain
    assert (domain.name, domain.origin, domain.horizon) == (
        "KNOWLEDGE_PRODUCTION_AUTHORING_GEN",
        0,
        1000,
    )
    assert len(domain.state_variables) == 19
    assert sum(len(sv.values) for sv in domain.state_variables) == 182
    assert len(domain.rules) == 177
    assert len(set(domain.rules)) == 126
    assert _relations(domain) == {
        RelationKind.CONTAINS: 225,
        RelationKind.DURING: 90,
        RelationKind.BEFORE: 48,
    }
    worker, cobot, goal = (domain.state_variable(c) for c in ("Worker", "Cobot", "Goal"))
    assert len(worker.values) == 40 and worker.values[-1].name == "Idle"
    assert len(cobot.values) == 23 and cobot.values[-1].name == "Idle"
    assert [v.name for v in goal.values] == ["goal_a1653", "goal_a1652", "goal_a1610", "Idle"]
    tasks = [v for v in worker.values if v.name != "Idle"]
    assert {v.duration for v in tasks} == {Bounds(10, 20)}
    assert {v.controllability for v in tasks} == {Controllability.PARTIALLY_CONTROLLABLE}
    assert {v.duration for v in cobot.values if v.name != "Idle"} == {Bounds(20, 26)}
    assert worker.value("Idle").duration == Bounds(1, None)
    assert goal.role is TimelineRole.FUNCTIONAL and worker.role is TimelineRole.PRIMITIVE
    level2 = [r for r in domain.rules if r.component.endswith("L2")]
    level3 = [r for r in domain.rules if r.component.endswith("L3")]
    assert (len(level2), len(set(level2)), len(level3), len(set(level3))) == (90, 61, 66, 44)
    assert len(domain.rules_for("Goal", "goal_a1653")) == 1


def test_prod_knowledge_warnings_name_the_redeclared_components() -> None:
    warnings = _reading("prod_knowledge_cembre_v0.6.ddl").warnings
    assert {w.kind for w in warnings} == {FormatWarningKind.REDECLARED_COMPONENT}
    counts = Counter(w.subject for w in warnings)
    thrice = ["p0", "p1", "p2", "p3", "Goal", "Worker", "Cobot"] + [
        f"ProductionG0L{k}" for k in range(4)
    ]
    assert counts == {
        **dict.fromkeys(thrice, 2),
        **{f"ProductionG1L{k}": 1 for k in range(4)},
    }
    assert sum(counts.values()) == 45 - 19
    assert all(
        w.path is not None and w.path.name == "prod_knowledge_cembre_v0.6.ddl" for w in warnings
    )
    assert warnings[0].line == 1357


def test_hrc_cembre_collapses_its_duplicate_value() -> None:
    reading = _reading("hrc_cembre_v1.3.ddl")
    domain = reading.domain
    assert len(domain.state_variables) == 20
    assert len(domain.rules) == 76
    worker = domain.state_variable("Worker")
    names = [v.name for v in worker.values]
    assert len(names) == 36 and names.count("pickplace-p0-p1-1121") == 1
    assert Counter(s.value for s in worker.value("Idle").successors)["pickplace-p0-p1-1121"] == 1
    kinds = Counter(w.kind for w in reading.warnings)
    assert kinds == {
        FormatWarningKind.REDECLARED_COMPONENT: 28,
        FormatWarningKind.DUPLICATE_VALUE: 2,
        FormatWarningKind.DUPLICATE_SUCCESSOR: 1,
    }
    assert {w.subject for w in reading.warnings if w.kind is FormatWarningKind.DUPLICATE_VALUE} == {
        "WorkerVariableType._pickplace-p0-p1-1121"
    }
    assert _relations(domain) == {
        RelationKind.CONTAINS: 108,
        RelationKind.BEFORE: 32,
        RelationKind.DURING: 19,
    }


def test_hrc_cembre_problem_reads_with_its_timeline_quirk() -> None:
    domain = _reading("hrc_cembre_v1.3.ddl").domain
    reading = read_problem_file_with_warnings(_path("hrc_cembre_v1.3.pdl"), domain)
    problem = reading.problem
    assert [t.id for t in problem.facts] == ["f0", "f1", "f2", "f3", "f4", "f5"]
    (goal,) = problem.goals
    assert (goal.component, goal.value, goal.start) == ("Goal", "goal_cembre", Bounds(0, None))
    assert problem.facts[2].timeline == "position0_state"  # the file says Position0.p0
    assert [w.kind for w in reading.warnings] == [FormatWarningKind.TIMELINE_MISMATCH] * 4
    assert [w.line for w in reading.warnings] == [6, 7, 8, 9]


def test_goizper_has_parameters() -> None:
    reading = _reading("hrc_goizper_v2.0.ddl")
    domain = reading.domain
    assert reading.warnings == ()
    assert domain.horizon == 10000
    assert domain.parameter_types == (
        EnumerationParameterType("holes", tuple(f"h{k}" for k in range(1, 9))),
        NumericParameterType("pose", 0, 10000),
    )
    motion = domain.state_variable("CobotMotion")
    move = motion.value("MoveToPose")
    assert move.controllability is Controllability.PARTIALLY_CONTROLLABLE
    assert move.transition_constraints == (
        ParameterConstraint("?pose", ParameterOperator.EQ, "?goal"),
    )
    assert domain.state_variable("Goal").value("screw-goal").parameter_types == ("holes",)
    (screw_h1,) = domain.rules_for("ProductionL1", "doCollaborativeScrewH1")
    assert [t.id for t in screw_h1.tokens] == ["d1", "d0"]  # d0 is used before it is declared
    assert screw_h1.parameter_constraints == (
        ParameterConstraint("?hh", ParameterOperator.EQ, "h1"),
        ParameterConstraint("?hr", ParameterOperator.EQ, "h1"),
    )
    assert len(domain.rules) == 16


def test_goizper_problem_binds_parameters() -> None:
    domain = _reading("hrc_goizper_v2.0.ddl").domain
    reading = read_problem_file_with_warnings(_path("hrc_goizper.pdl"), domain)
    problem = reading.problem
    assert reading.warnings == ()
    assert [(t.id, t.kind) for t in problem.tokens][-1] == ("g0", ProblemTokenKind.GOAL)
    assert problem.tokens[1].arguments == ("?pose0",)
    assert problem.parameter_constraints == (
        ParameterConstraint("?pose0", ParameterOperator.EQ, "0"),
        ParameterConstraint("?goal", ParameterOperator.EQ, "112"),
    )


@pytest.mark.parametrize("name", DOMAINS)
def test_rewritten_domains_read_back_identically(name: str) -> None:
    domain = _reading(name).domain
    text = write_ddl(domain)
    assert read_ddl(text) == domain
    assert domain_from_json(domain_to_json(domain)) == domain
    assert write_ddl(read_ddl(text)) == text


@pytest.mark.parametrize(("domain_name", "problem_name"), PAIRS)
def test_rewritten_problems_read_back_identically(domain_name: str, problem_name: str) -> None:
    domain = _reading(domain_name).domain
    problem = read_problem_file_with_warnings(_path(problem_name), domain).problem
    assert read_pdl(write_pdl(problem, domain), domain) == problem
