"""Students' slips a classroom made (tester "teach"): each once read as something else, and a confident answer."""
import json

import pytest

import windtunnel

from test_checks import BASE


def analyzed(run_cli, path, *args) -> tuple[dict, dict]:
    code, out, err = run_cli("analyze", path, "--json", *args)
    assert code == 0, err
    data = json.loads(out)
    return data, {c["name"]: c for c in data["checks"]}


def refusal(run_cli, *args) -> str:
    code, out, err = run_cli(*args)
    assert code == 2 and out == "" and "Traceback" not in err, (code, out, err)
    return err.strip().splitlines()[-1]


HOLLOW_NOSE = 'thickness = 1.5\nmaterial = "polystyrene"\n'


# --- 1. a part's measured cg where its own outline has no room for its mass ----------------------------------------

def test_a_nose_cg_in_another_unit_is_no_go_naming_the_reading_that_fits(run_cli, write_design):
    """`mass = "5.1 g"` and `cg = 4.4` (cm meant) on the nose put 5.1 g 4.4 mm from the ogive's tip, where its
    outline holds 77 mm³ over 0–8.8 mm (0.9 g of lead): STABLE 1.19 cal, GO, for the Alpha of 0.99 cal. As a
    [[mass]] there is refused, the part is: a no-go naming the reading that fits (4.4 in lies outside the nose)."""
    assert HOLLOW_NOSE in BASE
    slipped = write_design(BASE.replace(HOLLOW_NOSE, HOLLOW_NOSE + 'mass = "5.1 g"\ncg = 4.4\n', 1))
    data, checks = analyzed(run_cli, slipped)
    assert data["ready"] == "no-go" and checks["size"]["status"] == "fail", checks.get("size")
    assert checks["size"]["message"] == ("'nose' (5.1 g) has its cg 4.4 mm from the nose tip, where the nose cone has "
                                         "no room for it (at most 0.481 g can be centred there, even as "
                                         "tungsten); check its cg; did you mean 4.4 cm?")
    meant = write_design(BASE.replace(HOLLOW_NOSE, HOLLOW_NOSE + 'mass = "5.1 g"\ncg = 44\n', 1), "meant.toml")
    assert "size" not in analyzed(run_cli, meant)[1]
    # a nose weight as heavy, given as a [[mass]] there, is refused in the same words
    weight = write_design(BASE + '[[mass]]\nname = "nose weight"\nmass = 5.1\nposition = 4.4\n', "weight.toml")
    assert "did you mean 4.4 cm or 4.4 in?" in analyzed(run_cli, weight)[1]["size"]["message"]


def test_a_body_tube_cg_is_held_to_its_own_outline_too(run_cli, write_design):
    """200 g measured on the body tube with its cg 1 mm from its fore end: its outline there (within 2 mm of
    it) holds 0.9 cm³, 10 g of lead; the 24 mm tube's middle holds it."""
    tube = 'thickness = 0.5\nmaterial = "cardboard"\n'
    assert tube in BASE
    slipped = write_design(BASE.replace(tube, tube + "mass = 200\ncg = 71\n", 1))
    message = analyzed(run_cli, slipped)[1]["size"]["message"]
    assert message.startswith("'body' (200 g) has its cg 71 mm from the nose tip, where the body tube has no room")
    middle = write_design(BASE.replace(tube, tube + "mass = 200\ncg = 170\n", 1), "middle.toml")
    # (200 g is far above the cardboard tube's own mass: that weighed-mass finding, not the cg's, may be said)
    assert "has its cg" not in analyzed(run_cli, middle)[1].get("size", {}).get("message", "")


# --- 2. a motor in a nose cone with no body tube -------------------------------------------------------------------

CONE_ROCKET = """
name = "cone rocket (no body tube)"
units = { length = "mm", mass = "g" }
[[component]]
kind = "nose"
shape = "conical"
length = 300
diameter = 40
material = "balsa"
[[fins]]
count = 4
root_chord = 60
tip_chord = 40
span = 60
sweep = 20
thickness = 3
material = "balsa"
[motor]
designation = "C6-5"
[recovery]
kind = "streamer"
length = 800
width = 80
[[mass]]
name = "clay"
mass = 40
position = 150
"""


