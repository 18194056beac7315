"""Metamorphic relations for meshes: the real rockets of ../shared/reference/realmesh/ moved, mirrored, reordered,
turned inside out, rescaled or re-encoded are the same rockets, with the same answers.

What each answer may move by, and why:
- mass, volume, CG: integrals over the triangles, exact up to float32 rounding of the moved coordinates: each
  by up to 2⁻²⁴ ≈ 6e-8 of its magnitude, which next to the body's radius is 2⁻²⁴ × |largest| / r (a 14 mm
  rocket moved 285 mm from the origin: 2.5e-6): 1e-6 relative, or 8 times that rounding when it is larger.
- CP, fin count and planform, length, axis: the recognition samples cross-sections at stations along the found
  axis and around it; a turn moves those samples against the triangles (test_cad_formats: ~1e-4, the
  recognition's own resolution): 1e-4 relative, margins 1e-3 calibers.
- centre of lateral area and its area: the mesh's shadow is scanned at view angles 1° then 0.05° apart and built
  strip by strip from each piece's box per section (aero/mesh_outline.py): the centroid 5e-4 relative (measured
  ≤ 1.1e-4 over 12 orientations), the area 1e-3 (measured ≤ 6e-4, epr1's lug rings beside a fin).
A mirror image is the same rocket: its fins are flat plates, symmetric about their own planes.
Formats (OBJ, PLY, 3MF) and the triangles' order are test_cad_formats's; here ASCII against binary STL.
Fast by default; ``pytest -m fuzz`` runs many more examples.
"""
from __future__ import annotations

import functools
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import settings, strategies as st

import relations
import windtunnel
from windtunnel import meshing
from test_realmesh import REAL, needs_real
from test_stl_agreement import random_rigid

pytestmark = needs_real

# Whole rockets, Z-up and Y-up, one to 7 shells; the axis each is drawn along (README of realmesh).
MESHES = {"epr1_sestava.stl": 2, "rt_demo.stl": 2, "dom_rocket_seated.stl": 1}
REL_INTEGRAL, REL_RECOGNITION, REL_CENTROID, REL_AREA, MARGIN_CAL = 1e-6, 1e-4, 5e-4, 1e-3, 1e-3

FAST = settings(max_examples=4, deadline=None)
FUZZ = settings(max_examples=40, deadline=None)

_triangles: dict[str, np.ndarray] = {}
_answers: dict[tuple, dict] = {}


relation = functools.partial(relations.relation, FAST, FUZZ)   # the fast test and its fuzz twin


def triangles(name: str) -> np.ndarray:
    """The file's triangles in its own units, float64."""
    from windtunnel.inputs.mesh import read
    if name not in _triangles:
        _triangles[name] = read.read(REAL / name)[0].astype(np.float64)
    return _triangles[name]


def answers(path: Path, **options) -> dict:
    """What a user reads, for the mesh as one solid material (so a margin and a verdict are given)."""
    rocket = windtunnel.load(path, material="PLA", **options)
    a = windtunnel.analyze(rocket)
    info = rocket.mesh.info
    return {"mass": a.launch.mass, "volume": info["volume"], "cg": a.launch.cg, "cp": a.aero.cp,
            "length": rocket.length, "diameter": rocket.reference_diameter, "cla": a.lateral.centroid,
            "area": a.lateral.area, "margin": a.launch_margin.calibers, "verdict": a.verdict,
            "fins": [(f.count, f.span, f.root_chord) for f in rocket.fins], "kind": info["kind"]}


def original(name: str, **options) -> dict:
    key = (name, *sorted(options.items()))
    if key not in _answers:
        _answers[key] = answers(REAL / name, **options)
    return _answers[key]


def assert_same(got: dict, want: dict, largest_mm: float = 0.0) -> None:
    """``largest_mm``: the largest coordinate of the moved mesh (its float32 rounding bounds the integrals)."""
    rounding = 2.0 ** -24 * largest_mm * 1e-3 / (want["diameter"] / 2)
    for key in ("mass", "volume", "cg"):
        assert got[key] == pytest.approx(want[key], rel=max(REL_INTEGRAL, 8 * rounding)), key
    for key in ("cp", "length", "diameter"):
        assert got[key] == pytest.approx(want[key], rel=REL_RECOGNITION), key
    assert got["cla"] == pytest.approx(want["cla"], rel=REL_CENTROID)
    assert got["area"] == pytest.approx(want["area"], rel=REL_AREA)
    assert got["margin"] == pytest.approx(want["margin"], abs=MARGIN_CAL)
    assert (got["verdict"], got["kind"]) == (want["verdict"], want["kind"])
    assert [n for n, _, _ in got["fins"]] == [n for n, _, _ in want["fins"]]
    np.testing.assert_allclose([f[1:] for f in got["fins"]], [f[1:] for f in want["fins"]], rtol=REL_RECOGNITION)


