"""Tester motors' findings: a sustainer to be lit by its booster's ejection charge read GO though the booster had
separated at its burnout, 3 s before that charge fired in it (the sustainer could never light)."""
import json
from pathlib import Path

import pytest

from conftest import EXAMPLES

TWO_STAGE = (EXAMPLES / "two_stage.toml").read_text()
ARROW = Path(__file__).parent / "data" / "ork" / "third-party" / "centuri-arrow-300.ork"
SEPARATION = '# separation = "upper_ignition"'


def _checks(run_cli, path) -> tuple[dict, dict]:
    code, out, err = run_cli("analyze", path, "--json")
    assert code == 0, err
    data = json.loads(out)
    return data, {c["name"]: c for c in data["checks"]}


def _booster(designation: str, separation: str | None) -> str:
    text = TWO_STAGE.replace('designation = "C6-0"', f'designation = "{designation}"')
    return text if separation is None else text.replace(SEPARATION, f"separation = {separation!r}\n" + SEPARATION)


@pytest.mark.parametrize("separation", ["burnout", "ejection"])
def test_a_booster_dropped_before_its_charge_fires_cannot_light_the_sustainer(run_cli, write_design, separation):
    # a C6-3 booster separating at burnout: staging_2 warned of the delay and analyze said GO, fly lit the sustainer
    # 3 s after the booster had dropped away; at its ejection charge (or a -0 at burnout) it lights it
    import windtunnel
    path = write_design(_booster("C6-3", "burnout"))
    data, checks = _checks(run_cli, path)
    staging = checks["staging_2"]
    assert data["ready"] == "no-go" and staging["status"] == "fail", staging
    assert staging["value_text"] == "separated" and "3.00 s before its C6-3's ejection charge fires" in \
        staging["message"] and "the sustainer never lights" in staging["message"]
    assert "its sustainer never lights" in checks["recovery"]["message"]
    assert windtunnel.assess(path).ready == "no-go"
    code, _, err = run_cli("fly", path)
    assert code == 2 and "never lights" in err, err
    joined = write_design(_booster("C6-3" if separation == "ejection" else "C6-0", separation), name="joined.toml")
    data, checks = _checks(run_cli, joined)
    assert checks["staging_2"]["status"] != "fail" and data["ready"] == "go", checks["staging_2"]


def test_the_default_separation_at_the_upper_ignition_still_only_warns_of_a_booster_delay(run_cli, write_design):
    data, checks = _checks(run_cli, write_design(_booster("C6-3", None)))
    assert checks["staging_2"]["status"] == "warn" and data["ready"] == "go"


def test_an_ork_stage_dropped_before_the_charge_that_lights_the_one_above_is_no_go(run_cli, tmp_path):
    # OpenRocket's events go through the same rule: Stage 1 (a C6-3 here) separates at burnout, Stage 2 lit on its
    # ejection charge
    text = ARROW.read_text()
    text = text.replace("<designation>C6</designation><diameter>0.018</diameter><length>0.07</length>"
                        "<delay>0.0</delay>", "<designation>C6</designation><diameter>0.018</diameter>"
                        "<length>0.07</length><delay>3.0</delay>")
    lines = text.split("\n")
    stage2 = next(i for i, line in enumerate(lines) if "<stage><name>Stage 2" in line)
    mine = next(i for i in range(stage2, len(lines)) if 'ignitionconfiguration configid="f669d7bd' in lines[i])
    lines[mine] = lines[mine].replace("<ignitionevent>burnout<", "<ignitionevent>ejection<")
    path = tmp_path / "arrow.ork"
    path.write_text("\n".join(lines))
    _, checks = _checks(run_cli, path)
    staging = checks["staging_3"]
    assert staging["status"] == "fail" and "the Stage 2 never lights" in staging["message"], staging


# The AeroTech G80: thrustcurve.org's AeroTech_G80_2.eng (the 94.0 N·s recertification of 2006) merged into the entry
# flown by "G80", whose curve is the 116.25 N·s one; nothing said it was there.
def test_a_curve_merged_into_the_motor_flown_is_named_with_its_impulse_and_how_to_fly_it(run_cli):
    from windtunnel.inputs import motors
    flown = motors.find("G80-7")[0]
    assert flown.total_impulse == pytest.approx(116.25, abs=0.01)
    assert "AeroTech_G80_2.eng's of 94.00 N·s (19 % less; cert)" in flown.namesakes
    assert "--motor FILE" in flown.namesakes
    code, out, err = run_cli("fly", EXAMPLES / "big_vonkarman.toml", "--motor", "AeroTech G80-7")
    assert code == 0 and "the bundled files of the AeroTech G80 disagree" in out + err
    code, out, _ = run_cli("motors", "G80")
    assert code == 0 and "not flown by the name G80 (AeroTech): AeroTech_G80_2.eng of 94.00 N·s (cert)" in out
    code, out, err = run_cli("fly", EXAMPLES / "big_vonkarman.toml", "--motor", "AeroTech_G80_2.eng")
    assert code == 0 and "94.00 N·s" in out, err


