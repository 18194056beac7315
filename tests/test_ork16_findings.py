"""Findings of the tester ork16 on .ork input: what export writes of a file's motor configurations, stage and
subassembly CG overrides exported, the B6's data by its delay, a launch motor's ignition delay and the stored
run's temperature."""
from __future__ import annotations

from pathlib import Path

import pytest

from windtunnel import analyze, load

DATA = Path(__file__).parent / "data" / "ork"
SIMPLE = DATA / "a-simple-model-rocket.ork"            # five configurations, the fourth ([C6-5]) the default
TWO_STAGE = DATA / "two-stage-high-power-rocket.ork"   # two, the first (H148R×2) the default


# 1. export wrote the default configuration only, and said nothing of the others; --config was refused

def test_export_says_which_configuration_it_wrote_and_which_it_left_out(run_cli, tmp_path):
    out = tmp_path / "two.toml"
    code, stdout, err = run_cli("export", TWO_STAGE, "-o", out)
    assert code == 0, err
    said = ("configuration 1 of 2, [H148R-0; H148R-0] (the file's default); not written: 2 [I59WN-P; I357T-14] "
            "(export --config N writes one)")
    assert said in stdout
    assert f"# motor {said}" in out.read_text().splitlines()[:3]


def test_export_config_writes_that_configuration_as_analyze_takes_it(run_cli, tmp_path):
    out = tmp_path / "two2.toml"
    code, stdout, err = run_cli("export", TWO_STAGE, "-o", out, "--config", "2")
    assert code == 0, err
    assert "configuration 2 of 2, [I59WN-P; I357T-14] (chosen with --config" in stdout
    written, ork = analyze(out), analyze(load(TWO_STAGE, config="2"))
    assert written.rocket.motor.motor.designation == ork.rocket.motor.motor.designation == "I357T"
    assert written.launch.mass == pytest.approx(ork.launch.mass, rel=1e-9)
    assert written.launch_margin.calibers == pytest.approx(ork.launch_margin.calibers, abs=1e-6)
    simple = tmp_path / "a.toml"
    code, stdout, _ = run_cli("export", SIMPLE, "-o", simple, "--config", "[B4-4]")
    assert code == 0 and "not written: 1 [A8-3], 3 [C6-3], 4 [C6-5], 5 [C6-7]" in stdout
    assert load(simple).motor.motor.designation == "B4"


def test_export_config_is_refused_as_analyze_refuses_it(run_cli, tmp_path):
    code, _, err = run_cli("export", SIMPLE, "-o", tmp_path / "a.toml", "--config", "9")
    assert code == 2
    assert "--config: no configuration '9'; the file has: 1 [A8-3], 2 [B4-4]" in err
    assert not (tmp_path / "a.toml").exists()
    code, _, err = run_cli("export", Path(__file__).parents[1] / "examples" / "alpha.toml", "-o",
                           tmp_path / "b.toml", "--config", "2")
    assert code == 2 and "--config: applies to OpenRocket (.ork) files only" in err


# 2. an override's CG covering subcomponents shifted every part alike: the export wrote CGs past their parts' ends

def edited(tmp_path: Path, source: Path, edit, name: str = "edited.ork", whole: bool = False) -> Path:
    """``source`` with ``edit(rocket element)`` (``whole``: of the file's root, its simulations too) applied, as a
    new .ork."""
    import xml.etree.ElementTree as ET
    import zipfile
    with zipfile.ZipFile(source) as z:
        members = {n: z.read(n) for n in z.namelist()}
    inner = next(n for n in members if n.endswith(".ork"))
    root = ET.fromstring(members[inner])
    edit(root if whole else root.find("rocket"))
    members[inner] = ET.tostring(root, encoding="utf-8", xml_declaration=True)
    path = tmp_path / name
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        for n, data in members.items():
            z.writestr(n, data)
    return path


def overridden(element, **values) -> None:
    import xml.etree.ElementTree as ET
    for tag, value in values.items():
        ET.SubElement(element, tag).text = value


def stage_cg(rocket, cg="0.26"):   # the simple rocket's stage, its subcomponents' CG at 260 mm
    overridden(rocket.find("subcomponents/stage"), overridecg=cg, overridesubcomponentscg="true")


def booster_mass_cg(rocket):   # the two-stage file's booster, 1.0 kg at 0.3 m with its subcomponents
    booster = rocket.findall("subcomponents/stage")[1]
    overridden(booster, overridemass="1.0", overridesubcomponentsmass="true", overridecg="0.3",
               overridesubcomponentscg="true")


@pytest.mark.parametrize("source, edit", [(SIMPLE, stage_cg), (TWO_STAGE, booster_mass_cg)],
                         ids=["stage cg", "booster mass and cg"])
