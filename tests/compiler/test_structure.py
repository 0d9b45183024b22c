"""The task DAG: levels by longest path, each task once, and clear errors for broken trees."""

from __future__ import annotations

from dataclasses import replace

import pytest

import compiler
from tests.compiler.cells import iri, station


def _levels(result: compiler.CompilationResult) -> dict[str, list[str]]:
    found: dict[str, list[str]] = {}
    for sv in result.domain.state_variables:
        if sv.component.startswith("Production_"):
            found[sv.component] = [v.name for v in sv.values if v.name != "Idle"]
    return found


def test_levels_are_longest_paths_and_a_shared_task_is_declared_and_expanded_once() -> None:
    # `finish` is reached from job_task (level 1) and from the level-1 task `extra` (level 2):
    # the longest path puts it on level 2, once, with its rule emitted once.
    builder = station()
    builder.simple("extra_step", "f_finish").conjunctive("extra", "extra_step", "finish")
    builder.conjunctive("root", "job_task", "extra")
    builder.goals.clear()
    builder.methods.clear()
    builder.goal("job", "root")
    result = compiler.compile(builder.build(), ["job"], "novice")
    assert _levels(result) == {
        "Production_job_L0": ["root"],
        "Production_job_L1": ["extra", "job_task"],
        "Production_job_L2": ["extra_step", "finish", "place", "screw"],
        "Production_job_L3": ["screw_robot", "screw_worker"],
    }
    rule_ids = [rid for rid, _ in result.domain.rule_ids()]
    assert rule_ids.count("Production_job_L2.finish#0") == 1
    assert "Production_job_L2.finish#1" not in rule_ids
    assert len(set(result.domain.rules)) == len(result.domain.rules)


def test_a_cycle_in_the_task_tree_is_an_error_naming_the_cycle() -> None:
    builder = station()
    screw = builder.tasks[iri("screw")]
    builder.tasks[iri("screw")] = replace(
        screw, constituents=(*screw.constituents, iri("job_task"))
    )
    with pytest.raises(compiler.CycleError) as caught:
        compiler.compile(builder.build(), ["job"], "novice")
    message = str(caught.value)
    assert "job_task → screw → job_task" in message
    assert set(caught.value.iris) == {iri("job_task"), iri("screw")}
    assert "fix:" in message


def test_a_constituent_that_is_not_described_is_an_error_naming_both() -> None:
    builder = station()
    task = builder.tasks[iri("job_task")]
    builder.tasks[iri("job_task")] = replace(task, constituents=(*task.constituents, iri("ghost")))
    with pytest.raises(compiler.StructureError, match="job_task has constituent ghost") as caught:
        compiler.compile(builder.build(), ["job"], "novice")
    assert caught.value.iris == (iri("job_task"), iri("ghost"))


def test_a_function_directly_under_a_complex_task_must_be_wrapped() -> None:
    builder = station()
    task = builder.tasks[iri("job_task")]
    builder.tasks[iri("job_task")] = replace(
        task, constituents=(*task.constituents, iri("f_screw_r"))
    )
    with pytest.raises(compiler.StructureError, match=r"wrap .*f_screw_r in a soho:Independent"):
        compiler.compile(builder.build(), ["job"], "novice")


def test_a_goal_without_method_and_a_task_without_constituents_are_errors() -> None:
    builder = station()
    builder.goals[0] = replace(builder.goals[0], methods=())
    with pytest.raises(compiler.StructureError, match="goal job has no production method"):
        compiler.compile(builder.build(), ["job"], "novice")
    builder = station()
    builder.tasks[iri("screw")] = replace(builder.tasks[iri("screw")], constituents=())
    with pytest.raises(compiler.StructureError, match=r"task screw .* has no constituents"):
        compiler.compile(builder.build(), ["job"], "novice")


def test_goal_values_and_levels_exist_per_requested_goal_type_only() -> None:
    builder = station()
    builder.goal("job2", "job_task", label="J2")
    knowledge = builder.build()
    one = compiler.compile(knowledge, ["J1"], "novice")
    both = compiler.compile(knowledge, ["job2", "J1", "J1"], "novice")
    assert [v.name for v in one.domain.state_variable("Goal").values] == ["job", "Idle"]
    assert [v.name for v in both.domain.state_variable("Goal").values] == ["job", "job2", "Idle"]
    assert {c for c in _levels(both)} == {
        f"Production_{g}_L{k}" for g in ("job", "job2") for k in range(3)
    }
    assert [t.value for t in both.problem.goals] == ["job2", "job", "job"]
