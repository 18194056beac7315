"""Every kind of bad design input: one line naming file and field, exit code 2, no traceback."""
from pathlib import Path

import pytest

GOOD = """
name = "t"
units = { length = "mm", mass = "g" }
[[component]]
kind = "nose"
shape = "ogive"
length = 70
diameter = 24
material = "balsa"
[[component]]
kind = "body"
length = 200
diameter = 24
thickness = 0.5
material = "cardboard"
[[fins]]
count = 3
root_chord = 50
tip_chord = 30
span = 50
sweep = 20
thickness = 2
material = "balsa"
"""


def variant(old: str, new: str) -> str:
    assert old in GOOD
    return GOOD.replace(old, new, 1)


CASES = [
    ("toml syntax", variant("length = 70", "length = = 70"), "", "at line 7"),
    ("unknown key", variant("length = 70", "lenght = 70"), "component[0].lenght", "did you mean 'length'"),
    # a key is suggested among those its kind takes: 'diameter' (a nose's or a body's) was, and then refused
    ("a transition's diameter_fore", GOOD + '[[component]]\nkind = "transition"\nlength = 30\ndiameter_fore = 24\n'
     'aft_diameter = 30\nmaterial = "balsa"\n', "component[2].diameter_fore", "did you mean 'fore_diameter'?"),
    ("a parachute's lenght", GOOD + '[recovery]\ndiameter = 300\nlenght = 500\n', "recovery.lenght",
     "unknown key (known: cd, deploy, deploy_altitude, deploy_delay, diameter, kind)"),
    ("a streamer's lenght", GOOD + '[recovery]\nkind = "Streamer"\nlenght = 500\nwidth = 50\n', "recovery.lenght",
     "did you mean 'length'?"),
    ("missing dimension", variant("diameter = 24\nmaterial", "material"), "component[0].diameter", "missing"),
    ("negative dimension", variant("length = 200", "length = -200"), "component[1].length", "must be > 0"),
    ("unknown shape", variant('shape = "ogive"', 'shape = "ogiv"'), "component[0].shape", "did you mean 'ogive'"),
    # a tangent ogive shorter than its radius (8 mm for 12 mm) has no profile: it was analysed with a step at its
    # base, the nose reaching 0.44 R (its CP and volume of no real nose)
    ("ogive shorter than its radius", variant("length = 70", "length = 8"), "component[0].shape",
     "cannot change the radius by 12 mm"),
    ("unknown material", variant('material = "cardboard"', 'material = "cardbord"'), "component[1].material",
     "did you mean 'cardboard'"),
    ("not a unit", variant("span = 50", 'span = "50 parsecs"'), "fins[0].span", "unknown length unit"),
    ("unknown units table value", variant('length = "mm"', 'length = "mmm"'), "units.length", "unknown value"),
    ("zero span", variant("span = 50", "span = 0"), "fins[0].span", "must be > 0"),
    ("root behind the end", variant("sweep = 20", "sweep = 20\nposition = 260"), "fins[0].position",
     "behind the rocket's aft end"),
    ("fin count", variant("count = 3", "count = 30"), "fins[0].count", "from 1 to 24"),
    # a root longer than the rocket was "fins[0].sweep: the fin reaches ahead of the nose tip"
    ("root longer than the rocket", variant("root_chord = 50", "root_chord = 300"), "fins[0].root_chord",
     "the 300 mm root is longer than the 270 mm rocket (a fin sits flush with the aft end unless its position says)"),
    # listed from the trailing edge: "the first point … must be at x = 0" with the 0 there, at the end
    ("freeform points backwards", variant("count = 3", 'count = 3\nkind = "freeform"\npoints = [[50, 0], '
                                          "[40, 40], [20, 40], [0, 0]]").replace(
        "root_chord = 50\ntip_chord = 30\nspan = 50\nsweep = 20\n", ""), "fins[0].points",
     "run backwards (the last point is at x = 0): list them from the root leading edge"),
    # a CG override outside its part was taken as given (the body's CG at 5 mm, in the nose cone), as a [[mass]]
    # behind the tail is not
    ("cg from the part's front", variant("thickness = 0.5", "thickness = 0.5\ncg = 5"), "component[1].cg",
     "5 mm is outside the part (70–270 mm from the nose tip); cg is measured from the nose tip: did you mean 75 mm?"),
    ("cg behind the nose", variant('material = "balsa"', 'material = "balsa"\ncg = 400'), "component[0].cg",
     "400 mm is outside the part (0–70 mm from the nose tip)"),
    ("cg of the fins", variant("thickness = 2", "thickness = 2\ncg = 100"), "fins[0].cg",
     "100 mm is outside the part (220–270 mm from the nose tip)"),
    ("unknown finish", variant('name = "t"', 'name = "t"\nfinish = "glossy"'), "finish", "choose from rough"),
    ("motor file missing", GOOD + '[motor]\nfile = "nope.eng"\n', "motor.file", "not found"),
    ("unknown designation", GOOD + '[motor]\ndesignation = "Q9000"\n', "motor.designation", "no motor"),
    ("delay not offered", GOOD + '[motor]\ndesignation = "C6-9"\n', "motor.designation", "9 s delay"),
    # it said "no motor 'H128W-14' in the bundled library: give its thrust-curve file instead"
    ("another maker's motor", GOOD + '[motor]\ndesignation = "H128W-14"\nmanufacturer = "Estes"\n', "motor.designation",
     'no Estes H128W-14 in the bundled library; the AeroTech H128W-14 is: give manufacturer = "AeroTech"'),
    ("freeform crossing", variant('count = 3', 'kind = "freeform"\npoints = [[0,0],[50,40],[0,40],[50,0]]\ncount = 3')
     .replace("root_chord = 50\ntip_chord = 30\nspan = 50\nsweep = 20\n", ""), "fins[0].points", "crosses itself"),
    # a key of another kind would be ignored silently (a freeform fin's span): refused, naming its kinds
    ("span on a freeform fin", variant("count = 3", 'count = 3\nkind = "freeform"\npoints = [[0, 0], [20, 40], '
                                       "[50, 0]]"), "fins[0].root_chord", "only to elliptical and trapezoidal"),
    ("points on a trapezoidal fin", variant("count = 3", "count = 3\npoints = [[0, 0], [20, 40], [50, 0]]"),
     "fins[0].points", "does not apply to a trapezoidal fin set"),
    ("tip chord of an elliptical fin", variant("count = 3", 'count = 3\nkind = "elliptical"'), "fins[0].tip_chord",
     "does not apply to an elliptical fin set"),
    ("shape of a body tube", variant("length = 200", 'length = 200\nshape = "ogive"'), "component[1].shape",
     "does not apply to a body component (only to nose and transition)"),
    ("fore diameter of a nose", variant("length = 70", "length = 70\nfore_diameter = 10"),
     "component[0].fore_diameter", "only to transition"),
    ("a streamer's diameter", GOOD + '[recovery]\nkind = "streamer"\nlength = 500\nwidth = 50\ndiameter = 300\n',
     "recovery.diameter", "does not apply to a streamer"),
    ("a lug's height", GOOD + "[[lug]]\nlength = 30\ndiameter = 5\nposition = 150\nheight = 3\n",
     "lug[0].height", "only to button"),
    # the range named is the field's own, not a part length's ("outside 1e-05–150 m"), in the percent written
    ("a wind height out of range", GOOD + '[launch]\nwind = "5 m/s"\nwind_height = "5000 m"\n',
     "launch.wind_height", "5000 m is not the height a wind speed is measured at (1–100 m)"),
    # a length below the part floor said in the file's unit, with the unit that fits (it said "3e-06 m is outside
    # 1e-05–150 m")
    ("a fin thickness in metres in a mm file", variant("thickness = 2", "thickness = 0.003"), "fins[0].thickness",
     '0.003 mm is not a rocket part\'s length or position (0.01–150000 mm); did you mean "0.003 m"?'),
    # gusts or a direction of no wind were dropped in silence: the flight was in still air
    ("gusts of no wind", GOOD + '[launch]\nturbulence = "20%"\n', "launch.turbulence", "of no wind: give its speed"),
    ("a direction of no wind", GOOD + '[launch]\nwind_from = 0\n', "launch.wind_from", "of no wind: give its speed"),
    ("a turbulence in percent out of range", GOOD + '[launch]\nwind = "5 m/s"\nturbulence = "100%"\n',
     "launch.turbulence", "100 % is outside 0–50 % (a turbulence intensity σ/U)"),
    # a delay with its unit ("5 s") was "must be a number"; one in another unit is converted, an unknown one named
    ("a delay in minutes", GOOD + '[motor]\ndesignation = "C6"\ndelay = "5 min"\n', "motor.delay",
     "300 s is outside 0–60 s (an ejection delay)"),
    ("a delay in hours", GOOD + '[motor]\ndesignation = "C6"\ndelay = "5 h"\n', "motor.delay",
     "unknown time unit 'h' in '5 h' (known: s, ms, min)"),
    # "-80° is not a fin's sweep angle (from −80° to 80°)": the bounds themselves are not taken, and now said so
    ("a sweep angle on its bound", variant("sweep = 20", 'sweep = "-80 deg"'), "fins[0].sweep",
     "-80° is not a fin's sweep angle (between −80° and 80°, not either)"),
    # the body's diameter in inches (0.945) in a mm file: "thickness: is larger than the radius" blamed the wall
    ("a body diameter in another unit", variant("length = 200\ndiameter = 24", "length = 200\ndiameter = 0.945"),
     "component[1].thickness", "0.5 mm is larger than the radius of its 0.945 mm diameter; did you mean 0.945 in "
                               "(the part before it is 24 mm across)?"),
    # the nose's (0.945 in, 24 mm) with no part before it: the part after it names the size
    ("a nose diameter in another unit", variant("length = 70\ndiameter = 24", "length = 70\ndiameter = 0.945\n"
                                                                                "thickness = 1.5"),
     "component[0].thickness", "1.5 mm is larger than the radius of its 0.945 mm diameter; did you mean 0.945 in "
                               "(the part after it is 24 mm across)?"),
]


