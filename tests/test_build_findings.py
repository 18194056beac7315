"""Build findings: a plastic nose read solid, a fin thickness in another unit, tables pasted twice, fins trailing."""
import json
import re

import pytest

from conftest import EXAMPLES, ROOT

# The Estes Alpha III as a tester wrote it: its polystyrene nose given no wall thickness
ALPHA3 = """
name = "Estes Alpha III"
units = { length = "mm", mass = "g" }
[[component]]
kind = "nose"
shape = "ogive"
length = 70
diameter = 24.8
material = "polystyrene"
[[component]]
kind = "body"
length = 242
diameter = 24.8
thickness = 0.5
material = "cardboard"
[[fins]]
count = 3
root_chord = 64
tip_chord = 25
span = 45
sweep = 40
thickness = 2.4
material = "polystyrene"
[[lug]]
length = 38
diameter = 4.5
position = 180
material = "paper"
[motor]
designation = "Estes C6-5"
mount_diameter = 18
[recovery]
kind = "parachute"
diameter = 305
"""


def analysed(run_cli, path, *args) -> dict:
    code, out, err = run_cli("analyze", path, "--json", *args)
    assert code == 0, err
    return json.loads(out)


def checks(data: dict, name: str) -> list[dict]:
    return [c for c in data["checks"] if c["name"] == name]


def nose(text: str, old: str = 'material = "polystyrene"\n[[component]]') -> str:
    """ALPHA3 with its nose's material line replaced by ``text``."""
    assert ALPHA3.count(old) == 1
    return ALPHA3.replace(old, text + "\n[[component]]", 1)


def test_a_plastic_nose_without_a_wall_is_said_solid_and_no_go_where_the_verdict_rests_on_it(run_cli, write_design):
    """The Alpha III's 19.1 g solid polystyrene nose read STABLE 2.08 cal, GO, in silence; its 1 mm wall gives
    3.7 g and 0.12 cal, NO-GO."""
    data = analysed(run_cli, write_design(ALPHA3))
    body, = checks(data, "body")
    assert body["status"] == "fail" and data["ready"] == "no-go"
    assert body["message"].startswith("'nose' (polystyrene, 19.1 g solid, 5.58 g hollow) has no wall `thickness` "
                                      "and no weighed `mass`, so it is read solid")
    assert "the launch margin 0.44 cal, not 2.08: give its `thickness`, or its weighed `mass`" in body["message"]
    assert body["value"] > 0.2 and body["limit"] == 0.2 and body["unit"] == "cal"
    # given a wall, or weighed, or of wood: nothing to say
    for given in ('thickness = 1.0\nmaterial = "polystyrene"', 'mass = 3.7\nmaterial = "polystyrene"',
                  'material = "balsa"'):
        assert not checks(analysed(run_cli, write_design(nose(given))), "body"), given


def test_a_plastic_nose_read_solid_that_moves_the_cg_little_warns(run_cli, write_design):
    """Ballast at the CG: the nose read hollow moves the CG under 0.2 cal, so the verdict does not rest on it."""
    heavy = ALPHA3 + '[[mass]]\nname = "payload"\nmass = 400\nposition = 200\n'
    body, = checks(analysed(run_cli, write_design(heavy)), "body")
    assert body["status"] == "warn" and body["value"] < 0.2 and "read solid" in body["message"]


def test_a_plastic_nose_read_solid_that_moves_the_cg_under_005_cal_is_said_not_warned(run_cli, write_design):
    """A pod nose's 0.01 cal was a GO's headline ("GO — 1 warning, the first: …") and read "the launch margin 1.65
    cal, not 1.65": under SHELL_NOTED it is info, and a margin that prints the same is not given twice."""
    from windtunnel.plausibility.thickness import SHELL_NOTED
    walled = nose('thickness = 1.0\nmaterial = "polystyrene"')   # the nose walled; a short plastic tail cone not
    tail = ('[[component]]\nkind = "transition"\nlength = 1\nfore_diameter = 24.8\naft_diameter = 24.4\n'
            'material = "polystyrene"\n[[fins]]')
    data = analysed(run_cli, write_design(walled.replace("[[fins]]", tail, 1)))
    body, = checks(data, "body")
    assert body["status"] == "info" and abs(body["value"]) < SHELL_NOTED, body
    import re
    assert all(a != b for a, b in re.findall(r"margin (\S+) cal, not (\S+?)[:;]", body["message"])), body["message"]
    assert "read solid" in body["message"]


