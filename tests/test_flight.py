"""The trajectory against the memo's closed forms (eqs. 12b, 18, 20, 26), energy, drag and step size."""
import dataclasses
import math

import numpy as np
import pytest

from windtunnel import load
from windtunnel.flight import drag as drag_mod
from windtunnel.flight.atmosphere import G0, Atmosphere
from windtunnel.flight.memo import hand_method
from windtunnel.flight.trajectory import Launch, fly, rail_exit, structure_mass
from windtunnel.inputs.design import from_dict
from windtunnel.model import Motor, MotorMount, Recovery

from conftest import EXAMPLES

THRUST, BURN, PROPELLANT, MOTOR_MASS = 8.0, 1.2, 0.012, 0.025
EPS = 1e-6   # the constant-thrust curve steps up in 1 µs at ignition and down in 1 µs at burnout


def constant_motor(thrust=THRUST, burn=BURN, propellant=PROPELLANT, total=MOTOR_MASS, delays=("5",)):
    return Motor(designation="T20", manufacturer="test", diameter=0.018, length=0.07, delays=delays,
                 propellant_mass=propellant, total_mass=total, time=(0.0, EPS, burn, burn + EPS),
                 thrust=(0.0, thrust, thrust, 0.0))


def make_rocket(motor=None, parachute=0.4, delay=None, **parts):
    """The test rocket (``parts``: more of the design's tables, e.g. ``lug=[...]``) on ``motor``."""
    r = from_dict({
        "units": {"length": "mm", "mass": "g"},
        "component": [{"kind": "nose", "shape": "ogive", "length": 80, "diameter": 30, "material": "PLA",
                       "thickness": 1.5},
                      {"kind": "body", "length": 300, "diameter": 30, "thickness": 0.8, "material": "cardboard"}],
        "fins": [{"kind": "trapezoidal", "count": 3, "root_chord": 60, "tip_chord": 30, "span": 45, "sweep": 25,
                  "thickness": 2.5, "material": "balsa"}],
        "mass": [{"name": "parachute", "mass": 10, "position": 150}],
        **parts,
    })
    return dataclasses.replace(r, motor=MotorMount(motor or constant_motor(), x_aft=r.length, delay=delay),
                               recovery=Recovery(kind="parachute", diameter=parachute, cd=1.3) if parachute else None)


def no_drag(rocket):
    return drag_mod.ConstantDrag(value=0.0, reference_area=rocket.reference_area)


def test_burnout_speed_matches_memo_eq_12b_and_peak_eq_18():
    r = make_rocket()
    f = fly(r, drag=no_drag(r), eject="apogee")
    m1 = structure_mass(r) + MOTOR_MASS
    m2 = m1 - PROPELLANT
    ve = THRUST * BURN / PROPELLANT          # I_sp g: the impulse per kilogram of propellant
    v2 = ve * math.log(m1 / m2) - G0 * BURN  # memo eq. 12b, vertical (sin θ = 1)
    assert f.burnout.speed == pytest.approx(v2, rel=1e-5)
    # Burnout altitude: ∫V dt of eq. 12b's V(t) = ve ln(m1/m(t)) − g t with m(t) = m1 − ṁ t
    mdot = PROPELLANT / BURN
    h2 = ve * (BURN - m2 / mdot * math.log(m1 / m2)) - 0.5 * G0 * BURN**2
    assert f.burnout.altitude == pytest.approx(h2, rel=1e-5)
    # Memo eq. 18: h3 = h2 + V_v2²/2g, and the time to peak V_v2/g after burnout (eq. 14)
    assert f.apogee.altitude == pytest.approx(h2 + v2 * v2 / (2 * G0), rel=1e-6)
    assert f.apogee.time == pytest.approx(BURN + v2 / G0, abs=1e-4)
    # The rocket needs T > W to leave: it does at once, and the rail exit is on the same curve
    assert f.rail_exit.time < 0.2


