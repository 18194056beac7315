"""The rigid flight in wind: still air equals the point mass, weathercocking and drift, the pitch dynamics
against a hand computation and against its own free oscillation, tumbling, reproducible gusts, and
OpenRocket's stored flights of its simple model rocket in the wind they were flown in."""
import dataclasses
import math

import numpy as np
import pytest
from scipy.integrate import trapezoid   # numpy's own is numpy 2's; the floor is numpy 1.26

from windtunnel import load, mass
from windtunnel.aero.barrowman import barrowman
from windtunnel.flight import drag as drag_mod
from windtunnel.flight.atmosphere import Atmosphere
from windtunnel.flight.body import RigidBody
from windtunnel.flight.trajectory import Launch, fly
from windtunnel.flight.vehicle import Vehicle, rail_travel, structure_mass
from windtunnel.flight.wind import Wind
from windtunnel.model import MotorMount

from conftest import EXAMPLES, ROOT

ALPHA = EXAMPLES / "alpha.toml"
WEST_5 = Launch(wind=Wind(5.0, 270.0))          # 5 m/s at 10 m, blowing towards the east


@pytest.mark.parametrize("name", ["alpha", "four_fin_cone", "freeform", "big_vonkarman", "supersonic"])
def test_still_air_and_a_vertical_rail_equal_the_point_mass(name):
    rocket = load(EXAMPLES / f"{name}.toml")
    point, rigid = fly(rocket, method="point"), fly(rocket, method="rigid")
    assert rigid.apogee.altitude == pytest.approx(point.apogee.altitude, rel=5e-3)
    assert rigid.burnout.speed == pytest.approx(point.burnout.speed, rel=5e-3)
    assert rigid.landing.time == pytest.approx(point.landing.time, rel=5e-3)
    assert rigid.landing.distance < 1e-6 and rigid.dynamics.alpha_max < 1e-9   # nothing tilts it


def test_tilted_rail_in_still_air_follows_the_gravity_turn_of_the_point_mass():
    """The point mass keeps its nose on its path (memo eq. 34); a stable rigid rocket lags the turn by a
    fraction of a degree, so the two flights agree closely without being the same."""
    rocket = load(ALPHA)
    launch = Launch(angle=math.radians(10))
    point, rigid = fly(rocket, launch, method="point"), fly(rocket, launch, method="rigid")
    assert rigid.apogee.altitude == pytest.approx(point.apogee.altitude, rel=5e-3)
    assert rigid.landing.x == pytest.approx(point.landing.x, rel=0.03)
    assert 0 < rigid.dynamics.alpha_max < math.radians(1)


def test_crosswind_weathercocks_into_the_wind_and_drifts_downwind():
    rocket = load(ALPHA)
    f = fly(rocket, WEST_5, method="rigid")
    d = f.dynamics
    # α at rail exit: the wind across the rail against the climb, tan α = U(z)/V (rail vertical)
    exit_height = rail_travel(rocket, 1.0)
    u = 5.0 * (max(exit_height, 0.5) / 10.0) ** (1 / 7)       # the power-law profile written out
    v = f.rail_exit.speed
    assert d.alpha_rail_exit == pytest.approx(math.atan2(u, v), rel=0.02)
    assert d.weathercock > math.radians(2)                    # turned into the wind (westwards) by burnout
    assert f.apogee.x < 0 < f.landing.x                       # apogee upwind, landing downwind (east)
    assert abs(f.landing.y) < 1e-6 and f.landing.bearing == pytest.approx(90.0, abs=0.5)
    # under the canopy it drifts with the wind: the drift is ∫ U(z)/V_p(z) dz (memo eqs. 26–27 with wind),
    # between U at the ejection height and U at 10 m times the descent time
    descent = f.landing.time - f.ejection.time
    drift = f.landing.x - f.ejection.x
    high = 5.0 * (f.ejection.altitude / 10.0) ** (1 / 7)
    assert 5.0 * descent < drift < high * descent
    assert drift > 300


def test_uniform_wind_drift_is_wind_times_the_descent_time_and_follows_the_direction():
    rocket = load(ALPHA)
    f = fly(rocket, Launch(wind=Wind(4.0, 0.0, "uniform")), method="rigid")   # from the north
    descent = f.landing.time - f.ejection.time
    assert f.landing.y - f.ejection.y == pytest.approx(-4.0 * descent, rel=0.01)   # southwards
    assert abs(f.landing.x) < 1e-6 and f.landing.bearing == pytest.approx(180.0, abs=0.5)


