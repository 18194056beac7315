"""Testers' findings on motors and staged flights: the staged flight's early ejection named against the apogee it
is timed to, a designation's delay finding the entry that offers it, a file's single delay not taken as the only
one offered, a curve's vertical step kept, the stages below a three-stage's upper stage named as what they are."""
from conftest import EXAMPLES


def test_a_staged_flight_names_the_coast_apogee_its_early_ejection_is_timed_against(run_cli):
    """two_stage with a C6-3 on top printed "apogee 533 m at 7.21 s", its ejection at 6.72 s and "ejection 2.7 s
    before apogee": measured to the apogee had it coasted (9.42 s), which staged fly never showed. It says it now,
    as single-stage fly does, in the flight's times from launch."""
    code, out, _ = run_cli("fly", EXAMPLES / "two_stage.toml", "--motor", "1=C6-3")
    lines = out.splitlines()
    at = next(i for i, line in enumerate(lines) if line.strip().startswith("apogee"))
    coasted = lines[at + 1].strip()
    assert coasted.startswith("had it coasted") and coasted.endswith("(the early ejection cut the climb)")
    peak = float(coasted.split(" at ")[1].split(" s")[0])
    ejection = float(next(line for line in lines if line.strip().startswith("ejection")).split()[1])
    warned = next(line for line in lines if "s before apogee" in line)
    early = float(warned.split("ejection ")[1].split(" s")[0])
    assert abs(peak - ejection - early) < 0.06   # the warning's 2.7 s is to the apogee now printed


def test_an_ork_s_delay_the_digest_s_entry_gave_away_finds_the_entry_that_offers_it(run_cli):
    """centuri-arrow-300.ork's middle stage is an Estes B6 with a 0 s delay, its digest the Estes_B6.rse curve (0,
    2, 4, 6 s); the catalogue keeps the booster B6-0 (Estes_B6-0.eng, 15.6 g) apart and the B6 entry offers 2, 4,
    6 s. It warned "Estes B6 offers no 0 s delay" and flew the 18.2 g curve; the 0 s now finds the B6-0."""
    ork = EXAMPLES.parent / "tests" / "data" / "ork" / "third-party" / "centuri-arrow-300.ork"
    code, out, _ = run_cli("analyze", ork)
    assert "offers no 0 s delay" not in out
    assert ("the .ork's 0 s delay of the Estes B6 (Estes_B6.rse, 18.2 g, delays 2, 4, 6 s) is the bundled B6-0's, a "
            "motor of its own: flown with it (Estes_B6-0.eng, 15.6 g); OpenRocket flies its digest's curve") in out
    # (its mount named with its stage: stage 1's mount has the same name, test_ork2_findings)
    row = next(line for line in out.splitlines() if "(18mm MMT, ST-730 (Stage 2))" in line and "motor B6" in line)
    assert row.split()[1] == "B6-0" and "15.6 g" in row   # the mass table: the booster's, not the .rse's 18.2 g


H128 = '''
name = "H128 test"
units = { length = "mm", mass = "g" }
[[component]]
kind = "nose"
shape = "ogive"
length = 200
diameter = 54
thickness = 2
material = "polystyrene"
[[component]]
kind = "body"
length = 700
diameter = 54
thickness = 1.5
material = "cardboard"
[[fins]]
count = 3
root_chord = 120
tip_chord = 60
span = 70
sweep = 50
thickness = 3
material = "birch plywood"
[motor]
file = "FILE"
[recovery]
kind = "parachute"
diameter = 1000
'''


