"""A spent booster's lines in fly, analyze and report say how it comes down and what matters for safety, and
give no stability verdict (a spent booster tumbles, or falls under its own recovery)."""
import json
from pathlib import Path

import pytest

from windtunnel import analyze
from windtunnel.inputs import design_stages

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "two_stage.toml"
NOISE = ("delay 0", "margin at max", "UNSTABLE", "before apogee (ideal", "no [recovery]", "is a booster")


def _booster_lines(out: str) -> list[str]:
    return [ln for ln in out.splitlines() if "booster" in ln.lower()]


def test_the_spent_booster_says_only_how_it_comes_down(run_cli):
    code, out, err = run_cli("fly", EXAMPLE)
    assert code == 0, err
    lines = _booster_lines(out)
    assert lines and not [ln for ln in lines for word in NOISE if word in ln], lines
    # the example's booster alone is unstable (Barrowman, independent of the flight): it tumbles
    _, parts, _ = design_stages.stack(EXAMPLE)
    assert analyze(parts[0]).burnout_margin.calibers < 0
    assert "no recovery device: unstable on its own, it tumbles down" in out
    booster = json.loads(run_cli("fly", EXAMPLE, "--json")[1])["flight"]["dropped"][0]
    # tumbling, it lands at its tumbling sink rate: no longer the nose-first fall's upper bound
    assert booster["descent"] == "tumbles"
    assert f"landing {booster['landing']['time']:.2f} s at {booster['descent_rate']:.1f} m/s (tumbling drag" in out
    assert "at up to" not in out and "nose-first fall" not in out
    assert f"coasts up to {booster['apogee']['altitude']:.0f} m at most" in out


def test_a_warning_that_matters_is_kept(write_design, run_cli):
    """A streamer on the C6-0 booster opens at its burnout (the separation), at 86 m/s: that is said."""
    text = EXAMPLE.read_text() + '\n[stage.recovery]\nkind = "streamer"\nlength = 600\nwidth = 50\ncd = 0.6\n'
    path = write_design(text, "streamer.toml")
    code, out, err = run_cli("fly", path)
    assert code == 0, err
    booster = json.loads(run_cli("fly", path, "--json")[1])["flight"]["dropped"][0]
    speed = booster["ejection"]["speed"]
    assert speed > 25
    assert f"the spent booster: its recovery deploys at {speed:.0f} m/s" in out
    assert f"under its recovery from {booster['ejection']['time']:.2f} s" in out


@pytest.mark.parametrize("command", ["analyze", "report"])
def test_analyze_and_report_name_the_spent_booster_without_its_noise(command, tmp_path, run_cli):
    if command == "analyze":
        code, out, err = run_cli("analyze", EXAMPLE)
        text = out
    else:
        import pypdf
        pdf = tmp_path / "r.pdf"
        code, out, err = run_cli("report", EXAMPLE, "-o", pdf)
        text = pypdf.PdfReader(pdf).pages[0].extract_text().replace("\n", " ")
    assert code == 0, err
    assert "delay 0 s" not in text                  # the booster's charge lights the sustainer: no delay to judge
    assert "staged C6-0 → C6-7" in text and "tumbles down" in text
    # analyze says how high it coasts; both give its check (the report's page 1 has room for the check alone)
    assert ("spent booster coasts up to" in text) == (command == "analyze")
    assert "The spent booster has no recovery device and tumbles down" in text


def test_a_low_rail_exit_of_the_stack_is_a_note(run_cli):
    code, out, err = run_cli("fly", EXAMPLE, "--rail", "0.3 m")
    assert code == 0, err
    assert "(15 m/s guideline: LOW)" in out and "warning: rail-exit speed" in out


def test_a_booster_stable_on_its_own_without_recovery_is_a_warning(write_design, run_cli):
    """Ballast at its fore end makes the booster stable alone (Barrowman): with no recovery it comes down nose
    first, a hazard the notes name."""
    text = EXAMPLE.read_text().replace(
        "[[stage.fins]]\ncount = 3\nroot_chord = 60",
        '[[stage.mass]]\nname = "ballast"\nmass = 60\nposition = 325\n\n[[stage.fins]]\ncount = 3\nroot_chord = 60')
    path = write_design(text, "ballast.toml")
    _, parts, _ = design_stages.stack(path)
    assert analyze(parts[0]).burnout_margin.calibers > 0
    code, out, err = run_cli("fly", path)
    assert code == 0, err
    booster = json.loads(run_cli("fly", path, "--json")[1])["flight"]["dropped"][0]
    assert "stable on its own, it falls nose first" in out
    assert (f"warning: the spent booster: stable on its own with no recovery device: it can come down nose first at "
            f"{booster['landing']['speed']:.0f} m/s") in out


def _spent_check(run_cli, path):
    code, out, err = run_cli("analyze", path, "--json")
    assert code == 0, err
    data = json.loads(out)
    return next(c for c in data["checks"] if c["name"] == "spent_stage_2"), data["ready"]


