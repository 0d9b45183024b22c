"""Motion benchmark of the case-study station: planning, human-aware improvement, SSM execution.

    .venv/bin/python bench/motion.py                   # full run, prints the figures
    .venv/bin/python bench/motion.py --write docs/benchmarks/motion.md \
        --render docs/images/station.png               # also writes the report and the picture

Moves are the station's real ones: between the approach configurations the skill layer chooses
for grasping in the picking box and on P1/P2, placing on P1/P2 and in the placing box, and the
nuts of P1/P2, over seeded start/goal pairs. Reported: first-path planning time (median, p95),
success rate and path length; the human-aware cost after 1 s of BIT* improvement against the
first path's; executed (simulated) time under SSM with a worker at work against the nominal time;
simulated durations of every function kind; and the control loop's tick cost.
"""

from __future__ import annotations

import argparse
import math
import platform
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from robot.execution.control import ControlLoop, ControlSettings
from robot.motion.planner import MotionProblem, PlannerSettings, plan_motion
from robot.motion.space import JointSpace
from robot.motion.worker import PlanningWorker
from robot.scene.avatar import AvatarPose, avatar_motion_for, reach_pose
from robot.scene.layout import HumanTask, RobotTask, StationLayout, TaskKind, Vector3
from robot.scene.planning_scene import ScenePlanningFactory, callbacks_for
from robot.scene.render import Camera, mark_path, render_rgb, write_png
from robot.scene.robot_model import RobotModel
from robot.scene.simulation import Simulation
from robot.scene.world import CellWorld, HeldPiece, SceneState, WorldSpec
from robot.skills.executor import RobotExecutor
from robot.skills.ik import IKSettings
from robot.skills.reach import find_reach_options
from robot.skills.targets import (
    approach_vector,
    grasp_targets,
    nut_targets,
    place_targets,
)
from robot.timing.parametrize import time_parametrize
from robot.timing.trajectory import TimedTrajectory
from tests.robot.conftest import case_study_layout

FAR = AvatarPose(x=9.0, y=5.0)
#: The real moves of the process: (from site, to site).
TRANSITIONS = (
    ("grasp@picking_box", "place@P1"),
    ("grasp@picking_box", "place@P2"),
    ("grasp@P1", "place@placing_box"),
    ("grasp@P2", "place@placing_box"),
    ("place@placing_box", "grasp@picking_box"),
    ("place@P1", "nut@P1"),
    ("place@P2", "nut@P2"),
    ("nut@P1", "grasp@P1"),
    ("nut@P2", "grasp@P2"),
    ("grasp@P1", "place@P2"),
    ("place@P1", "grasp@picking_box"),
    ("nut@P2", "grasp@picking_box"),
)


@dataclass
class Site:
    name: str
    approaches: list[np.ndarray]


def _sites(
    layout: StationLayout, model: RobotModel, planning: CellWorld, world: CellWorld
) -> dict[str, Site]:
    """Approach configurations per site, as the skill layer would choose them (piece 1121)."""
    piece = layout.workpiece("1121")
    relative = np.diag([1.0, -1.0, -1.0, 1.0])
    relative[2, 3] = piece.grasp_offset.z - piece.shape.size.z / 2
    held = HeldPiece("1121", tuple(relative.flatten()))
    current = np.r_[1.5, model.preferred_posture()]
    saved = world.state
    sites: dict[str, Site] = {}
    names = ("grasp@picking_box", "grasp@P1", "grasp@P2", "place@P1", "place@P2")
    for name in (*names, "place@placing_box", "nut@P1", "nut@P2"):
        purpose, where = name.split("@")
        place = layout.place(where)
        if purpose == "place":
            state = SceneState(held=held, gripper_opening=piece.shape.size.x)
        else:
            state = SceneState(pieces=((place.name, piece.name),))
        for w in (planning, world):
            w.apply(state)
        allow: list[tuple[int, int, int, int]] = []
        if purpose == "grasp":
            targets = grasp_targets(layout, where, piece, model.gripper)
            tool, approach = model.gripper_tcp(), approach_vector(place)
            allow = world.gripper_pairs(world.piece_body(place.name) or -1)
        elif purpose == "place":
            targets = place_targets(layout, where, piece, held)
            tool, approach = model.gripper_tcp(), approach_vector(place)
            allow = [(world.held_body or -1, -1, world.support_body(place.name), -1)]
        else:
            targets = nut_targets(layout, where, piece)
            tool, approach = model.screwdriver_tcp(), np.array([0.0, 0.0, 0.10])
            allow = [(world.robot, world.link_index["tool0"], world.support_body(place.name), -1)]
        search = find_reach_options(
            model,
            planning,
            world,
            targets,
            approach=approach,
            flange_to_tool=tool,
            current=current,
            allow=allow,
            ik=IKSettings(),
            per_target=2,
            limit=8,
        )
        sites[name] = Site(name, [o.approach for o in search.options])
        if not sites[name].approaches:
            raise RuntimeError(f"no approach configuration for {name}")
    for w in (planning, world):
        w.apply(saved)
    return sites


