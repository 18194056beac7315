"""Everyday slips get a clear error or warning, not a confident wrong answer (issue 11)."""
import json
import math
import re

import pytest

import windtunnel

from conftest import EXAMPLES, ROOT
from test_checks import BASE, variant


def error_line(run_cli, *args) -> str:
    code, out, err = run_cli(*args)
    assert code == 2 and out == "" and "Traceback" not in err, (code, err)
    lines = err.strip().splitlines()
    return lines[-1]


def checks_of(run_cli, path, *args) -> dict:
    code, out, err = run_cli("analyze", path, "--json", *args)
    assert code == 0, err
    return {c["name"]: c for c in json.loads(out)["checks"]} | {"_data": json.loads(out)}


def test_missing_units_names_the_reading_that_fits(run_cli, write_design):
    path = write_design(BASE.replace('units = { length = "mm", mass = "g" }\n', ""))
    line = error_line(run_cli, "analyze", path)
    # In metres the 270 mm rocket is 270 m long; read in mm it is 0.27 m.
    assert line == (f"windtunnel: error: {path}: units: missing; in metres this rocket is 270 m long — add "
                    'units = { length = "mm" } (0.27 m), or "cm" (2.7 m): the unit you measured in')


def test_missing_units_name_both_readings_where_two_make_a_model_rocket(run_cli, write_design):
    """A student's 31 cm rocket with no units line was steered to inches alone (0.787 m): a rocket of another size
    around the same 70 mm motor, had the student obeyed. Both readings are named; the builder knows which."""
    scaled = BASE.replace('units = { length = "mm", mass = "g" }\n', "")
    path = write_design(scaled)
    import tomllib
    length = sum(c["length"] for c in tomllib.loads(scaled)["component"])   # 270 (mm): read here as 27 (cm)
    path.write_text(scaled.replace("length = 70", "length = 7").replace("length = 200", "length = 20"))
    assert length == 270
    line = error_line(run_cli, "analyze", path)
    assert 'this rocket is 27 m long — add units = { length = "in" } (0.686 m), or "cm" (0.27 m)' in line, line


def test_a_units_table_without_a_length_is_checked_as_metres_too(run_cli, write_design):
    """`units = { mass = "g" }` reads every length in metres, as no units table does, but was not checked: an
    inch file's Alpha flew as a 10.6 m, 757 kg rocket, OVERSTABLE, with no word of the units."""
    path = write_design(BASE.replace('units = { length = "mm", mass = "g" }\n', 'units = { mass = "g" }\n'))
    assert error_line(run_cli, "analyze", path) == (
        f"windtunnel: error: {path}: units.length: missing; in metres this rocket is 270 m long — add "
        'length = "mm" to units (0.27 m), or "cm" (2.7 m): the unit you measured in')


def test_missing_units_of_a_rocket_plausible_in_metres_is_fine(run_cli, write_design):
    text = BASE.replace('units = { length = "mm", mass = "g" }\n', 'units = { mass = "g" }\n')
    metres = text.replace("length = 70\n", "length = 0.07\n").replace("length = 200\n", "length = 0.2\n")
    for key, value in (("diameter = 24", "diameter = 0.024"), ("thickness = 1.5", "thickness = 0.0015"),
                       ("thickness = 0.5", "thickness = 0.0005"), ("root_chord = 50", "root_chord = 0.05"),
                       ("tip_chord = 30", "tip_chord = 0.03"), ("span = 50", "span = 0.05"),
                       ("sweep = 20", "sweep = 0.02"), ("thickness = 2", "thickness = 0.002"),
                       ("position = 120", "position = 0.12"), ("mount_diameter = 18", "mount_diameter = 0.018"),
                       ("diameter = 300", "diameter = 0.3")):
        metres = metres.replace(key + "\n", value + "\n")
    metres = metres.replace("diameter = 24\n", "diameter = 0.024\n")
    code, out, err = run_cli("analyze", write_design(metres), "--json")
    assert code == 0, err
    assert json.loads(out)["length"] == pytest.approx(0.27)


def test_a_rocket_outside_5_cm_to_20_m_with_units_is_refused(run_cli, write_design):
    """An 82 m rocket (feet written for mm) only warned, and was analysed, flown and given a verdict: now the
    command refuses it in one line naming the reading that fits, windtunnel.load refuses it in the same words,
    the Python API refuses a Rocket so read (by the bare reader here) in the same words, and the library's check of
    it fails (no-go)."""
    assert "size" not in checks_of(run_cli, write_design(BASE))              # 0.27 m
    feet = write_design(BASE.replace('length = "mm"', 'length = "ft"', 1))
    line = error_line(run_cli, "analyze", feet)
    assert "units: the rocket is 270 ft long, outside the 0.05–20 m" in line and "did you mean" in line
    with pytest.raises(windtunnel.InputError) as refused:
        windtunnel.load(feet)
    assert str(refused.value) in line
    from windtunnel.inputs import load
    rocket = load(feet)
    assert rocket.length == pytest.approx(270 * 0.3048)                     # 82 m
    with pytest.raises(windtunnel.InputError) as given:   # the Python API refuses such a Rocket as load does
        windtunnel.analyze(rocket)
    assert str(given.value) == str(refused.value)
    from windtunnel.analysis import analyze
    from windtunnel.checks import assess
    assessed = assess(analyze(rocket))
    size = next(c for c in assessed.checks if c.name == "size")
    assert size.status == "fail" and assessed.ready == "no-go"


