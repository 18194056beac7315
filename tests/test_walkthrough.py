"""What a fresh user met following the README and making the usual mistakes: each fixed, each pinned here."""
from __future__ import annotations

import re
import zipfile
from pathlib import Path

import pytest

import windtunnel
from test_user_trips import _inch_alpha
from windtunnel.inputs import motors

ROOT = Path(__file__).resolve().parents[1]
ORK = ROOT / "tests" / "data" / "ork"
TWO_STAGE = ORK / "two-stage-high-power-rocket.ork"
ALPHA = ROOT / "examples" / "alpha.toml"


def _one_line_refusal(result, *says):
    code, out, err = result
    assert code == 2 and out == "" and "Traceback" not in err and err.strip().count("\n") == 0, err
    for text in says:
        assert text in err, err
    return err


@pytest.mark.parametrize("command", ["analyze", "fly"])
def test_the_bundled_example_is_announced_once(run_cli, command):
    code, _, err = run_cli(command)
    assert code == 0
    assert err.count("no design given") == 1, err


def test_an_orks_motors_given_per_stage_fly_and_analyse(run_cli):
    """README: `analyze two-stage.ork --motor 1=I357T-14 --motor 2=H148R` was refused ("stage 2 is not in the
    design (stages 1–1)"): the upper configuration (stage 1 alone) was read with the booster's motor too. (The
    H148R is made with 6, 11 and 14 s, no 0: its .eng's lone 0 is RASP's placeholder.)"""
    specs = ("--motor", "1=I357T-14", "--motor", "2=H148R")
    code, out, err = run_cli("analyze", TWO_STAGE, *specs)
    assert code == 0, err
    stage_1 = next(line for line in out.splitlines() if line.strip().startswith("stage 1 after separation"))
    assert "I357T" in stage_1
    assert "staged H148R → I357T" in out
    code, out, err = run_cli("fly", TWO_STAGE, *specs)
    assert code == 0, err
    assert re.search(r"motor \w+ H148R ignites at 0\.00 s", out) and re.search(r"motor \w+ I357T-14, ignites at", out), out
    # stages 1…1 chosen by the user: a motor for stage 2 is still refused
    _one_line_refusal(run_cli("analyze", TWO_STAGE, "--stage", "1", "--motor", "2=I357T-14"), "stage 2")


def test_a_motor_named_with_its_maker_is_found():
    assert motors.find("Estes C6-5") == motors.find("C6-5", "Estes")
    assert motors.find("apogee C6-4")[0].manufacturer == "Apogee"
    with pytest.raises(KeyError):
        motors.find("Nobody C6-5")


def test_a_delay_not_offered_lists_the_delays_in_order(run_cli):
    err = _one_line_refusal(run_cli("analyze", ALPHA, "--motor", "C6-9"), "no bundled C6 offers a 9 s delay")
    # several C6s of different makers and sizes: each entry's own delays, in order ("0, 3, 5, 7 for the 18 × 70 mm
    # Estes C6 (Estes_C6.rse); 4, 7, 10 for the 13 × 83 mm Apogee C6 …"), a plugged "P" last where one is made
    entries = re.findall(r"(?:delays: |; )([\dP, ]+) for the ([^;]+?) \(", err)
    assert len(entries) >= 3 and any("Estes C6" in name for _, name in entries), err
    for delays, name in entries:
        listed = delays.split(", ")
        numbers = [float(d) for d in listed if d != "P"]
        assert numbers == sorted(numbers) and ("P" not in listed or listed[-1] == "P"), (name, listed)
    assert "in the bundled library" not in err          # said once, where it is true: "no motor …"
    _one_line_refusal(run_cli("analyze", ALPHA, "--motor", "Z99-5"), "no motor 'Z99-5' in the bundled library")


def _ork_without_motors(tmp_path) -> Path:
    """a-simple-model-rocket.ork with its motors taken out of the motor mount (as a design before one is chosen)."""
    source = zipfile.ZipFile(ORK / "a-simple-model-rocket.ork")
    name = next(n for n in source.namelist() if n.endswith((".ork", ".xml")))
    text = re.sub(r"<motor configid=.*?</motor>", "", source.read(name).decode("utf-8"), flags=re.S)
    path = tmp_path / "no_motor.ork"
    with zipfile.ZipFile(path, "w") as out:
        out.writestr(name, text)
    return path


