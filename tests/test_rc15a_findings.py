"""Findings of recheck15 (fixer rc15a): the checks of a design's build reach every dispersion sample; fly and
pivot say a plastic part read solid; an .ork's filled part and its export agree; foam names are foam."""
from __future__ import annotations

import json

import pytest

from conftest import EXAMPLES
from test_ork_structure_findings import SIMPLE, edited

ALPHA = EXAMPLES / "alpha.toml"
TWO_STAGE = EXAMPLES / "two_stage.toml"
SOLID = "thickness = 1.5          # wall thickness; leave out for a solid part\n"


def _checks(document: dict, status: str) -> list[str]:
    return [c["name"] for c in document["checks"] if c["status"] == status]


@pytest.mark.parametrize("design, old, new", [
    (ALPHA, SOLID, ""),                                                            # a solid-read polystyrene nose
    (TWO_STAGE, "thickness = 1.5\nmaterial = \"polystyrene\"", "material = \"polystyrene\""),   # the sustainer's
    (ALPHA, "[[mass]]\n", "[[mass]]\nname = \"parachute\"\nmass = 8\nposition = 120\n\n[[mass]]\n"),   # a twin
])
def test_every_check_of_the_build_reaches_each_dispersion_sample(run_cli, write_design, design, old, new):
    """Each sample's rocket has its parts' masses lumped into one item, so the checks that read them were lost: a
    solid-read nose analyze fails gave "P(no-go) 0.0 %" and "no check fails in any sample" (a twice-given mass's
    warning, likewise none). Each sample's checks of its build are now its design's, as analyze's."""
    text = design.read_text()
    assert old in text
    path = write_design(text.replace(old, new, 1).replace('file = "Estes_C6.eng"', 'designation = "C6-5"'),
                        design.name)
    analyzed = json.loads(run_cli("analyze", path, "--json")[1])
    assert set(_checks(analyzed, "fail")) & {"body"} or "size" in _checks(analyzed, "warn")
    code, out, err = run_cli("dispersion", path, "-n", "2", "--workers", "1", "--json")
    assert code == 0, err
    for row in json.loads(out)["rows"]:
        assert not row.get("error"), row["error"]
        assert row["ready"] == analyzed["ready"]
        for status, column in (("fail", "failed_checks"), ("warn", "warned_checks")):
            assert row[column].split() == _checks(analyzed, status)


def _solid(write_design, design=ALPHA, old=SOLID, new=""):
    text = design.read_text()
    assert old in text
    return write_design(text.replace(old, new, 1), design.name)


def _body_message(run_cli, path) -> str:
    analyzed = json.loads(run_cli("analyze", path, "--json")[1])
    (body,) = [c for c in analyzed["checks"] if c["name"] == "body"]
    assert body["status"] == "fail" and ", the launch margin " in body["message"]
    return body["message"].rstrip(".")


@pytest.mark.parametrize("staged", [False, True])
def test_fly_warns_of_a_plastic_nose_read_solid_as_analyze_fails_it(run_cli, write_design, staged):
    """fly flew the solid-read nose (2.88 cal at rail exit, 343 m) saying nothing where analyze fails it (1.52 cal
    with its wall): it warns now in analyze's words, a staged design's with each upper configuration's margin."""
    path = _solid(write_design, *((TWO_STAGE, "thickness = 1.5\nmaterial", "material") if staged else ()))
    said = _body_message(run_cli, path)
    code, out, err = run_cli("fly", path)
    assert code == 0, err
    assert f"  warning: {said} (analyze: no-go); this flight is of it read solid" in out
    if staged:
        assert "; in stage 1 after separation it lies " in said
    if not staged:   # (a staged flight's --json has no warnings of its own)
        flight = json.loads(run_cli("fly", path, "--json")[1])["flight"]
        assert any(w.startswith(said) for w in flight["warnings"])


def test_pivot_warns_of_a_plastic_nose_read_solid(run_cli, write_design):
    """pivot gave the solid-read nose's crosswind (26.3 m/s) in silence: the test is at that CG, so it warns."""
    path = _solid(write_design)
    said = _body_message(run_cli, path)
    code, out, err = run_cli("pivot", path)
    assert code == 0, err
    assert f"  warning: {said} (analyze: no-go); this test is of it read solid" in out
    assert json.loads(run_cli("pivot", path, "--json")[1])["warnings"] == [
        f"{said} (analyze: no-go); this test is of it read solid"]
    assert json.loads(run_cli("pivot", ALPHA, "--json")[1])["warnings"] == []   # (its nose has its wall)


def _ready_and_margin(run_cli, path) -> tuple:
    code, out, err = run_cli("analyze", path, "--json")
    assert code == 0, err
    a = json.loads(out)
    return a["ready"], round(a["launch"]["margin_cal"], 2), [c["name"] for c in a["checks"] if c["status"] == "fail"]


