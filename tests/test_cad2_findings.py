"""What a second CAD tester's meshes showed (fins extruded to one side of their sketch plane, fins with lightening
holes): each a reproduction built here, checked against the same design's own Barrowman."""
from __future__ import annotations

import dataclasses
import math
import re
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


def _frame(f, angle: float, hole: float) -> np.ndarray:
    """One fin of the set ``f`` as a frame: its outline with a hole ``hole`` times its size about its centroid cut
    through the plate (lightening holes), root on the body radius, at roll ``angle``."""
    outer = np.asarray(f.points, float)
    c = outer.mean(axis=0)
    inner = c + hole * (outer - c)
    span_dir, normal = np.array([0.0, math.cos(angle), math.sin(angle)]), np.array([0.0, -math.sin(angle),
                                                                                       math.cos(angle)])

    def at(p, side):
        return (np.array([1.0, 0.0, 0.0]) * (f.x_root_le + p[0]) + span_dir * (f.body_radius - 3e-4 + p[1])
                + side * normal * f.thickness / 2)
    centre = at(c, 0)
    tris, n = [], len(outer)
    for k in range(n):            # each face wound so its normal points out of the frame's material
        a, b = k, (k + 1) % n
        for side in (1, -1):
            o, i = [at(outer[j], side) for j in (a, b)], [at(inner[j], side) for j in (a, b)]
            tris += [((o[0], o[1], i[1]), side * normal), ((o[0], i[1], i[0]), side * normal)]
        for ring, away in ((outer, 1), (inner, -1)):
            p, q, pt, qt = at(ring[a], -1), at(ring[b], -1), at(ring[a], 1), at(ring[b], 1)
            out = away * ((p + q) / 2 - centre - np.dot((p + q) / 2 - centre, normal) * normal)
            tris += [((p, q, qt), out), ((p, qt, pt), out)]
    faces = []
    for tri, out in tris:
        tri = np.array(tri)
        faces.append(tri if np.dot(np.cross(tri[1] - tri[0], tri[2] - tri[0]), out) > 0 else tri[::-1])
    return np.array(faces)


@pytest.mark.parametrize("hole, part", [(0.8, "open fins"), (0.12, "rocket")])
def test_fins_with_lightening_holes_are_not_read_as_solid_plates(tmp_path, hole, part):
    """The Alpha's fins as frames, the hole 80 % of the outline's size (64 % of its area open): read as solid
    plates, CP 223.6 mm, 1.82 cal, GO, not a word. An open frame lifts less than the plate Barrowman (1967) models,
    by an amount the method does not give: no reading. A pin hole (1.4 % open) is said and read as the plate."""
    design = alpha()
    f = design.fins[0]
    bare = meshing.rocket_mesh(dataclasses.replace(design, fins=()))
    tris = np.concatenate([bare, *[_frame(f, a, hole) for a in f.fin_angles()]])
    mesh = windtunnel.load(write_stl(tmp_path / "holed.stl", tris), units="mm", mass="30 g")
    assert mesh.mesh.info["part"] == part, mesh.incomplete
    got = windtunnel.analyze(mesh, cg=0.18)
    said = [w for w in (*got.warnings, *mesh.incomplete) if "openings through them" in w]
    assert said, got.warnings
    assert abs(float(re.search(r"up to (\d+)%", said[0])[1]) - 100 * hole ** 2) <= 2, said
    if part == "rocket":
        truth = windtunnel.analyze(design, cg=0.18)
        assert abs(got.aero.cp - truth.aero.cp) < 1e-3


def test_a_hollow_fin_is_no_open_one(tmp_path):
    """A fin drawn hollow (its cavity an inward shell, a print's inner wall) cuts with a hole in its mid-plane, but
    no line across the plate passes through it: read as the plate it is."""
    design = alpha()
    f = design.fins[0]
    thick = dataclasses.replace(f, thickness=0.004)
    c = np.asarray(f.points, float).mean(axis=0)
    void = dataclasses.replace(f, thickness=0.002, planform=tuple(map(tuple, c + 0.6 * (np.asarray(f.points) - c))),
                               x_root_le=f.x_root_le, body_radius=f.body_radius)
    shells = [meshing.rocket_mesh(dataclasses.replace(design, fins=(thick,)))]
    shells += [meshing.fin_plate(void, a)[:, ::-1] for a in f.fin_angles()]     # inward: a cavity
    mesh = windtunnel.load(write_stl(tmp_path / "hollow.stl", np.concatenate(shells)), units="mm", mass="30 g")
    assert mesh.mesh.info["part"] == "rocket", mesh.incomplete
    assert not any("openings" in w for w in mesh.warnings)


def test_fins_drawn_on_a_plane_off_the_axis_are_not_called_single_surfaces(tmp_path):
    """The Alpha's 2 mm fins each on a plane 4 mm off the axis (2 thicknesses: no one-sided extrusion) cut to
    nothing, and the reason said "fins drawn as single surfaces, with no thickness? … give the fins their thickness"
    of plates 2 mm thick. It now names a plane that misses the axis; single-surface fins keep their words."""
    design = alpha()
    mesh = windtunnel.load(write_stl(tmp_path / "off.stl", _one_sided(design, 2.0)), units="mm", mass="30 g")
    assert mesh.mesh.info["part"] == "unmeasured fins", mesh.incomplete
    assert "plane misses the rocket's axis" in mesh.incomplete[0] and "no thickness" not in mesh.incomplete[0]
