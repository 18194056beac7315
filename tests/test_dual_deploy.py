"""Dual deploy: a drogue (or a free fall) from the first event, the main opening as it falls through its
altitude (OpenRocket's "altitude" deployevent), against OpenRocket's stored flights and memo eq. 26."""
import json
import math
from pathlib import Path

import numpy as np
import pytest

from windtunnel import load
from windtunnel.flight import drag as drag_mod
from windtunnel.flight.staging import fly_staged
from windtunnel.flight.trajectory import Launch, fly
from windtunnel.flight.vehicle import Vehicle, structure_mass
from windtunnel.inputs.ork import container
from windtunnel.inputs.ork.load import configurations, stack

TWO_STAGE = Path(__file__).parent / "data" / "ork" / "two-stage-high-power-rocket.ork"


def _stored_sustainer(path):
    """Per stored simulation: (config id, rod length, the Sustainer branch's recovery deployment times, ground
    hit time, and its (time, vertical velocity) samples, the Booster's ground hit), from OpenRocket's own
    flight data."""
    for sim in container.parse(path).find("simulations"):
        cond = sim.find("conditions")
        branches = {b.get("name"): b for b in sim.find("flightdata").findall("databranch")}
        branch = branches["Sustainer"]
        types = branch.get("types").split(",")
        rows = np.array([[float(v) for v in p.text.split(",")] for p in branch.findall("datapoint")])
        events = [(float(e.get("time")), e.get("type")) for e in branch.findall("event")]
        yield (cond.findtext("configid"), float(cond.findtext("launchrodlength")),
               [t for t, kind in events if kind == "recoverydevicedeployment"],
               next(t for t, kind in events if kind == "groundhit"),
               rows[:, types.index("Time")], rows[:, types.index("Vertical velocity")],
               next(float(e.get("time")) for e in branches["Booster"].findall("event") if e.get("type") == "groundhit"))


@pytest.mark.parametrize("index", [0, 1])
def test_the_two_stage_ork_lands_when_openrocket_says(index):
    """The sustainer's drogue opens at apogee and its main at 152.4 m: the main's opening within 3 % and the
    landing within 2 % of OpenRocket's stored times (measured −1.3 %/+0.1 % and +0.5 %/+0.4 %), the sink rates
    under each device within 1 % of OpenRocket's vertical velocity there (measured 0.05 %), and the spent
    booster's landing under its own chute within 5 % (−2.4 %/−0.1 %)."""
    config, rod, deployments, ground, t, vz, booster_ground = list(_stored_sustainer(TWO_STAGE))[index]
    number = {c["id"]: c["number"] for c in configurations(TWO_STAGE)}[config]
    staged = fly_staged(*stack(TWO_STAGE, str(number)), Launch(rail_length=rod), drag_mod.build)
    f, t0 = staged.flight, staged.offset
    assert f.main_deployment.altitude == pytest.approx(152.4)
    assert f.main_deployment.time + t0 == pytest.approx(deployments[1], rel=0.03)
    assert f.landing.time + t0 == pytest.approx(ground, rel=0.02)
    under_drogue = -float(np.interp(deployments[1] - 0.5, t, vz))   # OpenRocket keeps the drogue open
    #                                                                   beside the main, as windtunnel does
    under_main = -float(np.interp(ground - 0.5, t, vz))
    assert f.drogue_rate == pytest.approx(under_drogue, rel=0.01)
    assert f.descent_rate == pytest.approx(under_main, rel=0.01)
    _, booster, offset = staged.dropped[0]
    assert booster.landing.time + offset == pytest.approx(booster_ground, rel=0.05)


DUAL = """
name = "dual"
units = {{ length = "mm", mass = "g" }}
[[component]]
kind = "nose"
length = 120
diameter = 41.6
thickness = 2
material = "polystyrene"
[[component]]
kind = "body"
length = 500
diameter = 41.6
thickness = 0.8
material = "cardboard"
[[fins]]
count = 3
root_chord = 100
tip_chord = 50
span = 70
sweep = 50
thickness = 3
material = "plywood"
[[mass]]
name = "altimeter bay"
mass = 60
position = 250
[motor]
designation = "F15"
{recovery}
"""
DROGUE = """[[recovery]]
diameter = 300
deploy = "apogee"
"""
MAIN = """[[recovery]]
diameter = 900
deploy = "altitude"
deploy_altitude = "{altitude}"
"""


def _isa_density(h: float) -> float:
    """The standard atmosphere's density in the troposphere (ISO 2533), kg/m³."""
    return 1.225 * (1 - 2.25577e-5 * h) ** 4.25588


