"""A motor whose only file lists its delays as "0", RASP's placeholder where none is listed, and no other bundled
file of it lists one (AMW ProX's J440-BB, 159 such bundled motors, nearly all high-power reloads) was flown and
judged as a booster: "The J440-BB-0 is a booster motor", no-go at 472 m/s; and its delay given ("J440-BB-14")
was refused ("no bundled J440-BB offers a 14 s delay (delays: 0)"). When its charge fires is not known: the
deployment it times is not judged (as AeroTech's S-M-L), and a delay given is taken."""
import json

import pytest

from conftest import EXAMPLES


def _design(write_design, motor: str, extra: str = "") -> object:
    text = (EXAMPLES / "big_vonkarman.toml").read_text().replace('designation = "G80-7"',
                                                                 f'designation = "{motor}"{extra}')
    return write_design(text)


def _checks(run_cli, design) -> dict:
    code, out, err = run_cli("analyze", design, "--json")
    assert code == 0, err
    return {c["name"]: c for c in json.loads(out)["checks"]}


def test_a_motor_with_no_delay_listed_is_no_booster_and_its_deployment_is_not_judged(run_cli, write_design):
    checks = _checks(run_cli, _design(write_design, "J440-BB"))
    for name in ("ejection_delay", "deployment_speed"):
        assert checks[name]["status"] == "warn" and checks[name]["value"] is None, checks[name]
        assert "lists its delays as 0, RASP's placeholder where none is listed" in checks[name]["message"]
    assert "booster" not in json.dumps(checks)


@pytest.mark.parametrize("motor, extra", [("J440-BB-14", ""), ("J440-BB", "\ndelay = 14")])
def test_a_delay_given_for_it_is_flown_and_not_held_to_a_list(run_cli, write_design, motor, extra):
    checks = _checks(run_cli, _design(write_design, motor, extra))
    message = checks["ejection_delay"]["message"]
    assert message.startswith("The 14 s delay fires ") and "made with" not in message and "best offered" not in \
        message, message


def test_the_catalogue_and_fly_say_none_is_listed(run_cli, write_design):
    code, out, _ = run_cli("motors", "J440-BB")
    line = next(x for x in out.splitlines() if x.startswith("J440-BB "))
    assert line.rstrip().endswith("none listed"), line
    code, out, err = run_cli("fly", _design(write_design, "J440-BB"), "--method", "point")
    assert "delays none listed (its file's 0 is RASP's placeholder)" in out, out


def test_a_booster_named_so_is_still_one(run_cli, write_design):
    """The rule is the placeholder's: a motor made as a booster is named -0 (B6-0, C6-0) and stays one."""
    text = (EXAMPLES / "alpha.toml").read_text().replace('file = "Estes_C6.eng"', 'designation = "C6-0"')
    checks = _checks(run_cli, write_design(text))
    assert checks["ejection_delay"]["status"] == "fail" and "booster motor" in checks["ejection_delay"]["message"]


def test_cesaroni_s_csr_files_are_merged_with_its_others():
    """TMT's 2002 Cesaroni files write the maker "CSR" (thrustcurve.org's index: Cesaroni Technology): five motors
    were listed twice, the CSR one with the placeholder "0" alone (a G60 beside Cesaroni's G60, 12 and 14 s)."""
    from windtunnel.inputs import motors
    assert not [m for m in motors.library() if m.manufacturer == "CSR"]
    g60 = [m for m in motors.search("G60") if m.diameter == pytest.approx(0.038)]
    assert [(m.manufacturer, m.delays) for m in g60] == [("Cesaroni", ("12", "14"))]