def test_the_spent_booster_is_checked_for_how_it_lands(write_design, run_cli):
    """Tumbling with no device: warn when it lands faster than the landing check's 6 m/s (the example's
    booster, 6.8 m/s), info when larger fins slow it below; warn when its streamer opens at the separation's
    86 m/s; fail when it is stable alone with no device (the go / no-go follows)."""
    check, ready = _spent_check(run_cli, EXAMPLE)
    assert check["status"] == "warn" and check["value"] > check["limit"] == 6 and ready == "go"
    finned = write_design(EXAMPLE.read_text().replace("span = 50", "span = 90"), "finned.toml")
    check, ready = _spent_check(run_cli, finned)
    assert check["status"] == "info" and check["value"] < check["limit"] and ready == "go"
    streamer = write_design(EXAMPLE.read_text() + '\n[stage.recovery]\nkind = "streamer"\nlength = 600\n'
                            'width = 50\ncd = 0.6\n', "streamer.toml")
    check, _ = _spent_check(run_cli, streamer)
    opens = json.loads(run_cli("fly", streamer, "--json")[1])["flight"]["dropped"][0]["ejection"]["speed"]
    assert check["status"] == "warn" and check["value"] == pytest.approx(opens, rel=1e-6) and check["limit"] == 25
    ballast = write_design(EXAMPLE.read_text().replace(
        "[[stage.fins]]\ncount = 3\nroot_chord = 60",
        '[[stage.mass]]\nname = "ballast"\nmass = 60\nposition = 325\n\n[[stage.fins]]\ncount = 3\nroot_chord = 60'),
        "ballast.toml")
    check, ready = _spent_check(run_cli, ballast)
    assert check["status"] == "fail" and ready == "no-go"


HIGH_POWER = """
name = "Two-stage H"
units = { length = "mm", mass = "g" }
[[stage]]
name = "sustainer"
[[stage.component]]
kind = "nose"
shape = "ogive"
length = 150
diameter = 30
thickness = 1.5
material = "fibreglass"
[[stage.component]]
kind = "body"
length = 450
diameter = 30
thickness = 0.5
material = "fibreglass"
[[stage.fins]]
count = 3
root_chord = 90
tip_chord = 40
span = 45
sweep = 55
thickness = 2.5
material = "fibreglass"
[stage.motor]
designation = "H268R-14"
[stage.recovery]
kind = "parachute"
diameter = 600
[[stage]]
name = "booster"
[[stage.component]]
kind = "body"
length = 400
diameter = 30
thickness = 0.5
material = "fibreglass"
[[stage.fins]]
count = 3
root_chord = 110
tip_chord = 50
span = 60
sweep = 60
thickness = 2.5
material = "fibreglass"
[stage.motor]
designation = "H250G-0"   # (AeroTech makes it with 0 s: its .rse; the H268R only 10, 14 or P)
[stage.recovery]
kind = "streamer"
length = 1000
"""


@pytest.mark.parametrize("recovery, value, limit, words", [
    # its streamer opens at separation, near Mach 0.8: a high-power rocket's opening no-go, as its own
    ("width = 100", 250, 25, "a high-power rocket's canopy opening above 30 m/s"),
    # a narrow one at its apogee: it lands past the landing no-go, as the rocket's own descent_rate
    ('width = 20\ndeploy = "apogee"', 20, 6, "more than twice the 6 m/s that damages a model"),
])
def test_a_spent_high_power_booster_is_held_to_the_rocket_s_own_no_go(write_design, run_cli, recovery, value, limit,
                                                                       words):
    check, ready = _spent_check(run_cli, write_design(HIGH_POWER + recovery + "\n"))
    assert check["status"] == "fail" and ready == "no-go", check
    assert check["value"] > value and check["limit"] == limit and words in check["message"]


def test_fin_flutter_is_judged_where_the_staged_flight_is_fastest(write_design, run_cli):
    """The sustainer's burn (about Mach 2), not the stack's boost (Mach 0.9): the stack's max Mach was judged."""
    data = json.loads(run_cli("analyze", write_design(HIGH_POWER + "width = 100\n"), "--json")[1])
    flutter = [c for c in data["checks"] if c["name"] == "fin_flutter"]
    assert data["at_max_mach"]["mach"] < 1.0   # the stack's boost
    assert len(flutter) == 1 and flutter[0]["value"] > 1.5 and flutter[0]["value"] == data["flight_facts"]["max_mach"]
    assert f"At Mach {flutter[0]['value']:.2f}" in flutter[0]["message"]


