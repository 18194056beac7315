"""A staged design held to the rules a single stage is (tester recheck10): a sustainer's [stage.motor] position meant
as its front read GO; a sustainer still burning at its apogee read GO, its turn in a wind unjudged and its ideal
delay negative; staged fly flew a --delay beside a --motor naming another, said nothing of a charge before an
--eject apogee deployment, and labelled its warnings `note:`; an ignition_delay with its unit was refused."""
import json
import zipfile

import pytest

from windtunnel.inputs import motors

from conftest import EXAMPLES

TWO_STAGE = (EXAMPLES / "two_stage.toml").read_text()
BOOSTER = TWO_STAGE.index('name = "booster"')


def _sustainer(change):
    """The two-stage example with ``change`` (a str → str) made to its sustainer's part alone."""
    return change(TWO_STAGE[:BOOSTER]) + TWO_STAGE[BOOSTER:]


def _positioned(position: float, span: int = 25) -> str:
    """The example's sustainer with fins of ``span`` mm and its motor at ``position`` mm (its aft end: 320 mm)."""
    return _sustainer(lambda t: t.replace("span = 42", f"span = {span}")
                      .replace('mount_diameter = 18\n', f'mount_diameter = 18\nposition = {position}\n', 1))


def _checks(run_cli, path, *args) -> tuple[dict, dict]:
    code, out, err = run_cli("analyze", path, "--json", *args)
    assert code == 0, err
    data = json.loads(out)
    return data, {c["name"]: c for c in data["checks"]}


@pytest.mark.parametrize("position, reading", [(250, "front"), (285, "middle")])
def test_a_sustainers_motor_position_meant_as_its_front_or_middle_is_no_go(run_cli, write_design, position,
                                                                            reading):
    # 250 + 70 = 320 (285 + 35), the sustainer's aft end: read as its aft end, the motor 70 (35) mm forward, the
    # sustainer's margin 2.15 cal, GO; flush, 0.72 cal
    data, checks = _checks(run_cli, write_design(_positioned(position)))
    fit = checks["motor_fit"]
    assert fit["status"] == "fail" and data["ready"] == "no-go", fit
    assert f"`position` reads as its {reading}" in fit["message"] and "stage 1's aft end" in fit["message"]
    assert "write position = 320" in fit["message"]
    flush, _ = _checks(run_cli, write_design(_positioned(320)))
    assert flush["ready"] == "no-go" and checks["margin_stage_1"]["status"] == "pass"   # its margin, not its fit
    assert next(c for c in flush["checks"] if c["name"] == "motor_fit")["status"] == "pass"
    assert next(c for c in flush["checks"] if c["name"] == "margin_stage_1")["status"] == "fail"


def test_a_sustainers_recessed_motor_warns_and_batch_fly_and_assess_say_the_same(run_cli, write_design, tmp_path):
    import windtunnel
    recessed = write_design(_positioned(280, span=42))   # 40 mm ahead of its aft end: no reading puts it flush
    _, checks = _checks(run_cli, recessed)
    assert checks["motor_fit"]["status"] == "warn" and "40 mm ahead of stage 1's aft end" in \
        checks["motor_fit"]["message"]
    front = write_design(_positioned(250))
    assert windtunnel.assess(front).ready == "no-go"   # batch's row
    code, _, err = run_cli("batch", front, "-o", tmp_path / "rows.csv")
    assert code == 0, err
    assert "motor_fit" in (tmp_path / "rows.csv").read_text().splitlines()[1]
    code, out, err = run_cli("fly", front)
    assert code == 0, err
    assert ("warning: the C6's nozzle is 70 mm ahead of the sustainer's aft end" in out and "(analyze: no-go); "
            "this is the flight of the motor where the file places it" in out), out
    # the booster's, as before, and the bundled example's sustainer (flush) says nothing
    booster = TWO_STAGE[:BOOSTER] + TWO_STAGE[BOOSTER:].replace("length = 75", "length = 150").replace(
        'mount_diameter = 18\n', 'mount_diameter = 18\nposition = 400\n')
    code, out, err = run_cli("fly", write_design(booster))
    assert "warning: the C6's nozzle is 70 mm ahead of the tail" in out, out
    code, out, err = run_cli("fly", EXAMPLES / "two_stage.toml")
    assert code == 0 and "nozzle" not in out, err