def test_a_motor_in_a_solid_nose_with_no_body_tube_fails_as_in_a_solid_tail(run_cli, write_design):
    """A solid balsa cone and its fins, a C6 in the cone: STABLE 1.26, GO, "The C6 sits in no body tube" (a
    warning). The motor is held to the inside of every part along it, a solid one none, as a solid tail cone is."""
    data, checks = analyzed(run_cli, write_design(CONE_ROCKET))
    fit = checks["motor_fit"]
    assert data["ready"] == "no-go" and fit["status"] == "fail", fit
    assert fit["message"] == ("The C6 (18 mm) reaches 70 mm into the nose cone 'nose', which is solid (no wall "
                              "thickness), with no room for it: add a body tube to hold it (it sits in none), or "
                              "give 'nose' its wall `thickness` if it is hollow.")


@pytest.mark.parametrize("wall, status, said", [
    (2, "warn", "The C6 sits in no body tube."),    # inside 26.7 mm at the motor's front: room, no tube
    (8, "fail", "which is 14.63 mm inside 230 mm aft of its fore end: add a body tube to hold it"),
])
def test_a_motor_in_a_hollow_nose_with_no_body_tube_is_held_to_its_inside(run_cli, write_design, wall, status, said):
    hollow = write_design(CONE_ROCKET.replace("diameter = 40\n", f"diameter = 40\nthickness = {wall}\n", 1))
    fit = analyzed(run_cli, hollow)[1]["motor_fit"]
    assert fit["status"] == status and said in fit["message"], fit


def test_a_motor_whose_front_is_in_the_narrow_of_a_small_solid_cone_fails(run_cli, write_design):
    """A 100 × 24 mm solid cone, an A8 whose front is where the cone is 7.2 mm across, balanced at 45 mm: GO."""
    path = write_design(CONE_ROCKET.replace("length = 300", "length = 100").replace("diameter = 40", "diameter = 24")
                        .replace('"C6-5"', '"A8-3"').replace("position = 150", "position = 50"))
    data, checks = analyzed(run_cli, path, "--cg", "45 mm")
    assert data["ready"] == "no-go" and checks["motor_fit"]["status"] == "fail", checks["motor_fit"]
    assert "The A8 (18 mm) reaches 70 mm into the nose cone 'nose', which is solid" in checks["motor_fit"]["message"]


def in_inches(diameter: float, body: float) -> str:
    """BASE drawn in inches (a ``diameter`` in. body tube ``body`` in. long), its C6 in the body tube."""
    inch = (BASE.replace('length = "mm"', 'length = "in"').replace("length = 70", "length = 2.75")
            .replace("diameter = 24", f"diameter = {diameter}").replace("length = 200", f"length = {body}")
            .replace("thickness = 0.5", "thickness = 0.02").replace("thickness = 1.5", "thickness = 0.06")
            .replace("root_chord = 50", "root_chord = 2").replace("tip_chord = 30", "tip_chord = 1.2")
            .replace("span = 50", "span = 2").replace("sweep = 20", "sweep = 0.8")
            .replace("thickness = 2\n", "thickness = 0.08\n").replace("position = 120", "position = 5")
            .replace("mount_diameter = 18\n", "").replace("diameter = 300", "diameter = 12"))
    assert 'length = "in"' in inch and "mount_diameter" not in inch and "= 24" not in inch
    return inch


# --- 3. no units line: the motor as a ruler ------------------------------------------------------------------------

MINI_INCH = """
name = "mini in inches"
[[component]]
kind = "nose"
shape = "ogive"
length = 1.5
diameter = 0.54
material = "balsa"
[[component]]
kind = "body"
length = 3.5
diameter = 0.54
thickness = 0.01
material = "cardboard"
[[fins]]
count = 3
root_chord = 1
tip_chord = 0.5
span = 0.9
sweep = 0.5
thickness = 0.03
material = "balsa"
[motor]
designation = "1/4A3-3T"
[recovery]
kind = "streamer"
length = 12
width = 1
"""


def test_a_five_inch_mini_with_no_units_line_is_refused_by_its_motor(run_cli, write_design):
    """5 units long is a model rocket in metres too (0.05–10 m): the mini flew as a 5 m, 81 kg high-power rocket,
    its 13 mm motor "loose in the bore of 'body' (0.52 m)". The motor's diameter is a real length: the bore fits it
    in inches (13.2 mm) alone."""
    path = write_design(MINI_INCH)
    assert refusal(run_cli, "analyze", path) == (
        f"windtunnel: error: {path}: units: missing; in metres this rocket is 5 m long, its 13 mm 1/4A3T in a 0.52 m "
        'bore — add units = { length = "in" } (0.127 m, a 13.2 mm bore)')
    grams = write_design('units = { mass = "g" }\n' + MINI_INCH, "grams.toml")
    assert 'units.length: missing; in metres this rocket is 5 m long, its 13 mm 1/4A3T in a 0.52 m bore — add ' \
           'length = "in" to units' in refusal(run_cli, "analyze", grams)
    inches = write_design('units = { length = "in" }\n' + MINI_INCH, "inches.toml")
    data, _ = analyzed(run_cli, inches)
    assert data["verdict"] == "marginal" and data["launch"]["margin_cal"] == pytest.approx(0.31, abs=0.01)


