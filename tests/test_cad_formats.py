"""The real meshes re-exported as CAD tools, scanners and slicers write OBJ, PLY and 3MF (``cadformats``):
each reading gives back the STL's own triangles, and ``analyze --json`` the STL's answers (1e-6), whatever
the objects, groups, polygons, negative indices, normals, colours, units, transforms and thumbnails around
them; ``report`` runs on each; a malformed file is one line and exit code 2.
"""
from __future__ import annotations

import io
import json
import re
import struct
import zipfile
from pathlib import Path

import numpy as np
import pytest

import cadformats
from test_realmesh import REAL, needs_real

pytestmark = needs_real

# Whole rockets and parts, Z-up and Y-up, mm and cm, STL and 3MF, one to 7 shells (the smaller ones, so
# the suite stays fast), each with the unit it was drawn in (3MF's name).
MESHES = {"rt_demo.stl": "millimeter", "c18_mala_raketka1.stl": "millimeter", "dom_rocket_seated.stl": "millimeter",
          "sv_engine-mount.3mf": "millimeter", "jorvik_rocket_assembled.stl": "centimeter"}
OPTION = {"millimeter": "mm", "centimeter": "cm"}    # --units, for a file that declares none (as the README says)
# name: (suffix, writer of the triangles in the unit drawn in, how the file's triangles relate to the STL's)
FORMATS = {
    "obj": (".obj", lambda t, unit: cadformats.obj(t), "same"),
    "obj_y_up": (".obj", lambda t, unit: cadformats.obj(cadformats.y_up(t)), "y_up"),
    "ply_binary": (".ply", lambda t, unit: cadformats.ply(t, binary=True), "same"),
    "ply_ascii_y_up": (".ply", lambda t, unit: cadformats.ply(cadformats.y_up(t), binary=False), "y_up"),
    "3mf_slicer": (".3mf", lambda t, unit: cadformats.threemf(t, unit, cadformats.QUARTER, drawn_in=unit), "same"),
    "3mf_parts_inch": (".3mf", lambda t, unit: cadformats.threemf(t, "inch", split=True, drawn_in=unit), "inch"),
}
# What must agree: the margins and what they are made of, the fins, the verdict.
COMPARED = ("length", "reference_diameter", "cn_alpha", "cp", "cp_high_alpha", "verdict", "ready",
            "lateral_area.area", "lateral_area.centroid", "launch.mass", "launch.cg", "launch.margin_cal",
            "burnout.cg", "burnout.margin_cal", "mesh.kind", "mesh.part", "mesh.volume", "fins")

_triangles: dict[str, np.ndarray] = {}
_json: dict[tuple, dict] = {}


def triangles(mesh: str) -> np.ndarray:
    from windtunnel.inputs.mesh import read
    if mesh not in _triangles:
        _triangles[mesh] = read.read(REAL / mesh)[0]
    return _triangles[mesh]


def shuffled(tris: np.ndarray) -> np.ndarray:
    return tris[np.random.default_rng(7).permutation(len(tris))]


# Binary STLs of the same triangles turned Y-up, or in another order.
STLS = {"stl_y_up": cadformats.y_up, "stl_shuffled": shuffled}


@pytest.fixture(scope="session")
def exported(tmp_path_factory):
    """The file of (mesh, format in ``FORMATS`` or ``STLS``), written once per session on first use."""
    from windtunnel import meshing
    folder = tmp_path_factory.mktemp("cadformats")
    made: dict[tuple[str, str], Path] = {}

    def get(mesh: str, fmt: str) -> Path:
        if (mesh, fmt) not in made:
            tris = triangles(mesh)
            suffix = FORMATS[fmt][0] if fmt in FORMATS else ".stl"
            path = folder / f"{Path(mesh).stem}_{fmt}{suffix}"
            path.write_bytes(FORMATS[fmt][1](tris, MESHES.get(mesh, "millimeter")) if fmt in FORMATS
                             else meshing.stl_bytes(STLS[fmt](tris)))
            made[mesh, fmt] = path
        return made[mesh, fmt]
    return get