@pytest.mark.parametrize("label, text, field, message", CASES, ids=[c[0] for c in CASES])
def test_bad_design_is_one_clear_line(label, text, field, message, write_design, run_cli):
    path = write_design(text)
    code, out, err = run_cli("analyze", path)
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith(f"windtunnel: error: {path}: {field}")
    assert message in lines[0]
    assert "Traceback" not in err and out == ""


MALFORMED_ENG = """; a broken motor file
C6 18 70 0-3-5-7 0.0108 0.0231 ES
0.031 0.946
0.092 four
"""


def test_malformed_motor_file_names_the_line(write_design, run_cli, tmp_path):
    (tmp_path / "broken.eng").write_text(MALFORMED_ENG)
    path = write_design(GOOD + '[motor]\nfile = "broken.eng"\n')
    code, _, err = run_cli("analyze", path)
    assert code == 2
    assert err.strip() == (f"windtunnel: error: {tmp_path / 'broken.eng'}: line 4: motor C6: expected 'time thrust', "
                           "got '0.092 four'")


def test_a_motor_of_a_database_is_chosen_by_file_and_designation(write_design, run_cli):
    """`[motor] file = "thrustcurve-database.eng"` with `designation = "C6-5"` was refused ("give either file or
    designation"): a design could not fly one motor of a database, as --motor FILE:DESIGNATION does. Both now
    choose it; a maker shared or a delay not offered is refused naming the design's field and the key to add."""
    motor = '[motor]\nfile = "thrustcurve-database.eng"\ndesignation = "C6-5"\n'
    code, out, err = run_cli("analyze", write_design(GOOD + motor + 'manufacturer = "Estes"\n'))
    assert code == 0 and "motor Estes C6 (C, 8.82 N·s, burn 1.86 s, delay 5 s)" in out, err
    path = write_design(GOOD + motor)
    code, _, err = run_cli("analyze", path)
    assert code == 2 and err.startswith(f"windtunnel: error: {path}: motor.designation: ") and \
        'the file holds the C6 of Apogee, Estes, Quest: give the maker too (manufacturer = "Apogee")' in err, err
    code, _, err = run_cli("analyze", write_design(GOOD + motor.replace("C6-5", "Estes C6-4")))
    assert code == 2 and "motor.designation: " in err and "the file's C6 offers no 4 s delay" in err, err


