"""OpenRocket's deployDelay (RecoveryDevice's DeploymentConfiguration: the seconds from the deployment event to the
opening): read from an .ork's <deploydelay> and flown wherever the event is. No stored OpenRocket flight here has a
delayed deployment's events (the corpus's three files with one store only their summaries), so against the closed
form: the opening moves by the delay, and the flight before the event is the same."""
import dataclasses
import json

import pytest

from windtunnel import load
from windtunnel.errors import InputError
from windtunnel.flight.trajectory import Launch, fly

from test_ork_stored_flights import NEVER  # noqa: E402

# The team's dual deploy (an apogee drogue, a main at 150 m, a spare that never opens), each delay given
DUAL = NEVER.replace("<deployaltitude>150</deployaltitude>", "<deployaltitude>150</deployaltitude>"
                     "<deploydelay>{main}</deploydelay>").replace(
    "<deployevent>apogee</deployevent>", "<deployevent>apogee</deployevent><deploydelay>{drogue}</deploydelay>")
LAUNCH = Launch(rail_length=1.5)
STEP = {"point": 1e-6, "rigid": 1e-6, "memo": 0.0051}   # the memo's fixed 5 ms steps: an event on a step


def _rocket(tmp_path, drogue: float = 0.0, main: float = 0.0):
    path = tmp_path / f"dual-{drogue:g}-{main:g}.ork"
    path.write_text(DUAL.format(drogue=drogue, main=main), encoding="utf-8")
    return load(path)


def test_the_delays_are_read_and_checked(tmp_path):
    rocket = _rocket(tmp_path, drogue=1.5, main=0.5)
    assert rocket.drogue.deploy_delay == 1.5 and rocket.recovery.deploy_delay == 0.5
    path = tmp_path / "late.ork"
    path.write_text(DUAL.format(drogue=600, main=0), encoding="utf-8")
    with pytest.raises(InputError, match="Drogue.deploydelay"):
        load(path)


@pytest.mark.parametrize("method", ["point", "rigid", "memo"])
def test_a_drogue_at_apogee_opens_its_delay_after_it(tmp_path, method):
    """Apogee + 2 s: the drogue opens 2 s after the ballistic apogee (it coasts over the top with nothing out), and
    with no delay at the apogee itself."""
    on_time = fly(_rocket(tmp_path), LAUNCH, method=method)
    late = fly(_rocket(tmp_path, drogue=2.0), LAUNCH, method=method)
    assert on_time.ejection.time == pytest.approx(on_time.coast_apogee.time, abs=STEP[method])
    assert late.coast_apogee.time == pytest.approx(on_time.coast_apogee.time, abs=1e-9)
    assert late.ejection.time == pytest.approx(late.coast_apogee.time + 2.0, abs=STEP[method])
    assert late.ejection.altitude < late.coast_apogee.altitude


@pytest.mark.parametrize("method", ["point", "rigid"])
def test_a_charge_then_a_delay(tmp_path, method):
    """After the motor's ejection charge (burnout + its 4 s here): the opening 1 s after the charge."""
    rocket = _rocket(tmp_path)
    rocket = dataclasses.replace(rocket, drogue=None, recovery=dataclasses.replace(
        rocket.drogue, deploy="ejection", deploy_delay=1.0))
    flight = fly(rocket, LAUNCH, eject="delay", delay=4.0, method=method)
    assert flight.ejection.time == pytest.approx(flight.burnout.time + 4.0 + 1.0, abs=STEP[method])
    # the charge's delay that would open it at apogee is 1 s shorter than the coast to it
    assert flight.ideal_delay == pytest.approx(flight.coast_apogee.time - flight.burnout.time - 1.0, abs=1e-6)


