"""The station as plain data: track, robot mount, positions, boxes, obstacles, workpieces, tasks.

Nothing here knows PyBullet or the knowledge base. The cell service maps the knowledge base's typed
answers (`soho.model`: Location, ProductionObject, Function, Pose, Box, Vector3) onto these types;
the field names mirror those so the mapping is one line per field.

Frame: the cell frame, x along the track, y from the track toward the table, z up; metres and
radians throughout. Pose conventions differ by kind and are stated on each type.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import StrEnum

from robot.errors import LayoutError


@dataclass(frozen=True, slots=True)
class Vector3:
    """A point or offset in metres (cell frame unless stated otherwise)."""

    x: float
    y: float
    z: float

    def as_tuple(self) -> tuple[float, float, float]:
        """Return (x, y, z)."""
        return (self.x, self.y, self.z)


@dataclass(frozen=True, slots=True)
class Pose:
    """A position in metres and a yaw about z in radians."""

    position: Vector3
    yaw: float = 0.0

    def transform_point(self, local: Vector3) -> Vector3:
        """Return `local` (metres, in this pose's frame) in the parent frame."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return Vector3(
            self.position.x + c * local.x - s * local.y,
            self.position.y + s * local.x + c * local.y,
            self.position.z + local.z,
        )


@dataclass(frozen=True, slots=True)
class Box:
    """An axis-aligned box in its owner's frame, given by its full size in metres."""

    size: Vector3


class ContainerRole(StrEnum):
    """What a box of pieces is for."""

    PICKING = "picking"  # raw pieces come from here
    PLACING = "placing"  # worked pieces go here


class TaskKind(StrEnum):
    """The robot function kinds the skill layer knows (see docs/robot.md for the sequences)."""

    PICK = "pick"  # a raw piece from the picking box onto the pallet at `location`
    RELEASE = "release"  # the worked piece on the pallet at `location` into the placing box
    PICK_PLACE = "pick_place"  # a piece from `start_location` to `end_location`
    PLACE = "place"  # the piece the gripper holds onto `location` (e.g. after a stop)
    MOUNT = "mount"  # put a raw piece on the pallet (if it has none) and lock the bracket
    UNMOUNT = "unmount"  # loosen the nut if still tight, then unlock the bracket
    SCREW = "screw"  # tighten the pallet's nut
    UNSCREW = "unscrew"  # loosen the pallet's nut
    STABILIZE = "stabilize"  # hold the piece still on the pallet (while the worker inspects it)


@dataclass(frozen=True, slots=True)
class LinearTrack:
    """The robot's linear axis: a straight horizontal rail from `start` to `end` (metres)."""

    start: Vector3
    end: Vector3
    max_speed: float = 1.0  # m/s
    max_acceleration: float = 2.0  # m/s², assumed (no published value)

    @property
    def travel(self) -> float:
        """Return the usable travel in metres."""
        return math.dist(self.start.as_tuple(), self.end.as_tuple())

    @property
    def yaw(self) -> float:
        """Return the rail direction as a yaw about z (radians)."""
        return math.atan2(self.end.y - self.start.y, self.end.x - self.start.x)


@dataclass(frozen=True, slots=True)
class RobotMount:
    """How the arm's base sits on the carriage: its height above the rail start and its yaw."""

    height: float  # metres, base flange above track.start.z
    yaw: float = 0.0  # radians, relative to the rail direction


@dataclass(frozen=True, slots=True)
class Position:
    """A pallet position. `pose` is the centre of the pallet's base; the pallet is `footprint`."""

    name: str
    label: str
    pose: Pose
    footprint: Box
    approach_offset: Vector3  # from the grasp point, in the cell frame
    iri: str = ""

    @property
    def support_height(self) -> float:
        """Return the z (metres) of the pallet's top, where pieces rest."""
        return self.pose.position.z + self.footprint.size.z


@dataclass(frozen=True, slots=True)
class Container:
    """An open box of pieces on the table. `pose` is the centre of its base; walls are thin."""

    name: str
    label: str
    role: ContainerRole
    pose: Pose
    size: Box
    approach_offset: Vector3
    wall_thickness: float = 0.01  # metres, also the floor thickness
    iri: str = ""

    @property
    def support_height(self) -> float:
        """Return the z (metres) of the box floor, where pieces rest."""
        return self.pose.position.z + self.wall_thickness


@dataclass(frozen=True, slots=True)
class Obstacle:
    """A fixed obstacle (table, column). `pose` is the centre of the box `shape`."""

    name: str
    pose: Pose
    shape: Box
    iri: str = ""


@dataclass(frozen=True, slots=True)
class Workpiece:
    """A workpiece (pallet) type: the piece's box, where to grasp it, where its fixtures are.

    `grasp_offset` is the gripper's tool point relative to the centre of the surface the piece rests
    on. `screw_point` (the nut) and `bracket_point` (the locking bracket, optional) are relative to
    the pallet position's pose, in its frame; `bracket_push` is the push stroke (metres).
    `rest_offset` (optional) is the centre of the pallet's rest, where an unmounted piece lies
    (its bottom face) until it is released, relative to the position's pose in its frame: with a
    rest, unmounting frees the seat for the next piece; without one the piece stays on its seat.
    """

    name: str
    label: str
    shape: Box
    grasp_offset: Vector3
    screw_point: Vector3
    bracket_point: Vector3 | None = None
    bracket_push: Vector3 | None = None
    rest_offset: Vector3 | None = None
    iri: str = ""


