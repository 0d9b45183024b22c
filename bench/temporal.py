"""Benchmark the temporal networks: consistency, controllability checks and dispatching.

Plan-like networks: an origin, a person and a robot each doing a chain of tasks separated by at
least 1 time unit (an Idle gap), the person's durations contingent, the robot's controllable;
random precedences between the two chains (parallel branches that join), some robot tasks that
must start within a few units of a person's end (so the plan needs reaction: DC, rarely SC), and
a horizon. Prints the median time of each operation over repeats.

    .venv/bin/python bench/temporal.py [--sizes 50 100 200 400] [--repeats 5] [--seed 1]
"""

from __future__ import annotations

import argparse
import math
import platform
import random
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # run from a checkout, uninstalled

from planner.temporal import (
    Dispatcher,
    TemporalNetwork,
    check_dynamic_controllability,
    check_pseudo_controllability,
    check_strong_controllability,
)


def plan_like(points: int, rng: random.Random) -> TemporalNetwork:
    """Return a two-agent plan network with about `points` time points."""
    tasks = (points - 1) // 2
    net = TemporalNetwork(["origin"])
    horizon = 40 * tasks
    chains: dict[str, list[tuple[str, str]]] = {"human": [], "robot": []}
    for k in range(tasks):
        agent = "human" if k % 2 == 0 else "robot"
        start, end = f"{agent}{k}.start", f"{agent}{k}.end"
        low = rng.randint(5, 20)
        if agent == "human":
            net.add_contingent(start, end, low, low + rng.randint(2, 10))
        else:
            net.add_constraint(start, end, low, low + rng.randint(0, 5))
        net.add_constraint("origin", start, 0, horizon)
        net.add_constraint("origin", end, 0, horizon)
        if chains[agent]:
            net.add_constraint(chains[agent][-1][1], start, 1, math.inf)  # Idle >= 1
        chains[agent].append((start, end))
    # Joins between the branches, always from an earlier task to a later one (no cycle).
    order = [(k, agent) for k in range(tasks) for agent in ["human" if k % 2 == 0 else "robot"]]
    ends = {k: (f"{agent}{k}.start", f"{agent}{k}.end") for k, agent in order}
    for _ in range(tasks // 4):
        i = rng.randrange(tasks - 1)
        j = rng.randrange(i + 1, min(tasks, i + 6))
        net.add_constraint(ends[i][1], ends[j][0], 0, math.inf)
    # Hand-overs: a robot task starts within 3 of the end of the person's task before it.
    for _ in range(max(1, tasks // 20)):
        i = 2 * rng.randrange(tasks // 2)  # a person's task
        if i + 1 < tasks:
            net.add_constraint(ends[i][1], ends[i + 1][0], 0, 3)
    return net


def median_time(function: Callable[[], object], repeats: int) -> float:
    """Return the median wall time of `function` in seconds."""
    times = []
    for _ in range(repeats):
        begin = time.perf_counter()
        function()
        times.append(time.perf_counter() - begin)
    return statistics.median(times)


def dispatch_update_time(net: TemporalNetwork, repeats: int) -> tuple[float, float]:
    """Return median seconds of one observation update and of one `enabled` query."""
    result = check_dynamic_controllability(net)
    if result.network is None:
        return (math.nan, math.nan)
    result.network.distances  # noqa: B018 - build the closure outside the timing
    result.network.waits  # noqa: B018
    observe_times, enabled_times = [], []
    for _ in range(repeats):
        dispatcher = Dispatcher(result.network)
        now = 0.0
        dispatcher.execute("origin", now)
        first = next(link for link in net.contingents)
        for point in dispatcher.enabled(now):
            if point == first.source:
                dispatcher.execute(point, now)
        begin = time.perf_counter()
        dispatcher.observe(first.target, now + first.lower)
        observe_times.append(time.perf_counter() - begin)
        begin = time.perf_counter()
        dispatcher.enabled(now + first.lower)
        enabled_times.append(time.perf_counter() - begin)
    return statistics.median(observe_times), statistics.median(enabled_times)


def measure(net: TemporalNetwork, repeats: int) -> list[float]:
    """Return median seconds of each benchmarked operation on `net`."""

    def dc_form() -> None:
        result = check_dynamic_controllability(net)
        if result.network is not None:
            result.network.distances  # noqa: B018
            result.network.waits  # noqa: B018

    observe, enabled = dispatch_update_time(net, repeats)
    return [
        median_time(net.is_consistent, repeats),
        median_time(lambda: net.copy().minimal_network(), repeats),
        median_time(lambda: check_pseudo_controllability(net.copy()), repeats),
        median_time(lambda: check_strong_controllability(net), repeats),
        median_time(lambda: check_dynamic_controllability(net), repeats),
        median_time(dc_form, repeats),
        observe,
        enabled,
    ]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[50, 100, 200, 400])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    print(f"python {platform.python_version()} on {platform.machine()}, seed {args.seed}")
    header = (
        f"{'points':>6} {'constr':>6} {'cont':>5} {'verdict':>8} {'consist':>8} {'APSP':>8}"
        f" {'pseudo':>8} {'SC':>8} {'DC':>8} {'DCform':>8} {'observe':>8} {'enabled':>8}"
    )
    print(header + "   (milliseconds, median)")
    for size in args.sizes:
        net = plan_like(size, random.Random(args.seed + size))
        r = args.repeats
        ms = 1000.0
        dc = check_dynamic_controllability(net)
        sc = check_strong_controllability(net)
        verdict = "SC" if sc.controllable else "DC" if dc.controllable else "not DC"

        row = measure(net, r)
        cells = " ".join(f"{value * ms:8.2f}" for value in row)
        print(
            f"{len(net):>6} {len(net.constraints):>6} {len(net.contingents):>5}"
            f" {verdict:>8} {cells}"
        )


if __name__ == "__main__":
    main()
