"""Findings of the studies tester: the API's arguments (config as a number, to_json, analyze's options), the local
cluster's size, the JSON's reasons for an incomplete verdict."""
from __future__ import annotations

import pytest

import windtunnel
from windtunnel.errors import InputError

from conftest import ROOT

ORK = ROOT / "tests" / "data" / "ork"
SIMPLE = ORK / "a-simple-model-rocket.ork"
TWO_STAGE = ORK / "two-stage-high-power-rocket.ork"


def test_config_is_a_number_as_on_the_command_line_or_a_name():
    """config=2 was an AttributeError ('int' object has no attribute 'strip'); config='2' worked."""
    assert windtunnel.load(SIMPLE, config=2).motor.motor.designation == "B4" == \
        windtunnel.load(SIMPLE, config="2").motor.motor.designation
    two = windtunnel.analyze(windtunnel.load(TWO_STAGE, config=2))
    assert two.rocket.motor.motor.designation == "I357T"
    for wrong in (2.0, True, [2]):
        with pytest.raises(InputError) as caught:
            windtunnel.load(SIMPLE, config=wrong)
        assert caught.value.field == "config" and f"its number from 1 or its name, not {wrong!r}" in str(caught.value)


def test_local_workers_are_no_more_than_the_tasks_and_more_than_the_cores_is_said(monkeypatch, capsys):
    """--workers 100 on 4 flights started 100 worker processes on 2 cores (34 Dask warnings, never finished)."""
    from windtunnel.studies import engine

    started = []

    class Started(Exception):
        pass

    def local(size):
        started.append(size)
        raise Started

    monkeypatch.setattr(engine, "cores", lambda: 2)
    monkeypatch.setattr(engine, "_local", local)
    with pytest.raises(Started):
        engine.run(lambda chunk: chunk, lambda chunk: (chunk,), list(range(4)), workers=100)
    assert started == [4]
    assert capsys.readouterr().err == ("windtunnel: warning: --workers 100 is more than this machine's 2 cores; "
                                       "4 worker processes used (one per task at most)\n")
    with pytest.raises(Started):
        engine.run(lambda chunk: chunk, lambda chunk: (chunk,), list(range(40)), workers=2)
    assert started[-1] == 2 and capsys.readouterr().err == ""   # as many as the cores: nothing to say


@pytest.mark.parametrize("call, named, said", [
    (lambda r: windtunnel.analyze(r, bogus=1), "bogus", "not an option of windtunnel.analyze (it takes design, mach,"),
    (lambda r: windtunnel.assess(r, bogus=1), "bogus", "not an option of windtunnel.assess (it takes design, launch,"),
    (lambda r: windtunnel.pivot(r, bogus=1), "bogus", "is not an option of windtunnel.pivot (it takes design, alpha,"),
    (lambda r: windtunnel.export(r, "x.stl", bogus=1), "bogus", "is not an option of windtunnel.export"),
    (lambda r: windtunnel.to_json(r), "result", "expected a windtunnel result (what analyze, assess, fly, pivot, demo "
                                                "or worksheet returns), got an object of type Rocket"),
    (lambda r: windtunnel.to_json(5), "result", "got an object of type int")])
def test_every_function_names_a_wrong_argument_as_load_and_fly_do(call, named, said):
    """analyze(r, bogus=1) was Python's TypeError, to_json(rocket) a bare AttributeError ('Rocket' … 'to_dict')."""
    with pytest.raises(InputError) as caught:
        call(windtunnel.load(ROOT / "examples" / "alpha.toml"))
    assert caught.value.field == named and said in caught.value.message


def test_the_launch_conditions_the_readme_builds_are_windtunnels_own():
    from windtunnel.flight.atmosphere import Atmosphere
    from windtunnel.flight.rail import Launch
    from windtunnel.flight.wind import Wind
    assert (windtunnel.Launch, windtunnel.Wind, windtunnel.Atmosphere) == (Launch, Wind, Atmosphere)
    assert {"Launch", "Wind", "Atmosphere"} <= set(dir(windtunnel))
    rocket = windtunnel.load(ROOT / "examples" / "alpha.toml")
    calm, windy = (windtunnel.fly(rocket, launch=windtunnel.Launch(wind=windtunnel.Wind(speed=s))) for s in (0, 5))
    assert windy.apogee.altitude < calm.apogee.altitude   # a headwind-tilted flight climbs less


def test_the_json_says_why_it_is_not_ready_as_the_batch_row_does(run_cli):
    """A mesh with no motor gave "ready": "incomplete" beside "incomplete": [] (that list is the model's gaps):
    no word of why, where the batch row said "No motor in the design…"."""
    import json
    mesh = ROOT / "meshes" / "alpha.stl"
    code, out, err = run_cli("analyze", mesh, "--material", "PLA", "--json")
    assert code == 0, err
    document = json.loads(out)
    assert document["ready"] == "incomplete" and document["incomplete"] == []
    assert document["ready_reason"].startswith("No motor in the design: the rail exit, thrust-to-weight and recovery")
    code, out, err = run_cli("batch", mesh, "--material", "PLA", "--json")
    assert json.loads(out)["rows"][0]["incomplete"] == document["ready_reason"]
    code, out, err = run_cli("analyze", ROOT / "examples" / "alpha.toml", "--json")
    assert json.loads(out)["ready_reason"] == "Every check passes."


def test_assess_takes_analyzes_required_margin_mach_and_wind_limit(run_cli):
    """assess(rocket, min_margin=1.5) was refused ("not an option of windtunnel.assess"): the API could not require
    the margin analyze --min-margin requires."""
    import json
    code, out, err = run_cli("analyze", ROOT / "examples" / "alpha.toml", "--min-margin", "1.7", "--mach", "0.2",
                             "--wind-limit", "3 m/s", "--json")
    assert code == 0, err
    said = json.loads(out)
    checked = windtunnel.assess(ROOT / "examples" / "alpha.toml", min_margin=1.7, mach=0.2, wind_limit=3.0)
    assert checked.ready == said["ready"] == "no-go"
    assert [c.name for c in checked.checks if c.status == "fail"] == \
        [c["name"] for c in said["checks"] if c["status"] == "fail"]
    assert windtunnel.assess(ROOT / "examples" / "alpha.toml").ready == "go"
    with pytest.raises(InputError) as caught:
        windtunnel.assess(ROOT / "examples" / "alpha.toml", min_margin=2.0, max_margin=1.5)
    assert caught.value.field == "max_margin" and "must be larger than min_margin" in str(caught.value)


def test_a_vary_refuses_nan_and_a_grid_over_the_cap_says_its_count_in_digits(run_cli):
    """'fins[0].span=nan,40' swept a row that failed under a column without its unit; a grid of 10⁹ variants was
    said as "1e+09 is outside 1–1,000,000"."""
    alpha = ROOT / "examples" / "alpha.toml"
    code, out, err = run_cli("sweep", alpha, "--vary", "fins[0].span=nan,40", "--workers", "1")
    assert code == 2 and out == "" and "'nan' is not a finite number" in err and len(err.strip().splitlines()) == 1
    code, _, err = run_cli("sweep", alpha, *(a for f in ("span", "tip_chord", "root_chord")
                                             for a in ("--vary", f"fins[0].{f}=20 mm:60 mm:1000")))
    assert code == 2 and "1,000,000,000 is outside 1–1,000,000" in err
