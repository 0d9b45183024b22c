"""Every robot function kind of the case study, end to end in simulation, at P1 and at P2.

Each test starts from the state the function needs, runs it through decomposition, IK, OMPL
planning (in the worker process), toppra timing and the SSM-scaled control loop with a contact
check on every tick, and checks the outcome and the state it leaves behind.
"""

from __future__ import annotations

from collections.abc import Callable

import pytest

from robot.motion.worker import PlanningWorker
from robot.scene.layout import RobotTask, StationLayout, TaskKind
from robot.skills.executor import RobotExecutor
from robot.skills.results import ProgressKind, ResultCode, RobotTaskResult

POSITIONS = ("P1", "P2")
Make = Callable[..., RobotExecutor]


def _check_success(result: RobotTaskResult, executor: RobotExecutor) -> None:
    assert result.code is ResultCode.SUCCESS, result.message
    assert all(skill.code is ResultCode.SUCCESS for skill in result.skills)
    assert result.collisions == ()
    assert executor.world.contacts() == []  # and nothing touches at the end either
    # Measured (simulated) durations are reported per skill and add up.
    assert result.duration_s > 1.0
    assert sum(s.duration_s for s in result.skills) == pytest.approx(result.duration_s, abs=1e-6)
    assert result.planning_time_s > 0.0
    assert len(result.trajectory) > 10 and result.planned_paths
    assert executor.scene.held is None


@pytest.mark.parametrize("position", POSITIONS)
def test_pick_puts_a_raw_piece_from_the_picking_box_on_the_pallet(
    make_executor: Make, position: str
) -> None:
    executor = make_executor()
    result = executor.execute(
        RobotTask(f"pick_{position}", TaskKind.PICK, "1121", location=position)
    )
    _check_success(result, executor)
    assert executor.scene.piece_at(position) == "1121"
    names = [s.name for s in result.skills]
    assert names.index("close gripper on the piece at picking_box") < names.index(
        f"open gripper at {position}"
    )


@pytest.mark.parametrize("position", POSITIONS)
def test_release_takes_the_worked_piece_to_the_placing_box(
    make_executor: Make, position: str
) -> None:
    executor = make_executor(pieces=[(position, "0218")])
    result = executor.execute(
        RobotTask(f"release_{position}", TaskKind.RELEASE, "0218", location=position)
    )
    _check_success(result, executor)
    assert executor.scene.piece_at(position) is None
    assert "open gripper at placing_box" in [s.name for s in result.skills]


@pytest.mark.parametrize(("start", "end"), [("P1", "P2"), ("P2", "P1")])
def test_pick_place_moves_a_piece_between_pallets(
    make_executor: Make, start: str, end: str
) -> None:
    executor = make_executor(pieces=[(start, "1122")])
    task = RobotTask(
        "pickplace", TaskKind.PICK_PLACE, "1122", start_location=start, end_location=end
    )
    result = executor.execute(task)
    _check_success(result, executor)
    assert executor.scene.piece_at(start) is None
    assert executor.scene.piece_at(end) == "1122"


@pytest.mark.parametrize("position", POSITIONS)
def test_place_sets_the_held_piece_down(make_executor: Make, position: str) -> None:
    executor = make_executor(held="1121")
    result = executor.execute(
        RobotTask(f"place_{position}", TaskKind.PLACE, "1121", location=position)
    )
    _check_success(result, executor)
    assert executor.scene.piece_at(position) == "1121"


@pytest.mark.parametrize("position", POSITIONS)
def test_mount_places_a_raw_piece_and_locks_the_bracket(make_executor: Make, position: str) -> None:
    executor = make_executor()
    result = executor.execute(
        RobotTask(f"mount_{position}", TaskKind.MOUNT, "1122", location=position)
    )
    _check_success(result, executor)
    assert executor.scene.piece_at(position) == "1122"
    names = [s.name for s in result.skills]
    assert names[-2:] == [f"push the bracket at {position}", f"retreat from {position}"]


