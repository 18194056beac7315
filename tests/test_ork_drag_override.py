"""A drag coefficient typed in for an OpenRocket component (``<overridecd>``), flown as OpenRocket flies it.

OpenRocket's BarrowmanCalculator (22.02+) leaves a component whose C_D is overridden out of its friction,
pressure and base drag and adds the typed-in value, on the rocket's reference area, at every Mach; with
"override subcomponents" every part inside it is left out too, its own override with it. The cases are
OpenRocket's own OverrideTest.testCDAncestorOverrides on the Estes Alpha III-like script rocket (a cone, a tube,
three fins), and a reference .ork's stage overridden whole, flown against ``fly --cd`` of the same value.
"""
from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from test_ork_third_party import sparse_xml, write

from windtunnel import load
from windtunnel.flight import drag as drag_mod
from windtunnel.model import DragOverride

SIMPLE = Path(__file__).parent / "data" / "ork" / "a-simple-model-rocket.ork"   # OpenRocket 23.09, stored flights
TWO_STAGE = SIMPLE.parent / "two-stage-high-power-rocket.ork"
MACHS = (0.05, 0.3, 0.6, 0.9, 1.2, 2.0)


def _overridden(text: str, tag: str, cd: float, inside: bool) -> str:
    """``text`` with the first <tag>'s C_D typed in (and its subcomponents' with ``inside``), as OpenRocket
    23.09+ saves it."""
    root = ET.fromstring(text)
    el = next(e for e in root.iter(tag) if e.find("name") is not None)   # a component, not a configuration's <stage>
    ET.SubElement(el, "overridecd").text = repr(cd)
    ET.SubElement(el, "overridesubcomponentscd").text = "true" if inside else "false"
    return ET.tostring(root, encoding="unicode")


def _reynolds(rocket, mach: float) -> float:
    return mach * 340.3 * drag_mod.aerodynamic_length(rocket) / 1.46e-5


def test_a_stage_typed_in_with_its_subcomponents_is_that_cd_at_every_mach(tmp_path):
    # OverrideTest: "total CD should be overrideCD of sustainer", the body tube's own override (inside it) unused.
    text = _overridden(_overridden(sparse_xml(), "bodytube", 0.25, True), "stage", 0.5, True)
    rocket = load(write(tmp_path, text))
    assert rocket.drag_overrides == (DragOverride("Sustainer", 0.5),)
    assert all(p.drag_given for p in rocket.body + rocket.fins)
    model = drag_mod.build(rocket)
    for mach in MACHS:
        assert model.cd(mach, _reynolds(rocket, mach)) == 0.5
        assert model.terms(mach, _reynolds(rocket, mach)).total == pytest.approx(0.5, abs=1e-15)
    said = " ".join(rocket.warnings)
    assert "Body: its drag coefficient override is not used: Sustainer's covers every part inside it" in said
    assert "Sustainer: drag coefficient 0.5 typed in" in said and "it and every part inside it" in said


def test_a_tube_typed_in_under_a_stage_typed_in_alone_adds_both_and_the_noses_own(tmp_path):
    """OverrideTest, the stage's subcomponents flag off: the rocket's C_D is the stage's override + the body tube's
    (which covers its fins) + the nose cone's own drag. The cone's own, by hand at Mach 0.3 (Niskanen 2013 §3.4):
    turbulent C_f = 1/(1.50 ln Re − 5.6)² (1 − 0.1 M²), not below 0.032 (R_s/L)^0.2 (1 − 0.1 M²) of regular paint
    (60 µm), on its lateral area π R √(R² + L²) × (1 + 1/(2 f_B)), f_B = L/d over the bodies it builds (the cone
    alone: OpenRocket's calculateFrictionCD), plus Hoerner's 0.8 sin²φ on its base annulus (tan φ = R/L); no base
    drag (the tube behind it is as wide) and no stagnation (a pointed tip)."""
    text = _overridden(_overridden(sparse_xml(), "bodytube", 0.25, True), "stage", 0.5, False)
    rocket = load(write(tmp_path, text))
    assert {o.name: o.cd for o in rocket.drag_overrides} == {"Body": 0.25, "Sustainer": 0.5}
    nose, tube = rocket.body
    assert not nose.drag_given and tube.drag_given and rocket.fins[0].drag_given
    mach, R, L = 0.3, 0.0125, 0.1
    re = _reynolds(rocket, mach)
    squeeze = 1 - 0.1 * mach**2
    cf = max(1 / (1.50 * math.log(re) - 5.6) ** 2, 0.032 * (60e-6 / drag_mod.aerodynamic_length(rocket)) ** 0.2)
    friction = cf * squeeze * math.pi * R * math.hypot(R, L) * (1 + 1 / (2 * L / (2 * R))) / (math.pi * R**2)
    pressure = 0.8 * math.sin(math.atan2(R, L)) ** 2
    assert drag_mod.build(rocket).cd(mach, re) == pytest.approx(0.5 + 0.25 + friction + pressure, rel=2e-3)


