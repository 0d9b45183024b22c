"""Decomposition of each function kind into skill steps, and the symbolic preconditions."""

from __future__ import annotations

import pytest

from robot.scene.layout import RobotTask, StationLayout, TaskKind
from robot.skills.steps import (
    Fasten,
    Grasp,
    Hold,
    PreconditionFailed,
    Purpose,
    Push,
    Reach,
    Release,
    Retreat,
    Stroke,
    SymbolicState,
    Tool,
    check_preconditions,
    decompose,
    describe,
)


def _kinds(steps: tuple[object, ...]) -> list[str]:
    return [describe(s) for s in steps]  # type: ignore[arg-type]


def test_pick_is_box_to_pallet_and_release_is_pallet_to_box(layout: StationLayout) -> None:
    pick = decompose(RobotTask("f", TaskKind.PICK, "1121", location="p1"), layout, SymbolicState())
    assert pick == (
        Reach(Purpose.GRASP, "picking_box", "1121"),
        Grasp("picking_box", "1121"),
        Retreat("picking_box", Purpose.GRASP),
        Reach(Purpose.PLACE, "P1", "1121"),
        Release("P1"),
        Retreat("P1", Purpose.PLACE),
    )
    release = decompose(
        RobotTask("f", TaskKind.RELEASE, "1121", location="P2"), layout, SymbolicState()
    )
    assert release[0] == Reach(Purpose.GRASP, "P2", "1121")
    assert release[3] == Reach(Purpose.PLACE, "placing_box", "1121")


def test_unmount_unlocks_and_mount_locks(layout: StationLayout) -> None:
    state = SymbolicState(pieces={"P2": "1121"}, tight=frozenset({"P2"}))
    unmount = decompose(RobotTask("f", TaskKind.UNMOUNT, "1121", location="P2"), layout, state)
    assert [type(s).__name__ for s in unmount] == [
        "Reach", "Fasten", "Retreat",  # approach the nut, unscrew (tool on)
        "Reach", "Push", "Retreat",  # push the locking bracket
    ]  # fmt: skip
    assert unmount[1] == Fasten("P2", tighten=False)
    # A loose nut is not loosened again.
    loose = decompose(
        RobotTask("f", TaskKind.UNMOUNT, "1121", location="P2"),
        layout,
        SymbolicState(pieces={"P2": "1121"}),
    )
    assert not any(isinstance(s, Fasten) for s in loose)
    mount = decompose(
        RobotTask("f", TaskKind.MOUNT, "1121", location="P2"), layout, SymbolicState()
    )
    assert isinstance(mount[0], Reach) and mount[0].location == "picking_box"
    assert isinstance(mount[-2], Push)
    already = decompose(
        RobotTask("f", TaskKind.MOUNT, "1121", location="P2"),
        layout,
        SymbolicState(pieces={"P2": "1121"}),
    )
    assert already[0] == Reach(Purpose.BRACKET, "P2", "1121")


def test_the_case_study_process_chains_without_a_failed_precondition(layout: StationLayout) -> None:
    # lus_cell.owl orders a pallet's robot functions: unscrew, unmount, release, pick, mount,
    # screw, stabilize (the worker places and finishes the pallet around them).
    state = SymbolicState(pieces={"P1": "1122"}, tight=frozenset({"P1"}))
    for kind in (
        TaskKind.UNSCREW,
        TaskKind.UNMOUNT,
        TaskKind.RELEASE,
        TaskKind.PICK,
        TaskKind.MOUNT,
        TaskKind.SCREW,
        TaskKind.STABILIZE,
    ):
        steps = decompose(RobotTask(kind.value, kind, "1122", location="P1"), layout, state)
        state = check_preconditions(steps, layout, state)
    assert state.pieces == {"P1": "1122"} and state.tight == {"P1"} and state.held is None


def test_stabilize_grasps_holds_and_lets_go_in_place(layout: StationLayout) -> None:
    task = RobotTask("f", TaskKind.STABILIZE, "1122", location="P2", hold_s=4.0)
    steps = decompose(task, layout, SymbolicState(pieces={"P2": "1122"}))
    assert steps == (
        Reach(Purpose.GRASP, "P2", "1122"),
        Grasp("P2", "1122"),
        Hold("P2", 4.0),
        Release("P2"),
        Retreat("P2", Purpose.PLACE),
    )
    end = check_preconditions(steps, layout, SymbolicState(pieces={"P2": "1122"}))
    assert end.pieces == {"P2": "1122"}


def test_screw_and_unscrew_use_the_screwdriver(layout: StationLayout) -> None:
    steps = decompose(
        RobotTask("f", TaskKind.SCREW, "0218", location="P1"), layout, SymbolicState()
    )
    assert steps[0] == Reach(Purpose.NUT, "P1", "0218") and steps[0].tool is Tool.SCREWDRIVER
    assert steps[1] == Fasten("P1", tighten=True)
    state = check_preconditions(steps, layout, SymbolicState(pieces={"P1": "0218"}))
    assert state.tight == {"P1"}


def test_preconditions_follow_the_pieces_through_the_steps(layout: StationLayout) -> None:
    steps = decompose(
        RobotTask("f", TaskKind.PICK_PLACE, "1122", start_location="P1", end_location="P2"),
        layout,
        SymbolicState(),
    )
    end = check_preconditions(steps, layout, SymbolicState(pieces={"P1": "1122"}))
    assert end.pieces == {"P2": "1122"} and end.held is None
    with pytest.raises(PreconditionFailed, match="already holds a 1121"):
        check_preconditions(steps, layout, SymbolicState(pieces={"P1": "1122"}, held="1121"))
    with pytest.raises(PreconditionFailed, match="P2 is occupied by a 0218"):
        check_preconditions(steps, layout, SymbolicState(pieces={"P1": "1122", "P2": "0218"}))
    with pytest.raises(PreconditionFailed, match="gripper is not fitted"):
        check_preconditions(
            steps, layout, SymbolicState(pieces={"P1": "1122"}, tools=frozenset({Tool.SCREWDRIVER}))
        )


def test_the_picking_box_supplies_any_type_and_boxes_accept_any_number(
    layout: StationLayout,
) -> None:
    steps = decompose(
        RobotTask("f", TaskKind.PICK_PLACE, "0218", start_location="pbox", end_location="rbox"),
        layout,
        SymbolicState(),
    )
    end = check_preconditions(
        steps, layout, SymbolicState(pieces={"picking_box": "1121", "placing_box": "1122"})
    )
    assert end.held is None and "picking_box" not in end.pieces


def test_without_a_bracket_mount_presses_and_unmount_lifts(kb_layout: StationLayout) -> None:
    state = SymbolicState(pieces={"P1": "0218"})
    mount = decompose(RobotTask("f", TaskKind.MOUNT, "0218", location="P1"), kb_layout, state)
    assert mount == (
        Reach(Purpose.SEAT, "P1", "0218"),
        Push("P1", "0218", Stroke.PRESS),
        Retreat("P1", Purpose.SEAT),
    )
    unmount = decompose(RobotTask("f", TaskKind.UNMOUNT, "0218", location="P1"), kb_layout, state)
    assert [s.stroke for s in unmount if isinstance(s, Push)] == [Stroke.LIFT, Stroke.LOWER]
    assert check_preconditions(unmount, kb_layout, state).pieces == {"P1": "0218"}
