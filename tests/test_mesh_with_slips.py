"""A mesh's --with file, --mass and --units as testers "newuser" and "recheck11" found them: a slip read as
something else (a 12 in parachute written bare in a metre file, GO; a mount's bare 18 shown as "1.8e+04 mm"; a
ready-to-fly --mass counted with its motor twice), a legitimate part refused (a retainer ring at the tail), and
messages that named the wrong cure."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import windtunnel
from windtunnel import meshing

ROOT = Path(__file__).resolve().parents[1]
MESH = ROOT / "meshes" / "alpha.stl"
REAL = ROOT.parent / "shared" / "reference" / "realmesh"
if not REAL.is_dir():
    REAL = ROOT.parent.parent / "shared" / "reference" / "realmesh"
C6 = '[motor]\ndesignation = "C6-5"\nmount_diameter = "18 mm"\n'


def _checks(run_cli, *args) -> dict:
    code, out, err = run_cli("analyze", MESH, "--material", "PLA", *args, "--json")
    assert code == 0, err
    return {c["name"]: c for c in json.loads(out)["checks"]}


def _extras(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "extras.toml"
    path.write_text(text, "utf-8")
    return path


# --- the --with file's sizes, held to a design file's size-slip rules ------------------------------------------------

def test_a_parachute_written_bare_in_a_metre_with_file_fails_the_descent_naming_inches(run_cli, tmp_path):
    """No units line, `diameter = 12` meaning 12 in: a 12 m canopy landing at 0.1 m/s, only warned, GO. A design
    file's recovery that reads better in another unit fails; so does a --with file's, in its own unit (on the
    Alpha an 18 in canopy; also too large to open in time as 18 m, which the descent said alone)."""
    extras = _extras(tmp_path, C6 + '[recovery]\nkind = "parachute"\ndiameter = 18\n')
    descent = _checks(run_cli, "--with", extras)["descent_rate"]
    assert descent["status"] == "fail", descent
    assert "under an 18 m parachute: is its diameter in in, not the file's m?" in descent["message"], descent
    said = _checks(run_cli, "--with", _extras(tmp_path, C6 + '[recovery]\nkind = "parachute"\ndiameter = "18 in"\n'))
    assert said["descent_rate"]["status"] != "fail", said["descent_rate"]


def test_a_bare_mount_diameter_in_a_with_file_is_said_in_metres_with_the_unit_that_fits(run_cli, tmp_path):
    """`mount_diameter = 18` with no units line: "the motor mount's bore (1.8e+04 mm) is wider than …", where a
    design file's slip is asked "did you mean 54 mm?"."""
    extras = _extras(tmp_path, '[motor]\ndesignation = "C6-5"\nmount_diameter = 18\n')
    fit = _checks(run_cli, "--with", extras)["motor_fit"]
    assert fit["status"] == "fail", fit
    assert "bore (18 m as the --with file gives it: its bare numbers are metres" in fit["message"], fit
    assert fit["message"].endswith("did you mean 18 mm?") and "e+04" not in fit["message"], fit


def test_a_with_file_mass_placed_where_the_rocket_has_no_room_fails(run_cli, tmp_path):
    """A design's item where not even its mass of tungsten can be centred fails (a position's unit slip); a --with
    file's was never looked at: 30 g 4 mm from the nose tip."""
    extras = _extras(tmp_path, 'units = { mass = "g" }\n[[mass]]\nname = "weight"\nmass = 30\nposition = 0.004\n'
                     + C6)
    size = _checks(run_cli, "--with", extras)["size"]
    assert size["status"] == "fail" and "'weight' (30 g) is placed 0.004 m from the nose tip" in size["message"]


def test_a_with_file_mass_behind_the_aft_end_names_the_unit_it_fits_in(run_cli, tmp_path):
    extras = _extras(tmp_path, 'units = { mass = "g" }\n[[mass]]\nname = "clay"\nmass = 5\nposition = 120\n')
    code, _, err = run_cli("analyze", MESH, "--material", "PLA", "--with", extras)
    assert code == 2 and "mass[0].position: 120 m is behind the rocket's aft end" in err, err
    assert err.rstrip().endswith("did you mean 120 mm?"), err


# --- --mass: the mesh's own mass, the --with parts added -------------------------------------------------------------

def test_a_weighed_mass_says_what_the_with_parts_add_and_the_ready_to_fly_reading(tmp_path):
    """--mass "143 g" (the rocket ready to fly, a --cg measured beside it) flew as 166.1 g, its C6 counted
    twice, a false no-go on the rail exit: the warning says what was added, and the --mass that means 143 g."""
    from windtunnel.judging.load import load_input
    extras = _extras(tmp_path, C6)
    _, rocket = load_input(str(MESH), None, None, None, None, None, None, None, "40 g", str(extras), None, None)
    motor = rocket.motor.motor.total_mass * 1000
    (said,) = [w for w in rocket.warnings if w.startswith("--mass 40 g is the mesh's own mass")]
    assert f"(motor C6 {motor:.1f} g) the rocket weighs {40 + motor:.1f} g at launch" in said, said
    assert said.endswith(f'if 40 g is the rocket ready to fly, give --mass "{40 - motor:.1f} g"'), said
    _, bare = load_input(str(MESH), None, None, None, None, None, None, None, "40 g", None, None, None)
    assert not any("is the mesh's own mass" in w for w in bare.warnings), bare.warnings