def test_a_design_in_inches_declared_mm_names_its_units_not_a_part(run_cli, tmp_path):
    """The Alpha written in inches under a units table of mm: a 10.6 mm rocket, refused as "the 70 mm motor
    reaches ahead of the nose tip", which sent the user to the motor."""
    text = (EXAMPLES / "alpha.toml").read_text()
    scaled = re.sub(r"^(length|diameter|root_chord|tip_chord|span|sweep|thickness|position|mount_diameter|"
                    r"inner_diameter) = ([\d.]+)", lambda m: f"{m[1]} = {float(m[2]) / 25.4:.4g}", text, flags=re.M)
    path = tmp_path / "inches.toml"
    path.write_text(scaled.replace('file = "Estes_C6.eng"', 'designation = "C6-5"'))
    assert error_line(run_cli, "analyze", path) == (
        f"windtunnel: error: {path}: units: the rocket is 10.63 mm long, outside the 0.05–20 m of model and "
        'high-power rockets; did you mean units = { length = "in" } (0.27 m)?')
    path.write_text(path.read_text().replace('units = { length = "mm", mass = "g" }',
                                             'units = { length = "in", mass = "g" }'))
    assert run_cli("analyze", path)[0] == 0


@pytest.mark.parametrize("old, slip, words", [
    # every diameter in cm in a mm file: the 8 g parachute was asked about, "is a mass in another unit?"
    ("diameter = 24\n", "diameter = 2.4\n", "are its diameters in another unit (270 mm long, 2.4 mm across), or is "
                                              "a mass?"),
    # fins 50 m out (span = 50 in a file of metres): the fins, computed from their size, were called a mass slip
    ("span = 50\n", "span = 50000\n", "'3 trapezoidal fins', is"),
])
def test_a_rocket_denser_than_steel_by_a_size_asks_about_the_size(run_cli, write_design, old, slip, words):
    walls = {"thickness = 1.5\n": "", "thickness = 0.5\n": "thickness = 0.05\n"} if old.startswith("diameter") else {}
    text = BASE.replace(old, slip)
    for wall, thinner in walls.items():
        text = text.replace(wall, thinner)
    path = write_design(text)
    line = error_line(run_cli, "analyze", path)
    assert "more than its outline full of steel" in line and words in line, line
    if old.startswith("span"):
        assert line.endswith("from its size and material: is a size of it in another unit?"), line


def test_a_rocket_denser_than_steel_is_a_mass_in_another_unit(run_cli, write_design):
    """A units table with a length and no mass reads the masses in kg: an 8 kg parachute in a 24 mm rocket was
    "OVERSTABLE", no-go only for its rail exit. The rocket's mass over the volume of its outline (π∫r²dx, closed
    form for the cylinder and the ogive's solid) beyond steel's 8,000 kg/m³ is refused in one line, as a rocket of
    no plausible length is: every margin of it would be wrong; the library's analysis has it as a size check that
    fails."""
    path = write_design(BASE.replace('units = { length = "mm", mass = "g" }', 'units = { length = "mm" }'))
    for command in ("analyze", "report", "fly"):
        line = error_line(run_cli, command, path)
        # the units table's missing mass first, as the slip it is, and the table to write
        assert line.startswith(f"windtunnel: error: {path}: mass: no mass unit is given (units has no mass), so "
                               "bare masses are read in kg: the rocket weighs 8."), line
        assert line.endswith("(its heaviest part, 'parachute', 8 kg); did you mean units = { length = \"mm\", "
                             "mass = \"g\" } (or mass = \"oz\")?"), line
    with pytest.raises(windtunnel.InputError) as refused:   # the API's load, in the command's words
        windtunnel.load(path)
    assert str(refused.value) in line
    from windtunnel.checks import assess
    from windtunnel.inputs import load   # the bare reader: the check of such a Rocket given to assess
    rocket = load(path)
    with pytest.raises(windtunnel.InputError) as given:   # the Python API refuses such a Rocket as load does
        windtunnel.analyze(rocket)
    assert str(given.value) == str(refused.value)
    from windtunnel.analysis import analyze
    size = next(c for c in assess(analyze(rocket)).checks if c.name == "size")
    assert size.status == "fail" and "more than its outline full of steel" in size.message
    from windtunnel.plausibility.size import _enclosed
    r, length = 0.012, 0.070   # the tangent ogive: ρ = (R² + L²)/2R, V = π[Lρ² − L³/3 − (ρ − R)ρ² asin(L/ρ)]
    rho = (r * r + length * length) / (2 * r)
    ogive = math.pi * (length * rho ** 2 - length ** 3 / 3 - (rho - r) * rho ** 2 * math.asin(length / rho))
    cylinder = math.pi * r ** 2 * 0.200
    assert _enclosed(rocket.body) == pytest.approx(ogive + cylinder, rel=1e-4)
    assert "size" not in checks_of(run_cli, write_design(BASE))   # in grams: 45 g, 380 kg/m³ of its outline


