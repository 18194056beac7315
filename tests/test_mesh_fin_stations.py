"""Fins of one set share a station on every rocket: a set whose fins stand at different stations along the
body (a fin or a pair moved in CAD) is a misassembly, not one fin set at one of those stations, which an
arbitrary one of them stood for ("STABLE 1.23 cal" whichever the stagger). Independent numbers: the shift each
mesh is built with."""
from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

import windtunnel
from windtunnel import meshing
from windtunnel.inputs.mesh import fins as mesh_fins

ROOT = Path(__file__).resolve().parents[1]
RT_DEMO = next((p / "rt_demo.stl" for p in (ROOT.parent / "shared" / "reference" / "realmesh",
                                            ROOT.parent.parent / "shared" / "reference" / "realmesh")
                if (p / "rt_demo.stl").is_file()), None)
needs_rt_demo = pytest.mark.skipif(RT_DEMO is None, reason="the real meshes are not here")


def alpha_with_fins_moved(path: Path, moved: dict[int, float]) -> Path:
    """The Alpha-like design as an STL (mm) with fin ``k`` of its set moved ``moved[k]`` m aft (negative:
    toward the nose)."""
    design = windtunnel.load(ROOT / "examples" / "alpha.toml")
    fins = design.fins[0]
    body = meshing.rocket_mesh(dataclasses.replace(design, fins=(), lugs=()), lugs=False)
    plates = [meshing.fin_plate(dataclasses.replace(fins, x_root_le=fins.x_root_le + moved.get(k, 0.0)), a)
              for k, a in enumerate(fins.fin_angles())]
    path.write_bytes(meshing.stl_bytes(np.concatenate([body] + plates) * 1000.0))
    return path


@pytest.mark.parametrize("moved, said", [({0: -0.012}, "1 of the 3 fins starts 12 mm ahead of the others"),
                                         ({1: 0.006, 2: 0.006}, "1 of the 3 fins starts 6 mm ahead of the others"),
                                         ({1: 0.02}, "1 of the 3 fins starts 20 mm behind the others")])
def test_fins_of_one_set_at_different_stations_are_a_misassembly(tmp_path, moved, said):
    rocket = windtunnel.load(alpha_with_fins_moved(tmp_path / "staggered.stl", moved), material="PLA")
    assert rocket.mesh.info["kind"] == "whole" and rocket.mesh.info["part"] == "staggered fins"
    assert rocket.incomplete and rocket.incomplete[0].startswith(said), rocket.incomplete
    assert "fins of one set share a station, so either they were misassembled in CAD" in rocket.incomplete[0]
    result = windtunnel.analyze(rocket)
    assert result.verdict == "incomplete"


def test_fins_at_one_station_are_one_set(tmp_path):
    rocket = windtunnel.load(alpha_with_fins_moved(tmp_path / "aligned.stl", {}), material="PLA")
    assert rocket.mesh.info["part"] == "rocket" and not rocket.incomplete, rocket.incomplete


def test_the_stagger_is_measured_from_the_roots_edges():
    """``staggered`` on the roots' (leading, trailing) edges: the fewer fins are named (of as many, the
    forward ones); a shorter root at the same leading edge ends ahead; tessellation-sized differences are none."""
    root = (0.100, 0.120)
    shift = lambda d: (root[0] + d, root[1] + d)                    # noqa: E731
    assert mesh_fins.staggered([root, shift(-0.015), root, shift(-0.015)]).startswith(
        "2 of the 4 fins start 15 mm ahead of the others")
    assert mesh_fins.staggered([root, root, shift(0.04)]).startswith("1 of the 3 fins starts 40 mm behind")
    assert mesh_fins.staggered([root, shift(0.004), shift(0.008), shift(0.012)]).startswith(
        "the 4 fins start at 4 stations over 12 mm")
    assert mesh_fins.staggered([root, root, (root[0], 0.110)]).startswith("1 of the 3 fins ends 10 mm ahead")
    assert mesh_fins.staggered([root, shift(2e-6), shift(-2e-6), root]) is None
    assert mesh_fins.staggered([root]) is None


@needs_rt_demo
@pytest.mark.parametrize("pair, one", [(0.015, 0.0), (0.012, 0.0), (0.019, 0.0), (0.0, 0.008)])
def test_a_real_rockets_fins_moved_in_cad_are_named(tmp_path, pair, one):
    """rt_demo.stl (OpenSCAD; four fins, each its own shell, on a BT-5): the ±x pair moved ``pair`` toward the
    nose (+z), or one fin ``one``. Read as one set at either station it was STABLE 1.23 cal, no warning."""
    from windtunnel.inputs.mesh import read as mesh_read, shells

    tris, _, _ = mesh_read.read(RT_DEMO)
    tris = tris.astype(np.float64)
    label = shells.labels(tris.astype(np.float32))
    fins = [label == s for s in range(int(label.max()) + 1) if np.count_nonzero(label == s) == 12]  # the plates
    assert len(fins) == 4
    moved = tris.copy()
    for k, mine in enumerate(fins):
        c = tris[mine].reshape(-1, 3).mean(axis=0)
        moved[mine, :, 2] += 1000.0 * ((pair if abs(c[0]) > abs(c[1]) else 0.0) + (one if k == 0 else 0.0))
    path = tmp_path / "rt_moved.stl"
    path.write_bytes(meshing.stl_bytes(moved))
    rocket = windtunnel.load(path, mass="8 g")
    k, d = (2, pair) if pair else (1, one)
    said = f"{k} of the 4 fins start{'s' if k == 1 else ''} {d * 1000:g} mm ahead of the others"
    assert rocket.incomplete and rocket.incomplete[0].startswith(said), rocket.incomplete
    assert math.isclose(rocket.length, 0.1276, rel_tol=0.01)
