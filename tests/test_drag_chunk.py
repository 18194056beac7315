"""A sweep chunk's fin planforms and LE sweeps worked out together (flight/drag_chunk.py) against each rocket's own.

The independent numbers are the one-outline code's: the same variant built afresh, with nothing kept (the
chunk's results dropped, the by-value caches cleared), its drag model and vehicle built alone. The chunk's
must be them to 1e-12 relative (here, to the last bit; another CPU's vector code may round a row's sums apart);
what the chunk leaves (a group too small, a failed variant) is worked out alone.
"""
from __future__ import annotations

import dataclasses
import math
import tomllib

import numpy as np
import pytest

from windtunnel import geometry, mass
from windtunnel.flight import drag, drag_chunk
from windtunnel.flight.vehicle import vehicle_of
from windtunnel.inputs import design
from windtunnel.studies import sweep, vary

from conftest import EXAMPLES
from test_lateral_chunk import variants   # the example's rockets, fields varied together

N = drag_chunk.SMALLEST_GROUP + 2   # a group large enough to be worked out together


def forget() -> None:
    """Nothing kept: neither a chunk's results nor the by-value caches."""
    geometry.PLANFORMS_AHEAD.keep({})
    drag.LE_SWEEPS_AHEAD.keep({})
    geometry.MOMENTS_AHEAD.keep({})
    geometry._planform_of.cache_clear()
    drag._le_sweep_cos2.cache_clear()


def same(a, b) -> bool:
    """Equal to 1e-12 relative, number by number, through tuples and dataclasses."""
    if isinstance(a, float) or isinstance(b, float):
        return a == pytest.approx(b, rel=1e-12, abs=0) or (math.isnan(a) and math.isnan(b))
    if isinstance(a, tuple) and isinstance(b, tuple):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    if dataclasses.is_dataclass(a) and type(a) is type(b) and not isinstance(a, type):
        return all(same(getattr(a, f.name), getattr(b, f.name)) for f in dataclasses.fields(a))
    return a == b


def assert_as_alone(chunk: list, alone: list) -> int:
    """After ``fill`` of ``chunk`` (None: a failed variant), each rocket's drag model and vehicle are its fresh twin's
    in ``alone`` built with nothing kept; returns how many of the chunk's outlines the fill worked out."""
    forget()
    drag_chunk.fill(chunk)
    held = sum(geometry.PLANFORMS_AHEAD.get(f.planform) is not None for r in chunk if r is not None
               for f in drag_chunk._fin_sets(r))
    together = [None if r is None else (drag.build(r), vehicle_of(r), mass.launch_and_burnout(r)) for r in chunk]
    for found, twin in zip(together, alone):
        if twin is not None:
            forget()
            model, vehicle = drag.build(twin), vehicle_of(twin)
            assert same(found[0], model)
            assert same(tuple(found[2][:2]), tuple(mass.launch_and_burnout(twin)[:2]))
            assert [p.inertia for p in found[2][2]] == [p.inertia for p in mass.structure_parts(twin)]
            assert same((found[1].launch_mass, found[1].length, found[1].area),
                        (vehicle.launch_mass, vehicle.length, vehicle.area))
            for mach in (0.1, 0.5, 0.95, 1.5):
                assert same(found[1].cd(mach, 1e6), vehicle.cd(mach, 1e6))
    forget()
    return held


SWEEPS = [("alpha", "fins[0].span", 10, 70), ("alpha", "fins[0].sweep", -20, 60),
          ("alpha", "fins[0].root_chord", 20, 90), ("four_fin_cone", "fins[0].span", 20, 50),
          ("big_vonkarman", "fins[0].span", 60, 140), ("big_vonkarman", "fins[0].root_chord", 60, 140),
          ("supersonic", "fins[0].span", 40, 80), ("freeform", "fins[0].thickness", 2, 4)]


@pytest.mark.parametrize("name, field, low, high", SWEEPS)
def test_sweeps_of_the_bundled_examples_as_each_alone(name, field, low, high):
    values = [f"{v} mm" for v in np.linspace(low, high, N)]
    chunk, alone = variants(name, (field, values)), variants(name, (field, values))
    distinct = len({f.planform for r in chunk for f in r.fins})
    assert assert_as_alone(chunk, alone) == (sum(len(r.fins) for r in chunk) if distinct >= N else 0)


