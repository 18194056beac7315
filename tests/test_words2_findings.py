"""The words2 fixer's findings: a bare mass read in kg named wherever it is the slip; no fin roll for a finless
mesh; the names people write for materials, shapes and fractions; fly's warnings said alike."""
from pathlib import Path

import pytest

import windtunnel
from windtunnel.checks import assess
from windtunnel.ready_line import headline

UNSAID = "No mass unit is given (units has no mass), so bare masses are read in kg"
OUNCES = 'did you mean units = { length = "in", mass = "oz" } (or mass = "g")?'

# recheck14's BT-50 kit in inches: a parachute's `mass = 0.3` meant as ounces, read as 300 g
KIT = """
name = "BT-50 kit, inches"
units = { length = "in" }
[[component]]
kind = "nose"
shape = "ogive"
length = 3.5
diameter = 0.976
material = "polystyrene"
thickness = "1/16 in"
[[component]]
kind = "body"
length = 12
diameter = 0.976
thickness = 0.021
material = "cardboard"
[[fins]]
count = 3
root_chord = 2.5
tip_chord = 1.25
span = 2
sweep = 1.25
thickness = "3/32 in"
material = "balsa"
[motor]
designation = "C6-5"
mount_diameter = 0.736
[recovery]
kind = "parachute"
diameter = 12
[[mass]]
name = "chute"
mass = 0.3
position = 5
"""

# a 29 mm rocket on a G80 (a model rocket's motor) whose 1.6 oz payload read as 1.6 kg makes it high power by mass
G80 = KIT.replace("0.976", "1.6").replace("C6-5", "G80").replace("0.736", "1.2").replace(
    'name = "chute"\nmass = 0.3', 'name = "payload"\nmass = 1.6').replace("length = 12", "length = 30")


def _checks(path):
    a = assess(windtunnel.analyze(windtunnel.load(path)))
    return a, {c.name: c for c in a.checks}


def test_a_bare_mass_far_heavier_than_the_rest_names_the_mass_unit_first(write_design):
    """The kit's 0.3 (oz) read as 300 g was NO-GO with "use a longer rail or a motor with more thrust", the units
    never named. Each check whose advice the slip makes wrong names the unit first, the ready line too."""
    a, checks = _checks(write_design(KIT))
    assert checks["size"].status == "warn"
    assert checks["size"].message == (f"{UNSAID}: 'chute' is 0.3 kg, 7.23 times the rest of the rocket (41.5 g with "
                                      f"its motor); {OUNCES}")
    assert checks["rail_exit_speed"].message == (f"{UNSAID}; {OUNCES} As read, it leaves the 1 m rail at 4.1 m/s, "
                                                 "below the 15 m/s guideline: use a longer rail or a motor with more "
                                                 "thrust (no launch lug or rail button in the design: taken as guided "
                                                 "the rail's full 1 m).")
    assert checks["thrust_to_weight"].message.startswith(f"{UNSAID}; {OUNCES} As read, thrust-to-weight 1.8 ")
    assert checks["departure"].status == "fail"
    assert headline(a).startswith(f"{UNSAID}; {OUNCES} As read, leaving the rail at 4.1 m/s")


def test_the_mass_written_with_its_unit_is_no_slip(write_design):
    """The same parachute written "0.3 oz": no heavy part, and it leaves the rail at 19.9 m/s."""
    a, checks = _checks(write_design(KIT.replace("mass = 0.3\n", 'mass = "0.3 oz"\n')))
    assert "size" not in checks
    assert checks["rail_exit_speed"].status == "pass" and checks["rail_exit_speed"].value == "19.9 m/s"
    assert not any("mass unit" in c.message for c in a.checks)


def test_a_mass_meant_in_kg_gets_no_hint_where_grams_make_it_lighter_than_anything_carried(write_design):
    """A payload of 0.06 (kg, as the file reads it) on a slow C6: read in g it would be 0.06 g, lighter than a strip
    of tape, so no unit is named; the remedy stays the rail's or the motor's."""
    a, checks = _checks(write_design(KIT.replace("mass = 0.3\n", "mass = 0.06\n")))
    assert checks["rail_exit_speed"].status == "warn"
    assert checks["rail_exit_speed"].message.startswith("It leaves the 1 m rail at")
    assert not any("mass unit" in c.message for c in a.checks)


