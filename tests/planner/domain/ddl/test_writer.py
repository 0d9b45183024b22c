"""IR → DDL/PDL: the reference files' layout, the `_` prefix, and what DDL refuses to spell."""

from __future__ import annotations

import dataclasses
import json

import pytest

from planner.domain import (
    Bounds,
    Controllability,
    Domain,
    DomainFormatError,
    EnumerationParameterType,
    ParameterConstraint,
    ParameterOperator,
    StateVariable,
    Successor,
    SynchronizationRule,
    TimelineRole,
    TokenSpec,
    Value,
    read_ddl,
    read_pdl,
    write_ddl,
    write_pdl,
)
from planner.domain.ddl.comment_block import find_comment_block
from planner.domain.json_schema import SchemaLocation, SchemaName
from tests.planner.domain.examples import small_cell_domain, small_cell_problem

BLOCK = SchemaLocation(SchemaName.DOMAIN, "ddlComment")


def _block(text: str) -> dict[str, object]:
    block = find_comment_block(text, source=None, schema=BLOCK, what="domain")
    assert block is not None
    return block.document


def test_layout_follows_the_reference_files() -> None:
    text = write_ddl(small_cell_domain())
    lines = text.splitlines()
    assert lines[0].startswith("// Planning domain small-cell (PLATINUm DDL v3)")
    assert "DOMAIN small-cell {" in lines
    assert "\tTEMPORAL_MODULE temporal_module = [0, 1000], 100;" in lines
    assert "\tPAR_TYPE EnumerationParameterType holes = {h1, h2};" in lines
    assert "\tCOMP_TYPE SingletonStateVariable WorkerType (Idle(), _pickplace-p0-p1()) {" in lines
    assert "\t\tVALUE _pickplace-p0-p1() [10, 20]" in lines
    assert "\t\tVALUE _screw(?h) [20, 26]" in lines
    assert "\t\tVALUE Idle() [1, +INF]" in lines
    assert "\tCOMPONENT Goal {FLEXIBLE goals(functional)} : GoalType;" in lines
    assert "\t\t\td1 Cobot.tasks._screw(?hole);" in lines
    assert "\t\t\tCONTAINS [0, +INF] [0, +INF] d0;" in lines
    assert "\t\t\td0 BEFORE [0, +INF] d1;" in lines
    assert "\t\t\t?hole = h1;" in lines
    assert lines[-1] == "}"
    assert not any(line.startswith("    ") for line in lines)  # tabs, as in the corpus


def test_one_comp_type_per_type_and_one_synchronize_block_per_timeline() -> None:
    base = small_cell_domain()
    second_position = dataclasses.replace(base.state_variables[3], component="p2", timeline="p2s")
    assemble = base.rules[0]
    rules = (
        assemble,
        SynchronizationRule("p2", "p2s", "Busy", (), ()),
        dataclasses.replace(assemble, tokens=assemble.tokens[:1], relations=assemble.relations[:1]),
    )
    domain = dataclasses.replace(
        base, state_variables=(*base.state_variables, second_position), rules=rules
    )
    text = write_ddl(domain)
    assert text.count("COMP_TYPE SingletonStateVariable PositionType") == 1
    assert text.count("SYNCHRONIZE Goal.goals {") == 1
    assert text.count("SYNCHRONIZE p2.p2s {") == 1
    assert _block(text)["rule_order"] == [0, 2, 1]  # the file groups Goal's two rules
    assert read_ddl(text) == domain


def test_controllability_beyond_the_prefix_goes_into_the_block() -> None:
    text = write_ddl(small_cell_domain())
    values = _block(text)["values"]
    assert values == {"WorkerType": {"pickplace-p0-p1": {"controllability": "u", "nominal": 12}}}
    assert read_ddl(text).state_variable("Worker").value("pickplace-p0-p1").controllability is (
        Controllability.UNCONTROLLABLE
    )


def test_external_controllable_values_are_recorded() -> None:
    external = StateVariable(
        "Env", "obs", TimelineRole.EXTERNAL, (Value("seen", Bounds(1, 5)),), "EnvType"
    )
    domain = Domain("d", 100, (external,))
    text = write_ddl(domain)
    assert "COMPONENT Env {FLEXIBLE obs(uncontrollable)} : EnvType;" in text
    assert _block(text)["values"] == {"EnvType": {"seen": {"controllability": "c"}}}
    assert read_ddl(text) == domain


