"""A multi-stage rocket is only as stable as its least stable flight configuration: a stack stable on the pad
whose sustainer flies on unstable after separation is no-go, in analyze, report, batch and sweep alike."""
from __future__ import annotations

import json

import pytest

from conftest import EXAMPLES

TWO_STAGE = EXAMPLES / "two_stage.toml"


@pytest.fixture(scope="module")
def stubby(tmp_path_factory):
    """The two-stage example with the sustainer's fins cut to 14 mm span: the stack stays stable (the
    booster's fins are aft), the sustainer alone does not."""
    text = TWO_STAGE.read_text()
    first = text.index("[[stage.fins]]")
    span = text.index("span = 42", first)
    path = tmp_path_factory.mktemp("stubby") / "stubby.toml"
    path.write_text(text[:span] + "span = 14" + text[span + len("span = 42"):])
    return path


def test_an_unstable_sustainer_makes_the_stack_no_go(run_cli, stubby):
    code, out, err = run_cli("analyze", stubby, "--json")
    assert code == 0, err
    data = json.loads(out)
    stack, sustainer = data["configurations"]
    assert stack["verdict"] == "stable" and stack["launch_margin_cal"] > 2     # the stack on its own
    assert sustainer["configuration"] == "stage 1 after separation" and sustainer["launch_margin_cal"] < 0
    check = {c["name"]: c for c in data["checks"]}["margin_stage_1"]
    expected = min(sustainer["launch_margin_cal"], sustainer["burnout_margin_cal"])
    assert check["status"] == "fail" and check["value"] == pytest.approx(expected)
    assert data["verdict"] == "unstable" and data["ready"] == "no-go" and "stage 1" in data["reason"]
    assert run_cli("analyze", stubby, "--check")[0] == 1


def test_a_sound_two_stage_rocket_passes_every_configuration(run_cli):
    data = json.loads(run_cli("analyze", TWO_STAGE, "--json")[1])
    check = {c["name"]: c for c in data["checks"]}["margin_stage_1"]
    assert check["status"] == "pass" and data["ready"] == "go" and data["verdict"] == "stable"


def test_batch_and_sweep_weigh_the_upper_stages_too(run_cli, stubby, tmp_path):
    rows = json.loads(run_cli("batch", stubby, TWO_STAGE, "--workers", "1", "--json")[1])["rows"]
    analyzed = json.loads(run_cli("analyze", stubby, "--json")[1])
    assert rows[0]["verdict"] == "unstable" and rows[0]["min_margin_cal"] == pytest.approx(
        min(analyzed["configurations"][1]["launch_margin_cal"], analyzed["configurations"][1]["burnout_margin_cal"]))
    assert rows[1]["verdict"] == "stable"
    code, out, err = run_cli("sweep", TWO_STAGE, "--vary", "stage[0].fins[0].span=14 mm:42 mm:2", "--workers", "1",
                             "--json")
    assert code == 0, err
    small, full = json.loads(out)["rows"]
    assert small["verdict"] == "unstable" and small["min_margin_cal"] == pytest.approx(rows[0]["min_margin_cal"])
    assert full["verdict"] == rows[1]["verdict"]


def test_the_last_stage_is_judged_at_its_own_max_mach_too():
    """With the staged flight, the sustainer's configuration is checked where its own burn is fastest (the CP at
    that Mach): a margin that only fails there (here a stand-in flight point at −0.5 cal) makes it no-go."""
    import dataclasses
    from types import SimpleNamespace

    from windtunnel import configurations, load
    from windtunnel.checks.stages import with_configurations
    from windtunnel.flight.max_mach import FlightPoint
    from windtunnel.studies.assess import assess

    full = assess(load(TWO_STAGE))
    analyse = configurations.static(0.3, 1.0, 3.0)
    configs = configurations.each(2, lambda k: load(TWO_STAGE, stage=k), analyse, full=full)
    fast = FlightPoint("max Mach", 1.8, 1.6, 540.0, 300.0, 2e5, 0.20, 0.1876, -0.5)
    staged = SimpleNamespace(flight=SimpleNamespace(at_max_mach=fast, at_max_q=dataclasses.replace(fast, what="max q")),
                             offset=0.0)
    judged, _ = with_configurations(dataclasses.replace(full, extras={**full.extras, "staged_flight": staged}), configs)
    check = {c.name: c for c in judged.checks}["margin_stage_1"]
    assert check.status == "fail" and check.number == -0.5 \
        and "at max Mach and max q of its own burn (Mach 1.60) is -0.50 cal" in check.message, check.message
    assert judged.ready == "no-go" and judged.verdict == "unstable"
    # without the staged flight only the static margins count, and they pass
    plain, _ = with_configurations(full, configs)
    assert {c.name: c for c in plain.checks}["margin_stage_1"].status == "pass"


@pytest.mark.parametrize("design", ["two_stage", "stubby"])
def test_a_studys_upper_configurations_judged_on_their_margins_alone_judge_alike(design, stubby):
    """A study's row reads only the margins and verdict of each upper configuration (``with_upper_stages``: its
    analyses ``margins_only``, no CP against α): the stack judged with them is the one judged with the whole
    analyses, check for check, and the sustainer's own margins are the same numbers."""
    from windtunnel import configurations, load
    from windtunnel.analysis import analyze
    from windtunnel.checks.stages import with_configurations
    from windtunnel.studies.assess import assess, with_upper_stages

    path = TWO_STAGE if design == "two_stage" else stubby
    full = assess(load(path))
    whole = with_configurations(full, configurations.each(2, lambda k: load(path, stage=k),
                                                          configurations.static(0.3, 1.0, 3.0), full=full))[0]
    lean = with_upper_stages(full, 2, lambda k: load(path, stage=k))
    assert (lean.verdict, lean.reason, lean.ready) == (whole.verdict, whole.reason, whole.ready)
    assert lean.checks == whole.checks
    sustainer = load(path, stage=1)
    a, b = analyze(sustainer), analyze(sustainer, margins_only=True)
    assert (b.launch_margin, b.burnout_margin, b.verdict, b.reason) == (a.launch_margin, a.burnout_margin, a.verdict,
                                                                        a.reason)
    assert a.envelope is not None and "cp_high_alpha" in a.extras
    assert b.envelope is None and "cp_high_alpha" not in b.extras
