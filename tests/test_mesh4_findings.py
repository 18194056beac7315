"""Findings of the mesh4 round on CAD meshes: a print's walls were weighed at the surface, as area × wall, not
where they lie, behind it (a cone of 20 mm radius at a 1 mm wall 5.9 % heavy, its CG 0.35 mm aft); a real fin can
pulled off its tube read whole, its gap hidden in the socket; the same fin can exported inside out was refused as
no body of revolution."""
from __future__ import annotations

import math

import numpy as np
import pytest

from test_mesh_cad_findings import REAL, _dom_parts, dom_moved
from windtunnel import meshing
from windtunnel.inputs.mesh import thickness


def _solid_cone(radius: float, height: float, apex: float) -> tuple[float, float, float, float]:
    """A solid cone's (volume, centroid along its axis, ∫(y² + z²) dV, ∫(x − x̄)² + z² dV about its
    centroid: apex at ``apex`` on the x axis, base ``height`` further on (closed forms: 3/4 of the height from the apex,
    3/10 V R² about the axis, V (3/20 R² + 3/80 H²) across it)."""
    v = math.pi * radius ** 2 * height / 3.0
    return v, apex + 0.75 * height, 0.3 * v * radius ** 2, v * (0.15 * radius ** 2 + 0.0375 * height ** 2)


def _tube(outer: float, inner: float, length: float, start: float) -> tuple[float, float, float, float]:
    """The same of a tube (inner 0: a rod) from ``start`` along x: V (R² + r²)/2 about its axis, V ((R² + r²)/4 +
    L²/12) across it."""
    v = math.pi * (outer ** 2 - inner ** 2) * length
    squares = outer ** 2 + inner ** 2
    return v, start + 0.5 * length, 0.5 * v * squares, v * (0.25 * squares + length ** 2 / 12.0)


def _less(whole, cavity) -> tuple[float, float, float, float]:
    """A solid less a cavity on its axis (the parallel-axis theorem across it)."""
    v, x = whole[0] - cavity[0], (whole[0] * whole[1] - cavity[0] * cavity[1]) / (whole[0] - cavity[0])
    across = (whole[3] + whole[0] * (whole[1] - x) ** 2) - (cavity[3] + cavity[0] * (cavity[1] - x) ** 2)
    return v, x, whole[2] - cavity[2], across


def _cone_walls(w: float):
    """A solid cone (radius 20, height 100) printed hollow with walls w: its inner offset is a cone alike, its apex
    w / sin(half angle) behind the tip, its base w inside the base."""
    half = math.atan2(20.0, 100.0)
    tip = w / math.sin(half)
    inner = 100.0 - w - tip
    return (meshing.revolve([0.0, 100.0, 100.0], [0.0, 20.0, 0.0], 256),
            _less(_solid_cone(20.0, 100.0, 0.0), _solid_cone(inner * math.tan(half), inner, tip)))


def _rod_walls(w: float):
    return (meshing.revolve([0.0, 0.0, 100.0, 100.0], [0.0, 20.0, 20.0, 0.0], 256),
            _less(_tube(20.0, 0.0, 100.0, 0.0), _tube(20.0 - w, 0.0, 100.0 - 2 * w, w)))


def _tube_walls(w: float):
    return (meshing.revolve([0.0, 100.0, 100.0, 0.0], [15.0, 15.0, 20.0, 20.0], 256, closed=True),
            _less(_tube(20.0, 15.0, 100.0, 0.0), _tube(20.0 - w, 15.0 + w, 100.0 - 2 * w, w)))


@pytest.mark.parametrize("shape, wall, rel, cg", [
    (_cone_walls, 0.5, 0.005, 0.05), (_rod_walls, 1.0, 0.001, 0.01), (_tube_walls, 1.0, 0.001, 0.01)])
def test_a_print_s_walls_weigh_and_balance_as_the_hollow_solid(shape, wall, rel, cg):
    """A solid cone, rod and tube (mm) printed with walls and no infill are the solid less its inner offset: their
    mass, CG and inertia against the closed forms of that difference. Weighed as area × wall at the surface they were
    2.9 % (cone at 0.5 mm), 3.9 % (rod) and 3.6 % (tube) heavy, the cone's CG 0.2 mm aft and inertias 4-9 % high."""
    tris, (volume, x, axial, across) = shape(wall)
    held = thickness.walls(tris, np.zeros(3), wall, np.zeros(len(tris), int)).held
    second = held.central_second()
    assert held.size == pytest.approx(volume, rel=rel)
    assert held.centroid[0] == pytest.approx(x, abs=cg)
    assert second[1, 1] + second[2, 2] == pytest.approx(axial, rel=0.01)
    assert second[0, 0] + second[2, 2] == pytest.approx(across, rel=0.01)


@pytest.mark.skipif(not REAL.is_dir(), reason="the real meshes are not here")
@pytest.mark.parametrize("pulled", [2.0, 8.0])
def test_a_real_fin_can_pulled_off_its_tube_is_exploded(tmp_path, pulled):
    """dom_rocket_seated's fin can (its aftmost shell, sleeved over the fuselage's end 13 mm deep) pulled 2-12 mm aft
    read whole (2 mm: 3.52 cal as PLA, 498.2 mm long): outside, its rim still over the tube, no air shows; the tube's
    end stood the pull off the can's floor, inside the outline. Seated, the two touch there all round
    (test_mesh_cad_findings: pulled 0, whole)."""
    import windtunnel

    rocket = dom_moved(tmp_path, "fin can", -pulled)
    assert rocket.mesh.info["kind"] == "exploded", rocket.incomplete
    (reason,) = rocket.incomplete
    assert "inside the outline, where one fits into the other" in reason and "hidden in its socket" in reason
    gap = float(reason.split("(")[1].split(" mm of air")[0])
    assert gap == pytest.approx(pulled, abs=0.1), reason
    assert windtunnel.analyze(rocket).verdict == "incomplete"


@pytest.mark.skipif(not REAL.is_dir(), reason="the real meshes are not here")
def test_a_real_fin_can_written_inside_out_reads_as_the_rocket(tmp_path):
    """dom_rocket_seated with its fin can's triangles wound inward (its normals flipped, as one part exported apart
    can be) was refused, "no body of revolution found along the long axis": its negative volume tilted the axis the
    volume integrals give. Turned outward, it reads as the file as published does (the independent reading)."""
    import trimesh
    import windtunnel

    parts = [p.copy() for p in _dom_parts()]
    parts[int(np.argmin([p.bounds[0][1] for p in parts]))].invert()
    path = tmp_path / "inside_out.stl"
    trimesh.util.concatenate(parts).export(path)
    turned, published = (windtunnel.load(p, material="PLA") for p in (path, REAL / "dom_rocket_seated.stl"))
    assert any("1 of 4 shells were inside out" in w for w in turned.warnings), turned.warnings
    assert turned.mesh.item.mass == pytest.approx(published.mesh.item.mass, rel=1e-6)
    assert turned.mesh.item.x == pytest.approx(published.mesh.item.x, abs=1e-6)
    assert windtunnel.analyze(turned).verdict == windtunnel.analyze(published).verdict
