"""Build findings: a plastic nose read solid, a fin thickness in another unit, tables pasted twice, fins trailing."""
import json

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