def test_a_motor_too_big_for_the_rocket_is_said_as_the_motor_s_problem_by_every_command(run_cli):
    """`analyze alpha.toml --motor K1100T` said "the rocket weighs 1346 g, more than its outline full of steel; its
    heaviest part, 'parachute', is 8 g: is a mass in another unit?" (the density counted the motor), where fly
    said the motor reaches ahead of the nose tip. The density check weighs the design's own masses; a motor too
    long for the rocket is refused as such by every command, one too wide fails motor_fit."""
    for command in ("analyze", "report", "fly"):
        line = error_line(run_cli, command, EXAMPLES / "alpha.toml", "--motor", "K1100T")
        assert line == "windtunnel: error: --motor: the 398 mm motor reaches ahead of the nose tip", line
    import dataclasses
    from windtunnel.plausibility.size import density_problem
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")    # its motor 2 kg (no motor file is so dense: refused there)
    heavy = dataclasses.replace(rocket.motor, motor=dataclasses.replace(rocket.motor.motor, total_mass=2.0))
    assert density_problem(dataclasses.replace(rocket, motor=heavy)) is None


@pytest.mark.parametrize("args, expected", [
    (("--rail", "36"), '--rail: 36 mm is not a launch rail or rod (300–10000 mm); did you mean "36 in" or "36 cm"?'),
    (("--cg", "0.19"), '--cg: 0.19 mm is not a point inside this 270 mm rocket (27–270 mm); did you mean "0.19 m"?'),
    (("--cg", "500 mm"), "--cg: 500 mm is not a point inside this 270 mm rocket (27–270 mm)"),
])
def test_command_line_lengths_name_the_reading_that_fits(run_cli, args, expected):
    line = error_line(run_cli, "analyze", EXAMPLES / "alpha.toml", *args)
    assert line == f"windtunnel: error: {expected}"


def test_a_design_s_bare_rail_names_the_reading_that_fits_as_the_option_does(run_cli, write_design):
    """[launch] rail_length = 36 in a millimetre file said "0.036 m is outside 0.3–10 m", where --rail 36 asks
    "did you mean 36 in?"."""
    path = write_design(BASE.replace("[motor]", "[launch]\nrail_length = 36\n\n[motor]"))
    assert error_line(run_cli, "analyze", path) == (f"windtunnel: error: {path}: launch.rail_length: 36 mm is not a "
                                                    'launch rail or rod (300–10000 mm); did you mean "36 in" or '
                                                    '"36 cm"?')


def test_site_altitude_and_pivot_ranges(run_cli, tmp_path):
    line = error_line(run_cli, "fly", EXAMPLES / "alpha.toml", "--site-altitude", "7000 m")
    assert "--site-altitude: 7000 m is not a launch site's altitude (-500–6000 m)" in line
    line = error_line(run_cli, "fly", EXAMPLES / "alpha.toml", "--site-altitude", "15000 m")
    assert 'did you mean "15000 ft"' in line                         # 4572 m: a mountain site, in feet
    line = error_line(run_cli, "demo", EXAMPLES / "alpha.toml", "--pivot", "300 mm", "-o", tmp_path / "x.gif")
    assert "--pivot: 300 mm is not a point inside this 270 mm rocket (0–270 mm)" in line


def test_bare_rail_number_is_in_the_design_unit(run_cli):
    code, out, _ = run_cli("analyze", EXAMPLES / "alpha.toml", "--json", "--rail", "1000")
    assert json.loads(out)["rail_exit"]["rail_length"] == pytest.approx(1.0)


def test_motor_wider_than_the_bore_is_no_go(run_cli, write_design):
    # A D12 (24 mm) in a 24 mm tube with a 0.5 mm wall: a 23 mm bore.
    text = variant('designation = "C6-5"\nmount_diameter = 18', 'designation = "D12-5"')
    checks = checks_of(run_cli, write_design(text))
    c = checks["motor_fit"]
    assert c["status"] == "fail" and checks["_data"]["ready"] == "no-go"
    assert "24 mm" in c["message"] and "23 mm" in c["message"]
    code, out, _ = run_cli("analyze", write_design(text))
    assert "ready: NO-GO — The D12 is 24 mm wide" in out


def test_motor_in_a_mount_narrower_than_itself_fails(run_cli, write_design):
    checks = checks_of(run_cli, write_design(variant("mount_diameter = 18", "mount_diameter = 17.5")))
    assert checks["motor_fit"]["status"] == "fail" and "motor mount's bore" in checks["motor_fit"]["message"]


def test_loose_motor_and_long_motor_warn(run_cli, write_design):
    loose = checks_of(run_cli, write_design(variant("mount_diameter = 18\n", "")))["motor_fit"]
    assert loose["status"] == "warn" and "loose" in loose["message"]
    # A 70 mm C6 in a 50 mm aft tube (behind a 150 mm forward tube).
    short = variant("length = 200\n", "length = 150\n") .replace(
        '[[fins]]', '[[component]]\nkind = "body"\nlength = 50\ndiameter = 24\nthickness = 0.5\n'
                    'material = "cardboard"\n[[fins]]', 1)
    checks = checks_of(run_cli, write_design(short))
    assert any(c == "motor_fit" for c in checks)
    assert "forward of 'body 2', the 50 mm tube it sits in" in checks["motor_fit"]["message"]


