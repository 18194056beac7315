"""A tester's findings (rso): after an early ejection analyze's apogee was the ejection point, not the apogee fly
gives; a dual deploy's deployment_speed named "the recovery" for its drogue."""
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


def _checks(run_cli, path) -> dict:
    code, out, err = run_cli("analyze", path, "--json")
    assert code == 0, err
    data = json.loads(out)
    return {c["name"]: c for c in data["checks"]}, data["flight_facts"]


def test_deployment_speed_names_the_device_that_opens(write_design, run_cli):
    """Old: "The recovery deploys at 0.2 m/s" for a dual deploy's drogue (its main opens at 150 m, main_opening's);
    now the drogue, and a single device by its kind; fly's warning of a fast drogue names it too."""
    from test_dual_deploy import DROGUE, DUAL, MAIN
    dual = write_design(DUAL.format(recovery=DROGUE + MAIN.format(altitude="150 m")), "dual.toml")
    checks, facts = _checks(run_cli, dual)
    first = checks["deployment_speed"]
    assert first["message"] == f"The drogue deploys at {facts['deployment_speed']:.1f} m/s."
    assert checks["main_opening"]["message"].startswith("The main opens at 150 m")
    checks, facts = _checks(run_cli, ROOT / "examples" / "alpha.toml")
    assert checks["deployment_speed"]["message"] == f"The parachute deploys at {facts['deployment_speed']:.1f} m/s."
    # a drogue fired by an H123W-6's charge 4 s before apogee, at 44 m/s
    fast = write_design(DUAL.format(recovery=DROGUE.replace('"apogee"', '"ejection"') + MAIN.format(
        altitude="150 m")).replace("F15", "H123W-6"), "fast.toml")
    checks, _ = _checks(run_cli, fast)
    assert checks["deployment_speed"]["message"].startswith("The drogue deploys at 4")
    code, out, err = run_cli("fly", fast)
    assert code == 0, err
    assert "warning: drogue deploys at 4" in out and "recovery deploys" not in out
