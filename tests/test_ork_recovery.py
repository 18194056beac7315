"""OpenRocket recovery gear and the values around it, as OpenRocket reads and flies them: a streamer's own C_D
estimate, two parachutes at one event, a main alone at its altitude, numbers refused with their part and field,
an unreadable motor delay, a mass component's sign and a material of the wrong kind.

Each variant is OpenRocket's simple model rocket (tests/data/ork) edited as a tester edited it by hand.
"""
from __future__ import annotations

import copy
import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from windtunnel import analyze, load
from windtunnel.errors import InputError
from windtunnel.inputs.ork import container
from windtunnel.mass import combine, structure_parts

SIMPLE = Path(__file__).parent / "data" / "ork" / "a-simple-model-rocket.ork"


def _edited(tmp_path: Path, edit, name: str = "edited.ork") -> Path:
    """The simple model rocket with ``edit(root)`` applied, written as plain XML."""
    root = container.parse(SIMPLE)
    edit(root)
    path = tmp_path / name
    path.write_text(ET.tostring(root, encoding="unicode"), encoding="utf-8")
    return path


def _chute(root):
    return next(root.iter("parachute"))


def _parent_of(root, child):
    return next(p for p in root.iter() if child in list(p))


def _set(el, tag: str, text: str) -> None:
    (el.find(tag) if el.find(tag) is not None else ET.SubElement(el, tag)).text = text


def _streamer(cd: str = "auto"):
    """The tester's streamer in place of the parachute: 1.0 m × 0.1 m of 35 g/m² polyethylene."""
    def edit(root):
        chute = _chute(root)
        parent = _parent_of(root, chute)
        streamer = ET.Element("streamer")
        for tag in ("name", "axialoffset", "position", "packedlength", "packedradius", "deployevent",
                    "deployaltitude", "deploydelay"):
            if chute.find(tag) is not None:
                streamer.append(copy.deepcopy(chute.find(tag)))
        streamer.find("name").text = "Streamer"
        ET.SubElement(streamer, "cd").text = cd
        ET.SubElement(streamer, "material", type="surface", density="0.035").text = "Polyethylene"
        ET.SubElement(streamer, "striplength").text = "1.0"
        ET.SubElement(streamer, "stripwidth").text = "0.1"
        parent.insert(list(parent).index(chute), streamer)
        parent.remove(chute)
    return edit


def _checks(run_cli, path, *args) -> dict:
    code, out, err = run_cli("analyze", path, "--json", *args)
    assert code in (0, 1), err
    data = json.loads(out)
    return {c["name"]: c for c in data["checks"]} | {"ready": data["ready"]}


def test_an_auto_streamer_flies_at_openrockets_own_estimate(tmp_path, run_cli):
    """A streamer whose cd is "auto" flew at the 0.3 once assumed and landed at 5.5 m/s, a go; OpenRocket flies
    Streamer.getComponentCD, 0.034·((ρ + 0.025)/0.105)·(L + 1)/L = 0.039 here, which lands it at 15.2 m/s: as the
    same streamer with that cd typed in does, a no-go, the estimate said where the descent is."""
    auto, typed = _edited(tmp_path, _streamer(), "auto.ork"), _edited(tmp_path, _streamer("0.0389"), "typed.ork")
    rocket = load(auto)
    estimate = 0.034 * ((0.035 + 0.025) / 0.105) * (1.0 + 1) / 1.0
    assert rocket.recovery.kind == "streamer" and rocket.recovery.cd == pytest.approx(estimate, rel=1e-12)
    assert estimate == pytest.approx(0.0389, abs=1e-4)
    assert any("its cd is auto: flown at 0.039, OpenRocket's estimate" in w for w in rocket.warnings)
    flown, given = _checks(run_cli, auto), _checks(run_cli, typed)
    assert flown["descent_rate"]["value"] == pytest.approx(given["descent_rate"]["value"], rel=2e-3)
    assert flown["descent_rate"]["value"] == pytest.approx(15.2, abs=0.1) and flown["descent_rate"]["status"] == "fail"
    assert flown["ready"] == "no-go"
    assert "C_D 0.0389 is OpenRocket's estimate for its 1 m length and 35 g/m² Polyethylene" in \
        flown["descent_rate"]["message"]
    assert "OpenRocket's estimate" not in given["descent_rate"]["message"]   # a cd typed in is the file's own
    # export writes what is flown: the estimate, said so
    out = tmp_path / "auto.toml"
    code, _, err = run_cli("export", auto, "-o", out)
    assert code == 0, err
    assert load(out).recovery.cd == pytest.approx(estimate, rel=1e-12)
    assert "OpenRocket's estimate" in out.read_text()


