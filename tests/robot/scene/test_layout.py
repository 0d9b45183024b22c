"""The station layout types: lookups, validation messages, geometry helpers, pickling."""

from __future__ import annotations

import dataclasses
import math
import pickle

import pytest

from robot.errors import LayoutError
from robot.scene.layout import ContainerRole, Pose, StationLayout, Vector3


def test_places_are_found_by_name_label_and_role(layout: StationLayout) -> None:
    assert layout.place("P1") is layout.place("p1")
    assert layout.position("p2").pose.position.x == pytest.approx(1.90)
    assert layout.container(ContainerRole.PICKING).name == "picking_box"
    assert layout.place("rbox").name == "placing_box"
    assert layout.workpiece("1121").shape.size.x == pytest.approx(0.16)


def test_support_heights_are_pallet_top_and_box_floor(layout: StationLayout) -> None:
    assert layout.position("P1").support_height == pytest.approx(0.87)
    assert layout.place("picking_box").support_height == pytest.approx(0.76)


def test_unknown_names_say_what_is_known(layout: StationLayout) -> None:
    with pytest.raises(LayoutError, match=r"no position or box .P9.*P0, P1, P2, P3"):
        layout.place("P9")
    with pytest.raises(LayoutError, match="is a box, not a pallet position"):
        layout.position("picking_box")
    with pytest.raises(LayoutError, match="no workpiece '9999'"):
        layout.workpiece("9999")


def test_two_workpiece_types_of_one_name_are_rejected(layout: StationLayout) -> None:
    twin = dataclasses.replace(layout.workpieces[0], label="twin", iri="")
    with pytest.raises(LayoutError, match="names 2 workpiece types"):
        dataclasses.replace(layout, workpieces=(*layout.workpieces, twin))


def test_duplicate_labels_are_rejected(layout: StationLayout) -> None:
    p0, p1 = layout.positions[0], layout.positions[1]
    clash = dataclasses.replace(p1, label=p0.label)
    with pytest.raises(LayoutError, match="names both"):
        dataclasses.replace(layout, positions=(p0, clash))


def test_zero_sizes_and_sloped_tracks_are_rejected(layout: StationLayout) -> None:
    flat = dataclasses.replace(
        layout.obstacles[0],
        shape=dataclasses.replace(layout.obstacles[0].shape, size=Vector3(1, 0, 1)),
    )
    with pytest.raises(LayoutError, match="non-positive size"):
        dataclasses.replace(layout, obstacles=(flat,))
    sloped = dataclasses.replace(layout.track, end=Vector3(3.0, 0.0, 0.5))
    with pytest.raises(LayoutError, match="horizontal"):
        dataclasses.replace(layout, track=sloped)


def test_pose_transforms_points_by_its_yaw() -> None:
    pose = Pose(Vector3(1.0, 2.0, 0.5), yaw=math.pi / 2)
    moved = pose.transform_point(Vector3(0.15, 0.0, 0.12))
    assert moved.as_tuple() == pytest.approx((1.0, 2.15, 0.62))


def test_layout_survives_pickling_for_the_planning_worker(layout: StationLayout) -> None:
    copy = pickle.loads(pickle.dumps(layout))
    assert copy == layout
    assert copy.place("p1").name == "P1"
    assert hash(copy) == hash(layout)
