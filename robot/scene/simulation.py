"""A PyBullet world owned by one object: its client id, its bodies, its saved states.

There is no global client: every call passes `physicsClientId`. Queries that move bodies (IK
filtering, collision checks) run inside `Simulation.preserved()`, which restores the world on exit.
"""

from __future__ import annotations

import math
import os
import tempfile
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from enum import StrEnum
from types import TracebackType

import pybullet as pb

from robot.errors import SimulationError


class SimulationMode(StrEnum):
    """How PyBullet runs: headless (tests, planning workers) or with its window."""

    DIRECT = "direct"
    GUI = "gui"


class Simulation:
    """One PyBullet physics server; close it (or use it as a context manager) when done."""

    def __init__(self, *, mode: SimulationMode = SimulationMode.DIRECT) -> None:
        connection = pb.GUI if mode is SimulationMode.GUI else pb.DIRECT
        client = pb.connect(connection)
        if client < 0:
            raise SimulationError(
                f"PyBullet could not open a {mode.value} connection; a GUI needs a display "
                "(use SimulationMode.DIRECT on a headless machine)"
            )
        self._client: int | None = client
        self.mode = mode
        # Kinematic use only: no gravity-driven motion between our explicit state changes.
        pb.setGravity(0.0, 0.0, 0.0, physicsClientId=client)

    @property
    def client(self) -> int:
        """Return the PyBullet client id (raises if the simulation was closed)."""
        if self._client is None:
            raise SimulationError("the simulation is closed; create a new Simulation")
        return self._client

    @property
    def is_open(self) -> bool:
        """Return whether the connection is still open."""
        return self._client is not None and pb.isConnected(physicsClientId=self._client) == 1

    def close(self) -> None:
        """Disconnect from the physics server (idempotent)."""
        if self._client is not None:
            if pb.isConnected(physicsClientId=self._client):
                pb.disconnect(physicsClientId=self._client)
            self._client = None

    def __enter__(self) -> Simulation:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.close()

    def load_urdf_text(
        self,
        urdf: str,
        *,
        position: Sequence[float] = (0.0, 0.0, 0.0),
        yaw: float = 0.0,
        self_collision: bool = True,
    ) -> int:
        """Load a URDF given as text with a fixed base; return its body id."""
        flags = pb.URDF_USE_SELF_COLLISION if self_collision else 0
        handle, path = tempfile.mkstemp(suffix=".urdf", prefix="soho_robot_")
        try:
            with os.fdopen(handle, "w", encoding="utf-8") as stream:
                stream.write(urdf)
            body = pb.loadURDF(
                path,
                basePosition=list(position),
                baseOrientation=pb.getQuaternionFromEuler((0.0, 0.0, yaw)),
                useFixedBase=True,
                flags=flags,
                physicsClientId=self.client,
            )
        except pb.error as error:
            raise SimulationError(f"PyBullet could not load the generated URDF: {error}") from error
        finally:
            os.unlink(path)
        return int(body)

    def add_boxes(
        self,
        boxes: Sequence[tuple[Sequence[float], Sequence[float]]],
        *,
        position: Sequence[float],
        yaw: float = 0.0,
        rgba: Sequence[float] = (0.6, 0.6, 0.6, 1.0),
    ) -> int:
        """Add a static body made of boxes [(centre (3,), full size (3,)) in the body frame]."""
        client = self.client
        half = [[s / 2 for s in size] for _, size in boxes]
        centres = [list(centre) for centre, _ in boxes]
        collision = pb.createCollisionShapeArray(
            shapeTypes=[pb.GEOM_BOX] * len(boxes),
            halfExtents=half,
            collisionFramePositions=centres,
            physicsClientId=client,
        )
        visual = pb.createVisualShapeArray(
            shapeTypes=[pb.GEOM_BOX] * len(boxes),
            halfExtents=half,
            visualFramePositions=centres,
            rgbaColors=[list(rgba)] * len(boxes),
            physicsClientId=client,
        )
        body = pb.createMultiBody(
            baseMass=0.0,
            baseCollisionShapeIndex=collision,
            baseVisualShapeIndex=visual,
            basePosition=list(position),
            baseOrientation=pb.getQuaternionFromEuler((0.0, 0.0, yaw)),
            physicsClientId=client,
        )
        if body < 0:
            raise SimulationError("PyBullet refused to create a box body")
        return int(body)

    def remove_body(self, body: int) -> None:
        """Remove a body from the world."""
        pb.removeBody(body, physicsClientId=self.client)

    def set_pose(self, body: int, position: Sequence[float], orientation: Sequence[float]) -> None:
        """Place a body's base at `position` (m) with quaternion `orientation` (x, y, z, w)."""
        pb.resetBasePositionAndOrientation(
            body, list(position), list(orientation), physicsClientId=self.client
        )

    def set_yaw_pose(self, body: int, position: Sequence[float], yaw: float) -> None:
        """Place a body's base at `position` (m), turned by `yaw` (rad) about z."""
        self.set_pose(body, position, pb.getQuaternionFromEuler((0.0, 0.0, yaw)))

    @contextmanager
    def preserved(self) -> Iterator[None]:
        """Save the world (joint and base states) and restore it when the block ends."""
        client = self.client
        state = pb.saveState(physicsClientId=client)
        try:
            yield
        finally:
            if self.is_open:
                pb.restoreState(stateId=state, physicsClientId=client)
                pb.removeState(state, physicsClientId=client)


def yaw_quaternion(yaw: float) -> tuple[float, float, float, float]:
    """Return the (x, y, z, w) quaternion of a rotation by `yaw` radians about z."""
    return (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))
