"""Pictures of the simulated cell from PyBullet's offscreen renderer (TinyRenderer, no display).

`render_rgb` returns an (H, W, 3) image; `write_png` stores it without any imaging library;
`mark_path` drops small visual-only spheres along a tool path (TinyRenderer draws no debug lines).
"""

from __future__ import annotations

import struct
import zlib
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pybullet as pb
from numpy.typing import NDArray

from robot.errors import SimulationError
from robot.scene.simulation import Simulation

UInt8Array = NDArray[np.uint8]
FloatArray = NDArray[np.float64]


@dataclass(frozen=True, slots=True)
class Camera:
    """A pinhole camera: eye and target (m, cell frame), vertical field of view (degrees)."""

    eye: tuple[float, float, float]
    target: tuple[float, float, float]
    up: tuple[float, float, float] = (0.0, 0.0, 1.0)
    fov_deg: float = 50.0
    width: int = 1280
    height: int = 800
    near: float = 0.05
    far: float = 20.0


def render_rgb(sim: Simulation, camera: Camera) -> UInt8Array:
    """Return the (height, width, 3) RGB image of the world seen by `camera`."""
    client = sim.client
    view = pb.computeViewMatrix(
        cameraEyePosition=list(camera.eye),
        cameraTargetPosition=list(camera.target),
        cameraUpVector=list(camera.up),
        physicsClientId=client,
    )
    projection = pb.computeProjectionMatrixFOV(
        fov=camera.fov_deg,
        aspect=camera.width / camera.height,
        nearVal=camera.near,
        farVal=camera.far,
        physicsClientId=client,
    )
    _, _, rgba, _, _ = pb.getCameraImage(
        camera.width,
        camera.height,
        viewMatrix=view,
        projectionMatrix=projection,
        renderer=pb.ER_TINY_RENDERER,
        lightDirection=[0.6, 1.0, 2.0],
        shadow=1,
        physicsClientId=client,
    )
    image = np.asarray(rgba, dtype=np.uint8).reshape(camera.height, camera.width, 4)
    rgb: UInt8Array = np.ascontiguousarray(image[:, :, :3])
    return rgb


def write_png(path: Path, rgb: UInt8Array) -> None:
    """Write an (H, W, 3) uint8 image as an 8-bit RGB PNG."""
    if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
        raise SimulationError(
            f"write_png needs an (H, W, 3) uint8 image, got {rgb.shape} {rgb.dtype}"
        )
    height, width, _ = rgb.shape
    raw = b"".join(b"\x00" + rgb[row].tobytes() for row in range(height))

    def chunk(kind: bytes, data: bytes) -> bytes:
        body = kind + data
        return (
            struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)
        )

    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(png)


def mark_path(
    sim: Simulation,
    points: FloatArray,
    *,
    radius: float = 0.012,
    rgba: Sequence[float] = (0.1, 0.8, 0.9, 1.0),
    every: int = 1,
) -> list[int]:
    """Add visual-only spheres at (N, 3) `points` (every `every`-th); return their body ids."""
    client = sim.client
    shape = pb.createVisualShape(
        pb.GEOM_SPHERE, radius=radius, rgbaColor=list(rgba), physicsClientId=client
    )
    bodies = []
    for point in np.asarray(points, dtype=np.float64)[::every]:
        body = pb.createMultiBody(
            baseMass=0.0,
            baseVisualShapeIndex=shape,
            basePosition=point.tolist(),
            physicsClientId=client,
        )
        bodies.append(int(body))
    return bodies
