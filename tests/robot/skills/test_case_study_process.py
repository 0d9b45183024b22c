"""lus_cell.owl's robot functions in the order of its process, per pallet type and position.

The ontology orders a pallet's work as place (worker), unscrew, unmount, release, pick, mount,
screw, inspect (worker, with the robot stabilising 1122) and finish (worker). With the robot
doing every robot function in turn on the knowledge base's geometry (no bracket, per-type nuts),
this runs all 38 robot functions of lus_cell.owl end to end.
"""

from __future__ import annotations

import pytest

from robot.motion.worker import PlanningWorker
from robot.scene.layout import RobotTask, StationLayout, TaskKind
from robot.skills.executor import RobotExecutor
from robot.skills.results import ResultCode

ORDER = (
    TaskKind.UNSCREW,
    TaskKind.UNMOUNT,
    TaskKind.RELEASE,
    TaskKind.PICK,
    TaskKind.MOUNT,
    TaskKind.SCREW,
    TaskKind.STABILIZE,
)


@pytest.mark.slow
@pytest.mark.parametrize("workpiece", ["0218", "1121", "1122"])
@pytest.mark.parametrize("position", ["P1", "P2"])
def test_a_pallets_robot_functions_run_in_process_order(
    kb_layout: StationLayout, planning_worker: PlanningWorker, position: str, workpiece: str
) -> None:
    kinds = ORDER if workpiece == "1122" else ORDER[:-1]  # only 1122 is stabilised
    with RobotExecutor(
        kb_layout, planner=planning_worker, pieces=[(position, workpiece)], tight=[position]
    ) as executor:
        durations = {}
        for kind in kinds:
            name = f"f_{kind.value}_{workpiece}_{position.lower()}_robot"
            task = RobotTask(name, kind, workpiece, location=position, hold_s=2.0)
            result = executor.execute(task)
            assert result.code is ResultCode.SUCCESS, f"{name}: {result.message}"
            assert result.collisions == ()
            durations[name] = result.duration_s
        assert executor.scene.piece_at(position) == workpiece
        assert position in executor.symbolic_state.tight
        assert executor.world.contacts() == []
    assert all(d > 0.0 for d in durations.values())