def test_damping_ratio_and_natural_frequency_against_a_hand_computation():
    """Mandell et al.: C1 = ½ρV²A CNα (X_cp − X_cg), C2 = ½ρVA Σ CNα_i (x_i − X_cg)² + ṁ (x_nozzle − X_cg)²,
    f_n = sqrt(C1/I)/2π, ζ = C2 / (2 sqrt(C1 I)), at the rail exit of the Alpha-like example in still air."""
    rocket = load(ALPHA)
    f = fly(rocket, method="rigid")
    st = f.dynamics.stability[0]
    t, speed = f.rail_exit.time, f.rail_exit.speed
    props = mass.at_time(rocket, t)                                   # CG and pitch inertia at that moment
    comps = barrowman(rocket, f.rail_exit.mach).components           # Barrowman at the rail-exit Mach
    rho = Atmosphere().state(rail_travel(rocket, 1.0)).density        # ≈ 1.2249 kg/m³ at the top of the rail
    area = math.pi * rocket.reference_diameter ** 2 / 4
    cna = sum(c.cn_alpha for c in comps)
    x_cp = sum(c.cn_alpha * c.cp for c in comps) / cna
    c1 = 0.5 * rho * speed**2 * area * cna * (x_cp - props.cg)
    c2a = 0.5 * rho * speed * area * sum(c.cn_alpha * (c.cp - props.cg) ** 2 for c in comps)
    motor = rocket.motor.motor
    mdot = motor.propellant_mass * float(motor.thrust_at(t)) / motor.total_impulse   # burns with impulse
    c2r = mdot * (rocket.motor.x_aft - props.cg) ** 2
    f_n = math.sqrt(c1 / props.inertia) / (2 * math.pi)
    zeta = (c2a + c2r) / (2 * math.sqrt(c1 * props.inertia))
    assert st.corrective == pytest.approx(c1, rel=2e-3)
    assert st.damping == pytest.approx(c2a + c2r, rel=2e-3)
    assert st.natural_frequency == pytest.approx(f_n, rel=2e-3)
    assert st.damping_ratio == pytest.approx(zeta, rel=2e-3)
    # and the numbers themselves: a well-behaved sport rocket (ζ in 0.05–0.3), a few hertz at 20 m/s
    assert 2.5 < f_n < 5 and 0.05 < zeta < 0.1 and st.guidance == "well behaved"


def test_the_moment_model_oscillates_at_the_predicted_frequency_and_damping():
    """Hold the rocket at a constant airspeed (a wind tunnel, CG pinned), tip it 2° and let go: the free
    response of ``RigidBody.free`` has the damped frequency ω_n sqrt(1 − ζ²) and the log decrement
    2πζ/sqrt(1 − ζ²) of the linear theory."""
    rocket = load(ALPHA)
    v = Vehicle(rocket, drag_mod.build(rocket), Atmosphere(), structure_mass(rocket))
    body = RigidBody(rocket, v, Wind())
    t0, speed = 5.0, 60.0                         # after burnout: constant mass, no jet damping
    st = body.stability("tunnel", t0, speed, 0.0)
    tilt = math.radians(2.0)
    s = [0.0, 0.0, 0.0, 0.0, 0.0, speed, math.sin(tilt), 0.0, math.cos(tilt), 0.0, 0.0, 0.0]
    h, angles = 1e-4, []
    for _ in range(6000):                         # RK4 on the attitude only
        def rot(y):
            d = body.free(t0, s[:6] + y)
            return d[6:]
        y = s[6:]
        k1 = rot(y)
        k2 = rot([a + h / 2 * b for a, b in zip(y, k1)])
        k3 = rot([a + h / 2 * b for a, b in zip(y, k2)])
        k4 = rot([a + h * b for a, b in zip(y, k3)])
        s[6:] = [a + h / 6 * (b + 2 * c + 2 * d + e) for a, b, c, d, e in zip(y, k1, k2, k3, k4)]
        angles.append(math.atan2(s[6], s[8]))
    theta = np.array(angles)
    peaks = [i for i in range(1, len(theta) - 1) if theta[i - 1] < theta[i] >= theta[i + 1] and theta[i] > 0]
    period = (peaks[-1] - peaks[0]) * h / (len(peaks) - 1)
    wn = 2 * math.pi * st.natural_frequency
    assert 2 * math.pi / period == pytest.approx(wn * math.sqrt(1 - st.damping_ratio**2), rel=0.01)
    decrement = math.log(theta[peaks[0]] / theta[peaks[1]])
    assert decrement / math.sqrt(4 * math.pi**2 + decrement**2) == pytest.approx(st.damping_ratio, rel=0.03)


