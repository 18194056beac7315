"""Fuzzing every input through the CLI in-process (hypothesis): generated design files, meshes, .ork and .eng
files and option values. Every run must end with exit 0 or 2, no traceback, at most 3 lines on stderr that
name the file at fault, no ``null`` where the JSON promises a number, and no file changed but the output.

Fast by default (a few dozen examples per target); ``pytest -m fuzz`` runs the long profile.
"""
from __future__ import annotations

import io
import json
import math
import string
import tempfile
import zipfile
from pathlib import Path
from xml.sax.saxutils import escape

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from hostile import BASE, ork_text, snapshot

FAST, LONG = 40, 1000
COMMON = dict(deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
              derandomize=True)
# Numbers as a slip makes them: signs, exponents, NaN, infinities, zero, huge, tiny; and non-numbers.
NUMBERS = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**12, 10**12),
                    st.sampled_from([0, -0.0, 1e-300, 1e300, 1e400, -1, 1e9, 1e-9]))
NASTY_TEXT = st.text(alphabet=st.sampled_from(list('"\\\n\t\r[]{}=#,. \x00\x07\x1b\x7f\x85é∞') +
                                              list(string.ascii_letters)), max_size=20)
TOML_VALUE = st.one_of(NUMBERS.map(lambda v: repr(v) if isinstance(v, float) else str(v)),   # nan, inf: TOML's own
                       NASTY_TEXT.map(json.dumps), st.sampled_from(['"12 mm"', '"1 km"', '"-3 in"', '"nan mm"',
                                                                    '"5 parsecs"', "true", "[1, 2]", "{a = 1}",
                                                                    "[[1, 2], [3]]", '""', "[]"]))


def check(result, folder: Path, before: dict, outputs=(), file: str | None = None) -> dict | None:
    """The promise for one run; returns the JSON when the command printed it."""
    code, out, err = result
    assert code in (0, 2), (code, err[-800:])
    assert "Traceback" not in err
    assert len(err.strip().splitlines()) <= 3, err
    if code == 2:
        assert err.startswith("windtunnel: error:"), err
        if file is not None and "--" not in err.split(":")[2]:
            assert Path(file).name in err, err
    after = snapshot(folder)
    changed = {p for p in set(before) | set(after) if before.get(p) != after.get(p)}
    assert changed <= {Path(o).relative_to(folder) for o in outputs}, changed
    if code == 0 and out.lstrip().startswith("{"):
        return json.loads(out)
    return None


PROMISED = ("length", "reference_diameter", "cn_alpha", "cp")


def promised_numbers(data: dict) -> None:
    """The numbers ``analyze --json`` always gives are numbers, never null."""
    for key in PROMISED:
        assert isinstance(data[key], (int, float)) and math.isfinite(data[key]), (key, data[key])
    if data.get("verdict") != "incomplete":
        for phase in ("launch", "burnout"):
            for key in ("mass", "cg", "margin_cal"):
                assert isinstance(data[phase][key], (int, float)), (phase, key, data[phase][key])


def workdir(tmp_path: Path) -> Path:
    return Path(tempfile.mkdtemp(dir=tmp_path))


# --- design files ------------------------------------------------------------------------------------

LINES = [i for i, line in enumerate(BASE.splitlines()) if "=" in line]


@st.composite
def mutated_design(draw) -> str:
    lines = BASE.splitlines()
    for _ in range(draw(st.integers(1, 3))):
        i = draw(st.sampled_from(LINES))
        key = lines[i].split("=", 1)[0].strip()
        action = draw(st.sampled_from(["value", "value", "value", "delete", "duplicate", "key"]))
        if action == "value":
            lines[i] = f"{key} = {draw(TOML_VALUE)}"
        elif action == "delete":
            lines[i] = ""
        elif action == "duplicate":
            lines.insert(i, lines[i])
        else:
            new_key = draw(st.sampled_from(["cant", "roll", "delay", "cd", "density", "inertia", "position",
                                            "points", "count"]))
            lines[i] = f"{new_key} = {draw(TOML_VALUE)}"
    return "\n".join(lines) + "\n"


def design_property(run_cli, tmp_path, text: str) -> None:
    folder = workdir(tmp_path)
    path = folder / "fuzz.toml"
    path.write_text(text, encoding="utf-8")
    before = snapshot(folder)
    data = check(run_cli("analyze", path, "--json"), folder, before, file=str(path))
    if data is not None:
        promised_numbers(data)


