"""Findings of the API's testers: a part alone refused as such before its missing motor."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

import windtunnel

ROOT = Path(__file__).resolve().parents[1]
NOSE = Path("/work/shared/reference/realmesh/olx_nose.stl")
needs_nose = pytest.mark.skipif(not NOSE.is_file(), reason="the real meshes are not here")
PART_ALONE = "model: not of the whole rocket, and a flight needs every part: a nose cone alone"


@needs_nose
def test_fly_of_a_nose_cone_alone_names_the_part_not_the_motor():
    """A nose cone's mesh (no motor) was refused as "motor: none, and a flight needs one": a motor would not make
    it a rocket."""
    with pytest.raises(ValueError) as got:
        windtunnel.fly(windtunnel.load(NOSE))
    assert PART_ALONE in str(got.value) and "motor: none" not in str(got.value)
    run = subprocess.run([sys.executable, "-m", "windtunnel", "fly", str(NOSE)], capture_output=True, text=True,
                         cwd=ROOT, env={"PYTHONPATH": str(ROOT / "src"), "PATH": "/usr/bin:/bin"})
    assert run.returncode == 2 and PART_ALONE in run.stderr and "motor: none" not in run.stderr


def test_a_launch_tilt_in_radians_is_said_in_degrees_and_angle_deg_takes_degrees():
    """Launch(angle=…) is radians beside its bearing's degrees: angle=0.5 meant as 0.5° flew at 28.6°, inside every
    limit, with no word of it. Now fly's and assess's warnings say it first, and angle_deg takes degrees."""
    import math
    rocket = windtunnel.load(ROOT / "examples" / "alpha.toml")
    note = ("Launch.angle 0.5 rad = 28.6° from the vertical (a Launch's angle is in radians; Launch(angle_deg=28.6) "
            "gives it in degrees)")
    assert windtunnel.fly(rocket, launch=windtunnel.Launch(angle=0.5)).to_dict()["warnings"][0] == note
    assert windtunnel.assess(rocket, launch=windtunnel.Launch(angle=0.5)).to_dict()["warnings"][0] == note
    assert windtunnel.Launch(angle_deg=5) == windtunnel.Launch(angle=math.radians(5))
    assert not any("Launch.angle" in w for w in windtunnel.fly(rocket).warnings)   # the design's own: no note
    with pytest.raises(windtunnel.InputError, match="give the tilt once"):
        windtunnel.Launch(angle=0.1, angle_deg=5)
    with pytest.raises(windtunnel.InputError, match="launch.angle_deg: expected degrees"):
        windtunnel.Launch(angle_deg="5")


ALPHA = (ROOT / "examples" / "alpha.toml").read_text()


def refusal(tmp_path, text: str, name: str = "d.toml") -> str:
    path = tmp_path / name
    path.write_text(text)
    with pytest.raises(windtunnel.InputError) as got:
        windtunnel.load(path)
    return str(got.value)


def test_a_mass_item_s_cg_is_its_position_and_a_parachute_table_is_recovery(tmp_path):
    """[[mass]] cg = 200 was told "'cg' is a key of [[fins]] and [[component]] …: write it there"; [parachute]
    got only the list of known keys."""
    said = refusal(tmp_path, ALPHA + '\n[[mass]]\nname = "payload"\nmass = 20\ncg = 200\n')
    assert "cg: unknown key (did you mean 'position'?)" in said
    said = refusal(tmp_path, ALPHA.replace("[recovery]", "[parachute]"))
    assert "parachute: unknown key (did you mean 'recovery'?)" in said


@pytest.mark.parametrize("text, kind", [
    ('{"name": "x", "component": [{"kind": "nose", "length": 100}]}\n', "JSON"),
    ("name: Alpha\nunits:\n  length: mm\n", "YAML"),
    ("kind,length,diameter\nnose,100,40\nbody,400,40\n", "CSV"),
    ("<rocket><name>x</name></rocket>\n", "XML")])
def test_another_format_saved_as_toml_is_named(tmp_path, text, kind):
    """A JSON, YAML or CSV file saved as .toml got a bare "TOML syntax error: Invalid statement (at line 1, …)"."""
    assert f"; it looks like {kind}, not TOML: a design file is TOML" in refusal(tmp_path, text)


def test_a_designation_with_a_letter_after_its_delay_is_answered_with_the_motor(tmp_path):
    """designation = "C6-5T" got no "did you mean C6-5"."""
    said = refusal(tmp_path, ALPHA.replace('file = "Estes_C6.eng"', 'designation = "C6-5T"'))
    assert "no motor 'C6-5T' in the bundled library; did you mean C6-5?" in said


def test_a_density_is_read_with_its_unit(tmp_path):
    """density = "0.17 g/cm3" got only "must be a number": now read as 170 kg/m³, the same part as density = 170."""
    nose = ALPHA.index('kind = "nose"')
    at = ALPHA.index("material", nose)
    end = ALPHA.index("\n", at)

    def nose_mass(density):
        path = tmp_path / f"n{len(density)}.toml"
        path.write_text(ALPHA[:at] + f"density = {density}" + ALPHA[end:])
        return windtunnel.analyze(windtunnel.load(path)).launch.mass
    assert nose_mass('"0.17 g/cm3"') == pytest.approx(nose_mass("170"), rel=1e-12)
    assert nose_mass('"10 lb/ft3"') == pytest.approx(nose_mass(f"{10 * 0.45359237 / 0.3048 ** 3!r}"), rel=1e-12)