def test_drag_free_coast_is_the_memo_parabola_eq_20():
    r = make_rocket(parachute=None)
    launch = Launch(rail_length=1.0, angle=math.radians(30))
    f = fly(r, launch, drag=no_drag(r), eject="none")
    t2, x2, z2 = f.burnout.time, f.burnout.x, f.burnout.altitude
    i = int(np.searchsorted(f.t, t2))
    vh, vv = f.vx[i], f.vz[i]
    coast = (f.t > t2 + 1e-9) & (f.t <= f.landing.time)
    tc = f.t[coast] - t2
    assert np.allclose(f.x[coast], x2 + vh * tc, rtol=1e-6, atol=1e-4)            # R_c = V_h t_c (eq. 20)
    assert np.allclose(f.z[coast], z2 + vv * tc - 0.5 * G0 * tc**2, rtol=1e-6, atol=1e-4)   # eqs. 13–17
    assert np.allclose(f.vx[coast], vh, rtol=1e-7)                                # eq. 19: V_h constant
    # the peak of the parabola is the memo's eq. 18 with the vertical component (eq. 23)
    assert f.apogee.altitude == pytest.approx(z2 + vv * vv / (2 * G0), rel=1e-6)
    assert f.landing.x == pytest.approx(x2 + vh * (f.landing.time - t2), rel=1e-6)


def test_parachute_descent_speed_matches_memo_eq_26():
    r = make_rocket(parachute=0.5)
    f = fly(r, eject="apogee")
    weight = (structure_mass(r) + MOTOR_MASS - PROPELLANT) * G0
    # Memo eq. 26 written out: V_p = sqrt(2W / (S_p ρ C_Dp)), S_p = π (0.5 m)²/4, ρ = 1.2250 kg/m³ at sea level
    v_p = math.sqrt(2 * weight / (math.pi * 0.25 / 4 * 1.2250 * 1.3))
    assert f.descent_rate == pytest.approx(v_p, rel=1e-4)
    assert f.terminal_speed == pytest.approx(v_p, rel=1e-5)
    # eq. 27: most of the descent time is h4 / V_p (the canopy opens at apogee, nearly at rest)
    assert f.landing.time - f.ejection.time == pytest.approx(f.ejection.altitude / v_p, rel=0.01)
    # a high site has thinner air and a faster descent, by sqrt(ρ0/ρ)
    high = fly(r, Launch(atmosphere=Atmosphere(site_altitude=2000.0)), eject="apogee")
    assert high.descent_rate == pytest.approx(v_p * math.sqrt(1.2250 / 1.0066), rel=1e-3)


def test_streamer_descends_faster_than_a_parachute():
    r = make_rocket()
    streamer = dataclasses.replace(r, recovery=Recovery(kind="streamer", length=1.0, width=0.05, cd=0.3))
    fs = fly(streamer, eject="apogee")
    weight = (structure_mass(r) + MOTOR_MASS - PROPELLANT) * G0
    assert fs.descent_rate == pytest.approx(math.sqrt(2 * weight / (1.0 * 0.05 * 1.225 * 0.3)), rel=1e-4)
    assert fs.descent_rate > fly(r, eject="apogee").descent_rate


def test_energy_bookkeeping():
    from scipy.interpolate import CubicSpline
    r = make_rocket(parachute=None)
    # Drag-free coast: ½V² + g z is conserved.
    f = fly(r, Launch(angle=math.radians(20)), drag=no_drag(r), eject="none")
    coast = (f.t >= f.burnout.time) & (f.t <= f.landing.time)
    e = 0.5 * f.speed[coast] ** 2 + G0 * f.z[coast]
    assert np.ptp(e) / e.mean() < 1e-6
    # With drag (a constant C_D): the specific energy lost in the coast is ∫ D V / m dt.
    cd = 0.5
    fd = fly(r, drag=drag_mod.constant(r, cd), eject="none")
    t0, t1 = fd.burnout.time, fd.apogee.time
    sel = (fd.t >= t0 - 1e-9) & (fd.t <= t1 + 1e-9)
    spline = {k: CubicSpline(fd.t[sel], getattr(fd, k)[sel]) for k in ("z", "vx", "vz")}
    ts = np.linspace(t0, t1, 4001)
    speed = np.hypot(spline["vx"](ts), spline["vz"](ts))
    rho = Atmosphere().fast_array(spline["z"](ts))[0]
    m = structure_mass(r) + MOTOR_MASS - PROPELLANT
    power = 0.5 * rho * speed**2 * cd * r.reference_area * speed / m
    lost = float(np.sum(0.5 * (power[1:] + power[:-1]) * np.diff(ts)))
    e0 = 0.5 * fd.burnout.speed**2 + G0 * fd.burnout.altitude
    e1 = 0.5 * fd.apogee.speed**2 + G0 * fd.apogee.altitude
    assert e0 - e1 == pytest.approx(lost, rel=2e-4)