def test_fins_on_the_nose_cone_warn(run_cli, write_design):
    checks = checks_of(run_cli, write_design(variant("sweep = 20\n", "sweep = 20\nposition = 10\n")))
    # (on the nose's narrow part they span 2.5–3 of its diameters too: that row, an info, is beside this one)
    fins = [c for c in checks["_data"]["checks"] if c["name"] == "fins" and "nose cone" in c["message"]]
    assert [c["status"] for c in fins] == ["warn"], fins


@pytest.mark.parametrize("thickness, status", [("2", None), ("12", None), ("20", "warn")])
def test_a_fin_as_thick_as_a_block_warns(run_cli, write_design, thickness, status):
    """20 for 2.0 mm: fins ten times their weight made the base design marginal, with no word why. A thick
    fin (12 mm, 24 % of the 50 mm root: a printed airfoil) is a fin."""
    checks = checks_of(run_cli, write_design(variant("thickness = 2\n", f"thickness = {thickness}\n")))
    assert checks.get("fins", {}).get("status") == status
    if status:
        assert checks["fins"]["value"] == pytest.approx(float(thickness) / 50) and checks["fins"]["limit"] == 0.3
        assert f"are {thickness} mm thick on a 50 mm root chord" in checks["fins"]["message"]


@pytest.mark.parametrize("old, slip, fine, name, words", [
    ("span = 50\n", "span = 500\n", "span = 58\n", "fins", "span 500 mm, 21 diameters of the body they stand on"),
    ("length = 70\n", "length = 700\n", "length = 280\n", "body", "'nose' is 700 mm long, 29.2 times its 24 mm base")])
def test_a_length_ten_times_too_long_is_no_go(run_cli, write_design, old, slip, fine, name, words):
    """500 for 50 mm: the base design was GO with no word, fins 21 body diameters out, or a nose 29 long; then GO
    beside a warning that no rocket is built so (a verdict on a rocket that does not exist). Fins out 2.4
    diameters, a nose 11.7 long: odd, and built so (from 2.5 diameters a span is said, from 3 it warns: a width tip
    to tip as the span?)."""
    checks = checks_of(run_cli, write_design(variant(old, slip)))
    assert checks[name]["status"] == "fail" and words in checks[name]["message"]
    assert checks["_data"]["ready"] == "no-go"
    assert name not in checks_of(run_cli, write_design(variant(old, fine)))


@pytest.mark.parametrize("tip, status", [("30", None), ("55", None), ("150", "warn")])
def test_a_tip_chord_far_longer_than_the_root_warns(run_cli, write_design, tip, status):
    """150 for 15 mm: tips three times the 50 mm root, reaching 120 mm behind the tail, read "every check passes"
    (the real fins were marginal). A slight reverse taper (55 on 50) is built."""
    data = checks_of(run_cli, write_design(variant("tip_chord = 30", f"tip_chord = {tip}")))["_data"]
    tips = [c for c in data["checks"] if c["name"] == "fins" and "at the tip" in c["message"]]
    assert [c["status"] for c in tips] == ([status] if status else [])
    if status:
        assert "are 150 mm long at the tip on a 50 mm root (3.0 times)" in tips[0]["message"]


def test_a_density_in_g_per_cm3_is_an_error_that_says_so(run_cli, write_design):
    """A bare 1.24 (PLA's g/cm³) made a mesh 0.1 g and its C6 the whole rocket: UNSTABLE, with no word why."""
    line = error_line(run_cli, "analyze", ROOT / "meshes" / "alpha.stl", "--density", "1.24", "--motor", "C6-5")
    assert line.endswith("--density: 1.24 kg/m³ is lighter than any solid (foams are 15–40 kg/m³): densities are "
                         "in kg/m³, and 1.24 g/cm³ is --density 1240")
    path = write_design(variant('material = "balsa"', "density = 0.17"))
    assert error_line(run_cli, "analyze", path).endswith("fins[0].density: 0.17 kg/m³ is lighter than any solid "
                                                        "(foams are 15–40 kg/m³): densities are in kg/m³, and 0.17 "
                                                        "g/cm³ is density = 170")
    assert checks_of(run_cli, write_design(variant('material = "balsa"', "density = 170")))["_data"]["verdict"]


def test_an_infill_as_a_fraction_is_an_error_that_says_so(run_cli):
    """--infill 0.2 (a slicer's 20 %) printed the mesh hollow: GO at 1.27 cal where 20 % gives 1.64. A bare 0.2 is
    now read as the fraction 20 %, said, as --turbulence reads a bare 0.3 (test_api3_findings); 0.2 % written so is
    next to none, refused."""
    mesh = ROOT / "meshes" / "alpha.stl"
    line = error_line(run_cli, "analyze", mesh, "--wall", "1.2 mm", "--infill", "0.2%")
    assert line.endswith("--infill: is a percentage (0–100): 0.2 % is next to none; for 20 % give --infill 20 "
                         "(no infill: 0)")
    for fine in ("0", "1%", "20"):   # (a bare 1 is asked: 1 %, or a slicer's 1.0? test_slips2_findings)
        assert run_cli("analyze", mesh, "--wall", "1.2 mm", "--infill", fine)[0] == 0