def test_the_motor_narrows_the_length_readings_of_a_rocket_too_long_in_metres(run_cli, write_design):
    """The 10.75-in Alpha read as 10.75 m was sent to inches or feet (3.28 m): its C6 in a 0.94 bore fits inches
    (23.9 mm) only. A 13-cm mini is 13 cm or 13 in long, and its 13 mm motor is snug in cm (13.1 mm), loose in
    inches (33.3 mm): both are named, the snug one first."""
    alpha = write_design(in_inches(0.98, 8).replace('units = { length = "in", mass = "g" }\n', ""))
    assert refusal(run_cli, "analyze", alpha).endswith(
        'in metres this rocket is 10.75 m long, its 18 mm C6 in a 0.94 m bore — add units = { length = "in" } '
        "(0.273 m, a 23.9 mm bore)")
    scale = {"length = 1.5": "length = 4", "diameter = 0.54": "diameter = 1.37", "length = 3.5": "length = 9",
             "thickness = 0.01": "thickness = 0.03"}
    mini = MINI_INCH
    for old, new in scale.items():
        mini = mini.replace(old, new)
    assert refusal(run_cli, "analyze", write_design(mini, "cm.toml")).endswith(
        'in metres this rocket is 13 m long, its 13 mm 1/4A3T in a 1.31 m bore — add units = { length = "cm" } '
        '(0.13 m, a 13.1 mm bore), or "in" (0.33 m, a 33.3 mm bore): the unit you measured in')


def test_a_metre_file_with_its_motor_loose_in_a_wide_tube_is_read_in_metres(run_cli, write_design):
    """A real metre file: an 18 mm motor loose in a 0.1 m tube (5.5 diameters) fits no other reading (2.5 mm in
    inches): it is read as written, and motor_fit warns of the loose motor."""
    metres = MINI_INCH.replace("diameter = 0.54", "diameter = 0.1").replace("length = 1.5", "length = 0.25") \
        .replace("length = 3.5", "length = 0.6").replace("thickness = 0.01", "thickness = 0.001") \
        .replace('"1/4A3-3T"', '"C6-5"').replace("root_chord = 1\n", "root_chord = 0.1\n") \
        .replace("tip_chord = 0.5", "tip_chord = 0.05").replace("span = 0.9", "span = 0.08") \
        .replace("sweep = 0.5", "sweep = 0.05").replace("thickness = 0.03", "thickness = 0.003")
    fit = analyzed(run_cli, write_design(metres))[1]["motor_fit"]
    assert fit["status"] == "warn" and "sits loose in the bore of 'body'" in fit["message"], fit


def test_a_staged_file_with_no_units_line_is_ruled_by_its_motor_too(run_cli, write_design):
    stage = MINI_INCH.replace("[[component]]", "[[stage.component]]").replace("[[fins]]", "[[stage.fins]]") \
        .replace("[motor]", "[stage.motor]").replace("[recovery]", "[stage.recovery]")
    path = write_design(stage.replace('name = "mini in inches"', 'name = "staged"\n[[stage]]\nname = "sustainer"'))
    assert "units: missing; in metres this rocket is 5 m long, its 13 mm 1/4A3T in a 0.52 m bore — add units = " \
           '{ length = "in" }' in refusal(run_cli, "analyze", path)


# --- 4. misleading messages ----------------------------------------------------------------------------------------

@pytest.mark.parametrize("written", ["balsa wood", "balsawood", "Balsa Wood", "  BALSA   wood ", "balsa-wood"])
def test_balsa_wood_is_balsa_not_basswood(write_design, written):
    """"balsa wood" was unknown, "did you mean 'basswood'?": 500 kg/m³ to balsa's 170, tripling the fins' mass."""
    plain = windtunnel.load(write_design(BASE, "plain.toml"))
    wood = windtunnel.load(write_design(BASE.replace('material = "balsa"', f'material = "{written}"')))
    assert [f.structure.density for f in wood.fins] == [f.structure.density for f in plain.fins] == [170.0]


