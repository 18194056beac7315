"""``windtunnel dispersion``: the samples' draws, the perturbed rocket, the flights and the summary, against
closed forms (truncated normal, the parallel-axis sums) and a direct rigid flight."""
from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path

import numpy as np
import pytest

from windtunnel import load
from windtunnel.errors import InputError
from windtunnel.studies import dispersion_summary as ds
from windtunnel.lumped import Lumped
from windtunnel.studies.dispersion import DispersionOptions, Uncertainties, draw, run_chunk
from windtunnel.studies.uncertain import Normal, fraction, quantity

from conftest import EXAMPLES

ALPHA = EXAMPLES / "alpha.toml"
SPREADS = ("--wind", "4 m/s±2", "--wind-from", "270±30", "--mass", "±2%", "--cg", "±3 mm", "--cd", "±5%",
           "--angle", "±1", "--impulse", "±3%")


@pytest.fixture(scope="module")
def alpha():
    return load(ALPHA)


def test_the_draws_follow_the_stated_normals():
    """The ± is 1σ; the wind speed a normal truncated at 0, whose mean is μ + σ φ(a)/Φ(a)... with a = μ/σ."""
    u = Uncertainties(wind=Normal(1.0, 2.0), cg=Normal(0.0, 0.003), mass=Normal(1.0, 0.02))
    draws = [draw(u, 7, i) for i in range(4000)]
    wind = np.array([d["wind_speed"] for d in draws])
    a = 0.5
    phi, Phi = math.exp(-a * a / 2) / math.sqrt(2 * math.pi), 0.5 * (1 + math.erf(a / math.sqrt(2)))
    assert wind.min() >= 0
    assert wind.mean() == pytest.approx(1.0 + 2.0 * phi / Phi, abs=0.06)
    cg = np.array([d["cg_shift"] for d in draws])
    assert cg.std() == pytest.approx(0.003, rel=0.05) and abs(cg.mean()) < 0.0002
    assert np.std([d["mass_factor"] for d in draws]) == pytest.approx(0.02, rel=0.05)
    assert len({d["gust_seed"] for d in draws}) == len(draws)


def test_a_sample_depends_on_the_seed_and_its_number_only():
    u = Uncertainties(wind=Normal(4.0, 2.0), angle=Normal(0.0, 1.0))
    assert draw(u, 3, 17) == draw(u, 3, 17)
    assert draw(u, 3, 17) != draw(u, 4, 17) and draw(u, 3, 17) != draw(u, 3, 18)
    # what else is uncertain does not reshuffle a draw
    more = Uncertainties(wind=Normal(4.0, 2.0), angle=Normal(0.0, 1.0), mass=Normal(1.0, 0.02))
    assert draw(more, 3, 17)["wind_speed"] == draw(u, 3, 17)["wind_speed"]


def test_the_lumped_structure_keeps_mass_cg_inertia_and_moves_them_as_asked(alpha):
    from windtunnel import mass
    from windtunnel.analysis import analyze
    lumped = Lumped(alpha)
    same = lumped.sample(1.0, 0.0, 1.0)
    for t in (None, alpha.motor.motor.burn_time):
        a, b = mass.at_time(alpha, t), mass.at_time(same, t)
        assert (b.mass, b.cg, b.inertia) == pytest.approx((a.mass, a.cg, a.inertia), rel=1e-12)
    assert analyze(same).launch_margin.calibers == pytest.approx(analyze(alpha).launch_margin.calibers, rel=1e-12)
    structure = mass.combine(mass.structure_parts(alpha)).mass
    moved = lumped.sample(1.0, 0.004, 1.0)
    assert mass.at_time(moved).cg - mass.at_time(alpha).cg == pytest.approx(0.004, rel=1e-9)
    heavier = lumped.sample(1.05, 0.0, 1.0)
    assert mass.at_time(heavier).mass - mass.at_time(alpha).mass == pytest.approx(0.05 * structure, rel=1e-9)
    stronger = lumped.sample(1.0, 0.0, 1.03).motor.motor
    m = alpha.motor.motor
    assert stronger.total_impulse == pytest.approx(1.03 * m.total_impulse, rel=1e-12)
    assert stronger.burn_time == m.burn_time and stronger.burnout_mass == pytest.approx(m.burnout_mass)
    assert stronger.propellant_mass == pytest.approx(1.03 * m.propellant_mass)


def test_a_sample_without_spread_is_the_rigid_flight_in_that_wind(alpha):
    from windtunnel.flight.trajectory import Launch, fly
    from windtunnel.flight.wind import Wind
    u = Uncertainties(wind=Normal(5.0), wind_from=Normal(300.0))
    rows = run_chunk(alpha, Launch(), u, [0, 1], DispersionOptions())
    direct = fly(alpha, Launch(wind=Wind(speed=5.0, from_bearing=300.0)), method="rigid")
    for row in rows:
        assert not row.get("error")
        assert row["apogee_altitude"] == pytest.approx(direct.apogee.altitude, rel=1e-6)
        assert row["landing_east"] == pytest.approx(direct.landing.x, rel=1e-6)
        assert row["landing_north"] == pytest.approx(direct.landing.y, rel=1e-6)
    # it drifts downwind: a wind from 300° carries it towards 120°
    assert abs(rows[0]["landing_bearing_deg"] - 120.0) < 20.0


