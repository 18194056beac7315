"""Centre of lateral area (the memo's cardboard cutout) against hand calculations."""
import math

import numpy as np
import pytest

from windtunnel.aero.lateral import lateral_area, shadow_centroids
from windtunnel.inputs.design import from_dict

LN, LB, R = 0.1, 0.3, 0.02


def design(fins=None):
    data = {"component": [{"kind": "nose", "shape": "conical", "length": LN, "diameter": 2 * R, "density": 1000},
                          {"kind": "body", "length": LB, "diameter": 2 * R, "thickness": 0.001, "density": 1000}]}
    if fins:
        data["fins"] = [fins]
    return from_dict(data)


def test_body_alone_is_a_triangle_and_a_rectangle():
    """Cone side view: a triangle of area R·L_n with centroid 2L_n/3; tube: 2R·L_b centred."""
    result = lateral_area(design())
    a_tri, a_rect = R * LN, 2 * R * LB
    assert result.area == pytest.approx(a_tri + a_rect, rel=1e-4)
    assert result.centroid == pytest.approx((a_tri * 2 * LN / 3 + a_rect * (LN + LB / 2)) / (a_tri + a_rect),
                                            rel=1e-4)


FIN = {"root_chord": 0.06, "tip_chord": 0.03, "span": 0.05, "sweep": 0.03, "thickness": 0.002, "density": 200}


def test_four_fins_overlap_at_45_degrees():
    """4 fins: at 0° two fins show their full span and two are edge-on (area ≈ 2A_fin);
    at 45° all four show cos45 of their span but overlap in pairs (≈ √2·A_fin): the forward-most shadow."""
    rocket = design({**FIN, "count": 4})
    result = lateral_area(rocket)
    assert math.degrees(result.roll_angle) == pytest.approx(45.0, abs=1.0)
    a_fin = (0.06 + 0.03) / 2 * 0.05
    body = R * LN + 2 * R * LB
    area0, _ = shadow_centroids(rocket, np.array([0.0]))
    assert area0[0] - body == pytest.approx(2 * a_fin, rel=0.02)           # plus the edge-on thickness
    # at 45° the projected fins reach (R + y)cos45 from the axis, the body hides the part inside r = R
    assert result.area < area0[0]


def test_three_fins_one_up_two_down_overlapping():
    """3 fins at roll 0: one fin up (full span), two at ±120° project downwards onto the same strip."""
    rocket = design({**FIN, "count": 3})
    result = lateral_area(rocket)
    assert result.roll_angle == pytest.approx(0.0, abs=1e-9) or math.degrees(result.roll_angle) == \
        pytest.approx(60.0, abs=1.0)
    _, c = shadow_centroids(rocket, np.array([0.0, math.radians(30)]))
    assert c[0] < c[1]


def test_strip_search_agrees_with_the_shapely_outline():
    for count in (3, 4, 6):
        rocket = design({**FIN, "count": count})
        result = lateral_area(rocket)
        area, centroid = shadow_centroids(rocket, np.array([result.roll_angle]))
        assert centroid[0] == pytest.approx(result.centroid, abs=1e-3 * (LN + LB))
        assert area[0] == pytest.approx(result.area, rel=5e-3)


def test_outline_is_one_polygon_containing_the_fins():
    rocket = design({**FIN, "count": 3})
    shape = lateral_area(rocket).outline
    assert shape.geom_type == "Polygon"
    assert shape.bounds[3] == pytest.approx(R + 0.05, rel=1e-9)   # the upper fin, seen face-on, to its tip


def test_convex_fins_swept_by_their_hull_as_by_their_edges(monkeypatch):
    """A plate's thickness sweeps its projection by ±t/2 (a Minkowski sum): for a convex planform the hull of
    the two offset copies (one polygon, lateral._fin_pieces), for any other the copies and the quad each edge
    sweeps. On convex fins (trapezoidal, elliptical: 181 points) both give the same outline."""
    from windtunnel.aero import lateral
    elliptical = {"kind": "elliptical", "root_chord": 0.06, "span": 0.05, "thickness": 0.004, "density": 200}
    for fins in ({**FIN, "count": 3}, {**FIN, "count": 4, "thickness": 0.006}, {**elliptical, "count": 3}):
        rocket = design(fins)
        assert lateral._convex(rocket.fins[0].points)
        for roll in (0.0, 0.2, 0.5):
            hull = lateral.outline(rocket, roll)
            with monkeypatch.context() as m:
                m.setattr(lateral, "_convex", lambda points: False)
                edges = lateral.outline(rocket, roll)
            assert hull.area == pytest.approx(edges.area, rel=1e-12)
            assert hull.centroid.x == pytest.approx(edges.centroid.x, abs=1e-12 * (LN + LB))
            assert hull.symmetric_difference(edges).area < 1e-12 * hull.area


