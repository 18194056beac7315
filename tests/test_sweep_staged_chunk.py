"""A sweep chunk of a staged design reads each variant's stack, upper configurations and spent stages once, with its
rocket (the stack is the variant's rocket, stage k's configuration the stack's), works the chunk's planforms and
lateral areas out over them all, and shares what is kept: each row is still what the variant assessed alone gives,
read afresh the old way (``from_dict`` for the whole and for each upper configuration, ``stack_of`` for the staged
flight), to 1e-12."""
import math
import tomllib
from dataclasses import dataclass

from conftest import EXAMPLES

from windtunnel.flight import drag
from windtunnel.flight.atmosphere import Atmosphere
from windtunnel.inputs import design, design_stages
from windtunnel.inputs.design import assembly
from windtunnel.inputs.design.launch import launch_table
from windtunnel.studies import sweep, vary
from windtunnel.studies.assess import Conditions, assess, vehicle_for, with_own_launch, with_upper_stages
from windtunnel.studies.rows import analysis_row, failure

TWO_STAGE = EXAMPLES / "two_stage.toml"


def _alone(data: dict, file: str) -> dict:
    """The variant's row as the sweep made it before it shared its readings: everything read afresh."""
    base = TWO_STAGE.parent
    try:
        options = with_own_launch(Conditions(), launch_table(data, file))
        rocket = design.from_dict(data, file, base=base)
    except Exception as exc:   # noqa: BLE001 — the sweep's row of a variant that fails
        return {"error": failure(exc)}
    vehicle = vehicle_for(rocket, options)
    stack = design_stages.stack_of(data, file, base) if vehicle is not None else None
    n = len(data["stage"])
    result = with_upper_stages(assess(rocket, options, vehicle, stack), n,
                               lambda k: design.from_dict(data, file, base=base, stage=k), options)
    return analysis_row(result)


def _same(a, b) -> bool:
    if isinstance(a, float) and isinstance(b, float):
        return a == b or (math.isnan(a) and math.isnan(b)) or abs(a - b) <= 1e-12 * max(abs(a), abs(b))
    return a == b


def _each_alone(rows: list, datas: list, file: str) -> None:
    """Each of a chunk's ``rows`` is its variant's, read afresh (``_alone``)."""
    for row, variant in zip(rows, datas):
        alone = _alone(variant, file)
        assert row.keys() == alone.keys()
        assert all(_same(row[k], alone[k]) for k in row), [(k, row[k], alone[k]) for k in row
                                                            if not _same(row[k], alone[k])]


def test_a_staged_chunks_rows_are_each_variants_read_afresh():
    file = str(TWO_STAGE)
    data = tomllib.loads(TWO_STAGE.read_text())
    span, count = [vary.parse_path("stage[0].fins[0].span")], [vary.parse_path("stage[1].fins[0].count")]
    datas = [vary.apply(data, span, [f"{s} mm"]) for s in range(26, 58, 4)]   # eight alike: the chunk's groups
    tube = {"count": 6, "length": 40, "diameter": 12, "thickness": 0.5, "position": 230, "material": "cardboard"}
    sustainer = {**data["stage"][0], "tube_fins": [tube]}
    datas += [vary.apply(data, count, [4]),                                    # a booster of four fins
              {**data, "stage": [sustainer, data["stage"][1]]},               # a sustainer with tube fins
              vary.apply(data, [vary.parse_path("stage[1].motor.designation")], ["Z99-9"]),   # fails: no motor
              vary.apply(data, span, ["-5 mm"])]                                              # fails: a span < 0
    rows = sweep.chunk_rows(datas, file, sweep.SweepOptions())
    assert [("error" in row) for row in rows] == [False] * 10 + [True, True]
    _each_alone(rows, datas, file)


