"""A CAD export tessellates a round tube as an N-gon with its corners on the true circle: the body's radius is that
circle's (the median ray read a 16-sided body 1.45 % narrow, a 12-sided 2.57 %, an 8-sided 5.80 %)."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import windtunnel
from windtunnel import meshing

R, NOSE, TUBE = 0.0125, 0.06, 0.24   # m


def _write(path: Path, tris_m: np.ndarray) -> Path:
    path.write_bytes(meshing.stl_bytes(tris_m * 1000.0))   # in mm, as CAD tools write
    return path


def _on_circle(n: int) -> float:
    """meshing.revolve's corner radius over the profile's (it keeps the circle's area): undone, the corners lie on
    the profile's circle, as a CAD export's do."""
    return math.sqrt(2.0 * math.pi / (n * math.sin(2.0 * math.pi / n)))


@pytest.mark.parametrize("sides", [8, 12, 16, 64])
def test_a_polygonal_body_reads_the_circle_through_its_corners(tmp_path, sides):
    x = np.array([0.0, NOSE, NOSE + TUBE, NOSE + TUBE])
    tris = meshing.revolve(x, np.array([0.0, R, R, 0.0]) / _on_circle(sides), sides)
    rocket = windtunnel.load(_write(tmp_path / f"n{sides}.stl", tris), units="mm", material="PLA")
    assert rocket.reference_diameter == pytest.approx(2 * R, rel=0.002)
    tube = next(s for s in rocket.body if s.kind == "body")
    assert 2 * tube.r_fore == pytest.approx(2 * R, rel=0.002)


def test_a_round_body_with_a_flat_keeps_its_radius(tmp_path):
    """A fine round tube (256 corners on the circle) with a flat ground along a 60° arc, and one whose section is
    a little off round (an ellipse 2 % out): neither is a regular polygon, each reads its median ray as before."""
    angles = 2 * math.pi * np.arange(256) / 256
    flat = np.abs(np.angle(np.exp(1j * angles))) < math.radians(30)
    ring = np.where(flat, R * math.cos(math.radians(30)) / np.cos(angles), R)
    for name, ys, zs in (("flat", ring * np.cos(angles), ring * np.sin(angles)),
                         ("oval", 1.02 * R * np.cos(angles), R * np.sin(angles))):
        rocket = windtunnel.load(_write(tmp_path / f"{name}.stl", _prism(ys, zs)), units="mm", material="PLA")
        median = np.median(np.hypot(ys, zs) if name == "flat" else _ellipse_rays(1.02 * R, R))
        assert rocket.reference_diameter == pytest.approx(2 * median, rel=0.002), name


def _ellipse_rays(a: float, b: float) -> np.ndarray:
    phi = (np.arange(1024) + 0.5) * 2 * math.pi / 1024
    return a * b / np.hypot(b * np.cos(phi), a * np.sin(phi))


def _prism(ys: np.ndarray, zs: np.ndarray) -> np.ndarray:
    """A closed tube of section (ys, zs) from x = 0 to TUBE, its ends fanned from the axis."""
    n = len(ys)
    ring = [np.column_stack([np.full(n, x), ys, zs]) for x in (0.0, TUBE)]
    j, k = np.arange(n), (np.arange(n) + 1) % n
    a0, a1, b0, b1 = ring[0][j], ring[0][k], ring[1][j], ring[1][k]
    centre = [np.broadcast_to([x, 0.0, 0.0], (n, 3)) for x in (0.0, TUBE)]
    tris = np.concatenate([np.stack(t, axis=1) for t in ((a0, b0, a1), (a1, b0, b1), (centre[0], a1, a0),
                                                          (centre[1], b0, b1))])
    return meshing._outward(tris)
