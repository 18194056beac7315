"""A 3D print's mass judged part by part, where it is thin (a CAD tester's findings): a thin printed tube and a
solid nose in one file were weighed solid together ("the walls would fill the whole part"), or the tube's
walls counted twice over; an open mesh's print dropped --infill unsaid. Each mesh is built here; the numbers
are the hand ones: a part thinner than two walls prints solid, a thicker one is its walls plus infill
in the rest (the part less its inner offset: area × wall was 5 % heavy on a 12.4 mm cone nose at 0.8 mm)."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import windtunnel
from windtunnel import meshing
from windtunnel.model import FinSet

RHO = 1240.0          # PLA, kg/m³ (materials.py)
R, NOSE, TUBE = 0.0124, 0.100, 0.400      # a BT-50 rocket 500 mm long: its nose cone and printed tube (m)
REAL = Path(__file__).resolve().parents[2] / "shared" / "reference" / "realmesh"


def _fins() -> FinSet:
    return FinSet(name="fins", count=3, planform=((0.0, 0.0), (0.025, 0.022), (0.050, 0.022), (0.050, 0.0)),
                  x_root_le=NOSE + TUBE - 0.050, thickness=0.002, body_radius=R)


def _parts(wall_tube: float, fused: bool = False) -> list[tuple[np.ndarray, bool]]:
    """(triangles in m, printed solid by hand) of a solid cone nose, a tube of ``wall_tube`` and three 2 mm fins;
    ``fused``: nose and tube one shell (the cone's base joined to the tube's wall)."""
    n = 96
    if fused:
        body = meshing.revolve(np.array([0.0, NOSE, NOSE + TUBE, NOSE + TUBE, NOSE, NOSE]),
                               np.array([0.0, R, R, R - wall_tube, R - wall_tube, 0.0]), n)
        parts = [(body, None)]
    else:
        parts = [(meshing.revolve(np.array([0.0, NOSE, NOSE]), np.array([0.0, R, 0.0]), n), False),
                 (meshing.revolve(np.array([NOSE, NOSE + TUBE, NOSE + TUBE, NOSE]),
                                  np.array([R, R, R - wall_tube, R - wall_tube]), n, closed=True), True)]
    fins = _fins()
    return parts + [(meshing.fin_plate(fins, a), False) for a in fins.fin_angles()]


def _load(tmp_path: Path, parts, name: str = "r.stl", **kw):
    path = tmp_path / name
    path.write_bytes(meshing.stl_bytes(np.concatenate([p for p, _ in parts]) / 0.001))
    return windtunnel.load(path, material="PLA", nose="-", axis="x", **kw)


def _inner(k: int, wall: float) -> tuple[float, float]:
    """(volume, centroid x) of ``_parts``' part ``k`` (not fused) less its walls, its inner offset ``wall`` in: the
    nose cone's is a cone alike, its apex wall / sin(half angle) behind the tip and its base a wall inside; a fin
    plate's, its planform inset by the wall (mitred) and its thickness less two walls."""
    from shapely.geometry import Polygon

    if k == 0:
        tip = wall / math.sin(math.atan2(R, NOSE))
        height = NOSE - wall - tip
        return math.pi * (height * R / NOSE) ** 2 * height / 3.0, tip + 0.75 * height
    fins = _fins()
    inset = Polygon(fins.points).buffer(-wall, join_style=2, mitre_limit=100.0)
    return inset.area * (fins.thickness - 2 * wall), fins.x_root_le + inset.centroid.x


def _by_hand(parts, wall: float, fill: float) -> tuple[float, float]:
    """(mass, CG x) with each part weighed whole: solid, or its walls (the part less its inner offset, ``_inner``)
    and f of the rest (trimesh's volume and centroid, independently)."""
    import trimesh
    total = moment = 0.0
    for k, (tris, solid) in enumerate(parts):
        tm = trimesh.Trimesh(vertices=tris.reshape(-1, 3), faces=np.arange(3 * len(tris)).reshape(-1, 3))
        v, xv = tm.volume, tm.center_mass[0]
        inner, xi = (0.0, 0.0) if solid else _inner(k, wall)
        total += v - (1 - fill) * inner
        moment += v * xv - (1 - fill) * inner * xi
    return RHO * total, moment / total


