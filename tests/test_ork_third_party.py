""".ork files OpenRocket did not write: web tools, simulators' exports, scripts, older and newer OpenRocket.

Such files leave out what OpenRocket always writes (materials, walls, placements, ids, finishes, motor
configurations). OpenRocket opens them with each component's constructor defaults (core/rocketcomponent:
Cardboard 680 kg/m³, a 2 mm wall, 3 mm fins at the BOTTOM of their tube, mass objects at the TOP, lugs in
the MIDDLE, ...); so must we, saying so, and refuse what it would not read or what is not physical.
The expected numbers are written out by hand: ρ·V of tubes and plates, Barrowman (1967) for the CP.
"""
from __future__ import annotations

import math
import random
import warnings
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from windtunnel import analyze, load
from windtunnel.errors import InputError
from windtunnel.inputs.ork import container
from windtunnel.mass import structure_parts

DATA = Path(__file__).parent / "data" / "ork"
CARDBOARD = 680.0      # OpenRocket's default bulk material (ApplicationPreferences)

# A script's rocket: a conical nose, a tube and trapezoidal fins, with only the shape given.
BARE = """<?xml version="1.0" encoding="utf-8"?>
<openrocket version="{version}" creator="rocket-gen.py 0.3">
  <rocket><name>Script rocket</name>
    <subcomponents><stage><name>Sustainer</name><subcomponents>
      <nosecone><name>Nose</name><length>0.1</length><shape>conical</shape><aftradius>0.0125</aftradius></nosecone>
      <bodytube><name>Body</name><length>0.3</length><radius>0.0125</radius>
        <subcomponents>
          <trapezoidfinset><name>Fins</name><fincount>3</fincount><rootchord>0.05</rootchord>
            <tipchord>0.03</tipchord><height>0.03</height><sweeplength>0.02</sweeplength></trapezoidfinset>
          {extra}
        </subcomponents></bodytube>
    </subcomponents></stage></subcomponents>
  </rocket>
</openrocket>
"""


def write(tmp_path, text: str, name: str = "third.ork") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def sparse_xml(extra: str = "", version: str = "1.10") -> str:
    """The script's rocket, with ``extra`` inside its body tube."""
    return BARE.format(extra=extra, version=version)


def bare(tmp_path, extra: str = "", version: str = "1.10", name: str = "third.ork") -> Path:
    return write(tmp_path, sparse_xml(extra, version), name)


def part(rocket, name):
    return next(p for p in structure_parts(rocket) if p.name == name)


def test_missing_elements_take_openrocket_defaults_and_the_barrowman_cp(tmp_path):
    rocket = load(bare(tmp_path))
    # Body: Cardboard, SymmetricComponent's 2 mm wall: ρπ(R² − (R − t)²)L.
    assert part(rocket, "Body").mass == pytest.approx(CARDBOARD * math.pi * (0.0125**2 - 0.0105**2) * 0.3)
    # Fins: FinSet's 3 mm, Cardboard, three trapezoids of (a + b)/2 · s.
    assert part(rocket, "Fins").mass == pytest.approx(CARDBOARD * 0.003 * (0.05 + 0.03) / 2 * 0.03 * 3)
    (fins,) = rocket.fins
    assert fins.x_root_le == pytest.approx(0.4 - 0.05)          # FinSet(): AxialMethod.BOTTOM of the tube
    text = " | ".join(rocket.warnings)
    assert "Cardboard" in text and "2 mm" in text and "3 mm" in text
    # Barrowman 1967 by hand (Mach 0): a cone's CNα = 2 at 2L/3; the fins' K(1 + R/(s + R))·4N(s/d)² /
    # (1 + √(1 + (2 l_m/(a + b))²)) at x_LE + x_r(a + 2b)/(3(a + b)) + (a + b − ab/(a + b))/6.
    R, d, s, a, b, sweep = 0.0125, 0.025, 0.03, 0.05, 0.03, 0.02
    l_m = math.hypot(s, sweep + b / 2 - a / 2)
    cn_f = (1 + R / (s + R)) * 4 * 3 * (s / d) ** 2 / (1 + math.sqrt(1 + (2 * l_m / (a + b)) ** 2))
    x_f = 0.35 + sweep * (a + 2 * b) / (3 * (a + b)) + (a + b - a * b / (a + b)) / 6
    cp = (2 * 0.1 * 2 / 3 + cn_f * x_f) / (2 + cn_f)
    assert analyze(rocket, mach=0.0).aero.cp == pytest.approx(cp, rel=1e-9)