def test_the_restoring_moment_in_the_burn_is_about_the_cg_of_that_instant():
    """In the burn the arm is x_cp − x_cg(t), the CG of the structure and the part-burnt motor, not the dry CG: at a
    set state (no rotation, 50 m/s, axis 0.2° off the airspeed) ω̇ = qA CNα (x_cp − x_cg(t)) α / I(t), by hand
    from the structure's mass, CG and inertia and the C6 .eng's points (propellant burnt in proportion to impulse, motor
    a solid cylinder at mid-length; Barrowman 1967 for CNα and x_cp). RocketPy 1.13 gets this wrong (its issue
    #1186: the dry-CM-to-CG shift taken with the wrong sign): 1.8x too stiff here."""
    rocket = load(ALPHA)
    v = Vehicle(rocket, drag_mod.build(rocket), Atmosphere(), structure_mass(rocket))
    body = RigidBody(rocket, v, Wind())
    motor, structure = rocket.motor.motor, mass.combine(mass.structure_parts(rocket))
    t, speed, alpha = 0.15, 50.0, math.radians(0.2)   # t: the C6's spike, 7 % of its propellant burnt
    times, thrust = np.array(motor.time), np.array(motor.thrust)
    upto = times <= t
    impulse_t = trapezoid(np.append(thrust[upto], np.interp(t, times, thrust)), np.append(times[upto], t))
    m_motor = motor.total_mass - motor.propellant_mass * impulse_t / trapezoid(thrust, times)
    x_motor = rocket.motor.x_aft - motor.length / 2
    m = structure.mass + m_motor
    cg = (structure.mass * structure.cg + m_motor * x_motor) / m
    inertia = (structure.inertia + structure.mass * (structure.cg - cg) ** 2
               + m_motor * ((motor.diameter / 2) ** 2 / 4 + motor.length ** 2 / 12 + (x_motor - cg) ** 2))
    rho, sound = 1.225, 340.294                       # USSA76 at sea level
    aero = barrowman(rocket, speed / sound)
    hand = 0.5 * rho * speed**2 * rocket.reference_area * aero.cn_alpha * (aero.cp - cg) * alpha / inertia
    state = [0.0, 0.0, 0.0, 0.0, 0.0, speed, math.sin(alpha), 0.0, math.cos(alpha), 0.0, 0.0, 0.0]
    wx, wy, wz = body.free(t, state)[9:]
    assert math.hypot(wx, wy, wz) == pytest.approx(hand, rel=3e-3)   # the dry CG's arm: 1.4x, RocketPy's 1.8x
    assert wy < 0                                       # turning the nose (tipped towards +x) back onto the airspeed
    dry = body.mass_properties(v.burn_time)[1]
    assert cg - dry > 0.01                              # the case tells the arms apart: 16 mm of a 40 mm arm


def test_an_unstable_rocket_tumbles_and_the_flight_says_so():
    rocket = load(EXAMPLES / "unstable.toml")
    f = fly(rocket, Launch(wind=Wind(3.0, 270.0)), method="rigid")
    assert f.dynamics.tumbled.startswith("TUMBLED") and f.warnings[0] == f.dynamics.tumbled
    assert f.dynamics.alpha_max > math.radians(90)          # it turned broadside and beyond
    assert f.apogee.altitude < 0.3 * fly(rocket, method="point").apogee.altitude
    assert f.dynamics.stability[0].corrective < 0 and f.dynamics.stability[0].guidance.startswith("unstable")
    # in still air nothing disturbs it in the model: the flight still says it is not one to expect
    calm = fly(rocket, method="rigid")
    assert calm.dynamics.tumbled.startswith("UNSTABLE at rail exit")
    # a stable rocket in the same wind does not tumble
    assert fly(load(ALPHA), Launch(wind=Wind(3.0, 270.0)), method="rigid").dynamics.tumbled is None


def test_turbulence_with_the_same_seed_is_reproducible():
    rocket = load(ALPHA)
    gusty = Launch(wind=Wind(5.0, 270.0, turbulence=0.15, seed=7))
    a, b = fly(rocket, gusty, method="rigid"), fly(rocket, dataclasses.replace(gusty), method="rigid")
    assert np.array_equal(a.t, b.t) and np.array_equal(a.x, b.x) and np.array_equal(a.alpha, b.alpha)
    other = fly(rocket, Launch(wind=Wind(5.0, 270.0, turbulence=0.15, seed=8)), method="rigid")
    assert other.apogee.altitude != a.apogee.altitude
    assert abs(a.y[-1]) > 0 or abs(a.apogee.y) > 0             # across-wind gusts leave the vertical plane