def test_variants_that_leave_the_sustainer_alone_share_its_configuration_and_its_margins():
    """A chunk of booster variants reads the sustainer's configuration once (the very Rocket, its margins analysed
    once, kept on it); a variant that changes the sustainer has its own; each row is still its variant's alone."""
    file = str(TWO_STAGE)
    data = tomllib.loads(TWO_STAGE.read_text())
    booster, span = [vary.parse_path("stage[1].fins[0].span")], [vary.parse_path("stage[0].fins[0].span")]
    datas = [vary.apply(data, booster, [f"{s} mm"]) for s in (40, 45, 50)]
    datas += [vary.apply(datas[-1], span, ["30 mm"]), vary.apply(data, booster, ["55 mm"])]
    read = sweep._ChunkReader(file, sweep.SweepOptions())
    built = [sweep._build(d, file, sweep.SweepOptions(), with_vehicle=False, read=read, refuse=False) for d in datas]
    uppers = [b.stack[0][1] for b in built]
    assert uppers[0] is uppers[1] is uppers[2] and uppers[3] is not uppers[2] and uppers[4] is not uppers[3]
    assert uppers[0] == uppers[4] and uppers[3].fins != uppers[0].fins
    rows = sweep.chunk_rows(datas, file, sweep.SweepOptions())
    _each_alone(rows, datas, file)


def test_the_stack_read_with_the_rocket_is_what_from_dict_and_stack_of_read():
    """``rocket_and_stack``: the rocket ``from_dict`` reads, the pieces ``stack_of`` reads (equal values), its
    upper configurations ``from_dict(..., stage=k)``'s, and a design's first error as ``from_dict`` raises it."""
    file = str(TWO_STAGE)
    data = tomllib.loads(TWO_STAGE.read_text())
    rocket, (phases, parts, events) = design_stages.rocket_and_stack(data, file, TWO_STAGE.parent)
    assert rocket is phases[0] and rocket == design.from_dict(data, file, base=TWO_STAGE.parent)
    assert (phases, parts, events) == tuple(design_stages.stack_of(data, file, TWO_STAGE.parent))
    assert phases[1] == design.from_dict(data, file, base=TWO_STAGE.parent, stage=1)
    for bad in ({**data, "colour": "red"}, vary.apply(data, [vary.parse_path("stage[0].fins[0].span")], ["-5 mm"])):
        try:
            design.from_dict(bad, file, base=TWO_STAGE.parent)
        except Exception as exc:   # noqa: BLE001
            expected = failure(exc)
        try:
            design_stages.rocket_and_stack(bad, file, TWO_STAGE.parent)
        except Exception as exc:   # noqa: BLE001
            assert failure(exc) == expected
        else:
            raise AssertionError("read without its error")


def _flight_numbers(staged) -> list:
    """Every number of a staged flight's phases, upper-stage flight and spent stages' flights."""
    flights = [staged.flight, *(f for _, f, _ in staged.dropped)]
    tracks = [p.track for p in staged.phases]
    return [staged.summary(), [(f.t.tolist(), f.z.tolist(), f.alpha.tolist(), f.mach.tolist()) for f in flights],
            [(tr.t.tolist(), tr.z.tolist(), tr.vz.tolist()) for tr in tracks], [p.alpha_max for p in staged.phases]]


def test_staged_flights_stepped_together_are_each_one_flown_alone_to_the_bit():
    """``rigid_lockstep.fly_together``: flights of other fin counts, one in a wind (its steps taken alone), and one
    that is refused, each as ``staging.fly_staged`` flies it by itself."""
    import dataclasses

    from windtunnel.flight import staging
    from windtunnel.flight.rigid_lockstep import fly_together
    from windtunnel.flight.trajectory import Launch
    from windtunnel.flight.wind import Wind

    file = str(TWO_STAGE)
    data = tomllib.loads(TWO_STAGE.read_text())
    span, count = [vary.parse_path("stage[0].fins[0].span")], [vary.parse_path("stage[0].fins[0].count")]
    datas = [vary.apply(data, span, ["30 mm"]), vary.apply(data, span, ["55 mm"]), vary.apply(data, count, [4]),
             data]

    def jobs():
        out = []
        for d in datas:
            phases, parts, events = design_stages.stack_of(d, file, TWO_STAGE.parent)
            out.append((phases, parts, events, Launch(rail_length=1.0)))
        phases, parts, events, launch = out[1]
        out[1] = (phases, parts, events, dataclasses.replace(launch, wind=Wind(speed=4.0)))
        phases, parts, events, launch = out[2]
        out[2] = ([dataclasses.replace(phases[0], motor=None), *phases[1:]], parts, events, launch)   # refused
        return out
    alone = []
    for phases, parts, events, launch in jobs():
        try:
            alone.append(_flight_numbers(staging.fly_staged(phases, parts, events, launch, drag.build)))
        except ValueError as exc:
            alone.append(str(exc))
    together = fly_together([staging.fly_staged_steps(p, d, e, launch, drag.build) for p, d, e, launch in jobs()])
    assert isinstance(together[2], ValueError) and str(together[2]) == alone[2]
    for n in (0, 1, 3):
        assert _flight_numbers(together[n]) == alone[n]


