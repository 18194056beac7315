"""The lock-step flights of a sweep chunk (flight/lockstep.py) against the scalar flights, variant by variant.

The independent number is the scalar code's own: the same variant's vehicle flown one at a time by
``rail._rail_rk4``, ``max_mach.powered_flight`` and ``memo_steps.Climb``. Each lock-step result must be the scalar
one to 1e-12 relative (1e-9 absolute near zero: numpy's log and powers may differ from math's by an ulp), with
the same events at the same steps, and every variant the scalar flights refuse must be left to them.
"""
from __future__ import annotations

import dataclasses
import math
import tomllib

import numpy as np
import pytest

import windtunnel
from windtunnel.checks import FLIGHT_STEP
from windtunnel.flight import landings, lockstep
from windtunnel.flight.fleet import Fleet
from windtunnel.flight.max_mach import POWERED_STEP, powered_flight, powered_key
from windtunnel.flight.memo_steps import climb, climb_key
from windtunnel.flight.rail import Launch, launch_in, rail_key, rail_phase
from windtunnel.flight.trajectory import fly, recovery_key
from windtunnel.flight.vehicle import DIVERGED, vehicle_of
from windtunnel.inputs import design
from windtunnel.studies import sweep, vary

from conftest import EXAMPLES, ROOT

ORK = ROOT / "tests" / "data" / "ork"
N = lockstep.MIN_GROUP + 2   # a group large enough to step in lock-step


def close(a, b) -> bool:
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a.shape == b.shape and bool(np.all((np.abs(a - b) <= 1e-12 * np.abs(b) + 1e-9) | np.isnan(a) & np.isnan(b)))


def variants(path, field: str, values, *more) -> list:
    """The rockets of a sweep of ``field`` over ``values`` (the design reader's, as ``windtunnel sweep``'s);
    ``more``: (field, values) pairs varied with it, value by value."""
    data = tomllib.loads(path.read_text())
    fields = [field] + [f for f, _ in more]
    steps = [vary.parse_path(f) for f in fields]
    return [design.from_dict(vary.apply(data, steps, list(row)), str(path), path.parent)
            for row in zip(values, *(v for _, v in more))]


def fly_both(rockets, launches):
    """(vehicles flown in lock-step, the same variants' fresh vehicles for the scalar flights)."""
    ahead = [vehicle_of(r, launch.atmosphere) for r, launch in zip(rockets, launches)]
    lockstep.fly_ahead(list(zip(rockets, ahead, launches)), FLIGHT_STEP)
    return ahead, [vehicle_of(r, launch.atmosphere) for r, launch in zip(rockets, launches)]


def assert_same_flights(rockets, launches) -> int:
    """Every flight of each variant as the scalar code flies it; returns how many were flown in lock-step."""
    ahead, alone = fly_both(rockets, launches)
    flown = 0
    for rocket, a, b, launch in zip(rockets, ahead, alone, launches):
        flown += climb_key(launch, FLIGHT_STEP) in a.kept
        exit_a, exit_b = rail_phase(a, launch), rail_phase(b, launch)
        assert (exit_a is None) == (exit_b is None)
        if exit_b is None:
            continue
        assert close(exit_a[0], exit_b[0]) and close(exit_a[1], exit_b[1])
        for x, y in zip(powered_flight(rocket, launch, vehicle=a), powered_flight(rocket, launch, vehicle=b)):
            assert close(x, y)
        # the recovery flight, as the checks fly it, on the climb kept; then on from it, scalar again, 3 s further
        flights = [_recovery(rocket, launch, v) for v in (a, b)]
        assert flights[0] == flights[1] if isinstance(flights[1], str) else close(*flights)
        ca, cb = climb(a, launch, FLIGHT_STEP), climb(b, launch, FLIGHT_STEP)
        later = cb.t[-1] + 3.0
        assert ca.until(later) == cb.until(later)
        assert list(ca.found.items()) == list(cb.found.items())
        n = len(cb.t)
        for name in ("t", "x", "z", "vx", "vz", "m", "drag"):
            assert close(getattr(ca, name)[:n], getattr(cb, name)), name
    return flown