def test_a_plastic_nose_read_solid_with_a_measured_cg_warns_only(run_cli, write_design):
    """--cg: the launch margin is the balance point's, not the nose's assumed mass: a warning (the mass and the flights
    still rest on it), not the no-go that an unmeasured CG gets."""
    data = analysed(run_cli, write_design(ALPHA3), "--cg", "200 mm")
    body, = checks(data, "body")
    assert body["status"] == "warn" and "the launch CG is measured, so the margin does not rest on it" in \
        body["message"], body


def test_an_ork_filled_nose_is_not_questioned():
    """OpenRocket marks a solid part "filled": only a design's missing wall is a guess."""
    import dataclasses

    import windtunnel
    from windtunnel.plausibility import review
    from conftest import EXAMPLES
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    nose_seg = rocket.body[0]
    solid = dataclasses.replace(nose_seg, structure=dataclasses.replace(nose_seg.structure, thickness=None))
    plastic = dataclasses.replace(rocket, body=(solid,) + rocket.body[1:])
    assert [f.name for f in review(plastic) if "read solid" in f.message] == ["body"]
    assert not [f for f in review(dataclasses.replace(plastic, source="x.ork")) if "read solid" in f.message]


# A 29 mm minimum-diameter rocket in centimetres, its G10 fins' thickness written as the millimetres it is sold by
MINDIA_CM = """
name = "29 mm min-diameter H"
units = { length = "cm", mass = "g" }
[[component]]
kind = "nose"
shape = "parabolic"
length = 15
diameter = 3.1
thickness = 0.15
material = "fibreglass"
[[component]]
kind = "body"
length = 60
diameter = 3.1
thickness = 0.1
material = "fibreglass"
[[fins]]
count = 3
root_chord = 9
tip_chord = 3
span = 4.5
sweep = 5
thickness = 1.6
material = "G10"
[motor]
designation = "AeroTech H128W-14A"
"""


def test_a_fin_thickness_in_millimetres_in_a_cm_file_is_refused_naming_them(run_cli, write_design):
    """1.6 cm read 16 mm G10 fins on a 90 mm root: 240 g for 24, NO-GO only through the envelope, with no fins
    check at all."""
    code, out, err = run_cli("analyze", write_design(MINDIA_CM))
    assert code == 2 and not out
    assert err.strip().endswith('fins[0].thickness: 1.6 cm is thicker than fins are built: 18 % of the 9 cm root '
                                "chord, where built fins are under 15 % (OpenRocket's examples' 1–9 %), and over the "
                                '1.27 cm of the thickest fin stock (1/2 in plywood); did you mean "1.6 mm"? (if 1.6 cm '
                                'is meant, write it with its unit: thickness = "1.6 cm")')
    # as meant, or said in cm: read as written
    for meant in ("thickness = 0.16\n", 'thickness = "1.6 mm"\n', 'thickness = "1.6 cm"\n'):
        assert run_cli("analyze", write_design(MINDIA_CM.replace("thickness = 1.6\n", meant)))[0] == 0, meant
    # a mm file has no smaller reading: its 16 mm fins are read as written (under the 30 % of a block's warning)
    mm = MINDIA_CM.replace('"cm"', '"mm"').replace("thickness = 1.6\n", "thickness = 16\n")
    for key, value in (("length = 15\n", "length = 150\n"), ("length = 60\n", "length = 600\n"),
                       ("diameter = 3.1\n", "diameter = 31\n"), ("thickness = 0.15\n", "thickness = 1.5\n"),
                       ("thickness = 0.1\n", "thickness = 1\n"), ("root_chord = 9\n", "root_chord = 90\n"),
                       ("tip_chord = 3\n", "tip_chord = 30\n"), ("span = 4.5\n", "span = 45\n"),
                       ("sweep = 5\n", "sweep = 50\n")):
        mm = mm.replace(key, value)
    assert run_cli("analyze", write_design(mm))[0] == 0


def test_an_inch_files_fin_thickness_in_millimetres_is_refused(run_cli, write_design):
    inches = """
units = { length = "in", mass = "oz" }
[[component]]
kind = "nose"
length = 6
diameter = 2.6
thickness = 0.06
material = "polystyrene"
[[component]]
kind = "body"
length = 30
diameter = 2.6
thickness = 0.03
material = "cardboard"
[[fins]]
count = 3
root_chord = 4
tip_chord = 2
span = 3
thickness = 1
material = "plywood"
"""
    code, _, err = run_cli("analyze", write_design(inches))
    assert code == 2 and "25 % of the 4 in root chord" in err
    assert err.strip().endswith('did you mean "1 mm"? (if 1 in is meant, write it with its unit: thickness = "1 in")')
    assert run_cli("analyze", write_design(inches.replace("thickness = 1\n", "thickness = 0.125\n")))[0] == 0