@settings(max_examples=FAST * 4, **COMMON)
@given(text=mutated_design())
def test_fuzz_design_files(run_cli, tmp_path, text):
    design_property(run_cli, tmp_path, text)


@pytest.mark.fuzz
@settings(max_examples=LONG * 4, **COMMON)
@given(text=mutated_design())
def test_fuzz_design_files_long(run_cli, tmp_path, text):
    design_property(run_cli, tmp_path, text)


@settings(max_examples=FAST, **COMMON)
@given(data=st.binary(max_size=400))
def test_fuzz_design_bytes(run_cli, tmp_path, data):
    folder = workdir(tmp_path)
    path = folder / "bytes.toml"
    path.write_bytes(BASE.encode()[: len(data)] + data)
    check(run_cli("analyze", path), folder, snapshot(folder), file=str(path))


# --- option values -----------------------------------------------------------------------------------

OPTION_TEXT = st.one_of(NUMBERS.map(str), NASTY_TEXT, st.sampled_from(["1e400 mm", "-1 m", "10 m", "0:90:0",
                                                                     "0:90:1e-9", "90:0:1", "nan", "", "3 in"]))
OPTIONS = [("analyze", "--mach"), ("analyze", "--cg"), ("analyze", "--alpha"), ("analyze", "--min-margin"),
           ("analyze", "--max-margin"), ("analyze", "--rail"), ("pivot", "--alpha"), ("pivot", "--pivots"),
           ("pivot", "--roll"), ("pivot", "--cdc"), ("pivot", "--eta"), ("pivot", "--low"), ("fly", "--delay"),
           ("fly", "--angle"), ("fly", "--cd"), ("fly", "--rail"), ("fly", "--site-altitude"),
           ("fly", "--temperature"), ("fly", "--dt"), ("fly", "--motor"), ("fly", "--wind"), ("fly", "--wind-from"),
           ("fly", "--turbulence"), ("fly", "--wind-height")]


def option_property(run_cli, tmp_path, command, option, value):
    folder = workdir(tmp_path)
    path = folder / "d.toml"
    path.write_text(BASE, encoding="utf-8")
    extra = ["--method", "memo"] if option == "--dt" else []
    data = check(run_cli(command, path, option, value, *extra, "--json"), folder, snapshot(folder))
    if data is not None and command == "analyze":
        promised_numbers(data)


@settings(max_examples=FAST * 3, **COMMON)
@given(choice=st.sampled_from(OPTIONS), value=OPTION_TEXT)
def test_fuzz_option_values(run_cli, tmp_path, choice, value):
    option_property(run_cli, tmp_path, *choice, value)


@pytest.mark.fuzz
@settings(max_examples=LONG * 2, **COMMON)
@given(choice=st.sampled_from(OPTIONS), value=OPTION_TEXT)
def test_fuzz_option_values_long(run_cli, tmp_path, choice, value):
    option_property(run_cli, tmp_path, *choice, value)


# --- motor files -------------------------------------------------------------------------------------

ENG_FIELD = st.one_of(NUMBERS.map(str), st.sampled_from(["nan", "inf", "-1", "0", "P", "3-5-7", "", "x"]))


@st.composite
def eng_file(draw) -> str:
    header = [draw(st.sampled_from(["C6", "Z9", "", "1/2A3"]))] + [draw(ENG_FIELD) for _ in range(5)] + ["X"]
    n = draw(st.integers(0, 6))
    times = sorted(draw(st.lists(st.one_of(st.floats(-1, 200), st.just(math.nan)), min_size=n, max_size=n)))
    points = [f"{t!r} {draw(ENG_FIELD)}" for t in times]
    return " ".join(h for h in header if h) + "\n" + "\n".join(points) + "\n"


def eng_property(run_cli, tmp_path, text):
    folder = workdir(tmp_path)
    (folder / "m.eng").write_text(text)
    path = folder / "d.toml"
    path.write_text(BASE.replace('designation = "C6-5"', 'file = "m.eng"'), encoding="utf-8")
    before = snapshot(folder)
    for command in ("analyze", "fly"):
        data = check(run_cli(command, path, "--json"), folder, before)
        if data is not None and command == "analyze":
            promised_numbers(data)


@settings(max_examples=FAST * 2, **COMMON)
@given(text=eng_file())
def test_fuzz_motor_files(run_cli, tmp_path, text):
    eng_property(run_cli, tmp_path, text)


