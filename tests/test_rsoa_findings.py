"""A tester's findings (rso): after an early ejection analyze's apogee was the ejection point, not the apogee fly
gives."""
import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
ORK = Path("/work/shared/reference/openrocket/a-simple-model-rocket.ork")
MOTOR = """
units = { length = "mm", mass = "g" }
[motor]
designation = "C6-3"
mount_diameter = 18
[recovery]
kind = "parachute"
diameter = 300
"""


def _inputs(tmp_path) -> dict:
    """Each input kind, ejecting before its apogee: (the arguments analyze and fly take)."""
    with_motor = tmp_path / "motor.toml"
    with_motor.write_text(MOTOR)
    out = {"design": (ROOT / "examples" / "alpha.toml",),   # its best delay, 5 s, ejects 0.5 s early
           "mesh": (ROOT / "meshes" / "alpha.stl", "--material", "PLA", "--with", with_motor),
           "staged": (ROOT / "examples" / "two_stage.toml", "--motor", "1=C6-3")}
    if ORK.exists():
        out["ork"] = (ORK,)   # its C6-3, 0.9 s early
    return out


def _fly(run_cli, args) -> tuple[dict, dict]:
    """(apogee, ejection) of fly's flight (a staged one's last upper stage)."""
    code, out, err = run_cli("fly", *args, "--json")
    assert code == 0, err
    flight = json.loads(out)["flight"]
    flight = flight.get("upper_stage", flight)
    return flight["apogee"], flight["ejection"]


@pytest.mark.parametrize("kind", ["design", "mesh", "ork", "staged"])
def test_analyze_s_apogee_after_an_early_ejection_is_fly_s(kind, tmp_path, run_cli):
    """Old: the memo recovery flight's descent started at the ejection, still climbing: the alpha's 'apogee 377 m
    at 6.9 s' was its ejection, fly's 379 m at 7.2 s. It rises on under its parachute to the apogee fly gives (the
    memo's steps: within 0.05 s and 0.5 %), in analyze --json and on the report's page 1."""
    args = _inputs(tmp_path).get(kind)
    if args is None:
        pytest.skip("the OpenRocket reference files are not here")
    apogee, ejection = _fly(run_cli, args)
    assert ejection["time"] < apogee["time"] - 0.2   # an early ejection
    code, out, err = run_cli("analyze", *args, "--json")
    assert code == 0, err
    facts = json.loads(out)["flight_facts"]
    assert facts["apogee_time"] == pytest.approx(apogee["time"], abs=0.05)
    assert facts["apogee_altitude"] == pytest.approx(apogee["altitude"], rel=0.005)
    if kind == "design":
        import pypdf
        pdf = tmp_path / "r.pdf"
        assert run_cli("report", *args, "-o", pdf)[0] == 0
        text = pypdf.PdfReader(pdf).pages[0].extract_text().replace("\n", " ")
        top = facts["apogee_altitude"]
        assert f"apogee {top:.0f} m ({top / 0.3048:.0f} ft) at {facts['apogee_time']:.1f} s" in text

