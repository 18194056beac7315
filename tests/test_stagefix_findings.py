"""A staged design whose upper stage lights late (``ignition = "burnout"`` + ``ignition_delay``, recheck16): its
apogee was its coast's first peak, before the relight, and its lighting coming down or on the ground after it had
landed was only a warning ("it flies off low")."""
import json
from pathlib import Path

import pytest

from windtunnel.judging.analysis import staged_flight
from windtunnel.flight.rail import Launch

TWO_STAGE_TOML = Path(__file__).parents[1] / "examples" / "two_stage.toml"


def _late(tmp_path, delay: float, chute_mass: float | None = None) -> Path:
    """examples/two_stage.toml with its sustainer lit ``delay`` s after the booster's burnout, which separates then
    (``chute_mass``: the sustainer's parachute and cord, g, for a heavier sustainer)."""
    text = TWO_STAGE_TOML.read_text()
    assert 'name = "sustainer"\n' in text and "# separation = \"upper_ignition\"" in text
    text = text.replace('name = "sustainer"\n', f'name = "sustainer"\nignition = "burnout"\nignition_delay = {delay}\n',
                        1).replace("# separation = \"upper_ignition\"", 'separation = "burnout"\n#', 1)
    if chute_mass is not None:
        assert "mass = 9\n" in text
        text = text.replace("mass = 9\n", f"mass = {chute_mass}\n", 1)
    path = tmp_path / f"late_{delay:g}.toml"
    path.write_text(text)
    return path


def _checks(run_cli, design) -> dict:
    code, out, err = run_cli("analyze", design, "--json")
    assert code == 0, err
    return {c["name"]: c for c in json.loads(out)["checks"]}


@pytest.mark.parametrize("chute_mass", [None, 120])
def test_a_late_lit_sustainers_apogee_is_the_highest_point_of_its_flight(tmp_path, run_cli, chute_mass):
    """Lit 6 s after the booster's burnout, 0.66 s past its coast's peak (272 m), the sustainer climbs to 634 m:
    fly said "apogee 272 m at 7.20 s" and "ejection 9.5 s after apogee (ideal delay -2.5 s)". A heavier one (120 g
    of parachute) lit coming down at 29 m/s peaks at 25 m after its burn, below the 76 m it coasted to: its apogee
    is that 76 m."""
    design = _late(tmp_path, 6.0, chute_mass)
    staged = staged_flight(str(design), ({}, None), Launch())
    f = staged.flight
    assert f.apogee.altitude == pytest.approx(float(f.z.max()), abs=0.5), (f.apogee, f.z.max())
    code, out, err = run_cli("fly", design, "--json")
    assert code == 0, err
    flown = json.loads(out)["flight"]
    assert flown["apogee_altitude"] == pytest.approx(float(f.z.max()), abs=0.5)
    said = run_cli("fly", design)[1]
    assert f"apogee {f.apogee.altitude:.0f} m" in said and "burnout none" not in said, said
    if chute_mass is None:   # it climbs on, lit: its charge's delay is judged against the peak after its burn
        assert f.z.max() > 600 and f.burnout is not None
        upper = flown["upper_stage"]
        assert upper["apogee"]["time"] > upper["burnout"]["time"], upper
        late = upper["ejection"]["time"] - upper["apogee"]["time"]
        assert 0 < late < 2, late    # (was 9.5 s, against the coast's peak)
        delay = _checks(run_cli, design)["ejection_delay"]
        assert delay["value"] == pytest.approx(late, abs=0.05), delay


def test_a_sustainer_lit_coming_down_fails_staging_whatever_its_speed(tmp_path, run_cli):
    """Lit 8 s after the booster's burnout, 2.7 s past its coast's peak, the sustainer falls tail first at 24 m/s:
    staging_2 warned "180° from the vertical: more than 20°, it flies off low" (above the 15 m/s of the rail-exit
    guideline). Past its apogee it turns over, and its motor drives it wherever it points: a fail."""
    design = _late(tmp_path, 8.0)
    check = _checks(run_cli, design)["staging_2"]
    assert check["status"] == "fail" and check["value_text"] == "after apogee", check
    assert "coming down" in check["message"] and "past the peak of its coast (272 m at" in check["message"], check
    assert "flies off low" not in check["message"] and "180°" not in check["message"], check
    said = run_cli("fly", design)[1]
    assert "the stage above lights at 9.86 s, 239 m, 24.0 m/s through the air, coming down" in said, said


def test_a_sustainer_lit_after_it_has_landed_fails_on_the_ground(tmp_path, run_cli):
    """Lit 20 s after the booster's burnout, the sustainer has come back down unlit at 16.00 s: staging_2 warned
    "lights at 47.1 m/s, 0 m up and 180° from the vertical: … it flies off low" (its landing speed), and the burnout
    check failed it "with its C6 still burning … too heavy for its motor" (it had not lit)."""
    design = _late(tmp_path, 20.0)
    checks = _checks(run_cli, design)
    check = checks["staging_2"]
    assert check["status"] == "fail" and check["value_text"] == "on the ground", check
    assert "on the ground: it came back down unlit at 16.00 s, 5.9 s before" in check["message"], check
    assert "where people walk to recover it" in check["message"] and "flies off low" not in check["message"]
    assert "burnout" not in checks, checks["burnout"]
    said = run_cli("fly", design)[1]
    assert "the stage above lights at 21.86 s on the ground, 5.9 s after it came down unlit" in said, said
    assert "burnout none: it came back to the ground unlit at 16.00 s" in said and "still burning" not in said, said
    staged = staged_flight(str(design), ({}, None), Launch())
    assert staged.flight.apogee.altitude == pytest.approx(float(staged.flight.z.max()))