def test_a_motor_file_listing_one_delay_is_not_taken_as_the_motor_s_only_choice(run_cli, write_design, tmp_path):
    """AeroTech_H128.eng lists only 14 s (one test's record); the bundled H128W (its .rse too) offers 6, 10, 14 s.
    Given as a file, analyze said "best offered 14 s" where the 10 s suits it; the file now reads as the catalogue
    reads it, said, and flies the delay the motor's name flies. A file whose name names its delay keeps it."""
    import json
    import zipfile
    from windtunnel.inputs import motors
    from windtunnel.model import Motor
    # thrustcurve.org's file, from the bundled archive (a checkout has no ../shared)
    with zipfile.ZipFile(motors.bundled_file("thrustcurve-org-2015.zip")) as z:
        (tmp_path / "AeroTech_H128.eng").write_bytes(z.read("AeroTech_H128.eng"))
    eng = str(tmp_path / "AeroTech_H128.eng")
    code, out, _ = run_cli("motors", eng)
    assert code == 0 and "6, 10, 14 s" in out and "as AeroTech_H128.eng lists only 14 s" in out
    checks = {}
    for motor in (eng, "H128W"):
        path = write_design(H128.replace("FILE", eng) if motor == eng else H128.replace("FILE", eng).replace(
            f'file = "{eng}"', 'designation = "H128W"'), f"{len(checks)}.toml")
        code, out, err = run_cli("analyze", path, "--json")
        checks[motor] = {c["name"]: c for c in json.loads(out)["checks"]}["ejection_delay"]["message"]
    assert "best offered 14 s" not in checks[eng]
    assert checks[eng].split(" (none given")[0] == checks["H128W"].split(" (none given")[0]   # one delay flown
    one = Motor(designation="C6-5", manufacturer="Estes", diameter=0.018, length=0.07, delays=("5",),
                propellant_mass=0.01, total_mass=0.02, time=(0.0, 1.0), thrust=(0.0, 0.0))
    assert motors.with_product_delays(one).delays == ("5",)


def test_a_middle_stage_s_thrust_to_weight_names_the_mass_as_its_and_the_stages_it_carries(run_cli):
    """A three-stage's middle lights carrying the sustainer: staging_3 said "over the middle's 73.8 g", the mass of
    stages 1–2 together (the configuration table's row). It names them both now; the sustainer's own stays its."""
    from conftest import ROOT
    code, out, _ = run_cli("analyze", ROOT / "tests" / "data" / "three_stage.toml")
    rows = {line.split()[0]: line for line in out.splitlines() if line.strip().startswith("staging_")}
    together = next(line for line in out.splitlines() if line.strip().startswith("stages 1–2 after separation"))
    mass = together.split()[5]
    assert f"over {mass} g at ignition, the middle with the sustainer on it)" in rows["staging_3"]
    assert "the middle's" not in rows["staging_3"] and "over the sustainer's " in rows["staging_2"]


def test_a_designation_and_a_delay_given_apart_find_the_entry_made_with_it(run_cli, write_design):
    """designation = "B6" with delay = 0 (as --motor B6 --delay 0) flew the B6 .rse's 18.2 g, with "The B6 is made
    with 2, 4, 6 s delays, not 0 s"; the bundled B6-0 booster (15.6 g) is made with it, and flies now, said. Its
    advice names the B6's delays still ("fly a B6-…"), not "a motor with a delay"."""
    text = (EXAMPLES / "alpha.toml").read_text()
    design = write_design(text.replace('file = "Estes_C6.eng"', 'designation = "B6"\ndelay = 0'))
    code, out, _ = run_cli("analyze", design)
    assert "motor Estes B6-0 (" in out and "15.6 g" in out and "made with 2, 4, 6 s delays, not 0 s" not in out
    assert "The design's 0 s delay of the Estes B6 (Estes_B6.rse, 18.2 g, delays 2, 4, 6 s) is the bundled " \
        "B6-0's" in out
    row = next(line for line in out.splitlines() if line.strip().startswith("ejection_delay"))
    assert "boosters light an upper stage, so fly a B6-" in row
    code, out, _ = run_cli("fly", EXAMPLES / "alpha.toml", "--motor", "B6", "--delay", "0")
    assert "motor Estes B6-0 (" in out and "--delay's 0 s delay of the Estes B6" in out
    assert "made with 2, 4, 6 s delays, not 0 s" not in out
