"""The parse fixer's findings: slips of a unit or a word in a design file, said as the slip they are."""
import pytest

import windtunnel
from windtunnel import units
from windtunnel.checks import assess
from windtunnel.ready_line import headline

from test_checks import BASE

# test_checks' Alpha-like design in mm with no mass unit and 0.5 g of clay 20 mm from the tip, written bare
ALPHA = BASE.replace('units = { length = "mm", mass = "g" }', 'units = { length = "mm" }').replace(
    'name = "parachute"\nmass = 8\nposition = 120', 'name = "clay"\nmass = 0.5\nposition = 20')

BERTHA = """
name = "Estes Big Bertha"
units = { length = "inches" }

[[component]]
kind = "nose"
shape = "ogive"
length = 4.5
diameter = 1.637
thickness = 0.06
material = "polystyrene"

[[component]]
kind = "body"
length = 19.7
diameter = 1.637
thickness = 0.021
material = "cardboard"

[[fins]]
count = 4
root_chord = 3.75
tip_chord = 2.0
span = 2.5
sweep = 1.75
thickness = 0.094
material = "balsa"

[[mass]]
name = "motor mount + rings + clay"
mass = 0.4
position = 20.5

[[mass]]
name = "parachute"
mass = 0.35
position = 8

[motor]
designation = "C6-5"
mount_diameter = 0.736
"""

UNSAID = "No mass unit is given (units has no mass), so bare masses are read in kg"


def _checks(path):
    a = assess(windtunnel.analyze(windtunnel.load(path)))
    return a, {c.name: c for c in a.checks}


def test_a_bare_mass_read_in_kg_names_the_mass_unit_not_the_position(write_design):
    """`mass = 1` (1 g of clay) in a file whose units give only a length was read as 1 kg, and the no-go blamed its
    place: "'clay' (1e+03 g) is placed 20 mm from the nose tip …; did you mean 20 cm?". The mass unit is named (0.5
    here: this outline's 1 kg is denser than steel, refused on reading, test_plausibility's test)."""
    a, checks = _checks(write_design(ALPHA))
    assert headline(a) == (f"{UNSAID}: 'clay' is 0.5 kg, and the rocket has no room for it 20 mm from the nose tip "
                           '(at most 15.2 g can be centred there, even as tungsten); did you mean units = '
                           '{ length = "mm", mass = "g" } (or mass = "oz")?')
    assert "20 cm" not in checks["size"].message and "1e+03" not in checks["size"].message
    assert checks["rail_exit_speed"].message.startswith(f"{UNSAID}: the C6 never lifts its 535 g off a 1 m rail")


def test_a_mass_written_in_kg_keeps_the_position_hint(write_design):
    """The same mass written with its unit is no slip of the mass unit: its position is checked."""
    a, checks = _checks(write_design(ALPHA.replace("mass = 0.5\n", 'mass = "0.5 kg"\n')))
    assert checks["size"].message == ("'clay' (500 g) is placed 20 mm from the nose tip, where the rocket has no room "
                                      "for it (at most 15.2 g can be centred there, even as tungsten); check its "
                                      "position; did you mean 20 cm?")
    assert checks["rail_exit_speed"].message == "The C6 never lifts it off a 1 m rail."


def test_a_rocket_too_heavy_to_lift_for_its_bare_kg_masses_names_ounces_in_an_inch_file(write_design):
    """The Big Bertha's 0.4 and 0.35 (ounces) read as kg: 820 g on a C6, "The C6 never lifts it off a 1 m rail",
    no word of the mass unit. In a file of inches ounces are named first."""
    a, checks = _checks(write_design(BERTHA))
    assert headline(a) == (f"{UNSAID}: the C6 never lifts its 819 g off a 1 m rail; did you mean units = "
                           '{ length = "in", mass = "oz" } (or mass = "g")?')
    # kg said, the same masses still read a rocket no C6 lifts: the hint still asks (it was silent)
    a, checks = _checks(write_design(BERTHA.replace('{ length = "inches" }', '{ length = "inches", mass = "kg" }')))
    assert headline(a) == ('Units gives mass = "kg", so bare masses are read in kg: the C6 never lifts its 819 g off '
                           'a 1 m rail; did you mean units = { length = "in", mass = "oz" } (or mass = "g")?')


@pytest.mark.parametrize("kg, said", [(1.0, "1 kg"), (0.5, "500 g"), (0.0004, "0.4 g"), (0.01134, "11.3 g"),
                                      (8.041, "8.04 kg"), (1234.0, "1,234 kg")])
def test_mass_words_have_sensible_digits(kg, said):
    assert units.mass_words(kg) == said


@pytest.mark.parametrize("typed, inches", [("1/8 in", 0.125), ('3/16"', 0.1875), ("1 1/2 in", 1.5),
                                           ("1-1/2 in", 1.5), ("1/8in", 0.125), ("11/2 in", 5.5)])
def test_fractional_inches_are_read_as_kit_instructions_write_them(typed, inches):
    """'"1/8 in"' was "unknown length unit '/8 in'", "1 1/2 in" not a number with a unit."""
    assert units.parse(typed, "length", "mm") == pytest.approx(inches * 0.0254)
    assert units.split(typed, "mm") == (pytest.approx(inches), "in")


