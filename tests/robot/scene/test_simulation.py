"""The Simulation object: its own client, state preserved around queries, clear errors."""

from __future__ import annotations

import numpy as np
import pybullet as pb
import pytest

from robot.errors import SimulationError
from robot.scene.simulation import Simulation
from robot.scene.world import CellWorld


def test_queries_inside_preserved_leave_the_world_as_it_was(world: CellWorld) -> None:
    q = np.r_[1.2, world.model.preferred_posture()]
    world.set_configuration(q)
    with world.sim.preserved():
        world.set_configuration(np.r_[2.5, world.model.preferred_posture()])
    track = pb.getJointState(world.robot, world.joint_indices[0], physicsClientId=world.sim.client)[
        0
    ]
    assert track == pytest.approx(1.2)


def test_two_simulations_are_independent_and_closing_is_final() -> None:
    with Simulation() as a, Simulation() as b:
        assert a.client != b.client
        box = a.add_boxes([((0, 0, 0), (1, 1, 1))], position=(0, 0, 0))
        assert pb.getNumBodies(physicsClientId=a.client) == 1
        assert pb.getNumBodies(physicsClientId=b.client) == 0
        assert box == 0
    assert not a.is_open
    with pytest.raises(SimulationError, match="closed"):
        _ = a.client
    a.close()  # idempotent
