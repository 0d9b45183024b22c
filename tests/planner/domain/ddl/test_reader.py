"""DDL → IR: the mapping of DDL.md §1.4 and every quirk of real files it must accept (§1.6)."""

from __future__ import annotations

import pytest

from planner.domain import (
    ANY_DISTANCE,
    Bounds,
    Controllability,
    DomainFormatError,
    DomainReading,
    EnumerationParameterType,
    FormatWarningKind,
    NumericParameterType,
    ParameterConstraint,
    ParameterOperator,
    RelationKind,
    Successor,
    TimelineRole,
    TokenMarker,
    read_ddl,
    read_ddl_with_warnings,
)

HEADER = "DOMAIN cell {\n\tTEMPORAL_MODULE temporal_module = [0, 1000], 100;\n"
ROBOT_TYPE = """
\tCOMP_TYPE SingletonStateVariable RobotType (_pick(), place(), Idle()) {
\t\tVALUE _pick() [1, 10] MEETS { Idle(); }
\t\tVALUE place() [2, 2000] MEETS { Idle(); }
\t\tVALUE Idle() [1, + INF] MEETS { _pick(); place(); }
\t}
"""
GOAL_TYPE = """
\tCOMP_TYPE SingletonStateVariable GoalType (g(), Idle()) {
\t\tVALUE g() [1, +INF] MEETS { Idle(); }
\t\tVALUE Idle() [1, +INF] MEETS { g(); }
\t}
"""
COMPONENTS = """
\tCOMPONENT Robot {FLEXIBLE tasks(primitive)} : RobotType;
\tCOMPONENT Goal {FLEXIBLE goals(functional)} : GoalType;
"""


def _read(body: str) -> DomainReading:
    return read_ddl_with_warnings(HEADER + body + "\n}\n", source="cell.ddl")


def _kinds(reading: DomainReading) -> list[FormatWarningKind]:
    return [w.kind for w in reading.warnings]


def test_values_roles_durations_and_controllability() -> None:
    reading = _read(ROBOT_TYPE + GOAL_TYPE + COMPONENTS)
    assert reading.warnings == ()
    domain = reading.domain
    assert (domain.name, domain.origin, domain.horizon) == ("cell", 0, 1000)
    robot = domain.state_variable("Robot")
    assert robot.role is TimelineRole.PRIMITIVE
    assert domain.state_variable("Goal").role is TimelineRole.FUNCTIONAL
    assert [v.name for v in robot.values] == ["pick", "place", "Idle"]
    pick, place, idle = robot.values
    assert pick.controllability is Controllability.PARTIALLY_CONTROLLABLE
    assert place.controllability is Controllability.CONTROLLABLE
    assert idle.duration == Bounds(1, None)  # `[1, + INF]`: +INF stays unbounded
    assert place.duration == Bounds(2, 2000)  # above the horizon: kept, the planner clamps
    assert idle.successors == (Successor("pick"), Successor("place"))


def test_uncontrollable_timelines_are_external_and_their_values_uncontrollable() -> None:
    domain = read_ddl(
        HEADER + ROBOT_TYPE + "\tCOMPONENT Human {FLEXIBLE ops(uncontrollable)} : RobotType;\n}"
    )
    human = domain.state_variable("Human")
    assert human.role is TimelineRole.EXTERNAL
    assert {v.controllability for v in human.values} == {Controllability.UNCONTROLLABLE}


def test_a_type_shared_by_external_and_other_timelines_warns() -> None:
    reading = _read(
        ROBOT_TYPE
        + "\tCOMPONENT Human {FLEXIBLE ops(uncontrollable)} : RobotType;\n"
        + "\tCOMPONENT Robot {FLEXIBLE tasks(primitive)} : RobotType;\n"
    )
    assert _kinds(reading) == [FormatWarningKind.SHARED_EXTERNAL_TYPE]
    assert reading.domain.state_variable("Human").value("pick").controllability is (
        Controllability.PARTIALLY_CONTROLLABLE
    )


