"""Recovery findings (the recovery helper's round): a staged model rocket's parachute opening past 50 m/s is the
no-go it is on a single stage; a streamer written wider than long is asked about where the swap flips the
verdict."""
import json

import pytest

from conftest import EXAMPLES, analyzed

TWO_STAGE = EXAMPLES / "two_stage.toml"
SUSTAINER_CHUTE = '[stage.recovery]\nkind = "parachute"\ndiameter = 300\ncd = 0.8\n'


def _late_sustainer(write_design):
    """examples/two_stage.toml with a 60 g payload in its sustainer and its chute opening 7 s after the C6-7's
    charge: it opens falling at about 54 m/s, a model rocket's parachute past the 50 m/s no-go."""
    text = TWO_STAGE.read_text()
    assert SUSTAINER_CHUTE in text
    text = text.replace(SUSTAINER_CHUTE, SUSTAINER_CHUTE + "deploy_delay = 7\n").replace(
        '[stage.motor]\ndesignation = "C6-7"',
        '[[stage.mass]]\nname = "payload"\nmass = 60\nposition = 60\n\n[stage.motor]\ndesignation = "C6-7"', 1)
    return write_design(text, "late.toml")


def test_a_staged_model_rocket_s_chute_opening_past_50_m_s_is_a_no_go(write_design, run_cli):
    """Old: deployment_speed warn at 54.4 m/s, GO, where fly said "(analyze: no-go)" and the same sustainer flown
    alone (--stage 1) reads "(no-go > 50)": the stack's own-flight exemption (its upper motors unlit) covered the
    staged flight's checks too."""
    path = _late_sustainer(write_design)
    data, checks = analyzed(run_cli, path)
    flown = json.loads(run_cli("fly", path, "--json")[1])["flight"]["upper_stage"]["ejection"]["airspeed"]
    check = checks["deployment_speed"]
    assert flown > 50 and check["value"] == pytest.approx(flown, rel=0.02)
    assert check["status"] == "fail" and check["fail_limit"] == 50 and data["ready"] == "no-go", check


def test_the_plain_two_stage_example_still_reads_go(run_cli):
    """Its sustainer opens at a few m/s, its booster tumbles: the fix changes nothing there."""
    data, checks = analyzed(run_cli, TWO_STAGE)
    assert data["ready"] == "go" and checks["deployment_speed"]["status"] == "pass"


def test_a_spent_booster_s_chute_opening_past_50_m_s_is_a_no_go(write_design, run_cli):
    """A 200 mm parachute in examples/two_stage.toml's booster, opened by its C6-0's charge at the separation's
    86 m/s: spent_stage_2 warned, GO (the README's Stages: fail above 50 m/s on a model rocket); fly's note now
    marks it as analyze's no-go. A streamer there still only warns (test_spent_stage)."""
    path = write_design(TWO_STAGE.read_text() + '\n[stage.recovery]\nkind = "parachute"\ndiameter = 200\n',
                        "chute.toml")
    data, checks = analyzed(run_cli, path)
    opens = json.loads(run_cli("fly", path, "--json")[1])["flight"]["dropped"][0]["ejection"]["airspeed"]
    check = checks["spent_stage_2"]
    assert opens > 50 and check["value"] == pytest.approx(opens, rel=1e-6)
    assert check["status"] == "fail" and check["fail_limit"] == 50 and data["ready"] == "no-go", check
    assert "(analyze: no-go)" in run_cli("fly", path)[1]