def test_internal_parts_take_their_constructors_sizes_and_places(tmp_path):
    extra = ("<innertube><name>Mount</name><length>0.07</length></innertube>"
             "<tubecoupler><name>Coupler</name><length>0.04</length><axialoffset method='top'>0</axialoffset>"
             "</tubecoupler>"
             "<masscomponent><name>Altimeter</name><mass>0.02</mass></masscomponent>"
             "<launchlug><name>Lug</name></launchlug>"
             "<parachute><name>Chute</name></parachute>"
             "<centeringring><name>Ring</name></centeringring><engineblock><name>Block</name></engineblock>")
    rocket = load(bare(tmp_path, extra))
    # InnerTube(): 19 mm outside, 0.5 mm wall, at the BOTTOM; a hollow tube, not a solid rod.
    mount = part(rocket, "Mount")
    assert mount.mass == pytest.approx(CARDBOARD * math.pi * (0.0095**2 - 0.009**2) * 0.07)
    assert mount.cg == pytest.approx(0.4 - 0.035)
    # TubeCoupler(): auto radius (the tube's inside, 10.5 mm) and a 2 mm wall.
    assert part(rocket, "Coupler").mass == pytest.approx(CARDBOARD * math.pi * (0.0105**2 - 0.0085**2) * 0.04)
    # MassObject(): 25 mm packed, at the TOP of its parent: CG 12.5 mm behind the tube's fore end.
    assert part(rocket, "Altimeter").cg == pytest.approx(0.1 + 0.0125)
    # LaunchLug(): 30 mm × 10 mm, 1 mm wall, in the MIDDLE of the tube.
    (lug,) = rocket.lugs
    assert lug.x == pytest.approx(0.1 + (0.3 - 0.03) / 2) and lug.outer_diameter == pytest.approx(0.01)
    assert part(rocket, "Lug").mass == pytest.approx(CARDBOARD * math.pi * (0.005**2 - 0.004**2) * 0.03)
    # CenteringRing(): 2 mm, at the BOTTOM, its auto hole the mount's 9.5 mm; EngineBlock(): 5 mm long, 5 mm wall.
    assert part(rocket, "Ring").mass == pytest.approx(CARDBOARD * math.pi * (0.0105**2 - 0.0095**2) * 0.002)
    assert part(rocket, "Ring").cg == pytest.approx(0.4 - 0.001)
    assert part(rocket, "Block").mass == pytest.approx(CARDBOARD * math.pi * (0.0105**2 - 0.0055**2) * 0.005)
    # Parachute(): 0.3 m of Ripstop nylon 0.067 kg/m² and six 0.3 m lines of elastic cord 0.0018 kg/m.
    assert rocket.recovery.diameter == pytest.approx(0.3)
    assert part(rocket, "Chute").mass == pytest.approx(0.067 * math.pi * 0.3**2 / 4 + 6 * 0.3 * 0.0018)


def strip_defaults(xml: bytes) -> bytes:
    """An OpenRocket-written design as a sparse generator writes it: no ids, appearances or finishes, no legacy
    <position> beside <axialoffset>, no Cardboard materials, no 2 mm walls, no placement that is the part's
    default (the fins' bottom 0), no motor configurations: the default one's motor alone."""
    root = ET.fromstring(xml)
    rocket = root.find("rocket")
    for el in list(rocket.iter()):
        for child in list(el):
            tag, text = child.tag, (child.text or "").strip()
            drop = (tag in ("id", "appearance", "insideappearance", "comment", "preset")
                    or (tag == "finish" and text == "normal")
                    or (tag == "position" and el.find("axialoffset") is not None)
                    or (tag == "material" and child.get("density") == "680.0" and child.get("type") == "bulk")
                    or (tag == "thickness" and text == "0.002" and el.tag in ("nosecone", "bodytube", "transition"))
                    or (tag == "axialoffset" and el.tag.endswith("finset") and child.get("method") == "bottom"
                        and float(text) == 0.0 and el.find("position") is None))
            if drop:
                el.remove(child)
    default = next(c for c in rocket.findall("motorconfiguration") if c.get("default") == "true").get("configid")
    for c in rocket.findall("motorconfiguration"):
        rocket.remove(c)
    for mount in rocket.iter("motormount"):   # the one motor it flies, as a generator writes one
        for motor in [m for m in mount.findall("motor") if m.get("configid") != default]:
            mount.remove(motor)
    return ET.tostring(root, encoding="utf-8")


