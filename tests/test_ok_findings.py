"""Findings on .ork staging, --compare and wording: a configuration whose motors none lights on the pad, a stored
simulation that disagrees, tube fins with no radius, pod offsets, fly --compare."""
from __future__ import annotations

import pytest

from test_ork_components import MOUNT, nose, ork_xml, tube
from windtunnel import load


def _stage(name: str, comps: str) -> str:
    return f"<stage><name>{name}</name><subcomponents>{comps}</subcomponents></stage>"


def _two_stage(tmp_path, ignition: str = "", booster_motor: bool = False):
    """A sustainer with a C6-5 (its <ignitionevent> ``ignition``, none: automatic) on a booster with a motor
    only when ``booster_motor``."""
    mount = MOUNT.format(overhang=0, designation="C6", delay="5")
    if ignition:
        mount = mount.replace("<motormount>", f"<motormount><ignitionevent>{ignition}</ignitionevent>")
    booster = MOUNT.format(overhang=0, designation="C6", delay="0") if booster_motor else ""
    path = tmp_path / "two.ork"
    path.write_text(ork_xml("", stages=_stage("Sustainer", nose() + tube(mount=mount))
                            + _stage("Booster", tube(name="Booster tube", length=0.15, mount=booster))),
                    encoding="utf-8")
    return path


def test_an_upper_motor_waiting_for_a_booster_with_none_lights_nothing(tmp_path, run_cli):
    """OpenRocket lights an automatic motor at launch only in the bottom active stage (IgnitionEvent.AUTOMATIC,
    AxialStage.isLaunchStage); above it the motor waits for the ejection charge of the stage below, which a
    booster with no motor never fires: OpenRocket flies nothing. It was flown on the pad as a single stage, GO."""
    path = _two_stage(tmp_path)
    rocket = load(path)
    assert rocket.motor is None and rocket.unlit.startswith("no motor lights on the pad")
    assert [m.name for m in rocket.masses if m.origin == "motor"] == ["motor C6 (Body)"]   # carried, not burnt
    code, out, _ = run_cli("analyze", path)
    assert "ready: NO-GO" in out
    # (the file declares no configuration: the one its motor names is made, and named, as OpenRocket makes it)
    assert ("FAIL       none lit  one lit at launch  No motor lights on the pad in [C6-5] ('Booster', the bottom "
            "stage, has none)") in out
    assert "after separation" not in out   # nothing separates: no upper-stage row
    code, out, err = run_cli("fly", path)
    assert code == 2 and "ignition: no motor lights on the pad" in err and "apogee" not in out


@pytest.mark.parametrize("ignition, booster_motor", [("launch", False), ("", True)])
def test_a_motor_lit_at_launch_flies(tmp_path, ignition, booster_motor):
    """One set to ignite at launch lights on the pad in any stage; an automatic one in the bottom stage does."""
    rocket = load(_two_stage(tmp_path, ignition, booster_motor))
    assert rocket.unlit == "" and rocket.motor is not None


def test_tube_fins_with_no_radius_say_the_automatic_one_used(tmp_path):
    """TubeFinSet's constructor is automatic: six tubes on a 20 mm body touch each other and it at
    r = R sin(π/6)/(1 − sin(π/6)) = 20 mm; the file naming none was said only as an unknown <outerradius>."""
    fins = ("<tubefinset><name>Tubes</name><fincount>6</fincount><axialoffset method='bottom'>0</axialoffset>"
            "<material type='bulk' density='900'>P</material><outerradius>0.01</outerradius><length>0.07</length>"
            "<thickness>0.0004</thickness></tubefinset>")
    path = tmp_path / "tubes.ork"
    path.write_text(ork_xml(nose() + tube(children=fins)), encoding="utf-8")
    rocket = load(path)
    assert rocket.tube_fins[0].outer_radius == pytest.approx(0.02)
    assert "Tubes: no <radius> in the file; OpenRocket's automatic radius used, 20.0 mm (the tubes touching each " \
           "other and the body)" in rocket.warnings


def test_a_pods_offset_is_said_in_tenths_of_a_millimetre(tmp_path):
    from test_ork_stored_flights import POD, sparse_xml
    path = tmp_path / "pods.ork"
    path.write_text(sparse_xml(POD.format(count=1, offset=0.0744982)), encoding="utf-8")
    said = [r for r in load(path).incomplete if "off the axis" in r]
    assert said and "one pod 74.5 mm off the axis" in said[0]   # was 74.4982 mm


def test_an_option_of_another_command_names_that_command(run_cli):
    code, _, err = run_cli("fly", "--compare")
    assert code == 2
    assert "No such option '--compare' for 'windtunnel fly': it is an option of 'windtunnel analyze'" in err
    assert "--temperature" not in err   # (click's nearest spelling: "Did you mean '--temperature'?")
    _, _, err = run_cli("fly", "--temprature", "3")
    assert "Did you mean '--temperature'?" in err   # a slip of one of its own options: click's suggestion stays
