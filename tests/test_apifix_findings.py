"""Findings of recheck16 on the Python API's arguments, the launch site of a certified G and a unit-slip hint."""
import pytest

import windtunnel

from conftest import EXAMPLES

ALPHA = EXAMPLES / "alpha.toml"


def refusal(call) -> str:
    with pytest.raises(windtunnel.InputError) as refused:
        call()
    return str(refused.value)


def test_the_api_s_cg_is_held_to_the_command_s_point_inside_the_rocket(run_cli):
    """analyze(cg=7.5) (inches meant) was judged unstable at −303 cal, cg=0.01 overstable at 8.9 cal, where --cg
    refuses each as no point inside the 270 mm rocket: the API now refuses them in --cg's own words."""
    said = refusal(lambda: windtunnel.analyze(ALPHA, cg=7.5))
    assert said == ('cg: 7.5 m is not a point inside this 270 mm rocket (0.027–0.27 m); did you mean "7.5 in"? '
                    "(the API takes metres)")
    command = run_cli("analyze", ALPHA, "--cg", "7.5 m")
    assert command[0] == 2 and said.removeprefix("cg: ").removesuffix(" (the API takes metres)") in command[2]
    assert refusal(lambda: windtunnel.analyze(ALPHA, cg=0.01)).startswith("cg: 0.01 m is not a point inside")
    assert refusal(lambda: windtunnel.fly(ALPHA, launch_cg=0.5)).startswith("launch_cg: 0.5 m is not a point inside")
    assert refusal(lambda: windtunnel.analyze(ALPHA, cg="0.2")) == \
        "cg: expected a length in metres from the nose tip, got '0.2'"
    assert windtunnel.analyze(ALPHA, cg=0.2).verdict == "marginal"   # a point inside it is judged there


def test_every_api_argument_is_held_to_its_command_s_option_in_one_input_error(tmp_path):
    """fly(delay="5") was a TypeError, delay=nan "min() arg is an empty sequence", delay=-1 flown ejecting in the burn,
    Wind(from_bearing="W") a TypeError, Wind(profile="cubic") a ValueError, load(units="furlong") a KeyError, a
    misspelt option a TypeError, pivot(pivots=10**7) ran out of memory: each is now one InputError naming the argument,
    held by its command's own option (the same range and words as the command line's)."""
    from windtunnel.flight.trajectory import Launch
    from windtunnel.flight.wind import Wind
    from windtunnel.stability import Thresholds
    gif = tmp_path / "p.gif"
    cases = [(lambda: windtunnel.fly(ALPHA, delay="5"), "delay: expected a number, got '5'"),
             (lambda: windtunnel.fly(ALPHA, delay=float("nan")), "delay: nan is not a finite number."),
             (lambda: windtunnel.fly(ALPHA, delay=-1), "delay: -1.0 is not in the range 0.0<=x<=60.0."),
             (lambda: windtunnel.fly(ALPHA, delay=-3), "delay: -3.0 is not in the range 0.0<=x<=60.0."),
             (lambda: windtunnel.fly(ALPHA, eject="later"), "eject: 'later' is not one of 'delay', 'apogee', 'none'."),
             (lambda: windtunnel.fly(ALPHA, dt=0.01), "dt: is the time step of method='memo's fixed-step recipe"),
             (lambda: windtunnel.fly(ALPHA, rtol=-1), "rtol: -1 is outside 1e-10–0.001"),
             (lambda: windtunnel.fly(ALPHA, dleay=5), "dleay: is not an option of windtunnel.fly"),
             (lambda: Launch(wind=Wind(speed=5, from_bearing="W")),
              "Wind.from_bearing: expected degrees clockwise from north, got 'W' (W is 270)"),
             (lambda: Wind(profile="cubic"), "Wind.profile: unknown wind profile 'cubic' (choose from power, log"),
             (lambda: windtunnel.fly(ALPHA, Launch(wind=Wind(speed=3, turbulence=0.1, seed=-1))),
              "launch.wind.seed: -1 is not in the range x>=0."),
             (lambda: windtunnel.analyze(ALPHA, thresholds=Thresholds(0.0, 2.0, 1.5)),
              "thresholds.overstable: must be larger than thresholds.stable (1.5 ≤ 2)"),
             (lambda: windtunnel.pivot(ALPHA, pivots=10**7), "pivots: 10000000 is not in the range 2<=x<=100000."),
             (lambda: windtunnel.pivot(ALPHA, displacements=(15, 100)),
              "displacements[1]: 100.0 is not in the range 0.0<x<=90.0."),
             (lambda: windtunnel.pivot(ALPHA, alpha=[0.0, 3.0]), "alpha: the α grid rises from 0"),
             (lambda: windtunnel.demo(ALPHA, gif, fps=float("nan")), "fps: nan is not a finite number."),
             (lambda: windtunnel.demo(ALPHA, gif, speed=0), "speed: 0 m/s is outside 0.1–100 m/s"),   # demo --speed's
             (lambda: windtunnel.report(ALPHA, tmp_path / "r.pdf", paper="a3"), "paper: 'a3' is not one of"),
             (lambda: windtunnel.export(ALPHA, tmp_path / "a.stl", unit="furlong"), "unit: 'furlong' is not one of"),
             (lambda: windtunnel.load("meshes/alpha.stl", units="furlong"),
              "meshes/alpha.stl: units: 'furlong' is not one of 'mm', 'cm', 'm', 'in', 'ft'.")]
    for call, line in cases:
        assert refusal(call).startswith(line), (line, refusal(call))
    assert not gif.exists()


