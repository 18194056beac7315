"""The turn into the wind judged at the roll that turns a rocket most (departure.turn_rolls): the static margin
rightly takes the least stable roll, but a rocket whose normal force changes with roll weathercocks hardest at the
most restoring one. An Alpha with a pair of 60 mm fins crossed with a pair of 25 mm ones (the tester's d1.toml,
45 g of ballast, C6-5) passed its departure at 29° and turned 17° in 5 m/s, flown at the roll where only the small
pair lifts; with the big pair lifting it turns as the same Alpha with four big fins (32°, 19.1°)."""
import json
import math

import pytest

from windtunnel.aero.barrowman import barrowman
from windtunnel.departure import turn_rolls, turned_most
from windtunnel.flight.body import most_restoring_roll
from windtunnel.flight.rail import Launch
from windtunnel.flight.trajectory import fly
from windtunnel.flight.wind import Wind
from windtunnel.inputs.design import load
from windtunnel.mass import at_time

from conftest import EXAMPLES


def alpha_with(*fins: tuple[int, int, int]) -> str:
    """The bundled Alpha-like example on a C6-5 with 45 g of ballast at 150 mm (the tester's d1.toml) and its fin
    set as ``fins``: (count, span mm, roll °) each, of the example's planform."""
    text = (EXAMPLES / "alpha.toml").read_text().replace('file = "Estes_C6.eng"', 'designation = "C6-5"')
    head, rest = text.split("[[fins]]\n", 1)
    block, tail = rest.split("\n\n", 1)
    assert "count = 3" in block and "span = 50" in block and 'designation = "C6-5"' in tail
    sets = "".join("[[fins]]\n" + block.replace("count = 3", f"count = {n}").replace("span = 50", f"span = {s}")
                   + f"\nroll = {r}\n\n" for n, s, r in fins)
    return head + sets + tail + '\n[[mass]]\nname = "ballast"\nmass = 45\nposition = 150\n'


CROSSED = alpha_with((2, 60, 0), (2, 25, 90))
FOUR_BIG = alpha_with((4, 60, 0))
EQUAL_PAIRS = alpha_with((2, 60, 0), (2, 60, 90))
ONE_FIN = alpha_with((1, 60, 30), (3, 25, 0))
WIND = Launch(wind=Wind(speed=5.0, from_bearing=270.0))


def rocket_of(write_design, text):
    return load(write_design(text))


def restoring_moment(rocket, roll: float, cg: float) -> float:
    return sum(c.cn_alpha * (c.cp - cg) for c in barrowman(rocket, 0.3, roll).components)


@pytest.mark.parametrize("text, expected", [(CROSSED, 90.0), (ONE_FIN, 60.0)])
def test_the_most_restoring_roll_is_the_greatest_moment_of_a_fine_search(write_design, text, expected):
    rocket = rocket_of(write_design, text)
    cg = at_time(rocket).cg
    roll = most_restoring_roll(rocket, cg)
    assert math.degrees(roll) == pytest.approx(expected, abs=1e-6)
    # the closed form against the moment at every half degree: nothing is greater
    grid = [math.radians(d / 2) for d in range(360)]
    assert restoring_moment(rocket, roll, cg) >= max(restoring_moment(rocket, r, cg) for r in grid) - 1e-12
    # and it is not the static margin's roll, which lifts least
    assert restoring_moment(rocket, roll, cg) > restoring_moment(rocket, barrowman(rocket).roll, cg)


@pytest.mark.parametrize("text", [FOUR_BIG, EQUAL_PAIRS])
def test_a_rocket_no_roll_changes_flies_once(write_design, text):
    rocket = rocket_of(write_design, text)
    assert most_restoring_roll(rocket, at_time(rocket).cg) is None
    assert turn_rolls(rocket) == (None,)


def test_the_crossed_pairs_turn_as_four_big_fins_at_the_roll_turning_them_most(write_design):
    crossed, four = rocket_of(write_design, CROSSED), rocket_of(write_design, FOUR_BIG)
    rolls = turn_rolls(crossed)
    assert len(rolls) == 2 and math.degrees(rolls[1]) == pytest.approx(90.0)
    least_stable = fly(crossed, WIND, method="rigid")
    flown, roll = turned_most(least_stable, lambda r: fly(crossed, WIND, method="rigid", roll=r), rolls)
    assert roll == rolls[1]
    turn = math.degrees(flown.dynamics.weathercock)
    assert turn > math.degrees(least_stable.dynamics.weathercock) + 1.0   # 18.9° against 17.0°
    assert turn == pytest.approx(math.degrees(fly(four, WIND, method="rigid").dynamics.weathercock), abs=1.0)


def test_analyze_and_fly_judge_and_say_the_roll_turning_it_most(run_cli, write_design):
    path = write_design(CROSSED)
    code, out, err = run_cli("analyze", path, "--wind", "5 m/s", "--json")
    assert code == 0, err
    checks = {c["name"]: c for c in json.loads(out)["checks"]}
    said = "at the roll turning it most into the wind, 90°"
    assert said in checks["flight_path"]["message"] and checks["flight_path"]["value"] > 18.0
    assert said in checks["departure"]["message"]
    assert checks["departure"]["status"] == "warn" and checks["departure"]["value"] > 30.0   # 29° at the margin's
    code, out, err = run_cli("fly", path, "--wind", "5 m/s")
    assert code == 0, err
    row = next(line for line in out.splitlines() if line.strip().startswith("weathercocking"))
    assert said in row and float(row.split()[1].rstrip("°")) > 18.0


def test_a_symmetric_rocket_says_no_roll(run_cli, write_design):
    code, out, err = run_cli("analyze", write_design(FOUR_BIG), "--wind", "5 m/s", "--json")
    assert code == 0, err
    checks = {c["name"]: c for c in json.loads(out)["checks"]}
    assert "roll" not in checks["flight_path"]["message"] and "roll" not in checks["departure"]["message"]
