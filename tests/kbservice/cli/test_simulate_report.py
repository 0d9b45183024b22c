"""`soho simulate --pallets 20 --report DIR`: a shift per case-study worker on the simulated
clock, its report checked against its plans — every planned task executed once, the executed
timelines accepted by the validator, the figures adding up, the robot never closer than C."""

from __future__ import annotations

import csv
import json
import math
from collections import Counter
from pathlib import Path

import pytest

from robot.safety.parameters import SSMParameters
from tests.support_cli import run_soho

pytestmark = [pytest.mark.slow, pytest.mark.needs_java]

#: C, the intrusion distance of ISO/TS 15066 speed-and-separation monitoring.
INTRUSION_DISTANCE_M = SSMParameters().intrusion_distance_m
AGENT_COMPONENTS = {"Worker", "Cobot"}


@pytest.fixture(scope="module")
def cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("simulate-report-cache")


def _agent_tasks(plan: dict[str, object]) -> list[tuple[str, str]]:
    """Return (component, value) of every task token on an agent timeline of a plan file."""
    out = []
    for timeline in plan["timelines"]:  # type: ignore[attr-defined]
        if timeline["component"] not in AGENT_COMPONENTS:
            continue
        for token in timeline["tokens"]:
            if token["kind"] not in ("fill", "fact") and token["value"] != "Idle":
                out.append((timeline["component"], token["value"]))
    return out


@pytest.mark.parametrize(
    ("worker", "robot"),
    # the novice, whom the robot helps most, with the PyBullet station (a minute and more of
    # physics); the others with the stand-in, which checks the same report in seconds
    [("anna", "station"), ("bruno", "standin"), ("carla", "standin")],
)
def test_a_twenty_pallet_shift_completes_and_its_report_matches_its_plans(
    tmp_path: Path, cache: Path, worker: str, robot: str
) -> None:
    report_dir = tmp_path / "report"
    result = run_soho(
        "simulate",
        "--worker",
        worker,
        "--pallets",
        "20",
        "--robot",
        robot,
        "--report",
        report_dir,
        cache_dir=cache,
        timeout=900,
    )
    assert result.returncode == 0, result.stderr
    report = json.loads((report_dir / "report.json").read_text(encoding="utf-8"))
    assert report["status"] == "completed", report["reason"]
    assert report["pallets"] == 20 and report["robot"] == robot
    assert report["executed_valid"], [b["violations"] for b in report["batches"]]
    with (report_dir / "tasks.csv").open(encoding="utf-8") as rows:
        tasks = list(csv.DictReader(rows))
    assert len(tasks) == len(report["tasks"])

    cycle = 0.0
    for batch in report["batches"]:
        n = batch["number"]
        executed = json.loads((report_dir / batch["executed"]).read_text(encoding="utf-8"))
        assert (report_dir / f"plan-{n}.svg").read_text(encoding="utf-8").startswith("<svg")
        assert (report_dir / f"executed-{n}.svg").exists()
        mine = [t for t in report["tasks"] if t["batch"] == n - 1]
        completed = sorted(
            ("Worker" if t["agent_kind"] == "human" else "Cobot", t["value"])
            for t in mine
            if t["outcome"] == "completed"
        )
        # every task the last plan version ran was reported done; without a repair in the
        # batch, the tasks done are exactly the ones planned, once each
        remaining = Counter(_agent_tasks(executed))
        assert not remaining - Counter(completed)
        if batch["replans"] == 0:
            planned = json.loads((report_dir / batch["plan"]).read_text(encoding="utf-8"))
            assert completed == sorted(_agent_tasks(planned))
        for task in mine:
            if task["outcome"] == "completed":
                assert task["ended_s"] >= task["requested_s"] - 1e-9
                assert task["duration_s"] >= 0
        cycle += max(t["ended_s"] for t in mine)
    # the cycle time is the batches' ends added up (each batch ends with its last task)
    assert report["cycle_time_s"] == pytest.approx(cycle, rel=0.02, abs=2.0)
    done = sum(t["outcome"] == "completed" for t in report["tasks"])
    assert report["tasks_completed"] == done
    busy = sum(report["busy_s"].values())
    assert busy > 0
    if robot == "station":
        robot_tasks = [t for t in report["tasks"] if t["agent_kind"] == "robot"]
        assert robot_tasks, "the robot took part"
        assert report["safety_stops"] == sum(t["safety_stops"] for t in robot_tasks)
        separations = [t["min_separation_m"] for t in robot_tasks if t["min_separation_m"]]
        seen = min(separations, default=math.inf)
        if report["min_separation_m"] is not None:
            assert report["min_separation_m"] <= seen + 1e-4  # rounded; retried attempts count too
        moving = report["min_separation_moving_m"]
        # while the robot moved, SSM kept the worker farther than C
        assert moving is None or moving > INTRUSION_DISTANCE_M
        assert moving is None or report["min_separation_m"] <= moving