@pytest.mark.parametrize("typed, said", [
    ("1.5/2 in", "'1.5/2 in' is not a fraction windtunnel reads: write it with whole numbers (\"1/8 in\", "
                 "\"1 1/2 in\" or \"1-1/2 in\") or as a decimal (\"0.125 in\")"),
    ("1 - 1/2 in", "'1 - 1/2 in' is not a fraction windtunnel reads"),
    ("1/2/3 in", "'1/2/3 in' is not a fraction windtunnel reads"),
    ("1/0 in", "'1/0 in' divides by zero"),
    ("1/8", "'1/8' is a fraction with no unit, where a bare number is mm: give its unit (\"1/8 in\")")])
def test_a_fraction_not_read_is_refused_saying_what_to_write(typed, said):
    with pytest.raises(units.UnitError) as caught:
        units.parse(typed, "length", "mm")
    assert str(caught.value).startswith(said)


def test_a_fraction_in_a_design_file_is_read_and_a_bare_one_in_an_inch_file_is_inches(write_design):
    rocket = windtunnel.load(write_design(BASE.replace("thickness = 0.5", 'thickness = "1/64 in"')))
    assert rocket.body[1].structure.thickness == pytest.approx(0.0254 / 64)
    assert units.parse("1/8", "length", "in") == pytest.approx(0.003175)
    assert units.parse("5 m/s", "speed", "m/s") == 5.0   # a slash in the unit is no fraction


@pytest.mark.parametrize("typed, kind", [("plastic", "plastic"), ("Plastics", "plastic"), ("wood", "wood"),
                                         ("3D printed", "filament"), ("metal", "metal")])
def test_a_kind_of_material_names_the_tables_materials_of_that_kind(run_cli, write_design, typed, kind):
    """`material = "plastic"` was "did you mean 'pla'?" (the nearest string): PLA is 1,240 kg/m³, a kit's
    polystyrene 1,050. The kind's materials are named to choose from."""
    from windtunnel import materials
    path = write_design(BASE.replace('material = "polystyrene"', f'material = "{typed}"', 1))
    code, out, err = run_cli("analyze", path)
    listed = ", ".join(materials.KINDS[kind])
    assert code == 2 and err.strip().endswith(f"component[0].material: unknown material {typed!r} (which {kind}? the "
                                              f"table has {listed}); or give density = … kg/m³"), err
    assert "pla" in materials.KINDS["plastic"] and "polystyrene" in materials.KINDS["plastic"]
    assert materials.unknown_hint("balsa wod") == " (did you mean 'balsa'?)"   # a misspelling: the nearest still


@pytest.mark.parametrize("typed, shape", [("tangent ogive", "ogive"), ("Tangent-Ogive", "ogive"),
                                          ("von Kármán", "vonkarman"), ("LV-Haack", "lvhaack"),
                                          ("power series", "power")])
def test_a_shape_s_other_name_is_read_as_the_shape(write_design, typed, shape):
    """`shape = "tangent ogive"` was "unknown value 'tangent ogive'" with no word of ogive."""
    rocket = windtunnel.load(write_design(BASE.replace('shape = "ogive"', f'shape = "{typed}"', 1)))
    assert rocket.body[0].shape == shape


@pytest.mark.parametrize("text, said", [
    ('shape = "secant ogive"', 'component[0].shape: a secant ogive is shape = "ogive" with its parameter below 1'),
    ('shape = "tangent ogive"\nparameter = 0.5', "component[0].shape: a tangent ogive's parameter is 1 (below 1 is "
                                                 'a secant ogive): write shape = "ogive" with parameter = 0.5'),
    ('shape = "tangent ogiv"', "component[0].shape: unknown value 'tangent ogiv' (did you mean 'ogive'? choose from "
                               "conical, ogive,")])
def test_an_ogive_named_against_its_parameter_or_misspelt_is_refused_saying_which(run_cli, write_design, text, said):
    code, out, err = run_cli("analyze", write_design(BASE.replace('shape = "ogive"', text, 1)))
    assert code == 2 and said in err, err


def test_a_secant_ogive_with_its_parameter_is_that_ogive(write_design):
    text = BASE.replace('shape = "ogive"', 'shape = "secant ogive"\nparameter = 0.5', 1)
    nose = windtunnel.load(write_design(text)).body[0]
    assert (nose.shape, nose.parameter) == ("ogive", 0.5)


@pytest.mark.parametrize("written, table", [
    ('"mm"', 'units = { length = "mm", mass = "g" } (mass: the unit its masses are in; left out, they are kg)'),
    ('"inches"', 'units = { length = "inches", mass = "oz" }'),
    ('"g"', 'units = { length = "mm", mass = "g" } (length: the unit its sizes are in; left out, they are metres)'),
    ("5", 'units = { length = "mm", mass = "g" } (the units its numbers are written in)')])
def test_units_written_as_a_word_shows_the_table_it_needs(run_cli, write_design, written, table):
    """`units = "mm"` was "units: expected a table, got 'mm'", with no word of `{ length = "mm" }`."""
    path = write_design(BASE.replace('units = { length = "mm", mass = "g" }', f"units = {written}"))
    code, out, err = run_cli("analyze", path)
    assert code == 2 and f"{path}: units: expected a table, got " in err and f": write {table}" in err, err
