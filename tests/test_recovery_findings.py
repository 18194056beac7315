"""Recovery findings (the recovery helper's round): a staged model rocket's parachute opening past 50 m/s is the
no-go it is on a single stage; a streamer written wider than long is asked about where the swap flips the
verdict."""
import json
import math
from pathlib import Path

import pytest

from conftest import EXAMPLES, analyzed
from test_ork_recovery import _edited, _streamer

TWO_STAGE = EXAMPLES / "two_stage.toml"
SUSTAINER_CHUTE = '[stage.recovery]\nkind = "parachute"\ndiameter = 300\ncd = 0.8\n'


def _late_sustainer(write_design):
    """examples/two_stage.toml with a 60 g payload in its sustainer and its chute opening 7 s after the C6-7's
    charge: it opens falling at about 54 m/s, a model rocket's parachute past the 50 m/s no-go."""
    text = TWO_STAGE.read_text()
    assert SUSTAINER_CHUTE in text
    text = text.replace(SUSTAINER_CHUTE, SUSTAINER_CHUTE + "deploy_delay = 7\n").replace(
        '[stage.motor]\ndesignation = "C6-7"',
        '[[stage.mass]]\nname = "payload"\nmass = 60\nposition = 60\n\n[stage.motor]\ndesignation = "C6-7"', 1)
    return write_design(text, "late.toml")


def test_a_staged_model_rocket_s_chute_opening_past_50_m_s_is_a_no_go(write_design, run_cli):
    """Old: deployment_speed warn at 54.4 m/s, GO, where fly said "(analyze: no-go)" and the same sustainer flown
    alone (--stage 1) reads "(no-go > 50)": the stack's own-flight exemption (its upper motors unlit) covered the
    staged flight's checks too."""
    path = _late_sustainer(write_design)
    data, checks = analyzed(run_cli, path)
    flown = json.loads(run_cli("fly", path, "--json")[1])["flight"]["upper_stage"]["ejection"]["airspeed"]
    check = checks["deployment_speed"]
    assert flown > 50 and check["value"] == pytest.approx(flown, rel=0.02)
    assert check["status"] == "fail" and check["fail_limit"] == 50 and data["ready"] == "no-go", check


def test_the_plain_two_stage_example_still_reads_go(run_cli):
    """Its sustainer opens at a few m/s, its booster tumbles: the fix changes nothing there."""
    data, checks = analyzed(run_cli, TWO_STAGE)
    assert data["ready"] == "go" and checks["deployment_speed"]["status"] == "pass"


def test_a_spent_booster_s_chute_opening_past_50_m_s_is_a_no_go(write_design, run_cli):
    """A 200 mm parachute in examples/two_stage.toml's booster, opened by its C6-0's charge at the separation's
    86 m/s: spent_stage_2 warned, GO (the README's Stages: fail above 50 m/s on a model rocket); fly's note now
    marks it as analyze's no-go. A streamer there still only warns (test_spent_stage)."""
    path = write_design(TWO_STAGE.read_text() + '\n[stage.recovery]\nkind = "parachute"\ndiameter = 200\n',
                        "chute.toml")
    data, checks = analyzed(run_cli, path)
    opens = json.loads(run_cli("fly", path, "--json")[1])["flight"]["dropped"][0]["ejection"]["airspeed"]
    check = checks["spent_stage_2"]
    assert opens > 50 and check["value"] == pytest.approx(opens, rel=1e-6)
    assert check["status"] == "fail" and check["fail_limit"] == 50 and data["ready"] == "no-go", check
    assert "(analyze: no-go)" in run_cli("fly", path)[1]


ALPHA_CHUTE = ('[recovery]\nkind = "parachute"\ndiameter = 300          # the canopy\'s nominal (flat, laid-out) '
               'diameter\n')


def _alpha_streamer(write_design, length: int, width: int, name: str):
    """examples/alpha.toml under a streamer of ``length`` × ``width`` mm, no cd given (OpenRocket's estimate)."""
    text = (EXAMPLES / "alpha.toml").read_text()
    assert ALPHA_CHUTE in text
    return write_design(text.replace(ALPHA_CHUTE, f'[recovery]\nkind = "streamer"\nlength = {length}\n'
                                                  f'width = {width}\n').replace("cd = 0.8 ", "# cd = 0.8 "), name)


def test_a_streamer_written_wider_than_long_is_asked_about(write_design, run_cli):
    """Old: 50 mm long × 600 mm wide took the estimate's 0.4 cap, GO at 6.6 m/s, where the 600 × 50 mm strip it
    describes (0.079) is NO-GO at 14.8: now the swap is asked, ready incomplete, both landings said (hand:
    sqrt(2 m g / (ρ C_D L W)) at each C_D, the same area)."""
    wide = _alpha_streamer(write_design, 50, 600, "wide.toml")
    right = _alpha_streamer(write_design, 600, 50, "right.toml")
    _, meant = analyzed(run_cli, right)
    assert meant["descent_rate"]["status"] == "fail"
    data, checks = analyzed(run_cli, wide)
    check = checks["descent_rate"]
    v = check["value"] * math.sqrt(0.4 / 0.034 / (0.092 / 0.105) / (1.6 / 0.6))   # the estimate at 0.6 m, by hand
    assert v == pytest.approx(meant["descent_rate"]["value"], rel=0.01)
    assert data["ready"] == "incomplete" and check["status"] == "warn" and check.get("undecided"), check
    assert "are the two swapped?" in check["message"]
    assert f"{meant['descent_rate']['value']:.1f} m/s" in check["message"]
    assert "are the two swapped?" in run_cli("fly", wide)[1]