def test_which_planforms_are_convex():
    from windtunnel.aero.lateral import _convex
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=float)
    assert _convex(square) and _convex(square[::-1])                               # either way round
    assert _convex(np.array([[0, 0], [0.5, 0], [1, 0], [1, 1], [0, 1]], dtype=float))   # a straight run
    assert not _convex(np.array([[0, 0], [1, 0], [0.5, 0.2], [1, 1], [0, 1]], dtype=float))   # a notch
    star = np.array([[math.cos(a), math.sin(a)] for a in np.arange(5) * 4 * math.pi / 5])   # a pentagram
    assert not _convex(star)


def test_mirror_image_rolls_tie_to_the_smaller_one():
    """Three fins at roll 0 and at π/3 cast mirror-image shadows: the same centroid, to rounding. Which of
    the two is reported was decided by a 5e-17 m rounding difference (60° for two reference .ork files)."""
    from pathlib import Path

    from windtunnel import load
    from windtunnel.aero import lateral
    data = Path(__file__).parent / "data" / "ork"
    for path in [data / "simplerocket-v1.2.ork", data / "two-stage-high-power-rocket.ork"]:
        rocket = load(path)
        assert {f.count for f in rocket.fins} == {3}
        _, c = lateral.shadow_centroids(rocket, np.array([0.0, math.pi / 3]))
        assert abs(c[0] - c[1]) < 1e-12 * rocket.length
        assert lateral.search_roll(rocket) == 0.0


def _plate_inputs():
    """The bundled examples and the reference .ork files whose outline is a body with plate fins."""
    from pathlib import Path

    from windtunnel import load
    from windtunnel.aero.lateral import plates_only
    root = Path(__file__).parent.parent
    paths = sorted((root / "examples").glob("*.toml")) + sorted((root / "tests" / "data" / "ork").glob("*.ork"))
    rockets = [(p.name, load(p)) for p in paths]
    rockets.append(("forward-swept tips", design({**FIN, "sweep": -0.03, "count": 3})))
    return [(name, r) for name, r in rockets if plates_only(r) and r.fins]


def test_exact_outline_moments_are_shapely_outlines():
    """The area and centroid of the side outline worked out from its z-intervals (lateral.plate_moments, no
    polygon union) are those of the shapely union lateral.outline draws, at every roll, on every bundled
    example and reference .ork file with plate fins (swept tips reaching past the root chord, freeform and
    elliptical planforms, fins past the tail, thick fins turned edge-on among them), and on fins whose tips
    lead their roots."""
    from windtunnel.aero.lateral import outline, plate_moments
    inputs = _plate_inputs()
    assert len(inputs) >= 8
    for name, rocket in inputs:
        for roll in np.linspace(0.0, math.pi, 13):
            shape = outline(rocket, roll)
            area, centroid = plate_moments(rocket, roll)
            assert area == pytest.approx(shape.area, rel=1e-12), (name, roll)
            assert centroid == pytest.approx(shape.centroid.x, rel=1e-12), (name, roll)


def test_exact_outline_of_two_rectangular_fins_is_the_closed_form():
    """Two rectangular fins (chord c, span s, thickness t) on a tube of radius R, rolled φ from the view's
    vertical: each shows (R + s)cos φ + (t/2) sin φ above the body's edge R over its chord, the one up and
    the one down alike; the body is the cone's triangle and the tube's rectangle."""
    from windtunnel.aero.lateral import plate_moments
    c, s, t = 0.05, 0.04, 0.003
    rocket = design({"root_chord": c, "tip_chord": c, "span": s, "sweep": 0.0, "thickness": t, "count": 2,
                     "density": 200})
    x_mid = rocket.fins[0].x_root_le + c / 2
    a_tri, a_rect = R * LN, 2 * R * LB
    body, moment = a_tri + a_rect, a_tri * 2 * LN / 3 + a_rect * (LN + LB / 2)
    for phi in (0.0, math.radians(30), math.radians(60), math.radians(89)):
        added = 2 * c * max(0.0, (R + s) * math.cos(phi) + t / 2 * math.sin(phi) - R)
        area, centroid = plate_moments(rocket, phi)
        assert area == pytest.approx(body + added, rel=1e-12)
        assert centroid == pytest.approx((moment + added * x_mid) / (body + added), rel=1e-12)


def test_lateral_area_draws_its_outline_only_when_asked(monkeypatch):
    """lateral_area gives the centroid and area without the shapely outline; the outline, asked for, is the one
    at the chosen roll, drawn once."""
    from windtunnel.aero import lateral
    rocket = design({**FIN, "count": 3})
    drawn = []
    real = lateral.outline
    monkeypatch.setattr(lateral, "outline", lambda r, roll=0.0: drawn.append(roll) or real(r, roll))
    result = lateral.lateral_area(rocket)
    assert drawn == []
    shape = result.outline
    assert result.outline is shape and drawn == [result.roll_angle]
    assert shape.area == pytest.approx(result.area, rel=1e-12)
    assert shape.centroid.x == pytest.approx(result.centroid, rel=1e-12)


