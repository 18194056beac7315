"""One-line refusals whose words misled (a design tester's and an air tester's findings): each now names what was
meant, in the file's own units, and the inputs a flyer pastes are read as meant."""
import tomllib

import pytest

from windtunnel import materials, units
from windtunnel.judging.day import site_altitude
from windtunnel.errors import InputError
from windtunnel.inputs import design
from windtunnel.inputs.design.keys import COMPONENT_KEYS, unknown_key_hint
from windtunnel.inputs.design.launch import launch_conditions

from test_design_errors import GOOD


def variant(old: str, new: str) -> str:
    """The test_design_errors design (a 24 mm rocket) with ``old`` written as ``new`` (its first place)."""
    assert old in GOOD
    return GOOD.replace(old, new, 1)


REFUSED = [
    # a: "'position' is a key of [motor] and [[fins]] and [[mass]] … write it there", as if it moved the tube
    ("a component's position", variant('kind = "body"\n', 'kind = "body"\nposition = 80\n'),
     "component[1].position", "components have no 'position': they stack aft in the order listed, from the nose tip; "
                              "move this [[component]] table to where the part sits in that order"),
    # b: "did you mean 'name'?" for the fin count
    ("a fin count as number", variant("count = 3", "number = 3"), "fins[0].number",
     "unknown key (did you mean 'count'?)"),
    ("a fin count as num_fins", variant("count = 3", "num_fins = 3"), "fins[0].num_fins", "(did you mean 'count'?)"),
    # c: [engine] answered with the list of every top-level key
    ("an [engine] table", GOOD + '[engine]\ndesignation = "C6-5"\n', "engine", "unknown key (did you mean 'motor'?)"),
    # d: "did you mean 'basswood'?", three times balsa's density
    ("a material with its size", variant('thickness = 2\nmaterial = "balsa"',
                                       'thickness = 2\nmaterial = "balsa wood 3/32"'),
     "fins[0].material", "(did you mean 'balsa'? Name the material alone: a size ('3/32') goes in its own field, "
                         "such as thickness)"),
    # f: no suggestion at all
    ("a hemisphere nose", variant('shape = "ogive"', 'shape = "hemisphere"'), "component[0].shape",
     "unknown value 'hemisphere' (did you mean 'ellipsoid'?"),
    ("a round nose", variant('shape = "ogive"', 'shape = "round"'), "component[0].shape", "(did you mean 'ellipsoid'?"),
    # g: the table's keys printed back as a dict
    ("[fins] for [[fins]]", variant("[[fins]]", "[fins]"), "fins",
     "written as one table ([fins]) where an array of tables is read: write [[fins]] (double brackets)"),
    # j: "1e+27 kg is outside 1e-07–1000 kg" in a grams file
    ("a mass in a grams file", GOOD + "[[mass]]\nmass = 1e30\nposition = 100\n", "mass[0].mass",
     "1e+30 g is outside 0.0001–1,000,000 g (a rocket part's mass)"),
    ("a mass with its own unit", GOOD + '[[mass]]\nmass = "3000 lb"\nposition = 100\n', "mass[0].mass",
     "3000 lb is outside 2.20462e-07–2204.62 lb"),
]


@pytest.mark.parametrize("label, text, field, message", REFUSED, ids=[c[0] for c in REFUSED])
def test_a_slip_is_refused_with_what_was_meant(label, text, field, message, write_design, run_cli):
    path = write_design(text)
    code, out, err = run_cli("analyze", path)
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and out == "", err
    assert lines[0].startswith(f"windtunnel: error: {path}: {field}: ")
    assert message in lines[0], lines[0]


def test_a_pods_component_says_its_pod_places_it():
    hint = unknown_key_hint("position", {}, COMPONENT_KEYS, COMPONENT_KEYS,
                                   "pod[0].component[1]")
    assert "the [[pod]]'s position places its stack" in hint


def test_a_wall_of_its_radius_is_solid_on_a_body_but_not_a_tube_fin():
    """A nose's or body tube's wall as thick as its radius is a solid part (OpenRocket's filled one: a solid
    section, read so; a motor in it fails its fit); a tube fin's is refused (it needs its bore)."""
    def read(text):
        return design.from_dict(tomllib.loads(text), "d.toml")
    assert read(variant("diameter = 24\n", "diameter = 24\nthickness = 12\n")).body[0].structure.thickness == 0.012
    assert read(variant("thickness = 0.5", "thickness = 12")).body[1].structure.thickness == 0.012
    tubes = ('[[tube_fins]]\ncount = 6\nlength = 50\ndiameter = 24\nthickness = {}\nposition = 220\n'
             'material = "cardboard"\n')
    assert read(GOOD + tubes.format(11)).tube_fins[0].inner_radius == pytest.approx(0.001)
    with pytest.raises(InputError, match="thickness: is the whole of the tube's radius: a tube fin needs its "
                                                "bore"):
        read(GOOD + tubes.format(12))