def _recovery(rocket, launch, vehicle):
    """The memo flight's apogee and landing as the checks fly it (``checks._flight``), or its error."""
    try:
        flight = fly(rocket, launch, method="memo", dt=FLIGHT_STEP, vehicle=vehicle)
    except ValueError as exc:
        return str(exc)
    return [math.nan if x is None else x for x in (flight.apogee.altitude, flight.apogee.time, flight.landing.time,
                                                   flight.deployment_speed, flight.max_speed)]


def still(rockets, rail: float = 1.0) -> list:
    return [launch_in(rail, vehicle_of(r)) for r in rockets]


SWEEPS = [
    (EXAMPLES / "alpha.toml", "fins[0].span", np.linspace(0.02, 0.07, N)),
    (EXAMPLES / "alpha.toml", "mass[0].mass", np.linspace(0.001, 2.0, N)),          # the heaviest cannot lift
    (EXAMPLES / "two_stage.toml", "stage[0].fins[0].span", np.linspace(0.02, 0.04, N)),
    (EXAMPLES / "freeform.toml", "mass[0].mass", np.linspace(0.005, 0.3, N)),         # a motor's mass table
    (EXAMPLES / "supersonic.toml", "fins[0].span", np.linspace(0.04, 0.08, N)),       # past Mach 1: wave drag
]


@pytest.mark.parametrize("path, field, values", SWEEPS, ids=lambda p: getattr(p, "stem", None))
def test_sweeps_of_the_bundled_examples_fly_as_the_scalar_flights(path, field, values):
    rockets = variants(path, field, values.tolist())
    lifting = sum(vehicle_of(r).can_lift(1.0) for r in rockets)
    assert assert_same_flights(rockets, still(rockets)) == lifting > lockstep.MIN_GROUP // 2


def test_two_motors_with_different_curves_each_step_as_a_group():
    spans = ("fins[0].span", np.linspace(0.03, 0.06, 2 * N).tolist())   # and their own fin sizes
    rockets = variants(EXAMPLES / "alpha.toml", "motor.designation", ["C6-5"] * N + ["D12-5"] * N, spans)
    assert assert_same_flights(rockets, still(rockets)) == 2 * N


def test_rail_lengths_and_launch_angles():
    rockets = variants(EXAMPLES / "alpha.toml", "fins[0].span", [0.04] * N)
    rails = [Launch(rail_length=length, angle=math.radians(angle))
             for length, angle in zip(np.linspace(0.0, 2.0, N), np.linspace(0.0, 30.0, N))]
    assert assert_same_flights(rockets, rails) == N


@pytest.mark.parametrize("name", ["a-simple-model-rocket.ork", "two-stage-high-power-rocket.ork"])
def test_an_openrocket_file_on_rails_of_every_length(name):
    """The .ork's rocket (the high-power one with four rail buttons) from rails 0.3 to 3 m, at its site."""
    rocket = windtunnel.load(ORK / name)
    rockets = [rocket] * N
    assert assert_same_flights(rockets, [launch_in(x, vehicle_of(rocket)) for x in np.linspace(0.3, 3.0, N)]) == N


def test_a_diverging_variant_and_one_on_the_pad_are_left_to_the_scalar_flights():
    rockets = variants(EXAMPLES / "alpha.toml", "fins[0].span", np.linspace(0.03, 0.06, N).tolist())
    launches = still(rockets)
    vehicles = [vehicle_of(r) for r in rockets]
    huge = vehicles[0].drag
    vehicles[3] = vehicle_of(rockets[3], drag=dataclasses.replace(huge, given=1e5))   # the same structure
    heavy = dataclasses.replace(rockets[5], masses=tuple(dataclasses.replace(m, mass=5.0) for m in rockets[5].masses))
    rockets[5], vehicles[5] = heavy, vehicle_of(heavy)
    lockstep.fly_ahead(list(zip(rockets, vehicles, launches)), FLIGHT_STEP)
    diverging, pad = vehicles[3], vehicles[5]
    assert powered_key(diverging, launches[3], POWERED_STEP) not in diverging.kept   # left to the scalar flight,
    with pytest.raises(ValueError, match=DIVERGED[:40]):                              # which refuses it
        powered_flight(rockets[3], launches[3], vehicle=diverging)
    assert pad.kept[rail_key(pad, launches[5])] is None and climb_key(launches[5], FLIGHT_STEP) not in pad.kept
    with pytest.raises(ValueError, match="never leaves the launch rail"):
        climb(pad, launches[5], FLIGHT_STEP)
    others = [v for i, v in enumerate(vehicles) if i not in (3, 5)]
    assert all(powered_key(v, launches[0], POWERED_STEP) in v.kept for v in others)


