"""CN and CP from 0° to 90° (aero/alpha.py) against its limits, hand calculations and closed forms."""
import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import trapezoid   # numpy's own is numpy 2's; the floor is numpy 1.26

import windtunnel
from windtunnel.aero.alpha import Coefficients, alpha_model, cp_vs_alpha, crossflow_eta
from windtunnel.aero.lateral import lateral_area
from windtunnel.inputs.design import from_dict

from conftest import EXAMPLES

LN, LB, R = 0.1, 0.3, 0.02          # cone nose, body tube, radius (m)
EXAMPLE_FILES = sorted(EXAMPLES.glob("*.toml"))
FINNED_STABLE = [p for p in EXAMPLE_FILES if p.stem != "unstable"]


def body_alone():
    return from_dict({"component": [
        {"kind": "nose", "shape": "conical", "length": LN, "diameter": 2 * R, "density": 1000},
        {"kind": "body", "length": LB, "diameter": 2 * R, "thickness": 0.001, "density": 1000}]})


def finned(count=4, chord=0.05, span=0.04, sweep=0.0, tip=None, thickness=0.002):
    rocket = from_dict({
        "component": [{"kind": "nose", "shape": "conical", "length": LN, "diameter": 2 * R, "density": 1000},
                      {"kind": "body", "length": LB, "diameter": 2 * R, "thickness": 0.001, "density": 1000}],
        "fins": [{"kind": "trapezoidal", "count": count, "root_chord": chord, "tip_chord": tip or chord,
                  "span": span, "sweep": sweep, "thickness": max(thickness, 1e-3), "density": 200}]})
    if thickness < 1e-3:   # a zero-thickness plate, for the exact shadow hand calculations
        rocket = dataclasses.replace(rocket, fins=(dataclasses.replace(rocket.fins[0], thickness=thickness),))
    return rocket


def side_pods():
    """Two pods beside the body of ``finned``'s and ``body_alone``'s rockets."""
    return from_dict({"component": [{"kind": "nose", "length": LN, "diameter": 2 * R, "density": 1000},
                                    {"kind": "body", "length": LB, "diameter": 2 * R, "thickness": 0.001,
                                     "density": 1000}],
                      "pod": [{"name": "side", "count": 2, "offset": 0.035, "position": 0.3,
                               "component": [{"kind": "body", "length": 0.1, "diameter": 0.02,
                                              "thickness": 0.001, "density": 700}]}]}).pods


def rockets():
    return [windtunnel.load(p) for p in EXAMPLE_FILES] + [body_alone(), finned(3), finned(4), finned(6)]


# --- α → 0: Barrowman exactly ------------------------------------------------------------------------

@pytest.mark.parametrize("rocket", rockets(), ids=lambda r: r.name or "design")
def test_zero_alpha_is_barrowman_exactly(rocket):
    a = windtunnel.analyze(rocket)
    model = alpha_model(rocket, a.mach)
    assert model.cn_alpha == pytest.approx(a.aero.cn_alpha, rel=1e-12)
    if math.isfinite(a.aero.cp):
        assert model.cp0 == pytest.approx(a.aero.cp, rel=1e-12)
        assert float(model.cp(np.array([0.0]))[0]) == pytest.approx(a.aero.cp, rel=1e-12)
        # The curves themselves tend to it: slope and CP at a microradian.
        eps = 1e-6
        assert float(model.cn(np.array([eps]))[0]) / eps == pytest.approx(a.aero.cn_alpha, rel=1e-5)
        assert float(model.cp(np.array([eps]))[0]) == pytest.approx(a.aero.cp, abs=1e-5 * rocket.length)


# --- 90°: crossflow only -----------------------------------------------------------------------------

def test_body_alone_at_90_degrees_acts_at_its_planform_centroid():
    """Side view: cone a triangle R·L_n with centroid 2L_n/3, tube a rectangle 2R·L_b centred;
    CN90 = η·C_dc·A_plan/A_ref (Jorgensen's potential term vanishes at 90°)."""
    rocket = body_alone()
    a_tri, a_rect = R * LN, 2 * R * LB
    centroid = (a_tri * 2 * LN / 3 + a_rect * (LN + LB / 2)) / (a_tri + a_rect)
    for coeffs in (Coefficients(), Coefficients(cdc=0.9, eta=0.5), Coefficients(cdc=2.0, eta=1.0)):
        model = alpha_model(rocket, coefficients=coeffs)
        cn, cp = model.cn_and_cp(np.array([math.pi / 2]))
        assert cp[0] == pytest.approx(centroid, rel=1e-9)
        eta = coeffs.eta if coeffs.eta is not None else crossflow_eta(rocket.length / (2 * R))
        assert cn[0] == pytest.approx(eta * coeffs.cdc * (a_tri + a_rect) / (math.pi * R * R), rel=1e-9)