def analysed(run_cli, path: Path, mesh: str) -> dict:
    """``analyze --json`` of ``path`` (once), with ``--units`` when the file does not say its unit."""
    options = () if path.suffix == ".3mf" else ("--units", OPTION[MESHES[mesh]])
    if (path, options) not in _json:
        # one solid material, so the margins (not only a bare mesh's "incomplete") are compared
        code, out, err = run_cli("analyze", path, "--json", "--material", "PLA", *options)
        assert code == 0, err
        _json[path, options] = json.loads(out)
    return _json[path, options]


def compared(data: dict) -> dict:
    """The ``COMPARED`` values of an ``analyze --json`` answer (the fins as their counts and spans)."""
    out = {}
    for key in COMPARED:
        if key == "fins":
            out[key] = [(c["count"], c["span"], c["root_chord"]) for c in data["components"] if c["kind"] == "fins"]
            continue
        value = data
        for part in key.split("."):
            value = value[part]
        out[key] = value
    return out


def agree(got: dict, want: dict, rel: float) -> None:
    for key, value in want.items():
        if key == "fins":
            assert [c for c, _, _ in got[key]] == [c for c, _, _ in value], key
            np.testing.assert_allclose(np.array(got[key])[:, 1:], np.array(value)[:, 1:], rtol=rel, err_msg=key)
        elif isinstance(value, float):
            assert got[key] == pytest.approx(value, rel=rel, abs=1e-12), key
        else:
            assert got[key] == value, key


def rotations(tris: np.ndarray) -> np.ndarray:
    """Every triangle in its 3 rotations (same winding) as rows, sorted: equal arrays ⇔ the same triangles."""
    rows = np.concatenate([np.roll(tris, k, axis=1) for k in range(3)]).reshape(-1, 9).astype(np.float64)
    return rows[np.lexsort(rows.T[::-1])]


@pytest.mark.parametrize("fmt", FORMATS)
@pytest.mark.parametrize("mesh", MESHES)
def test_reading_gives_the_stl_triangles(exported, mesh, fmt):
    from windtunnel.inputs.mesh import read
    got, name, _ = read.read(exported(mesh, fmt))
    relation = FORMATS[fmt][2]
    want = triangles(mesh)
    if relation == "y_up":
        want = cadformats.y_up(want)
    if relation == "inch":       # stored ÷ the inch (rounded), read in inches: back within rounding
        from scipy.spatial import cKDTree
        assert len(got) == len(want)
        inch = cadformats.UNIT_SCALE["inch"] / cadformats.UNIT_SCALE[MESHES[mesh]]
        distance, _ = cKDTree(rotations(want)).query(got.reshape(-1, 9).astype(np.float64) * inch)
        assert distance.max() < 1e-6 * np.abs(want).max()
    else:
        assert np.array_equal(rotations(got), rotations(want))
    assert name == {".obj": "OBJ", ".ply": "PLY", ".3mf": "3MF (via trimesh)"}[FORMATS[fmt][0]]


@pytest.mark.parametrize("fmt", FORMATS)
@pytest.mark.parametrize("mesh", MESHES)
def test_analyze_agrees_with_the_stl(run_cli, exported, mesh, fmt):
    """The same triangles give the same answers. A Y-up file is compared with the Y-up STL: turning a mesh
    moves the roll grid of the recognition's sections against it (answers within ~1e-4, the recognition's own
    resolution, not the format's); the axis found is the turned one."""
    relation = FORMATS[fmt][2]
    reference = exported(mesh, "stl_y_up") if relation == "y_up" else REAL / mesh
    want, got = analysed(run_cli, reference, mesh), analysed(run_cli, exported(mesh, fmt), mesh)
    # inch: every coordinate rounded to float32 once more (2⁻²⁴ relative) moves the answers by < 6e-7.
    agree(compared(got), compared(want), rel=1e-6)
    if relation == "y_up":      # the axis the rocket's own axis went to: z → y (and Fusion's y → z)
        original = analysed(run_cli, REAL / mesh, mesh)["mesh"]["axis"]
        assert got["mesh"]["axis"] == {"x": "x", "y": "z", "z": "y"}[original]
    if FORMATS[fmt][0] == ".3mf":      # read from the root part, whichever part holds the mesh
        assert got["mesh"]["units_declared"] == ("in" if relation == "inch" else OPTION[MESHES[mesh]])
        assert got["mesh"]["units_inferred"] is False
    # (a note's lengths are in the file's own unit: an inch file's in inches, the STL's in its own)
    lengths = re.compile(r"\d[\d.,]* (?:in|mm|cm|m)\b")
    same = {lengths.sub("L", w) for w in want["warnings"]}
    assert not [w for w in got["warnings"] if "unit" not in w and lengths.sub("L", w) not in same]