def test_free_rows_are_each_bodys_free_to_the_bit():
    """``body.FreeRows``: bodies of motors with and without a mass table, burning, before their ignition (an upper
    stage's clock), coasting and at rest, each column its body's ``free`` (and its α and airspeed kept)."""
    import numpy as np

    from windtunnel.flight.body import FreeRows, RigidBody
    from windtunnel.flight.vehicle import vehicle_of
    from windtunnel.flight.wind import CALM

    alpha = EXAMPLES / "alpha.toml"
    data = tomllib.loads(alpha.read_text())
    motor = [vary.parse_path("motor.designation")]
    rockets = [design.from_dict(vary.apply(data, motor, [m]), str(alpha), alpha.parent)
               for m in ("B6-4", "B6-4", "D12-5", "C6-5")]
    rockets.append(design.from_dict(tomllib.loads(TWO_STAGE.read_text()), str(TWO_STAGE), TWO_STAGE.parent))
    bodies = [RigidBody(r, vehicle_of(r), CALM) for r in rockets]
    t = np.array([0.4, 5.0, -0.3, 0.9, 0.2])
    s = np.array([[0.0, 0.1, 30.0, 1.0, 0.5, 40.0, 0.05, 0.0, 0.998749, 0.2, -0.1, 0.0],
                  [3.0, 1.0, 150.0, 2.0, -1.0, 20.0, 0.0, 0.1, 0.994987, 0.0, 0.3, 0.0],
                  [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
                  [1.0, 0.0, 60.0, 5.0, 3.0, 70.0, 0.1, 0.05, 0.993730, 0.1, 0.1, 0.0],
                  [0.5, 0.5, 20.0, 0.0, 0.0, 35.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]]).T
    rows = FreeRows(bodies)
    # again from states a little on (mostly in the cells of the call before: their coefficients taken again), one
    # far on, the one at rest set moving and another stopped
    later = s.copy()
    later[3:6] *= 1.0001
    later[3:6, 1] *= 3.0
    later[5, 2], later[3:6, 4] = 1.0, 0.0   # (1 m/s: the stand-in speed at rest, so the same cell)
    for states in (s, later, s):
        columns = rows(t, states).T.tolist()
        for n, body in enumerate(bodies):
            assert columns[n] == body.free(float(t[n]), states[:, n].tolist())
            assert tuple(x[n].item() for x in rows.last) == body.last
    # some of the columns taken alone (as a lock-step gathers those still flying), the cells they looked up with them
    cols = np.array([1, 3, 4])
    taken = rows.take(cols)
    for states in (later[:, cols], s[:, cols]):
        columns = taken(t[cols], states).T.tolist()
        assert columns == FreeRows([bodies[n] for n in cols.tolist()])(t[cols], states).T.tolist()
        for k, n in enumerate(cols.tolist()):
            assert columns[k] == bodies[n].free(float(t[n]), states[:, k].tolist())


@dataclass(frozen=True)
class _Failing(drag.ConstantDrag):
    """A drag model that raises past Mach 0.2 (as a nose of unknown wave drag raises past Mach 0.8)."""

    def cd(self, mach, reynolds):
        if mach > 0.2:
            raise ValueError("too fast for this drag model")
        return self.value


def test_a_step_that_raises_is_raised_in_its_own_flight_alone():
    """A drag model that raises past Mach 0.2 (as a nose of unknown wave drag raises past Mach 0.8): the flights
    stepped together give that flight its own error, raised where it took the step, and the others theirs."""
    from windtunnel.flight import staging
    from windtunnel.flight.rigid_lockstep import fly_together
    from windtunnel.flight.trajectory import Launch

    file = str(TWO_STAGE)
    data = tomllib.loads(TWO_STAGE.read_text())
    span = [vary.parse_path("stage[0].fins[0].span")]
    stacks = [design_stages.stack_of(vary.apply(data, span, [f"{s} mm"]), file, TWO_STAGE.parent) for s in (30, 40)]
    failing = stacks[1][0][0]

    def drag_for(rocket):
        return _Failing(0.5, rocket.reference_area) if rocket is failing else drag.build(rocket)
    launch = Launch(rail_length=1.0)
    alone = [staging.fly_staged(*stacks[0], launch, drag_for)]
    try:
        staging.fly_staged(*stacks[1], launch, drag_for)
    except ValueError as exc:
        alone.append(str(exc))
    together = fly_together([staging.fly_staged_steps(*stack, launch, drag_for) for stack in stacks])
    assert alone[1] == "too fast for this drag model" and str(together[1]) == alone[1]
    assert _flight_numbers(together[0]) == _flight_numbers(alone[0])



def _descents(make_flight, cases):
    from windtunnel.flight.rigid import Descent, Recorder
    return [Descent(make_flight(windy), Recorder(), t, list(s), cds, {"ejection": (t, s[:6])}, main)
            for cds, t, s, main, windy in cases]


UP = [0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
# (C_D·S, t, state, main, in a wind): under devices of other sizes, settling high, landing before it settles, ejected
# before apogee (crossing it on the way), one that diverges, one in a wind and one with a main (those two alone)
DESCENTS = [(0.05, 4.0, [3.0, 1.0, 150.0, 2.0, -1.0, -8.0] + UP, None, False),
            (0.2, 5.5, [0.0, 0.0, 400.0, 1.0, 0.0, 0.0] + UP, None, False),
            (0.01, 7.0, [0.0, 0.0, 12.0, 0.0, 0.0, -30.0] + UP, None, False),
            (0.08, 3.0, [1.0, 2.0, 90.0, 0.5, 0.3, 25.0] + UP, None, False),
            (1e-12, 3.0, [0.0, 0.0, 20000.0, 0.0, 0.0, -2.5e7] + UP, None, False),
            (0.05, 4.0, [3.0, 1.0, 150.0, 2.0, -1.0, -8.0] + UP, None, True),
            (0.05, 4.0, [0.0, 0.0, 300.0, 0.0, 0.0, -5.0] + UP, (150.0, 0.3, 0.5), False),
            # settling at a high site, on a warm day (its air each height alone), above the tropopause (so too)
            (0.1, 4.0, [0.0, 0.0, 250.0, 0.5, 0.0, -3.0] + UP, None, "high site"),
            (0.1, 4.0, [0.0, 0.0, 250.0, 0.5, 0.0, -3.0] + UP, None, "warm day"),
            (2.0, 6.0, [0.0, 0.0, 12000.0, 0.0, 0.0, -1.0] + UP, None, False)]
SITES = {"high site": Atmosphere(1500.0), "warm day": Atmosphere.at_site(0.0, 300.0)}
# with one whose squares overflow (numpy's raise, Python's go on to their own error): all alone
OVERFLOWING = DESCENTS[:2] + [(0.05, 4.0, [0.0, 0.0, 100.0, 0.0, 0.0, -1e200] + UP, None, False)]


def test_descents_flown_together_are_each_one_flown_alone_to_the_bit():
    """``rigid_phases.descents_together`` (through ``phases_together``): each descent's samples, events, its body's
    ``last`` and its error, as ``RigidFlight.descent`` flies it by itself."""
    import numpy as np

    from windtunnel.flight.rail import Launch
    from windtunnel.flight.rigid import RigidFlight
    from windtunnel.flight.rigid_phases import phases_together
    from windtunnel.flight.vehicle import vehicle_of
    from windtunnel.flight.wind import CALM, Wind

    alpha = EXAMPLES / "alpha.toml"
    rocket = design.from_dict(tomllib.loads(alpha.read_text()), str(alpha), alpha.parent)

    def make_flight(windy):
        if windy in SITES:
            launch = Launch(rail_length=1.0, atmosphere=SITES[windy])
        else:
            launch = Launch(rail_length=1.0, wind=Wind(speed=4.0) if windy else CALM)
        return RigidFlight(rocket, vehicle_of(rocket, launch.atmosphere), launch)

    def numbers(d, result):
        segments = [[np.asarray(x).tolist() if x is not None else None for x in seg] for seg in d.rec.segments]
        events = {k: (float(v[0]), np.asarray(v[1]).tolist()) for k, v in d.events.items()}
        return segments, events, d.flight.body.last, repr(result)
    for cases in (DESCENTS, OVERFLOWING):
        alone = []
        for d in _descents(make_flight, cases):
            try:
                result = d.alone()
            except Exception as exc:   # noqa: BLE001 — its own error
                result = exc
            alone.append(numbers(d, result))
        together = _descents(make_flight, cases)
        results = phases_together(together)
        assert [numbers(d, result) for d, result in zip(together, results)] == alone
        assert "Error" in alone[-1][-1] or "diverges" in alone[4][-1]
    together = _descents(make_flight, DESCENTS)
    assert [d.together for d in together] == [True] * 5 + [False] * 2 + [True] * 3
    phases_together(together)
    # settled in the closed form, or not
    assert [len(d.rec.segments) for d in together] == [2, 2, 1, 2, 0, 2, 4, 2, 2, 2]
    assert "apogee" in together[3].events


def test_rail_phases_flown_together_are_each_one_flown_alone_to_the_bit(monkeypatch):
    """``rigid_phases.rails_together`` (through ``phases_together``): rockets of other motors (one held on the pad
    a while: its thrust below its weight at first), on rails of other lengths and leans, one that never leaves
    (too heavy: it sits until the thrust is gone), and one in a wind (alone): each one's samples, exit (found with
    the others', on columns) and its body's ``last``, as ``RigidFlight.rail`` flies it by itself."""
    import numpy as np

    from windtunnel.flight import rigid_phases
    from windtunnel.flight.rail import Launch
    from windtunnel.flight.rigid import Rail, Recorder, RigidFlight
    from windtunnel.flight.rigid_phases import phases_together
    from windtunnel.flight.vehicle import vehicle_of
    from windtunnel.flight.wind import CALM, Wind

    alpha = EXAMPLES / "alpha.toml"
    data = tomllib.loads(alpha.read_text())
    motor, mass = [vary.parse_path("motor.designation")], [vary.parse_path("mass[0].mass")]
    cases = [("B6-4", None, 1.0, 0.0, False), ("D12-5", None, 1.5, 0.1, False), ("C6-5", None, 0.5, 0.05, False),
             ("B6-4", "1500 g", 1.0, 0.0, False), ("B6-4", "200 g", 1.0, 0.0, False), ("B6-4", None, 1.0, 0.0, True)]

    def rails():
        out = []
        for designation, heavy, length, angle, windy in cases:
            d = vary.apply(data, motor, [designation])
            d = vary.apply(d, mass, [heavy]) if heavy else d
            rocket = design.from_dict(d, str(alpha), alpha.parent)
            launch = Launch(rail_length=length, angle=angle, wind=Wind(speed=4.0) if windy else CALM)
            out.append(Rail(RigidFlight(rocket, vehicle_of(rocket, launch.atmosphere), launch), Recorder()))
        return out

    def numbers(r, result):
        r.rec.close(False)
        segments = [[np.asarray(x).tolist() for x in seg] for seg in r.rec.segments]
        return segments, r.flight.body.last, None if result is None else (result[0], list(result[1]))
    alone = [numbers(r, r.alone()) for r in rails()]
    together = rails()
    assert [r.together for r in together] == [True] * 5 + [False]
    exits, columns = [], rigid_phases._exits_together
    monkeypatch.setattr(rigid_phases, "_exits_together", lambda *a: exits.append(columns(*a)) or exits[-1])
    results = phases_together(together)
    assert [numbers(r, result) for r, result in zip(together, results)] == alone
    assert [len(found) for found in exits] == [4]   # the four that leave their rails, found on columns
    resting = [sum(v == 0.0 for v in numbers[0][0][1][5]) for numbers in alone]   # samples at rest on the pad
    assert alone[3][2] is None and alone[4][2] is not None and resting[4] > resting[0] > 0   # stays; waits longer


def test_crossings_found_together_are_each_found_alone_to_the_bit():
    """``rigid_phases._crosses``: the apogee or the ground crossed within a step of each of several flights (other
    motors, fin counts, a spent booster; the secants' iterations on columns), each as ``_cross`` finds it alone: its
    time, state, sample and its body's ``last``; and with a flight in a wind among them (the columns refuse it: each
    found alone)."""
    import numpy as np

    from windtunnel.flight.rail import Launch
    from windtunnel.flight.rigid import RigidFlight, _dp45, _normalise
    from windtunnel.flight.rigid_phases import _cross, _crosses
    from windtunnel.flight.vehicle import vehicle_of
    from windtunnel.flight.wind import CALM, Wind

    alpha = EXAMPLES / "alpha.toml"
    data = tomllib.loads(alpha.read_text())
    booster = design_stages.stack_of(tomllib.loads(TWO_STAGE.read_text()), str(TWO_STAGE), TWO_STAGE.parent)[1][0]
    motor, count = [vary.parse_path("motor.designation")], [vary.parse_path("fins[0].count")]
    up = [0.05, 0.0, 0.998749, 0.2, -0.1, 0.0]
    cases = [(motor, "C6-5", 4.0, [3.0, 1.0, 120.0, 2.0, -1.0, 2.0] + up, 0.4),    # to its apogee
             (count, 4, 4.0, [0.0, 0.0, 150.0, 1.0, 0.0, 0.5] + up, 0.3),           # four fins, to its apogee
             (motor, "B6-4", 9.0, [5.0, 1.0, 1.0, 3.0, 0.0, -20.0] + up, 0.1),      # to the ground
             (None, None, 3.0, [0.0, 0.0, 80.0, 1.0, 0.5, 1.0] + up, 0.25)]         # the spent booster, to its apogee

    def crossings(windy):
        flights, crossed = [], []
        for n, (path, value, t, s, h) in enumerate(cases):
            rocket = booster if path is None else design.from_dict(vary.apply(data, path, [value]), str(alpha),
                                                                   alpha.parent)
            launch = Launch(rail_length=1.0, wind=Wind(speed=4.0) if windy and n == 1 else CALM)
            flight = RigidFlight(rocket, vehicle_of(rocket, launch.atmosphere), launch)
            k1 = flight.body.free(t, s)
            s1 = _normalise(_dp45(flight.body.free, t, list(s), h, k1)[0])
            what = "apogee" if s[5] > 0 >= s1[5] else "landing"
            assert what == "apogee" or s1[2] <= 0 < s[2]   # the step crosses it
            flights.append(flight)
            crossed.append((n, what, t, list(s), k1, h, s1))
        return flights, crossed

    def numbers(end, flight):
        what, te, se, sample, last = end
        return what, te, np.asarray(se).tolist(), sample, last, flight.body.last
    for windy in (False, True):
        flights, crossed = crossings(windy)
        alone = [numbers(_cross(flights[n], *rest), flights[n]) for n, *rest in crossed]
        flights, crossed = crossings(windy)
        together = [numbers(end, f) for end, f in zip(_crosses(flights, crossed), flights)]
        assert together == alone
        assert [end[0] for end in together] == ["apogee", "apogee", "landing", "apogee"]


def test_free_flights_flown_together_are_each_one_flown_alone_to_the_bit():
    """``rigid_phases.frees_together`` (through ``phases_together``): burning to burnout, coasting to apogee, falling
    to the ground, flown to a time it stops at (``until``), at its stop already, one whose drag model raises past
    Mach 0.2 (that step taken body by body, the others on), and one in a wind (alone): each one's samples, events,
    end, next first step and its body's ``last``, as ``RigidFlight.free`` flies it by itself."""
    import numpy as np

    from windtunnel.flight.rail import Launch
    from windtunnel.flight.rigid import Free, Recorder, RigidFlight
    from windtunnel.flight.rigid_phases import phases_together
    from windtunnel.flight.vehicle import vehicle_of
    from windtunnel.flight.wind import CALM, Wind

    alpha = EXAMPLES / "alpha.toml"
    data = tomllib.loads(alpha.read_text())
    motor = [vary.parse_path("motor.designation")]
    up = [0.05, 0.0, 0.998749, 0.2, -0.1, 0.0]
    cases = [("B6-4", 0.3, [0.0, 0.0, 2.0, 0.5, 0.0, 12.0] + up, "burn", math.inf, True, False),
             ("C6-5", 2.0, [3.0, 1.0, 120.0, 2.0, -1.0, 40.0] + up, 2.0 + 3600.0, math.inf, True, False),
             ("B6-4", 9.0, [5.0, 1.0, 60.0, 3.0, 0.0, -20.0] + up, 9.0 + 3600.0, math.inf, False, False),
             ("C6-5", 2.0, [0.0, 0.0, 150.0, 1.0, 0.0, 60.0] + up, 2.0 + 3600.0, 3.0, True, False),
             ("B6-4", 5.0, [0.0, 0.0, 150.0, 1.0, 0.0, 10.0] + up, 5.0, math.inf, True, False),
             ("failing", 0.5, [0.0, 0.0, 30.0, 0.0, 0.0, 63.0] + up, "burn", math.inf, True, False),
             ("C6-5", 2.0, [3.0, 1.0, 120.0, 2.0, -1.0, 40.0] + up, 2.0 + 3600.0, math.inf, True, True)]

    def frees():
        out = []
        for designation, t, s, stop, until, apogee, windy in cases:
            rocket = design.from_dict(vary.apply(data, motor, ["C6-5" if designation == "failing" else designation]),
                                      str(alpha), alpha.parent)
            launch = Launch(rail_length=1.0, wind=Wind(speed=4.0) if windy else CALM)
            failing = _Failing(0.5, rocket.reference_area) if designation == "failing" else None
            flight = RigidFlight(rocket, vehicle_of(rocket, launch.atmosphere, failing), launch)
            stop = flight.v.burn_time if stop == "burn" else stop
            out.append(Free(flight, Recorder(), t, list(s), stop, {}, apogee, until))
        return out

    def numbers(f, result):
        f.rec.close(False)
        segments = [[np.asarray(x).tolist() for x in seg] for seg in f.rec.segments]
        events = {k: (v[0], v[1].tolist()) for k, v in f.events.items()}
        end = repr(result) if isinstance(result, Exception) else (result[0], list(result[1]), result[2])
        return segments, events, end, f.flight.h0, f.flight.body.last
    alone = []
    for f in frees():
        try:
            alone.append(numbers(f, f.alone()))
        except ValueError as exc:
            alone.append(numbers(f, exc))
    together = frees()
    assert [f.together for f in together] == [True] * 6 + [False]
    results = phases_together(together)
    assert [numbers(f, result) for f, result in zip(together, results)] == alone
    assert [end if isinstance(end, str) else end[2] for _, _, end, _, _ in alone] == [
        "stop", "apogee", "landing", "until", "stop", "ValueError('too fast for this drag model')", "apogee"]


def test_a_stage_whose_fin_mass_or_lug_tables_changed_has_those_read_alone_as_read_fresh(monkeypatch):
    """``design_stages.Known``: a variant's stage that differs from the one read before only in its fin, mass or lug
    tables has those read alone (its stage not read whole: ``parts_sized`` not asked), else it is read whole; each
    variant's rocket and stack are those read fresh, or its error the one they meet (a fin set moved into another's
    place refused, a fin ahead of its stage)."""
    from windtunnel.errors import InputError
    from windtunnel.inputs import kept_parts
    file, base = str(TWO_STAGE), TWO_STAGE.parent
    data = tomllib.loads(TWO_STAGE.read_text())
    sustainer, booster = data["stage"]
    second = {**sustainer["fins"][0], "roll": 60}

    def varied(k: int, **tables):
        stage = {**data["stage"][k], **{key: [{**old, **fields} for old in data["stage"][k][key]]
                                         for key, fields in tables.items()}}
        return {**data, "stage": [stage if i == k else s for i, s in enumerate(data["stage"])]}
    cases = [(varied(0, fins={"span": 30}), True),                # the first: read whole
             (varied(0, fins={"span": 40}), False),               # its fins alone
             (varied(0, fins={"span": -5}), True),                # fails: read whole, its own error
             (varied(0, mass={"position": 100}), False),          # a fin and a mass against the last read
             (varied(0, mass={"position": 120}), False),
             (varied(0, lug={"position": 30}), False),
             (varied(1, fins={"position": 100}), True),           # the booster's fins ahead of stage 2
             ({**data, "stage": [{**sustainer, "fins": [sustainer["fins"][0], second]}, booster]}, True),
             ({**data, "stage": [{**sustainer, "fins": [sustainer["fins"][0], {**second, "roll": 0}]},
                                 booster]}, True),                # moved into the first set's place: refused
             ({**data, "stage": [{**sustainer, "fins": [sustainer["fins"][0], {**second, "count": 6, "roll": 0}]},
                                 booster]}, False)]               # half its fins in the first's planes
    whole = []
    sized = assembly.parts_sized
    monkeypatch.setattr(assembly, "parts_sized", lambda *a, **k: whole.append(k.get("top")) or sized(*a, **k))

    def outcome(read):
        try:
            rocket, stack = read()
            return rocket, stack if isinstance(stack, Exception) else (stack[0], stack[1], stack[2])
        except InputError as exc:
            return exc.line()
    known = design_stages.Known()
    read = []
    for variant, _ in cases:
        whole.clear()
        read.append((outcome(lambda: design_stages.rocket_and_stack(variant, file, base, known)), bool(whole)))
    monkeypatch.undo()
    for (variant, read_whole), (got, stage_read) in zip(cases, read):
        kept_parts._kept.cache_clear()
        assert got == outcome(lambda: (design.from_dict(variant, file, base=base),
                                       design_stages.stack_of(variant, file, base)))
        assert stage_read == read_whole
    said = [got for got, _ in read]
    assert "stage 1.fins[0].span" in said[2] and "ahead of stage 2" in said[6] and "the same fins as" in said[8]
    assert said[1][0].fins[0] != said[0][0].fins[0] and said[4][0].masses != said[3][0].masses
    assert "overlap along the body" in said[9][0].incomplete[0] and said[7][0].incomplete == ()


def test_a_chunks_variants_share_the_stages_they_leave_as_they_were():
    """``design_stages.Known``: a variant that changes the sustainer's fins reads the booster as the variant before
    read it (the same Stage, its spent stage the same Rocket); one that changes the booster reads it afresh; each
    stack is the one ``stack_of`` reads alone."""
    file, base = str(TWO_STAGE), TWO_STAGE.parent
    data = tomllib.loads(TWO_STAGE.read_text())
    span = [vary.parse_path("stage[0].fins[0].span")]
    booster = [vary.parse_path("stage[1].fins[0].span")]
    variants = [vary.apply(data, span, ["30 mm"]), vary.apply(data, span, ["40 mm"]),
                vary.apply(data, booster, ["45 mm"])]
    known = design_stages.Known()
    stacks = [design_stages.rocket_and_stack(v, file, base, known)[1] for v in variants]
    for variant, stack in zip(variants, stacks):
        assert tuple(stack) == tuple(design_stages.stack_of(variant, file, base))
    (_, first, _), (_, second, _), (_, third, _) = stacks
    assert second[0] is first[0] and third[0] is not first[0] and third[0] != first[0]
    # the stacks hold the booster's parts, named for the stack, as the very objects the variant before held (its
    # motor too, and the sustainer's unlit motor's mass); the fins changed, new
    (one, *_), (two, *_), (three, *_) = (phases for phases, _, _ in stacks)
    for key in ("body", "lugs", "masses"):
        assert all(a is b for a, b in zip(getattr(one, key), getattr(two, key)))
    assert one.motor is two.motor and one.fins[1] is two.fins[1] and one.fins[0] != two.fins[0]
    assert three.fins[1] != two.fins[1] and three.body[0] is two.body[0]   # (the booster's fins changed)


def test_a_variant_that_changes_the_designs_top_level_values_reads_them_afresh():
    """``design_stages.Known``: the design's common tables and name (finish, fin section, units, incomplete) a
    variant before read are taken as read only where its top-level values are the very ones read: a variant's own
    finish, name, units or incomplete parts are its rocket's and its stack's, as read fresh."""
    file, base = str(TWO_STAGE), TWO_STAGE.parent
    data = tomllib.loads(TWO_STAGE.read_text())
    variants = [data, {**data}, {**data, "finish": "polished"}, {**data, "finish": "polished", "name": "other"},
                {**data, "units": {"length": "cm", "mass": "g"}}, {**data, "incomplete": ["its pods"]}, data]
    known = design_stages.Known()
    read = [design_stages.rocket_and_stack(v, file, base, known) for v in variants]
    for variant, (rocket, stack) in zip(variants, read):
        assert rocket == design.from_dict(variant, file, base=base)
        assert tuple(stack) == tuple(design_stages.stack_of(variant, file, base))
    finishes = [rocket.finish for rocket, _ in read]
    assert finishes[2] == "polished" != finishes[1] and read[3][0].name == "other" != read[2][0].name
    assert read[4][0].length_unit == "cm" and read[5][0].incomplete == ("its pods",) and read[6][0].incomplete == ()
