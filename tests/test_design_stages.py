"""Multi-stage design files (``[[stage]]``, inputs/design_stages.py): the same staged flight as the .ork path
for the same rocket, the physics of the hand-over, and one clear line for each mistake."""
import json
import math
from pathlib import Path

import pytest

from windtunnel.design_writer import to_toml_staged
from windtunnel.flight import drag as drag_mod
from windtunnel.flight.staging import fly_staged
from windtunnel.flight.trajectory import Launch, fly
from windtunnel.flight.vehicle import Vehicle, structure_mass
from windtunnel.inputs import design_stages
from windtunnel.inputs.ork.load import configurations, stack, stages
from windtunnel.inputs.ork.load import load as ork_load

TWO_STAGE = Path(__file__).parent / "data" / "ork" / "two-stage-high-power-rocket.ork"
EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "two_stage.toml"


@pytest.mark.parametrize("number", [1, 2])   # H148R → H148R and I357T → I59WN
def test_a_staged_design_file_flies_as_the_ork_it_was_written_from(tmp_path, number):
    """The .ork's stages written as [[stage]] groups (export) and read back: the staged apogee within 1 % of
    the .ork's own staged flight (the .ork is flown to 675 m / 1375 m by OpenRocket, test_staging.py)."""
    config = str(number)
    path = tmp_path / "two_stage.toml"
    path.write_text(to_toml_staged(ork_load(TWO_STAGE, config=config), *stages(TWO_STAGE, config)), "utf-8")
    launch = Launch(rail_length=1.0)
    from_ork = fly_staged(*stack(TWO_STAGE, config), launch, drag_mod.build)
    from_toml = fly_staged(*design_stages.stack(path), launch, drag_mod.build)
    assert from_toml.apogee == pytest.approx(from_ork.apogee, rel=0.01)
    assert from_toml.motors == from_ork.motors
    # the same stack: mass and CG of every configuration as the .ork mapper gives them
    for a, b in zip(design_stages.stack(path)[0], stack(TWO_STAGE, config)[0]):
        va = Vehicle(a, drag_mod.build(a), launch.atmosphere, structure_mass(a))
        vb = Vehicle(b, drag_mod.build(b), launch.atmosphere, structure_mass(b))
        assert va.launch_mass == pytest.approx(vb.launch_mass, rel=1e-6)
    assert len(configurations(TWO_STAGE)) >= 2


def test_the_cli_export_writes_stages(tmp_path, run_cli):
    out = tmp_path / "x.toml"
    code, _, err = run_cli("export", TWO_STAGE, "-o", out)
    assert code == 0, err
    assert design_stages.count(out) == 2
    code, text, err = run_cli("fly", out, "--json")
    assert code == 0, err
    assert json.loads(text)["flight"]["apogee_altitude"] == pytest.approx(675, rel=0.05)   # OpenRocket's stored run


def test_the_sustainer_climbs_above_the_stack_on_the_booster_alone():
    """Physics: staging adds the sustainer's burn, so its apogee beats the whole stack flown on the booster
    motor only (the sustainer's motor a dead mass, nothing deployed)."""
    phases, parts, events = design_stages.stack(EXAMPLE)
    launch = Launch(rail_length=1.0)
    staged = fly_staged(phases, parts, events, launch, drag_mod.build)
    booster_only = fly(phases[0], launch, drag=drag_mod.build(phases[0]), eject="none", method="rigid")
    assert staged.apogee > 1.5 * booster_only.apogee.altitude