def test_gust_field_has_the_intensity_asked_for():
    wind = Wind(6.0, 90.0, turbulence=0.1, seed=3)
    g = np.array([wind.gust(t) for t in np.arange(0.0, 1200.0, 0.1)])
    sigma = g.std(axis=0)
    assert sigma[0] == pytest.approx(0.6, rel=0.15)            # σ_u = I U
    assert sigma[1] / sigma[0] == pytest.approx(0.8, rel=0.15) and sigma[2] / sigma[0] == pytest.approx(0.5, rel=0.15)
    assert abs(g[:, 0].mean()) < 0.1                           # gusts about the mean


def test_wind_profiles():
    assert Wind(5.0).mean_speed(10.0) == pytest.approx(5.0)
    assert Wind(5.0).mean_speed(80.0) == pytest.approx(5.0 * 8 ** (1 / 7))                  # Hellmann 1/7
    assert Wind(5.0, profile="log").mean_speed(100.0) == pytest.approx(5.0 * math.log(100 / 0.03)
                                                                        / math.log(10 / 0.03))
    assert Wind(5.0, profile="uniform").mean_speed(300.0) == 5.0
    east, north, up = Wind(5.0, 45.0).at(10.0, 0.0)            # from the north-east: towards the south-west
    assert east == pytest.approx(-5 / math.sqrt(2)) and north == pytest.approx(-5 / math.sqrt(2)) and up == 0.0


def test_a_long_descent_costs_no_steps():
    f = fly(load(ALPHA), WEST_5, method="rigid", eject="apogee")
    descent = f.t >= f.ejection.time
    assert f.landing.time - f.ejection.time > 100 and descent.sum() < 300


def test_the_rail_is_left_when_the_aft_lug_clears_it():
    rocket = load(ALPHA)                       # lug from 150 to 200 mm on a 270 mm rocket: 70 mm above the tail
    assert rail_travel(rocket, 1.0) == pytest.approx(1.0 - 0.07)
    f = fly(rocket, method="rigid")
    assert np.interp(f.rail_exit.time, f.t, f.z) == pytest.approx(0.93, rel=1e-6)   # height at exit


def _tilt_at_burnout(sim) -> float:
    """The stored flight's tilt from the vertical at burnout, rad (90° − its "Vertical orientation (zenith)")."""
    branch = sim.find("flightdata/databranch")
    types = branch.get("types").split(",")
    burnout = next(float(e.get("time")) for e in branch.findall("event") if e.get("type") == "burnout")
    rows = [[float(v) for v in dp.text.split(",")] for dp in branch.findall("datapoint")]
    row = min(rows, key=lambda r: abs(r[types.index("Time")] - burnout))
    return math.pi / 2 - row[types.index("Vertical orientation (zenith)")]


def _stored_simulations():
    """(motor designation-delay, launch conditions, OpenRocket's max altitude, its tilt at burnout) of each
    stored simulation of a-simple-model-rocket.ork, read from its <simulation> conditions and <flightdata>."""
    from windtunnel.inputs.ork import container
    root = container.parse(str(ROOT / "tests" / "data" / "ork" / "a-simple-model-rocket.ork"))
    motors = {m.get("configid"): f"{m.findtext('designation')}-{float(m.findtext('delay')):g}"
              for m in root.iter("motor") if m.get("configid")}
    out = []
    for sim in root.find("simulations"):
        c = sim.find("conditions")
        number = lambda key: float(c.findtext(key))    # noqa: E731
        launch = Launch(rail_length=number("launchrodlength"), angle=math.radians(number("launchrodangle")),
                        atmosphere=Atmosphere(site_altitude=number("launchaltitude")),
                        wind=Wind(number("windaverage"), math.degrees(number("winddirection")), "uniform",
                                  turbulence=number("windturbulence")))
        out.append((motors[c.findtext("configid")], launch, float(sim.find("flightdata").get("maxaltitude")),
                    _tilt_at_burnout(sim)))
    return out


SIMULATIONS = _stored_simulations()


