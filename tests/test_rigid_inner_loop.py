"""The rigid flight's shortcuts fly the same flights to the bit: a staged stack flown only to its separation, a drag
table shared by equal drag models, an air table's first rows shared by equal atmospheres, and the wind's closures."""
import dataclasses
import math

import numpy as np
import pytest

from windtunnel import load
from windtunnel.flight import body, drag as drag_mod, rigid
from windtunnel.flight.atmosphere import Atmosphere
from windtunnel.flight.staging import fly_staged
from windtunnel.flight.trajectory import Launch, fly
from windtunnel.flight.vehicle import vehicle_of
from windtunnel.flight.wind import Wind
from windtunnel.inputs.staged import stack

from conftest import EXAMPLES

GUSTY = Launch(rail_length=1.0, wind=Wind(speed=4.0, turbulence=0.2, seed=3))


def _same(a, b) -> bool:
    """Every number of two results equal (dataclasses, dicts, sequences, arrays; NaN equal to NaN)."""
    if dataclasses.is_dataclass(a) and not isinstance(a, type):
        # (fields left out of equality, a rocket's ``kept`` results, are what was asked of it, not what it is)
        return type(a) is type(b) and all(_same(getattr(a, f.name), getattr(b, f.name))
                                          for f in dataclasses.fields(a) if f.compare)
    if isinstance(a, dict):
        return isinstance(b, dict) and a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)):
        return isinstance(b, (list, tuple)) and len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return np.array_equal(np.asarray(a), np.asarray(b), equal_nan=True)
    if isinstance(a, float) and isinstance(b, float):
        return a == b or (math.isnan(a) and math.isnan(b))
    return a == b


def test_a_stack_flown_to_its_separation_stages_as_one_flown_to_its_apogee(monkeypatch):
    pieces = stack(EXAMPLES / "two_stage.toml")
    staged = fly_staged(*pieces, Launch(rail_length=1.0), drag_mod.build)
    whole = rigid.RigidFlight.ascent
    monkeypatch.setattr(rigid.RigidFlight, "ascent", lambda self, until=math.inf: whole(self))
    reference = fly_staged(*stack(EXAMPLES / "two_stage.toml"), Launch(rail_length=1.0), drag_mod.build)
    assert _same(staged.phases, reference.phases) and _same(staged.dropped, reference.dropped)
    assert _same(staged.flight, reference.flight) and staged.summary() == reference.summary()


def test_the_stack_stops_at_its_first_sample_past_the_separation():
    rocket = stack(EXAMPLES / "two_stage.toml")[0][0]
    flight = rigid.RigidFlight(rocket, vehicle_of(rocket), Launch(rail_length=1.0))
    segments, events, (t, _) = flight.ascent(until=2.0)
    assert "apogee" not in events and t >= 2.0 > segments[-1][0][-2]
    assert flight.ascent()[1]["apogee"][0] > t   # not kept: the whole ascent is flown when asked


def test_a_shared_drag_table_flies_as_a_fresh_one():
    rocket = load(EXAMPLES / "alpha.toml")
    body._kept_drag_table.cache_clear()
    fresh = fly(rocket, GUSTY, method="rigid")
    fly(rocket, Launch(rail_length=1.0, wind=Wind(speed=9.0, from_bearing=40.0)), method="rigid")   # more cells
    shared = fly(rocket, GUSTY, method="rigid")
    assert _same(fresh, shared)


def test_a_drag_table_interpolates_its_models_corners_bilinearly():
    model = drag_mod.build(load(EXAMPLES / "alpha.toml"))
    table = body.DragTable(model.cd)
    for mach, reynolds in [(0.0, 1.0), (0.123, 3.4e5), (0.3, 1e6), (0.85, 2.5e7)]:
        x, y = mach / table.MACH_STEP, math.log10(reynolds) / table.LOG_RE_STEP
        i, j = int(x), int(y)
        c00, c10, c01, c11 = (model.cd(a * table.MACH_STEP, 10.0 ** (b * table.LOG_RE_STEP))
                              for a, b in ((i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1)))
        table.cell(i, j)
        wx, wy = x - i, y - j
        assert table(mach, reynolds) == c00 + wx * (c10 - c00) + wy * (c01 - c00 + wx * (c11 - c01 - c10 + c00))


