"""The third slips pass: what fly, the options and the Python API took wrongly or in silence. Each CLI case runs in a
fresh process (``run_module``, as a user types it); the API's in this one, its warnings caught."""
import json
import os
import subprocess
import sys
import warnings

import numpy as np
import pytest

import windtunnel
from windtunnel import InputError

from conftest import EXAMPLES, ROOT
from test_module_entry import run_module
from test_slips2_findings import _nose_shoulder, _two_stage

ALPHA = str(EXAMPLES / "alpha.toml")


def _one_line(run, *fragments):
    """A refusal as the project gives one: exit 2, one line on stderr naming what is wrong, no traceback."""
    assert run.returncode == 2, run.stderr
    assert run.stderr.count("\n") == 1 and "Traceback" not in run.stderr, run.stderr
    for fragment in fragments:
        assert fragment in run.stderr, run.stderr
    return run.stderr


def test_a_staged_fly_says_the_readers_warnings_once_as_analyze_does(tmp_path):
    """fly of an .ork whose booster names no <separationevent> flew it staged without the reader's word of it (analyze
    said it): now fly says it once, in the text and its --json, as the file's reader gives it (inputs/ork/staging);
    the stack's "ignites after separation: counted as a fixed mass" is not, as the staged flight lights that motor."""
    path = _two_stage(tmp_path, None, "bare.ork")
    said = [w for w in windtunnel.load(path).warnings if "<separationevent>" in w]
    assert len(said) == 1   # (the reader's own sentence: what fly must say)
    text = run_module("fly", str(path), cwd=tmp_path)
    assert text.returncode == 0, text.stderr
    assert text.stdout.count(f"  warning: {said[0]}") == 1
    assert "counted as a fixed mass" not in text.stdout
    flown = run_module("fly", str(path), "--json", cwd=tmp_path)
    assert json.loads(flown.stdout)["flight"]["warnings"].count(said[0]) == 1
    same = run_module("fly", str(_two_stage(tmp_path, "ejection", "said.ork")), cwd=tmp_path)
    assert "<separationevent>" not in same.stdout   # (an event given: nothing to say)


def test_a_single_stage_fly_says_a_shoulder_wider_than_its_bore_once(tmp_path):
    path = _nose_shoulder(tmp_path, "0.01235")
    run = run_module("fly", str(path), cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    assert run.stdout.count("shoulder is 24.7 mm across, wider than its bore") == 1


def test_a_margin_in_calibers_is_read_with_its_unit_and_a_percentage_is_refused(tmp_path):
    """--min-margin "1.5 cal" was "not a valid number" where the README speaks in calibers: read as 1.5; a percentage
    (OpenRocket's other margin) or a length is refused naming the unit taken, a comma decimal with its fix."""
    def band(*args):
        run = run_module("analyze", ALPHA, "--json", *args, cwd=tmp_path)
        assert run.returncode == 0, run.stderr
        return json.loads(run.stdout)["margin_bands"]
    assert band("--min-margin", "1.5 cal", "--max-margin", "4 calibers") == band("--min-margin", "1.5",
                                                                                 "--max-margin", "4")
    assert band("--min-margin", "1.5 cal")["marginal_below_cal"] == 1.5
    _one_line(run_module("analyze", ALPHA, "--min-margin", "15%", cwd=tmp_path), "--min-margin", "percentage",
              "in calibers")
    _one_line(run_module("analyze", ALPHA, "--max-margin", "2 in", cwd=tmp_path), "--max-margin", "not 'in'")
    _one_line(run_module("analyze", ALPHA, "--min-margin", "1,5 cal", cwd=tmp_path), "Write 1.5")


def test_a_bare_alpha_that_reads_as_radians_is_said_and_taken_as_degrees(tmp_path):
    """analyze --alpha 0.26 gave "CP at 0.26°" in silence, where 0.26 rad is the memo's 15°: taken as degrees still
    (the option's unit), said on stderr naming both readings; "0.26 deg" says it is meant."""
    def at(*args):
        run = run_module("analyze", ALPHA, "--json", *args, cwd=tmp_path)
        assert run.returncode == 0, run.stderr
        return json.loads(run.stdout), run.stderr
    bare, said = at("--alpha", "0.26")
    meant, quiet = at("--alpha", "0.26 deg")
    assert "--alpha 0.26 reads as radians (0.26 rad = 14.9°)" in said and "taken as 0.26°" in said
    assert "warning" not in quiet and bare["cp_at_alpha"] == meant["cp_at_alpha"]
    assert bare["cp_at_alpha"]["alpha_deg"] == 0.26
    assert "warning" not in at("--alpha", "15")[1]


def test_an_alpha_in_radians_is_said_in_degrees_to_a_hundredth(tmp_path):
    """--alpha 0.5rad was printed "CP at 28.6479°", every digit of the conversion: the summary gives four figures,
    the JSON the angle whole (math.degrees(0.5))."""
    import math
    text = run_module("analyze", ALPHA, "--alpha", "0.5rad", cwd=tmp_path)
    data = json.loads(run_module("analyze", ALPHA, "--alpha", "0.5rad", "--json", cwd=tmp_path).stdout)
    assert data["cp_at_alpha"]["alpha_deg"] == pytest.approx(math.degrees(0.5), rel=1e-12)
    assert f"CP at {math.degrees(0.5):.2f}°" in text.stdout and "28.6479" not in text.stdout, text.stdout


def test_an_alpha_grid_in_radians_that_reads_as_degrees_is_warned_of_and_one_made_in_radians_is_not():
    rocket = windtunnel.load(ALPHA)
    with pytest.warns(windtunnel.UnitWarning, match=r"alpha \[0, 0.5, 1, 1.5\] is read in radians \(0–85.94°\), "
                                                   r"but reads as degrees too \(0–1.5° in whole and half degrees\): "
                                                   r"for degrees give alpha_deg="):
        windtunnel.pivot(rocket, alpha=[0, 0.5, 1, 1.5], pivots=20)
    with warnings.catch_warnings():   # (a grid in tenths of a radian is one in radians: api3's correction)
        warnings.simplefilter("error", windtunnel.UnitWarning)
        windtunnel.pivot(rocket, alpha=np.linspace(0, 1.5, 16), pivots=20)
        windtunnel.pivot(rocket, alpha=np.linspace(0, np.pi / 2, 16), pivots=20)
        windtunnel.pivot(rocket, alpha=np.radians(np.arange(0, 91, 5)), pivots=20)
        windtunnel.pivot(rocket, alpha_deg=np.linspace(0, 1.5, 16), pivots=20)   # (its name says degrees)
        windtunnel.analyze(rocket, alpha=15)
    with pytest.warns(windtunnel.UnitWarning, match=r"alpha_deg ends at 1.5708°, which reads as radians \(90°\)"):
        windtunnel.pivot(rocket, alpha_deg=np.linspace(0, np.pi / 2, 16), pivots=20)
    with pytest.warns(windtunnel.UnitWarning, match=r"alpha=0.26 is read in degrees.*0.26 rad = 14.9°"):
        windtunnel.analyze(rocket, alpha=0.26)


def test_a_bare_mass_or_wall_is_warned_of_once_in_a_loop_in_a_fresh_python(tmp_path):
    """load(mass=45) reads 45 g, as documented, but the API is otherwise SI: said once (Python's default filter, at
    the caller's line), with the unit it was read in; with the unit written, nothing is said."""
    code = ("import windtunnel\nfor _ in range(3):\n    windtunnel.load('meshes/alpha.stl', mass=45)\n"
            "windtunnel.load('meshes/alpha.stl', mass='45 g', wall='0.8 mm')\n")
    run = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=300,
                         env={**os.environ, "PYTHONPATH": str(ROOT / "src")})
    assert run.returncode == 0, run.stderr
    assert run.stderr.count("UnitWarning") == 1 and "<string>:3: UnitWarning" in run.stderr
    assert 'a bare mass=45 is read in g (45 g)' in run.stderr


