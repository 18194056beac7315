"""OpenRocket parity: chained auto radii, per-component finish and fin section, motor configurations, the
bundled thrustcurve.org catalogue (RockSim .rse delays and masses) and the motors command."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from windtunnel import analyze, load
from windtunnel.inputs import motors

DATA = Path(__file__).parent / "data" / "ork"
EPR1 = Path("/work/shared/reference/realmesh/epr1_rocket.ork")


@pytest.mark.skipif(not EPR1.exists(), reason="reference mesh folder not present")
def test_openrocket_1503_chained_auto_radii_resolve():
    """Nose (auto) → tube (auto) → transition 25 mm fore: both take 12.5 mm; the tubes after the
    transition (auto, auto) take its 22.6 mm aft end (as OpenRocket 15.03 shows the design)."""
    rocket = load(EPR1)
    radii = {s.name: (s.r_fore, s.r_aft) for s in rocket.body}
    assert radii["Nose cone"][1] == pytest.approx(0.0125)
    assert radii["container"] == pytest.approx((0.0125, 0.0125))
    assert radii["Body tube"] == pytest.approx((0.0113, 0.0113))
    assert radii["hull"] == pytest.approx((0.0113, 0.0113))
    assert analyze(rocket).verdict in ("marginal", "stable", "overstable")
    assert all(s.finish == "rough" for s in rocket.body)          # <finish>rough</finish> on each part


def test_ork_finish_and_cross_section_are_read_per_component():
    rocket = load(DATA / "3d-printable-nose-cone-and-fins.ork")
    assert {s.finish for s in rocket.body} | {f.finish for f in rocket.fins} <= {"rough", "unfinished"}
    assert [f.section for f in rocket.fins] == ["rounded"]
    from windtunnel.flight import drag
    model = drag.build(rocket)
    assert "rough" in model.finish
    # the rough printed finish costs drag against the same rocket painted
    painted = drag.build(rocket, finish="regular")
    assert model.cd(0.2, 1e6) > painted.cd(0.2, 1e6)


def test_rail_buttons_are_buttons():
    rocket = load(DATA / "two-stage-high-power-rocket.ork")
    buttons = [g for g in rocket.lugs if g.kind == "button"]
    assert len(buttons) == 4 and all(0 < g.frontal_area < g.length * g.outer_diameter for g in buttons)


def test_configurations_by_number_and_name():
    path = DATA / "a-simple-model-rocket.ork"
    from windtunnel.inputs.ork.load import configurations
    configs = configurations(path)
    assert [c["name"] for c in configs] == ["[A8-3]", "[B4-4]", "[C6-3]", "[C6-5]", "[C6-7]"]
    assert load(path, config="1").motor.motor.designation == "A8"
    assert load(path, config="[B4-4]").motor.motor.designation == "B4"
    assert load(path).motor.delay == 5      # the default configuration, C6-5


def test_cli_all_configs_flies_the_staged_configurations(run_cli):
    code, out, err = run_cli("analyze", DATA / "a-simple-model-rocket.ork", "--all-configs", "--json")
    assert code == 0, err
    rows = json.loads(out)["motor_configurations"]
    assert [r["motor"] for r in rows] == ["A8", "B4", "C6", "C6", "C6"]
    code, out, err = run_cli("fly", DATA / "two-stage-high-power-rocket.ork", "--all-configs", "--json")
    assert code == 0, err
    rows = json.loads(out)["motor_configurations"]
    assert [r["motor"] for r in rows] == ["H148R → H148R", "I357T → I59WN-P"] and all(r["staged"] for r in rows)


@pytest.mark.parametrize("option", [("--rail", "3 m"), ("--site-altitude", "1400 m"), ("--temperature", "35 C"),
                                    ("--wind", "5 m/s"), ("--cg", "300 mm"), ("--check",)])
def test_all_configs_refuses_an_option_it_would_ignore(run_cli, option):
    """The table is each configuration's static margins: a flight or site option would look applied."""
    code, out, err = run_cli("analyze", DATA / "a-simple-model-rocket.ork", "--all-configs", *option)
    assert code == 2 and option[0] in err and "--config N" in err and "Traceback" not in err


