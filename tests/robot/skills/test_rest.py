"""Pallet types with a side rest (lus_cell.owl's 1121): the unmounted piece waits on the rest.

After unmounting, the seat is free for the next piece while the finished one still waits to be
released, so `pick` and `release` may follow `unmount` in either order. Without a rest (0218,
1122) the piece stays loose on its seat, as before.
"""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np
import pybullet as pb
import pytest

from robot.errors import LayoutError
from robot.motion.worker import PlanningWorker
from robot.scene.layout import RobotTask, StationLayout, TaskKind
from robot.scene.world import rest_piece_pose, resting_piece_pose
from robot.skills.executor import RobotExecutor
from robot.skills.results import ResultCode, RobotTaskResult
from robot.skills.steps import (
    Grasp,
    PreconditionFailed,
    Purpose,
    Reach,
    Release,
    Retreat,
    SymbolicState,
    check_preconditions,
    decompose,
    describe,
)


def _run(kind: TaskKind, state: SymbolicState, layout: StationLayout) -> SymbolicState:
    steps = decompose(RobotTask(kind.value, kind, "1121", location="P2"), layout, state)
    return check_preconditions(steps, layout, state)


def test_unmount_lays_the_piece_on_the_rest_and_frees_the_seat(kb_layout: StationLayout) -> None:
    state = SymbolicState(pieces={"P2": "1121"}, tight=frozenset({"P2"}))
    steps = decompose(RobotTask("u", TaskKind.UNMOUNT, "1121", location="P2"), kb_layout, state)
    assert [describe(s) for s in steps] == [
        "reach nut at P2",
        "loosen the nut at P2 (tool on)",
        "retreat from P2",
        "reach grasp at P2",
        "close gripper on the piece at P2",
        "retreat from P2",  # lifts the piece off its seat
        "reach place at the rest of P2",
        "open gripper at the rest of P2",
        "retreat from the rest of P2",
    ]
    assert steps[-3:] == (
        Reach(Purpose.PLACE, "P2", "1121", rest=True),
        Release("P2", rest=True),
        Retreat("P2", Purpose.PLACE, rest=True),
    )
    end = check_preconditions(steps, kb_layout, state)
    assert end.pieces == {} and end.resting == {"P2": "1121"} and end.tight == frozenset()


@pytest.mark.parametrize(
    "order",
    [(TaskKind.PICK, TaskKind.RELEASE), (TaskKind.RELEASE, TaskKind.PICK)],
    ids=["pick-then-release", "release-then-pick"],
)
def test_pick_and_release_follow_unmount_in_either_order(
    kb_layout: StationLayout, order: tuple[TaskKind, TaskKind]
) -> None:
    state = _run(TaskKind.UNMOUNT, SymbolicState(pieces={"P2": "1121"}), kb_layout)
    for kind in order:
        state = _run(kind, state, kb_layout)
    assert state.pieces == {"P2": "1121"} and state.resting == {} and state.held is None
    # And the new piece is mounted on the seat afterwards.
    state = _run(TaskKind.MOUNT, state, kb_layout)
    assert state.pieces == {"P2": "1121"}


def test_release_takes_from_the_rest_when_a_piece_waits_there(kb_layout: StationLayout) -> None:
    both = SymbolicState(pieces={"P2": "1121"}, resting={"P2": "1121"})
    steps = decompose(RobotTask("r", TaskKind.RELEASE, "1121", location="P2"), kb_layout, both)
    assert steps[:2] == (Reach(Purpose.GRASP, "P2", "1121", rest=True), Grasp("P2", "1121", True))
    end = check_preconditions(steps, kb_layout, both)
    assert end.pieces == {"P2": "1121"} and end.resting == {}  # the new piece stays seated
    seat_only = SymbolicState(pieces={"P2": "1121"})
    steps = decompose(RobotTask("r", TaskKind.RELEASE, "1121", location="P2"), kb_layout, seat_only)
    assert steps[0] == Reach(Purpose.GRASP, "P2", "1121")  # no piece on the rest: the seat
    assert check_preconditions(steps, kb_layout, seat_only).pieces == {}


def test_seat_and_rest_are_checked_separately(kb_layout: StationLayout) -> None:
    waiting = SymbolicState(pieces={"P2": "1121"}, resting={"P2": "1121"})
    with pytest.raises(PreconditionFailed, match="the rest of P2 already holds a 1121"):
        _run(TaskKind.UNMOUNT, waiting, kb_layout)
    with pytest.raises(PreconditionFailed, match="P2 is occupied by a 1121"):
        _run(TaskKind.PICK, waiting, kb_layout)
    # A piece on the rest does not block the seat.
    assert _run(TaskKind.PICK, SymbolicState(resting={"P2": "1121"}), kb_layout).pieces == {
        "P2": "1121"
    }


