"""Tester rso's findings: a nose weight placed where it cannot fit was accepted (the room check allowed an item
three times its outline's volume as lead), and the mass-unit hints blamed the units table for a slip of one item."""
from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from test_ork_structure_findings import SIMPLE, edited
from windtunnel import load
from windtunnel.ballast_room import BALLAST, most_ballast
from windtunnel.mass import combine, structure_parts
from windtunnel.model import BodySegment, Structure

ROOT = Path(__file__).resolve().parents[1]
# The tester's 3FNC on a C6 with fins too small (0.95 cal, NO-GO) and a nose weight
SMALL_FINS = """\
name = "3FNC small fins + lead"
units = { length = "mm", mass = "g" }
[[component]]
kind = "nose"
shape = "ogive"
length = 100
diameter = 24.8
thickness = 1.5
material = "polystyrene"
[[component]]
kind = "body"
length = 330
diameter = 24.8
thickness = 0.4
material = "cardboard"
[[fins]]
count = 3
root_chord = 60
tip_chord = 30
span = 22
sweep = 30
thickness = 3.2
material = "balsa"
[[mass]]
name = "chute, cord, wadding"
mass = 12
position = 160
[motor]
designation = "Estes C6-5"
mount_diameter = 18.0
mount_length = 70
[recovery]
kind = "parachute"
diameter = 305
cd = 0.8
[[mass]]
name = "nose weight (lead)"
mass = 25
position = POSITION
"""


def _analyzed(run_cli, *args) -> tuple[dict, dict]:
    code, out, err = run_cli("analyze", *args, "--json")
    assert code == 0, err
    data = json.loads(out)
    return data, {c["name"]: c for c in data["checks"]}


# --- the bound itself -------------------------------------------------------------------------------------------------

def test_the_most_ballast_in_a_cone_fills_it_from_the_tip_to_four_thirds_of_its_centre():
    """A solid cone's area grows as s²: the fill [0, b] has its centre at 3b/4, so the most centred at x fills
    to b = 4x/3 and holds π(r/L)²b³/3 (the old check allowed three times [0, 2x] as lead: 3.4 times more)."""
    cone = BodySegment("nose", "nose", 0.0, 0.1, 0.0, 0.0124, shape="conical")
    b = 4 * 0.02 / 3
    assert most_ballast((cone,), 0.02, 0.0, 0.1) == pytest.approx(BALLAST * math.pi * (0.124 * b) ** 2 * b / 3,
                                                                  rel=1e-4)


def test_the_most_ballast_in_a_tube_is_centred_on_its_nearer_end_and_stays_inside_its_wall():
    """A tube's room is uniform: the most centred at x is [0, 2x] ahead of its middle, [2x - L, L] behind it (the
    fill from the aft end), inside its 0.4 mm wall; none can be centred at its ends or outside it."""
    tube = BodySegment("body", "body", 0.0, 0.3, 0.0124, 0.0124, structure=Structure(700.0, 0.0004))
    inside = math.pi * 0.012**2
    assert most_ballast((tube,), 0.05, 0.0, 0.3) == pytest.approx(BALLAST * inside * 0.1, rel=1e-6)
    assert most_ballast((tube,), 0.25, 0.0, 0.3) == pytest.approx(BALLAST * inside * 0.1, rel=1e-6)
    assert most_ballast((tube,), 0.05, 0.0, 0.3, inner=False) == pytest.approx(BALLAST * math.pi * 0.0124**2 * 0.1)
    assert most_ballast((tube,), 0.0, 0.0, 0.3) == 0.0 and most_ballast((tube,), 0.31, 0.0, 0.3) == 0.0


