"""Findings of recheck15 (fixer rc15a): the checks of a design's build reach every dispersion sample; fly and
pivot say a plastic part read solid; an .ork's filled part and its export agree; foam names are foam."""
from __future__ import annotations

import json

import pytest

from conftest import EXAMPLES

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
