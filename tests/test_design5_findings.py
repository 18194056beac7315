"""The design tester's findings, fifth round (fix-design): a mass in kg in a file of grams, on a tail [[mass]] or on a
weighed part with no material to hold it to."""
from conftest import EXAMPLES, analyzed

ALPHA = (EXAMPLES / "alpha.toml").read_text(encoding="utf-8")
FINS = 'thickness = 2\nmaterial = "balsa"\n'


def test_a_tail_mass_in_kg_in_a_file_of_grams_leaves_ready_incomplete(run_cli, write_design):
    """A 25 g tail weight typed 0.025 read 0.025 g: STABLE 1.63 cal, GO, its warning asking "in kg?" and giving no
    margin. Read as the 25 g it asks about, 0.41 cal, NO-GO."""
    tail = '\n[[mass]]\nname = "tail ballast"\nmass = {}\nposition = 265\n'
    data, checks = analyzed(run_cli, write_design(ALPHA + tail.format("0.025")))
    assert data["ready"] == "incomplete" and checks["size"]["undecided"] is True
    assert checks["size"]["message"] == (
        "One reading of the design is GO, the other NO-GO: 'tail ballast' is 0.025 g (in kg, 25 g): lighter than any "
        "part a rocket carries; is a mass in kg in this file of g? (read so, the launch margin is 0.41 cal, not 1.63);"
        " that is below the 1 cal required.")
    meant, _ = analyzed(run_cli, write_design(ALPHA + tail.format("25"), "meant.toml"))
    assert meant["ready"] == "no-go" and round(meant["launch"]["margin_cal"], 2) == 0.41
    # written with its own unit, the number is no slip of the file's unit
    _, checks = analyzed(run_cli, write_design(ALPHA + tail.format('"0.05 g"'), "written.toml"))
    assert "size" not in checks


def test_a_weighed_part_with_no_material_in_kg_is_said_with_its_margin(run_cli, write_design):
    """Fins weighed 18.1 g typed 0.0181 (no material to compare with) read 0.018 g: STABLE 1.77 cal, GO, with no
    word. Read in kg they are 0.90 cal, NO-GO. A parachute ahead of the CG in kg only warns: the margin shown is the
    lower."""
    assert FINS in ALPHA
    slipped = ALPHA.replace(FINS, "thickness = 3\nmass = 0.0181\n")
    data, checks = analyzed(run_cli, write_design(slipped))
    assert data["ready"] == "incomplete" and checks["size"]["undecided"] is True
    assert "'3 trapezoidal fins' is 0.0181 g (in kg, 18.1 g)" in checks["size"]["message"]
    assert "(read so, the launch margin is 0.90 cal, not 1.77)" in checks["size"]["message"]
    forward = ALPHA.replace("mass = 8\n", "mass = 0.008\n", 1)
    data, checks = analyzed(run_cli, write_design(forward, "chute.toml"))
    assert data["ready"] == "go" and "undecided" not in checks["size"]
    assert checks["size"]["message"].endswith("(read so, the launch margin is 1.63 cal, not 1.03).")


def test_fins_written_for_count_in_a_fin_set_asks_for_count(run_cli, write_design):
    """`fins = 3` in a [[fins]] table was "'fins' is a key of [[pod]] and the top level, not of [[fins]]: write it
    there", sending the number of fins to a table where it is a fin set."""
    assert "count = 3\n" in ALPHA
    code, out, err = run_cli("analyze", write_design(ALPHA.replace("count = 3\n", "fins = 3\n", 1)))
    assert code == 2 and out == "" and err.strip().endswith("fins[0].fins: unknown key (did you mean 'count'?)")


