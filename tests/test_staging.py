"""The staged flight (flight/staging.py) against OpenRocket's stored staged simulations and a closed form."""
import json
import re
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import quad

from windtunnel.flight import drag as drag_mod
from windtunnel.flight.atmosphere import G0
from windtunnel.flight.staging import fly_staged
from windtunnel.flight.trajectory import Launch
from windtunnel.flight.vehicle import Vehicle, structure_mass
from windtunnel.inputs.ork.load import configurations, stack

from test_ork_parity import _stored_simulations   # OpenRocket's stored simulations of an .ork

TWO_STAGE = Path(__file__).parent / "data" / "ork" / "two-stage-high-power-rocket.ork"


def test_stored_staged_apogees_within_5_percent():
    """Both stored two-stage simulations (H148R → H148R: 675 m; I357T → I59WN: 1375 m). Their recovery
    devices deploy at apogee (the .ork's deployment configuration), so the sustainer is flown to apogee."""
    numbers = {c["id"]: c["number"] for c in configurations(TWO_STAGE)}
    flown = []
    for config, rod, angle, stored in _stored_simulations(TWO_STAGE):
        phases, parts, events = stack(TWO_STAGE, str(numbers[config]))
        staged = fly_staged(phases, parts, events, Launch(rail_length=rod, angle=math.radians(angle)),
                            drag_mod.build)     # each device's own deployment event: apogee here
        flown.append(staged.apogee / stored - 1)
    assert len(flown) == 2
    assert max(abs(e) for e in flown) < 0.05, flown     # measured −0.6 % and +0.3 %


def test_separation_state_is_handed_to_the_upper_stage():
    phases, parts, events = stack(TWO_STAGE, "1")
    staged = fly_staged(phases, parts, events, Launch(rail_length=3.0), drag_mod.build, eject="apogee")
    sep, f = staged.phases[0].separation, staged.flight
    assert staged.offset == pytest.approx(sep.time)          # "burnout" ignition, no delay
    i = int(np.argmin(abs(f.t)))                               # the upper stage's motor clock starts at 0
    assert f.z[i] == pytest.approx(sep.altitude, abs=1e-6)
    assert math.hypot(f.vx[i], f.vz[i]) == pytest.approx(sep.speed, rel=1e-9)
    # the spent booster flies from the same state on its own, and lands well below the sustainer's apogee
    name, booster, off = staged.dropped[0]
    assert "Booster" in name and booster.apogee.altitude < 0.5 * staged.apogee
    assert booster.landing.time > sep.time - off


def _delta_v(rocket, launch, on_pad: bool) -> float:
    """Drag-free vertical Δv of one stage's burn: ∫ (T/m − g) dt from lift-off to burnout (memo eq. 12b's
    impulse-over-mass with the mass falling as the propellant burns), integrated independently by quad."""
    v = Vehicle(rocket, drag_mod.constant(rocket, 1e-12), launch.atmosphere, structure_mass(rocket))
    t0 = next(t for t in np.linspace(0, v.burn_time, 20001) if v.thrust(t) > v.mass(t) * G0) if on_pad else 0.0
    return quad(lambda t: v.thrust(t) / v.mass(t) - G0, t0, v.burn_time, limit=400,
                points=[p for p in v.times if t0 < p < v.burn_time])[0]


def test_drag_free_staged_burnout_speed_is_the_sum_of_the_stages():
    phases, parts, events = stack(TWO_STAGE, "1")
    launch = Launch(rail_length=1.0)
    staged = fly_staged(phases, parts, events, launch, lambda r: drag_mod.constant(r, 1e-12), eject="none")
    expected = _delta_v(phases[0], launch, True)
    assert staged.phases[0].burnout.speed == pytest.approx(expected, rel=2e-3)
    expected += _delta_v(phases[1], launch, False)     # lit in flight at the booster's burnout
    assert staged.flight.burnout.speed == pytest.approx(expected, rel=2e-3)


