"""A staged design in a sweep or a batch is assessed as ``analyze`` assesses it: its recovery checks are its
staged flight's (the sustainer's own charge and chute, each spent stage's fall), not the stack's, which flies
on the booster's motor with the sustainer's chute carrying the whole stack."""
import json

import pytest
from conftest import EXAMPLES, ROOT

TWO_STAGE = EXAMPLES / "two_stage.toml"
TWO_STAGE_ORK = ROOT / "tests" / "data" / "ork" / "two-stage-high-power-rocket.ork"


def _checks(run_cli, path):
    code, out, err = run_cli("analyze", path, "--json")
    assert code == 0, err
    return {status: " ".join(c["name"] for c in json.loads(out)["checks"] if c["status"] == status)
            for status in ("fail", "warn")}


@pytest.mark.parametrize("path", [TWO_STAGE, TWO_STAGE_ORK], ids=["design file", "ork"])
def test_a_batch_row_of_a_staged_design_has_analyzes_checks(run_cli, tmp_path, path):
    out = tmp_path / "b.json"
    code, _, err = run_cli("batch", path, "-o", out)
    assert code == 0, err
    row = json.loads(out.read_text())["rows"][0]
    checks = _checks(run_cli, path)
    assert (row["failed_checks"], row["warned_checks"]) == (checks["fail"], checks["warn"])
    assert "spent_stage_2" in row["warned_checks"]   # the booster's own fall, from the staged flight


def test_a_sweep_row_of_a_staged_design_has_analyzes_checks(run_cli, tmp_path):
    """The variant at the file's own value is the file: its row's checks are analyze's of it. The stack's own
    flight would open the sustainer's chute at the booster's burnout, at 87 m/s (deployment_speed warned)."""
    out = tmp_path / "s.json"
    code, _, err = run_cli("sweep", TWO_STAGE, "--vary", "stage[0].fins[0].span=42 mm:50 mm:2", "-o", out)
    assert code == 0, err
    row = json.loads(out.read_text())["rows"][0]
    checks = _checks(run_cli, TWO_STAGE)
    assert (row["failed_checks"], row["warned_checks"]) == (checks["fail"], checks["warn"])
    assert "deployment_speed" not in row["warned_checks"]


def test_a_study_assessment_of_a_staged_flight_equals_analyzes_check_by_check():
    from windtunnel import load
    from windtunnel.judging.analysis import run
    from windtunnel.inputs import staged
    from windtunnel.inputs.design.launch import launch_conditions
    from windtunnel.studies.assess import Conditions, assess, with_own_launch

    for path in (TWO_STAGE, TWO_STAGE_ORK):
        own = launch_conditions(path) if path.suffix == ".toml" else {}
        study = assess(load(path), with_own_launch(Conditions(), own), stack=staged.stack(path))
        command = run(load(path), design=path, staged_inputs=({}, ()))
        assert [(c.name, c.status, c.value) for c in study.checks] == [(c.name, c.status, c.value)
                                                                       for c in command.checks]


def test_a_sweep_flies_a_staged_design_staged_as_fly_flies_it(run_cli):
    """sweep --fly of a staged design: each row's flight is fly's staged flight of that variant (its last upper
    stage's apogee, speeds and descent), in the file's [launch] conditions; the stack on its booster's motor
    alone would climb to about a sixth of it."""
    code, out, err = run_cli("sweep", TWO_STAGE, "--vary", "stage[0].fins[0].span=42 mm,30 mm", "--fly",
                             "--workers", "1", "--json")
    assert code == 0, err
    own, smaller = json.loads(out)["rows"]
    code, out, err = run_cli("fly", TWO_STAGE, "--json")
    assert code == 0, err
    flight = json.loads(out)["flight"]
    upper = flight["upper_stage"]
    assert own["apogee_altitude"] == pytest.approx(flight["apogee_altitude"], rel=1e-12)
    assert (own["max_speed"], own["max_mach"], own["descent_rate"]) == pytest.approx(
        (upper["max_speed"], upper["max_mach"], upper["descent_rate"]), rel=1e-12)
    assert smaller["apogee_altitude"] > own["apogee_altitude"]   # smaller fins, less drag


def test_a_dispersions_mass_tolerance_leaves_the_unlit_upper_motor_as_it_is():
    """--mass ±2 % scaled the stack's structure and, with it, the sustainer's unlit C6 (carried as a fixed mass): a
    catalogue motor is no build tolerance. Only the airframe's mass moves; the --cg shift is still exact."""
    from windtunnel import mass
    from windtunnel.inputs import staged
    from windtunnel.lumped import Lumped
    stack = staged.stack(EXAMPLES / "two_stage.toml")[0][0]
    parts = mass.structure_parts(stack)
    upper = [p for p in parts if p.source is not None and getattr(p.source, "origin", "") == "motor"]
    assert len(upper) == 1 and upper[0].mass == pytest.approx(stack.unlit_motors[0].motor.total_mass)
    before = mass.at_time(stack)
    lumped = Lumped(stack)
    sampled = lumped.sample(1.1, 0.003, 1.0)
    after = mass.at_time(sampled)
    airframe = before.mass - upper[0].mass - stack.motor.motor.total_mass
    assert after.mass == pytest.approx(before.mass + 0.1 * airframe, rel=1e-12)
    assert any(m is upper[0].source for m in sampled.masses)
    unshifted = mass.at_time(lumped.sample(1.1, 0.0, 1.0))
    assert after.cg - unshifted.cg == pytest.approx(0.003, rel=1e-9)
