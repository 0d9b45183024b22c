"""The station's geometry as the worker interface's top view draws it."""

from __future__ import annotations

from pydantic import Field

import soho
from kbservice.api.schemas.common import Public
from kbservice.api.schemas.knowledge import LocationPublic, PosePublic, Size, location_public
from kbservice.cell.catalog import local_name


class FixedObjectPublic(Public):
    """A fixed object of the cell (a table, the robot's track, an obstacle) with its box."""

    id: str
    iri: str
    name: str
    classes: list[str] = Field(description="SOHO class local names, most specific first")
    pose: PosePublic = Field(description="the box's centre in metres, its yaw in radians")
    size: Size


class StationPublic(Public):
    """Everything a top view needs: locations and fixed objects, in the cell frame (metres)."""

    locations: list[LocationPublic]
    objects: list[FixedObjectPublic]
    robot_track: FixedObjectPublic | None = Field(
        description="the robot's linear track, when the cell has one (soho:LinearTrack)"
    )


def station_public(knowledge: soho.CellKnowledge) -> StationPublic:
    """Return the locations and every object with a pose and a size of its own."""
    objects = [
        FixedObjectPublic(
            id=local_name(o.iri),
            iri=o.iri,
            name=o.name,
            classes=list(o.classes),
            pose=PosePublic(
                x=o.pose.position.x, y=o.pose.position.y, z=o.pose.position.z, yaw=o.pose.yaw
            ),
            size=Size(x=o.shape.size.x, y=o.shape.size.y, z=o.shape.size.z),
        )
        for o in knowledge.objects
        if o.pose is not None and o.shape is not None
    ]
    tracks = [o for o in objects if "LinearTrack" in o.classes]
    return StationPublic(
        locations=[location_public(loc) for loc in knowledge.locations],
        objects=objects,
        robot_track=tracks[0] if len(tracks) == 1 else None,
    )