@pytest.mark.parametrize("spec,launch,stored,tilt", SIMULATIONS, ids=[s[0] for s in SIMULATIONS])
def test_apogee_within_3_percent_of_openrocket_in_its_own_wind(spec, launch, stored, tilt):
    from windtunnel.inputs import motors
    base = load(ROOT / "tests" / "data" / "ork" / "a-simple-model-rocket.ork")
    motor, delay = motors.find(spec)
    rocket = dataclasses.replace(base, motor=MotorMount(motor, base.motor.x_aft, delay))
    assert launch.wind.speed == 2.0 and launch.wind.turbulence == pytest.approx(0.1)   # as stored
    f = fly(rocket, launch, method="rigid")
    assert f.apogee.altitude == pytest.approx(stored, rel=0.03)
    assert f.dynamics.tumbled is None and f.dynamics.weathercock > 0
    # the weathercocking: OpenRocket's stored flights lean 4–7° from the vertical by burnout, ours 3–5°
    # (each in its own random gusts: σ 0.2 m/s on 2 m/s moves α at rail exit by about ±0.7°)
    assert f.dynamics.burnout_tilt == pytest.approx(tilt, abs=math.radians(3.0))


def test_fins_too_stubby_for_the_transonic_fin_cp_still_fly_subsonic():
    """4 mm fins on the Alpha: no fin-CP method past Mach 0.5 for so low an aspect ratio, but the flight stays
    below Mach 0.5, so it is flown (and said to be unstable), not refused."""
    from conftest import EXAMPLES
    alpha = load(EXAMPLES / "alpha.toml")
    stubby = dataclasses.replace(alpha, fins=(dataclasses.replace(
        alpha.fins[0], planform=tuple(map(tuple, alpha.fins[0].points * np.array([1.0, 0.08])))),))
    with pytest.raises(ValueError, match="supersonic fin-CP formula"):
        barrowman(stubby, 0.95)
    flight = fly(stubby, Launch(), method="rigid")
    assert flight.max_mach < 0.5 and flight.dynamics.tumbled and "UNSTABLE" in flight.dynamics.tumbled


def test_axial_drag_at_angle_of_attack_follows_openrockets_factor():
    """At α = 10° the along-axis deceleration of the coasting rigid body is q A C_D0 f(α)/m + g (f = 1.19,
    Niskanen §3.4.7) — not cos α (0.985), which it was; on the rail too, in a crosswind."""
    rocket = load(ALPHA)
    v = Vehicle(rocket, drag_mod.build(rocket), Atmosphere(), structure_mass(rocket))
    body = RigidBody(rocket, v, Wind())
    t, speed, alpha = 5.0, 60.0, math.radians(10.0)
    s = [0.0, 0.0, 0.0, speed * math.sin(alpha), 0.0, speed * math.cos(alpha), 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
    m = body.mass_properties(t)[0]
    rho, a, nu = Atmosphere().fast(0.0)
    drag = 0.5 * rho * speed**2 * v.area * v.cd(speed / a, speed * v.length / nu)
    factor = drag_mod.axial_factor(alpha)
    assert factor == pytest.approx(1.189, abs=1e-3)
    assert -body.free(t, s)[5] - 9.80665 == pytest.approx(drag * factor / m, rel=2e-3)
    # on the rail, climbing at V cos α in a crosswind V sin α: the same airspeed V at the same α
    windy = RigidBody(rocket, v, Wind(speed * math.sin(alpha), 90.0, "uniform"))
    on_rail = [0.0, 0.0, 0.0, 0.0, 0.0, speed * math.cos(alpha), 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
    climb = windy.rail(t, on_rail, 0.0, 0.0, 1.0)[5]
    assert windy.last[:2] == pytest.approx((alpha, speed))
    assert -climb - 9.80665 == pytest.approx(drag * factor / m, rel=2e-3)


def test_the_wind_stops_growing_at_the_boundary_layers_top():
    """The power and log laws held on above the 274 m gradient height (ASCE 7-16, exposure C): a 3 km flight met
    2.26 times the 10 m wind, where the wind above the boundary layer is the gradient wind, 1.60 times it; the
    bound functions the flights use say the same."""
    from windtunnel.flight.wind import GRADIENT_HEIGHT, Wind
    for profile in ("power", "log"):
        wind = Wind(speed=5.0, profile=profile)
        top = wind.mean_speed(GRADIENT_HEIGHT)
        assert wind.mean_speed(100.0) < top
        for z in (300.0, 1000.0, 3000.0):
            assert wind.mean_speed(z) == top == wind.mean_speed_function()(z)
    assert Wind(speed=5.0).mean_speed(3000.0) == pytest.approx(5.0 * 27.4 ** (1 / 7))
    assert Wind(speed=5.0, profile="uniform").mean_speed(3000.0) == 5.0
