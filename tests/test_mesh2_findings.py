"""Meshes as hobbyists export them from CAD beyond a bare rocket (helper "mesh2"): a display stand left under the
tail, a 3MF whose objects break the specification's rules. Each checked against the rocket without the extra."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import windtunnel
from windtunnel import meshing

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
REAL = next((p for p in (ROOT.parent / "shared" / "reference" / "realmesh",
                         ROOT.parents[1] / "shared" / "reference" / "realmesh") if p.is_dir()), None)


def _stl(path: Path, tris_m: np.ndarray) -> Path:
    path.write_bytes(meshing.stl_bytes(tris_m * 1000.0))     # in mm, as CAD tools write
    return path


def _with_tail(design, x: list[float], r: list[float]) -> np.ndarray:
    """The design's mesh and a closed outline (x from the design's aft end, r), revolved about the axis."""
    return np.concatenate([meshing.rocket_mesh(design),
                           meshing.revolve(np.asarray(x) + design.length, r, 32, closed=True)])


@pytest.mark.parametrize("pedestal", [(0.013, 0.025), (0.020, 0.020)])
def test_a_display_pedestal_under_the_tail_is_named_not_read_as_a_flare(tmp_path, monkeypatch, pedestal):
    """EP-R1 on a ring-shaped display base (50 mm across, 13 mm tall, its bore open for the motor) read as a flare:
    diameter 45.7 mm, CP 347.5 mm for 320.5, and its NO-GO at 0.86 cal a GO at 1.06. Too thick for a brim's end
    plate (over 3 % of the length), it steps out across a face to wider than the whole body: a stand, incomplete
    and named. The Alpha here on a 13 × 50 mm and a 20 × 40 mm ring."""
    monkeypatch.setattr(meshing, "_ring_radius", lambda r, n: r)   # the ring's corners on its circle, as CAD's
    design = windtunnel.load(EXAMPLES / "alpha.toml")
    tall, outer = pedestal
    ring = _with_tail(design, [0.0, 0.0, tall, tall], [0.0095, outer, outer, 0.0095])
    mesh = windtunnel.load(_stl(tmp_path / "stand.stl", ring), units="mm", material="PLA")
    assert mesh.mesh.info["part"] == "tail base"
    assert mesh.incomplete and f"a part {2 * outer * 1000:.1f} mm across" in mesh.incomplete[0]
    assert "a stand or display base?" in mesh.incomplete[0]
    assert windtunnel.analyze(mesh).verdict == "incomplete"


@pytest.mark.parametrize("tail", ["flare", "tube"])
def test_a_gradual_flare_or_a_long_wider_tail_tube_stays_a_rocket(tmp_path, tail):
    """What the pedestal rule must not take: a flare widening gradually behind the fins (Barrowman's transition,
    8.5° half-angle), and a tail stepping out to a tube longer than it is wide (a booster's)."""
    design = windtunnel.load(EXAMPLES / "alpha.toml")
    r = max(max(s.r_fore, s.r_aft) for s in design.body)
    tris = (_with_tail(design, [0.0, 0.0, 0.04, 0.04], [0.0095, r, 1.6 * r, 0.0095]) if tail == "flare" else
            _with_tail(design, [0.0, 0.0, 0.001, 0.07, 0.07], [0.0095, r, 1.3 * r, 1.3 * r, 0.0095]))
    mesh = windtunnel.load(_stl(tmp_path / f"{tail}.stl", tris), units="mm", material="PLA")
    assert mesh.mesh.info["part"] == "rocket" and not mesh.incomplete


def test_two_plates_of_a_3mf_are_not_blamed_on_its_declared_unit(tmp_path):
    """A 3MF in inch holding EP-R1 twice, 300 mm apart (a second plate's copy, as Bambu Studio lays plates
    side by side): its axis, taken across the two, is no rocket's, yet its length along it led the reason, "read in
    the unit the file declares (unit="inch"), the part is 0.0719 m long, but its size reads as mm … (--units
    mm?)". The inch is right; the two bodies side by side are what is wrong, and that alone is said."""
    import cadformats
    from windtunnel.inputs.mesh import read

    if REAL is None:
        pytest.skip("the real meshes (shared/reference/realmesh) are not beside the checkout")
    ep = read.read(REAL / "epr1_sestava.stl")[0]      # mm, z-up
    twice = np.concatenate([ep, ep + np.float32([300.0, 0.0, 0.0])])
    path = tmp_path / "plates.3mf"
    path.write_bytes(cadformats.threemf(twice, "inch", drawn_in="millimeter"))
    mesh = windtunnel.load(path, material="PLA")
    assert mesh.mesh.info["part"] == "not round"
    assert mesh.incomplete[0].startswith("not a body of revolution")
    assert not any("check the units" in w for w in mesh.warnings)


def test_a_mount_closed_by_a_solid_part_reads_closed_not_a_residue_bore():
    """EP-R1 on a solid pedestal: "The C6 is 18 mm wide, the mesh's motor mount only 5.851e-05 mm: it does not fit"
    (the face closing the mount, between two of the bore's stations and a hair off square, read as a wall at the
    axis). A 70 mm mount tube plugged solid over its aft 20 mm: solid on its axis at the plug's face, no bore."""
    import trimesh
    from trimesh.creation import annulus, cylinder
    from windtunnel.inputs.mesh import bore
    tube = annulus(0.0092, 0.0125, 0.07, sections=48)
    plug = cylinder(radius=0.0092, height=0.02, sections=48)
    plug.apply_translation([0, 0, 0.025])
    plug.apply_transform(trimesh.transformations.rotation_matrix(1e-4, [1, 0, 0], [0, 0, 0.015]))
    t = np.asarray(trimesh.util.concatenate([tube, plug]).triangles)[:, :, [2, 0, 1]]   # its axis along x
    t[:, :, 0] += 0.035
    seen = bore.motor_bore(t, 0.0, 0.07, "tube")
    assert seen.diameter is None and seen.why == "solid", seen
    assert seen.solid_at == pytest.approx(0.05, abs=1e-4)
    open_ = bore.motor_bore(np.asarray(tube.triangles)[:, :, [2, 0, 1]] + [0.035, 0, 0], 0.0, 0.07, "tube")
    assert open_.diameter == pytest.approx(0.0184, abs=1e-4)