@pytest.mark.parametrize("atmosphere", [Atmosphere(), Atmosphere.at_site(1500.0, 300.0)])
def test_air_tables_share_their_first_rows_and_extend_their_own(atmosphere):
    first = body._first_rows(atmosphere)
    assert list(first) == body._rows(atmosphere, 0, body.FIRST_TOP)
    high = body.AirTable(atmosphere)
    high(9000.0)   # extends its own rows, as a table of its own would
    assert high.rows == body._rows(atmosphere, 0, body.FIRST_TOP) + body._rows(atmosphere, len(first), 19000.0)
    assert body._first_rows(atmosphere) is first and len(first) == len(body.AirTable(atmosphere).rows)


@pytest.mark.parametrize("wind", [Wind(), Wind(5.0, 250.0), Wind(5.0, profile="log"), Wind(5.0, profile="uniform"),
                                  Wind(3.0, 80.0, profile="log", turbulence=0.15, seed=4),
                                  Wind(6.0, turbulence=0.3, reference_height=2.0)])
def test_the_winds_closures_are_its_methods(wind):
    at, mean = wind.at_function(), wind.mean_function()
    for z in (-3.0, 0.0, 0.2, 0.5, 2.0, 10.0, 123.4, 2500.0):
        assert mean(z) == wind.mean(z)
        for t in (0.0, 0.013, 1.7, 31.0, 95.5):
            assert at(z, t) == wind.at(z, t)


def test_a_drag_tables_corners_from_the_shared_terms_are_its_models_cd():
    """The corners' Mach and Reynolds-number terms, worked out once for every table, give each model's own
    ``cd`` to the bit: models of other edges, a staged stack, a laminar (polished) one, past M 0.8 and MAX_MACH."""
    rocket = load(EXAMPLES / "alpha.toml")
    tubes = load(EXAMPLES / "two_stage.toml")
    models = [drag_mod.build(rocket), drag_mod.build(rocket, finish="polished"),
              drag_mod.build(rocket, fin_section="square"), drag_mod.build(rocket, fin_section="airfoil"),
              drag_mod.build(tubes), drag_mod.build(load(EXAMPLES / "supersonic.toml"))]
    for model in models:
        table = body.DragTable(model.cd)
        assert table.model is model
        for i, j in [(0, 0), (3, 150), (30, 290), (85, 330), (120, 360), (int(drag_mod.MAX_MACH * 100) + 5, 400)]:
            mach, reynolds = i * table.MACH_STEP, 10.0 ** (j * table.LOG_RE_STEP)
            assert table._at(i, j) == model.cd(mach, reynolds)
    constant = drag_mod.constant(rocket, 0.5)
    assert body.DragTable(constant.cd).model is None and body.DragTable(constant.cd)._at(3, 4) == 0.5


def test_the_column_helpers_are_each_elements_plain_float_call():
    """``body.squares`` and ``body.angles_of`` (which skip libm for zeros and for cos α = 1) and
    ``results.unique_times`` (which skips np.unique's sort for times in order) give what each element's own call,
    and np.unique, give: ±0, ones, NaN, times in order with repeats and out of order."""
    from windtunnel.flight.results import unique_times

    rng = np.random.default_rng(7)
    values = np.concatenate([rng.normal(0.0, 50.0, 200), [0.0, -0.0, 1.0, -1.0, 1.0 - 1e-16, math.nan, 3e-160]])
    for x in (values, np.zeros(5), -np.zeros(5), np.array([0.0, 2.5, -0.0])):
        assert body.squares(x).tolist() == [v ** 2 for v in x.tolist()] or math.isnan(x.sum())
        assert [math.copysign(1.0, v) for v in body.squares(x).tolist()] == [1.0] * len(x)
    cosines = np.concatenate([np.clip(rng.normal(0.9, 0.2, 200), -1.0, 1.0), np.ones(20), [-1.0, 0.0, -0.0]])
    assert body.angles_of(cosines).tolist() == [math.acos(c) for c in cosines.tolist()]
    assert np.isnan(body.angles_of(np.array([math.nan]))).all()
    for t in (np.array([0.0, 0.1, 0.1, 0.2, 0.5, 0.5, 0.5, 0.7]), np.array([0.3, 0.1, 0.2, 0.1]), np.array([1.0]),
              np.sort(rng.integers(0, 30, 100).astype(float))):
        found, expected = unique_times(t), np.unique(t, return_index=True)
        assert found[0].tolist() == expected[0].tolist() and found[1].tolist() == expected[1].tolist()


