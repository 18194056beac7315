"""``fly --cd`` on a staged design: one measured C_D per flying vehicle (``--cd K=`` for stages 1…K on stage K's
motor), a bare ``--cd`` refused with how to give it per stage, and the build-up wherever none is given."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from windtunnel.flight import drag as drag_mod
from windtunnel.flight.trajectory import Launch, fly
from windtunnel.inputs import design_stages

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "two_stage.toml"
ALPHA = Path(__file__).resolve().parents[1] / "examples" / "alpha.toml"


def _staged(run_cli, *args):
    code, out, err = run_cli("fly", EXAMPLE, "--json", *args)
    assert code == 0, err
    return json.loads(out)


def test_the_stacks_cd_flies_the_stack_and_the_sustainers_the_sustainer(run_cli):
    """--cd 2=2.0: the stack to its booster's burnout flies as `fly` flies that stack alone on a constant C_D 2.0
    (another path through the code); --cd 1=Y leaves the stack as the build-up flew it and changes only the
    sustainer's flight after separation."""
    base = _staged(run_cli)
    stack_cd = _staged(run_cli, "--cd", "2=2.0")
    top_cd = _staged(run_cli, "--cd", "1=0.9")
    assert stack_cd["conditions"]["cd_by_stage"] == {"2": 2.0} and base["conditions"]["cd_by_stage"] == {}

    stack = design_stages.stack(EXAMPLE)[0][0]
    alone = fly(stack, Launch(rail_length=1.0), drag=drag_mod.constant(stack, 2.0), eject="none")
    burnout = stack_cd["flight"]["phases"][0]["burnout"]
    assert burnout["altitude"] == pytest.approx(alone.burnout.altitude, rel=2e-5)   # the staged run cuts its steps
    assert burnout["speed"] == pytest.approx(alone.burnout.speed, rel=2e-5)
    assert burnout["altitude"] != pytest.approx(base["flight"]["phases"][0]["burnout"]["altitude"], rel=2e-3)

    assert top_cd["flight"]["phases"] == base["flight"]["phases"]      # the stack: the build-up's, untouched
    assert top_cd["flight"]["dropped"] == base["flight"]["dropped"]    # the spent booster: its build-up
    assert top_cd["flight"]["apogee_altitude"] != pytest.approx(base["flight"]["apogee_altitude"], rel=1e-3)


def test_more_drag_on_the_sustainer_lowers_its_apogee(run_cli):
    low, high = (_staged(run_cli, "--cd", f"1={cd}")["flight"]["apogee_altitude"] for cd in (0.3, 0.9))
    assert high < low


@pytest.mark.parametrize("args, says", [
    (("--cd", "0.55"), ("--cd 2=… for stages 1–2 on stage 2's motor", "--cd 1=… for stage 1 alone")),
    (("--cd", "3=0.55"), ("stage 3: this design has 2 stages",)),
    (("--cd", "0=0.55"), ("stages are numbered from 1",)),
    (("--cd", "2=0.5", "--cd", "2=0.6"), ("stage 2 is given twice",)),
    (("--cd", "2=fast"), ("expected a number",)),
    (("--cd", "2=50"), ("outside 0.01–5",)),
])
def test_a_staged_cd_mistake_is_one_line(run_cli, args, says):
    code, out, err = run_cli("fly", EXAMPLE, *args)
    assert code == 2 and out == "" and "Traceback" not in err
    assert err.strip().count("\n") == 0 and "--cd" in err
    for text in says:
        assert text in err, err


def test_a_single_rocket_takes_one_bare_cd(run_cli):
    code, out, err = run_cli("fly", ALPHA, "--cd", "1=0.5")
    assert code == 2 and "STAGE=CD is for a staged flight" in err
    code, out, err = run_cli("fly", ALPHA, "--cd", "0.5")
    assert code == 0 and "measured C_D 0.5" in out
    # a stage of a staged design flown alone (--stage) is one rocket: a bare --cd is its own
    code, out, err = run_cli("fly", EXAMPLE, "--stage", "1", "--cd", "0.5")
    assert code == 0, err
    assert "measured C_D 0.5" in out


def test_all_configs_refuses_a_cd_it_would_share_between_stages(run_cli):
    """--all-configs flies each staged configuration staged: a bare --cd would be one C_D for stack and
    sustainer, a STAGE=CD one for every configuration's own stages; both refused, with how to fly it."""
    ork = Path(__file__).parent / "data" / "ork" / "two-stage-high-power-rocket.ork"
    code, out, err = run_cli("fly", ork, "--all-configs", "--cd", "0.5")
    assert code == 2 and "flies staged" in err and "--config 1 --cd 2=… --cd 1=…" in err
    code, out, err = run_cli("fly", ork, "--all-configs", "--cd", "2=0.5")
    assert code == 2 and "STAGE=CD is for one staged flight (--config N)" in err
