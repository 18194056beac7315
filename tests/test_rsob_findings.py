"""Findings of the rso tester (fixer rsob): the launch site's size, rail buttons weighed from their material, and
the README's and batch's words."""
from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest

import windtunnel
from conftest import EXAMPLES

FOOT = 0.3048
# The tables, as the codes print them (checked against here, not imported): NAR Model Rocket Safety Code, Launch
# Site Dimensions; NFPA 1127's minimum launch site dimensions, H to O
MODEL = [(1.25, 50), (2.5, 100), (5, 200), (10, 400), (20, 500), (40, 1000), (80, 1000), (160, 1000), (320, 1500)]
HIGH = [(320, 1500), (640, 2500), (1280, 5280), (2560, 5280), (5120, 10560), (10240, 15840), (20480, 21120),
        (40960, 26400)]


def _analyze(run_cli, *args) -> dict:
    code, out, err = run_cli("analyze", *args, "--json")
    assert code == 0, err
    return json.loads(out)


def _site(doc: dict) -> dict:
    return next(c for c in doc["checks"] if c["name"] == "launch_site")


@pytest.mark.parametrize("example", ["alpha.toml", "two_stage.toml", "big_vonkarman.toml", "supersonic.toml"])
def test_the_launch_site_row_gives_the_smallest_side_by_every_motors_installed_impulse(run_cli, example):
    """A C needs 400 ft, a D 500 ft, an H 1,500 ft (the tester: nothing compared the rocket with a field); a staged
    design by the impulse of every motor; a high-power one at least half its apogee."""
    doc = _analyze(run_cli, EXAMPLES / example)
    code, row = doc["safety_code"], _site(doc)
    impulse = code["installed_impulse"]
    table = MODEL if code["rocket_class"] == "model" else HIGH
    feet = next(f for top, f in table if impulse <= top)
    if code["rocket_class"] == "high_power":
        feet = max(feet, doc["flight_facts"]["apogee_altitude"] / 2 / FOOT)
    assert row["status"] == "info" and row["unit"] == "m" and row["limit_text"] == "smallest side"
    assert row["value"] == pytest.approx(feet * FOOT)
    assert f"{feet:,.0f} ft ({feet * FOOT:.0f} m)" in row["message"]
    assert f"{impulse:.0f} N·s installed" in row["message"]
    code, out, _ = run_cli("analyze", EXAMPLES / example)
    line = next(s for s in out.splitlines() if s.strip().startswith("launch_site"))
    assert f"{feet:,.0f} ft" in line and "smallest side" in line


def test_a_flight_in_the_wind_says_where_it_lands_beside_the_field(run_cli):
    """With a wind the row says the landing distance fly gives (the tester's H143 landed 978 m away)."""
    path = EXAMPLES / "alpha.toml"
    row = _site(_analyze(run_cli, path, "--wind", "5"))
    code, out, err = run_cli("fly", path, "--wind", "5", "--json")
    assert code == 0, err
    distance = json.loads(out)["flight"]["landing_distance"]
    assert f"in the 5.0 m/s wind it lands {distance:.0f} m from the pad".lower() in row["message"].lower()
    assert ("beyond half" in row["message"]) is (distance > row["value"] / 2)


def _classified(designation: str, impulse: float, launch_mass: float, propellant: float = 0.1, burn: float = 1.0):
    """A rocket carrying one motor of ``impulse`` N·s over about ``burn`` s, classed at ``launch_mass`` kg."""
    from windtunnel.model import Motor, MotorMount
    from windtunnel.safety_code import classify
    motor = Motor(designation, "X", 0.038, 0.3, ("P",), propellant, propellant + 0.2, (0.0, 0.1, burn, burn + 0.1),
                  (0.0, impulse / burn, impulse / burn, 0.0))
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    return classify(replace(rocket, motor=MotorMount(motor, 0.2)), launch_mass)


def test_half_the_apogee_governs_a_high_power_site_where_it_is_more():
    """The NAR High Power Rocket Safety Code: 1,500 ft or half the maximum altitude, whichever is greater."""
    from windtunnel.launch_site import launch_site
    found = _classified("H200", 300.0, 2.0, 0.2)
    assert found.rocket_class == "high_power"
    assert launch_site(found, 400.0).feet == 1500                  # half of 400 m is 656 ft
    high = launch_site(found, 2000.0)
    assert high.feet == pytest.approx(1000 / FOOT)
    assert "half its 2000 m apogee, which is more: 3,281 ft (1000 m)" in high.sentence


def test_a_curve_within_its_certified_class_is_sited_by_that_class():
    """An I600R whose curve gives 640.14 N·s is certified an I (safety_code): 2,500 ft, not a J's 5,280."""
    from windtunnel.launch_site import launch_site
    found = _classified("I600R", 640.14, 2.0, 0.3)
    site = launch_site(found)
    assert site.feet == 2500 and "class I" in site.sentence


