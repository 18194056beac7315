"""Findings of the .ork round 2 of 2026-12-16: a blunt front face's normal force, the makers' long names, a nose
cone's missing <aftradius>."""
from __future__ import annotations

import math
from pathlib import Path

import pytest

from windtunnel import analyze, load
from windtunnel.aero.barrowman import barrowman
from windtunnel.aero.mach_sweep import mach_sweep

from test_ork3_findings import ROCKET   # (the one-stage script rocket: {front}, {inside})

TRANSITION = ("<transition><name>Blunt nose</name><length>0.1</length><shape>conical</shape>"
              "<foreradius>{fore}</foreradius><aftradius>0.0125</aftradius></transition>")


def ork(tmp_path: Path, name: str, front: str, inside: str = "") -> Path:
    path = tmp_path / name
    path.write_text(ROCKET.format(front=front, inside=inside), encoding="utf-8")
    return path


def test_a_blunt_front_face_has_its_normal_force_counted_and_said(tmp_path):
    """A conical transition forward with a 5 mm fore radius (a 10 mm flat face) gave the front CNα
    2(A1 − A0)/A_ref = 1.68 and no term for the face (2·A0/A_ref = 0.32 at x = 0), so the CP lay aft of slender-body
    theory's, silently (the simple rocket so: 2.93 cal, 0.35 cal more than with it). The face is counted now, the
    front as a pointed body's, X = (L·A1 − V)/A1, and a warning gives the margin without it (OpenRocket's)."""
    r0, r1, length = 0.005, 0.0125, 0.1
    rocket = load(ork(tmp_path, "blunt.ork", TRANSITION.format(fore=r0)))
    result = analyze(rocket)
    a1, a_ref = math.pi * r1**2, rocket.reference_area
    volume = math.pi * length / 3 * (r0**2 + r0 * r1 + r1**2)   # a conical frustum
    front = result.aero.components[0]
    assert front.cn_alpha == pytest.approx(2 * a1 / a_ref)
    assert front.cp == pytest.approx((length * a1 - volume) / a1)
    # the Mach sweep (the flight's CP against Mach) counts it alike
    assert mach_sweep(rocket, [0.3]).cp[0] == pytest.approx(barrowman(rocket, 0.3).cp)
    # without the face: the face's 2·A0/A_ref at x = 0 taken out of the sums
    face = 2 * math.pi * r0**2 / a_ref
    without = result.aero.cn_alpha * result.aero.cp / (result.aero.cn_alpha - face)
    assert without - result.aero.cp > 0.005
    said = [w for w in result.warnings if "starts with a flat face 10.0 mm across" in w]
    d = rocket.reference_diameter
    assert len(said) == 1 and f"{face:.2f} at the front" in said[0] and "OpenRocket leaves it out" in said[0]
    assert f"launch margin would read {(without - result.launch.cg) / d:.2f} cal" in said[0]
    assert result.launch_margin.calibers == pytest.approx((result.aero.cp - result.launch.cg) / d)
    # a pointed front: nothing added, nothing said
    pointed = analyze(load(ork(tmp_path, "pointed.ork", TRANSITION.format(fore=0.0))))
    assert pointed.aero.components[0].cn_alpha == pytest.approx(2 * a1 / a_ref)
    assert not any("flat face" in w for w in pointed.warnings)
    # a face wider than half the radius stays a bare tube's: incomplete, asking for the nose cone
    wide = analyze(load(ork(tmp_path, "wide.ork", TRANSITION.format(fore=0.008))))
    assert wide.verdict == "incomplete" and "add the nose cone" in wide.reason


NOSE = "<nosecone><name>Nose</name><length>0.1</length><shape>conical</shape><aftradius>0.0125</aftradius></nosecone>"


def mount(maker: str, designation: str, diameter: float) -> str:
    return ("<innertube><name>Mount</name><length>0.07</length>"
            f"<outerradius>{diameter / 2 + 0.0005}</outerradius><motormount><motor configid='c1'>"
            f"<manufacturer>{maker}</manufacturer><designation>{designation}</designation>"
            f"<diameter>{diameter}</diameter><length>0.07</length><delay>5</delay></motor></motormount></innertube>")


