"""Who does what: the worker's timeline holds exactly what this worker can do, alternatives per
capable agent, the relations of each interaction modality, and the errors for requests that
cannot be compiled."""

from __future__ import annotations

from dataclasses import replace

import pytest

import compiler
import soho
from planner.domain import Controllability
from tests.compiler.cells import CellBuilder, iri, station
from tests.compiler.rules_view import kinds, relations, rules_of


def _worker_values(result: compiler.CompilationResult) -> list[str]:
    return [v.name for v in result.domain.state_variable("Worker").values if v.name != "Idle"]


def test_the_worker_timeline_holds_exactly_the_functions_this_worker_can_perform() -> None:
    builder = station()
    builder.function(
        "f_screw_h",
        by=("novice", "expert", "nobody"),
        duration=30,
        at="p1",
        min_expertise=soho.Expertise.EXPERT,
    )
    knowledge = builder.build()
    novice = compiler.compile(knowledge, ["job"], "novice")
    expert = compiler.compile(knowledge, ["job"], "expert")
    assert _worker_values(expert) == ["f-finish", "f-place", "f-screw-h"]
    assert _worker_values(novice) == ["f-finish", "f-place"]
    # the novice's screw has only the robot alternative, and the compiler says why
    (rule,) = rules_of(novice.domain, "screw")
    assert kinds(rule, "CONTAINS") == {("screw", "screw_robot")}
    dropped = [
        d for d in novice.diagnostics if d.code is compiler.DiagnosticCode.ALTERNATIVE_DROPPED
    ]
    assert [d.iris[:2] for d in dropped] == [(iri("screw_worker"), iri("screw"))]
    assert len(rules_of(expert.domain, "screw")) == 2


def test_an_independent_task_has_one_rule_per_capable_agent() -> None:
    builder = station()
    builder.robot("r2")
    builder.function("f_screw_r", by=("r1", "r2"), duration=25, uncertainty=2, at="p1")
    result = compiler.compile(builder.build(), ["job"], "novice")
    rules = rules_of(result.domain, "screw_robot")
    assert sorted(r.tokens[0].component for r in rules) == ["Cobot_r1", "Cobot_r2"]
    timelines = {a.component: a.kind.value for a in result.domain.annotations.agents}
    assert timelines == {"Worker": "human", "Cobot_r1": "robot", "Cobot_r2": "robot"}


def _pair_cell(modality: soho.InteractionModality) -> CellBuilder:
    builder = CellBuilder().location("p1").robot("r1").worker("w", soho.Expertise.EXPERT)
    builder.function("f_h", by=("w",), duration=10, at="p1")
    builder.function("f_r", by=("r1",), duration=12, at="p1", classes=("Stabilize",))
    return builder.simple("both", "f_h", "f_r", modality=modality).goal("g", "both")


@pytest.mark.parametrize(
    ("modality", "expected"),
    [
        (soho.InteractionModality.SIMULTANEOUS, {("f-h", "START-START", "[0, 0]", "f-r")}),
        (soho.InteractionModality.SYNCHRONOUS, {("f-h", "EQUALS", "", "f-r")}),
        (
            soho.InteractionModality.SUPPORTIVE,
            {("f-r", "CONTAINS", "[0, +INF] [0, +INF]", "f-h")},
        ),
    ],
)
def test_two_agent_modalities_put_both_functions_in_one_rule_with_their_relation(
    modality: soho.InteractionModality, expected: set[tuple[str, str, str, str]]
) -> None:
    (rule,) = rules_of(compiler.compile(_pair_cell(modality).build(), ["g"], "w").domain, "both")
    assert {t.component for t in rule.tokens if t.value.startswith("f-")} == {"Worker", "Cobot"}
    between = {r for r in relations(rule) if r[0] != "both" and r[3] != "Busy"}
    assert between == expected


def test_a_sequential_hrc_task_takes_its_order_from_a_precedence_over_its_functions() -> None:
    builder = _pair_cell(soho.InteractionModality.SEQUENTIAL)
    unordered = rules_of(compiler.compile(builder.build(), ["g"], "w").domain, "both")
    assert sorted(tuple(kinds(r, "BEFORE")) for r in unordered) == [
        (("f-h", "f-r"),),
        (("f-r", "f-h"),),
    ]
    builder.precedence("robot_first", "both", "f_r", "f_h")
    (rule,) = rules_of(compiler.compile(builder.build(), ["g"], "w").domain, "both")
    assert kinds(rule, "BEFORE") == {("f-r", "f-h")}


def test_a_supporting_robot_holds_until_released_so_no_duration_is_too_short() -> None:
    builder = _pair_cell(soho.InteractionModality.SUPPORTIVE)
    builder.function(
        "f_r", by=("r1",), duration=5, uncertainty=0.5, at="p1", classes=("Stabilize",)
    )
    result = compiler.compile(builder.build(), ["g"], "w")
    held = result.domain.state_variable("Cobot").value("f-r")
    assert held.controllability is Controllability.CONTROLLABLE
    assert held.duration.upper is None  # the executive ends it when the worker is done
    assert held.duration.lower == 5  # still at least the robot's own least time (5 - 0.5 s)
    assert result.warnings() == ()