@pytest.mark.parametrize("source", sorted(DATA.glob("*.ork")), ids=lambda p: p.name)
def test_an_openrocket_file_stripped_to_what_a_script_writes_gives_the_same_rocket(tmp_path, source):
    """Against what we did not make: OpenRocket's own files (whose numbers test_ork_reference checks against
    OpenRocket's stored simulations), with every element a generator leaves out removed."""
    stripped = strip_defaults(container.read_xml_bytes(source))
    sparse_rocket = ET.tostring(ET.fromstring(stripped).find("rocket"))
    full_rocket = ET.tostring(ET.fromstring(container.read_xml_bytes(source)).find("rocket"))
    assert b"<id>" not in sparse_rocket and len(sparse_rocket) < 0.9 * len(full_rocket)
    full, sparse = load(source), load(write(tmp_path, stripped.decode("utf-8"), "sparse.ork"))
    a, b = analyze(full), analyze(sparse)
    assert b.launch.mass == pytest.approx(a.launch.mass, rel=1e-9)
    assert b.launch.cg == pytest.approx(a.launch.cg, rel=1e-9) and b.aero.cp == pytest.approx(a.aero.cp, rel=1e-9)
    assert b.verdict == a.verdict and sparse.motor.motor.designation == full.motor.motor.designation


def test_a_massless_airframe_is_incomplete_not_a_margin_from_the_nose_tip(tmp_path):
    text = sparse_xml().replace(
        "<length>0.3</length>", "<length>0.3</length><material type='bulk' density='0'>None</material>").replace(
        "<length>0.1</length>", "<length>0.1</length><material type='bulk' density='0.0'>None</material>").replace(
        "<fincount>3</fincount>", "<fincount>3</fincount><material type='bulk' density='0'>None</material>")
    result = analyze(load(write(tmp_path, text)))
    assert result.verdict == "incomplete" and "no part of the airframe has mass" in result.reason


@pytest.mark.parametrize("placement,message", [
    ("<axialoffset>0.01</axialoffset>", "has no method= attribute"),
    ("<axialoffset method='bottom'>-0.01</axialoffset><position type='bottom'>0.0</position>",
     "says bottom -0.01 m but <position> says bottom 0 m"),
    ("<axialoffset method='sideways'>0</axialoffset>", "unknown method 'sideways'"),
])
def test_a_placement_that_says_no_place_is_one_line(tmp_path, run_cli, placement, message):
    path = bare(tmp_path, f"<masscomponent><name>Ballast</name><mass>0.01</mass>{placement}</masscomponent>")
    code, out, err = run_cli("analyze", path)
    assert code == 2 and "Traceback" not in err and err.count("\n") == 1
    assert str(path) in err and "masscomponent 'Ballast'" in err and message in err


@pytest.mark.parametrize("old,new,field", [
    ("<rootchord>0.05</rootchord>", "<rootchord>0.05</rootchord><thickness>3</thickness>", "thickness"),   # mm as m
    ("<radius>0.0125</radius>", "<radius>0.0125</radius><thickness>0.2</thickness>", "more than the whole diameter"),
    ("<length>0.3</length>", "<length>NaN</length>", "not a finite number"),
    ("<length>0.3</length>", "<length>0,3</length>", "not a number"),
    ("<shape>conical</shape>", "<shape>vonkarman</shape>", "haack with shapeparameter 0"),
    ("<radius>0.0125</radius>", "<radius>0.0125</radius><material type='bulk' density='0.68'>Card</material>",
     "0.68 kg/m³ is outside 5–25000 kg/m³"),                                         # g/cm³ written as kg/m³
])
def test_implausible_values_are_one_line(tmp_path, run_cli, old, new, field):
    path = write(tmp_path, sparse_xml().replace(old, new, 1))
    code, out, err = run_cli("analyze", path)
    assert code == 2 and "Traceback" not in err and field in err and str(path) in err


