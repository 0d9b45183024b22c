"""A live production session with the PyBullet robot: the service runs the station in its own
process, the robot's tasks are planned, simulated and reported on the session clock (path
first, then what it is doing where, then the outcome), the worker's confirmations drive the
avatar and the station's state, and the session finishes."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from robot.safety.parameters import SSMParameters
from tests.kbservice.conftest import cell_settings
from tests.kbservice.support import Cell, start_cell
from tests.kbservice.test_e2e import run_session

pytestmark = [pytest.mark.slow, pytest.mark.needs_java]
LUS = "https://soho-cell.org/ontologies/lus_cell#"
#: C, the intrusion distance of ISO/TS 15066 speed-and-separation monitoring.
INTRUSION_DISTANCE_M = SSMParameters().intrusion_distance_m


@pytest.fixture(scope="module")
def cell(tmp_path_factory: pytest.TempPathFactory, service_cache: Path) -> Iterator[Cell]:
    settings = cell_settings(
        tmp_path_factory.mktemp("station-cell"), service_cache, time_scale=5, robot="station"
    )
    with start_cell(settings) as served:
        yield served


def test_a_session_with_the_pybullet_robot_finishes_and_reports_what_the_robot_does(
    cell: Cell,
) -> None:
    anna = cell.login("anna")
    started = cell.client.post(
        "/api/sessions",
        headers=anna,
        json={"worker": "worker_anna", "goals": [{"goal": "0218", "count": 1}]},
    )
    assert started.status_code == 202, started.text
    session_id = started.json()["id"]
    final, confirmed, _ = run_session(cell, anna, session_id, timeout_s=600)
    assert confirmed, "the worker had tasks to confirm"
    assert final["status"] == "finished", final["reason"]
    robot_done = [t for t in final["executed"] if not t["human"]]
    assert robot_done, "the robot took part"
    events = cell.client.get(
        f"/api/sessions/{session_id}/history", headers=anna, params={"limit": 5000}
    )
    assert events.status_code == 200, events.text
    records = events.json()
    kinds = [e["kind"] for e in records]
    assert "trajectory_planned" in kinds and "robot_status" in kinds
    (checked,) = [e["data"] for e in records if e["kind"] == "execution_checked"]
    assert checked["executed_valid"] is True, checked["violations"]
    assert checked["robot"]["tasks"] >= len(robot_done)
    # while the robot moved, SSM kept her farther than C (she may walk up to it at rest)
    separation = checked["robot"]["min_separation_moving_m"]
    assert separation is None or separation > INTRUSION_DISTANCE_M
    statuses = [e["data"] for e in records if e["kind"] == "robot_status"]
    assert {s["activity"] for s in statuses} >= {"moving", "working"}
    assert any(s["location"] and s["location"].startswith(LUS + "position_p") for s in statuses)
    # for each robot task: its path before its first status, its statuses before its end
    for task in robot_done:
        mine = [e for e in records if e["task"] == task["id"]]
        order = [e["kind"] for e in mine if e["kind"] != "task_progress"]
        assert order.index("trajectory_planned") < order.index("robot_status")
        last_status = max(i for i, k in enumerate(order) if k == "robot_status")
        assert last_status < order.index("task_completed")


def test_a_crash_of_the_robot_process_is_reported_and_the_session_ends_safely(
    cell: Cell,
) -> None:
    import multiprocessing
    import os
    import signal
    import time

    anna = cell.login("anna")
    started = cell.client.post(
        "/api/sessions",
        headers=anna,
        json={"worker": "worker_anna", "goals": [{"goal": "0218", "count": 1}]},
    )
    assert started.status_code == 202, started.text
    session_id = started.json()["id"]
    deadline = time.monotonic() + 120
    robots: list[multiprocessing.Process] = []
    while time.monotonic() < deadline and not robots:
        robots = [p for p in multiprocessing.active_children() if p.name == "soho-robot"]
        time.sleep(0.05)
    assert robots, "the session started its robot process"
    os.kill(robots[0].pid, signal.SIGKILL)  # type: ignore[arg-type]
    final, _, _ = run_session(cell, anna, session_id, timeout_s=600)
    # the worker was asked for what the robot could no longer do, or the shift stopped saying why
    assert final["status"] in ("finished", "stopped"), final
    history = cell.client.get(
        f"/api/sessions/{session_id}/history", headers=anna, params={"limit": 5000}
    ).json()
    failures = [e["data"] for e in history if e["kind"] == "task_failed"]
    crashed = [f for f in failures if f.get("code") == "process_crashed"]
    assert crashed, "the robot's next task was reported failed: its process had crashed"
    assert all("robot process" in f["message"] for f in crashed)
    assert cell.client.get("/api/health").status_code == 200  # the service itself carried on
    assert not [p for p in multiprocessing.active_children() if p.name == "soho-robot"]
