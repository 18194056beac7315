"""The design tester's findings, fourth round (fix-design): a part's weighed cg measured from the part's own front or
the tail, a body diameter typed as its radius, a --cg measured from the tail."""
import json

# Estes Big Bertha from its parts list (the tester's s_small.toml): MARGINAL 0.84 cal, NO-GO
BERTHA = """
name = "Big Bertha"
units = { length = "in", mass = "oz" }

[[component]]
kind = "nose"
shape = "ogive"
length = 4.75
diameter = 1.637
material = "balsa"

[[component]]
kind = "body"
length = 19.25
diameter = 1.637
thickness = 0.021
material = "cardboard"

[[fins]]
kind = "trapezoidal"
count = 4
root_chord = 3.75
tip_chord = 1.5
span = 1.1
sweep = 1.75
thickness = 0.09375
material = "balsa"

[[mass]]
name = "parachute and shock cord"
mass = 0.5
position = 8

[[mass]]
name = "motor mount and centering rings"
mass = 0.4
position = 20.5

[motor]
designation = "C6-5"
mount_diameter = 0.72

[recovery]
kind = "parachute"
diameter = 18
"""
TUBE = 'thickness = 0.021\nmaterial = "cardboard"\n'


def analyzed(run_cli, path, *args):
    code, out, err = run_cli("analyze", path, "--json", *args)
    assert code == 0, err
    data = json.loads(out)
    return data, {c["name"]: c for c in data["checks"]}


def test_a_part_cg_measured_from_its_own_front_leaves_ready_incomplete_naming_both(run_cli, write_design):
    """The tube weighed, cg = 9.625 in (its middle from its own front: 4.75 + 9.625 = 14.375 in) read STABLE 1.57
    cal, GO, with no word; the tube balances at its middle, 0.84 cal, NO-GO."""
    assert TUBE in BERTHA
    slipped = write_design(BERTHA.replace(TUBE, TUBE + "mass = 0.8\ncg = 9.625\n", 1))
    data, checks = analyzed(run_cli, slipped)
    assert data["ready"] == "incomplete"
    size = checks["size"]
    assert size["undecided"] is True and size["status"] == "warn"
    assert size["message"] == (
        "One reading of the design is GO, the other NO-GO: 'body': cg = 9.625 in from the nose tip lies 4.75 in "
        "ahead of the 14.375 in its shape balances at; measured from the part's own front end (4.75 + 9.625) or "
        "from the rocket's tail (24 − 9.625), it is 14.375 in, that centre: cg is from the nose tip, did you mean "
        "cg = 14.375? Read so, the launch margin is 0.84 cal, not 1.57; that is below the 1 cal required.")
    # the cg meant, from the nose tip, is no slip; a cg off the middle (a weighed tube's own) is not said either
    for cg in ("14.375", "18"):
        meant = write_design(BERTHA.replace(TUBE, TUBE + f"mass = 0.8\ncg = {cg}\n", 1), f"cg{cg}.toml")
        assert "size" not in analyzed(run_cli, meant)[1]


def test_a_part_cg_from_the_tail_is_named_and_a_flip_to_no_go_stays_no_go(run_cli, write_design):
    """A tube ahead of a 10 in tail tube, its cg measured from the rocket's tail: that reading named, with its
    margin; the number as read puts the CG aft of the one meant, so the margin shown is the lower: a warning."""
    tail = '[[component]]\nkind = "body"\nname = "tail"\nlength = 10\ndiameter = 1.637\nthickness = 0.021\n' \
        'material = "cardboard"\n\n'
    two = BERTHA.replace("[[fins]]", tail + "[[fins]]", 1)
    # the 4.75–24 in tube's middle 14.375 in, the 34 in rocket's tail 19.625 in behind it
    data, checks = analyzed(run_cli, write_design(two.replace(TUBE, TUBE + "mass = 0.8\ncg = 19.625\n", 1)))
    size = checks["size"]
    assert data["ready"] != "incomplete" and size["status"] == "warn" and "undecided" not in size
    assert size["message"] == ("'body': cg = 19.625 in from the nose tip lies 5.25 in behind the 14.375 in "
                                      "its shape balances at; measured from the rocket's tail (34 − 19.625), it is "
                                      "14.375 in, that centre: cg is from the nose tip, did you mean cg = 14.375? "
                                      "Read so, the launch margin is 2.57 cal, not 1.85.")


def test_a_cg_given_from_the_tail_that_the_parts_bear_out_leaves_ready_incomplete(run_cli, write_design):
    """`--cg "9.3 in"` on the Big Bertha (24 − 9.3 = 14.7 in, where its parts put it, 14.68) read GO at 4.79 cal
    with 'measured from the tail?' in a warning; read from the tail it is 0.82 cal, NO-GO. A --cg the parts do not
    bear out from the tail stays the measured one's verdict."""
    path = write_design(BERTHA)
    data, checks = analyzed(run_cli, path, "--cg", "9.3 in")
    assert data["ready"] == "incomplete" and checks["measured_cg"]["undecided"] is True
    message = checks["measured_cg"]["message"]
    assert message.startswith("One reading of the design is GO, the other NO-GO: the measured CG (9.3 in, --cg) is ")
    assert message.endswith("(measured from the tail? 24 − 9.3 = 14.7 in from the nose tip, within 1 cal of it): "
                            "measure it again ready to fly (motor and recovery in, from the nose tip), or correct the "
                            "design's masses; the margins here are the measured CG's; read from the tail, the launch "
                            "margin is 0.82 cal, below the 1 cal required.")
    data, checks = analyzed(run_cli, path, "--cg", "11 in")   # 13 in from the tail: 1.1 cal off the parts' 14.68
    assert data["ready"] == "go" and "undecided" not in checks["measured_cg"]
    assert checks["measured_cg"]["message"].startswith("The measured CG (11 in, --cg)")


def test_a_body_diameter_given_as_its_radius_leaves_ready_incomplete_saying_radius(run_cli, write_design):
    """Both diameters 0.8185 in (the BT-60's radius): OVERSTABLE 3.71 cal, GO, with nothing said; its 0.72 in mount
    has 0.7 mm a side in the 0.776 in bore and the rocket is 29 diameters long. Read at 1.637 in: 0.84 cal, NO-GO."""
    assert BERTHA.count("diameter = 1.637") == 2
    data, checks = analyzed(run_cli, write_design(BERTHA.replace("diameter = 1.637", "diameter = 0.8185")))
    assert data["ready"] == "incomplete" and checks["size"]["undecided"] is True
    assert checks["size"]["message"] == (
        "One reading of the design is GO, the other NO-GO: 'body' is 0.8185 in across, its bore 0.7765 in: the 0.72 "
        "in motor mount in it has 0.72 mm a side, no room for a mount tube's wall and centering rings, and the rocket "
        "is 29.3 diameters long (built rockets under 20): radius? Each diameter is the width across, diameter = 1.637 "
        "(read so, the launch margin is 0.84 cal, not 3.71); that is below the 1 cal required.")
    # the diameters meant, or a minimum-diameter rocket (its mount the body's own bore), say nothing of it
    assert "size" not in analyzed(run_cli, write_design(BERTHA, "meant.toml"))[1]
    flush = BERTHA.replace("diameter = 1.637", "diameter = 0.8185").replace("mount_diameter = 0.72",
                                                                           "mount_diameter = 0.7765")
    assert "size" not in analyzed(run_cli, write_design(flush, "flush.toml"))[1]
