"""A recovery deployed too low to open and slow the rocket before the ground (flight/opening.py; the
opening_height check): the flight sinks at the terminal speed from the deployment on, so a late charge a metre
or two up read as a gentle landing and a GO."""
import json
import math
import re

import pytest
from scipy.integrate import solve_ivp

from windtunnel.flight.atmosphere import G0
from windtunnel.flight.opening import FILL_DIAMETERS, opening
from windtunnel.model import Recovery

from conftest import EXAMPLES

CHUTE = Recovery(kind="parachute", diameter=0.3)


def test_a_canopy_fills_in_eight_of_its_diameters():
    """Knacke 1992, ch. 5: t_f = n D0 / v with n ≈ 8 (solid flat circular): 2.4 m of fall for a 300 mm canopy."""
    o = opening(CHUTE, 100.0, 0.0, 4.0, 6.0)
    assert FILL_DIAMETERS == 8.0 and o.fill == pytest.approx(2.4)
    assert o.opened and o.landing == pytest.approx(4.0)


@pytest.mark.parametrize("height", [3.0, 4.5, 8.0])
def test_landing_speed_is_the_integrated_fall(height):
    """The closed form against a numerical integration of the same fall: free through the filling distance, then
    m dv/dt = m g − m g (v / V)² (quadratic drag whose terminal speed is V)."""
    sink, terminal = 22.0, 4.3
    o = opening(CHUTE, height, sink, terminal, 6.0)

    def fall(_, s):   # s = (height, speed down)
        drag = G0 * (s[1] / terminal) ** 2 if height - s[0] >= o.fill else 0.0
        return [-s[1], G0 - drag]
    ground = lambda _, s: s[0]   # noqa: E731
    ground.terminal = True
    path = solve_ivp(fall, (0, 10), [height, sink], events=ground, rtol=1e-10, atol=1e-10, max_step=1e-3)
    assert o.landing == pytest.approx(path.y_events[0][0][1], rel=1e-3)


def test_deployed_inside_the_filling_distance_it_lands_unopened():
    o = opening(CHUTE, 1.5, 25.0, 4.3, 6.0)
    assert not o.opened and o.landing == pytest.approx(math.sqrt(25.0**2 + 2 * G0 * 1.5))
    assert o.needed > o.fill > o.height


def test_needed_height_lands_at_the_target():
    """Deployed exactly ``needed`` up, it lands at the speed it was to be slowed to."""
    o = opening(CHUTE, 50.0, 20.0, 4.3, 6.0)
    assert opening(CHUTE, o.needed, 20.0, 4.3, 6.0).landing == pytest.approx(o.target)


def _late(write_design, parachute_grams: int, motor: str):
    """The Alpha, heavier (its parachute's mass), on an A8 whose delay outlasts its low apogee."""
    text = (EXAMPLES / "alpha.toml").read_text()
    text = text.replace("mass = 8\n", f"mass = {parachute_grams}\n").replace('file = "Estes_C6.eng"',
                                                                             f'designation = "{motor}"')
    assert f"mass = {parachute_grams}\n" in text and motor in text
    return write_design(text)


def test_a_charge_two_metres_up_is_a_no_go(write_design, run_cli):
    path = _late(write_design, 48, "A8-5")
    code, out, _ = run_cli("analyze", path, "--json")
    checks = {c["name"]: c for c in json.loads(out)["checks"]}
    low = checks["opening_height"]
    assert low["status"] == "fail" and low["value"] < 3.0 and "a shorter delay" in low["message"]
    assert "too low" in checks["descent_rate"]["message"]
    code, out, _ = run_cli("fly", path)
    assert "deploys 2" in out and "(analyze: no-go)" in out


def test_the_same_rocket_on_the_short_delay_opens_in_time(write_design, run_cli):
    path = _late(write_design, 48, "A8-3")
    _, out, _ = run_cli("analyze", path, "--json")
    low = {c["name"]: c for c in json.loads(out)["checks"]}["opening_height"]
    assert low["status"] == "pass" and low["value"] > low["limit"]