def test_momentum_is_continuous_at_separation():
    """At separation the stack's mass is the sustainer's plus the spent booster's, and the sustainer's first
    state (position and velocity) is the stack's: the momentum m·v is handed over whole."""
    phases, parts, events = design_stages.stack(EXAMPLE)
    launch = Launch(rail_length=1.0)
    staged = fly_staged(phases, parts, events, launch, drag_mod.build)
    sep, f = staged.phases[0].separation, staged.flight
    t_upper = sep.time - staged.offset                          # on the sustainer's motor clock
    mass = {id(r): Vehicle(r, drag_mod.build(r), launch.atmosphere, structure_mass(r)).mass
            for r in (phases[0], phases[1], parts[0])}
    stack_mass = mass[id(phases[0])](sep.time)
    assert stack_mass == pytest.approx(mass[id(phases[1])](t_upper) + mass[id(parts[0])](sep.time), rel=1e-9)
    i = 0                                                        # the first sample of the sustainer's flight
    assert f.t[i] == pytest.approx(t_upper, abs=1e-9)
    assert f.z[i] == pytest.approx(sep.altitude, abs=1e-6)
    assert math.hypot(f.vx[i], f.vz[i]) == pytest.approx(sep.speed, rel=1e-9)
    booster = staged.dropped[0][1]
    assert booster.z[0] == pytest.approx(sep.altitude, abs=1e-6)


