"""A high-power flyer's certification day: a 98 mm L2 rocket on a 54 mm K motor, dual deploy, an 8 ft rail,
checked against closed forms (the ideal rocket equation, the drag-free coast, memo eq. 26) and the mistakes
such a flyer makes (a main set above the apogee, a main altitude in feet without its unit)."""
import json
import math

import pytest

from windtunnel import load
from windtunnel.flight import drag as drag_mod
from windtunnel.flight.atmosphere import G0
from windtunnel.flight.trajectory import Launch, fly
from windtunnel.flight.vehicle import structure_mass

L2 = """
name = "L2 dual deploy"
units = {{ length = "{unit}", mass = "g" }}
[[component]]
kind = "nose"
shape = "ogive"
length = {nose}
diameter = {dia}
thickness = {wall}
material = "fibreglass"
[[component]]
kind = "body"
length = {body}
diameter = {dia}
thickness = {wall}
material = "fibreglass"
[[fins]]
count = 3
root_chord = {root}
tip_chord = {tip}
span = {span}
sweep = {sweep}
thickness = {fin}
material = "fibreglass"
[[mass]]
name = "avionics bay and recovery"
mass = 1100
position = {bay}
[motor]
designation = "K550W"
mount_diameter = "54.4 mm"
[[recovery]]
diameter = "600 mm"
deploy = "apogee"
[[recovery]]
diameter = "1800 mm"
deploy = "altitude"
deploy_altitude = {main}
[launch]
rail_length = "8 ft"
"""
MM = dict(unit="mm", nose=400, body=1400, dia=98, wall=2, root=250, tip=100, span=110, sweep=120, fin=4, bay=800)
INCHES = {**{k: round(v / 25.4, 4) for k, v in MM.items() if k != "unit"}, "unit": "in"}


def _design(write_design, main='"150 m"', sizes=MM, name="l2.toml"):
    return write_design(L2.format(main=main, **sizes), name)


def test_the_burnout_speed_and_apogee_against_the_closed_forms(write_design):
    """Drag-free and vertical, the burnout speed is the ideal rocket equation less the gravity loss,
    v_b = v_e ln(m0/m1) − g t_b with v_e = I_t/m_prop (the propellant burning in proportion to impulse), and
    the apogee the burnout height plus the coast v_b²/2g; with the drag build-up the apogee must sit well
    below that bound (drag takes most of the coast of a 98 mm rocket leaving burnout at 240 m/s: 35 % of the
    bound here)."""
    rocket = load(_design(write_design))
    motor = rocket.motor.motor
    m0 = structure_mass(rocket) + motor.total_mass
    m1 = m0 - motor.propellant_mass
    v_b = motor.total_impulse / motor.propellant_mass * math.log(m0 / m1) - G0 * motor.burn_time
    near_vacuum = fly(rocket, Launch(rail_length=2.4384), drag=drag_mod.constant(rocket, 1e-6), method="point")
    assert near_vacuum.burnout.speed == pytest.approx(v_b, rel=0.01)
    bound = near_vacuum.burnout.altitude + v_b**2 / (2 * G0)
    assert near_vacuum.apogee.altitude == pytest.approx(bound, rel=0.01)
    real = fly(rocket, Launch(rail_length=2.4384), method="point")
    assert 0.2 * bound < real.apogee.altitude < 0.6 * bound


def test_a_main_set_above_the_apogee_is_said(write_design, run_cli):
    """A main set for 2,500 m on a flight that peaks near 1,900 m opens at apogee beside the drogue (as an
    altimeter fires it, below its altitude at once) and drifts from there: fly warns and analyze's
    main_opening warns, naming both heights; a main set below the apogee still passes."""
    high = _design(write_design, main='"2500 m"')
    code, out, err = run_cli("fly", high)
    assert code == 0, err
    assert "warning: the main is set to open at 2500 m, above the" in out and "at once" in out
    checks = {c["name"]: c for c in json.loads(run_cli("analyze", high, "--json")[1])["checks"]}
    assert checks["main_opening"]["status"] == "warn"
    assert "2500 m, above the" in checks["main_opening"]["message"]
    low = {c["name"]: c for c in json.loads(run_cli("analyze", _design(write_design, name="low.toml"),
                                                    "--json")[1])["checks"]}
    assert low["main_opening"]["status"] == "pass"


@pytest.mark.parametrize("sizes, read", [(INCHES, "500 in"), (MM, "500 mm")])
def test_a_bare_main_altitude_in_a_small_unit_is_asked_about(write_design, run_cli, sizes, read):
    """`deploy_altitude = 500` in an inch file was 12.7 m, accepted: a main opening a second before impact.
    A main needs some 30 m to open (Knacke), so the bare number is refused with the reading that fits."""
    code, out, err = run_cli("fly", _design(write_design, main="500", sizes=sizes))
    assert code == 2, out
    assert f"recovery[1].deploy_altitude: {read} is outside 30–20000 m" in err and 'did you mean "500 ft"?' in err