def test_a_component_we_do_not_model_makes_the_verdict_incomplete(tmp_path):
    # A stray empty <subcomponents/> is nothing; a plugin's air brakes have mass and drag we would drop.
    rocket = load(bare(tmp_path, "<subcomponents/><airbrakes><name>Brakes</name><mass>0.05</mass></airbrakes>"))
    assert any("<airbrakes>" in r for r in rocket.incomplete)
    assert not any("subcomponents" in w for w in rocket.warnings)
    assert analyze(rocket).verdict == "incomplete"


def test_namespaces_comments_cdata_and_number_spellings_read_as_plain(tmp_path):
    plain = load(bare(tmp_path, name="plain.ork"))
    odd = sparse_xml().replace(
        "<openrocket ", "<openrocket xmlns='http://example.org/ork' ").replace(
        "<length>0.3</length>", "<length><!-- metres -->3.0e-1</length>").replace(
        "<name>Body</name>", "<name><![CDATA[Body]]></name>").replace(
        "<radius>0.0125</radius>", "<radius> 0.012500 </radius>")
    rocket = load(write(tmp_path, "\ufeff" + odd, "odd.ork"))
    assert rocket.body == plain.body and rocket.fins == plain.fins


@pytest.mark.parametrize("version", ["1.11", ""])
def test_an_unknown_1x_version_is_read_as_openrocket_does_with_a_warning(tmp_path, version):
    text = sparse_xml(version=version).replace(' version=""', "")
    rocket = load(write(tmp_path, text))
    assert rocket.body == load(bare(tmp_path, name="known.ork")).body
    assert any("this reader knows" in w for w in rocket.warnings)


def test_newer_finishes_take_the_nearest_roughness(tmp_path):
    text = sparse_xml().replace("<shape>conical</shape>", "<shape>conical</shape><finish>optimum</finish>")
    rocket = load(write(tmp_path, text))
    assert rocket.body[0].finish == "polished"        # 5 µm: nearer 2 µm (polished) than 20 µm (smooth)
    assert any("'optimum'" in w for w in rocket.warnings)


@pytest.mark.parametrize("command", [("analyze",), ("analyze", "--json"), ("pivot",), ("fly",)])
def test_a_sparse_file_with_a_motor_runs_every_command(tmp_path, run_cli, command):
    mount = ("<innertube><name>Mount</name><length>0.07</length><motormount><overhang>0.005</overhang>"
             "<motor configid='c1'><manufacturer>Estes</manufacturer><designation>C6</designation>"
             "<diameter>0.018</diameter><length>0.07</length><delay>5</delay></motor></motormount></innertube>")
    code, out, err = run_cli(*command, bare(tmp_path, mount))
    assert code == 0 and "Traceback" not in err and "Script rocket" in out


def test_the_default_wall_of_a_cone_is_measured_across_its_slant(tmp_path):
    """The nose's 2 mm default wall, as OpenRocket's SymmetricComponent lays it: the inner surface
    r − t·√(1 + (R/L)²) is a cone again, from x₀ = t·√(1 + (R/L)²)·L/R to the base:
    m = ρπ/3 (R²L − (R − tk)²(L − x₀))."""
    R, L, t = 0.0125, 0.1, 0.002
    k = math.sqrt(1 + (R / L) ** 2)
    hand = CARDBOARD * math.pi / 3 * (R**2 * L - (R - t * k) ** 2 * (L - t * k * L / R))
    assert part(load(bare(tmp_path)), "Nose").mass == pytest.approx(hand, rel=1e-5)


def test_an_automatic_cd_with_its_last_value_stays_automatic(tmp_path):
    # DoubleSetter reads "auto 1.5" as the flag with the last value beside it: OpenRocket's own CD (0.8), not 1.5.
    rocket = load(bare(tmp_path, "<parachute><name>Chute</name><cd>auto 1.5</cd></parachute>"))
    assert rocket.recovery.cd == pytest.approx(0.8)


