"""The case-study station (loading/unloading station, SHAREWORK) as a test fixture.

These numbers are the knowledge base's (`ontologies/lus_cell.owl` carries the same); the robot
package hard-codes no coordinate, so tests build the layout here.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator

import pytest

from robot.scene.layout import (
    Box,
    Container,
    ContainerRole,
    LinearTrack,
    Obstacle,
    Pose,
    Position,
    RobotMount,
    StationLayout,
    Vector3,
    WorkerLane,
    Workpiece,
)
from robot.scene.robot_model import RobotModel
from robot.scene.simulation import Simulation
from robot.scene.world import CellWorld, WorldSpec

PALLET_FOOTPRINT = Box(Vector3(0.50, 0.50, 0.12))
APPROACH = Vector3(0.0, 0.0, 0.30)
BOX_SIZE = Box(Vector3(0.30, 0.20, 0.12))
PIECE_SIZES = {"0218": (0.12, 0.12, 0.10), "1121": (0.16, 0.10, 0.08), "1122": (0.10, 0.10, 0.14)}
ROBOT_POSITIONS = ("P1", "P2")


def case_study_layout() -> StationLayout:
    """Return the loading/unloading station of the case study."""
    positions = tuple(
        Position(
            name=f"P{i}",
            label=f"p{i}",
            pose=Pose(Vector3(x, 0.85, 0.75)),
            footprint=PALLET_FOOTPRINT,
            approach_offset=APPROACH,
        )
        for i, x in enumerate((0.30, 1.10, 1.90, 2.70))
    )
    containers = (
        Container(
            name="picking_box",
            label="pbox",
            role=ContainerRole.PICKING,
            pose=Pose(Vector3(0.70, 0.55, 0.75)),
            size=BOX_SIZE,
            approach_offset=APPROACH,
        ),
        Container(
            name="placing_box",
            label="rbox",
            role=ContainerRole.PLACING,
            pose=Pose(Vector3(2.30, 0.55, 0.75)),
            size=BOX_SIZE,
            approach_offset=APPROACH,
        ),
    )
    obstacles = (
        Obstacle("table", Pose(Vector3(1.5, 0.85, 0.375)), Box(Vector3(3.4, 0.9, 0.75))),
        Obstacle("column", Pose(Vector3(3.30, 0.40, 1.00)), Box(Vector3(0.20, 0.20, 2.00))),
    )
    workpieces = tuple(
        Workpiece(
            name=name,
            label=name,
            shape=Box(Vector3(*size)),
            grasp_offset=Vector3(0.0, 0.0, size[2] / 2 + 0.02),
            screw_point=Vector3(0.15, 0.0, 0.12),
            bracket_point=Vector3(-0.15, 0.0, 0.16),
            bracket_push=Vector3(0.03, 0.0, 0.0),
        )
        for name, size in PIECE_SIZES.items()
    )
    return StationLayout(
        track=LinearTrack(start=Vector3(0.0, 0.0, 0.0), end=Vector3(3.0, 0.0, 0.0)),
        mount=RobotMount(height=0.80),
        positions=positions,
        containers=containers,
        obstacles=obstacles,
        workpieces=workpieces,
        worker_lane=WorkerLane(y=1.5, x_min=0.0, x_max=3.0),
        name="lus_cell",
    )


#: lus_cell.owl's variant: no locking bracket, and each pallet type's nut where the ontology puts
#: it (its `nut_*` fixtures' offsets from the pallet base centre).
KB_NUTS = {"0218": (0.15, 0.0, 0.15), "1121": (0.0, 0.15, 0.15), "1122": (-0.15, 0.10, 0.15)}
#: The 1121 pallet's side rest (its `rest_1121` fixture), where the unmounted piece waits.
KB_RESTS = {"1121": (0.0, -0.17, 0.12)}


def knowledge_base_layout() -> StationLayout:
    """Return the case study as lus_cell.owl describes it (no bracket, per-type nuts, rests)."""
    base = case_study_layout()
    pieces = tuple(
        dataclasses.replace(
            w,
            screw_point=Vector3(*KB_NUTS[w.name]),
            bracket_point=None,
            bracket_push=None,
            rest_offset=Vector3(*KB_RESTS[w.name]) if w.name in KB_RESTS else None,
        )
        for w in base.workpieces
    )
    return dataclasses.replace(base, workpieces=pieces, name="lus_cell_kb")


@pytest.fixture(scope="session")
def kb_layout() -> StationLayout:
    """Return the knowledge base's variant of the case-study layout."""
    return knowledge_base_layout()


@pytest.fixture(scope="session")
def layout() -> StationLayout:
    """Return the case-study layout."""
    return case_study_layout()


@pytest.fixture(scope="session")
def model(layout: StationLayout) -> RobotModel:
    """Return the UR10e on the case study's track."""
    return RobotModel(track=layout.track, mount=layout.mount)


@pytest.fixture
def world(layout: StationLayout, model: RobotModel) -> Iterator[CellWorld]:
    """Return a fresh true-geometry world of the case study in a DIRECT simulation."""
    with Simulation() as sim:
        yield CellWorld(sim, WorldSpec(layout=layout, model=model))
