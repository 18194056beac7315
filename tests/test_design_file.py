"""The design file format: the issue's example as written, units, defaults and invariances."""
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import EXAMPLES
from windtunnel import analyze, load
from windtunnel.inputs.design import from_dict


def test_the_issue_example_loads_as_written():
    rocket = load(EXAMPLES / "alpha.toml")
    assert rocket.name == "Alpha-like"
    assert rocket.length == pytest.approx(0.270)
    assert rocket.reference_diameter == pytest.approx(0.024)
    fins = rocket.fins[0]
    assert fins.count == 3 and fins.x_root_le == pytest.approx(0.220)   # trailing edge flush with the aft end
    assert fins.body_radius == pytest.approx(0.012)
    assert rocket.masses[0].mass == pytest.approx(0.008) and rocket.masses[0].x == pytest.approx(0.120)
    assert rocket.motor.motor.designation == "C6" and rocket.motor.x_aft == pytest.approx(0.270)
    assert (rocket.length_unit, rocket.mass_unit) == ("mm", "g")


def base(length_unit="mm", scale=1.0, as_strings=False):
    def q(v):
        return f"{v * scale} {length_unit}" if as_strings else v * scale
    return {"units": {"length": "m" if as_strings else length_unit, "mass": "g"},
            "component": [
                {"kind": "nose", "shape": "ogive", "length": q(70), "diameter": q(24), "thickness": q(1.5),
                 "material": "polystyrene"},
                {"kind": "body", "length": q(200), "diameter": q(24), "thickness": q(0.5), "material": "cardboard"},
                {"kind": "transition", "length": q(20), "fore_diameter": q(24), "aft_diameter": q(18),
                 "thickness": q(1), "material": "pla"}],
            "fins": [{"count": 4, "root_chord": q(50), "tip_chord": q(30), "span": q(50), "sweep": q(20),
                      "thickness": q(2), "material": "balsa", "position": q(230)}],
            "mass": [{"mass": 8, "position": q(120)}]}


def summary(rocket):
    a = analyze(rocket)
    return (a.launch.mass, a.launch.cg, a.launch.inertia, a.aero.cp, a.aero.cn_alpha, a.lateral.centroid)


def test_same_rocket_in_other_units_gives_the_same_answers():
    mm = summary(from_dict(base("mm")))
    inch = summary(from_dict(base("in", scale=1 / 25.4)))
    strings = summary(from_dict(base("mm", as_strings=True)))
    assert inch == pytest.approx(mm, rel=1e-9)
    assert strings == pytest.approx(mm, rel=1e-9)


@settings(max_examples=15, deadline=None)
@given(st.floats(0.2, 5.0))
def test_geometric_scaling_laws(k):
    """Scaling every length by k: positions scale by k, masses by k³, inertia by k⁵; CNα and margins keep."""
    a = analyze(from_dict(base("mm")))
    b = analyze(from_dict({**base("mm", scale=k), "mass": []}))
    a0 = analyze(from_dict({**base("mm"), "mass": []}))
    assert b.aero.cp == pytest.approx(k * a.aero.cp, rel=1e-9)
    assert b.aero.cn_alpha == pytest.approx(a.aero.cn_alpha, rel=1e-9)
    assert b.launch.mass == pytest.approx(k**3 * a0.launch.mass, rel=1e-9)
    assert b.launch.inertia == pytest.approx(k**5 * a0.launch.inertia, rel=1e-9)
    assert b.lateral.centroid == pytest.approx(k * a.lateral.centroid, rel=1e-6)


def test_transition_stacks_and_the_boattail_pulls_the_cp_forward():
    data = base()
    with_tail = analyze(from_dict(data))
    data["component"][2]["aft_diameter"] = 24
    straight = analyze(from_dict(data))
    assert with_tail.rocket.length == pytest.approx(0.290)
    assert with_tail.aero.cp < straight.aero.cp


def test_fin_roll_and_cant_are_in_degrees():
    data = base()
    data["fins"][0].update(roll=45, cant="2 deg")
    fins = from_dict(data).fins[0]
    assert fins.roll == pytest.approx(math.pi / 4) and fins.cant == pytest.approx(math.radians(2))


def test_a_mass_item_of_zero_is_no_mass_at_all():
    """"No nose weight" is where a sweep of it starts (``--vary 'mass[0].mass=0 g:30 g:4'``): a zero mass item
    is read, and the rocket's mass and CG are those of the design without it."""
    import tomllib

    from windtunnel import mass
    data = tomllib.loads((EXAMPLES / "alpha.toml").read_text())
    without = dict(data, mass=data["mass"][1:])
    data["mass"][0]["mass"] = 0
    a, b = (mass.at_time(from_dict(d, "alpha.toml", EXAMPLES), 0.0) for d in (data, without))
    assert a.mass == b.mass and a.cg == pytest.approx(b.cg, rel=1e-12)


@pytest.mark.parametrize("angle", ["35 deg", "35°", "-10 degrees"])
def test_a_sweep_angle_is_the_sweep_length_span_tan_angle(angle, tmp_path):
    """OpenRocket and plans give a fin's sweep as its leading edge's angle: "35 deg" was an unknown length unit."""
    text = (EXAMPLES / "alpha.toml").read_text()
    degrees = float(angle.split()[0].rstrip("°"))
    as_angle, as_length = tmp_path / "angle.toml", tmp_path / "length.toml"
    as_angle.write_text(text.replace("sweep = 20 ", f'sweep = "{angle}" '))
    as_length.write_text(text.replace("sweep = 20 ", f"sweep = {50 * math.tan(math.radians(degrees))!r} "))
    (fins,) = load(as_angle).fins
    assert fins.points[1, 0] == pytest.approx(0.05 * math.tan(math.radians(degrees)), rel=1e-12)
    assert analyze(load(as_angle)).launch_margin.calibers == pytest.approx(
        analyze(load(as_length)).launch_margin.calibers, rel=1e-12)
