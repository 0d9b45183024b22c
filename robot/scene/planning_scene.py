"""The planner's view of the cell, built inside a planning worker from plain data.

`ScenePlanningFactory` is what the executor sends to the planning process: the world spec
(layout, robot model, padding), the scene state (pieces, held piece) and the predicted worker
pose. In the child it builds (once, then reuses) a padded `CellWorld` and returns callables; the
planner never sees the simulator.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from robot.motion.planner import PlanningCallbacks
from robot.scene.avatar import AvatarPose
from robot.scene.simulation import Simulation
from robot.scene.world import CellWorld, SceneState, WorldSpec

FloatArray = NDArray[np.float64]


@dataclass(frozen=True, slots=True)
class ScenePlanningFactory:
    """Picklable recipe for the planner's callbacks (see the module docstring)."""

    spec: WorldSpec
    state: SceneState
    worker: AvatarPose | None = None

    def build(self, cache: dict[object, object]) -> PlanningCallbacks:
        """Return validity, separation and tool-point callables over a cached padded world."""
        owned = cache.get(self.spec)
        if not isinstance(owned, OwnedWorld) or not owned.world.sim.is_open:
            for stale in [v for v in cache.values() if isinstance(v, OwnedWorld)]:
                stale.close()
            cache.clear()
            owned = OwnedWorld(CellWorld(Simulation(), self.spec))
            cache[self.spec] = owned
        return callbacks_for(owned.world, self.state, self.worker)


class OwnedWorld:
    """A world together with the simulation it owns (closed with it)."""

    def __init__(self, world: CellWorld) -> None:
        self.world = world

    def close(self) -> None:
        """Close the world's simulation."""
        self.world.sim.close()


def callbacks_for(
    world: CellWorld, state: SceneState, worker: AvatarPose | None
) -> PlanningCallbacks:
    """Bring `world` to `state` and the predicted `worker` pose; return its planning callables."""
    world.apply(state)
    if worker is not None:
        world.set_avatar(worker)

    def separation(q: FloatArray) -> float:
        world.set_configuration(q)
        return world.separation()

    def tcp_position(q: FloatArray) -> FloatArray:
        world.set_configuration(q)
        position: FloatArray = world.link_transform(world.gripper_tcp_link)[:3, 3]
        return position

    return PlanningCallbacks(
        is_valid=world.collision_free,
        separation=separation if worker is not None and world.avatar is not None else None,
        tcp_position=tcp_position,
    )
