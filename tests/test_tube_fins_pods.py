"""Tube fins and pods: their terms by hand, in every analysis, and against OpenRocket's stored results for
the reference designs tube-fin-rocket.ork and pods-airframes-and-winglets.ork."""
from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import pytest

from windtunnel import analyze, load
from windtunnel.aero import tube_fins as tf
from windtunnel.aero.alpha import alpha_model
from windtunnel.aero.barrowman import barrowman, fin_component
from windtunnel.aero.lateral import outline
from windtunnel.errors import InputError
from windtunnel.flight import drag as drag_mod
from windtunnel.flight.trajectory import Launch, fly
from windtunnel.inputs import motors
from windtunnel.inputs.design import from_dict
from windtunnel.inputs.ork import compare_with_openrocket, container
from windtunnel.mass import structure_parts
from windtunnel.model import MotorMount

DATA = Path(__file__).parent / "data" / "ork"
TUBE_FIN = DATA / "tube-fin-rocket.ork"
PODS = DATA / "pods-airframes-and-winglets.ork"

BASE = {"units": {"length": "mm", "mass": "g"},
        "component": [{"kind": "nose", "length": 100, "diameter": 40, "density": 1000},
                      {"kind": "body", "length": 300, "diameter": 40, "thickness": 1, "density": 700}]}


def design(**extra):
    return from_dict({**BASE, **extra})


# --- the terms by hand --------------------------------------------------------------------------------------
def test_tube_fin_lift_slope_by_hand():
    """Ribner's ring wing: six tubes of bore r_i = 19.6 mm, chord 70 mm on a 40 mm body (A_ref = π·0.02²).
    A = 2·0.0196/0.07 = 0.56, A' = 2A/π = 0.356507, CNα = 6·2·A'/(1 + A')·π²·r_i·c/A_ref."""
    r = design(tube_fins=[{"count": 6, "length": 70, "thickness": 0.4, "density": 900}])
    (tubes,) = r.tube_fins
    assert tubes.outer_radius == pytest.approx(0.02)          # auto: R sin(π/6)/(1 − sin(π/6)) = R
    assert tubes.x0 == pytest.approx(0.33)                     # flush with the aft end by default
    by_hand = 6 * 2 * 0.356507 / 1.356507 * 9.869604 * 0.0196 * 0.07 / (math.pi * 0.02**2)
    assert tf.cn_alpha(tubes, r.reference_area) == pytest.approx(by_hand, rel=1e-5)
    assert tf.cp(tubes) == pytest.approx(0.33 + 0.0175)        # quarter chord
    aero = barrowman(r)
    assert aero.cn_alpha == pytest.approx(2.0 + by_hand, rel=1e-5)   # the nose's 2 plus the tubes
    assert aero.cp == pytest.approx((2.0 * aero.components[0].cp + by_hand * 0.3475) / (2.0 + by_hand), rel=1e-5)


def test_tube_fin_interstice_and_wetted_area_closed_forms():
    """Tubes of the body's radius R: the tangent triangle's kite √3R², less the arcs R²π/3 and R²π/6, leaves
    R²(√3 − π/2) per tube; each tube shows 2(π − π/3)Rc outside and masks 2(π/6)Rc of body: πRc net."""
    r = design(tube_fins=[{"count": 6, "length": 70, "thickness": 0.4, "density": 900}])
    (tubes,) = r.tube_fins
    R = 0.02
    assert tf.interstice_area(tubes) == pytest.approx(R * R * (math.sqrt(3) - math.pi / 2))
    assert tf.wetted_area(tubes) == pytest.approx(6 * math.pi * R * 0.07)


