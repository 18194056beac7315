"""Findings of the .ork fixer's second round: an .ork GO in calm air but NO-GO in its own saved simulation's wind,
override flags that are not true / false, and two parts of one name told apart in a message."""
from __future__ import annotations

import json
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ORK = ROOT / "tests" / "data" / "ork"
PRINTABLE = ORK / "3d-printable-nose-cone-and-fins.ork"


def ork_text(path: Path) -> str:
    """The rocket XML of a zipped .ork."""
    with zipfile.ZipFile(path) as z:
        return z.read(next(n for n in z.namelist() if n.endswith(".ork"))).decode("utf-8")


def test_saved_wind_no_go_leads_the_go(run_cli):
    """3D printable nose cone, B6: GO at 1.02 cal in calm air, with a bare "1 warning" that did not say its saved
    simulation flew in 2 m/s (10 % turbulence), where analyze --wind "2 m/s" --turbulence "10 %" is NO-GO. Then a
    GO (of calm air) whose first warning was that NO-GO; now, no --wind given, the file's wind is judged too: NO-GO
    (saved_wind.py), and --wind 0 judges calm air alone."""
    code, out, _ = run_cli("analyze", PRINTABLE)
    assert code == 0
    ready = next(line for line in out.splitlines() if line.strip().startswith("ready:"))
    assert ready.startswith("  ready: NO-GO — Judged in the wind of OpenRocket's saved simulation of this "
                            "configuration (2 m/s, turbulence 10 %), no --wind given: margin 0.64 cal there")
    assert "In calm air GO: --wind 0 judges calm air alone" in ready
    calm = json.loads(run_cli("analyze", PRINTABLE, "--wind", "0", "--json")[1])
    assert calm["ready"] == "go" and "saved_wind" not in {c["name"] for c in calm["checks"]}
    code, out, _ = run_cli("analyze", PRINTABLE, "--wind", "2 m/s", "--turbulence", "10 %", "--json")
    doc = json.loads(out)
    assert doc["ready"] == "no-go" and "saved_wind" not in {c["name"] for c in doc["checks"]}   # stated: judged
    flown = next(c for c in doc["checks"] if c["name"] == "margin_in_wind")
    assert round(flown["value"], 2) == 0.64    # the margin the warning gives
    code, out, _ = run_cli("analyze", PRINTABLE, "--json")
    check = next(c for c in json.loads(out)["checks"] if c["name"] == "saved_wind")
    assert check["status"] == "fail" and round(check["value"], 2) == 0.64 and check["limit"] == 1.0


def test_saved_wind_calm_or_all_configs(run_cli, tmp_path):
    """A file whose simulations flew in calm air is judged as before (no saved_wind); --all-configs gives a row
    no-go in its saved wind as no-go, naming the saved_wind check."""
    calm = tmp_path / "calm.ork"
    calm.write_text(ork_text(PRINTABLE).replace("<windaverage>2.0</windaverage>", "<windaverage>0.0</windaverage>"),
                    encoding="utf-8")
    code, out, _ = run_cli("analyze", calm)
    assert "saved_wind " not in out and "  ready: GO — 1 warning, the first: In the lightest crosswind" in out
    code, out, _ = run_cli("analyze", PRINTABLE, "--all-configs")
    row = next(line for line in out.splitlines() if "[B6-4]" in line)
    assert row.split()[-3:] == ["stable", "NO-GO", "saved_wind"], row


SIMPLE = ORK / "a-simple-model-rocket.ork"
TUBE = "<radius>auto 0.0125</radius>"


def _simple(tmp_path, name: str, added: str) -> Path:
    """a-simple-model-rocket.ork with ``added`` after its body tube's radius (a plain-XML .ork)."""
    text = ork_text(SIMPLE)
    assert text.count(TUBE) == 1
    path = tmp_path / name
    path.write_text(text.replace(TUBE, TUBE + added), encoding="utf-8")
    return path


def _launch_mass(out: str) -> float:
    return float(next(line.split()[1] for line in out.splitlines() if line.strip().startswith("launch  ")))


