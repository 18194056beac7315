"""The drag build-up, term by term against hand calculations, and the memo's friction coefficients."""
import math
from pathlib import Path

import numpy as np
import pytest

from windtunnel.flight import drag
from windtunnel.inputs.design import from_dict

from conftest import EXAMPLES

R, NOSE, TUBE = 0.02, 0.1, 0.4      # m: a conical nose on a 40 mm tube


def rocket(fins=None, lugs=None, boattail=None, finish_body=None):
    components = [{"kind": "nose", "shape": "conical", "length": NOSE, "diameter": 2 * R, "material": "PLA"},
                  {"kind": "body", "length": TUBE, "diameter": 2 * R, "thickness": 0.001, "material": "cardboard"}]
    if boattail:
        components.append({"kind": "transition", "length": boattail[0], "fore_diameter": 2 * R,
                           "aft_diameter": boattail[1], "material": "PLA"})
    data = {"component": components}
    if fins:
        data["fins"] = [fins]
    if lugs:
        data["lug"] = [lugs]
    return from_dict(data)


def test_memo_friction_coefficients_are_the_two_regimes():
    # Memo eq. 39: C_f ≈ 0.0045 turbulent (rough surface) and 0.0015 laminar (smooth surface). A 0.5 m model
    # at 30 m/s has Re ≈ 1e6: fully turbulent there gives 1/(1.5 ln 1e6 − 5.6)² = 0.00437 (smooth paint,
    # not roughness-limited) and the laminar layer of a polished model 1.328/√5e5 = 0.00188 at Re 5e5.
    turbulent = drag.skin_friction(1e6, 0.0, drag.FINISHES["smooth"], 0.5)
    laminar = drag.skin_friction(5e5, 0.0, drag.FINISHES["polished"], 0.5)
    assert turbulent == pytest.approx(0.0045, rel=0.05)
    assert laminar == pytest.approx(0.0015, rel=0.30)
    # a regular painted finish is rougher than the memo's turbulent value: roughness-limited, 0.032 (R_s/L)^0.2
    assert drag.skin_friction(1e6, 0.0, drag.FINISHES["regular"], 0.5) == pytest.approx(0.032 * (60e-6 / 0.5) ** 0.2)


def test_skin_friction_regimes_by_hand():
    # Turbulent 1/(1.50 ln Re − 5.6)²: at Re 1e6 → 1/(20.7233 − 5.6)² = 0.0043724
    assert drag.skin_friction(1e6, 0.0, drag.FINISHES["smooth"], 1.0) == pytest.approx(0.0043724, rel=1e-4)
    # Roughness limit 0.032 (R_s/L)^0.2 governs a rough surface: 60 µm on 1 m → 0.032 × 6e-5^0.2 = 0.0045812
    assert drag.skin_friction(1e7, 0.0, 60e-6, 1.0) == pytest.approx(0.032 * 6e-5**0.2, rel=1e-9)
    # Laminar (polished finish) below Re 5.39e5: Blasius 1.328/√Re
    assert drag.skin_friction(2e5, 0.0, drag.FINISHES["polished"], 1.0) == pytest.approx(1.328 / math.sqrt(2e5))
    # Compressibility × (1 − 0.1 M²)
    assert drag.skin_friction(1e6, 0.5, 20e-6, 1.0) == pytest.approx(0.0043724 * 0.975, rel=1e-4)
    # Below Re 1e4 the turbulent value is held at 0.0148
    assert drag.skin_friction(5e3, 0.0, 20e-6, 1.0) == pytest.approx(0.0148)


def test_body_friction_and_base_drag_by_hand():
    r = rocket()
    model = drag.build(r, finish="smooth")
    a_ref = math.pi * R * R
    wet = math.pi * R * math.hypot(R, NOSE) + 2 * math.pi * R * TUBE          # cone + cylinder
    fineness = (NOSE + TUBE) / (2 * R)
    assert model.wet_body == pytest.approx(wet * (1 + 1 / (2 * fineness)), rel=1e-4)
    mach, re = 0.2, 2e6
    terms = model.terms(mach, re)
    cf = drag.skin_friction(re, mach, 20e-6, NOSE + TUBE)
    assert terms.friction == pytest.approx(cf * wet * (1 + 1 / (2 * fineness)) / a_ref, rel=1e-4)
    assert terms.base == pytest.approx(0.12 + 0.13 * mach**2)               # the whole aft end is base
    phi = math.atan(R / NOSE)                                                # the cone's half angle
    assert terms.nose_pressure == pytest.approx(0.8 * math.sin(phi) ** 2, rel=1e-3)
    assert terms.fin_edges == 0 and terms.lugs == 0 and terms.stagnation == 0
    assert model.cd(mach, re) == pytest.approx(terms.total)