def test_the_rail_and_the_sea_level_air_are_stated(write_design, run_cli):
    """analyze states the 8 ft rail as 2.44 m (not 2.4384), and that its flights are at sea level: at Black
    Rock (1,190 m) on a 40 °C day fly lands the same rocket faster by √(ρ0/ρ), memo eq. 26."""
    path = _design(write_design)
    out = run_cli("analyze", path)[1]
    assert "rail exit (2.44 m rail)" in out and "flights at sea level, 15 °C" in out
    sea = json.loads(run_cli("fly", path, "--json", "--method", "point")[1])["flight"]["descent_rate"]
    site = json.loads(run_cli("fly", path, "--json", "--method", "point", "--site-altitude", "3904 ft",
                              "--temperature", "40 C")[1])["flight"]["descent_rate"]
    t = 288.15 - 0.0065 * 1190.0                       # ISA troposphere (US Standard Atmosphere 1976)
    rho = 101325.0 * (t / 288.15) ** 5.25588 / (287.053 * 313.15)
    assert site / sea == pytest.approx(math.sqrt(1.225 / rho), rel=0.01)


def test_past_mach_3_the_refusal_says_what_to_do(write_design, run_cli):
    """A 54 mm minimum-diameter dart on a Cesaroni K1440 passes Mach 3: refused (nothing is extrapolated), and
    the line says what to do."""
    path = write_design("""
        name = "dart"
        units = { length = "mm", mass = "g" }
        [[component]]
        kind = "nose"
        shape = "vonkarman"
        length = 285
        diameter = 57.5
        thickness = 2
        material = "fibreglass"
        [[component]]
        kind = "body"
        length = 660
        diameter = 57.5
        thickness = 1.7
        material = "fibreglass"
        [[fins]]
        count = 4
        root_chord = 120
        tip_chord = 50
        span = 50
        sweep = 110
        thickness = 3
        material = "fibreglass"
        [motor]
        designation = "K1440WT"
        """)
    code, out, err = run_cli("analyze", path)
    assert code == 2, out
    assert "above 3" in err and "fly a smaller motor" in err and err.count("\n") == 1


def test_a_mount_wider_than_its_body_is_no_go(write_design, run_cli):
    """`mount_diameter = 54` in an inch file was a 54 in bore inside a 3.86 in body, only "loose" (a warning,
    go): no rocket can be built so. motor_fit fails it and names the reading that fits its motor."""
    path = write_design(L2.format(main='"150 m"', **INCHES).replace('mount_diameter = "54.4 mm"',
                                                                    "mount_diameter = 54"))
    checks = {c["name"]: c for c in json.loads(run_cli("analyze", path, "--json")[1])["checks"]}
    assert checks["motor_fit"]["status"] == "fail"
    assert "wider than the inside of 'body'" in checks["motor_fit"]["message"]
    assert "did you mean 54 mm?" in checks["motor_fit"]["message"]


def test_cesaroni_motors_by_the_names_flyers_use(write_design, run_cli):
    """Cesaroni prints the total impulse first and the adjustable delay inside the name ("2377-K711-WH-18A",
    thrustcurve.org's .rse code): the listing cut it to "2377-K711-WH-18", a name --motor refused, and
    "K711-WH-14" or "CTI K711-WH-14" (the K711 White Thunder cut to 14 s) were unknown. The curve flown is the
    certification file's, 2,374 N·s as thrustcurve.org's index gives it."""
    listing = run_cli("motors", "K711")[1]
    assert "2377-K711-WH-18A " in listing
    for name in ("2377-K711-WH-18A", "K711-WH-14", "CTI K711-WH-14", "Cesaroni K711-WH-10"):
        code, out, err = run_cli("motors", name, "--json")
        assert code == 0, err
        found = json.loads(out)["motors"]
        assert {m["designation"] for m in found} <= {"2377-K711-WH-18A", "K711-WH-18A"}
        assert found[0]["total_impulse"] == pytest.approx(2374.14, abs=0.01)
    code, out, err = run_cli("analyze", _design(write_design), "--motor", "K711-WH-14")
    assert code == 0 and "motor Cesaroni 2377-K711-WH-18A" in out and "delay 14 s" in out, err
    code, _, err = run_cli("fly", "--motor", "K711")
    assert code == 2 and "did you mean K711-WH" in err
    code, _, err = run_cli("motors", "K711-WH-14", "--diameter", "38")
    assert code == 2 and err.count("\n") == 1 and "Traceback" not in err