def test_fin_root_off_the_body_is_an_error(run_cli, write_design):
    line = error_line(run_cli, "analyze", write_design(variant("sweep = 20\n", "sweep = 20\nposition = 250\n")))
    assert "fins[0].position" in line and "behind the rocket's aft end" in line


def test_nose_narrower_than_its_tube_warns(run_cli, write_design):
    text = BASE.replace("length = 70\ndiameter = 24", "length = 70\ndiameter = 20", 1)
    checks = checks_of(run_cli, write_design(text))
    assert checks["body"]["status"] == "warn"
    assert "'nose' (20 mm) meets 'body' (24 mm)" in checks["body"]["message"]


def test_swept_fins_overhanging_the_aft_end_analyse(run_cli, write_design):
    """Sweep 40 mm + tip 30 mm on a 50 mm root: the tips reach 20 mm behind the tail (Aerobee 350 style)."""
    checks = checks_of(run_cli, write_design(variant("sweep = 20", "sweep = 40")))
    assert checks["fins"]["status"] == "info" and "20 mm behind the aft end" in checks["fins"]["message"]
    assert checks["_data"]["verdict"] in ("stable", "overstable")


def test_the_findings_kept_by_body_and_motor_are_each_rockets_own():
    """``review`` keeps the findings other than the fins' by the body, length, motor, unit and source they read (a
    sweep of the fins shares them): each example's are the ones worked out afresh, one after another."""
    from windtunnel.plausibility import body, fins, motor_file, motor_mount, review, size
    for path in sorted(EXAMPLES.glob("*.toml")):
        try:
            rocket = windtunnel.load(path)
        except Exception:   # noqa: BLE001 — an example that needs more than its file (a staged design's stage)
            continue
        alone = (*size._size(rocket), *motor_mount.motor_fit(rocket), *motor_file.motor_curve(rocket),
                 *fins._fins(rocket), *body._body(rocket))
        assert review(rocket) == alone, path.name


def test_an_upper_stages_motor_that_does_not_fit_its_mount_is_no_go(run_cli, tmp_path):
    """The sustainer's D12 (24 mm) in its 18 mm mount passed: motor_fit checked the burning booster's C6 alone. Every
    motor carried fails it as the burning one does, named with the tube and span it sits in; the .ork's too."""
    path = tmp_path / "d12.toml"
    path.write_text((EXAMPLES / "two_stage.toml").read_text("utf-8").replace('"C6-7"', '"D12-7"'), "utf-8")
    fit = checks_of(run_cli, path)["motor_fit"]
    assert fit["status"] == "fail"
    assert fit["message"] == ("The D12 carried unlit in 'body (sustainer)' (250–320 mm from the nose tip) is 24 mm "
                              "wide, the motor mount's bore only 18 mm: it does not fit.")
    from windtunnel.inputs.motors import find
    from windtunnel.inputs.ork.load import load as ork_load
    from windtunnel.plausibility.motor_mount import motor_fit
    two_stage = ROOT / "tests" / "data" / "ork" / "two-stage-high-power-rocket.ork"
    (found,) = motor_fit(ork_load(two_stage, motors={1: find("K1100T")}))
    assert found.status == "fail" and found.message.startswith("the K1100T carried unlit in 'Sustainer Aft Airframe'")
    assert [f.status for f in motor_fit(ork_load(two_stage))] == ["pass"]


def test_a_motor_whose_nozzle_lies_well_inside_the_tube_warns(run_cli, write_design):
    """[motor] position = 180 in the 270 mm Alpha: the C6's nozzle 90 mm up inside the tube was GO with no word. More
    than a motor diameter ahead of the tail warns; at the tail (the default) it is silent. (200, its front's place
    flush with the tail, is a no-go of its own: test_motor_slips.)"""
    fit = checks_of(run_cli, write_design(variant("mount_diameter = 18", "mount_diameter = 18\nposition = 180")))
    assert fit["motor_fit"]["status"] == "warn"
    assert fit["motor_fit"]["message"] == ("The C6's nozzle is 90 mm ahead of the tail: its exhaust would fill the "
                                           "tube; is `position` its front or middle? [motor] position is its aft end "
                                           "from the nose tip.")
    near = checks_of(run_cli, write_design(variant("mount_diameter = 18", "mount_diameter = 18\nposition = 255")))
    assert near["motor_fit"]["status"] == "pass"


def test_a_design_of_a_nose_cone_alone_is_incomplete(run_cli, write_design):
    """A design file holding only its nose cone got margins, UNSTABLE and NO-GO, and a batch row of numbers, where
    the same nose as a mesh is a part with no verdict. It is now incomplete, saying what is missing."""
    nose = BASE[:BASE.index("[[component]]", BASE.index("[[component]]") + 1)]
    data = checks_of(run_cli, write_design(nose + '[motor]\ndesignation = "C6-5"\n'))["_data"]
    assert data["verdict"] == "incomplete" and "a nose cone alone: no body tube and no fins" in \
        " ".join(data["incomplete"]), data["incomplete"]
    assert checks_of(run_cli, write_design(BASE))["_data"]["verdict"] != "incomplete"


