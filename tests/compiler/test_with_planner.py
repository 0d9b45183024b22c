"""Compiled case-study batches solved by the planner: the plan validates, two pallets never hold
one position at once, and each pallet's work on a position lies in that pallet's own occupancy.

Skips until the planner (`planner.solve`, `planner.validate`) is on the branch.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable
from dataclasses import replace
from typing import Any

import pytest

import compiler
import soho
from compiler.locations import function_locations

pytestmark = pytest.mark.needs_java
solve_module = pytest.importorskip("planner.solve")
validate_module = pytest.importorskip("planner.validate")


def _pallet_of(token: Any, by_id: dict[str, Any]) -> str:
    while token.parent is not None:
        token = by_id[token.parent]
    return str(token.id)


def occupancy_violations(
    tokens: list[Any], result: compiler.CompilationResult, knowledge: soho.CellKnowledge
) -> list[str]:
    """Return every overlap of two pallets' occupancies and every function outside its own."""
    by_id = {t.id: t for t in tokens}
    agents = {a.component for a in result.domain.annotations.agents}
    found = []
    for location in knowledge.locations:
        if not location.binary:
            continue
        busy = sorted(
            (t for t in tokens if t.component == location.label and t.value == "Busy"),
            key=lambda t: t.scheduled_start,
        )
        owners = {t.id: _pallet_of(t, by_id) for t in busy if t.parent is not None}
        for a, b in itertools.pairwise(busy):
            if b.scheduled_start < a.scheduled_end:
                found.append(f"{location.label}: {a.id} and {b.id} overlap")
        for token in tokens:
            if token.component not in agents or token.value == "Idle":
                continue
            function = result.trace.iris_of(
                compiler.TraceKind.VALUE, f"{token.component}.{token.value}"
            )[0]
            if location.iri not in function_locations(knowledge.functions[function]):
                continue
            pallet = _pallet_of(token, by_id)
            inside = [
                b
                for b in busy
                if b.scheduled_start <= token.scheduled_start
                and token.scheduled_end <= b.scheduled_end
                and owners.get(b.id) == pallet
            ]
            if not inside:
                found.append(
                    f"{token.id} ({token.value}) of pallet {pallet} needs {location.label} but "
                    "lies in no occupancy of its own pallet"
                )
    return found


def _solve(domain: Any, problem: Any) -> tuple[Any, Any]:
    plan = solve_module.solve(domain, problem, options=solve_module.SolveOptions(time_limit=60.0))
    return plan, validate_module.validate_plan(domain, problem, plan)


@pytest.mark.parametrize(("goals", "worker"), [(["1121", "1121"], "worker_carla")])
def test_two_pallets_solved_never_share_a_position(
    lus: soho.CellKnowledge, goals: Iterable[str], worker: str
) -> None:
    result = compiler.compile(lus, list(goals), worker)
    plan, report = _solve(result.domain, result.problem)
    assert plan.status.has_plan, plan.notes
    assert report.violations == ()
    tokens = list(plan.tokens())
    assert occupancy_violations(tokens, result, lus) == []
    # the check can fail: slide the second pallet's arrival occupancy onto the first's
    p0 = sorted(
        (t for t in tokens if t.component == "p0" and t.value == "Busy"),
        key=lambda t: t.scheduled_start,
    )
    assert len(p0) == 2
    moved = replace(p0[1], scheduled_start=p0[0].scheduled_start)
    tampered = [moved if t.id == moved.id else t for t in tokens]
    assert any("overlap" in v for v in occupancy_violations(tampered, result, lus))