def test_the_flight_plot_marks_where_the_main_opens(write_design):
    """The plot marked rail exit, burnout, apogee, ejection and landing, but not the main of a dual deploy,
    the kink in the descent two minutes after apogee."""
    from windtunnel.present.flight_plots import flight_figure
    flight = fly(load(_design(write_design)), Launch(rail_length=2.4384), method="point")
    fig = flight_figure(flight)
    fig.canvas.draw()
    texts = " ".join(t.get_text() for ax in fig.axes for t in ax.texts)
    assert f"main opens {flight.main_deployment.time:.1f} s" in texts
    assert flight.main_deployment.time - flight.ejection.time > 60


def test_an_ork_flown_from_another_rail_than_openrocket_s_says_so(run_cli):
    """The two-stage high-power example's first configuration was simulated by OpenRocket from a 10 ft
    (3.048 m) rod, as its <launchrodlength> says; analyze and fly use 1 m unless told (an .ork's simulation
    settings are not the design's), and so warned "rail exit 10.7 m/s, LOW" with no word of the 10 ft rod."""
    from pathlib import Path
    ork = Path(__file__).parent / "data" / "ork" / "two-stage-high-power-rocket.ork"
    out = run_cli("analyze", ork, "--stage", "1")[1]
    assert 'launched from a 3.05 m rod; here the rail is 1 m (--rail "3.048 m"' in out
    assert "launched from" not in run_cli("analyze", ork, "--stage", "1", "--rail", "10 ft")[1]
    assert "launched from" not in run_cli("analyze", ork, "--stage", "1", "--config", "2")[1]   # 1.016 m: the same



def test_the_report_says_on_its_first_page_that_openrocket_flew_from_another_rail(tmp_path):
    """The report's page 1 said NO-GO on the crosswind at the default 1 m rail; that OpenRocket's simulation used a
    10 ft rod (GO there) was on page 8, the method's. The summary's facts now say it beside the rail exit."""
    from pathlib import Path
    from windtunnel.judging.analysis import run
    from windtunnel.inputs import load
    from windtunnel.present.report_summary import _flight_facts
    ork = Path(__file__).parent / "data" / "ork" / "two-stage-high-power-rocket.ork"
    facts = _flight_facts(run(load(ork, stage=1), design=ork))
    rail = next(i for i, line in enumerate(facts) if line.startswith("Rail exit (1 m rail)"))
    assert facts[rail + 1].startswith("OpenRocket's saved simulation of this configuration launched from a 3.05 m rod")


def test_the_hand_method_is_no_bound_for_a_slow_front_loaded_climb(write_design, run_cli):
    """The 5 kg L2 rocket on an H128W (thrust-to-weight 4.4, a curve peaking early) flies higher with drag
    than the memo's drag-free hand column (which flies the average thrust throughout, fig. 9-5): fly says the
    column is no upper bound there; the true drag-free flight of the curve is above both."""
    path = _design(write_design)
    out = run_cli("fly", path, "--motor", "H128W-14", "--method", "point")[1]
    assert "no upper bound" in out
    data = json.loads(run_cli("fly", path, "--motor", "H128W-14", "--method", "point", "--json")[1])
    hand, flown = data["hand_method"]["apogee_altitude"], data["flight"]["apogee"]["altitude"]
    vacuum = json.loads(run_cli("fly", path, "--motor", "H128W-14", "--method", "point", "--cd", "0.01",
                                "--json")[1])["flight"]["apogee"]["altitude"]
    assert hand < flown < vacuum
    assert "no upper bound" not in run_cli("fly", path, "--method", "point")[1]   # on its K550W: 5.5 km, 1.9 km


def test_a_rail_in_feet_as_flyers_write_it(run_cli, write_design):
    """`--rail "8'"` (an 8-foot 1515 rail as it is written on the field) was an unknown unit; '36"' was read."""
    path = _design(write_design)
    for rail in ("8'", "8 ft", '96"'):
        assert f"rail exit ({rail} = 2.44 m rail)" in run_cli("analyze", path, "--rail", rail)[1], rail


def test_a_staged_flights_json_has_its_max_acceleration_as_openrocket_stores_it(run_cli):
    """Staged fly --json had no max_acceleration (flight, upper_stage nor phases) where a single-stage flight's has
    flight.max_acceleration; OpenRocket's saved simulation of this .ork's first configuration says 110.4 m/s²."""
    import xml.etree.ElementTree as ET
    import zipfile
    from pathlib import Path
    ork = Path(__file__).parent / "data" / "ork" / "two-stage-high-power-rocket.ork"
    with zipfile.ZipFile(ork) as z:
        root = ET.fromstring(z.read(z.namelist()[0]))
    stored = float(next(root.iter("simulation")).find("flightdata").get("maxacceleration"))
    code, out, _ = run_cli("fly", ork, "--json", "--rail", "3.048 m")
    flight = json.loads(out)["flight"]
    peaks = [p["max_acceleration"] for p in flight["phases"]] + [flight["upper_stage"]["max_acceleration"]]
    assert code == 0 and flight["max_acceleration"] == max(peaks)
    assert flight["max_acceleration"] == pytest.approx(stored, rel=0.03)