def test_a_model_rocket_high_power_by_its_bare_kg_mass_alone_names_the_unit(write_design):
    """1.6 (oz) read as 1.6 kg on a G80: "A high-power rocket (NFPA 1127): … kg at lift-off (over 1,500 g); its
    flyer needs Level 1 certification", info, no word of the mass unit."""
    a, checks = _checks(write_design(G80))
    code = checks["safety_code"]
    assert code.status == "warn"
    assert code.message.startswith(f"{UNSAID}; {OUNCES} As read, a high-power rocket (NFPA 1127): 1.75 kg at "
                                  "lift-off (over 1,500 g)")
    _, said = _checks(write_design(G80.replace("mass = 1.6\n", 'mass = "1.6 kg"\n')))
    assert said["safety_code"].status == "info" and said["safety_code"].message.startswith("A high-power rocket")


def test_a_high_power_lift_off_weight_over_a_third_of_the_thrust_names_the_unit(write_design):
    """An I195 rocket whose 7 (oz) payload reads 7 kg: 2.6 times its weight, "a lighter rocket or a motor with more
    thrust" alone."""
    design = G80.replace("G80", "I195WT").replace("1.2", "1.5").replace('"1.6"', '"2.1"').replace(
        "diameter = 1.6", "diameter = 2.1").replace("mass = 1.6\n", "mass = 7\n")
    _, checks = _checks(write_design(design))
    assert checks["liftoff_weight"].status == "fail"
    assert checks["liftoff_weight"].message.startswith(f"{UNSAID}; {OUNCES} As read, the I195WT averages ")


# --- a mesh with nothing standing out of its body of revolution names no fin roll ---------------------------------

ROOT = Path(__file__).resolve().parents[1]
REAL = next((p for p in (ROOT.parent / "shared" / "reference" / "realmesh",
                         ROOT.parent.parent / "shared" / "reference" / "realmesh") if p.is_dir()), None)
ROLLS = ("at a roll of", "furthest forward (", "fin roll", "drawn at a", "at roll")


def _pdf_text(path) -> str:
    from pypdf import PdfReader
    return " ".join(p.extract_text() for p in PdfReader(path).pages).replace("\n", " ")


@pytest.mark.skipif(REAL is None, reason="the reference meshes are not here")
def test_a_mesh_nose_cone_alone_names_no_fin_roll(run_cli, tmp_path):
    """olx_nose.stl, a nose cone alone: the report's "taken at the roll angle that puts it furthest forward (0°)" and
    "Centre of lateral area at a roll of 0.0° (of the first fin …)", the worksheet's "Fins drawn at a 0° roll (the
    first straight up)" and "outline at a fin roll of 0°" (any mesh was taken to turn with roll)."""
    nose = REAL / "olx_nose.stl"
    code, out, err = run_cli("analyze", nose, "--material", "PLA")
    assert code == 0 and "centre of lateral area" in out, err
    assert not [w for w in ROLLS if w in out], out
    for command in ("report", "worksheet"):
        code, _, err = run_cli(command, nose, "--material", "PLA", "-o", tmp_path / f"{command}.pdf")
        assert code == 0, err
        text = _pdf_text(tmp_path / f"{command}.pdf")
        assert not [w for w in ROLLS if w in text], command


def test_a_finless_mesh_with_a_lug_still_turns_with_roll(tmp_path):
    """What the mesh reader finds standing out of the body (here a launch lug, read as "protrusion 1 (lug?)") turns
    its side view with roll, so its roll is named; the same body without it has none to name."""
    from windtunnel import meshing
    from windtunnel.aero.lateral import turns_with_roll
    text = (ROOT / "examples" / "alpha.toml").read_text()
    finless = windtunnel.load(_write(tmp_path / "finless.toml", text[:text.index("[[fins]]")]
                                     + text[text.index("[[mass]]"):]))
    for lugs in (True, False):
        path = tmp_path / f"body_{lugs}.stl"
        path.write_bytes(meshing.stl_bytes(meshing.rocket_mesh(finless, lugs=lugs) * 1000))
        mesh = windtunnel.load(path, units="mm", material="PLA")
        assert not mesh.fins and bool(mesh.mesh.recognition.protrusions) == lugs
        assert turns_with_roll(mesh) == lugs