def test_a_motor_under_an_undeclared_configuration_is_a_configuration_of_its_own(tmp_path):
    # OpenRocket makes one of each motor's configid as it reads it (MotorMountHandler.closeElement): the default
    # declared one flies no motor, and the second is the C6's
    mount = ("<innertube><name>Mount</name><length>0.07</length><motormount><motor configid='typo'>"
             "<manufacturer>Estes</manufacturer><designation>C6</designation><delay>5</delay></motor></motormount>"
             "</innertube>")
    text = sparse_xml(mount).replace(
        "<rocket><name>Script rocket</name>", "<rocket><name>Script rocket</name>"
        "<motorconfiguration configid='c1' default='true'/>")
    rocket = load(write(tmp_path, text))
    assert rocket.motor is None and any("the file declares no <motorconfiguration> for 2 [C6-5], yet files motors "
                                        "under it" in w for w in rocket.warnings), rocket.warnings
    assert load(write(tmp_path, text), config="2").motor.motor.designation == "C6"


@pytest.mark.parametrize("old,new,message", [
    ("<rootchord>0.05</rootchord>", "", "rootchord: missing"),
    ("<fincount>3</fincount>", "<fincount>3.5</fincount>", "not a whole number"),
    ("<fincount>3</fincount>", "<instancecount>x</instancecount>", "instancecount: not a number"),
])
def test_a_fin_size_or_count_that_is_not_given_is_one_line(tmp_path, run_cli, old, new, message):
    # No root chord: no fin was sized at all, so no verdict on TrapezoidFinSet()'s; no readable count either.
    path = write(tmp_path, sparse_xml().replace(old, new))
    code, out, err = run_cli("analyze", path)
    assert code == 2 and "Traceback" not in err and message in err and "trapezoidfinset 'Fins'" in err


def test_a_trapezoid_without_its_tip_or_sweep_takes_openrockets_default(tmp_path):
    # TrapezoidFinSet(): this(3, 0.05, 0.05, 0.025, 0.03), so a 50 mm tip and a 25 mm sweep, as OpenRocket opens it.
    text = sparse_xml().replace("<tipchord>0.03</tipchord>", "").replace("<sweeplength>0.02</sweeplength>", "")
    rocket = load(write(tmp_path, text))
    said = " | ".join(rocket.warnings)
    assert "no <tipchord>" in said and "50 mm" in said and "no <sweeplength>" in said and "25 mm sweep" in said
    # Barrowman (1967) by hand for the fins of 50 mm root, 50 mm tip, 25 mm sweep, 30 mm span, with the cone's 2.
    R, d, s, a, b, sweep = 0.0125, 0.025, 0.03, 0.05, 0.05, 0.025
    l_m = math.hypot(s, sweep + b / 2 - a / 2)
    cn_f = (1 + R / (s + R)) * 4 * 3 * (s / d) ** 2 / (1 + math.sqrt(1 + (2 * l_m / (a + b)) ** 2))
    x_f = 0.35 + sweep * (a + 2 * b) / (3 * (a + b)) + (a + b - a * b / (a + b)) / 6
    assert analyze(rocket, mach=0.0).aero.cp == pytest.approx((2 * 0.1 * 2 / 3 + cn_f * x_f) / (2 + cn_f), rel=1e-9)


@pytest.mark.parametrize("counts,fins,said", [
    ("<instancecount>x</instancecount><fincount>4</fincount>", 4, "<instancecount> not a number"),
    ("<instancecount>3.5</instancecount><fincount>4</fincount>", 4, "<instancecount> is 3.5"),
    ("<instancecount>5</instancecount><fincount>4</fincount>", 4, "disagree; 4 fins"),
    ("<fincount>4</fincount><instancecount>5</instancecount>", 5, "disagree; 5 fins"),
    ("<instancecount>4</instancecount>", 4, None),
    ("<fincount>3</fincount><fincount>4</fincount>", 4, "<fincount> 3 and <fincount> 4 disagree; 4 fins"),
])
def test_the_fin_count_is_the_one_openrocket_keeps(tmp_path, counts, fins, said):
    # OpenRocket writes <instancecount> and <fincount>; both setters set the count, the later one stays, and one
    # IntSetter cannot read is ignored with a warning: so a bad <instancecount> beside a good <fincount> is no error.
    rocket = load(write(tmp_path, sparse_xml().replace("<fincount>3</fincount>", counts)))
    assert rocket.fins[0].count == fins
    assert said is None or any(said in w for w in rocket.warnings)
    # Each fin is a trapezoid of (a + b)/2 · s, 3 mm of Cardboard (FinSet's defaults).
    assert part(rocket, "Fins").mass == pytest.approx(CARDBOARD * 0.003 * (0.05 + 0.03) / 2 * 0.03 * fins)