def test_the_most_ballast_at_a_tubes_very_middle_is_the_whole_tube():
    """At a part's exact centre the whole part is the fill, and its running moment ends a rounding off zero: 18 %
    of tubes (lengths and places drawn at random) read no room at all there, and the Alpha on a 250 mm tube weighed
    10 g at its middle, cg = 195, "has no room for it (nothing can be centred there)": NO-GO; 195.01 was GO."""
    for x0, length in ((0.07, 0.25), (0.85725, 0.381), (0.07, 0.155)):
        tube = BodySegment("body", "body", x0, length, 0.012, 0.012, structure=Structure(680.0, 0.0005))
        middle = (tube.x0 + tube.x1) / 2
        for inner, r in ((False, 0.012), (True, 0.0115)):
            assert most_ballast((tube,), middle, tube.x0, tube.x1, inner=inner) == pytest.approx(
                BALLAST * math.pi * r**2 * length, rel=1e-6)


# --- every input that places a mass ---------------------------------------------------------------------------------

def test_a_nose_weight_that_cannot_be_centred_where_it_is_placed_fails(run_cli, write_design):
    """25 g of lead 20 mm from the tip of a 24.8 x 100 mm ogive, where at most 12 g of lead (6 g of tungsten inside
    its 1.5 mm wall) can have its centre: GO at 4.18 cal for a rocket of 0.95 cal, NO-GO. At 60 mm it fits."""
    data, checks = _analyzed(run_cli, write_design(SMALL_FINS.replace("POSITION", "20")))
    assert data["ready"] == "no-go" and checks["size"]["status"] == "fail", checks.get("size")
    assert checks["size"]["message"] == ("'nose weight (lead)' (25 g) is placed 20 mm from the nose tip, where the "
                                         "rocket has no room for it (at most 6 g can be centred there, even as "
                                         "tungsten); check its position; did you mean 20 cm?")
    data, checks = _analyzed(run_cli, write_design(SMALL_FINS.replace("POSITION", "60"), "fits.toml"))
    assert data["ready"] == "go" and "size" not in checks, checks.get("size")


def test_an_ork_mass_component_that_cannot_fit_in_its_nose_fails(tmp_path, run_cli):
    """An .ork's masses were never held to the room check (no file of the user's units wrote them): 30 g centred
    10 mm from the tip of the simple model rocket's nose read GO."""
    weight = ("<masscomponent><name>Nose weight</name><axialoffset method=\"top\">{0}</axialoffset><position "
              "type=\"top\">{0}</position><packedlength>0.01</packedlength><packedradius>0.005</packedradius><mass>"
              "0.03</mass></masscomponent>")
    nose_end = "</nosecone>"
    tip = edited(tmp_path, SIMPLE, (nose_end, f"<subcomponents>{weight.format(0.005)}</subcomponents>{nose_end}"))
    data, checks = _analyzed(run_cli, tip)
    assert data["ready"] == "no-go" and checks["size"]["status"] == "fail", checks.get("size")
    assert checks["size"]["message"].startswith("'Nose weight' (30 g) is placed 10 mm from the nose tip, where the "
                                                "rocket has no room for it (at most ")
    assert checks["size"]["message"].endswith(" g can be centred there, even as tungsten); check its position.")
    aft = edited(tmp_path, SIMPLE, (nose_end, f"<subcomponents>{weight.format(0.06)}</subcomponents>{nose_end}"),
                 name="aft.ork")
    assert "size" not in _analyzed(run_cli, aft)[1]


def test_a_with_file_weight_where_the_mesh_cannot_centre_it_fails(run_cli, tmp_path):
    """20 g 10 mm from the Alpha mesh's tip, where 5.2 g of tungsten can be centred, passed (the old check allowed
    28 g there)."""
    extras = tmp_path / "extras.toml"
    extras.write_text('units = { length = "mm", mass = "g" }\n[motor]\ndesignation = "C6-5"\nmount_diameter = 18\n'
                      '[[mass]]\nname = "nose weight"\nmass = 20\nposition = 10\n', "utf-8")
    _, checks = _analyzed(run_cli, ROOT / "meshes" / "alpha.stl", "--material", "PLA", "--with", extras)
    assert checks["size"]["status"] == "fail", checks.get("size")
    assert checks["size"]["message"] == ("'nose weight' (20 g) is placed 10 mm from the nose tip, where the rocket has "
                                         "no room for it (at most 5.24 g can be centred there, even as tungsten); "
                                         "check its position; did you mean 10 cm or 10 in?")


