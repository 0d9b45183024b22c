"""The cell in one PyBullet world: robot, station, pieces, the avatar, and collision queries.

A `CellWorld` is built from plain data (layout, robot model, padding) and brought to a
`SceneState` (which pieces sit where, what the gripper holds). The executor keeps two: one with the
true robot geometry (execution, contacts, separation) and one padded for planning clearance; a
planning worker process builds its own padded one from the same data.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field

import numpy as np
import pybullet as pb
from numpy.typing import NDArray

from robot.errors import LayoutError
from robot.scene.avatar import AvatarBody, AvatarPose
from robot.scene.collision import ALLOWED_SELF_COLLISIONS, Contact
from robot.scene.layout import Container, Position, StationLayout, Workpiece
from robot.scene.robot_model import RobotModel
from robot.scene.simulation import Simulation
from robot.scene.urdf import ARM_JOINTS, FINGER_JOINTS, LINK_NAMES, TRACK_JOINT, robot_urdf

FloatArray = NDArray[np.float64]

#: Penetration below this depth (metres) counts as touching, not colliding: resting contact.
TOUCH_TOLERANCE = 1e-4


@dataclass(frozen=True, slots=True)
class HeldPiece:
    """A piece in the gripper: its type and its pose in the gripper-TCP frame (row-major 4×4)."""

    workpiece: str
    tcp_to_piece: tuple[float, ...]

    def transform(self) -> FloatArray:
        """Return the (4, 4) TCP→piece transform."""
        return np.array(self.tcp_to_piece).reshape(4, 4)


@dataclass(frozen=True, slots=True)
class SceneState:
    """What the world looks like apart from the robot's joints: pieces, gripper, held piece.

    `pieces` are the pieces on their seats (a pallet) or in a box; `resting` the unmounted pieces
    waiting on their pallet's rest (pallet types with one, `Workpiece.rest_offset`).
    """

    pieces: tuple[tuple[str, str], ...] = ()  # (location name, workpiece name)
    held: HeldPiece | None = None
    gripper_opening: float = 0.0  # metres between the fingers
    resting: tuple[tuple[str, str], ...] = ()  # (position name, workpiece name) on the rest

    def piece_at(self, location: str, *, rest: bool = False) -> str | None:
        """Return the workpiece at `location` (a location name), or on its rest, if any."""
        for where, piece in self.resting if rest else self.pieces:
            if where == location:
                return piece
        return None

    def with_piece(self, location: str, workpiece: str | None, *, rest: bool = False) -> SceneState:
        """Return this state with `workpiece` at `location` or on its rest (None removes it)."""
        current = self.resting if rest else self.pieces
        pieces = tuple(p for p in current if p[0] != location)
        if workpiece is not None:
            pieces = (*pieces, (location, workpiece))
        if rest:
            return dataclasses.replace(self, resting=tuple(sorted(pieces)))
        return dataclasses.replace(self, pieces=tuple(sorted(pieces)))

    def holding(self, held: HeldPiece | None, *, opening: float) -> SceneState:
        """Return this state with `held` in a gripper opened to `opening` metres."""
        return dataclasses.replace(self, held=held, gripper_opening=opening)


@dataclass(frozen=True, slots=True)
class WorldSpec:
    """How to build a `CellWorld`: picklable, so a planning worker can build the same world."""

    layout: StationLayout
    model: RobotModel
    padding: float = 0.0
    with_avatar: bool = True


@dataclass(slots=True)
class _Bodies:
    fixed: dict[str, int] = field(default_factory=dict)  # obstacles, pallets, boxes by name
    pieces: dict[str, int] = field(default_factory=dict)  # piece bodies by location name
    resting: dict[str, int] = field(default_factory=dict)  # pieces on a rest, by position name
    held: int | None = None


class CellWorld:
    """The station, robot and avatar in one simulation, with state setters and collision checks."""

    def __init__(self, sim: Simulation, spec: WorldSpec) -> None:
        self.sim = sim
        self.spec = spec
        self.layout = spec.layout
        self.model = spec.model
        client = sim.client
        track = self.model.track
        self.robot = sim.load_urdf_text(
            robot_urdf(self.model, padding=spec.padding),
            position=track.start.as_tuple(),
            yaw=track.yaw,
        )
        names = {
            pb.getJointInfo(self.robot, i, physicsClientId=client)[12].decode(): i
            for i in range(pb.getNumJoints(self.robot, physicsClientId=client))
        }
        joints = {
            pb.getJointInfo(self.robot, i, physicsClientId=client)[1].decode(): i
            for i in range(pb.getNumJoints(self.robot, physicsClientId=client))
        }
        self.link_index: dict[str, int] = {"track": -1, **names}
        missing = set(LINK_NAMES) - set(names)
        if missing:
            raise LayoutError(f"generated robot URDF lacks links {sorted(missing)}")
        self.joint_indices: tuple[int, ...] = (
            joints[TRACK_JOINT],
            *(joints[j] for j in ARM_JOINTS),
        )
        self.finger_indices: tuple[int, int] = (joints[FINGER_JOINTS[0]], joints[FINGER_JOINTS[1]])
        #: Movable joints in PyBullet order (for Jacobians): track, arm, fingers.
        self.movable_indices: tuple[int, ...] = tuple(
            sorted((*self.joint_indices, *self.finger_indices))
        )
        self.gripper_tcp_link = names["gripper_tcp"]
        self.screwdriver_tcp_link = names["screwdriver_tcp"]
        self.collision_links: tuple[int, ...] = tuple(
            i
            for name, i in self.link_index.items()
            if name not in ("gripper_tcp", "screwdriver_tcp")
        )
        for first, second, _reason in ALLOWED_SELF_COLLISIONS:
            pb.setCollisionFilterPair(
                self.robot,
                self.robot,
                self.link_index[first],
                self.link_index[second],
                0,
                physicsClientId=client,
            )
        self._bodies = _Bodies()
        self._build_station()
        self.avatar: AvatarBody | None = None
        if spec.with_avatar:
            self.avatar = AvatarBody(sim)
            lane = self.layout.worker_lane
            self.avatar.set_pose(AvatarPose(x=lane.x_max, y=lane.y))
        self.state = SceneState()
        self._configuration = np.zeros(7)
        self.set_configuration(np.array([0.0, *self.model.preferred_posture()]))

    # -- robot state -----------------------------------------------------------------------

    @property
    def configuration(self) -> FloatArray:
        """Return the current (7,) joint vector (track metres, arm radians)."""
        return self._configuration.copy()

    def set_configuration(self, q: FloatArray) -> None:
        """Set the (7,) joint vector; a held piece follows the gripper."""
        values = np.asarray(q, dtype=np.float64)
        pb.resetJointStatesMultiDof(
            self.robot,
            list(self.joint_indices),
            targetValues=[[float(v)] for v in values],
            physicsClientId=self.sim.client,
        )
        self._configuration = values.copy()
        if self._bodies.held is not None and self.state.held is not None:
            pose = self.link_transform(self.gripper_tcp_link) @ self.state.held.transform()
            self.sim.set_pose(self._bodies.held, pose[:3, 3].tolist(), _quaternion(pose[:3, :3]))

    def set_gripper(self, opening: float) -> None:
        """Open the gripper to `opening` metres between the fingers (clamped to its range)."""
        half = min(max(opening, 0.0), self.model.gripper.max_opening) / 2
        for joint in self.finger_indices:
            pb.resetJointState(self.robot, joint, half, physicsClientId=self.sim.client)

    def finger_positions(self) -> tuple[float, float]:
        """Return the two finger joint positions (m from closed), as PyBullet holds them."""
        client = self.sim.client
        left, right = (
            float(pb.getJointState(self.robot, j, physicsClientId=client)[0])
            for j in self.finger_indices
        )
        return left, right

    def link_transform(self, link: int) -> FloatArray:
        """Return the (4, 4) cell-frame pose of a robot link's frame."""
        state = pb.getLinkState(
            self.robot, link, computeForwardKinematics=True, physicsClientId=self.sim.client
        )
        transform = np.eye(4)
        transform[:3, :3] = np.array(
            pb.getMatrixFromQuaternion(state[5], physicsClientId=self.sim.client)
        ).reshape(3, 3)
        transform[:3, 3] = state[4]
        return transform

    # -- scene state -----------------------------------------------------------------------

    def apply(self, state: SceneState) -> None:
        """Bring pieces, the held piece and the gripper to `state`."""
        for rest, bodies, current, wanted in (
            (False, self._bodies.pieces, dict(self.state.pieces), dict(state.pieces)),
            (True, self._bodies.resting, dict(self.state.resting), dict(state.resting)),
        ):
            for location in set(current) | set(wanted):
                if current.get(location) != wanted.get(location):
                    body = bodies.pop(location, None)
                    if body is not None:
                        self.sim.remove_body(body)
                    if location in wanted:
                        bodies[location] = self._add_resting_piece(
                            location, wanted[location], rest=rest
                        )
        if state.held != self.state.held:
            if self._bodies.held is not None:
                # PyBullet reuses body ids and keeps filter pairs of removed bodies: switch the
                # held piece's allowances back on first, or the next body with its id would
                # silently be unable to collide with the gripper.
                self._set_gripper_filter(self._bodies.held, enabled=True)
                self.sim.remove_body(self._bodies.held)
                self._bodies.held = None
            if state.held is not None:
                self._bodies.held = self._add_held_piece(state.held.workpiece)
        self.state = state
        self.set_gripper(state.gripper_opening)
        self.set_configuration(self._configuration)

    def set_avatar(self, pose: AvatarPose) -> None:
        """Move the worker avatar (no-op in a world built without one)."""
        if self.avatar is not None:
            self.avatar.set_pose(pose)

    def piece_body(self, location: str, *, rest: bool = False) -> int | None:
        """Return the body of the piece at `location` (or on its rest), if any."""
        return (self._bodies.resting if rest else self._bodies.pieces).get(location)

    def support_body(self, location: str) -> int:
        """Return the body (pallet or box) at `location`."""
        return self._bodies.fixed[self.layout.place(location).name]

    @property
    def held_body(self) -> int | None:
        """Return the body of the piece in the gripper, if any."""
        return self._bodies.held

    # -- queries -----------------------------------------------------------------------------

    def contacts(
        self, *, margin: float = -TOUCH_TOLERANCE, first_only: bool = False
    ) -> list[Contact]:
        """Return robot and held-piece contacts deeper than `margin` (metres; negative = inside).

        The avatar is not an obstacle here: the worker is kept safe by speed and separation
        monitoring, and its contacts are reported by `avatar_contacts`.
        """
        client = self.sim.client
        pb.performCollisionDetection(physicsClientId=client)
        avatar = self.avatar.body if self.avatar is not None else None
        found: list[Contact] = []
        sources = [self.robot] + ([self._bodies.held] if self._bodies.held is not None else [])
        for source in sources:
            for point in pb.getContactPoints(bodyA=source, physicsClientId=client):
                if point[8] >= margin or point[2] == avatar:
                    continue
                if source != self.robot and point[2] == self.robot:
                    continue  # reported from the robot side already
                found.append(
                    Contact(
                        self._name(point[1], point[3]), self._name(point[2], point[4]), point[8]
                    )
                )
                if first_only:
                    return found
        return found

    def collision_free(self, q: FloatArray) -> bool:
        """Return whether the robot at `q` (7,) touches nothing but what is allowed."""
        self.set_configuration(q)
        return not self.contacts(first_only=True)

    def avatar_contacts(self) -> list[Contact]:
        """Return contacts between the robot (or held piece) and the worker avatar."""
        if self.avatar is None:
            return []
        client = self.sim.client
        found: list[Contact] = []
        for source in [self.robot] + ([self._bodies.held] if self._bodies.held is not None else []):
            for point in pb.getClosestPoints(source, self.avatar.body, 0.0, physicsClientId=client):
                found.append(Contact(self._name(point[1], point[3]), "worker", point[8]))
        return found

    def separation(self, *, max_distance: float = 5.0) -> float:
        """Return the smallest distance (m) between robot or held piece and the avatar.

        Distances to the robot are corrected by the padding, so padded and true worlds agree;
        `max_distance` bounds the query (farther is reported as infinite).
        """
        if self.avatar is None:
            return math.inf
        client = self.sim.client
        sources = [(self.robot, self.spec.padding)]
        if self._bodies.held is not None:
            sources.append((self._bodies.held, 0.0))  # held pieces are not padded
        best = math.inf
        for source, padding in sources:
            for point in pb.getClosestPoints(
                source, self.avatar.body, max_distance, physicsClientId=client
            ):
                best = min(best, point[8] + padding)
        return best

    @contextmanager
    def allowing(self, pairs: Iterable[tuple[int, int, int, int]]) -> Iterator[None]:
        """Allow contact between (body, link, body, link) pairs inside the block."""
        client = self.sim.client
        chosen = list(pairs)
        for body_a, link_a, body_b, link_b in chosen:
            pb.setCollisionFilterPair(body_a, body_b, link_a, link_b, 0, physicsClientId=client)
        try:
            yield
        finally:
            if self.sim.is_open:
                for body_a, link_a, body_b, link_b in chosen:
                    pb.setCollisionFilterPair(
                        body_a, body_b, link_a, link_b, 1, physicsClientId=client
                    )

    def gripper_pairs(self, body: int) -> list[tuple[int, int, int, int]]:
        """Return (robot link, body) pairs for the gripper's palm and fingers against `body`."""
        links = (self.link_index["tool0"], *self.finger_indices)
        return [(self.robot, link, body, -1) for link in links]

    # -- building ----------------------------------------------------------------------------

    def _build_station(self) -> None:
        sim = self.sim
        for obstacle in self.layout.obstacles:
            p = obstacle.pose.position
            self._bodies.fixed[obstacle.name] = sim.add_boxes(
                [((0.0, 0.0, 0.0), obstacle.shape.size.as_tuple())],
                position=p.as_tuple(),
                yaw=obstacle.pose.yaw,
                rgba=(0.55, 0.45, 0.35, 1.0)
                if "table" in obstacle.name.lower()
                else (0.5, 0.5, 0.55, 1.0),
            )
        for position in self.layout.positions:
            size = position.footprint.size
            self._bodies.fixed[position.name] = sim.add_boxes(
                [((0.0, 0.0, size.z / 2), size.as_tuple())],
                position=position.pose.position.as_tuple(),
                yaw=position.pose.yaw,
                rgba=(0.25, 0.25, 0.28, 1.0),
            )
        for box in self.layout.containers:
            self._bodies.fixed[box.name] = sim.add_boxes(
                _container_boxes(box),
                position=box.pose.position.as_tuple(),
                yaw=box.pose.yaw,
                rgba=(0.85, 0.55, 0.15, 1.0)
                if box.role.value == "picking"
                else (0.2, 0.6, 0.3, 1.0),
            )

    def _add_resting_piece(self, location: str, workpiece: str, *, rest: bool = False) -> int:
        place = self.layout.place(location)
        piece = self.layout.workpiece(workpiece)
        if rest:
            if not isinstance(place, Position) or piece.rest_offset is None:
                raise LayoutError(
                    f"a {piece.name} cannot lie on a rest at {place.name}: only pallet positions "
                    "of types with a rest_offset have one"
                )
            centre = rest_piece_pose(place, piece)
        else:
            centre = resting_piece_pose(place, piece.shape.size.z)
        return self.sim.add_boxes(
            [((0.0, 0.0, 0.0), piece.shape.size.as_tuple())],
            position=centre,
            yaw=place.pose.yaw,
            rgba=(0.75, 0.75, 0.8, 1.0),
        )

    def _add_held_piece(self, workpiece: str) -> int:
        piece = self.layout.workpiece(workpiece)
        size = piece.shape.size.as_tuple()
        client = self.sim.client
        half = [s / 2 for s in size]
        collision = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, physicsClientId=client)
        visual = pb.createVisualShape(
            pb.GEOM_BOX, halfExtents=half, rgbaColor=[0.75, 0.75, 0.8, 1.0], physicsClientId=client
        )
        # A dynamic body (mass > 0) so that the collision pipeline tests it against static ones;
        # the world is never stepped, so it only moves when we move it.
        body = int(
            pb.createMultiBody(
                baseMass=0.5,
                baseCollisionShapeIndex=collision,
                baseVisualShapeIndex=visual,
                physicsClientId=client,
            )
        )
        self._set_gripper_filter(body, enabled=False)
        return body

    def _set_gripper_filter(self, body: int, *, enabled: bool) -> None:
        for link in (self.link_index["tool0"], *self.finger_indices):
            pb.setCollisionFilterPair(
                body, self.robot, -1, link, int(enabled), physicsClientId=self.sim.client
            )

    def _name(self, body: int, link: int) -> str:
        if body == self.robot:
            return f"robot:{_link_name(self.link_index, link)}"
        if body == self._bodies.held:
            return f"held:{self.state.held.workpiece if self.state.held else '?'}"
        for name, fixed in self._bodies.fixed.items():
            if fixed == body:
                return name
        for location, piece in self._bodies.pieces.items():
            if piece == body:
                return f"piece@{location}"
        for location, piece in self._bodies.resting.items():
            if piece == body:
                return f"piece@{location}:rest"
        if self.avatar is not None and body == self.avatar.body:
            return "worker"
        return f"body {body}"