def test_boattail_reduces_base_drag_by_its_length_ratio():
    # γ = l/(d_fore − d_aft) = 0.04/(0.04 − 0.02) = 2 → base drag × (3 − γ)/2 = 0.5 on the annulus
    r = rocket(boattail=(0.04, 0.02))
    model = drag.build(r)
    annulus, aft = math.pi * (R**2 - 0.01**2), math.pi * 0.01**2
    assert model.base_area == pytest.approx(0.5 * annulus + aft)
    long_tail = drag.build(rocket(boattail=(0.1, 0.02)))   # γ = 5 ≥ 3: no boattail pressure drag
    assert long_tail.base_area == pytest.approx(aft)


def test_fin_edge_drag_by_section():
    fins = {"kind": "trapezoidal", "count": 3, "root_chord": 0.06, "tip_chord": 0.06, "span": 0.05,
            "sweep": 0.0, "thickness": 0.003, "material": "balsa"}
    r = rocket(fins=fins)
    mach, re, a_ref = 0.3, 2e6, math.pi * R * R
    edge = 3 * 0.05 * 0.003                     # N · span · thickness; unswept: cos²Γ = 1
    cds = {s: drag.build(r, fin_section=s).terms(mach, re).fin_edges for s in drag.FIN_SECTIONS}
    rounded_le = (1 - mach**2) ** -0.417 - 1
    assert cds["square"] == pytest.approx((drag.stagnation_cd(mach) + drag.base_cd(mach)) * edge / a_ref)
    assert cds["rounded"] == pytest.approx((rounded_le + drag.base_cd(mach) / 2) * edge / a_ref)
    assert cds["airfoil"] == pytest.approx(rounded_le * edge / a_ref)
    # fin friction on both sides of each fin, × (1 + 2t/c)
    assert drag.build(r).wet_fins == pytest.approx(2 * 3 * 0.06 * 0.05 * (1 + 2 * 0.003 / 0.06), rel=1e-6)


def test_swept_leading_edge_counts_cos_squared():
    fins = {"kind": "trapezoidal", "count": 4, "root_chord": 0.06, "tip_chord": 0.03, "span": 0.04,
            "sweep": 0.04, "thickness": 0.002, "material": "balsa", "position": NOSE + TUBE - 0.07}
    model = drag.build(rocket(fins=fins))
    assert model.fin_le_area == pytest.approx(4 * 0.04 * 0.002 * 0.5, rel=1e-6)   # 45° sweep: cos² = ½


def test_launch_lug_drag_is_openrockets_tube_model():
    """OpenRocket TubeCalc written out: 0.7 (stagnation + base) on the wall's annulus, Darcy–Weisbach f·l/d
    on the bore with Swamee–Jain's f (regular paint, 60 µm), Re on the bore diameter."""
    lug = {"length": 0.05, "diameter": 0.005, "inner_diameter": 0.004, "position": 0.2, "material": "cardboard"}
    r = rocket(lugs=lug)
    mach, re_length = 0.3, 1e6
    annulus = math.pi / 4 * (0.005**2 - 0.004**2)
    bore = math.pi / 4 * 0.004**2
    stag, base = 0.85 * (1 + 0.09 / 4 + 0.0081 / 40), 0.12 + 0.13 * 0.09
    re_bore = re_length * 0.004 / r.length
    f = 0.25 / math.log10(60e-6 / (3.7 * 0.004) + 5.74 / re_bore**0.9) ** 2
    by_hand = (0.7 * (stag + base) * annulus + f * 0.05 / 0.004 * bore) / (math.pi * R * R)
    assert drag.build(r).terms(mach, re_length).lugs == pytest.approx(by_hand, rel=1e-9)
    # well below the old full-disc estimate 0.85 × π/4 d_o² (stagnation on the whole disc)
    assert by_hand < 0.85 * math.pi / 4 * 0.005**2 / (math.pi * R * R)


def test_each_part_keeps_its_own_finish_and_fin_section():
    fins = {"kind": "trapezoidal", "count": 3, "root_chord": 0.06, "tip_chord": 0.03, "span": 0.05,
            "sweep": 0.02, "thickness": 0.003, "material": "balsa"}
    plain = rocket(fins=fins)
    rough_fins = rocket(fins={**fins, "finish": "rough", "fin_section": "square"})
    a, b = drag.build(plain), drag.build(rough_fins)
    assert b.cd(0.3, 2e6) > a.cd(0.3, 2e6)
    # only the fins changed: the body's friction group is the same area at the same roughness
    body = dict(a.friction)[drag.FINISHES["regular"]] - a.wet_fins
    assert dict(b.friction)[drag.FINISHES["regular"]] == pytest.approx(body)
    assert dict(b.friction)[drag.FINISHES["rough"]] == pytest.approx(b.wet_fins)
    assert [s for s, _, _ in b.fin_edges] == ["square"] and b.finish == "regular/rough"
    # the command line's choice overrides every part
    assert drag.build(rough_fins, finish="smooth", fin_section="rounded").cd(0.3, 2e6) == \
        pytest.approx(drag.build(plain, finish="smooth", fin_section="rounded").cd(0.3, 2e6))


