"""Findings of the mesh5 round on real meshes exported as other people's tools export them: zero-area "needle"
triangles (two corners the same point) each read as a shell of its own, so a rocket with a few thousand was refused
as "separate shells"; a fin can pushed a few mm too far onto its tube read as pulled off ("exploded"), the air in
its cavity taken for a gap in its socket. And what was checked and is right: a nose pushed into its tube reads whole,
as drawn, its margin off the seated one's by less than the push in calibers; a 3MF of one build item per shell and
a big-endian PLY of doubles with extra properties read as the STL does."""
from __future__ import annotations

import numpy as np
import pytest

import windtunnel
from cadformats import NAMESPACES, QUARTER, _mesh_xml, _transform, indexed, package, shells
from test_mesh_cad_findings import REAL, dom_moved

needs_real = pytest.mark.skipif(not REAL.is_dir(), reason="the real meshes are not here")
DOM = REAL / "dom_rocket_seated.stl"
DOM_DIAMETER = 49.6      # mm: its payload and nose (README), the widest tube the margin's calibers are of


def _published():
    rocket = windtunnel.load(DOM, material="PLA")
    return rocket, windtunnel.analyze(rocket)


def _dom_triangles() -> np.ndarray:
    import trimesh

    return trimesh.load(DOM).triangles.astype(np.float32)


def _same_as_published(path, rel=1e-6):
    rocket, published = windtunnel.load(path, material="PLA"), windtunnel.load(DOM, material="PLA")
    assert rocket.mesh.info["kind"] == "whole" and not rocket.incomplete, rocket.incomplete
    assert rocket.mesh.item.mass == pytest.approx(published.mesh.item.mass, rel=rel)
    assert rocket.mesh.item.x == pytest.approx(published.mesh.item.x, abs=1e-6)
    assert rocket.length == pytest.approx(published.length, abs=1e-6)
    assert windtunnel.analyze(rocket).verdict == windtunnel.analyze(published).verdict
    return rocket


@needs_real
def test_needle_triangles_are_dropped_not_counted_as_shells(tmp_path):
    """dom_rocket_seated with 2,006 of its triangles written again with two corners the same point (as exporters
    leave at poles and seams: no area, no volume) was refused, "1,926 separate shells … more than the 1,000 read".
    Each closes itself (its edges a-b and b-a pair), so dropping them changes nothing: it reads as published."""
    from windtunnel import meshing

    t = _dom_triangles()
    needles = t[np.random.default_rng(2).choice(len(t), 2006, replace=False)].copy()
    needles[:, 2] = needles[:, 1]
    path = tmp_path / "needles.stl"
    path.write_bytes(meshing.stl_bytes(np.concatenate([t, needles])))
    rocket = _same_as_published(path)
    assert any("2,006 triangles with two corners at the same point" in w for w in rocket.warnings), rocket.warnings


@needs_real
@pytest.mark.parametrize("pushed", [3.0, 5.0])
def test_a_real_fin_can_pushed_too_far_onto_its_tube_is_whole(tmp_path, pushed):
    """dom_rocket_seated's fin can pushed 3-5 mm further onto the fuselage (its mate off the other way from a pull)
    read "exploded … 10 mm of air between two shells … hidden in its socket": the tube's end went through the can's
    thin ledge into its cavity. The two share solid all round: read as drawn, the rocket ``pushed`` mm shorter than
    published, its margin off the seated one's by less than the push in calibers, the same verdict."""
    rocket, seated = dom_moved(tmp_path, "fin can", pushed), _published()
    assert rocket.mesh.info["kind"] == "whole" and not rocket.incomplete, rocket.incomplete
    assert rocket.length == pytest.approx(seated[0].length - pushed / 1000.0, abs=2e-5)
    result = windtunnel.analyze(rocket)
    assert abs(result.launch_margin.calibers - seated[1].launch_margin.calibers) < pushed / DOM_DIAMETER
    assert result.verdict == seated[1].verdict


@needs_real
@pytest.mark.parametrize("pushed", [1.0, 3.0, 6.0])
def test_a_real_nose_pushed_into_its_tube_reads_as_drawn_within_the_push(tmp_path, pushed):
    """The nose pushed 1-6 mm into the payload tube (parts overlapping, an assembly's mate off) reads whole: its
    shoulder sits inside the tube anyway, and the length is the drawn one, ``pushed`` mm short; the mass is the
    parts' (overlapping under 0.5 % of the volume: not taken as a union until then); the margin moves by well under
    the push in calibers (3 mm: 3.480 against 3.498 cal seated, 0.06 cal allowed), the verdict not at all."""
    rocket, seated = dom_moved(tmp_path, "nose", -pushed), _published()
    assert rocket.mesh.info["kind"] == "whole" and not rocket.incomplete, rocket.incomplete
    assert rocket.length == pytest.approx(seated[0].length - pushed / 1000.0, abs=2e-5)
    assert rocket.mesh.item.mass == pytest.approx(seated[0].mesh.item.mass, rel=0.006)
    result = windtunnel.analyze(rocket)
    assert abs(result.launch_margin.calibers - seated[1].launch_margin.calibers) < pushed / DOM_DIAMETER
    assert result.verdict == seated[1].verdict


@needs_real
def test_a_3mf_of_one_build_item_per_shell_reads_as_the_stl(tmp_path):
    """Each shell its own object, stored about its own whole-number centre and turned (a quarter, a half turn),
    placed by its own build item's transform, as Cura writes a plate of parts: the rocket the STL is."""
    objects, items = [], []
    for k, part in enumerate(shells(_dom_triangles())):
        vertices, faces = indexed(part)
        shift = np.floor(vertices.astype(np.float64).mean(axis=0))
        spin = [np.eye(3), QUARTER, QUARTER @ QUARTER][k % 3]
        objects.append(f'<object id="{k + 1}" type="model">{_mesh_xml((vertices - shift) @ spin, faces)}</object>')
        items.append(f'<item objectid="{k + 1}" transform="{_transform(spin, shift)}"/>')
    model = (f'<?xml version="1.0" encoding="UTF-8"?>\n<model unit="millimeter" {NAMESPACES}><resources>'
             + "".join(objects) + "</resources><build>" + "".join(items) + "</build></model>")
    path = tmp_path / "items.3mf"
    path.write_bytes(package(model))
    _same_as_published(path)


@needs_real
def test_a_big_endian_ply_of_doubles_with_extra_properties_reads_as_the_stl(tmp_path):
    """Binary big-endian PLY, ``double`` x y z with a float and a uchar after them, ``uint`` indices and an ``int``
    per face after its list, and an empty ``edge`` element: the rocket the STL is."""
    vertices, faces = indexed(_dom_triangles())
    header = ["ply", "format binary_big_endian 1.0", f"element vertex {len(vertices)}", "property double x",
              "property double y", "property double z", "property float quality", "property uchar red",
              f"element face {len(faces)}", "property list uchar uint vertex_indices", "property int flags",
              "element edge 0", "property int vertex1", "property int vertex2", "end_header"]
    vertex = np.zeros(len(vertices), [("p", ">f8", 3), ("q", ">f4"), ("c", "u1")])
    vertex["p"], vertex["q"], vertex["c"] = vertices, 1.5, 7
    face = np.zeros(len(faces), [("n", "u1"), ("i", ">u4", 3), ("flags", ">i4")])
    face["n"], face["i"], face["flags"] = 3, faces, -1
    path = tmp_path / "big.ply"
    path.write_bytes(("\n".join(header) + "\n").encode() + vertex.tobytes() + face.tobytes())
    _same_as_published(path)
