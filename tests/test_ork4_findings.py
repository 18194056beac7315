"""Findings of the .ork tester "ork4" (files as other OpenRocket versions and other people write them): the current
OpenRocket's "ejection charge" ignition refused, a motor with no <delay> flown with the best delay, a main at an
altitude with no <deployaltitude> read at 0 m."""
import json
import re
import zipfile
import xml.etree.ElementTree as ET

from conftest import ROOT

DATA = ROOT / "tests" / "data" / "ork"
SIMPLE, TWO = DATA / "a-simple-model-rocket.ork", DATA / "two-stage-high-power-rocket.ork"


def _ork(tmp_path, source, name: str, edit) -> str:
    """A copy of a corpus .ork with its rocket.ork's text passed through ``edit`` (plain XML, as OpenRocket reads)."""
    with zipfile.ZipFile(source) as z:
        text = z.read("rocket.ork").decode("utf-8")
    changed = edit(text)
    assert changed != text
    path = tmp_path / name
    path.write_text(changed, "utf-8")
    return str(path)


def test_openrockets_own_ejection_charge_ignition_lights_the_stage_above(tmp_path):
    """OpenRocket 15.03+ saves "First ejection charge of previous stage" (IgnitionEvent.EJECTION_CHARGE) as
    <ignitionevent>ejectioncharge</ignitionevent>; only 1.x's "ejection" was read, and the two-stage example so set
    was refused: "ignition at OpenRocket event 'ejectioncharge' is not flown". Both spellings are one event."""
    from windtunnel.inputs.ork.staging import stage_events
    events = {}
    for spelling in ("ejectioncharge", "ejection"):
        path = _ork(tmp_path, TWO, f"{spelling}.ork", lambda t, s=spelling: t.replace(
            "<ignitionevent>burnout</ignitionevent>", f"<ignitionevent>{s}</ignitionevent>"))
        root = ET.parse(path).getroot()
        default = next(c.get("configid") for c in root.iter("motorconfiguration") if c.get("default") == "true")
        events[spelling] = stage_events(root, default, path)
    assert events["ejectioncharge"] == events["ejection"]
    assert events["ejectioncharge"][0]["ignition"] == ("ejection", 0.0)   # the sustainer: the booster's charge


def test_a_motor_with_no_delay_in_the_file_is_flown_plugged_as_openrocket_reads_it(tmp_path, run_cli):
    """OpenRocket's MotorHandler answers a <motor> with no <delay> "Motor delay not specified, assuming no ejection
    charge" (Motor.PLUGGED_DELAY); the configuration line said [C6-P] while the C6's best 5 s was flown: GO, the
    parachute at 9.4 m/s. Flown plugged, said; nothing opens at the charge."""
    from windtunnel import load
    path = _ork(tmp_path, SIMPLE, "nodelay.ork", lambda t: re.sub(r"\s*<delay>[^<]*</delay>", "", t))
    rocket = load(path)
    assert (rocket.motor.motor.delays, rocket.motor.delay) == (("P",), None)
    assert any("no <delay>" in w and "assuming no ejection charge" in w for w in rocket.warnings), rocket.warnings
    data = json.loads(run_cli("analyze", path, "--json")[1])
    assert data["ready"] == "no-go" and {c["name"]: c["status"] for c in data["checks"]}["deployment"] == "fail"
    empty = _ork(tmp_path, SIMPLE, "empty.ork", lambda t: re.sub(r"<delay>[^<]*</delay>", "<delay></delay>", t))
    assert load(empty).motor.motor.delays == ("P",)
    assert load(SIMPLE).motor.delay == 5.0    # (a delay written: flown as written)


def test_a_main_at_an_altitude_with_no_altitude_opens_at_openrockets_200_m(tmp_path):
    """A main set to open at an altitude with no <deployaltitude> was refused: "0 m is outside 30–20000 m", a 0 the
    file does not hold. OpenRocket's DeploymentConfiguration starts at 200 m: read so, and said."""
    from windtunnel import load
    path = _ork(tmp_path, SIMPLE, "noalt.ork", lambda t: re.sub(r"\s*<deployaltitude>[^<]*</deployaltitude>", "", t)
                .replace("<deployevent>ejection</deployevent>", "<deployevent>altitude</deployevent>"))
    rocket = load(path)
    assert (rocket.recovery.deploy, rocket.recovery.deploy_altitude) == ("altitude", 200.0)
    assert any("no <deployaltitude>" in w and "200 m" in w for w in rocket.warnings), rocket.warnings


def test_a_short_rod_in_the_files_own_simulations_leads_the_ready_line(tmp_path, run_cli):
    """The simple rocket, every saved simulation launched from a 0.3 m rod: a bare GO from the 1 m default (15.8 m/s
    off the rail), the rod one line below the table, a bare go in batch; from its own rod it leaves at 4.6 m/s, NO-GO.
    Judged from the saved rod too, as in the saved wind: then a ``saved_rod`` warning, first in the ready line of a
    GO; now a ``saved_rod`` failure, NO-GO, no --rail given (saved_rod.py)."""
    import windtunnel
    path = _ork(tmp_path, SIMPLE, "rod.ork", lambda t: re.sub(r"<launchrodlength>[^<]*</launchrodlength>",
                                                              "<launchrodlength>0.3</launchrodlength>", t))
    data = json.loads(run_cli("analyze", path, "--json")[1])
    rod = {c["name"]: c for c in data["checks"]}["saved_rod"]
    assert data["ready"] == "no-go" and rod["status"] == "fail", data["ready_reason"]
    assert data["ready_reason"].startswith("Judged from the 0.3 m rod of OpenRocket's saved simulation of this "
                                           "configuration (in its wind), no --rail given"), data["ready_reason"]
    assert 'From a 1 m rail GO: --rail "1 m" judges it from that rail alone.' in rod["message"]
    assert "saved_rod" in [c.name for c in windtunnel.assess(path).checks]   # batch's and the API's assessment
    given = json.loads(run_cli("analyze", path, "--json", "--rail", "0.3 m")[1])
    assert given["ready"] == "no-go" and "saved_rod" not in {c["name"] for c in given["checks"]}
    assert "saved_rod" not in {c["name"] for c in json.loads(run_cli("analyze", SIMPLE, "--json")[1])["checks"]}
