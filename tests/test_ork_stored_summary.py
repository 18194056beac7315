"""Our flights against every number OpenRocket stored in the summary of each run it saved (``<flightdata>``'s
maxaltitude, maxvelocity, maxacceleration, maxmach, timetoapogee, optimumdelay, and the landing row), and against
its stored rows: the drag coefficient along each coast, the CP at α ≈ 0, the CG and mass along the burn; for the
reference designs saved by a current OpenRocket (24.12, file version 1.10).

test_ork_parity.py compares the apogees alone, within 5 %; the peaks that set max q, the 15 m/s-style flight checks
and the ejection delay were compared with nothing outside windtunnel. The bounds here are what a wrong drag, thrust,
mass or air would break: measured (bb8272b1, still air as there; OpenRocket's runs were in 2 m/s of wind):
apogee +0.08 … +1.08 %, max velocity +0.01 … +0.39 %, max acceleration −0.62 … +0.16 %, max Mach −0.40 … +0.32 %,
time to apogee −0.64 … +1.18 %, optimum delay −2.50 … +0.28 %, landing vertical speed −0.13 … +0.74 %;
coast C_D −0.17 … +0.82 % on 900 rows.
(simplerocket-v1.2.ork is from OpenRocket 1.1.3, whose outdated run differs from today's OpenRocket on the same
rocket and motor curve: +3.8 % apogee, +6 % max velocity, test_ork_old_summaries.py; it is left to
test_ork_parity.py's 5 %.) The rail-exit and ground-hit speeds are not compared as stored: OpenRocket's are at
the full rod length and in wind (test_ork_compare_flight.py, the descent rate against memo eq. 26 in test_flight.py).
"""
from __future__ import annotations

import math
from pathlib import Path

import pytest

from windtunnel import analyze, load, mass
from windtunnel.aero.barrowman import barrowman
from windtunnel.flight import drag
from windtunnel.flight.trajectory import Launch, fly
from windtunnel.inputs.ork import container
from windtunnel.inputs.ork.load import configurations

DATA = Path(__file__).parent / "data" / "ork"
CURRENT = ["3d-printable-nose-cone-and-fins", "a-simple-model-rocket", "pods-airframes-and-winglets", "tube-fin-rocket"]
# stored key: (what of ours, the bound on ours / stored − 1)
BOUNDS = {"maxaltitude": (lambda f: f.apogee.altitude, 0.015),
          "maxvelocity": (lambda f: f.max_speed, 0.01),
          "maxacceleration": (lambda f: f.max_acceleration, 0.01),
          "maxmach": (lambda f: f.max_mach, 0.01),
          "timetoapogee": (lambda f: f.apogee.time, 0.015),
          "optimumdelay": (lambda f: f.ideal_delay, 0.03)}


def _runs(path):
    """(configuration number, rod length m, rod angle rad, the stored <flightdata>) of each stored run."""
    numbers = {c["id"]: c["number"] for c in configurations(path)}
    root = container.parse(path)
    assert root.get("creator") == "OpenRocket 24.12"
    for sim in root.find("simulations"):
        cond, data = sim.find("conditions"), sim.find("flightdata")
        if data is not None and data.get("maxaltitude") and cond.findtext("configid") in numbers:
            yield (str(numbers[cond.findtext("configid")]), float(cond.findtext("launchrodlength")),
                   math.radians(float(cond.findtext("launchrodangle") or 0)), data)


def _stored_rows(path):
    """(run name, its configuration's Rocket, its stored rows as {column: value}) of each run with stored rows."""
    numbers = {c["id"]: c["number"] for c in configurations(path)}
    for sim in container.parse(path).find("simulations"):
        branch = sim.find("flightdata/databranch")
        if branch is None:
            continue
        types = branch.get("types").split(",")
        rows = [dict(zip(types, (float(v) for v in p.text.split(",")))) for p in branch.findall("datapoint")]
        yield sim.findtext("name"), load(path, config=str(numbers[sim.findtext("conditions/configid")])), rows


@pytest.mark.parametrize("stem", CURRENT)
def test_every_stored_summary_number_of_every_run(stem):
    runs = list(_runs(DATA / f"{stem}.ork"))
    assert runs
    for config, rod, angle, data in runs:
        flight = fly(load(DATA / f"{stem}.ork", config=config), Launch(rail_length=rod, angle=angle))
        for key, (ours, bound) in BOUNDS.items():
            stored = float(data.get(key))
            assert abs(ours(flight) / stored - 1) < bound, (config, key, ours(flight), stored)
        # the descent-rate check's number: OpenRocket's last row's vertical speed (its groundhitvelocity is the
        # total, with the 2 m/s wind in it), within 1 % (measured −0.13 … +0.74 %)
        branch = data.find("databranch")
        last = dict(zip(branch.get("types").split(","), map(float, branch.findall("datapoint")[-1].text.split(","))))
        assert flight.descent_rate == pytest.approx(-last["Vertical velocity"], rel=0.01), config