def test_an_override_moving_its_parts_exports_a_file_of_the_same_rocket(run_cli, tmp_path, source, edit):
    ork = edited(tmp_path, source, edit)
    out = tmp_path / "x.toml"
    code, _, err = run_cli("export", ork, "-o", out)
    assert code == 0, err
    code, stdout, err = run_cli("analyze", out)   # was refused: "component[0].cg: 118.3 mm is outside the part"
    assert code in (0, 1), err
    # each placed where the design reader finds room for it: the ring clamped onto the rocket's aft face (the
    # simple rocket's 400 mm, the two-stage's 2051 mm) read NO-GO, "no room for it (nothing can be centred there)"
    assert "no room for it" not in stdout, stdout
    written, read = analyze(out), analyze(ork)
    for state in ("launch", "burnout"):
        a, b = getattr(written, state), getattr(read, state)
        assert a.mass == pytest.approx(b.mass, rel=1e-9)
        assert a.cg == pytest.approx(b.cg, abs=1e-9)
        assert a.inertia == pytest.approx(b.inertia, rel=1e-9)
    assert written.launch_margin.calibers == pytest.approx(read.launch_margin.calibers, abs=1e-9)


def test_the_simple_rockets_stage_cg_is_its_hand_sum(tmp_path):
    # 48.2 g of airframe at 260 mm and the 23.1 g C6 at its own CG: the tester's 296.6 mm by hand
    a = analyze(edited(tmp_path, SIMPLE, stage_cg))
    motor = next(p for p in a.parts if p.kind == "motor")
    airframe = a.launch.mass - motor.mass
    assert (airframe * 0.26 + motor.mass * motor.cg) / a.launch.mass == pytest.approx(a.launch.cg, abs=1e-9)
    assert round(a.launch.cg * 1000, 1) == 296.6


def test_the_part_table_marks_the_parts_an_override_moved(run_cli, tmp_path):
    code, stdout, _ = run_cli("analyze", edited(tmp_path, SIMPLE, stage_cg))
    ring = next(line for line in stdout.splitlines() if "Centering ring" in line and "453.5 mm" in line)
    assert ring.rstrip().endswith("*")
    assert "  * CG moved by the CG override of 'Sustainer', covering its subcomponents" in stdout

    def tube_cg(rocket):
        overridden(rocket.find("subcomponents/stage/subcomponents/bodytube"), overridecg="0.1",
                   overridesubcomponentscg="true")
    code, stdout, _ = run_cli("analyze", edited(tmp_path, SIMPLE, tube_cg, "tube.ork"))
    rows = [line for line in stdout.splitlines() if line.strip().endswith("*")]
    assert len(rows) == 1 and "Body tube" in rows[0] and "126.7 mm" in rows[0]   # only the tube was moved
    assert "CG override of 'Body tube'" in stdout


def test_an_override_no_placing_within_the_parts_gives_is_refused_naming_it(run_cli, tmp_path):
    ork = edited(tmp_path, SIMPLE, lambda r: stage_cg(r, "0.45"))   # behind the 400 mm rocket's parts
    code, _, err = run_cli("export", ork, "-o", tmp_path / "x.toml")
    assert code == 2 and "Sustainer: its CG override covering its subcomponents puts theirs where no placing" in err
    assert not (tmp_path / "x.toml").exists()

    def tube_own(rocket):   # the tube's own CG 450 mm from the nose tip, past its 100–400 mm
        overridden(rocket.find("subcomponents/stage/subcomponents/bodytube"), overridecg="0.35", overridemass="0.02")
    code, _, err = run_cli("export", edited(tmp_path, SIMPLE, tube_own, "own.ork"), "-o", tmp_path / "y.toml")
    assert code == 2 and "Body tube: its CG override puts its CG 450.0 mm from the nose tip, past its ends" in err


# 3. the Estes B6 flown as B6-2/4/6 was its booster B6-0's data (15.6 g, not the B6's 18.22 g)

def _file_mass(name: str) -> float:
    """A bundled thrustcurve.org file's launch mass, kg, read off its text (an .rse's initWt in g, an .eng
    header's last number in kg): independent of the readers."""
    import re
    from windtunnel.inputs.motor_catalogue import member
    text = member(name)[1].decode("utf-8", errors="replace")
    if name.endswith(".rse"):
        return float(re.search(r'initWt="([\d.]+)"', text).group(1)) / 1000
    header = next(line for line in text.splitlines() if line.strip() and not line.startswith(";"))
    return float(header.split()[5])


@pytest.mark.parametrize("name, file", [
    ("Estes B6-4", "Estes_B6.rse"), ("Estes B6-2", "Estes_B6.rse"), ("Estes B6-0", "Estes_B6.eng"),
    ("Estes E9-6", "Estes_E9.rse"), ("Estes E9-P", "Estes_E9.rse"), ("Estes E9-0", "Estes_E9.eng"),
    ("Quest C6-3", "Quest_C6.rse"), ("Quest C6-0", "Quest_C6.eng"),
    ("Estes A8-3", "Estes_A8.rse"), ("Estes C6-5", "Estes_C6.rse")])   # (their files agree: as before)
