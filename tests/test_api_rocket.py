"""A Rocket built in code, held to what a design file is held to (api_rocket.py); and the loaded .ork's saved wind."""
from __future__ import annotations

from dataclasses import replace

import pytest

import windtunnel
from windtunnel import BodySegment, FinSet, MassItem, MotorMount, Recovery, Rocket, Structure

from conftest import EXAMPLES, ROOT

R = 0.025


def hand_rocket(*masses: MassItem) -> Rocket:
    """A 50 mm cone + tube + 4 trapezoidal fins on a C6-5, built in code as a notebook builds it."""
    from windtunnel.inputs.motor_file import load
    nose = BodySegment("nose", "cone", 0.0, 0.10, 0.0, R, "conical", structure=Structure(density=1050, thickness=0.002))
    tube = BodySegment("body", "tube", 0.10, 0.40, R, R, structure=Structure(density=680, thickness=0.001))
    fins = FinSet("fins", 4, ((0, 0), (0.03, 0.05), (0.07, 0.05), (0.08, 0)), 0.42, 0.003, R, kind="trapezoidal",
                  structure=Structure(density=160))
    motor = load(ROOT / "src" / "windtunnel" / "data" / "motors" / "Estes_C6.eng")
    return Rocket("hand", (nose, tube), (fins,), (MassItem("chute", 0.01, 0.2), *masses),
                  MotorMount(motor, 0.5, 5.0, bore=0.019), Recovery(diameter=0.4))


def refused(rocket, match: str) -> None:
    for call in (windtunnel.analyze, windtunnel.assess, windtunnel.pivot):
        with pytest.raises(windtunnel.InputError, match=match):
            call(rocket)


def test_a_nan_or_negative_mass_built_in_code_is_refused_not_left_out():
    """A 60 g tail camera of mass NaN (an empty spreadsheet cell) or -0.06 was left out in silence (mass parts are
    summed where their mass > 0): GO at 1.60 cal, where with its mass the rocket is 0.38 cal, a no-go. A design file
    refuses both; so does the API now, naming the part."""
    camera = MassItem("tail camera", 0.06, 0.46)
    with_it = windtunnel.assess(hand_rocket(camera))
    without = windtunnel.assess(hand_rocket())
    assert with_it.ready == "no-go" and without.ready == "go"
    assert with_it.launch.mass == pytest.approx(without.launch.mass + 0.06)
    refused(hand_rocket(replace(camera, mass=float("nan"))), r"Rocket.masses\[1\] \('tail camera'\).mass: must be "
                                                            "a finite number")
    refused(hand_rocket(replace(camera, mass=-0.06)), r"masses\[1\] \('tail camera'\).mass: -0.06: expected a mass")
    tube = hand_rocket().body[1]
    for density in (float("nan"), -680.0):   # the tube's 41.9 g left out the same way
        bad = replace(hand_rocket(), body=(hand_rocket().body[0], replace(tube, structure=Structure(density=density))))
        refused(bad, r"Rocket.body\[1\] \('tube'\).structure.density")


def test_a_rocket_built_with_lists_is_refused_not_kept_stale():
    """Rocket(…, masses=[…]) analysed, then the list appended to: the next analysis read the kept parts of the
    first (1.60 cal, with a 60 g camera appended), and assess of it was a raw TypeError."""
    rocket = hand_rocket()
    listed = replace(rocket, masses=list(rocket.masses))
    refused(listed, r"Rocket.masses: is a list: a Rocket's parts are a tuple")
    refused(replace(rocket, masses=(m for m in rocket.masses)), "Rocket.masses: is a generator")
    fins = replace(rocket.fins[0], planform=[list(p) for p in rocket.fins[0].planform])
    refused(replace(rocket, fins=(fins,)), "Rocket.fins: holds a list")


