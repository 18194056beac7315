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
    assert ("the .ork's 0 s delay of the Estes B6 its digest names (Estes_B6.rse, 18.2 g) is the bundled B6-0's, a "
            "motor of its own: flown with it (Estes_B6-0.eng, 15.6 g; OpenRocket flies the digest's)") in out
    row = next(line for line in out.splitlines() if "(18mm MMT, ST-730)" in line and "motor B6" in line)
    assert row.split()[1] == "B6-0" and "15.6 g" in row   # the mass table: the booster's, not the .rse's 18.2 g
