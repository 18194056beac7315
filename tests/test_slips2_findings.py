"""The slips fixer's findings (a second pass): everyday slips of a first design file and of OpenRocket files as
others save them, each read as meant or refused in one line naming the file and field, never a silent wrong answer."""
import pytest

from windtunnel import units

from conftest import EXAMPLES

ALPHA = (EXAMPLES / "alpha.toml").read_text()


@pytest.mark.parametrize("typed, inches", [("3 ft 2 in", 38), ("3' 2\"", 38), ("3'2''", 38), ("3 feet 2 inches", 38),
                                           ("5 ft 6 1/2 in", 66.5), ("3 ft, 2 in", 38), ("-1 ft 1 in", -13)])
def test_feet_and_inches_are_read_as_their_sum(typed, inches):
    assert units.parse(typed, "length", "mm") == pytest.approx(inches * 0.0254)


def test_pounds_and_ounces_are_read_as_their_sum():
    assert units.parse("1 lb 4 oz", "mass", "g") == pytest.approx(20 * 0.028349523125)


@pytest.mark.parametrize("typed, said", [("1 m 20 cm", "two quantities"), ("2 in 3 ft", "two quantities"),
                                         ("3 ft 2", "two quantities"), ("3 ft 14 in", '"4 ft 2 in" or "50 in"')])
def test_other_pairs_of_units_are_refused_not_read(typed, said):
    with pytest.raises(units.UnitError, match=said):
        units.parse(typed, "length", "mm")


def test_one_unit_quantities_are_read_as_before():
    for typed, metres in (("24.8 mm", 0.0248), ("1e3 mm", 1.0), ("1 1/2 in", 0.0381), ("7½ in", 0.1905)):
        assert units.parse(typed, "length", "m") == pytest.approx(metres)


def test_a_body_tube_in_feet_and_inches_is_its_length_and_a_metric_pair_is_one_line(write_design, run_cli):
    code, out, _ = run_cli("analyze", write_design(ALPHA.replace("length = 200", 'length = "0 ft 7.874 in"'),
                                                   "alpha.toml"), "--json")
    import json
    assert code == 0 and json.loads(out)["length"] == pytest.approx(0.270, abs=1e-4)
    path = write_design(ALPHA.replace("length = 200", 'length = "1 m 20 cm"'), "metric.toml")
    code, out, err = run_cli("analyze", path)
    assert code == 2 and err.count("\n") == 1 and "metric.toml: component[1].length: '1 m 20 cm' is two" in err


MESH = EXAMPLES.parent / "meshes" / "alpha.stl"


@pytest.mark.parametrize("typed", ["1", "1.0"])
def test_a_bare_infill_of_1_is_asked_as_1_percent_or_a_solid_print(run_cli, typed):
    code, _, err = run_cli("analyze", MESH, "--units", "mm", "--wall", "0.8 mm", "--infill", typed)
    assert code == 2 and err.count("\n") == 1 and 'write "1%" or 100' in err


def test_infill_written_1_percent_is_read_so_and_lighter_than_a_solid_print(run_cli):
    import json
    masses = []
    for typed in ("1%", "100"):
        code, out, err = run_cli("analyze", MESH, "--units", "mm", "--wall", "0.8 mm", "--infill", typed, "--json")
        assert code == 0, err
        masses.append(json.loads(out)["launch"]["mass"])
    assert masses[0] < masses[1]


TWO_STAGE = EXAMPLES.parent / "tests" / "data" / "ork" / "two-stage-high-power-rocket.ork"   # OpenRocket's own