def test_redeclarations_keep_the_first_place_and_the_last_content() -> None:
    reading = _read(
        ROBOT_TYPE
        + GOAL_TYPE
        + COMPONENTS
        + "\tCOMPONENT Robot {FLEXIBLE arm(primitive)} : RobotType;\n"
        + "\tCOMP_TYPE SingletonStateVariable GoalType (h(), Idle()) {\n"
        + "\t\tVALUE h() [1, 5] MEETS { Idle(); } VALUE Idle() [1, +INF] MEETS { h(); } }\n"
    )
    domain = reading.domain
    assert [sv.component for sv in domain.state_variables] == ["Robot", "Goal"]
    assert domain.state_variable("Robot").timeline == "arm"
    assert [v.name for v in domain.state_variable("Goal").values] == ["h", "Idle"]
    assert _kinds(reading) == [
        FormatWarningKind.REDECLARED_COMPONENT,
        FormatWarningKind.REDECLARED_TYPE,
    ]
    first = reading.warnings[0]
    assert (first.subject, first.line) == ("Robot", 17)
    assert "first on line 15" in first.message
    assert str(first).startswith("cell.ddl:17:2: COMPONENT Robot is declared again")


def test_synchronize_blocks_append_and_may_precede_types() -> None:
    domain = read_ddl(
        HEADER
        + "\tSYNCHRONIZE Goal.goals { VALUE g() { d0 Robot.tasks._pick(); "
        + "CONTAINS [0, +INF] [0, +INF] d0; } }\n"
        + COMPONENTS
        + "\tSYNCHRONIZE Goal.goals { VALUE g() { d0 Robot.tasks.place(); "
        + "contains [0, +INF] [0, +INF] d0; } }\n"
        + ROBOT_TYPE
        + GOAL_TYPE
        + "}"
    )
    assert [rule.tokens[0].value for rule in domain.rules] == ["pick", "place"]
    assert [rule_id for rule_id, _ in domain.rule_ids()] == ["Goal.g#0", "Goal.g#1"]
    assert domain.rules[1].relations[0].kind is RelationKind.CONTAINS


def test_rules_map_tokens_relations_markers_and_forward_references() -> None:
    domain = read_ddl(
        HEADER
        + ROBOT_TYPE
        + GOAL_TYPE
        + COMPONENTS
        + """
\tSYNCHRONIZE Goal.goals {
\t\tVALUE <!> g() {
\t\t\tCONTAINS [0, +INF] [0, +INF] d1;
\t\t\td0 BEFORE [0, +INF] d1;
\t\t\td0 <?> Robot.tasks._pick();
\t\t\td1 <!> Robot.tasks.place();
\t\t\tMET-BY d0;
\t\t}
\t}
}"""
    )
    (rule,) = domain.rules
    assert rule.trigger_markers == (TokenMarker.FORCE_EXPANSION,)
    assert [(t.id, t.value, t.markers) for t in rule.tokens] == [
        ("d0", "pick", (TokenMarker.FORCE_UNIFICATION,)),
        ("d1", "place", (TokenMarker.FORCE_EXPANSION,)),
    ]
    assert [(r.kind, r.source, r.target, r.bounds) for r in rule.relations] == [
        (RelationKind.CONTAINS, None, "d1", (ANY_DISTANCE, ANY_DISTANCE)),
        (RelationKind.BEFORE, "d0", "d1", (ANY_DISTANCE,)),
        (RelationKind.MET_BY, None, "d0", ()),
    ]


def test_duplicate_values_and_successors_collapse_with_warnings() -> None:
    reading = _read(
        "\tCOMP_TYPE SingletonStateVariable W (_a(), _a(), Idle()) {\n"
        "\t\tVALUE _a() [1, 35] MEETS { Idle(); }\n"
        "\t\tVALUE _a() [1, 35] MEETS { Idle(); }\n"
        "\t\tVALUE Idle() [1, +INF] MEETS { _a(); _a(); }\n"
        "\t}\n"
        "\tCOMPONENT Worker {FLEXIBLE operations(primitive)} : W;\n"
    )
    worker = reading.domain.state_variable("Worker")
    assert [v.name for v in worker.values] == ["a", "Idle"]
    assert worker.value("Idle").successors == (Successor("a"),)
    assert _kinds(reading) == [
        FormatWarningKind.DUPLICATE_VALUE,
        FormatWarningKind.DUPLICATE_VALUE,
        FormatWarningKind.DUPLICATE_SUCCESSOR,
    ]
    assert [w.line for w in reading.warnings] == [3, 5, 6]


def test_values_without_a_value_block_are_dropped_with_warnings() -> None:
    reading = _read(
        "\tCOMP_TYPE SingletonStateVariable W (a(), ghost(), Idle()) {\n"
        "\t\tVALUE a() [1, 3] MEETS { Idle(); }\n"
        "\t\tVALUE Idle() [1, +INF] MEETS { a(); ghost(); }\n"
        "\t}\n"
        "\tCOMPONENT Worker {FLEXIBLE operations(primitive)} : W;\n"
    )
    worker = reading.domain.state_variable("Worker")
    assert [v.name for v in worker.values] == ["a", "Idle"]
    assert worker.value("Idle").successors == (Successor("a"),)
    assert _kinds(reading) == [FormatWarningKind.VALUE_WITHOUT_BLOCK] * 2
    assert {w.subject for w in reading.warnings} == {"W.ghost"}