def test_tube_fin_pipe_friction_follows_swamee_jain():
    """The bore's drag f·L/D on its area: at Re_D = 1e5 and ε/D = 6e-5/0.0392, Swamee–Jain f = 0.024 (the
    Moody chart reads 0.024 there)."""
    r = design(tube_fins=[{"count": 6, "length": 70, "thickness": 0.4, "density": 900}])
    model = drag_mod.build(r)
    re_length = 1e5 * model.length / 0.0392                   # the rocket-length Reynolds number giving Re_D = 1e5
    f = 0.25 / math.log10(6e-5 / 0.0392 / 3.7 + 5.74 / 1e5**0.9) ** 2
    assert f == pytest.approx(0.024, abs=5e-4)
    stag_base = drag_mod.stagnation_cd(0.1) + drag_mod.base_cd(0.1)
    ends = 6 * (0.7 * math.pi * (0.02**2 - 0.0196**2) + 0.02**2 * (math.sqrt(3) - math.pi / 2))
    by_hand = (f * 0.07 / 0.0392 * 6 * math.pi * 0.0196**2 + stag_base * ends) / r.reference_area
    assert model.terms(0.1, re_length).tube_fins == pytest.approx(by_hand, rel=1e-9)
    assert model.terms(0.1, re_length).total == pytest.approx(model.cd(0.1, re_length), rel=1e-12)


POD = {"name": "side pods", "count": 2, "offset": 35, "position": 150,
       "component": [{"kind": "nose", "length": 30, "diameter": 20, "density": 1000},
                     {"kind": "body", "length": 60, "diameter": 20, "thickness": 0.5, "density": 700},
                     {"kind": "transition", "length": 20, "fore_diameter": 20, "aft_diameter": 0,
                      "density": 100}],
       "fins": [{"count": 3, "root_chord": 30, "tip_chord": 15, "span": 15, "thickness": 2, "density": 500,
                 "position": 200}]}


def test_pod_terms_by_hand():
    """Each pod's nose gives 2·A_pod/A_ref and its tail −2·A_pod/A_ref (Barrowman 1967 eq. 3-64), so the
    pods add no net CNα from their bodies, only a couple; their 3-fin sets count as N_pods × (3/2)·CNα1 with
    the pod's radius in K_fb = 1 + r/(s + r)."""
    r = design(pod=[POD])
    (pod,) = r.pods
    a_ref = r.reference_area
    comps = {c.name: c for c in barrowman(r).components}
    assert comps["side pods: nose"].cn_alpha == pytest.approx(2 * 2 * math.pi * 0.01**2 / a_ref)
    assert comps["side pods: transition"].cn_alpha == pytest.approx(-2 * 2 * math.pi * 0.01**2 / a_ref)
    fins = pod.fins[0]
    assert fins.body_radius == pytest.approx(0.01) and fins.x_root_le == pytest.approx(0.2)
    one_pod = fin_component(fins, a_ref, 0.3)
    single = fin_component(dataclasses.replace(fins, count=1, roll=math.pi / 2), a_ref, 0.3)
    assert one_pod.cn_alpha == pytest.approx(1.5 * single.cn_alpha)
    assert comps["side pods: 3 trapezoidal fins"].cn_alpha == pytest.approx(2 * one_pod.cn_alpha)
    # Mass: each pod's tube ρπ(ro² − ri²)L, twice.
    names = {p.name: p for p in structure_parts(r)}
    assert names["side pods: body"].mass == pytest.approx(2 * 700 * math.pi * (0.01**2 - 0.0095**2) * 0.06)
    assert names["side pods: body"].cg == pytest.approx(0.18 + 0.03)


def test_two_fin_pod_sets_follow_their_roll():
    """OpenRocket's per-fin CNα1·sin²(θ − φ): a pod at roll 0 carrying 2 fins at 90° (a horizontal tail)
    lifts fully at roll 0 and not at all edge-on (extra roll 90°)."""
    pod = {"name": "tail", "count": 1, "offset": 30, "position": 360,
           "fins": [{"count": 2, "root_chord": 30, "tip_chord": 15, "span": 15, "thickness": 2, "density": 500,
                     "roll": 90, "position": 370}]}
    r = design(pod=[pod], fins=[{"count": 4, "root_chord": 60, "tip_chord": 30, "span": 40, "thickness": 3,
                                 "density": 500}])
    fins = r.pods[0].fins[0]
    single = fin_component(dataclasses.replace(fins, count=1, roll=math.pi / 2), r.reference_area, 0.3)
    level = {c.name: c for c in barrowman(r, roll=0.0).components}["tail: 2 trapezoidal fins"]
    edge_on = {c.name: c for c in barrowman(r, roll=math.pi / 2).components}["tail: 2 trapezoidal fins"]
    assert fins.body_radius == 0.0                             # no pod body: no fin–body interference
    assert level.cn_alpha == pytest.approx(2 * single.cn_alpha)
    assert edge_on.cn_alpha == pytest.approx(0.0, abs=1e-12)
    assert barrowman(r).cp <= barrowman(r, roll=0.0).cp        # the least-stable roll governs the analysis