def test_a_tube_typed_in_alone_keeps_its_fins_drag(tmp_path):
    # Without "override subcomponents" the tube's own drag goes; its fins keep theirs (OverrideTest.testOverriddenBy:
    # a tube overridden for itself only overrides nothing inside it).
    plain = load(write(tmp_path, sparse_xml(), "plain.ork"))
    alone = load(write(tmp_path, _overridden(sparse_xml(), "bodytube", 0.0, False), "alone.ork"))
    whole = load(write(tmp_path, _overridden(sparse_xml(), "bodytube", 0.0, True), "whole.ork"))
    assert alone.body[1].drag_given and not alone.fins[0].drag_given and whole.fins[0].drag_given
    re = _reynolds(plain, 0.3)
    cds = [drag_mod.build(r).cd(0.3, re) for r in (plain, alone, whole)]
    assert cds[0] > cds[1] > cds[2] > 0      # the tube's friction and base gone; then the fins' too; the nose's left
    terms = drag_mod.build(plain).terms(0.3, re)
    assert cds[1] - cds[2] == pytest.approx(terms.fin_edges + _fin_friction(plain, re, 0.3), rel=1e-9)


def _fin_friction(rocket, re, mach):
    """The fins' friction term alone: the build-up's friction with the fins only (every body part typed in)."""
    from dataclasses import replace
    bodiless = replace(rocket, body=tuple(replace(s, drag_given=True) for s in rocket.body))
    return drag_mod.build(bodiless).terms(mach, re).friction


def test_an_inner_parts_override_is_not_used_and_said(tmp_path):
    tube = "<innertube><name>Mount</name><length>0.07</length><overridecd>0.3</overridecd></innertube>"
    rocket = load(write(tmp_path, sparse_xml(tube)))
    assert rocket.drag_overrides == ()
    assert any("Mount: its drag coefficient override (<overridecd> 0.3) is not used" in w for w in rocket.warnings)


def test_a_typed_in_cd_out_of_range_is_one_line(tmp_path, run_cli):
    path = write(tmp_path, _overridden(sparse_xml(), "bodytube", 50.0, False))
    code, out, err = run_cli("analyze", path)
    assert code == 2 and "Traceback" not in err and "Body.overridecd" in err and "0–5" in err


def test_a_reference_stage_typed_in_whole_flies_as_fly_cd_does(tmp_path, run_cli):
    """A reference .ork's stage given C_D 1.2 for all its parts: the build-up is 1.2 at every Mach, and the
    flight's apogee is `fly --cd 1.2`'s (another path through the code: drag.ConstantDrag)."""
    from windtunnel.inputs.ork import container
    root = container.parse(SIMPLE)
    path = write(tmp_path, _overridden(ET.tostring(root, encoding="unicode"), "stage", 1.2, True), "simple.ork")
    rocket = load(path)
    assert drag_mod.build(rocket).cd(0.4, _reynolds(rocket, 0.4)) == 1.2
    typed, measured = (json.loads(run_cli("fly", path, "--json", *extra)[1])["flight"]
                       for extra in ((), ("--cd", "1.2")))
    plain = json.loads(run_cli("fly", SIMPLE, "--json")[1])["flight"]
    assert typed["apogee"] == measured["apogee"]                    # time, altitude, speed
    assert typed["apogee"]["altitude"] != pytest.approx(plain["apogee"]["altitude"], rel=1e-2)