@pytest.mark.parametrize("method", ["point", "rigid", "memo"])
def test_a_main_at_its_altitude_opens_its_delay_after_falling_through_it(tmp_path, method):
    """The main set for 150 m and 3 s: the flight is the same to 150 m; the main opens 3 s later, lower by the
    drogue's sink rate × 3 s (memo eq. 26, that rate the undelayed flight's just above 150 m, within 1 %)."""
    on_time = fly(_rocket(tmp_path), LAUNCH, method=method)
    late = fly(_rocket(tmp_path, main=3.0), LAUNCH, method=method)
    assert on_time.main_deployment.altitude == pytest.approx(150.0, abs=0.5 if method == "memo" else 1e-3)
    assert late.main_deployment.time == pytest.approx(on_time.main_deployment.time + 3.0, abs=STEP[method] + 1e-3)
    drop = on_time.main_deployment.altitude - late.main_deployment.altitude
    assert drop == pytest.approx(on_time.drogue_rate * 3.0, rel=0.01)
    # and lands sooner: 3 s more under the drogue, the drop less under the main (its sink rate at the ground)
    assert late.landing.time == pytest.approx(on_time.landing.time + 3.0 - drop / on_time.descent_rate, abs=0.2)


def test_analyze_says_the_opening_after_apogee_is_the_devices_delay(run_cli, tmp_path):
    """The ejection check of an apogee drogue + 3 s: 3 s late, said as the device's delay, not as an apogee
    ejection that "fires 3.0 s after apogee"."""
    import json
    path = tmp_path / "late.ork"
    path.write_text(DUAL.format(drogue=3, main=0), encoding="utf-8")
    code, out, err = run_cli("analyze", path, "--json")
    assert code == 0, err
    check = next(c for c in json.loads(out)["checks"] if c["name"] == "ejection_delay")
    assert check["value"] == pytest.approx(3.0, abs=0.05) and check["status"] == "warn"   # (its fixed-step flight)
    assert "The ejection at apogee plus the device's 3 s deployment delay opens it 3.0 s after apogee" in \
        check["message"], check["message"]


def test_a_motor_delay_and_a_device_delay_are_said_to_open_it_not_to_fire(run_cli, write_design):
    """epr1_rocket.ork (a C6-3, the chute's deploydelay 3 s) read "The 3 s delay fires 0.3 s after apogee": its
    charge fires 2.7 s before apogee, and it is the opening, 3 s later, that is 0.3 s after it."""
    import json
    from conftest import EXAMPLES
    text = (EXAMPLES / "alpha.toml").read_text()
    text = text.replace("cd = 0.8 ", "deploy_delay = 1\ncd = 0.8 ", 1).replace('file = "Estes_C6.eng"',
                                                                            'designation = "C6-5"')
    code, out, err = run_cli("analyze", write_design(text), "--json")
    assert code == 0, err
    check = next(c for c in json.loads(out)["checks"] if c["name"] == "ejection_delay")
    assert check["message"].startswith("The 5 s delay plus the device's 1 s deployment delay opens it "), check


@pytest.mark.parametrize("method", ["point", "rigid", "memo"])
def test_a_main_whose_delay_outlasts_the_fall_never_opens_and_is_a_no_go(tmp_path, method):
    """A main set for 150 m and 60 s (the longest deploydelay read): under the drogue it is down from 150 m in about
    20 s, so it lands before the main opens. It was a go, its landing "7.6 m/s: a 2539 mm parachute gives 4.5 m/s",
    the main in the bay never said; with no drogue a 67 m/s ballistic landing was a go too."""
    from windtunnel import analyze
    from windtunnel.checks import assess
    on_time = fly(_rocket(tmp_path), LAUNCH, method=method)
    late_rocket = _rocket(tmp_path, main=60.0)
    late = fly(late_rocket, LAUNCH, method=method)
    assert 150.0 / on_time.drogue_rate < 60.0                      # the fall from 150 m is shorter than the delay
    assert late.main_deployment is None and late.descent_rate == pytest.approx(on_time.drogue_rate, rel=0.05)
    assert any(w.startswith("the main never opens: set for 150 m and 60 s") for w in late.warnings)
    if method == "point":
        for rocket in (late_rocket, dataclasses.replace(late_rocket, drogue=None)):
            assessed = assess(analyze(rocket))
            check = next(c for c in assessed.checks if c.name == "main_opening")
            assert check.status == "fail" and assessed.ready == "no-go" and "never opens" in check.message


