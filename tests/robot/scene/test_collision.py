"""Self-collision with the explicit allowed list, obstacle contacts, held pieces, allowances."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pybullet as pb
import pytest

from robot.scene.collision import ALLOWED_SELF_COLLISIONS
from robot.scene.world import TOUCH_TOLERANCE, CellWorld, HeldPiece, SceneState


def _pairwise_self_collision(world: CellWorld) -> bool:
    """The slow reference: closest points for every link pair not on the allowed list."""
    allowed = {frozenset((a, b)) for a, b, _ in ALLOWED_SELF_COLLISIONS}
    names = [n for n in world.link_index if n not in ("gripper_tcp", "screwdriver_tcp")]
    for a, b in itertools.combinations(names, 2):
        if frozenset((a, b)) in allowed:
            continue
        points = pb.getClosestPoints(
            world.robot,
            world.robot,
            0.0,
            linkIndexA=world.link_index[a],
            linkIndexB=world.link_index[b],
            physicsClientId=world.sim.client,
        )
        if any(p[8] < -TOUCH_TOLERANCE for p in points):
            return True
    return False


def _self_contacts(world: CellWorld) -> bool:
    return any(
        c.first.startswith("robot:") and c.second.startswith("robot:") for c in world.contacts()
    )


def test_allowed_list_check_agrees_with_pairwise_reference(world: CellWorld) -> None:
    rng = np.random.default_rng(3)
    colliding = 0
    for _ in range(400):
        q = np.r_[rng.uniform(0, 3), rng.uniform(-math.pi, math.pi, 6)]
        world.set_configuration(q)
        reference = _pairwise_self_collision(world)
        assert _self_contacts(world) == reference, q
        colliding += reference
    # The sample exercises both outcomes (self-collision is not silently off).
    assert 20 < colliding < 380


def test_preferred_posture_is_free_and_a_folded_arm_is_not(world: CellWorld) -> None:
    assert world.collision_free(np.r_[1.0, world.model.preferred_posture()])
    folded = np.r_[1.0, world.model.preferred_posture()]
    folded[3] = math.pi * 0.97  # elbow folded back: forearm through the upper arm's shoulder end
    folded[4] = 0.0
    assert not world.collision_free(folded)


def test_obstacle_contacts_name_what_touches_what(world: CellWorld) -> None:
    q = np.r_[1.1, world.model.preferred_posture()]
    q[2] = 0.2  # shoulder swung down: the arm dives into the table
    world.set_configuration(q)
    found = world.contacts()
    assert found
    assert any(c.second == "table" for c in found)
    assert "touches table" in next(c for c in found if c.second == "table").describe()


def test_held_piece_follows_the_gripper_and_collides(world: CellWorld) -> None:
    held = HeldPiece("1122", tuple(np.eye(4).flatten()))
    world.apply(SceneState(held=held, gripper_opening=0.10))
    q = np.r_[1.1, world.model.preferred_posture()]
    world.set_configuration(q)
    assert world.held_body is not None
    tcp = world.link_transform(world.gripper_tcp_link)[:3, 3]
    position, _ = pb.getBasePositionAndOrientation(
        world.held_body, physicsClientId=world.sim.client
    )
    assert position == pytest.approx(tcp, abs=1e-5)
    assert not world.contacts()  # the gripper holding its piece is not a collision
    # Lower the tool until the held piece (not the gripper) reaches the table.
    for z in np.linspace(0.0, 0.6, 61):
        q_low = q.copy()
        q_low[2] = q[2] + z
        world.set_configuration(q_low)
        found = world.contacts()
        if found:
            break
    assert any(c.first.startswith("held:") for c in found)


def test_allowing_switches_a_pair_off_for_the_block_only(world: CellWorld) -> None:
    q = np.r_[1.1, world.model.preferred_posture()]
    q[2] = 0.2
    world.set_configuration(q)
    table = world._bodies.fixed["table"]
    touching = {
        world.link_index[c.first.split(":")[1]] for c in world.contacts() if c.second == "table"
    }
    pairs = [(world.robot, link, table, -1) for link in touching]
    with world.allowing(pairs):
        assert not any(c.second == "table" for c in world.contacts())
    assert any(c.second == "table" for c in world.contacts())


def test_pieces_appear_and_disappear_with_the_state(world: CellWorld) -> None:
    world.apply(SceneState(pieces=(("P1", "0218"),)))
    body = world.piece_body("P1")
    assert body is not None
    position, _ = pb.getBasePositionAndOrientation(body, physicsClientId=world.sim.client)
    assert position == pytest.approx((1.10, 0.85, 0.87 + 0.05))
    world.apply(SceneState())
    assert world.piece_body("P1") is None


def test_a_body_reusing_a_held_pieces_id_still_collides_with_the_gripper(world: CellWorld) -> None:
    held = HeldPiece("1121", tuple(np.eye(4).flatten()))
    world.apply(SceneState(held=held, gripper_opening=0.16))
    old_id = world.held_body
    world.apply(SceneState())  # released: the body is removed and its id becomes free
    world.apply(SceneState(pieces=(("P1", "1122"),)))
    body = world.piece_body("P1")
    assert body == old_id  # PyBullet hands the id out again
    # Drive the open gripper down onto the new piece: the fingers must touch it.
    place = world.layout.position("P1").pose.position
    from robot.skills.ik import ik_candidates, tool_down_pose

    pose = tool_down_pose(np.array([place.x + 0.04, place.y, 0.87 + 0.10]), 0.0)
    q = ik_candidates(world.model, pose, world.model.gripper_tcp(), current=world.configuration)[0]
    world.set_configuration(q)
    assert any(c.second == "piece@P1" for c in world.contacts())