@pytest.mark.parametrize("wall_tube", [0.0005, 0.0008, 0.001, 0.0012])
def test_a_thin_tube_prints_solid_and_the_solid_nose_walls_and_infill(tmp_path, wall_tube):
    """The tube (wall ≤ 2 × 0.8 mm) is solid, the nose and fins walls over 10 % infill. The whole file's area × wall
    against its volume weighed all of it solid (1 mm tube: 79.3 g at 243 mm, 3.11 cal where the parts give 57.8 g
    at 301 mm, 1.16 cal), or, at 1.2 mm, the tube 1.56 mm thick."""
    parts = _parts(wall_tube)
    rocket = _load(tmp_path, parts, wall="0.8 mm", infill=10)
    mass, x = _by_hand(parts, 0.0008, 0.10)
    item = rocket.masses[0]
    assert item.mass == pytest.approx(mass, rel=0.01)
    assert item.x == pytest.approx(x, abs=0.001)
    note = next(w for w in rocket.warnings if w.startswith("3D print: walls"))
    assert (f"printed solid, being thinner than two walls (1.6 mm): the part at 100–500 mm from the nose tip "
            f"({wall_tube * 1000:g} mm thick)") in note
    assert "the walls would fill the whole part" not in " ".join(rocket.warnings)


def test_a_thin_tube_and_a_solid_nose_in_one_shell_are_each_weighed_right(tmp_path):
    """Nose and tube one shell: the same as the parts weighed apart (the tube solid, the nose walls and infill)
    within a per cent, the CG within a millimetre."""
    fused = _load(tmp_path, _parts(0.001, fused=True), "fused.stl", wall="0.8 mm", infill=10).masses[0]
    mass, x = _by_hand(_parts(0.001), 0.0008, 0.10)
    assert fused.mass == pytest.approx(mass, rel=0.01)
    assert fused.x == pytest.approx(x, abs=0.001)


def test_the_mass_changes_smoothly_with_the_wall(tmp_path):
    """No cliff where the file's area × wall passes its volume: 2 % more wall, at most 2 % more mass (the test
    firing or not moved the 1 mm tube rocket's CG 58 mm)."""
    import trimesh
    parts = _parts(0.001)
    tris = np.concatenate([p for p, _ in parts])
    tm = trimesh.Trimesh(vertices=tris.reshape(-1, 3), faces=np.arange(3 * len(tris)).reshape(-1, 3))
    switch = tm.volume / tm.area     # (m) where the whole file's walls would have filled it
    below, above = (_load(tmp_path, parts, wall=f"{switch * k * 1000:.4f} mm", infill=10).masses[0]
                    for k in (0.99, 1.01))
    assert above.mass == pytest.approx(below.mass, rel=0.02)
    assert above.x == pytest.approx(below.x, abs=0.002)


def test_a_solid_cylinder_is_walls_and_infill_by_hand(tmp_path):
    """A solid cylinder of radius R and length L (a motor modelled solid): πR²L − π(R − w)²(L − 2w) of
    wall (area × wall, 2πR·w·L + 2·πR²·w, was 9 % more at w/R = 0.12), and f·π(R − w)²·(L − 2w) of
    infill; at 100 % it is solid."""
    r, length, w, f = 0.0065, 0.047, 0.0008, 0.10
    tris = meshing.revolve(np.array([0.0, 0.0, length, length]), np.array([0.0, r, r, 0.0]), 256)
    path = tmp_path / "cyl.stl"
    path.write_bytes(meshing.stl_bytes(tris / 0.001))
    mass = windtunnel.load(path, material="PLA", wall="0.8 mm", infill=10, nose="-", axis="x", units="mm").masses[0].mass
    walls = math.pi * (r * r * length - (r - w) ** 2 * (length - 2 * w))
    assert mass == pytest.approx(RHO * (walls + f * math.pi * (r - w) ** 2 * (length - 2 * w)), rel=0.01)
    full = windtunnel.load(path, material="PLA", wall="0.8 mm", infill=100, nose="-", axis="x", units="mm").masses[0].mass
    assert full == pytest.approx(RHO * math.pi * r * r * length, rel=1e-4)


