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


def _hollow(path: Path, inner_outward: bool, copy: bool = False) -> Path:
    """A 400 mm rocket (mm): a solid of revolution 40 mm wide (a 100 mm cone on a 300 mm tube) and three fins; its
    tube's inner wall (r 19 mm, 110–390 mm from the nose tip) a shell of its own, wound outward (wrong) or inward; or,
    ``copy``, the whole rocket twice."""
    import trimesh

    outer = trimesh.creation.revolve(np.array([[0, 0], [20, 0], [20, 300], [0, 400], [0, 0]], float), sections=96)
    wall = trimesh.creation.cylinder(19.0, 280.0, sections=96)
    wall.apply_translation([0, 0, 150.0])
    if not inner_outward:
        wall.invert()
    parts = [outer] if copy else [outer, wall]
    parts += _fins()
    twice = outer.copy()
    twice.apply_translation([0, 0, 0.01])   # (not the very same triangles: a reader may drop exact repeats)
    trimesh.util.concatenate(parts + ([twice] if copy else [])).export(path)
    return path


def _verdict(run_cli, path: Path) -> str:
    code, out, err = run_cli("analyze", path, "--material", "PLA")
    return next(line for line in out.splitlines() if line.strip().startswith("verdict:"))


def test_an_inner_wall_written_outward_is_named_not_only_a_copy(tmp_path, run_cli):
    """The inner wall wound outward is a solid inside the body's: "a copy … delete the copy" alone sent the user
    hunting a copy that is not there; it names the shell inside the other and the normals to flip."""
    line = _verdict(run_cli, _hollow(tmp_path / "flip.stl", inner_outward=True))
    assert "INCOMPLETE" in line and "the shell at 110–390 mm lies wholly inside the one at 0–400 mm" in line, line
    assert "flip that wall's normals or export the part as one solid" in line, line


def test_a_copy_and_a_right_hollow_are_read_as_before(tmp_path, run_cli):
    """A copy of the rocket is still a copy (the same size: neither inside the other); the wall wound inward is a
    cavity (no doubled shells)."""
    line = _verdict(run_cli, _hollow(tmp_path / "copy.stl", inner_outward=True, copy=True))
    assert "a copy of the rocket" in line and "wholly inside" not in line, line
    line = _verdict(run_cli, _hollow(tmp_path / "right.stl", inner_outward=False))
    assert "INCOMPLETE" not in line, line


def _finned(path: Path, profile, lug: bool = False) -> Path:
    """A rocket (mm) revolved from ``profile`` ((r, z), the nose tip on top) with three fins, root 0–80 mm up from
    z 0 at r 19.8 mm; ``lug``: a 6 × 5 × 30 mm block standing on the tube at 150–180 mm."""
    import trimesh

    parts = [trimesh.creation.revolve(np.array(profile + [profile[0]], float), sections=96)]
    parts += _fins(math.pi / 3)
    if lug:
        block = trimesh.creation.box([5.0, 6.0, 30.0])
        block.apply_translation([19.9 + 2.5, 0, 165.0])
        parts.append(block)
    trimesh.util.concatenate(parts).export(path)
    return path


def test_the_length_the_units_are_read_from_ends_at_the_fins_not_half_a_strip_behind(tmp_path):
    """A 30 mm boat tail behind fins ending at 400 mm from the nose tip: the note said 403.1 units (the fins' last
    coarse station plus half a strip); it reads their own corners."""
    import windtunnel

    path = _finned(tmp_path / "bt.stl", [[0, -30], [15, -30], [20, 0], [20, 300], [0, 400]])
    note = next(w for w in windtunnel.load(path, material="PLA").warnings if w.startswith("units:"))
    assert "(400 units from the nose tip to the fins' aft end" in note, note


def test_an_ascii_stl_cut_short_is_named_truncated(tmp_path, run_cli):
    """Cut inside a facet: "malformed ASCII STL: N facets but M readable vertex lines"; now named truncated, at the
    facet it ends inside, as a binary STL cut short is."""
    import trimesh

    text = trimesh.creation.box([10.0, 10.0, 40.0]).export(file_type="stl_ascii")
    cut = text.rindex("outer loop") + len("outer ")     # 11 facets whole, the 12th cut after "outer "
    path = tmp_path / "cut.stl"
    path.write_text(text[:cut])
    line = text[:cut].count("\n")     # the cut facet's "facet normal" line, the one above "outer"
    code, out, err = run_cli("analyze", path)
    assert code == 2, err
    assert f"line {line}: truncated ASCII STL: the file ends inside this facet, after 11 whole" in err, err


def test_a_mesh_lug_is_said_weighed_in_the_mesh(tmp_path):
    """A lug read from a mesh is weighed in the mesh's own row, as its tube and fins are: its "mass from" said "no
    mass"; it says the mesh's."""
    import windtunnel
    from windtunnel.present import report_components

    rocket = windtunnel.load(_finned(tmp_path / "lug.stl", [[0, 0], [20, 0], [20, 300], [0, 400]], lug=True),
                             material="PLA")
    assert rocket.lugs, rocket.warnings
    sources = report_components.mass_sources(rocket)
    assert {sources[g.name] for g in rocket.lugs} == {sources[rocket.body[-1].name]}, sources
    assert "no mass" not in sources.values(), sources