@pytest.mark.parametrize("position", POSITIONS)
def test_unmount_loosens_and_unlocks_the_piece(make_executor: Make, position: str) -> None:
    executor = make_executor(pieces=[(position, "1121")], tight=[position])
    events: list[ProgressKind] = []
    task = RobotTask(f"unmount_{position}", TaskKind.UNMOUNT, "1121", location=position)
    result = executor.execute(task, progress=lambda e: events.append(e.kind))
    _check_success(result, executor)
    assert executor.scene.piece_at(position) == "1121"  # unlocked, left for the release
    assert position not in executor.symbolic_state.tight
    names = [s.name for s in result.skills]
    # The paper's sequence up to the grasp: approach the nut, unscrew (tool on), push the bracket.
    order = [
        f"approach nut at {position}",
        f"loosen the nut at {position} (tool on)",
        f"push the bracket at {position}",
    ]
    assert [names.index(n) for n in order] == sorted(names.index(n) for n in order)
    assert events[0] is ProgressKind.TASK_STARTED and events[-1] is ProgressKind.TASK_FINISHED
    assert ProgressKind.PATH_PLANNED in events


@pytest.mark.parametrize("position", POSITIONS)
def test_stabilize_holds_the_piece_in_place(make_executor: Make, position: str) -> None:
    executor = make_executor(pieces=[(position, "1122")])
    task = RobotTask(
        f"stabilize_{position}", TaskKind.STABILIZE, "1122", location=position, hold_s=3.0
    )
    result = executor.execute(task)
    _check_success(result, executor)
    hold = next(s for s in result.skills if s.name == f"hold the piece at {position}")
    assert hold.duration_s >= 3.0 - 1e-9
    assert executor.scene.piece_at(position) == "1122"


@pytest.mark.parametrize("position", POSITIONS)
def test_screw_tightens_the_nut(make_executor: Make, position: str) -> None:
    executor = make_executor(pieces=[(position, "0218")])
    result = executor.execute(
        RobotTask(f"screw_{position}", TaskKind.SCREW, "0218", location=position)
    )
    _check_success(result, executor)
    assert position in executor.symbolic_state.tight
    tool_on = next(s for s in result.skills if "tighten" in s.name)
    assert tool_on.duration_s >= executor.model.screwdriver.screw_time_s - 1e-9


@pytest.mark.parametrize("position", POSITIONS)
def test_unscrew_loosens_the_nut(make_executor: Make, position: str) -> None:
    executor = make_executor(pieces=[(position, "1122")], tight=[position])
    result = executor.execute(
        RobotTask(f"unscrew_{position}", TaskKind.UNSCREW, "1122", location=position)
    )
    _check_success(result, executor)
    assert position not in executor.symbolic_state.tight
    assert executor.scene.piece_at(position) == "1122"


@pytest.mark.parametrize("position", POSITIONS)
def test_without_a_bracket_mount_presses_the_piece_into_its_seat(
    kb_layout: StationLayout, planning_worker: PlanningWorker, position: str
) -> None:
    with RobotExecutor(kb_layout, planner=planning_worker, pieces=[(position, "0218")]) as executor:
        result = executor.execute(
            RobotTask(f"mount_{position}", TaskKind.MOUNT, "0218", location=position)
        )
        _check_success(result, executor)
        names = [s.name for s in result.skills]
        assert f"press the piece into its seat at {position}" in names
        assert executor.scene.piece_at(position) == "0218"


@pytest.mark.parametrize("position", POSITIONS)
def test_without_a_bracket_unmount_lifts_the_piece_off_its_seat(
    kb_layout: StationLayout, planning_worker: PlanningWorker, position: str
) -> None:
    # 0218 has no side rest (1121 has: tests/robot/skills/test_rest.py)
    pieces = [(position, "0218")]
    with RobotExecutor(
        kb_layout, planner=planning_worker, pieces=pieces, tight=[position]
    ) as executor:
        result = executor.execute(
            RobotTask(f"unmount_{position}", TaskKind.UNMOUNT, "0218", location=position)
        )
        _check_success(result, executor)
        names = [s.name for s in result.skills]
        assert names.index(f"loosen the nut at {position} (tool on)") < names.index(
            f"lift the piece off its seat at {position}"
        )
        assert executor.scene.piece_at(position) == "0218"