def test_parameters_map_to_types_variables_and_constraints() -> None:
    domain = read_ddl(
        HEADER
        + """
\tPAR_TYPE EnumerationParameterType holes = {h1, h2, };
\tPAR_TYPE NumericParameterType pose = [0, 10000];
\tCOMP_TYPE SingletonStateVariable Arm (At(pose), _Move(pose), Screw(holes)) {
\t\tVALUE At(?p) [1, +INF] MEETS { _Move(?goal); Screw(?h = h2); }
\t\tVALUE _Move(?goal) [1, 100] MEETS { At(?pose); ?pose = ?goal; }
\t\tVALUE Screw(?h) [1, 5] MEETS { At(?p); }
\t}
\tCOMPONENT Cobot {FLEXIBLE arm(primitive)} : Arm;
\tSYNCHRONIZE Cobot.arm {
\t\tVALUE Screw(?hole) {
\t\t\td0 Cobot.arm._Move(?g = 3);
\t\t\tCONTAINS [0, +INF] [0, +INF] d0;
\t\t\t?hole != h1;
\t\t}
\t}
}"""
    )
    holes, pose = domain.parameter_types
    assert holes == EnumerationParameterType("holes", ("h1", "h2"))
    assert pose == NumericParameterType("pose", 0, 10000)
    arm = domain.state_variable("Cobot")
    at, move, screw = arm.values
    assert screw.controllability is Controllability.CONTROLLABLE
    assert (move.parameter_types, move.parameter_variables) == (("pose",), ("?goal",))
    assert move.transition_constraints == (
        ParameterConstraint("?pose", ParameterOperator.EQ, "?goal"),
    )
    assert at.successors == (Successor("Move", ("?goal",)), Successor("Screw", ("?h",)))
    assert at.transition_constraints == (ParameterConstraint("?h", ParameterOperator.EQ, "h2"),)
    (rule,) = domain.rules
    assert rule.trigger_arguments == ("?hole",)
    assert rule.tokens[0].arguments == ("?g",)
    assert rule.parameter_constraints == (
        ParameterConstraint("?g", ParameterOperator.EQ, "3"),
        ParameterConstraint("?hole", ParameterOperator.NE, "h1"),
    )


def test_ground_state_variables_map_like_singletons() -> None:
    domain = read_ddl(
        HEADER
        + "\tCOMP_TYPE SimpleGroundStateVariable Door (Open(), Shut()) {\n"
        + "\t\tVALUE Open() [1, 5] MEETS { Shut(); } VALUE Shut() [1, +INF] }\n"
        + "\tCOMPONENT D {FLEXIBLE state(primitive)} : Door;\n}"
    )
    assert domain.state_variable("D").value("Shut").successors == ()


def test_timeline_names_that_do_not_match_warn_and_use_the_component() -> None:
    reading = _read(
        ROBOT_TYPE
        + GOAL_TYPE
        + COMPONENTS
        + "\tSYNCHRONIZE Goal.goal { VALUE g() { d0 Robot.task._pick(); } }\n"
    )
    assert _kinds(reading) == [FormatWarningKind.TIMELINE_MISMATCH] * 2
    rule = reading.domain.rules[0]
    assert (rule.timeline, rule.tokens[0].timeline) == ("goals", "tasks")


def test_unused_types_warn_and_are_not_kept() -> None:
    reading = _read(ROBOT_TYPE + GOAL_TYPE + COMPONENTS.splitlines()[1] + "\n")
    assert _kinds(reading) == [FormatWarningKind.UNUSED_TYPE]
    assert reading.warnings[0].subject == "GoalType"
    assert [sv.type_name for sv in reading.domain.state_variables] == ["RobotType"]


def test_a_trailing_problem_is_ignored_with_a_warning() -> None:
    reading = read_ddl_with_warnings(
        HEADER + ROBOT_TYPE + COMPONENTS.splitlines()[1] + "\n}\nPROBLEM p (DOMAIN cell) { }"
    )
    assert _kinds(reading) == [FormatWarningKind.IGNORED_PART]