def test_a_mass_item_lighter_than_any_part_warns_as_kilograms_in_a_file_of_grams(run_cli, write_design):
    """`mass = 0.008` for the Alpha's 8 g parachute, in a file of grams (a kilogram number), moved its margin from
    1.63 to 1.03 cal with no word. A mass item under 0.1 g warns, giving the kilogram reading."""
    text = BASE.replace("mass = 8\n", "mass = 0.008\n")
    assert text != BASE
    checks = checks_of(run_cli, write_design(text))
    assert checks["size"]["status"] == "warn" and "'parachute' is 0.008 g (in kg, 8 g)" in checks["size"]["message"]
    assert "size" not in checks_of(run_cli, write_design(BASE))


def test_fins_thinner_than_paper_name_the_unit_that_fits_and_fail_where_it_moves_the_margin(run_cli, write_design):
    """0.002 in an inch file (meant as metres: 2 mm) made 0.05 mm fins weighing nothing, and passed in silence; then
    it was only warned of, though read as 2 mm the fins move the CG aft by more than MASS_MARGIN."""
    inches = """
units = { length = "in", mass = "oz" }
[[component]]
kind = "nose"
length = 3
diameter = 1
material = "balsa"
[[component]]
kind = "body"
length = 10
diameter = 1
thickness = 0.02
material = "cardboard"
[[fins]]
count = 3
root_chord = 2
tip_chord = 1
span = 2
thickness = 0.002
material = "balsa"
"""
    fins = checks_of(run_cli, write_design(inches))["fins"]
    assert fins["status"] == "fail" and "0.002 in thick, thinner than paper" in fins["message"]
    assert "did you mean 0.002 m? Read so, the CG lies " in fins["message"]
    assert 'write the thickness with its unit (thickness = "0.002 m", or "0.002 in" if that is meant)' in \
        fins["message"]
    # written with its unit it is no slip of the file's: warned of as thin, the reading named, the verdict its own
    fins = checks_of(run_cli, write_design(inches.replace("0.002", '"0.002 in"')))["fins"]
    assert fins["status"] == "warn" and fins["message"].endswith("did you mean 0.002 m?")
    assert "fins" not in checks_of(run_cli, write_design(inches.replace("0.002", "0.08")))


def _tail_cone(aft: str, wall: str = "thickness = 1\n") -> str:
    """The Alpha with a 30 mm tail cone from its 24 mm body down to ``aft`` mm, the C6 flush with its aft end."""
    return variant("[[fins]]", '[[component]]\nkind = "transition"\nlength = 30\nfore_diameter = 24\n'
                               f'aft_diameter = {aft}\n{wall}material = "polystyrene"\n[[fins]]')


def test_a_motor_wider_than_the_tail_cone_it_sits_in_is_no_go(run_cli, write_design):
    """The tester's Alpha with a tail cone down to 10 mm: the 18 mm C6 flush with its aft end passed motor_fit
    (its 18 mm mount's bore) and was GO, though the cone is 8 mm inside there. The motor is held to the inside of
    every part along its length (the wall normal to the cone's surface, as its mass is), the narrowest governing."""
    checks = checks_of(run_cli, write_design(_tail_cone("10")))
    fit = checks["motor_fit"]
    said = ("The C6 (18 mm) reaches 30 mm into the tail cone 'transition', which is 7.946 mm inside at its aft end: "
            "move the motor forward or widen the tail.")
    assert fit["status"] == "fail" and fit["message"] == said and checks["_data"]["ready"] == "no-go"
    assert fit["value"] == pytest.approx(0.018) and fit["limit"] == pytest.approx(0.007946, abs=1e-6)
    code, out, _ = run_cli("analyze", write_design(_tail_cone("10")))
    assert f"ready: NO-GO — {said}" in out


def test_a_motor_in_a_tail_cone_wide_enough_fits(run_cli, write_design):
    """A cone to 22 mm is 19.99 mm inside at its aft end: the 18 mm C6 fits, as before."""
    assert checks_of(run_cli, write_design(_tail_cone("22")))["motor_fit"]["status"] == "pass"


def test_a_motor_in_a_solid_tail_cone_has_no_room(run_cli, write_design):
    """A transition given no wall is solid (its mass is): no motor goes through it."""
    fit = checks_of(run_cli, write_design(_tail_cone("22", wall="")))["motor_fit"]
    assert fit["status"] == "fail" and fit["message"] == (
        "The C6 (18 mm) reaches 30 mm into the tail cone 'transition', which is solid (no wall thickness), with no "
        "room for it: move the motor forward, or give 'transition' its wall `thickness` if it is hollow.")