def test_a_missing_motor_is_added_where_the_input_holds_it(run_cli, tmp_path):
    """An .ork without a motor was told to add "[motor]" (a design file's table) or use --with (a mesh's)."""
    ork = _ork_without_motors(tmp_path)
    assert windtunnel.load(ork).motor is None
    _one_line_refusal(run_cli("fly", ork), "motor configuration, or --motor")
    code, out, _ = run_cli("analyze", ork)
    assert code == 0 and "OpenRocket design's motor configuration" in out and "[motor]" not in out
    code, out, _ = run_cli("analyze", ROOT / "meshes" / "alpha.stl")
    assert "--with extras.toml" in out and "[motor] in the design file" not in out


def test_a_mesh_units_option_takes_the_spelled_out_unit(run_cli, tmp_path):
    """--units inches (as a design file's units table takes it) reads the mesh as --units in does."""
    import json
    path = _inch_alpha(tmp_path)
    results = []
    for unit in ("inches", "in"):
        code, out, err = run_cli("analyze", path, "--units", unit, "--json")
        assert code == 0, err
        results.append(json.loads(out))
    assert results[0]["length"] == results[1]["length"] == pytest.approx(0.27, rel=1e-3)
    _one_line_refusal(run_cli("analyze", path, "--units", "furlongs"), "--units")


@pytest.mark.parametrize("args, says", [
    (("report", ALPHA, "-o", "{tmp}/report.png"), "the report is written as .pdf"),
    (("report", ALPHA, "-o", "{tmp}/report.pdf", "--png", "{tmp}/forum.jpg"), "the picture is written as .png"),
    (("batch", ALPHA, "-o", "{tmp}/results.xlsx"), "as CSV (.csv) or as --json prints it (.json)"),
    (("sweep", ALPHA, "--vary", "fins[0].span=30:60:2", "-o", "{tmp}/sweep.txt"),
     "as CSV (.csv) or as --json prints it (.json)"),
])
def test_an_output_named_for_another_format_is_refused(run_cli, tmp_path, args, says):
    """A PDF saved as report.png, or CSV as results.xlsx, opens as nothing the user expects; nothing is written."""
    _one_line_refusal(run_cli(*[str(a).format(tmp=tmp_path) for a in args]), says)
    assert list(tmp_path.iterdir()) == []


def test_a_mass_behind_the_tail_says_where_the_tail_is(run_cli, write_design):
    """A [[mass]] position given from the tail, or in another unit, was refused without the numbers."""
    from test_design_errors import GOOD
    path = write_design(GOOD + '[[mass]]\nname = "payload"\nmass = 10\nposition = 900\n')
    _one_line_refusal(run_cli("analyze", path), "mass[0].position: 900 mm is behind the rocket's aft end (at 270 mm")


@pytest.mark.parametrize("line, hint", [
    ('name = Alpha', 'text goes in quotes: name = "Alpha"'),
    ('name = "t"\n[[mass]]\nname = "x"\nmass = 5\nposition = 90 mm',
     'a number with its unit goes in quotes: position = "90 mm"'),
    ("name = " + "A" * 100, 'text goes in quotes: name = "' + "A" * 57 + '…"'),   # shortened, its quotes kept
    # a key pasted twice: it was "a number with its unit goes in quotes: cd = "0.9"", the key never named
    ('name = "t"\n[recovery]\nkind = "parachute"\ndiameter = 300\ncd = 0.9\ncd = 0.9',
     "cd is given twice in its table: keep one"),
])
def test_a_value_toml_refuses_for_want_of_quotes_says_so(run_cli, write_design, line, hint):
    """TOML's own "Invalid value" / "Expected newline" at ``name = Alpha`` or ``position = 90 mm`` left a
    hobbyist guessing; the line says what to write."""
    from test_design_errors import GOOD
    path = write_design(GOOD.replace('name = "t"', line, 1))
    _one_line_refusal(run_cli("analyze", path), "TOML syntax error", hint)