def _write(path, text: str):
    path.write_text(text, encoding="utf-8")
    return path


# --- the names people write: materials, shapes, one-character fractions -------------------------------------------

@pytest.mark.parametrize("name, table", [("glass fibre", "fibreglass"), ("Glass-Fiber", "fibreglass"),
                                         ("GFRP", "fibreglass"), ("ABS plastic", "abs"), ("PLA plastic", "pla"),
                                         ("PLA filament", "pla"), ("birch ply", "birch plywood"), ("ply", "plywood"),
                                         ("Perspex", "acrylic"), ("balsa wood", "balsa")])
def test_the_names_builders_write_are_the_tables_materials(name, table):
    """"glass fibre" was "did you mean carbon fibre?" (it is fibreglass); "ABS plastic" unknown with no word."""
    from windtunnel import materials
    assert materials.known(name) == table


@pytest.mark.parametrize("typed, inches", [("⅛ in", 0.125), ("7½ in", 7.5), ("7 ½ in", 7.5), ("7-½ in", 7.5),
                                           ('¾"', 0.75), ("1⁄8 in", 0.125), ("-½ in", -0.5)])
def test_one_character_fractions_are_read_as_the_ascii_ones(typed, inches):
    """"⅛ in" was "not a number with a unit", "7½ in" "unknown length unit '½ in'"."""
    from windtunnel import units
    assert units.parse(typed, "length", "mm") == pytest.approx(inches * 0.0254)


def test_a_bare_one_character_fraction_in_a_metric_file_asks_its_unit():
    """A bare "⅛" in a mm file is no 0.125 mm: its unit is asked for, as "1/8"'s."""
    from windtunnel import units
    with pytest.raises(units.UnitError, match=r"'⅛' is a fraction with no unit, where a bare number is mm"):
        units.parse("⅛", "length", "mm")


@pytest.mark.parametrize("written, shape", [("elliptical", "ellipsoid"), ("parabola", "parabolic"),
                                            ("von Karman ogive", "vonkarman"), ("Von Kármán Ogive", "vonkarman")])
def test_the_shape_names_kits_write_are_the_shapes(write_design, written, shape):
    """"elliptical", "parabola" and "von Karman ogive" were refused as unknown values (with a did-you-mean)."""
    design = KIT.replace('mass = 0.3\n', 'mass = "0.3 oz"\n')
    rocket = windtunnel.load(write_design(design.replace('shape = "ogive"', f'shape = "{written}"')))
    assert rocket.body[0].shape == shape


# --- a bare height that fits in metres and in feet names both --------------------------------------------------------

def test_a_bare_wind_height_in_an_inch_file_names_feet_first_and_metres(run_cli, write_design):
    """`--wind-height 10` in an inch file suggested only "10 m"; "10 ft" (3 m) is as likely there, and first in a
    design of inches; [launch] wind_height reads alike."""
    path = write_design(KIT.replace('mass = 0.3\n', 'mass = "0.3 oz"\n'))
    # (the wind with its unit: a bare wind in an inch design is asked for its own)
    code, _, err = run_cli("fly", path, "--wind", "3 m/s", "--wind-height", "10")
    assert code == 2 and err.strip().endswith('10 in is not the height a wind speed is measured at (1–100 m); '
                                              'did you mean "10 ft" or "10 m"?'), err
    in_file = write_design(path.read_text() + '\n[launch]\nwind = "3 m/s"\nwind_height = 10\n', "launch.toml")
    code, _, err = run_cli("fly", in_file)
    assert code == 2 and err.strip().endswith('did you mean "10 ft" or "10 m"?'), err
    # 200 in is 5.08 m, but a height is given in metres or feet (a bare 1000 in a mm file flew 1 m): asked
    code, _, err = run_cli("fly", path, "--wind", "3 m/s", "--wind-height", "200")
    assert code == 2 and err.strip().endswith('give its unit, "200 ft" or "200 in"'), err