NOTES = """
## How to read these figures

- **First path** is `plan_motion`'s time to its first valid path in this process: start and goal
  validity checks, the straight-line try (often enough between approach poses 30 cm above the
  table), else RRTConnect to all candidate goals at once, then 20 ms of shortcutting. The
  planning worker process adds pickling and a pipe round trip (its row). Targets: median
  ≤ 50 ms, success ≥ 99 %.
- **Human-aware cost** is Σ segment length (time metric: s at full joint speed) × mean SSM
  slowdown λ = 1/s along it, with s from `robot.ssm.speed_override` at the predicted worker
  pose and a nominal robot approach speed of 1 m/s; ratios below 1 mean BIT* found a path the
  controller will slow down less for.
- **Executed time under SSM**: each path is timed by toppra and executed by the 500 Hz loop with
  the worker standing 0.8 m along the table from the goal, reaching over it; nominal is the same
  trajectory with nobody near. ISO/TS 15066 with C 0.15 m, a_s 2.5 m/s², T_r 0.15 s,
  v_h 1.6 m/s allows only 0.66 m/s of approach at 1 m and 0.14 m/s at 0.5 m, while a
  time-optimal UR10e moves its wrist at 2-3 m/s: most of a move near the worker is slowed.
  Human-aware paths keep farther away and lose less.
- **Function durations** are simulated seconds of one executor run per cell (the worker walks
  P0 → P3 along her lane in the "worker" columns); planning happens in wall-clock time and is not
  part of them. Overruns (a tick's CPU time above 2 ms) each stop the robot for that tick, which
  costs about 0.25 s of simulated time through the 2/s ramp; they come from rare 5-20 ms stalls
  inside PyBullet's closest-point queries on this shared 2-core VM.
"""


def _nproc() -> str:
    return subprocess.run(["nproc"], capture_output=True, text=True, check=False).stdout.strip()


def _percentile(values: list[float], q: float) -> float:
    return float(np.percentile(values, q)) if values else math.nan