def test_a_typed_in_cd_is_not_lost_in_a_design_file(tmp_path, run_cli):
    # A design file builds every part's drag: written from the .ork it would fly another rocket, so it is refused.
    path = write(tmp_path, _overridden(sparse_xml(), "bodytube", 0.3, False))
    code, out, err = run_cli("export", path, "-o", tmp_path / "out.toml")
    assert code == 2 and "Body.overridecd" in err and "cannot be written in a design file" in err
    assert not (tmp_path / "out.toml").exists()


def test_a_pod_set_typed_in_counts_once_per_pod_and_covers_its_pods(tmp_path):
    # calculateOverrideCD: instanceCount × getOverrideCD() for the pod set (2 wing pods), its pods' parts left out;
    # a pod's own body tube typed in alone covers that tube only.
    from windtunnel.inputs.ork import container
    from test_ork_stored_flights import PODS
    text = ET.tostring(container.parse(PODS), encoding="unicode")
    pods = load(write(tmp_path, _overridden(text, "podset", 0.1, True), "pods.ork"))
    wing = next(p for p in pods.pods if p.name == "Wing pods")
    assert all(s.drag_given for s in wing.body) and DragOverride("Wing pods", 0.2) in pods.drag_overrides
    assert not any(s.drag_given for s in pods.body)
    whole = load(PODS)
    re = _reynolds(whole, 0.3)
    bare = drag_mod.build(whole).cd(0.3, re) - drag_mod.build(pods).cd(0.3, re) + 0.2   # the wing pods' own drag
    assert bare > 0
    root = ET.fromstring(text)
    tube = next(e for e in root.iter("podset")).find("subcomponents/bodytube")
    ET.SubElement(tube, "overridecd").text = "0.05"
    one = load(write(tmp_path, ET.tostring(root, encoding="unicode"), "tube.ork"))
    wing = next(p for p in one.pods if p.name == "Wing pods")
    assert [s.drag_given for s in wing.body] == [False, True, False]
    assert DragOverride(wing.body[1].name, 0.1) in one.drag_overrides           # 0.05 in each of the 2 pods


def test_a_fin_sets_typed_in_cd_counts_once_per_fin(tmp_path):
    # OpenRocket's InstanceMap holds a fin set once per fin (FinSet.getInstanceCount() = the fin count), and
    # calculateOverrideCD adds instanceCount × getOverrideCD(): 3 fins typed in at 0.1 add 0.3.
    rocket = load(write(tmp_path, _overridden(sparse_xml(), "trapezoidfinset", 0.1, False)))
    assert rocket.drag_overrides == (DragOverride("Fins", pytest.approx(0.3)),) and rocket.fins[0].drag_given
    assert not rocket.body[1].drag_given


def _pods_typed_in(tmp_path, typed: dict, name: str):
    """The pods reference .ork with each named component's C_D typed in (name → (C_D, with its subcomponents))."""
    from windtunnel.inputs.ork import container
    from test_ork_stored_flights import PODS
    root = container.parse(PODS)
    for el in [e for e in root.iter() if e.findtext("name") in typed]:
        cd, inside = typed[el.findtext("name")]
        ET.SubElement(el, "overridecd").text = repr(cd)
        ET.SubElement(el, "overridesubcomponentscd").text = "true" if inside else "false"
    return load(write(tmp_path, ET.tostring(root, encoding="unicode"), name))


def test_a_stage_typed_in_whole_covers_its_pods_too(tmp_path):
    """OpenRocket's isCDOverriddenByAncestor walks up through a pod set: a stage typed in at 0.3 for all its parts
    is 0.3 at every Mach with pod sets inside (before, the pods' own drag came on top: 0.472 at Mach 0.3); the pod
    set's own override is an inner one, not used, and said, as its pod's tube's is under it."""
    rocket = _pods_typed_in(tmp_path, {"Sustainer": (0.3, True), "Wing pods": (0.1, True), "Pod body": (0.05, False)},
                            "stage.ork")
    assert rocket.drag_overrides == (DragOverride("Sustainer", 0.3),)
    assert all(p.drag_given for pod in rocket.pods for p in pod.body + pod.fins)
    model = drag_mod.build(rocket)
    for mach in MACHS:
        assert model.cd(mach, _reynolds(rocket, mach)) == pytest.approx(0.3, abs=1e-15)
    said = " ".join(rocket.warnings)
    for inner, outer in (("Wing pods", "Sustainer"), ("Pod body", "Wing pods")):
        assert f"{inner}: its drag coefficient override is not used: {outer}'s covers every part inside it" in said