def _burning_sustainer(tmp_path) -> str:
    """The example on a D12-0 booster lighting, 1.5 s after its burnout, an 8 s plugged D2.3 sustainer with 260 g
    aboard, deployed at apogee: the sustainer peaks before its motor burns out."""
    with zipfile.ZipFile(motors.bundled_file("thrustcurve-org-2015.zip")) as z:
        curve = z.read("AeroTech_D2.eng").decode()
    (tmp_path / "D2P.eng").write_text(curve.replace("D2.3 18 72 0,", "D2.3 18 72 P,"))
    top = TWO_STAGE[:BOOSTER].replace('name = "sustainer"', 'name = "sustainer"\nignition = "burnout"\n'
                                      'ignition_delay = "1500 ms"').replace("mass = 9", "mass = 260") \
        .replace('designation = "C6-7"\nmanufacturer = "Estes"', f'file = "{tmp_path / "D2P.eng"}"') \
        .replace("cd = 0.8", 'cd = 0.8\ndeploy = "apogee"')
    return top + TWO_STAGE[BOOSTER:].replace('name = "booster"', 'name = "booster"\nseparation = "burnout"') \
        .replace('"C6-0"', '"D12-0"')


def test_a_sustainer_still_burning_at_its_apogee_is_no_go(run_cli, write_design, tmp_path):
    path = write_design(_burning_sustainer(tmp_path))
    data, checks = _checks(run_cli, path)
    burnout = checks["burnout"]
    assert burnout["status"] == "fail" and data["ready"] == "no-go", burnout
    assert burnout["value_text"] == "after apogee" and burnout["message"].startswith("The sustainer peaks at ")
    assert "lit at 3.15 s" in burnout["message"]   # times since launch: its ignition 1.5 s after the D12's burnout
    assert "departure" in checks   # the stack's own slow departure is still judged
    assert "ideal delay -" not in checks["ejection_delay"]["message"]
    assert "no delay is ideal" in checks["ejection_delay"]["message"]
    # in a wind its turn is not judged, and it says why (there was no flight_path row at all)
    _, windy = _checks(run_cli, path, "--wind", "5 m/s")
    assert windy["burnout"]["status"] == "fail"
    assert windy["flight_path"]["status"] == "info" and "the burnout check" in windy["flight_path"]["message"]
    code, out, err = run_cli("fly", path)
    assert code == 0, err
    assert "burnout none: its motor still burns at its apogee" in out
    assert f"warning: {burnout['message']} (analyze: no-go)" in out


def test_staged_fly_refuses_a_delay_beside_a_motor_naming_another(run_cli):
    code, _, err = run_cli("fly", EXAMPLES / "two_stage.toml", "--motor", "1=C6-5", "--delay", "7")
    assert code != 0 and "--delay: 7 s, but --motor 1=C6-5 names a 5 s delay" in err, err
    code, out, err = run_cli("fly", EXAMPLES / "two_stage.toml", "--motor", "1=C6-5", "--delay", "5")
    assert code == 0, err
    code, out, err = run_cli("fly", EXAMPLES / "two_stage.toml", "--motor", "2=C6-0", "--delay", "5")
    assert code == 0, err   # the booster's own delay names no other for stage 1


def test_staged_fly_warns_of_a_delay_its_motor_is_not_made_with(run_cli):
    code, out, err = run_cli("fly", EXAMPLES / "two_stage.toml", "--delay", "4")
    assert code == 0, err
    assert "warning: The C6 is made with 0, 3, 5, 7 s delays, not 4 s" in out, out


def test_staged_fly_eject_apogee_warns_of_the_motors_own_charge(run_cli):
    code, out, err = run_cli("fly", EXAMPLES / "two_stage.toml", "--eject", "apogee", "--motor", "1=C6-3")
    assert code == 0, err
    assert "warning: The C6-3's own charge fires 2.70 s before apogee" in out, out
    code, out, err = run_cli("fly", EXAMPLES / "two_stage.toml", "--eject", "apogee", "--motor", "1=C6-P")
    assert "own charge" not in out


def test_staged_fly_labels_its_warnings_as_single_stage_fly(run_cli):
    code, out, err = run_cli("fly", EXAMPLES / "two_stage.toml", "--motor", "1=C6-3")
    assert code == 0, err
    assert "warning: ejection" in out and "note:" not in out, out


