"""The recursive-descent parser: every production of DDL.md §1.2, and what it expects."""

from __future__ import annotations

import math

import pytest

from planner.domain import DomainFormatError
from planner.domain.ddl.parser import parse, parse_expression
from planner.domain.ddl.syntax import (
    ComponentDecl,
    CompTypeDecl,
    CompTypeKind,
    ParTypeDecl,
    ParTypeKind,
    SynchronizeDecl,
)

HEADER = "DOMAIN d {\n\tTEMPORAL_MODULE tm = [0, 100], 100;\n"


def _domain(body: str) -> list[object]:
    parsed = parse(HEADER + body + "\n}")
    assert parsed.domain is not None
    return list(parsed.domain.elements)


def test_temporal_module_and_par_types() -> None:
    elements = _domain(
        "PAR_TYPE EnumerationParameterType holes = {h1, h2, h3, };\n"
        "PAR_TYPE NumericParameterType pose = [-INF, + 10];"
    )
    assert elements == [
        ParTypeDecl(ParTypeKind.ENUMERATION, "holes", None, None, ("h1", "h2", "h3"), len(HEADER)),
        ParTypeDecl(ParTypeKind.NUMERIC, "pose", -math.inf, 10, (), len(HEADER) + 58),
    ]


def test_state_variable_types_with_parameters_and_constraints() -> None:
    (decl,) = _domain(
        "COMP_TYPE SingletonStateVariable T (At(pose), _Move(pose), Idle(),) {\n"
        "  VALUE _Move(?goal) [1, 100] MEETS { At(?pose); ?pose = ?goal; }\n"
        "  VALUE Idle() [1, + INF] MEETS { }\n"
        "}"
    )
    assert isinstance(decl, CompTypeDecl)
    assert [s.name for s in decl.signature] == ["At", "_Move", "Idle"]
    move, idle = decl.blocks
    assert move.decision.arguments[0].variable == "?goal"
    assert [s.name for s in move.successors] == ["At"]
    assert (move.constraints[0].left, move.constraints[0].right) == ("?pose", "?goal")
    assert idle.duration.upper == math.inf


def test_ground_state_variables_and_resources_parse() -> None:
    ground, renewable, consumable = _domain(
        "COMP_TYPE SimpleGroundStateVariable G (A(), B()) { VALUE A() [1, 2] VALUE B() [1, 2] "
        "MEETS { A(); } }\n"
        "COMP_TYPE RenewableResource R (3)\n"
        "COMP_TYPE ConsumableResource C (0, 10, 5)"
    )
    assert isinstance(ground, CompTypeDecl) and ground.kind is CompTypeKind.GROUND
    assert ground.blocks[0].successors == ()
    assert isinstance(renewable, CompTypeDecl) and renewable.capacities == (3,)
    assert isinstance(consumable, CompTypeDecl) and consumable.capacities == (0, 10, 5)


def test_components_and_synchronizations() -> None:
    component, sync = _domain(
        "COMPONENT Robot {FLEXIBLE task(primitive)} : RT;\n"
        "SYNCHRONIZE Robot.task {\n"
        "  VALUE <!> Do(?x = 3) {\n"
        "    CONTAINS [0, +INF] [0, +INF] d1;\n"
        "    d1 <?> Human.op._Pick(?y) ;\n"
        "    d1 before [0, 5] d2; d2 Human.op.Idle();\n"
        "    MEETS d2; d1 contains [0, 1] [2, +INF] d2; ?y != h1; 2*?x <= ?y + 3 - ?z;\n"
        "  }\n"
        "}"
    )
    assert isinstance(component, ComponentDecl)
    assert (component.name, component.type_name) == ("Robot", "RT")
    assert component.timelines[0].parameters == ("primitive",)
    assert isinstance(sync, SynchronizeDecl)
    (rule,) = sync.rules
    assert rule.trigger.markers == ("!",)
    assert rule.trigger.arguments[0].binding == "3"
    assert [(t.id, t.markers, t.decision.name) for t in rule.tokens] == [
        ("d1", ("?",), "_Pick"),
        ("d2", (), "Idle"),
    ]
    assert [(r.name, r.source, r.target, len(r.ranges)) for r in rule.relations] == [
        ("CONTAINS", None, "d1", 2),
        ("before", "d1", "d2", 1),
        ("MEETS", None, "d2", 0),
        ("contains", "d1", "d2", 2),
    ]
    assert [(c.left, c.operator, c.right) for c in rule.constraints] == [
        ("?y", "!=", "h1"),
        ("2*?x", "<=", "?y + 3 - ?z"),
    ]