@pytest.mark.parametrize("written, field, hint", [
    ("balsa woood", "material", "did you mean 'balsa'?"),   # (it named basswood)
    ("balsa wooden", "material", "did you mean 'balsa'?"),
    ("bass wod", "material", "did you mean 'basswood'?"),
])
def test_a_misspelt_wood_is_named_by_its_wood(run_cli, write_design, written, field, hint):
    line = refusal(run_cli, "analyze", write_design(BASE.replace('material = "balsa"', f'material = "{written}"')))
    assert f"fins[0].{field}: unknown material {written!r} ({hint})" in line, line


def test_a_mesh_material_is_read_as_a_design_material_is():
    from windtunnel import materials
    assert materials.density("balsa wood") == materials.density("balsa") == 170.0
    assert materials.nearest("balsa wod") == "balsa" and materials.nearest("zzzz") is None


def test_shape_cone_is_asked_about_conical(run_cli, write_design):
    line = refusal(run_cli, "analyze", write_design(BASE.replace('shape = "ogive"', 'shape = "cone"')))
    assert "component[0].shape: unknown value 'cone' (did you mean 'conical'? choose from conical, ogive" in line


def test_a_choice_in_capitals_is_that_choice(write_design):
    """"Ogive", "Trapezoidal" were refused where a material in capitals was read."""
    as_written = windtunnel.load(write_design(BASE))
    capitals = windtunnel.load(write_design(BASE.replace('shape = "ogive"', 'shape = "Ogive"')
                                            .replace('kind = "body"', 'kind = " Body"'), "caps.toml"))
    assert capitals.body[0].shape == "ogive" and capitals.body == as_written.body

def test_fly_warns_of_the_memos_parachute_cd_as_analyze_does(run_cli, write_design):
    """A parachute's cd = 1.3 (the memo's, on the inflated canopy's plan area) on its nominal diameter: analyze
    warned that it lands faster at 0.8; fly said nothing."""
    path = write_design(BASE.replace("diameter = 300\n", "diameter = 300\ncd = 1.3\n"))
    _, checks = analyzed(run_cli, path)
    said = checks["descent_rate"]["message"]
    assert checks["descent_rate"]["status"] == "warn" and "parachute cd of 1.3" in said
    code, out, err = run_cli("fly", path)
    assert code == 0 and f"  warning: {said}" in out, out
    code, out, err = run_cli("fly", write_design(BASE, "plain.toml"))
    assert code == 0 and "parachute cd of" not in out


# --- 5. nits -------------------------------------------------------------------------------------------------------

def test_a_whole_count_written_as_a_float_is_that_count(run_cli, write_design):
    three = windtunnel.load(write_design(BASE.replace("count = 3", "count = 3.0")))
    assert three.fins[0].count == 3 and type(three.fins[0].count) is int and three.fins[0].name == "3 trapezoidal fins"
    line = refusal(run_cli, "analyze", write_design(BASE.replace("count = 3", "count = 3.5"), "half.toml"))
    assert "fins[0].count: must be a whole number of fins from 1 to 24 (got 3.5)" in line
    tubes = BASE + "[[tube_fins]]\ncount = 6.0\nlength = 60\nthickness = 0.3\nmaterial = \"paper\"\n"
    assert windtunnel.load(write_design(tubes, "tubes.toml")).tube_fins[0].count == 6


def test_a_motor_is_sized_in_millimetres_in_an_inch_file(run_cli, write_design):
    """An inch file showed "0.7087 in motor" and "The 0.7087 in C6": no motor is called so."""
    inch = in_inches(1.64, 10)
    path = write_design(inch)
    fit = analyzed(run_cli, path)[1]["motor_fit"]
    assert fit["status"] == "warn" and fit["value"] == pytest.approx(0.018), fit
    assert fit["message"].startswith("The 18 mm (0.71 in) C6 sits loose in the bore of 'body' (1.6 in)"), fit
    code, out, err = run_cli("analyze", path)
    assert code == 0 and "motor_fit         warn    18 mm (0.71 in) motor  1.6 in bore" in out and "0.7087" not in out


def test_the_worksheet_asks_of_the_rocket_by_its_name(run_cli, tmp_path, write_design):
    """"Is the my nose cone stable?": a rocket's name is no noun to put "the" before."""
    from pypdf import PdfReader
    path = write_design(BASE.replace('name = "t"', 'name = "my nose cone"'))
    out = tmp_path / "sheet.pdf"
    code, _, err = run_cli("worksheet", path, "-o", out)
    assert code == 0, err
    text = " ".join(" ".join(page.extract_text().split()) for page in PdfReader(out).pages)
    assert "Is your rocket, my nose cone, stable?" in text and "Is the my" not in text