def write(path: Path, tris: np.ndarray) -> Path:
    path.write_bytes(meshing.stl_bytes(tris))
    return path


def turn_about(axis: int, degrees: float) -> np.ndarray:
    """The rotation by ``degrees`` about coordinate axis ``axis``."""
    t = math.radians(degrees)
    i, j = [k for k in range(3) if k != axis]
    m = np.eye(3)
    m[i, i] = m[j, j] = math.cos(t)
    m[i, j], m[j, i] = -math.sin(t), math.sin(t)
    return m


@relation(name=st.sampled_from(sorted(MESHES)), degrees=st.floats(0.0, 360.0),
          shift=st.tuples(*[st.floats(-500.0, 500.0)] * 3), mirror=st.booleans(), shuffle=st.booleans(),
          flip=st.booleans(), seed=st.integers(0, 2**16))
def test_rolled_moved_mirrored_reordered_or_inside_out_it_is_the_same_rocket(name, degrees, shift, mirror, shuffle,
                                                                             flip, seed, tmp_path_factory):
    """Turned about its own axis by any angle (about a line parallel to it: the turn and a shift), moved up to half
    a metre, mirrored in a plane along the axis, its triangles listed in another order, or every one wound the
    other way (normals inward: a repaired file's orientation is no property of the rocket)."""
    axis = MESHES[name]
    tris = triangles(name)
    centre = tris.reshape(-1, 3).mean(axis=0)
    m = turn_about(axis, degrees)
    if mirror:
        m = m @ np.diag([-1.0 if k == (axis + 1) % 3 else 1.0 for k in range(3)])
    moved = (tris - centre) @ m.T + centre + np.array(shift)
    if shuffle:
        moved = moved[np.random.default_rng(seed).permutation(len(moved))]
    if flip:
        moved = moved[:, ::-1]
    path = write(tmp_path_factory.mktemp("moved") / "moved.stl", moved)
    assert_same(answers(path), original(name), largest_mm=float(np.abs(moved).max()))


@relation(name=st.sampled_from(sorted(MESHES)), seed=st.integers(0, 2**31 - 1))
def test_any_orientation_is_the_same_rocket(name, seed, tmp_path_factory):
    """Drawn along no coordinate axis at all (a CAD file exported from a tilted view): the axis is found, and the
    answers are the rocket's (the oblique axis is the only change)."""
    tris = triangles(name)
    path = write(tmp_path_factory.mktemp("turned") / "turned.stl", tris @ random_rigid(seed)[0].T)
    assert_same(answers(path), original(name))


# The mm meshes in other units, each with --units saying so: coordinates × mm per unit (metres: ÷ 1000).
MM_PER = {"m": 1000.0, "cm": 10.0, "in": 25.4, "ft": 304.8}


@pytest.mark.parametrize("unit", sorted(MM_PER))
@pytest.mark.parametrize("name", ["epr1_sestava.stl", "rt_demo.stl"])
def test_rescaled_with_units_saying_so_is_the_same_rocket(name, unit, tmp_path):
    """The rocket drawn in metres (its coordinates ÷ 1000), centimetres, inches or feet, read with that --units,
    is the rocket drawn in millimetres."""
    path = write(tmp_path / f"in_{unit}.stl", triangles(name) / MM_PER[unit])
    assert_same(answers(path, units=unit), original(name, units="mm"))


def test_a_centimetre_rocket_in_millimetres(tmp_path):
    """Jorvik, drawn in centimetres (its scad says so), ×10 and read as mm, is the same 3.2 m long mesh."""
    name = "jorvik_rocket_assembled.stl"
    path = write(tmp_path / "jorvik_mm.stl", triangles(name) * 10.0)
    got, want = answers(path, units="mm"), original(name, units="cm")
    assert_same(got, want)
    # 30 cm nose + 231 cm tube + the motor tube's 59.7 cm out aft (realmesh README)
    assert got["length"] == pytest.approx(3.207, rel=0.005)


@pytest.mark.parametrize("name", sorted(MESHES))
def test_ascii_and_binary_stl_are_the_same_rocket(name, tmp_path):
    """The same triangles as ASCII STL (9 significant digits: float32 exactly) and as binary STL."""
    tris = triangles(name)
    ascii_path = tmp_path / "a.stl"
    ascii_path.write_text(meshing.stl_ascii(tris.astype(np.float32)), encoding="ascii")
    binary_path = write(tmp_path / "b.stl", tris)
    a, b = answers(ascii_path), answers(binary_path)
    assert a == b
    assert_same(b, original(name))