def _upper_burnout(run_cli, write_design, delay: str) -> float:
    """When the example's sustainer burns out, s after launch, lit ``delay`` after the booster's burnout."""
    text = _sustainer(lambda t: t.replace('name = "sustainer"', f'name = "sustainer"\nignition = "burnout"\n'
                                          f'ignition_delay = {delay}'))
    text = text.replace('name = "booster"', 'name = "booster"\nseparation = "burnout"\nseparation_delay = "0 s"')
    code, out, err = run_cli("fly", write_design(text), "--json")
    assert code == 0, err
    return json.loads(out)["flight"]["upper_stage"]["burnout"]["time"]


@pytest.mark.parametrize("written", ['"1.5 s"', '"1500 ms"', '"0.025 min"'])
def test_staging_delays_take_a_time_with_its_unit(run_cli, write_design, written):
    # ("must be a number" before, though the README says delays take their unit, as deploy_delay does)
    at = _upper_burnout(run_cli, write_design, written)
    assert at == pytest.approx(_upper_burnout(run_cli, write_design, "1.5"), abs=1e-9)
    assert at - _upper_burnout(run_cli, write_design, "0") == pytest.approx(1.5, abs=0.02)


def test_a_staging_delay_in_no_time_unit_is_refused_naming_the_field(run_cli, write_design):
    text = _sustainer(lambda t: t.replace('name = "sustainer"', 'name = "sustainer"\nignition_delay = "5 m"'))
    code, _, err = run_cli("fly", write_design(text))
    assert code != 0 and "stage 1.ignition_delay" in err and "time unit" in err, err


def test_a_booster_whose_charge_stages_after_apogee_is_no_go_not_refused(run_cli, write_design, tmp_path):
    # a C6-7 booster: the sustainer, lit by its charge, would light 8.86 s after launch, the stack peaking at 7.13 s;
    # analyze refused the design (exit 2) where it is a plain no-go
    import windtunnel
    path = write_design(TWO_STAGE.replace('designation = "C6-0"', 'designation = "C6-7"'))
    data, checks = _checks(run_cli, path)
    late = checks["staging_2"]
    assert late["status"] == "fail" and data["ready"] == "no-go", late
    assert "after the stack's apogee or landing" in late["message"] and "7 s after its burnout" in late["message"]
    assert checks["recovery"]["value_text"] == "not assessed"
    assert windtunnel.assess(path).ready == "no-go"   # batch's and the API's row
    code, out, err = run_cli("sweep", path, "--vary", "stage[1].motor.designation=C6-0,C6-7", "--json")
    assert code == 0, err
    rows = json.loads(out)["rows"]
    assert [r["ready"] for r in rows] == ["go", "no-go"] and "staging_2" in rows[1]["failed_checks"]
    code, _, err = run_cli("fly", path)   # no flight of it is flown
    assert code == 2 and "after the stack's apogee" in err


def test_a_dispersion_of_a_booster_staging_after_apogee_counts_it_no_go(run_cli, write_design):
    # each sample was assessed as the stack alone, its staging unseen: "P(no-go) 0.0 %" under "never left the rail"
    path = write_design(TWO_STAGE.replace('designation = "C6-0"', 'designation = "C6-7"'))
    code, out, err = run_cli("dispersion", path, "-n", "2", "--workers", "1", "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["summary"]["p_no_go"] == 1.0 and data["summary"]["p_fail"]["staging_2"] == 1.0, data["summary"]


def test_a_dispersion_of_a_staging_not_flown_judges_no_sample(run_cli, write_design):
    # a separation 1 s after the sustainer lights (analyze refuses it): each sample was judged as the stack alone,
    # "P(no-go) 0.0 %"
    text = TWO_STAGE.replace('# separation = "upper_ignition"', 'separation = "burnout"\nseparation_delay = 1.0\n#')
    path = write_design(text)
    code, _, err = run_cli("analyze", path)
    assert code == 2 and "not flown" in err
    code, out, err = run_cli("dispersion", path, "-n", "2", "--workers", "1", "--json")
    assert code == 0, err
    data = json.loads(out)
    assert "p_no_go" not in data["summary"] and data["summary"]["assessed"] == 0, data["summary"]
    assert all("not flown" in r["error"] and not r.get("ready") for r in data["rows"])
