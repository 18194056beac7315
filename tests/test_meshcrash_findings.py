"""Findings of a CAD user's trial (meshcrash): an open mesh with a motor, the nose end given against the mesh, a nose
cone alone with a motor, and the material a bare --wall assumes."""
from __future__ import annotations

import json
import struct
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
OPEN_BORE = "the mesh is open (not watertight), so its inside is not told from its outside and no bore is seen"


@pytest.fixture
def alpha_open(tmp_path) -> Path:
    """meshes/alpha.stl without its first 40 triangles: an open mesh (the tester's alpha_open.stl)."""
    data = (ROOT / "meshes" / "alpha.stl").read_bytes()
    (count,) = struct.unpack_from("<I", data, 80)
    path = tmp_path / "alpha_open.stl"
    path.write_bytes(data[:80] + struct.pack("<I", count - 40) + data[84 + 50 * 40:84 + 50 * count])
    return path


def _fit(out: str) -> dict:
    return next(c for c in json.loads(out)["checks"] if c["name"] == "motor_fit")


@pytest.mark.parametrize("build", [("--mass", "40 g", "--cg", "180 mm"), ("--wall", "0.8mm", "--infill", "0")])
def test_an_open_mesh_with_a_motor_says_its_bore_is_not_seen(run_cli, alpha_open, build):
    """Was exit 3 (a TypeError formatting the solid station, None for an open mesh): the README's own remedies for
    an open mesh (--mass, or --wall with --infill 0) with a motor crashed analyze. Now its bore is an info row."""
    code, out, err = run_cli("analyze", alpha_open, *build, "--motor", "C6-5", "--json")
    assert code == 0, err
    fit = _fit(out)
    assert fit["status"] == "info" and fit["limit_text"] == "bore unknown"
    assert OPEN_BORE in fit["message"]


def test_an_open_mesh_with_a_with_files_motor_is_analysed(run_cli, alpha_open, tmp_path):
    """The same crash by a [motor] table in --with."""
    extras = tmp_path / "mot.toml"
    extras.write_text('[motor]\ndesignation = "C6-5"\n')
    code, out, err = run_cli("analyze", alpha_open, "--mass", "40 g", "--cg", "180 mm", "--with", extras)
    assert code == 0, err
    assert "motor_fit         info    18 mm motor  bore unknown" in out and OPEN_BORE in out
    assert "verdict: STABLE — The CP is 1.81 calibers" in out


def test_an_open_mesh_with_a_motor_flies(run_cli, alpha_open):
    code, out, err = run_cli("fly", alpha_open, "--mass", "40 g", "--cg", "180 mm", "--motor", "C6-5", "--json")
    assert code == 0, err
    assert json.loads(out)["flight"]["apogee"]["altitude"] > 50.0


def test_an_open_mesh_with_a_motor_has_its_report(run_cli, alpha_open, tmp_path):
    pdf = tmp_path / "r.pdf"
    code, _, err = run_cli("report", alpha_open, "--wall", "0.8mm", "--infill", "0", "--motor", "C6-5", "-o", pdf)
    assert code == 0, err
    assert pdf.read_bytes().startswith(b"%PDF")


CANDIDATES = [ROOT.parent / "shared" / "reference" / "realmesh", Path("/work/shared/reference/realmesh")]
REAL = next((p for p in CANDIDATES if p.is_dir()), CANDIDATES[0])
needs_real = pytest.mark.skipif(not REAL.is_dir(), reason=f"the real meshes are not here ({REAL})")