def _two_stage(tmp_path, event: str | None, name: str):
    """OpenRocket's two-stage example as plain XML with one separation event for every configuration (None: no
    <separationevent> at all, as a hand-made file), the sustainer lit 1 s after the booster's burnout (a timer), so
    that separating at the booster's ejection charge (its H148R-0's, at burnout) and at the sustainer's ignition
    differ by that second."""
    import re
    import zipfile
    text = zipfile.ZipFile(TWO_STAGE).read("rocket.ork").decode()
    text = re.sub(r"<separationconfiguration[^>]*>.*?</separationconfiguration>", "", text, flags=re.S)
    text = re.sub(r"<separationevent>[^<]*</separationevent>", "" if event is None else
                  f"<separationevent>{event}</separationevent>", text)
    text = re.sub(r"(<ignitionevent>burnout</ignitionevent>\s*<ignitiondelay>)0.0<", r"\g<1>1.0<", text)
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_a_stage_with_no_separation_event_separates_at_its_charge_as_openrocket_now_reads_it(tmp_path, run_cli):
    import json
    times = {}
    for event in (None, "ejection", "upperignition"):
        code, out, err = run_cli("fly", _two_stage(tmp_path, event, f"{event}.ork"), "--json")
        assert code == 0, err
        times[event] = json.loads(out)["flight"]["phases"][0]["separation"]["time"]
    # (the H148R-0 burns out at 1.53 s; the sustainer lights 1 s later)
    assert times[None] == pytest.approx(times["ejection"]) and times["upperignition"] > times[None] + 0.9
    from windtunnel import load
    said = [w for w in load(_two_stage(tmp_path, None, "bare.ork")).warnings if "<separationevent>" in w]
    assert len(said) == 1 and "stage 'Booster' names no <separationevent>" in said[0]
    assert not any("<separationevent>" in w for w in load(_two_stage(tmp_path, "ejection", "ej.ork")).warnings)


PRINTED = EXAMPLES.parent / "tests" / "data" / "ork" / "3d-printable-nose-cone-and-fins.ork"   # OpenRocket's own


def _nose_shoulder(tmp_path, radius: str):
    """OpenRocket's 3D-printable example as plain XML, its nose's shoulder (11.95 mm in radius, in a tube of
    12.395 mm with a 0.33 mm wall: a 24.13 mm bore) given ``radius`` in metres."""
    import re
    import zipfile
    archive = zipfile.ZipFile(PRINTED)
    text = archive.read(archive.namelist()[0]).decode()
    text, count = re.subn(r"<aftshoulderradius>0.01195</aftshoulderradius>", f"<aftshoulderradius>{radius}"
                          "</aftshoulderradius>", text)
    assert count == 1
    path = tmp_path / f"shoulder-{radius}.ork"
    path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize("radius, said", [("0.0126", "25.2 mm across, wider than the part itself"),
                                          ("0.01235", "24.7 mm across, wider than its bore")])
def test_a_nose_shoulder_that_cannot_fit_its_tube_is_said_with_the_sizes(tmp_path, radius, said):
    from windtunnel import load
    found = [w for w in load(_nose_shoulder(tmp_path, radius)).warnings if "shoulder is" in w]
    assert len(found) == 1 and said in found[0] and "24.1 mm inside (24.8 mm outside), so it cannot fit" in found[0]


def test_a_nose_shoulder_that_fits_its_bore_or_nearly_is_not_said(tmp_path):
    from windtunnel import load
    for radius in ("0.01195", "0.0122"):   # (0.0122: 0.13 mm over the bore, a shoulder sanded to fit)
        assert not any("shoulder is" in w for w in load(_nose_shoulder(tmp_path, radius)).warnings)


