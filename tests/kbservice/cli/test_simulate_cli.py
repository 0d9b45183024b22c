"""`soho simulate`: a headless shift of the case study, as a user runs it."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from planner.executive import read_execution_log
from tests.support_cli import run_soho

pytestmark = pytest.mark.needs_java


@pytest.fixture(scope="module")
def cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("simulate-cache")


@pytest.mark.slow
def test_a_shift_prints_cycle_time_idle_replans_and_profile_error(
    tmp_path: Path, cache: Path
) -> None:
    log = tmp_path / "shift.jsonl"
    result = run_soho(
        "simulate",
        "--worker",
        "Anna",
        "--pallets",
        "2",
        "--seed",
        "1",
        "--log",
        log,
        "--robot",
        "standin",
        cache_dir=cache,
    )
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert "shift of 2 pallet(s) in 1 batch(es) for Anna, personalized profile, seed 1" in out
    assert ": completed" in out
    for line in ("cycle time", "idle Worker", "idle Cobot", "replans", "profile error"):
        assert line in out
    assert "after learning 8 records" in out  # her 8 human tasks were learned
    events = read_execution_log(log).events
    assert events[0].kind == "shift_started" and events[-1].kind == "shift_finished"


def test_the_generic_profile_and_json_output(cache: Path) -> None:
    result = run_soho(
        "simulate",
        "--worker",
        "worker_carla",
        "--pallets",
        "3",
        "--batch",
        "1",
        "--generic",
        "--json",
        "--no-learn",
        "--robot",
        "standin",
        cache_dir=cache,
    )
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    assert report["profile"] == "generic" and report["status"] == "completed"
    assert report["pallets"] == 3 and report["batches"] == 3
    assert report["profile_error_after"] is None
    assert report["cycle_time_s"] > 0 and set(report["idle_s"]) == {"Worker", "Cobot"}
    assert report["speedup"] >= 50


def test_an_unknown_worker_is_an_input_error_with_the_known_ones(cache: Path) -> None:
    result = run_soho("simulate", "--worker", "dora", cache_dir=cache)
    assert result.returncode == 2
    assert "no worker 'dora'" in result.stderr and "Anna (worker_anna)" in result.stderr
    result = run_soho("simulate", "--worker", "anna", "--pallets", "0", cache_dir=cache)
    assert result.returncode == 2 and "--pallets 0" in result.stderr