@pytest.mark.parametrize("mesh", MESHES)
def test_the_order_of_the_triangles_does_not_matter(run_cli, exported, mesh):
    """Readers list triangles in their own order (by object, by polygon size): the answers must not move.
    (The fins' outline once depended on where shapely's ring started: 1e-5 on the CN_α of sv_engine-mount.)"""
    agree(compared(analysed(run_cli, exported(mesh, "stl_shuffled"), mesh)),
          compared(analysed(run_cli, REAL / mesh, mesh)), rel=1e-9)


@pytest.mark.parametrize("unit,name", [("micron", "um"), ("centimeter", "cm"), ("meter", "m"), ("foot", "ft")])
def test_every_3mf_unit_is_read(run_cli, tmp_path, unit, name):
    """The fin can in each of 3MF's units (core specification §3.4) is the same fin can (micron read in mm; its
    "units_declared" the file's micron, "um", not the mm it is read in)."""
    mesh = "c18_mala_raketka1.stl"
    path = tmp_path / f"can_{unit}.3mf"
    path.write_bytes(cadformats.threemf(triangles(mesh), unit))
    got = analysed(run_cli, path, mesh)
    assert got["mesh"]["units_declared"] == name
    said = [w for w in got["warnings"] if "as the file declares" in w]   # the file's own word, not the mm read
    assert said == [f"units: {unit if unit == 'micron' else name}, as the file declares"
                    + (" (read in mm, ÷ 1000)" if unit == "micron" else "")], got["warnings"]
    agree(compared(got), compared(analysed(run_cli, REAL / mesh, mesh)), rel=1e-6)


@pytest.mark.parametrize("fmt", FORMATS)
def test_report_runs(run_cli, exported, tmp_path, fmt):
    from pypdf import PdfReader
    out = tmp_path / "r.pdf"
    code, _, err = run_cli("report", exported("rt_demo.stl", fmt), "-o", out)
    assert code == 0, err
    assert len(PdfReader(out).pages) >= 2


# --- what the fixture's files cannot show: concave polygons ---------------------------------------------

def l_prism() -> tuple[np.ndarray, list[list[int]]]:
    """An L-shaped prism, 5 deep: a 2 × 2 square less a 1 × 1 corner (vertices, faces). Each L face starts at
    the corner (0, 2), which does not see the corner (2, 1): a fan from it would cut across the missing
    square (the signed areas, and so the volume, would still add up; the surface would not)."""
    outline = np.array([[0, 2], [0, 0], [2, 0], [2, 1], [1, 1], [1, 2]], float)      # counter-clockwise
    vertices = np.concatenate([np.c_[outline, np.zeros(6)], np.c_[outline, np.full(6, 5.0)]])
    bottom, top = [0, 5, 4, 3, 2, 1], list(range(6, 12))
    sides = [[i, (i + 1) % 6, (i + 1) % 6 + 6, i + 6] for i in range(6)]
    return vertices, [bottom, top] + sides


@pytest.mark.parametrize("suffix", [".obj", ".ply"])
def test_concave_polygons_are_cut_inside_their_outline(tmp_path, suffix):
    from windtunnel.inputs.mesh import read
    from windtunnel.meshing import signed_volume
    vertices, faces = l_prism()
    path = tmp_path / f"l{suffix}"
    if suffix == ".obj":
        path.write_text("".join(f"v {x} {y} {z}\n" for x, y, z in vertices) +
                        "".join("f " + " ".join(str(i + 1) for i in f) + "\n" for f in faces))
    else:
        head = (f"ply\nformat binary_little_endian 1.0\nelement vertex {len(vertices)}\nproperty double x\n"
                f"property double y\nproperty double z\nelement face {len(faces)}\n"
                "property list uchar int vertex_index\nend_header\n").encode()
        path.write_bytes(head + vertices.astype("<f8").tobytes() +
                         b"".join(struct.pack(f"<B{len(f)}i", len(f), *f) for f in faces))
    tris = read.read(path)[0].astype(np.float64)
    normal = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    caps = np.abs(normal[:, 2]) > 0
    assert len(tris) == 2 * 4 + 6 * 2                       # each L in 4 triangles, each side in 2
    assert np.all(normal[caps, 2] * np.where(tris[caps, 0, 2] > 0, 1, -1) > 0)   # none turned over
    area = 0.5 * np.linalg.norm(normal, axis=1).sum()
    assert area == pytest.approx(2 * 3 + 8 * 5, rel=1e-12)  # the two Ls (3 each), the sides (perimeter 8 × 5)
    assert signed_volume(tris) == pytest.approx(3 * 5, rel=1e-12)


