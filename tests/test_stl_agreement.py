"""Two of our own paths that must agree: each bundled design analysed directly, and its exported STL.

The CG needs the same mass model on both sides. The mesh has no wall thicknesses or materials, so the
mesh is analysed as one uniform solid (``density=``) and compared with the *design* turned into a uniform
solid of that density (every part ``Structure(density=ρ)``, no walls, no extra masses or motor, built with
``dataclasses.replace``). That checks the volume integrals, the frame (axis, nose end, origin) and the units
against the independent revolution/plate integrals of ``mass.py``. A second test adds the design's own
masses and motor to the mesh with ``--with`` and compares with the design's solid variant carrying them.
The CP compares recognised geometry (profile, fitted nose shape, fin planforms) through the same Barrowman
engine; the centre of lateral area compares the mesh's strip-by-strip shadow with the design's exact outline.
"""
from __future__ import annotations

import dataclasses
import math
import tomllib
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

import windtunnel
from windtunnel import meshing, units
from windtunnel.model import Structure

EXAMPLES = sorted((Path(__file__).resolve().parents[1] / "examples").glob("*.toml"))
DENSITY = 1000.0


def solid_variant(design, density=DENSITY, keep_extras=False):
    """The design as one uniform solid of ``density``: what its exported mesh is, mass-wise."""
    solid = Structure(density=density)
    return dataclasses.replace(
        design,
        body=tuple(dataclasses.replace(s, structure=solid) for s in design.body),
        fins=tuple(dataclasses.replace(f, structure=solid) for f in design.fins),
        lugs=tuple(dataclasses.replace(g, structure=solid) for g in design.lugs),
        masses=design.masses if keep_extras else (), motor=design.motor if keep_extras else None)


def write_stl(path: Path, triangles_m: np.ndarray, unit: str) -> Path:
    path.write_bytes(meshing.stl_bytes(triangles_m / units.LENGTH[unit]))
    return path


def random_rigid(seed: int):
    """A random rotation matrix and a translation of up to half a metre."""
    rng = np.random.default_rng(seed)
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    w, x, y, z = q
    rot = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                    [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                    [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    return rot, rng.uniform(-0.5, 0.5, size=3)


def compare(design, mesh_rocket, keep_extras=False):
    """(CG, centre of lateral area, CP) differences: CG and CLA as fractions of the length, CP of itself."""
    ref = windtunnel.analyze(solid_variant(design, keep_extras=keep_extras))
    got = windtunnel.analyze(mesh_rocket)
    length = design.length
    return {
        "cg": abs(got.launch.cg - ref.launch.cg) / length,
        "cla": abs(got.lateral.centroid - ref.lateral.centroid) / length,
        "cp": abs(got.aero.cp - ref.aero.cp) / ref.aero.cp,
        "fins": ([f.count for f in got.rocket.fins], [f.count for f in design.fins]),
        "length": abs(mesh_rocket.length - length) / length,
    }


def check(d):
    assert d["cg"] < 0.005, d
    assert d["cla"] < 0.005, d
    assert d["cp"] < 0.01, d
    assert d["fins"][0] == d["fins"][1], d
    assert d["length"] < 0.002, d


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda p: p.stem)
def test_exported_mesh_agrees_with_its_design(example, tmp_path, run_cli):
    stl = tmp_path / f"{example.stem}.stl"
    code, out, err = run_cli("export", example, "-o", stl)
    assert code == 0, err
    design = windtunnel.load(example)
    mesh_rocket = windtunnel.load(stl, density=DENSITY)
    check(compare(design, mesh_rocket))
    assert mesh_rocket.mesh.info["units_assumed"] == "mm"
    assert mesh_rocket.mesh.info["watertight"] is True


# A mesh with --with extras is one stage: the extras' single [motor] cannot hold a staged design's motors.
ONE_STAGE = [p for p in EXAMPLES if "stage" not in tomllib.loads(p.read_text(encoding="utf-8"))]


@pytest.mark.parametrize("example", ONE_STAGE, ids=lambda p: p.stem)
def test_extras_file_brings_the_motor_and_masses(example, tmp_path):
    """--with: the design's [[mass]] and [motor] tables added to its mesh give the design's CG at both times."""
    design = windtunnel.load(example)
    data = tomllib.loads(example.read_text(encoding="utf-8"))
    lines = []
    unit = data.get("units", {})
    if unit:
        lines.append("units = { " + ", ".join(f'{k} = "{v}"' for k, v in unit.items()) + " }")
    for m in data.get("mass", []):
        lines += ["[[mass]]"] + [f"{k} = {v!r}".replace("'", '"') for k, v in m.items()]
    if "motor" in data:
        lines += ["[motor]"] + [f"{k} = {v!r}".replace("'", '"') for k, v in data["motor"].items()]
    extras = tmp_path / "extras.toml"
    extras.write_text("\n".join(lines) + "\n", encoding="utf-8")
    stl = write_stl(tmp_path / "r.stl", meshing.rocket_mesh(design), "mm")
    mesh_rocket = windtunnel.load(stl, density=DENSITY, extras=str(extras))
    ref = windtunnel.analyze(solid_variant(design, keep_extras=True))
    got = windtunnel.analyze(mesh_rocket)
    assert abs(got.launch.cg - ref.launch.cg) < 0.005 * design.length
    assert abs(got.burnout.cg - ref.burnout.cg) < 0.005 * design.length
    assert got.launch.mass == pytest.approx(ref.launch.mass, rel=0.005)


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(example=st.sampled_from(EXAMPLES), seed=st.integers(0, 2**31 - 1), unit=st.sampled_from(["mm", "in"]),
       levels=st.integers(0, 1))
def test_agreement_survives_rotation_translation_units_and_subdivision(example, seed, unit, levels, tmp_path):
    """The answers are properties of the rocket, not of how its mesh happens to be placed or tessellated.

    Units are not given: a mm file must be recognised as mm and an inch file as inches from the length.
    """
    design = windtunnel.load(example)
    rot, shift = random_rigid(seed)
    tris = meshing.subdivide(meshing.rocket_mesh(design), levels) @ rot.T + shift
    stl = write_stl(tmp_path / f"r{seed}.stl", tris, unit)
    mesh_rocket = windtunnel.load(stl, density=DENSITY)
    assert mesh_rocket.mesh.info["units_assumed"] == unit
    check(compare(design, mesh_rocket))


def test_roll_angle_is_reported_and_matches_the_design(tmp_path):
    """Four fins: the furthest-forward shadow is with the fins at 45° to the outline plane (as for the design)."""
    design = windtunnel.load(EXAMPLES[[p.stem for p in EXAMPLES].index("four_fin_cone")])
    rot, shift = random_rigid(7)
    stl = write_stl(tmp_path / "r.stl", meshing.rocket_mesh(design) @ rot.T + shift, "mm")
    got = windtunnel.analyze(windtunnel.load(stl, density=DENSITY))
    ref = windtunnel.analyze(design)
    assert got.lateral.roll_angle == pytest.approx(ref.lateral.roll_angle, abs=math.radians(2))
    assert got.lateral.area == pytest.approx(ref.lateral.area, rel=0.01)
