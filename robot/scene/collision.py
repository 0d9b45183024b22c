"""Which robot link pairs may touch, and what a contact is.

PyBullet's `URDF_USE_SELF_COLLISION_EXCLUDE_ALL_PARENTS` silently disables self-collision on a
serial arm (every link is an ancestor of the next), so we load with plain self-collision and
switch off exactly the pairs listed here with `setCollisionFilterPair`.
"""

from __future__ import annotations

from dataclasses import dataclass

#: Link pairs that may touch: joint neighbours, and pairs our capsules overlap that the real robot
#: keeps apart by construction. Every other pair is checked. "track" is the body's base (link −1).
ALLOWED_SELF_COLLISIONS: tuple[tuple[str, str, str], ...] = (
    ("track", "carriage", "joint neighbours (prismatic track)"),
    ("carriage", "base_link", "joint neighbours (fixed mount)"),
    ("carriage", "shoulder_link", "the pan column stands in the pedestal; it only turns there"),
    ("base_link", "shoulder_link", "joint neighbours (shoulder pan)"),
    ("shoulder_link", "upper_arm_link", "joint neighbours (shoulder lift)"),
    ("upper_arm_link", "forearm_link", "joint neighbours (elbow)"),
    ("forearm_link", "wrist_1_link", "joint neighbours (wrist 1)"),
    ("wrist_1_link", "wrist_2_link", "joint neighbours (wrist 2)"),
    ("wrist_2_link", "wrist_3_link", "joint neighbours (wrist 3)"),
    ("wrist_3_link", "tool0", "joint neighbours (flange)"),
    ("tool0", "finger_left", "joint neighbours (finger slide)"),
    ("tool0", "finger_right", "joint neighbours (finger slide)"),
    ("finger_left", "finger_right", "the fingers touch when the empty gripper closes"),
)


@dataclass(frozen=True, slots=True)
class Contact:
    """A contact or penetration found by a check, named for a person to read."""

    first: str  # "robot:forearm_link", "held:1121", "table", …
    second: str
    distance: float  # metres; negative is penetration

    def describe(self) -> str:
        """Return 'forearm_link touches table (−3.1 mm)'-style text."""
        return f"{self.first} touches {self.second} ({self.distance * 1000:+.1f} mm)"
