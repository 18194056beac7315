"""A canopy opening judged by its speed through the air (not over the ground) in every flight with a wind; the
dispersion's wind named at its height; a dynamic-stability word that does not reassure beside a low margin; the
envelope's crosswind named at the rail's top."""
import json
import math

import numpy as np
import pytest

import windtunnel
from conftest import EXAMPLES
from windtunnel.commands.fly import _with_motor
from windtunnel.flight.trajectory import Launch, fly
from windtunnel.flight.wind import Wind

H50 = "Ellis Mountain H50-10"
TWENTY_MPH = 20 * 0.44704   # m/s


def _air_at(flight, wind_velocity, t: float) -> tuple[float, float]:
    """(speed over the ground, speed through the air) at ``t`` from the flight's own samples, the wind velocity
    there given by ``wind_velocity(z, t)``: worked out here, apart from the flight's events."""
    z, vx, vy, vz = (float(np.interp(t, flight.t, r)) for r in (flight.z, flight.vx, flight.vy, flight.vz))
    gx, gy, gz = wind_velocity(z, t)
    return math.sqrt(vx * vx + vy * vy + vz * vz), math.sqrt((vx - gx) ** 2 + (vy - gy) ** 2 + (vz - gz) ** 2)


@pytest.fixture(scope="module")
def big_h50():
    return _with_motor(windtunnel.load(EXAMPLES / "big_vonkarman.toml"), H50, None)


def test_the_deployment_speed_in_a_wind_is_through_the_air(big_h50):
    """The big Von Kármán on an H50-10 in 20 mph, weathercocked, still moves upwind as it deploys: 16.7 m/s over
    the ground, but the canopy meets the 17.5 m/s wind at 1225 m head on, 33.8 m/s through the air (the tester's
    figure), over the 30 m/s high-power no-go. deployment_speed was the speed over the ground."""
    wind = Wind(speed=TWENTY_MPH)
    f = fly(big_h50, Launch(wind=wind), method="rigid")
    ground, air = _air_at(f, wind.at, f.ejection.time)
    assert f.ejection.speed == pytest.approx(ground, rel=1e-6)          # the event's own: over the ground
    assert f.deployment_speed == pytest.approx(air, rel=1e-6) and f.ejection.airspeed == f.deployment_speed
    assert f.deployment_speed > 30.0 > 25.0 > f.ejection.speed        # a no-go through the air, a pass over it
    assert f.summary()["ejection"]["airspeed"] == pytest.approx(air, rel=1e-6)   # fly --json's
    calm = fly(big_h50, Launch(), method="rigid")                       # still air: the two are one
    assert calm.deployment_speed == calm.ejection.speed == calm.ejection.airspeed


def test_analyze_and_fly_judge_and_say_the_opening_through_the_air(run_cli, tmp_path, big_h50):
    code, out, err = run_cli("analyze", EXAMPLES / "big_vonkarman.toml", "--motor", H50, "--wind", "20 mph")
    row = next(line for line in out.splitlines() if line.strip().startswith("deployment_speed"))
    f = fly(big_h50, Launch(wind=Wind(speed=TWENTY_MPH)), method="rigid")
    assert "FAIL" in row and f"The parachute deploys at {f.deployment_speed:.1f} m/s through the air" in row, row
    assert "ready: NO-GO" in out, out
    code, out, err = run_cli("fly", EXAMPLES / "big_vonkarman.toml", "--motor", H50, "--wind", "20 mph")
    lines = out.splitlines()
    at = next(i for i, line in enumerate(lines) if line.strip().startswith("ejection "))
    assert f"{f.deployment_speed:.1f} m/s" in lines[at], lines[at]
    assert lines[at + 1].split() == ["through", "the", "air;", f"{f.ejection.speed:.1f}", "m/s", "over", "the",
                                     "ground"], lines[at + 1]
    assert f"recovery deploys at {f.deployment_speed:.0f} m/s through the air" in out
    code, out, err = run_cli("fly", EXAMPLES / "big_vonkarman.toml", "--motor", H50)   # still air: as it was
    assert "over the ground" not in out and "through the air" not in out


def test_a_gusty_deployment_is_through_the_wind_it_flew_there():
    """With turbulence the ejection's airspeed is against the wind the flight flew at that instant, gusts and
    all (wind.at), not the mean wind alone."""
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    wind = Wind(speed=6.0, turbulence=0.3, seed=4)
    f = fly(rocket, Launch(wind=wind), method="rigid")
    _, air = _air_at(f, wind.at, f.ejection.time)
    _, mean_only = _air_at(f, lambda z, t: wind.mean(z), f.ejection.time)
    z, t = f.ejection.altitude, f.ejection.time
    assert math.dist(wind.at(z, t), wind.mean(z)) > 0.3          # a gust blows there
    assert f.deployment_speed == pytest.approx(air, rel=1e-6)
    assert abs(air - mean_only) > 100 * 1e-6 * air and abs(f.deployment_speed - f.ejection.speed) > 1.0