def test_body_alone_follows_jorgensen_written_out():
    """CN = sin2α cos(α/2) + η C_dc (A_p/A_ref) sin²α with the first term at the cone's 2L_n/3 (Jorgensen 1977)."""
    rocket = body_alone()
    model = alpha_model(rocket, coefficients=Coefficients(cdc=1.2, eta=0.7))
    a = np.radians(np.arange(1, 91, 7.0))
    a_ref, a_p = math.pi * R * R, R * LN + 2 * R * LB
    x_p = (R * LN * 2 * LN / 3 + 2 * R * LB * (LN + LB / 2)) / a_p
    pot = np.sin(2 * a) * np.cos(a / 2)
    cross = 0.7 * 1.2 * a_p / a_ref * np.sin(a) ** 2
    cn, cp = model.cn_and_cp(a)
    np.testing.assert_allclose(cn, pot + cross, rtol=1e-9)
    np.testing.assert_allclose(cp, (pot * 2 * LN / 3 + cross * x_p) / (pot + cross), rtol=1e-9)


@pytest.mark.parametrize("rocket", rockets(), ids=lambda r: r.name or "design")
def test_equal_weights_put_the_90_degree_cp_at_the_centre_of_lateral_area(rocket):
    """η·C_dc = C_N90: the 90° CP is the side outline's centroid, with the fins at the lateral-area roll."""
    lat = lateral_area(rocket)
    model = alpha_model(rocket, coefficients=Coefficients(cdc=1.2, eta=1.0, fin_cn90=1.2))
    assert model.roll == lat.roll_angle
    assert float(model.cp(np.array([math.pi / 2]))[0]) == pytest.approx(lat.centroid, abs=1e-6 * rocket.length)


@pytest.mark.parametrize("rocket", rockets(), ids=lambda r: r.name or "design")
def test_default_weights_move_the_90_degree_cp_by_what_they_imply(rocket):
    """Body weight w_b = η·C_dc, fin weight w_f = C_N90 on the outline split into body (A_b, x_b) and fin
    shadow (A_f, x_f): x_W = (w_b A_b x_b + w_f A_f x_f)/(w_b A_b + w_f A_f), and
    x_W − x_L = (x_f − x_b)(w_f A_f/(w_b A_b + w_f A_f) − A_f/(A_b + A_f))."""
    lat = lateral_area(rocket)
    model = alpha_model(rocket)
    w_b, w_f = model.eta * model.coefficients.cdc, model.coefficients.fin_cn90
    x, r = rocket.profile()
    a_b = float(trapezoid(2 * r, x))
    x_b = float(trapezoid(2 * r * x, x)) / a_b
    a_f = lat.area - a_b
    cp90 = float(model.cp(np.array([math.pi / 2]))[0])
    if a_f < 1e-9 * a_b:
        assert cp90 == pytest.approx(x_b, abs=1e-4 * rocket.length)
        return
    x_f = (lat.area * lat.centroid - a_b * x_b) / a_f
    x_w = (w_b * a_b * x_b + w_f * a_f * x_f) / (w_b * a_b + w_f * a_f)
    assert cp90 == pytest.approx(x_w, abs=2e-4 * rocket.length)
    implied = (x_f - x_b) * (w_f * a_f / (w_b * a_b + w_f * a_f) - a_f / (a_b + a_f))
    assert cp90 - lat.centroid == pytest.approx(implied, abs=2e-4 * rocket.length)