def test_an_implausible_fin_count_names_the_element_that_gave_it(tmp_path, run_cli):
    path = write(tmp_path, sparse_xml().replace("<fincount>3</fincount>", "<instancecount>100</instancecount>"))
    code, out, err = run_cli("analyze", path)
    assert code == 2 and "Traceback" not in err and "trapezoidfinset 'Fins'.instancecount" in err


def test_a_mass_override_on_a_part_with_no_volume_sits_at_its_middle(tmp_path):
    # A 0-wall tube and a 0-thickness coupler given their masses by overrides (an OpenRocket 23.09 file did so):
    # SymmetricComponent and RingComponent put a volumeless part's CG at half its length, not at the nose tip.
    extra = ("<tubecoupler><name>Coupler</name><axialoffset method='top'>0.1</axialoffset><length>0.08</length>"
             "<thickness>0</thickness><overridemass>0.045</overridemass></tubecoupler>")
    text = sparse_xml(extra).replace(
        "<radius>0.0125</radius>", "<radius>0.0125</radius><thickness>0.0</thickness><overridemass>0.1</overridemass>")
    rocket = load(write(tmp_path, text))
    body, coupler = part(rocket, "Body"), part(rocket, "Coupler")
    assert (body.mass, body.cg) == pytest.approx((0.1, 0.1 + 0.3 / 2))
    assert (coupler.mass, coupler.cg) == pytest.approx((0.045, 0.1 + 0.1 + 0.08 / 2))
    assert not any("zero wall" in w for w in rocket.warnings)   # it has its mass: not "counted as massless"


def test_a_mass_override_on_a_nose_of_no_wall_sits_at_half_its_length(tmp_path):
    # SymmetricComponent.integrate: a volume under 0.1 mm³ has its CG at getLength() / 2, not at the centroid
    # of the solid cone (3/4 of its length), which a nose of no wall is not.
    text = sparse_xml().replace("<shape>conical</shape>",
                                "<shape>conical</shape><thickness>0</thickness><overridemass>0.02</overridemass>")
    nose = part(load(write(tmp_path, text)), "Nose")
    assert (nose.mass, nose.cg) == pytest.approx((0.02, 0.1 / 2))


@pytest.mark.parametrize("motor", ["<motor configid='c1'>Estes:D12</motor>",
                                   "<motor configid='c1'><diameter>0.029</diameter><length>0.124</length></motor>"])
def test_a_motor_that_names_no_designation_leaves_no_verdict(tmp_path, motor):
    # OpenRocket's MotorHandler: no <designation>, "No motor specified, ignoring". The mount clearly holds a
    # motor whose mass is not in the CG: a margin on the rocket without it is no verdict on the rocket.
    mount = f"<innertube><name>Mount</name><length>0.07</length><motormount>{motor}</motormount></innertube>"
    rocket = load(write(tmp_path, sparse_xml(mount)))
    assert rocket.motor is None and any("names no designation" in r for r in rocket.incomplete)
    assert analyze(rocket).verdict == "incomplete"
    assert ("'Estes:D12' is not read" in " ".join(rocket.warnings)) == ("Estes" in motor)


def test_repeated_buttons_and_lugs_take_their_constructors_spacing(tmp_path):
    extra = ("<railbutton><name>Buttons</name><instancecount>2</instancecount>"
             "<axialoffset method='top'>0.05</axialoffset></railbutton>"
             "<launchlug><name>Lugs</name><instancecount>2</instancecount><length>0.02</length>"
             "<axialoffset method='top'>0.1</axialoffset></launchlug>")
    lugs = {g.name: g.x for g in load(bare(tmp_path, extra)).lugs}
    # RailButton(): 6 × its 9.7 mm diameter apart; LaunchLug(): 2 × its length apart.
    assert lugs["Buttons 2"] - lugs["Buttons 1"] == pytest.approx(6 * 0.0097)
    assert lugs["Lugs 2"] - lugs["Lugs 1"] == pytest.approx(2 * 0.02)


def test_a_drag_override_is_flown_and_said(tmp_path):
    # The body tube's typed-in C_D replaces its own drag (tests/test_ork_drag_override.py has OpenRocket's cases).
    text = sparse_xml().replace("<radius>0.0125</radius>", "<radius>0.0125</radius><overridecd>0.45</overridecd>")
    rocket = load(write(tmp_path, text))
    assert [(o.name, o.cd) for o in rocket.drag_overrides] == [("Body", 0.45)] and rocket.body[1].drag_given
    assert any("Body: drag coefficient 0.45 typed in (<overridecd>)" in w for w in rocket.warnings)