def test_drag_lowers_the_apogee():
    r = make_rocket()
    apogees = [fly(r, drag=d, eject="apogee").apogee.altitude
               for d in (no_drag(r), drag_mod.constant(r, 0.3), drag_mod.constant(r, 0.6), drag_mod.build(r))]
    assert apogees[0] > apogees[1] > apogees[2]
    assert apogees[3] < apogees[0]


def test_halving_the_time_step_changes_the_apogee_by_less_than_0_1_percent():
    rocket = load(EXAMPLES / "alpha.toml")
    coarse = fly(rocket, method="memo", dt=0.01, eject="apogee").apogee.altitude
    fine = fly(rocket, method="memo", dt=0.005, eject="apogee").apogee.altitude
    assert abs(coarse - fine) / fine < 1e-3
    # the memo's fixed-step recipe converges to the solve_ivp flight
    solved = fly(rocket, eject="apogee").apogee.altitude
    assert fine == pytest.approx(solved, rel=3e-3)
    # and solve_ivp's own tolerance is far below that
    assert fly(rocket, eject="apogee", rtol=1e-6).apogee.altitude == pytest.approx(
        fly(rocket, eject="apogee", rtol=1e-9).apogee.altitude, rel=1e-4)


def test_memo_method_agrees_with_the_closed_form_without_drag():
    r = make_rocket()
    f = fly(r, drag=no_drag(r), eject="apogee", method="memo", dt=0.001)
    exact = fly(r, drag=no_drag(r), eject="apogee")
    assert f.burnout.speed == pytest.approx(exact.burnout.speed, rel=2e-3)
    assert f.apogee.altitude == pytest.approx(exact.apogee.altitude, rel=2e-3)


def test_rail_guidance_and_the_pad_hold():
    # A motor whose thrust ramps up slowly: the rocket sits on the pad until thrust exceeds its weight.
    r = make_rocket()
    weight = (structure_mass(r) + MOTOR_MASS) * G0
    ramp = Motor(designation="R", manufacturer="test", diameter=0.018, length=0.07, delays=("4",),
                 propellant_mass=PROPELLANT, total_mass=MOTOR_MASS, time=(0.0, 1.0, 2.0, 2.001),
                 thrust=(0.0, 4 * weight, 4 * weight, 0.0))
    rr = dataclasses.replace(r, motor=MotorMount(ramp, r.length))
    f = fly(rr, Launch(rail_length=2.0, angle=math.radians(15)), eject="apogee")
    on_rail = f.t <= f.rail_exit.time
    assert np.all(f.z[on_rail] >= -1e-12)
    # along the rail: x/z stays tan 15° (guided), and the rocket has not moved before T = W (t = 0.25 s)
    moving = on_rail & (f.z > 1e-6)
    assert np.allclose(f.x[moving] / f.z[moving], math.tan(math.radians(15)), rtol=1e-9)
    liftoff = math.cos(math.radians(15)) / 4      # T(t) = 4W·t reaches the along-rail weight W cos 15°
    assert f.t[np.argmax(f.z > 1e-9)] >= liftoff - 1e-6
    assert f.z[(f.t > 0) & (f.t < liftoff)].max() == pytest.approx(0.0, abs=1e-12)
    exit_x, exit_z = f.x[on_rail][-1], f.z[on_rail][-1]
    assert math.hypot(exit_x, exit_z) == pytest.approx(2.0, rel=1e-6)     # leaves after the rail's length


def test_rail_exit_alone_matches_the_full_flight():
    for name in ("alpha", "big_vonkarman"):
        rocket = load(EXAMPLES / f"{name}.toml")
        alone, full = rail_exit(rocket), fly(rocket).rail_exit
        assert alone.speed == pytest.approx(full.speed, rel=1e-4)
        assert alone.margin_calibers == pytest.approx(full.margin_calibers, abs=1e-4)