def test_motor_per_stage(run_cli):
    path = DATA / "two-stage-high-power-rocket.ork"
    # (the file's booster H148R flies 0 s: its delay as OpenRocket stores it; the motor is made with 6, 11, 14 s)
    rocket = load(path, motors={1: motors.find("I357T-14"), 2: motors.find("H148R")})
    assert rocket.motor.motor.designation == "H148R"          # the booster (stage 2) burns first
    assert any("I357T" in m.name for m in rocket.masses)
    code, out, err = run_cli("analyze", path, "--motor", "C6-5")
    assert code == 2 and "give each motor with its stage" in err


def test_catalogue_has_the_motors_people_fly():
    b6, delay = motors.find("B6-4")
    assert (b6.manufacturer, delay) == ("Estes", 4.0) and set(b6.delays) == {"2", "4", "6"}
    # the user's .rse of the B6 (18.22 g): the certification .eng is the booster B6-0's (15.6 g, no delay grain)
    assert b6.data_source == "user" and b6.total_mass == pytest.approx(0.01822)
    assert motors.find("B6-0")[0].data_source == "cert"
    a8, _ = motors.find("A8-3")            # a .rse flown (the certification points): its mass burnt with impulse
    assert a8.mass_curve is None and float(a8.mass_at(0.0)) == pytest.approx(a8.total_mass)
    assert float(a8.mass_at(a8.time[-1])) == pytest.approx(a8.burnout_mass)
    e12, _ = motors.find("E12", "Estes")
    assert 25 < e12.total_impulse < 32 and e12.impulse_class == "E"   # not Ellis Mountain's 41 N·s F
    assert [m.designation for m in motors.search("D12-5")] == ["D12"]
    assert all(abs(m.diameter - 0.018) < 5e-4 for m in motors.search("estes", diameter=0.018))


def test_rse_reader_keeps_every_delay_and_the_tabulated_mass():
    from windtunnel.inputs.rse import parse_rse
    text = b"""<engine-database><engine-list>
    <engine code="X5" mfg="Estes" dia="18." len="70." initWt="20." propWt="10." delays="3,5,1000"
     auto-calc-mass="0" auto-calc-cg="false">
    <data><eng-data t="0." f="0." m="10." cg="35."/><eng-data t="1." f="10." m="4." cg="38."/>
    <eng-data t="2." f="0." m="0." cg="40."/></data></engine></engine-list></engine-database>"""
    (m,) = parse_rse(text, "x.rse")
    assert m.delays == ("3", "5", "P")                       # RockSim's 1000 s is a plugged motor
    assert float(m.mass_at(1.0)) == pytest.approx(0.014)     # 10 g empty + 4 g propellant left
    assert float(m.cg_at(1.0)) == pytest.approx(0.038)
    assert m.total_impulse == pytest.approx(10.0)


def test_cli_motors_reads_delays_as_a_person_does(run_cli):
    code, out, err = run_cli("motors", "D12-5")
    assert code == 0, err
    assert "D12" in out and "0, 3, 5, 7 s" in out
    code, out, err = run_cli("motors", "I59WN")
    assert "P (plugged)" in out
    code, out, err = run_cli("fly", DATA / "a-simple-model-rocket.ork", "--motor", "B6-4")
    assert code == 0, err
    assert "Estes B6" in out


def test_openrocket_motor_digest_names_the_bundled_curve():
    """The digests OpenRocket stored in the example files are those of the bundled thrustcurve.org files."""
    import zipfile

    from windtunnel.inputs.motor_digest import digests
    from windtunnel.inputs.motor_catalogue import ARCHIVE, _folder
    from windtunnel.inputs.rse import parse_rse
    with zipfile.ZipFile(_folder() / ARCHIVE) as z:
        c6 = parse_rse(z.read("Estes_C6.rse"), "Estes_C6.rse")[0]
        b6 = parse_rse(z.read("Estes_B6.rse"), "Estes_B6.rse")[0]
    assert "c8743ef3fa99e14a89885cbe0ead47b2" in digests(c6)     # a-simple-model-rocket.ork, every C6
    assert "524787762ca4da7db6dbfb7e43b4cd09" in digests(b6)     # 3d-printable-nose-cone-and-fins.ork, B6
    for n in range(1, 6):
        rocket = load(DATA / "a-simple-model-rocket.ork", config=str(n))
        assert rocket.motor is not None and not any("digest" in w for w in rocket.warnings)