def test_fin_orientation_counts_three_fins_are_not_four():
    """Zero-thickness rectangular fins, chord c, span s on radius R, roll 0 (first fin in the view plane):
    4 fins: two in the view plane show c·s each, two edge-on show nothing → shadow 2cs.
    3 fins: one shows c·s; the two at ±120° project onto the same strip, from 0.5R to 0.5(R + s), of which
    only the part beyond the body (|z| > R) adds: c·(0.5(R + s) − R)."""
    c, s = 0.05, 0.06
    a_ref = math.pi * R * R
    cn90 = {}
    for n, shadow in ((4, 2 * c * s), (3, c * s + c * (0.5 * (R + s) - R))):
        model = alpha_model(finned(n, chord=c, span=s, thickness=0.0), coefficients=Coefficients(roll=0.0))
        fin = next(t for t in model.terms if t.term == "fin")
        assert fin.cn90 == pytest.approx(1.2 * shadow / a_ref, rel=1e-6)
        assert float(fin.cn(np.array([math.pi / 2]))[0]) == pytest.approx(fin.cn90, rel=1e-12)
        cn90[n] = fin.cn90
    assert cn90[3] != pytest.approx(0.75 * cn90[4], rel=0.05)      # not simply 3/4 of four fins
    # Yet at small α Barrowman's N/2 rule holds for both: 3 fins have 3/4 of the lift slope of 4.
    slope = {n: next(t for t in alpha_model(finned(n)).terms if t.term == "fin").cn_alpha for n in (3, 4)}
    assert slope[3] == pytest.approx(0.75 * slope[4], rel=1e-12)


def test_fin_term_limits():
    """Fin CN: Barrowman slope at 0, C_N90 on the shadow at 90°, monotonic between; CP from the MAC quarter
    chord (α = 0) to the shadow centroid (90°), which for an unswept rectangle is mid-chord."""
    rocket = finned(4, chord=0.05, span=0.04, thickness=0.0)
    model = alpha_model(rocket, coefficients=Coefficients(roll=0.0))
    fin = next(t for t in model.terms if t.term == "fin")
    root_le = rocket.fins[0].x_root_le
    assert fin.x0 == pytest.approx(root_le + 0.25 * 0.05, rel=1e-9)
    assert fin.x90 == pytest.approx(root_le + 0.5 * 0.05, rel=1e-6)
    a = np.radians(np.linspace(0, 90, 181))
    cn = fin.cn(a)
    assert np.all(np.diff(cn) > 0)
    assert cn[1] / a[1] == pytest.approx(fin.cn_alpha, rel=1e-3)
    assert fin.cp(a)[0] == fin.x0 and fin.cp(a)[-1] == pytest.approx(fin.x90)


@pytest.mark.parametrize("path", FINNED_STABLE, ids=lambda p: p.stem)
def test_finned_rockets_high_alpha_cp_is_ahead_of_low_alpha_cp(path):
    """Memo: 'The high-angle-of-attack C.P. is generally ahead of the low-angle-of-attack C.P.'"""
    model = alpha_model(windtunnel.load(path))
    cp = model.cp(np.radians([0.0, 15.0, 90.0]))
    assert cp[2] < cp[1] < cp[0]


def test_coefficients_are_options_and_are_checked():
    rocket = body_alone()
    base = alpha_model(rocket, coefficients=Coefficients(cdc=1.0, eta=0.6))
    double = alpha_model(rocket, coefficients=Coefficients(cdc=2.0, eta=0.6))
    ninety = np.array([math.pi / 2])
    assert double.cn(ninety)[0] == pytest.approx(2 * base.cn(ninety)[0], rel=1e-12)
    with pytest.raises(ValueError):
        alpha_model(rocket, coefficients=Coefficients(cdc=-1.0))
    # Jorgensen 1977 fig. 3 at fineness ratios between the table's points (AeroSandbox's digitisation of the
    # figure, studies/JorgensenEtaFitting): η rises from 0.59 at l/d 2.8 to 0.81 at 38.
    for fineness, eta in ((2.82, 0.589), (7.54, 0.658), (10.51, 0.687), (13.59, 0.714), (22.18, 0.763),
                          (30.45, 0.793), (38.01, 0.813)):
        assert crossflow_eta(fineness) == pytest.approx(eta, abs=0.005)


def test_curve_is_finite_and_terms_add_up():
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    curve = cp_vs_alpha(alpha_model(rocket), np.radians(np.arange(0, 91)))
    assert np.all(np.isfinite(curve.cp)) and np.all(curve.cn[1:] > 0)
    total = sum(curve.term_cn.values())
    np.testing.assert_allclose(total, curve.cn, rtol=1e-12)
    moment = sum(curve.term_cn[k] * curve.term_cp[k] for k in curve.term_cn)
    np.testing.assert_allclose(moment[1:] / curve.cn[1:], curve.cp[1:], rtol=1e-12)
    assert set(curve.to_dict()) == {"alpha_deg", "cn", "cp", "terms"}


# --- analyze(): the extras -----------------------------------------------------------------------------