def test_a_mixed_chunk_gives_each_variant_the_row_it_has_alone():
    """Rows of a chunk mixing structures (a rail button for the lug, fins off the body, a rocket its motor cannot
    lift, a second motor) are the rows of its variants one at a time."""
    path = EXAMPLES / "alpha.toml"
    data = tomllib.loads(path.read_text())
    datas = [vary.apply(data, [vary.parse_path("fins[0].span")], [f"{span} mm"]) for span in range(30, 30 + N)]
    button = {**data["lug"][0], "kind": "button", "height": 5, "diameter": 8, "side_area": 20}
    for key in ("inner_diameter", "length"):
        button.pop(key)
    datas += [{**data, "lug": [button]},
              vary.apply(data, [vary.parse_path("fins[0].position")], ["2000 mm"]),
              vary.apply(data, [vary.parse_path("mass[0].mass"), vary.parse_path("motor.designation")],
                         ["800 g", "1/2A6-2"]),
              vary.apply(data, [vary.parse_path("motor.designation")], ["D12-5"]),
              vary.apply(data, [vary.parse_path("mass[0].mass")], ["3000 g"])]   # heavier than steel: refused
    options = sweep.SweepOptions()
    together, alone = sweep.chunk_rows(datas, str(path), options), [sweep.variant_row(d, str(path), options)
                                                                    for d in datas]
    assert [set(r) for r in together] == [set(r) for r in alone]
    assert "error" in together[N + 1] and "error" not in together[N] and together[N + 2]["ready"] == "no-go"
    assert "rail_exit_speed" in together[N + 2]["failed_checks"] and "error" in together[N + 4]
    for a, b in zip(together, alone):
        for key in b:
            assert close(a[key], b[key]) if isinstance(b[key], float) else a[key] == b[key], key


def test_a_mass_table_is_interpolated_as_numpy_interpolates():
    """Fleet's row-by-row np.interp (a motor file's mass table) against np.interp itself, bit for bit, at the
    curve's points, between them and beyond both ends."""
    rockets = variants(EXAMPLES / "freeform.toml", "mass[0].mass", np.linspace(0.005, 0.3, 7).tolist())
    motor = rockets[0].motor.motor     # its .rse says auto-calc-mass: given a table, as a file of auto-calc 0 is
    tabled = dataclasses.replace(motor, mass_curve=tuple(float(motor.mass_at(t)) for t in motor.time))
    rockets = [dataclasses.replace(r, motor=dataclasses.replace(r.motor, motor=tabled)) for r in rockets]
    vehicles = [vehicle_of(r) for r in rockets]
    assert all(v.mass_table is not None for v in vehicles)
    fleet = Fleet(vehicles)
    times = vehicles[0].times
    probes = sorted(set(times) | {-1.0, 1e3} | {0.5 * (a + b) for a, b in zip(times, times[1:])})
    for t in probes:
        expected = [float(np.interp(t, v.times, v.mass_table)) for v in vehicles]
        assert fleet.mass(float(t), None).tolist() == expected
        assert fleet.mass(np.full(len(vehicles), t), None).tolist() == expected


def test_the_powered_grids_are_the_scalar_flight_s_time_for_time():
    """``_grids`` against ``powered_flight``'s own loop (``t += h`` through the curve's points after the exit), bit
    for bit: exits before the first point, on a point, between points and at or past the last (one step of 0)."""
    knots = [0.0, 0.013, 0.1, 0.35, 0.351, 1.2, 1.9]

    def scalar(t):
        ts, hs = [t], []
        for knot in [tk for tk in knots if tk > t] or [t]:
            n = max(1, math.ceil((knot - t) / POWERED_STEP))
            h = (knot - t) / n
            for _ in range(n):
                t += h
                ts.append(t)
                hs.append(h)
        return ts, hs
    starts = [0.0, 0.0001, 0.013, 0.2, 0.3509, 0.351, 1.0, 1.9, 2.5]
    T, H, counts = lockstep._grids(knots, starts)
    for j, start in enumerate(starts):
        ts, hs = scalar(start)
        assert counts[j] == len(hs)
        assert T[:counts[j] + 1, j].tolist() == ts and H[:counts[j], j].tolist() == hs
        assert not T[counts[j] + 1:, j].any() and not H[counts[j]:, j].any()


