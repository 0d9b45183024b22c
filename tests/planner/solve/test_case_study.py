"""The loading/unloading station: batches of 1-4 pallets, two agents, alternatives, positions.

The worker's durations are uncontrollable (Eq. 4 bounds), the cobot's partially controllable.
"""

from __future__ import annotations

import pytest

from planner.domain.plan import Guarantee, PlanStatus
from planner.examples import EXPERT, INTERMEDIATE, NOVICE, WorkerProfile, lus_domain
from planner.solve import SolveOptions, solve
from planner.validate import validate_plan


@pytest.mark.parametrize("pallets", [1, 2, 3])
def test_small_batches_are_optimal_valid_and_controllable(pallets: int) -> None:
    domain, problem = lus_domain(pallets)
    plan = solve(domain, problem)
    assert plan.status is PlanStatus.OPTIMAL
    assert plan.guarantee in (Guarantee.STRONG, Guarantee.DYNAMIC)
    assert plan.guarantee_reason
    assert validate_plan(domain, problem, plan).valid
    worker = [t for t in plan.timeline("Worker").tokens if t.kind.value == "required"]
    assert {t.controllability.value for t in worker} == {"u"}
    assert plan.network is not None and len(plan.network.contingent) == sum(
        1 for t in plan.tokens() if t.controllability.contingent and t.kind.value == "required"
    )


@pytest.mark.slow
def test_a_four_pallet_batch_is_proven_optimal() -> None:
    domain, problem = lus_domain(4)
    plan = solve(domain, problem, options=SolveOptions(time_limit=60))
    assert plan.status is PlanStatus.OPTIMAL
    assert plan.metrics.gap == 0
    assert validate_plan(domain, problem, plan).valid


def test_the_same_input_gives_the_same_plan() -> None:
    domain, problem = lus_domain(2)
    first = solve(domain, problem).to_json(timings=False)
    second = solve(domain, problem).to_json(timings=False)
    assert first == second


def _shared_tasks_done_by_the_worker(profile: WorkerProfile) -> int:
    domain, problem = lus_domain(2, worker=profile)
    plan = solve(domain, problem)
    assert plan.status is PlanStatus.OPTIMAL
    # unmount and mount are the shared tasks: the worker or the cobot may do them
    return sum(1 for t in plan.timeline("Worker").tokens if "mount" in t.value)


def test_a_faster_worker_gets_more_of_the_shared_work() -> None:
    # Eq. (4) gives the expert short, tight bounds and the novice long, wide ones; the cobot is
    # the same for both. With makespan as the objective the planner hands a shared task to the
    # worker exactly when the worker's expected duration makes the batch finish sooner, so the
    # expert (unmount 6, mount 7 vs the cobot's 9 and 10) takes more shared tasks than the
    # novice (13 and 14).
    expert = _shared_tasks_done_by_the_worker(EXPERT)
    intermediate = _shared_tasks_done_by_the_worker(INTERMEDIATE)
    novice = _shared_tasks_done_by_the_worker(NOVICE)
    assert expert > novice
    assert expert >= intermediate >= novice
