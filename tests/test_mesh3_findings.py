"""Findings of the real-CAD-exports round (mesh3): a shelled nose's inner wall written outward weighed solid; a
real nose pulled a few mm off its tube, and two rockets end to end, read as a whole rocket."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import windtunnel
from windtunnel import meshing

ROOT = Path(__file__).resolve().parents[1]
REAL = ROOT.parent / "shared" / "reference" / "realmesh"
if not REAL.is_dir():
    REAL = ROOT.parent.parent / "shared" / "reference" / "realmesh"
PLA = 1240.0    # kg/m³ (materials.py)


def _fin(roll: float) -> np.ndarray:
    """A fin plate 3 mm thick (m): root 80 mm along the tube from x 0 at r 19.5 mm, span to r 52 mm, tip 40 mm."""
    import trimesh

    corners = np.array([(x, r, t) for x, r in ((0.0, 19.5), (80.0, 19.5), (40.0, 52.0), (0.0, 52.0))
                        for t in (-1.5, 1.5)]) / 1000.0
    plate = trimesh.convex.convex_hull(corners)
    plate.apply_transform(trimesh.transformations.rotation_matrix(roll, [1, 0, 0]))
    return np.asarray(plate.triangles)


def _shelled(path: Path, cavity: str) -> Path:
    """``_rocket(cavity)`` written to ``path`` in mm."""
    path.write_bytes(meshing.stl_bytes(_rocket(cavity) * 1000.0))
    return path


def _rocket(cavity: str) -> np.ndarray:
    """A 520 mm rocket (x from the tail, m) as separate shells: a solid cone nose 120 mm long, 40 mm wide, on a 1 mm
    tube 400 mm long, three fins; ``cavity`` "in" or "out": the nose shelled, its inner wall (a cone 17 mm × 102 mm
    from 3 mm above its base) a shell of its own wound inward (a cavity) or outward (as a shelled body's inner faces
    written as their own solid are); "" none."""
    parts = [meshing.revolve([0.400, 0.400, 0.520], [0.0, 0.020, 0.0], 48),
             meshing.revolve([0.0, 0.0, 0.400, 0.400], [0.019, 0.020, 0.020, 0.019], 48, closed=True)]
    parts += [_fin(2.0 * math.pi * k / 3) for k in range(3)]
    if cavity:
        wall = meshing.revolve([0.403, 0.403, 0.505], [0.0, 0.017, 0.0], 48)
        parts.append(wall[:, ::-1] if cavity == "in" else wall)
    return np.concatenate(parts)


def test_a_shelled_nose_whose_inner_wall_is_wound_outward_is_not_weighed_solid(tmp_path):
    """The cavity wound outward read STABLE 1.18 cal, GO (with an E12), the nose weighed solid, "weighed once, as
    their union" (a shoulder set into a body, it said); as a cavity the rocket is UNSTABLE -0.09 cal. Only an inner
    wall as big as a copy of the part (thin walls) was named. The independent number: the cavity's mass by hand."""
    hollow = windtunnel.load(_shelled(tmp_path / "in.stl", "in"), units="mm", material="PLA")
    assert not hollow.incomplete, hollow.incomplete
    wrong = windtunnel.load(_shelled(tmp_path / "out.stl", "out"), units="mm", material="PLA")
    assert wrong.incomplete and "lies wholly inside the one at" in wrong.incomplete[0], wrong.incomplete
    assert "flip that wall's normals" in wrong.incomplete[0]
    assert windtunnel.analyze(wrong).verdict == "incomplete"
    # the inner wall a solid of its own: the cavity's 38.3 g of PLA counted twice (the mesher keeps a polygon's area),
    # where the union weighed the nose solid, once
    cone = math.pi * 0.017 ** 2 * 0.102 / 3.0 * PLA
    assert wrong.mesh.item.mass - hollow.mesh.item.mass == pytest.approx(2.0 * cone, rel=0.01)


@pytest.mark.skipif(not REAL.is_dir(), reason="the real meshes are not here")
@pytest.mark.parametrize("pulled", [6.0, 11.0])
def test_a_real_nose_pulled_off_is_no_groove(tmp_path, pulled):
    """dom_rocket_seated's nose pulled 6, 10, 11 or 13 mm off its payload tube (its 15 mm shoulder still in the
    bore) read whole, STABLE, GO, where 5, 8 and 12 mm read exploded: at 6 and 10 the air outside the joint, least
    at a ridge of the nose's base in 9 of 12 sectors, passed as a groove (a ring on a tapering face); at 11 and 13
    a ridge 0.23 mm off in 4 sectors made the joint read touching. A part pulled off stands apart evenly: most of
    the air outside it, in nearly every sector, is the pull's."""
    from test_mesh_cad_findings import dom_nose_pulled

    rocket = dom_nose_pulled(tmp_path, pulled)
    assert rocket.mesh.info["kind"] == "exploded", rocket.incomplete
    (reason,) = rocket.incomplete
    assert "a part pulled off the next" in reason
    gap = float(reason.split("(")[1].split(" mm of air")[0])     # the pull and the fit's 0.25 mm
    assert pulled <= gap <= pulled + 0.5, reason


def test_two_rockets_end_to_end_are_no_rocket(tmp_path):
    """Two copies nose to tail in one file, the second's nose tip at the first's tail (in its open bore), read as one
    rocket twice as long with "canards?" (two EP-R1s: 815 mm, STABLE 1.72 cal): its outline narrowed to a couple of
    mm across between them, which no rocket's body does. With a gap between them it was exploded; touching, too."""
    one = _rocket("")
    path = tmp_path / "two.stl"
    path.write_bytes(meshing.stl_bytes(np.concatenate([one, one - np.array([0.520, 0.0, 0.0])]) * 1000.0))
    rocket = windtunnel.load(path, units="mm", material="PLA")
    assert rocket.mesh.info["kind"] == "exploded", rocket.incomplete
    assert "the parts meet only near a point on the axis" in rocket.incomplete[0], rocket.incomplete
    assert "at x = 520.0 mm" in rocket.incomplete[0], rocket.incomplete
    assert windtunnel.analyze(rocket).verdict == "incomplete"


def test_two_rockets_side_by_side_with_extras_name_the_mesh(tmp_path, run_cli):
    """Two copies 300 mm apart with --with: "ep_extras.toml: mass[0].position: 120 mm is behind the rocket's aft end
    (at 47.3 mm …)" blamed the extras file, right for the rocket; the mesh has no one axis (without --with: "not a
    body of revolution … two bodies side by side?"), and that is the fault named."""
    one = _rocket("")
    path = tmp_path / "twins.stl"
    path.write_bytes(meshing.stl_bytes(np.concatenate([one, one + np.array([0.0, 0.3, 0.0])]) * 1000.0))
    extras = tmp_path / "extras.toml"
    extras.write_text('units = { length = "mm", mass = "g" }\n[[mass]]\nname = "payload"\nmass = 8\nposition = 300\n')
    code, _, err = run_cli("analyze", path, "--units", "mm", "--material", "PLA", "--with", extras)
    assert code == 2 and f"{path}: not a body of revolution" in err, err
    assert "two bodies side by side?" in err and "so the --with file does not fit it" in err, err