def test_a_chunk_of_mixed_structures():
    """Fin counts 3 to 6, elliptical fins among trapezoidal ones, a variant with tube fins, one with pods (their
    fins' outlines too), one that failed, and outlines too few alike to be worked out together."""
    path = EXAMPLES / "alpha.toml"
    data = tomllib.loads(path.read_text())
    fin = data["fins"][0]
    tube = {"count": 6, "length": 40, "diameter": 12, "thickness": 0.5, "position": 230, "material": "cardboard"}
    pod = {"name": "side", "count": 2, "offset": 35, "position": 100,   # mm, as the design's units
           "component": [{"kind": "body", "length": 100, "diameter": 20, "thickness": 1, "density": 700}],
           "fins": [{**fin, "span": 20, "root_chord": 30, "tip_chord": 10, "sweep": 10, "position": 160}]}
    datas = [{**data, "fins": [{**fin, "count": 3 + i % 4, "span": 30 + 2 * i}]} for i in range(2 * N)]
    datas += [{**data, "fins": [{"kind": "elliptical", "count": 3, "root_chord": 50, "span": 20 + i,
                                 "thickness": 2, "material": "balsa"}]} for i in range(3)]
    datas += [{**data, "tube_fins": [tube]}, {**data, "pod": [pod]}]
    chunk = [design.from_dict(d, str(path), path.parent) for d in datas]
    alone = [design.from_dict(d, str(path), path.parent) for d in datas]
    assert chunk[-1].pods and chunk[-2].tube_fins
    chunk[3] = alone[3] = None
    held = assert_as_alone(chunk, alone)
    assert held == 2 * N - 1 + 1 + 2   # the trapezoids, the tube-fin one's, the pod rocket's two; not the ellipses


def test_the_chunk_rows_are_the_variants_rows_alone():
    """``sweep.chunk_rows`` (with the fill) against ``variant_row`` of each variant with nothing kept."""
    path = EXAMPLES / "alpha.toml"
    data = tomllib.loads(path.read_text())
    datas = [vary.apply(data, [vary.parse_path("fins[0].span")], [f"{30 + 3 * i} mm"]) for i in range(N)]
    datas.append(vary.apply(data, [vary.parse_path("fins[0].span")], ["-5 mm"]))   # a variant that fails
    options = sweep.SweepOptions()
    forget()
    together = sweep.chunk_rows(datas, str(path), options)
    alone = []
    for d in datas:
        forget()
        alone.append(sweep.variant_row(d, str(path), options))
    assert "error" in alone[-1] and [set(r) for r in together] == [set(r) for r in alone]
    for a, b in zip(together, alone):
        for key in b:
            assert same(a[key], b[key]), key


def test_wide_fins_read_tip_to_tip_are_planned_with_the_chunk():
    """Fins spanning 2.5–3.3 diameters of the Alpha's 24 mm body: the plausibility review reads each span as the fins'
    width tip to tip too (a narrower outline, its launch margin read so); the chunk works those outlines' planforms
    out with its own, each ``planform``'s to the bit, and each variant's finding is its own read alone."""
    from windtunnel.plausibility import review
    from windtunnel.plausibility.fins import tip_to_tip_readings
    path = EXAMPLES / "alpha.toml"
    data = tomllib.loads(path.read_text())
    datas = [vary.apply(data, [vary.parse_path("fins[0].span")], [f"{61 + 2 * i} mm"]) for i in range(N)]
    chunk = [design.from_dict(d, str(path), path.parent) for d in datas]
    readings = [r for rocket in chunk for r in tip_to_tip_readings(rocket)]
    assert len(readings) == N and all(r.fins[0].span < rocket.fins[0].span for r, rocket in zip(readings, chunk))
    forget()
    drag_chunk.fill(chunk + readings)
    for r in readings:
        outline = r.fins[0].planform
        assert geometry.PLANFORMS_AHEAD.get(outline) == geometry.planform(np.asarray(outline, dtype=float))
    said = [[f.message for f in review(r) if f.name == "fins"] for r in chunk]
    forget()
    alone = [[f.message for f in review(design.from_dict(d, str(path), path.parent)) if f.name == "fins"]
             for d in datas]
    assert said == alone and all("read so, the launch margin is" in " ".join(m) for m in said)


def test_planform_rows_are_planform_s():
    """Random convex and non-convex outlines of 4 to 9 points, each row's planform and LE sweep as alone."""
    rng = np.random.default_rng(7)
    for points in (5, 6, 9):
        outlines = []
        for _ in range(20):
            y = np.sort(rng.random(points - 2)) * 0.05
            x = rng.random(points - 2) * 0.04 + y * rng.random()
            outlines.append(np.vstack([[0.0, 0.0], np.column_stack([x, y]), [0.06, 0.0]]))
        rows = np.stack(outlines)
        for p, found, sweep_found in zip(rows, geometry.planform_rows(rows), drag.le_sweep_cos2_rows(rows)):
            if found is not None:
                assert same(found, geometry.planform(p))
            if sweep_found is not None:
                forget()
                assert same(sweep_found, drag._le_sweep_cos2(tuple(map(tuple, p.tolist()))))


def test_an_outline_without_area_is_left_alone():
    rows = np.array([[[0.0, 0.0], [0.05, 0.0], [0.02, 0.0]]] * 3)
    assert geometry.planform_rows(rows) == [None] * 3