# --- malformed files -------------------------------------------------------------------------------------

def refused(result, name: str, *fragments: str) -> str:
    code, _, err = result
    assert code == 2, err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    assert err.startswith("windtunnel: error:") and name in err, err
    for fragment in fragments:
        assert fragment in err, err
    return err


def small_obj() -> str:
    return cadformats.obj(triangles("c18_mala_raketka1.stl")).decode()


def rezipped(data: bytes, change) -> bytes:
    with zipfile.ZipFile(io.BytesIO(data)) as z:
        members = {n: z.read(n) for n in z.namelist()}
    change(members)
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as z:
        for name, content in members.items():
            z.writestr(name, content)
    return buffer.getvalue()


def broken_xml(members):
    members["3D/3dmodel.model"] = members["3D/3dmodel.model"][:-40]


def undefined(members):
    members["3D/3dmodel.model"] = members["3D/3dmodel.model"].replace(b'<component objectid="2"',
                                                                      b'<component objectid="77"')


def six_numbers(members):
    members["3D/3dmodel.model"] = re.sub(rb'(<item [^>]*transform=")[^"]*', rb"\g<1>1 0 0 0 1 0",
                                         members["3D/3dmodel.model"])


def built_missing(members):
    members["3D/3dmodel.model"] = re.sub(rb'<item objectid="\d+"', b'<item objectid="77"', members["3D/3dmodel.model"])


def id_twice(members):
    """The assembly object given its first part's id (as a hand-merged file may): trimesh kept one of the two."""
    model = members["3D/3dmodel.model"]
    whole = re.search(rb'<object id="(\d+)" type="model"><components>', model).group(1)
    members["3D/3dmodel.model"] = model.replace(b'<object id="' + whole + b'" type="model"><components>',
                                                b'<object id="1" type="model"><components>').replace(
        b'<item objectid="' + whole + b'"', b'<item objectid="1"')


def self_containing(members):
    """The assembly object naming itself among its components: trimesh walked the cycle (with 21,416 objects,
    out of memory)."""
    model = members["3D/3dmodel.model"]
    whole = re.search(rb'<object id="(\d+)" type="model"><components>', model).group(1)
    members["3D/3dmodel.model"] = model.replace(b"</components>",
                                                b'<component objectid="' + whole + b'"/></components>')


def declared(unit: bytes):
    def change(members):
        members["3D/3dmodel.model"] = members["3D/3dmodel.model"].replace(b'unit="millimeter"', b'unit="' + unit + b'"')
    return change


def bomb(members):
    members["Metadata/thumbnail.png"] = b"\0" * (16 << 20)        # past the cap the test sets (8 MB)