def test_a_spent_stage_flown_for_the_checks_alone_lands_as_its_whole_flight(monkeypatch):
    """A sweep's staged flight (``checks_only``) flies each spent stage for its landing alone: the events and the
    landing figures of its whole flight, without its dynamics and C_D table; one faster than ``QUIET_MACH``
    (where they can raise) keeps them."""
    from windtunnel.flight import drag, staging, trajectory
    from windtunnel.flight.rail import Launch
    from windtunnel.flight.rigid import drive

    def flown(checks_only: bool):
        return drive(staging.fly_staged_steps(*design_stages.stack(EXAMPLE), Launch(), drag.build,
                                              checks_only=checks_only))
    whole, lean = flown(False), flown(True)
    (_, full, _), (_, part, _) = whole.dropped[0], lean.dropped[0]
    assert full.dynamics is not None and full.cd_table and part.dynamics is None and part.cd_table == ()
    for name in ("burnout", "apogee", "ejection", "landing"):
        assert getattr(part, name) == getattr(full, name)
    assert (part.descent_rate, part.deployment_speed, part.max_mach) == (full.descent_rate, full.deployment_speed,
                                                                         full.max_mach)
    assert lean.descents == whole.descents and lean.flight.summary()["apogee"] == whole.flight.summary()["apogee"]
    monkeypatch.setattr(trajectory, "QUIET_MACH", 0.0)
    (_, fast, _) = flown(True).dropped[0]
    assert fast.dynamics == full.dynamics and fast.cd_table == full.cd_table


def test_the_last_upper_stage_flown_for_the_checks_alone_keeps_what_they_read(monkeypatch):
    """A sweep's staged flight (``checks_only``) flies its last upper stage for the checks: the same samples,
    events, max-Mach and max-q points and dynamics (its tumbled, its wind), without its C_D table and with its
    first stability figure alone; one faster than ``QUIET_MACH`` (where the rest can raise) keeps them all."""
    import dataclasses

    import numpy as np

    from windtunnel.flight import drag, staging, trajectory
    from windtunnel.flight.rail import Launch
    from windtunnel.flight.rigid import drive

    def flown(checks_only: bool):
        return drive(staging.fly_staged_steps(*design_stages.stack(EXAMPLE), Launch(), drag.build,
                                              checks_only=checks_only)).flight
    full, part = flown(False), flown(True)
    assert full.cd_table and part.cd_table == ()
    assert len(full.dynamics.stability) == 3 and part.dynamics.stability == full.dynamics.stability[:1]
    assert dataclasses.replace(part.dynamics, stability=full.dynamics.stability) == full.dynamics
    assert np.array_equal(part.t, full.t) and np.array_equal(part.mach, full.mach)
    for name in ("burnout", "apogee", "ejection", "landing", "at_max_mach", "at_max_q", "warnings", "descent_rate",
                 "deployment_speed", "ideal_delay", "best_delay", "max_speed", "max_mach"):
        assert getattr(part, name) == getattr(full, name), name
    monkeypatch.setattr(trajectory, "QUIET_MACH", 0.0)
    fast = flown(True)
    assert fast.cd_table == full.cd_table and fast.dynamics == full.dynamics


@pytest.mark.parametrize("deploy", ["", 'deploy = "apogee"\n'])
def test_a_fast_opening_does_not_hide_the_spent_booster_s_hard_landing(write_design, run_cli, tmp_path, deploy):
    """Old: a narrow streamer opening at the separation (86 m/s) read warn on its opening alone, GO, and its
    17 m/s landing was in no check; opened at apogee the same landing failed. Both are judged, the worse stands
    (the landing's no-go) and both speeds are said, in analyze and the report."""
    path = write_design(EXAMPLE.read_text() + f'\n[stage.recovery]\nkind = "streamer"\nlength = 600\nwidth = 20\n'
                        f'{deploy}', "narrow.toml")
    booster = json.loads(run_cli("fly", path, "--json")[1])["flight"]["dropped"][0]
    land, opens = booster["descent_rate"], booster["ejection"]["speed"]
    assert land > 12
    check, ready = _spent_check(run_cli, path)
    assert check["status"] == "fail" and ready == "no-go", check
    assert check["value"] == pytest.approx(land, rel=1e-6) and check["limit"] == 6
    assert f"The spent booster lands at {land:.1f} m/s under its own recovery, more than twice" in check["message"]
    assert f"Its recovery opens at {opens:.1f} m/s" in check["message"]
    if not deploy:   # the report says the landing too
        import pypdf
        pdf = tmp_path / "r.pdf"
        assert run_cli("report", path, "-o", pdf)[0] == 0
        text = " ".join(p.extract_text() for p in pypdf.PdfReader(pdf).pages).replace("\n", " ")
        assert f"lands at {land:.1f} m/s under its own recovery" in text


def test_a_fast_opening_and_a_soft_landing_warn_with_both_said(write_design, run_cli):
    """A streamer wide enough to land it at 10.7 m/s (warn), opening at 86 m/s (warn): the opening stands, first,
    and the landing is said beside it."""
    path = write_design(EXAMPLE.read_text() + '\n[stage.recovery]\nkind = "streamer"\nlength = 600\nwidth = 50\n',
                        "wide.toml")
    booster = json.loads(run_cli("fly", path, "--json")[1])["flight"]["dropped"][0]
    check, ready = _spent_check(run_cli, path)
    assert check["status"] == "warn" and check["limit"] == 25 and ready == "go"
    assert check["value"] == pytest.approx(booster["ejection"]["speed"], rel=1e-6)
    assert f"It lands at {booster['descent_rate']:.1f} m/s under its own recovery" in check["message"]