def _terminal(mass: float, diameter: float, h: float, cd: float = 0.8) -> float:
    """Memo eq. 26: V = sqrt(2 m g / (ρ C_D A)), A the canopy's nominal area π d²/4 (under drogue and main
    together: the diameter whose area is the sum of theirs)."""
    return math.sqrt(2 * mass * 9.80665 / (_isa_density(h) * cd * math.pi * diameter**2 / 4))


BOTH = math.hypot(0.9, 0.3)   # the main and the drogue that stays open beside it


@pytest.mark.parametrize("method", ["rigid", "point", "memo"])
def test_sink_rates_under_each_device_are_the_closed_forms(write_design, method):
    rocket = load(write_design(DUAL.format(recovery=DROGUE + MAIN.format(altitude="100 m"))))
    assert rocket.drogue.diameter == pytest.approx(0.3) and rocket.recovery.deploy_altitude == pytest.approx(100)
    flight = fly(rocket, Launch(rail_length=1.0), method=method)
    v = Vehicle(rocket, drag_mod.build(rocket), Launch().atmosphere, structure_mass(rocket))
    m = v.mass(flight.landing.time)
    assert flight.ejection.time == pytest.approx(flight.apogee.time, abs=0.05)    # the drogue at apogee
    main = flight.main_deployment
    assert main.altitude == pytest.approx(100.0, abs=0.05) and main.time > flight.apogee.time
    assert flight.drogue_rate == pytest.approx(_terminal(m, 0.3, 100.0), rel=0.005)
    assert flight.descent_rate == pytest.approx(_terminal(m, BOTH, 0.0), rel=0.005)
    # and the landing time is the descent at each terminal speed, memo eq. 27 (the settling takes a moment)
    expected = (flight.apogee.altitude - 100) / _terminal(m, 0.3, 0.5 * (flight.apogee.altitude + 100)) \
        + 100 / _terminal(m, BOTH, 50.0)
    assert flight.landing.time - flight.apogee.time == pytest.approx(expected, rel=0.02)


def test_a_main_alone_falls_free_to_its_altitude(write_design):
    rocket = load(write_design(DUAL.format(recovery=MAIN.format(altitude="100 m"))))
    assert rocket.drogue is None
    flight = fly(rocket, Launch(rail_length=1.0), method="rigid")
    assert flight.ejection.time == pytest.approx(flight.apogee.time, abs=0.05)    # the altimeter's apogee
    with_drogue = fly(load(write_design(DUAL.format(recovery=DROGUE + MAIN.format(altitude="100 m")),
                                        "drogue.toml")), Launch(rail_length=1.0), method="rigid")
    assert flight.main_deployment.speed > 2 * with_drogue.main_deployment.speed
    assert flight.descent_rate > with_drogue.descent_rate      # the main alone: no drogue beside it


def test_fly_shows_both_deployments(write_design, run_cli):
    path = write_design(DUAL.format(recovery=DROGUE + MAIN.format(altitude="100 m")))
    code, out, err = run_cli("fly", path)
    assert code == 0, err
    assert "main opens" in out and "under the drogue" in out
    data = json.loads(run_cli("fly", path, "--json")[1])["flight"]
    assert data["main_deployment"]["altitude"] == pytest.approx(100.0, abs=0.05)
    assert data["drogue_descent_rate"] > data["descent_rate"]
    checks = {c["name"]: c for c in json.loads(run_cli("analyze", path, "--json")[1])["checks"]}
    assert checks["main_opening"]["status"] == "pass"


def test_an_export_keeps_the_dual_deploy(tmp_path, write_design, run_cli):
    path = write_design(DUAL.format(recovery=DROGUE + MAIN.format(altitude="100 m")))
    out = tmp_path / "again.toml"
    assert run_cli("export", path, "-o", out)[0] == 0
    again, rocket = load(out), load(path)
    assert again.recovery == rocket.recovery and again.drogue == rocket.drogue


@pytest.mark.parametrize("recovery, field, words", [
    (MAIN.replace('deploy_altitude = "{altitude}"\n', ""), "recovery[0].deploy", "needs deploy_altitude"),
    (DROGUE.replace("[[recovery]]", "[recovery]") + 'deploy_altitude = "100 m"', "recovery.deploy_altitude",
     "goes with deploy"),
    (DROGUE + DROGUE, "recovery", "dual deploy"),
    (DROGUE + MAIN.format(altitude="0.1 mm"), "recovery[1].deploy_altitude", "deployment altitude"),
    # a bare number is in the file's millimetres: 150 mm is no altitude, and the reading that fits is named
    (DROGUE + MAIN.replace('"{altitude}"', "150"), "recovery[1].deploy_altitude", 'did you mean "150 m"?'),
    # quoted, it says no more unit than bare: it was taken as 150 mm, no altitude, without the hint
    (DROGUE + MAIN.replace('"{altitude}"', '"150"'), "recovery[1].deploy_altitude", 'did you mean "150 m"?'),
])
def test_dual_deploy_mistakes_are_one_line(write_design, run_cli, recovery, field, words):
    path = write_design(DUAL.format(recovery=recovery))
    code, out, err = run_cli("fly", path)
    assert code == 2, out
    assert err.count("\n") == 1 and f": {field}:" in err and words in err, err