def test_the_ellipses_of_a_known_normal_cloud():
    rng = np.random.default_rng(5)
    # σ 300 m along 30° (clockwise from north), 100 m across it
    along, across = rng.normal(0, 300, 20000), rng.normal(0, 100, 20000)
    b = math.radians(30)
    east = 50 + along * math.sin(b) + across * math.cos(b)
    north = -20 + along * math.cos(b) - across * math.sin(b)
    e = ds.ellipse(east, north, 2)
    assert (e["semi_major"], e["semi_minor"]) == pytest.approx((600, 200), rel=0.03)
    assert e["bearing_deg"] == pytest.approx(30, abs=1.5)
    assert (e["east"], e["north"]) == pytest.approx((50, -20), abs=6)
    inside = (along / 300) ** 2 + (across / 100) ** 2 <= 4
    assert inside.mean() == pytest.approx(1 - math.exp(-2), abs=0.01)   # the 2σ ellipse holds 86 %


def test_too_few_landings_draw_no_ellipse():
    """Three landings made a "99 %" ellipse from a three-point covariance (0 m wide with two): none below
    MIN_ELLIPSE_FLIGHTS, and the summary says why."""
    def rows(n):
        return [{"landing_east": float(i), "landing_north": float(i * i), "min_margin_cal": 2.0,
                 **{k: 1.0 for k in ds.SPREAD}, "ready": "go", "failed_checks": ""} for i in range(n)]
    assert ds.summary(rows(3), 1.0)["landing_ellipses"] == []
    assert len(ds.summary(rows(ds.MIN_ELLIPSE_FLIGHTS), 1.0)["landing_ellipses"]) == 3


def test_the_uncertainties_read_as_typed():
    assert quantity("4 m/s±2", "--wind", "speed", "m/s", "wind_speed", "dispersion_wind_sigma") == Normal(4.0, 2.0)
    assert quantity("10 mph +/- 5", "--wind", "speed", "m/s", "wind_speed",
                    "dispersion_wind_sigma") == pytest.approx(Normal(4.4704, 2.2352))
    assert quantity("±3 mm", "--cg", "length", "mm", "dispersion_cg_shift", "dispersion_cg_sigma") == \
        pytest.approx(Normal(0.0, 0.003))
    assert quantity("±30", "--wind-from", None, "deg", "wind_from", "dispersion_bearing_sigma",
                    270.0) == Normal(270.0, 30.0)
    for typed, want in (("W±30", Normal(270.0, 30.0)), ("nw ± 10", Normal(315.0, 10.0)), ("90±5", Normal(90.0, 5.0))):
        assert quantity(typed, "--wind-from", "bearing", "deg", "wind_from",
                        "dispersion_bearing_sigma") == want
    # an angle with its degrees written ("±1°", "5 deg ± 1 deg") was "not a number ± its spread"
    for typed, want in (("±1°", Normal(0.0, 1.0)), ("5 deg ± 1 deg", Normal(5.0, 1.0)), ("5°±1", Normal(5.0, 1.0))):
        assert quantity(typed, "--angle", None, "deg", "rail_angle", "dispersion_angle_sigma") == want
    assert quantity("270°±30°", "--wind-from", "bearing", "deg", "wind_from",
                    "dispersion_bearing_sigma") == Normal(270.0, 30.0)
    with pytest.raises(InputError, match='such as "5±1"'):
        quantity("±one", "--angle", None, "deg", "rail_angle", "dispersion_angle_sigma")
    assert fraction("±2%", "--mass") == Normal(1.0, 0.02)
    for bad in ("4 m/s±", "4±2±1", "fast±2"):
        with pytest.raises(InputError):
            quantity(bad, "--wind", "speed", "m/s", "wind_speed", "dispersion_wind_sigma")
    for bad in ("2%", "±two", "±50%"):
        with pytest.raises(InputError):
            fraction(bad, "--mass")


@pytest.mark.parametrize("typed, said", [("±300%", "300 % is outside 0–30 %"), ("±-2%", "-2 % is outside 0–30 %"),
                                         ("±0.5", "50 % is outside 0–30 %")])
def test_a_relative_spread_out_of_range_is_told_in_percent_as_typed(typed, said):
    """It said "3 is outside 0–0.3" of a typed ±300%."""
    with pytest.raises(InputError, match=said):
        fraction(typed, "--impulse")


@pytest.mark.parametrize("args, field", [
    (("-n", "0"), "-n"), (("-n", "-5"), "-n"), (("--wind", "4 m/s±"), "--wind"), (("--mass", "2%"), "--mass"),
    (("--cg", "±3 parsecs"), "--cg"), (("--angle", "±x"), "--angle"),
    (("--scheduler", "127.0.0.1:1", "--timeout", "0.5"), "--scheduler"),
    # a spread of no wind: every sample flew the same still air (fly refuses them so)
    (("--wind-from", "270±30"), "--wind-from: of no wind"), (("--turbulence", "10%"), "--turbulence: of no wind")])