def test_without_a_rest_unmount_leaves_the_piece_on_its_seat(kb_layout: StationLayout) -> None:
    state = SymbolicState(pieces={"P1": "0218"})
    steps = decompose(RobotTask("u", TaskKind.UNMOUNT, "0218", location="P1"), kb_layout, state)
    assert not any(getattr(s, "rest", False) for s in steps)
    assert "set the piece down loose at P1" in [describe(s) for s in steps]
    end = check_preconditions(steps, kb_layout, state)
    assert end.pieces == {"P1": "0218"} and end.resting == {}


# -- in simulation ---------------------------------------------------------------------------


@pytest.fixture
def executor(kb_layout: StationLayout, planning_worker: PlanningWorker) -> Iterator[RobotExecutor]:
    with RobotExecutor(
        kb_layout, planner=planning_worker, pieces=[("P2", "1121")], tight=["P2"]
    ) as made:
        yield made


def _execute(executor: RobotExecutor, kind: TaskKind) -> RobotTaskResult:
    result = executor.execute(RobotTask(f"{kind.value}_p2", kind, "1121", location="P2"))
    assert result.code is ResultCode.SUCCESS, result.message
    assert result.collisions == ()
    assert executor.world.contacts() == []
    assert executor.scene.held is None
    return result


def _centre(executor: RobotExecutor, body: int | None) -> np.ndarray:
    assert body is not None
    position, _ = pb.getBasePositionAndOrientation(body, physicsClientId=executor.world.sim.client)
    return np.array(position)


@pytest.mark.slow
@pytest.mark.parametrize(
    "order",
    [(TaskKind.PICK, TaskKind.RELEASE), (TaskKind.RELEASE, TaskKind.PICK)],
    ids=["pick-then-release", "release-then-pick"],
)
def test_the_robot_unmounts_to_the_rest_then_picks_and_releases(
    executor: RobotExecutor, kb_layout: StationLayout, order: tuple[TaskKind, TaskKind]
) -> None:
    position = kb_layout.position("P2")
    piece = kb_layout.workpiece("1121")
    seat = np.array(resting_piece_pose(position, piece.shape.size.z))
    rest = np.array(rest_piece_pose(position, piece))
    assert np.linalg.norm(rest - seat) > 0.15

    unmount = _execute(executor, TaskKind.UNMOUNT)
    names = [s.name for s in unmount.skills]
    assert names.index("loosen the nut at P2 (tool on)") < names.index(
        "close gripper on the piece at P2"
    )
    assert names.index("close gripper on the piece at P2") < names.index(
        "open gripper at the rest of P2"
    )
    assert executor.scene.piece_at("P2") is None
    assert executor.scene.piece_at("P2", rest=True) == "1121"
    assert executor.world.piece_body("P2") is None
    np.testing.assert_allclose(_centre(executor, executor.world.piece_body("P2", rest=True)), rest)
    # The tool point ended above the rest: the piece was carried there, not teleported.
    end = unmount.trajectory[-1]
    assert math.dist(end[:2], rest[:2]) < 0.01

    for kind in order:
        _execute(executor, kind)
        if kind is TaskKind.PICK:
            np.testing.assert_allclose(_centre(executor, executor.world.piece_body("P2")), seat)
    assert executor.scene.pieces == (("P2", "1121"),)
    assert executor.scene.resting == ()
    assert executor.world.piece_body("P2", rest=True) is None
    _execute(executor, TaskKind.MOUNT)  # the new piece is seated: the pallet is ready to screw
    assert executor.symbolic_state.resting == {}


@pytest.mark.slow
def test_a_piece_another_agent_unmounted_waits_on_the_rest(
    kb_layout: StationLayout, planning_worker: PlanningWorker
) -> None:
    with RobotExecutor(kb_layout, planner=planning_worker, pieces=[("P2", "1121")]) as executor:
        executor.piece_unmounted("P2")  # the worker laid it on the rest
        assert executor.scene.resting == (("P2", "1121"),) and executor.scene.pieces == ()
        _execute(executor, TaskKind.PICK)
        executor.piece_released("P2")  # the worker takes the finished piece from the rest
        assert executor.scene.resting == () and executor.scene.pieces == (("P2", "1121"),)
        executor.piece_released("P2")  # nothing on the rest: from the seat
        assert executor.scene.pieces == ()
    with RobotExecutor(kb_layout, planner=planning_worker, pieces=[("P1", "0218")]) as executor:
        executor.piece_unmounted("P1")  # no rest: it stays loose on its seat
        assert executor.scene.pieces == (("P1", "0218"),) and executor.scene.resting == ()
        with pytest.raises(LayoutError, match="has no rest"):
            executor.set_piece("P1", "0218", rest=True)