def test_a_drogue_open_while_the_main_fills_holds_the_fall_to_its_own_speed():
    """A 4 m main filling from 30 m under a drogue that holds the rocket to 9.7 m/s: read as a free fall it landed
    at 26 m/s and failed; under the drogue it lands at the drogue's speed."""
    main = Recovery(kind="parachute", diameter=4.0)
    o = opening(main, 30.0, 9.7, 0.3, 6.0, before=9.7)
    assert not o.opened and o.landing == pytest.approx(9.7, rel=1e-6)
    assert opening(main, 30.0, 9.7, 0.3, 6.0).landing > 25


def test_a_parachute_that_hardly_slows_the_rocket_is_a_no_go(write_design, run_cli):
    """A 45 mm canopy on the Alpha lands it at 20 m/s (43 m/s with none, a no-go): it was a GO with a warning."""
    text = (EXAMPLES / "alpha.toml").read_text().replace("diameter = 300", "diameter = 45")
    assert "diameter = 45" in text
    _, out, _ = run_cli("analyze", write_design(text), "--json")
    doc = json.loads(out)
    descent = {c["name"]: c for c in doc["checks"]}["descent_rate"]
    assert doc["ready"] == "no-go" and descent["status"] == "fail" and descent["value"] > 12
    assert "hardly slows it" in descent["message"]


def _two_stage_with_booster_recovery(write_design, deploy_delay: float):
    text = (EXAMPLES / "two_stage.toml").read_text()
    last = text.rindex("[[stage]]")
    booster = text[last:]
    assert "[stage.recovery]" not in booster and "[stage.motor]" in booster
    chute = (f'\n[stage.recovery]\nkind = "parachute"\ndiameter = 300\ndeploy = "apogee"\n'
             f'deploy_delay = {deploy_delay}\n')
    return write_design(text[:last] + booster.replace("[stage.motor]", chute.lstrip() + "\n[stage.motor]", 1))


def test_a_spent_booster_deployed_a_metre_up_is_a_no_go(write_design, run_cli):
    """A booster parachute opening 9 s after the booster's apogee, 1 m up: spent_stage_2 passed it at 5 m/s."""
    late = _two_stage_with_booster_recovery(write_design, 9.15)
    _, out, _ = run_cli("analyze", late, "--json")
    spent = {c["name"]: c for c in json.loads(out)["checks"]}["spent_stage_2"]
    assert spent["status"] == "fail" and spent["unit"] == "m" and spent["value"] < 2.4   # inside its filling distance
    assert spent["message"].startswith("The spent booster's parachute deploys") and "deploy_delay" in spent["message"]
    _, out, _ = run_cli("fly", late)
    assert "The spent booster's parachute deploys" in out and "(analyze: no-go)" in out
    # its own line lands it as the check does, not at the flight's sink rate under an open canopy (5 m/s)
    landing = next(line for line in out.splitlines() if "under its recovery from" in line)
    assert float(landing.split(" at about ")[1].split(" m/s")[0]) > 12
    _, out, _ = run_cli("analyze", _two_stage_with_booster_recovery(write_design, 1.0), "--json")
    assert {c["name"]: c for c in json.loads(out)["checks"]}["spent_stage_2"]["status"] == "pass"


def test_fly_says_the_landing_analyze_fails(write_design, run_cli):
    """A 25 × 300 mm streamer on the Alpha: analyze fails its 23 m/s landing; fly said only 'descent rate 15.26'.
    (Neither asks whether its size is in cm: a 3 m streamer is past STREAMER_PLAUSIBLE rocket lengths.)"""
    text = (EXAMPLES / "alpha.toml").read_text()
    start, end = text.index("[recovery]"), text.index("[[lug]]")
    text = text[:start] + '[recovery]\nkind = "streamer"\nlength = 300\nwidth = 25\n\n' + text[end:]
    design = write_design(text)
    checks = {c["name"]: c for c in json.loads(run_cli("analyze", design, "--json")[1])["checks"]}
    assert checks["descent_rate"]["status"] == "fail"
    _, out, _ = run_cli("fly", design)
    assert "in cm" not in checks["descent_rate"]["message"] and "in cm" not in out
    assert re.search(r"warning: it lands at [0-9.]+ m/s under its streamer, more than twice the 6 m/s that damages a "
                     r"model: its recovery hardly slows it \(analyze: no-go\)", out), out