def test_a_supporting_worker_whose_longest_hold_is_too_short_is_warned_about() -> None:
    builder = _pair_cell(soho.InteractionModality.SUPPORTIVE)
    builder.function("f_h", by=("w",), duration=5, at="p1", classes=("Stabilize",))
    builder.function("f_r", by=("r1",), duration=60, at="p1")
    result = compiler.compile(builder.build(), ["g"], "w")
    assert [d.code for d in result.warnings()] == [compiler.DiagnosticCode.SUPPORT_TOO_SHORT]
    holder = result.domain.state_variable("Worker").value("f-h")
    assert holder.controllability is Controllability.UNCONTROLLABLE


def test_a_two_agent_task_without_a_human_and_a_robot_function_is_an_error() -> None:
    builder = CellBuilder().robot("r1").worker("w", soho.Expertise.EXPERT)
    builder.function("f_h", by=("w",)).function("f_h2", by=("w",))
    builder.simple("both", "f_h", "f_h2", modality=soho.InteractionModality.SIMULTANEOUS)
    builder.goal("g", "both")
    with pytest.raises(compiler.StructureError, match="needs exactly one human and one robot"):
        compiler.compile(builder.build(), ["g"], "w")


def test_unknown_goal_and_worker_list_the_known_ones() -> None:
    knowledge = station().build()
    with pytest.raises(compiler.UnknownGoalError, match=r"no goal 'J9' .*known: job \(J1\)"):
        compiler.compile(knowledge, ["J9"], "novice")
    with pytest.raises(compiler.UnknownWorkerError, match=r"known: expert .*nobody .*novice"):
        compiler.compile(knowledge, ["J1"], "dario")
    with pytest.raises(compiler.UnknownGoalError, match="no goal was requested"):
        compiler.compile(knowledge, [], "novice")


def test_goals_and_workers_are_found_by_iri_local_name_or_label() -> None:
    builder = station()
    builder.worker("w_anna", soho.Expertise.NOVICE, label="Anna")
    builder.functions = {
        k: replace(
            f,
            performers=(
                *f.performers,
                soho.Performer(iri("w_anna"), soho.AgentKind.HUMAN, soho.Provenance.ASSERTED),
            ),
        )
        if any(p.kind is soho.AgentKind.HUMAN for p in f.performers)
        else f
        for k, f in builder.functions.items()
    }
    knowledge = builder.build()
    by_label = compiler.compile(knowledge, ["J1"], "Anna")
    by_iri = compiler.compile(knowledge, [iri("job")], iri("w_anna"))
    assert by_label.domain == by_iri.domain
    assert by_label.domain.annotations.worker is not None
    assert by_label.domain.annotations.worker.name == "Anna"


def test_a_worker_who_can_do_none_of_the_tasks_is_an_error() -> None:
    builder = station()
    builder.worker("visitor", soho.Expertise.EXPERT)
    with pytest.raises(compiler.WorkerCannotWorkError) as caught:
        compiler.compile(builder.build(), ["job"], "visitor")
    assert "visitor can perform none of the functions that job need" in str(caught.value)
    assert caught.value.iris[0] == iri("visitor")


def test_a_task_nobody_can_do_is_an_error_naming_the_task_and_its_function() -> None:
    builder = station()
    builder.function("f_place", by=(), duration=20, start="p0", end="p1")
    with pytest.raises(compiler.InfeasibleTaskError) as caught:
        compiler.compile(builder.build(), ["job"], "novice")
    assert "nobody can do place" in str(caught.value)
    assert "f_place can be performed by no agent" in str(caught.value)
    assert {iri("job"), iri("place"), iri("f_place")} <= set(caught.value.iris)


def test_a_request_error_is_a_compile_error_with_a_fix() -> None:
    with pytest.raises(compiler.RequestError, match="count 0 must be at least 1") as caught:
        compiler.GoalRequest("J1", count=0)
    assert isinstance(caught.value, compiler.CompileError) and caught.value.hint


def test_names_that_are_not_identifiers_or_clash_are_changed_and_reported() -> None:
    builder = station()
    builder.functions[iri("f_finish")] = replace(
        builder.functions[iri("f_finish")], procedure_name="f-place"
    )
    builder.functions[iri("f_screw_h")] = replace(
        builder.functions[iri("f_screw_h")], procedure_name="_screw by hand"
    )
    result = compiler.compile(builder.build(), ["job"], "novice")
    assert _worker_values(result) == ["f-place", "f-place-2", "screw_by_hand"]
    changed = {
        d.iris[0] for d in result.diagnostics if d.code is compiler.DiagnosticCode.NAME_CHANGED
    }
    # allocation follows function IRIs: f_finish takes "f-place" first, f_place gets "-2"
    assert changed == {iri("f_place"), iri("f_screw_h")}