def test_polygon_moments_of_few_corners_in_plain_floats_are_numpy_s():
    rng = np.random.default_rng(3)
    for corners in range(3, geometry.SEQUENTIAL_SUM):
        for _ in range(200):
            p = rng.random((corners, 2)) * 10.0 ** rng.integers(-3, 1)
            found, arrays = geometry.polygon_moments(p), geometry._polygon_moments_arrays(p)
            assert same(tuple(map(float, found)), tuple(map(float, arrays)))
            assert all(type(a) is type(b) for a, b in zip(found, arrays))
    flat = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])
    with np.errstate(all="ignore"):
        assert np.isnan(geometry.polygon_moments(flat)[1])


def test_polygon_moments_rows_are_polygon_moments():
    """Random polygons of 3 to 12 corners (the plain-float and the array code's), each row's moments as alone, to
    the last bit and of its types; a row of no area left alone."""
    rng = np.random.default_rng(5)
    for corners in (3, 5, 7, 8, 12):
        rows = rng.random((20, corners, 2)) * 10.0 ** rng.integers(-3, 1)
        rows[4] = [[i, 0.0] for i in range(corners)]   # no area
        found = geometry.polygon_moments_rows(rows)
        assert found[4] is None
        for p, row in zip(rows, found):
            if row is not None:
                alone = geometry.polygon_moments(p)
                assert tuple(map(float, row)) == tuple(map(float, alone))
                assert all(type(a) is type(b) for a, b in zip(row, alone))


def test_slice_intervals_rows_are_each_rows_own():
    """An elliptical outline's rows (spans scaled: each level crosses the same two edges in every row; the chords
    scaled too: the same at stations along the chord) and a non-convex one's, sliced at their own levels each
    and at one set of levels for all, along either axis: each row's slices are ``slice_intervals``' to the bit,
    told or not that the levels cross alike."""
    t = np.linspace(0.0, np.pi, 181)
    ellipse = np.column_stack([0.03 - 0.03 * np.cos(t), 0.05 * np.sin(t)])
    notched = np.array([[0.0, 0.0], [0.04, 0.05], [0.05, 0.02], [0.07, 0.05], [0.08, 0.0]])
    for outline, scale in ((ellipse, [1.0, 0.01]), (ellipse, [0.01, 0.0]), (notched, [0.0, 0.01])):
        rows = np.stack([outline * (1.0 + np.array(scale) * i) for i in range(12)])
        for axis in (0, 1):
            top = rows[..., axis].max(axis=-1, keepdims=True)
            for levels in (top * np.linspace(0.013, 0.987, 40), np.broadcast_to(top[:1] * np.linspace(
                    0.013, 0.987, 40), (12, 40))):
                for alike in (False, True) if geometry.same_crossings(rows[..., axis], levels) else (False,):
                    starts, ends = geometry.slice_intervals_rows(rows, levels, axis=axis, crossed_alike=alike)
                    for p, at, s, e in zip(rows, levels, starts, ends):
                        own_s, own_e = geometry.slice_intervals(p, at, axis=axis)
                        k = own_s.shape[1]
                        assert np.array_equal(s[:, :k], own_s, equal_nan=True)
                        assert np.array_equal(e[:, :k], own_e, equal_nan=True)
                        assert np.isnan(s[:, k:]).all()


def test_levels_cross_the_same_edges_only_in_the_same_order_among_the_vertices():
    heights = np.array([[0.0, 1.0, 2.0, 1.5], [0.0, 2.0, 4.0, 3.0]])
    assert geometry.same_crossings(heights, np.array([[0.5, 1.7], [1.0, 3.4]]))     # scaled together
    assert not geometry.same_crossings(heights, np.array([[0.5, 1.7], [1.0, 2.9]]))  # a level past a vertex
    assert not geometry.same_crossings(heights, np.array([[0.5, 1.5], [1.0, 3.0]]))  # a level on a vertex


def test_many_vertices_crossed_differently_are_left_to_their_own_planform():
    """An elliptical outline's 181 points, spans scaled (each row's levels cross the same edges: worked together,
    each row's planform to the last bit) and then one row's vertex moved past a level (left alone: testing
    every level against every edge would cost more than each row's planform)."""
    t = np.linspace(0.0, np.pi, 181)
    ellipse = np.column_stack([0.03 - 0.03 * np.cos(t), 0.05 * np.sin(t)])
    rows = np.stack([ellipse * [1.0, 1.0 + 0.01 * i] for i in range(30)])
    assert all(found == geometry.planform(p) for found, p in zip(geometry.planform_rows(rows), rows))
    rows[5, 90, 1] *= 0.9
    assert geometry.planform_rows(rows) == [None] * 30
