"""Slips of a unit or a form read in silence (the design and study testers' findings, fix-slips): thin walls, a nose
in calibers, a sweep angle in --vary, a declared mass unit, suggestions, a range on a text field."""
import json

from conftest import EXAMPLES

ALPHA = (EXAMPLES / "alpha.toml").read_text(encoding="utf-8")


def alpha(old: str, new: str) -> str:
    assert old in ALPHA
    return ALPHA.replace(old, new, 1)


def analyze_json(run_cli, write_design, text: str, *args) -> dict:
    path = write_design(text)
    code, out, err = run_cli("analyze", path, "--json", *args)
    assert code == 0, err
    return json.loads(out)


def messages(data: dict, name: str) -> list[str]:
    return [c["message"] for c in data["checks"] if c["name"] == name]


def test_a_wall_typed_in_inches_in_a_mm_file_is_warned_with_its_reading(run_cli, write_design):
    """0.06 (in meant) for the nose's 1.5 mm wall read a 0.2 g nose and a NO-GO in silence; 0.02 for the body's."""
    for old, new, part in (("thickness = 1.5 ", "thickness = 0.06 ", "nose"),
                           ("thickness = 0.5\n", "thickness = 0.02\n", "body")):
        data = analyze_json(run_cli, write_design, alpha(old, new))
        said = [m for m in messages(data, "body") if "thinner than paper" in m]
        wall = new.split("= ")[1].strip()
        assert len(said) == 1 and said[0].startswith(
            f"'{part}' has a {wall} mm wall, thinner than paper: no rocket's wall is built so; check the "
            f"thickness, which sets its mass and the CG; did you mean {wall} in?")
        # read in inches the nose's CG moves forward: the margin only rises, so a warning that says by how much
        status = [c["status"] for c in data["checks"] if c["name"] == "body" and "paper" in c["message"]]
        assert status == ["warn"]
    nose = [m for m in messages(analyze_json(run_cli, write_design, alpha("thickness = 1.5 ", "thickness = 0.06 ")),
                                "body") if "paper" in m][0]
    assert 'Read so, the CG lies 0.75 cal further forward at launch (0.91 at burnout), the launch margin 1.64 cal, ' \
        'not 0.90: write the thickness with its unit (thickness = "0.06 in", or "0.06 mm" if that is meant)' in nose
    assert not [m for m in messages(analyze_json(run_cli, write_design, ALPHA), "body") if "paper" in m]


def test_a_nose_length_in_calibers_is_warned_as_a_stub_with_its_readings(run_cli, write_design):
    """length = 3 meaning 3 calibers read a 3 mm cone on the 24 mm body, a NO-GO, and said nothing of the nose."""
    text = alpha('shape = "ogive"\nlength = 70', 'shape = "conical"\nlength = 3')
    said = [m for m in messages(analyze_json(run_cli, write_design, text), "body") if "blunt" in m]
    assert said == ["'nose' is 3 mm long, 0.12 times its 24 mm base: no nose cone is built so blunt (a hemisphere is "
                    "0.5); check its length; did you mean 3 calibers (72 mm), or 3 in (76.2 mm)?"]
    # a hemisphere's half-diameter length is a nose built: no word
    blunt = alpha('shape = "ogive"\nlength = 70', 'shape = "ellipsoid"\nlength = 12')
    assert not [m for m in messages(analyze_json(run_cli, write_design, blunt), "body") if "blunt" in m]


def test_sweep_vary_takes_the_angle_form_of_a_sweep_as_the_file_does(run_cli, write_design, tmp_path):
    """--vary 'fins[0].sweep=0 deg:40 deg:3' was refused ("deg is not a unit of one"); its rows are analyze's."""
    code, out, err = run_cli("sweep", EXAMPLES / "alpha.toml", "--vary", "fins[0].sweep=0 deg:40 deg:3", "--json")
    assert code == 0, err
    rows = json.loads(out)["rows"]
    for row, angle in zip(rows, ("0 deg", "20 deg", "40 deg")):
        own = analyze_json(run_cli, write_design, alpha("sweep = 20 ", f'sweep = "{angle}" '))
        assert row["launch_margin_cal"] == own["launch"]["margin_cal"]