def test_analyze_carries_the_high_alpha_cp_and_the_cp_at_a_given_alpha():
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    plain = windtunnel.analyze(rocket)
    model = alpha_model(rocket)
    assert plain.to_dict()["cp_high_alpha"] == pytest.approx(float(model.cp(np.array([math.pi / 2]))[0]))
    assert "cp_at_alpha" not in plain.to_dict()
    asked = windtunnel.analyze(rocket, alpha=15.0).to_dict()
    assert asked["cp"] == plain.aero.cp                     # cp stays Barrowman's
    cn, cp = model.cn_and_cp(np.radians([15.0]))
    assert asked["cp_at_alpha"] == {"alpha_deg": 15.0, "cp": pytest.approx(cp[0]), "cn": pytest.approx(cn[0])}
    at_zero = windtunnel.analyze(rocket, alpha=0.0).to_dict()["cp_at_alpha"]
    assert at_zero["cp"] == pytest.approx(plain.aero.cp, rel=1e-12) and at_zero["cn"] == 0.0


def test_analyze_cli_alpha_option(run_cli):
    import json

    code, out, _ = run_cli("analyze", EXAMPLES / "alpha.toml", "--json", "--alpha", "15")
    assert code == 0
    data = json.loads(out)
    assert data["cp_at_alpha"]["alpha_deg"] == 15.0
    assert data["cp_high_alpha"] < data["cp_at_alpha"]["cp"] < data["cp"]
    code, out, _ = run_cli("analyze", EXAMPLES / "alpha.toml", "--alpha", "15")
    assert code == 0 and "CP at 15°" in out and "CP at 90° (high α)" in out


# --- issue 13: the fins' own terms at OpenRocket's α ---------------------------------------------------------

def test_fin_cp_stays_at_the_quarter_chord_until_joessels_law_passes_it():
    """Unswept rectangle: MAC = chord. Joessel x/c = 0.2 + 0.3 sin α is forward of c/4 below α = asin(1/6)
    (attached flow keeps c/4, Barrowman), 0.35 c at 30°, c/2 at 90°."""
    c = 0.05
    rocket = finned(4, chord=c, span=0.04, thickness=0.0)
    fin = next(t for t in alpha_model(rocket, coefficients=Coefficients(roll=0.0)).terms if t.term == "fin")
    le = rocket.fins[0].x_root_le
    for deg in (2.0, 5.0, 9.5):
        assert float(fin.cp(math.radians(deg))) == pytest.approx(le + 0.25 * c, rel=1e-12)
    for deg in (30.0, 60.0, 90.0):
        joessel = 0.2 + 0.3 * math.sin(math.radians(deg))
        assert float(fin.cp(math.radians(deg))) == pytest.approx(le + joessel * c, rel=1e-6)


def test_a_fin_the_body_hides_at_90_degrees_still_lifts_at_small_alpha():
    """The pods file's tail pod stabiliser sits in the body's side shadow (its C_N90 is a few % of a plate
    on its planform), yet at 5° it keeps Barrowman's lift within the sin²α shading (not 1/3 of it)."""
    from windtunnel.aero.alpha import shadow_roll
    from windtunnel.aero.barrowman import barrowman
    rocket = windtunnel.load(Path(__file__).parent / "data" / "ork" / "pods-airframes-and-winglets.ork")
    model = alpha_model(rocket, 0.05, Coefficients(roll=shadow_roll(0.0)), aero=barrowman(rocket, 0.05, roll=0.0))
    tail = next(t for t in model.terms if t.name.startswith("Horizontal stab pod") and t.term == "fin")
    assert tail.cn90 < 0.1 * tail.plate and tail.cn_alpha > 1
    a = math.radians(5.0)
    assert float(tail.cn(a)) == pytest.approx(tail.cn_alpha * math.sin(a), rel=0.02)
    assert float(tail.cn(math.pi / 2)) == pytest.approx(tail.cn90, rel=1e-12)


def test_fin_shadow_leaves_the_pods_to_their_own_terms():
    """Two pods beside the fins change neither the fin set's 90° shadow nor its centroid, at any roll."""
    pods = side_pods()
    plain = finned(4)
    with_pods = dataclasses.replace(plain, pods=pods)
    for roll in (0.0, 0.4, math.pi / 4):
        fin_a, fin_b = (next(t for t in alpha_model(r, coefficients=Coefficients(roll=roll)).terms
                             if t.term == "fin") for r in (plain, with_pods))
        assert fin_b.cn90 == pytest.approx(fin_a.cn90, rel=1e-9) and fin_b.x90 == pytest.approx(fin_a.x90, rel=1e-9)