def test_ejection_timing_and_best_delay():
    r = make_rocket(motor=constant_motor(thrust=10.0, delays=("3", "5", "8")), delay=3.0)
    early = fly(r)
    assert early.delay == 3.0 and early.ejection.time == pytest.approx(early.burnout.time + 3.0, abs=1e-6)
    assert early.ejection_error < 0                           # before apogee
    assert early.best_delay == min((3.0, 5.0, 8.0), key=lambda d: abs(d - early.ideal_delay))
    assert any("before apogee" in w for w in early.warnings) == (abs(early.ejection_error) > 1.0)
    # with no delay in the design, the motor's best offered delay is flown
    best = fly(dataclasses.replace(r, motor=dataclasses.replace(r.motor, delay=None)))
    assert best.delay == early.best_delay
    plugged = make_rocket(motor=constant_motor(delays=("P",)))
    assert fly(plugged).ejection is None and fly(plugged, eject="apogee").ejection is not None


def test_hand_method_eqs_5_to_27_by_hand():
    r = make_rocket(motor=constant_motor(), parachute=0.5)
    h = hand_method(r, delay=4.0)
    m1 = structure_mass(r) + MOTOR_MASS
    w1, w2 = m1 * G0, (m1 - PROPELLANT) * G0
    tb = BURN + EPS                                                   # the curve's last point
    thrust = THRUST * BURN / tb                                       # average thrust I_t / t_b
    a1, a2 = (thrust / w1 - 1) * G0, (thrust / w2 - 1) * G0          # eqs. 5, 6 (vertical)
    v2 = (a1 + a2) / 2 * tb                                           # eqs. 7, 8
    h2 = v2 / 2 * tb                                                  # eqs. 9–11
    assert h.burnout_speed == pytest.approx(v2, rel=1e-6)
    assert h.burnout_altitude == pytest.approx(h2, rel=1e-6)
    assert h.apogee == pytest.approx(h2 + v2**2 / (2 * G0), rel=1e-9)  # eq. 18
    h4 = h2 + v2 * 4.0 - 0.5 * G0 * 16.0
    v_p = math.sqrt(2 * w2 / (math.pi * 0.25 / 4 * 1.225 * 1.3))     # eq. 26
    assert h.ejection_altitude == pytest.approx(h4) and h.descent_rate == pytest.approx(v_p, rel=1e-4)
    assert h.landing_time == pytest.approx(tb + 4.0 + h4 / v_p, rel=1e-6)   # eq. 27
    # the hand method agrees with the drag-free numerical flight to the memo's averaging error
    exact = fly(r, drag=no_drag(r), eject="apogee")
    assert h.burnout_speed == pytest.approx(exact.burnout.speed, rel=0.02)
    assert h.apogee == pytest.approx(exact.apogee.altitude, rel=0.03)


def test_bundled_examples_fly_plausibly():
    # The model rockets; supersonic.toml (a high-power rocket past Mach 1) has its own tests (test_max_mach.py).
    for path in sorted(p for p in EXAMPLES.glob("*.toml") if p.stem != "supersonic"):
        rocket = load(path)
        f = fly(rocket)
        assert 10 < f.rail_exit.speed < 40, path.name
        assert 20 < f.apogee.altitude < 2000, path.name
        assert f.max_mach < 0.8 and 5 * G0 < f.max_acceleration < 60 * G0, path.name
        assert f.burnout.time < f.apogee.time < f.landing.time
        assert 1.0 < f.descent_rate < 10.0, path.name
        assert f.apogee.altitude < hand_method(rocket, delay=f.delay).apogee   # drag always costs height


# OpenRocket's own simulations stored in the reference file a-simple-model-rocket.ork (its motor
# configurations, 1 m rod, 2 m/s wind): max altitude m, max speed m/s, time to apogee s, flight time s,
# launch-rod speed m/s, optimum delay s — as OpenRocket saved them in <flightdata>.
OPENROCKET = {"A8-3": (50.59, 29.249, 3.481, 15.888, 15.365, 2.751),
              "B4-4": (135.071, 53.178, 5.265, 37.935, 17.788, 4.373),
              "C6-3": (278.656, 95.284, 5.419, 72.605, 17.794, 5.985),
              "C6-5": (316.583, 95.282, 7.273, 83.514, 17.793, 5.964),
              "C6-7": (319.75, 95.278, 7.806, 84.386, 17.794, 5.995)}