def test_cli_fly_stages_a_two_stage_design(run_cli):
    code, out, err = run_cli("fly", TWO_STAGE, "--rail", "3.048 m", "--eject", "apogee")
    assert code == 0, err
    assert "staged flight, 2 stages" in out and "separation 1.5" in out and "Booster" in out
    code, out, err = run_cli("fly", TWO_STAGE, "--rail", "3.048 m", "--json")   # deploys as the .ork says
    data = json.loads(out)
    assert data["staged"] and data["flight"]["apogee_altitude"] == pytest.approx(675, rel=0.05)
    upper = data["flight"]["upper_stage"]
    assert upper["ejection"]["time"] == pytest.approx(upper["apogee"]["time"], abs=0.05)
    code, out, err = run_cli("fly", TWO_STAGE, "--method", "point")
    assert code == 2 and "rigid" in err
    code, out, err = run_cli("fly", TWO_STAGE, "--stage", "1")      # the sustainer alone: not staged
    assert code == 0, err
    assert "staged flight" not in out   # (not "staged": a checkout's path may hold the word)


def test_a_booster_motor_files_one_delay_lights_the_stage_above(run_cli):
    """`--motor 2=Estes_B6-0.eng` was refused: "that motor is plugged". The file offers one delay, 0 s (a
    booster's), which fires the charge at burnout as the catalogue's B6-0 does: the two now fly alike. A motor
    offering several with none chosen, or plugged, is refused saying which."""
    from conftest import EXAMPLES
    from windtunnel.inputs import motors
    design, b6 = EXAMPLES / "two_stage.toml", motors.bundled_file("Estes_B6-0.eng")
    assert b6.read_text().splitlines()[2].split()[3] == "0"   # the header's delays: "0"
    filed = run_cli("analyze", design, "--motor", f"2={b6}", "--json")
    named = run_cli("analyze", design, "--motor", "2=B6-0", "--json")
    assert filed[0] == named[0] == 0, filed[2]
    speeds = [next(c for c in json.loads(out)["checks"] if c["name"] == "staging_2")["value"]
              for _, out, _ in (filed, named)]
    assert speeds[0] == pytest.approx(speeds[1], rel=1e-9) and speeds[0] > 15
    code, _, err = run_cli("analyze", design, "--motor", "2=C6")
    assert code == 2 and "no delay of the C6 is chosen (it offers 0, 3, 5, 7 s: give it, as C6-0 for a booster)" \
        in err, err
    code, _, err = run_cli("analyze", design, "--motor", "2=C6-P")
    assert code == 2 and "but the C6 is plugged (no ejection charge)" in err, err


def test_analyze_gives_each_flight_configuration(run_cli):
    """The stack, then the sustainer after separation: the same numbers as --stage 1 gives on its own."""
    code, out, err = run_cli("analyze", TWO_STAGE, "--json")
    assert code == 0, err
    configs = json.loads(out)["configurations"]
    assert [c["stages"] for c in configs] == [2, 1]
    code, out1, err = run_cli("analyze", TWO_STAGE, "--stage", "1", "--json")
    alone = json.loads(out1)
    assert configs[1]["cp"] == pytest.approx(alone["cp"])
    assert configs[1]["launch_mass"] < configs[0]["launch_mass"]
    code, out, err = run_cli("analyze", TWO_STAGE)
    assert "Flight configurations" in out and "stage 1 after separation" in out


def test_report_has_a_page_per_flight_configuration(tmp_path, run_cli):
    from pypdf import PdfReader
    staged, alone = tmp_path / "staged.pdf", tmp_path / "alone.pdf"
    assert run_cli("report", TWO_STAGE, "-o", staged)[0] == 0
    assert run_cli("report", TWO_STAGE, "--stage", "2", "-o", alone)[0] == 0    # the stack, one configuration
    pages = PdfReader(staged).pages
    assert len(pages) == len(PdfReader(alone).pages) + 1
    assert "Flight configuration 2: stage 1 after separation" in pages[-1].extract_text()