WITH_DATA = ["3d-printable-nose-cone-and-fins", "a-simple-model-rocket", "pods-airframes-and-winglets",
             "tube-fin-rocket", "two-stage-high-power-rocket"]


@pytest.mark.parametrize("stem", WITH_DATA)
def test_compare_at_openrockets_angle_of_attack(stem):
    """The default and the first motor configuration (the A8s fly off the rail at the largest α): OpenRocket's
    stored CG within 0.5 % of the length; its stored CP (at the flight's α, 5–9° here) against ours at that α
    within 1 % (measured on all 18 configurations: +0.1 … +0.85 %), where the α = 0 Barrowman CP is 1.7–6.5 %
    off."""
    from windtunnel.inputs.ork import compare_with_openrocket
    from windtunnel.inputs.ork.load import configurations
    path = DATA / f"{stem}.ork"
    for config in [c for c in configurations(path) if c["default"] or c["number"] == 1]:
        number = str(config["number"])
        c = compare_with_openrocket(analyze(load(path, config=number)), number).extras["openrocket"]
        assert abs(c["difference_percent_of_length"]["cg"]) < 0.5, config["name"]
        assert abs(c["cp_at_alpha_difference_percent_of_length"]) < 1.0, config["name"]
        assert abs(c["cp_at_alpha_difference"]) < abs(c["difference"]["cp"])   # closer than the α = 0 CP
        assert c["alpha_deg"] > 4


def _stored_simulations(path):
    from windtunnel.inputs.ork import container
    root = container.parse(path)
    for sim in root.find("simulations"):
        data, cond = sim.find("flightdata"), sim.find("conditions")
        if data is not None and data.get("maxaltitude"):
            yield cond.findtext("configid"), float(cond.findtext("launchrodlength")), \
                float(cond.findtext("launchrodangle") or 0), float(data.get("maxaltitude"))


# Single-stage designs: OpenRocket's stored apogees (the pods file's A8, C12 and D16 fly OpenRocket's stored
# thrust: no bundled curve is the one it flew).
@pytest.mark.parametrize("stem", ["3d-printable-nose-cone-and-fins", "a-simple-model-rocket", "simplerocket-v1.2",
                                  "pods-airframes-and-winglets"])
def test_stored_apogees_of_single_stage_designs(stem):
    import math

    from windtunnel.flight.trajectory import Launch, fly
    from windtunnel.inputs.ork.load import configurations
    path = DATA / f"{stem}.ork"
    numbers = {c["id"]: c["number"] for c in configurations(path)}
    errors = []
    for config, rod, angle, stored in _stored_simulations(path):
        if config not in numbers:
            continue        # a simulation of no motor configuration (nothing to fly)
        rocket = load(path, config=str(numbers[config]))
        apogee = fly(rocket, Launch(rail_length=rod, angle=math.radians(angle))).apogee.altitude
        errors.append(apogee / stored - 1)
    assert errors and max(abs(e) for e in errors) < 0.05     # measured: within +0.1 … +3.8 %
    assert len(errors) == len(numbers) or stem == "simplerocket-v1.2"    # every configuration flew


