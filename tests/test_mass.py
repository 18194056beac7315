"""Mass properties of simple solids against hand calculations."""
import math
from pathlib import Path

import pytest

from windtunnel import mass
from windtunnel.inputs.design import from_dict

RHO = 1000.0


def rocket(nose=None, body=None, fins=None, masses=(), motor=None):
    data = {"component": [nose or {"kind": "nose", "shape": "conical", "length": 0.1, "diameter": 0.04,
                                   "density": RHO},
                          body or {"kind": "body", "length": 0.3, "diameter": 0.04, "thickness": 0.001,
                                   "density": RHO}],
            "mass": list(masses)}
    if fins:
        data["fins"] = [fins]
    if motor:
        data["motor"] = motor
    return from_dict(data)


def test_solid_cone_mass_and_cg():
    """Solid cone: m = ρπR²L/3, CG 3L/4 from the tip; I about its CG = 3m(R²/4 + L²/16)/5."""
    r = rocket()
    part = mass.body_part(r.body[0])
    m = RHO * math.pi * 0.02**2 * 0.1 / 3
    assert part.mass == pytest.approx(m, rel=1e-6)
    assert part.cg == pytest.approx(0.075, rel=1e-6)
    assert part.inertia == pytest.approx(3 * m / 5 * (0.02**2 / 4 + 0.1**2 / 16), rel=1e-5)


def test_tube_shell_mass_cg_inertia():
    """Thin-walled tube: m = ρπ(R² − Ri²)L at mid-length; I = m[(R² + Ri²)/4 + L²/12]."""
    part = mass.body_part(rocket().body[1])
    ro, ri, length = 0.02, 0.019, 0.3
    m = RHO * math.pi * (ro**2 - ri**2) * length
    assert part.mass == pytest.approx(m, rel=1e-9)
    assert part.cg == pytest.approx(0.1 + 0.15, rel=1e-9)
    assert part.inertia == pytest.approx(m * ((ro**2 + ri**2) / 4 + length**2 / 12), rel=1e-9)


def test_hollow_cone_wall_normal_to_the_surface():
    """A conical shell of wall t (normal to the surface) is the outer cone minus an inner cone of the same
    slope whose tip sits δ = t·sqrt(1 + k²)/k aft (k = R/L) and whose base radius is R − t·sqrt(1 + k²)."""
    t, big_r, length = 0.0015, 0.02, 0.1
    r = rocket(nose={"kind": "nose", "shape": "conical", "length": length, "diameter": 2 * big_r,
                     "thickness": t, "density": RHO})
    k = big_r / length
    delta = t * math.sqrt(1 + k * k) / k
    ri = big_r - t * math.sqrt(1 + k * k)
    v_out, v_in = math.pi * big_r**2 * length / 3, math.pi * ri**2 * (length - delta) / 3
    cg = (v_out * 0.75 * length - v_in * (delta + 0.75 * (length - delta))) / (v_out - v_in)
    part = mass.body_part(r.body[0])
    assert part.mass == pytest.approx(RHO * (v_out - v_in), rel=1e-4)
    assert part.cg == pytest.approx(cg, rel=1e-4)


def test_trapezoidal_fins_as_plates():
    """Per fin m = ρ t (c_r + c_t)s/2; area centroid x_c = [c_r² + c_r c_t + c_t² + x_r(c_r + 2c_t)]/(3(c_r + c_t))."""
    cr, ct, s, xr, t = 0.05, 0.03, 0.04, 0.02, 0.002
    r = rocket(fins={"count": 3, "root_chord": cr, "tip_chord": ct, "span": s, "sweep": xr, "thickness": t,
                     "density": 200.0})
    part = mass.fin_part(r.fins[0])
    assert part.mass == pytest.approx(3 * 200.0 * t * (cr + ct) / 2 * s, rel=1e-9)
    xc = (cr**2 + cr * ct + ct**2 + xr * (cr + 2 * ct)) / (3 * (cr + ct))
    assert part.cg == pytest.approx(0.4 - cr + xc, rel=1e-9)


def test_point_masses_and_overrides_combine_by_moments():
    r = rocket(nose={"kind": "nose", "shape": "conical", "length": 0.1, "diameter": 0.04, "density": RHO,
                     "mass": 0.010, "cg": 0.07},
               masses=[{"name": "weight", "mass": 0.020, "position": 0.2}])
    launch, _, parts = mass.launch_and_burnout(r)
    tube = mass.body_part(r.body[1])
    expected_mass = 0.010 + 0.020 + tube.mass
    assert launch.mass == pytest.approx(expected_mass)
    assert launch.cg == pytest.approx((0.010 * 0.07 + 0.020 * 0.2 + tube.mass * tube.cg) / expected_mass)