def test_side_outline_and_high_alpha_include_tubes_and_pods():
    plain = design()
    tubes = design(tube_fins=[{"count": 6, "length": 70, "thickness": 0.4, "density": 900}])
    pods = design(pod=[POD])
    # Six 40 mm tubes at roll 0 (tube at 0°, 60°, …): their shadow spans ±(2R + R) beside the tail.
    assert outline(tubes).bounds[3] == pytest.approx(0.06)
    assert outline(tubes).area > outline(plain).area + 0.07 * 0.04
    assert outline(pods, 0.0).bounds[3] == pytest.approx(0.035 + 0.01 + 0.015, rel=1e-3)   # pod at 0°: its fin up
    for r in (tubes, pods):
        m = alpha_model(r)
        assert m.cp0 == pytest.approx(barrowman(r).cp)
        assert m.cn(math.pi / 2)[()] > alpha_model(plain).cn(math.pi / 2)[()]


def test_design_file_errors_name_the_field():
    with pytest.raises(InputError, match=r"tube_fins\[0\]\.thickness: missing"):
        design(tube_fins=[{"count": 6, "length": 70, "density": 900}])
    with pytest.raises(InputError, match=r"tube_fins\[0\]\.count: 0 is outside 1–32"):
        design(tube_fins=[{"count": 0, "length": 70, "thickness": 0.4, "density": 900}])
    with pytest.raises(InputError, match=r"pod\[0\]\.offset: missing"):
        design(pod=[{k: v for k, v in POD.items() if k != "offset"}])
    with pytest.raises(InputError, match=r"pod\[0\]\.component\[1\]\.kind: a nose cone must be the first"):
        design(pod=[{**POD, "component": [POD["component"][1], POD["component"][0]]}])
    with pytest.raises(InputError, match=r"pod\[0\]\.position: puts the pod behind"):
        design(pod=[{**POD, "position": 350}])


# --- against OpenRocket's stored results -------------------------------------------------------------------
@pytest.mark.parametrize("path", [TUBE_FIN, PODS], ids=lambda p: p.stem)
def test_cg_and_cp_agree_with_openrocket(path):
    """CG within 0.5 % of the length, CP (with OpenRocket's body lift at its stored α, at its unrolled flight)
    within 1 %: before tube fins and pods were modelled the CPs were 47 % and 7.6 % of the length off."""
    rocket = load(path)
    c = compare_with_openrocket(analyze(rocket)).extras["openrocket"]
    assert abs(c["difference"]["cg"]) < 0.005 * rocket.length
    assert abs(c["cp_with_body_lift_difference"]) < 0.01 * rocket.length
    assert "not modelled" not in " ".join(rocket.warnings)


def stored_simulations(path):
    root = container.parse(str(path))
    motor_of = {m.get("configid"): (m.findtext("designation"), float(m.findtext("delay")), m.findtext("manufacturer"))
                for m in root.iter("motor")}
    for sim in root.find("simulations"):
        cond = sim.find("conditions")
        yield motor_of[cond.findtext("configid")], float(cond.findtext("launchrodlength")), sim.find("flightdata")


def test_tube_fin_rocket_flies_as_openrocket():
    """OpenRocket's stored flight: 282.2 m (windtunnel before tube fins: 548 m, +94 %); its stored drag
    coefficient at the first points of the climb 1.79 (ours before: 0.60)."""
    base = load(TUBE_FIN)
    ((designation, delay, maker), rail, data), = stored_simulations(TUBE_FIN)
    motor, d = motors.find(f"{designation}-{delay:g}", maker)
    flight = fly(dataclasses.replace(base, motor=MotorMount(motor, base.motor.x_aft, d)), Launch(rail_length=rail))
    assert flight.apogee.altitude == pytest.approx(float(data.get("maxaltitude")), rel=0.05)
    branch = data.find("databranch")
    types = branch.get("types").split(",")
    model = drag_mod.build(base)
    for point in branch.findall("datapoint")[20:60:10]:
        row = dict(zip(types, point.text.split(",")))
        mach, reynolds, stored = (float(row[k]) for k in ("Mach number", "Reynolds number", "Drag coefficient"))
        if mach > 0.05:
            assert model.cd(mach, reynolds) == pytest.approx(stored, rel=0.05)