def test_a_motor_no_bundled_curve_matches_flies_openrockets_stored_thrust():
    """The pods file's Estes A8 (digest f3a785e1…) is no bundled curve: the closest is named with its quality,
    and the flight uses the thrust and motor mass OpenRocket stored; its impulse is that curve's integral."""
    from scipy.integrate import trapezoid   # numpy's own is numpy 2's; the floor is numpy 1.26

    from windtunnel.inputs.ork import container
    from windtunnel.inputs.ork.motor import stored_thrust
    path = DATA / "pods-airframes-and-winglets.ork"
    rocket = load(path, config="1")
    (warning,) = [w for w in rocket.warnings if "f3a785e1" in w]
    assert "Estes A8 (Estes_A8.rse)" in warning and "RMS" in warning and "+8 %" in warning
    root = container.parse(path)
    stored = stored_thrust(root, rocket_config_id(root, 1))
    assert rocket.motor.motor.total_impulse == pytest.approx(float(trapezoid(stored["thrust"], stored["time"])))
    assert 2.0 < rocket.motor.motor.total_impulse < 2.3                       # not the bundled 2.32 N·s
    assert (rocket.motor.motor.total_mass, rocket.motor.motor.burnout_mass) == pytest.approx((0.014, 0.010))
    quest = load(path, config="4")                                            # Quest C12: not bundled at all
    assert quest.motor is not None and any("not in the bundled library; flown with the thrust" in w
                                           for w in quest.warnings)   # (its warning on the engine block follows)


def rocket_config_id(root, number):
    return root.find("rocket").findall("motorconfiguration")[number - 1].get("configid")


def test_stored_thrust_is_checked_like_a_motor_file(tmp_path):
    """A negative thrust in the stored simulation is one line naming the file and the simulation."""
    import xml.etree.ElementTree as ET

    from windtunnel.errors import InputError
    from windtunnel.inputs.ork import container
    root = container.parse(DATA / "pods-airframes-and-winglets.ork")
    branch = root.find("simulations")[0].find("flightdata/databranch")
    column = branch.get("types").split(",").index("Thrust")
    point = branch.findall("datapoint")[3]
    values = point.text.split(",")
    values[column] = "-5"
    point.text = ",".join(values)
    bad = tmp_path / "bad.ork"
    bad.write_bytes(ET.tostring(root))
    with pytest.raises(InputError) as err:
        load(bad, config="1")
    assert "Simulation 1" in str(err.value) and "Thrust" in str(err.value)


def test_exported_design_flies_the_same_drag(tmp_path):
    """Rail buttons, finishes and fin sections survive the export: the design file's drag is the .ork's."""
    from windtunnel import design_writer
    from windtunnel.flight import drag
    for stem in ("two-stage-high-power-rocket", "3d-printable-nose-cone-and-fins"):
        rocket = load(DATA / f"{stem}.ork")
        out = tmp_path / f"{stem}.toml"
        design_writer.write(rocket, out)
        again = load(out)
        assert [g.kind for g in again.lugs] == [g.kind for g in rocket.lugs]
        for mach, re in ((0.1, 5e5), (0.5, 5e6)):
            assert drag.build(again).cd(mach, re) == pytest.approx(drag.build(rocket).cd(mach, re), rel=1e-9)


def test_design_rail_button_mass_and_drag():
    from windtunnel.flight import drag
    from windtunnel.inputs.design import from_dict
    base = {"units": {"length": "mm", "mass": "g"},
            "component": [{"kind": "nose", "length": 100, "diameter": 40, "material": "balsa"},
                          {"kind": "body", "length": 400, "diameter": 40, "thickness": 1, "material": "cardboard"}]}
    button = {"kind": "button", "diameter": 10, "height": 8, "position": 300, "density": 1400}
    r = from_dict({**base, "lug": [button]})
    (g,) = r.lugs
    assert g.kind == "button" and g.frontal_area == pytest.approx(8e-3 * 10e-3)
    from windtunnel.mass import lug_part   # (computed from its material, not a mass given: structure.mass is None)
    assert g.structure.mass is None
    assert lug_part(g).mass == pytest.approx(1400 * 3.141592653589793 / 4 * 0.01**2 * 0.008)
    notched = from_dict({**base, "lug": [{**button, "side_area": 60}]})
    assert notched.lugs[0].frontal_area == pytest.approx(60e-6)
    assert 0 < drag.build(notched).terms(0.3, 1e6).lugs < drag.build(r).terms(0.3, 1e6).lugs