def test_an_ignition_delay_is_a_coast_between_the_burns():
    """Drag-free, separated at the booster's burnout, sustainer lit 1 s later: it loses g · 1 s meanwhile."""
    phases, parts, events = stack(TWO_STAGE, "1")
    events = [{**events[0], "ignition": ("burnout", 1.0)}, events[1]]
    launch = Launch(rail_length=1.0)
    staged = fly_staged(phases, parts, events, launch, lambda r: drag_mod.constant(r, 1e-12), eject="none")
    assert staged.offset == pytest.approx(staged.phases[0].separation.time + 1.0)
    expected = _delta_v(phases[0], launch, True) - G0 * 1.0 + _delta_v(phases[1], launch, False)
    assert staged.flight.burnout.speed == pytest.approx(expected, rel=2e-3)


def test_unflown_separation_events_are_refused():
    phases, parts, events = stack(TWO_STAGE, "1")
    never = [events[0], {**events[1], "separation": ("never", 0.0)}]
    with pytest.raises(ValueError, match="never"):
        fly_staged(phases, parts, never, Launch(rail_length=1.0), drag_mod.build)


def test_analyze_in_wind_checks_the_staged_flight_not_the_stack_coasting(run_cli):
    """`analyze --wind` on a two-stage design checks the margin at the angles of attack the staged flight in
    that wind reaches: the stack from rail exit to separation, then the sustainer after it. The stack's is
    the crosswind it meets leaving the rail, α ≈ atan(U(z)/V) with the wind's power-law profile at the rail
    exit's height (the rocket has not turned into the wind yet); the sustainer, already flying into the
    wind, meets less."""
    from windtunnel.judging.analysis import staged_flight
    from windtunnel.flight.trajectory import Launch
    from windtunnel.flight.wind import Wind

    code, out, err = run_cli("analyze", TWO_STAGE, "--wind", "5 m/s", "--json")
    assert code == 0, err
    doc = json.loads(out)
    check = next(c for c in doc["checks"] if c["name"] == "margin_in_wind")
    assert "separation" in check["message"] and "Sustainer" in check["message"]
    staged = staged_flight(TWO_STAGE, ({}, ()), Launch(rail_length=doc["rail_exit"]["rail_length"],
                                                       wind=Wind(speed=5.0)))
    boost = staged.phases[0]
    exit_height = 1.0 * doc["rail_exit"]["rail_length"]   # a vertical rail: the rail exit's height above it
    crosswind = Wind(speed=5.0).mean_speed(exit_height)
    assert math.degrees(boost.alpha_max) == pytest.approx(
        math.degrees(math.atan2(crosswind, doc["rail_exit"]["speed"])), abs=1.5)
    assert staged.flight.dynamics.alpha_max < boost.alpha_max
    alpha, mach = map(float, re.search(r"at α ([\d.]+)° \(Mach ([\d.]+)\), the most the stack",
                                       check["message"]).groups())
    assert alpha == pytest.approx(math.degrees(boost.alpha_max), abs=0.06)
    # the CP there at the boost's own Mach there, just off the rail (not the analysis's 0.3)
    assert mach == pytest.approx(boost.alpha_max_mach, abs=0.006) and boost.alpha_max_mach < 0.2


def test_analyze_in_wind_quotes_the_sustainers_least_margin_not_an_arbitrary_sample(run_cli):
    """The sustainer's figure in margin_in_wind was its margin where its α peaked, but its α stays about 0 in a wind
    so the peak fell on any sample: 2.14, 2.60 cal at 4, 8 m/s (Mach 0.38-0.42), above the 1.78 cal margin_stage_1
    judges at its ignition. It is now the least margin over its flight to apogee (each sample's CP at its α and
    Mach, its CG then): the same point whatever the wind, and no more than the still air's least."""
    figures = []
    for wind in ("4 m/s", "8 m/s"):
        code, out, err = run_cli("analyze", TWO_STAGE_TOML, "--wind", wind, "--json")
        assert code == 0, err
        checks = {c["name"]: c for c in json.loads(out)["checks"]}
        message = checks["margin_in_wind"]["message"]
        figure = float(re.search(r"and ([\d.]+) cal at α [\d.]+° \(Mach [\d.]+, [^)]*\), the least '[^']+' has",
                                 message).group(1))
        assert figure <= checks["margin_stage_1"]["value"] + 0.02, message
        figures.append(figure)
    assert figures[0] == pytest.approx(figures[1], abs=0.03), figures


