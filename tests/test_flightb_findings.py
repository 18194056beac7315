"""Flight findings of the 2026-12-16 round: a canopy opened far too fast on a rocket that is not high-power was GO
(the big Von Kármán on an F32-15 opens 8 s after apogee at 63.6 m/s)."""
import json

from conftest import EXAMPLES


def _checks(run_cli, *args):
    code, out, err = run_cli("analyze", *args, "--json")
    assert code == 0, err
    data = json.loads(out)
    return data, {c["name"]: c for c in data["checks"]}


def test_an_opening_at_four_times_the_load_that_warns_is_a_no_go_on_any_rocket(run_cli):
    """The F32's 15 s delay on a 560 g rocket whose ideal is 6.9 s: 63.6 m/s, q = 2.5 kPa, over six times the load
    at the 25 m/s that warns. It was only warned (a no-go needed a high-power rocket, above 30 m/s)."""
    data, checks = _checks(run_cli, EXAMPLES / "big_vonkarman.toml", "--motor", "F32-15")
    assert checks["safety_code"]["value_text"] == "model", checks["safety_code"]   # not high-power
    opening = checks["deployment_speed"]
    assert opening["value"] > 2 * 25 and opening["status"] == "fail", opening
    assert (opening["limit"], opening["fail_limit"]) == (25, 50)
    assert data["ready"] == "no-go"
    said = run_cli("fly", EXAMPLES / "big_vonkarman.toml", "--motor", "F32-15")[1]
    assert "m/s: risk of a torn canopy or zippered tube (analyze: no-go)" in said, said   # (fly's own flight)


def test_an_early_opening_under_that_still_only_warns(run_cli):
    """The Alpha on a C6-3 opens 2.5 s before apogee at about 27 m/s: a warning, as before."""
    data, checks = _checks(run_cli, EXAMPLES / "alpha.toml", "--motor", "C6-3")
    opening = checks["deployment_speed"]
    assert 25 < opening["value"] < 50 and opening["status"] == "warn", opening
    assert data["ready"] == "go"