@pytest.mark.parametrize("written", ['""', '"   "'])
def test_an_empty_name_is_no_name(written, write_design, run_cli):
    """name = "" headed the report with the file alone: "  (file)"."""
    path = write_design(variant('"t"', written), name="bertha.toml")
    rocket = design.load(path)
    assert rocket.name == "bertha"


@pytest.mark.parametrize("typed, metres", [("−10 mm", -0.01), ("–10 mm", -0.01), ("1e−3 m", 0.001),
                                           ("−1/8 in", -0.003175)])
def test_a_pasted_minus_is_the_minus(typed, metres):
    """"−10 mm" (U+2212) was "not a number with a unit", though a motor designation reads that minus."""
    assert units.parse(typed, "length", "mm") == pytest.approx(metres)


def test_a_pasted_minus_in_a_design(write_design):
    pasted = design.load(write_design(variant("sweep = 20", 'sweep = "−10 mm"'), name="pasted.toml"))
    typed = design.load(write_design(variant("sweep = 20", 'sweep = "-10 mm"'), name="typed.toml"))
    assert pasted.fins[0].planform == typed.fins[0].planform
    with pytest.raises(units.UnitError, match="'10–20 mm'"):   # a dash between numbers is no minus: refused
        units.parse("10–20 mm", "length", "mm")


def test_a_known_name_inside_never_crosses_its_kind():
    assert materials.unknown_hint("3mm birch plywood").startswith(" (did you mean 'birch plywood'?")
    assert "which foam?" in materials.unknown_hint("PVC foam")   # never 'pvc', the solid
    assert materials.unknown_hint("carbon steel") == " (did you mean 'steel'?)"


@pytest.mark.parametrize("typed, metres", [("5 km", 5000.0), ("1 mi", 1609.344), ("1.2 kilometres", 1200.0),
                                           ("5 KM", 5000.0)])
def test_a_site_altitude_in_km_or_miles(typed, metres):
    """--site-altitude "5 km" was "unknown length unit 'km'"."""
    assert site_altitude(typed, "mm") == pytest.approx(metres)


def test_a_site_altitude_in_km_keeps_its_limit(run_cli):
    code, _, err = run_cli("fly", "examples/alpha.toml", "--site-altitude", "7 km")
    assert code == 2 and "--site-altitude: 7 km is not a launch site's altitude (-500–6000 m)" in err


def test_the_launch_tables_heights_take_km_and_no_part_does(write_design, run_cli):
    path = write_design(GOOD + '[launch]\nsite_altitude = "1.5 km"\n')
    assert launch_conditions(path)["site_altitude"] == pytest.approx(1500.0)
    code, _, err = run_cli("analyze", write_design(variant("span = 50", 'span = "0.05 km"'), name="span.toml"))
    assert code == 2 and "unknown length unit 'km'" in err


@pytest.mark.parametrize("typed", ["0", "0 mm", "0 in"])
def test_a_zero_wind_height_is_said_in_metres(typed, run_cli):
    """A bare 0 in a mm design was "0 mm is not the height … (1–100 m)"."""
    code, _, err = run_cli("fly", "examples/alpha.toml", "--wind", "5 m/s", "--wind-height", typed)
    assert code == 2 and "--wind-height: 0 m is not the height a wind speed is measured at (1–100 m)" in err, err


def test_the_failing_margin_in_turbulence_is_named(capsys):
    """"… margin 1.07 cal. That is below the 1 cal required": "That" meant the stated gust's 0.87 cal."""
    import json

    from windtunnel.cli import main
    main(["analyze", "examples/freeform.toml", "--wind", "2.5 m/s", "--turbulence", "30%", "--json"])
    check = next(c for c in json.loads(capsys.readouterr().out)["checks"] if c["name"] == "margin_in_wind")
    gust, flown = check["gust"]["margin_cal"], check["gust"]["flight"]["margin_cal"]
    assert gust < 1 < flown, check   # the case: the gust fails, the seeded flight passes
    assert f"The stated gust's margin, {gust:.2f} cal, is below the 1 cal required" in check["message"]
    assert "That is below" not in check["message"]


def test_the_failing_margin_of_a_staged_flight_is_named(capsys):
    """A staged flight's sentence gives the stack's boost margin, then the upper stage's: "That is below" followed
    the upper stage's 2.27 cal, meaning the boost's 0.96."""
    import json

    from windtunnel.cli import main
    main(["analyze", "examples/two_stage.toml", "--wind", "13 m/s", "--json"])
    check = next(c for c in json.loads(capsys.readouterr().out)["checks"] if c["name"] == "margin_in_wind")
    assert check["status"] == "fail" and check["value"] < 1, check
    assert f"The stack's margin in its boost, {check['value']:.2f} cal, is below the 1 cal required" \
        in check["message"]