def test_bad_inputs_are_one_line_and_exit_2(run_cli, args, field):
    code, out, err = run_cli("dispersion", ALPHA, "-n", "3", *args)
    assert code == 2
    assert len(err.strip().splitlines()) == 1 and field in err and "Traceback" not in err


def test_the_command_writes_samples_summary_and_plot(run_cli, tmp_path):
    out, plot = tmp_path / "d.csv", tmp_path / "d.png"
    n = ds.MIN_ELLIPSE_FLIGHTS     # enough for the ellipses
    code, text, err = run_cli("dispersion", ALPHA, "-n", n, *SPREADS, "--workers", "1", "-o", out, "--plot", plot)
    assert code == 0, err
    rows = list(csv.DictReader(io.StringIO(out.read_text())))
    assert [int(r["sample"]) for r in rows] == list(range(n)) and not any(r["error"] for r in rows)
    assert all(float(r["wind_speed"]) >= 0 for r in rows)
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "1σ ellipse" in text and "P(no-go)" in text
    code, text, err = run_cli("dispersion", ALPHA, "-n", "4", "--wind", "3±1", "--workers", "1", "--json")
    import json
    doc = json.loads(text)
    assert doc["uncertainties"]["wind_speed"] == {"distribution": "normal", "nominal": 3.0, "sigma": 1.0}
    assert len(doc["rows"]) == 4 and set(doc["summary"]["percentiles"]) >= {"apogee_altitude", "min_margin_cal"}


def test_a_lug_creeping_off_the_pad_has_finite_drag():
    """Swamee–Jain's pole near Re_d 7 once stopped a slightly heavier Alpha on the pad (laminar f = 64/Re)."""
    from windtunnel.flight.drag import lug_cd_area
    from windtunnel.flight.rail import Launch, rail_exit
    alpha = load(ALPHA)
    lug = alpha.lugs[0]
    values = [lug_cd_area(lug, re, 0.0, alpha.length, 5e-6) for re in np.geomspace(1, 1e7, 400)]
    assert all(0 < v <= values[0] for v in values)   # laminar f = 64/Re_d is largest at the smallest Re
    heavier = Lumped(alpha).sample(1.023417942882924, 0.0, 1.0158388972984345)
    assert rail_exit(heavier, Launch()) is not None


def test_a_design_without_a_motor_is_told_where_one_goes(run_cli, tmp_path):
    import re

    from conftest import EXAMPLES
    path = tmp_path / "nomotor.toml"
    path.write_text(re.sub(r"\[motor\][^\[]*", "", (EXAMPLES / "alpha.toml").read_text()))
    code, out, err = run_cli("dispersion", path, "-n", "5", "--workers", "1")
    assert code == 2 and "motor: none, and a dispersion needs one: add [motor] in the design file" in err


def test_one_flight_is_one_flight_and_the_histograms_count_whole_flights(run_cli, tmp_path, monkeypatch):
    """"1 flights" in the summary and the plot's title; "17.5 flights" on a histogram's axis."""
    import matplotlib.pyplot as plt
    shown = []
    monkeypatch.setattr(plt, "close", lambda fig: shown.append(fig))
    code, out, err = run_cli("dispersion", ALPHA, "-n", "1", "--workers", "1", "--plot", tmp_path / "d.png")
    assert code == 0, err
    assert out.startswith("Alpha-like: 1 flight (") and shown[0]._suptitle.get_text() == "Alpha-like: 1 flight"
    code, _, err = run_cli("dispersion", ALPHA, "-n", "40", "--workers", "1", "--wind", "4 m/s±2",
                           "--plot", tmp_path / "d.png")
    assert code == 0, err
    for ax in shown[1].axes[1:]:
        ticks = ax.get_yticks()
        assert len(ticks) > 2 and all(float(t).is_integer() for t in ticks), ticks


@pytest.mark.parametrize("staged", [EXAMPLES / "two_stage.toml",
                                    Path(__file__).parent / "data" / "ork" / "two-stage-high-power-rocket.ork"])
def test_a_staged_rocket_is_dispersed_staged_as_fly_flies_it(run_cli, staged):
    """Flown as one rocket the two-stage example climbed to 100 m on its booster's C6 (staged: 569 m), and
    OpenRocket's two-stage file to 223 m (654 m): every sample a confident wrong apogee and landing. Without a
    spread every sample is fly's staged flight, and its checks analyze's."""
    code, out, err = run_cli("dispersion", staged, "-n", "2", "--workers", "1", "--json")
    assert code == 0, err
    document = json.loads(out)
    rows = document["rows"]
    assert document["staged"] and document["columns"][-4:] == [
        "spent_stage_2_landing_east", "spent_stage_2_landing_north", "spent_stage_2_landing_distance", "error"]
    assert "spent_stage_2_landing_distance" in document["summary"]["percentiles"]
    code, out, err = run_cli("fly", staged, "--json")
    assert code == 0, err
    flight = json.loads(out)["flight"]
    analyzed = json.loads(run_cli("analyze", staged, "--json")[1])
    for row in rows:
        assert not row.get("error")
        assert row["apogee_altitude"] == pytest.approx(flight["apogee_altitude"], rel=1e-6)
        assert row["descent_rate"] == pytest.approx(flight["upper_stage"]["descent_rate"], rel=1e-6)
        assert row["ready"] == analyzed["ready"]
        for status, column in (("fail", "failed_checks"), ("warn", "warned_checks")):
            assert row[column].split() == [c["name"] for c in analyzed["checks"] if c["status"] == status]


