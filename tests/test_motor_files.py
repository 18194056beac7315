"""RASP .eng parsing and the bundled motor library."""
import numpy as np
import pytest

from windtunnel.inputs import motors
from windtunnel.model import Motor

C6 = """; comment
C6 18 70 0-3-5-7 0.0108 0.0231 ES
0.5 10.0
1.0 10.0
1.5 0.0
"""


def test_parse_header_and_curve():
    m = motors.parse_eng(C6, "c6.eng")[0]
    assert (m.designation, m.manufacturer, m.delays) == ("C6", "Estes", ("0", "3", "5", "7"))
    assert (m.diameter, m.length) == pytest.approx((0.018, 0.070))
    assert m.time[0] == 0.0 and m.thrust[0] == 0.0      # the curve starts from zero thrust at t = 0
    # trapezoids: 0→0.5 s ramp to 10 N (2.5 N·s), 0.5→1 s at 10 N (5), 1→1.5 s ramp down (2.5)
    assert m.total_impulse == pytest.approx(10.0)
    assert m.burn_time == pytest.approx(1.5)
    assert m.average_thrust == pytest.approx(10.0 / 1.5)
    assert m.impulse_class == "C"


def test_propellant_burns_in_proportion_to_impulse():
    m = motors.parse_eng(C6)[0]
    assert m.mass_at(0.0) == pytest.approx(0.0231)
    assert m.mass_at(0.5) == pytest.approx(0.0231 - 0.0108 * 2.5 / 10)
    assert m.mass_at(1.0) == pytest.approx(0.0231 - 0.0108 * 7.5 / 10)
    assert m.mass_at(5.0) == pytest.approx(0.0231 - 0.0108)


@pytest.mark.parametrize("impulse, letter", [(0.3, "1/8A"), (0.5, "1/4A"), (1.0, "1/2A"), (2.0, "A"), (2.6, "B"), (9.9, "C"),
                                             (20, "D"), (40, "E"), (80, "F"), (160, "G"), (5000, "L")])
def test_impulse_class_letters(impulse, letter):
    """NFPA 1122/1127: A is 1.25–2.5 N·s and each letter doubles."""
    t = (0.0, 1.0, 2.0)
    m = Motor("x", "y", 0.018, 0.07, ("0",), 0.001, 0.01, t, (0.0, impulse, 0.0))
    assert m.impulse_class == letter


def test_library_lookup_with_delay():
    motor, delay = motors.find("C6-5")
    assert (motor.designation, motor.manufacturer, delay) == ("C6", "Estes", 5.0)
    assert motors.find("C6", "Quest")[0].manufacturer == "Quest"
    assert motors.split_designation("G80-P") == ("G80", None)
    with pytest.raises(KeyError):
        motors.find("C6-9")


def test_library_lookup_is_the_first_library_motor_of_the_designation():
    """``find`` (by its index of designations) gives what a scan of the whole library gives: the first motor
    whose designation without its delay matches, in any case and with spaces ignored."""
    library = motors.library()
    for asked in ("C6-5", "c6", "D12-3", "f 32-6", "M1939W", "1/2A6-2"):
        base = motors.split_designation(asked)[0].upper().replace(" ", "")
        first = next(m for m in library if motors.split_designation(m.designation)[0].upper() == base)
        assert motors.find(asked)[0] is first, asked
    assert motors.of_base("NO SUCH") == ()


def test_whole_database_loads():
    found = motors.search()
    assert len(found) >= 880
    assert all(m.total_impulse > 0 and np.all(np.diff(m.time) > 0) for m in found)