def test_a_motor_charge_before_an_apogee_deployment_is_judged_through_the_air(run_cli, tmp_path):
    """Electronics at apogee, a C6-3's own charge 2.4 s before it: in a 6 m/s wind it opens the canopy at 26.2 m/s
    over the ground, 29.0 through the air (motor_charge and deployment_speed said the ground's)."""
    text = (EXAMPLES / "alpha.toml").read_text()
    text = text.replace('kind = "parachute"', 'kind = "parachute"\ndeploy = "apogee"', 1).replace(
        'file = "Estes_C6.eng"', 'file = "Estes_C6.eng"\ndelay = 3', 1)
    design = EXAMPLES.parent / "examples" / f"_{tmp_path.name}_c63.toml"   # beside its motor file
    design.write_text(text)
    try:
        wind = Wind(speed=6.0)
        f = fly(windtunnel.load(design), Launch(wind=wind), method="rigid")
        assert f.charge_first
        _, air = _air_at(f, wind.at, f.ejection.time)
        code, out, err = run_cli("analyze", design, "--wind", "6 m/s")
    finally:
        design.unlink()
    charge = next(line for line in out.splitlines() if line.strip().startswith("motor_charge"))
    assert f"before apogee, at {air:.1f} m/s through the air" in charge, charge
    assert f.ejection.speed < air - 1.0


def test_a_dispersion_sample_judges_its_opening_through_the_air(run_cli, tmp_path):
    """Each sample flies in its own wind and is assessed as analyze --wind: its deployment_speed fails (it passed,
    at 16.7 m/s over the ground, in every sample)."""
    design = tmp_path / "h50.toml"
    text = (EXAMPLES / "big_vonkarman.toml").read_text()
    assert text.count('designation = "G80-7"') == 1
    design.write_text(text.replace('designation = "G80-7"', 'designation = "H50"\ndelay = 10'))
    table = tmp_path / "d.csv"
    code, out, err = run_cli("dispersion", design, "-n", "2", "--wind", "20 mph±0.01", "--workers", "1", "-o", table)
    assert "checks that fail: deployment_speed 100.0 %" in out, out


def test_dispersion_names_the_height_its_wind_is_given_at(run_cli, tmp_path):
    """The design's [launch] wind_height is where --wind's speed is (not always 10 m): the help, the summary's first
    line and the JSON say it."""
    design = tmp_path / "low.toml"
    design.write_text((EXAMPLES / "alpha.toml").read_text() + '\n[launch]\nwind_height = "2 m"\n')
    code, out, err = run_cli("dispersion", design, "-n", "2", "--wind", "4 m/s±0.01", "--workers", "1")
    assert code == 0, err
    assert "wind given at 2 m with a power profile" in out.splitlines()[0], out
    code, out, err = run_cli("dispersion", design, "-n", "2", "--wind", "4 m/s±0.01", "--workers", "1", "--json")
    assert json.loads(out)["wind_height"] == 2.0
    code, out, err = run_cli("dispersion", EXAMPLES / "alpha.toml", "-n", "2", "--wind", "4 m/s±0.01", "--workers",
                             "1")
    assert "wind given at 10 m with a power profile" in out.splitlines()[0], out
    code, out, err = run_cli("dispersion", "--help")
    assert "Wind at 10 m," not in out and "wind_height (10 m without one)" in " ".join(out.split())


def test_a_low_margin_is_said_beside_a_well_behaved_damping_ratio(run_cli, tmp_path):
    """Short fins and a nose weight: 0.58 cal at rail exit, ζ 0.14: the row read "well behaved"."""
    text = (EXAMPLES / "alpha.toml").read_text().replace("span = 50", "span = 24")
    design = tmp_path / "low.toml"
    design.write_text(text + '\n[[mass]]\nname = "nose weight"\nmass = 0.1\nposition = 40\n')
    code, out, err = run_cli("fly", design)
    f = windtunnel.fly(design)
    margin = f.rail_exit.margin_calibers
    assert margin < 1.0 and f.dynamics.stability[0].regime == "well_behaved"
    row = next(line for line in out.splitlines() if line.strip().startswith("rail exit") and "m/s " in line
               and "guideline" not in line)
    assert "well behaved" not in row and f"but a low margin ({margin:.2f} cal, 1 cal required)" in row, row
    fast = next(line for line in out.splitlines() if line.strip().startswith("max speed") and "m/s " in line
                and "Mach" not in line)
    assert fast.endswith("well behaved"), fast   # its margin there is over 1 cal


def test_the_envelope_names_the_height_of_its_crosswind(run_cli):
    """The crosswind limit is the wind met at rail exit, not the day's wind at 10 m it sits beside: said at both,
    the 10 m figure (compared with the limit) first."""
    code, out, err = run_cli("analyze", EXAMPLES / "supersonic.toml")
    row = next(line for line in out.splitlines() if line.strip().startswith("envelope "))
    assert "warn" in row and " m/s at 10 m (" in row and "m/s at the rail's top): above it the margin falls" in row, row
