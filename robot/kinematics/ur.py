"""Universal Robots kinematics from standard Denavit–Hartenberg parameters: FK and analytic IK.

The closed-form inverse follows the standard derivation for the UR geometry (three parallel
shoulder/elbow/wrist-1 axes and a spherical-free wrist): θ1 from the wrist-2 centre, θ5 from the
flange position, θ6 from the orientation, then a planar 2R problem for θ2, θ3 and θ4. It gives up to
eight solutions per pose, every branch, which is what the skill layer needs to choose postures.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from robot.errors import KinematicsError

FloatArray = NDArray[np.float64]

#: Two solutions closer than this (radians, per joint) are the same solution.
_DUPLICATE_TOLERANCE = 1e-6
#: Below this |sin θ5| the wrist is singular: θ6 is free and we pick the reference value. (cos θ5
#: is computed to ~1e-15, so θ5 itself is only known to ~1e-7 near zero; choosing θ6 there
#: costs an orientation error of at most 2|θ5|.)
_WRIST_SINGULARITY = 1.5e-7


@dataclass(frozen=True, slots=True)
class DHParameters:
    """Standard DH parameters of a six-joint arm: d, a in metres, α in radians (joint 1 first)."""

    d: tuple[float, float, float, float, float, float]
    a: tuple[float, float, float, float, float, float]
    alpha: tuple[float, float, float, float, float, float]


#: UR10e, from Universal Robots' published DH table (also in UniversalRobots ROS2 description).
UR10E_DH = DHParameters(
    d=(0.1807, 0.0, 0.0, 0.17415, 0.11985, 0.11655),
    a=(0.0, -0.6127, -0.57155, 0.0, 0.0, 0.0),
    alpha=(math.pi / 2, 0.0, 0.0, math.pi / 2, -math.pi / 2, 0.0),
)


def dh_transform(theta: float, d: float, a: float, alpha: float) -> FloatArray:
    """Return the (4, 4) standard DH transform Rz(θ)·Tz(d)·Tx(a)·Rx(α) (radians, metres)."""
    ct, st = math.cos(theta), math.sin(theta)
    ca, sa = math.cos(alpha), math.sin(alpha)
    return np.array(
        [
            [ct, -st * ca, st * sa, a * ct],
            [st, ct * ca, -ct * sa, a * st],
            [0.0, sa, ca, d],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


def link_frames(dh: DHParameters, q: FloatArray) -> FloatArray:
    """Return the (7, 4, 4) frames 0…6 in the base frame for joint angles `q` (6,) in radians."""
    joints = _as_joint_vector(q)
    frames = np.empty((7, 4, 4))
    frames[0] = np.eye(4)
    for i in range(6):
        frames[i + 1] = frames[i] @ dh_transform(joints[i], dh.d[i], dh.a[i], dh.alpha[i])
    return frames


def forward_kinematics(dh: DHParameters, q: FloatArray) -> FloatArray:
    """Return the (4, 4) base→flange transform for joint angles `q` (6,) in radians."""
    flange: FloatArray = link_frames(dh, q)[6]
    return flange


def inverse_kinematics(
    dh: DHParameters, target: FloatArray, *, wrist_reference: float = 0.0
) -> FloatArray:
    """Return every joint solution (M, 6), angles in (−π, π], reaching the base→flange `target`.

    M is 0 when the pose is out of reach, at most 8. At a wrist singularity (θ5 = 0) θ6 is not
    determined and takes `wrist_reference` (radians).
    """
    pose = np.asarray(target, dtype=np.float64)
    if pose.shape != (4, 4) or not np.all(np.isfinite(pose)):
        raise KinematicsError(
            f"IK target must be a finite (4, 4) homogeneous transform, got shape {pose.shape}"
        )
    d1, _, _, d4, d5, d6 = dh.d
    a2, a3 = dh.a[1], dh.a[2]
    rot = pose[:3, :3]
    pos = pose[:3, 3]
    wrist_centre = pos - d6 * rot[:, 2]  # origin of frame 5
    radial = math.hypot(wrist_centre[0], wrist_centre[1])
    if radial < abs(d4) - 1e-12:
        return np.empty((0, 6))
    psi = math.atan2(wrist_centre[1], wrist_centre[0])
    phi = math.acos(_clip(d4 / radial))
    solutions: list[FloatArray] = []
    for shoulder_sign in (1.0, -1.0):
        theta1 = psi + shoulder_sign * phi + math.pi / 2
        s1, c1 = math.sin(theta1), math.cos(theta1)
        cos5 = (pos[0] * s1 - pos[1] * c1 - d4) / d6
        if abs(cos5) > 1.0 + 1e-9:
            continue
        for wrist_sign in (1.0, -1.0):
            theta5 = wrist_sign * math.acos(_clip(cos5))
            s5 = math.sin(theta5)
            if abs(s5) < _WRIST_SINGULARITY:
                theta6 = wrist_reference
            else:
                theta6 = math.atan2(
                    (-rot[0, 1] * s1 + rot[1, 1] * c1) / s5,
                    (rot[0, 0] * s1 - rot[1, 0] * c1) / s5,
                )
            t01 = dh_transform(theta1, d1, 0.0, dh.alpha[0])
            t45 = dh_transform(theta5, d5, 0.0, dh.alpha[4])
            t56 = dh_transform(theta6, d6, 0.0, dh.alpha[5])
            t14 = np.linalg.inv(t01) @ pose @ np.linalg.inv(t45 @ t56)
            # Joints 2-4 are parallel (about z1): a planar 2R problem in the x1-y1 plane.
            px, py = t14[0, 3], t14[1, 3]
            reach_sq = px * px + py * py
            cos3 = (reach_sq - a2 * a2 - a3 * a3) / (2.0 * a2 * a3)
            if abs(cos3) > 1.0 + 1e-9:
                continue
            for elbow_sign in (1.0, -1.0):
                theta3 = elbow_sign * math.acos(_clip(cos3))
                theta2 = math.atan2(py, px) - math.atan2(
                    a3 * math.sin(theta3), a2 + a3 * math.cos(theta3)
                )
                t12 = dh_transform(theta2, 0.0, a2, dh.alpha[1])
                t23 = dh_transform(theta3, 0.0, a3, dh.alpha[2])
                t34 = np.linalg.inv(t12 @ t23) @ t14
                theta4 = math.atan2(t34[1, 0], t34[0, 0])
                candidate = _wrap(np.array([theta1, theta2, theta3, theta4, theta5, theta6]))
                if not any(
                    np.max(np.abs(_wrap(candidate - s))) < _DUPLICATE_TOLERANCE for s in solutions
                ):
                    solutions.append(candidate)
    if not solutions:
        return np.empty((0, 6))
    return np.vstack(solutions)


def nearest_within_limits(
    q: FloatArray, reference: FloatArray, lower: FloatArray, upper: FloatArray
) -> FloatArray | None:
    """Return `q` shifted by whole turns per joint to lie within limits and nearest `reference`.

    All arrays are (6,) radians. Returns None when some joint has no turn inside its limits.
    """
    result = np.empty(6)
    for i in range(6):
        base = float(q[i])
        # Candidates base + 2πk inside [lower, upper]; limits of ±2π admit two or three.
        k_low = math.ceil((lower[i] - base) / (2 * math.pi) - 1e-12)
        k_high = math.floor((upper[i] - base) / (2 * math.pi) + 1e-12)
        if k_low > k_high:
            return None
        options = [base + 2 * math.pi * k for k in range(k_low, k_high + 1)]
        result[i] = min(options, key=lambda value: abs(value - float(reference[i])))
    return result


def _as_joint_vector(q: FloatArray) -> FloatArray:
    joints = np.asarray(q, dtype=np.float64)
    if joints.shape != (6,):
        raise KinematicsError(f"expected 6 joint angles, got shape {joints.shape}")
    return joints


def _wrap(angles: FloatArray) -> FloatArray:
    wrapped: FloatArray = np.mod(angles + math.pi, 2 * math.pi) - math.pi
    wrapped[wrapped <= -math.pi] += 2 * math.pi
    return wrapped


def _clip(value: float) -> float:
    return max(-1.0, min(1.0, value))