def test_an_ork_streamer_wider_than_long_is_asked_about_and_a_given_cd_is_not(tmp_path, run_cli):
    """The same in an .ork with its cd auto (OpenRocket's estimate); with a cd typed in, the swap changes nothing
    (C_D·L·W is the same either way) and nothing is asked."""
    def turned(cd):
        def edit(root):
            _streamer(cd)(root)
            strip = next(root.iter("streamer"))
            strip.find("striplength").text, strip.find("stripwidth").text = "0.05", "0.6"
        return edit
    _, checks = analyzed(run_cli, _edited(tmp_path, turned("auto"), "auto.ork"))
    assert checks["descent_rate"].get("undecided") and "are the two swapped?" in checks["descent_rate"]["message"]
    _, checks = analyzed(run_cli, _edited(tmp_path, turned("0.3"), "typed.ork"))
    assert "swapped" not in checks["descent_rate"]["message"]


def test_a_delay_longer_than_the_flight_is_said_as_the_cause(run_cli):
    """Old: "Nothing deploys before landing: it hits the ground at 58 m/s." and nothing more. The big Von Kármán
    on an F10-8 in 4 m/s lands before its charge (burnout + 8 s): that is said, with the ideal and offered delays."""
    args = (EXAMPLES / "big_vonkarman.toml", "--motor", "F10-8", "--wind", "4 m/s")
    flight = json.loads(run_cli("fly", *args, "--json")[1])["flight"]
    fires, lands = flight["burnout"]["time"] + 8, flight["landing"]["time"]
    assert fires > lands and flight["ejection"] is None
    data, checks = analyzed(run_cli, *args)
    message = checks["deployment"]["message"]
    assert data["ready"] == "no-go" and checks["deployment"]["status"] == "fail"
    assert f"Its 8 s delay fires the F10-8's charge at {fires:.2f} s, after it lands at {lands:.2f} s" in message
    assert f"best offered {flight['best_delay']:g} s" in message


def test_no_negative_ideal_delay_is_printed_beside_a_long_deployment_delay(write_design, run_cli):
    """Old: "(ideal delay -2.5 s, best offered 3 s)": the Alpha's chute opening 8 s after the charge, 2.5 s more
    than the coast from burnout to apogee, so even a 0 s delay opens it 2.5 s after apogee; that is said now, in
    analyze, fly's table and its warning."""
    text = (EXAMPLES / "alpha.toml").read_text()
    assert ALPHA_CHUTE in text
    path = write_design(text.replace(ALPHA_CHUTE, ALPHA_CHUTE + "deploy_delay = 8\n"), "late.toml")
    ideal = json.loads(run_cli("fly", path, "--json")[1])["flight"]["ideal_delay"]
    assert ideal < 0
    _, checks = analyzed(run_cli, path)
    said = f"no delay is ideal: even a 0 s one opens it {-ideal:.1f} s after apogee"
    assert said in checks["ejection_delay"]["message"] and "ideal delay -" not in checks["ejection_delay"]["message"]
    out = run_cli("fly", path)[1]
    assert f"{-ideal:.2f} s after apogee" in out and "ideal -" not in out and "ideal delay -" not in out


def test_an_export_keeps_the_streamer_question_open(write_design, run_cli, tmp_path):
    """Old: export wrote the 50 × 600 mm strip's estimated C_D 0.4 as a given cd, so the copy read GO with a warning
    where the original is INCOMPLETE ("swapped?"). Now the cd is left out (the copy estimates it again and asks);
    an .ork's strip of another fabric, wider than long, is refused (its C_D would be written as a given)."""
    wide = _alpha_streamer(write_design, 50, 600, "wide.toml")
    copy = tmp_path / "copy.toml"
    assert run_cli("export", wide, "-o", copy)[0] == 0
    assert "\ncd =" not in copy.read_text().split("[recovery]")[1].split("[[")[0]
    original, copied = analyzed(run_cli, wide)[0], analyzed(run_cli, copy)[0]
    assert original["ready"] == copied["ready"] == "incomplete"

    def turned(root):
        _streamer("auto")(root)
        strip = next(root.iter("streamer"))
        strip.find("striplength").text, strip.find("stripwidth").text = "0.05", "0.6"
    code, _, err = run_cli("export", _edited(tmp_path, turned, "auto.ork"), "-o", tmp_path / "ork.toml")
    assert code == 2 and "are the two swapped?" in err and "Traceback" not in err