@needs_real
def test_nose_given_at_the_fins_end_is_said_once_not_read_on(run_cli):
    """EP-R1 with --nose -: was "ready: NO-GO — … the mesh's motor mount only 2.682 mm" (its C6 fitted inside the
    nose tip), "the units are a guess (… 59.44 units long)" (the fin can's length) and "not flown (the airframe's
    mass is missing)" with --material PLA given. Now the verdict's one line, the units read the mesh's own way."""
    code, out, err = run_cli("analyze", REAL / "epr1_sestava.stl", "--material", "PLA", "--motor", "C6-5",
                             "--nose", "-")
    assert code == 0, err
    assert "verdict: INCOMPLETE — Cannot assess the stability: --nose - puts the nose at the fins' end" in out
    assert "ready: INCOMPLETE — for the reason above" in out
    assert "motor_fit" not in out and "2.682 mm" not in out
    assert "units are a guess" not in out and "59.44" not in out
    assert "units: assumed mm (407.6 units from the nose tip to the fins' aft end" in out
    assert "the airframe's mass is missing" not in out and "The C6 is not flown: the model is not of the whole" in out
    assert "narrows to a point" not in out    # the nose tip read as a plume aft of the fins
    code, out, _ = run_cli("analyze", REAL / "epr1_sestava.stl", "--material", "PLA", "--nose", "-", "--json")
    assert json.loads(out)["mesh"]["nose_turned"] is True



@pytest.fixture
def ep_nose(tmp_path) -> Path:
    """EP-R1's nose cone alone (60.6 mm long, shorter than a 70 mm C6): the mesh's shell at the nose tip."""
    import numpy as np

    import windtunnel
    from windtunnel import meshing
    from windtunnel.inputs.mesh import shells
    t = windtunnel.load(REAL / "epr1_sestava.stl").mesh.triangles
    label = shells.labels(t)
    nose = t[label == label[np.argmin(t[:, :, 0].min(axis=1))]]
    path = tmp_path / "ep_nose.stl"
    path.write_bytes(meshing.stl_bytes(nose * np.float32(1000.0)))
    return path


NOSE_ALONE = "verdict: INCOMPLETE — Cannot assess the stability: a nose cone alone: no body tube and no fins"


@needs_real
def test_a_nose_cone_alone_shorter_than_its_motor_is_said_to_be_one(run_cli, ep_nose, tmp_path):
    """Was "windtunnel: error: --motor: the 70 mm motor reaches ahead of the nose tip" (exit 2, no file named, not
    said to be a nose cone alone), as the --with file's [motor] was; fly said its mass first. Now the part first."""
    code, out, err = run_cli("analyze", ep_nose, "--material", "PLA", "--motor", "C6-5")
    assert code == 0, err
    assert NOSE_ALONE in out and "ready: INCOMPLETE — for the reason above" in out
    assert "motor_fit" not in out and "reaches ahead" not in out + err
    assert "The C6 is not flown: the model is not of the whole rocket (see the coverage)" in out
    extras = tmp_path / "mot.toml"
    extras.write_text('[motor]\ndesignation = "C6-5"\n')
    code, out, err = run_cli("analyze", ep_nose, "--material", "PLA", "--with", extras)
    assert code == 0, err
    assert NOSE_ALONE in out
    code, _, err = run_cli("fly", ep_nose, "--material", "PLA", "--motor", "C6-5")
    assert code == 2
    assert "ep_nose.stl: model: not of the whole rocket, and a flight needs every part: a nose cone alone" in err


@needs_real
@pytest.mark.parametrize("given, warned", [((), True), (("--material", "PETG"), False),
                                           (("--density", "1.24 g/cm3"), False), (("--mass", "40 g"), False)])
def test_a_print_with_no_material_says_pla_is_assumed(run_cli, given, warned):
    """--wall alone was weighed as PLA with no word but the row's name; the 20 % infill assumed had its warning."""
    code, out, err = run_cli("analyze", REAL / "epr1_sestava.stl", "--wall", "0.8mm", *given, "--json")
    assert code == 0, err
    said = json.loads(out)["warnings"]
    assert ("3D print: --material not given, assumed PLA (1240 kg/m³)" in said) is warned
    assert "3D print: --infill not given, assumed 20 %" in said
