"""Fin CNα and CP through the transonic and supersonic range, against the formulas written out here.

The reference numbers are evaluated in this file from the published formulas (Niskanen, OpenRocket technical
documentation §3.2.2, for the subsonic slope, the blends and the CP; Barrowman 1967 §3.1.4, Busemann strip theory
on both faces with the tip Mach-cone load at half, for the supersonic slope), for a trapezoidal fin set given by
its root chord, tip chord, span and sweep, the tip cone's area as the triangle it is for this fin, and the
transonic interpolants are found by solving their linear conditions with numpy (the implementation uses closed
forms and clips the outline): two independent paths to the same numbers.
"""
import math

import numpy as np
import pytest

import windtunnel
from windtunnel import analyze
from windtunnel.aero.barrowman import barrowman
from windtunnel.aero.mach_sweep import mach_sweep
from windtunnel.inputs.design import from_dict

D, CR, CT, S, XR, N = 0.054, 0.12, 0.05, 0.06, 0.06, 4   # 54 mm body, 4 swept trapezoidal fins
NOSE, BODY = 0.27, 0.9


def rocket():
    return from_dict({
        "name": "trapezoid", "units": {"length": "m", "mass": "g"},
        "component": [
            {"kind": "nose", "shape": "ogive", "length": NOSE, "diameter": D, "material": "balsa"},
            {"kind": "body", "length": BODY, "diameter": D, "thickness": 0.0015, "material": "cardboard"},
        ],
        "fins": [{"count": N, "root_chord": CR, "tip_chord": CT, "span": S, "sweep": XR, "thickness": 0.003,
                  "material": "balsa"}],
    })


# --- the reference, from the formulas alone -----------------------------------------------------------
A_REF = math.pi * D * D / 4
AREA = S * (CR + CT) / 2
COS_MID = S / math.hypot(S, XR + CT / 2 - CR / 2)          # mid-chord sweep of a trapezoid
AR = 2 * S * S / AREA                                        # OpenRocket's aspect ratio (of the fin pair)
MAC = 2 / 3 * (CR + CT - CR * CT / (CR + CT))               # trapezoid mean aerodynamic chord
MAC_LE = XR * (CR + 2 * CT) / (3 * (CR + CT))               # its leading edge aft of the root LE
KFB = 1 + (D / 2) / (S + D / 2)                              # Barrowman 1967 eq. 3-101
X_ROOT = NOSE + BODY - CR


def ref_tip_cone_area(beta):
    """The fin aft of the Mach line x = XR + β (S − y) from its tip's leading edge: a triangle on the tip chord, its
    apex where the line meets the trailing edge x = CR + (XR + CT − CR) y / S (for every β ≥ 1)."""
    y_apex = (XR + beta * S - CR) / (beta + (XR + CT - CR) / S)
    return 0.5 * CT * (S - y_apex)


def ref_single_cna(m):
    """One fin: Diederich (M ≤ 0.9), 4 (A − ½ A_cone)/(A_ref √(M²−1)) (M ≥ 1.5: both faces' Busemann first-order
    pressure, 2 K1 = 4/β, the tip cone at half load), and the C¹ quartic between with p''(0.9) = 0."""
    def sub(mm):
        return 2 * math.pi * S**2 / A_REF / (1 + math.sqrt(1 + (1 - mm**2) * (S**2 / (AREA * COS_MID)) ** 2))

    def sup(mm):
        beta = math.sqrt(mm**2 - 1)
        return 4 * (AREA - 0.5 * ref_tip_cone_area(beta)) / (A_REF * beta)

    if m <= 0.9:
        return sub(m)
    if m >= 1.5:
        return sup(m)
    eps = 1e-6   # the end slopes by central differences
    d_sub, d_sup = (sub(0.9 + eps) - sub(0.9 - eps)) / (2 * eps), (sup(1.5 + eps) - sup(1.5 - eps)) / (2 * eps)
    rows = [[0.9**k for k in range(5)], [1.5**k for k in range(5)],
            [k * 0.9 ** (k - 1) if k else 0 for k in range(5)], [k * 1.5 ** (k - 1) if k else 0 for k in range(5)],
            [k * (k - 1) * 0.9 ** (k - 2) if k > 1 else 0 for k in range(5)]]
    coef = np.linalg.solve(np.array(rows, float), [sub(0.9), sup(1.5), d_sub, d_sup, 0.0])
    return float(np.polyval(coef[::-1], m))