def test_a_staged_dispersion_moves_the_flying_configurations_and_flies_them_in_its_wind():
    """Each flying configuration's launch CG moved by the sample's shift (a spent stage falls as built); in a wind the
    sustainer drifts downwind and the margin in the wind is the staged check's (the boost's and the upper
    stage's angles of attack)."""
    from windtunnel.flight.trajectory import Launch
    from windtunnel.inputs.staged import stack
    from windtunnel.studies import dispersion_staged

    pieces = stack(EXAMPLES / "two_stage.toml")
    u = Uncertainties(wind=Normal(6.0), wind_from=Normal(270.0), cg=Normal(0.0, 0.003))
    rows = dispersion_staged.run_chunk(pieces, Launch(), u, [0, 1, 2], DispersionOptions())
    calm = dispersion_staged.run_chunk(pieces, Launch(), Uncertainties(), [0], DispersionOptions())[0]
    for row in rows:
        assert not row.get("error"), row.get("error")
        assert row["landing_east"] > 50.0                        # a wind from the west carries it east
        assert 0.0 < row["wind_margin_cal"] <= row["launch_margin_cal"] + 1e-9
        assert row["alpha_max_deg"] > calm["alpha_max_deg"]
        assert row["launch_cg"] == pytest.approx(calm["launch_cg"] + row["cg_shift"], abs=1e-9)
        assert row["launch_mass"] == pytest.approx(calm["launch_mass"], rel=1e-12)
        # the spent booster, tumbling down from its own low apogee, lands downwind too, nearer the pad
        assert 0.0 < row["spent_stage_2_landing_east"] < row["landing_east"]
        assert row["spent_stage_2_landing_distance"] == pytest.approx(
            math.hypot(row["spent_stage_2_landing_east"], row["spent_stage_2_landing_north"]))
    assert math.isnan(calm["wind_margin_cal"]) and calm["landing_distance"] == pytest.approx(0.0, abs=1e-6)


def test_each_motor_of_a_staged_dispersion_draws_its_own_impulse():
    """Motors are made one by one: the booster's factor and the sustainer's are independent draws, each scaling its
    own motor (the sample flies as the staged flight of the file's pieces with those two motors scaled), and the
    draws a single-stage sample makes come first and unchanged."""
    import dataclasses

    from windtunnel.flight import drag
    from windtunnel.flight.staging import fly_staged
    from windtunnel.flight.trajectory import Launch
    from windtunnel.inputs.staged import stack
    from windtunnel.studies import dispersion_staged
    from windtunnel.lumped import scaled_motor
    from windtunnel.studies.dispersion import draw

    phases, dropped, events = stack(EXAMPLES / "two_stage.toml")
    u = Uncertainties(impulse=Normal(1.0, 0.05))
    rows = dispersion_staged.run_chunk((phases, dropped, events), Launch(), u, [0, 1], DispersionOptions())

    def scaled(rocket, factor):
        return dataclasses.replace(rocket, motor=dataclasses.replace(
            rocket.motor, motor=scaled_motor(rocket.motor.motor, factor)))
    for i, row in enumerate(rows):
        assert not row.get("error"), row.get("error")
        booster, sustainer = row["impulse_factor"], row["impulse_factor_stage_1"]
        assert abs(booster - sustainer) > 1e-4
        single = draw(u, 1, i)
        assert {k: row[k] for k in single} == single
        flown = fly_staged([scaled(phases[0], booster), scaled(phases[1], sustainer)], [scaled(dropped[0], booster)],
                           events, Launch(), drag.build)
        assert row["apogee_altitude"] == pytest.approx(flown.apogee, rel=1e-6)
    assert rows[0]["apogee_altitude"] != pytest.approx(rows[1]["apogee_altitude"], rel=1e-3)


