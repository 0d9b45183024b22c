"""The problem: a batch of pallets, windows, facts, and the derived horizon."""

from __future__ import annotations

import pytest

import compiler
from tests.compiler.cells import station


def test_a_batch_has_one_goal_token_per_pallet_with_its_window() -> None:
    knowledge = station().build()
    result = compiler.compile(
        knowledge,
        [
            compiler.GoalRequest("J1", count=2),
            compiler.GoalRequest("job", pallet="P-17", release=60.0, deadline=900.0),
            "J1",
        ],
        "novice",
    )
    goals = result.problem.goals
    assert [(g.id, g.value) for g in goals] == [
        ("g0", "job"),
        ("g1", "job"),
        ("P-17", "job"),
        ("g2", "job"),
    ]
    named = goals[2]
    assert (named.start.lower, named.start.upper) == (60, None)
    assert (named.end.lower, named.end.upper) == (0, 900)
    assert result.trace.iris_of(compiler.TraceKind.PROBLEM_TOKEN, "P-17") == (
        "https://example.org/cell#job",
    )


def test_pallet_ids_must_be_distinct() -> None:
    with pytest.raises(compiler.RequestError, match="requested twice"):
        compiler.compile(
            station().build(),
            [compiler.GoalRequest("J1", pallet="a"), compiler.GoalRequest("J1", pallet="a")],
            "novice",
        )


def test_the_derived_horizon_is_the_serial_worst_case_of_the_batch() -> None:
    knowledge = station(novice={"f_screw_h": [40.0]}).build()
    result = compiler.compile(knowledge, ["J1", "J1"], "novice")
    worker = result.domain.state_variable("Worker")
    robot = result.domain.state_variable("Cobot")
    upper = {v.name: v.duration.upper for v in (*worker.values, *robot.values)}
    # W(job) = place + max(screw by worker, screw by robot) + finish, each + 1 for the Idle gap
    w_job = (
        (upper["f-place"] + 1)
        + max(upper["f-screw-h"] + 1, upper["f-screw-r"] + 1)
        + (upper["f-finish"] + 1)
    )
    assert upper["f-screw-h"] == 72  # 40 s · 1.8
    assert result.domain.horizon == result.problem.horizon == 2 * w_job + 1
    late = compiler.compile(knowledge, [compiler.GoalRequest("J1", release=100.0), "J1"], "novice")
    assert late.domain.horizon == 100 + 2 * w_job + 1
    deadline = compiler.compile(knowledge, [compiler.GoalRequest("J1", deadline=5000.0)], "novice")
    assert deadline.domain.horizon == 5000


def test_every_agent_timeline_starts_idle() -> None:
    result = compiler.compile(station().build(), ["J1"], "novice")
    idle = {(t.component, t.value, t.start.lower, t.start.upper) for t in result.problem.facts}
    assert ("Worker", "Idle", 0, 0) in idle and ("Cobot", "Idle", 0, 0) in idle
    result.problem.check_against(result.domain)


def test_bad_requests_are_request_errors() -> None:
    with pytest.raises(compiler.RequestError, match="named pallet"):
        compiler.GoalRequest("J1", count=2, pallet="x")
    with pytest.raises(compiler.RequestError, match="deadline"):
        compiler.GoalRequest("J1", release=10.0, deadline=5.0)
    with pytest.raises(compiler.RequestError, match="time unit"):
        compiler.CompileOptions(time_unit_seconds=0.0)


def test_a_release_beyond_a_given_horizon_is_an_error() -> None:
    with pytest.raises(compiler.RequestError, match="at or after the horizon"):
        compiler.compile(
            station().build(),
            [compiler.GoalRequest("J1", release=500.0)],
            "novice",
            options=compiler.CompileOptions(horizon=400.0),
        )