def ref_cp_fraction(m):
    """0.25 (M ≤ 0.5); (AR β − 0.67)/(2 AR β − 1) (M ≥ 2); the quintic between (value, slope at 0.5;
    value, slope, zero 2nd and 3rd derivatives at 2)."""
    def f(mm):
        b = math.sqrt(mm**2 - 1)
        return (AR * b - 0.67) / (2 * AR * b - 1)

    if m <= 0.5:
        return 0.25
    if m >= 2:
        return f(m)
    eps = 1e-6
    df = (f(2 + eps) - f(2 - eps)) / (2 * eps)

    def derivative_row(x, order):
        return [math.perm(k, order) * x ** (k - order) if k >= order else 0 for k in range(6)]

    rows = [derivative_row(0.5, 0), derivative_row(0.5, 1), derivative_row(2, 0), derivative_row(2, 1),
            derivative_row(2, 2), derivative_row(2, 3)]
    coef = np.linalg.solve(np.array(rows, float), [0.25, 0.0, f(2), df, 0.0, 0.0])
    return float(np.polyval(coef[::-1], m))


def ref_fins(m):
    return KFB * N / 2 * ref_single_cna(m), X_ROOT + MAC_LE + ref_cp_fraction(m) * MAC


@pytest.mark.parametrize("mach", [0.0, 0.8, 1.2, 1.5, 2.0, 3.0])
def test_fin_cn_alpha_and_cp_against_openrocket_formulas(mach):
    cna, cp = ref_fins(mach)
    fins = barrowman(rocket(), mach).components[-1]
    assert fins.cn_alpha == pytest.approx(cna, rel=0.02)
    # The CP within 2 % of its distance aft of the MAC leading edge (and far tighter along the body).
    x_mac = X_ROOT + MAC_LE
    assert fins.cp - x_mac == pytest.approx(cp - x_mac, rel=0.02)


def test_supersonic_slope_takes_both_faces_and_the_tip_cone():
    """At M 2 the fins' slope is both faces' 4/β on the planform less half the tip cone's share, by hand (the one
    face's 2/β of Niskanen's eq. 3.43 gave half the first term), and it falls with Mach past 1.5 as 1/β does."""
    beta = math.sqrt(3)
    at2 = barrowman(rocket(), 2.0).components[-1].cn_alpha
    assert at2 == pytest.approx(KFB * N / 2 * 4 * (AREA - 0.5 * ref_tip_cone_area(beta)) / (A_REF * beta), rel=1e-12)
    assert at2 > KFB * N / 2 * 2 * AREA / (A_REF * beta) * 1.8
    slopes = [barrowman(rocket(), m).components[-1].cn_alpha for m in (1.5, 2.0, 2.5, 3.0)]
    assert all(a > b for a, b in zip(slopes, slopes[1:]))
    assert slopes[-1] < 0.6 * slopes[0]


def _rectangle(chord, span):
    return ((0.0, 0.0), (0.0, span), (chord, span), (chord, 0.0))


@pytest.mark.parametrize("chord, span", [(0.05, 0.2), (0.04, 0.06)])
def test_rectangular_fin_with_its_tip_cone_off_the_root_is_linear_theory(chord, span):
    """A rectangular fin whose tip Mach cone stays off its root (c/β ≤ s, β AR ≥ 2, AR = 2 s/c, the fin with its
    image in the body) at Mach 2: (4/β)(1 − 1/(2 β AR)) on its area (Anderson, Aircraft Performance and Design,
    eq. 2.18c): the tip cone is the triangle c²/(2β), at half load."""
    from windtunnel.aero import supersonic
    beta, area, a_ref = math.sqrt(3), chord * span, 5e-4
    aspect = 2 * span / chord
    assert beta * aspect >= 2
    got = supersonic.fin_cn_alpha(2.0, span, area, 1.0, a_ref, _rectangle(chord, span))
    assert got == pytest.approx(4 / beta * (1 - 1 / (2 * beta * aspect)) * area / a_ref, rel=1e-12)