def test_tubes_that_do_not_touch_are_warned_about():
    touching = analyze(design(tube_fins=[{"count": 6, "length": 70, "thickness": 0.4, "density": 900}]))
    apart = analyze(design(tube_fins=[{"count": 6, "length": 70, "thickness": 0.4, "density": 900,
                                       "diameter": 30}]))
    assert not any("tubes are" in w for w in touching.warnings)
    # Neighbours' axes 2(R + r)·sin(π/6) = R + r = 35 mm apart, tubes 30 mm wide: a 5 mm gap.
    assert any("tubes are 5.0 mm apart" in w for w in apart.warnings)


def test_exported_mesh_carries_tubes_and_pods(tmp_path):
    from windtunnel.meshing import rocket_mesh
    tubes = rocket_mesh(design(tube_fins=[{"count": 6, "length": 70, "thickness": 0.4, "density": 900}]))
    assert abs(tubes[..., 1]).max() == pytest.approx(0.06, rel=2e-3)          # the tubes' outer edge, 3R out
    assert tubes[..., 0].min() == 0.0 and tubes[..., 0].max() == pytest.approx(0.4)
    pods = rocket_mesh(design(pod=[POD]))
    # Pod 1 at roll 0 (+y), its first fin pointing +y too: 35 mm + 10 mm pod radius + 15 mm span.
    assert pods[..., 1].max() == pytest.approx(0.06, rel=2e-3)


def test_a_pod_inside_a_pod_makes_the_analysis_incomplete(tmp_path):
    from test_ork_components import nose, ork_xml, tube
    inner = ("<podset><name>Inner</name><instancecount>1</instancecount><radiusoffset method='free'>0.01"
             "</radiusoffset><subcomponents>" + tube(name="Inner body", length=0.02, radius="0.003") +
             "</subcomponents></podset>")
    pod = ("<podset><name>Outer</name><instancecount>2</instancecount><radiusoffset method='relative'>0.01"
           "</radiusoffset><axialoffset method='top'>0.1</axialoffset><subcomponents>"
           + tube(name="Pod body", length=0.05, radius="0.008", children=inner) + "</subcomponents></podset>")
    path = tmp_path / "nested.ork"
    path.write_text(ork_xml(nose() + tube(children=pod)), encoding="utf-8")
    rocket = load(path)
    (outer,) = rocket.pods
    assert outer.radial_offset == pytest.approx(0.01 + 0.02 + 0.008)   # relative: offset + body R + pod r
    assert analyze(rocket).verdict == "incomplete"
    assert any("a pod inside a pod" in reason for reason in rocket.incomplete)


def test_pod_skin_friction_agrees_with_openrocket():
    """OpenRocket's stored friction drag coefficient through the C6 flight (0.43) counts the pods' skin;
    ours with the pods agrees within 3 %, without them it is 10 % low. (The pressure drag still differs by
    the fins' cross-sections, which the .ork gives per fin set.)"""
    rocket = load(PODS)
    root = container.parse(str(PODS))
    branch = root.find("simulations")[2].find("flightdata/databranch")
    types = branch.get("types").split(",")
    with_pods, without = drag_mod.build(rocket), drag_mod.build(dataclasses.replace(rocket, pods=()))
    checked = 0
    for point in branch.findall("datapoint")[50:400:50]:
        row = dict(zip(types, point.text.split(",")))
        mach, reynolds, stored = (float(row[k]) for k in ("Mach number", "Reynolds number",
                                                           "Friction drag coefficient"))
        if mach < 0.05:
            continue
        checked += 1
        assert with_pods.terms(mach, reynolds).friction == pytest.approx(stored, rel=0.03)
        assert without.terms(mach, reynolds).friction < 0.93 * stored
    assert checked >= 4
