"""Findings of the motors fixer's round (tests/test_fixmotors_findings.py): the delay-source sentence, ..."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

J350_P = """
name = "J350 single"
units = { length = "mm", mass = "g" }
[[component]]
kind = "nose"
shape = "vonkarman"
length = 300
diameter = 57.5
thickness = 2
material = "fibreglass"
[[component]]
kind = "body"
length = 900
diameter = 57.5
thickness = 1.7
material = "fibreglass"
[[fins]]
count = 3
root_chord = 140
tip_chord = 50
span = 65
sweep = 80
thickness = 3
material = "fibreglass"
[motor]
designation = "J350W"
manufacturer = "AeroTech"
mount_diameter = 38
delay = "P"
[recovery]
kind = "parachute"
deploy = "apogee"
diameter = 1000
cd = 0.8
"""


def test_the_delay_source_names_the_file_flown_and_tells_the_delay_given_from_the_listed(run_cli, write_design):
    """The J350W flown is AeroTech_J350_1.eng (its header's delays "0"); the .rse of 340 mm lists 6, 10, 14 s.
    The sentence said "Its delays (P (plugged)) are the bundled AeroTech J350W's of 340 mm (AeroTech_J350.rse): its
    file lists 0": the P given called the motor's delays, and "its file" read as the .rse, which lists 6-10-14."""
    code, out, err = run_cli("analyze", write_design(J350_P), "--json")
    assert code in (0, 1), err
    message = {c["name"]: c for c in json.loads(out)["checks"]}["ejection_delay"]["message"]
    assert ("The delay given is P (plugged); the J350W's listed delays (6, 10, 14 s) are the bundled AeroTech "
            "J350W's of 340 mm (AeroTech_J350.rse), as AeroTech_J350_1.eng lists 0, RASP's placeholder where none "
            "is listed.") in message, message
    assert "Its delays (P" not in message
    code, out, _ = run_cli("motors", "K1100")
    assert code == 0 and ("delays of the K1100T: the bundled AeroTech K1100T's of 410 mm (AeroTech_K1100.rse), as "
                          "AeroTech_K1100.eng lists 0, RASP's placeholder where none is listed") in out, out


def _staging_2(run_cli, path) -> dict:
    code, out, err = run_cli("analyze", path, "--json")
    assert code in (0, 1), err
    return {c["name"]: c for c in json.loads(out)["checks"]}["staging_2"]


def test_a_booster_s_0_s_charge_firing_before_a_timer_is_said_on_staging(run_cli, write_design):
    """A C6-0 booster under a sustainer lit by a timer 1.5 s after burnout: the stack flew joined to 3.36 s and
    staging_2 passed at 45.8 m/s, silent that the booster's charge fires at burnout (1.86 s) straight into the
    sustainer's nozzle, which lights it there at 86 m/s. Lit by the timer at the burnout itself, nothing is said."""
    from conftest import EXAMPLES
    text = (EXAMPLES / "two_stage.toml").read_text()
    timed = text.replace('[[stage]]\n', '[[stage]]\nignition = "burnout"\nignition_delay = "1500 ms"\n', 1)
    assert timed != text
    check = _staging_2(run_cli, write_design(timed))
    assert check["status"] == "warn", check
    assert ("the C6 below it has a 0 s delay, and its charge fires at 1.86 s (86.2 m/s, 96 m up), 1.50 s before "
            "the timer, straight into the sustainer's nozzle with the stages still joined") in check["message"]
    at_burnout = text.replace('[[stage]]\n', '[[stage]]\nignition = "burnout"\n', 1)
    check = _staging_2(run_cli, write_design(at_burnout, "at_burnout.toml"))
    assert "before the timer" not in check["message"], check


def test_a_design_with_no_lug_or_rail_button_says_the_rail_guides_it_its_full_length(run_cli, write_design):
    """nolug.ork (the simple rocket, its lug deleted) gave "rail exit (1 m rail): 17.4 m/s" and a passing
    rail_exit_speed, silent that nothing in the design rides a rail: the rail's full length is then taken as
    guidance (vehicle.rail_travel's rule; from the aft guide where there is one). Said now in the summary line, the
    check and fly's rail exit; a design with its lug says nothing of it."""
    from conftest import EXAMPLES
    text = (EXAMPLES / "alpha.toml").read_text()
    bare = text[:text.index("[[lug]]")]
    said = "no launch lug or rail button in the design: taken as guided the rail's full 1 m"
    code, out, err = run_cli("analyze", write_design(bare))
    assert code in (0, 1), err
    line = next(li for li in out.splitlines() if li.strip().startswith("rail exit (1 m rail):"))
    assert line.endswith(f"; {said}"), line
    assert "It leaves the 1 m rail at " in out and f"m/s ({said})." in out, out
    code, out, err = run_cli("fly", write_design(bare))
    assert code == 0 and f"no guide          {said}" in out, out
    code, out, _ = run_cli("analyze", EXAMPLES / "alpha.toml")
    assert "no launch lug or rail button" not in out


SIMPLE_ORK = "/work/shared/reference/openrocket/a-simple-model-rocket.ork"


def test_compare_with_motor_names_the_motor_as_the_stored_run_s_difference(run_cli):
    """--compare --motor D12-5 asked "is the stored simulation of an earlier version of the design?" of the masses'
    +26 %, which the user's own --motor made; the line names that cause now."""
    if not Path(SIMPLE_ORK).exists():
        pytest.skip("reference file not here")
    code, out, err = run_cli("analyze", SIMPLE_ORK, "--compare", "--motor", "D12-5")
    assert code in (0, 1), err
    line = next(li for li in out.splitlines() if "the stored run differs from this design" in li)
    assert line.endswith(", as --motor replaced its motor ([C6-5] in the stored run): compare without --motor to "
                         "check the stored run against the design"), line
    assert "earlier version" not in out


def _ork_with(tmp_path, name: str, edit) -> Path:
    """The simple rocket's .ork with its XML edited by ``edit``, written as ``name``."""
    import zipfile
    if not Path(SIMPLE_ORK).exists():
        pytest.skip("reference file not here")
    xml = zipfile.ZipFile(SIMPLE_ORK).read("rocket.ork").decode()
    path = tmp_path / name
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("rocket.ork", edit(xml))
    return path


def test_stored_simulations_of_one_configuration_on_different_rods_are_each_named(run_cli, tmp_path):
    """Two stored simulations of the default configuration, one on a 3 m rod (first) and one on 1 m: the comparison
    flew the first's 3 m, but the note "OpenRocket's saved simulation … launched from a 3 m rod; here the rail is
    1 m" was gone from analyze and fly (stored_launch gave no rod unless all agreed). The rods are named now."""
    import re

    def edit(xml):
        sim4 = re.search(r'<simulation status="uptodate">\s*<name>Simulation 4</name>.*?</simulation>', xml,
                         re.S).group(0)
        long = sim4.replace("<name>Simulation 4</name>", "<name>Sim 4 long rod</name>").replace(
            "<launchrodlength>1.0</launchrodlength>", "<launchrodlength>3.0</launchrodlength>")
        assert long != sim4
        return xml.replace(sim4, long + "\n" + sim4)
    path = _ork_with(tmp_path, "dupsim_first.ork", edit)
    said = ("OpenRocket's saved simulations of this configuration launched from rods of 3 m ('Sim 4 long rod') and "
            "1 m ('Simulation 4'); here the rail is 1 m (--rail \"3 m\" for 'Sim 4 long rod')")
    for command in ("analyze", "fly"):
        code, out, err = run_cli(command, path)
        assert code in (0, 1) and said in out, (command, out, err)
    code, out, _ = run_cli("analyze", path, "--rail", "3 m")
    assert "launched from rods" not in out


PODS_ORK = "/work/shared/reference/openrocket/pods-airframes-and-winglets.ork"


def test_a_mixed_cluster_s_motor_line_names_every_motor_lit(run_cli, tmp_path):
    """A C6 core with an A3T in each wing pod: the motor line named only "motor Estes 2×A3T", the C6 counted as a
    fixed mass unnamed there (the verdict honestly INCOMPLETE). It names the C6 beside it now."""
    import re
    import zipfile
    if not Path(PODS_ORK).exists():
        pytest.skip("reference file not here")
    xml = zipfile.ZipFile(PODS_ORK).read("rocket.ork").decode()
    config = re.search(r'<motorconfiguration configid="(ebe43947[^"]*)"', xml).group(1)
    i = xml.find("<name>Pod body")
    j = xml.find("<radius>0.0068707</radius>", i) + len("<radius>0.0068707</radius>")
    mount = ('<motormount><ignitionevent>automatic</ignitionevent><ignitiondelay>0.0</ignitiondelay><overhang>0.0'
             f'</overhang><motor configid="{config}"><type>single</type><manufacturer>Estes</manufacturer>'
             '<designation>A3T</designation><diameter>0.013</diameter><length>0.045</length><delay>3.0</delay>'
             '</motor></motormount>')
    path = tmp_path / "pods_motor.ork"
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("rocket.ork", xml[:j] + mount + xml[j:])
    code, out, err = run_cli("analyze", path)
    line = next(li for li in out.splitlines() if li.startswith("  motor "))
    assert line.endswith("), and beside it the Estes C6-5 (counted as a fixed mass: one burn per stage is "
                         "modelled)"), (line, err)


def test_motor_names_as_typed(run_cli, write_design, tmp_path):
    """A booster named with its delay was shown "staged B6-0-0 → C6-7"; "½A6-2" was not recognised, though
    one-character fractions are read in quantities; file = "C6.eng" (not there) gave no hint of the bundled
    Estes_C6.eng or designation = "C6"; a batch of a folder's 12 motor files printed 12 "left out" lines."""
    from conftest import EXAMPLES
    code, out, err = run_cli("analyze", EXAMPLES / "two_stage.toml", "--motor", "2=B6-0")
    assert "staged B6-0 → C6-7" in out and "B6-0-0" not in out, (out, err)
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--motor", "½A6-2")
    assert code == 0 and "motor Estes 1/2A6 (1/2A" in out, err
    text = (EXAMPLES / "alpha.toml").read_text()
    assert 'file = "Estes_C6.eng"' in text
    code, _, err = run_cli("analyze", write_design(text.replace('file = "Estes_C6.eng"', 'file = "C6.eng"')))
    assert code == 2 and ('did you mean file = "Estes_C6.eng" (bundled) or designation = "C6" (the bundled '
                          "library's)?") in err, err
    code, _, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--motor", "C6.eng")
    assert code == 2 and "C6.eng: no such file; did you mean the bundled Estes_C6.eng or the bundled library's C6 " \
                         "(a designation, not a file)?" in err, err
    from windtunnel.inputs.motors import bundled_folder
    folder = tmp_path / "club"
    folder.mkdir()
    (folder / "alpha.toml").write_text(text.replace('file = "Estes_C6.eng"', 'designation = "C6-5"'))
    engines = sorted(p for p in bundled_folder().iterdir() if p.suffix == ".eng")[:4]
    for p in engines:
        (folder / p.name).write_bytes(p.read_bytes())
    from windtunnel.studies.batch import expand
    _, _, notes = expand([str(p) for p in sorted(folder.iterdir())])
    said = [n for n in notes if n.startswith("left out")]
    assert len(said) == 1 and said[0].startswith(f"left out {len(engines)} motor files (a design's [motor] file "
                                                 "names its own): "), notes