def test_curves_of_one_motor_within_5_percent_or_a_booster_kept_apart_say_nothing():
    # the Estes C6's files (its C6-0 .eng a class off); the Quest C6-0, a booster entry of its own beside the C6
    from windtunnel.inputs import motors
    assert "disagree" not in motors.find("C6-5")[0].namesakes
    assert "disagree" not in motors.find("Quest C6-0")[0].namesakes


def test_a_rasp_header_wider_than_long_is_refused_as_its_fields_swapped(run_cli, tmp_path):
    # "C6 70 18 …" read as a 70 mm wide motor: "NO-GO — The C6 is 70 mm wide", no word of the swap
    eng = tmp_path / "c6.eng"
    eng.write_text("C6 70 18 0-3-5-7 0.0108 0.0231 Estes\n0.1 10\n0.5 5\n1.8 4\n1.9 0\n")
    code, _, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--motor", eng)
    assert code == 2 and "line 1: motor C6: the header's diameter 70 mm and length 18 mm make it wider than it is " \
        "long" in err and "write 18 70" in err, err
    rse = tmp_path / "c6.rse"
    rse.write_text('<engine-database><engine-list><engine code="C6" mfg="Estes" dia="70" len="18" initWt="23.1" '
                   'propWt="10.8" delays="3"><data><eng-data t="0.1" f="10"/><eng-data t="1.8" f="4"/>'
                   '<eng-data t="1.9" f="0"/></data></engine></engine-list></engine-database>')
    code, _, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--motor", rse)
    assert code == 2 and "engine C6.dia" in err and 'write dia="18" len="70"' in err, err


def test_an_rse_whose_itot_contradicts_its_curve_is_flown_with_a_warning(run_cli, tmp_path):
    # Itot 88.17 beside a curve of 8.82 N·s: flown with no word
    rse = tmp_path / "c6.rse"
    curve = '<eng-data t="0.1" f="10"/><eng-data t="0.5" f="5"/><eng-data t="1.8" f="4"/><eng-data t="1.9" f="0"/>'
    text = ('<engine-database><engine-list><engine code="C6" mfg="Estes" dia="18" len="70" initWt="23.1" '
            'propWt="10.8" delays="3" Itot="{}"><data>' + curve + '</data></engine></engine-list></engine-database>')
    from windtunnel.inputs.motor_file import load
    rse.write_text(text.format(88.17))
    impulse = load(str(rse)).total_impulse
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--motor", rse, "--json")
    checks = [c for c in json.loads(out)["checks"] if c["name"] == "motor_curve"]
    assert code == 0 and any(f"its Itot says 88.17 N·s, its curve gives {impulse:.4g} N·s" in c["message"]
                             for c in checks), checks
    same = tmp_path / "c6_same.rse"   # (another file: one read is kept by its path)
    same.write_text(text.format(round(impulse, 2)))   # as its curve: nothing said
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--motor", same, "--json")
    assert code == 0 and not any("Itot" in c["message"] for c in json.loads(out)["checks"])


def test_a_staged_flights_margin_warning_at_max_mach_is_timed_since_launch(run_cli, write_design):
    # a sustainer of small fins, lit at 1.86 s: "margin at max Mach (Mach 0.48, 1.82 s)", on its motor's clock
    small = TWO_STAGE.replace("root_chord = 55\ntip_chord = 28\nspan = 42\nsweep = 25",
                              "root_chord = 25\ntip_chord = 10\nspan = 12\nsweep = 10")
    code, out, err = run_cli("fly", write_design(small), "--json")
    assert code == 0, err
    data = json.loads(out)["flight"]
    lit = data["phases"][0]["separation"]["time"]
    line = next(w for w in data["warnings"] if w.startswith("margin at max Mach"))
    seconds = float(line.split(", ")[1].split(" s)")[0])
    assert seconds > lit + 1.0, (line, lit)   # (its own clock said under the burn's 1.86 s)


def test_a_file_naming_its_one_delay_flies_it_as_given(run_cli, tmp_path):
    # "C6-5 18 70 5": "no delay given: flying 5 s, the C6-5 delay closest to apogee"
    eng = tmp_path / "c6.eng"
    eng.write_text("C6-5 18 70 5 0.0108 0.0231 Estes\n0.1 10\n0.5 5\n1.8 4\n1.9 0\n")
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--motor", eng)
    assert code == 0 and "no delay given" not in out + err and "delay 5 s" in out, out + err