@dataclass(frozen=True, slots=True)
class RobotTask:
    """A robot function to execute: what kind, where, on which workpiece type.

    `location` is the single location of every kind but pick-place, whose locations are
    `start_location` and `end_location`. Locations are names or labels of positions or containers
    of the layout. `hold_s` is how long a stabilize task holds the piece (seconds; the executor's
    default when None).
    """

    function: str
    kind: TaskKind
    workpiece: str
    location: str | None = None
    start_location: str | None = None
    end_location: str | None = None
    hold_s: float | None = None
    iri: str = ""


@dataclass(frozen=True, slots=True)
class HumanTask:
    """A worker activity for the avatar: reach into `locations` in turn over `duration_s`."""

    function: str
    locations: tuple[str, ...]
    duration_s: float
    iri: str = ""


@dataclass(frozen=True, slots=True)
class WorkerLane:
    """Where the worker walks: a line parallel to the track at `y` (metres), facing the table."""

    y: float
    x_min: float
    x_max: float
    walking_speed: float = 1.2  # m/s
    shoulder_height: float = 1.40  # metres


@dataclass(frozen=True, slots=True)
class StationLayout:
    """Everything the robot layer needs to know about the cell's geometry."""

    track: LinearTrack
    mount: RobotMount
    positions: tuple[Position, ...]
    containers: tuple[Container, ...]
    obstacles: tuple[Obstacle, ...]
    workpieces: tuple[Workpiece, ...]
    worker_lane: WorkerLane
    name: str = "station"
    _index: dict[str, Position | Container] = field(
        init=False, repr=False, compare=False, hash=False
    )

    def __post_init__(self) -> None:
        index: dict[str, Position | Container] = {}
        places: tuple[Position | Container, ...] = (*self.positions, *self.containers)
        for place in places:
            for key in {place.name, place.label, place.iri} - {""}:
                other = index.get(key)
                if other is not None and other is not place:
                    raise LayoutError(
                        f"layout {self.name!r}: {key!r} names both {other.name!r} and "
                        f"{place.name!r}; give every position and box a unique name and label"
                    )
                index[key] = place
        object.__setattr__(self, "_index", index)
        names = [p.name for p in self.workpieces]
        for name in sorted({n for n in names if names.count(n) > 1}):
            raise LayoutError(
                f"layout {self.name!r}: {name!r} names {names.count(name)} workpiece types; a "
                "task names the workpiece it handles, so give every type a unique name"
            )
        _check_boxes(self)
        if self.track.travel <= 0.0:
            raise LayoutError(f"layout {self.name!r}: the track has zero length; set its end")
        if abs(self.track.end.z - self.track.start.z) > 1e-9:
            raise LayoutError(f"layout {self.name!r}: the track must be horizontal")

    def place(self, key: str) -> Position | Container:
        """Return the position or container named, labelled or identified by `key`."""
        try:
            return self._index[key]
        except KeyError:
            names = [p.name for p in self.positions] + [c.name for c in self.containers]
            known = ", ".join(sorted(names))
            raise LayoutError(
                f"layout {self.name!r} has no position or box {key!r}; known: {known}"
            ) from None

    def position(self, key: str) -> Position:
        """Return the pallet position named or labelled `key`."""
        place = self.place(key)
        if not isinstance(place, Position):
            raise LayoutError(f"{key!r} is a box, not a pallet position, in layout {self.name!r}")
        return place

    def container(self, role: ContainerRole) -> Container:
        """Return the (first) box with the given role."""
        for box in self.containers:
            if box.role is role:
                return box
        raise LayoutError(f"layout {self.name!r} has no {role.value} box; add one to containers")

    def workpiece(self, key: str) -> Workpiece:
        """Return the workpiece type named, labelled or identified by `key`."""
        for piece in self.workpieces:
            if key in (piece.name, piece.label, piece.iri):
                return piece
        known = ", ".join(p.name for p in self.workpieces)
        raise LayoutError(f"layout {self.name!r} has no workpiece {key!r}; known: {known}")


def _check_boxes(layout: StationLayout) -> None:
    sized: list[tuple[str, Box]] = [(p.name, p.footprint) for p in layout.positions]
    sized += [(c.name, c.size) for c in layout.containers]
    sized += [(o.name, o.shape) for o in layout.obstacles]
    sized += [(w.name, w.shape) for w in layout.workpieces]
    for name, box in sized:
        if min(box.size.as_tuple()) <= 0.0:
            raise LayoutError(
                f"layout {layout.name!r}: {name!r} has a non-positive size {box.size}; "
                "sizes are full edge lengths in metres"
            )
