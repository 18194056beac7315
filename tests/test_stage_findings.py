"""Findings of the staging fixer's round (tests/test_stage_findings.py): a booster's charge firing into a joined
sustainer whatever its ignition event, a staged fly --json's warnings, makers' short names, the last upper stage's
own max-Mach margin, check lines that contradict their own rounding, a motor file's catalogue source."""
from __future__ import annotations

import json

import pytest

from conftest import EXAMPLES

JOINED = ("the C6 below it has a 0 s delay, and its charge fires at 1.86 s (86.2 m/s, 96 m up), 1.50 s before "
          "{before}, straight into the sustainer's nozzle with the stages still joined")
AFTER_CHARGE = "the stage is set to light (the ignition delay after that charge)"


def _sustainer(lines: str) -> str:
    text = (EXAMPLES / "two_stage.toml").read_text()
    changed = text.replace('name = "sustainer"\n', f'name = "sustainer"\n{lines}', 1)
    assert changed != text
    return changed


def _checks(run_cli, path) -> dict:
    code, out, err = run_cli("analyze", path, "--json")
    assert code in (0, 1), err
    return {c["name"]: c for c in json.loads(out)["checks"]}


@pytest.mark.parametrize("lines", ['ignition_delay = 1.5\n', 'ignition = "ejection"\nignition_delay = 1.5\n'])
def test_a_booster_s_charge_into_a_sustainer_lit_after_it_by_an_ignition_delay_is_said(run_cli, write_design,
                                                                                         lines):
    """A C6-0 booster under a sustainer lit 1.5 s after its charge (ignition "ejection", the default, + 1.5 s):
    staging_2 passed at 45.8 m/s and fly said nothing, though the charge fires at burnout (1.86 s) straight into the
    joined sustainer's nozzle, lighting it there at 86 m/s; only ignition = "burnout" + 1.5 s warned."""
    path = write_design(_sustainer(lines))
    check = _checks(run_cli, path)["staging_2"]
    assert check["status"] == "warn", check
    assert JOINED.format(before=AFTER_CHARGE) in check["message"], check["message"]
    assert "(flown here lit after that delay); to light on the charge, give it no ignition delay" in check["message"]
    code, out, err = run_cli("fly", path)
    assert code == 0, err
    assert f"warning: The sustainer lights at 45.8 m/s, 191 m up and 0° from the vertical; " \
           f"{JOINED.format(before=AFTER_CHARGE)}" in out, out


def test_lit_by_the_charge_itself_nothing_is_said(run_cli):
    check = _checks(run_cli, EXAMPLES / "two_stage.toml")["staging_2"]
    assert check["status"] == "pass" and "still joined" not in check["message"], check


@pytest.mark.parametrize("event", ["automatic", "burnout"])
def test_the_charge_into_the_joined_stage_is_found_for_an_ork_s_events(event):
    """OpenRocket's "automatic" ignition (the charge below, as "ejection") + 1.5 s, and "burnout" + 1.5 s (a
    timer): both fire the C6-0's charge 1.50 s before the sustainer lights, into its nozzle."""
    from windtunnel.checks.stages import upper_ignitions
    from windtunnel.flight import drag, staging
    from windtunnel.flight.rail import Launch
    from windtunnel.inputs.design_stages import stack
    phases, parts, events = stack(EXAMPLES / "two_stage.toml")
    events[0] = {**events[0], "ignition": (event, 1.5)}
    staged = staging.fly_staged(phases, parts, events, Launch(1.0), drag.build)
    (check,) = upper_ignitions(staged)
    before = AFTER_CHARGE if event == "automatic" else "the timer"
    assert check.status == "warn" and JOINED.format(before=before) in check.message, check.message


def test_a_staged_fly_json_carries_the_text_s_warnings(run_cli):
    """fly examples/two_stage.toml --motor 1=C6-P warned of the Klima motor, its plugged charge, "no ejection before
    landing: the rocket hits the ground at 43 m/s" and the spent booster; --json had no warnings at all."""
    code, out, err = run_cli("fly", EXAMPLES / "two_stage.toml", "--motor", "1=C6-P")
    assert code == 0, err
    said = [li.strip()[len("warning: "):] for li in out.splitlines() if li.strip().startswith("warning: ")]
    assert "no ejection before landing: the rocket hits the ground at 43 m/s" in said, out
    assert any(w.startswith("the spent booster: ") for w in said), said
    code, out, err = run_cli("fly", EXAMPLES / "two_stage.toml", "--motor", "1=C6-P", "--json")
    assert code == 0, err
    assert json.loads(out)["flight"]["warnings"] == said


