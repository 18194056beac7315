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


PODS = ROOT / "tests" / "data" / "ork" / "pods-airframes-and-winglets.ork"


def test_pivot_s_roll_sets_the_small_alpha_terms_too(run_cli):
    """pivot --roll 90 on the pods example: its Wings (a 2-fin set) kept Barrowman's least stable roll (CNα
    6.6e-31, edge-on) while their 90° plate term took the roll given (broadside), so the curve jumped from
    307.1 mm at α 0° to 220.7 mm at 1°. Now one rocket at one roll: the Wings lift at small α too, the curve is
    continuous, and the caption puts those lifting fins along the upright pin; the default is unchanged."""
    def curve(*args):
        doc = json.loads(run_cli("pivot", PODS, *args, "--json")[1])
        return doc, [cp * 1000 for cp in doc["cp_vs_alpha"]["cp"]]
    doc, cp = curve("--roll", "90")
    wings = next(t for t in doc["model"]["terms"] if t["name"] == "Wings")
    assert wings["cn_alpha"] > 1.0 and wings["cn90"] > 0
    assert abs(cp[1] - cp[0]) < 2.0 and doc["cp"] * 1000 == pytest.approx(cp[0], abs=1e-6), cp[:3]
    out = run_cli("pivot", PODS, "--roll", "90")[1]
    assert "seen from the side with the pin upright, its fins are at a 90° roll" in out
    assert "Wings, every fin along the pin" in out and "Cockpit, its fin square to the pin" in out
    default, cp0 = curve()
    analyzed = json.loads(run_cli("analyze", PODS, "--json")[1])
    assert default["cp"] == pytest.approx(analyzed["cp"], abs=1e-9) and cp0[0] == pytest.approx(307.07, abs=0.01)


def _overridden(cg: str):
    """The simple rocket's body tube weighing 50 g with everything inside it (and ``cg``, a CG override or none)."""
    def edit(text: str) -> str:
        at = text.index("<bodytube>")
        at = text.index("\n", at) + 1
        return (text[:at] + "<overridemass>0.05</overridemass><overridesubcomponentsmass>true"
                "</overridesubcomponentsmass>" + cg + text[at:])
    return edit


def test_the_moved_footnote_names_the_override_that_moved_the_parts(tmp_path, run_cli):
    """A body tube's mass override covering its subcomponents, no CG override: the part table's footnote said
    "CG moved by the CG override of 'Body tube'". It is the mass override, placed at the tube's own CG, as
    OpenRocket places it; with a CG override covering them too, the CG override."""
    out = run_cli("analyze", _ork(tmp_path, "mass_sub.ork", _overridden("")))[1]
    assert "  * CG moved by the mass override of 'Body tube', covering its subcomponents, with no CG override" in out
    assert "CG override of" not in out
    both = "<overridecg>0.1</overridecg><overridesubcomponentscg>true</overridesubcomponentscg>"
    out = run_cli("analyze", _ork(tmp_path, "cg_sub.ork", _overridden(both)))[1]
    assert "  * CG moved by the CG override of 'Body tube', covering its subcomponents" in out, out


def test_stored_launch_values_not_numbers_are_said_and_not_labelled_the_stored_run_s(tmp_path, run_cli):
    """The pods example's stored run with <launchrodlength> and <windaverage> NaN: --compare said "flown in the
    stored run's conditions: 1 m rod, … calm" (windtunnel's defaults) and the usual "saved simulation … launched
    from a 1.22 m rod" note went, nothing saying the stored values were not numbers."""
    with zipfile.ZipFile(PODS) as z:
        text = z.read("rocket.ork").decode("utf-8")
    edited = re.sub(r"<windaverage>[^<]*<", "<windaverage>NaN<",
                    re.sub(r"<launchrodlength>[^<]*<", "<launchrodlength>NaN<", text))   # every stored run's
    path = tmp_path / "pods_nanrod.ork"
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("rocket.ork", edited)
    out = run_cli("analyze", path, "--compare")[1]
    assert "flown in the stored run's conditions, defaults where they are not numbers: 1 m rod" in out
    assert ("not flown as stored: its <launchrodlength>, <windaverage> are not numbers ('NaN', 'NaN'): flown with "
            "a 1 m rail, calm instead") in out
    assert "no rod length stored" not in out
    assert "stores its <launchrodlength> not as a number: its launch is not compared with this one" in out