def test_a_tube_typed_in_whole_covers_the_pod_sets_it_holds(tmp_path):
    """The Airframe tube holds both pod sets: typed in at 0.3 with its subcomponents, and the nose cone (with its
    cockpit fin) at 0.1 with its own, nothing of the rocket is built: 0.1 + 0.3 at every Mach."""
    rocket = _pods_typed_in(tmp_path, {"Airframe": (0.3, True), "Nose Cone": (0.1, True)}, "tube.ork")
    assert {o.name: o.cd for o in rocket.drag_overrides} == {"Airframe": 0.3, "Nose Cone": 0.1}
    assert [pod.name for pod in rocket.pods] == ["Wing pods", "Horizontal stab pod"]
    assert all(p.drag_given for pod in rocket.pods for p in pod.body + pod.fins)
    model = drag_mod.build(rocket)
    for mach in MACHS:
        assert model.cd(mach, _reynolds(rocket, mach)) == pytest.approx(0.1 + 0.3, abs=1e-15)


def test_a_pod_sets_typed_in_cd_is_said_once_by_name_with_its_pods(tmp_path):
    # The pod set's line names it once and says the count, as a fin set's says its fins; a pod's part, every pod's.
    rocket = _pods_typed_in(tmp_path, {"Wing pods": (0.1, False), "Pod body": (0.05, False)}, "said.ork")
    assert [w[:w.index("):") + 2] for w in rocket.warnings if "typed in" in w] == [
        "Wing pods: Pod body: drag coefficient 0.05 typed in (<overridecd>), counted for each of the 2 pods "
        "(0.05 × 2 = 0.1 in all):",
        "Wing pods: drag coefficient 0.1 typed in (<overridecd>), counted for each of its 2 pods "
        "(0.1 × 2 = 0.2 in all):"]
    assert {o.name: o.cd for o in rocket.drag_overrides} == {"Pod body": 0.1, "Wing pods": 0.2}
    fins = load(write(tmp_path, _overridden(sparse_xml(), "trapezoidfinset", 0.1, False)))
    assert any(w.startswith("Fins: drag coefficient 0.1 typed in (<overridecd>), counted for each of its 3 fins "
                            "(0.1 × 3 = 0.3 in all): ") for w in fins.warnings)


# The script rocket's tube with a lug, and a pod set of two pods reaching 60 mm behind the tail (two 80 mm tubes).
LUG_AND_LONG_PODS = (
    "<launchlug><name>Lug</name><length>0.05</length><radius>0.003</radius></launchlug>"
    "<podset><name>Pods</name><instancecount>2</instancecount><radiusoffset method='free'>0.03</radiusoffset>"
    "<axialoffset method='bottom'>0.06</axialoffset><subcomponents>"
    "<bodytube><name>Pod fore</name><length>0.08</length><radius>0.0095</radius></bodytube>"
    "<bodytube><name>Pod aft</name><length>0.08</length><radius>0.0095</radius></bodytube>"
    "</subcomponents></podset>")


@pytest.mark.parametrize("typed", ["launchlug", "bodytube:Pod fore"])
def test_the_bodys_fineness_is_the_main_bodys_whatever_is_typed_in(tmp_path, typed):
    """f_B = L/d of the body friction's (1 + 1/(2 f_B)) (Niskanen eq. 3.84) is the main body's, nose tip to tail
    (0.4 m), as with nothing typed in, though the pods reach 0.46 m: a lug typed in leaves the body's friction term
    as it was; a pod's fore tube typed in takes its own area out, nothing else. The wetted areas by hand: the cone
    π R √(R² + L²), the tubes 2π r l."""
    tag, _, name = typed.partition(":")
    text = sparse_xml(LUG_AND_LONG_PODS)
    root = ET.fromstring(text)
    el = next(e for e in root.iter(tag) if not name or e.findtext("name") == name)
    ET.SubElement(el, "overridecd").text = "0.2"
    rocket = load(write(tmp_path, ET.tostring(root, encoding="unicode")))
    plain = load(write(tmp_path, text, "plain.ork"))
    assert max(s.x1 for s in plain.pods[0].body) == pytest.approx(0.46)
    R, d = 0.0125, 0.025
    pod_tube = 2 * math.pi * 0.0095 * 0.08
    wet = math.pi * R * math.hypot(R, 0.1) + 2 * math.pi * R * 0.3 + 2 * pod_tube * (1 if name else 2)
    model, re = drag_mod.build(rocket), _reynolds(plain, 0.3)
    assert model.wet_body == pytest.approx(wet * (1 + d / (2 * 0.4)), rel=1e-9)
    if not name:
        assert model.terms(0.3, re).friction == drag_mod.build(plain).terms(0.3, re).friction