def _machine() -> str:
    try:
        cpu = subprocess.run(
            ["lscpu"], capture_output=True, text=True, check=False
        ).stdout.splitlines()
        model = next(
            (line.split(":", 1)[1].strip() for line in cpu if line.startswith("Model name")), "?"
        )
    except OSError:
        model = "?"
    nproc = subprocess.run(["nproc"], capture_output=True, text=True, check=False).stdout.strip()
    return (
        f"{platform.machine()}, {nproc} cores (nproc), {model}, Python {platform.python_version()}"
    )


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "--pairs", type=int, default=200, help="seeded start/goal pairs for first paths"
    )
    parser.add_argument(
        "--improve-pairs", type=int, default=20, help="pairs improved for 1 s with BIT*"
    )
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--write", type=Path, help="write the figures as markdown to this file")
    parser.add_argument("--render", type=Path, help="render the station to this PNG")
    parser.add_argument("--quick", action="store_true", help="small counts (smoke test)")
    args = parser.parse_args()
    if args.quick:
        args.pairs, args.improve_pairs = 20, 3
    from ompl import util as ou

    ou.RNG.setSeed(args.seed)
    rng = np.random.default_rng(args.seed)
    layout = case_study_layout()
    model = RobotModel(track=layout.track, mount=layout.mount)
    space = JointSpace(tuple(model.lower), tuple(model.upper), tuple(model.max_velocity))
    state = SceneState(pieces=(("P1", "1121"), ("P2", "1121")))
    padded = WorldSpec(layout, model, padding=0.01, with_avatar=True)
    lines: list[str] = []

    def out(text: str = "") -> None:
        print(text, flush=True)
        lines.append(text)

    with Simulation() as planning_sim, Simulation() as true_sim:
        planning = CellWorld(planning_sim, padded)
        world = CellWorld(true_sim, WorldSpec(layout, model))
        planning.apply(state)
        world.apply(state)
        planning.set_avatar(FAR)
        sites = _sites(layout, model, planning, world)
        # 1. First paths (in-process: the planner's own time).
        callbacks = callbacks_for(planning, state, None)
        first_times: list[float] = []
        lengths: list[float] = []
        successes = 0
        problems: list[tuple[str, str, MotionProblem]] = []
        for _ in range(args.pairs):
            a, b = TRANSITIONS[int(rng.integers(len(TRANSITIONS)))]
            start = sites[a].approaches[int(rng.integers(len(sites[a].approaches)))]
            goals = np.vstack(sites[b].approaches[:4])
            problem = MotionProblem.of(start, goals)
            problems.append((a, b, problem))
            plan = plan_motion(space, problem, callbacks, PlannerSettings())
            first_times.append(plan.first_path_time_s)
            if plan.succeeded:
                successes += 1
                lengths.append(plan.length_s)
        out("## First path (RRTConnect after a straight-line try, then 20 ms of shortcutting)")
        out()
        out(
            f"- pairs: {args.pairs} (seed {args.seed}), {len(TRANSITIONS)} kinds of real move, "
            f"{sum(len(s.approaches) for s in sites.values())} approach configurations"
        )
        out(f"- success rate: {successes / args.pairs:.1%}")
        out(
            f"- first-path time: median {np.median(first_times) * 1e3:.1f} ms, "
            f"p95 {_percentile(first_times, 95) * 1e3:.1f} ms, max {max(first_times) * 1e3:.1f} ms"
        )
        out(
            f"- path length (time metric, s at full joint speed): median {np.median(lengths):.2f}, "
            f"p95 {_percentile(lengths, 95):.2f}"
        )
        # The same through the crash-isolated worker process (round trip included).
        sample = problems[: min(50, len(problems))]
        with PlanningWorker(seed=args.seed) as worker:
            worker.start()
            factory = ScenePlanningFactory(spec=padded, state=state, worker=None)
            worker.plan(space, factory, sample[0][2], PlannerSettings())  # build its world once
            worker_times = []
            for _, _, problem in sample:
                t0 = time.perf_counter()
                worker.plan(space, factory, problem, PlannerSettings())
                worker_times.append(time.perf_counter() - t0)
        out(
            f"- through the planning worker process ({len(sample)} requests, round trip): "
            f"median {np.median(worker_times) * 1e3:.1f} ms, "
            f"p95 {_percentile(worker_times, 95) * 1e3:.1f} ms"
        )
        out()
        # 2. Human-aware improvement with a worker reaching into the goal's neighbourhood.
        out("## Human-aware improvement (BIT*, 1 s) and execution under SSM")
        out()
        ratios, improved_count = [], 0
        nominal_times, ssm_first, ssm_improved = [], [], []
        loop = ControlLoop(world, settings=ControlSettings(overrun_is_fault=False))
        clock = loop.run(
            TimedTrajectory.hold(world.configuration, 1.0), start_time_s=0.0
        ).end_time_s
        picked = [p for p in problems if p[0] != p[1]][: args.improve_pairs]
        for _, b, problem in picked:
            where = b.split("@")[1]
            target = layout.place(where).pose.position
            # The worker works one pallet pitch (0.8 m) from the goal, reaching over the table.
            worker_x = target.x + (0.8 if target.x < 1.5 else -0.8)
            predicted = reach_pose(
                worker_x, layout.worker_lane.y, Vector3(worker_x, 0.95, 0.95), world.avatar.geometry
            )  # type: ignore[union-attr]
            cb = callbacks_for(planning, state, predicted)
            first = plan_motion(space, problem, cb, PlannerSettings())
            better = plan_motion(space, problem, cb, PlannerSettings(improve_time_s=1.0))
            if not (first.succeeded and better.succeeded):
                continue
            ratios.append(better.cost_s / first.first_path_cost_s)
            improved_count += better.improved
            for path, bucket in ((first.path, ssm_first), (better.path, ssm_improved)):
                trajectory = time_parametrize(
                    path, max_velocity=model.max_velocity, max_acceleration=model.max_acceleration
                ).trajectory
                world.set_avatar(FAR)
                report = loop.run(trajectory, start_time_s=clock)
                clock = report.end_time_s
                if bucket is ssm_first:
                    nominal_times.append(report.duration_s)
                world.set_avatar(predicted)
                report = loop.run(trajectory, start_time_s=clock)
                clock = report.end_time_s
                bucket.append(report.duration_s)
                world.set_avatar(FAR)
                clock = loop.run(
                    TimedTrajectory.hold(world.configuration, 1.0), start_time_s=clock
                ).end_time_s
        out(f"- pairs: {len(ratios)}; the worker reaches into the table 0.8 m along from the goal")
        out(
            f"- human-aware cost after 1 s / first path's: median {np.median(ratios):.3f}, "
            f"best {min(ratios):.3f}; improved in {improved_count} of {len(ratios)}"
        )
        total_nominal = sum(nominal_times)
        out(
            f"- executed time, first paths: nominal {total_nominal:.1f} s, "
            f"under SSM {sum(ssm_first):.1f} s "
            f"(slowdown ×{sum(ssm_first) / total_nominal:.2f})"
        )
        out(
            f"- executed time under SSM, improved paths: {sum(ssm_improved):.1f} s "
            f"(×{sum(ssm_improved) / total_nominal:.2f} of the first paths' nominal)"
        )
        out()
    # 3. Every function kind, end to end (simulated durations), worker away then at work.
    out("## Robot functions end to end (simulated seconds; worker away / walking P0→P3)")
    out()
    out("| function | P1 | P2 | P1, worker | P2, worker | wall s (P1) |")
    out("|---|---|---|---|---|---|")

    def loaded(position: str) -> dict[str, object]:
        return {"pieces": [(position, "1121")]}

    def tight(position: str) -> dict[str, object]:
        return {"pieces": [(position, "1121")], "tight": [position]}

    def empty(position: str) -> dict[str, object]:
        return {}

    kinds = [
        (TaskKind.PICK, empty),
        (TaskKind.RELEASE, loaded),
        (TaskKind.MOUNT, empty),
        (TaskKind.UNMOUNT, tight),
        (TaskKind.SCREW, loaded),
        (TaskKind.UNSCREW, tight),
        (TaskKind.STABILIZE, loaded),
    ]
    ticks: list[float] = []
    overruns = total_ticks = 0
    human = HumanTask("pickplace_p0p3", ("P0", "P3"), 20.0)
    with PlanningWorker(seed=args.seed) as worker:
        for kind, setup in kinds:
            row = [kind.value]
            wall_p1 = 0.0
            for with_worker in (False, True):
                for position in ("P1", "P2"):
                    walk = avatar_motion_for(human, layout) if with_worker else None
                    task = RobotTask(kind.value, kind, "1121", location=position, hold_s=3.0)
                    with RobotExecutor(
                        layout,
                        planner=worker,
                        worker=None if with_worker else FAR,
                        **setup(position),  # type: ignore[arg-type]
                    ) as executor:
                        t0 = time.perf_counter()
                        result = executor.execute(task, worker_path=walk)
                        if position == "P1" and not with_worker:
                            wall_p1 = time.perf_counter() - t0
                    row.append(
                        f"{result.duration_s:.1f}" if result.succeeded else result.code.value
                    )
                    overruns += result.overruns
            row.append(f"{wall_p1:.1f}")
            out("| " + " | ".join(row) + " |")
    # Control tick cost (CPU time per 2 ms tick: sensor + monitor + contacts + bookkeeping).
    with Simulation() as sim:
        world = CellWorld(sim, WorldSpec(layout, model))
        world.set_avatar(AvatarPose(x=1.8, y=1.5))
        trajectory = time_parametrize(
            np.vstack(
                [np.r_[0.5, model.preferred_posture()], np.r_[2.5, model.preferred_posture()]]
            ),
            max_velocity=model.max_velocity,
            max_acceleration=model.max_acceleration,
        ).trajectory
        loop = ControlLoop(world)
        for _ in range(10):
            world.set_configuration(trajectory.start)
            report = loop.run(trajectory, start_time_s=0.0 if not ticks else report.end_time_s)
            ticks.append(report.mean_tick_s)
            total_ticks += report.ticks
    out()
    out("## Control loop")
    out()
    out(
        "- mean tick (CPU time, separation + Jacobian + monitor + contacts): "
        f"{np.mean(ticks) * 1e3:.3f} ms "
        f"of the 2 ms budget; {total_ticks} ticks"
    )
    out(f"- overruns during the function runs above: {overruns}")
    out()
    out(f"Machine: {_machine()}.")
    if args.write:
        header = [
            "# Motion benchmark (robot layer)",
            "",
            "Command (from the repository root): `.venv/bin/python bench/motion.py"
            + (" --quick" if args.quick else "")
            + f" --seed {args.seed}`",
            "",
        ]
        lscpu = subprocess.run(["lscpu"], capture_output=True, text=True, check=False).stdout
        machine = [
            "",
            "`nproc; lscpu | head`:",
            "",
            "```",
            _nproc(),
            *lscpu.splitlines()[:10],
            "```",
        ]
        args.write.parent.mkdir(parents=True, exist_ok=True)
        text = "\n".join(header + lines + machine + ["", NOTES.strip(), ""])
        args.write.write_text(text, encoding="utf-8")
    if args.render:
        render_station(layout, model, args.render)


