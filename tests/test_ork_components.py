"""OpenRocket component kinds → the Rocket model, each checked against a hand calculation.

The .ork files here are written by the tests (plain XML, format 1.10 unless said otherwise); the expected
masses follow OpenRocket's component formulas, written out in each test.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from windtunnel import analyze, load
from windtunnel.errors import InputError
from windtunnel import mass as mass_mod
from windtunnel.mass import structure_parts

NOSE = """<nosecone><name>Nose</name><material type="bulk" density="1000.0">Test</material>
  <length>0.1</length><thickness>0.002</thickness><shape>{shape}</shape><shapeparameter>{param}</shapeparameter>
  <aftradius>0.02</aftradius>{extra}</nosecone>"""
TUBE = """<bodytube><name>{name}</name><material type="bulk" density="{density}">Paper</material>
  <length>{length}</length><thickness>0.001</thickness><radius>{radius}</radius>
  <subcomponents>{children}</subcomponents>{mount}</bodytube>"""


def ork_xml(components: str, version: str = "1.10", rocket_extra: str = "", stages: str | None = None) -> str:
    body = stages if stages is not None else (f"<stage><name>Sustainer</name><subcomponents>{components}"
                                              "</subcomponents></stage>")
    return (f"<?xml version='1.0' encoding='utf-8'?>\n<openrocket version=\"{version}\" creator=\"test\">"
            f"<rocket><name>Test rocket</name>{rocket_extra}<subcomponents>{body}</subcomponents></rocket>"
            "</openrocket>")


def nose(shape="ogive", param=1.0, extra=""):
    return NOSE.format(shape=shape, param=param, extra=extra)


def tube(children="", name="Body", length=0.3, radius="0.02", density=500.0, mount=""):
    return TUBE.format(children=children, name=name, length=length, radius=radius, density=density, mount=mount)


@pytest.fixture
def ork(tmp_path):
    def write(components: str, name: str = "t.ork", **kw):
        path = tmp_path / name
        path.write_text(ork_xml(components, **kw), encoding="utf-8")
        return path
    return write


def part(rocket, name):
    return next(p for p in structure_parts(rocket) if p.name == name)


# --- OpenRocket's Transition.Shape.getRadius (OpenRocket 24.12), written out independently -----------------
def or_radius(shape, x, length, radius, param):
    if shape == "conical":
        return radius * x / length
    if shape == "ogive":   # parameter 1: tangent ogive
        R = math.sqrt((length**2 + radius**2) * ((2 - param) ** 2 * length**2 + (param * radius) ** 2)
                      / (4 * (param * radius) ** 2))
        L = length / param
        y0 = math.sqrt(R * R - L * L)
        return math.sqrt(max(R * R - (L - x) ** 2, 0)) - y0
    if shape == "ellipsoid":
        x = x * radius / length
        return math.sqrt(max(2 * radius * x - x * x, 0))
    if shape == "power":
        return radius * (x / length) ** param
    if shape == "parabolic":
        return radius * ((2 * x / length - param * (x / length) ** 2) / (2 - param))
    if shape == "haack":
        theta = math.acos(1 - 2 * x / length)
        return radius * math.sqrt(max((theta - math.sin(2 * theta) / 2 + param * math.sin(theta) ** 3) / math.pi, 0))
    raise ValueError(shape)


@pytest.mark.parametrize("shape,param", [("conical", 0.0), ("ogive", 1.0), ("ogive", 0.6), ("ogive", 0.3),
                                         ("ellipsoid", 0.0), ("power", 0.5),
                                         ("power", 0.75), ("parabolic", 0.5), ("parabolic", 1.0),
                                         ("haack", 0.0), ("haack", 1 / 3)])
def test_nose_shapes_match_openrocket_definitions(ork, shape, param):
    rocket = load(ork(nose(shape, param) + tube()))
    seg = rocket.body[0]
    assert seg.kind == "nose" and seg.shape == shape
    xs = np.linspace(0.002, 0.1, 9)
    expected = [or_radius(shape, x, 0.1, 0.02, param) for x in xs]
    assert seg.radius(xs) == pytest.approx(expected, rel=1e-9, abs=1e-12)


@pytest.mark.parametrize("shape,param", [("conical", 0.0), ("ogive", 1.0), ("ogive", 0.5), ("power", 0.4),
                                         ("parabolic", 0.75),
                                         ("haack", 0.2), ("ellipsoid", 0.0)])
@pytest.mark.parametrize("r_fore,r_aft", [(0.02, 0.03), (0.03, 0.02)])
def test_transition_shapes_match_openrocket_unclipped(ork, shape, param, r_fore, r_aft):
    """OpenRocket Transition.getRadius, unclipped: r1 + shape(x, r2 − r1, L), mirrored when it narrows aft."""
    tr = (f"<transition><name>T</name><material type='bulk' density='500'>P</material><length>0.08</length>"
          f"<thickness>0.001</thickness><shape>{shape}</shape><shapeparameter>{param}</shapeparameter>"
          f"<shapeclipped>false</shapeclipped><foreradius>{r_fore}</foreradius><aftradius>{r_aft}</aftradius>"
          "</transition>")
    rocket = load(ork(nose() + tube(radius=str(r_fore), length=0.1) + tr + tube(radius=str(r_aft), name="Aft")))
    seg = rocket.body[2]
    assert seg.kind == "transition" and (seg.r_fore, seg.r_aft) == (r_fore, r_aft)
    assert seg.x0 == pytest.approx(0.2)
    r1, r2 = min(r_fore, r_aft), max(r_fore, r_aft)
    for x in np.linspace(0.001, 0.079, 7):
        xx = x if r_fore < r_aft else 0.08 - x
        assert float(seg.radius(np.array([0.2 + x]))[0]) == pytest.approx(r1 + or_radius(shape, xx, 0.08, r2 - r1,
                                                                                        param), rel=1e-9)
    assert not any("clipped" in w for w in rocket.warnings)


def test_clipped_transition_is_named_in_warnings_and_secant_ogive_is_kept(ork):
    tr = ("<transition><name>Clip</name><material type='bulk' density='500'>P</material><length>0.05</length>"
          "<thickness>0.001</thickness><shape>ogive</shape><shapeparameter>1.0</shapeparameter>"
          "<shapeclipped>true</shapeclipped><foreradius>0.02</foreradius><aftradius>0.015</aftradius></transition>")
    rocket = load(ork(nose("ogive", 0.6) + tube() + tr))
    assert any("Clip" in w and "clipped" in w for w in rocket.warnings)
    assert rocket.body[0].shape == "ogive" and rocket.body[0].parameter == pytest.approx(0.6)


def test_flipped_nose_is_a_tail_cone(ork):
    tail = ("<nosecone><name>Tail</name><material type='bulk' density='100'>B</material><length>0.04</length>"
            "<thickness>filled</thickness><shape>ellipsoid</shape><aftradius>auto</aftradius>"
            "<isflipped>true</isflipped></nosecone>")
    rocket = load(ork(nose() + tube() + tail))
    seg = rocket.body[2]
    assert seg.kind == "transition" and seg.r_fore == 0.02 and seg.r_aft == 0.0   # "auto" takes the tube's radius
    assert seg.structure.thickness is None   # filled: a solid
    # Solid half-ellipsoid: V = 2/3 π r² L.
    assert part(rocket, "Tail").mass == pytest.approx(100 * 2 / 3 * math.pi * 0.02**2 * 0.04, rel=1e-4)


def test_body_tube_mass_stacking_and_auto_radius(ork):
    rocket = load(ork(nose() + tube(radius="auto", length=0.25) + tube(name="Aft", radius="auto 0.02", length=0.1)))
    assert [s.x0 for s in rocket.body] == pytest.approx([0.0, 0.1, 0.35])
    assert rocket.length == pytest.approx(0.45)
    body = part(rocket, "Body")
    # Tube: ρ π (r² − (r − t)²) L with r 20 mm, t 1 mm, L 250 mm; CG at mid-length.
    assert body.mass == pytest.approx(500 * math.pi * (0.02**2 - 0.019**2) * 0.25, rel=1e-9)
    assert body.cg == pytest.approx(0.1 + 0.125)


@pytest.mark.parametrize("written", ["auto 0.0125", "AUTO 0.0125", "auto"])
def test_an_auto_radius_with_its_last_value_stays_automatic(ork, written):
    """OpenRocket 23.09+ writes an automatic radius as "auto 0.0125" (the value when saved); its loader turns
    automatic back on (DoubleSetter's "auto", " " separator), so the tube takes the nose's 20 mm, not 12.5 mm.
    The same for a transition's ends."""
    tail = ("<transition><name>Tail</name><material type='bulk' density='100'>W</material><length>0.04</length>"
            f"<thickness>0.001</thickness><shape>conical</shape><foreradius>{written}</foreradius>"
            "<aftradius>0.01</aftradius></transition>")
    rocket = load(ork(nose() + tube(radius=written, length=0.25) + tail))
    assert [r for s in rocket.body for r in (s.r_fore, s.r_aft)] == pytest.approx([0, 0.02, 0.02, 0.02, 0.02, 0.01])
    assert part(rocket, "Body").mass == pytest.approx(500 * math.pi * (0.02**2 - 0.019**2) * 0.25, rel=1e-9)


def test_nose_shoulder_with_cap(ork):
    extra = ("<aftshoulderradius>0.019</aftshoulderradius><aftshoulderlength>0.03</aftshoulderlength>"
             "<aftshoulderthickness>0.002</aftshoulderthickness><aftshouldercapped>true</aftshouldercapped>")
    rocket = load(ork(nose(extra=extra) + tube()))
    m = next(m for m in rocket.masses if "shoulder" in m.name)
    tube_m = 1000 * math.pi * (0.019**2 - 0.017**2) * 0.03        # shoulder tube
    cap_m = 1000 * math.pi * 0.017**2 * 0.002                     # cap disc at its aft end
    assert m.mass == pytest.approx(tube_m + cap_m, rel=1e-9)
    assert m.x == pytest.approx((tube_m * (0.1 + 0.015) + cap_m * (0.1 + 0.03 - 0.001)) / (tube_m + cap_m))


TRAP = ("<trapezoidfinset><name>Fins</name><fincount>{count}</fincount><rotation>{roll}</rotation>"
        "<axialoffset method='{method}'>{offset}</axialoffset><material type='bulk' density='200'>Balsa</material>"
        "<thickness>0.003</thickness><crosssection>square</crosssection><cant>{cant}</cant>"
        "<rootchord>0.06</rootchord><tipchord>0.03</tipchord><sweeplength>0.04</sweeplength><height>0.05</height>"
        "</trapezoidfinset>")


@pytest.mark.parametrize("method,offset,x_le", [
    ("top", 0.01, 0.1 + 0.01),                      # root LE 10 mm below the tube's top
    ("middle", 0.0, 0.1 + (0.3 - 0.06) / 2),         # root chord centred on the tube
    ("bottom", -0.02, 0.1 + 0.3 - 0.06 - 0.02),      # root TE 20 mm ahead of the tube's end
    ("absolute", 0.3, 0.3),                         # from the nose tip
])
def test_trapezoidal_fins_every_axialoffset_method(ork, method, offset, x_le):
    fins = TRAP.format(count=4, roll=45.0, method=method, offset=offset, cant=1.5)
    rocket = load(ork(nose() + tube(children=fins)))
    f = rocket.fins[0]
    assert f.x_root_le == pytest.approx(x_le)
    assert f.count == 4 and f.thickness == 0.003 and f.kind == "trapezoidal"
    assert f.roll == pytest.approx(math.radians(45)) and f.cant == pytest.approx(math.radians(1.5))
    np.testing.assert_allclose(f.points, [[0, 0], [0.04, 0.05], [0.07, 0.05], [0.06, 0]], atol=1e-12)
    assert f.body_radius == pytest.approx(0.02)
    # 4 plates: ρ t A, A = (c_r + c_t)/2 · s.
    assert part(rocket, "Fins").mass == pytest.approx(4 * 200 * 0.003 * 0.045 * 0.05, rel=1e-9)


def test_fin_cross_section_and_tabs(ork):
    fins = (TRAP.format(count=3, roll=0, method="bottom", offset=0, cant=0)
            .replace("square", "airfoil")
            .replace("</trapezoidfinset>", "<tabheight>0.01</tabheight><tablength>0.04</tablength>"
                                           "<tabposition relativeto='front'>0.01</tabposition></trapezoidfinset>"))
    rocket = load(ork(nose() + tube(children=fins)))
    # OpenRocket FinSet: volume × 0.85 for an airfoil section, tabs counted with the fins.
    assert part(rocket, "Fins").mass == pytest.approx(0.85 * 3 * 200 * 0.003 * 0.045 * 0.05, rel=1e-9)
    tabs = part(rocket, "Fins tabs")
    assert tabs.mass == pytest.approx(0.85 * 3 * 200 * 0.003 * 0.01 * 0.04, rel=1e-9)
    assert tabs.cg == pytest.approx(0.34 + 0.01 + 0.02)


@pytest.mark.parametrize("radius", [0.02, 0.065405])
def test_fin_fillets_fill_the_corner_between_the_fin_and_the_tube(ork, radius):
    """OpenRocket FinSet (calculateFilletCrossSection): a concave fillet tangent to the fin and to the tube, on each
    side of each fin along the root. The corner's area measured here as a region (shapely): the triangle of the
    tube's axis, the fillet arc's centre and its foot on the fin, less the tube's and the arc's discs. It was
    r²(1 − π/4), a fillet between two planes: a team's L3 rocket (19 mm fillets on 131 mm fiberglass, four fins;
    OpenRocket 23.09) came out 87 g heavier than the launch mass OpenRocket stored (32.621 kg; now to 0.1 g)."""
    from shapely.geometry import Point, Polygon
    r_fillet = 0.008
    fins = (TRAP.format(count=4, roll=0, method="bottom", offset=0, cant=0)
            .replace("</trapezoidfinset>", f"<filletradius>{r_fillet}</filletradius><filletmaterial type='bulk' "
                                           "density='1100'>Epoxy</filletmaterial></trapezoidfinset>"))
    rocket = load(ork(nose() + tube(children=fins, radius=str(radius))))
    centre = (math.sqrt((radius + r_fillet) ** 2 - r_fillet**2), r_fillet)      # tangent to both
    corner = Polygon([(0, 0), (centre[0], 0), centre]).difference(Point(0, 0).buffer(radius, 4096)) \
        .difference(Point(*centre).buffer(r_fillet, 4096))
    fillets = part(rocket, "Fins fillets")
    assert fillets.mass == pytest.approx(1100 * 2 * corner.area * 0.06 * 4, rel=1e-4)
    assert corner.area < r_fillet**2 * (1 - math.pi / 4)       # the flat-body value, the old one
    assert fillets.cg == pytest.approx(0.1 + 0.3 - 0.06 / 2)


def test_elliptical_and_freeform_fins(ork):
    ell = ("<ellipticalfinset><name>Ell</name><fincount>3</fincount><axialoffset method='bottom'>0</axialoffset>"
           "<material type='bulk' density='200'>B</material><thickness>0.002</thickness>"
           "<rootchord>0.08</rootchord><height>0.05</height></ellipticalfinset>")
    free = ("<freeformfinset><name>Free</name><fincount>3</fincount><axialoffset method='top'>0.05</axialoffset>"
            "<material type='bulk' density='200'>B</material><thickness>0.002</thickness><finpoints>"
            "<point x='0' y='0'/><point x='0.02' y='0.03'/><point x='0.05' y='0.03'/><point x='0.04' y='0'/>"
            "</finpoints></freeformfinset>")
    rocket = load(ork(nose() + tube(children=ell + free)))
    e, f = rocket.fins
    assert e.kind == "elliptical" and e.x_root_le == pytest.approx(0.4 - 0.08)
    assert part(rocket, "Ell").mass == pytest.approx(3 * 200 * 0.002 * math.pi / 4 * 0.08 * 0.05, rel=1e-3)
    assert f.kind == "freeform" and f.x_root_le == pytest.approx(0.15)
    np.testing.assert_allclose(f.points, [[0, 0], [0.02, 0.03], [0.05, 0.03], [0.04, 0]], atol=1e-12)
    # Trapezoid-like polygon: area (0.04 + 0.03)/2 · 0.03.
    assert part(rocket, "Free").mass == pytest.approx(3 * 200 * 0.002 * 0.035 * 0.03, rel=1e-9)


def test_fins_on_a_transition_take_the_local_radius(ork):
    tr = ("<transition><name>Boattail</name><material type='bulk' density='500'>P</material><length>0.1</length>"
          "<thickness>0.001</thickness><shape>conical</shape><foreradius>0.02</foreradius>"
          "<aftradius>0.015</aftradius><subcomponents>"
          "<trapezoidfinset><name>Tail fins</name><fincount>3</fincount><axialoffset method='bottom'>0</axialoffset>"
          "<material type='bulk' density='200'>B</material><thickness>0.002</thickness>"
          "<rootchord>0.04</rootchord><tipchord>0.02</tipchord><sweeplength>0.02</sweeplength><height>0.03</height>"
          "</trapezoidfinset></subcomponents></transition>")
    rocket = load(ork(nose() + tube() + tr))
    f = rocket.fins[0]
    assert f.x_root_le == pytest.approx(0.5 - 0.04)
    # Conical boattail: r at the root's mid-point, 80 mm into the 100 mm transition.
    assert f.body_radius == pytest.approx(0.02 - 0.005 * 0.8)
    assert f.kind == "trapezoidal"   # OpenRocket's height is the span, as on a tube
    assert any("Tail fins: fin root on a tapering body" in w for w in rocket.warnings)
    assert analyze(rocket).aero.cn_alpha > 2.0


def test_inner_tube_rings_bulkhead_engine_block_and_coupler(ork):
    inner = ("<innertube><name>MMT</name><axialoffset method='bottom'>0</axialoffset>"
             "<material type='bulk' density='700'>P</material><length>0.07</length>"
             "<outerradius>0.01</outerradius><thickness>0.0005</thickness><clusterconfiguration>single"
             "</clusterconfiguration><subcomponents><engineblock><name>Block</name>"
             "<axialoffset method='top'>0</axialoffset><material type='bulk' density='700'>P</material>"
             "<length>0.005</length><outerradius>auto</outerradius><thickness>0.002</thickness></engineblock>"
             "</subcomponents></innertube>")
    ring = ("<centeringring><name>Ring</name><axialoffset method='bottom'>-0.01</axialoffset>"
            "<material type='bulk' density='600'>Ply</material><length>0.003</length>"
            "<outerradius>auto</outerradius><innerradius>auto</innerradius></centeringring>")
    bulk = ("<bulkhead><name>Bulk</name><axialoffset method='top'>0.05</axialoffset>"
            "<material type='bulk' density='600'>Ply</material><length>0.004</length>"
            "<outerradius>auto</outerradius></bulkhead>")
    coupler = ("<tubecoupler><name>Coupler</name><axialoffset method='top'>-0.02</axialoffset>"
               "<material type='bulk' density='700'>P</material><length>0.04</length>"
               "<outerradius>auto</outerradius><thickness>0.001</thickness></tubecoupler>")
    rocket = load(ork(nose() + tube(children=inner + ring + bulk + coupler)))
    ri_body = 0.019    # body tube: 20 mm radius, 1 mm wall
    mmt = part(rocket, "MMT")
    assert mmt.mass == pytest.approx(700 * math.pi * (0.01**2 - 0.0095**2) * 0.07)
    assert mmt.cg == pytest.approx(0.4 - 0.035)
    block = part(rocket, "Block")   # fits the inner tube's bore, 2 mm wall
    assert block.mass == pytest.approx(700 * math.pi * (0.0095**2 - 0.0075**2) * 0.005)
    assert block.cg == pytest.approx(0.33 + 0.0025)
    ring_part = part(rocket, "Ring")   # auto: body bore outside, inner tube outside
    assert ring_part.mass == pytest.approx(600 * math.pi * (ri_body**2 - 0.01**2) * 0.003)
    assert ring_part.cg == pytest.approx(0.4 - 0.003 - 0.01 + 0.0015)
    assert part(rocket, "Bulk").mass == pytest.approx(600 * math.pi * ri_body**2 * 0.004)
    coupler_part = part(rocket, "Coupler")
    assert coupler_part.mass == pytest.approx(700 * math.pi * (ri_body**2 - 0.018**2) * 0.04)
    assert coupler_part.cg == pytest.approx(0.1 - 0.02 + 0.02)



def test_an_auto_ring_fits_a_tapering_parent_or_a_pod_tube_where_it_stands(ork):
    """An "auto" bulkhead, ring or coupler takes the parent's inner radius at its own ends, the smaller
    (OpenRocket RadiusRingComponent/ThicknessRingComponent.getOuterRadius; Transition.getInnerRadius(x) = r(x) − t):
    a 10 mm plywood disc 30 mm behind an ogive nose's tip was weighed at the base's bore (2.2 g, 1.8 g too much in
    the nose), and one in a pod's tube as 0 g."""
    def auto(tag, name, at, length, extra=""):
        return (f"<{tag}><name>{name}</name><axialoffset method='top'>{at}</axialoffset>"
                f"<material type='bulk' density='630'>Ply</material><length>{length}</length>"
                f"<outerradius>auto</outerradius>{extra}</{tag}>")
    kids = (auto("bulkhead", "Disc", 0.03, 0.01) + auto("centeringring", "Ring", 0.05, 0.004)
            + auto("tubecoupler", "Sleeve", 0.06, 0.05, "<thickness>0.001</thickness>"))
    rocket = load(ork(nose(extra=f"<subcomponents>{kids}</subcomponents>") + tube()))
    def bore(x):   # the 100 mm tangent ogive of 20 mm base radius, 2 mm wall
        return or_radius("ogive", x, 0.1, 0.02, 1.0) - 0.002
    assert part(rocket, "Disc").mass == pytest.approx(630 * math.pi * bore(0.03) ** 2 * 0.01, rel=1e-3)
    assert part(rocket, "Ring").mass == pytest.approx(630 * math.pi * bore(0.05) ** 2 * 0.004, rel=1e-3)
    ro = bore(0.06)   # past the base its aft end is clamped there; the fore end is the narrower
    assert part(rocket, "Sleeve").mass == pytest.approx(630 * math.pi * (ro**2 - (ro - 0.001) ** 2) * 0.05, rel=1e-3)

    mmt = ("<innertube><name>Pod MMT</name><axialoffset method='bottom'>0</axialoffset>"
           "<material type='bulk' density='630'>Ply</material><length>0.03</length><outerradius>0.004</outerradius>"
           "<thickness>0.0005</thickness></innertube>")
    pod_kids = auto("bulkhead", "Pod disc", 0.0, 0.005) + mmt + auto("centeringring", "Pod ring", 0.04, 0.003,
                                                                  "<innerradius>auto</innerradius>")
    pod = ("<podset><name>Side pod</name><instancecount>2</instancecount><axialoffset method='top'>0.1</axialoffset>"
           "<subcomponents>" + tube(name="Pod body", length=0.05, radius="0.008", children=pod_kids)
           + "</subcomponents></podset>")
    rocket = load(ork(nose() + tube(children=pod), name="pod.ork"))
    disc = 630 * math.pi * 0.007**2 * 0.005                      # the pod tube's 7 mm bore
    ring = 630 * math.pi * (0.007**2 - 0.004**2) * 0.003         # round the pod's motor tube
    tube_mass = 630 * math.pi * (0.004**2 - 0.0035**2) * 0.03
    assert part(rocket, "Side pod parts ×2").mass == pytest.approx(2 * (disc + ring + tube_mass))


def test_launch_lug_and_rail_buttons(ork):
    lug = ("<launchlug><name>Lug</name><instancecount>1</instancecount><axialoffset method='middle'>0</axialoffset>"
           "<material type='bulk' density='680'>C</material><radius>0.0035</radius><length>0.035</length>"
           "<thickness>0.001</thickness></launchlug>")
    rail = ("<railbutton><name>Button</name><instancecount>2</instancecount><instanceseparation>0.1"
            "</instanceseparation><axialoffset method='top'>0.05</axialoffset>"
            "<material type='bulk' density='1420'>Delrin</material><outerdiameter>0.0097</outerdiameter>"
            "<innerdiameter>0.008</innerdiameter><height>0.0097</height><baseheight>0.002</baseheight>"
            "<flangeheight>0.002</flangeheight></railbutton>")
    rocket = load(ork(nose() + tube(children=lug + rail)))
    g = rocket.lugs[0]
    assert (g.x, g.length, g.outer_diameter, g.inner_diameter) == pytest.approx((0.2325, 0.035, 0.007, 0.005))
    assert part(rocket, "Lug").mass == pytest.approx(680 * math.pi * (0.0035**2 - 0.0025**2) * 0.035)
    b1, b2 = rocket.lugs[1:]
    assert b2.x - b1.x == pytest.approx(0.1) and b1.x == pytest.approx(0.15)
    # Base and flange discs of the outer diameter, post of the inner one (OpenRocket RailButton).
    volume = math.pi / 4 * (0.0097**2 * 0.004 + 0.008**2 * 0.0057)
    assert part(rocket, "Button 1").mass == pytest.approx(1420 * volume)


def test_mass_component_parachute_shock_cord_streamer(ork):
    kids = ("<masscomponent><name>Payload</name><axialoffset method='top'>0.02</axialoffset>"
            "<packedlength>0.04</packedlength><packedradius>0.015</packedradius><mass>0.03</mass></masscomponent>"
            "<parachute><name>Chute</name><axialoffset method='top'>0.07</axialoffset><packedlength>0.05"
            "</packedlength><packedradius>0.01</packedradius><cd>auto</cd>"
            "<material type='surface' density='0.067'>Ripstop</material><diameter>0.45</diameter>"
            "<linecount>8</linecount><linelength>0.4</linelength>"
            "<linematerial type='line' density='0.0018'>Cord</linematerial></parachute>"
            "<shockcord><name>Cord</name><axialoffset method='top'>0.13</axialoffset><packedlength>0.03"
            "</packedlength><cordlength>0.6</cordlength><material type='line' density='0.003'>Kevlar</material>"
            "</shockcord>"
            "<streamer><name>Streamer</name><axialoffset method='top'>0.17</axialoffset><packedlength>0.02"
            "</packedlength><striplength>0.8</striplength><stripwidth>0.05</stripwidth>"
            "<material type='surface' density='0.02'>Mylar</material><cd>0.35</cd></streamer>")
    rocket = load(ork(nose() + tube(children=kids)))
    payload = part(rocket, "Payload")
    assert (payload.mass, payload.cg) == pytest.approx((0.03, 0.1 + 0.02 + 0.02))
    chute = part(rocket, "Chute")
    # Canopy π d²/4 × surface density + lines × length × line density (OpenRocket Parachute).
    assert chute.mass == pytest.approx(0.067 * math.pi * 0.45**2 / 4 + 8 * 0.4 * 0.0018)
    assert chute.cg == pytest.approx(0.1 + 0.07 + 0.025)
    assert part(rocket, "Cord").mass == pytest.approx(0.6 * 0.003)
    assert part(rocket, "Streamer").mass == pytest.approx(0.8 * 0.05 * 0.02)
    assert rocket.recovery.kind == "parachute" and rocket.recovery.diameter == 0.45
    assert rocket.recovery.cd == 0.8   # OpenRocket's default for "auto"
    # both open at the ejection (the default event): flown together, as OpenRocket flies every deployed device
    (streamer,) = rocket.recovery.together
    assert (streamer.kind, streamer.length, streamer.width, streamer.cd) == ("streamer", 0.8, 0.05, 0.35)
    assert "'Chute' and 'Streamer' open together at the motor's ejection: flown together" in " ".join(rocket.warnings)
    assert not any("2 recovery devices" in w for w in rocket.warnings)


MOUNT = ("<motormount><overhang>{overhang}</overhang><motor configid='c1'><manufacturer>Estes</manufacturer>"
         "<designation>{designation}</designation><length>0.07</length><delay>{delay}</delay></motor></motormount>")


def test_motor_mount_looks_up_the_configured_motor(ork):
    inner = ("<innertube><name>MMT</name><axialoffset method='bottom'>0</axialoffset>"
             "<material type='bulk' density='700'>P</material><length>0.07</length><outerradius>0.0095"
             "</outerradius><thickness>0.0005</thickness>"
             + MOUNT.format(overhang=0.005, designation="C6", delay="5.0") + "</innertube>")
    config = "<motorconfiguration configid='c1' default='true'><stage number='0' active='true'/></motorconfiguration>"
    rocket = load(ork(nose() + tube(children=inner), rocket_extra=config))
    mount = rocket.motor
    assert mount.motor.designation == "C6" and mount.motor.manufacturer == "Estes"
    assert mount.delay == 5.0
    assert mount.x_aft == pytest.approx(0.4 + 0.005)   # mount's aft end + overhang


def test_cluster_and_missing_motor(ork):
    cluster = ("<innertube><name>MMT</name><axialoffset method='bottom'>0</axialoffset>"
               "<material type='bulk' density='700'>P</material><length>0.07</length><outerradius>0.0095"
               "</outerradius><thickness>0.0005</thickness><clusterconfiguration>double</clusterconfiguration>"
               + MOUNT.format(overhang=0, designation="C6", delay="3") + "</innertube>")
    rocket = load(ork(nose() + tube(children=cluster)))
    from windtunnel.inputs.motors import find
    single, _ = find("C6-3", "Estes")
    assert rocket.motor.motor.total_impulse == pytest.approx(2 * single.total_impulse)
    assert rocket.motor.motor.total_mass == pytest.approx(2 * single.total_mass)
    missing = cluster.replace("C6", "Z999").replace("double", "single")
    rocket = load(ork(nose() + tube(children=missing), name="m.ork"))
    assert rocket.motor is None   # its mass is missing from the CG: no margin verdict on the rocket without it
    assert any("Z999" in r and "not in the bundled library" in r for r in rocket.incomplete)
    assert analyze(rocket).verdict == "incomplete"



@pytest.mark.parametrize("config,scale,fits", [("4-ring", 1.0, True), ("4-ring", 1.5, False), ("6-star", 1.0, False),
                                               ("3-ring", 1.0, True), ("4-row", 1.0, False)])
def test_a_cluster_reaching_outside_its_body_tube_is_refused(ork, config, scale, fits):
    """Four 19 mm mount tubes as a 4-ring in a 25 mm body reach 23 mm from the axis (OpenRocket ClusterConfiguration:
    the closest tubes one cluster scale × outer diameter apart): it was flown as a 4×C6 rocket and given GO."""
    cluster = ("<innertube><name>MMT</name><axialoffset method='bottom'>0</axialoffset>"
               "<material type='bulk' density='700'>P</material><length>0.07</length><outerradius>0.0095"
               f"</outerradius><thickness>0.0005</thickness><clusterconfiguration>{config}</clusterconfiguration>"
               f"<clusterscale>{scale}</clusterscale>" + MOUNT.format(overhang=0, designation="C6", delay="3")
               + "</innertube>")
    path = ork(nose() + tube(children=cluster, radius="0.025"))   # a 50 mm body: 24 mm inside
    if fits:
        assert load(path).motor.count == int(config[0])
        return
    if config == "6-star":   # a centre tube and 6 round it (OpenRocket ClusterConfiguration): 7, not 6, in 80 mm
        assert load(ork(nose() + tube(children=cluster, radius="0.04"), name="w.ork")).motor.count == 7
    with pytest.raises(InputError) as error:
        load(path)
    assert error.value.field == "innertube 'MMT'.clusterconfiguration"
    assert f"mount tubes of 19 mm in a {config} (cluster scale {scale:g}) reach " in str(error.value)
    assert "from the axis, outside the 24 mm inner radius of 'Body': no rocket is built so" in str(error.value)


def test_a_cg_override_outside_its_component_warns(ork):
    """OpenRocket measures a CG override from the component's fore end and accepts one past its aft end: a nose's at
    900 mm moved the rocket's CG without a word. It is flown as given, with a warning naming the component."""
    nose_cg = nose(extra="<overridecg>0.9</overridecg>")
    rocket = load(ork(nose_cg + tube()))
    assert ("Nose: its CG override (900 mm from its fore end, as OpenRocket measures it) lies outside the component "
            "(100 mm long): OpenRocket accepts it, but no part weighs beyond its own ends") in rocket.warnings
    body_cg = tube().replace("</bodytube>", "<overridecg>0.35</overridecg></bodytube>")   # 350 mm: 250 mm in
    (said,) = [w for w in load(ork(nose() + body_cg, name="b.ork")).warnings if "CG override" in w]
    assert said.endswith("; read from the nose tip it would lie inside (250 mm from its fore end)")
    inside = tube().replace("</bodytube>", "<overridecg>0.1</overridecg></bodytube>")
    assert not any("CG override" in w for w in load(ork(nose() + inside, name="i.ork")).warnings)


MM_HINT = "; millimetres written as metres?"


@pytest.mark.parametrize("where,given,hint", [("nose", "50", MM_HINT), ("nose", "5", MM_HINT), ("tube", "-2", ""),
                                               ("stage", "250", MM_HINT)])
def test_a_cg_override_far_outside_the_rocket_is_refused(ork, where, given, hint):
    """A nose's <overridecg>50</overridecg> (50 mm meant) put its CG 49.6 m behind a 0.4 m rocket: "UNSTABLE — the
    CP is 431 calibers ahead of the CG", warned only. One more than twice the rocket's length past its ends is now
    refused in one line naming the field; within that it is flown as given, warned (the test above)."""
    cg = f"<overridecg>{given}</overridecg>"
    parts = (nose(extra=cg) if where == "nose" else nose()) + (
        tube().replace("</bodytube>", cg + "</bodytube>") if where == "tube" else tube())
    own = cg if where == "stage" else ""
    stage = f"<stage><name>Sustainer</name>{own}<subcomponents>{parts}</subcomponents></stage>"
    with pytest.raises(InputError) as error:
        load(ork("", stages=stage.replace("<overridecg>", "<overridemass>0.1</overridemass><overridecg>")))
    tag = {"nose": "nosecone 'Nose'", "tube": "bodytube 'Body'", "stage": "stage 'Sustainer'"}[where]
    assert error.value.field == f"{tag}.overridecg"
    assert error.value.message.startswith(f"{given} m from its fore end puts its CG ")
    assert error.value.message.endswith(f", far outside the rocket (0–400 mm from the nose tip){hint}")
    near = stage.replace(f">{given}<", ">0.05<" if where != "tube" else ">-0.2<")
    assert load(ork("", stages=near, name="near.ork")).body   # flown as given


def test_an_airframe_radius_in_millimetres_is_refused(ork):
    """<radius>12.5</radius> (millimetres written as metres) was read as a 25 m tube and a 1,351 kg rocket: refused in
    one line, as a fin thickness in millimetres is (limits "airframe_diameter")."""
    with pytest.raises(InputError) as error:
        load(ork(nose() + tube(radius="12.5")))
    assert error.value.field == "bodytube 'Body'.radius"
    assert error.value.message == ("12.5 m makes the airframe 25 m wide, outside 0.006–2 m (a rocket's airframe, the "
                                   "widest built about 1 m); millimetres written as metres?")
    with pytest.raises(InputError, match="1.5 m makes the airframe 3 m wide, outside 0.006–2 m"):
        load(ork(nose() + tube(radius="1.5"), name="w.ork"))
    # a 1:10 Saturn V, 1 m across, and a 16 in high-power airframe are built: read as they are
    assert load(ork(nose() + tube(radius="0.5"), name="s.ork")).reference_diameter == pytest.approx(1.0)
    assert load(ork(nose() + tube(radius="0.2032"), name="h.ork")).reference_diameter == pytest.approx(0.4064)


@pytest.mark.parametrize("tag,field,value", [("launchlug", "radius", "3.5"), ("railbutton", "outerdiameter", "9.7")])
def test_a_launch_guide_size_in_millimetres_is_refused(ork, tag, field, value):
    """A lug's <radius>3.5</radius> (mm meant) was read as a 7 m lug of 569 g: NO-GO "The C6 never lifts it off",
    which sends the flyer to the motor. Refused in one line now, as an airframe radius is; a 1 in lug is read."""
    guide = (f"<{tag}><name>Guide</name><axialoffset method='middle'>0</axialoffset><length>0.03</length>"
             f"<thickness>0.0005</thickness><{field}>{value}</{field}></{tag}>")
    with pytest.raises(InputError, match="wider than any rocket .*; millimetres written as metres") as error:
        load(ork(nose() + tube(children=guide)))
    assert error.value.field == f"{tag} 'Guide'.{field}"
    big = guide.replace(f">{value}<", ">0.0127<" if tag == "launchlug" else ">0.0254<")
    assert load(ork(nose() + tube(children=big), name="ok.ork")).lugs


def test_mass_and_cg_overrides(ork):
    own = ("<overridemass>0.05</overridemass><overridecg>0.1</overridecg>")
    rocket = load(ork(nose() + tube().replace("</bodytube>", own + "</bodytube>")))
    body = part(rocket, "Body")
    assert (body.mass, body.cg) == pytest.approx((0.05, 0.1 + 0.1))   # CG from the component's fore end
    # Subcomponents: the tube and its 30 g payload together weigh 0.08 kg, at the tube's own CG (OpenRocket 23.09+
    # MassCalculation.calculateStructure: the override is the component's own mass, at its own CG, and its
    # children weigh nothing), not at the CG of the two.
    kids = ("<masscomponent><name>Payload</name><axialoffset method='top'>0</axialoffset><packedlength>0.02"
            "</packedlength><mass>0.03</mass></masscomponent>")
    sub = "<overridemass>0.08</overridemass><overridesubcomponentsmass>true</overridesubcomponentsmass>"
    plain = load(ork(nose() + tube(children=kids), name="p.ork"))
    tube_cg = part(plain, "Body").cg
    assert tube_cg == pytest.approx(0.1 + 0.3 / 2)   # a uniform tube's middle
    rocket = load(ork(nose() + tube(children=kids).replace("<subcomponents>", sub + "<subcomponents>"), name="s.ork"))
    after = [part(rocket, "Body"), part(rocket, "Payload")]
    assert sum(p.mass for p in after) == pytest.approx(0.08)
    assert sum(p.mass * p.cg for p in after) / 0.08 == pytest.approx(tube_cg)
    assert any("placed at its own CG" in w for w in rocket.warnings)   # not where its parts put it: said
    assert after[1].mass == pytest.approx(0.03)   # the payload keeps its own mass


def test_a_zero_mass_override_is_said(ork):
    """<overridemass>0</overridemass> on a body tube (a box ticked, its value never typed) made the tube massless
    in silence: the margin then is another rocket's."""
    zero = "<overridemass>0</overridemass>"
    rocket = load(ork(nose() + tube().replace("</bodytube>", zero + "</bodytube>")))
    assert part(rocket, "Body").mass == 0.0
    assert "Body: its mass is overridden to 0 g: counted as massless, as OpenRocket counts it; untick the override " \
           "if that is not what it weighs" in rocket.warnings
    assert not any("overridden to 0 g" in w for w in load(ork(nose() + tube(), name="p.ork")).warnings)


def test_an_empty_stage_is_said(ork):
    """A stage with no parts (added in OpenRocket, never filled) was taken in silence: it made a one-stage rocket a
    "two-stage" one, with a configuration "stage 1 after separation" that is the same rocket."""
    whole = f"<stage><name>Sustainer</name><subcomponents>{nose() + tube()}</subcomponents></stage>"
    for empty in ("<stage><name>Booster</name><subcomponents></subcomponents></stage>",
                  "<stage><name>Booster</name></stage>"):
        rocket = load(ork("", stages=whole + empty))
        assert "stage 2 ('Booster') has no parts: it adds nothing to the rocket, yet counts as a stage, as in " \
               "OpenRocket (delete it there if it is not meant)" in rocket.warnings
    assert not any("has no parts" in w for w in load(ork("", stages=whole, name="one.ork")).warnings)


def test_two_stage_stack_and_upper_stage(ork):
    def stage(name, comps):
        return f"<stage><name>{name}</name><subcomponents>{comps}</subcomponents></stage>"
    mount = MOUNT.format(overhang=0, designation="C6", delay="0").replace("'c1'", "'c1'")
    upper = stage("Sustainer", nose() + tube(mount=mount.replace("C6", "C6").replace("<delay>0</delay>",
                                                                                     "<delay>5</delay>")))
    lower = stage("Booster", tube(name="Booster tube", length=0.15, radius="auto", mount=mount))
    path = ork("", stages=upper + lower)
    full = load(path)
    assert full.length == pytest.approx(0.55)
    assert full.motor.x_aft == pytest.approx(0.55)   # the booster's motor burns first
    upper_motor = next(m for m in full.masses if m.name.startswith("motor C6"))
    assert upper_motor.x == pytest.approx(0.4 - 0.035)
    assert any("ignites after separation" in w for w in full.warnings)
    top = load(path, stage=1)
    assert top.length == pytest.approx(0.4) and top.motor.x_aft == pytest.approx(0.4)
    assert "stage 1 of 2" in top.name
    with pytest.raises(InputError, match="2 stage"):
        load(path, stage=3)


def test_a_booster_auto_radius_is_resolved_on_the_whole_rocket(ork):
    """OpenRocket resolves an auto radius across stages, whatever is flown: the spent booster's auto tube takes
    the sustainer tube's 20 mm ahead of it (was refused alone: "no component fore or aft of it gives a radius"),
    not its own tail's 15 mm fore end behind it (what it found when it looked aft alone)."""
    from windtunnel.inputs.ork.load import stack

    def stage(name, comps):
        return f"<stage><name>{name}</name><subcomponents>{comps}</subcomponents></stage>"
    tail = ("<transition><name>Tail</name><material type='bulk' density='100'>W</material><length>0.03</length>"
            "<thickness>0.001</thickness><shape>conical</shape><foreradius>0.015</foreradius>"
            "<aftradius>0.01</aftradius></transition>")
    for booster in ("", tail):
        path = ork("", stages=stage("Sustainer", nose() + tube())
                   + stage("Booster", tube(name="Booster tube", length=0.15, radius="auto") + booster))
        phases, parts, _ = stack(path)
        alone = next(s for s in parts[0].body if s.name == "Booster tube")
        stacked = next(s for s in phases[0].body if s.name == "Booster tube")
        assert (alone.r_fore, stacked.r_fore) == (0.02, 0.02)


def test_unmapped_components_are_listed_with_their_treatment(ork):
    kids = ("<tubefinset><name>Tubes</name><fincount>6</fincount><axialoffset method='bottom'>0</axialoffset>"
            "<material type='bulk' density='900'>P</material><radius>auto</radius><length>0.07</length>"
            "<thickness>0.0004</thickness></tubefinset>"
            "<podset><name>Side pod</name><instancecount>2</instancecount><axialoffset method='top'>0.1"
            "</axialoffset><subcomponents>" + tube(name="Pod body", length=0.05, radius="0.008") +
            "</subcomponents></podset><gizmo><name>Odd</name></gizmo>")
    rocket = load(ork(nose() + tube(children=kids)))
    text = " | ".join(rocket.warnings)
    assert "not modelled" not in text            # tube fins and pods are in the model now
    assert "<gizmo> is not mapped" in text
    # Six tube fins of radius R sin(π/6)/(1 − sin(π/6)) = R touching the 20 mm body: ρπ(r² − (r − t)²)L each.
    (tubes,) = rocket.tube_fins
    assert tubes.outer_radius == pytest.approx(0.02) and tubes.count == 6
    assert part(rocket, "Tubes").mass == pytest.approx(6 * 900 * math.pi * (0.02**2 - 0.0196**2) * 0.07)
    (pod,) = rocket.pods
    assert pod.count == 2 and [s.name for s in pod.body] == ["Pod body"]
    assert part(rocket, "Side pod: Pod body").mass == pytest.approx(2 * 500 * math.pi * (0.008**2 - 0.007**2) * 0.05)


@pytest.mark.parametrize("host", ["centeringring", "trapezoidfinset", "masscomponent", "launchlug"])
def test_a_component_inside_one_that_holds_none_is_said_ignored(ork, host):
    """A 20 g weight written inside a ring, a fin set, a mass component or a lug was dropped without a word (GO as
    without it); OpenRocket ignores it too (isCompatible false), saying so: now said, and still not counted."""
    weight = ("<masscomponent><name>Nose weight</name><axialoffset method='top'>0</axialoffset>"
              "<packedlength>0.01</packedlength><mass>0.02</mass></masscomponent>")
    body = {"centeringring": "<length>0.003</length><outerradius>auto</outerradius>",
            "trapezoidfinset": "<fincount>3</fincount><thickness>0.003</thickness><rootchord>0.05</rootchord>"
                               "<tipchord>0.03</tipchord><sweeplength>0.02</sweeplength><height>0.04</height>",
            "masscomponent": "<packedlength>0.01</packedlength><mass>0.001</mass>",
            "launchlug": "<radius>0.003</radius><length>0.03</length><thickness>0.0005</thickness>"}[host]
    kid = (f"<{host}><name>Host</name><axialoffset method='bottom'>0</axialoffset>"
           f"<material type='bulk' density='600'>Ply</material>{body}<subcomponents>{weight}</subcomponents></{host}>")
    rocket = load(ork(nose() + tube(children=kid)))
    said = [w for w in rocket.warnings if "'Nose weight'" in w]
    assert len(said) == 1 and said[0].startswith(f"Host: <masscomponent> 'Nose weight' written inside this {host}")
    assert "ignored" in said[0] and not any(m.name == "Nose weight" for m in rocket.masses)


def test_a_part_written_straight_in_a_stage_or_the_rocket_gives_no_verdict(ork):
    """OpenRocket's stage holds only body components and pods, its rocket only stages (AxialStage, Rocket
    .isCompatible), a pod set only body components: a fin set written beside the tubes was flown here (GO, 2.40 cal
    on the simple rocket) where OpenRocket ignores it and has no fins; a weight beside the stages or the pods was
    dropped without a word. Which is built is not known: now said, and no verdict."""
    fins = ("<trapezoidfinset><name>Fins</name><fincount>3</fincount><thickness>0.003</thickness>"
            "<rootchord>0.05</rootchord><tipchord>0.03</tipchord><sweeplength>0.02</sweeplength>"
            "<height>0.04</height></trapezoidfinset>")
    weight = "<masscomponent><name>Weight</name><packedlength>0.01</packedlength><mass>0.02</mass></masscomponent>"
    stage = f"<stage><name>Sustainer</name><subcomponents>{nose()}{tube()}{fins}</subcomponents></stage>"
    pods = ("<podset><name>Pods</name><instancecount>2</instancecount><subcomponents>" + weight
            + tube(name="Pod body", length=0.05, radius="0.008") + "</subcomponents></podset>")
    for stages, name, where in ((stage, "Fins", "the stage 'Sustainer'"),
                                (stage.replace(fins, "") + weight, "Weight", "the rocket"),
                                (stage.replace(fins, pods), "Weight", "the podset 'Pods'")):
        rocket = load(ork("", stages=stages, name=f"{name}.ork"))
        assert not rocket.fins and not any(m.name == name for m in rocket.masses)
        assert any(w.startswith(f"{name}: <") and f"written straight in {where}" in w for w in rocket.warnings)
        assert any(f"written straight in {where}" in r for r in rocket.incomplete)
        assert analyze(rocket).verdict == "incomplete"


def test_old_format_position_elements(ork):
    """Files before 1.5 place components with <position type=…> instead of <axialoffset method=…>."""
    kids = ("<masscomponent><name>Nose weight</name><position type='absolute'>0.05</position>"
            "<packedlength>0.0</packedlength><mass>0.01</mass></masscomponent>")
    rocket = load(ork(nose() + tube(children=kids), version="1.2"))
    assert part(rocket, "Nose weight").cg == pytest.approx(0.05)


def test_bad_numbers_name_the_component_and_field(ork):
    with pytest.raises(InputError, match=r"bodytube 'Body'\.length: not a number"):
        load(ork(nose() + tube(length="long")))
    with pytest.raises(InputError, match="no nose cone, body tube or transition"):
        load(ork("", name="empty.ork"))


def test_freeform_fin_on_a_nose_cone_is_measured_from_the_surface(ork):
    """OpenRocket stores a freeform root that follows a nose cone: its last point sits at the radius gained."""
    r = lambda x: or_radius("conical", x, 0.1, 0.02, 0)                       # noqa: E731
    gain = r(0.1) - r(0.05)
    fin = ("<freeformfinset><name>Cockpit</name><fincount>3</fincount><axialoffset method='bottom'>0</axialoffset>"
           "<material type='bulk' density='200'>B</material><thickness>0.002</thickness><finpoints>"
           f"<point x='0' y='0'/><point x='0.02' y='0.02'/><point x='0.05' y='{gain}'/></finpoints></freeformfinset>")
    rocket = load(ork(nose("conical", 0, extra=f"<subcomponents>{fin}</subcomponents>") + tube()))
    f = rocket.fins[0]
    assert f.x_root_le == pytest.approx(0.05)
    np.testing.assert_allclose(f.points, [[0, 0], [0.02, 0.02 - (r(0.07) - r(0.05))], [0.05, 0]], atol=1e-12)
    assert f.body_radius == pytest.approx(r(0.075))


def test_self_crossing_freeform_fin_is_refused(ork):
    fin = ("<freeformfinset><name>Bow tie</name><fincount>3</fincount><axialoffset method='bottom'>0</axialoffset>"
           "<material type='bulk' density='200'>B</material><thickness>0.002</thickness><finpoints>"
           "<point x='0' y='0'/><point x='0.05' y='0.03'/><point x='0' y='0.03'/><point x='0.05' y='0'/>"
           "</finpoints></freeformfinset>")
    with pytest.raises(InputError, match="Bow tie'.finpoints: the fin outline crosses itself"):
        load(ork(nose() + tube(children=fin)))


def test_a_bare_tube_forward_gives_no_margin_verdict(ork):
    # Tube, fins, C6 and no nose cone: the flat front's lift (Barrowman's CNα = 2 A/A_ref at x = 0) is in no
    # CP, OpenRocket's neither (SymmetricComponentCalc gives a tube none), so no margin can be assessed.
    inner = ("<innertube><name>MMT</name><axialoffset method='bottom'>0</axialoffset>"
             "<material type='bulk' density='700'>P</material><length>0.07</length><outerradius>0.0095"
             "</outerradius><thickness>0.0005</thickness>"
             + MOUNT.format(overhang=0.005, designation="C6", delay="5.0") + "</innertube>")
    fins = TRAP.format(count=4, roll=0.0, method="bottom", offset=0.0, cant=0.0)
    config = "<motorconfiguration configid='c1' default='true'><stage number='0' active='true'/></motorconfiguration>"
    bare = load(ork(tube(children=inner + fins), rocket_extra=config))
    assert any("flat face" in r and "nose cone" in r for r in bare.incomplete)
    assert analyze(bare).verdict == "incomplete"
    whole = load(ork(nose() + tube(children=inner + fins), name="n.ork", rocket_extra=config))
    assert not whole.incomplete and analyze(whole).verdict != "incomplete"
    # The same rule for a design file (refused) and the model of any input: a pointed start is no flat face.
    from windtunnel.model import open_front
    assert open_front(whole.body) is None and open_front(bare.body) is not None


def test_a_motor_overhanging_its_body_tube_mount_is_held_by_its_centering_rings(ork):
    # case_2324's layout (/tmp/corpus): the body tube itself is the mount, the motor stands 40 mm out of it into a
    # short tail tube and boat tail, and rings with an 18 mm hole hold the 18 mm C6; a 5 mm ring ahead of the
    # motor is a forward stop, not its bore.
    def ring(offset, hole):
        return (f"<centeringring><name>CR</name><axialoffset method='bottom'>{offset}</axialoffset>"
                "<material type='bulk' density='700'>P</material><length>0.003</length><outerradius>auto"
                f"</outerradius><innerradius>{hole}</innerradius></centeringring>")
    mount = MOUNT.format(overhang=0.04, designation="C6", delay="5.0")
    main = tube(children=ring(-0.005, 0.009) + ring(-0.025, 0.009) + ring(-0.04, 0.0025), radius="0.0325",
                length=0.3, mount=mount)
    tail = ("<transition><name>Boat tail</name><material type='bulk' density='500'>P</material><length>0.05"
            "</length><thickness>0.001</thickness><shape>conical</shape><foreradius>0.0325</foreradius>"
            "<aftradius>0.02</aftradius></transition>")
    config = "<motorconfiguration configid='c1' default='true'><stage number='0' active='true'/></motorconfiguration>"
    rocket = load(ork(nose().replace("0.02</aftradius>", "0.0325</aftradius>") + main
                      + tube(name="Tail tube", length=0.02, radius="0.0325") + tail, rocket_extra=config))
    assert rocket.motor.x_aft == pytest.approx(0.4 + 0.04)   # behind 'Tail tube''s fore end, in the boat tail
    assert rocket.motor.bore == pytest.approx(0.018)
    from windtunnel.plausibility.motor_mount import motor_fit
    (fit,) = motor_fit(rocket)
    assert fit.status == "pass", fit.message
    # Without the rings the C6 does sit loose, in the bore of the tube it lies along (not the tail tube).
    bare = load(ork(nose().replace("0.02</aftradius>", "0.0325</aftradius>")
                    + tube(radius="0.0325", length=0.3, mount=mount)
                    + tube(name="Tail tube", length=0.02, radius="0.0325") + tail, name="b.ork", rocket_extra=config))
    (loose,) = motor_fit(bare)
    assert loose.status == "warn" and "'Body'" in loose.message and "reaches forward" not in loose.message


@pytest.mark.parametrize("tag,name", [("stage", "Sustainer"), ("bodytube", "Airframe"), ("podset", "Wing pods")])
def test_an_override_of_subcomponents_rescales_the_pods_inside_it(tmp_path, tag, name):
    """OpenRocket's pods-airframes-and-winglets.ork (two wing pods and a stabiliser pod on the airframe) with its
    stage, or its airframe tube, given 100 g "overriding subcomponents": 100 g is the component with every child
    (OpenRocket MassCalculation.calculateStructure: the children's mass replaced by the override under
    isSubcomponentsOverriddenMass), its pods' included. The pods' noses, tubes and fins were left out: the stage
    weighed 104.1 g. A pod set's own override (it has no mass of its own) is its pods' together: it was not read."""
    import xml.etree.ElementTree as ET

    from test_ork_stored_flights import PODS
    from windtunnel.inputs.ork import container
    root = container.parse(PODS)
    el = next(e for e in root.iter(tag) if e.findtext("name") == name)
    ET.SubElement(el, "overridemass").text = "0.1"
    ET.SubElement(el, "overridesubcomponentsmass").text = "true"
    path = tmp_path / "overridden.ork"
    path.write_text(ET.tostring(root, encoding="unicode"), encoding="utf-8")
    plain, rocket = load(PODS), load(path)
    assert rocket.pods and [p.name for p in rocket.pods] == [p.name for p in plain.pods]
    nose = {"Nose Cone", "Cockpit", "Nose Cone shoulder", "Mass Component"}   # the parts ahead of the airframe

    def covered(r):   # the parts the override covers
        parts = structure_parts(r)
        if tag == "podset":
            return [p for p in parts if p.name.startswith(name)]
        return [p for p in parts if tag == "stage" or p.name not in nose]
    before, after = covered(plain), covered(rocket)
    assert sum(p.mass for p in after) == pytest.approx(0.1, rel=1e-9)
    # A stage or pod set (no mass of its own) scales its parts alike; a tube keeps its parts' and takes the rest
    # itself, as the payload in test_mass_and_cg_overrides: the pods' among them either way.
    scale = 1.0 if tag == "bodytube" else 0.1 / sum(p.mass for p in before)
    pods = ("Wing pods", "Horizontal stab pod")[:1 if tag == "podset" else 2]
    pods_before = [p for p in before if p.name.startswith(pods)]
    pods_after = [p for p in after if p.name.startswith(pods)]
    assert len(pods_after) == len(pods_before) >= 4
    assert [p.mass for p in pods_after] == pytest.approx([p.mass * scale for p in pods_before])
    # the override acts (no <overridecg>) at a stage's or pod set's children's CG, where they were, and at a tube's
    # own CG (OpenRocket 23.09+ MassCalculation.calculateStructure: compCM, children.getCM() if not isMassive())
    cg = next(p.cg for p in structure_parts(plain) if p.name == name) if tag == "bodytube" else \
        sum(p.mass * p.cg for p in before) / sum(p.mass for p in before)
    assert sum(p.mass * p.cg for p in after) / 0.1 == pytest.approx(cg, abs=1e-9)


@pytest.mark.parametrize("inside,origin", [("mass", "given"), ("mass ring", "computed")])
def test_a_pods_inner_parts_are_labelled_by_their_origin(ork, inside, origin):
    """A pod set's inner parts are summed into one mass item; it was "given" whatever they were, so the report
    said "given mass" of a centering ring computed from its material. Its origin is now its parts' (the least sure
    of them): a mass component alone is given, with a ring computed from its density."""
    from windtunnel.present.report_components import ORIGINS, mass_sources
    kids = "<masscomponent><name>Ballast</name><packedlength>0.01</packedlength><mass>0.005</mass></masscomponent>"
    if "ring" in inside:
        kids += ("<centeringring><name>Pod ring</name><material type='bulk' density='700'>P</material>"
                 "<length>0.003</length><innerradius>0.005</innerradius></centeringring>")
    pod = ("<podset><name>Side pod</name><instancecount>2</instancecount><radiusoffset method='relative'>0"
           "</radiusoffset><axialoffset method='bottom'>0</axialoffset><subcomponents>"
           + tube(name="Pod body", length=0.1, radius="0.01", children=kids) + "</subcomponents></podset>")
    rocket = load(ork(nose() + tube(children=pod)))
    (item,) = [m for m in rocket.masses if m.name == "Side pod parts ×2"]
    assert item.origin == origin and mass_sources(rocket)[item.name] == ORIGINS[origin]


def _edited_pods(tmp_path, name: str, **overrides):
    """OpenRocket's pods-airframes-and-winglets.ork with ``overrides`` (tag → text) added to component ``name``."""
    import xml.etree.ElementTree as ET

    from test_ork_stored_flights import PODS
    from windtunnel.inputs.ork import container
    root = container.parse(PODS)
    el = next(e for e in root.iter() if e.findtext("name") == name)
    for tag, text in overrides.items():
        ET.SubElement(el, tag).text = text
    path = tmp_path / "edited.ork"
    path.write_text(ET.tostring(root, encoding="unicode"), encoding="utf-8")
    return load(PODS), load(path)



def test_pods_far_off_the_body_make_the_rocket_incomplete(tmp_path):
    """The wing pods' radial offset ×100 (5 m out: millimetres written as metres) was flown with no word, as if the
    rocket were one airframe: more than 5 body diameters out, no verdict is given (as for fins off the body)."""
    import xml.etree.ElementTree as ET

    from test_ork_stored_flights import PODS
    from windtunnel.inputs.ork import container
    root = container.parse(PODS)
    pods = next(e for e in root.iter() if e.tag == "podset" and e.findtext("name") == "Wing pods")
    pods.find("radiusoffset").text = "5.08"
    path = tmp_path / "far.ork"
    path.write_text(ET.tostring(root, encoding="unicode"), encoding="utf-8")
    rocket = load(path)
    assert ("Wing pods: its pods' axes stand 5104 mm from the rocket's axis, 152 body diameters out (33.7 mm), so far "
            "from the body that the rocket is no longer one airframe (is the offset in another unit?)") in rocket.incomplete
    assert analyze(rocket).verdict == "incomplete"
    assert not any("body diameters out" in r for r in load(PODS).incomplete)


# The pods' nose and tail have solid shoulders (thickness = radius): density, radius, length from the file
@pytest.mark.parametrize("name,cg,shoulder", [("Pod body", 0.01, (0, 0, 0)), ("Pod body", None, (0, 0, 0)),
                                              ("Pod nose", None, (1050, 0.0065405, 0.00635)),
                                              ("Pod tail", None, (112, 0.0065405, 0.010414))])
def test_a_mass_override_of_a_pods_own_body_is_applied_in_each_pod(tmp_path, name, cg, shoulder):
    """A wing pod's body tube (with a CG 10 mm aft of its front, or none), nose or tail given 20 g: the override is that
    component's in each of the two pods (OpenRocket MassCalculation.calculateStructure runs a pod set's children
    once per instance, each with its own override), so the rocket weighs the plain one's computed parts with the
    two pods' component (a nose with its shoulder, ρπr²L) replaced by 2 × 20 g. It was ignored: the computed mass
    was kept."""
    extra = {"overridemass": "0.02"} | ({} if cg is None else {"overridecg": str(cg)})
    plain, rocket = _edited_pods(tmp_path, name, **extra)
    label = f"Wing pods: {name}"
    (old,) = [p for p in structure_parts(plain) if p.name == label]
    (new,) = [p for p in structure_parts(rocket) if p.name == label]
    (pod,) = [p for p in plain.pods if p.name == "Wing pods"]
    assert pod.count == 2 and old.mass != pytest.approx(0.04)
    density, radius, length = shoulder
    shoulders = 2 * density * math.pi * radius**2 * length
    total = sum(p.mass for p in structure_parts(plain)) - old.mass - shoulders + 2 * 0.02   # the hand sum
    assert sum(p.mass for p in structure_parts(rocket)) == pytest.approx(total, rel=1e-9)
    assert new.mass == pytest.approx(2 * 0.02 * old.mass / (old.mass + shoulders))   # a nose, its shoulder alike
    fore = next(s.x0 for s in pod.body if s.name == name)
    assert new.cg == pytest.approx(old.cg if cg is None else fore + cg)   # a CG override from its own front


# OpenRocket's own unit test of a stage's overrides (MassCalculatorTest.testStageOverride, OpenRocket 23.09+): two
# tubes of 1 kg (0–1 m) and 2 kg (1–3 m) in a stage, the stage's overrides → the rocket's mass (kg) and CG (m).
STAGE_OVERRIDES = [
    ({}, 3.0, 1.5),
    ({"overridemass": "1"}, 4.0, 1.5),   # added to its parts, at their CG: an assembly has no mass of its own
    ({"overridemass": "1", "overridesubcomponentsmass": "true"}, 1.0, 1.5),
    ({"overridemass": "1", "overridesubcomponentsmass": "true", "overridecg": "1"}, 1.0, 1.0),
    ({"overridemass": "1", "overridesubcomponentsmass": "true", "overridecg": "1",
      "overridesubcomponentscg": "true"}, 1.0, 1.0),
    ({"overridemass": "1", "overridecg": "1", "overridesubcomponentscg": "true"}, 4.0, 1.0),
    ({"overridemass": "1", "overridecg": "1"}, 4.0, 1.375),
]


@pytest.mark.parametrize("overrides,mass,cg", STAGE_OVERRIDES)
def test_a_stages_overrides_as_openrockets_own_test_has_them(ork, overrides, mass, cg):
    """A stage's mass override without "override subcomponents" was ignored without a word: OpenRocket adds it
    at the stage's parts' CG (or its CG override), and the file's reader now does the same and says so."""
    def own(m):
        return f"<overridemass>{m}</overridemass>"
    tubes = (tube(name="Tube 1", length=1.0).replace("</bodytube>", own(1.0) + "</bodytube>")
             + tube(name="Tube 2", length=2.0).replace("</bodytube>", own(2.0) + "</bodytube>"))
    given = "".join(f"<{tag}>{text}</{tag}>" for tag, text in overrides.items())
    rocket = load(ork("", stages=f"<stage><name>Booster</name>{given}<subcomponents>{tubes}</subcomponents></stage>"))
    total = mass_mod.combine(structure_parts(rocket))
    assert (total.mass, total.cg) == pytest.approx((mass, cg), abs=1e-9)
    added = "overridemass" in overrides and "overridesubcomponentsmass" not in overrides
    assert any(w.startswith("Booster: its mass override 1000 g") and "is added" in w
               for w in rocket.warnings) == added


def test_a_pod_sets_own_mass_override_adds_to_its_pods(tmp_path):
    """The wing pod set (two pods) given 10 g not covering its subcomponents: 10 g more on the rocket, at the pods'
    CG (OpenRocket: a ComponentAssembly's override at children.getCM()), said by name; a CG override alone moves
    nothing (an assembly's own mass is zero) unless it covers its subcomponents, which then move to it."""
    plain, rocket = _edited_pods(tmp_path, "Wing pods", overridemass="0.01")
    before, after = (mass_mod.combine(structure_parts(r)) for r in (plain, rocket))
    pods = mass_mod.combine([p for p in structure_parts(plain) if p.name.startswith("Wing pods")])
    assert after.mass == pytest.approx(before.mass + 0.01, rel=1e-12)
    assert after.cg == pytest.approx((before.mass * before.cg + 0.01 * pods.cg) / after.mass, rel=1e-12)
    assert any(w.startswith("Wing pods: its mass override 10 g") for w in rocket.warnings)
    _, moved = _edited_pods(tmp_path, "Wing pods", overridecg="0.0")
    assert mass_mod.combine(structure_parts(moved)).cg == pytest.approx(before.cg, rel=1e-12)
    _, moved = _edited_pods(tmp_path, "Wing pods", overridecg="0.0", overridesubcomponentscg="true")
    fore = min(s.x0 for p in plain.pods if p.name == "Wing pods" for s in p.body)
    moved_pods = mass_mod.combine([p for p in structure_parts(moved) if p.name.startswith("Wing pods")])
    assert moved_pods.mass == pytest.approx(pods.mass) and moved_pods.cg == pytest.approx(fore)


@pytest.mark.parametrize("overrides,mass,cg", STAGE_OVERRIDES)
def test_the_rockets_own_overrides_are_a_stages(ork, overrides, mass, cg):
    """The <rocket> element's overrides were ignored with a warning. OpenRocket's Rocket is a ComponentAssembly, as a
    stage is, and active in every configuration (stage number −1, FlightConfiguration.isStageActive):
    MassCalculation.calculateStructure gives it a stage's rule, its CG override from its top (the nose tip here,
    the stage's top too), so testStageOverride's numbers hold for the same tubes' rocket."""
    tubes = "".join(tube(name=f"Tube {k}", length=float(k)).replace("</bodytube>", f"<overridemass>{k}</overridemass>"
                                                                   "</bodytube>") for k in (1, 2))
    given = "".join(f"<{tag}>{text}</{tag}>" for tag, text in overrides.items())
    rocket = load(ork(tubes, rocket_extra=given))
    total = mass_mod.combine(structure_parts(rocket))
    assert (total.mass, total.cg) == pytest.approx((mass, cg), abs=1e-9)
    assert not any("rocket-level" in w for w in rocket.warnings) and not rocket.mass_only
    added = "overridemass" in overrides and "overridesubcomponentsmass" not in overrides
    assert any(w.startswith("Test rocket: its mass override 1000 g") and "is added" in w
               for w in rocket.warnings) == added


def _rocket_edited(tmp_path, path, **overrides):
    """The .ork at ``path`` with ``overrides`` (tag → text) on its <rocket> element."""
    import xml.etree.ElementTree as ET

    from windtunnel.inputs.ork import container
    root = container.parse(path)
    for tag, text in overrides.items():
        ET.SubElement(root.find("rocket"), tag).text = text
    out = tmp_path / "edited.ork"
    out.write_text(ET.tostring(root, encoding="unicode"), encoding="utf-8")
    return out


REFERENCE = Path(__file__).parent / "data" / "ork"


@pytest.mark.parametrize("overrides", [{"overridemass": "0.1"},
                                       {"overridemass": "0.1", "overridesubcomponentsmass": "true"},
                                       {"overridemass": "0.1", "overridecg": "0.2"}])
def test_a_reference_rockets_own_mass_override_by_hand(tmp_path, overrides):
    """OpenRocket's simple model rocket (one stage) with its Rocket given 100 g: added to its parts at their CG
    (or at 200 mm from the nose tip), or with its subcomponents all of its structure, at their CG; the motor is not
    structure (calculateStructure; its motors come from calculateMotors), so it is added after."""
    plain = load(REFERENCE / "a-simple-model-rocket.ork")
    rocket = load(_rocket_edited(tmp_path, REFERENCE / "a-simple-model-rocket.ork", **overrides))
    before, after = (mass_mod.combine(structure_parts(r)) for r in (plain, rocket))
    whole = "overridesubcomponentsmass" in overrides
    at = float(overrides.get("overridecg", before.cg))
    hand = 0.1 if whole else before.mass + 0.1
    assert after.mass == pytest.approx(hand, rel=1e-12)
    assert after.cg == pytest.approx(before.cg if whole else (before.mass * before.cg + 0.1 * at) / hand, rel=1e-12)
    motor = rocket.motor.motor.total_mass
    assert analyze(rocket).launch.mass == pytest.approx(hand + motor, rel=1e-9)


def test_a_rockets_own_cg_override_alone_moves_nothing_and_is_said(tmp_path):
    # calculateStructure: an assembly's own mass is zero, so a CG for it moves nothing unless its children follow.
    plain = load(REFERENCE / "a-simple-model-rocket.ork")
    rocket = load(_rocket_edited(tmp_path, REFERENCE / "a-simple-model-rocket.ork", overridecg="0.1"))
    assert mass_mod.combine(structure_parts(rocket)) == mass_mod.combine(structure_parts(plain))
    assert any("its CG override (100 mm from its fore end) moves nothing" in w for w in rocket.warnings)
    moved = load(_rocket_edited(tmp_path, REFERENCE / "a-simple-model-rocket.ork", overridecg="0.1",
                                overridesubcomponentscg="true"))
    assert mass_mod.combine(structure_parts(moved)).cg == pytest.approx(0.1)


def test_a_two_stage_rockets_own_override_is_the_stacks_and_its_upper_stage_weight_unknown(tmp_path, run_cli):
    """The two-stage reference's Rocket given 3 kg for all its subcomponents, at 1 m from the nose tip: the full stack's
    structure is 3 kg there, with the sustainer's motor (unlit, a fixed mass, not structure) beside it. OpenRocket
    gives the stages left after separation the same whole rocket's override; what they weigh is not in the file, so
    the sustainer alone and the spent booster are incomplete (their mass missing), not given the stack's 3 kg."""
    from windtunnel.inputs.ork.load import stack
    path = _rocket_edited(tmp_path, REFERENCE / "two-stage-high-power-rocket.ork", overridemass="3",
                          overridesubcomponentsmass="true", overridecg="1", overridesubcomponentscg="true")
    full = load(path)
    motor = [m for m in full.masses if m.name.startswith("motor ")]
    airframe = mass_mod.combine([p for p in structure_parts(full) if not p.name.startswith("motor ")])
    assert len(motor) == 1 and (airframe.mass, airframe.cg) == pytest.approx((3.0, 1.0), rel=1e-12)
    assert not full.incomplete
    phases, parts, _ = stack(path)
    for alone in (phases[1], parts[0], load(path, stage=1)):
        assert any("mass/CG override is the whole rocket's, not these stages'" in r for r in alone.incomplete)
        assert alone.mass_only == alone.incomplete and analyze(alone).verdict == "incomplete"
    # a design file's [[stage]] weighs its parts: written so, the override would be lost without a word
    code, _, err = run_cli("export", path, "-o", tmp_path / "out.toml")
    assert code == 2 and "Sustainer: not writable in a design file" in err and not (tmp_path / "out.toml").exists()


def test_an_upper_stage_of_unknown_mass_gets_no_margin_and_no_flight(tmp_path, run_cli):
    """The same file: the sustainer alone weighs what the file does not say, so its configuration's margin is not
    judged (it had passed at 1.70 cal on its parts' own masses) and nothing of it is flown; analyze is then
    incomplete, not a go, and fly refuses the staged flight in one line."""
    import json
    path = _rocket_edited(tmp_path, REFERENCE / "two-stage-high-power-rocket.ork", overridemass="3",
                          overridesubcomponentsmass="true", overridecg="1", overridesubcomponentscg="true")
    code, out, _ = run_cli("analyze", path, "--json")
    result = json.loads(out)
    stage = next(c for c in result["checks"] if c["name"] == "margin_stage_1")
    assert code == 0 and stage["status"] == "info" and stage["value"] is None and "not assessed" in stage["message"]
    assert result["ready"] == "incomplete" and result["verdict"] == "incomplete"
    code, out, _ = run_cli("analyze", path)
    assert "ready: INCOMPLETE — for the reason above" in out   # the verdict's why, not a count of warnings
    # nor is the stack's own flight (the booster's charge, the sustainer unlit) judged as its recovery
    recovery = [c for c in result["checks"] if c["name"] in ("descent_rate", "deployment_speed", "ejection_delay")]
    said = next(c for c in result["checks"] if c["name"] == "recovery")
    assert not recovery and said["status"] == "info" and "staged flight is not flown" in said["message"]
    for args in (("fly", path), ("dispersion", path, "-n", "2")):   # refused alike
        code, _, err = run_cli(*args)
        assert code == 2 and "cannot be flown on its own: its mass is not known" in err and "Traceback" not in err
        assert len(err.splitlines()) == 1