def test_what_it_prints_is_what_its_rows_say(run_cli, tmp_path):
    """The printed probabilities and percentiles, recomputed from the CSV it writes; a landing 1.2 km away is
    printed in metres (it was "1.21e+03")."""
    out = tmp_path / "d.csv"
    code, text, err = run_cli("dispersion", ALPHA, "-n", "24", "--workers", "1", "--wind", "7 m/s±1", "--cg",
                              "+12 mm±6", "-o", out)
    assert code == 0, err
    rows = list(csv.DictReader(out.open()))
    n = len(rows)
    no_go = sum(r["ready"] == "no-go" for r in rows) / n
    below = sum(not float(r["min_margin_cal"]) >= 1.0 for r in rows) / n
    assert 0 < no_go < 1 and f"P(no-go) {100 * no_go:.1f} %; P(smallest margin below 1 cal) {100 * below:.1f} %" in text
    for name in {c for r in rows for c in r["failed_checks"].split()}:
        assert f"{name} {100 * sum(name in r['failed_checks'].split() for r in rows) / n:.1f} %" in text
    landing = np.percentile([float(r["landing_distance"]) for r in rows], (5, 50, 95))
    assert max(landing) > 1000 and "e+0" not in text
    line = next(x for x in text.splitlines() if x.strip().startswith("landing from the pad"))
    assert [float(v) for v in line.split()[-3:]] == pytest.approx(landing, rel=5e-3)


def test_a_bare_cg_spread_is_in_the_designs_unit(run_cli, write_design):
    """`--cg ±0.1` on a design in inches was 0.1 mm (no spread to speak of); analyze's --cg and --rail read a
    bare number in the design's unit, and so does the dispersion's."""
    inches = write_design("""
        name = "inches"
        units = { length = "in", mass = "oz" }
        [[component]]
        kind = "nose"
        length = 3
        diameter = 1
        material = "balsa"
        [[component]]
        kind = "body"
        length = 8
        diameter = 1
        thickness = 0.02
        material = "cardboard"
        [[fins]]
        count = 3
        root_chord = 2
        tip_chord = 1.2
        span = 2
        sweep = 0.8
        thickness = 0.08
        material = "balsa"
        [motor]
        designation = "C6-5"
        """, "inches.toml")
    code, out, err = run_cli("dispersion", inches, "-n", "1", "--workers", "1", "--cg", "±0.1", "--json")
    assert code == 0, err
    assert json.loads(out)["uncertainties"]["cg_shift"]["sigma"] == pytest.approx(0.00254)


def test_a_bare_spread_is_read_as_a_bare_number_is_said_or_asked(run_cli, write_design):
    """`--wind ±2` about a [launch] wind of "10 mph" flew ±2 m/s, and `--cg ±1` in an inch design ±25.4 mm, neither
    said. A bare wind spread is asked for its unit where mph is as likely (a wind typed in mph, a design of inches:
    as a bare --wind is there), a bare --cg is said in the design's unit it is read in; m/s and mm stay silent."""
    text = ALPHA.read_text()
    mph = write_design(text + '\n[launch]\nwind = "10 mph"\n', "mph.toml")
    code, out, err = run_cli("dispersion", mph, "-n", "1", "--workers", "1", "--wind", "±2")
    assert code == 2 and "--wind: '±2'" in err and "typed in mph" in err and '"±2 mph" or "±2 m/s"' in err, err
    code, out, err = run_cli("dispersion", mph, "-n", "1", "--workers", "1", "--wind", "±2 mph", "--json")
    assert code == 0 and json.loads(out)["uncertainties"]["wind_speed"]["sigma"] == pytest.approx(0.89408)
    inches = write_design(text.replace('length = "mm"', 'length = "in"'), "in.toml")
    code, out, err = run_cli("dispersion", inches, "-n", "1", "--workers", "1", "--wind", "±2")
    assert code == 2 and "measures in inches" in err, err
    code, out, err = run_cli("dispersion", inches, "-n", "1", "--workers", "1", "--wind", "4 mph", "--cg", "±0.01")
    assert code == 0 and "cg ±0.01 in → +0 ± 0.254 mm" in out, out + err
    code, out, err = run_cli("dispersion", ALPHA, "-n", "1", "--workers", "1", "--wind", "3±2", "--cg", "±1")
    # (3 ± 2 reaches below 0: the winds flown are said, dispersion_summary._truncated)
    assert code == 0 and "wind 3 ± 2 m/s (truncated at 0: " in out and "m/s), cg +0 ± 1 mm" in out, out + err


def test_a_spread_angle_is_printed_to_its_spreads_decimals():
    """`--wind-from 4.7±0.5` printed "wind_from 5 ± 0.5°": the mean rounded to whole degrees, its spread not."""
    assert ds._normal(Normal(4.7, 0.5), "wind_from") == "4.7 ± 0.5°"
    assert ds._normal(Normal(359.8, 1.0), "wind_from") == "0 ± 1°"   # a bearing: not 360
    assert ds._normal(Normal(270.4, 30.0), "wind_from") == "270 ± 30°"
    assert ds._normal(Normal(12.34, 0.05), "angle") == "12.34 ± 0.05°"


