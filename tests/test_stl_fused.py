"""A rocket as ONE fused shell (fins merged into the body, as a CAD "combine" exports it), built here by a
different construction from ``meshing.py``: a single surface ρ(x, θ) over an (x, θ) grid, the fins as thin
radial ridges whose height follows the planform. Recognition must find the same fins and CP as the design.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import windtunnel
from windtunnel import geometry, meshing

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def fused_mesh(design, around: int = 180, eps: float = 1e-3, dx: float = 1e-6) -> np.ndarray:
    """Triangles (m) of the outer surface ρ(x, θ) = body radius, or body radius + fin height on a fin's ridge."""
    bx, br = meshing.body_profile(design)
    fins = design.fins[0]
    half = 0.5 * fins.thickness / fins.body_radius                 # each ridge's angular half-width
    theta = list(np.linspace(0, 2 * math.pi, around, endpoint=False))
    for f in fins.fin_angles():
        theta += [f - half - eps, f - half, f + half, f + half + eps]
    theta = np.sort(np.mod(theta, 2 * math.pi))
    p = fins.points
    xs = set(bx.tolist()) | set((fins.x_root_le + p[:, 0]).tolist())
    xs |= {fins.x_root_le - dx, fins.x_aft - dx}
    xs |= set(np.linspace(fins.x_root_le, fins.x_aft, 60).tolist())
    x = np.array(sorted(v for v in xs if 0 <= v <= design.length))
    # Fin height at each station: the top of the planform there (convex planforms), cut exactly by shapely.
    import shapely
    outline = shapely.Polygon(p)
    height = np.zeros(len(x))
    for i, xi in enumerate(x - fins.x_root_le):
        if 0 < xi < p[:, 0].max():
            cut = outline.intersection(shapely.LineString([(xi, -1.0), (xi, 1.0)]))
            height[i] = cut.bounds[3] if not cut.is_empty else 0.0
    r = np.interp(x, bx[1:], br[1:])
    r[0] = 0.0
    on_fin = np.zeros(len(theta), bool)
    for f in fins.fin_angles():
        d = np.angle(np.exp(1j * (theta - f)))
        on_fin |= np.abs(d) <= half * (1 + 1e-9)
    rho = r[:, None] + np.where(on_fin[None, :], height[:, None], 0.0)
    grid = np.stack([np.broadcast_to(x[:, None], rho.shape), rho * np.cos(theta), rho * np.sin(theta)], -1)
    j, k = np.arange(len(theta)), (np.arange(len(theta)) + 1) % len(theta)
    tris = []
    for i in range(len(x) - 1):
        a0, a1, b0, b1 = grid[i, j], grid[i, k], grid[i + 1, j], grid[i + 1, k]
        tris += [np.stack([a0, b0, a1], 1), np.stack([a1, b0, b1], 1)]
    centre = np.broadcast_to([x[-1], 0.0, 0.0], (len(theta), 3))
    tris.append(np.stack([grid[-1, j], centre, grid[-1, k]], 1))          # the aft face, a fan
    out = np.concatenate(tris)
    area = np.linalg.norm(np.cross(out[:, 1] - out[:, 0], out[:, 2] - out[:, 0]), axis=1)
    out = out[area > 1e-18]
    return out if meshing.signed_volume(out) > 0 else out[:, ::-1]


@pytest.mark.parametrize("name", ["alpha", "four_fin_cone", "unstable", "big_vonkarman"])
def test_fused_single_shell_rocket_is_recognised(name, tmp_path):
    import dataclasses

    import trimesh

    design = dataclasses.replace(windtunnel.load(EXAMPLES / f"{name}.toml"), lugs=())
    tris = fused_mesh(design)
    mesh = trimesh.Trimesh(vertices=tris.reshape(-1, 3), faces=np.arange(3 * len(tris)).reshape(-1, 3))
    mesh.merge_vertices()
    assert mesh.is_watertight and mesh.body_count == 1                 # really one fused shell
    path = tmp_path / "fused.stl"
    path.write_bytes(meshing.stl_bytes(tris * 1000))
    rocket = windtunnel.load(path, density=1000)
    got, ref = windtunnel.analyze(rocket), windtunnel.analyze(design)
    assert [f.count for f in rocket.fins] == [design.fins[0].count]
    pf_got, pf_ref = geometry.planform(rocket.fins[0].points), geometry.planform(design.fins[0].points)
    assert pf_got.area == pytest.approx(pf_ref.area, rel=0.01)
    assert pf_got.span == pytest.approx(pf_ref.span, rel=0.01)
    assert got.aero.cp == pytest.approx(ref.aero.cp, rel=0.01)
    assert got.lateral.centroid == pytest.approx(ref.lateral.centroid, abs=0.005 * design.length)
    # The mass item is this mesh's own solid (an independent check with trimesh's integrals).
    assert rocket.masses[0].mass == pytest.approx(1000 * mesh.volume, rel=1e-5)
    assert rocket.masses[0].x == pytest.approx(mesh.center_mass[0], abs=1e-5)