def test_an_element_openrocket_would_not_read_is_named_with_the_one_meant(tmp_path):
    # XML is case-sensitive: <finCount>4</finCount> leaves OpenRocket's 3 fins; an inner tube has no <radius>.
    text = sparse_xml("<innertube><name>Mount</name><length>0.07</length><radius>0.012</radius></innertube>").replace(
        "<fincount>3</fincount>", "<finCount>4</finCount>")
    rocket = load(write(tmp_path, text))
    assert rocket.fins[0].count == 3
    text = " | ".join(rocket.warnings)
    assert "<finCount> is not an element OpenRocket reads inside <trapezoidfinset> (<fincount>?)" in text
    assert "<radius> is not an element OpenRocket reads inside <innertube>" in text


@pytest.mark.parametrize("path", sorted(DATA.glob("*.ork")), ids=lambda p: p.name)
def test_openrocket_written_files_hold_no_element_it_would_not_read(path):
    assert not [w for w in load(path).warnings if "not an element OpenRocket reads" in w]


FREEFORM = ("<freeformfinset><name>Fins</name><fincount>3</fincount><thickness>0.003</thickness><finpoints>"
            "{points}</finpoints></freeformfinset>")


def points(*xy) -> str:
    return "".join(f"<point x='{x}' y='{y}'/>" for x, y in xy)


def with_freeform(points_xml: str) -> str:
    """The script's rocket with freeform fins of ``points_xml`` in place of its trapezoidal ones."""
    text = sparse_xml()
    trapezoid = text[text.index("<trapezoidfinset>"):text.index("</trapezoidfinset>") + len("</trapezoidfinset>")]
    return text.replace(trapezoid, FREEFORM.format(points=points_xml))


def test_a_closed_freeform_outline_is_the_open_one(tmp_path):
    """A drawing program closes its polygon on the first point: the root chord is not 0 (which put the fins
    behind the tail and gave a confident 4.4 cal)."""
    outline = [(0, 0), (0.035, 0.045), (0.065, 0.045), (0.075, 0)]
    open_, closed = (load(write(tmp_path, with_freeform(points(*p)), name))
                     for p, name in ((outline, "open.ork"), (outline + outline[:1], "closed.ork")))
    assert closed.fins == open_.fins and closed.fins[0].x_root_le == pytest.approx(0.4 - 0.075)
    assert any("closed polygon" in w for w in closed.warnings)


def test_a_freeform_outline_drawn_backwards_is_one_line(tmp_path, run_cli):
    backwards = points((0.075, 0), (0.065, 0.045), (0.035, 0.045), (0, 0))
    code, out, err = run_cli("analyze", write(tmp_path, with_freeform(backwards)))
    assert code == 2 and "finpoints: the points must run from the root's leading edge" in err


@pytest.mark.parametrize("placement", ["<axialoffset method='absolute'>0.2</axialoffset>",     # a 100 mm gap
                                       "<axialoffset method='after'>-0.05</axialoffset>",     # inside the nose
                                       "<position type='top'>0.0</position>"])
def test_body_components_stack_end_to_end_as_openrocket_stacks_them(tmp_path, placement):
    # RocketComponent.setAfter: a nose, tube or transition follows the previous one, offset 0, whatever the file says.
    plain = load(bare(tmp_path, name="plain.ork"))
    text = sparse_xml().replace("<name>Body</name>", "<name>Body</name>" + placement)
    rocket = load(write(tmp_path, text))
    assert rocket.body == plain.body and rocket.length == pytest.approx(0.4)
    assert any("stacked right after the previous one" in w for w in rocket.warnings)


def test_an_overhang_that_puts_the_motor_behind_its_mount_is_one_line(tmp_path, run_cli):
    # 1e300 m of overhang overflowed the inertia sum (a traceback) before.
    mount = ("<innertube><name>Mount</name><length>0.07</length><motormount><overhang>1e300</overhang>"
             "<motor configid='c1'><manufacturer>Estes</manufacturer><designation>C6</designation><delay>5</delay>"
             "</motor></motormount></innertube>")
    code, out, err = run_cli("analyze", bare(tmp_path, mount))
    assert code == 2 and "Traceback" not in err and "motormount" in err and "wholly behind 'Mount'" in err