def test_a_sample_that_never_leaves_the_rail_is_a_no_go_in_the_probabilities(run_cli, write_design, tmp_path):
    """The Alpha with 350 g of payload on its C6, its structure ±30 %: the heaviest draws never leave the rail.
    They were left out of every probability ("P(no-go) 0.0 %" with 3 of 20 grounded): each is now assessed as
    analyze assesses it — no-go, thrust-to-weight failing — and counted."""
    heavy = write_design(ALPHA.read_text().replace("mass = 8\n", "mass = 350\n", 1).replace(
        'file = "Estes_C6.eng"', 'designation = "C6-5"'), "heavy.toml")
    out = tmp_path / "d.csv"
    code, text, err = run_cli("dispersion", heavy, "-n", "20", "--mass", "±30%", "--workers", "1", "-o", out)
    assert code == 0, err
    rows = list(csv.DictReader(out.open()))
    grounded = [r for r in rows if "never leaves the launch rail" in r["error"]]
    assert 0 < len(grounded) < len(rows)
    assert all(r["ready"] == "no-go" and "thrust_to_weight" in r["failed_checks"].split() for r in grounded)
    no_go = sum(r["ready"] == "no-go" for r in rows) / len(rows)
    assert no_go >= len(grounded) / len(rows) and f"P(no-go) {100 * no_go:.1f} %" in text
    assert f"{len(grounded)} judged without a flight" in text


def test_a_plot_of_samples_not_flown_says_so(tmp_path, monkeypatch):
    """Every sample grounded: the plot was three empty panels with made-up axes, titled "3 flights"."""
    import matplotlib.pyplot as plt

    from windtunnel.present.dispersion_plot import dispersion_plot
    shown = []
    monkeypatch.setattr(plt, "close", lambda fig: shown.append(fig))
    rows = [{"sample": i, "ready": "no-go", "error": "the rocket never leaves the launch rail"} for i in range(3)]
    dispersion_plot(rows, {}, str(tmp_path / "d.png"), 1.0, "t: 3 flights")
    fig = shown[0]
    assert "3 not flown" in fig._suptitle.get_text()
    assert all(any(t.get_text() == "no sample was flown" for t in ax.texts) for ax in fig.axes)


def test_a_bare_fraction_is_read_aloud(run_cli):
    """`--mass ±0.1` is the fraction 10 % (a bare spread below 1, as documented); meant as 0.1 % it is 100× too wide,
    and nothing said how it was read. The reading is shown where the inputs are listed and warned of, in the text
    and the JSON; the number flown is as before (σ 0.1), and a spread typed with its % is not questioned."""
    code, text, err = run_cli("dispersion", ALPHA, "-n", "2", "--mass", "±0.1", "--cd", "±5%", "--workers", "1")
    assert code == 0, err
    assert "mass ±0.1 → ±10 %" in text and "cd ±5 %" in text, text
    assert "warning: --mass ±0.1 is read as the fraction ±10 %; write ±10% or ±0.1% to say which" in text
    assert "--cd" not in text.split("warning:", 1)[1]
    code, text, err = run_cli("dispersion", ALPHA, "-n", "2", "--impulse", "+/-0.03", "--workers", "1", "--json")
    doc = json.loads(text)
    assert doc["uncertainties"]["impulse_factor"]["sigma"] == pytest.approx(0.03)
    assert doc["warnings"] == ["--impulse ±0.03 is read as the fraction ±3 %; write ±3% or ±0.03% to say which"]
    code, text, err = run_cli("dispersion", ALPHA, "-n", "2", "--mass", "±2", "--workers", "1", "--json")
    assert json.loads(text)["warnings"] == [] and json.loads(text)["uncertainties"]["mass_factor"]["sigma"] == 0.02


def test_what_each_probability_counts_is_said(run_cli, tmp_path):
    """P(smallest margin below 1 cal) 16.7 % beside P(no-go) 0.0 %: the smallest margin counts the one at the angle
    of attack reached in wind, which below 1 cal only warned. A sample's wind is the day's as stated (--wind with
    its spread): below the required margin in it now fails, as analyze --wind (the old "yet go", pinned here, was
    the wrong one), so every sample below 1 cal is a no-go, and the words say so."""
    out, plot = tmp_path / "d.csv", tmp_path / "d.png"
    # the freeform fins' margin falls below 1 cal from α ≈ 9.5°, in winds within the 20 mph the code allows
    freeform = EXAMPLES / "freeform.toml"
    code, text, err = run_cli("dispersion", freeform, "-n", "12", "--wind", "6 m/s±2", "--workers", "1", "-o", out,
                              "--plot", plot)
    assert code == 0, err
    rows = list(csv.DictReader(out.open()))
    below = [r for r in rows if not float(r["min_margin_cal"]) >= 1.0]
    assert below and all(r["ready"] == "no-go" for r in below)
    assert all("margin_in_wind" in r["failed_checks"].split() for r in below if float(r["wind_margin_cal"]) < 1.0)
    assert "no-go counts the samples a check fails in" in text and "below 1 cal it fails there too, as analyze " \
        "--wind" in text and "yet go" not in text, text
    code, text, err = run_cli("dispersion", freeform, "-n", "12", "--wind", "6 m/s±2", "--workers", "1", "--json")
    assert json.loads(text)["summary"]["p_below_required_margin_go"] == 0