def test_thrust_and_mass_of_each_row_s_times_are_thrust_and_mass_bit_for_bit():
    """``Fleet.thrust_and_mass`` (the curve's segment looked up once) against ``thrust`` and ``mass``, at the
    curve's points, between them, before ignition and past burnout; a mass table's the same way."""
    for path in (EXAMPLES / "alpha.toml", EXAMPLES / "freeform.toml"):
        rockets = variants(path, "mass[0].mass", np.linspace(0.005, 0.3, 5).tolist())
        fleet = Fleet([vehicle_of(r) for r in rockets])
        times = fleet.model.times
        probes = sorted(set(times) | {-1.0, 1e3} | {0.5 * (a + b) for a, b in zip(times, times[1:])})
        at = np.array([[t + 1e-3 * k for k in range(len(rockets))] for t in probes])   # (probes, rows)
        f, m = fleet.thrust_and_mass(at)
        assert f.tolist() == fleet.thrust(at).tolist() and m.tolist() == fleet.mass(at, fleet.thrust(at)).tolist()


def test_climbs_longer_than_their_first_room_are_the_scalar_ones(monkeypatch):
    """A chunk's climbs stepped past the room they start with (``CLIMB_STEPS``, doubled as they go on) are the
    scalar climbs."""
    monkeypatch.setattr(lockstep, "CLIMB_STEPS", 16)
    rockets = variants(EXAMPLES / "alpha.toml", "fins[0].span", np.linspace(0.02, 0.07, N).tolist())
    assert assert_same_flights(rockets, still(rockets)) == N


def same_flight(a, b) -> bool:
    """Two Flights alike, field by field: numbers to 1e-12 (``close``), the rest equal."""
    for field in dataclasses.fields(b):
        x, y = getattr(a, field.name), getattr(b, field.name)
        if dataclasses.is_dataclass(y) and x is not None:
            x, y = dataclasses.asdict(x), dataclasses.asdict(y)
            if x.keys() != y.keys() or not all(close(x[k], y[k]) if isinstance(y[k], float) else x[k] == y[k]
                                               for k in y):
                return False
        elif isinstance(y, (np.ndarray, float)) and not isinstance(x, type(None)):
            if not close(x, y):
                return False
        elif x != y:
            return False
    return True


def recovery_flight(rocket, launch, vehicle):
    """``checks._flight``'s flight (its launch_cg left out: a recovery-only flight does not read it), or its error."""
    try:
        return fly(rocket, launch, method="memo", dt=FLIGHT_STEP, vehicle=vehicle, recovery_only=True)
    except ValueError as exc:
        return str(exc)


def assert_same_recovery_flights(rockets, launches) -> int:
    """The checks' recovery flight of each variant, as the chunk flies it (kept, landings.py) and as ``fly`` flies
    it alone on the same lock-step climb; returns how many the chunk flew."""
    ahead = [vehicle_of(r, launch.atmosphere) for r, launch in zip(rockets, launches)]
    alone = [vehicle_of(r, launch.atmosphere) for r, launch in zip(rockets, launches)]
    for vehicles in (ahead, alone):
        lockstep.fly_ahead(list(zip(rockets, vehicles, launches)), FLIGHT_STEP)
    kept = 0
    for rocket, a, b, launch in zip(rockets, ahead, alone, launches):
        kept += b.kept.pop(recovery_key(launch, FLIGHT_STEP), None) is not None
        x, y = recovery_flight(rocket, launch, a), recovery_flight(rocket, launch, b)
        assert x == y if isinstance(y, str) else same_flight(x, y)
    return kept


@pytest.mark.parametrize("path, field, values", SWEEPS, ids=lambda p: getattr(p, "stem", None))
def test_the_recovery_flights_of_a_chunk_are_the_scalar_ones(path, field, values):
    rockets = variants(path, field, values.tolist())
    assert assert_same_recovery_flights(rockets, still(rockets)) > lockstep.MIN_GROUP // 2