def test_column_powers_are_pythons_own_to_the_bit():
    """``body.squares`` and ``body.powers`` (numpy's ``float_power``: libm's pow element by element) give each
    element's own ``v ** 2`` and ``v ** -0.2`` over many magnitudes, among them values where ``v * v`` and numpy's
    SIMD ``power`` round otherwise; an overflow or a negative base raises as Python's floats raise."""
    rng = np.random.default_rng(11)
    x = rng.normal(size=20000) * 10.0 ** rng.uniform(-150, 150, 20000)
    expected = [v ** 2 for v in x.tolist()]
    assert body.squares(x).tolist() == expected
    assert (x * x).tolist() != expected   # (what the test tells apart: the product rounds otherwise somewhere)
    positive = np.abs(x)
    assert body.powers(positive, -0.2).tolist() == [v ** -0.2 for v in positive.tolist()]
    assert body.powers(np.array([-2.0, 0.0, 4.0]), -0.2).tolist() == [0.0, 0.0, 4.0 ** -0.2]
    with pytest.raises(OverflowError):
        body.squares(np.array([1.0, 1e200]))
    assert body.squares(np.array([math.inf, 2.0])).tolist() == [math.inf, 4.0]


def test_drag_cells_in_blocks_are_each_tables_own():
    """``FreeRows._cells``: bodies of tables sharing their corners (more cells than a block holds) and of a lone
    table flown by several, in many cells and out of the grid, each its own table's ``cell``."""
    import tomllib

    from windtunnel.inputs import design
    from windtunnel.studies import vary
    data = tomllib.loads((EXAMPLES / "alpha.toml").read_text())
    span = [vary.parse_path("fins[0].span")]
    rockets = [design.from_dict(vary.apply(data, span, [f"{s} mm"]), str(EXAMPLES / "alpha.toml"), EXAMPLES)
               for s in range(30, 70, 4)]
    rockets += [load(EXAMPLES / "freeform.toml")] * 3   # (one table of its own, alike in none of the others)
    bodies = [body.RigidBody(r, vehicle_of(r), Wind()) for r in rockets]
    rows = body.FreeRows(bodies)
    assert bodies[-1].drag is bodies[-2].drag and bodies[-1].drag.shared is None and bodies[0].drag.shared is not None
    n = len(bodies)
    for k in range(8):   # (rounds of new cells: more than a block's 64)
        i = np.array([(5 * m + 37 * k) % 90 for m in range(n)])
        j = np.array([(300 + 3 * m + 11 * k) % 400 for m in range(n)])
        i[1] = -1   # out of the grid: each its own
        go = np.ones(n, dtype=bool)
        go[3] = False
        found = rows._cells(np.arange(n), go, i, j).T.tolist()
        for m in range(n):
            own = list(bodies[m].drag.cell(int(i[m]), int(j[m]))) if go[m] else [0.0] * 4
            assert found[m] == own


def test_a_flown_body_is_freed_without_the_cyclic_collector():
    """A body's ds/dt closures (``free``, a descent's, a nose-held body's) keep their latest figures in a box, not
    the body: a body flown is freed as its last reference goes (a sweep chunk's bodies, the collector paused)."""
    import gc
    import weakref

    from windtunnel.flight.nose_first import NoseFirstBody
    rocket = load(EXAMPLES / "alpha.toml")
    v = vehicle_of(rocket)
    state = [0.0, 0.0, 10.0, 0.0, 1.0, 30.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
    gc.disable()
    try:
        rigid_body = body.RigidBody(rocket, v, Wind())
        held = NoseFirstBody.holding(rigid_body)
        rigid_body.free(0.1, state), held.free(0.1, state)
        assert rigid_body.last[0] > 0.0 and held.last[0] < 1e-6   # (each its own: the held one flies at α 0)
        rigid_body.descent_of(0.1)(0.1, state)
        assert rigid_body.last[0] == 0.0 and rigid_body.last[1] == held.last[1]
        gone = weakref.ref(rigid_body), weakref.ref(held)
        del rigid_body, held
        assert [ref() for ref in gone] == [None, None]
    finally:
        gc.enable()