@pytest.mark.parametrize("typed, hint", [("±3 in", '; did you mean "±3 mm"?'), ("±3 cm", '; did you mean "±3 mm"?'),
                                         ("-170 mm±1 mm", "")])
def test_a_cg_spread_that_reaches_outside_the_rocket_is_refused(run_cli, typed, hint):
    """`--cg "±3 in"` (meant as mm) on the 270 mm Alpha: 31 of 200 draws put the CG ahead of the nose tip or behind
    the tail, and one 44 mm ahead of the tip was flown and rated go. A shift and spread whose 3σ leave the rocket
    (analyze's --cg range: a tenth of its length to its tail) are refused in one line; a real tolerance passes."""
    code, out, err = run_cli("dispersion", ALPHA, "-n", "3", "--cg", typed, "--workers", "1")
    assert code == 2 and len(err.strip().splitlines()) == 1, err
    assert "--cg" in err and "outside this 270.0 mm rocket (27.0–270.0 mm)" in err and err.strip().endswith(
        hint or "such draws are no build of it"), err
    code, out, err = run_cli("dispersion", ALPHA, "-n", "3", "--cg", "±20 mm", "--workers", "1")
    assert code == 0, err


def test_a_bare_cg_spread_finer_than_a_balance_point_is_a_slip_refused_with_its_reading(run_cli):
    """`--cg "±0.003"` (metres, as the JSON gives lengths) ran as ±0.003 mm in the Alpha's mm: a thousandth of the
    scatter meant, so P(margin below 1 cal) read far too low, with no word."""
    code, out, err = run_cli("dispersion", EXAMPLES / "alpha.toml", "-n", "3", "--workers", "1", "--cg", "±0.003")
    assert code == 2 and "'±0.003' is in the design's mm: 0.003 mm" in err and "as metres it would be 3 mm" in err
    for fine in ("±0.003 m", "±0.5"):   # with its unit, or a plausible bare one: flown
        code, out, err = run_cli("dispersion", EXAMPLES / "alpha.toml", "-n", "3", "--workers", "1", "--cg", fine)
        assert code == 0, err


def test_dispersion_draws_in_the_formats_sweep_and_fly_draw(run_cli, tmp_path):
    """sweep --plot writes .svg and .pdf; dispersion --plot took only .png."""
    svg = tmp_path / "d.svg"
    code, out, err = run_cli("dispersion", EXAMPLES / "alpha.toml", "-n", "3", "--workers", "1", "--wind", "3 m/s±1",
                             "--plot", svg)
    assert code == 0, err
    assert svg.read_text().lstrip().startswith("<?xml")
    code, out, err = run_cli("dispersion", EXAMPLES / "alpha.toml", "-n", "3", "--plot", tmp_path / "d.txt")
    assert code == 2 and "unknown image format" in err


def test_a_bearing_just_west_of_north_reads_0_not_360(run_cli):
    """`--wind-from 359.8` printed "from 360°" and "359.8±30" "wind_from 360 ± 30°"."""
    code, out, err = run_cli("dispersion", EXAMPLES / "alpha.toml", "-n", "2", "--workers", "1", "--wind", "4 m/s",
                             "--wind-from", "359.8", "--mass", "±2%")
    assert code == 0 and "from 0°" in out and "360" not in out, out
    code, out, err = run_cli("dispersion", EXAMPLES / "alpha.toml", "-n", "2", "--workers", "1", "--wind", "4 m/s",
                             "--wind-from", "359.8±30")
    assert code == 0 and "wind_from 0 ± 30°" in out, out


def test_a_cg_shift_of_no_spread_and_a_count_out_of_range_are_said_plainly(run_cli):
    """--cg "+300 mm" said "± 3σ reaches from 484.3 to 484.3 mm" of no spread; -n 0 said "outside 1–1e+06"."""
    code, _, err = run_cli("dispersion", EXAMPLES / "alpha.toml", "--cg", "+300 mm")
    assert code == 2 and "the launch CG, 484.3 mm is outside this 270.0 mm rocket" in err and "3σ" not in err
    code, _, err = run_cli("dispersion", EXAMPLES / "alpha.toml", "-n", "0")
    assert code == 2 and "-n: 0 is outside 1–1,000,000 (flights in one dispersion (-n))" in err


def test_samples_neither_go_nor_no_go_are_counted(run_cli, tmp_path):
    """The Alpha with 80 mm fins is incomplete (a reading of its span as a tip-to-tip width is NO-GO): its
    dispersion said only "P(no-go) 0.0 %" and "no check fails in any sample", which reads as all go."""
    path = tmp_path / "a80.toml"
    path.write_text((EXAMPLES / "alpha.toml").read_text().replace("span = 50", "span = 80"))
    code, out, err = run_cli("dispersion", str(path), "-n", "4", "--mass", "±1%", "--workers", "1")
    assert code == 0, err
    assert "P(incomplete) 100.0 %: neither go nor no-go" in out, out
    code, out, err = run_cli("dispersion", str(path), "-n", "4", "--mass", "±1%", "--workers", "1", "--json")
    assert json.loads(out)["summary"]["p_incomplete"] == 1.0