def test_a_class_not_known_takes_the_high_power_side_and_says_the_models():
    """A motor file without its propellant mass leaves the class unknown: the larger figure, the model's beside."""
    from windtunnel.launch_site import launch_site
    found = _classified("F50", 60.0, 0.5, 0.0)
    assert found.rocket_class is None
    site = launch_site(found)
    assert site.feet == 1500 and site.sentence.startswith("Its class unknown: at least 1,500 ft (457 m)")
    assert "as a model rocket, 1,000 ft (305 m)" in site.sentence


def test_the_report_page_1_has_the_launch_site_and_keeps_its_sign_off():
    from test_honest_words import _report_text
    from windtunnel.judging import analysis as analyze_command
    from windtunnel.present import report
    path = EXAMPLES / "alpha.toml"
    page = _report_text(report.build(analyze_command.run(windtunnel.load(path), design=path)))[0]
    assert "Launch site" in page and "400 ft" in page
    assert "Range safety check (fill in by hand)" in page


# --- rail buttons weighed from their material are not "measured" ---------------------------------------------------

BUTTONED = """
name = "Buttoned"
units = { length = "mm", mass = "g" }

[[component]]
kind = "nose"
shape = "ogive"
length = 120
diameter = 41
material = "balsa"

[[component]]
kind = "body"
length = 400
diameter = 41
thickness = 1
material = "cardboard"

[[fins]]
count = 3
root_chord = 70
tip_chord = 35
span = 45
sweep = 35
thickness = 3
material = "balsa"

[motor]
designation = "C6-5"

[recovery]
kind = "parachute"
diameter = 400

[[lug]]
kind = "button"
name = "aft button"
diameter = 10
height = 8
position = 450
material = "delrin"
{extra}
"""


def test_a_design_files_rail_button_is_weighed_from_its_material_not_said_measured(write_design):
    """The tester's H143: 'rail button … measured mass and CG' for a button given only its material; its 0.9 g is a
    solid cylinder of Delrin, computed."""
    from windtunnel.materials import density
    from windtunnel.mass import lug_part
    from windtunnel.present.report_components import mass_sources
    rocket = windtunnel.load(write_design(BUTTONED.replace("{extra}", "")))
    (button,) = rocket.lugs
    assert button.structure.mass is None and button.structure.cg is None
    solid = density("delrin") * 3.141592653589793 / 4 * 0.010**2 * 0.008   # kg: π/4 d² h of the material
    assert lug_part(button).mass == pytest.approx(solid)
    assert lug_part(button).cg == pytest.approx(0.450 + 0.005)
    assert mass_sources(rocket)["aft button"] == "delrin, solid"
    weighed = windtunnel.load(write_design(BUTTONED.replace("{extra}", "mass = 2"), "weighed.toml"))
    assert mass_sources(weighed)["aft button"] == "measured mass"
    assert lug_part(weighed.lugs[0]).mass == pytest.approx(0.002)


def test_the_reports_masses_given_leave_out_a_computed_button(write_design):
    from test_honest_words import _report_text
    from windtunnel.judging import analysis as analyze_command
    from windtunnel.present import report
    path = write_design(BUTTONED.replace("{extra}", ""))
    pages = _report_text(report.build(analyze_command.run(windtunnel.load(path), design=path)))
    text = "\n".join(pages)
    assert "aft button lug delrin, solid" in text and "aft button lug measured" not in text   # (Components)
    assert "Masses given rather than computed" not in text   # (nothing else in it is given)


ORK_TWO_STAGE = Path("/work/shared/reference/openrocket/two-stage-high-power-rocket.ork")


@pytest.mark.skipif(not ORK_TWO_STAGE.is_file(), reason="the reference OpenRocket files are not here")
def test_an_orks_rail_buttons_are_computed_from_their_shape_and_survive_the_export(tmp_path):
    """OpenRocket's two-stage example: its four Delrin buttons read 'measured mass and CG'; their mass is
    OpenRocket's base, post and flange in Delrin, and an exported design keeps it, saying so."""
    from windtunnel import design_writer
    from windtunnel.mass import lug_part
    from windtunnel.present.report_components import mass_sources
    rocket = windtunnel.load(ORK_TWO_STAGE)
    buttons = [g for g in rocket.lugs if g.kind == "button"]
    assert len(buttons) == 4
    said = mass_sources(rocket)
    for g in buttons:
        assert g.structure.mass is None and said[g.name] == "Delrin, base, post and flange"
        assert lug_part(g).mass == pytest.approx(g.structure.density * g.volume)
        assert g.volume < 3.141592653589793 / 4 * g.length**2 * g.outer_diameter   # not a solid cylinder
    out = tmp_path / "two_stage.toml"
    design_writer.write(rocket, out)
    assert "# its base, post and flange in this material (not weighed)" in out.read_text()
    again = [g for g in windtunnel.load(out).lugs if g.kind == "button"]
    assert [lug_part(g).mass for g in again] == pytest.approx([lug_part(g).mass for g in buttons], rel=1e-6)