def test_stored_thrust_of_another_motor_is_not_flown(tmp_path):
    """A simulation left from before the motor was changed (outdated, or of another impulse class than the
    designation) gives no motor: the bundled curve of the designation is used, with its warning."""
    import xml.etree.ElementTree as ET

    from windtunnel.inputs.ork import container
    for change in ("designation", "status"):
        root = container.parse(DATA / "pods-airframes-and-winglets.ork")
        config = rocket_config_id(root, 1)
        if change == "designation":
            motor = next(e for e in root.iter("motor") if e.get("configid") == config)
            motor.find("designation").text = "B6"
        else:
            root.find("simulations")[0].set("status", "outdated")
        path = tmp_path / f"{change}.ork"
        path.write_bytes(ET.tostring(root))
        rocket = load(path, config="1")
        assert "stored" not in rocket.motor.motor.source, change
        assert any("matched by designation" in w for w in rocket.warnings), change


def _stored_rows(path):
    """Every stored datapoint of every simulation in ``path``, as {column: value}."""
    from windtunnel.inputs.ork import container
    for sim in container.parse(path).find("simulations"):
        branch = sim.find("flightdata/databranch")
        if branch is None:
            continue
        types = branch.get("types").split(",")
        for point in branch.findall("datapoint"):
            yield dict(zip(types, (float(v) for v in point.text.split(","))))


def test_axial_drag_at_angle_of_attack_is_openrockets():
    """OpenRocket flies the axial drag coefficient C_A = f(α) C_D0 (Niskanen §3.4.7): its stored "Axial drag
    coefficient" against "Drag coefficient" and "Angle of attack" at every point of every stored flight (α up
    to 114° on the tube-fin rocket's descent) is ours within the columns' rounding (3 decimals); cos α (the
    rigid flight's factor before) is 17 % low already at 10° and up to 0.7 off in C_A."""
    import math

    from windtunnel.flight.drag import axial_factor
    checked = 0
    for stem in WITH_DATA:
        for row in _stored_rows(DATA / f"{stem}.ork"):
            cd, alpha = row["Drag coefficient"], row["Angle of attack"]
            if not (cd > 0.1 and row["Total velocity"] > 3 and math.isfinite(alpha)):
                continue
            checked += 1
            assert axial_factor(alpha) * cd == pytest.approx(row["Axial drag coefficient"], abs=3e-3), (stem, row)
    assert checked > 4000
    assert axial_factor(math.radians(17)) == pytest.approx(1.3) and axial_factor(math.pi / 2) == pytest.approx(0)
    assert axial_factor(math.pi) == pytest.approx(-1.0)       # tail first: the drag still opposes the airflow


@pytest.mark.parametrize("stem", ["3d-printable-nose-cone-and-fins", "a-simple-model-rocket",
                                  "pods-airframes-and-winglets", "tube-fin-rocket"])
def test_reynolds_number_length_is_the_whole_rocket_in_the_airflow(stem):
    """OpenRocket's stored "Reynolds number" is v L/ν with L the span of every aerodynamic part, fins that sweep
    past the tail included (a-simple's and the 3D-printed rocket's reach 25.4 mm aft of the body: L 6–8 % over
    the body's length, which was ours); ν as OpenRocket computes it (AtmosphericConditions: (3.7291e-6 +
    4.9944e-8 T)/ρ). Ours within 1 % (the column's 3 significant digits) at every point climbing faster than
    50 m/s (below, the wind's share of the airspeed shows); and the friction column, which that L sets through the
    roughness limit (R_s/L)^0.2, within 1.5 % (the rest: OpenRocket's code takes f_B = L/r, ours L/d)."""
    import numpy as np

    from windtunnel.flight import drag
    rocket = load(DATA / f"{stem}.ork")
    model = drag.build(rocket)
    lengths, friction = [], []
    for row in _stored_rows(DATA / f"{stem}.ork"):
        if row["Total velocity"] > 50 and row["Vertical velocity"] > 0:   # climbing fast: airspeed ≈ speed
            nu = (3.7291e-6 + 4.9944e-8 * row["Air temperature"]) / row["Air density"]
            lengths.append(row["Reynolds number"] * nu / row["Total velocity"])
            friction.append(model.terms(row["Mach number"], row["Reynolds number"]).friction
                            / row["Friction drag coefficient"] - 1)
    assert len(lengths) > 30
    assert np.asarray(lengths) == pytest.approx(model.length, rel=1e-2)
    assert 0 < min(friction) and max(friction) < 0.015