def test_not_a_motor_file(write_design, run_cli, tmp_path):
    (tmp_path / "text.eng").write_text("hello world\n")
    code, _, err = run_cli("analyze", write_design(GOOD + '[motor]\nfile = "text.eng"\n'))
    assert code == 2 and "RASP header" in err


def test_missing_design_file(run_cli, tmp_path):
    code, _, err = run_cli("analyze", tmp_path / "none.toml")
    assert code == 2 and err.strip().endswith("none.toml: no such file")


@pytest.mark.parametrize("typed, said", [
    ("rocket", "no such file; did you mean {d}/rocket.toml?"),         # the suffix left out
    ("rocekt.toml", "no such file; did you mean {d}/rocket.toml?"),    # two letters swapped
    ("Rocket.toml", "no such file; did you mean {d}/rocket.toml? (names differ in upper and lower case here)"),
    ("alpha.toml", "no such file here; the bundled example of that name is {bundled}"),   # the README's, elsewhere
    ("other.toml", "no such file")])
def test_a_missing_file_names_the_one_meant(run_cli, tmp_path, typed, said):
    from importlib import resources
    (tmp_path / "rocket.toml").write_text(GOOD)
    (tmp_path / "notes.txt").write_text("x")
    bundled = Path(str(resources.files("windtunnel") / "data" / "examples" / "alpha.toml"))
    code, out, err = run_cli("analyze", tmp_path / typed)
    assert code == 2 and out == ""
    assert err.strip() == f"windtunnel: error: {tmp_path / typed}: " + said.format(d=tmp_path, bundled=bundled)