def test_a_motor_ahead_of_a_narrow_tail_cone_fits(run_cli, write_design):
    """The same 10 mm cone with the C6 moved forward out of it (aft end at the cone's front): it fits its mount,
    and its nozzle a cone's length ahead of the tail is open to it (no warning)."""
    text = _tail_cone("10").replace("mount_diameter = 18", "mount_diameter = 18\nposition = 270")
    assert checks_of(run_cli, write_design(text))["motor_fit"]["status"] == "pass"


def test_a_mesh_motor_is_held_to_its_tube_not_to_the_solid_outline_of_its_tail(run_cli):
    """A mesh's parts are its outline (no wall): the C6 in the Big Von Karman mesh's body is not failed as through a
    solid boattail; the mesh is drawn solid, so it shows no bore (its outside is none: it was "loose" in it)."""
    fit = checks_of(run_cli, ROOT / "meshes" / "big_vonkarman.stl", "--material", "PLA", "--motor", "C6-5")
    assert fit["motor_fit"]["status"] == "info" and "not known from the mesh" in fit["motor_fit"]["message"]


def test_a_mass_item_where_the_rocket_has_no_room_for_it_names_the_unit(run_cli, tmp_path):
    """A parachute's position measured in inches (4.7, 119 mm) in a mm file put it 4.7 mm from the ogive's tip,
    where the nose is 1.6 mm across: STABLE 1.61 cal, GO, for a rocket of 0.70 cal. Where less than its mass can
    be centred there, even as tungsten, it is a no-go naming the readings that place it; at 120 mm nothing is
    said."""
    slipped = tmp_path / "slip.toml"
    slipped.write_text(BASE.replace("position = 120", "position = 4.7"))
    checks = checks_of(run_cli, slipped)
    assert checks["_data"]["ready"] == "no-go" and checks["size"]["status"] == "fail", checks["size"]
    assert "'parachute' (8 g) is placed 4.7 mm from the nose tip" in checks["size"]["message"]
    assert "did you mean 4.7 cm or 4.7 in?" in checks["size"]["message"]
    assert "size" not in checks_of(run_cli, EXAMPLES / "alpha.toml")
    weight = tmp_path / "weight.toml"   # 30 g of nose weight 40 mm down a 70 mm nose: it fits
    weight.write_text(BASE + '\n[[mass]]\nname = "nose weight"\nmass = 30\nposition = 40\n')
    assert "size" not in checks_of(run_cli, weight)


def test_a_nose_typed_in_inches_is_asked_about_its_diameter_not_only_its_length(run_cli, tmp_path):
    """A solid nose of 0.945 (inches) in a mm file read "74.1 times its 0.945 mm base: check its length"; the
    diameter is the slip, and 0.945 in is the 24 mm body after it."""
    needle = tmp_path / "needle.toml"
    needle.write_text(BASE.replace("diameter = 24\nthickness = 1.5", "diameter = 0.945", 1))
    body = next(c for c in checks_of(run_cli, needle)["_data"]["checks"] if c["name"] == "body" and
                c["status"] == "fail")
    assert body["message"].endswith(
        "check its length, or its diameter: did you mean 0.945 in ('body' after it is 24 mm across)?"), body


def test_an_envelope_of_no_crosswind_is_not_fly_only_below_0_m_s(run_cli):
    """The 3D-printable .ork's margin at launch (1.02 cal) falls below 1 cal at α 0.1°: "fly only below 0.0 m/s".
    (A warning: its CP passes the CG from 7.3 m/s at the rail's top, 10.2 m/s at 10 m, above the 20 mph limit.)"""
    path = ROOT / "tests" / "data" / "ork" / "3d-printable-nose-cone-and-fins.ork"   # (a copy of ../shared's)
    envelope = checks_of(run_cli, path)["envelope"]
    assert envelope["status"] == "warn" and "0.0 m/s" not in envelope["message"] and "0.1 m/s" not in \
        envelope["message"], envelope
    assert envelope["message"].startswith("In the lightest crosswind the margin falls below 1 cal"), envelope


def test_a_cm_design_declared_mm_names_both_readings_that_fit(run_cli, tmp_path):
    """The Alpha in cm under a units table of mm (a 27 mm rocket): the hint named only inches, the reading nearest
    half a metre, and following it gave GO for a rocket 2.54 times its size. Both readings are named."""
    text = (EXAMPLES / "alpha.toml").read_text()
    scaled = re.sub(r"^(length|diameter|root_chord|tip_chord|span|sweep|thickness|position|mount_diameter|"
                    r"inner_diameter) = ([\d.]+)", lambda m: f"{m[1]} = {float(m[2]) / 10:.4g}", text, flags=re.M)
    path = tmp_path / "cm.toml"
    path.write_text(scaled.replace('file = "Estes_C6.eng"', 'designation = "C6-5"'))
    assert error_line(run_cli, "analyze", path).endswith(
        'did you mean units = { length = "in" } (0.686 m) or units = { length = "cm" } (0.27 m)? (measure the '
        'rocket to tell which)')


@pytest.mark.parametrize("old, slip, words", [
    ("sweep = 20", "sweep = 200", "reach 180 mm behind the aft end, more than their 50 mm root chord and the body's "
                                  "24 mm diameter: no model rocket's fins trail so far; check the sweep and the tip "
                                  "chord"),
    ("tip_chord = 30", "tip_chord = 300", "reach 270 mm behind the aft end, more than their 50 mm root chord")])