CLAY = '[[mass]]\nname = "clay"\nmass = 3\nposition = 20\n'
THICK_NOSE = nose('thickness = 1.0\nmaterial = "polystyrene"')


def test_a_mass_table_given_twice_warns_naming_the_double_count(run_cli, write_design):
    """Two identical 'clay, 3 g at 20 mm' read 2.71 cal, the one 2.41, in silence. Two equal weights at one place
    can be real, so both are counted and it warns; here the one given once takes the margin below 1 cal, so one
    reading is GO and the other NO-GO (ready incomplete)."""
    twice = analysed(run_cli, write_design(THICK_NOSE + CLAY + CLAY))
    size, = checks(twice, "size")
    assert size["status"] == "warn" and size["message"] == (
        "One reading of the design is GO, the other NO-GO: "
        "'clay' (3 g at 20 mm) is given 2 times, 6 g in all: a [[mass]] table pasted twice? Each is counted; give it "
        "once, or as one item of its total mass (each given once, the launch margin is 0.66 cal, not 1.14); that is "
        "below the 1 cal required.")
    assert size["undecided"] and twice["ready"] == "incomplete"
    once = analysed(run_cli, write_design(THICK_NOSE + CLAY))
    assert not checks(once, "size") and once["launch"]["mass"] < twice["launch"]["mass"]
    moved = analysed(run_cli, write_design(THICK_NOSE + CLAY + CLAY.replace("20", "25")))
    assert not checks(moved, "size")


def test_the_readme_numbers_of_a_mass_given_twice_are_the_examples(run_cli, write_design):
    """The README's "two 'clay, 3 g at 20 mm' … read 2.71 cal, the one 2.41" were ALPHA3's above, which no reader
    has; it now names examples/alpha.toml, and its numbers are that file's."""
    said = re.search(r"two 'clay, 3 g at 20 mm' added to `examples/alpha.toml` read ([\d.]+) cal, the one ([\d.]+)\)",
                     (ROOT / "README.md").read_text(encoding="utf-8"))
    assert said, "the README's sentence on a [[mass]] given twice"
    alpha = (EXAMPLES / "alpha.toml").read_text(encoding="utf-8")
    two, one = (analysed(run_cli, write_design(alpha + "\n" + CLAY * n))["launch"]["margin_cal"] for n in (2, 1))
    assert (f"{two:.2f}", f"{one:.2f}") == said.groups()


LUG = '[[lug]]\nlength = 38\ndiameter = 4.5\nposition = 180\nmaterial = "paper"\n'


@pytest.mark.parametrize("again, word", [(LUG, "lug"), (LUG.replace("[[lug]]\n", '[[lug]]\nname = "lug 2"\n'), "lug"),
                                         ('[[lug]]\nkind = "button"\ndiameter = 10\nheight = 8\nposition = 150\n'
                                          'material = "delrin"\n', "rail button")])
def test_a_lug_table_given_twice_is_refused(run_cli, write_design, again, word):
    """Two lugs in one place (a pasted table) were read as two guides there, their mass and drag twice."""
    first, (i, j) = ("", (0, 1)) if word == "lug" else (again, (1, 2))   # (ALPHA3 has its lug, lug[0])
    code, out, err = run_cli("analyze", write_design(THICK_NOSE + first + again))
    assert code == 2 and err.strip().endswith(f"lug[{j}]: the same {word} as lug[{i}] (same position, size and "
                                              f"material): a table pasted twice? Give each {word} once")
    assert run_cli("analyze", write_design(THICK_NOSE + first + again.replace("position = 1", "position = 2")))[0] == 0


@pytest.mark.parametrize("sweep, status", [("40", "info"), ("71", "info"), ("90", "warn")])
def test_fin_tips_trailing_more_than_half_a_root_chord_warn(run_cli, write_design, sweep, status):
    """Sweep 90 on a 64 mm root put the tips 51 mm (0.8 root) behind the aft end: GO with an info line, where built
    fins trail by half a root chord at most (OpenRocket's default fins by exactly half: sweep 71 here, 32 mm)."""
    fins, = checks(analysed(run_cli, write_design(THICK_NOSE.replace("sweep = 40", f"sweep = {sweep}"))), "fins")
    assert fins["status"] == status
    if status == "warn":
        assert fins["message"].startswith("The swept tips of '3 trapezoidal fins' reach 51 mm behind the aft end, "
                                          "more than half their 64 mm root chord and the body's 24.8 mm diameter")
        assert fins["value"] == pytest.approx(0.051) and fins["limit"] == pytest.approx(0.032)


