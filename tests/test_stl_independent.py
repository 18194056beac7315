"""A mesh made independently of our exporter (trimesh primitives, as a CAD user might assemble them):
z-up with the nose at +z, nose, tube and three fins as separate overlapping shells, fins buried 1 mm
into the tube. Its analysis must agree with the same rocket written as a design file."""
import math

import pytest

import windtunnel
from windtunnel.inputs.design import from_dict

R, NOSE, TUBE, CHORD, SPAN, T = 12.0, 70.0, 200.0, 50.0, 40.0, 2.0   # mm


@pytest.fixture(scope="module")
def mesh_path(tmp_path_factory):
    trimesh = pytest.importorskip("trimesh")
    tube = trimesh.creation.cylinder(radius=R, height=TUBE, sections=96)        # z from −100 to 100
    nose = trimesh.creation.cone(radius=R, height=NOSE, sections=96)            # base at z = 0
    nose.apply_translation([0, 0, TUBE / 2])
    parts = [tube, nose]
    for k in range(3):
        fin = trimesh.creation.box(extents=[SPAN + 1, T, CHORD])                # 1 mm buried in the tube
        fin.apply_translation([R + SPAN / 2 - 0.5, 0, -TUBE / 2 + CHORD / 2])
        fin.apply_transform(trimesh.transformations.rotation_matrix(2 * math.pi * k / 3, [0, 0, 1]))
        parts.append(fin)
    path = tmp_path_factory.mktemp("indep") / "assembled.stl"
    trimesh.util.concatenate(parts).export(path)
    return path


def test_independent_mesh_agrees_with_its_design(mesh_path):
    design = from_dict({"units": {"length": "mm"}, "component": [
        {"kind": "nose", "shape": "conical", "length": NOSE, "diameter": 2 * R, "density": 1000},
        {"kind": "body", "length": TUBE, "diameter": 2 * R, "thickness": R, "density": 1000}],
        "fins": [{"count": 3, "root_chord": CHORD, "tip_chord": CHORD, "span": SPAN, "sweep": 0,
                  "thickness": T, "density": 1000}]})
    expected = windtunnel.analyze(design)
    rocket = windtunnel.load(mesh_path, density=1000)
    got = windtunnel.analyze(rocket)
    length = design.length
    assert rocket.length == pytest.approx(length, rel=1e-4)
    assert [f.count for f in rocket.fins] == [3]
    assert got.aero.cp == pytest.approx(expected.aero.cp, abs=0.005 * length)
    # the buried 1 mm of each fin is counted twice by separate shells: a bounded, stated error
    assert got.launch.cg == pytest.approx(expected.launch.cg, abs=0.005 * length)
    assert got.lateral.centroid == pytest.approx(expected.lateral.centroid, abs=0.005 * length)
    assert any("assumed mm" in w for w in got.warnings)


def test_3mf_reads_like_the_stl(tmp_path):
    """A 3MF (zipped XML, as slicers write) of a bundled mesh gives the same analysis as its STL."""
    trimesh = pytest.importorskip("trimesh")
    from conftest import ROOT
    stl = ROOT / "meshes" / "alpha.stl"
    path = tmp_path / "alpha.3mf"
    trimesh.load(stl).export(path)
    a, b = windtunnel.analyze(windtunnel.load(stl)), windtunnel.analyze(windtunnel.load(path))
    assert b.aero.cp == pytest.approx(a.aero.cp, rel=1e-6)
    assert b.launch.cg == pytest.approx(a.launch.cg, rel=1e-6)
    assert b.lateral.centroid == pytest.approx(a.lateral.centroid, rel=1e-6)