def test_a_staged_design_s_recovery_is_checked_on_its_staged_flight_alone(monkeypatch):
    """The recovery checks of a staged design are its last upper stage's staged flight's: the stack's own
    recovery flight (on its booster's charge) is not flown at all, and the facts are the staged flight's."""
    import tomllib

    import windtunnel.checks as checks
    from windtunnel.inputs import design, design_stages
    from windtunnel.studies.assess import Conditions, assess, staged_flight

    def never(*args, **kwargs):
        raise AssertionError("the stack's memo recovery flight was flown")
    monkeypatch.setattr(checks, "_flight", never)
    path = Path(__file__).parents[1] / "examples" / "two_stage.toml"
    data = tomllib.loads(path.read_text())
    rocket = design.from_dict(data, str(path), base=path.parent)
    stack = design_stages.stack_of(data, str(path), path.parent)
    result = assess(rocket, stack=stack)
    staged = staged_flight(stack, Conditions())[0]
    facts = result.extras["flight_facts"]
    assert facts["method"] == "staged rigid"
    assert facts["apogee_altitude"] == staged.flight.apogee.altitude
    assert facts["landing_time"] == staged.flight.landing.time + staged.offset
    assert any(c.name == "descent_rate" for c in result.checks)


TWO_STAGE_TOML = Path(__file__).parents[1] / "examples" / "two_stage.toml"


def test_an_upper_stage_lit_slow_by_a_booster_motor_with_a_delay_is_no_go(run_cli, tmp_path):
    """`--motor 2=C6-5` in the booster: its charge lights the sustainer 5 s after burnout, at 2.1 m/s near the
    stack's apogee (in a wind, fired sideways), and analyze said GO. The lighting is checked (staging_2): below
    the rail-exit guideline it fails and names the delay; a -3 motor lighting it coasting at 24 m/s warns; the
    example's -0 booster lights it at 86 m/s, as the separation the staged flight reports."""
    def staging(*args, design=TWO_STAGE_TOML):
        code, out, err = run_cli("analyze", design, "--json", *args)
        assert code == 0, err
        data = json.loads(out)
        return data, {c["name"]: c for c in data["checks"]}["staging_2"]
    data, check = staging()
    assert check["status"] == "pass" and check["value"] > 15
    code, out, _ = run_cli("fly", TWO_STAGE_TOML, "--json")
    phase = json.loads(out)["flight"]["phases"][0]
    assert check["value"] == pytest.approx(phase["separation"]["speed"], rel=1e-9)
    data, check = staging("--motor", "2=C6-5")
    assert data["ready"] == "no-go" and check["status"] == "fail" and check["value"] < 15
    assert "has a 5 s delay: a booster's motor has none" in check["message"]
    data, check = staging("--motor", "2=C6-3")
    assert check["status"] == "warn" and check["value"] > 15 and "3 s delay" in check["message"]
    # lit by electronics at the booster's burnout, the booster's delay times only its own charge: no word of it
    timed = tmp_path / "timed.toml"
    timed.write_text(TWO_STAGE_TOML.read_text().replace('name = "sustainer"\n', 'name = "sustainer"\n'
                                                        'ignition = "burnout"\n', 1))
    data, check = staging("--motor", "2=C6-5", design=timed)
    assert check["status"] == "pass" and check["value"] > 15 and "delay" not in check["message"], check


