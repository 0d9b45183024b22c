"""`soho validate | inspect | doctor`: exit codes and messages as documented in the README."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from kbservice.cli.main import EXIT_INTERNAL_ERROR, report_error
from tests.support_cli import run_soho

DATA = Path(__file__).resolve().parents[2] / "data" / "soho"


@pytest.fixture(scope="module")
def cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("cli-cache")


@pytest.mark.needs_java
def test_validate_a_valid_file_exits_0(cache: Path) -> None:
    result = run_soho("validate", DATA / "mini_cell.ttl", cache_dir=cache)
    assert result.returncode == 0, result.stderr
    assert "valid (0 violation(s)" in result.stdout


@pytest.mark.needs_java
def test_validate_with_violations_exits_1_and_names_file_line_rule_fix(
    tmp_path: Path, cache: Path
) -> None:
    broken = tmp_path / "no_duration.ttl"
    text = (DATA / "mini_cell.ttl").read_text(encoding="utf-8")
    broken.write_text(
        text.replace(' ; soho:hasDuration "12.5"^^xsd:decimal ;', " ;"), encoding="utf-8"
    )
    result = run_soho("validate", broken, cache_dir=cache)
    assert result.returncode == 1
    assert f"{broken}:" in result.stderr and "f_check" in result.stderr
    assert "[FunctionDuration/MinCount]" in result.stderr and "fix:" in result.stderr
    assert "Traceback" not in result.stderr


@pytest.mark.needs_java
def test_validate_warns_when_the_simulated_robot_cannot_run_the_cell(cache: Path) -> None:
    hostile = DATA.parent / "hostile" / "norm_across_parents.ttl"  # a robot, no approach offset
    result = run_soho("validate", "--json", hostile, cache_dir=cache)
    robot = json.loads(result.stdout)["robot_simulation"]
    assert robot["possible"] is False and "approach offset" in robot["problem"]
    text = run_soho("validate", hostile, cache_dir=cache)
    assert "warning: the simulated robot (PyBullet) cannot run this cell" in text.stderr
    assert "SOHO_ROBOT=standin" in text.stderr
    case_study = run_soho(
        "validate", "--json", DATA.parents[2] / "ontologies" / "lus_cell.owl", cache_dir=cache
    )
    assert json.loads(case_study.stdout)["robot_simulation"] == {"possible": True, "problem": None}


@pytest.mark.needs_java
def test_validate_json_report(tmp_path: Path, cache: Path) -> None:
    result = run_soho("validate", "--json", DATA / "mini_cell.ttl", cache_dir=cache)
    report = json.loads(result.stdout)
    assert report["conforms"] is True and report["violations"] == []
    assert report["reasoner"]["name"] == "HermiT"


def test_unreadable_input_exits_2_without_traceback(tmp_path: Path) -> None:
    empty = tmp_path / "empty.owl"
    empty.write_text("")
    result = run_soho("validate", empty)
    assert result.returncode == 2
    assert "empty.owl: the file is empty" in result.stderr
    assert "Traceback" not in result.stderr


def test_bad_arguments_exit_2() -> None:
    result = run_soho("validate")
    assert result.returncode == 2 and "error" in result.stderr


@pytest.mark.needs_java
def test_inconsistent_ontology_exits_2_naming_the_clash(tmp_path: Path, cache: Path) -> None:
    broken = tmp_path / "clash.ttl"
    broken.write_text((DATA / "mini_cell.ttl").read_text() + "\n:bob a soho:Cobot .\n")
    result = run_soho("inspect", broken, cache_dir=cache)
    assert result.returncode == 2
    assert "inconsistent" in result.stderr and "bob is a" in result.stderr


@pytest.mark.needs_java
def test_inspect_json_has_the_documented_keys(cache: Path) -> None:
    result = run_soho("inspect", "--json", DATA / "mini_cell.ttl", cache_dir=cache)
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    for key in ("goals", "functions", "agents", "workers", "locations", "reasoner", "diagnostics"):
        assert key in data
    robot = next(a for a in data["agents"] if a["name"] == "robot")
    assert robot["kind"] == "robot"
    assert robot["functions"] == [
        {"function": "https://example.org/mini#f_mount_r", "provenance": "inferred"}
    ]
    ann = next(w for w in data["workers"] if w["name"] == "ann")
    assert ann["expertise"] == "novice" and ann["preferences"]["handedness"] == "left"
    assert data["locations"][0]["pose"] == {"x": 1.1, "y": 0.85, "z": 0.75, "yaw": 0.0}


def test_doctor_reports_java_and_reasoners() -> None:
    result = run_soho("doctor", "--json")
    assert result.returncode == 0
    report = json.loads(result.stdout)
    assert set(report["reasoners"]) == {"HermiT", "Pellet"}
    assert "owlready2" in report["packages"]


def test_internal_errors_exit_3_without_traceback(capsys: pytest.CaptureFixture[str]) -> None:
    assert report_error(RuntimeError("boom")) == EXIT_INTERNAL_ERROR
    err = capsys.readouterr().err
    assert "internal error: RuntimeError: boom" in err and "Traceback" not in err