def test_shadow_roll_looks_along_the_crossflow_of_the_flight_roll():
    """Two zero-thickness fins (span along the first fin's roll 0): at Barrowman's roll 0 they lie in the pitch
    plane, give no lift and are edge-on to that crossflow (no shadow); at roll 90° they lift fully and the
    crossflow sees both planforms flat, c·s each."""
    from windtunnel.aero.alpha import shadow_roll
    from windtunnel.aero.barrowman import barrowman
    c, s = 0.05, 0.06
    rocket = finned(2, chord=c, span=s, thickness=0.0)
    fin = {}
    for roll in (0.0, math.pi / 2):
        model = alpha_model(rocket, coefficients=Coefficients(roll=shadow_roll(roll)),
                            aero=barrowman(rocket, 0.3, roll=roll))
        fin[roll] = next(t for t in model.terms if t.term == "fin")
    assert fin[0.0].cn_alpha == pytest.approx(0.0, abs=1e-12) and fin[0.0].cn90 == pytest.approx(0.0, abs=1e-9)
    assert fin[math.pi / 2].cn_alpha > 1
    assert fin[math.pi / 2].cn90 == pytest.approx(1.2 * 2 * c * s / (math.pi * R * R), rel=1e-6)


def test_a_shared_grid_gives_what_a_fresh_array_gives_exactly():
    """The envelope's shared grids (their angles worked out once, the body terms' sums kept by value) give every
    model the CN and CP a fresh array of the same angles gives, bit for bit: models that share their body and
    differ in their fins (one after another, the second finding the first's body sums), pods after the fins, a
    body alone, and a grid that reaches past 90° (reversed flow)."""
    from windtunnel.aero.alpha import Angles
    from windtunnel.envelope import _angles

    pods = side_pods()
    models = [alpha_model(r) for r in (finned(3, span=0.03), finned(3, span=0.05), finned(4, span=0.04),
                                       dataclasses.replace(finned(4), pods=pods), body_alone())]
    beyond = Angles(np.radians(np.linspace(0.0, 150.0, 31)), shared=True)
    for grid in (_angles((0,)), _angles((1,)), _angles((26, 54)), beyond):
        for model in models:
            cn, cp = model.cn_and_cp(grid)
            fresh_cn, fresh_cp = model.cn_and_cp(np.array(grid.a))
            assert np.array_equal(cn, fresh_cn) and np.array_equal(cp, fresh_cp, equal_nan=True)


def test_the_projected_planform_kept_by_count_and_roll_is_the_fins_own():
    """Σ |cos ψ| kept by the fins' count and own roll: another fin set of those (another outline) gets its own
    angles' sum, as worked out afresh."""
    from windtunnel.aero.alpha import _projected_planform
    from windtunnel.geometry import fin_planform

    for fins in (finned(3).fins[0], finned(3, span=0.07).fins[0], finned(4).fins[0],
                 dataclasses.replace(finned(4).fins[0], roll=0.3)):
        for roll in (0.0, 0.25, math.pi / 4):
            expected = fin_planform(fins).area * float(np.sum(np.abs(np.cos(fins.fin_angles(roll)))))
            assert _projected_planform(fins, [roll]) == [expected]


@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=lambda p: p.stem)
def test_the_kept_model_at_another_mach_is_the_model_built_there(path):
    """``at_mach`` of a kept model takes its Mach-free terms over (the body's, the crossflow's, the fins' shadows
    and plates) and Barrowman's fin slopes and CPs at the new Mach: every term, and its Barrowman, is the model
    built afresh at that Mach, to the last bit; a rocket with tube fins or pods is built afresh as before."""
    from windtunnel.aero.alpha import at_mach, kept_model
    from windtunnel.aero.barrowman import barrowman
    rocket, twin = windtunnel.load(path), windtunnel.load(path)
    tubes = dataclasses.replace(rocket, tube_fins=(), pods=side_pods())   # pods: built afresh
    for r, other in ((rocket, twin), (tubes, dataclasses.replace(twin, tube_fins=(), pods=tubes.pods))):
        model = kept_model(r, 0.3, barrowman(r, 0.3), lateral_area(r))
        for mach in (0.05, 0.6, 0.95, 1.3, 2.2):
            moved, fresh = at_mach(model, r, mach), alpha_model(other, mach, lateral=lateral_area(other))
            assert moved.terms == fresh.terms and moved.barrowman == fresh.barrowman
            assert (moved.mach, moved.eta, moved.roll, moved.reference_area) == \
                (fresh.mach, fresh.eta, fresh.roll, fresh.reference_area)
            assert moved is r.kept[("alpha model", mach)]   # kept where kept_model finds it