def test_export_of_a_design_keeps_its_launch_table(run_cli, write_design, tmp_path):
    """`export design.toml -o copy.toml` left out the design's [launch]: freeform.toml in its own 5 m/s wind is NO-GO,
    its copy read GO in still air (and a 6 ft rail, a tilt, a site 1500 m up and 35 °C were lost alike)."""
    import windtunnel
    freeform = (EXAMPLES / "freeform.toml").read_text(encoding="utf-8")
    windy = write_design(freeform + '\n[launch]\nwind = "5 m/s"\n')
    assert analyzed(run_cli, windy)[0]["ready"] == "no-go"
    copy = tmp_path / "copy.toml"
    assert run_cli("export", windy, "-o", copy)[0] == 0
    assert analyzed(run_cli, copy)[0]["ready"] == "no-go"
    every = write_design(ALPHA + '\n[launch]\nwind = "4 m/s"\nwind_from = "NNE"\nwind_profile = "log"\nwind_height = '
                         '"2 m"\nrail_length = "6 ft"\nrail_bearing = 30\nrail_angle = 5\nseed = 7\nturbulence = "10%"'
                         '\nsite_altitude = "1500 m"\ntemperature = "35 C"\n', "every.toml")
    assert run_cli("export", every, "-o", copy)[0] == 0
    kept, given = dict(windtunnel.load(copy).launch_table), dict(windtunnel.load(every).launch_table)
    assert kept.keys() == given.keys() and all(abs(kept[k] - given[k]) < 1e-9 for k in given if k != "wind_profile")
    assert kept["wind_profile"] == "log"
    # a design with no [launch] is written with none
    assert run_cli("export", EXAMPLES / "alpha.toml", "-o", copy)[0] == 0 and "[launch]" not in copy.read_text()


BERTHA = """
name = "Big Bertha"
units = { length = "in", mass = "g" }
[[component]]
kind = "nose"
shape = "ogive"
length = 4.75
diameter = 1.637
thickness = 0.0625
material = "polystyrene"
mass = NOSE
[[component]]
kind = "body"
length = 24
diameter = 1.637
thickness = 0.021
material = "cardboard"
[[fins]]
count = 4
root_chord = 4.25
tip_chord = 2.25
span = 2.75
sweep = 2.0
thickness = 0.09375
material = "birch plywood"
mass = FINS
[[mass]]
name = "parachute and cord"
mass = 17
position = 10
[motor]
designation = "C6-5"
mount_diameter = 0.736
[recovery]
kind = "parachute"
diameter = 18
"""


def test_weighed_parts_in_kg_are_each_named_and_read_together(run_cli, write_design):
    """A nose (16.8 g) and plywood fins (40 g) weighed in kg in a file of grams: only the nose was named, "read so,
    the launch margin is 5.38 cal", the fins' slip unsaid; the rocket meant, both read in grams, is 3.14 cal."""
    meant, _ = analyzed(run_cli, write_design(BERTHA.replace("NOSE", "16.8").replace("FINS", "40"), "meant.toml"))
    data, checks = analyzed(run_cli, write_design(BERTHA.replace("NOSE", "0.0168").replace("FINS", "0.04")))
    message = checks["size"]["message"]
    assert "'nose': mass = 0.0168 (g)" in message and "'4 trapezoidal fins': mass = 0.04 (g)" in message
    assert message.endswith(f"Read so, the launch margin is {meant['launch']['margin_cal']:.2f} cal, not "
                            f"{data['launch']['margin_cal']:.2f}.")


def test_a_70_mm_motor_in_a_2_75_in_mount_is_held_by_it(run_cli, write_design):
    """The C6 (70 mm in its file) in Estes' 2.75 in BT-20 mount (69.85 mm) warned that it "reaches 0.005906 in
    forward of the fore end of its motor mount tube"; a mount 1.4 mm short is still said."""
    text = BERTHA.replace("NOSE", "16.8").replace("FINS", "40")
    held = text.replace("mount_diameter = 0.736", "mount_diameter = 0.736\nmount_length = 2.75")
    assert analyzed(run_cli, write_design(held))[1]["motor_fit"]["status"] == "pass"
    short = text.replace("mount_diameter = 0.736", "mount_diameter = 0.736\nmount_length = 2.7")
    check = analyzed(run_cli, write_design(short, "short.toml"))[1]["motor_fit"]
    assert check["status"] == "warn" and "reaches 0.05591 in forward of the fore end" in check["message"]