@pytest.mark.parametrize("chord, span", [(0.1, 0.03), (0.1, 0.04), (0.08, 0.04)])
def test_rectangular_fin_with_its_tip_cone_across_the_root_is_linear_theory_with_the_body_a_reflection_plane(
        chord, span):
    """A rectangular fin whose tip Mach line reaches the root ahead of the trailing edge (1 ≤ β AR < 2, AR = 2 s/c)
    at Mach 2: linear theory with the body side a reflection plane loses the whole tip triangle c²/(2β), the part
    past the root reflected back (Bonney 1947), so (4/β)(1 − 1/(2 β AR)) on its area still; the 100 × 30 mm fin
    (β AR = 1.04) gave 1.456/rad on its planform when only the cone's part on the fin was taken, 1.199 by hand."""
    from windtunnel.aero import supersonic
    beta, area, a_ref = math.sqrt(3), chord * span, 5e-4
    aspect = 2 * span / chord
    assert 1 <= beta * aspect < 2
    got = supersonic.fin_cn_alpha(2.0, span, area, 1.0, a_ref, _rectangle(chord, span))
    assert got == pytest.approx(4 / beta * (1 - 1 / (2 * beta * aspect)) * area / a_ref, rel=1e-12)


def test_rectangular_fin_below_beta_ar_1_is_not_covered_in_flight():
    """Below β AR = 1 the image tip's cone reaches the fin's tip: the tip cones' losses added give 2 AR per
    planform whatever the Mach, more than linear theory, so the fins' lift there is said not covered (with β at
    Mach 1.5 below it, where the transonic blend ends), and covered subsonic and from β AR = 1."""
    from windtunnel.aero import supersonic
    chord, span, a_ref = 0.3, 0.05, 5e-4
    area, aspect = chord * span, 2 * span / chord
    got = supersonic.fin_cn_alpha(2.0, span, area, 1.0, a_ref, _rectangle(chord, span))
    assert got == pytest.approx(2 * aspect * area / a_ref, rel=1e-12)
    assert "β·AR = 0.58" in supersonic.lift_not_covered(2.0, aspect)
    assert "Mach 1.5, where the transonic blend ends" in supersonic.lift_not_covered(1.2, 0.6)
    assert supersonic.lift_not_covered(0.95, 0.6) is None
    assert "β·AR = 1.00" in supersonic.lift_not_covered(1.94, 0.6)   # β AR 0.997
    assert supersonic.lift_not_covered(1.95, 0.6) is None            # β AR 1.004
@pytest.mark.parametrize("mach", [0.9, 1.5])
def test_fin_slope_is_continuous_in_value_and_slope_where_the_blend_meets_each_end(mach):
    """The transonic quartic meets Diederich's slope at Mach 0.9 and the supersonic strip theory's at 1.5, in value
    and in slope (each side's by a one-sided difference)."""
    from windtunnel import geometry
    from windtunnel.aero import supersonic
    fins = rocket().fins[0]
    pf = geometry.fin_planform(fins)

    def cna(m):
        return float(supersonic.fin_cn_alpha(m, pf.span, pf.area, pf.midchord_sweep_cos, A_REF, fins.planform))

    h = 1e-6
    below, at, above = cna(mach - h), cna(mach), cna(mach + h)
    assert below == pytest.approx(at, rel=1e-5) and above == pytest.approx(at, rel=1e-5)
    assert (at - below) / h == pytest.approx((above - at) / h, rel=1e-3)
    if mach == 1.5:   # the supersonic side's slope, against the reference's
        ref = (ref_single_cna(1.5 + 1e-4) - ref_single_cna(1.5)) / 1e-4
        assert (above - at) / h == pytest.approx(ref, rel=1e-3)