@pytest.mark.parametrize("maker, designation, diameter, flown", [
    ("Estes Industries", "C6", 0.018, "Estes"), ("Apogee Components", "C6", 0.018, "Apogee"),
    ("Quest Aerospace", "C6", 0.018, "Quest"), ("Sachsen Feuerwerk", "C6", 0.018, "WECO Feuerwerk"),
    ("RCS", "D10", 0.018, "AeroTech"), ("AT-RMS", "D10", 0.018, "AeroTech"), ("Aerotech", "D10", 0.018, "AeroTech"),
    ("Rocket Vision", "E15", 0.024, "Rocketvision"), ("Cesaroni Technology Incorporated", "F120-VM", 0.029, "Cesaroni"),
])
def test_a_makers_long_name_finds_its_motor_in_an_ork_and_with_motor(tmp_path, maker, designation, diameter, flown):
    """With no digest, "Estes Industries", "Apogee Components", "Quest Aerospace" (and "RCS" for AeroTech, ...) were
    not matched to the catalogue's "Estes", ...: INCOMPLETE, "not in the bundled library". One table (motors'
    MAKER_SPELLINGS) and one test (motor_makers.made_by) serve the .ork and --motor alike."""
    from windtunnel.inputs.motors import find
    rocket = load(ork(tmp_path, "m.ork", NOSE, mount(maker, designation, diameter)))
    assert not rocket.incomplete, rocket.incomplete
    assert rocket.motor.motor.manufacturer == flown
    assert find(f"{maker} {designation}")[0].manufacturer == flown


def test_a_nose_cone_with_no_aftradius_is_refused_as_missing_not_auto(tmp_path):
    """A nose cone with no <aftradius> (and a body tube of "auto" radius) was refused as "is 'auto' but no component
    … gives a radius", though the file never says auto: the field is named as missing now; an "auto" one keeps
    its words."""
    from windtunnel.errors import InputError
    auto_tube = ROCKET.replace("<radius>0.0125</radius>", "<radius>auto</radius>")
    missing = tmp_path / "missing.ork"
    missing.write_text(auto_tube.format(front=NOSE.replace("<aftradius>0.0125</aftradius>", ""), inside=""))
    with pytest.raises(InputError, match=r"'Nose'\.aftradius: is missing from the file \(not 'auto'\).*give "
                                         r"<aftradius> in metres"):
        load(missing)
    auto = tmp_path / "auto.ork"
    auto.write_text(auto_tube.format(front=NOSE.replace("0.0125</aftradius>", "auto</aftradius>"), inside=""))
    with pytest.raises(InputError, match=r"'Nose'\.aftradius: is 'auto' but no component"):
        load(auto)


def test_a_nose_cone_with_no_aftradius_beside_a_tube_says_openrockets_default(tmp_path):
    """A nose cone with no <aftradius> before a 12.5 mm tube took the tube's radius without a word; OpenRocket opens
    it at NoseCone's fixed 25 mm (a 50 mm nose on a 25 mm tube), so its view and saved runs are of another rocket.
    Read as before (its writer's meaning), and said; a file that gives the radius, or 25 mm, says nothing."""
    missing = load(ork(tmp_path, "missing.ork", NOSE.replace("<aftradius>0.0125</aftradius>", "")))
    assert missing.body[0].r_aft == pytest.approx(0.0125)
    said = [w for w in missing.warnings if "no <aftradius>" in w]
    assert said == ["Nose: no <aftradius> in the file: its base taken as 12.5 mm in radius, its neighbour's; "
                    "OpenRocket reads a nose cone without one at its NoseCone default, 25 mm (a 50 mm base), so its "
                    "view and any simulation it saves are of that rocket: give <aftradius> to say which is meant"]
    given = load(ork(tmp_path, "given.ork", NOSE))
    assert not [w for w in given.warnings if "aftradius" in w]