def test_the_streamer_estimate_is_clamped_as_openrockets():
    """Streamer.MAX_COMPUTED_CD: a short strip of heavy material is estimated at most 0.4."""
    from windtunnel.flight.recovery import streamer_cd
    assert streamer_cd(0.05, 0.067) == 0.4   # 0.034·(0.092/0.105)·21 = 0.63 unclamped
    assert streamer_cd(2.0, 0.067) == pytest.approx(0.034 * (0.092 / 0.105) * 1.5, rel=1e-12)


def test_a_design_files_streamer_without_cd_says_the_cd_assumed(tmp_path, run_cli):
    """A design file cannot give a streamer's material: it flies OpenRocket's estimate for the strip in its default
    ripstop nylon (it flew 0.3, five times as much drag), said assumed."""
    auto = _edited(tmp_path, _streamer(), "auto.ork")
    design = tmp_path / "streamer.toml"
    assert run_cli("export", auto, "-o", design)[0] == 0
    text = "\n".join(line for line in design.read_text().splitlines() if not line.startswith("cd = 0.03"))
    design.write_text(text)
    rocket = load(design)
    from windtunnel.flight.recovery import streamer_cd
    assert rocket.recovery.kind == "streamer" and rocket.recovery.cd == streamer_cd(rocket.recovery.length, 0.067)
    message = _checks(run_cli, design)["descent_rate"]["message"]
    assert "C_D 0.0596 is assumed (none given): OpenRocket's estimate for a 1 m strip of ripstop nylon (its " \
           "default material); give its cd" in message, message
    code, out, _ = run_cli("fly", design)
    assert code == 0 and "warning: Its streamer's C_D 0.0596 is assumed (none given)" in out


@pytest.mark.parametrize("tag,text,said", [
    ("cd", "-1", "parachute 'Parachute'.cd: -1 is outside 0.01–5 (a drag coefficient)"),
    ("cd", "0", "parachute 'Parachute'.cd: 0 is outside 0.01–5"),
    ("cd", "nan", "parachute 'Parachute'.cd: not a finite number"),
    ("diameter", "0.0", "parachute 'Parachute'.diameter: must be > 0 (got 0 m)"),
    ("diameter", "-0.3", "parachute 'Parachute'.diameter: must be ≥ 0"),
    ("linecount", "100000", "parachute 'Parachute'.linecount: 100000 shroud lines is outside 0–64"),
    ("linecount", "2.5", "parachute 'Parachute'.linecount: is 2.5, not a whole number"),
])
def test_a_recovery_number_out_of_reason_is_refused_naming_its_part_and_field(tmp_path, tag, text, said):
    """A parachute cd of -1 was loaded and analyze stopped on "motor: math domain error" (fly fell free at 52 m/s
    under it); every number the descent takes from the file is refused in one line, naming it."""
    path = _edited(tmp_path, lambda root: _set(_chute(root), tag, text))
    with pytest.raises(InputError) as exc:
        load(path)
    assert said in str(exc.value) and "\n" not in str(exc.value)


def test_a_streamer_of_no_width_is_refused(tmp_path):
    def edit(root):
        _streamer()(root)
        next(root.iter("streamer")).find("stripwidth").text = "0"
    with pytest.raises(InputError, match=r"streamer 'Streamer'\.stripwidth: must be > 0"):
        load(_edited(tmp_path, edit))


def _second_chute(root, **changes):
    chute = _chute(root)
    parent = _parent_of(root, chute)
    other = copy.deepcopy(chute)
    other.find("name").text = "Parachute 2"
    for tag, text in changes.items():
        _set(other, tag, text)
    parent.insert(list(parent).index(chute) + 1, other)


def test_two_parachutes_at_one_event_are_flown_together(tmp_path, run_cli):
    """Two parachutes at the ejection: only the first was flown (4.40 m/s), with a warning; OpenRocket flies every
    deployed device, their C_D·A adding (BasicLandingStepper), so the two 300 mm canopies land it at 4.40/√2
    (memo eq. 26, V ∝ 1/√(C_D·S)): as against the same rocket with its second set never to open."""
    one = _edited(tmp_path, lambda root: _second_chute(root, deployevent="never"), "one.ork")
    two = _edited(tmp_path, _second_chute, "two.ork")
    rocket = load(two)
    assert len(rocket.recovery.together) == 1 and rocket.recovery.together[0].diameter == 0.3
    assert any(w.startswith("'Parachute' and 'Parachute 2' open together at the motor's ejection: flown together")
               for w in rocket.warnings)
    assert not any("recovery devices; descent uses" in w for w in rocket.warnings)
    single, both = (_checks(run_cli, p)["descent_rate"]["value"] for p in (one, two))
    assert analyze(load(two)).burnout.mass == analyze(load(one)).burnout.mass
    assert both == pytest.approx(single / math.sqrt(2), rel=2e-3)
    assert both == pytest.approx(3.1, abs=0.05) and single == pytest.approx(4.40, abs=0.01)
    # export writes one canopy of their drag area (a design file gives one device per event)
    out = tmp_path / "two.toml"
    assert run_cli("export", two, "-o", out)[0] == 0
    assert load(out).recovery.diameter == pytest.approx(0.3 * math.sqrt(2), rel=1e-12)