def test_the_example_flies_staged_and_takes_a_motor_per_stage(run_cli):
    code, out, err = run_cli("fly", EXAMPLE, "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["staged"] and [p["motor"] for p in data["flight"]["phases"]] == ["C6"]
    default = data["flight"]["apogee_altitude"]
    code, out, err = run_cli("fly", EXAMPLE, "--json", "--motor", "1=C6-5", "--motor", "2=B6-0")
    assert code == 0, err
    weaker = json.loads(out)["flight"]
    assert weaker["phases"][0]["burnout"]["time"] < 1.0 and weaker["apogee_altitude"] < default   # a B6 burns 0.86 s
    code, out, err = run_cli("fly", EXAMPLE, "--motor", "C6-5")
    assert code == 2 and "give each motor with its stage" in err
    code, out, err = run_cli("fly", EXAMPLE, "--stage", "1", "--json")      # the sustainer alone, not staged
    assert code == 0, err
    alone = json.loads(out)
    assert "staged" not in alone and "stage 1 of 2" in alone["name"]


def test_analyze_and_report_give_each_flight_configuration(tmp_path, run_cli):
    from pypdf import PdfReader
    code, out, err = run_cli("analyze", EXAMPLE, "--json")
    assert code == 0, err
    result = json.loads(out)
    configs = result["configurations"]
    # the recovery checks are the sustainer's, from the staged flight (not the booster's C6-0 charge)
    staged = json.loads(run_cli("fly", EXAMPLE, "--json")[1])["flight"]
    facts = result["flight_facts"]
    assert facts["apogee_altitude"] == pytest.approx(staged["apogee_altitude"], rel=1e-6) and facts["delay"] == 7
    assert facts["landing_time"] == pytest.approx(staged["upper_stage"]["landing"]["time"], rel=1e-6)
    assert [c["stages"] for c in configs] == [2, 1]
    code, out1, err = run_cli("analyze", EXAMPLE, "--stage", "1", "--json")
    assert configs[1]["cp"] == pytest.approx(json.loads(out1)["cp"])
    code, out, err = run_cli("analyze", EXAMPLE, "--motor", "1=C6-5", "--motor", "2=B6-0")
    assert code == 0, err
    assert "B6" in out
    pdf = tmp_path / "r.pdf"
    assert run_cli("report", EXAMPLE, "-o", pdf)[0] == 0
    assert "Flight configuration 2: stage 1 after separation" in PdfReader(pdf).pages[-1].extract_text()


STAGES = """
units = {{ length = "mm", mass = "g" }}
{top}
[[stage]]
{one}
[[stage.component]]
kind = "{first}"
length = 70
diameter = 24
material = "polystyrene"
[[stage.component]]
kind = "body"
length = 200
diameter = 24
thickness = 0.5
material = "cardboard"
[stage.motor]
designation = "C6-7"

[[stage]]
{two}
{booster}
[stage.motor]
designation = "C6-0"
"""
BOOSTER = """[[stage.component]]
kind = "body"
length = 80
diameter = 24
thickness = 0.5
material = "cardboard"
[[stage.fins]]
count = 3
root_chord = 50
tip_chord = 30
span = 50
thickness = 2
material = "balsa"
"""


@pytest.mark.parametrize("change, field, words", [
    (dict(booster=""), "stage 2.component", "each stage needs its own body"),
    (dict(booster=BOOSTER.replace('"body"', '"nose"')), "stage 2.component[0].kind", "only stage 1"),
    (dict(first="body"), "stage 1.component[0].kind", "nose cone"),
    (dict(two="separation_delay = -1"), "stage 2.separation_delay", "≥ 0"),
    (dict(two='separation = "apogee"'), "stage 2.separation", "upper_ignition"),
    (dict(one='separation = "burnout"'), "stage 1.separation", "separates from nothing"),
    (dict(one='ignition = "launch"'), "stage 1.ignition", "cluster"),
    (dict(two='ignition = "burnout"'), "stage 2.ignition", "lights at launch"),
    (dict(one="ignition_delay = 100"), "stage 1.ignition_delay", "staging delay"),
    (dict(two="ignition_delay = 3"), "stage 2.ignition_delay",
     "bottom stage: its motor lights at launch, with no delay"),
    (dict(top='[[component]]\nkind = "nose"\nlength = 1\ndiameter = 1\nmaterial = "balsa"'), "component",
     "inside its [[stage]]"),
    (dict(booster=BOOSTER + "position = 10"), "stage 2.fins[0].position", "ahead of stage 2"),
    (dict(one="colour = 1"), "stage 1.colour", "unknown key"),
    (dict(booster=BOOSTER.replace("length = 80", "length = 60")), "stage 2.motor",
     "the C6 (260–330 mm) reaches 10 mm forward into stage 1's C6 (200–270 mm): two motors cannot share a tube"),
])
def test_a_mistake_is_one_line_naming_the_field(write_design, run_cli, change, field, words):
    values = {**dict(top="", one="", two="", first="nose", booster=BOOSTER), **change}
    path = write_design(STAGES.format(**values))
    code, out, err = run_cli("analyze", path)
    assert code == 2, out
    assert err.count("\n") == 1 and f"{path}: {field}:" in err and words in err, err


def test_a_bottom_stage_ignition_delay_of_0_passes(write_design, run_cli):
    """A delay of 0 says what the bottom stage does anyway (lit at launch); only a nonzero one is refused."""
    path = write_design(STAGES.format(top="", one="", two="ignition_delay = 0", first="nose", booster=BOOSTER))
    code, out, err = run_cli("fly", path)
    assert code == 0 and "ignites at 0.00 s" in out, err


def test_a_motor_given_that_reaches_into_the_one_above_is_refused_as_given(write_design, run_cli):
    """The overlap --motor makes is said of --motor (the design's own motors fit)."""
    path = write_design(STAGES.format(top="", one="", two="", first="nose", booster=BOOSTER))
    code, _, err = run_cli("analyze", path, "--motor", "2=F15-0")
    assert code == 2 and "--motor: the F15 (236–350 mm) reaches 34 mm forward into stage 1's C6" in err, err


def test_stage_numbers_outside_the_design_are_refused(write_design, run_cli):
    path = write_design(STAGES.format(top="", one="", two="", first="nose", booster=BOOSTER))
    code, _, err = run_cli("analyze", path, "--stage", "3")
    assert code == 2 and "--stage" in err and "give 1–2" in err
    code, _, err = run_cli("fly", path, "--motor", "3=C6-5")
    assert code == 2 and "stage 3 is not in the design" in err
    code, _, err = run_cli("analyze", EXAMPLE.parent / "alpha.toml", "--stage", "2")
    assert code == 2 and "one stage" in err
