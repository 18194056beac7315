"""Real meshes decimated by vertex clustering (each grid cell's corners merged into their mean, as a quick
"reduce mesh" does): the fins' planform is the rocket's, or the mesh is said not to show it; never a confident
planform its own sections contradict.
"""
from __future__ import annotations

import numpy as np
import pytest

import windtunnel
from windtunnel import meshing
from windtunnel.inputs.mesh import fins as mesh_fins

from test_realmesh import REAL, close, needs_real, planform


def _clustered(name: str, cell_mm: float) -> np.ndarray:
    """The real mesh ``name`` with its corners clustered on a ``cell_mm`` grid; collapsed and repeated triangles
    dropped (/tmp/test_cad7/gen.py's decimation)."""
    from windtunnel.inputs.mesh import read
    tris = read.read(REAL / name)[0].astype(np.float64)
    vertices, faces = np.unique(tris.reshape(-1, 3), axis=0, return_inverse=True)
    faces = faces.reshape(-1, 3)
    _, cluster = np.unique(np.round(vertices / cell_mm), axis=0, return_inverse=True)
    cluster = cluster.ravel()
    merged = np.zeros((cluster.max() + 1, 3))
    np.add.at(merged, cluster, vertices)
    merged /= np.bincount(cluster)[:, None]
    f = cluster[faces]
    f = f[(f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])]
    _, first = np.unique(np.sort(f, axis=1), axis=0, return_index=True)
    return merged[f[np.sort(first)]].astype(np.float32)


def _load(tmp_path, name, cell_mm):
    path = tmp_path / f"decimated_{cell_mm:g}.stl"
    path.write_bytes(meshing.stl_bytes(_clustered(name, cell_mm)))
    return windtunnel.load(path, units="mm", mass="15 g")


@needs_real
@pytest.mark.parametrize("cell_mm", [1.0, 2.0])
def test_rt_demo_decimated_keeps_its_fin_planform(tmp_path, cell_mm):
    """On a 1 mm grid the fins' root corners moved apart in height (0.13 mm above the body at the leading end,
    below the clip at the trailing one): the clip cut the root part way along, and the fins read as root 3.6 mm,
    span 10.1 (a 20 × 10 delta), the margin 0.96 cal, not 0.65, with no word. On a 2 mm grid the coarse body
    polygon's corner at the fins' roll stood above the median radius for 9.5 mm ahead of the fin, and was read
    as its root (29.8 mm)."""
    rocket = _load(tmp_path, "rt_demo.stl", cell_mm)
    assert rocket.mesh.info["kind"] == "whole" and rocket.mesh.info["part"] == "rocket", rocket.incomplete
    (fins,) = rocket.fins
    p = planform(fins)
    assert fins.count == 4
    close(p["root"], 0.020)
    close(p["span"], 0.010, 0.02)
    assert p["tip"] < 0.02 * 0.020


@needs_real
def test_epr1_decimated_one_fin_cut_wrong_is_no_stagger(tmp_path):
    """EP-R1 on a 1 mm grid: one of its 0.8 mm fins cut to half its area (632 mm², its sections 1248 mm²), its
    root 9 mm aft: the set was read as staggered (misassembled). That fin's outline is said not to match and
    stands for nothing; the others give the planform."""
    rocket = _load(tmp_path, "epr1_sestava.stl", 1.0)
    assert rocket.mesh.info["part"] == "rocket", rocket.incomplete
    p = planform(rocket.fins[0])
    close(p["root"], 0.060)
    close(p["span"], 0.030)
    assert any("of the 3 fins' outlines cut from the mesh do not match their sections" in w
               for w in rocket.warnings), rocket.warnings


def _side(x0, x1, r_b, span, dx):
    """The side view of a delta fin (root x0..x1, its trailing edge the tallest) standing on a body of radius
    ``r_b``."""
    x = np.arange(x0 + dx / 2, x1, dx)
    return mesh_fins.SideView(x, np.full(len(x), r_b), r_b + span * (x - x0) / (x1 - x0))


def test_a_planform_its_sections_contradict_is_said():
    """The outline cut with its root 3.6 mm long where the fin stands on the body for 20 mm (the decimated
    rt_demo's; 18.9 mm of it more than a glue clearance high), or with half the area its sections show, is no
    reading of the fin; the true outline is."""
    r_b, dx = 0.0069, 0.0003
    side = _side(0.0, 0.020, r_b, 0.010, dx)
    true = np.array([[0.0, 0.0], [0.020, 0.010], [0.020, 0.0]])
    assert mesh_fins.disagreement(true, 0.0, side, r_b, dx) is None
    short = np.array([[0.0, 0.0], [-0.0164, 0.000128], [0.0036, 0.0101], [0.0036, 0.0]])
    said = mesh_fins.disagreement(short, 0.0, side, r_b, dx)
    assert said is not None and said.startswith("its root edge cut from the mesh is 3.6 mm long, but the fin stands "
                                                "on the body along 18.9 mm"), said
    half = np.array([[0.0, 0.0], [0.020, 0.005], [0.020, 0.0]])
    said = mesh_fins.disagreement(half, 0.0, side, r_b, dx)
    assert said is not None and "its outline cut from the mesh is 50 mm², but its sections" in said, said


@needs_real
def test_an_unreadable_planform_makes_the_rocket_incomplete(tmp_path, monkeypatch):
    """With the tilted root and the ledge left as the clip cut them (as before), the decimated rt_demo's fins read
    root 3.6 mm: that planform disagrees with the fins' sections, and the rocket gets no verdict, saying why."""
    monkeypatch.setattr(mesh_fins, "_tilted_root", lambda x, y, clipped, delta: clipped)
    monkeypatch.setattr(mesh_fins, "_without_ledges", lambda pts, band, run: pts)
    rocket = _load(tmp_path, "rt_demo.stl", 1.0)
    assert rocket.mesh.info["part"] == "unreadable fins"
    (reason,) = [r for r in rocket.incomplete if "planform cannot be read from the mesh" in r]
    assert "its root edge cut from the mesh is 3.6 mm long" in reason, reason
    assert windtunnel.assess(rocket).ready == "incomplete"