def test_the_hand_method_descends_under_each_device_in_turn(write_design, run_cli):
    """The memo's hand column (no drag, ground density): the drogue's eq. 26 rate from the ejection to the
    main's altitude, then the main's (beside the drogue) to the ground, and the landing time their sum
    (eq. 27 per device)."""
    path = write_design(DUAL.format(recovery=DROGUE + MAIN.format(altitude="100 m")))
    rocket = load(path)
    hand = json.loads(run_cli("fly", path, "--json")[1])["hand_method"]
    m = Vehicle(rocket, drag_mod.build(rocket), Launch().atmosphere, structure_mass(rocket)).mass(1e3)
    drogue, both = _terminal(m, 0.3, 0.0), _terminal(m, BOTH, 0.0)
    assert hand["ejection_altitude"] > 100
    assert hand["drogue_descent_rate"] == pytest.approx(drogue, rel=1e-3)
    assert hand["descent_rate"] == pytest.approx(both, rel=1e-3)
    assert hand["main_deployment_altitude"] == pytest.approx(100.0)
    opens = hand["ejection_time"] + (hand["ejection_altitude"] - 100) / drogue
    assert hand["main_deployment_time"] == pytest.approx(opens, rel=1e-3)
    assert hand["landing_time"] == pytest.approx(opens + 100 / both, rel=1e-3)
    out = run_cli("fly", path)[1]
    assert (f"{hand['main_deployment_time']:.2f} s, 100 m" in out
            and f"after {drogue:.2f} m/s under the drogue (eq. 26)" in out)


def test_the_hand_method_falls_free_to_a_main_alone(write_design, run_cli):
    """No drogue: from the peak (ejection at apogee, no drag) a free fall to the main, t = √(2Δh/g)."""
    path = write_design(DUAL.format(recovery=MAIN.format(altitude="100 m")))
    rocket = load(path)
    hand = json.loads(run_cli("fly", path, "--json")[1])["hand_method"]
    m = Vehicle(rocket, drag_mod.build(rocket), Launch().atmosphere, structure_mass(rocket)).mass(1e3)
    assert hand["ejection_time"] == pytest.approx(hand["apogee_time"]) and hand["drogue_descent_rate"] is None
    fall = math.sqrt(2 * (hand["apogee_altitude"] - 100) / 9.80665)
    assert hand["main_deployment_time"] == pytest.approx(hand["apogee_time"] + fall, rel=1e-6)
    main = _terminal(m, 0.9, 0.0)
    assert hand["descent_rate"] == pytest.approx(main, rel=1e-3)
    assert hand["landing_time"] == pytest.approx(hand["apogee_time"] + fall + 100 / main, rel=1e-3)


def test_the_main_opens_at_its_speed_through_the_mean_wind_of_the_descent(write_design, run_cli):
    """Under its drogue the rocket drifts with the wind: its main meets the air at little more than its sink rate,
    while its speed over the ground adds the drift. main_opening judged (and fly showed) the speed over the ground;
    the descent is flown in the mean wind (body.descent_of), so that is the wind its airspeed is against."""
    from windtunnel.flight.wind import Wind
    path = write_design(DUAL.format(recovery=DROGUE + MAIN.format(altitude="100 m")))
    wind = Wind(speed=8.0)
    flight = fly(load(path), Launch(rail_length=1.0, wind=wind), method="rigid")
    main = flight.main_deployment
    z, vx, vy, vz = (float(np.interp(main.time, flight.t, r)) for r in (flight.z, flight.vx, flight.vy, flight.vz))
    gx, gy, gz = wind.mean(z)
    assert main.airspeed == pytest.approx(math.sqrt((vx - gx) ** 2 + (vy - gy) ** 2 + (vz - gz) ** 2), rel=1e-6)
    assert main.speed - main.airspeed > 2.0   # the drift the ground speed added
    assert flight.summary()["main_deployment"]["airspeed"] == main.airspeed
    code, out, err = run_cli("analyze", path, "--wind", "8 m/s")
    row = next(line for line in out.splitlines() if line.strip().startswith("main_opening"))
    assert f"falling at {main.airspeed:.1f} m/s through the air" in row, row
    code, out, err = run_cli("fly", path, "--wind", "8 m/s")
    lines = out.splitlines()
    at = next(i for i, line in enumerate(lines) if line.strip().startswith("main opens"))
    assert f"{main.airspeed:.1f} m/s" in lines[at] and f"{main.speed:.1f} m/s over the ground" in lines[at + 1]
