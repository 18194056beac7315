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
