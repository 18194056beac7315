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
    assert ("FAIL       none lit  one lit at launch  No motor lights on the pad ('Booster', the bottom stage, "
            "has none)") in out
    assert "after separation" not in out   # nothing separates: no upper-stage row
    code, out, err = run_cli("fly", path)
    assert code == 2 and "ignition: no motor lights on the pad" in err and "apogee" not in out


@pytest.mark.parametrize("ignition, booster_motor", [("launch", False), ("", True)])
def test_a_motor_lit_at_launch_flies(tmp_path, ignition, booster_motor):
    """One set to ignite at launch lights on the pad in any stage; an automatic one in the bottom stage does."""
    rocket = load(_two_stage(tmp_path, ignition, booster_motor))
    assert rocket.unlit == "" and rocket.motor is not None
