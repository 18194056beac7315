"""The front-read advice of a mesh's --with file in that file's unit (plausibility's motor_fit; tester
"recheck10"): an inch file's position = 7.874 was told "write position = 270", the mesh's millimetres."""
import json

import pytest

from conftest import ROOT

DATA = ROOT / "tests" / "data" / "recheck10"
MESH = ROOT / "meshes" / "alpha.stl"


@pytest.mark.parametrize("name, written, advised", [("with_in.toml", "7.874", "10.63"), ("with_cm.toml", "20", "27"),
                                                     ("with_m.toml", "0.2", "0.27")])
def test_the_position_advice_of_a_with_file_is_in_its_unit_and_following_it_is_flush(run_cli, tmp_path, name,
                                                                                     written, advised):
    """An inch --with file's position = 7.874 was told "write position = 270" (the mesh's millimetres), and
    following it was refused as a motor entirely behind the rocket."""
    code, out, err = run_cli("analyze", MESH, "--material", "PLA", "--with", DATA / name, "--json")
    assert code == 0, err
    fit = {c["name"]: c for c in json.loads(out)["checks"]}["motor_fit"]
    assert fit["status"] == "fail" and f"write position = {advised}," in fit["message"], fit["message"]
    followed = tmp_path / name
    text = (DATA / name).read_text("utf-8")
    followed.write_text(text.replace(f"position = {written}\n", f"position = {advised}\n", 1), "utf-8")
    code, out, err = run_cli("analyze", MESH, "--material", "PLA", "--with", followed, "--json")
    assert code == 0, err
    fit = {c["name"]: c for c in json.loads(out)["checks"]}["motor_fit"]
    assert fit["status"] == "pass" and fit["message"] == "The C6 fits the motor mount's bore; its length is not " \
        "checked.", fit