def test_cd_rises_with_mach_and_finish_and_constant_override():
    fins = {"kind": "trapezoidal", "count": 3, "root_chord": 0.06, "tip_chord": 0.03, "span": 0.05,
            "sweep": 0.02, "thickness": 0.003, "material": "balsa"}
    r = rocket(fins=fins)
    model = drag.build(r)
    table = model.table(np.arange(0.1, 0.81, 0.1), 1.46e-5, 340.3)
    cds = [c for _, c in table]
    assert all(b > a for a, b in zip(cds, cds[1:]))
    assert 0.3 < cds[0] < 0.9             # a typical finned model rocket
    assert drag.build(r, finish="rough").cd(0.2, 2e6) > drag.build(r, finish="smooth").cd(0.2, 2e6)
    fixed = drag.constant(r, 0.45)
    assert fixed.cd(0.7, 1e5) == 0.45 and list(fixed.cd_array(np.zeros(3), np.ones(3))) == [0.45] * 3
    with pytest.raises(ValueError):
        drag.build(r, finish="glossy")


def test_design_file_finish_and_fin_section_set_the_drag_defaults(tmp_path):
    """A smoother finish lowers the skin friction; the design's keys are used unless the CLI overrides them."""
    import windtunnel
    from conftest import EXAMPLES
    from windtunnel.flight import drag as drag_mod
    text = (EXAMPLES / "alpha.toml").read_text().replace('# finish = "regular"', 'finish = "polished"')
    text = text.replace('# fin_section = "rounded"', 'fin_section = "airfoil"')
    path = tmp_path / "alpha.toml"
    path.write_text(text)
    polished = windtunnel.load(path)
    assert (polished.finish, polished.fin_section) == ("polished", "airfoil")
    model = drag_mod.build(polished)
    assert (model.finish, model.fin_section) == ("polished", "airfoil")
    regular = drag_mod.build(polished, finish="regular", fin_section="rounded")
    re = 2e6
    assert model.cd(0.3, re) < regular.cd(0.3, re)


def test_the_fast_cd_is_the_term_by_term_sum_everywhere():
    """``cd`` (the flight's inner loop, with its per-part constants precomputed) equals ``terms().total``
    over Mach 0–3.2 and Reynolds numbers 1–1e8, for every example and reference .ork file and finishes
    from polished (laminar branches) to rough."""
    import random
    from windtunnel import load
    files = sorted(EXAMPLES.glob("*.toml")) + sorted((Path(__file__).parent / "data" / "ork").glob("*.ork"))
    rng = random.Random(7)
    for file in files:
        rocket = load(file)
        for finish in (None, "polished", "rough"):
            model = drag.build(rocket, finish=finish)
            for _ in range(60):
                mach, re = rng.uniform(0.0, 3.2), 10 ** rng.uniform(0.0, 8.0)
                assert model.cd(mach, re) == pytest.approx(model.terms(mach, re).total, rel=1e-12), (file, finish)


def test_a_measured_nose_flies_subsonic_and_is_refused_above_the_wave_drag_onset():
    """A CAD mesh's nose that no named shape fits is its measured profile ('table'), for which no transonic
    wave-drag data exist: building the drag refused every flight of such a rocket, even a C6's at Mach 0.4
    (a real printed rocket, epr1_sestava.stl, could not be flown at all). The subsonic build-up does not use
    that term, so only a flight past its onset (Mach 0.8) is refused, saying why."""
    import dataclasses

    from windtunnel import load
    rocket = load(EXAMPLES / "alpha.toml")
    nose = rocket.body[0]
    x = np.linspace(0.0, nose.length, 40)
    profile = tuple((float(a), float(r)) for a, r in zip(x, nose.radius(nose.x0 + x)))
    measured = dataclasses.replace(nose, shape="table", parameter=None, table=profile)
    rocket = dataclasses.replace(rocket, body=(measured, *rocket.body[1:]))
    model = drag.build(rocket)
    named = drag.build(load(EXAMPLES / "alpha.toml"))
    assert model.cd(0.4, 2e6) == pytest.approx(named.cd(0.4, 2e6), rel=0.02)   # the same cone, measured
    with pytest.raises(ValueError, match="measured profile"):
        model.cd(0.9, 4e6)


def test_the_axial_factors_of_many_angles_are_each_ones_own():
    """``axial_factors``: each angle's ``axial_factor`` to the bit, either side of the stall angle and of 90°, at
    the ends and on them, NaN as NaN."""
    stall, half = drag.STALL_ALPHA, math.pi / 2
    alphas = np.linspace(0.0, math.pi, 5001).tolist() + [stall, math.pi - stall, half, 1e-300, float("nan")]
    alphas += [math.nextafter(x, d) for x in (stall, half, math.pi - stall) for d in (0.0, 4.0)]
    together = drag.axial_factors(alphas).tolist()
    alone = [drag.axial_factor(a) for a in alphas]
    assert all(x == y or math.isnan(x) and math.isnan(y) for x, y in zip(together, alone))
