"""A mesh tester's findings: an 18 mm motor mount drawn with few facets read across its flats (17.89 mm in 28) and
refused an 18 mm motor. Independent numbers: the meshes are built here (trimesh), their bores and facets chosen."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest


def _fins(roll: float = 0.0) -> list:
    """Three fins 3 mm thick (mm), root 0–80 mm up from z 0 at r 19.8 mm, span 50, tip 10–50, the first at ``roll``."""
    import trimesh

    corners = np.array([(r, t, z) for r, z in ((19.8, 0), (69.8, 10), (69.8, 50), (19.8, 80)) for t in (-1.5, 1.5)])
    out = [trimesh.convex.convex_hull(corners) for _ in range(3)]
    for k, fin in enumerate(out):
        fin.apply_transform(trimesh.transformations.rotation_matrix(roll + 2 * math.pi * k / 3, [0, 0, 1]))
    return out


def _rocket(path: Path, bore: float, facets: int) -> Path:
    """A 400 mm rocket (mm), 40 mm body in 128 facets, its mount tube of ``bore`` mm drawn as OpenSCAD draws a
    circle (corners on the radius) in ``facets`` facets, 70 mm long at the tail, two rings and three fins."""
    import trimesh
    from trimesh.creation import annulus, cone

    def at(m, x0, x1):   # a mesh spanning z 0…h, placed at stations x0…x1 (the nose tip at z = 400)
        m = m.copy()
        m.apply_translation([0, 0, (400.0 - x1) - m.bounds[0, 2]])
        return m
    parts = [at(cone(20.0, 100.0, sections=128), 0, 100), at(annulus(19.0, 20.0, 300.0, sections=128), 100, 400),
             at(annulus(bore / 2, 10.0, 70.0, sections=facets), 330, 400),
             at(annulus(10.0, 19.0, 3.0, sections=128), 340, 343), at(annulus(10.0, 19.0, 3.0, sections=128), 394, 397)]
    parts += _fins()
    trimesh.util.concatenate(parts).export(path)
    return path


def _fit(run_cli, path: Path) -> str:
    code, out, err = run_cli("analyze", path, "--material", "PLA", "--motor", "C6-5")
    assert code == 0, err
    return next(line for line in out.splitlines() if line.strip().startswith("motor_fit"))


@pytest.mark.parametrize("facets", [16, 28, 30])
def test_an_18_mm_mount_in_few_facets_is_read_as_the_circle_drawn(tmp_path, run_cli, facets):
    """28 facets: 18·cos(π/28) = 17.887 mm across the flats, read so and refused the C6 (18 mm, the fit 0.1 mm); the
    circle through the corners is the bore the designer drew: 18 mm, the C6 fits."""
    row = _fit(run_cli, _rocket(tmp_path / "m.stl", 18.0, facets))
    assert "pass" in row.split() and "fits the mesh's motor mount" in row, row
    assert f"{18 * math.cos(math.pi / facets):.2f} mm" not in row, row


@pytest.mark.parametrize("bore, facets, said", [(17.89, 128, "17.89 mm"), (17.49, 28, "17.49 mm"),
                                                (18.0, 6, "15.6 mm")])
def test_a_mount_too_small_still_fails(tmp_path, run_cli, bore, facets, said):
    """A bore drawn too small fails, finely or coarsely drawn; a hexagonal hole 18 mm across its corners is its
    flats' 15.6 mm (a hexagon is no drawn circle)."""
    row = _fit(run_cli, _rocket(tmp_path / "m.stl", bore, facets))
    assert "FAIL" in row.split() and said in row, row