def _big_vonkarman(old: str, new: str, after: str = "") -> str:
    """examples/big_vonkarman.toml with the first ``old`` line after ``after`` replaced by ``new``."""
    from conftest import EXAMPLES
    text = (EXAMPLES / "big_vonkarman.toml").read_text(encoding="utf-8")
    at = text.index(after)
    assert old in text[at:]
    return text[:at] + text[at:].replace(old, new, 1)


@pytest.mark.parametrize("unit, fins, meant", [
    ("cm", "thickness = 0.3", "1.3 mm"),   # 13 mm birch on a 14 cm root (9 %): over the thickest stock
    ("in", 'thickness = "3/32 in"', "0.4 cm")])   # 10 mm balsa on a 2.5 in root (16 %): over the share
def test_a_bare_fin_thickness_over_the_thickest_stock_or_the_share_is_refused(run_cli, write_design, unit, fins,
                                                                             meant):
    """1.3 in big_vonkarman.toml's cm read 270 g of fins for 27: 1.72 cal, GO with no fins word (refused only over
    12.7 mm AND 15 % of the root); 0.4 in a 2.5 in root, neither. Each is refused naming the reading that fits and how
    to keep it; with its unit written it is read as written."""
    if unit == "cm":
        text, bare = _big_vonkarman(fins, "thickness = 1.3", "[[fins]]"), "1.3"
    else:
        text, bare = IN_KIT.replace(fins, "thickness = 0.4"), "0.4"
    code, out, err = run_cli("analyze", write_design(text))
    assert code == 2 and not out
    assert err.strip().endswith(f'did you mean "{meant}"? (if {bare} {unit} is meant, write it with its unit: '
                                f'thickness = "{bare} {unit}")'), err
    assert ("over the 1.27 cm of the thickest fin stock" in err) == (unit == "cm")
    assert ("16 % of the 2.5 in root chord, where built fins are under 15 %" in err) == (unit == "in")
    kept = text.replace(f"thickness = {bare}\n", f'thickness = "{bare} {unit}"\n')
    assert run_cli("analyze", write_design(kept))[0] == 0


# A BT-50 kit in inches and ounces, as a tester wrote it: its polystyrene nose given no wall
IN_KIT = """
name = "BT-50 kit, inches"
units = { length = "in", mass = "oz" }
[[component]]
kind = "nose"
shape = "ogive"
length = 3.5
diameter = 0.976
thickness = 0.06
material = "polystyrene"
[[component]]
kind = "body"
length = 12
diameter = 0.976
thickness = 0.021
material = "cardboard"
[[fins]]
count = 3
root_chord = 2.5
tip_chord = 1.25
span = 2
sweep = 1.25
thickness = "3/32 in"
material = "balsa"
[motor]
designation = "C6-5"
mount_diameter = 0.736
[recovery]
kind = "parachute"
diameter = 12
"""


def test_a_nose_of_a_plastics_density_alone_is_read_as_a_shell_in_the_files_mass_unit(run_cli, write_design):
    """density = 1050 (polystyrene's, as alpha.toml's comment suggests; an .ork's export writes plastics so) with no
    material read solid, GO at 4.57 cal in silence, where the same part named polystyrene was NO-GO; and the value
    said 24.2 g in a file of ounces."""
    solid = IN_KIT.replace("thickness = 0.06\nmaterial", "material", 1)
    for given, said in (('material = "polystyrene"', "polystyrene"),
                        ("density = 1050", "1050 kg/m³, a plastic's or a laid-up composite's density")):
        data = analysed(run_cli, write_design(solid.replace('material = "polystyrene"', given)))
        body, = checks(data, "body")
        assert body["status"] == "fail" and data["ready"] == "no-go", given
        assert body["message"].startswith(f"'nose' ({said}, 0.852 oz solid, 0.248 oz hollow) has no wall"), given
    code, out, _ = run_cli("analyze", write_design(solid))
    assert code == 0 and "0.852 oz solid" in out and " g solid" not in out
    # a wood's density (basswood's 500), or a metal's (aluminium's): solid as written, no word
    for wood in ("density = 500", "density = 2700"):
        assert not checks(analysed(run_cli, write_design(solid.replace('material = "polystyrene"', wood))), "body")