def test_the_rockets_own_cd_with_its_subcomponents_is_that_cd_at_every_mach(tmp_path):
    """OpenRocket's Rocket is a ComponentAssembly in every flight configuration (its stage number −1 is active,
    FlightConfiguration.isStageActive): calculateOverrideCD adds its C_D once, and with its subcomponents covered
    every component's own drag and override are left out (isCDOverriddenByAncestor), the stage's among them."""
    text = _overridden(_overridden(sparse_xml(), "stage", 0.5, True), "rocket", 0.7, True)
    rocket = load(write(tmp_path, text))
    name = ET.fromstring(text).findtext("rocket/name")
    assert rocket.drag_overrides == (DragOverride(name, 0.7),)
    assert all(p.drag_given for p in rocket.body + rocket.fins)
    model = drag_mod.build(rocket)
    for mach in MACHS:
        assert model.cd(mach, _reynolds(rocket, mach)) == 0.7
    assert any(w.startswith(f"Sustainer: its drag coefficient override is not used: {name}'s covers")
               for w in rocket.warnings)
    assert not any("ignored" in w and "rocket-level" in w for w in rocket.warnings)   # it was only warned about


def test_the_rockets_own_cd_alone_adds_to_the_drag_of_its_parts(tmp_path):
    # Without its subcomponents the Rocket has no drag of its own to replace: its C_D comes on top of the build-up.
    plain = load(write(tmp_path, sparse_xml(), "plain.ork"))
    rocket = load(write(tmp_path, _overridden(sparse_xml(), "rocket", 0.2, False)))
    assert not any(p.drag_given for p in rocket.body + rocket.fins)
    for mach in MACHS:
        re = _reynolds(plain, mach)
        assert drag_mod.build(rocket).cd(mach, re) == pytest.approx(drag_mod.build(plain).cd(mach, re) + 0.2,
                                                                     abs=1e-12)


def test_a_reference_rocket_typed_in_whole_flies_as_fly_cd_does(tmp_path, run_cli):
    """The reference .ork's Rocket given C_D 1.2 for all its parts flies `fly --cd 1.2`'s apogee (drag.ConstantDrag),
    as its stage given the same does (test_a_reference_stage_typed_in_whole_flies_as_fly_cd_does)."""
    from windtunnel.inputs.ork import container
    text = _overridden(ET.tostring(container.parse(SIMPLE), encoding="unicode"), "rocket", 1.2, True)
    path = write(tmp_path, text, "simple.ork")
    typed, measured = (json.loads(run_cli("fly", path, "--json", *extra)[1])["flight"]
                       for extra in ((), ("--cd", "1.2")))
    plain = json.loads(run_cli("fly", SIMPLE, "--json")[1])["flight"]
    assert typed["apogee"] == measured["apogee"]
    assert typed["apogee"]["altitude"] != pytest.approx(plain["apogee"]["altitude"], rel=1e-2)


def test_the_rockets_own_cd_is_flown_by_the_stages_left_after_separation_and_said(tmp_path):
    # OpenRocket's Rocket is in the sustainer's configuration too: its C_D covers what is left of the stack.
    from windtunnel.inputs.ork import container
    path = write(tmp_path, _overridden(ET.tostring(container.parse(TWO_STAGE), encoding="unicode"), "rocket", 0.6,
                                       True), "two.ork")
    full, top = load(path), load(path, stage=1)
    for rocket in (full, top):
        assert drag_mod.build(rocket).cd(0.3, _reynolds(rocket, 0.3)) == 0.6
    assert any("these stages fly it too after separation" in w for w in top.warnings)
    assert not any("these stages fly it too" in w for w in full.warnings)