def test_a_sweep_in_degree_or_rad_is_read_and_an_unknown_unit_names_angles_too(run_cli, write_design):
    def margin(sweep: str) -> float:
        return analyze_json(run_cli, write_design, alpha("sweep = 20 ", f'sweep = "{sweep}" '))["launch"]["margin_cal"]
    assert margin("35 degree") == margin("35 deg")
    assert margin("0.6 rad") == margin(f"{0.6 * 180 / 3.141592653589793!r} deg")
    code, out, err = run_cli("analyze", write_design(alpha("sweep = 20 ", 'sweep = "35 dgr" ')))
    assert code == 2 and err.strip().endswith("fins[0].sweep: unknown unit 'dgr' in '35 dgr': a sweep is a length (m, "
                                              "cm, mm, in, ft) or an angle (deg, °, rad), as \"20 mm\" or \"35 deg\"")


def test_a_declared_mass_unit_that_makes_an_item_implausible_still_asks(run_cli, write_design):
    """mass = "oz" over the Alpha's grams: the 8 "oz" parachute is 227 g, NO-GO through the departure, and no word
    of the unit; the hint the unsaid unit gets now asks here too, in the mm file and an inch one."""
    for length in ("mm", "in"):
        text = alpha('units = { length = "mm", mass = "g" }', f'units = {{ length = "{length}", mass = "oz" }}')
        if length == "in":   # the Alpha in inches, its masses in grams under "oz"
            text = ALPHA.replace('units = { length = "mm", mass = "g" }', 'units = { length = "in", mass = "oz" }')
            for key in ("length", "diameter", "thickness", "root_chord", "tip_chord", "span", "sweep", "position",
                        "mount_diameter", "inner_diameter"):
                text = "\n".join(_inches(line, key) for line in text.splitlines())
        data = analyze_json(run_cli, write_design, text)
        size = [m for m in messages(data, "size") if "times the rest" in m]
        assert size == [f'Units gives mass = "oz", so bare masses are read in oz: \'parachute\' is 8 oz (227 g), '
                        f'6.39 times the rest of the rocket (35.5 g with its motor); did you mean units = {{ length = '
                        f'"{length}", mass = "g" }}?'], size
        assert messages(data, "departure")[0].startswith('Units gives mass = "oz", so bare masses are read in oz; '
                                                         f'did you mean units = {{ length = "{length}", mass = "g" }}?')
    # grams declared: no lighter reading to name
    assert not messages(analyze_json(run_cli, write_design, ALPHA), "size")


def _inches(line: str, key: str) -> str:
    head, sep, rest = line.partition("=")
    if head.strip() != key or not sep:
        return line
    number, _, comment = rest.partition("#")
    return f"{head}= {float(number) / 25.4:.6f}" + (f"   #{comment}" if comment else "")


def error_of(run_cli, path) -> str:
    code, out, err = run_cli("analyze", path)
    assert code == 2 and "Traceback" not in err, err
    return err.strip().splitlines()[-1]


def test_suggestions_name_the_part_meant(run_cli, write_design):
    """[[launch_lug]] was "did you mean 'launch'?"; kind = "tube" had no suggestion ("body tube" had 'body')."""
    assert error_of(run_cli, write_design(ALPHA.replace("[[lug]]", "[[launch_lug]]"))).endswith(
        "launch_lug: unknown key (did you mean 'lug'?)")
    assert error_of(run_cli, write_design(alpha('kind = "body"', 'kind = "tube"'))).endswith(
        "component[1].kind: unknown value 'tube' (did you mean 'body'? choose from nose, body, transition)")


def test_a_mount_bore_typed_in_inches_in_a_mm_file_names_inches(run_cli, write_design):
    data = analyze_json(run_cli, write_design, alpha("mount_diameter = 18 ", "mount_diameter = 0.71 "))
    assert messages(data, "motor_fit") == ["The C6 is 18 mm wide, the motor mount's bore only 0.71 mm: it does not "
                                           "fit; did you mean 0.71 in?"]
    narrow = analyze_json(run_cli, write_design, alpha("mount_diameter = 18 ", "mount_diameter = 13 "))
    assert messages(narrow, "motor_fit")[0].endswith("only 13 mm: it does not fit.")   # no reading takes it


def test_a_range_on_a_text_field_is_refused_in_one_line(run_cli):
    """'fins[0].material=balsa:pla:2' was "unknown material 'balsa:pla:2'"; 'name=1:3:3' one variant named so."""
    for spec, listed in (("fins[0].material=balsa:pla:2", "balsa,pla"), ("name=1:3:3", "1,3")):
        code, out, err = run_cli("sweep", EXAMPLES / "alpha.toml", "--vary", spec)
        field = spec.split("=")[0].split(".")[-1]
        assert code == 2 and out == "" and err.strip() == (
            f"windtunnel: error: --vary {spec}: {field} is a text field: a range START:STOP:COUNT takes numbers; "
            f"list its values with commas ({listed})")