def test_a_delay_flies_the_mass_of_its_own_file(name, file):
    from windtunnel.inputs import motors
    motor, _ = motors.find(name)
    assert motor.total_mass == pytest.approx(_file_mass(file), abs=5e-5)


def test_the_booster_is_its_own_entry_and_a_bare_name_is_not_it():
    from windtunnel.inputs import motors
    assert motors.find("B6-0")[0].delays == ("0",) and motors.find("B6-0")[0].designation == "B6-0"
    bare = motors.find("B6")[0]
    assert (bare.designation, bare.delays, round(bare.total_mass * 1000, 2)) == ("B6", ("2", "4", "6"), 18.22)
    assert not bare.namesakes   # the B6-0 is named so: no other "B6" to tell apart from the Estes one


def test_the_3d_printable_rocket_with_a_b6_4_weighs_what_openrocket_stored(run_cli):
    # OpenRocket's stored run of its configuration 2 (B6-4) starts at 76 g: the file's own B6 (18.2 g), not 73.0 g
    code, out, _ = run_cli("analyze", DATA / "3d-printable-nose-cone-and-fins.ork", "--motor", "B6-4")
    row = next(line.split() for line in out.splitlines() if line.strip().startswith("launch "))
    assert row[1:5] == ["75.6", "g", "235.5", "mm"] and row[5] == "1.02"
    code, out, _ = run_cli("analyze", SIMPLE, "--motor", "B6-4")
    assert "motor Estes B6 (B, 4.33 N·s, burn 0.86 s, delay 4 s)" in out
    assert next(line for line in out.splitlines() if line.strip().startswith("launch ")).split()[5] == "2.73"


def test_an_ork_naming_a_b6_without_its_digest_flies_the_b6(run_cli, tmp_path):
    def no_digest(rocket):
        for motor in rocket.iter("motor"):
            digest = motor.find("digest")
            if digest is not None:
                motor.remove(digest)
    ork = edited(tmp_path, DATA / "3d-printable-nose-cone-and-fins.ork", no_digest)
    code, out, _ = run_cli("analyze", ork, "--config", "2")
    assert "motor Estes B6 (B, 4.33 N·s, burn 0.86 s, delay 4 s)" in out and "B6-0" not in out


# 4. a launch motor's <ignitiondelay> was left out without a word (OpenRocket counts its times from launch)

def _ignition_delay(seconds: str):
    def edit(rocket):
        for el in rocket.find("subcomponents/stage").iter("ignitiondelay"):
            el.text = seconds
    return edit


def test_a_launch_motors_ignition_delay_is_said_with_how_to_compare_times(run_cli, tmp_path):
    ork = edited(tmp_path, SIMPLE, _ignition_delay("2.0"))
    code, out, _ = run_cli("fly", ork)
    said = ("warning: the motor of 'Sustainer' lights 2 s after launch (its <ignitiondelay>), where the rocket only "
            "waits on the pad: flown lit at 0 s, the same flight, but its times count from ignition and OpenRocket's "
            "from launch: add 2 s to each time here")
    assert code in (0, 1) and said in out
    plain = run_cli("fly", SIMPLE)[1]
    apogee = [next(line for line in o.splitlines() if "time to apogee" in line) for o in (out, plain)]
    assert apogee[0] == apogee[1]   # the same flight: only the pad's wait
    assert "ignitiondelay" not in run_cli("analyze", edited(tmp_path, SIMPLE, _ignition_delay("0.0"), "z.ork"))[1]


# 5. the stored run's conditions line left out the temperature it flew at

def test_the_stored_runs_conditions_name_the_temperature_flown(run_cli, tmp_path):
    import json
    import xml.etree.ElementTree as ET

    def hot_high(rocket):   # every stored run: an extended ISA of 303.15 K at a 1500 m site (the tester's cond.ork)
        for c in rocket.iter("conditions"):
            c.find("launchaltitude").text = "1500.0"
            for old in c.findall("atmosphere"):
                c.remove(old)
            air = ET.SubElement(c, "atmosphere", model="extendedisa")
            ET.SubElement(air, "basetemperature").text = "303.15"
            ET.SubElement(air, "basepressure").text = "84556"   # the standard day's at 1500 m: only the heat differs
    ork = edited(tmp_path, SIMPLE, hot_high, whole=True)
    code, out, _ = run_cli("analyze", ork, "--compare")
    assert "flown in the stored run's conditions: 1 m rod, 0° from vertical, site 1500 m, 30.0 °C, " in out
    flight = json.loads(run_cli("analyze", ork, "--compare", "--json")[1])["openrocket"]["flight"]
    assert flight["ground_temperature_c"] == pytest.approx(30.0)
    assert "site 0 m, 15.0 °C (standard), " in run_cli("analyze", SIMPLE, "--compare")[1]
