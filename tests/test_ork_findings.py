"""Findings of the .ork tester (fixer "ork"): a main alone at its altitude on a motor with a live charge, the
2-fin sets' roll in pivot's curve, the mass override's footnote, a stored simulation's launch values not numbers."""
import json
import re
import zipfile

import pytest

from conftest import ROOT
from test_deploy_delay import ALPHA_III_APOGEE

SIMPLE = ROOT / "tests" / "data" / "ork" / "a-simple-model-rocket.ork"


def _ork(tmp_path, name: str, edit) -> str:
    """A copy of an .ork corpus file with its rocket.ork's text passed through ``edit``."""
    with zipfile.ZipFile(SIMPLE) as z:
        text = z.read("rocket.ork").decode("utf-8")
    changed = edit(text)
    assert changed != text
    path = tmp_path / name
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("rocket.ork", changed)
    return str(path)


def _main_at_100_m(text: str) -> str:
    return text.replace("<deployevent>ejection</deployevent>\n                <deployaltitude>200.0</deployaltitude>",
                        "<deployevent>altitude</deployevent>\n                <deployaltitude>100.0</deployaltitude>")


def _checks(run_cli, *args) -> dict:
    return {c["name"]: c for c in json.loads(run_cli("analyze", *args, "--json")[1])["checks"]}


def test_an_ork_main_alone_at_its_altitude_is_warned_of_any_live_charge_before_it(tmp_path, run_cli):
    """The simple rocket's parachute set to open at 100 m (deployevent altitude) on its default C6-5: the charge
    fires 0.8 s before apogee, ~300 m up, and pushes the main out there (the file's own stored run with the
    charge lands 459 m away, not 58 m), but motor_charge said nothing within 1 s of apogee (nor for a C6-7
    firing after it), and a C6-3 was told "or a delay near 5.97 s", which still deploys it at apogee. An .ork's
    delay is doubtful (OpenRocket fires no charge at an altitude deployment): flown as the file sets it, warned."""
    path = _ork(tmp_path, "deploy_alt.ork", _main_at_100_m)
    for config in ("4", "5", "3"):   # C6-5 (the default), C6-7, C6-3
        charge = _checks(run_cli, path, "--config", config)["motor_charge"]
        assert charge["status"] == "warn", (config, charge)
        assert "deploys the main there and drifts it from" in charge["message"], charge
        assert "flown here as the file sets it, opening at 100 m" in charge["message"]
        assert "a delay near" not in charge["message"]
    assert "after apogee" in _checks(run_cli, path, "--config", "5")["motor_charge"]["message"]
    out = run_cli("fly", path)[1]
    assert "warning: If a charge is in it, the C6-5's fires" in out and "main opens" in out


# the Alpha III of test_deploy_delay, its parachute a main alone at 100 m (electronics), on a C6-5
ALPHA_MAIN_ALONE = ALPHA_III_APOGEE.replace('deploy = "apogee"', 'deploy = "altitude"\ndeploy_altitude = "100 m"')


@pytest.mark.parametrize("motor", ["C6-5", "C6-7"])
def test_a_design_s_main_alone_is_flown_opening_at_the_motor_s_charge(write_design, run_cli, motor):
    """A design's main alone at 100 m on a C6-5 (charge 1 s before apogee) or a C6-7 (1 s after it, still far
    above 100 m): flown as set, opening at 100 m at 48 m/s after a free fall, though the charge, known to be in
    the motor, pushes it out near the top. Now flown deploying at the charge: fly's ejection is the charge, no
    main opens at 100 m, and analyze judges the opening there (no main_opening), motor_charge saying 'as flown'."""
    design = write_design(ALPHA_MAIN_ALONE)
    flight = json.loads(run_cli("fly", design, "--motor", motor, "--json")[1])["flight"]
    delay = float(motor.split("-")[1])
    assert flight["ejection"]["time"] == pytest.approx(flight["burnout"]["time"] + delay, abs=0.01)
    assert flight["main_deployment"] is None and flight["ejection"]["altitude"] > 300
    found = _checks(run_cli, design, "--motor", motor)
    assert "main_opening" not in found and found["deployment_speed"]["value"] < 25
    assert found["motor_charge"]["status"] == "warn" and ", as flown (fly " in found["motor_charge"]["message"]
    assert "a delay near" not in found["motor_charge"]["message"]
    assert found["ejection_delay"]["status"] == "info"
    out = run_cli("fly", design, "--motor", motor)[1]
    assert re.search(r"\n  ejection +\d+\.\d\d s, \d{3} m", out) and "main opens" not in out, out
    plugged = json.loads(run_cli("fly", design, "--motor", "C6-P", "--json")[1])["flight"]
    assert plugged["main_deployment"]["altitude"] == pytest.approx(100.0, abs=0.5)   # (no charge: as set)
