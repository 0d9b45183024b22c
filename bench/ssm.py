"""Benchmark one speed-and-separation control tick: measure + monitor update + law.

Scene (PyBullet DIRECT): a 7-DOF capsule robot written as URDF (a prismatic track along x, then
six revolute joints with UR10e-like link lengths) and a worker of 4 capsules (torso, head, two
arms) who walks past the robot on a loop from 0.1 m to 2 m away. The robot follows smooth joint
sinusoids; every 2 ms of simulated time the worker is moved (not timed), then the timed tick runs:
`SeparationSensor.measure` (set the joint state, closest points, Jacobian per link, pick the
governing pair) and `SpeedMonitor.update`. Prints median, p90, p99 and max per tick, the number
of ticks over the 2 ms budget of a 500 Hz controller, the tick's CPU time (what the code costs,
without the time the OS gave to other processes), and how often the robot was slowed/stopped.

    .venv/bin/python bench/ssm.py [--ticks 20000] [--seed 1] [--no-gc]
"""

from __future__ import annotations

import argparse
import gc
import math
import os
import platform
import statistics
import sys
import tempfile
import time
from collections import Counter
from collections.abc import Callable
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # run from a checkout, uninstalled

import numpy as np
import pybullet

from robot.safety import MonitorStatus, SeparationSensor, SpeedMonitor, SSMParameters

TICK_S = 0.002  # 500 Hz
BUDGET_S = 0.002
#: (joint type, axis, link length [m]) after the track carriage; UR10e-like proportions.
ARM = (
    ("revolute", (0, 0, 1), 0.18),  # shoulder pan, d1 0.1807
    ("revolute", (0, 1, 0), 0.61),  # shoulder lift, a2 0.6127
    ("revolute", (0, 1, 0), 0.57),  # elbow, a3 0.57155
    ("revolute", (0, 1, 0), 0.17),  # wrist 1, d4 0.17415
    ("revolute", (0, 0, 1), 0.12),  # wrist 2, d5 0.11985
    ("revolute", (0, 1, 0), 0.27),  # wrist 3 + a 15 cm tool, d6 0.11655
)


def robot_urdf() -> str:
    """Return the URDF of the benchmark robot: a track carriage and six capsule links."""
    inertia = '<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>'
    limit = '<limit lower="-6.3" upper="6.3" effort="300" velocity="3.2"/>'
    parts = [
        '<?xml version="1.0"?><robot name="bench_cobot">',
        f'<link name="track"><inertial><mass value="0"/>{inertia}</inertial></link>',
        f'<link name="carriage"><inertial><mass value="5"/>{inertia}</inertial>'
        '<collision><geometry><box size="0.3 0.3 0.1"/></geometry></collision></link>',
        '<joint name="track" type="prismatic"><parent link="track"/><child link="carriage"/>'
        '<origin xyz="0 0 0.3"/><axis xyz="1 0 0"/>'
        '<limit lower="0" upper="3" effort="1000" velocity="1"/></joint>',
    ]
    parent, offset = "carriage", (0.0, 0.0, 0.05)
    for index, (kind, axis, length) in enumerate(ARM):
        radius = 0.06 if length > 0.3 else 0.05
        parts.append(
            f'<link name="link{index}"><inertial><origin xyz="{length / 2} 0 0"/>'
            f'<mass value="2"/>{inertia}</inertial><collision>'
            f'<origin xyz="{length / 2} 0 0" rpy="0 {math.pi / 2} 0"/>'
            f'<geometry><capsule radius="{radius}" length="{length}"/></geometry>'
            "</collision></link>"
        )
        parts.append(
            f'<joint name="joint{index}" type="{kind}"><parent link="{parent}"/>'
            f'<child link="link{index}"/><origin xyz="{offset[0]} {offset[1]} {offset[2]}"/>'
            f'<axis xyz="{axis[0]} {axis[1]} {axis[2]}"/>{limit}</joint>'
        )
        parent, offset = f"link{index}", (length, 0.0, 0.0)
    parts.append("</robot>")
    return "".join(parts)


def add_worker(client: int) -> int:
    """Add the worker: torso capsule (base), head, and two arm capsules hanging at the sides."""

    def capsule(radius: float, height: float) -> int:
        return int(
            pybullet.createCollisionShape(
                pybullet.GEOM_CAPSULE, radius=radius, height=height, physicsClientId=client
            )
        )

    parts = [capsule(0.11, 0.15), capsule(0.05, 0.55), capsule(0.05, 0.55)]
    return int(
        pybullet.createMultiBody(
            0,
            capsule(0.17, 0.9),
            basePosition=(1.5, 1.5, 1.0),
            linkMasses=[0, 0, 0],
            linkCollisionShapeIndices=parts,
            linkVisualShapeIndices=[-1, -1, -1],
            linkPositions=[(0, 0, 0.75), (0, 0.25, 0.05), (0, -0.25, 0.05)],
            linkOrientations=[(0, 0, 0, 1)] * 3,
            linkInertialFramePositions=[(0, 0, 0)] * 3,
            linkInertialFrameOrientations=[(0, 0, 0, 1)] * 3,
            linkParentIndices=[0, 0, 0],
            linkJointTypes=[pybullet.JOINT_FIXED] * 3,
            linkJointAxis=[(0, 0, 1)] * 3,
            physicsClientId=client,
        )
    )


