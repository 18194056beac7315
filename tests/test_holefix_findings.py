"""Tester cadx's findings on open meshes: a small hole in a mesh whose shells meet along edges, a stray open piece
beside the rocket, a part declared micron, and a part's report page naming no CLA."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import windtunnel
from windtunnel import meshing
from windtunnel.errors import InputError

ROOT = Path(__file__).resolve().parents[1]
REAL = next((p for p in (ROOT.parent / "shared" / "reference" / "realmesh",
                         ROOT.parents[1] / "shared" / "reference" / "realmesh") if p.is_dir()), None)


def assembly() -> np.ndarray:
    """A nose cone and a tube drawn as two closed shells meeting along the ring at x = 60 mm (a CAD assembly): each
    of the ring's edges is shared by four faces, as rt_demo's fins and body share theirs."""
    nose = meshing.revolve([0.0, 60.0, 60.0], [0.0, 12.5, 0.0], 32)
    tube = meshing.revolve([60.0, 60.0, 300.0, 300.0], [0.0, 12.5, 12.5, 0.0], 32)
    return np.concatenate([nose, tube]).astype(np.float32)


def _on_ring(tris: np.ndarray) -> int:
    """A tube side triangle with an edge on the shared ring (x = 60 mm, r = 12.5 mm)."""
    x, r = tris[:, :, 0], np.hypot(tris[:, :, 1], tris[:, :, 2])
    side = (np.ptp(x, axis=1) > 100) & (np.abs(r - 12.5) < 0.1).all(axis=1)
    return int(np.flatnonzero(side & (np.count_nonzero(x == 60.0, axis=1) == 2))[0])


def _write(path: Path, tris: np.ndarray) -> Path:
    path.write_bytes(meshing.stl_bytes(np.asarray(tris, np.float32)))
    return path


def test_a_hole_beside_an_edge_two_shells_share_is_filled(tmp_path, run_cli):
    """One tube triangle deleted beside the ring the nose and tube share: trimesh's fill saw two of its three edges
    (the third is still used by the other shell) and the mesh was refused as open; and a hole trimesh filled on
    rt_demo was refused by trimesh's watertight test, which no mesh whose shells meet along edges passes. Now
    filled and weighed as the whole mesh is, and `pivot` runs on it."""
    whole = assembly()
    k = _on_ring(whole)
    holed = _write(tmp_path / "hole.stl", np.delete(whole, k, axis=0))
    want = windtunnel.load(_write(tmp_path / "whole.stl", whole), material="PLA")
    got = windtunnel.load(holed, material="PLA")
    assert got.mesh.info["repaired"] is True
    assert any("2 edges had no partner" in w and "filled holes with 1 triangles" in w for w in got.warnings)
    assert got.masses[0].mass == pytest.approx(want.masses[0].mass, rel=1e-9)
    code, out, err = run_cli("pivot", holed, "--material", "PLA")
    assert code == 0 and "the mesh is open" not in out + err, (out, err)


def test_a_zero_area_triangle_closing_a_t_junction_stays_while_a_hole_is_filled(tmp_path):
    """EP-R1 with one triangle deleted: the repair dropped every zero-area triangle before filling, among them the
    one closing a T-junction (all of whose edges are matched), and the mesh stayed open. It stays now; the hole is
    filled and the mass is the whole mesh's."""
    whole = assembly()
    x = whole[:, :, 0]
    k = int(np.flatnonzero((x == 60.0).any(axis=1) & (x == 300.0).any(axis=1))[0])
    a, b, c = whole[k]
    turn = 0 if a[0] != b[0] and (a[1:] == b[1:]).all() else 1 if b[0] != c[0] and (b[1:] == c[1:]).all() else 2
    p1, p2, q = np.roll(whole[k], -turn, axis=0)       # p1 → p2 along the axis, at one y, z
    m = (p1 + p2) / np.float32(2)                     # exactly on the edge: p1, p2 differ in x only
    split = np.array([[p1, m, q], [m, p2, q], [p1, p2, m]], np.float32)   # the last: zero area, closing it
    t_junction = np.concatenate([np.delete(whole, k, axis=0), split])
    want = windtunnel.load(_write(tmp_path / "t.stl", t_junction), material="PLA")
    assert not want.mesh.info["repaired"]
    centre = t_junction.mean(axis=1)
    side = np.flatnonzero(np.ptp(t_junction[:, :, 0], axis=1) > 100)          # the tube's side, across from it
    far = int(side[np.argmax(np.linalg.norm(centre[side] - split.mean(axis=(0, 1)), axis=1))])
    got = windtunnel.load(_write(tmp_path / "t_hole.stl", np.delete(t_junction, far, axis=0)), material="PLA")
    assert got.mesh.info["repaired"] is True
    assert not any("dropped" in w for w in got.warnings), got.warnings
    assert got.masses[0].mass == pytest.approx(want.masses[0].mass, rel=1e-9)