@pytest.mark.fuzz
@settings(max_examples=LONG, **COMMON)
@given(text=eng_file())
def test_fuzz_motor_files_long(run_cli, tmp_path, text):
    eng_property(run_cli, tmp_path, text)


# --- OpenRocket files --------------------------------------------------------------------------------

ORK_NUMBER = st.one_of(NUMBERS.map(str), st.sampled_from(["auto", "auto 0.02", "", "-0.1", "NaN", "1e9"]))


@st.composite
def ork_file(draw) -> bytes:
    text = ork_text(name=escape(draw(NASTY_TEXT.filter(_xml_ok))), material=escape(draw(NASTY_TEXT.filter(_xml_ok))))
    for tag in draw(st.lists(st.sampled_from(["length", "thickness", "aftradius", "radius"]), max_size=3)):
        text = text.replace(f"<{tag}>", f"<{tag}>{draw(ORK_NUMBER)}<!--", 1).replace(f"</{tag}>", f"--></{tag}>", 1)
    if draw(st.booleans()):
        text = text.replace("density='700'", f"density='{draw(ORK_NUMBER)}'")
    container = draw(st.sampled_from(["plain", "zip"]))
    if container == "zip":
        buf = io.BytesIO()
        with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
            z.writestr("rocket.ork", text)
        return buf.getvalue()
    return text.encode()


def _xml_ok(s: str) -> bool:
    return all(c in "\t\n\r" or 0x20 <= ord(c) < 0xD800 for c in s) and "\x7f" not in s and "\x85" not in s


def ork_property(run_cli, tmp_path, data):
    folder = workdir(tmp_path)
    path = folder / "f.ork"
    path.write_bytes(data)
    before = snapshot(folder)
    check(run_cli("analyze", path, "--json"), folder, before, file=str(path))
    out = folder / "f.toml"
    code, _, _ = result = run_cli("export", path, "-o", out)
    check(result, folder, before, outputs=[out] if code == 0 else [], file=str(path))


@settings(max_examples=FAST * 2, **COMMON)
@given(data=ork_file())
def test_fuzz_ork_files(run_cli, tmp_path, data):
    ork_property(run_cli, tmp_path, data)


@pytest.mark.fuzz
@settings(max_examples=LONG, **COMMON)
@given(data=ork_file())
def test_fuzz_ork_files_long(run_cli, tmp_path, data):
    ork_property(run_cli, tmp_path, data)


NAME_TEXT = st.text(alphabet=st.sampled_from(list('"\'\\\n[]{}=#, .-_é∞') + list(string.ascii_letters)),
                    min_size=1, max_size=25).filter(lambda s: s.strip())


@settings(max_examples=FAST, **COMMON)
@given(name=NAME_TEXT, material=NAME_TEXT, tube=NAME_TEXT)
def test_ork_to_toml_round_trip_with_hostile_names(run_cli, tmp_path, name, material, tube):
    """.ork → .toml → analyze gives the .ork's own answer, whatever quotes, newlines or brackets the names hold."""
    import windtunnel
    folder = workdir(tmp_path)
    ork = folder / "r.ork"
    ork.write_text(ork_text(name=escape(name), material=escape(material), tube=escape(tube)), encoding="utf-8")
    out = folder / "r.toml"
    code, _, err = run_cli("export", ork, "-o", out)
    assert code == 0, err
    a, b = windtunnel.analyze(windtunnel.load(ork)), windtunnel.analyze(windtunnel.load(out))
    assert b.rocket.name == a.rocket.name
    assert [s.name for s in b.rocket.body] == [s.name for s in a.rocket.body]
    assert b.launch.mass == pytest.approx(a.launch.mass, rel=1e-9)
    assert b.launch.cg == pytest.approx(a.launch.cg, rel=1e-9)
    assert b.aero.cp == pytest.approx(a.aero.cp, rel=1e-9)
    assert len(b.rocket.masses) == len(a.rocket.masses)


# --- meshes ------------------------------------------------------------------------------------------

def _cylinder():
    import trimesh
    return trimesh.creation.cylinder(radius=12.0, height=300.0, sections=24)