def test_override_flag_not_true_or_false_is_warned_and_kept(run_cli, tmp_path):
    """<overridesubcomponentsmass>1</…> was read as false without a word; OpenRocket's BooleanSetter warns and keeps
    the value it had: false by default, true after the legacy <overridesubcomponents>true."""
    mass = "<overridemass>0.040</overridemass>"
    _, given, _ = run_cli("analyze", _simple(tmp_path, "t.ork", mass + "<overridesubcomponentsmass>true"
                                                                      "</overridesubcomponentsmass>"))
    _, one, _ = run_cli("analyze", _simple(tmp_path, "one.ork", mass + "<overridesubcomponentsmass>1"
                                                                       "</overridesubcomponentsmass>"))
    assert "warning: Body tube: <overridesubcomponentsmass> is '1', not true or false; ignored, as OpenRocket " \
           "ignores it: false kept" in one
    assert _launch_mass(one) > _launch_mass(given) + 10   # the tube's own 40 g on top of its contents
    _, legacy, _ = run_cli("analyze", _simple(tmp_path, "legacy.ork", mass + "<overridesubcomponents>true"
                                              "</overridesubcomponents><overridesubcomponentsmass>1"
                                              "</overridesubcomponentsmass>"))
    assert "is '1', not true or false; ignored, as OpenRocket ignores it: true kept (from " \
           "<overridesubcomponents>)" in legacy
    assert _launch_mass(legacy) == _launch_mass(given)   # OpenRocket's: the legacy flag's true stands
    _, empty, _ = run_cli("analyze", _simple(tmp_path, "empty.ork", "<overridemass></overridemass>"))
    assert "warning: Body tube: <overridemass> is empty; ignored, as OpenRocket ignores it: no mass override" in empty


def test_two_stages_mounts_of_one_name_told_apart(run_cli, tmp_path):
    """A booster stage duplicated, names kept (both "Booster", each with its "Booster motor mount"): "motor H148R in
    'Booster motor mount' ignites after separation … the burn analysed is that of the H148R in 'Booster motor
    mount'" named the two mounts alike."""
    import copy
    import xml.etree.ElementTree as ET
    root = ET.fromstring(ork_text(ORK / "two-stage-high-power-rocket.ork"))
    stages = root.find("rocket/subcomponents")
    booster = next(s for s in stages if s.findtext("name") == "Booster")
    stages.append(copy.deepcopy(booster))
    path = tmp_path / "three.ork"
    path.write_text(ET.tostring(root, encoding="unicode"), encoding="utf-8")
    _, out, _ = run_cli("analyze", path)
    assert ("warning: motor H148R in 'Booster motor mount (Booster, stage 2)' ignites after separation: counted as a "
            "fixed mass of 309 g; the burn analysed is that of the H148R in 'Booster motor mount (Booster, stage 3)'"
            in out)
    assert "warning: Booster motor mount (Booster, stage 3): AeroTech H148R offers no 0 s delay" in out


def test_batch_row_carries_the_saved_wind():
    """batch's row of the 3D-printable B6 read a bare go ("envelope" its only warned check) where analyze leads with
    saved_wind: NO-GO in its saved simulation's 2 m/s (0.64 cal there). The row now names it, as analyze's checks
    do (a file whose simulations flew in calm air has none: commands/saved_wind.saved_wind, tested above)."""
    from windtunnel.studies.batch import BatchOptions, file_row
    row = file_row(PRINTABLE, None, BatchOptions())
    assert row["ready"] == "no-go" and row["warned_checks"].split() == ["envelope"], row
    assert "saved_wind" in row["failed_checks"].split()


def test_the_api_assess_of_an_ork_carries_the_saved_wind():
    """windtunnel.assess, "as windtunnel analyze assesses it", left the saved wind out as batch did; a Launch given
    states the day, as --wind does, and is judged alone."""
    import windtunnel
    assessed = windtunnel.assess(PRINTABLE)
    assert [c.name for c in assessed.checks if c.status == "fail"] == ["saved_wind"] and assessed.ready == "no-go"