def test_relation_arity_is_checked_where_the_relation_is() -> None:
    with pytest.raises(DomainFormatError) as caught:
        _domain("SYNCHRONIZE A.t {\n VALUE v() {\n  d0 A.t.w();\n  CONTAINS [0, 1] d0;\n }\n}")
    assert caught.value.line == 6
    assert "CONTAINS takes 2 distance range(s) [lower, upper], found 1" in caught.value.reason


def test_problems_parse_with_windows_relations_and_bindings() -> None:
    parsed = parse(
        "PROBLEM p (DOMAIN d) {\n"
        "  f0 <fact> W.ops.Idle() AT [0, 0] [0, +INF] [1, +INF];\n"
        "  g0 <goal> G.goals.g(?x);\n"
        "  g0 BEFORE [0, +INF] g1;\n"
        "  ?x = -3;\n"
        "}"
    )
    assert parsed.domain is None and parsed.problem is not None
    f0, g0 = parsed.problem.tokens
    assert f0.at is not None and f0.at[1].upper == math.inf
    assert g0.at is None
    assert parsed.problem.constraints[0].right == "-3"


@pytest.mark.parametrize(
    ("text", "left", "normal"),
    [
        ("?x", True, "?x"),
        ("-2 * ?x", True, "-2*?x"),
        ("+ INF", False, "+INF"),
        ("INF", False, "+INF"),
        ("- INF", False, "-INF"),
        ("007", False, "7"),
        ("?y+3-2*?z", False, "?y + 3 - 2*?z"),
        ("h1", False, "h1"),
    ],
)
def test_constraint_sides_have_one_normal_form(text: str, left: bool, normal: str) -> None:
    assert parse_expression(text, left=left) == normal


@pytest.mark.parametrize(
    ("body", "line", "column", "expected"),
    [
        ("COMP_TYPE Singleton T (A()) {}", 3, 11, "expected SingletonStateVariable"),
        ("COMPONENT C {FLEXIBLE t(primitive)} T;", 3, 37, "expected ':' and the component type"),
        ("COMPONENT C {FLEXIBLE t(primitive)} : T", 4, 1, "expected ';' ending the COMPONENT"),
        ("SYNCHRONIZE C.t { }", 3, 19, "expected VALUE trigger() { … }, found punctuation '}'"),
        ("SYNCHRONIZE C.t { VALUE v() { d0 C.t.w() } }", 3, 42, "expected ';' ending"),
        ("SYNCHRONIZE C.t { VALUE v() { d0 d1; } }", 3, 31, "expected a token (id Component"),
        ("PAR_TYPE NumericParameterType p = [0, x];", 3, 39, "expected a number or INF"),
        (
            "COMP_TYPE SingletonStateVariable T (A()) { VALUE A() [-1, 2] MEETS {} }",
            3,
            55,
            "expected a number ≥ 0 or +INF",
        ),
        (
            "COMP_TYPE SingletonStateVariable T (A()) { VALUE A() [1, 2] }",
            3,
            61,
            "expected MEETS { successors } after A's duration",
        ),
        ("BOGUS", 3, 1, "expected PAR_TYPE, COMP_TYPE, COMPONENT, SYNCHRONIZE or '}'"),
    ],
)
def test_syntax_errors_say_what_was_expected_and_where(
    body: str, line: int, column: int, expected: str
) -> None:
    with pytest.raises(DomainFormatError) as caught:
        parse(HEADER + body + "\n}", source="x.ddl")
    assert (caught.value.line, caught.value.column) == (line, column)
    assert expected in caught.value.reason
    assert str(caught.value).startswith(f"x.ddl:{line}:{column}: expected")


def test_a_file_holds_a_domain_or_a_problem_and_nothing_after() -> None:
    with pytest.raises(DomainFormatError, match="expected DOMAIN or PROBLEM"):
        parse("// nothing but a comment\n")
    with pytest.raises(DomainFormatError, match="expected the end of the file"):
        parse(HEADER + "}\n}")