def test_the_lighting_is_judged_where_the_stage_lights_and_on_the_days_rail(run_cli, tmp_path):
    """Three GOs its own flight contradicted. A sustainer separated at burnout and lit by a timer 4 s later was
    judged at the separation (86.2 m/s) where it lights coasting at 13.5 m/s; a 29° rail was flown vertical by
    analyze (568 m, deploying at 12.4 m/s) where fly flies it (400 m, 28.9 m/s); the tilt was the ground track's
    (19° in a 7 m/s wind) where the axis, along the airspeed, leans 25°."""
    def checks(design, *args):
        code, out, err = run_cli("analyze", design, "--json", *args)
        assert code == 0, err
        return {c["name"]: c for c in json.loads(out)["checks"]}
    text = TWO_STAGE_TOML.read_text()
    late = tmp_path / "late.toml"
    late.write_text(text.replace('name = "sustainer"\n', 'name = "sustainer"\nignition = "burnout"\n'
                                 'ignition_delay = 4\n', 1).replace("# separation = \"upper_ignition\"",
                                                                     'separation = "burnout"\n#', 1))
    check = checks(late)["staging_2"]
    code, out, _ = run_cli("fly", late, "--json")
    staged = json.loads(out)["flight"]
    lit = staged["phases"][0]["separation"]
    assert check["status"] == "fail" and check["value"] < 15 < lit["speed"], (check, lit)
    said = run_cli("fly", late)[1]   # fly says it too, beside the separation
    assert f"the stage above lights at 5.86 s, 263 m, {check['value']:.1f} m/s through the air" in said, said
    tilted = tmp_path / "tilted.toml"
    tilted.write_text(text + '\n[launch]\nrail_angle = 29\n')
    found = checks(tilted)
    code, out, _ = run_cli("fly", tilted, "--json")
    flown = json.loads(out)["flight"]["upper_stage"]
    assert found["deployment_speed"]["value"] == pytest.approx(flown["ejection"]["speed"], rel=1e-9)
    assert found["deployment_speed"]["status"] == "warn" and found["staging_2"]["status"] == "warn"
    upright, windy = checks(TWO_STAGE_TOML)["staging_2"], checks(TWO_STAGE_TOML, "--wind", "7")["staging_2"]
    assert "0° from the vertical" in upright["message"] and "25° from the vertical" in windy["message"], windy


def test_a_sustainer_motor_loose_in_its_mount_is_warned_as_a_single_stages_is(run_cli):
    """`--motor 1=C6-4` flies Apogee's 13 mm C6 in the sustainer's 18 mm mount: motor_fit said only that the
    booster's C6 fits. A carried motor's warning is now the row's, as a single stage's loose motor is."""
    code, out, err = run_cli("analyze", TWO_STAGE_TOML, "--json", "--motor", "1=C6-4", "--motor", "2=C6-0")
    assert code == 0, err
    fit = {c["name"]: c for c in json.loads(out)["checks"]}["motor_fit"]
    assert fit["status"] == "warn" and "13 mm C6 carried unlit in" in fit["message"] and "sits loose" in fit["message"]


def test_a_staged_flight_in_wind_has_its_turn_from_the_rail_checked(run_cli):
    """flight_path was read of single-stage flights only: a stack turning into the wind was not. It is the
    turn from the launch rail by the last stage's burnout: off a vertical rail, the angle from the vertical of
    the sustainer's velocity at its burnout (read here from its samples), and it grows with the wind."""
    from windtunnel.judging.analysis import staged_flight
    from windtunnel.flight.trajectory import Launch
    from windtunnel.flight.wind import Wind

    def path(speed):
        code, out, err = run_cli("analyze", TWO_STAGE_TOML, "--wind", f"{speed} m/s", "--json")
        assert code == 0, err
        return next(c for c in json.loads(out)["checks"] if c["name"] == "flight_path")
    light, strong = path(5), path(9)
    staged = staged_flight(TWO_STAGE_TOML, ({}, ()), Launch(rail_length=1.0, wind=Wind(speed=9.0)))
    f = staged.flight
    tb = f.burnout.time
    v = [float(np.interp(tb, f.t, c)) for c in (f.vx, f.vy, f.vz)]
    from_vertical = math.degrees(math.acos(v[2] / math.sqrt(sum(c * c for c in v))))
    assert strong["value"] == pytest.approx(from_vertical, abs=1.0)
    assert light["status"] == "pass" and strong["status"] == "warn" and light["value"] < 30 < strong["value"]
    assert f"sustainer motor's burnout ({tb + staged.offset:.2f} s)" in strong["message"]
