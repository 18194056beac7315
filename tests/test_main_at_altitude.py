"""A dual deploy's main opens at its altitude as OpenRocket opens it (DeploymentConfiguration, DeployEvent.ALTITUDE):
falling through it after apogee, whatever the drogue has done. A drogue opening late (a long deployment delay, a late
charge) leaves the main to open first, in a free fall; a drogue ejected climbing below the main's altitude leaves it
to open on the way down. Before, each main opened with the drogue, where the drogue did."""
import json

import pytest

from windtunnel import load
from windtunnel.flight import drag as drag_mod
from windtunnel.flight.atmosphere import G0
from windtunnel.flight.opening import _fall
from windtunnel.flight.recovery import device_cds, terminal_speed
from windtunnel.flight.trajectory import Launch, fly
from windtunnel.flight.vehicle import Vehicle, structure_mass

from test_deploy_delay import DUAL
from test_ork_stored_flights import NEVER

LAUNCH = Launch(rail_length=1.5)
METHODS = ["point", "rigid", "memo"]
MAIN_AT = {"point": 1e-6, "rigid": 1e-6, "memo": 0.2}   # m: the memo's event is on its 5 ms step (65 m/s × 5 ms)


def _ork(tmp_path, text: str, name: str):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return load(path)


@pytest.mark.parametrize("method", METHODS)
def test_a_drogue_opening_late_leaves_the_main_to_open_first_falling_free(tmp_path, method):
    """The team's dual deploy (an apogee drogue, a main at 150 m) with the drogue's deploydelay 15 s: the rocket
    falls free from its 716 m apogee through 150 m before the drogue opens. It flew opening both at the drogue's
    6 m, at 67 m/s (20 s: no ejection at all, a 67 m/s landing); the main's altimeter fires it at 150 m, 66 m/s,
    and the drogue opens beside it 2 s later. The reference is the same rocket with its drogue set never to open
    (OpenRocket's rule: the main does not wait for the drogue), flown by the path a main alone always took: the
    same opening within 0.01 s and 0.1 % (measured 1e-5 s and 2e-5 %: the same fall), and the three methods agree."""
    late = fly(_ork(tmp_path, DUAL.format(drogue=15, main=0), "late.ork"), LAUNCH, method=method)
    alone = fly(_ork(tmp_path, NEVER.replace("<deployevent>apogee</deployevent>", "<deployevent>never</deployevent>"),
                     "alone.ork"), LAUNCH, method=method)
    main, drogue = late.main_deployment, late.ejection
    assert main.altitude == pytest.approx(150.0, abs=MAIN_AT[method])
    assert main.time < drogue.time == pytest.approx(late.coast_apogee.time + 15.0, abs=0.01)
    assert main.time == pytest.approx(alone.main_deployment.time, abs=0.01)
    assert main.airspeed == pytest.approx(alone.main_deployment.airspeed, rel=1e-3) and main.airspeed > 50
    assert drogue.altitude < 150.0 and drogue.airspeed < 5   # it opens under the main, slowed
    assert late.descent_rate < alone.descent_rate    # both open by the landing
    assert not any("above the" in w for w in late.warnings)
    assert any(w.startswith("the main opens at 66 m/s") for w in late.warnings)
    point = fly(_ork(tmp_path, DUAL.format(drogue=15, main=0), "late.ork"), LAUNCH, method="point")
    assert main.airspeed == pytest.approx(point.main_deployment.airspeed, rel=1e-3)
    assert late.landing.time == pytest.approx(point.landing.time, rel=0.02)   # (the memo's settled sink: +1 %)


def _charged(main: float) -> str:
    """The team's dual deploy with its drogue on the motor's charge and its main at ``main`` m."""
    text = DUAL.format(drogue=0, main=0).replace("<deployaltitude>150<", f"<deployaltitude>{main:g}<")
    return text.replace("<deployevent>apogee</deployevent>", "<deployevent>ejection</deployevent>")


