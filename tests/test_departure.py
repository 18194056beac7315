"""A slow departure flown in the wind limit, and a motor still burning at landing (departure.py): a still-air
analysis that passed every check gave a GO to an Alpha that left its rail at 4 m/s and turned 90° into a 3 m/s
wind, and to one that came back to the pad with its C6 still burning."""
import pytest

from windtunnel import load
from windtunnel.flight.memo import hand_method

from test_checks import BASE, run


def nose_weight(grams: float, plugged: bool = False) -> str:
    """The checks' Alpha-like with ``grams`` of lead in its nose: the heavier, the slower off the rail.
    ``plugged``: its C6 has no charge and the parachute opens at apogee (electronics)."""
    text = BASE.replace('"C6-5"', '"C6-P"').replace("diameter = 300\n", 'diameter = 300\ndeploy = "apogee"\n') \
        if plugged else BASE
    return text + f'[[mass]]\nname = "nose weight"\nmass = {grams}\nposition = 40\n'


def test_a_fast_departure_is_not_flown_again(run_cli, write_design):
    _, checks = run(run_cli, write_design, BASE)
    assert checks["rail_exit_speed"]["status"] == "pass" and checks["thrust_to_weight"]["status"] == "pass"
    assert "departure" not in checks and "burnout" not in checks


def test_a_slow_departure_that_tumbles_in_the_wind_limit_is_no_go(run_cli, write_design):
    data, checks = run(run_cli, write_design, nose_weight(300))
    assert checks["rail_exit_speed"]["status"] == "warn"      # still air alone: only warnings
    departure = checks["departure"]
    assert departure["status"] == "fail" and data["ready"] == "no-go"
    assert "8.9 m/s wind limit" in departure["message"]
    # the wind it may fly in is said, and below it the same rocket is not refused for its departure
    below = float(departure["message"].split("winds below ")[1].split(" m/s")[0])
    assert 0.0 < below < 3.0
    _, calm_day = run(run_cli, write_design, nose_weight(300), "--wind-limit", f"{below * 0.9:.2f} m/s")
    assert calm_day["departure"]["status"] != "fail"
    # the day's own wind flies it instead (flight_path), and no second flight in the limit is made
    _, windy = run(run_cli, write_design, nose_weight(300), "--wind", "3 m/s")
    assert "departure" not in windy and windy["flight_path"]["status"] == "fail"


def test_a_rocket_that_lands_still_burning_is_no_go(run_cli, write_design):
    data, checks = run(run_cli, write_design, nose_weight(470, plugged=True))
    assert checks["burnout"]["status"] == "fail" and data["ready"] == "no-go"
    assert "still burning" in checks["burnout"]["message"]


def test_the_memo_hand_method_of_a_rocket_its_average_thrust_cannot_lift(write_design):
    # eq. 5's A1 below zero and eq. 8's V2 with it: the straight climb never starts (it raised a math domain error)
    hand = hand_method(load(write_design(nose_weight(480, plugged=True))))
    assert hand.burnout_speed == 0.0 and hand.apogee == 0.0
    assert any("does not climb" in s.label for s in hand.steps)


@pytest.mark.parametrize("grams", [0, 40])
def test_the_bundled_style_rockets_keep_their_go(run_cli, write_design, grams):
    data, checks = run(run_cli, write_design, nose_weight(grams) if grams else BASE)
    assert checks.get("departure", {}).get("status") != "fail" and "burnout" not in checks