def test_an_apogee_ejection_with_no_delay_is_not_called_the_devices_delay(run_cli, tmp_path):
    """The memo's 5 ms steps put its apogee ejection up to a step (0.005 s) after the apogee: "at apogee", never
    "the device's deployment delay" of a device that has none (the words followed that rounding, not the file)."""
    for drogue, said in ((0.0, False), (3.0, True)):
        path = tmp_path / f"d{drogue:g}.ork"
        path.write_text(DUAL.format(drogue=drogue, main=0), encoding="utf-8")
        code, out, err = run_cli("fly", path, "--method", "memo")
        assert code == 0, err
        assert ("the device's deployment delay: " in out) is said and ("at apogee, " in out) is not said, out


def test_a_main_that_never_opens_leaves_the_descent_to_what_did_open(tmp_path):
    """Beside "the main never opens", the descent check advised "It lands at 7.6 m/s: a 2539 mm parachute gives
    4.5 m/s" (the main's own size scaled, as if it had opened), and with no drogue "a 2.236e+04 mm parachute"
    for a 67 m/s fall; the flight's eq. 26 speed was the main's. Each now says what it lands under: the drogue
    alone (its eq. 26 speed, memo eq. 26 by hand), or a free fall, a no-go as with no recovery device."""
    import math

    from windtunnel import analyze
    from windtunnel.checks import assess
    from windtunnel.flight import drag as drag_mod
    from windtunnel.flight.atmosphere import G0
    from windtunnel.flight.vehicle import Vehicle, structure_mass
    late = _rocket(tmp_path, main=60.0)
    for rocket in (late, dataclasses.replace(late, drogue=None)):
        flight = fly(rocket, LAUNCH, method="point")
        checks = {c.name: c for c in assess(analyze(rocket)).checks}
        descent = checks["descent_rate"]
        assert checks["main_opening"].status == "fail" and "parachute would give" not in descent.message
        assert "main never opens" in descent.message
        assert descent.number == pytest.approx(flight.descent_rate, rel=0.01)   # (the checks' own flight)
        if rocket.drogue is None:
            assert descent.status == "fail" and "falling free" in descent.message and flight.terminal_speed is None
            continue
        assert "under the drogue alone" in descent.message
        # memo eq. 26 under the drogue alone: V = sqrt(2 m g / (ρ C_D π d²/4)), at the ground's density
        m = Vehicle(rocket, drag_mod.build(rocket), LAUNCH.atmosphere, structure_mass(rocket)).mass(flight.landing.time)
        d = rocket.drogue
        v = math.sqrt(2 * m * G0 / (LAUNCH.atmosphere.fast(0.0)[0] * d.cd * math.pi * d.diameter**2 / 4))
        assert flight.terminal_speed == pytest.approx(v, rel=1e-3)
        assert flight.descent_rate == pytest.approx(v, rel=0.02)


def test_a_motor_s_own_charge_before_an_apogee_deployment_is_judged(write_design, run_cli):
    """deploy = "apogee" (electronics) on a C6-0 read "deploys at 0.0 m/s" and GO: its charge fires at burnout,
    5.5 s before apogee at 130 m/s, whatever the electronics do. An early charge is judged as a flown one: a
    booster's a no-go, a C6-3's 2.5 s early a warning; a C6-5's 0.5 s early (a backup) and a plugged C6-P pass."""
    import json

    from conftest import EXAMPLES
    text = (EXAMPLES / "alpha.toml").read_text()
    assert "\ndiameter = 300" in text
    design = write_design(text.replace("\ndiameter = 300", '\ndeploy = "apogee"\ndiameter = 300', 1))

    def charge_check(motor):
        doc = json.loads(run_cli("analyze", design, "--motor", motor, "--json")[1])
        return {c["name"]: c for c in doc["checks"]}.get("motor_charge"), doc["ready"]
    (booster, no), (early, _), (backup, _), (plugged, go) = (charge_check(m) for m in ("C6-0", "C6-3", "C6-5", "C6-P"))
    assert booster["status"] == "fail" and no == "no-go" and "C6-0's own charge fires 5.52 s before apogee" in \
        booster["message"]
    assert early["status"] == "warn" and early["value"] == pytest.approx(-2.5, abs=0.1)
    assert backup["status"] == "pass" and "within 1 s of apogee" in backup["message"]   # (flown at the charge)
    assert plugged is None and go == "go"
    out = run_cli("fly", design, "--motor", "C6-0")[1]
    assert "own charge fires" in out and "(analyze: no-go)" in out