# --- the README's words, the opening's no-go in JSON, a motor file among a batch's files ---------------------------

README = EXAMPLES.parent / "README.md"


def _readme() -> str:
    return " ".join(README.read_text(encoding="utf-8").split())


def test_the_readme_says_a_rail_button_needs_its_material_as_the_refusal_names_it(write_design):
    assert 'A `[[lug]]` with `kind = "button"` is a rail button: `diameter`, `height`, `position` and its ' \
           '`material`' in _readme()
    from windtunnel.errors import InputError
    with pytest.raises(InputError) as err:
        windtunnel.load(write_design(BUTTONED.replace('material = "delrin"\n{extra}', "")))
    assert "lug[0].material: missing" in str(err.value)


def test_the_readme_says_a_recovery_table_takes_no_name_as_the_refusal_says(write_design):
    assert "A `[recovery]` table takes no `name` (`recovery.name: unknown key`)" in _readme()
    from windtunnel.errors import InputError
    with pytest.raises(InputError) as err:
        named = BUTTONED.replace("{extra}", "").replace("[recovery]\n", '[recovery]\nname = "chute"\n')
        windtunnel.load(write_design(named))
    assert "recovery.name: unknown key" in str(err.value)


HIGH_POWER_DD = """
name = "Four-inch DD"
units = { length = "mm", mass = "g" }

[[component]]
kind = "nose"
shape = "ogive"
length = 400
diameter = 102
thickness = 2.5
material = "fibreglass"

[[component]]
kind = "body"
length = 1225
diameter = 102
thickness = 1.8
material = "kraft phenolic"

[[fins]]
count = 4
root_chord = 220
tip_chord = 90
span = 120
sweep = 130
thickness = 4.8
material = "birch plywood"

[[mass]]
name = "avionics and chutes"
mass = 950
position = 900

[motor]
designation = "I218R-P"
mount_diameter = 38.4
mount_length = 400

[[recovery]]
kind = "parachute"
diameter = 610
deploy = "apogee"

[[recovery]]
kind = "parachute"
diameter = 1524
deploy = "altitude"
deploy_altitude = "150 m"
"""


def test_a_high_power_openings_json_row_carries_its_no_go_figure(run_cli, write_design):
    """main_opening's JSON limit was 25.0 alone; the table shows '≤ 25 m/s (no-go > 30)'."""
    doc = _analyze(run_cli, write_design(HIGH_POWER_DD))
    assert doc["safety_code"]["rocket_class"] == "high_power"
    rows = {c["name"]: c for c in doc["checks"]}
    for name in ("deployment_speed", "main_opening"):
        assert rows[name]["limit"] == 25.0 and rows[name]["fail_limit"] == 30.0
    model = _analyze(run_cli, EXAMPLES / "alpha.toml")
    row = next(c for c in model["checks"] if c["name"] == "deployment_speed")
    assert row["limit"] == 25.0 and row["fail_limit"] == 50.0   # a model rocket's: four times the load that warns


def test_a_motor_file_named_among_a_batchs_files_is_left_out_with_a_note(run_cli, tmp_path):
    """`batch batchdir/*` (the shell's glob) made the motor file beside the designs an error row."""
    import shutil
    design = tmp_path / "alpha.toml"
    shutil.copy(EXAMPLES / "alpha.toml", design)
    shutil.copy(EXAMPLES.parent / "src" / "windtunnel" / "data" / "motors" / "Estes_C6.eng", tmp_path)
    code, out, err = run_cli("batch", design, tmp_path / "Estes_C6.eng", "--json")
    assert code == 0, err
    rows = json.loads(out)["rows"]
    assert [r["file"] for r in rows] == [str(design)] and not rows[0].get("error")
    assert f"batch: left out {tmp_path / 'Estes_C6.eng'} (a motor file: a design's [motor] file names it)" in err
    code, out, err = run_cli("batch", tmp_path / "Estes_C6.eng")
    assert code == 2 and "Estes_C6.eng: is a motor file (a RASP thrust curve), not a rocket" in err


def test_a_small_high_power_rocket_flying_low_takes_the_codes_1000_ft():
    """The NAR High Power Rocket Safety Code's 1,000 ft for under 160 N·s, 1,500 g and 610 m: a G high power by its
    propellant alone (over 125 g)."""
    from windtunnel.launch_site import launch_site
    found = _classified("G60", 150.0, 1.2, 0.13, burn=3.0)
    assert found.rocket_class == "high_power" and found.exceeds == ("motor_propellant", "propellant")
    low = launch_site(found, 500.0)
    assert low.feet == 1000 and low.sentence.startswith("At least 1,000 ft (305 m) for 150 N·s installed, class G")
    assert launch_site(found, 700.0).feet == 1500 and launch_site(found).feet == 1500   # higher, or not flown