def test_problem_layout_and_horizon() -> None:
    domain, problem = small_cell_domain(), small_cell_problem()
    text = write_pdl(problem, domain)
    lines = text.splitlines()
    assert lines[1] == '// @soho-cell {"schema_version": "1.0", "horizon": 600}'
    assert "PROBLEM assemble-once (DOMAIN small-cell) {" in lines
    assert "\tf0 <fact> Worker.operations.Idle() AT [0, 0] [0, +INF] [1, +INF];" in lines
    assert "\tg0 <goal> Goal.goals.assemble() AT [0, +INF] [0, +INF] [1, +INF];" in lines
    assert read_pdl(text, domain) == problem


def _with_value(value: Value, **domain_changes: object) -> Domain:
    sv = StateVariable("C", "tl", TimelineRole.PRIMITIVE, (value,), "T")
    return Domain("d", 100, (sv,), **domain_changes)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("domain", "fragment"),
    [
        (_with_value(Value("VALUE", Bounds(1, 2))), "value 'VALUE' is a DDL keyword"),
        (_with_value(Value("u", Bounds(1, 2))), "value 'u' is a DDL keyword"),
        (
            _with_value(Value("a", Bounds(1, 2), successors=(Successor("a", ("h1",)),))),
            "argument 'h1' of successor a of C.a is not a variable",
        ),
        (
            _with_value(Value("a", Bounds(1, 2), successors=(Successor("a"), Successor("a")))),
            "successor a of C.a is listed twice",
        ),
        (
            _with_value(
                Value(
                    "a",
                    Bounds(1, 2),
                    transition_constraints=(
                        ParameterConstraint("?x", ParameterOperator.EQ, "?y+1"),
                    ),
                )
            ),
            "write constraint side '?y+1' in C.a as '?y + 1'",
        ),
        (
            _with_value(
                Value(
                    "a",
                    Bounds(1, 2),
                    transition_constraints=(ParameterConstraint("h1", ParameterOperator.EQ, "?y"),),
                )
            ),
            "constraint 'h1' in C.a is not a DDL expression",
        ),
        (
            _with_value(Value("a", Bounds(1, 2), parameter_types=("holes",))),
            "C.a has parameter type holes, which is not declared",
        ),
        (
            _with_value(
                Value("a", Bounds(1, 2)), parameter_types=(EnumerationParameterType("e", ()),)
            ),
            "enumeration e has no values",
        ),
        (
            _with_value(
                Value("a", Bounds(1, 2)),
                parameter_types=(
                    EnumerationParameterType("e", ("x",)),
                    EnumerationParameterType("e", ("y",)),
                ),
            ),
            "parameter type e is declared twice",
        ),
        (
            _with_value(
                Value("a", Bounds(1, 2)),
                rules=(
                    SynchronizationRule("C", "tl", "a", (TokenSpec("BEFORE", "C", "tl", "a"),), ()),
                ),
            ),
            "token id in rule C.a#0 'BEFORE' is a DDL keyword",
        ),
    ],
)
def test_what_ddl_cannot_spell_is_refused(domain: Domain, fragment: str) -> None:
    with pytest.raises(DomainFormatError) as caught:
        write_ddl(domain)
    assert fragment in str(caught.value)
    assert str(caught.value).startswith("cannot write domain d as DDL: ")


def test_problems_over_unknown_values_are_refused() -> None:
    problem = dataclasses.replace(
        small_cell_problem(),
        tokens=(dataclasses.replace(small_cell_problem().tokens[0], value="Busy"),),
    )
    with pytest.raises(DomainFormatError, match="which domain small-cell does not declare"):
        write_pdl(problem, small_cell_domain())


def test_annotations_survive_with_non_ascii_and_newlines() -> None:
    domain = small_cell_domain()
    text = write_ddl(domain)
    assert text.isascii()
    notes = _block(text)["annotations"]
    assert json.dumps(notes)  # plain JSON
    assert read_ddl(text).annotations == domain.annotations
