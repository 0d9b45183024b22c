"""The case study's geometry, read from the knowledge base, is the robot tests' station."""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator

import pytest

import soho
from kbservice.robotics.layout import LayoutMappingError, robot_catalog
from robot.scene.layout import ContainerRole, TaskKind, Vector3
from tests.conftest import ONTOLOGIES
from tests.robot.conftest import knowledge_base_layout

pytestmark = pytest.mark.needs_java
LUS = "https://soho-cell.org/ontologies/lus_cell#"


@pytest.fixture(scope="module")
def knowledge(tmp_path_factory: pytest.TempPathFactory) -> Iterator[soho.CellKnowledge]:
    kb = soho.load(ONTOLOGIES / "lus_cell.owl", cache_dir=tmp_path_factory.mktemp("cache"))
    kb.reason()
    yield kb.knowledge()
    kb.close()


def test_layout_matches_the_robot_fixture(knowledge: soho.CellKnowledge) -> None:
    layout = robot_catalog(knowledge).layout
    expected = knowledge_base_layout()
    assert (layout.track.start, layout.track.end) == (expected.track.start, expected.track.end)
    assert layout.mount.height == pytest.approx(expected.mount.height)
    by_label = {p.label: p for p in layout.positions}
    for position in expected.positions:
        got = by_label[position.label]
        assert got.pose == position.pose and got.footprint == position.footprint
        assert got.approach_offset == position.approach_offset
    for role in ContainerRole:
        got, want = layout.container(role), expected.container(role)
        assert (got.pose, got.size) == (want.pose, want.size)
    shapes = {o.shape for o in layout.obstacles}
    assert shapes == {o.shape for o in expected.obstacles}
    pieces = {w.name: w for w in layout.workpieces}
    for want in expected.workpieces:
        got = pieces[want.name]
        assert (got.shape, got.screw_point, got.rest_offset) == (
            want.shape,
            want.screw_point,
            want.rest_offset,
        )
        assert got.grasp_offset.z == pytest.approx(want.grasp_offset.z)
    assert layout.worker_lane.y == pytest.approx(expected.worker_lane.y)


def test_every_robot_function_maps_to_a_skill(knowledge: soho.CellKnowledge) -> None:
    catalog = robot_catalog(knowledge)
    robot_functions = [
        f
        for f in knowledge.functions.values()
        if any(p.kind is soho.AgentKind.ROBOT for p in f.performers)
    ]
    assert len(catalog.tasks) == len(robot_functions) == 38
    kinds = {t.kind for t in catalog.tasks.values()}
    assert kinds == {
        TaskKind.PICK,
        TaskKind.RELEASE,
        TaskKind.MOUNT,
        TaskKind.UNMOUNT,
        TaskKind.SCREW,
        TaskKind.UNSCREW,
        TaskKind.STABILIZE,
    }
    for task in catalog.tasks.values():
        for key in (task.location, task.start_location, task.end_location):
            if key is not None:
                catalog.layout.place(key)  # every location the task names is in the layout
        catalog.layout.workpiece(task.workpiece)


def test_the_1121_pallet_has_a_side_rest_and_the_others_none(
    knowledge: soho.CellKnowledge,
) -> None:
    """`rest_1121` is the fixture no function targets; `nut_1121` (screwed) stays the nut."""
    pieces = {w.name: w for w in robot_catalog(knowledge).layout.workpieces}
    assert pieces["1121"].rest_offset == Vector3(0.0, -0.17, 0.12)
    assert pieces["1121"].screw_point == Vector3(0.0, 0.15, 0.15)
    assert pieces["0218"].rest_offset is None and pieces["1122"].rest_offset is None


def test_two_untargeted_fixtures_on_one_pallet_are_refused(
    knowledge: soho.CellKnowledge,
) -> None:
    pallet = next(o for o in knowledge.objects if o.iri == LUS + "pallet_1121")
    extra = dataclasses.replace(
        next(o for o in knowledge.objects if o.iri == LUS + "rest_1121"), iri=LUS + "rest_b"
    )
    objects = [
        dataclasses.replace(o, fixtures=(*o.fixtures, extra.iri)) if o is pallet else o
        for o in knowledge.objects
    ]
    broken = dataclasses.replace(knowledge, objects=(*objects, extra))
    with pytest.raises(LayoutMappingError, match="2 fixtures no function targets"):
        robot_catalog(broken)