def test_cn_alpha_continuous_through_transonic():
    """No jump above 5 % between neighbouring 0.01 Mach steps anywhere on 0–3 (total and fin CNα)."""
    sweep = mach_sweep(rocket(), np.round(np.arange(0.0, 3.0001, 0.01), 2))
    for series in (sweep.cn_alpha, sweep.fin_cn_alpha):
        jumps = np.abs(np.diff(series)) / np.abs(series[:-1])
        assert jumps.max() < 0.05
    assert np.all(np.abs(np.diff(sweep.cp)) < 0.002 * (NOSE + BODY))   # and the CP moves smoothly


def test_a_chunk_of_fins_of_other_outlines_keeps_each_one_s_supersonic_cp_exactly():
    """keep_cps's rows (their tip cones stacked by the outline's number of points): trapezoids, a triangle, an
    ellipse and a freeform in one chunk, at Machs past 1.5, each CP as the rocket's own to the last bit."""
    from windtunnel.aero.barrowman import barrowman_cp, keep_cps

    def with_fins(fins):
        return from_dict({
            "name": "fins", "units": {"length": "m", "mass": "g"},
            "component": [{"kind": "nose", "shape": "ogive", "length": NOSE, "diameter": D, "material": "balsa"},
                          {"kind": "body", "length": BODY, "diameter": D, "thickness": 0.0015,
                           "material": "cardboard"}],
            "fins": [{"count": 4, "thickness": 0.003, "material": "balsa", **fins}]})

    kinds = [{"root_chord": CR, "tip_chord": CT, "span": S, "sweep": XR},
             {"root_chord": 0.1, "tip_chord": 0.04, "span": 0.05, "sweep": 0.03},
             {"root_chord": CR, "tip_chord": 0.0, "span": S, "sweep": 0.09},
             {"kind": "elliptical", "root_chord": CR, "span": S},
             {"kind": "freeform", "points": [[0, 0], [0.05, 0.06], [0.09, 0.06], [0.07, 0.03], [0.12, 0.0]]}]
    machs = [1.5, 1.7, 2.3, 3.0]
    chunk, alone = [with_fins(k) for k in kinds], [with_fins(k) for k in kinds]
    keep_cps([(r, m) for r in chunk for m in machs])
    for r, twin in zip(chunk, alone):
        for m in machs:
            assert ("barrowman cp", m) in r.kept
            assert barrowman_cp(r, m) == barrowman(twin, m).cp


def test_sweep_agrees_with_pointwise_barrowman():
    r = rocket()
    machs = np.array([0.0, 0.3, 0.7, 0.95, 1.2, 1.6, 2.5, 3.0])
    sweep = mach_sweep(r, machs)
    for m, cna, cp in zip(machs, sweep.cn_alpha, sweep.cp):
        b = barrowman(r, float(m))
        assert cna == pytest.approx(b.cn_alpha, rel=1e-12)
        assert cp == pytest.approx(b.cp, rel=1e-12)


@pytest.mark.parametrize("name", ["tube-fin-rocket", "pods-airframes-and-winglets", "two-stage-high-power-rocket"])
def test_sweep_agrees_with_barrowman_for_tube_fins_and_pods(name):
    from pathlib import Path
    r = windtunnel.load(Path(__file__).parent / "data" / "ork" / f"{name}.ork")
    machs = np.array([0.0, 0.6, 1.1, 2.0, 3.0])
    for m, cp in zip(machs, mach_sweep(r, machs).cp):
        assert cp == pytest.approx(barrowman(r, float(m)).cp, rel=1e-9)


def test_sweep_with_two_fins_takes_the_worst_roll_at_each_mach():
    r = from_dict({
        "name": "two fins", "units": {"length": "m", "mass": "g"},
        "component": [{"kind": "nose", "shape": "ogive", "length": NOSE, "diameter": D, "material": "balsa"},
                      {"kind": "body", "length": BODY, "diameter": D, "thickness": 0.0015, "material": "cardboard"}],
        "fins": [{"count": 2, "root_chord": CR, "tip_chord": CT, "span": S, "sweep": XR, "thickness": 0.003,
                  "material": "balsa"}],
    })
    machs = np.array([0.3, 1.2, 2.0])
    sweep = mach_sweep(r, machs)
    for m, cp in zip(machs, sweep.cp):
        assert cp == pytest.approx(barrowman(r, float(m)).cp, rel=1e-9)