def test_a_mixed_chunk_s_recovery_flights():
    """A chunk of one motor mixing fin counts, recovery devices (a streamer, none, a dual deploy, an ejection at
    apogee), tube fins (their drag left to the scalar flights), a rail at an angle and a rocket its motor cannot
    lift: each flight as ``fly`` flies it on the same climb and, to 1e-12, as it flies a fresh vehicle alone; and
    the chunk's rows are the rows of its variants one at a time."""
    path = EXAMPLES / "alpha.toml"
    data = tomllib.loads(path.read_text())
    datas = [vary.apply(data, [vary.parse_path("fins[0].span")], [f"{span} mm"]) for span in range(30, 30 + N)]
    tube = {"count": 6, "length": 40, "diameter": 12, "thickness": 0.5, "position": 230, "material": "cardboard"}
    drogue = {"kind": "parachute", "diameter": 150, "deploy": "apogee"}
    main = {"kind": "parachute", "diameter": 300, "deploy": "altitude", "deploy_altitude": "30 m"}
    datas += [vary.apply(data, [vary.parse_path("fins[0].count")], [4]),
              {**data, "recovery": {"kind": "streamer", "length": 600, "width": 50}},
              {k: d for k, d in data.items() if k != "recovery"},
              {**data, "recovery": [drogue, main]},
              {**data, "recovery": {**data["recovery"], "deploy": "apogee"}},
              {**data, "tube_fins": [tube]},
              vary.apply(data, [vary.parse_path("mass[0].mass")], ["3000 g"])]
    rockets = [design.from_dict(d, str(path), path.parent) for d in datas]
    launches = still(rockets)
    launches[3] = dataclasses.replace(launches[3], angle=math.radians(10.0))
    assert assert_same_recovery_flights(rockets, launches) >= N + 2
    ahead = [vehicle_of(r, launch.atmosphere) for r, launch in zip(rockets, launches)]
    lockstep.fly_ahead(list(zip(rockets, ahead, launches)), FLIGHT_STEP)
    for rocket, v, launch in zip(rockets, ahead, launches):
        x, y = recovery_flight(rocket, launch, v), recovery_flight(rocket, launch, vehicle_of(rocket))
        assert x == y if isinstance(y, str) else same_flight(x, y)
    options = sweep.SweepOptions()
    together, alone = sweep.chunk_rows(datas, str(path), options), [sweep.variant_row(d, str(path), options)
                                                                    for d in datas]
    assert [set(r) for r in together] == [set(r) for r in alone]
    for a, b in zip(together, alone):
        for key in b:
            assert close(a[key], b[key]) if isinstance(b[key], float) else a[key] == b[key], key


def test_a_recovery_flight_whose_drag_refuses_is_left_to_fly():
    """Where the recovery flight works the drag out itself (its ejection's sample) and the drag model refuses (a
    nose of unknown wave drag past Mach 0.8), that flight is left to ``fly``, which refuses it too; the others of
    the chunk are flown."""
    rockets = variants(EXAMPLES / "alpha.toml", "fins[0].span", np.linspace(0.03, 0.06, N).tolist())
    launches = still(rockets)
    vehicles = [vehicle_of(r) for r in rockets]

    def refuse(mach, reynolds):
        raise ValueError("the flight passes Mach 0.8 (a test's refusal)")
    object.__setattr__(vehicles[4].drag, "cd", refuse)   # read by the flight's kinematics, not by the climb
    lockstep.fly_ahead(list(zip(rockets, vehicles, launches)), FLIGHT_STEP)
    kept = [recovery_key(launch, FLIGHT_STEP) in v.kept for v, launch in zip(vehicles, launches)]
    assert kept == [i != 4 for i in range(N)]
    with pytest.raises(ValueError, match="a test's refusal"):
        fly(rockets[4], launches[4], method="memo", dt=FLIGHT_STEP, vehicle=vehicles[4], recovery_only=True)


@pytest.mark.parametrize("reynolds", [(1e2, 1e8), (1e2, 5e3), (2e5, 1e8)], ids=["mixed", "all-low", "all-high"])
def test_the_stacked_drag_is_each_row_s_scalar_drag(reynolds):
    """DragRows.cd row by row against DragModel.cd: rows below Re 1e4 (the laminar plate's friction) and with a lug's
    pipe flow laminar beside rows without, all of one kind, and the rows a group keeps (take)."""
    from windtunnel.flight.drag_rows import DragRows
    models = [vehicle_of(r, Launch().atmosphere).drag
              for r in variants(EXAMPLES / "alpha.toml", "fins[0].span", [f"{30 + k} mm" for k in range(N)])]
    rows = DragRows(models)
    rng = np.random.default_rng(3)
    mach, re = rng.uniform(0.0, 0.8, N), np.exp(rng.uniform(*np.log(reynolds), N))
    for keep in (np.arange(N), np.arange(0, N, 3)):
        cd, bad = rows.take(keep).cd(mach[keep], re[keep])
        assert bad is None
        assert close(cd, [models[i].cd(float(mach[i]), float(re[i])) for i in keep])