def test_what_is_left_open_is_counted_after_the_repair(tmp_path):
    """A mesh still open after the repair is refused with what is left open then, not the count as read."""
    whole = assembly()
    aft = whole[:, :, 0].min(axis=1) >= 300.0          # the tube's aft cap: a hole of 32 edges
    path = _write(tmp_path / "open.stl", np.delete(whole[~aft], _on_ring(whole[~aft]), axis=0))
    with pytest.raises(InputError) as refused:
        windtunnel.load(path, material="PLA")
    assert "even after repair: 32 edges had no partner" in str(refused.value)     # 34 as read, the small one filled


@pytest.mark.skipif(REAL is None, reason="the real meshes are not here")
def test_rt_demo_with_one_triangle_deleted_is_weighed_as_rt_demo():
    """rt_demo (fins and body sharing edges) with one triangle of 16,384 deleted: refused as open; now filled."""
    from windtunnel.inputs.mesh import read as mesh_read, solid

    tris, _, _ = mesh_read.read(REAL / "rt_demo.stl")
    fixed, closed, notes, left = solid.repair(np.delete(tris, 5000, axis=0))
    assert closed and left == "" and notes == ["filled holes with 1 triangles"]
    assert solid.volume_integrals(fixed, np.zeros(3)).size == \
        pytest.approx(solid.volume_integrals(tris, np.zeros(3)).size, rel=1e-6)


@pytest.mark.parametrize("where,said", [((150.0, 1000.0, 0.0), "1 mm across at 150 mm from the nose tip, 98"),
                                        ((-80.0, 0.0, 0.0), "1 mm across 80 mm ahead of the nose tip, 80 mm")])
def test_a_stray_open_triangle_is_named_as_one_whatever_the_options(tmp_path, where, said):
    """A lone triangle beside the rocket or ahead of it: with --material the mesh was refused as open ('close it in
    CAD': there is no hole in the rocket), with --mass named a separate part 'weighed into it', and where the repair
    filled it into a flat pancake, an exploded part. One answer now, whatever the options: named as a stray open
    piece, with where it lies, and the rest read and weighed as the closed solid it is."""
    whole = assembly()
    lone = np.asarray(where, np.float32) + np.array([[0, 0, 0], [0, 1, 0], [0, 0, 1]], np.float32)
    path = _write(tmp_path / "stray.stl", np.concatenate([whole, lone[None]]))
    alone = _write(tmp_path / "whole.stl", whole)
    for options in ({"material": "PLA"}, {"mass": "60 g"}, {"wall": "1 mm", "material": "PLA"}, {}):
        want, got = windtunnel.load(alone, units="mm", **options), windtunnel.load(path, units="mm", **options)
        assert got.incomplete[:-1] == want.incomplete, options
        assert got.incomplete[-1].startswith("a stray open piece lies apart from the rocket (1 triangle, ")
        assert said in got.incomplete[-1], got.incomplete[-1]
        assert got.mesh.info["volume"] == pytest.approx(want.mesh.info["volume"], rel=1e-9)
        assert got.length == pytest.approx(want.length)
        assert got.masses[0].mass == pytest.approx(want.masses[0].mass, rel=1e-9)
        assert got.masses[0].x == pytest.approx(want.masses[0].x, rel=1e-9)


def _nose_3mf(tmp_path: Path, name: str, unit: str, factor: float = 1.0) -> Path:
    """A nose cone alone (87 mm long, 25 mm across, its shoulder 10 mm) as a 3MF declaring ``unit``, its numbers
    the millimetres times ``factor``."""
    import io
    import sys
    import zipfile
    sys.path.insert(0, str(Path(__file__).parent))
    import cadformats

    nose = meshing.revolve([0.0, 77.0, 77.0, 87.0, 87.0], [0.0, 12.5, 11.8, 11.8, 0.0], 48)
    path = tmp_path / name
    data = cadformats.threemf((nose * factor).astype(np.float32))
    with zipfile.ZipFile(io.BytesIO(data)) as z, zipfile.ZipFile(path, "w") as out:
        for member in z.namelist():
            out.writestr(member, z.read(member).replace(b'unit="millimeter"', f'unit="{unit}"'.encode()))
    return path