def test_a_bundled_motor_file_named_in_another_case_is_named(run_cli, tmp_path, monkeypatch):
    """`--motor estes_c6.eng` said "no such file", where the design file's reader names the file meant."""
    monkeypatch.chdir(tmp_path)
    _one_line_refusal(run_cli("analyze", ALPHA, "--motor", "estes_c6.eng"),
                      "estes_c6.eng: no such file; did you mean Estes_C6.eng (a bundled motor file")


def test_units_written_at_the_end_of_the_file_is_said_to_be_in_the_last_table(run_cli, write_design):
    """TOML puts `units = …` written last into the last [[lug]]: "units: missing" though the user sees it."""
    from test_design_errors import GOOD
    assert GOOD.count("units = ") == 1
    units = next(line for line in GOOD.splitlines() if line.startswith("units = "))
    lug = "[[lug]]\nlength = 30\ndiameter = 5\nposition = 150\n"
    path = write_design(GOOD.replace(units + "\n", "") + lug + units + "\n")
    _one_line_refusal(run_cli("analyze", path), "lug[0].units: is inside a [[lug]] table",
                      "move the units line to the top of the file")


@pytest.mark.parametrize("diameter, says", [("99", "no bundled motor is 99 mm across: the bundled motors are 6, 11"),
                                            ("0", "--diameter: must be > 0")])
def test_motors_of_a_diameter_none_has_is_one_line(run_cli, diameter, says):
    """`motors --diameter 99` (no query, nothing of that size) was a KeyError traceback."""
    _one_line_refusal(run_cli("motors", "--diameter", diameter), says)


def test_pivot_readings_in_the_wrong_order_are_refused(run_cli):
    """--low 50 --high 10 printed a "low-α CP" read at 50° and a "high-α CP" at 10°."""
    _one_line_refusal(run_cli("pivot", ALPHA, "--low", "50", "--high", "10"), "--low: 50° must be below --high")


def test_a_command_misspelt_is_named_and_the_british_spelling_runs(run_cli):
    code, out, err = run_cli("analyse", ALPHA)
    assert code == 0 and "verdict: STABLE" in out, err
    _one_line_refusal(run_cli("anlyze", ALPHA), "No such command 'anlyze': did you mean 'analyze'?")
    _one_line_refusal(run_cli("reprot", ALPHA), "did you mean 'report'?")
    _one_line_refusal(run_cli("xyz", ALPHA), "No such command 'xyz'")
    # an option typed as a command: said so ("version" had "did you mean 'dispersion'?")
    _one_line_refusal(run_cli("version"), "No such command 'version': the version is 'windtunnel --version'")
    _one_line_refusal(run_cli("help"),
                      "'windtunnel COMMAND --help' gives a command's options (see 'windtunnel --help')")


def test_windtunnel_alone_shows_its_help():
    """`windtunnel` with no command printed the help on one line of stderr, its newlines as "\\n", exit 2."""
    import subprocess
    import sys
    done = subprocess.run([sys.executable, "-m", "windtunnel"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0 and done.stderr == ""
    assert done.stdout.startswith("Usage: windtunnel [OPTIONS] COMMAND [ARGS]...\n") and "\\n" not in done.stdout
    assert "analyze" in done.stdout and "dispersion" in done.stdout


@pytest.mark.parametrize("mount, loose", [("mount_diameter = 18", False), ("mount_diameter = 22", True),
                                          ("mount_diameter = 19", False)])
def test_a_motor_loose_in_its_mount_is_not_said_to_fit(write_design, mount, loose):
    """An 18 mm C6 in a 22 mm mount (or a mount in the wrong unit) was "pass: the C6 fits the motor mount's
    bore"; it needs an adapter the model does not hold. (A 24 mm mount, wider than the 23 mm inside of the
    Alpha's tube, is no loose fit but no rocket at all: motor_fit fails it, tests/test_high_power.py.)"""
    from windtunnel.plausibility.motor_mount import motor_fit
    text = (ROOT / "examples" / "alpha.toml").read_text(encoding="utf-8")
    text = re.sub(r"mount_diameter = 18", mount, text).replace('file = "Estes_C6.eng"', 'designation = "C6-5"')
    found = motor_fit(windtunnel.load(write_design(text)))
    assert [f.status for f in found] == (["warn"] if loose else ["pass"])
    assert ("sits loose in the motor mount's bore" in found[0].message) == loose
