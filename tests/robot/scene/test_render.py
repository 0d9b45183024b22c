"""Offscreen pictures: TinyRenderer in DIRECT mode, and the dependency-free PNG writer."""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import numpy as np
import pytest

from robot.errors import SimulationError
from robot.scene.render import Camera, mark_path, render_rgb, write_png
from robot.scene.world import CellWorld


def _read_png(path: Path) -> np.ndarray:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    offset, chunks = 8, {}
    while offset < len(data):
        (length,) = struct.unpack(">I", data[offset : offset + 4])
        kind = data[offset + 4 : offset + 8]
        body = data[offset + 8 : offset + 8 + length]
        (crc,) = struct.unpack(">I", data[offset + 8 + length : offset + 12 + length])
        assert crc == zlib.crc32(kind + body) & 0xFFFFFFFF
        chunks[kind] = body
        offset += 12 + length
    width, height = struct.unpack(">II", chunks[b"IHDR"][:8])
    raw = zlib.decompress(chunks[b"IDAT"])
    rows = [raw[r * (3 * width + 1) + 1 : (r + 1) * (3 * width + 1)] for r in range(height)]
    return np.frombuffer(b"".join(rows), dtype=np.uint8).reshape(height, width, 3)


def test_the_station_renders_and_round_trips_through_png(world: CellWorld, tmp_path: Path) -> None:
    camera = Camera(eye=(-0.9, -1.9, 2.9), target=(1.5, 0.75, 0.75), width=160, height=100)
    plain = render_rgb(world.sim, camera)
    assert plain.shape == (100, 160, 3) and plain.dtype == np.uint8
    assert len(np.unique(plain.reshape(-1, 3), axis=0)) > 20  # a scene, not a blank frame
    tool = world.link_transform(world.gripper_tcp_link)[:3, 3]
    marks = mark_path(world.sim, np.vstack([tool, tool + np.array([0.3, 0.2, -0.3])]), radius=0.05)
    assert len(marks) == 2
    assert world.contacts() == []  # markers are visual only
    marked = render_rgb(world.sim, camera)
    assert np.any(marked != plain)
    path = tmp_path / "station.png"
    write_png(path, marked)
    assert np.array_equal(_read_png(path), marked)


def test_png_writer_rejects_other_arrays(tmp_path: Path) -> None:
    with pytest.raises(SimulationError, match=r"\(H, W, 3\) uint8"):
        write_png(tmp_path / "x.png", np.zeros((4, 4), dtype=np.uint8))