def test_parts_that_do_not_stack_or_fit_are_refused_in_one_line():
    """The Alpha's nose lengthened by dataclasses.replace, its tube left at 70 mm, read GO at 1.83 cal (30 mm
    overlap; its design file: 2.15 cal), a 40 mm nose's 30 mm gap GO at 1.35 (1.11 cal and a wind warning); fins
    on a body_radius of the diameter moved the CP 6 mm aft, GO; a fin count 0 or 4.0, a NaN length or an empty
    body were raw ZeroDivisionError, TypeError, IndexError, ValueError."""
    alpha = windtunnel.load(EXAMPLES / "alpha.toml")
    nose, tube = alpha.body
    refused(replace(alpha, body=(replace(nose, length=0.10), tube)),
            r"Rocket.body\[1\] \('body'\).x0: 0.07 m: 30 mm inside 'nose', which ends at 0.1 m")
    refused(replace(alpha, body=(replace(nose, length=0.04), tube)), "a 30 mm gap behind 'nose', which ends at 0.04 m")
    rocket = hand_rocket()
    fins = rocket.fins[0]
    refused(replace(rocket, fins=(replace(fins, body_radius=2 * R),)), r"body_radius: 50 mm, but the body's radius")
    for count in (0, 4.0, True):
        refused(replace(rocket, fins=(replace(fins, count=count),)), r"fins\[0\] \('fins'\).count: expected a whole")
    refused(replace(rocket, body=(rocket.body[0], replace(rocket.body[1], length=float("nan")))), "length: must be")
    refused(replace(rocket, body=()), "Rocket.body: is empty")
    refused(replace(rocket, body=(rocket.body[0], replace(rocket.body[1], kind="tube"))), "'tube' is none of")
    refused(replace(rocket, body=(replace(rocket.body[0], shape="ogiv"), rocket.body[1])), "shape: 'ogiv' is none")


def test_every_loaded_rocket_passes_the_check():
    """What the readers give is what a file may hold: a design, a mesh and an .ork pass (a scan of every example,
    test input and real mesh, 76 rockets, found none refused; every API test passes loaded Rockets through it)."""
    from windtunnel.api_rocket import checked
    for path in (EXAMPLES / "two_stage.toml", ROOT / "meshes" / "alpha.stl",
                 ROOT / "tests" / "data" / "ork" / "pods-airframes-and-winglets.ork"):
        rocket = windtunnel.load(path)
        assert checked(rocket) is rocket, path


def test_a_loaded_ork_rocket_is_judged_in_its_saved_wind_as_its_path_is(run_cli):
    """assess(load(path)) of the 3D-printable .ork, the README's flow, read a bare GO ("1 warning, the first: In the
    lightest crosswind …") where assess(path) and analyze lead with "NO-GO in the wind of OpenRocket's saved
    simulation" (0.64 cal there), and its report left that out; load(path, config=2) is judged in configuration 2's
    saved runs, as analyze --config 2."""
    import json
    from windtunnel.api import _assessed
    path = ROOT / "tests" / "data" / "ork" / "3d-printable-nose-cone-and-fins.ork"
    rocket = windtunnel.load(path)
    got = windtunnel.assess(rocket).to_dict()
    assert got == windtunnel.assess(path).to_dict()
    assert got["ready_reason"].startswith("Judged in the wind of OpenRocket's saved simulation")
    assert "saved_wind" in [c.name for c in _assessed(windtunnel.analyze(rocket)).checks]   # report(Analysis)'s
    assert "saved_wind" not in [c.name for c in windtunnel.assess(rocket, launch=windtunnel.Launch()).checks]
    simple = ROOT / "tests" / "data" / "ork" / "a-simple-model-rocket.ork"
    printed = json.loads(run_cli("analyze", simple, "--config", "2", "--json")[1])
    assert json.loads(windtunnel.to_json(windtunnel.assess(windtunnel.load(simple, config=2)))) == printed


def test_a_motor_built_in_code_is_held_as_a_thrust_curve_file_is():
    """A Motor whose propellant outweighs it (a burnout mass below 0) hung assess for minutes; a NaN in its curve was
    said as "the drag is far larger than the rocket's weight"; a list for the curve was "unhashable type: 'list'"."""
    rocket = hand_rocket()
    motor = rocket.motor.motor

    def with_motor(**changes):
        return replace(rocket, motor=replace(rocket.motor, motor=replace(motor, **changes)))
    with pytest.raises(windtunnel.InputError, match=r"Rocket.motor.motor.propellant_mass: 0.0462 kg, more than"):
        windtunnel.analyze(with_motor(propellant_mass=2 * motor.total_mass))   # (analyze: no flight to hang in)
    refused(with_motor(thrust=motor.thrust[:3] + (float("nan"),) + motor.thrust[4:]),
            r"Rocket.motor.motor.thrust\[3\]: must be a finite number")
    refused(with_motor(thrust=list(motor.thrust)), "Rocket.motor: holds a list")
    refused(with_motor(time=motor.time[:-1]), r"Rocket.motor.motor.thrust: expected a number at each of the")