def test_a_parachute_at_another_event_is_still_not_flown_and_said(tmp_path):
    """A second parachute at apogee beside one at the ejection: they do not open together; the descent is the
    larger's, said as before."""
    rocket = load(_edited(tmp_path, lambda root: _second_chute(root, deployevent="apogee", diameter="0.2")))
    assert rocket.recovery.together == () and rocket.recovery.diameter == 0.3
    assert "2 recovery devices; descent uses 'Parachute' at the motor's ejection; with no charge (a plugged motor) " \
        "'Parachute 2' at apogee, as OpenRocket opens each at its own event" in rocket.warnings


def _plugged(root):
    for delay in root.iter("delay"):   # every configuration's motor sold plugged: no ejection charge
        delay.text = "none"


def test_a_plugged_motor_flies_the_device_set_to_apogee(tmp_path, run_cli):
    """A plugged C6 with its parachute at the ejection and a second at apogee: the apogee one was dropped and the
    rocket read "Nothing deploys before landing ... set its deployment event to apogee" (53 m/s ballistic) though
    one already is, and OpenRocket opens it. Now the device a plugged motor opens is flown, as the same rocket with
    only that one; a motor with a charge (--motor C6-5) flies the parachute at the ejection, as before."""
    def both(root):
        _plugged(root)
        _second_chute(root, deployevent="apogee", diameter="0.2")

    def alone(root):
        both(root)
        _set(_chute(root), "deployevent", "never")
    path, only = _edited(tmp_path, both, "both.ork"), _edited(tmp_path, alone, "alone.ork")
    rocket = load(path)
    assert rocket.recovery.deploy == "apogee" and rocket.recovery.diameter == 0.2
    flown, single = _checks(run_cli, path), _checks(run_cli, only)
    assert "deployment" not in flown and flown["deployment_speed"]["status"] == "pass"   # (was "Nothing deploys")
    assert flown["descent_rate"]["value"] == single["descent_rate"]["value"]
    charged = _checks(run_cli, path, "--motor", "C6-5")
    unplugged = _checks(run_cli, _edited(tmp_path, lambda root: _second_chute(root, deployevent="apogee",
                                                                             diameter="0.2"), "charged.ork"))
    assert charged["descent_rate"]["value"] == unplugged["descent_rate"]["value"] != single["descent_rate"]["value"]
    assert load(_edited(tmp_path, lambda root: _second_chute(root, deployevent="apogee", diameter="0.2"),
                        "c.ork")).recovery.diameter == 0.3


def test_a_main_alone_at_its_altitude_says_nothing_deploys_at_apogee(tmp_path, run_cli):
    """One parachute deploying at 200 m: ejection_delay said "The ejection at apogee fires within 0.05 s of apogee"
    though nothing deploys there, and the C6-3's motor_charge "where the recovery is to deploy at apogee"."""
    path = _edited(tmp_path, lambda root: _set(_chute(root), "deployevent", "altitude"))
    delay = _checks(run_cli, path)["ejection_delay"]
    assert delay["status"] == "info" and delay["message"].startswith(
        "Nothing deploys at apogee: the main waits for its 200 m on the way down")
    charge = _checks(run_cli, path, "--config", "3")["motor_charge"]
    assert "the C6-3's fires 2.96 s before apogee" in charge["message"]
    assert "where the main is to deploy at 200 m on the way down (electronics)" in charge["message"]
    assert "deploy at apogee" not in charge["message"]


def test_an_unreadable_motor_delay_is_flown_plugged_as_openrocket_reads_it(tmp_path, run_cli):
    """<delay>five</delay>: the configuration was named [C6-P] yet 5 s was flown, "none given". OpenRocket's
    MotorHandler ignores the text and assumes no ejection charge: so it is flown and named, with a warning."""
    def edit(root):
        for motor in root.iter("motor"):
            if motor.findtext("delay") == "5.0":
                motor.find("delay").text = "five"
    rocket = load(_edited(tmp_path, edit))
    assert rocket.motor_configuration.name == "[C6-P]" and rocket.motor.delay is None
    assert rocket.motor.motor.delays == ("P",)
    assert any("its motor's <delay> 'five' is no number of seconds: flown plugged" in w for w in rocket.warnings)
    checks = _checks(run_cli, _edited(tmp_path, edit, "again.ork"))
    assert checks["deployment"]["status"] == "fail" and "none given" not in json.dumps(checks)