@pytest.mark.parametrize("method", METHODS)
def test_a_drogue_ejected_climbing_below_the_main_opens_it_only_on_the_way_down(tmp_path, method):
    """The motor's charge 4 s after burnout pushes the drogue out at 609 m, climbing at 51 m/s, with the main set
    for 615 m: the main opened there at once, at 51 m/s (a no-go). It opens falling through 615 m after the rocket
    has risen to 621 m under the drogue: at the speed of a 6 m fall from rest under the drogue, the closed form of
    quadratic drag (opening._fall) within 1 % (measured 0.07 %); the memo, which sinks at once at eq. 26's speed,
    at that speed within 0.5 %."""
    rocket = _ork(tmp_path, _charged(615), "climb.ork")
    flight = fly(rocket, LAUNCH, method=method, eject="delay", delay=4.0)
    main, drogue, top = flight.main_deployment, flight.ejection, flight.apogee
    assert drogue.altitude < 615.0 < top.altitude and drogue.climb > 40
    assert main.time > top.time and main.climb < 0 and main.altitude == pytest.approx(615.0, abs=1e-6)
    v = Vehicle(rocket, drag_mod.build(rocket), Launch().atmosphere, structure_mass(rocket))
    sink = terminal_speed(v.mass(main.time) * G0, device_cds(rocket.drogue), v.air(615.0)[0])
    expected = sink if method == "memo" else _fall(0.0, top.altitude - 615.0, sink)
    assert main.airspeed == pytest.approx(expected, rel=0.005 if method == "memo" else 0.01)
    assert not any("above the" in w or "the main opens at" in w for w in flight.warnings)


@pytest.mark.parametrize("method", METHODS)
def test_a_main_set_above_the_apogee_opens_as_the_rocket_turns_down(tmp_path, method):
    """The same charge with the main set for 700 m, above the 621 m the rocket reaches under the drogue: it opens at
    that apogee (below its altitude as it turns down), not with the drogue at 609 m and 51 m/s, and the warning
    names the apogee, not the drogue's height."""
    rocket = _ork(tmp_path, _charged(700), "high.ork")
    flight = fly(rocket, LAUNCH, method=method, eject="delay", delay=4.0)
    main, top = flight.main_deployment, flight.apogee
    assert main.time == pytest.approx(top.time, abs=0.01) and main.altitude == pytest.approx(top.altitude, abs=0.01)
    assert main.airspeed < 1.0
    said = [w for w in flight.warnings if w.startswith("the main is set to open at 700 m")]
    assert said == [f"the main is set to open at 700 m, above the {top.altitude:.0f} m apogee: it opens there at once "
                    "as the rocket turns down, and drifts down under it from that height; set its altitude below "
                    "the apogee"]


def test_fly_and_analyze_say_the_main_fell_free_before_a_late_drogue(write_design, run_cli):
    """A design file's drogue at apogee + 8 s beside a main at 380 m on an F15's flight to 606 m: fly said the
    main opened "at once (set above that height)" with the drogue, and analyze told it to set its altitude below
    the apogee (it is). Now fly says it fell free to the main before the drogue, and main_opening names the
    free fall and the drogue's lateness, advising the drogue nearer apogee."""
    from test_dual_deploy import DUAL as DESIGN, MAIN
    drogue = '[[recovery]]\ndiameter = 300\ndeploy = "apogee"\ndeploy_delay = 8\n'
    path = write_design(DESIGN.format(recovery=drogue + MAIN.format(altitude="380 m")))
    code, out, err = run_cli("fly", path)
    assert code == 0, err
    flown = json.loads(run_cli("fly", path, "--json")[1])["flight"]
    top, main, first = (flown[k]["altitude"] for k in ("apogee", "main_deployment", "ejection"))
    assert first < 380 < top and main == pytest.approx(380, abs=0.01)
    assert "before the drogue" in out and "set above" not in out and "above the" not in out
    checks = {c["name"]: c for c in json.loads(run_cli("analyze", path, "--json")[1])["checks"]}
    message = checks["main_opening"]["message"]
    assert "after a free fall, the drogue deploying only" in message and "below the apogee" not in message
    assert "larger drogue" not in message