def test_the_api_s_delay_range_is_the_command_s(run_cli):
    """One rule: the function's refusal is the command's, but the name of the argument."""
    said = refusal(lambda: windtunnel.fly(ALPHA, delay=61))
    command = run_cli("fly", ALPHA, "--delay", "61")
    assert command[0] == 2 and said.removeprefix("delay: ") in command[2]


def test_a_motor_certified_a_g_takes_the_small_high_power_site_its_class_does(run_cli, tmp_path):
    """analyze heavy2.toml --motor G138T-14 (1.32 kg, apogee 535 m) called its 166.7 N·s curve class G, yet held it at
    1,500 ft: its certified 160 N·s failed the exception's strict "< 160". Its class decides it, said in the row."""
    import json
    heavy = tmp_path / "heavy.toml"   # the example with a 700 g avionics bay: 1.32 kg, low enough for 610 m
    text = (EXAMPLES / "big_vonkarman.toml").read_text()
    heavy.write_text(text.replace('name = "avionics bay"\nmass = 60', 'name = "avionics bay"\nmass = 700'))
    assert heavy.read_text() != text
    code, out, err = run_cli("analyze", heavy, "--motor", "G138T-14", "--json")
    assert code == 0, err
    row = next(c for c in json.loads(out)["checks"] if c["name"] == "launch_site")
    assert row["message"].startswith("At least 1,000 ft (305 m) for 167 N·s installed, class G (as certified, "
                                     "160 N·s: what the codes' limits are read in), under 1,500 g and flying to ")
    assert "(NAR High Power Rocket Safety Code)" in row["message"]


def test_a_position_written_with_its_unit_gets_no_unit_slip_hint(run_cli, tmp_path):
    """A [[mass]] of "2 oz" at position = "1 in" in the Alpha (a mm file) was asked 'did you mean 25.4 cm?': the user
    wrote the unit. A bare 25.4 (the file's mm) is still asked."""
    text = (EXAMPLES / "alpha.toml").read_text()
    rows = {}
    for position in ('"1 in"', "25.4"):
        design = tmp_path / f"m{len(rows)}.toml"
        design.write_text(text + f'\n[[mass]]\nname = "weight"\nmass = "2 oz"\nposition = {position}\n')
        code, out, err = run_cli("analyze", design)
        rows[position] = next(line for line in out.splitlines() if line.strip().startswith("size "))
    said = "'weight' (56.7 g) is placed 25.4 mm from the nose tip, where the rocket has no room for it"
    assert said in rows['"1 in"'] and rows['"1 in"'].endswith("check its position.")
    assert said in rows["25.4"] and rows["25.4"].endswith("check its position; did you mean 25.4 cm?")


def test_a_motor_path_pivot_positions_and_a_constant_drag_are_held_in_one_input_error():
    """load(motors=Path("Estes_C6.eng")) was a TypeError deep inside (the same file as a str flew), motors=5 another;
    pivot(pivots=[0.2]) and alpha=[0] were pivot.sweep's raw ValueErrors; fly(drag=ConstantDrag(nan, A)) was "cannot
    convert float NaN to integer", a C_D of -0.5 a KeyError 'landing', an area of 0 flew drag-free to 1,473 m."""
    from pathlib import Path

    from windtunnel.flight.drag import ConstantDrag
    eng = Path(__file__).resolve().parents[1] / "src" / "windtunnel" / "data" / "motors" / "Estes_C6.eng"
    assert windtunnel.load(ALPHA, motors=eng).motor.motor == windtunnel.load(ALPHA, motors=str(eng)).motor.motor
    assert windtunnel.load(ALPHA, motors=[eng]).motor.motor.designation == "C6"
    area = windtunnel.load(ALPHA).reference_area
    cases = [(lambda: windtunnel.load(ALPHA, motors=5), "motors: expected a motor as --motor takes one"),
             (lambda: windtunnel.pivot(ALPHA, pivots=[0.2]), "pivots: expected two or more positions rising"),
             (lambda: windtunnel.pivot(ALPHA, pivots=[0.2, 0.15]), "pivots: expected two or more positions rising"),
             (lambda: windtunnel.pivot(ALPHA, alpha=[0.0]), "alpha: the α grid rises from 0"),
             (lambda: windtunnel.fly(ALPHA, drag=ConstantDrag(float("nan"), area)), "drag.value: must be a finite"),
             (lambda: windtunnel.fly(ALPHA, drag=ConstantDrag(-0.5, area)), "drag.value: -0.5 is outside 0.01–5"),
             (lambda: windtunnel.fly(ALPHA, drag=ConstantDrag(0.5, 0.0)), "drag.reference_area: expected an area")]
    for call, line in cases:
        assert refusal(call).startswith(line), (line, refusal(call))


def test_json_md_names_the_dynamic_stability_keys_fly_s_function_lacks(run_cli):
    """docs/json.md said windtunnel.fly(…).to_dict() is fly --json's `flight`: its dynamic_stability rows lack the
    margin_cal, alpha_deg and margin_at_alpha_cal fly --json adds (commands/fly._stability_margins)."""
    import json
    from pathlib import Path
    row = next(line for line in (Path(__file__).resolve().parents[1] / "docs" / "json.md").read_text().splitlines()
               if line.startswith("| Python API"))
    printed = json.loads(run_cli("fly", ALPHA, "--json")[1])["flight"]["dynamic_stability"]
    own = windtunnel.fly(ALPHA).to_dict()["dynamic_stability"]
    lacking = {key for name, keys in printed.items() for key in set(keys) - set(own[name])}
    assert lacking and all(f"`{key}`" in row for key in lacking) and "`dynamic_stability` rows'" in row, lacking