@pytest.mark.parametrize("stem", CURRENT + ["two-stage-high-power-rocket"])
def test_lift_off_cg_and_mass_are_openrockets_stored_ones(stem):
    """The CG and mass of the first stored row (t = 0) of every run, and of each row to half a second after burnout:
    within 1 mm and 1 g (stored to the mm and the gram; measured at t = 0 −0.47 … +0.25 mm, −0.50 … +0.40 g, along
    the burn −0.61 … +0.72 mm, −0.50 … +0.62 g). test_ork_parity.py's bound is 0.5 % of the length (2 mm
    on these rockets), the width of a motor's CG taken 3.5 mm from its middle. Left out: a motor the file puts
    into its engine block, which windtunnel flies stopped against the block (its warning says so; the pods file's
    C12 and D16, +2.7 and +3.3 mm)."""
    checked = 0
    for name, rocket, rows in _stored_rows(DATA / f"{stem}.ork"):
        if any("where it stops against the block" in w for w in rocket.warnings):
            continue
        assert rows[0]["Time"] == 0.0
        launch = analyze(rocket).launch
        assert launch.cg == pytest.approx(rows[0]["CG location"], abs=1e-3), name
        assert launch.mass == pytest.approx(rows[0]["Mass"], abs=1e-3), name
        checked += 1
        # and along the burn, as the propellant goes (mass.at_time: the margins at rail exit, max q and burnout); not
        # the two-stage's, whose H148R run burns both motors' propellant (test_ork_compare_flight.py)
        for row in [r for r in rows if r["Time"] <= rocket.motor.motor.burn_time + 0.5 and stem in CURRENT]:
            state = mass.at_time(rocket, row["Time"])
            assert state.cg == pytest.approx(row["CG location"], abs=1e-3), (name, row["Time"])
            assert state.mass == pytest.approx(row["Mass"], abs=1e-3), (name, row["Time"])
            checked += 1
    assert checked >= (50 if stem in CURRENT else 2)


# The pods file's wings make its CP depend on the plane of α (35.5 mm between roll 0 and 90°), which OpenRocket takes
# from the wind at each row and does not store: its rows at α → 0 read either (0.342 and 0.307 m).
@pytest.mark.parametrize("stem", [s for s in CURRENT if s != "pods-airframes-and-winglets"])
def test_barrowman_cp_is_openrockets_stored_cp_where_it_flies_at_no_angle(stem):
    """Each stored row of the flight up to half a second after burnout at α under 0.5° and Mach above 0.05 (there
    OpenRocket's "CP location" is its Barrowman CP at that Mach, no body lift): ours at that Mach within 2 mm
    (0.08 cal on a 25 mm body; measured −0.47 … +1.64 mm on 560 rows). test_ork_reference.py checks this
    on the two-stage's sustainer alone (0.5 % of its length, 5 mm); the others only at 5–9° with a body-lift term."""
    checked = 0
    for name, rocket, rows in _stored_rows(DATA / f"{stem}.ork"):
        for row in rows:
            if row["Time"] > rocket.motor.motor.burn_time + 0.5:
                break
            if row["Angle of attack"] < math.radians(0.5) and row["Mach number"] > 0.05:
                checked += 1
                ours = barrowman(rocket, row["Mach number"]).cp
                assert ours == pytest.approx(row["CP location"], abs=2e-3), (name, row["Time"])
    assert checked > 50


@pytest.mark.parametrize("stem", CURRENT)
def test_coast_drag_coefficient_is_openrockets_stored_one(stem):
    """Each stored row of the climb after burnout (thrust 0), at Mach above 0.1 and α under 2° (OpenRocket's
    "Drag coefficient" is its C_D at zero α, the α factor applied after, test_ork_parity.py): our build-up at
    that row's Mach and Reynolds number within 1 %."""
    checked = 0
    for name, rocket, rows in _stored_rows(DATA / f"{stem}.ork"):
        model = drag.build(rocket)
        for row in rows:
            if not (row["Mach number"] > 0.1 and row["Vertical velocity"] > 0 and row["Thrust"] == 0
                    and row["Angle of attack"] < math.radians(2)):
                continue
            checked += 1
            ours = model.cd(row["Mach number"], row["Reynolds number"])
            assert ours == pytest.approx(row["Drag coefficient"], rel=0.01), (name, row)
    assert checked > 50


def test_the_two_stage_flight_is_openrockets_stored_one(run_cli):
    """The two-stage design's I357T → I59WN run (configuration 2; its H148R run is at odds with the file, burning both
    motors' propellant on one's thrust: test_ork_compare_flight.py): the staged apogee, the sustainer's max velocity and
    Mach and the stack's max acceleration within 1 % (measured +0.34, −0.06, −0.07, +0.02 %; test_staging.py's
    bound on the apogee is 5 %)."""
    import json
    path = DATA / "two-stage-high-power-rocket.ork"
    (data,) = [d for config, _, _, d in _runs(path) if config == "2"]
    code, out, err = run_cli("fly", path, "--config", "2", "--json", "--rail", "1.016 m")
    assert code == 0, err
    flight = json.loads(out)["flight"]
    ours = {"maxaltitude": flight["apogee_altitude"], "maxvelocity": flight["upper_stage"]["max_speed"],
            "maxmach": flight["upper_stage"]["max_mach"], "maxacceleration": flight["max_acceleration"]}
    for key, value in ours.items():
        assert value == pytest.approx(float(data.get(key)), rel=0.01), key