def test_above_the_covered_range_is_an_error_not_an_extrapolation():
    with pytest.raises(ValueError, match="outside 0–3"):
        barrowman(rocket(), 3.5)
    from windtunnel.analysis import analyze as analyze_core
    from windtunnel.errors import InputError
    with pytest.raises(ValueError, match="outside 0–3"):
        analyze_core(rocket(), mach=3.2)
    with pytest.raises(InputError, match="outside 0–3"):   # the API's, held to --mach's range first
        analyze(rocket(), mach=3.2)
    with pytest.raises(ValueError, match="outside 0–3"):
        mach_sweep(rocket(), np.array([1.0, 4.0]))


def test_transonic_mach_is_flagged():
    assert any("transonic" in w for w in analyze(rocket(), mach=1.2).warnings)
    assert not any("transonic" in w for w in analyze(rocket(), mach=2.0).warnings)


def test_tube_fins_past_mach_0_9_are_flagged():
    from pathlib import Path
    r = windtunnel.load(Path(__file__).parent / "data" / "ork" / "tube-fin-rocket.ork")
    assert any("tube fins" in w for w in analyze(r, mach=1.5).warnings)
    assert not any("tube fins: their ring-wing" in w for w in analyze(r, mach=0.5).warnings)


def test_fins_too_stubby_for_the_supersonic_cp_formula_are_refused_not_guessed():
    stubby = from_dict({
        "name": "stubby", "units": {"length": "m", "mass": "g"},
        "component": [{"kind": "nose", "shape": "ogive", "length": NOSE, "diameter": D, "material": "balsa"},
                      {"kind": "body", "length": BODY, "diameter": D, "thickness": 0.0015, "material": "cardboard"}],
        "fins": [{"count": 4, "root_chord": 0.3, "tip_chord": 0.3, "span": 0.01, "sweep": 0.0, "thickness": 0.003,
                  "material": "balsa"}],   # 2 s²/A = 0.067: the (AR β − 0.67)/(2 AR β − 1) CP would be ahead of c/4
    })
    assert barrowman(stubby, 0.5).cp > 0                      # subsonic: the quarter chord, as always
    with pytest.raises(ValueError, match="aspect ratio"):
        barrowman(stubby, 1.2)


def test_fins_too_stubby_for_the_supersonic_cp_keep_the_quarter_chord_while_the_flow_is_subsonic(
        run_cli, write_design):
    """Fins of aspect ratio under 0.48 gave a traceback for `analyze --mach 0.55`, a bug row in a sweep, and a
    refused flight at Mach 0.52: the refusal meant for the supersonic CP formula began at Mach 0.5, where every
    other fin's CP still sits at the quarter chord. They now keep it to Mach 0.9 (the subsonic lift slope's end);
    past it they are refused in one line (exit 2), and a study row says "not assessed", not a bug."""
    from conftest import EXAMPLES
    text = (EXAMPLES / "alpha.toml").read_text().replace("span = 50", "span = 8")   # 2 s²/A = 0.40
    assert "span = 8" in text
    path = write_design(text)
    rocket = windtunnel.load(path)
    fin = next(c for c in barrowman(rocket, 0.3).components if c.kind == "fins")
    for mach in (0.55, 0.7, 0.9):
        assert next(c for c in barrowman(rocket, mach).components if c.kind == "fins").cp == fin.cp
    code, out, err = run_cli("analyze", path, "--mach", "0.7")
    assert code == 0 and "UNSTABLE" in out, err
    code, out, err = run_cli("analyze", path, "--mach", "0.95")
    assert code == 2 and err.count("\n") == 1 and "--mach: 0.95: fin aspect ratio 2s²/A = 0.400 is below the 0.48" \
        in err and "no fin CP past Mach 0.9" in err, err
    code, out, err = run_cli("sweep", path, "--vary", "fins[0].span=8 mm:9 mm:2", "--mach", "0.95", "--workers", "1",
                             "--json")
    # (no variant assessed: refused in one line, as a sweep no variant of which gives a result is)
    assert code == 2 and err.count("\n") == 1 and "all 2 variants are refused" in err and \
        "not assessed: fin aspect ratio" in err, (code, err)