def worker_position(t: float) -> tuple[float, float, float]:
    """Return the torso centre [m] at time t [s]: a 12 s loop passing 0.1-2 m from the arm."""
    phase = 2 * math.pi * t / 12.0
    return (1.5 + 1.2 * math.sin(phase), 1.25 + 0.8 * math.cos(2 * phase), 1.0)


def robot_motion(seed: int) -> Callable[[float], tuple[list[float], list[float]]]:
    """Return t -> (q, dq): smooth nominal joint sinusoids, track in m, joints in rad."""
    rng = np.random.default_rng(seed)
    centre = np.array([1.5, 0.0, -0.8, 1.2, -0.6, 1.5, 0.0])
    amplitude = np.array([1.2, 1.5, 0.6, 0.8, 1.0, 1.0, 1.5])
    omega = rng.uniform(0.3, 1.0, size=7)  # rad/s
    phase = rng.uniform(0, 2 * math.pi, size=7)

    def at(t: float) -> tuple[list[float], list[float]]:
        angle = omega * t + phase
        q = centre + amplitude * np.sin(angle)
        dq = amplitude * omega * np.cos(angle)
        return q.tolist(), dq.tolist()

    return at


def percentile(sorted_values: list[float], fraction: float) -> float:
    """Return the nearest-rank percentile of already sorted values."""
    return sorted_values[min(len(sorted_values) - 1, int(fraction * len(sorted_values)))]


def run(
    ticks: int, seed: int, *, use_all_pairs: bool
) -> tuple[list[float], list[float], Counter[str], int]:
    """Run the loop; return per-tick wall and CPU seconds, statuses and the overrun count."""
    client = pybullet.connect(pybullet.DIRECT)
    try:
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "bench_cobot.urdf"
            path.write_text(robot_urdf(), encoding="utf-8")
            robot = pybullet.loadURDF(str(path), useFixedBase=True, physicsClientId=client)
        worker = add_worker(client)
        params = SSMParameters()
        links = list(range(1, pybullet.getNumJoints(robot, physicsClientId=client)))
        sensor = SeparationSensor(client, robot, links, worker, params=params)
        monitor = SpeedMonitor(params)
        motion = robot_motion(seed)
        durations: list[float] = []
        cpu_times: list[float] = []
        statuses: Counter[str] = Counter()
        warmup = 500
        for k in range(ticks + warmup):
            t = k * TICK_S
            pybullet.resetBasePositionAndOrientation(
                worker, worker_position(t), (0, 0, 0, 1), physicsClientId=client
            )
            q, dq = motion(t)
            cpu_start, start = time.thread_time(), time.perf_counter()
            if use_all_pairs:
                monitor.update(t, sensor.measure_links(q, dq, t))
            else:
                monitor.update(t, sensor.measure(q, dq, t))
            elapsed = time.perf_counter() - start
            cpu = time.thread_time() - cpu_start
            if elapsed > BUDGET_S:
                monitor.report_overrun(t)
            if k >= warmup:
                durations.append(elapsed)
                cpu_times.append(cpu)
                decision = monitor.last_decision
                assert decision is not None
                statuses[decision.status.value] += 1
        return durations, cpu_times, statuses, monitor.report().overruns
    finally:
        pybullet.disconnect(physicsClientId=client)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ticks", type=int, default=20_000)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--no-gc", action="store_true", help="disable the garbage collector")
    args = parser.parse_args()
    if args.no_gc:
        gc.disable()
    print(
        f"python {platform.python_version()} on {platform.machine()}, {os.cpu_count()} CPUs, "
        f"pybullet {pybullet.getAPIVersion()}, gc {'off' if args.no_gc else 'on'}, "
        f"seed {args.seed}, {args.ticks} ticks at 500 Hz of simulated time"
    )
    print(
        "| variant | median µs | p90 µs | p99 µs | max µs | ticks > 2 ms | CPU median µs "
        "| CPU p99 µs | free | limited | stopped |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for label, all_pairs in (("measure() + update", False), ("measure_links() + update", True)):
        durations, cpu_times, statuses, overruns = run(
            args.ticks, args.seed, use_all_pairs=all_pairs
        )
        ordered, cpu = sorted(durations), sorted(cpu_times)
        free, limited, stopped = (
            f"{100 * statuses[status.value] / len(durations):.0f}%"
            for status in (
                MonitorStatus.FREE,
                MonitorStatus.LIMITED,
                MonitorStatus.PROTECTIVE_STOP,
            )
        )
        print(
            f"| {label} | {statistics.median(ordered) * 1e6:.1f} "
            f"| {percentile(ordered, 0.90) * 1e6:.1f} | {percentile(ordered, 0.99) * 1e6:.1f} "
            f"| {ordered[-1] * 1e6:.0f} | {overruns} | {statistics.median(cpu) * 1e6:.1f} "
            f"| {percentile(cpu, 0.99) * 1e6:.1f} | {free} | {limited} | {stopped} |"
        )


if __name__ == "__main__":
    main()
