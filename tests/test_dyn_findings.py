"""Dynamic stability and weathercocking: what a motor burnt out on the rail leaves to judge."""
import json

import pytest

from conftest import EXAMPLES

ALPHA = EXAMPLES / "alpha.toml"
ON_THE_RAIL = ("--motor", "1/4A3T", "--rail", "6 m")   # 0.25 s of burn; it leaves the 6 m rail at 0.44 s


def test_a_motor_burnt_out_on_the_rail_burns_out_there_not_at_the_rail_exit(run_cli):
    """The rigid flight stamped its burnout at the rail exit (0.44 s, 17.6 m/s, 6 m) where the 1/4A3T burns 0.25 s:
    on a plumb rail in still air it is the point mass's (solve.py: the state at the burn time, ~20 m/s at 2.4 m)."""
    flights = {}
    for method in ("rigid", "point"):
        code, out, err = run_cli("fly", ALPHA, *ON_THE_RAIL, "--method", method, "--json")
        assert code == 0, err
        flights[method] = json.loads(out)
    burn = flights["rigid"]["motor"]["burn_time"]
    rigid, point = (flights[m]["flight"] for m in ("rigid", "point"))
    assert rigid["rail_exit"]["time"] > burn + 0.1   # (the case: it coasts up the rail's last metres)
    assert rigid["burnout"]["time"] == pytest.approx(burn, abs=1e-9) == point["burnout"]["time"]
    assert rigid["burnout"]["speed"] == pytest.approx(point["burnout"]["speed"], rel=1e-3)
    assert rigid["burnout"]["altitude"] == pytest.approx(point["burnout"]["altitude"], rel=1e-3)
    assert rigid["burnout"]["speed"] > rigid["rail_exit"]["speed"] + 1.0   # it slows on the rail after burnout


def test_no_weathercocking_by_burnout_is_said_of_a_motor_burnt_out_on_the_rail(run_cli):
    """In 8 m/s it read "weathercocking 0.0° into the wind by burnout" and a dynamic-stability row at "burnout"
    on the rail, where nothing pitches: it now says it burns out on the rail and coasts off it unpowered."""
    code, out, err = run_cli("fly", ALPHA, *ON_THE_RAIL, "--wind", "8 m/s")
    assert code == 0, err
    row = next(line for line in out.splitlines() if line.strip().startswith("weathercocking"))
    assert "none by burnout: it burns out on the rail at 0.25 s and coasts off it unpowered at 0.44 s" in row, row
    code, out, err = run_cli("fly", ALPHA, *ON_THE_RAIL, "--wind", "8 m/s", "--json")
    assert "burnout" not in json.loads(out)["flight"]["dynamic_stability"]


def _short_fat(tmp_path):
    """The Alpha cut to a 200 mm, 66 mm-wide rocket: 0.02 cal at rail exit, 0.14 cal by burnout, ζ 0.18 there."""
    text = (EXAMPLES / "alpha.toml").read_text(encoding="utf-8").replace('file = "Estes_C6.eng"', 'designation = "C6"')
    text = text.replace("length = 70\ndiameter = 24", "length = 80\ndiameter = 66").replace(
        "length = 200\ndiameter = 24\nthickness = 0.5", "length = 120\ndiameter = 66\nthickness = 0.8")
    path = tmp_path / "short_fat.toml"
    path.write_text(text, encoding="utf-8")
    return path


def test_the_json_rows_give_the_margin_their_regime_word_rests_on(run_cli, tmp_path):
    """fly --json gave "regime": "well_behaved" at max speed and burnout with no number of the 0.14 cal margin the
    terminal's row said was low; each row now carries its margin at α 0, (x_cp − x_cg)/d of its own CG and CP, and
    at the α flown there (the rail exit's is margin_in_wind's, the largest α after it being the rail exit's)."""
    code, out, err = run_cli("fly", _short_fat(tmp_path), "--wind", "5 m/s", "--json")
    assert code == 0, err
    doc = json.loads(out)
    rows, d = doc["flight"]["dynamic_stability"], 0.066
    for row in rows.values():
        assert row["margin_cal"] == pytest.approx((row["cp"] - row["cg"]) / d, rel=1e-12)
    assert rows["burnout"]["regime"] == "well_behaved" and 0 < rows["burnout"]["margin_cal"] < 1.0
    at_exit = rows["rail_exit"]["margin_at_alpha_cal"]
    assert at_exit == pytest.approx(doc["margin_in_wind"]["value"], abs=2e-4) and at_exit < 0   # (its CG a sample on)
    assert rows["rail_exit"]["alpha_deg"] == pytest.approx(doc["flight"]["alpha_rail_exit_deg"], abs=1e-9)


def test_max_q_of_a_motor_burnt_out_on_the_rail_is_at_its_burnout_on_the_rail(run_cli):
    """analyze and fly took max q after the rail exit alone: off a 10 m rail the 1/4A3T (0.25 s burn) read max q at
    the 0.69 s exit, 14.8 m/s, where it burnt out on the rail at 20 m/s. Both now cover the rail too."""
    code, out, err = run_cli("analyze", ALPHA, "--motor", "1/4A3T", "--rail", "10 m", "--json")
    assert code == 0, err
    said = json.loads(out)
    burn, exit_ = said["motor"]["burn_time"], said["rail_exit"]
    for key in ("at_max_q", "at_max_mach"):
        assert said[key]["time"] <= burn + 1e-9 < exit_["time"], key
        assert said[key]["speed"] > exit_["speed"] + 4.0 and said[key]["speed"] > 19.5, key
    code, out, err = run_cli("fly", ALPHA, "--motor", "1/4A3T", "--rail", "10 m", "--json")
    assert code == 0, err
    flight = json.loads(out)["flight"]
    assert flight["at_max_q"]["time"] <= burn + 0.01 < flight["rail_exit"]["time"]
    assert flight["at_max_q"]["speed"] == pytest.approx(flight["burnout"]["speed"], rel=0.01)


def test_the_departure_of_a_motor_burnt_out_on_the_rail_is_not_passed_as_a_0_degree_turn(run_cli):
    """Its slow departure (14.8 m/s off a 10 m rail) was judged "pass, 0°: it turns 0° into the wind by burnout",
    a turn it could not make: it burns out on the rail. Now a warning says so, and how to leave faster."""
    code, out, err = run_cli("analyze", ALPHA, "--motor", "1/4A3T", "--rail", "10 m", "--json")
    assert code == 0, err
    (check,) = [c for c in json.loads(out)["checks"] if c["name"] == "departure"]
    assert check["status"] == "warn" and check["value_text"] == "on the rail" and check["value"] is None
    assert "burns out on the rail, at 0.25 s" in check["message"] and "judges nothing" in check["message"]