def test_a_part_weighed_with_no_material_keeps_its_shapes_pitch_inertia():
    """A tube, nose, fin set, tube-fin set or lug weighed with no material or density has its shape's mass spread:
    its own pitch inertia is the weighed mass times its material-made twin's per kilogram (a tube's
    m[(R² + Ri²)/4 + L²/12]). It was 0: scaled by the weighed mass over a computed mass of 0."""
    tube = {"kind": "body", "length": 0.3, "diameter": 0.04, "thickness": 0.001}
    nose = {"kind": "nose", "shape": "ogive", "length": 0.1, "diameter": 0.04, "thickness": 0.0015}
    fins = {"count": 3, "root_chord": 0.05, "tip_chord": 0.03, "span": 0.04, "sweep": 0.02, "thickness": 0.002}
    tubes = {"count": 6, "length": 0.06, "thickness": 0.0005}
    lug = {"length": 0.05, "diameter": 0.005, "inner_diameter": 0.004, "position": 0.2}
    weighed = {"mass": 0.012}

    def made(**given):
        data = {"component": [{**nose, **given}, {**tube, **given}], "fins": [{**fins, **given}],
                "tube_fins": [{**tubes, **given}], "lug": [{**lug, **given}]}
        r = from_dict(data)
        return [mass.body_part(r.body[0]), mass.body_part(r.body[1]), mass.fin_part(r.fins[0]),
                mass.tube_fin_part(r.tube_fins[0]), mass.lug_part(r.lugs[0])]

    for bare, twin in zip(made(**weighed), made(density=RHO)):
        assert bare.mass == 0.012 and bare.cg == pytest.approx(twin.cg, rel=1e-12)
        assert bare.inertia == pytest.approx(twin.inertia * 0.012 / twin.mass, rel=1e-9) and bare.inertia > 0
    tube_part = made(**weighed)[1]
    assert tube_part.inertia == pytest.approx(0.012 * ((0.02**2 + 0.019**2) / 4 + 0.3**2 / 12), rel=1e-9)


def test_motor_burnout_moves_cg_forward_and_loses_propellant():
    """Estes C6: total 23.1 g, propellant 10.8 g (RASP header), CG at mid-length of its 70 mm."""
    r = rocket(motor={"designation": "C6-5"})
    launch, burnout, _ = mass.launch_and_burnout(r)
    assert launch.mass - burnout.mass == pytest.approx(0.0108, rel=1e-9)
    assert burnout.cg < launch.cg
    assert r.motor.cg == pytest.approx(0.4 - 0.035)
    assert r.motor.delay == 5


def test_parallel_axis_combination():
    parts = [mass.Part("a", "mass", 1.0, 0.0, 0.1), mass.Part("b", "mass", 3.0, 1.0, 0.2)]
    total = mass.combine(parts)
    assert total.cg == pytest.approx(0.75)
    assert total.inertia == pytest.approx(0.1 + 0.2 + 1.0 * 0.75**2 + 3.0 * 0.25**2)


def test_structure_parts_kept_with_the_rocket_are_its_own():
    """The structure's parts are kept with the rocket (analyze and its flights ask them alike): each call gives a
    list of its own, a rocket made from it with another mass (dataclasses.replace) its own parts."""
    import dataclasses

    from windtunnel import load
    from conftest import EXAMPLES
    rocket = load(EXAMPLES / "alpha.toml")
    first = mass.structure_parts(rocket)
    first.append(first[0])
    assert len(mass.structure_parts(rocket)) == len(first) - 1
    assert [p.source for p in mass.structure_parts(rocket)][0] is rocket.body[0]
    heavier = dataclasses.replace(rocket, masses=tuple(dataclasses.replace(m, mass=2 * m.mass) for m in rocket.masses))
    assert heavier.kept == {}
    assert mass.combine(mass.structure_parts(heavier)).mass > mass.combine(mass.structure_parts(rocket)).mass


def test_the_motor_at_ignition_kept_with_the_rocket_is_a_fresh_rockets():
    """analyze asks the motor at ignition twice (the launch state, the parts): kept with the rocket, it is the
    part a fresh rocket gives; at a later time it is worked out."""
    import windtunnel
    from windtunnel.mass import motor_part

    from conftest import EXAMPLES

    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    assert motor_part(rocket, None) is motor_part(rocket, None)
    assert motor_part(rocket, None) == motor_part(windtunnel.load(EXAMPLES / "alpha.toml"), None)
    assert motor_part(rocket, 0.5).mass < motor_part(rocket, None).mass


def test_parts_kept_by_value_are_each_components_own():
    """A body segment's and a mass item's part are kept by value (a sweep's variants share them), yet each part's
    source is its own component, not an equal one asked before; their numbers are worked out afresh alike."""
    import dataclasses

    from windtunnel import load
    from conftest import EXAMPLES
    rocket = load(EXAMPLES / "alpha.toml")
    twin = dataclasses.replace(rocket, body=tuple(dataclasses.replace(s) for s in rocket.body),
                               masses=tuple(dataclasses.replace(m) for m in rocket.masses))
    parts, twins = mass.structure_parts(rocket), mass.structure_parts(twin)
    assert parts == twins and rocket.masses
    owners = [*twin.body, *twin.fins, *twin.masses]
    assert all(p.source is o for p, o in zip(twins, owners))
    mass._body_part.cache_clear()
    mass._mass_part.cache_clear()
    fresh = mass._structure_parts(twin)
    assert [(p.mass, p.cg, p.inertia) for p in fresh] == [(p.mass, p.cg, p.inertia) for p in twins]


EXAMPLES = sorted((Path(__file__).parent.parent / "examples").glob("*.toml"))


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.stem)
def test_mass_and_cg_is_at_time_s_mass_and_cg_to_the_bit(path):
    """The rail exit's CG (mass.mass_and_cg, its first moments alone) is the whole mass properties' (at_time's
    combine) exactly, at launch, through the burn and after it."""
    from windtunnel.inputs import design
    r = design.load(path)
    for t in (None, 0.0, 0.013, 0.1, 0.37, 1.0, 2.5, 100.0):
        whole = mass.at_time(r, t)
        total, cg = mass.mass_and_cg(r, t)
        assert total == whole.mass
        assert cg == whole.cg or (math.isnan(cg) and math.isnan(whole.cg))
