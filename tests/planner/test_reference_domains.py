"""The PLATINUm reference domains: solved and validated, or answered UNSUPPORTED precisely."""

from __future__ import annotations

from pathlib import Path

import pytest

from planner.domain import read_domain_file, read_problem_file
from planner.domain.plan import Guarantee, PlanStatus
from planner.solve import SolveOptions, solve
from planner.validate import validate_plan
from tests.conftest import REPO, reference_file

pytestmark = pytest.mark.needs_reference


def test_cembre_v1_3_is_solved_optimally_and_validates() -> None:
    domain = read_domain_file(reference_file("platinum/hrc_cembre_v1.3.ddl"))
    problem = read_problem_file(reference_file("platinum/hrc_cembre_v1.3.pdl"), domain)
    plan = solve(domain, problem, options=SolveOptions(time_limit=30))
    assert plan.status is PlanStatus.OPTIMAL
    assert plan.guarantee in (Guarantee.STRONG, Guarantee.DYNAMIC)
    report = validate_plan(domain, problem, plan)
    assert report.valid, report.violations[:5]
    # goal_cembre orders its three sub-goals: 1122, then 0218, then 1121
    goals = {t.value: t for t in plan.timeline("Goal").tokens}
    assert goals["goal_1122"].scheduled_end <= goals["goal_0218"].scheduled_start
    assert goals["goal_0218"].scheduled_end <= goals["goal_1121"].scheduled_start


def test_goizper_v2_0_is_unsupported_for_its_parameters_with_every_element_named() -> None:
    domain = read_domain_file(reference_file("platinum/hrc_goizper_v2.0.ddl"))
    problem = read_problem_file(reference_file("platinum/hrc_goizper.pdl"), domain)
    plan = solve(domain, problem)
    assert plan.status is PlanStatus.UNSUPPORTED
    elements = {u.element for u in plan.unsupported}
    assert {
        "value Goal.screw-on-pose",
        "rule Goal.screw-on-pose#0",
        "rule Cobot.ScrewOnPose#0",
        "transition CobotMotion.MoveToPose",
        "problem token g0",
        "problem parameter constraint ?goal = 112",
    } <= elements
    assert all("parameter" in u.reason for u in plan.unsupported)


@pytest.mark.slow
def test_prod_knowledge_cembre_v0_6_is_solved_for_all_three_goals() -> None:
    domain = read_domain_file(reference_file("platinum/prod_knowledge_cembre_v0.6.ddl"))
    path = Path(REPO, "tests/data/platinum/prod_knowledge_cembre_v0.6.pdl")
    problem = read_problem_file(path, domain)
    plan = solve(domain, problem, options=SolveOptions(time_limit=60))
    assert plan.status in (PlanStatus.OPTIMAL, PlanStatus.FEASIBLE)
    assert plan.guarantee in (Guarantee.STRONG, Guarantee.DYNAMIC)
    assert validate_plan(domain, problem, plan).valid
    # the generator's duplicated rules count once each
    assert any("repeats rule" in note for note in plan.notes)
    assert {t.id for t in plan.timeline("Goal").tokens} >= {"g0", "g1", "g2"}