@pytest.mark.parametrize("old,new", [
    ("<sweeplength>0.02</sweeplength>", "<sweeplength>1e300</sweeplength>"),
    ("<name>Fins</name>", "<name>Fins</name><axialoffset method='top'>1e300</axialoffset>"),
])
def test_a_position_or_sweep_beyond_any_rocket_is_one_line(tmp_path, run_cli, old, new):
    # Both overflowed to inf and NaN inside the analysis before (numpy's RuntimeWarnings, a NaN margin).
    code, out, err = run_cli("analyze", write(tmp_path, sparse_xml().replace(old, new)))
    assert code == 2 and "Traceback" not in err and "trapezoidfinset 'Fins'" in err and "outside" in err


def test_a_length_under_ten_microns_is_none(tmp_path):
    # OpenRocket's own files carry float noise (1.39e-17); a generator's 1e-300 tip is a triangle's 0, not a NaN.
    tiny = load(write(tmp_path, sparse_xml().replace("<tipchord>0.03</tipchord>", "<tipchord>1e-300</tipchord>")))
    points = tiny.fins[0].planform
    assert len(points) == 3 and all(math.isfinite(v) for xy in points for v in xy)


ODD = ["", " ", "auto", "auto x", "1e309", "-1e309", "nan", "-0", "1e-300", "1e300", "0x10", "1_000", "+0.1", "true",
       "∞", "0.1 0.2", "-5", "0"]


@pytest.mark.fuzz
@pytest.mark.parametrize("seed", range(8))
def test_openrocket_files_with_odd_values_give_a_rocket_or_one_line(tmp_path, seed):
    """Every OpenRocket example with leaf values swapped for what scripts write: a result with no NaN on the
    way (RuntimeWarnings are errors here) or an InputError, never another exception."""
    rng = random.Random(seed)
    path = tmp_path / "odd.ork"
    for source in sorted(DATA.glob("*.ork")):
        root = ET.fromstring(container.read_xml_bytes(source))
        leaves = [c for c in root.find("rocket").iter() if len(c) == 0 and (c.text or "").strip()]
        for leaf in rng.sample(leaves, min(40, len(leaves))):
            kept, leaf.text = leaf.text, rng.choice(ODD)
            path.write_bytes(ET.tostring(root))
            leaf.text = kept
            with warnings.catch_warnings():
                warnings.simplefilter("error", RuntimeWarning)
                try:
                    analyze(load(path))
                except InputError:
                    pass


def test_a_configuration_name_shows_its_motors_where_it_says_motors(tmp_path):
    # OpenRocket's MotorDescriptionSubstitutor: "{motors}" in a configuration's name is its motors (an
    # OpenRocket 15.03 file named one "[{motors}]Main"); the names are how --config chooses one.
    from windtunnel.inputs.ork.load import configurations
    mount = ("<innertube><name>Mount</name><length>0.07</length><motormount><motor configid='c1'>"
             "<manufacturer>Estes</manufacturer><designation>C6</designation><delay>5</delay></motor></motormount>"
             "</innertube>")
    text = sparse_xml(mount).replace("<rocket><name>Script rocket</name>", "<rocket><name>Script rocket</name>"
                                     "<motorconfiguration configid='c1'><name>[{motors}]Main</name>"
                                     "</motorconfiguration>")
    assert [c["name"] for c in configurations(write(tmp_path, text))] == ["[C6-5]Main"]


def test_a_motor_known_by_an_unbundled_digest_alone_leaves_no_verdict(tmp_path):
    # A <motor> with a <digest> no bundled curve has and no <designation>: the mount holds a motor whose mass
    # is not in the CG, as when it names nothing at all (it vanished unsaid, the verdict given without it).
    motor = "<motor configid='c1'><digest>0123456789abcdef0123456789abcdef</digest></motor>"
    mount = f"<innertube><name>Mount</name><length>0.07</length><motormount>{motor}</motormount></innertube>"
    rocket = load(write(tmp_path, sparse_xml(mount)))
    assert rocket.motor is None and any("names no designation" in r for r in rocket.incomplete)
    assert analyze(rocket).verdict == "incomplete"