def test_a_part_declared_micron_holding_millimetres_is_questioned_as_one_declared_inch_is(tmp_path, run_cli):
    """A nose cone's millimetre numbers declared micron read as 87 µm long with only 'units: micron, as the file
    declares', and --json said "units_declared": "mm"; one declared inch or cm is questioned. Now the same: the
    declaration, the length it gives and the reading its size fits lead the reasons, and the JSON says "um"."""
    import json

    micron = _nose_3mf(tmp_path, "micron.3mf", "micron")
    rocket = windtunnel.load(micron, material="PLA")
    assert rocket.incomplete[0].startswith('read in the unit the file declares (unit="micron"), the nose cone is '
                                           "8.7e-05 m long, but its size reads as mm (0.087 m) or cm (0.87 m): "
                                           "check the units (--units mm?); read so, a nose cone alone"), rocket.incomplete
    assert any(w.startswith('units: micron, as the file declares (unit="micron"); read so, the nose cone is 8.7e-05 '
                            "m long, but its size reads as mm (0.087 m)") for w in rocket.warnings), rocket.warnings
    code, out, _ = run_cli("analyze", micron, "--material", "PLA", "--json")
    assert json.loads(out)["mesh"]["units_declared"] == "um"
    inch = windtunnel.load(_nose_3mf(tmp_path, "inch.3mf", "inch"), material="PLA")
    assert inch.incomplete[0].startswith('read in the unit the file declares (unit="inch"), the nose cone is 2.21 m')
    # micron numbers declared micron: no question, the units note as before
    right = windtunnel.load(_nose_3mf(tmp_path, "right.3mf", "micron", 1000.0), material="PLA")
    assert "units: micron, as the file declares (read in mm, ÷ 1000)" in right.warnings
    assert right.incomplete[0].startswith("a nose cone alone"), right.incomplete
    assert right.length == pytest.approx(0.087, rel=1e-3)


def test_a_part_alones_report_names_no_cla_roll_where_none_is_marked(tmp_path, run_cli):
    """A fin can alone (c18_mala_raketka1 as cadx found it): page 1 said "No CG, CP or centre of lateral area
    marked", then captioned "CLA: centre of lateral area …, taken at the roll angle that puts it furthest forward
    (0°)". No CLA is marked, so none is captioned; a whole rocket's still is."""
    import math

    import trimesh
    from pypdf import PdfReader

    parts = [meshing.revolve([0.0, 0.0, 150.0, 150.0], [0.0, 12.5, 12.5, 0.0], 48)]
    for k in range(3):      # three fins standing into the tube
        fin = trimesh.creation.box([40.0, 30.0, 2.0])
        fin.apply_translation([130.0, 27.4, 0.0])
        fin.apply_transform(trimesh.transformations.rotation_matrix(2 * math.pi * k / 3, [1, 0, 0]))
        parts.append(fin.triangles)
    can = _write(tmp_path / "can.stl", np.concatenate(parts))
    pages = {}
    for name, path in (("can", can), ("alpha", ROOT / "examples" / "alpha.toml")):
        code, _, err = run_cli("report", path, "--material", "PLA", "-o", tmp_path / f"{name}.pdf") \
            if name == "can" else run_cli("report", path, "-o", tmp_path / f"{name}.pdf")
        assert code == 0, err
        read = PdfReader(tmp_path / f"{name}.pdf").pages        # Alpha's side view: page 1 or 2, where it has room
        pages[name] = " ".join(" ".join(p.extract_text() for p in (read[:1] if name == "can" else read[:2])).split())
    assert "No CG, CP or centre of lateral area marked" in pages["can"]
    assert "printed at 100 % (the mesh's own outline)." in pages["can"]
    assert "CLA: centre of lateral area" not in pages["can"] and "roll angle" not in pages["can"]
    cla = "CLA: centre of lateral area (the memo's cardboard cutout), of this outline: the roll angle"
    assert cla in pages["alpha"]