def test_fins_trailing_far_behind_the_aft_end_are_no_go(run_cli, write_design, old, slip, words):
    """Sweep 200 typed for 20 (an 81° leading edge, the tips 180 mm behind a 270 mm rocket) read STABLE 1.81, GO,
    with an info line; tip chord 300 for 30, GO with a warning. Tips trailing by a root chord (sweep 70) are odd
    and may be drawn so: a warning (more than the half a root chord of OpenRocket's examples, an info line)."""
    checks = checks_of(run_cli, write_design(variant(old, slip)))["_data"]
    trailing = [c for c in checks["checks"] if c["name"] == "fins" and "behind the aft end" in c["message"]]
    assert [c["status"] for c in trailing] == ["fail"] and words in trailing[0]["message"]
    assert checks["ready"] == "no-go"
    fine = checks_of(run_cli, write_design(variant("sweep = 20", "sweep = 70")))
    assert fine["fins"]["status"] == "warn" and "50 mm behind the aft end, more than half" in fine["fins"]["message"]


POD_FINS = """
[[pod]]
name = "side pods"
count = 2
offset = 20
roll = 90
position = 150
component = [{ kind = "nose", length = 20, diameter = 12, material = "polystyrene" },
             { kind = "body", length = 60, diameter = 12, thickness = 0.5, material = "cardboard" }]
fins = [{ count = 3, root_chord = 20, tip_chord = 10, span = 12, sweep = 5, thickness = 1.5, material = "balsa" }]
"""


@pytest.mark.parametrize("old, slip, words", [
    ("span = 12", "span = 200", "'3 trapezoidal fins' of the pod 'side pods' span 200 mm, 17 diameters of the body "
                                "they stand on"),
    ("sweep = 5", "sweep = 40", "swept tips of '3 trapezoidal fins' of the pod 'side pods' reach 30 mm behind "
                                "the aft end of the pod 'side pods', more than their 20 mm root chord")])
def test_a_pods_fins_are_held_to_the_pods_own_body(run_cli, write_design, old, slip, words):
    """Pod fins of span 200 on a 12 mm pod read GO: the fin findings looked at the rocket's fins alone."""
    assert "fins" not in checks_of(run_cli, write_design(BASE + POD_FINS))
    checks = checks_of(run_cli, write_design(BASE + POD_FINS.replace(old, slip)))
    assert checks["fins"]["status"] == "fail" and words in checks["fins"]["message"]
    assert checks["_data"]["ready"] == "no-go"


def test_no_built_rockets_fins_are_found_implausible():
    """The bundled examples and meshes, and the OpenRocket files (OpenRocket's own examples, a third party's), as
    built: none of their fins is a fail (their swept tips trail the aft end by half a root chord at most)."""
    from windtunnel.plausibility import review
    files = sorted((ROOT / "examples").glob("*.toml")) + sorted((ROOT / "tests" / "data" / "ork").rglob("*.ork")) + \
        sorted((ROOT / "meshes").glob("*.stl"))
    for path in files:
        fails = [f.message for f in review(windtunnel.load(path)) if f.name == "fins" and f.status == "fail"]
        assert fails == [], path


@pytest.mark.parametrize("n", [1, 3, 4, 16, 17, 181])
def test_a_fin_outline_s_tip_chord_is_numpy_s_whether_its_points_are_few_or_many(n):
    """``_tip_chord`` loops over a few points as plain floats and leaves many to numpy: the same chord either way,
    to the bit (a trapezoid's 4 corners and an elliptical outline's 181)."""
    import numpy as np
    from windtunnel.plausibility.fins import _tip_chord
    span = 0.08
    points = np.random.default_rng(n).uniform(0.0, 0.1, (n, 2))
    points[: (n + 1) // 2, 1] = span - 5e-10   # about half at the tip (within its 1e-9 m)
    tip = points[points[:, 1] >= span - 1e-9, 0]
    assert _tip_chord(points, span) == (float(tip.max() - tip.min()) if len(tip) >= 2 else 0.0)


def test_a_motor_files_masses_are_read_against_the_catalogue_once(monkeypatch):
    """``motor_mass`` of a sweep's variants, which fly the same motor file, looks its masses up in the bundled
    catalogue once (kept by the motor's value), and finds what it found alone."""
    from dataclasses import replace

    import windtunnel
    from windtunnel.plausibility import motor_file
    from conftest import EXAMPLES

    rocket = windtunnel.load(EXAMPLES / "alpha.toml")   # its motor a file of its own: not the catalogue's
    assert not rocket.motor.motor.source.startswith("bundled:")
    motor_file._masses_off.cache_clear()
    asked = []
    looked_up = motor_file._catalogue_masses
    monkeypatch.setattr(motor_file, "_catalogue_masses", lambda motor: asked.append(motor) or looked_up(motor))
    found = [motor_file.motor_mass(replace(windtunnel.load(EXAMPLES / "alpha.toml"), name=name))
             for name in ("a", "b", "c")]
    assert len(asked) == 1 and found == [[], [], []]