def test_ellipses_of_landings_on_a_line_from_a_truncated_wind_say_what_they_hold(tmp_path):
    """examples/two_stage.toml, --wind "10 mph±5": its winds drawn below 0 drawn again, the landings are no normal
    scatter, and the plot's "3σ ellipse (~99 %)" reached ~150 m upwind of the pad where none lands. Each ellipse
    now says it is a normal fit and what it holds of the landings (a line's normal share, 99.7 % at 3σ, not the
    plane's 99 %), how far it reaches past them, and the plot draws the landings' own extent beside it."""
    from windtunnel.present import dispersion_plot as dp
    rng = np.random.default_rng(3)
    wind = rng.normal(4.5, 2.2, 400)
    wind = wind[wind >= 0][:200]   # (the redraw: none below 0)
    rows = [{"landing_east": 200 * w, "landing_north": 0.0, "min_margin_cal": 2.0, **{k: 1.0 for k in ds.SPREAD},
             "ready": "go", "failed_checks": ""} for w in wind]
    facts = ds.summary(rows, 1.0)
    east = np.array([r["landing_east"] for r in rows])
    for e in facts["landing_ellipses"]:
        assert e["holds"] == np.mean(np.abs(east - east.mean()) <= e["semi_major"])
        assert e["normal_share"] == pytest.approx(math.erf(e["sigma"] / math.sqrt(2)))
    three = facts["landing_ellipses"][-1]
    assert three["beyond"] == pytest.approx(three["semi_major"] - (east.mean() - east.min()))
    assert east.mean() - three["semi_major"] < 0 < three["beyond"]   # the fit reaches upwind of the pad
    lines = ds.ellipse_lines(facts["landing_ellipses"])
    assert f"holds 100 % of the landings (99.7 % if normal), reaches {three['beyond']:.0f} m past" in lines[2]
    assert lines[3].startswith("  the ellipses are a normal fit to the landings' covariance, not where they can land")
    drawn = {}
    import matplotlib.axes
    legend = matplotlib.axes.Axes.legend

    def kept(self, *args, **kwargs):
        drawn.setdefault("labels", []).extend(self.get_legend_handles_labels()[1])
        return legend(self, *args, **kwargs)
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(matplotlib.axes.Axes, "legend", kept)
        dp.dispersion_plot(rows, facts, str(tmp_path / "d.png"), 1.0, "t")
    assert "3σ normal fit: holds 100 % (99.7 % if normal)" in drawn["labels"]
    assert "the landings' extent" in drawn["labels"] and not any("~99 %" in t for t in drawn["labels"])
    hull = dp._hull(east, np.zeros_like(east))
    assert sorted(dp._line_ends(hull)[:, 0]) == [east.min(), east.max()]


def test_an_ork_dispersion_says_its_saved_simulations_wind_and_rod(run_cli):
    """pods-airframes-and-winglets.ork: "fixed: calm", P(no-go) 0.0 % and no warning, where analyze leads with NO-GO in
    its saved simulation's 2.24 m/s wind and fly notes its 1.22 m rod (here 1 m). Both are now said; stated, neither."""
    pods = Path(__file__).resolve().parent / "data" / "ork" / "pods-airframes-and-winglets.ork"
    code, out, err = run_cli("dispersion", pods, "-n", "1", "--workers", "1", "--json")
    assert code == 0, err
    said = json.loads(out)["warnings"]
    assert any("launched from a 1.22 m rod; here the rail is 1 m" in w for w in said), said
    assert any("flew in wind (2.24 m/s, turbulence 10 %); these flights are in calm air: --wind \"2.235 m/s\" "
               "--turbulence \"10 %\" flies them in it" in w for w in said), said
    printable = pods.with_name("3d-printable-nose-cone-and-fins.ork")   # (its saved rod is the 1 m rail's)
    code, out, err = run_cli("dispersion", printable, "-n", "1", "--workers", "1", "--json", "--wind", "2 m/s")
    assert code == 0 and json.loads(out)["warnings"] == [], err


def test_an_ellipses_centre_is_said_by_its_side_of_the_pad():
    """The README's dispersion printed "centre 599 m east, -24 m north": a centre south (or west) of the pad is said
    so, in whole metres, from the landings' own mean."""
    rng = np.random.default_rng(5)
    rows = [{"landing_east": e, "landing_north": n, "min_margin_cal": 2.0, **{k: 1.0 for k in ds.SPREAD},
             "ready": "go", "failed_checks": ""}
            for e, n in zip(rng.normal(-61.0, 20.0, 100), rng.normal(-24.0, 10.0, 100))]
    facts = ds.summary(rows, 1.0)
    east, north = (round(float(np.mean([r[k] for r in rows]))) for k in ("landing_east", "landing_north"))
    assert east < 0 and north < 0
    for line in ds.ellipse_lines(facts["landing_ellipses"])[:3]:
        assert f"centre {-east} m west, {-north} m south;" in line and "-" not in line.split("centre")[1]