def test_added_width_is_the_union_beyond_the_body():
    """lateral.added_width (each side: the body's edge to the farthest end where every interval reaching past it
    starts inside the body, else the union) against geometry.union_length of the body's and the intervals'
    union less the body's width, on random intervals: inside the body, reaching past it, detached from it,
    straddling it, empty (NaN)."""
    from windtunnel import geometry
    from windtunnel.aero.lateral import added_width
    rng = np.random.default_rng(15)
    r = rng.uniform(0.5, 1.5, 4000)
    a, b = rng.uniform(-4, 4, (2, 4000, 5))
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    lo[rng.random(lo.shape) < 0.1] = np.nan
    hi[np.isnan(lo)] = np.nan
    union = geometry.union_length(np.concatenate([-r[:, None], lo], 1), np.concatenate([r[:, None], hi], 1))
    assert np.allclose(added_width(r, lo, hi), union - 2 * r, rtol=0, atol=1e-12)
    starts = np.where(np.isnan(lo), np.nan, np.minimum(lo, 0.0))   # every interval starting inside the body
    union = geometry.union_length(np.concatenate([-r[:, None], starts], 1), np.concatenate([r[:, None], hi], 1))
    assert np.allclose(added_width(r, starts, hi), union - 2 * r, rtol=0, atol=1e-12)


def test_roll_search_sees_a_forward_swept_tip_ahead_of_its_root():
    """The roll search's strips cover the whole fin: a tip swept forward of its root's leading edge (negative
    sweep) is part of the shadow the search compares, so its strip area is the exact outline's to the strips'
    resolution (the strips started at the root's leading edge and saw 6 % too little of these fins)."""
    from windtunnel.aero.lateral import plate_moments, shadow_centroids
    rocket = design({**FIN, "sweep": -0.03, "count": 3})
    for roll in (0.0, 0.4, 1.0):
        area, _ = shadow_centroids(rocket, np.array([roll]))
        assert area[0] == pytest.approx(plate_moments(rocket, roll)[0], rel=2e-3)


def test_crossings_of_columns_finds_every_pair_crossing_tested_one_by_one():
    """lateral.crossings_of_columns (pairs whose ends lie apart everywhere, their difference of one sign and nowhere
    under 0.3 of its most, left untested) against every pair tested in Python as its docstring states: t = d1 /
    (d1 − d2) inside (−0.4, 1.4), or an interval within 1e-9 of its stations; the crossing inside the interval.
    Differences of one sign at every station, their least from 0.15 to 0.5 of their most (under 0.27 a line
    through two stations may cross inside the interval), lines crossing, and absent (NaN) ends among them."""
    from windtunnel.aero.lateral import crossings_of_columns, gauss2

    rng = np.random.default_rng(3)
    for trial in range(30):
        edges = np.sort(rng.uniform(0.0, 1.0, (2, 10)), axis=1)
        if trial % 5 == 0:
            edges[:, 5] = edges[:, 4] * (1 + 1e-12)   # an interval shorter than 1e-9 of its stations
        xg, _ = gauss2(edges)
        ends = [np.full(xg.shape, rng.uniform(-1, 1))]   # a level end (a body's edge, a root's)
        for least in (0.15, 0.25, 0.29, 0.31, 0.5):   # ends apart from it by d in [least, 1]·scale
            ends.append(ends[0] - rng.choice([-1.0, 1.0]) * rng.uniform(least, 1.0, xg.shape) * rng.uniform(0.1, 3))
        ends.append(rng.uniform(-1, 1) + rng.normal() * xg)   # another line, crossing some
        ends[-1][0, 3:7] = np.nan
        split, at, cross = crossings_of_columns(edges, xg, ends)
        want = []
        for i in range(len(ends)):
            for j in range(i + 1, len(ends)):
                for row, q in np.ndindex(*split.shape):
                    a, b = edges[row, q], edges[row, q + 1]
                    x1, x2 = xg[row, 2 * q], xg[row, 2 * q + 1]
                    d1 = ends[i][row, 2 * q] - ends[j][row, 2 * q]
                    d2 = ends[i][row, 2 * q + 1] - ends[j][row, 2 * q + 1]
                    with np.errstate(divide="ignore", invalid="ignore"):
                        t = np.float64(d1) / (d1 - d2)
                    if -0.4 < t < 1.4 or b - a <= 1e-9 * (abs(a) + abs(b)):
                        x = x1 + t * (x2 - x1)
                        if np.isfinite(x) and a < x < b:
                            want.append((row, q, x))
        got = sorted(zip(at[0].tolist(), at[1].tolist(), cross.tolist()))
        assert got == sorted(want)
        assert split.sum() == len({(r, q) for r, q, _ in want})