@pytest.mark.parametrize("text,delay,plugged", [("NaN", None, True), ("1_0", None, True), ("5d", 5.0, False),
                                               ("Infinity", None, True), ("-3", "refused", False),
                                               ("-Infinity", "refused", False)])
def test_a_motor_delay_is_parsed_as_openrockets_double_parse(tmp_path, text, delay, plugged):
    """OpenRocket reads <delay> with Java's Double.parseDouble (MotorHandler): NaN, or text it cannot parse, is
    "Motor delay not specified, assuming no ejection charge" (plugged), "Infinity" is PLUGGED_DELAY. Python's float
    read "1_0" as a 10 s delay (NaN, so plugged, there) and "5d" as no number (5 s there); "-3" flew GO with a delay
    firing 7.8 s before apogee and "-Infinity" picked the C6's 5 s: a negative delay is refused now."""
    def edit(root):
        for motor in root.iter("motor"):
            if motor.findtext("delay") == "5.0":
                motor.find("delay").text = text
    if delay == "refused":
        with pytest.raises(InputError, match=r"ejection delay is ≥ 0 s after burnout") as error:
            load(_edited(tmp_path, edit))
        assert error.value.field == "motor in 'Inner Tube'.delay"
        return
    rocket = load(_edited(tmp_path, edit))
    assert rocket.motor.delay == delay and (rocket.motor.motor.delays == ("P",)) == plugged
    said = any(f"its motor's <delay> '{text}' is no number of seconds: flown plugged" in w for w in rocket.warnings)
    assert said == (plugged and text != "Infinity")


def test_a_negative_mass_is_said_in_grams_and_kilograms(tmp_path):
    def edit(root):
        wadding = next(e for e in root.iter("masscomponent") if e.findtext("name") == "Wadding")
        wadding.find("mass").text = "-0.002"
    with pytest.raises(InputError) as exc:
        load(_edited(tmp_path, edit))
    assert "masscomponent 'Wadding'.mass: must be ≥ 0 (got -2 g, -0.002 kg)" in str(exc.value)


def test_a_surface_material_on_a_body_tube_is_openrockets_default_said(tmp_path):
    """A body tube given Ripstop nylon (0.067 kg/m²) was refused as "0.067 kg/m³ is outside 5–25000 kg/m³".
    OpenRocket's MaterialSetter ignores a material of another type ("Illegal material type specified") and keeps
    the component's default, Cardboard: the reference's own tube is Cardboard, so the rocket is the plain one."""
    def edit(root):
        tube = next(e for e in root.iter("bodytube") if e.findtext("name") == "Body tube")
        material = tube.find("material")
        material.set("type", "surface")
        material.set("density", "0.067")
        material.text = "Ripstop nylon"
    rocket = load(_edited(tmp_path, edit))
    assert any(w.startswith("Body tube: its <material> is a surface material ('Ripstop nylon', 0.067 kg/m²) where a "
                            "bulk one (kg/m³) is needed; OpenRocket ignores it") and "Cardboard (680 kg/m³)" in w
               for w in rocket.warnings)
    assert combine(structure_parts(rocket)).mass == pytest.approx(combine(structure_parts(load(SIMPLE))).mass,
                                                                  rel=1e-12)


def test_a_cd_above_any_canopys_on_a_parachute_opening_beside_another_is_judged_at_the_highest_real_one(tmp_path,
                                                                                                       run_cli):
    """The cd ceiling (0.95 on a canopy's nominal diameter) looked only at the device the rocket lands under, never at
    one opening beside it (``Recovery.together``): a second 300 mm canopy at the memo's 1.3 beside the first at 0.8
    landed the simple model rocket at 2.9 m/s, a pass. Now it warns, with the rate at 0.8 (v ∝ 1/√ΣC_D·S, memo eq. 26:
    the two canopies' 3.1 m/s at 0.8 each)."""
    plain = _checks(run_cli, _edited(tmp_path, _second_chute, "plain.ork"))["descent_rate"]
    high = _checks(run_cli, _edited(tmp_path, lambda root: _second_chute(root, cd="1.3"), "high.ork"))["descent_rate"]
    assert plain["status"] == "pass" and "above any" not in plain["message"]
    assert high["status"] == "warn" and "cd of 1.3 on its nominal diameter (opening beside its parachute), above any " \
        "canopy's" in high["message"], high
    at_usual = float(high["message"].split("it lands at about ")[1].split(" m/s")[0])
    assert at_usual == pytest.approx(high["value"] * math.sqrt((0.8 + 1.3) / 1.6), abs=0.06)
    assert at_usual == pytest.approx(plain["value"], abs=0.06)