@pytest.mark.parametrize("machs", [(0.85, 1.3), (0.95, 1.08), (1.0, 1.09), (1.1, 2.4), (0.5, 1.05)],
                         ids=["across", "transonic", "past-1", "past-1.1", "below-and-past-1"])
def test_the_stacked_drag_past_mach_1_is_each_row_s_scalar_drag(machs):
    """DragRows.cd row by row against DragModel.cd past Mach 0.9 (supersonic.toml: rounded fin edges, a nose of
    known wave drag), where every row, or only some, takes the supersonic branches; a row of NaN Mach among them."""
    from windtunnel.flight.drag_rows import DragRows
    models = [vehicle_of(r, Launch().atmosphere).drag
              for r in variants(EXAMPLES / "supersonic.toml", "fins[0].span", [f"{40 + k} mm" for k in range(N)])]
    rows = DragRows(models)
    rng = np.random.default_rng(5)
    mach, re = rng.uniform(*machs, N), np.exp(rng.uniform(np.log(1e5), np.log(1e8), N))
    mach[[0, -1]] = machs   # the range's ends themselves
    for given in (mach, np.where(np.arange(N) == 3, np.nan, mach)):
        with np.errstate(all="ignore"):   # as the lock-step flights step (the subsonic terms past Mach 1: NaN)
            cd, bad = rows.cd(given, re)
        assert bad is None or not bad.any()
        assert close(cd[~np.isnan(given)], [models[i].cd(float(given[i]), float(re[i]))
                                            for i in np.flatnonzero(~np.isnan(given))])
        assert np.isnan(cd[np.isnan(given)]).all()


@pytest.mark.parametrize("machs", [(0.5, 0.95), (1.21, 1.23), (0.81, 2.9), (2.5, 3.5)],
                         ids=["onset", "one-interval", "wide", "to-the-grid-s-end"])
def test_one_nose_s_wave_drag_looked_up_is_the_per_row_interpolation_to_the_bit(machs):
    """Where every row has the same nose (a sweep of the fins), DragRows looks its wave drag up per grid interval
    among those the rows' Mach range spans: the very floats of the per-row interpolation (a NaN row among them,
    Mach held at the grid's last); a sweep of the nose interpolates per row."""
    from windtunnel.flight.drag_rows import DragRows
    path = EXAMPLES / "supersonic.toml"
    models = [vehicle_of(r, Launch().atmosphere).drag
              for r in variants(path, "fins[0].span", [f"{40 + k} mm" for k in range(N)])]
    rows = DragRows(models)
    assert rows.nose_steps is not None
    assert DragRows([vehicle_of(r, Launch().atmosphere).drag for r in variants(
        path, "component[0].length", [f"{250 + k} mm" for k in range(N)])]).nose_steps is None
    per_row = rows.take(np.arange(N))
    per_row.nose_steps = None
    rng = np.random.default_rng(7)
    mach, re = rng.uniform(*machs, N), np.exp(rng.uniform(np.log(1e5), np.log(1e8), N))
    mach[::5] = np.round(mach[::5], 2)   # on the grid's points
    for given in (mach, np.where(np.arange(N) == 3, np.nan, mach)):
        with np.errstate(all="ignore"):
            looked_up, per_row_cd = rows.cd(given, re)[0], per_row.cd(given, re)[0]
        assert looked_up.tobytes() == per_row_cd.tobytes()