@pytest.mark.parametrize(
    ("body", "line", "fragment"),
    [
        ("\tCOMP_TYPE RenewableResource Tool (2)\n", 3, "resources are not supported yet"),
        (
            ROBOT_TYPE
            + COMPONENTS.splitlines()[1]
            + "\n\tSYNCHRONIZE Robot.tasks { VALUE _pick() { r0 Robot.tasks.REQUIREMENT(?x); } }",
            10,
            "resources are not supported yet: REQUIREMENT",
        ),
        ("\tCOMPONENT R {FLEXIBLE t(primitive)} : Nope;\n", 3, "which no COMP_TYPE declares"),
        (
            ROBOT_TYPE + "\tCOMPONENT R {FLEXIBLE a(primitive) FLEXIBLE b(primitive)} : RobotType;",
            9,
            "declares 2 timelines",
        ),
        (
            ROBOT_TYPE + GOAL_TYPE + COMPONENTS + "\tSYNCHRONIZE Goal.goals { VALUE nope() {} }",
            17,
            "Goal has no value nope; its values are g, Idle",
        ),
        (
            ROBOT_TYPE
            + GOAL_TYPE
            + COMPONENTS
            + "\tSYNCHRONIZE Goal.goals { VALUE g() { d0 Robot.tasks.pick(); } }",
            17,
            "Robot has no value pick (did you mean _pick?",
        ),
        (
            ROBOT_TYPE
            + GOAL_TYPE
            + COMPONENTS
            + "\tSYNCHRONIZE Goal.goals { VALUE g() { d0 Robot.tasks.place(); "
            + "d0 Robot.tasks.place(); } }",
            17,
            "token id d0 is declared twice",
        ),
        (
            ROBOT_TYPE
            + GOAL_TYPE
            + COMPONENTS
            + "\tSYNCHRONIZE Goal.goals {\n VALUE g() {\n  BEFORE [0, 1] d7;\n } }",
            19,
            "BEFORE names token d7, which the rule on Goal.g does not declare",
        ),
        (
            ROBOT_TYPE
            + GOAL_TYPE
            + COMPONENTS
            + "\tSYNCHRONIZE Goal.goals { VALUE g() { d0 Robot.tasks.place() AT [0,1] [0,1] [0,1]; "
            + "} }",
            17,
            "AT time windows are for problems",
        ),
        (
            "\tCOMP_TYPE SingletonStateVariable W (x(), _x()) {\n"
            "\t\tVALUE x() [1, 3] MEETS { }\n\t\tVALUE _x() [1, 3] MEETS { } }",
            5,
            "values x and _x of W are the same value",
        ),
        (
            "\tCOMP_TYPE SingletonStateVariable W (x()) {\n\t\tVALUE x() [5, 3] MEETS { } }",
            4,
            "upper bound is below the lower bound",
        ),
        (
            "\tCOMP_TYPE SingletonStateVariable W (x(holes)) {\n\t\tVALUE x(?h) [1, 3] MEETS { } }",
            3,
            "parameter type holes, which no PAR_TYPE declares",
        ),
        (
            "\tCOMP_TYPE SingletonStateVariable W (x()) {\n"
            "\t\tVALUE x() [1, 3] MEETS { y(); } }\n\tCOMPONENT C {FLEXIBLE t(primitive)} : W;",
            4,
            "successor y of x is not a value of W",
        ),
        (
            ROBOT_TYPE
            + GOAL_TYPE
            + COMPONENTS
            + "\tSYNCHRONIZE Goal.goals { VALUE g() { d0 <later> Robot.tasks.place(); } }",
            17,
            "unknown token marker <later>",
        ),
    ],
)
def test_malformed_domains_fail_at_the_right_line(body: str, line: int, fragment: str) -> None:
    with pytest.raises(DomainFormatError) as caught:
        _read(body)
    assert caught.value.line == line, str(caught.value)
    assert fragment in caught.value.reason
    assert caught.value.path is not None and caught.value.path.name == "cell.ddl"


def test_the_temporal_module_must_be_finite_and_increasing() -> None:
    with pytest.raises(DomainFormatError, match="must be finite"):
        read_ddl("DOMAIN d { TEMPORAL_MODULE t = [0, +INF], 100; }")
    with pytest.raises(DomainFormatError, match="horizon 5 must exceed the origin 5"):
        read_ddl("DOMAIN d { TEMPORAL_MODULE t = [5, 5], 100; }")


def test_a_problem_file_is_not_a_domain() -> None:
    with pytest.raises(DomainFormatError, match="holds a PROBLEM, not a DOMAIN"):
        read_ddl("PROBLEM p (DOMAIN d) { }")