# The Estes Alpha III (kit 1256) in inches and ounces, its parachute deployed by electronics at apogee, on a C6-5
ALPHA_III_APOGEE = """
name = "Alpha III"
units = { length = "in", mass = "oz" }
[[component]]
kind = "nose"
shape = "ogive"
length = 2.75
diameter = 0.976
thickness = "1/16 in"
material = "polystyrene"
[[component]]
kind = "body"
length = 9.0
diameter = 0.976
thickness = 0.021
material = "cardboard"
[[fins]]
kind = "trapezoidal"
count = 3
root_chord = 2.0
tip_chord = 1.0
span = 1.75
sweep = 1.2
thickness = 0.08
material = "polystyrene"
[[mass]]
name = "parachute"
mass = 0.3
position = 4
[motor]
designation = "C6-5"
mount_diameter = 0.72
[recovery]
kind = "parachute"
diameter = 12
deploy = "apogee"
"""


def test_an_early_motor_charge_under_electronics_is_flown_where_it_deploys(write_design, run_cli):
    """deploy = "apogee" on a C6-5 whose charge fires 1.04 s before apogee: fly showed "ejection 7.91 s, 379 m,
    0.0 m/s … at apogee" beside a warning that the charge deploys it 1.1 s early, and analyze passed
    deployment_speed at 0.2 m/s beside motor_charge's 10 m/s. The charge deploys it: flown there, fly's rows,
    its warning and analyze's checks say one speed and one time off apogee, to 0.01 s."""
    import json
    import re

    design = write_design(ALPHA_III_APOGEE)
    doc = json.loads(run_cli("analyze", design, "--json")[1])
    found = {c["name"]: c for c in doc["checks"]}
    speed, charge = found["deployment_speed"], found["motor_charge"]
    assert speed["value"] > 5 and f"at {speed['value']:.1f} m/s" in charge["message"], (speed, charge)
    assert charge["status"] == "warn" and found["ejection_delay"]["status"] == "info"
    early = -charge["value"]
    assert f"fires {early:.2f} s before apogee" in charge["message"]
    out = run_cli("fly", design)[1]
    row = re.search(r"\n  ejection +([\d.]+) s, \d+ m, ([\d.]+) m/s.*\n +delay 5 s \(the motor's own charge, ahead of "
                    r"the electronics\), ([\d.]+) s before apogee", out)
    assert row is not None, out
    said = re.search(r"warning: The C6-5's own charge fires ([\d.]+) s before apogee, at ([\d.]+) m/s", out)
    assert said is not None and said.groups() == (row.group(3), row.group(2)), out
    assert "ejection 1." not in out   # (no second warning of the same early ejection, rounded otherwise)


def test_a_sustainer_s_own_motor_is_the_one_its_recovery_is_judged_by(write_design, run_cli):
    """A two-stage's sustainer on a C6-0: its charge fires at its burnout (139 m/s), lighting nothing, and analyze
    said GO, judging the stack's booster ("a stack's booster lights the stage above"); with deploy = "apogee" no
    motor_charge was checked either. An .ork's delay under an apogee deployment (OpenRocket fires no charge there)
    is a warning to check the motor is plugged, not a no-go."""
    import json

    from conftest import EXAMPLES, ROOT

    def checks(design, *args):
        doc = json.loads(run_cli("analyze", design, "--json", *args)[1])
        return doc["ready"], {c["name"]: c for c in doc["checks"]}
    two = EXAMPLES / "two_stage.toml"
    ready, found = checks(two, "--motor", "1=C6-0")
    assert ready == "no-go" and found["ejection_delay"]["status"] == "fail" and "booster motor" in \
        found["ejection_delay"]["message"]
    text = two.read_text()
    assert text.count("[stage.recovery]") == 1
    apogee = write_design(text.replace("[stage.recovery]", '[stage.recovery]\ndeploy = "apogee"'))
    ready, found = checks(apogee, "--motor", "1=C6-0")
    assert ready == "no-go" and found["motor_charge"]["status"] == "fail"
    assert "motor_charge" not in checks(apogee, "--motor", "1=C6-7")[1]
    ork = checks(ROOT / "tests" / "data" / "ork" / "two-stage-high-power-rocket.ork")[1]["motor_charge"]
    assert ork["status"] == "warn" and ork["message"].startswith("If a charge is in it")