def test_a_subsonic_leading_edge_lifts_as_linear_theory_s_delta_and_a_margin_resting_on_it_warns(tmp_path):
    """Fins swept 74° at Mach 2.16 (M cos Λ 0.59: a subsonic leading edge) were lifted by strip theory's 4/β, which
    only a supersonic edge has: linear theory's delta (the fin and its image across the body, semi-apex cot Λ)
    lifts 2π cot Λ / E(√(1 − m²)), m = β cot Λ (Stewart 1946), 0.69 of it, so a margin at max Mach passed on
    that lift alone; now it warns with the margin that linear theory's lift gives."""
    from types import SimpleNamespace
    from windtunnel.aero import supersonic
    from windtunnel.aero.barrowman import cp_edge_bound
    from windtunnel.checks.check import Check
    from windtunnel.checks.margins import _edge_bounded
    from windtunnel.flight.max_mach import FlightPoint, edge_bound_line
    from windtunnel.stability import Thresholds
    # the ratio against the delta's closed form, E by a Simpson sum of √(1 − k² sin²φ) (independent of the AGM)
    tan_sweep, mach = 210 / 60, 2.16
    m = math.sqrt(mach**2 - 1) / tan_sweep
    phi = np.linspace(0, math.pi / 2, 2001)
    f = np.sqrt(1 - (1 - m * m) * np.sin(phi) ** 2)
    e = (phi[1] - phi[0]) / 3 * (f[0] + f[-1] + 4 * f[1:-1:2].sum() + 2 * f[2:-1:2].sum())
    assert supersonic.edge_lift_ratio(mach, tan_sweep) == pytest.approx(0.5 * math.pi * m / e, rel=1e-9)
    assert supersonic.edge_lift_ratio(mach, 0.5) == 1.0 and supersonic.edge_lift_ratio(0.95, tan_sweep) == 1.0
    from conftest import EXAMPLES
    text = (EXAMPLES / "supersonic.toml").read_text()
    for field, value in (("root_chord", 220), ("tip_chord", 10), ("span", 60), ("sweep", 210)):
        text = text.replace(next(ln for ln in text.splitlines() if ln.startswith(f"{field} =")), f"{field} = {value}")
    (tmp_path / "delta.toml").write_text(text)
    rocket = windtunnel.load(tmp_path / "delta.toml")
    d, cp = rocket.reference_diameter, barrowman(rocket, mach).cp
    cg = cp - 1.2 * d   # a margin of 1.2 cal on strip theory's lift
    low = (cp_edge_bound(rocket, mach, cg) - cg) / d
    assert 0.4 < low < 0.9, low   # the fins' lift 0.69 of it: the CP some 30 mm forward
    a = SimpleNamespace(rocket=rocket, thresholds=Thresholds(), extras={"max_mach": {"mach": mach, "cg": cg}})
    passed = Check("margin_max_mach", "pass", "1.20 cal", "≥ 1 cal", 1.2, 1.0, "cal", "The margin … is 1.20 cal.")
    got = _edge_bounded(a, passed)
    assert got.status == "warn" and "subsonic leading edge" in got.message and f"{low:.2f} cal" in got.message, got
    assert _edge_bounded(SimpleNamespace(**{**vars(a), "extras": {"max_mach": {"mach": 0.8, "cg": cg}}}),
                         passed).status == "pass"
    assert any("subsonic: the CNα shown is strip theory's, 44 % above" in w   # analyze --mach's word of it
               for w in analyze(rocket, mach=mach).warnings)
    point = FlightPoint("max Mach", 2.0, mach, 700.0, 900.0, 2e5, cg, cp, 1.2)   # fly's warning, the same bound
    assert f"{low:.2f} cal with that lift" in edge_bound_line(rocket, point)
    assert edge_bound_line(rocket, FlightPoint("max Mach", 2.0, mach, 700.0, 900.0, 2e5, cg - d, cp, 2.2)) is None


