"""Benchmark the compiler: the CLI on the case study, warm recompiles, and scaling.

1. Cold CLI compile: `soho compile ontologies/lus_cell.owl` for a 4-pallet batch (0218, 1121,
   1122, 1121) for Anna, as a new process each time (imports, loading, cached reasoning,
   compiling, writing the JSON); the reasoning cache is warmed first.
2. Warm in-process recompile: one `compiler.Compiler` over the reasoned case study, first compile
   for Anna, then recompiles of the same batch for Bruno and Carla (target ≤ 15 ms).
3. Scaling: generated cells (bench/generate_cell.py) of 100 to 10,000 tasks, all goals in one
   batch, compiled from scratch (target: 10,000 tasks ≤ 5 s, near-linear growth).

    .venv/bin/python bench/compile.py [--cli-runs 5] [--warm-runs 50] [--sizes 100 … 10000]
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))  # run from a checkout, uninstalled
sys.path.insert(0, str(REPO / "bench"))

from generate_cell import generate  # noqa: E402

import compiler  # noqa: E402
import soho  # noqa: E402

BATCH = ["0218", "1121", "1122", "1121"]
LUS = REPO / "ontologies" / "lus_cell.owl"


def _ms(seconds: float) -> str:
    return f"{seconds * 1e3:.1f}"


def cli_runs(runs: int, cache: Path) -> list[float]:
    """Return the wall times (s) of `runs` fresh `soho compile` processes."""
    env = dict(os.environ, PYTHONPATH=str(REPO), SOHO_CACHE_DIR=str(cache))
    out = cache / "batch.json"
    goals = [arg for g in BATCH for arg in ("--goal", g)]
    command = [sys.executable, "-m", "kbservice.cli", "compile", str(LUS), *goals]
    command += ["--worker", "Anna", "-o", str(out)]
    subprocess.run(command, env=env, check=True, capture_output=True)  # warms the cache
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(command, env=env, check=True, capture_output=True)
        times.append(time.perf_counter() - start)
    return times


def warm_runs(runs: int, cache: Path) -> tuple[float, dict[str, list[float]]]:
    """Return the first in-process compile (s) and recompile times per worker."""
    kb = soho.load(LUS, cache_dir=cache)
    kb.reason()
    knowledge = kb.knowledge()
    kb.close()
    cell = compiler.Compiler(knowledge)
    start = time.perf_counter()
    cell.compile(BATCH, "worker_anna")
    first = time.perf_counter() - start
    times: dict[str, list[float]] = {"worker_bruno": [], "worker_carla": []}
    for _ in range(runs):
        for worker, found in times.items():
            start = time.perf_counter()
            cell.compile(BATCH, worker)
            found.append(time.perf_counter() - start)
    return first, times


def scaling(sizes: list[int], repeats: int) -> list[tuple[int, int, int, int, float]]:
    """Return (requested, tasks, rules, values, median seconds) per generated cell."""
    rows = []
    for size in sizes:
        knowledge = generate(size)
        goals = [g.iri for g in knowledge.goals]
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            result = compiler.compile(knowledge, goals, "expert")
            times.append(time.perf_counter() - start)
        values = sum(len(sv.values) for sv in result.domain.state_variables)
        rows.append(
            (size, len(knowledge.tasks), len(result.domain.rules), values, statistics.median(times))
        )
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cli-runs", type=int, default=5)
    parser.add_argument("--warm-runs", type=int, default=50)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--sizes", type=int, nargs="+", default=[100, 300, 1000, 3000, 10000])
    args = parser.parse_args()
    print(f"Python {platform.python_version()} on {platform.machine()}, {os.cpu_count()} CPUs")
    with tempfile.TemporaryDirectory(prefix="bench-compile-") as tmp:
        cache = Path(tmp)
        cli = cli_runs(args.cli_runs, cache)
        print(
            f"\n1. cold CLI compile, lus_cell.owl, 4 pallets, cache warm ({args.cli_runs} runs): "
            f"median {_ms(statistics.median(cli))} ms, min {_ms(min(cli))} ms"
        )
        first, warm = warm_runs(args.warm_runs, cache)
        print(
            f"\n2. in process: first compile (Anna) {_ms(first)} ms; recompile for another worker:"
        )
        for worker, times in warm.items():
            print(
                f"   {worker}: median {_ms(statistics.median(times))} ms, "
                f"min {_ms(min(times))} ms ({len(times)} runs; target ≤ 15 ms)"
            )
    print("\n3. generated cells, one pallet per goal, compiled from scratch:\n")
    print("| tasks | rules | values | median (s) | µs per task | × time / × tasks |")
    print("|---:|---:|---:|---:|---:|---:|")
    previous = None
    for _, tasks, rules, values, seconds in scaling(args.sizes, args.repeats):
        growth = (
            "" if previous is None else f"{(seconds / previous[1]) / (tasks / previous[0]):.2f}"
        )
        print(
            f"| {tasks} | {rules} | {values} | {seconds:.3f} | {seconds / tasks * 1e6:.0f} | "
            f"{growth} |"
        )
        previous = (tasks, seconds)


if __name__ == "__main__":
    main()