def test_a_drogue_or_spent_stage_streamer_wider_than_long_is_asked_about(write_design, run_cli):
    """Old: only the rocket's own streamer was asked. A two-stage booster's 40 × 600 mm streamer (no cd) and a
    high-power drogue streamer of 4 × 60 in are asked too, each with its turned reading (v ∝ 1/√(C_D·S))."""
    text = TWO_STAGE.read_text()
    booster = '[stage.recovery]\nkind = "streamer"\nlength = 40\nwidth = 600\n\n[stage.motor]'
    parts = text.rsplit("[stage.motor]", 1)
    path = write_design(parts[0] + booster + parts[1], "booster.toml")
    _, checks = analyzed(run_cli, path)
    assert "are the two swapped?" in checks["spent_stage_2"]["message"]
    text = (Path(__file__).parent / "data" / "stagedmotor" / "hpr_i600.toml").read_text()
    assert '[[recovery]]\nkind = "parachute"\ndiameter = 24\n' in text
    wide = text.replace('[[recovery]]\nkind = "parachute"\ndiameter = 24\n',
                        '[[recovery]]\nkind = "streamer"\nlength = 4\nwidth = 60\n', 1)
    _, checks = analyzed(run_cli, write_design(wide, "drogue.toml"))
    right = analyzed(run_cli, write_design(wide.replace("length = 4\nwidth = 60", "length = 60\nwidth = 4", 1),
                                           "right.toml"))[1]
    message = checks["main_opening"]["message"]
    assert "drogue streamer" in message and "are the two swapped?" in message
    assert f"opens the main at {right['main_opening']['value']:.1f} m/s" in message


def test_an_ork_drogue_larger_than_its_main_flies_both_and_is_asked(tmp_path, run_cli):
    """Old: the two-stage .ork with its 914 mm main and 305 mm drogue exchanged flew the big one from apogee
    ("descent uses 'Sustainer Drogue'"), the main dropped, GO unasked. Now the device at an altitude is the main, as a
    design file's, both are flown and the swap is asked (checks/sizes.swapped_roles), in analyze and fly."""
    import xml.etree.ElementTree as ET
    from windtunnel.inputs.ork import container
    root = container.parse(Path(__file__).parent / "data" / "ork" / "two-stage-high-power-rocket.ork")
    chutes = {p.find("name").text: p for p in root.iter("parachute")}
    main, drogue = chutes["Sustainer Main"].find("diameter"), chutes["Sustainer Drogue"].find("diameter")
    main.text, drogue.text = drogue.text, main.text
    path = tmp_path / "swapped.ork"
    path.write_text(ET.tostring(root, encoding="unicode"), encoding="utf-8")
    _, checks = analyzed(run_cli, path)
    assert checks["main_opening"]["status"] != "fail" and "152 m" in checks["main_opening"]["message"]
    descent = checks["descent_rate"]
    assert descent["status"] == "warn" and "are their sizes swapped?" in descent["message"]
    assert "are their sizes swapped?" in run_cli("fly", path)[1]



def test_the_20_mph_drift_is_on_the_flights_wind_profile(write_design, run_cli):
    """Old: "drifts about 7.2 km in a 20 mph wind" from 368 m at 0.46 m/s (the Alpha under a 2 m canopy), a uniform
    wind (apogee / rate × 8.94); the flights' 1/7 power law (held below 0.5 m and above 274 m) gives ∫U dz / rate,
    about 10.5 km, by hand here."""
    import re
    text = (EXAMPLES / "alpha.toml").read_text()
    assert ALPHA_CHUTE in text
    big = ALPHA_CHUTE.replace("diameter = 300 ", "diameter = 2000")
    path = write_design(text.replace(ALPHA_CHUTE, big), "big.toml")
    _, checks = analyzed(run_cli, path)
    check = checks["descent_rate"]
    top = float(re.search(r"from its (\d+) m apogee", check["message"]).group(1))
    u10, p = 20 * 0.44704, 1 / 7

    def u(z):
        return u10 * (min(max(z, 0.5), 274.0) / 10.0) ** p
    hand = 0.5 * u(0.5) + u10 * 10 / (1 + p) * ((274 / 10) ** (1 + p) - (0.5 / 10) ** (1 + p)) + (top - 274) * u(274)
    said = float(re.search(r"drifts about ([\d.]+) km in a 20 mph wind", check["message"]).group(1))
    assert said == pytest.approx(hand / check["value"] / 1000, abs=0.06), check["message"]
    assert "growing with height" in check["message"]


def test_a_design_with_no_mass_for_its_parachute_says_it_flies_weightless(write_design, run_cli):
    """Old: the Alpha without its [[mass]] parachute 8 g flew the canopy weightless (2.6 m/s for 3.04) unsaid: a
    design file's [recovery] carries no mass. The mass budget says it now; with the [[mass]] given, nothing."""
    text = (EXAMPLES / "alpha.toml").read_text()
    block = text[text.index("[[mass]]"):]
    block = block[:block.index("\n\n") + 2]
    assert text.count("[[mass]]") == 1 and "parachute" in block
    path = write_design(text.replace(block, ""), "nomass.toml")
    out = run_cli("analyze", path)[1]
    assert "its parachute is flown weightless" in out
    assert "weightless" not in run_cli("analyze", EXAMPLES / "alpha.toml")[1]
