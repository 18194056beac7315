"""Findings of the second fix round on real CAD exports (r2mesh): an ASCII STL whose words are separated by tabs
or runs of spaces read as "0 facets"; a print with every part solid balanced away from the solid; a nose short of
home quoted the air outside its recessed rim as the gap."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from windtunnel import meshing
from windtunnel.inputs.mesh import read as mesh_read

ROOT = Path(__file__).resolve().parents[1]
REAL = ROOT.parent / "shared" / "reference" / "realmesh"
if not REAL.is_dir():
    REAL = ROOT.parent.parent / "shared" / "reference" / "realmesh"


def _ascii(triangles: np.ndarray, gap: bytes, end: bytes, indent: bytes, upper: bool) -> bytes:
    """``triangles`` as ASCII STL with ``gap`` between every two words, ``end`` line ends, ``indent`` before each
    line, the keywords upper case if ``upper`` (as exporters write them)."""
    def line(*words: str) -> bytes:
        return indent + gap.join((w.upper() if upper and w.isalpha() else w).encode() for w in words) + end
    out = [line("solid", "probe")]
    for tri in triangles:
        out.append(line("facet", "normal", "0", "0", "0"))
        out.append(line("outer", "loop"))
        out += [line("vertex", *(f"{v:.6f}" for v in corner)) for corner in tri]
        out += [line("endloop"), line("endfacet")]
    out.append(line("endsolid", "probe"))
    return b"".join(out)


@pytest.mark.parametrize("gap, end, indent, upper", [
    (b"\t", b"\n", b"", False), (b"  ", b"\r\n", b"  ", False), (b" \t ", b"\n", b"\t", True),
    (b" ", b"\r\n", b"    ", True)])
def test_an_ascii_stl_reads_with_any_whitespace_between_its_words(tmp_path, gap, end, indent, upper):
    """rt_demo written with a tab between "facet" and "normal" was refused: "malformed ASCII STL: 0 facets but
    49152 readable vertex lines" (the facets were counted as the bytes "facet normal"). STL's words are separated
    by any whitespace; the independent number: the same triangles read from a binary STL."""
    tris = meshing.revolve([0.0, 0.0, 0.3, 0.35], [0.0, 0.02, 0.02, 0.0], 24) * 1000.0
    binary = tmp_path / "b.stl"
    binary.write_bytes(meshing.stl_bytes(tris))
    text = tmp_path / "a.stl"
    text.write_bytes(_ascii(tris, gap, end, indent, upper))
    want, _, _ = mesh_read.read(binary)
    got, kind, _ = mesh_read.read(text)
    assert kind == "ASCII STL"
    assert got.shape == want.shape
    assert np.allclose(got, want, atol=1e-5)


@pytest.mark.parametrize("wall", [2.0, 20.0])
def test_a_part_printed_solid_has_the_solid_s_centroid(wall):
    """A shelled cone (mm: 100 long, 10 in radius at its base, a cavity 90 long and 9 in radius inside), every
    wall thinner than two --wall's, prints solid: its walls' mass is its volume, and their centroid the shell's own.
    It was the surface's, scaled to the volume, its base's annulus weighed as w × its area (EP-R1 at --wall 20mm:
    CG 250.7 mm against the solid's 243.2). The independent number: two cones' centroids, a quarter of each one's
    height from its base (the facets scale both cones' volumes alike)."""
    from windtunnel.inputs.mesh import thickness

    tris = meshing.revolve([100.0, 0.0, 0.0, 90.0], [0.0, 10.0, 9.0, 0.0], 48)
    held = thickness.walls(tris, np.zeros(3), wall, np.zeros(len(tris), int)).held
    outer, inner = 10.0 ** 2 * 100.0, 9.0 ** 2 * 90.0
    x = (outer * 100.0 / 4 - inner * 90.0 / 4) / (outer - inner)
    assert held.size == pytest.approx(meshing.signed_volume(tris), rel=1e-9)
    assert held.centroid[0] == pytest.approx(x, abs=0.01)


def test_ep_r1_printed_solid_balances_where_the_solid_does():
    """EP-R1 (every part 0.8-0.9 mm thick) with --wall 20mm --infill 0 is solid PLA's mass, 43.1 g; its CG was
    250.7 mm for the solid's 243.2 (2.79 cal for 3.09), 244.1 at a 1.2 mm wall."""
    import windtunnel

    path = REAL / "epr1_sestava.stl"
    if not path.is_file():
        pytest.skip("realmesh not present")
    solid = windtunnel.load(path, material="PLA").mesh.item
    for wall in ("1.2 mm", "20 mm"):
        printed = windtunnel.load(path, material="PLA", wall=wall, infill=0).mesh.item
        assert printed.mass == pytest.approx(solid.mass, rel=1e-6)
        assert printed.x == pytest.approx(solid.x, abs=1e-5)


def test_a_nose_short_of_home_quotes_the_gap_there(tmp_path):
    """EP-R1's nose 0.3 mm short of home (its fit 0.25 mm, its base's rim recessed outside it) read "exploded … 1.43 mm
    of air", a 1.43 mm pull for a 0.3 mm one: the air outside the recessed rim. The faces inside the outline, 0.25 mm
    apart seated, are 0.55 mm apart: that gap is said beside it."""
    import trimesh
    import windtunnel

    if not (REAL / "epr1_sestava.stl").is_file():
        pytest.skip("realmesh not present")
    parts = trimesh.load(REAL / "epr1_sestava.stl").split(only_watertight=False)
    nose = max(range(len(parts)), key=lambda i: parts[i].bounds[1][2])
    parts[nose].apply_translation([0.0, 0.0, 0.3])
    path = tmp_path / "short.stl"
    trimesh.util.concatenate(list(parts)).export(path)
    rocket = windtunnel.load(path, material="PLA")
    assert rocket.mesh.info["kind"] == "exploded", rocket.incomplete
    (reason,) = rocket.incomplete
    faces = float(reason.split("their faces inside it ")[1].split(" mm apart")[0])
    assert 0.25 + 0.3 - 0.1 <= faces <= 0.25 + 0.3 + 0.1, reason