def test_a_shorter_saved_rod_is_still_said_beside_a_rail_given_but_not_judged(tmp_path, run_cli):
    """The simple rocket's saved simulations launched from a 0.3 m rod (NO-GO from it); --rail "1 m" judges it from
    the rail given (GO, no saved_rod warning) and says the rod in a note, as it did not."""
    import json
    import re
    import zipfile
    text = zipfile.ZipFile(EXAMPLES.parent / "tests" / "data" / "ork" / "a-simple-model-rocket.ork").read(
        "rocket.ork").decode()
    path = tmp_path / "rod.ork"
    path.write_text(re.sub(r"<launchrodlength>[^<]*</launchrodlength>", "<launchrodlength>0.3</launchrodlength>",
                           text), encoding="utf-8")
    data = json.loads(run_cli("analyze", path, "--rail", "1 m", "--json")[1])
    assert "saved_rod" not in {c["name"] for c in data["checks"]}
    said = "launched from a 0.3 m rod, shorter than the 1 m --rail gives: judged here from the rail given alone"
    for command in ("analyze", "fly"):
        code, out, _ = run_cli(command, path, "--rail", "1 m")
        assert code == 0 and said in out
    assert "saved simulation" not in run_cli("analyze", path, "--rail", "0.3 m")[1]


def _lug_checks(run_cli, path) -> tuple[str, list[dict]]:
    import json
    data = json.loads(run_cli("analyze", path, "--json")[1])
    return data["ready"], [c for c in data["checks"] if "'launch lug'" in c["message"]]


def test_a_lug_wider_than_its_body_fails_naming_the_unit_that_fits(write_design, run_cli):
    from test_parse_findings import BERTHA
    inch = BERTHA.replace('units = { length = "inches" }', 'units = { length = "inches", mass = "oz" }') + (
        '\n[[lug]]\nlength = 2\ndiameter = 5.9\ninner_diameter = 4.9\nposition = 15\nmaterial = "cardboard"\n')
    ready, found = _lug_checks(run_cli, write_design(inch, "bertha.toml"))
    assert ready == "no-go" and [c["status"] for c in found] == ["fail"]
    assert "5.9 in across, wider than the 1.637 in body it stands on" in found[0]["message"]
    assert found[0]["message"].endswith("did you mean 5.9 mm?")
    ready, found = _lug_checks(run_cli, write_design(ALPHA.replace("diameter = 5\ninner_diameter = 4",
                                                                   "diameter = 59\ninner_diameter = 40"), "wide.toml"))
    assert ready == "no-go" and "59 mm across, wider than the 24 mm body" in found[0]["message"]


def test_a_lug_bore_no_rod_passes_is_asked_and_a_real_lug_is_not(write_design, run_cli):
    ready, found = _lug_checks(run_cli, write_design(ALPHA.replace("diameter = 5\ninner_diameter = 4",
                                                                   "diameter = 0.25\ninner_diameter = 0.2"), "b.toml"))
    assert [c["status"] for c in found] == ["warn"] and "0.2 mm bore, which no launch rod passes" in found[0]["message"]
    assert found[0]["message"].endswith("did you mean 0.2 in?")
    assert _lug_checks(run_cli, write_design(ALPHA, "alpha.toml"))[1] == []


def test_a_motor_mount_length_in_another_unit_is_named(write_design, run_cli):
    import json
    path = write_design(ALPHA.replace("mount_diameter = 18", "mount_diameter = 18\nmount_length = 2.75"), "m.toml")
    fit = {c["name"]: c for c in json.loads(run_cli("analyze", path, "--json")[1])["checks"]}["motor_fit"]
    # (the C6 is 70 mm long; its BT-20 mount 2.75 in, 69.85 mm)
    assert fit["status"] == "warn" and fit["message"].endswith("did you mean mount_length = 2.75 in?")
    held = write_design(ALPHA.replace("mount_diameter = 18", "mount_diameter = 18\nmount_length = 30"), "h.toml")
    fit = {c["name"]: c for c in json.loads(run_cli("analyze", held, "--json")[1])["checks"]}["motor_fit"]
    assert "did you mean" not in fit["message"]   # (30 in is longer than the rocket, 30 cm too)


@pytest.mark.parametrize("kind", ["mass", "length"])
def test_a_percent_sign_for_a_quantity_is_said_to_be_none(kind):
    with pytest.raises(units.UnitError, match=f"a percentage is no {kind}: give the {kind} itself"):
        units.parse("5 %", kind, "g" if kind == "mass" else "mm")