@pytest.mark.parametrize("name,make,fragments", [
    ("truncated.ply", lambda: cadformats.ply(triangles("c18_mala_raketka1.stl"), True)[:-1000],
     ("face", "truncated")),
    ("short_vertices.ply", lambda: cadformats.ply(triangles("c18_mala_raketka1.stl"), True)[:600],
     ("vertex", "truncated")),
    ("far.obj", lambda: (small_obj() + "f 1 2 99999\n").encode(), ("vertex 99999", "only")),
    ("behind.obj", lambda: ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n" + small_obj()).encode(),
     ("line 4", "-4", "3 vertices read so far")),
    ("zero.obj", lambda: ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n").encode(), ("line 4", "vertex 0")),
    ("nan.obj", lambda: small_obj().replace("\nv ", "\nv nan ", 1).encode(), ("NaN",)),
    ("words.obj", lambda: small_obj().replace("\nv ", "\nv x y z\nv ", 1).encode(), ("'x'", "not a number")),
    # a word Python's float reads but numpy does not: refused by numpy's rule, not a traceback
    ("underscore.obj", lambda: small_obj().replace("\nv ", "\nv 1_0 0 0\nv ", 1).encode(), ("'1_0'", "not a number")),
    ("garbage.obj", lambda: bytes(range(256)) * 40, ("not an OBJ line",)),
    ("header.ply", lambda: b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float32x x\nend_header\n",
     ("header line 4",)),
    ("broken.3mf", lambda: rezipped(cadformats.threemf(triangles("c18_mala_raketka1.stl")), broken_xml),
     ("3D/3dmodel.model", "not well-formed XML")),
    ("undefined.3mf", lambda: rezipped(cadformats.threemf(triangles("c18_mala_raketka1.stl")), undefined),
     ("does not hold", "missing")),
    # 3MF's own rules (core specification), each named: not a Python exception's text
    ("six.3mf", lambda: rezipped(cadformats.threemf(triangles("c18_mala_raketka1.stl")), six_numbers),
     ("build item 1's transform", "has 6 numbers, a 3MF transform has 12")),
    ("twice.3mf", lambda: rezipped(cadformats.threemf(triangles("c18_mala_raketka1.stl")), id_twice),
     ("object 1", "is defined 2 times", "unique")),
    ("cycle.3mf", lambda: rezipped(cadformats.threemf(triangles("c18_mala_raketka1.stl")), self_containing),
     ("contains itself through its components", "→")),
    ("no_model.3mf", lambda: rezipped(cadformats.threemf(triangles("c18_mala_raketka1.stl")),
                                      lambda m: m.pop("3D/3dmodel.model")), ("holds no 3D model part",)),
    ("rels.3mf", lambda: rezipped(cadformats.threemf(triangles("c18_mala_raketka1.stl")), lambda m: m.update(
        {"_rels/.rels": m["_rels/.rels"].replace(b"/3D/3dmodel.model", b"/3D/Gone.model")})),
     ("_rels/.rels", "names 3D/Gone.model as the 3D model, but the package holds no such part")),
    ("built_missing.3mf", lambda: rezipped(cadformats.threemf(triangles("c18_mala_raketka1.stl")), built_missing),
     ("build item 1", "names object '77', which the 3MF file does not define")),
    ("no_items.3mf", lambda: rezipped(cadformats.threemf(triangles("c18_mala_raketka1.stl")), lambda m: m.update(
        {"3D/3dmodel.model": re.sub(rb"<item [^>]*/>", b"", m["3D/3dmodel.model"])})), ("build", "has no items")),
    ("furlong.3mf", lambda: rezipped(cadformats.threemf(triangles("c18_mala_raketka1.stl")), declared(b"furlong")),
     ("unit", "'furlong' is not a 3MF unit", "micron, millimeter, centimeter, inch, foot, meter", "--units")),
    # (not a zip at all was a BadZipFile traceback, "internal error", exit 3)
    ("text.3mf", lambda: b"hello\n", ("is not a 3MF package", "zip archive", "export it again as 3MF")),
    ("noise.3mf", lambda: bytes(range(256)) * 4, ("is not a 3MF package",)),
    ("bomb.3mf", lambda: rezipped(cadformats.threemf(triangles("c18_mala_raketka1.stl")), bomb),
     ("Metadata/thumbnail.png", "decompresses to more than 8 MB")),
])
def test_malformed_file_is_one_line(run_cli, tmp_path, monkeypatch, name, make, fragments):
    from windtunnel.inputs.mesh import read
    monkeypatch.setattr(read, "MAX_UNZIPPED", 8 << 20)      # the zip cap, low to keep the test fast
    path = tmp_path / name
    path.write_bytes(make())
    refused(run_cli("analyze", path), name, *fragments)


@pytest.mark.parametrize("kind,said", [("support", "a print support"), ("other", "not part of the printed model")])
def test_a_print_support_is_left_out_and_said(run_cli, tmp_path, kind, said):
    """An object of type "support" or "other" (core specification §4.1) is no part of the rocket: a 50 mm
    support plate built with the fin can made it a 54 mm rocket."""
    mesh = "c18_mala_raketka1.stl"
    plate = ('<object id="90" name="plate" type="KIND"><mesh><vertices><vertex x="0" y="0" z="0"/>'
             '<vertex x="50" y="0" z="0"/><vertex x="0" y="50" z="0"/><vertex x="0" y="0" z="5"/></vertices>'
             '<triangles><triangle v1="0" v2="2" v3="1"/><triangle v1="0" v2="1" v3="3"/>'
             '<triangle v1="0" v2="3" v3="2"/><triangle v1="1" v2="2" v3="3"/></triangles></mesh></object>')

    def with_plate(members):
        model = members["3D/3dmodel.model"].replace(b"</resources>", plate.replace("KIND", kind).encode()
                                                     + b"</resources>")
        members["3D/3dmodel.model"] = model.replace(b"</build>", b'<item objectid="90"/></build>')
    path = tmp_path / "with_plate.3mf"
    path.write_bytes(rezipped(cadformats.threemf(triangles(mesh)), with_plate))
    got = analysed(run_cli, path, mesh)
    assert f"left out object 'plate': {said} (type=\"{kind}\")" in got["warnings"]
    agree(compared(got), compared(analysed(run_cli, REAL / mesh, mesh)), rel=1e-6)


def _prusa_3mf(tris: np.ndarray, extra: np.ndarray, volume_type: str) -> bytes:
    """One object as PrusaSlicer writes it: the part's triangles, then a second volume's (a modifier), the
    volumes' triangle ranges and types in Metadata/Slic3r_PE_model.config."""
    vertices, faces = cadformats.indexed(np.concatenate([tris, extra]))
    n = len(tris)
    model = (f'<?xml version="1.0" encoding="UTF-8"?>\n<model unit="millimeter" {cadformats.NAMESPACES}>'
             f'<resources><object id="1" type="model">{cadformats._mesh_xml(vertices, faces)}</object></resources>'
             '<build><item objectid="1"/></build></model>')
    config = ('<?xml version="1.0" encoding="UTF-8"?>\n<config><object id="1" instances_count="1">'
              f'<volume firstid="0" lastid="{n - 1}"><metadata type="volume" key="volume_type" value="ModelPart"/>'
              f'</volume><volume firstid="{n}" lastid="{n + len(extra) - 1}">'
              '<metadata type="volume" key="name" value="Cylinder"/>'
              f'<metadata type="volume" key="volume_type" value="{volume_type}"/></volume></object></config>')
    return cadformats.package(model, {"Metadata/Slic3r_PE_model.config": config})


def test_a_slicers_modifier_volume_is_left_out_and_said(run_cli, tmp_path):
    """A PrusaSlicer project's modifier (an infill cylinder around the fin roots, a second volume of the object)
    was read as part of the rocket: 0.33 cal and fins of CNα 3.57 for 4.39 and 9.83. Its triangles are left out,
    and said; a negative volume (a cut the slicer makes) is refused in one line."""
    import trimesh
    mesh = "c18_mala_raketka1.stl"
    tris = triangles(mesh)
    box = trimesh.creation.box(extents=(60.0, 60.0, 40.0))
    box.apply_translation(tris.reshape(-1, 3).mean(axis=0))
    extra = box.triangles.astype(tris.dtype)
    path = tmp_path / "project.3mf"
    path.write_bytes(_prusa_3mf(tris, extra, "ParameterModifier"))
    got = analysed(run_cli, path, mesh)
    assert "left out a modifier volume 'Cylinder' of object 1 (PrusaSlicer's ParameterModifier: print settings, " \
           "not a part)" in got["warnings"]
    agree(compared(got), compared(analysed(run_cli, REAL / mesh, mesh)), rel=1e-6)
    path.write_bytes(_prusa_3mf(tris, extra, "NegativeVolume"))
    refused(run_cli("analyze", path), "project.3mf", "is a negative volume")


@needs_real
def test_a_3mf_zipped_with_backslash_folders_reads_as_the_package(tmp_path):
    """A package re-zipped on Windows with "3D\\3dmodel.model" and "_rels\\.rels" member names (PowerShell 5's
    Compress-Archive; the zip format says "/") was "cannot read .3mf mesh (KeyError: '3d/3dmodel.model')"."""
    from windtunnel.inputs.mesh.read import read
    good = tmp_path / "can.3mf"
    good.write_bytes(cadformats.threemf(triangles("c18_mala_raketka1.stl")))
    windows = tmp_path / "can_windows.3mf"
    with zipfile.ZipFile(good) as source, zipfile.ZipFile(windows, "w") as target:
        for info in source.infolist():
            target.writestr(info.filename.replace("/", "\\"), source.read(info))
    assert np.array_equal(read(windows)[0], read(good)[0])