def render_station(layout: StationLayout, model: RobotModel, path: Path) -> None:
    """Render the station: robot reaching into P1's approach, the worker at P2, a planned path."""
    with Simulation() as sim:
        world = CellWorld(sim, WorldSpec(layout, model))
        world.apply(SceneState(pieces=(("P1", "1121"), ("P2", "0218"), ("picking_box", "1122"))))
        planning_sim = Simulation()
        planning = CellWorld(
            planning_sim, WorldSpec(layout, model, padding=0.01, with_avatar=False)
        )
        planning.apply(world.state)
        sites = _sites(layout, model, planning, world)
        start, goal = sites["grasp@picking_box"].approaches[0], sites["place@P1"].approaches[0]
        worker = reach_pose(
            1.9, layout.worker_lane.y, Vector3(1.9, 0.95, 0.97), world.avatar.geometry
        )  # type: ignore[union-attr]
        callbacks = callbacks_for(planning, world.state, worker)
        plan = plan_motion(
            JointSpace(tuple(model.lower), tuple(model.upper), tuple(model.max_velocity)),
            MotionProblem.of(start, goal[None, :]),
            callbacks,
            PlannerSettings(),
        )
        planning_sim.close()
        world.set_configuration(plan.path[-1] if plan.succeeded else goal)
        world.set_gripper(0.11)
        world.set_avatar(worker)
        if plan.succeeded:
            mark_path(sim, plan.tcp_path, every=1)
        image = render_rgb(
            sim,
            Camera(
                eye=(-0.9, -1.9, 2.9), target=(1.5, 0.75, 0.75), fov_deg=50, width=1400, height=900
            ),
        )
        write_png(path, image)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
