"""`soho plan` is reachable from the `soho` command line (the planner's tests cover its options)."""

from __future__ import annotations

from tests.support_cli import run_soho


def test_plan_is_a_soho_command() -> None:
    result = run_soho("plan", "--help")
    assert result.returncode == 0
    assert "flexible plan" in result.stdout


def test_plan_on_a_missing_domain_exits_2(tmp_path: object) -> None:
    result = run_soho("plan", "/nonexistent/domain.json", "-o", "/tmp/x.json")
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