@st.composite
def mesh_file(draw) -> tuple[str, bytes]:
    mesh = _cylinder()
    vertices = np.array(mesh.vertices)
    faces = np.array(mesh.faces)
    for _ in range(draw(st.integers(0, 3))):
        kind = draw(st.sampled_from(["nan", "huge", "drop", "index", "flat", "dup"]))
        i = draw(st.integers(0, len(vertices) - 1))
        if kind == "nan":
            vertices[i, draw(st.integers(0, 2))] = np.nan
        elif kind == "huge":
            vertices[i] *= draw(st.sampled_from([1e30, -1e30, 1e-30]))
        elif kind == "drop":
            faces = faces[: max(1, len(faces) - draw(st.integers(1, len(faces))))]
        elif kind == "index":
            faces[draw(st.integers(0, len(faces) - 1)), 0] = len(vertices) + draw(st.integers(0, 10))
        elif kind == "flat":
            vertices[:, 1] = 0.0
        else:
            faces = np.concatenate([faces] * draw(st.integers(2, 4)))
    fmt = draw(st.sampled_from(["stl", "stl_ascii", "obj", "obj_negative", "ply", "ply_binary", "3mf"]))
    if fmt.startswith("stl"):
        safe = np.clip(faces, 0, len(vertices) - 1)
        tris = vertices[safe].astype(np.float32)
        if fmt == "stl":
            rec = np.zeros(len(tris), [("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
            rec["v"] = tris
            return "stl", b"\0" * 80 + np.uint32(len(tris)).tobytes() + rec.tobytes()
        body = "".join("facet normal 0 0 0\nouter loop\n" + "".join(f"vertex {x} {y} {z}\n" for x, y, z in t)
                       + "endloop\nendfacet\n" for t in tris)
        return "stl", f"solid x\n{body}endsolid x\n".encode()
    lines = [f"v {x} {y} {z}" for x, y, z in vertices]
    if fmt == "obj":
        lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in faces]
        return "obj", ("\n".join(lines) + "\n").encode()
    if fmt == "obj_negative":       # relative indices with texture and normal slots, as some exporters write
        lines += ["vn 0 0 1"] + [f"f {a - len(vertices)}//1 {b - len(vertices)}//1 {c - len(vertices)}//1"
                                 for a, b, c in faces]
        return "obj", ("\n".join(lines) + "\n").encode()
    if fmt == "3mf":
        model = ('<?xml version="1.0"?><model unit="millimeter" '
                 'xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02"><resources><object id="1">'
                 '<mesh><vertices>' + "".join(f'<vertex x="{x}" y="{y}" z="{z}"/>' for x, y, z in vertices) +
                 '</vertices><triangles>' + "".join(f'<triangle v1="{a}" v2="{b}" v3="{c}"/>' for a, b, c in faces) +
                 '</triangles></mesh></object></resources><build><item objectid="1" '
                 'transform="1 0 0 0 1 0 0 0 1 10 20 30"/></build></model>')
        buffer = io.BytesIO()
        with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as z:
            z.writestr("3D/3dmodel.model", model)
        return "3mf", buffer.getvalue()
    header = ["ply", f"format {'binary_little_endian' if fmt == 'ply_binary' else 'ascii'} 1.0",
              f"element vertex {len(vertices)}", "property float x", "property float y",
              "property float z", f"element face {len(faces)}", "property list uchar int vertex_indices",
              "end_header"]
    if fmt == "ply_binary":
        record = np.zeros(len(faces), [("n", "u1"), ("i", "<i4", 3)])
        record["n"], record["i"] = 3, faces
        return "ply", ("\n".join(header) + "\n").encode() + vertices.astype("<f4").tobytes() + record.tobytes()
    body = [f"{x} {y} {z}" for x, y, z in vertices] + [f"3 {a} {b} {c}" for a, b, c in faces]
    return "ply", ("\n".join(header + body) + "\n").encode()


def mesh_property(run_cli, tmp_path, case):
    suffix, data = case
    folder = workdir(tmp_path)
    path = folder / f"m.{suffix}"
    path.write_bytes(data)
    before = snapshot(folder)
    check(run_cli("analyze", path, "--units", "mm", "--json"), folder, before, file=str(path))


@settings(max_examples=FAST, **COMMON)
@given(case=mesh_file())
def test_fuzz_meshes(run_cli, tmp_path, case):
    mesh_property(run_cli, tmp_path, case)


@pytest.mark.fuzz
@settings(max_examples=LONG // 2, **COMMON)
@given(case=mesh_file())
def test_fuzz_meshes_long(run_cli, tmp_path, case):
    mesh_property(run_cli, tmp_path, case)