def test_the_shell_density_band_holds_the_shell_plastics_and_composites_and_no_wood_metal_or_foam():
    from windtunnel import materials
    low, high = materials.SHELL_DENSITY
    for name in materials.SHELLS - {"paper", "cardboard"}:
        assert low <= materials.DENSITY[name] <= high, name
        assert materials.shell(f"{materials.DENSITY[name]:g} kg/m³", materials.DENSITY[name])
    for kind in ("wood", "metal", "foam"):
        for name in materials.KINDS[kind]:
            assert not low <= materials.DENSITY[name] <= high, name
            assert not materials.shell(name, materials.DENSITY[name])


def test_a_pods_solid_nose_is_named_as_the_table_names_it_with_both_pods_mass(run_cli, write_design):
    """A 2-pod [[pod]]'s polystyrene nose was named 'nose' with one pod's 1.89 g, the table showing 'side pods: nose'
    at 3.8 g."""
    pods = THICK_NOSE + ('[[pod]]\nname = "side pods"\ncount = 2\noffset = 20\nroll = 90\nposition = 120\n'
                         '[[pod.component]]\nkind = "nose"\nlength = 25\ndiameter = 13\nmaterial = "polystyrene"\n'
                         '[[pod.component]]\nkind = "body"\nlength = 80\ndiameter = 13\nthickness = 0.4\n'
                         'material = "cardboard"\n')
    data = analysed(run_cli, write_design(pods))
    body, = checks(data, "body")
    grams = next(c["mass"] for c in data["components"] if c["name"] == "side pods: nose") * 1000
    assert body["message"].startswith(f"'side pods: nose' (polystyrene, {grams:.3g} g solid, ")
    assert ", its 2 pods together) has no wall `thickness`" in body["message"] and grams > 3


def test_a_boattail_read_solid_moves_the_cg_forward_and_says_the_verdict_is_conservative(run_cli, write_design):
    """big_vonkarman.toml's PLA boattail without its wall: 'the CG lies 0.73 cal further aft … the launch margin
    2.86 cal, not 2.13', a fail: read hollow the CG moves forward and the margin rises, so the one shown is the lower:
    a warning."""
    data = analysed(run_cli, write_design(_big_vonkarman("thickness = 0.2\n", "", 'kind = "transition"'), "bt.toml"))
    body, = [c for c in checks(data, "body") if "read solid" in c["message"]]
    assert body["status"] == "warn" and body["value"] < 0
    assert ("the CG lies 0.73 cal further forward at launch (0.86 at burnout), the launch margin 2.86 cal, not 2.13; "
            "read hollow the margin only rises, so the one shown is the lower (conservative)") in body["message"]


def test_a_sustainers_solid_nose_fails_with_the_stacks_cg_measured(run_cli, write_design):
    """two_stage.toml with the sustainer's fins at span 22 and its nose's wall deleted: --cg 270.5 (the stack's real
    CG) gave GO, margin_stage_1 1.89 cal, the body warning saying the margin does not rest on the nose, where with its
    1.5 mm wall stage 1 is 0.33 cal at ignition: --cg measures the stack, each upper stage's CG is its parts'."""
    from conftest import EXAMPLES
    text = (EXAMPLES / "two_stage.toml").read_text(encoding="utf-8").replace("span = 42", "span = 22", 1)
    solid = text.replace("thickness = 1.5\n", "", 1)
    assert solid != text
    hollow = analysed(run_cli, write_design(text, "hollow.toml"), "--cg", "270.5")
    stage, = checks(hollow, "margin_stage_1")
    assert stage["status"] == "fail" and stage["value"] < 0.5
    for args in (("--cg", "270.5"), ()):
        data = analysed(run_cli, write_design(solid, "solid.toml"), *args)
        body, = checks(data, "body")
        assert body["status"] == "fail" and data["ready"] == "no-go", args
        stage, = checks(data, "margin_stage_1")   # (as read solid; with --cg the stack balancing aft of those
        # parts' CG warns that the sustainer's, on the same parts, may fall short: test_stage_mach_findings.py)
        assert stage["status"] == ("warn" if args else "pass"), args
        assert ("The stack balances" in stage["message"]) == bool(args)
        assert ("; in stage 1 after separation" + (" (its CG the parts': --cg measures the stack's)" if args else "")
                + " it lies 1.52 cal further aft at ignition (1.61 at burnout), its margin 0.37 cal, not 1.89") \
            in body["message"], args