def test_an_upper_stage_s_margin_resting_on_a_subsonic_leading_edge_s_strip_lift_warns(monkeypatch):
    """margin_stage_k (a sustainer's smallest margin, with its own burn's max Mach and max q) was not worked out
    again with linear theory's lift as margin_max_mach is: a sustainer's fins swept 74° at Mach 2.16 (M cos Λ 0.59)
    passed on strip theory's lift alone. Now the stage's max-Mach and max-q points are bounded alike."""
    from types import SimpleNamespace
    from conftest import EXAMPLES
    from windtunnel.checks import margins
    from windtunnel.aero.barrowman import cp_edge_bound
    from windtunnel.checks.check import Check
    from windtunnel.checks.margins import _edge_bounded
    from windtunnel.stability import Thresholds
    text = (EXAMPLES / "supersonic.toml").read_text()
    for field, value in (("root_chord", 220), ("tip_chord", 10), ("span", 60), ("sweep", 210)):
        text = text.replace(next(ln for ln in text.splitlines() if ln.startswith(f"{field} =")), f"{field} = {value}")
    rocket = from_dict(__import__("tomllib").loads(text), "<delta>", base=EXAMPLES)
    mach = 2.16
    d, cp = rocket.reference_diameter, barrowman(rocket, mach).cp
    cg = cp - 1.2 * d   # 1.2 cal on strip theory's lift at the stage's max Mach; its ignition margin 1.1 cal
    low = (cp_edge_bound(rocket, mach, cg) - cg) / d
    stage = SimpleNamespace(rocket=rocket, thresholds=Thresholds(),
                            extras={"max_mach": {"mach": mach, "cg": cg}, "max_q": {"mach": 1.9, "cg": cg - 0.5 * d}})
    passed = Check("margin_stage_1", "pass", "1.10 cal", "≥ 1 cal", 1.1, 1.0, "cal",
                   "Stage 1 after separation: the margin at ignition is 1.10 cal.")
    got = _edge_bounded(stage, passed, stage=True)
    assert got.status == "warn" and f"subsonic leading edge at its max mach (Mach {mach:.2f})" in got.message, got
    assert f"{low:.2f} cal, below the 1 cal required" in got.message, got
    assert _edge_bounded(stage, passed).status == "pass"   # (not a max-Mach row's name: only stage=True bounds it)
    # analyze's staged row takes it: the two-stage example's sustainer with a bound below 1 cal warns
    seen = []

    def bound(rocket, mach, cg):
        seen.append(mach)
        return 0.4, rocket.fins[0], 0.69, 74.0
    monkeypatch.setattr(margins, "edge_bound_margin", bound)
    row = next(c for c in windtunnel.assess(EXAMPLES / "two_stage.toml").checks if c.name == "margin_stage_1")
    assert row.status == "warn" and "0.40 cal, below the 1 cal required" in row.message and seen, row


_SS_TWO_STAGE = """name = "SS two-stage 54"
units = { length = "mm", mass = "g" }
[[stage]]
name = "sustainer"
ignition = "burnout"
ignition_delay = 0.5
[[stage.component]]
kind = "nose"
shape = "vonkarman"
length = 285
diameter = 57.5
thickness = 2
material = "fibreglass"
[[stage.component]]
kind = "body"
length = 660
diameter = 57.5
thickness = 1.7
material = "fibreglass"
[[stage.fins]]
count = 4
root_chord = 220
tip_chord = 10
span = 60
sweep = 210
thickness = 3
material = "fibreglass"
[[stage.mass]]
name = "avionics and recovery"
mass = 220
position = 330
[stage.motor]
designation = "J540R-P"
[stage.recovery]
kind = "parachute"
diameter = 1200
cd = 0.8
[[stage]]
name = "booster"
separation = "burnout"
[[stage.component]]
kind = "body"
length = 450
diameter = 57.5
thickness = 1.7
material = "fibreglass"
[[stage.fins]]
count = 4
root_chord = 180
tip_chord = 60
span = 85
sweep = 120
thickness = 3.2
material = "fibreglass"
[stage.motor]
designation = "K1100T-P"
[stage.recovery]
kind = "parachute"
diameter = 900
cd = 0.8
"""