def test_a_delay_written_with_its_unit_is_read(run_cli, write_design):
    """`delay = "5 s"` and `deploy_delay = "1 s"` were refused ("must be a number"), the unit natural to write."""
    from conftest import EXAMPLES
    text = (EXAMPLES / "alpha.toml").read_text().replace('file = "Estes_C6.eng"', 'designation = "C6"')
    bare = write_design(text.replace('designation = "C6"', 'designation = "C6"\ndelay = 5', 1).replace(
        "cd = 0.8 ", "deploy_delay = 1\ncd = 0.8 ", 1), name="bare.toml")
    said = write_design(text.replace('designation = "C6"', 'designation = "C6"\ndelay = "5 s"', 1).replace(
        "cd = 0.8 ", 'deploy_delay = "1 s"\ncd = 0.8 ', 1), name="said.toml")
    assert load(bare).motor.delay == load(said).motor.delay == 5.0
    assert load(bare).recovery.deploy_delay == load(said).recovery.deploy_delay == 1.0


def test_fly_gives_the_charge_and_the_deployment_after_it_as_rows_of_their_own(tmp_path, run_cli):
    """A parachute opening 3 s after the motor's charge (an .ork's deploydelay): fly's one "ejection" row gave the
    opening (7.70 s) while the memo column beside it gave the charge (4.70 s), and "ideal 2.70 s" without saying it
    is the motor's delay that with the device's 3 s deploys at apogee. Now a row for each event, in both columns,
    and the charge in --json."""
    from conftest import EXAMPLES
    text = (EXAMPLES / "alpha.toml").read_text().replace('[recovery]\n', '[recovery]\ndeploy_delay = 3\n')
    design = tmp_path / "alpha.toml"
    design.write_text(text)
    code, out, err = run_cli("fly", design, "--delay", "3")
    assert code == 0, err
    data = json.loads(run_cli("fly", design, "--delay", "3", "--json")[1])
    f, hand = data["flight"], data["hand_method"]
    assert f["charge"]["time"] == pytest.approx(f["ejection"]["time"] - 3.0, abs=1e-9)
    assert f["charge"]["time"] == pytest.approx(f["burnout"]["time"] + 3.0, abs=0.01)
    rows = {line[2:22].strip(): line for line in out.splitlines() if line.startswith("  ") and line[2:3] != " "}
    charge, opening = rows["ejection (charge)"], rows["deployment"]
    assert f"{f['charge']['time']:.2f} s, {f['charge']['altitude']:.0f} m" in charge
    assert charge.rstrip().endswith(f"{hand['ejection_time']:.2f} s, {hand['ejection_altitude']:.0f} m")
    assert f"{f['ejection']['time']:.2f} s" in opening and "at the charge (no deployment delay)" in opening
    assert "the device's 3 s deployment delay after it: " in out
    assert f"(ideal {f['ideal_delay']:.2f} s: with the device's 3 s deployment delay, it deploys at apogee)" in out
    plain = json.loads(run_cli("fly", EXAMPLES / "alpha.toml", "--delay", "3", "--json")[1])   # no device delay
    assert plain["flight"]["charge"] is None
    assert "ejection (charge)" not in run_cli("fly", EXAMPLES / "alpha.toml", "--delay", "3")[1]
