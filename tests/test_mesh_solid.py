"""Volume and surface integrals, closure and sections against closed forms."""
from __future__ import annotations

import math

import numpy as np
import pytest

from windtunnel import meshing
from windtunnel.inputs.mesh import protrusions as mesh_protrusions, recognise as mesh_recognise
from windtunnel.inputs.mesh import sections as mesh_sections, solid as mesh_solid


def box(a, b, c, offset=(0.0, 0.0, 0.0)):
    """A closed, outward box of sides a × b × c (12 triangles)."""
    import trimesh
    mesh = trimesh.creation.box(extents=(a, b, c))
    mesh.apply_translation(offset)
    return mesh.triangles.astype(np.float32)


def test_box_integrals_match_the_closed_form():
    """V = abc, centroid at its centre, ∫(x − x̄)² dV = V a²/12, area 2(ab + bc + ca)."""
    a, b, c = 1.0, 2.0, 3.0
    tris = box(a, b, c, offset=(5.0, -1.0, 2.0))
    vol = mesh_solid.volume_integrals(tris, np.array([4.0, 0.0, 0.0]))
    assert vol.size == pytest.approx(a * b * c)
    assert vol.centroid == pytest.approx([5.0, -1.0, 2.0])
    assert np.diag(vol.central_second()) == pytest.approx([6 * a * a / 12, 6 * b * b / 12, 6 * c * c / 12])
    surf = mesh_solid.surface_integrals(tris, np.zeros(3))
    assert surf.size == pytest.approx(2 * (a * b + b * c + c * a))
    assert surf.centroid == pytest.approx([5.0, -1.0, 2.0])


def test_revolved_cone_volume_and_centroid():
    """A cone of height h: V = πr²h/3 with the area-preserving polygon; centroid h/4 from the base."""
    r, h = 0.02, 0.1
    tris = meshing.revolve(np.array([0.0, h, h]), np.array([0.0, r, 0.0]), 128)
    vol = mesh_solid.volume_integrals(tris, np.zeros(3))
    assert vol.size == pytest.approx(math.pi * r * r * h / 3, rel=1e-12)
    assert vol.centroid[0] == pytest.approx(0.75 * h, rel=1e-9)


def test_closure_sees_holes_and_bad_winding():
    tris = box(1, 1, 1)
    assert mesh_solid.closure(tris).closed
    open_box = mesh_solid.closure(tris[1:])
    assert not open_box.closed and open_box.unmatched == 3 and not open_box.paired
    flipped = tris.copy()
    flipped[0] = flipped[0][::-1]
    wound = mesh_solid.closure(flipped)
    assert not wound.closed and wound.paired                # every edge twice, but one face the wrong way
    negzero = tris.copy()
    negzero[negzero == 0] = -0.0
    assert mesh_solid.closure(np.concatenate([tris[:6], negzero[6:]])).closed


def test_sections_of_a_cylinder_give_its_radius_everywhere():
    """A 64-facet tube of radius r: the median envelope radius lies between the inscribed and vertex radii."""
    r, length = 0.01, 0.2
    tris = meshing.revolve(np.array([0.0, 0.0, length, length]), np.array([0.0, r, r, 0.0]), 64)
    x = mesh_recognise.station_grid(0.0, length, 50)
    st = mesh_sections.stations(tris, x)
    env = mesh_sections.radial_envelope(st, 720)
    radius = mesh_recognise.body_radius(env)
    vertex = meshing._ring_radius(np.array(r), 64)
    assert np.all(radius <= vertex * (1 + 1e-9)) and np.all(radius >= vertex * math.cos(math.pi / 64))
    assert np.all(env > 0)
    assert len(np.unique(st.station)) == 50


def test_axial_section_of_a_box_is_its_rectangle():
    import shapely
    tris = box(0.3, 0.02, 0.02, offset=(0.15, 0.0, 0.0)).astype(np.float64)
    area = mesh_sections.axial_section(tris, 0.3)
    assert shapely.area(area) == pytest.approx(0.3 * 0.02 / math.cos(0.3), rel=1e-6)


def test_cylinder_labelling_matches_scipy_with_the_seam_joined():
    """Our run-based labelling gives the same regions as scipy.ndimage.label once θ wraps round."""
    from scipy import ndimage

    rng = np.random.default_rng(0)
    for _ in range(50):
        mask = rng.random((30, 40)) < rng.uniform(0.1, 0.6)
        ours = mesh_protrusions.label_cylinder(mask)
        ref, count = ndimage.label(mask)
        parent = list(range(count + 1))

        def find(i):
            while parent[i] != i:
                i = parent[i]
            return i
        for a, b in zip(ref[:, 0], ref[:, -1]):
            if a and b:
                parent[find(a)] = find(b)
        ref = np.array([find(i) for i in range(count + 1)])[ref]
        pairs = set(zip(ours[mask].tolist(), ref[mask].tolist()))
        assert len(pairs) == len(set(ours[mask].tolist())) == len(set(ref[mask].tolist()))
