"""OFF, glTF and GLB, which the mesh reader takes through trimesh (the README's Formats table): the bundled
Alpha's STL written as each gives the STL's answers. A .gltf whose data is in a .bin beside it (Blender's "glTF
Separate") was "cannot read .gltf mesh (TypeError: 'NoneType' object is not subscriptable)"."""
from __future__ import annotations

import contextlib
import io
import json
import struct

import numpy as np
import pytest

import cadformats
from conftest import ROOT

STL = ROOT / "meshes" / "alpha.stl"
# glTF's lengths are metres, Y-up: the node holds the mm → m scale and the turn (the reader applies node transforms)
NODE = np.eye(4)
NODE[:3, :3] = 0.001 * cadformats.Y_UP
COMPARED = ("length", "cp", "launch.cg", "launch.mass", "launch.margin_cal", "verdict", "lateral_area.centroid")


def _triangles() -> np.ndarray:
    from windtunnel.inputs.mesh import read
    return read.read(STL)[0]


def off(tris: np.ndarray) -> bytes:
    """ASCII OFF with convex polygons (fanned from their first corner, as trimesh triangulates them)."""
    vertices, faces = cadformats.polygons(tris)
    lines = ["OFF", f"{len(vertices)} {len(faces)} 0"]
    lines += [" ".join(f"{c:.9g}" for c in v) for v in vertices]
    lines += [" ".join(str(i) for i in [len(f), *f]) for f in faces]
    return ("\n".join(lines) + "\n").encode()


def _gltf(tris: np.ndarray, uri: str | None) -> tuple[dict, bytes]:
    vertices, faces = cadformats.indexed(tris)
    index, position = faces.astype("<u4").tobytes(), vertices.astype("<f4").tobytes()
    buffer = {"byteLength": len(index) + len(position), **({"uri": uri} if uri else {})}
    doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
           "nodes": [{"mesh": 0, "matrix": NODE.T.ravel().tolist()}],   # column-major
           "meshes": [{"primitives": [{"attributes": {"POSITION": 1}, "indices": 0, "mode": 4}]}],
           "buffers": [buffer],
           "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(index)},
                           {"buffer": 0, "byteOffset": len(index), "byteLength": len(position)}],
           "accessors": [{"bufferView": 0, "componentType": 5125, "count": faces.size, "type": "SCALAR"},
                         {"bufferView": 1, "componentType": 5126, "count": len(vertices), "type": "VEC3",
                          "min": vertices.min(axis=0).tolist(), "max": vertices.max(axis=0).tolist()}]}
    return doc, index + position


def glb(tris: np.ndarray) -> bytes:
    """Binary glTF: the JSON chunk and the BIN chunk, each padded to 4 bytes (glTF 2.0, "GLB File Format")."""
    doc, data = _gltf(tris, None)
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    data += b"\0" * (-len(data) % 4)
    body = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(data), b"BIN\0") + data
    return struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body


def picked(data: dict) -> dict:
    out = {}
    for key in COMPARED:
        value = data
        for part in key.split("."):
            value = value[part]
        out[key] = value
    return out


@pytest.fixture(scope="module")
def stl_answers():
    from windtunnel.cli import main
    out = io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.suppress(SystemExit):
        main(["analyze", str(STL), "--material", "PLA", "--json"])
    return picked(json.loads(out.getvalue()))


@pytest.mark.parametrize("name", ["a.off", "a.glb", "a.gltf"])
def test_each_format_gives_the_stl_s_answers(name, tmp_path, run_cli, stl_answers):
    tris = _triangles()
    path = tmp_path / name
    if name.endswith(".off"):
        path.write_bytes(off(tris))
    elif name.endswith(".glb"):
        path.write_bytes(glb(tris))
    else:
        doc, data = _gltf(tris, "a.bin")
        (tmp_path / "a.bin").write_bytes(data)
        path.write_text(json.dumps(doc))
    code, out, err = run_cli("analyze", path, "--material", "PLA", "--json")
    assert code == 0, err
    data = json.loads(out)
    got = picked(data)
    assert data["mesh"]["units_assumed"] == ("mm" if name.endswith(".off") else "m")   # the node's scale applied
    for key, want in stl_answers.items():
        assert got[key] == (want if isinstance(want, str) else pytest.approx(want, rel=1e-5)), key


def test_a_gltf_without_its_bin_says_so(tmp_path, run_cli):
    doc, _ = _gltf(_triangles(), "a.bin")
    (tmp_path / "a.gltf").write_text(json.dumps(doc))
    code, out, err = run_cli("analyze", tmp_path / "a.gltf", "--material", "PLA")
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert err.strip().endswith("a.gltf: its buffer file 'a.bin' is not beside it: a .gltf keeps its data in the "
                                ".bin files it names; copy them with it, or export one .glb")