def test_a_flight_at_an_assumed_cg_judges_no_dynamics(run_cli, tmp_path):
    """fly with --mass and no --cg: the table said "well behaved" and the rail exit gave its CG as known, from a
    CG that analyze calls not known."""
    extras = _extras(tmp_path, C6)
    code, out, err = run_cli("fly", MESH, "--mass", "40 g", "--with", extras)
    assert code == 0, err
    assert "well behaved" not in out.replace("ζ about 0.05–0.3 is well behaved", ""), out
    assert "(CG assumed " in out and "these figures are of the CG assumed, and none is judged" in out, out
    code, out, err = run_cli("fly", MESH, "--mass", "40 g", "--with", extras, "--json")
    assert code == 0 and '"regime": null' in out and '"regime": "' not in out, err
    code, out, err = run_cli("fly", MESH, "--mass", "40 g", "--with", extras, "--wind", "15 m/s")
    assert code == 0 and "By burnout" in out, err   # (tester recheck12: the turn was judged with no word of the CG)
    assert all("the flight, at the CG assumed, has turned" in line for line in out.splitlines() if "By burnout" in line)
    code, out, err = run_cli("fly", MESH, "--mass", "40 g", "--cg", "170 mm", "--with", extras)
    assert code == 0 and "well behaved" in out.replace("ζ about 0.05–0.3 is well behaved", "") \
        and "CG assumed" not in out, out


# --- messages --------------------------------------------------------------------------------------------------------

def test_a_mass_in_the_wrong_unit_is_answered_with_the_plausible_reading_only(run_cli):
    """--mass "50 oz" on the Alpha (1.4 kg solid: 11,900 kg/m³) was answered 'did you mean --mass "1.417 g"?'
    (11.9 kg/m³, lighter than any built rocket), and said its mass as "1,417.5 g", a form --mass refuses."""
    code, _, err = run_cli("analyze", MESH, "--mass", "50 oz")
    assert code == 2 and "--mass: 50 oz (1417 g) over the mesh's volume" in err, err
    assert err.rstrip().endswith('did you mean --mass "50 g"?') and "1,417" not in err, err


def test_a_mesh_or_an_ork_given_to_with_is_named_as_what_it_is(run_cli, tmp_path):
    """An ASCII STL given to --with was "TOML syntax error …"; an .ork "… under another kind's name: name it .ork"
    though named so."""
    ascii_stl = tmp_path / "rocket.stl"
    ascii_stl.write_text("solid rocket\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n"
                         "  vertex 0 1 0\n endloop\nendfacet\nendsolid rocket\n", "utf-8")
    ork = REAL / "epr1_rocket.ork" if (REAL / "epr1_rocket.ork").is_file() else None   # (a zip .ork)
    for given, kind in [(ascii_stl, "an ASCII STL mesh")] + ([(ork, "an OpenRocket file")] if ork else []):
        code, _, err = run_cli("analyze", MESH, "--material", "PLA", "--with", given)
        assert code == 2 and f"is {kind}" in err and "not an extras file: --with takes a TOML extras file" in err, err
        assert "TOML syntax error" not in err and "name it" not in err, err


@pytest.mark.skipif(not REAL.is_dir(), reason="the real meshes are not here")
def test_units_given_against_the_mesh_are_named_first_in_the_verdict(run_cli):
    """--units cm on dom_rocket_seated (a millimetre export): its fins' glue line, read 10× wider, made it "an
    exploded assembly: 3 fin(s) stand up to 2.0 mm off the body", the unit a warning below."""
    rocket = windtunnel.load(REAL / "dom_rocket_seated.stl", units="cm", material="PETG")
    assert rocket.incomplete, rocket.warnings
    assert rocket.incomplete[0].startswith("with --units cm the rocket is 4.96 m long, but its size reads as mm "
                                           "(0.496 m): check the units (--units mm?); read so, an exploded"), \
        rocket.incomplete


# --- a retainer ring at the tail: a part, not a print aid nor an exploded view --------------------------------------

@pytest.mark.parametrize("thickness", [0.0015, 0.0032])
def test_a_retainer_ring_on_the_aft_face_is_part_of_the_rocket(tmp_path, thickness):
    """A ring r 14.5–20 mm on big_vonkarman's 17 mm boattail face: 1.5 mm thick it was "a plate … a print brim, a
    raft or mouse ears?", 3.2 mm "an exploded assembly … 3.1 mm of air" (the boattail tapering away outside the
    annulus where they touch). Standing out about its own thickness, touching the body, it is a part."""
    design = windtunnel.load(ROOT / "examples" / "big_vonkarman.toml")
    aft = design.length
    ring = meshing.revolve([aft, aft, aft + thickness, aft + thickness], [0.0145, 0.020, 0.020, 0.0145], 96,
                           closed=True)
    path = tmp_path / "retainer.stl"
    path.write_bytes(meshing.stl_bytes(np.concatenate([meshing.rocket_mesh(design), ring]) * 1000))
    rocket = windtunnel.load(path, units="mm", material="PLA")
    assert rocket.mesh.info["kind"] == "whole" and not rocket.incomplete, rocket.incomplete
    pulled = meshing.revolve([aft + 0.003, aft + 0.003, aft + 0.003 + thickness, aft + 0.003 + thickness],
                             [0.0145, 0.020, 0.020, 0.0145], 96, closed=True)   # 3 mm off: apart all round
    path.write_bytes(meshing.stl_bytes(np.concatenate([meshing.rocket_mesh(design), pulled]) * 1000))
    assert windtunnel.load(path, units="mm", material="PLA").mesh.info["kind"] == "exploded"


def test_a_motor_file_given_to_with_is_named_as_one(run_cli):
    """`--with Estes_C6.eng` said "TOML syntax error: Invalid statement (at line 1, column 1)" (tester recheck12)."""
    motor = ROOT / "src" / "windtunnel" / "data" / "motors" / "Estes_C6.eng"
    code, out, err = run_cli("analyze", MESH, "--with", motor)
    assert code == 2 and f"is a motor file, not a file of parts: give it with --motor {motor}," in err, err