def test_at_site_takes_kelvin_a_unit_or_refuses_a_number_no_launch_day_has():
    """at_site(temperature=30) flew in air at 30 K (10 times as dense) in silence, and "30 C" was a TypeError."""
    from windtunnel import Atmosphere
    assert Atmosphere.at_site(0.0, 288.15).state(0).temperature == pytest.approx(288.15)
    assert Atmosphere.at_site(1400.0, "30 C").state(0).temperature == \
        pytest.approx(Atmosphere(1400.0, temperature="30 C").state(0).temperature)
    with pytest.raises(InputError, match=r'at_site.temperature: 30 K is -243 °C, no launch day\'s .* give "30 C" '
                                         r'\(30 °C\) or "30 F" \(-1 °C\)'):
        Atmosphere.at_site(0.0, 30)
    for bad in (float("nan"), True, 400.0):
        with pytest.raises(InputError, match="at_site.temperature"):
            Atmosphere.at_site(0.0, bad)


def test_export_refuses_units_it_would_not_write(tmp_path):
    """export -o d.toml --units in wrote a design file in mm, its --units dropped in silence."""
    _one_line(run_module("export", ALPHA, "-o", str(tmp_path / "d.toml"), "--units", "in", cwd=tmp_path),
              "--units", "written in mm")
    assert not (tmp_path / "d.toml").exists()


def test_a_spread_without_its_plus_minus_or_with_a_comma_is_said_what_to_write(tmp_path):
    _one_line(run_module("dispersion", ALPHA, "-n", "2", "--mass", "10%", cwd=tmp_path), '--mass', 'write "±10%"')
    _one_line(run_module("dispersion", ALPHA, "-n", "2", "--mass", "±10,5%", cwd=tmp_path), "write 10.5")


def test_a_choice_typed_capitalised_is_the_choice(tmp_path):
    """fly --method Rigid --finish Smooth was refused as not one of its choices (--paper A4 was taken)."""
    typed = run_module("fly", ALPHA, "--json", "--method", "Rigid", "--finish", "Smooth", cwd=tmp_path)
    plain = run_module("fly", ALPHA, "--json", "--method", "rigid", "--finish", "smooth", cwd=tmp_path)
    assert typed.returncode == 0, typed.stderr
    assert json.loads(typed.stdout)["flight"]["apogee"] == json.loads(plain.stdout)["flight"]["apogee"]