@pytest.mark.parametrize("spec", sorted(OPENROCKET))
def test_agrees_with_openrocket_stored_simulations(spec):
    from conftest import ROOT
    from windtunnel.inputs import motors
    base = load(ROOT / "tests" / "data" / "ork" / "a-simple-model-rocket.ork")
    motor, delay = motors.find(spec)
    rocket = dataclasses.replace(base, motor=MotorMount(motor, base.motor.x_aft, delay))
    f = fly(rocket)
    # OpenRocket 24.12 stores the speed where the rocket has moved the whole rod length (its engine tests the
    # rod length, not its own effective length); ours leaves the rail when the aft lug clears it, sooner.
    climb = slice(0, int(np.argmax(f.z)) + 1)
    rod_speed = float(np.interp(1.0, f.z[climb], f.speed[climb]))
    assert f.rail_exit.speed < rod_speed
    ours = (f.apogee.altitude, f.max_speed, f.apogee.time, f.landing.time, rod_speed, f.ideal_delay)
    # Independent tools, different thrust-curve files and a 2 m/s wind in OpenRocket's runs: a few percent.
    assert ours == pytest.approx(OPENROCKET[spec], rel=0.04)


def test_an_unstable_design_is_flagged():
    f = fly(load(EXAMPLES / "unstable.toml"))
    assert f.rail_exit.margin_calibers < 0 and any(w.startswith("UNSTABLE") for w in f.warnings)
    assert not any(w.startswith("UNSTABLE") for w in fly(load(EXAMPLES / "alpha.toml")).warnings)


def _same_flight(a, b, fields=("t", "z", "vz", "acceleration", "mach")):
    """Two flights with the same samples and events (bit for bit: the same arithmetic)."""
    for field in fields:
        assert np.array_equal(getattr(a, field), getattr(b, field)), field
    for event in ("burnout", "apogee", "coast_apogee", "ejection", "landing"):
        assert getattr(a, event) == getattr(b, event), event


def test_one_memo_climb_serves_every_flight_of_a_vehicle():
    """The memo's climb is stepped once per vehicle (memo_steps.Climb): the best-delay search's climb to apogee
    and the flight of that delay share it, and a vehicle already flown to landing without ejection flies any
    delay as a fresh vehicle does (a climb stepped further than a flight needs ends where that flight's does)."""
    from windtunnel.flight.vehicle import vehicle_of
    rocket = load(EXAMPLES / "alpha.toml")                 # no delay in the design: the best offered one
    best = fly(rocket, method="memo", dt=0.02)
    assert any("no delay given" in w for w in best.warnings)
    _same_flight(best, fly(rocket, method="memo", dt=0.02, delay=best.delay))   # that delay, climbed afresh
    v = vehicle_of(rocket)
    fly(rocket, method="memo", dt=0.02, eject="none", vehicle=v)
    burn = rocket.motor.motor.burn_time
    for delay in (1.0, best.delay, 12.0):                   # before, near and after apogee
        flight = fly(rocket, method="memo", dt=0.02, delay=delay, vehicle=v)
        _same_flight(flight, fly(rocket, method="memo", dt=0.02, delay=delay))
        assert 0.0 <= flight.ejection.time - (burn + delay) < 0.02     # the first step at or after the delay
        assert flight.coast_apogee.time == best.coast_apogee.time      # the ballistic peak, whatever the delay
        if flight.ejection.time < best.coast_apogee.time:   # ejected climbing: it rises on under its device
            assert flight.ejection.time < flight.apogee.time < best.coast_apogee.time
            assert flight.ejection.altitude < flight.apogee.altitude < best.coast_apogee.altitude
        else:
            assert flight.apogee.time == best.coast_apogee.time
    _same_flight(fly(rocket, method="memo", dt=0.02, eject="apogee", vehicle=v),
                 fly(rocket, method="memo", dt=0.02, eject="apogee"))