@pytest.mark.parametrize("name, designation, maker", [
    ("Loki J320-LR-8", "J320-LR", "Loki Research"), ("Ellis J110", "J110", "Ellis Mountain"),
    ("Sky Ripper J261", "J261", "Sky Ripper Systems"), ("Gorilla K327WC", "K327WC", "Gorilla Rocket Motors"),
    ("PML G40W-7", "G40W", "Public Missiles"), ("WECO C6-5", "C6", "WECO Feuerwerk"),
    ("RATT Works H70H", "H70H", "RATT Works"), ("KBA K1750R", "K1750R", "Kosdon by AeroTech"),
    ("AMW K605RR", "K605RR", "Animal Motor Works"), ("Estes Industries C6-5", "C6", "Estes")])
def test_a_maker_by_its_short_name_names_its_motor(name, designation, maker):
    """Each was refused ("no motor '…' in the bundled library: give its thrust-curve file instead") though the
    motor is bundled: the maker's short names (thrustcurve.org's file prefix, its index's name, the leading words)
    were not read as the maker."""
    from windtunnel.inputs.motors import find
    motor, _ = find(name)
    assert (motor.designation, motor.manufacturer) == (designation, maker)


def test_motors_by_a_maker_s_abbreviation_lists_all_its_motors(run_cli):
    """`motors AMW` listed 6 AMW ProX motors, not the 76 Animal Motor Works ones (thrustcurve.org's AMW_ files);
    `motors KBA` was refused though Kosdon by AeroTech has 27."""
    code, out, err = run_cli("motors", "AMW", "--json")
    assert code == 0, err
    makers = [m["manufacturer"] for m in json.loads(out)["motors"]]
    assert makers.count("Animal Motor Works") == 76 and makers.count("AMW ProX") == 6, makers
    code, out, err = run_cli("motors", "KBA", "--json")
    assert code == 0, err
    assert [m["manufacturer"] for m in json.loads(out)["motors"]].count("Kosdon by AeroTech") == 27
    code, out, err = run_cli("motors", "E 12")   # (a one-letter maker code is no name: the slip for E12)
    assert code == 0 and "E12" in out, out


def test_the_last_upper_stage_s_own_max_mach_margin_is_said(run_cli):
    """margin_stage_1 said only "the margin at ignition is 1.78 cal": the sustainer's margin at the max Mach of its
    own burn, which the check judges, was in no line nor key (the JSON's at_max_mach is the stack's boost)."""
    code, out, err = run_cli("analyze", EXAMPLES / "two_stage.toml", "--json")
    assert code in (0, 1), err
    doc = json.loads(out)
    upper = doc["configurations"][-1]
    assert upper["max_mach"] > doc["at_max_mach"]["mach"]   # (the sustainer's burn is the faster)
    message = {c["name"]: c for c in doc["checks"]}["margin_stage_1"]["message"]
    assert (f"at max Mach and max q of its own burn (Mach {upper['max_mach']:.2f}) "
            f"{upper['at_max_mach_margin_cal']:.2f} cal") in message, message
    assert message.startswith("Stage 1 after separation: the margin at ignition is 1.78 cal (the smallest; at burnout")


HPR2 = """
name = "HPR two-stage 54"
units = { length = "mm", mass = "g" }
finish = "smooth"

[[stage]]
name = "sustainer"
ignition = "burnout"
ignition_delay = 1.0

[[stage.component]]
kind = "nose"
shape = "vonkarman"
length = 285
diameter = 57.5
thickness = 2
material = "fibreglass"

[[stage.component]]
kind = "body"
length = 760
diameter = 57.5
thickness = 1.7
material = "fibreglass"

[[stage.fins]]
count = 4
root_chord = 150
tip_chord = 50
span = 65
sweep = 90
thickness = 3
material = "fibreglass"

[[stage.mass]]
name = "avionics and recovery"
mass = 300
position = 330

[stage.motor]
designation = "J540R-P"

[stage.recovery]
kind = "parachute"
deploy = "apogee"
diameter = 1200
cd = 0.8

[[stage]]
name = "booster"
separation = "burnout"

[[stage.component]]
kind = "body"
length = 500
diameter = 57.5
thickness = 1.7
material = "fibreglass"

[[stage.fins]]
count = 4
root_chord = 180
tip_chord = 60
span = 80
sweep = 100
thickness = 3
material = "fibreglass"

[[stage.mass]]
name = "booster recovery"
mass = 100
position = 1150

[stage.motor]
designation = "K1100T-P"

[stage.recovery]
kind = "parachute"
deploy = "apogee"
diameter = 900
cd = 0.8
"""