def test_an_ork_mass_moved_by_its_subtrees_cg_override_is_not_held_to_the_room_check(tmp_path, run_cli):
    """The rocket's CG overridden for all its subcomponents moves every part with it (``overrides._retarget``):
    the nose weight carried to 5 mm from the tip was put there by no one, and the check is the override's
    business, not a no-go naming the weight."""
    from test_ork_components import _rocket_edited
    weight = ("<masscomponent><name>Nose weight</name><axialoffset method=\"top\">0.06</axialoffset><position "
              "type=\"top\">0.06</position><packedlength>0.01</packedlength><packedradius>0.005</packedradius><mass>"
              "0.03</mass></masscomponent>")
    nose_end = "</nosecone>"
    inside = edited(tmp_path, SIMPLE, (nose_end, f"<subcomponents>{weight}</subcomponents>{nose_end}"), name="in.ork")
    rocket = load(inside)
    x = next(m.x for m in rocket.masses if m.name == "Nose weight")
    cg = combine(structure_parts(rocket)).cg
    moved = _rocket_edited(tmp_path, inside, overridecg=repr(float(cg - (x - 0.005))), overridesubcomponentscg="true")
    shifted = next(m for m in load(moved).masses if m.name == "Nose weight")
    assert shifted.x == pytest.approx(0.005) and not shifted.placed
    assert "size" not in _analyzed(run_cli, moved)[1]


# --- finding 2: the mass unit's hints name what the file says ------------------------------------------------------

def _refusal(run_cli, path) -> str:
    code, _, err = run_cli("analyze", path)
    assert code == 2, err
    return err.strip()


def test_a_mass_written_with_its_own_unit_names_that_value_not_the_units_table(run_cli, write_design):
    """`mass = "20 kg"` in a file whose units say g: "2.004e+04 g …; is a mass in another unit? (a design's units
    table gives masses in kg unless it says mass = "g")", which the file says. The slip is the value's."""
    slipped = SMALL_FINS.replace("mass = 25", 'mass = "20 kg"').replace("POSITION", "40")
    err = _refusal(run_cli, write_design(slipped))
    assert err.endswith("the rocket weighs 20,028 g without its motor, more than its outline full of steel; its "
                        "heaviest part, 'nose weight (lead)', is written \"20 kg\" (20,000 g): did you mean mass = "
                        "\"20 g\"?"), err
    assert "units table" not in err and "e+" not in err


def test_one_bare_mass_out_of_scale_among_masses_in_kg_names_that_item(run_cli, write_design):
    """A bare 20 (grams meant) beside 0.012 kg of chute in a file whose units give no mass: "did you mean units =
    { length = "mm", mass = "oz" }?" (the chute as 12 g read as grams is 12 mg; 20 oz a C6 never lifts)."""
    bare = (SMALL_FINS.replace('units = { length = "mm", mass = "g" }', 'units = { length = "mm" }')
            .replace("mass = 12", "mass = 0.012").replace("mass = 25", "mass = 20").replace("POSITION", "40"))
    err = _refusal(run_cli, write_design(bare))
    assert err.endswith("so bare masses are read in kg: the rocket weighs 20.03 kg without its motor, more than "
                        "its outline full of steel (its heaviest part, 'nose weight (lead)', 20 kg); did you mean "
                        "mass = \"20 g\" for 'nose weight (lead)'?"), err
    assert "oz" not in err
    kg = bare.replace('units = { length = "mm" }', 'units = { length = "mm", mass = "kg" }')
    err = _refusal(run_cli, write_design(kg, "kg.toml"))
    assert err.endswith("its heaviest part, 'nose weight (lead)', is 20 kg: did you mean mass = \"20 g\" for it?"), err
    every = bare.replace("mass = 0.012", "mass = 12")   # every mass in grams: the units table is the slip
    assert _refusal(run_cli, write_design(every, "every.toml")).endswith(
        'did you mean units = { length = "mm", mass = "g" } (or mass = "oz")?')