@pytest.mark.skipif(not REAL.is_dir(), reason="the real meshes are not here")
def test_rt_demo_solid_motor_is_weighed_with_its_infill():
    """rt_demo.stl's 13 × 47 mm solid motor cylinder was weighed solid at any infill (11.5 g at 10 % and 100 %):
    at 10 % it is its walls and a tenth of its core, 0.9·ρ·(V − w·A) lighter (trimesh's V and A of that shell)."""
    import trimesh
    path = REAL / "rt_demo.stl"
    ten, full = (windtunnel.load(path, wall="0.8 mm", infill=i).masses[0] for i in (10, 100))
    motor = max(trimesh.load(path).split(only_watertight=False), key=lambda p: p.volume)
    assert full.mass == pytest.approx(windtunnel.load(path, material="PLA").masses[0].mass, rel=1e-6)
    assert full.mass - ten.mass >= 0.9 * RHO * (motor.volume - 0.8 * motor.area) * 1e-9 * 0.98


def _open(tmp_path: Path) -> Path:
    """A rocket mesh with a hole no repair fills: a patch of its tube's side (19 edges round it) left out."""
    design = windtunnel.load(Path(__file__).resolve().parents[1] / "examples" / "alpha.toml")
    tris = meshing.rocket_mesh(design)
    c = tris.mean(axis=1)
    r, roll = np.hypot(c[:, 1], c[:, 2]), np.arctan2(c[:, 2], c[:, 1])
    patch = (np.abs(r / design.body[1].r_fore - 1) < 0.05) & (c[:, 0] > design.body[1].x0) & (np.abs(roll - 1) < 0.08)
    path = tmp_path / "open.stl"
    path.write_bytes(meshing.stl_bytes(tris[~patch] / 0.001))
    return path


def test_an_open_print_says_its_infill_is_not_counted_and_gives_no_verdict(tmp_path, run_cli):
    """An open mesh's --wall mass is the walls alone: --infill was dropped unsaid, and the verdict given on it as
    if whole (rt_demo with a hole: MARGINAL 0.44 cal at 14.2 g where closed it is UNSTABLE at 11.5 g)."""
    import json
    path = _open(tmp_path)
    rocket = windtunnel.load(path, material="PLA", wall="0.8 mm", infill=10)
    assert ("open mesh: its mass is modelled as the 0.8 mm walls on its surface alone: the 10 % infill is not "
            "counted, as an open mesh has no volume to fill, so the mass is short by it and the CG is the walls'"
            ) in rocket.warnings
    code, out, _ = run_cli("analyze", str(path), "--material", "PLA", "--wall", "0.8 mm", "--infill", "10", "--json")
    said = json.loads(out)
    assert said["verdict"] == "incomplete" and said["launch"]["margin_cal"] is None
    assert any(r.startswith("the CG is not known: the mesh is open, so a print's infill has no volume to fill, and "
                            "its 10 % is not counted (with the walls alone the rocket balances at ")
               for r in said["incomplete"])
    # printed hollow (--infill 0), the walls are all there is: a verdict
    hollow = json.loads(run_cli("analyze", str(path), "--wall", "0.8 mm", "--infill", "0", "--json")[1])
    assert hollow["verdict"] != "incomplete" and hollow["launch"]["margin_cal"] is not None