def test_a_shared_vehicle_flies_the_rail_once_and_the_same():
    """analyze's max-Mach flight and its rail exit share one vehicle (flight/vehicle.vehicle_of): the rail exit
    after the max-Mach flight is the one a vehicle of its own gives; a vehicle is for one launch's air."""
    from windtunnel.flight.max_mach import powered_flight
    from windtunnel.flight.vehicle import vehicle_of
    rocket = load(EXAMPLES / "freeform.toml")
    v = vehicle_of(rocket)
    powered_flight(rocket, Launch(), vehicle=v)
    assert rail_exit(rocket, Launch(), vehicle=v) == rail_exit(rocket, Launch())
    with pytest.raises(ValueError, match="air"):
        rail_exit(rocket, Launch(atmosphere=Atmosphere(1500.0)), vehicle=v)


def test_memo_kinematics_take_the_drag_the_climb_stepped_with():
    """The memo flight's accelerations use the drag its climb found at each sample (memo_steps.Climb.drag);
    worked out from the drag build-up at every sample instead they agree to rounding: the drag is that of
    its own sample, not of the one before or after (a step later it differs by ~1e-3)."""
    from windtunnel.flight import memo_steps, results
    from windtunnel.flight.recovery import recovery_cds
    from windtunnel.flight.vehicle import vehicle_of
    rocket = load(EXAMPLES / "alpha.toml")
    v, launch, cds = vehicle_of(rocket), Launch(), recovery_cds(rocket)
    run = memo_steps.run_memo(rocket, v, launch, "apogee", None, cds, 0.02, None)
    recorded = run["segments"][0][3]
    assert np.isfinite(recorded[:-1]).all() and np.isnan(recorded[-1])
    unknown = {**run, "segments": [s[:3] for s in run["segments"]]}
    a, b = (results.assemble(rocket, v, launch, r, "apogee", None, cds, "memo", [], None) for r in (run, unknown))
    assert np.array_equal(a.mach, b.mach)
    scale = np.abs(b.acceleration).max()
    assert np.abs(a.acceleration - b.acceleration).max() <= 1e-13 * scale
    assert np.abs(a.axial_acceleration - b.axial_acceleration).max() <= 1e-13 * scale


def test_a_recovery_only_flight_has_the_full_flights_events_and_recovery_figures():
    """The checks' recovery flight (``fly(recovery_only=True)``) leaves out the rail-exit state, the margins at
    max Mach and max q and the C_D table, which its assessment works out for itself, and the accelerations, which
    no check reads; everything else, the facts the checks read, is the full flight's, bit for bit."""
    from windtunnel.checks import _facts
    for name in ("alpha.toml", "big_vonkarman.toml", "supersonic.toml"):
        rocket = load(EXAMPLES / name)
        full = fly(rocket, method="memo", dt=0.02)
        lean = fly(rocket, method="memo", dt=0.02, recovery_only=True)
        assert full.rail_exit is not None and full.at_max_mach is not None and full.cd_table
        assert lean.rail_exit is None and lean.at_max_mach is None and lean.at_max_q is None and lean.cd_table == ()
        assert lean.acceleration is None and lean.axial_acceleration is None and math.isnan(lean.max_acceleration)
        assert _facts(lean) == _facts(full)
        _same_flight(lean, full, ("t", "z", "vz", "mach"))


def test_the_air_on_a_column_is_each_heights_own_to_the_bit():
    """``Atmosphere.density_and_sound`` (a settled descent's heights at once): ``fast``'s density and speed of sound
    at each height, on the standard day, at a high site, on a warm day and past the tropopause, in any shape."""
    import numpy as np

    from windtunnel.flight.atmosphere import Atmosphere
    heights = np.array([[-500.0, 0.0, 3.25, 1234.5], [2000.0, 8000.0, 10999.0, 0.1]])
    for air in (Atmosphere(), Atmosphere(1500.0), Atmosphere.at_site(300.0, 290.0)):
        for h in (heights, np.append(heights, 12000.0), heights[0].tolist()):
            rho, a = air.density_and_sound(h)
            alone = np.array([air.fast(z) for z in np.ravel(h).tolist()])
            assert rho.shape == np.shape(h)
            assert rho.ravel().tolist() == alone[:, 0].tolist() and a.ravel().tolist() == alone[:, 1].tolist()
