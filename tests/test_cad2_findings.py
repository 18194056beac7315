"""What a second CAD tester's meshes showed (fins extruded to one side of their sketch plane): each a reproduction
built here, checked against the same design's own Barrowman."""
from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

import windtunnel
from windtunnel import meshing

ROOT = Path(__file__).resolve().parents[1]


def alpha():
    return windtunnel.load(ROOT / "examples" / "alpha.toml")


def write_stl(path: Path, triangles_m: np.ndarray) -> Path:
    path.write_bytes(meshing.stl_bytes(triangles_m / 0.001))
    return path


def _one_sided(design, off_frac: float) -> np.ndarray:
    """The design's mesh with each fin plate moved off the plane through the axis by ``off_frac`` of its
    thickness, normal to it: a fin sketched on that plane and extruded to one side (0.5), or part way."""
    f = design.fins[0]
    bare = meshing.rocket_mesh(dataclasses.replace(design, fins=()))
    plates = [meshing.fin_plate(f, a, design.radius) + off_frac * f.thickness
              * np.array([0.0, -math.sin(a), math.cos(a)]) for a in f.fin_angles()]
    return np.concatenate([bare, *plates])


@pytest.mark.parametrize("thickness, off_frac", [(0.001, 0.4), (0.002, 0.5), (0.003, 0.5)])
def test_a_fin_extruded_to_one_side_of_its_sketch_plane_reads_as_the_same_fin(tmp_path, thickness, off_frac):
    """A 1 mm fin whose plane lay 0.4 mm off the axis was cut by the plane through the axis along a band only:
    span 41.4 mm for 50, CP 218.1 mm for 223.6, 1.59 cal for 1.82, with a warning about the others' outlines. At
    half its thickness off (a sketch on the XZ plane extruded one way) it was "unreadable fins ... a coarse or
    decimated mesh?". The fin is cut in its own plane now: the mesh reads as the design does."""
    design = alpha()
    design = dataclasses.replace(design, fins=(dataclasses.replace(design.fins[0], thickness=thickness),))
    truth = windtunnel.analyze(design, cg=0.18)
    mesh = windtunnel.load(write_stl(tmp_path / "one_sided.stl", _one_sided(design, off_frac)), units="mm",
                           material="PLA")
    assert mesh.mesh.info["part"] == "rocket", mesh.incomplete
    got = windtunnel.analyze(mesh, cg=0.18)
    (fins,) = got.rocket.fins
    assert abs(max(p[1] for p in fins.points) - 0.05) < 5e-4
    assert abs(got.aero.cp - truth.aero.cp) < 1e-3, (got.aero.cp, truth.aero.cp)
    assert abs(fins.thickness - thickness) < 0.05 * thickness
    assert not any("do not match their sections" in w or "differ in area" in w for w in got.warnings), got.warnings

