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
