"""Findings of api (second round) on the Python API: one entry point's checks, the units of its angles."""
import numpy as np
import pytest

import windtunnel

from conftest import EXAMPLES

ALPHA = EXAMPLES / "alpha.toml"


def refusal(call) -> str:
    with pytest.raises(windtunnel.InputError) as refused:
        call()
    return str(refused.value)


def test_pivot_run_holds_its_arguments_as_pivot_does_and_names_a_degrees_alpha_grid():
    """windtunnel.pivot.run (the README's "= windtunnel.pivot.run") skipped pivot()'s checks: alpha=[0, 1, 2, 3]
    (degrees meant, radians taken) said "restoring: returns to 0° from any angle up to 171.887°", pivots=[0.2] was a
    raw ValueError. Now run holds them (one place; pivot calls it): one InputError naming the argument, both
    readings of a grid of degrees, and of a displacement in radians."""
    rocket = windtunnel.load(ALPHA)
    for call in (windtunnel.pivot.run, windtunnel.pivot):
        said = refusal(lambda: call(rocket, alpha=[0, 1, 2, 3]))
        assert said.startswith("alpha: the α grid rises from 0") and "alpha is in radians" in said
        assert "[0, 1, 2, 3] reads as degrees (0–3°, as radians 0–171.9°)" in said
        assert "reads as degrees (0–90°" in refusal(lambda: call(rocket, alpha=list(range(0, 91, 5))))
        assert "reads as degrees" in refusal(lambda: call(rocket, alpha=[0.0, 0.5, 1.0, 2.5]))   # past π/2
        said = refusal(lambda: call(rocket, displacements=(0.2618, 1.5708)))
        assert said.startswith("displacements[0]: 0.2618 reads as radians (0.2618 rad = 15°")
        assert refusal(lambda: call(rocket, pivots=[0.2])).startswith("pivots: expected two or more positions")
        assert refusal(lambda: call(rocket, mach=3.5)).startswith("mach: 3.5 is outside 0–3")
    grid = np.radians(np.arange(0.0, 91.0, 5.0))   # the same grid in radians runs, the same by either call
    assert windtunnel.pivot.run(rocket, alpha=grid).to_dict() == windtunnel.pivot(rocket, alpha=grid).to_dict()
    assert windtunnel.pivot.run(rocket, displacements=(15, 90)).low_alpha.cp == pytest.approx(0.215, abs=5e-4)


def test_a_fin_angle_in_degrees_where_radians_are_taken_is_refused_with_both_readings():
    """FinSet(cant=5) (5° meant) was taken as 5 rad = 286° with no word, where a design file holds its cant to ±30°.
    Now the Rocket check holds a FinSet's cant and roll (radians) to the design file's bounds, naming the field and
    both readings; the docstrings say each angle's unit."""
    import dataclasses

    rocket = windtunnel.load(ALPHA)
    fins = rocket.fins[0]
    said = refusal(lambda: windtunnel.analyze(dataclasses.replace(rocket, fins=(dataclasses.replace(fins, cant=5),))))
    assert ".fins[0] ('3 trapezoidal fins').cant: 5 rad = 286.5°, outside -30–30° (a fin cant angle)" in said
    assert "if 5° is meant, give math.radians(5) = 0.08727 rad" in said
    said = refusal(lambda: windtunnel.pivot(dataclasses.replace(rocket, fins=(dataclasses.replace(fins, roll=45),))))
    assert ".roll: 45 rad = 2578°, outside -360–360°" in said
    small = dataclasses.replace(rocket, fins=(dataclasses.replace(fins, cant=0.05, roll=0.7),))   # radians: taken
    assert windtunnel.analyze(small).launch_margin.calibers > 0
    from windtunnel import api
    assert "**radians**" in windtunnel.FinSet.__doc__ and "(degrees)" in windtunnel.analyze.__doc__
    assert "``alpha`` in radians" in api.pivot.__doc__ and "the α grid in radians" in windtunnel.pivot.run.__doc__


def test_a_motor_built_in_code_with_its_times_in_ms_is_said_so_not_drag():
    """A Motor built in code with its thrust-curve times in ms (the C6's 1.86 s as 1860) was flown to "the flight
    diverges …: the drag is far larger than the rocket's weight (is a part's size wrong?)". Now the Rocket check holds
    its burn to a thrust-curve file's 0.001–100 s and names the slip."""
    import dataclasses

    rocket = windtunnel.load(ALPHA)
    motor = rocket.motor.motor

    def with_times(scale):
        timed = dataclasses.replace(motor, time=tuple(t * scale for t in motor.time))
        return dataclasses.replace(rocket, motor=dataclasses.replace(rocket.motor, motor=timed))
    burn = motor.time[-1]
    for call in (windtunnel.assess, windtunnel.fly):
        said = refusal(lambda: call(with_times(1000.0)))
        assert f"Rocket.motor.motor.time: a burn of {burn * 1000:g} s is outside 0.001–100 s" in said
        assert f"times in ms? (a burn of {burn:g} s)" in said and "drag" not in said
    assert "times in ms" not in refusal(lambda: windtunnel.fly(with_times(1e6)))   # no reading fits: not said
    assert windtunnel.fly(with_times(1.0)).apogee.altitude > 300   # as loaded


def test_pivot_positions_that_find_no_reading_are_refused_not_a_nan():
    """pivot(pivots=[0.15, 0.2]), both ahead of the Alpha's 215 mm low-α CP, gave low_alpha.cp NaN with no word (a
    reading is where the moment changes sign between two pivots). Now one InputError naming pivots says why; positions
    around both readings give them."""
    said = refusal(lambda: windtunnel.pivot(ALPHA, pivots=[0.15, 0.2]))
    assert said.startswith("pivots: [0.15, 0.2] m are all ahead of the model's CP at the displacements[0] 15° (0.215 m")
    assert "give positions on both sides of it" in said
    rocket = windtunnel.load(ALPHA)
    assert "all behind the model's CP" in refusal(lambda: windtunnel.pivot.run(rocket, pivots=[0.23, 0.25]))
    exp = windtunnel.pivot(ALPHA, pivots=[0.15, 0.2, 0.25])
    assert exp.low_alpha.cp == pytest.approx(windtunnel.pivot(ALPHA).low_alpha.cp, abs=1e-3)


def test_fly_of_a_motorless_rocket_built_in_code_says_how_to_give_it_one_in_code():
    """windtunnel.fly of a Rocket built in code with no motor said "add [motor] in the design file, or --motor": it has
    no design file, and Python no --motor. Now it says motor=windtunnel.MotorMount(…) and where a Motor comes from, and
    that way flies; a design file's refusal is as it was."""
    import dataclasses

    from windtunnel.inputs.motors import find
    built = dataclasses.replace(windtunnel.load(ALPHA), motor=None, source="")
    with pytest.raises(ValueError) as refused:
        windtunnel.fly(built)
    said = str(refused.value)
    assert "add motor=windtunnel.MotorMount(motor, x_aft, delay) to the Rocket" in said
    assert 'windtunnel.inputs.motors.find("C6-5")' in said and "design file" not in said and "--motor" not in said
    motor, delay = find("C6-5")
    mounted = dataclasses.replace(built, motor=windtunnel.MotorMount(motor, built.length, delay))
    assert windtunnel.fly(mounted).apogee.altitude > 300
    with pytest.raises(ValueError, match=r"add \[motor\] in the design file, or --motor"):
        windtunnel.fly(dataclasses.replace(built, source=str(ALPHA)))