def test_a_staged_fly_bounds_the_stack_s_supersonic_first_burn_on_a_subsonic_edge_as_analyze_does(
        tmp_path, run_cli, monkeypatch):
    """A staged fly said the subsonic-edge warning only of its last upper stage's own flight (results.py): the
    stack's first burn (a K1100T stack to Mach 1.20, booster fins swept 55°, M cos Λ 0.69) and a middle stage's,
    flown as tracks with no Flight of their own, were not bounded, where analyze's margin_max_mach and
    margin_stage_k are. Now each configuration flown to a separation past Mach 1 is (the bound faked below the
    required margin: this stack's own is 3.6 cal)."""
    import json
    from windtunnel.checks import margins
    from windtunnel.flight import max_mach

    def bound(rocket, mach, cg):
        return (0.4, rocket.fins[0], 0.69, 55.0) if mach > 1.0 else None
    monkeypatch.setattr(max_mach, "edge_bound_margin", bound)
    monkeypatch.setattr(margins, "edge_bound_margin", bound)
    (tmp_path / "ss.toml").write_text(_SS_TWO_STAGE)
    code, out, err = run_cli("analyze", tmp_path / "ss.toml", "--json")
    row = next(c for c in json.loads(out)["checks"] if c["name"] == "margin_max_mach")
    assert row["status"] == "warn" and "0.40 cal, below the 1 cal required" in row["message"], row
    code, out, err = run_cli("fly", tmp_path / "ss.toml", "--json")
    assert code == 0, err
    said = json.loads(out)["flight"]["warnings"]
    stack = [w for w in said if w.startswith("the stack's first burn: margin at max Mach (Mach 1.")]
    assert len(stack) == 1 and "0.40 cal with that lift, below the 1 cal required" in stack[0], said
    assert any(w.startswith("margin at max Mach (Mach 2.") for w in said), said   # the sustainer's own, as before
    monkeypatch.setattr(max_mach, "edge_bound_margin", lambda rocket, mach, cg: None)
    code, out, err = run_cli("fly", tmp_path / "ss.toml", "--json")
    assert not any("subsonic leading edge" in w for w in json.loads(out)["flight"]["warnings"])


def test_the_subsonic_edge_warning_names_fins_aft_of_the_cg_not_a_canard_ahead_of_it():
    """The bound takes only the fins aft of the CG, but its warning named the first fin set with a subsonic leading
    edge: a swept canard ahead of the CG, whose lift lowers no margin, was named for the tail fins' doubt."""
    from conftest import EXAMPLES
    from windtunnel.aero.barrowman import edge_bound_margin, edge_lift
    text = (EXAMPLES / "supersonic.toml").read_text()
    for field, value in (("root_chord", 220), ("tip_chord", 10), ("span", 60), ("sweep", 210)):
        text = text.replace(next(ln for ln in text.splitlines() if ln.startswith(f"{field} =")), f"{field} = {value}")
    canard = ('[[fins]]\nname = "canards"\ncount = 4\nroot_chord = 60\ntip_chord = 10\nspan = 30\nsweep = 100\n'
              'thickness = 2\nmaterial = "fibreglass"\nposition = 350\n\n')
    rocket = from_dict(__import__("tomllib").loads(text.replace("[[fins]]", canard + "[[fins]]", 1)), "<canard>",
                       base=EXAMPLES)
    mach = 2.16
    canards, tail = rocket.fins
    assert canards.name == "canards"
    cg = barrowman(rocket, mach).cp - 1.2 * rocket.reference_diameter
    assert [f for f, _, _ in edge_lift(rocket, mach)] == [canards, tail]   # both edges subsonic here
    assert edge_bound_margin(rocket, mach, cg)[1] is tail