def test_a_spent_stage_s_landing_just_over_the_limit_never_reads_as_the_limit(run_cli, write_design):
    """A 54 mm two-stage's booster landing at 6.021 m/s under its recovery: spent_stage_2 warned "lands at 6.0 m/s,
    above the 6 m/s of the landing check", as fly's note did; its value shows the digits that keep it over 6."""
    path = write_design(HPR2)
    check = _checks(run_cli, path)["spent_stage_2"]
    assert check["status"] == "warn" and check["value"] > 6.0, check
    assert check["message"].startswith("The spent booster lands at 6.02 m/s under its own recovery"), check
    code, out, err = run_cli("fly", path)
    assert code == 0, err
    assert "landing 220.36 s at 6.02 m/s" in out
    assert "warning: the spent booster: it lands under its own recovery at 6.02 m/s, above the 6 m/s" in out, out


def test_other_lines_beside_their_limits_never_read_as_the_limit():
    """fly's rail-exit warning of 14.96 m/s read "15.0 m/s is below the 15 m/s guideline", of a margin of 0.9996
    "only 1.00 calibers (rule: 1)"; a main set 0.4 m above the apogee "at 150 m, above the 150 m"."""
    from types import SimpleNamespace

    from windtunnel.flight.ejection import main_set_above
    from windtunnel.flight.results import rail_exit_warnings
    assert rail_exit_warnings(0.9996, 14.96) == [
        "the margin at rail exit is only 0.9996 calibers (rule: 1)",
        "rail-exit speed 14.96 m/s is below the 15 m/s guideline: use a longer rail or a motor with more initial "
        "thrust"]
    rocket = SimpleNamespace(recovery=SimpleNamespace(deploy="altitude", deploy_altitude=150.0), drogue=None)
    said = main_set_above(rocket, SimpleNamespace(altitude=149.6))
    assert said.startswith("the main is set to open at 150.0 m, above the 149.6 m apogee"), said


@pytest.mark.parametrize("name, source", [("AeroTech_G138.eng", "user"), ("RATT_H70.eng", "cert"),
                                          ("Estes_B6-0.eng", "cert")])
def test_a_bundled_file_given_by_name_shows_the_catalogue_s_data_source(run_cli, name, source):
    """`motors AeroTech_G138.eng --json` gave data_source null though the index says "user", and `motors
    RATT_H70.eng` "-" where `motors H70` shows cert: a bundled file read by name carried no source. The single
    Estes_B6-0.eng beside the archive takes its curve's, as the catalogue's entry of it does."""
    code, out, err = run_cli("motors", name, "--json")
    assert code == 0, err
    (motor,) = json.loads(out)["motors"]
    assert motor["data_source"] == source, motor
    listed = [m for m in json.loads(run_cli("motors", motor["designation"], "--json")[1])["motors"]
              if m["source"].endswith(name)]
    assert [m["data_source"] for m in listed] == [source], listed


def test_a_staged_fly_gives_the_stack_s_rail_exit_angle_of_attack_and_says_what_it_leaves_out(run_cli):
    """`fly examples/two_stage.toml --wind 5` printed no angle of attack at rail exit, and its --json had none,
    where a single-stage fly gives it with the weathercocking and dynamic stability: the stack leaves the rail as one
    rocket, tan α = U(z)/V (U the power-law wind at the rail's height, 0.5–1 m up a 1 m rail); the rest is said to
    be not worked out."""
    import math
    from windtunnel.flight.wind import Wind
    code, out, err = run_cli("fly", EXAMPLES / "two_stage.toml", "--wind", "5", "--json")
    assert code == 0, err
    flight = json.loads(out)["flight"]
    first = flight["phases"][0]
    wind, v = Wind(speed=5.0, from_bearing=270.0), first["rail_exit_speed"]
    low, high = (math.degrees(math.atan(wind.mean_speed(z) / v)) for z in (0.5, 1.0))
    assert low < first["alpha_rail_exit_deg"] < high, (low, first["alpha_rail_exit_deg"], high)
    assert "not worked out for a staged flight" in flight["not_worked_out"]
    code, out, err = run_cli("fly", EXAMPLES / "two_stage.toml", "--wind", "5")
    assert code == 0 and f"angle of attack {first['alpha_rail_exit_deg']:.1f}° at rail exit (weathercocking and " \
        "dynamic stability are not worked out for a staged flight)" in out, out