# The tester's Alpha III-like design in mm (fix-design): polystyrene fins of 1/8 in on a 63.5 mm root
ALPHA_MM = """units = { length = "mm", mass = "g" }
[[component]]
kind = "nose"
shape = "ogive"
length = 70
diameter = 24.8
thickness = 1.6
material = "polystyrene"
[[component]]
kind = "body"
length = 241
diameter = 24.8
thickness = 0.5
material = "cardboard"
[[fins]]
count = 3
root_chord = 63.5
tip_chord = 25.4
span = 44
sweep = 38
thickness = 3.2
material = "polystyrene"
[motor]
designation = "C6-5"
mount_diameter = 18
"""


def test_fins_typed_in_inches_in_a_mm_file_fail_where_the_reading_moves_the_margin(run_cli, write_design):
    """thickness = 0.125 (1/8 in meant) in a mm file read 0.8 g fins, 0.2 % of the root chord, and a GO at 1.11 cal
    in silence; 0.09 was only warned of as thinner than paper, GO at 1.12: each read in inches is a NO-GO."""
    for typed, said, margin in (("0.125", "0.2 % of their 63.5 mm root chord, thinner than fins are built", "0.24"),
                                ("0.09", "thinner than paper", "0.42")):
        data = analyze_json(run_cli, write_design, ALPHA_MM.replace("thickness = 3.2", f"thickness = {typed}"))
        fins = [c for c in data["checks"] if c["name"] == "fins" and "thick" in c["message"]]
        assert len(fins) == 1 and fins[0]["status"] == "fail", fins
        assert said in fins[0]["message"] and f"did you mean {typed} in? Read so, the CG lies" in fins[0]["message"]
        assert f"the launch margin {margin} cal" in fins[0]["message"] and data["ready"] == "no-go"
        # written with its unit (meant so): no slip of the file's unit to fail on
        meant = analyze_json(run_cli, write_design, ALPHA_MM.replace("thickness = 3.2", f'thickness = "{typed} mm"'))
        assert not [c for c in meant["checks"] if c["name"] == "fins" and c["status"] == "fail"]


def test_a_span_given_as_the_fins_width_tip_to_tip_is_warned_with_the_margin_of_one_fins_span(run_cli, write_design):
    """span = 3.98 (2 × 1.5 + 0.976 in, the Alpha III's width tip to tip) read each fin 4.1 calibers long and a GO at
    1.56 cal in silence, where the 1.5 in span gives 0.85, NO-GO."""
    inches = ALPHA_MM.replace('length = "mm", mass = "g"', 'length = "in", mass = "oz"').replace(
        "length = 70\ndiameter = 24.8\nthickness = 1.6", "length = 2.75\ndiameter = 0.976\nthickness = 0.0625").replace(
        "length = 241\ndiameter = 24.8\nthickness = 0.5", "length = 9.5\ndiameter = 0.976\nthickness = 0.02").replace(
        "root_chord = 63.5\ntip_chord = 25.4\nspan = 44\nsweep = 38\nthickness = 3.2",
        "root_chord = 2.5\ntip_chord = 1.0\nspan = 3.98\nsweep = 1.5\nthickness = 0.0625").replace(
        "mount_diameter = 18", "mount_diameter = 0.71")
    data = analyze_json(run_cli, write_design, inches)
    wide = [c for c in data["checks"] if c["name"] == "fins" and "tip to tip" in c["message"]]
    assert len(wide) == 1 and wide[0]["status"] == "warn"
    assert "span 3.98 in, 4.1 diameters of the 0.976 in body they stand on" in wide[0]["message"]
    own = analyze_json(run_cli, write_design, inches.replace("span = 3.98", "span = 1.502"))
    assert wide[0]["message"].endswith(f"each spans (W − d)/2: span = 1.502 (read so, the launch margin is "
                                       f"{own['launch']['margin_cal']:.2f} cal, not "
                                       f"{data['launch']['margin_cal']:.2f}).")
    assert not [c for c in own["checks"] if c["name"] == "fins" and "tip to tip" in c["message"]]