@pytest.mark.parametrize("command, there, typed, said", [
    # Windows hides a known type's extension: d.toml.txt shows as d.toml, and "d.toml" was just "no such file"
    (("analyze", "{t}"), "d.toml.txt", "d.toml", "no such file; there is {d}/d.toml.txt (Windows hides its .txt): "
                                                 "an editor added .txt to its name: rename it to d.toml"),
    (("analyze", "{t}", "--material", "PLA"), "m.stl.download", "m.stl",
     "no such file; there is {d}/m.stl.download (Windows may hide its .download): if it is the file meant, rename it "
     "to m.stl"),
    (("fly", "examples/alpha.toml", "--motor", "{t}"), "my.eng.txt", "my.eng",
     "no such file; there is {d}/my.eng.txt (Windows hides its .txt)"),
    (("batch", "{t}"), "d.toml.txt", "d.toml", "no such file or folder; there is {d}/d.toml.txt"),
    (("analyze", "meshes/alpha.stl", "--material", "PLA", "--with", "{t}"), "x.toml.txt", "x.toml",
     "Invalid value for '--with': File '{d}/x.toml' does not exist. There is {d}/x.toml.txt (Windows hides its .txt)"),
])
def test_a_missing_file_with_one_more_extension_beside_it_is_named(run_cli, tmp_path, monkeypatch, command, there,
                                                                   typed, said):
    from conftest import ROOT
    (tmp_path / there).write_text(GOOD)
    monkeypatch.chdir(ROOT)
    code, out, err = run_cli(*(a.format(t=tmp_path / typed) for a in command))
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert said.format(d=tmp_path) in err, err


def test_two_files_with_one_more_extension_are_not_guessed_between(run_cli, tmp_path):
    for name in ("d.toml.txt", "d.toml.bak"):
        (tmp_path / name).write_text(GOOD)
    assert run_cli("analyze", tmp_path / "d.toml")[2].strip().endswith("d.toml: no such file")


def test_bad_cg_option(run_cli):
    code, _, err = run_cli("analyze", "--cg", "12 parsecs")
    assert code == 2 and "--cg" in err


def test_a_motor_longer_than_the_rocket_asks_about_the_files_unit(write_design, run_cli):
    """big_vonkarman.toml (a cm file) declared mm: "motor.position: the 124 mm motor reaches ahead of the nose tip"
    sent the user to the motor; the rocket, 100 mm long as read, is what is off."""
    from conftest import EXAMPLES
    text = (EXAMPLES / "big_vonkarman.toml").read_text()
    assert 'length = "cm"' in text
    code, _, err = run_cli("analyze", write_design(text.replace('length = "cm"', 'length = "mm"', 1)))
    assert code == 2 and err.count("\n") == 1
    assert ("the 124 mm motor reaches ahead of the nose tip of a rocket 100 mm long: are its lengths in a larger "
            "unit than the file's mm?") in err, err


def test_a_value_read_before_is_read_again_as_it_was_and_refused_where_it_was():
    """``_Table`` keeps what it read and passed by the value, its kind, unit and checks: the same value read again
    is the same number (a minus zero kept apart from zero, an int from a float), and a value read before refused
    under other checks, or in another field, is refused there, naming that field."""
    import math

    from windtunnel.errors import InputError
    from windtunnel.inputs.design.table import _Table

    def table(data, where="fins[0]"):
        return _Table(data, where, "t.toml", set(data), "mm", "g")

    for _ in range(2):   # (the second read from what the first kept)
        assert table({"span": "50 mm"}).length("span") == 0.05
        assert math.copysign(1.0, table({"position": -0.0}).length("position")) == -1.0
        assert math.copysign(1.0, table({"position": 0.0}).length("position")) == 1.0
        assert table({"mass": 8}).mass("mass") == 0.008
        assert table({"cg": "8 in"}).length("cg") == 8 * 0.0254
    for checks, field in (({"positive": True}, "position"), ({"positive": True}, "sweep")):
        with pytest.raises(InputError, match=rf"fins\[1\]\.{field}.*must be > 0"):
            table({field: 0.0}, "fins[1]").length(field, **checks)
    with pytest.raises(InputError, match=r"fins\[0\]\.thickness.*must be ≥ 0"):
        table({"thickness": "-5 mm"}).length("thickness", nonnegative=True)
    assert table({"thickness": "-5 mm"}).length("thickness") == -0.005
