"""Benchmark plan synthesis: time to the first plan, time to a proven optimum, final gap.

Families (planner.examples):
- `assignment`: N tasks in precedence chains of 5, each task for the human, the robot or either
  (60 %), with its own duration per agent, at one of 3 positions that hold one task at a time.
- `shift`: the same, but each chain holds its position throughout (like a pallet at a LUS
  working position), so chains on one position run back to back: a harder, shift-like family.
- `lus`: loading/unloading-station batches of 1-4 pallets (the case study's structure).
- `compiled`: `ontologies/lus_cell.owl` compiled by `compiler` (needs Java for the reasoner):
  batches of 1-4 pallets for each of the three workers, and shifts of 4-20 pallets.

More cases (e.g. LUS shifts compiled from the ontology) plug in through `run_case`, which takes
a Domain and a Problem:

    from bench.plan import run_case, print_table
    print_table([run_case("lus-shift-20", domain, problem, time_limit=10)])

    .venv/bin/python bench/plan.py [--quick] [--sizes 4 10 25 50 75 100] [--seeds 3]
                                   [--time-limit S] [--workers N] [--families assignment shift lus]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # run from a checkout, uninstalled

from planner.domain.model import Domain, Problem
from planner.domain.plan import PlanStatus
from planner.examples import assignment_family, lus_domain
from planner.solve import SolveOptions, solve
from planner.solve.expansion import expand


@dataclass(frozen=True)
class Row:
    """One benchmark case."""

    case: str
    tasks: int  # candidate agent tokens (both alternatives of a shared task count)
    status: str
    makespan: int | None
    bound: float | None
    gap: float | None
    first_plan_s: float | None
    optimum_s: float | None  # wall time to the proven optimum, None if not proven
    total_s: float


def run_case(
    name: str,
    domain: Domain,
    problem: Problem,
    *,
    time_limit: float = 10.0,
    workers: int = 1,
    seed: int = 0,
    deterministic_limit: float | None = None,
) -> Row:
    """Solve one case for nominal makespan and return its figures."""
    agents = {a.component for a in domain.annotations.agents}
    tasks = sum(1 for c in expand(domain, problem).candidates if c.component in agents)
    options = SolveOptions(
        time_limit=time_limit,
        deterministic_limit=deterministic_limit,
        workers=workers,
        seed=seed,
        deterministic=workers == 1,
    )
    started = time.perf_counter()
    plan = solve(domain, problem, options=options)
    total = time.perf_counter() - started
    metrics = plan.metrics
    return Row(
        case=name,
        tasks=tasks,
        status=plan.status.value,
        makespan=metrics.makespan,
        bound=metrics.bound,
        gap=metrics.gap,
        first_plan_s=metrics.first_solution_seconds,
        optimum_s=total if plan.status is PlanStatus.OPTIMAL else None,
        total_s=total,
    )


def compiled_cases() -> list[tuple[str, Domain, Problem]]:
    """Return the case study compiled from the ontology: batches per worker, then shifts."""
    import compiler
    import soho

    root = Path(__file__).resolve().parents[1]
    kb = soho.load(root / "ontologies" / "lus_cell.owl")
    kb.reason()
    knowledge = kb.knowledge()
    kb.close()
    cell = compiler.Compiler(knowledge)
    batch = ["0218", "1121", "1122", "1121"]
    cases = []
    for worker in ("worker_anna", "worker_bruno", "worker_carla"):
        for pallets in (1, 2, 3, 4):
            result = cell.compile(batch[:pallets], worker)
            cases.append((f"lus_cell {worker} {pallets}", result.domain, result.problem))
    for pallets in (4, 8, 12, 16, 20):
        result = cell.compile([batch[i % 4] for i in range(pallets)], "worker_bruno")
        cases.append((f"lus_cell shift {pallets}", result.domain, result.problem))
    return cases


def _fmt(value: float | None, digits: int = 2) -> str:
    return "—" if value is None else f"{value:.{digits}f}"


def print_table(rows: list[Row], *, header: bool = True) -> None:
    """Print the rows as a Markdown table (without its header when `header` is false)."""
    if header:
        print(
            "| case | agent tokens | status | makespan | bound | gap "
            "| first plan (s) | optimum (s) |"
        )
        print("|---|---:|---|---:|---:|---:|---:|---:|")
    for r in rows:
        gap = "—" if r.gap is None else f"{100 * r.gap:.1f} %"
        print(
            f"| {r.case} | {r.tasks} | {r.status} | {r.makespan if r.makespan is not None else '—'}"
            f" | {_fmt(r.bound, 0)} | {gap} | {_fmt(r.first_plan_s)} | {_fmt(r.optimum_s)} |",
            flush=True,
        )


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[4, 10, 25, 50, 75, 100])
    parser.add_argument("--seeds", type=int, default=3, help="instances per size")
    parser.add_argument("--time-limit", type=float, default=None, help="seconds per case")
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument(
        "--deterministic-limit",
        type=float,
        default=None,
        help="CP-SAT deterministic time per case (default: 0.2 per second of the time limit); "
        "with a generous --time-limit the figures do not depend on the machine's load",
    )
    parser.add_argument(
        "--families",
        nargs="+",
        default=["assignment", "shift", "lus"],
        choices=["assignment", "shift", "lus", "compiled"],
    )
    parser.add_argument(
        "--cases",
        default="",
        help="compiled family: only the cases whose name contains this (e.g. 'shift')",
    )
    parser.add_argument("--quick", action="store_true", help="sizes 4 10 25, one seed")
    parser.add_argument("--json", type=Path, help="also write the rows as JSON")
    args = parser.parse_args()
    if args.quick:
        args.sizes, args.seeds = [4, 10, 25], 1
    print(
        f"machine: {platform.machine()}, {os.cpu_count()} CPUs, Python "
        f"{platform.python_version()}, load average {os.getloadavg()[0]:.2f}"
    )
    rows: list[Row] = []
    print_table([])

    def limit(size: int) -> float:
        if args.time_limit is not None:
            return float(args.time_limit)
        return 10.0 if size <= 50 else 30.0

    for family in args.families:
        if family == "compiled":
            for name, domain, problem in compiled_cases():
                if args.cases not in name:
                    continue
                rows.append(
                    run_case(
                        name,
                        domain,
                        problem,
                        time_limit=args.time_limit or 10.0,
                        workers=args.workers,
                        deterministic_limit=args.deterministic_limit,
                    )
                )
                print_table(rows[-1:], header=False)
            continue
        if family == "lus":
            for pallets in (1, 2, 3, 4):
                domain, problem = lus_domain(pallets)
                rows.append(
                    run_case(
                        f"lus {pallets} pallets",
                        domain,
                        problem,
                        time_limit=limit(25),
                        workers=args.workers,
                        deterministic_limit=args.deterministic_limit,
                    )
                )
                print_table(rows[-1:], header=False)
            continue
        for size in args.sizes:
            for seed in range(args.seeds):
                domain, problem = assignment_family(
                    size, seed=seed, hold_positions=family == "shift"
                )
                rows.append(
                    run_case(
                        f"{family} {size} #{seed}",
                        domain,
                        problem,
                        time_limit=limit(size),
                        workers=args.workers,
                        deterministic_limit=args.deterministic_limit,
                    )
                )
                print_table(rows[-1:], header=False)
    print()
    print_table(rows)
    if args.json is not None:
        args.json.write_text(json.dumps([asdict(r) for r in rows], indent=2), encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
