"""Findings of the tester "stage" (staging and Mach > 1): a rocket unstable on the pad read INCOMPLETE where its margin
in flight is not covered; an upper stage's max-Mach time on its own motor's clock."""
from __future__ import annotations

import pytest

from conftest import EXAMPLES, analyzed


def _short_fins(tmp_path, span=45):
    """examples/supersonic.toml with 250/200 × ``span`` mm fins: AR 2s²/A 0.40, whose supersonic lift is not covered
    (β·AR below 1 at Mach 1.5)."""
    text = (EXAMPLES / "supersonic.toml").read_text(encoding="utf-8")
    short = text.replace("root_chord = 160", "root_chord = 250").replace("tip_chord = 50", "tip_chord = 200") \
        .replace("span = 70", f"span = {span}").replace("sweep = 110", "sweep = 50")
    assert short.count("= 250") == 1 and f"span = {span}" in short
    path = tmp_path / "short_fins.toml"
    path.write_text(short, encoding="utf-8")
    return path


def test_a_rocket_unstable_at_launch_is_unstable_though_its_margin_in_flight_is_not_covered(tmp_path, run_cli):
    """−0.79 cal at launch, flying to Mach 1.51 on fins whose lift there is not covered: the verdict read INCOMPLETE
    ("Cannot assess the margin in flight"). The verdict is the smallest margin's, and the launch's is already in
    the unstable band: an unknown one cannot raise it. Now UNSTABLE, the reason saying what is not assessed, the
    coverage row still there."""
    data, checks = analyzed(run_cli, _short_fins(tmp_path))
    assert data["launch"]["margin_cal"] < 0
    assert data["verdict"] == "unstable", data["reason"]
    assert data["reason"].startswith("The CP is 0.79 calibers ahead of the CG at launch")
    assert "Cannot assess the margin in flight at Mach 1.51" in data["reason"]
    assert data["ready"] == "no-go"
    assert checks["coverage"]["status"] == "fail"
    assert checks["coverage"]["message"].startswith("Cannot assess the margin in flight at Mach 1.51")


def test_a_rocket_stable_at_launch_whose_margin_in_flight_is_not_covered_stays_incomplete(tmp_path, run_cli):
    """The same fins with 900 g of nose weight: 1.78 cal at launch, and its margin at Mach 1.18 not covered: the
    verdict cannot be known (the unknown margin may be the smallest), INCOMPLETE as before."""
    path = _short_fins(tmp_path)
    text = path.read_text(encoding="utf-8").replace("mass = 220", "mass = 900").replace("position = 330",
                                                                                         "position = 150")
    path.write_text(text, encoding="utf-8")
    data, checks = analyzed(run_cli, path)
    assert data["launch"]["margin_cal"] > 1
    assert data["verdict"] == "incomplete" and data["ready"] == "incomplete"
    assert data["reason"].startswith("Cannot assess the margin in flight at Mach 1.18")
    assert checks["coverage"]["status"] == "fail"


def test_the_last_upper_stage_s_max_mach_is_timed_since_launch():
    """The report's upper-stage page said "Margin at max Mach (Mach 2.14, 2.03 s)" of a sustainer lit 2.24 s after
    launch (ss_two_stage.toml): its own motor's clock, where every other staged time is since launch. The point's
    time is now the flight's plus its start (``StagedFlight.offset``): here a stand-in point 1.80 s into a sustainer
    burn that starts 1.86 s after launch is said at 3.66 s."""
    import dataclasses
    from types import SimpleNamespace

    from windtunnel import configurations, load
    from windtunnel.checks.stages import with_configurations
    from windtunnel.flight.max_mach import FlightPoint
    from windtunnel.studies.assess import assess

    design = EXAMPLES / "two_stage.toml"
    full = assess(load(design))
    configs = configurations.each(2, lambda k: load(design, stage=k), configurations.static(0.3, 1.0, 3.0), full=full)
    fast = FlightPoint("max Mach", 1.8, 0.42, 140.0, 300.0, 1.2e4, 0.20, 0.2608, 2.6)
    flight = SimpleNamespace(at_max_mach=fast, at_max_q=dataclasses.replace(fast, what="max q"))
    staged = SimpleNamespace(flight=flight, offset=1.86)
    _, judged = with_configurations(dataclasses.replace(full, extras={**full.extras, "staged_flight": staged}),
                                    configs)
    last = judged[-1][1]
    assert last.extras["max_mach"]["time"] == pytest.approx(3.66)
    lines = [line for line in last.extras["summary_lines"] if line.startswith("margin at max Mach")]
    assert lines and lines[0].startswith("margin at max Mach and max q (Mach 0.42, 3.66 s): 2.60 cal"), lines


def test_a_staged_mach_sweep_says_it_is_the_full_stack_s(run_cli):
    """analyze --mach-sweep of a staged design swept the stack alone (ss_two_stage.toml's K1100T stack flies to
    Mach 1.19, its sustainer to 2.14) under a heading that did not say whose: it now names the full stack and the
    upper stage's own sweep; one stage alone (--stage 1) is swept under the plain heading."""
    design = EXAMPLES / "two_stage.toml"
    code, out, err = run_cli("analyze", design, "--mach-sweep")
    assert code == 0, err
    assert ("CNα and CP against Mach, the full stack's (stages 1…K alone after separation: --stage K --mach-sweep) "
            "(the fins'") in out
    code, out, err = run_cli("analyze", design, "--stage", "1", "--mach-sweep")
    assert code == 0 and "  CNα and CP against Mach (the fins' lift slope" in out and "full stack" not in out


def test_a_measured_stack_cg_says_the_upper_stage_s_margin_is_its_parts(run_cli):
    """--cg measures the stack's launch CG alone; each upper stage's margin stays its parts'. two_stage.toml at
    --cg "292 mm", 21.1 mm aft of where its parts put the stack: margin_stage_1 passed at 1.78 cal with no word, on
    parts the measurement shows off. Were the sustainer's own as far off (21.1 / 24.8 cal), it would be 0.92 cal:
    now a warning that says so and how to measure it (--stage 1 --cg); a measured CG forward of the parts' still
    passes, saying whose CG it is."""
    design = EXAMPLES / "two_stage.toml"
    _, checks = analyzed(run_cli, design, "--cg", "292 mm")
    stage = checks["margin_stage_1"]
    assert stage["status"] == "warn", stage["message"]
    assert ("The stack balances 21.1 mm aft of where its parts put it (--cg), and this margin is its parts': were "
            "those of stage 1 as far off, it would be 0.92 cal, below the 1 cal required: balance stage 1 alone, "
            "ready to fly, and give it with --stage 1 --cg.") in stage["message"]
    _, checks = analyzed(run_cli, design, "--cg", "250 mm")
    stage = checks["margin_stage_1"]
    assert stage["status"] == "pass" and "Its CG is its parts' (--cg measures the stack's alone)" in stage["message"]
    _, checks = analyzed(run_cli, design)
    assert checks["margin_stage_1"]["status"] == "pass" and "--cg" not in checks["margin_stage_1"]["message"]