def resting_piece_pose(place: Position | Container, height: float) -> tuple[float, float, float]:
    """Return the centre (m) of a piece of `height` resting at `place`'s support surface."""
    p = place.pose.position
    return (p.x, p.y, place.support_height + height / 2)


def rest_piece_pose(position: Position, piece: Workpiece) -> tuple[float, float, float]:
    """Return the centre (m) of `piece` lying on the rest of its pallet at `position`."""
    assert piece.rest_offset is not None
    surface = position.pose.transform_point(piece.rest_offset)
    return (surface.x, surface.y, surface.z + piece.shape.size.z / 2)


def _container_boxes(
    box: Container,
) -> list[tuple[tuple[float, float, float], tuple[float, float, float]]]:
    sx, sy, sz = box.size.size.as_tuple()
    t = box.wall_thickness
    return [
        ((0.0, 0.0, t / 2), (sx, sy, t)),
        ((sx / 2 - t / 2, 0.0, sz / 2), (t, sy, sz)),
        ((-sx / 2 + t / 2, 0.0, sz / 2), (t, sy, sz)),
        ((0.0, sy / 2 - t / 2, sz / 2), (sx - 2 * t, t, sz)),
        ((0.0, -sy / 2 + t / 2, sz / 2), (sx - 2 * t, t, sz)),
    ]


def _link_name(index: dict[str, int], link: int) -> str:
    for name, i in index.items():
        if i == link:
            return name
    return str(link)


def _quaternion(rotation: FloatArray) -> tuple[float, float, float, float]:
    """Return the (x, y, z, w) quaternion of a (3, 3) rotation matrix."""
    m = rotation
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    if trace > 0.0:
        s = 2.0 * math.sqrt(trace + 1.0)
        return ((m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, 0.25 * s)
    if m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        return (0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s, (m[2, 1] - m[1, 2]) / s)
    if m[1, 1] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        return ((m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s, (m[0, 2] - m[2, 0]) / s)
    s = 2.0 * math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
    return ((m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s, (m[1, 0] - m[0, 1]) / s)