def test_the_peaks_of_many_flights_at_once_are_each_flight_s_own():
    """``landings._peaks`` (every flight's samples one after another, its climb's then its descent's) gives what
    ``flight_of`` finds of each flight alone: the first highest sample, the max speed and Mach up to the ejection
    (the climb's last sample), the max Mach; None for a flight with a NaN height."""
    rng = np.random.default_rng(7)
    sizes = np.array([5, 2, 7, 4, 6, 3])
    climbed = np.array([3, 1, 5, 2, 5, 1])
    t = np.concatenate([np.sort(rng.random(n)) for n in sizes])
    z, speed, mach = rng.random(t.size).round(1), rng.random(t.size), rng.random(t.size)
    z[9] = np.nan                     # in the third flight: its top is NaN
    z[0:3] = [0.9, 0.9, 0.1]          # a tie: the first
    mach[20] = np.nan                 # in the fifth flight's climb
    speed[23] = np.nan                # in the fifth flight's descent: not up to its ejection
    starts = np.cumsum(sizes) - sizes
    for s, n, c, got in zip(starts, sizes, climbed, landings._peaks(z, speed, mach, starts, climbed, sizes)):
        at = slice(s, s + n)
        up = t[at] <= t[s + c - 1]   # up to the ejection, as flight_of takes it
        if np.isnan(z[at]).any():
            assert got is None
            continue
        want = (int(np.argmax(z[at])), float(speed[at][up].max()), float(mach[at][up].max()), float(mach[at].max()))
        assert got[0] == want[0] and np.array_equal(got[1:], want[1:], equal_nan=True)


def test_without_recovery_flights_only_the_rail_exits_and_powered_flights_are_flown():
    """A staged design's sweep asks its stacks' rail exits and powered flights, not their recovery flights (its
    staged flight's are checked): none is flown, and the two flown are the scalar ones."""
    rockets = variants(EXAMPLES / "two_stage.toml", "stage[0].fins[0].span", np.linspace(0.02, 0.04, N))
    launches = still(rockets)
    ahead = [vehicle_of(r, launch.atmosphere) for r, launch in zip(rockets, launches)]
    lockstep.fly_ahead(list(zip(rockets, ahead, launches)), FLIGHT_STEP, recovery=False)
    for rocket, v, launch in zip(rockets, ahead, launches):
        assert rail_key(v, launch) in v.kept and powered_key(v, launch, POWERED_STEP) in v.kept
        assert climb_key(launch, FLIGHT_STEP) not in v.kept and recovery_key(launch, FLIGHT_STEP) not in v.kept
        alone = vehicle_of(rocket, launch.atmosphere)
        for x, y in zip(powered_flight(rocket, launch, vehicle=v), powered_flight(rocket, launch, vehicle=alone)):
            assert close(x, y)


@pytest.mark.parametrize("path, field, values", SWEEPS[:1] + SWEEPS[3:], ids=lambda p: getattr(p, "stem", None))
def test_the_powered_flights_peaks_kept_are_each_run_s_own(path, field, values):
    """The max Mach, its sample, the max q's and the speeds there that the lock-step keeps with each powered flight
    (``max_mach.run_peaks``) are those of the run alone: its Mach's maximum, the first sample at it and at q's,
    ``np.hypot`` of its own velocity there, to the bit; and the margins at max Mach and max q the assessment finds
    with them are those of the same variant flown alone, by the scalar flights."""
    from windtunnel.analysis import analyze
    from windtunnel.flight.max_mach import add_max_mach, peaks_key, run_peaks

    rockets = variants(path, field, values.tolist())
    launches = still(rockets)
    ahead, alone = fly_both(rockets, launches)
    kept = 0
    for rocket, a, b, launch in zip(rockets, ahead, alone, launches):
        run = powered_flight(rocket, launch, vehicle=a)
        if run is None:
            continue
        kept += peaks_key(run) in a.kept
        t, y, mach, q = run
        top, fastest, hardest, speeds = run_peaks(a, run)
        assert (top, fastest, hardest) == (mach.max(), int(np.argmax(mach)), int(np.argmax(q)))
        assert speeds == (np.hypot(y[2], y[3])[fastest], np.hypot(y[2], y[3])[hardest])
        points = [add_max_mach(analyze(rocket), launch.rail_length, vehicle=v).extras for v in (a, b)]
        for name in ("max_mach", "max_q"):   # (None: a fin CP not covered at that Mach, in both)
            if points[1][name] is None:
                assert points[0][name] is None
                continue
            assert points[0][name].keys() == points[1][name].keys()
            assert close(list(points[0][name].values()), list(points[1][name].values()))
    assert kept > lockstep.MIN_GROUP // 2