def test_an_orks_filled_nose_and_its_export_give_one_verdict(run_cli, tmp_path):
    """OpenRocket's filled polystyrene nose (meant solid) read GO, 3.91 cal; its export wrote a density and no wall,
    which the design reader takes for a wall left out: NO-GO (body, 27.6 g solid). The export now says
    ``solid = true`` (meant so), which the design reader reads as solid with no shell check: one verdict."""
    ork = edited(tmp_path, SIMPLE, ("<thickness>0.002</thickness>\n            <shape>ogive",
                                    "<thickness>0.002</thickness>\n            <filled>true</filled>\n"
                                    "            <shape>ogive"))
    back = tmp_path / "back.toml"
    assert run_cli("export", ork, "-o", back)[0] == 0
    nose = back.read_text().split("[[component]]")[1]
    assert "solid = true" in nose and "thickness" not in nose
    assert _ready_and_margin(run_cli, back) == _ready_and_margin(run_cli, ork) == ("go", 3.91, [])
    # as typed in a design: solid and meant so, as a wall left out is not
    solid = (EXAMPLES / "alpha.toml").read_text().replace(SOLID, "", 1)
    (tmp_path / "left_out.toml").write_text(solid)
    (tmp_path / "meant.toml").write_text(solid.replace('kind = "nose"', 'kind = "nose"\nsolid = true', 1))
    left_out, meant = (_ready_and_margin(run_cli, tmp_path / n) for n in ("left_out.toml", "meant.toml"))
    assert left_out[0] == "no-go" and "body" in left_out[2] and meant[1] == left_out[1] and "body" not in meant[2]


@pytest.mark.parametrize("extra, field, said", [
    ("solid = true\nthickness = 1.5", "solid", "not both"),
    ("solid = 1", "solid", "expected true or false"),
    ("solid = false", "thickness", "solid = false says the part is hollow"),
])
def test_a_solid_marker_at_odds_with_the_part_is_refused(run_cli, tmp_path, extra, field, said):
    text = (EXAMPLES / "alpha.toml").read_text().replace(SOLID, "", 1).replace('kind = "nose"',
                                                                                f'kind = "nose"\n{extra}', 1)
    (tmp_path / "d.toml").write_text(text)
    code, out, err = run_cli("analyze", tmp_path / "d.toml")
    assert code == 2 and f"component[0].{field}" in err and said in err, err


@pytest.mark.parametrize("written, density", [("polystyrene foam", 20.0), ("expanded polystyrene", 20.0),
                                              ("EPS", 20.0), ("XPS", 32.0), ("blue foam", 32.0)])
def test_a_foam_nose_is_foam_never_the_solid_plastic(run_cli, write_design, written, density):
    """"polystyrene foam" and "expanded polystyrene" were refused with "did you mean 'polystyrene'?" (1,050 kg/m³),
    and taking the advice made a foam nose the solid-plastic NO-GO: each is now OpenRocket's EPS or XPS foam."""
    path = _solid(write_design, new="")
    path.write_text(path.read_text().replace('material = "polystyrene" #', f'material = "{written}" #', 1))
    code, out, err = run_cli("analyze", path, "--json")
    assert code == 0, err
    a = json.loads(out)
    nose = next(c for c in a["components"] if c["name"] == "nose")
    volume = nose["mass"] / density
    assert volume == pytest.approx(next(c for c in json.loads(run_cli("analyze", _solid(write_design), "--json")[1])
                                        ["components"] if c["name"] == "nose")["mass"] / 1050.0)
    assert "body" not in [c["name"] for c in a["checks"] if c["status"] != "pass"]


@pytest.mark.parametrize("written, hint", [
    ("pvc foam", "(which foam? the table has styrofoam, depron, expanded polystyrene, extruded polystyrene)"),
    ("pla foam", "(which foam? the table has styrofoam, depron, expanded polystyrene, extruded polystyrene)"),
    ("carbon steel", "(did you mean 'steel'?)"),                  # was 'carbon fiber': a metal read as a composite
    ("aluminium honeycomb", "(the table has no honeycomb)"),      # was 'aluminium': solid metal for a honeycomb
    ("wood filament", "(which filament? the table has pla, abs, petg, nylon)"),   # was 'plywood'
    ("balsa wod", "(did you mean 'balsa'?)"),                     # (a misspelling's nearest name, as before)
])
def test_no_suggestion_drops_a_word_that_changes_the_material(run_cli, write_design, written, hint):
    """The nearest name is the nearest of the kind a word of the name says: a foam of a plastic is a foam, never the
    solid plastic ("pvc foam" was "did you mean 'pvc'?", 1,390 kg/m³)."""
    path = _solid(write_design, new="")
    path.write_text(path.read_text().replace('material = "polystyrene" #', f'material = "{written}" #', 1))
    code, out, err = run_cli("analyze", path)
    assert code == 2 and f"component[0].material: unknown material '{written}' {hint}; or give density" in err, err
