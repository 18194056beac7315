"""The Python API as a first-time user types it: its imports, its angles, its slips (the api3 stop)."""
import math
import os
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

import windtunnel
from windtunnel import InputError, UnitWarning

ROOT = Path(__file__).resolve().parents[1]
ALPHA = ROOT / "examples" / "alpha.toml"


def test_the_api_loads_no_command_module():
    """api.py imported commands.common (motored, to_json) and commands.fly (no_design_cg): the API hung on the
    command line's modules. A --motor load, a refused launch_cg, a flight and its JSON now load none of them."""
    code = ("import sys, windtunnel\n"
            f"r = windtunnel.load({str(ALPHA)!r}, motors='C6-3')\n"
            "try:\n    windtunnel.fly(r, launch_cg=0.2)\nexcept windtunnel.InputError as e:\n    print(e.field)\n"
            "windtunnel.to_json(windtunnel.fly(r))\n"
            "print(sorted(m for m in sys.modules if m.startswith('windtunnel.commands') or m == 'windtunnel.cli'))\n")
    run = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=300,
                         env={**os.environ, "PYTHONPATH": str(ROOT / "src")})
    assert run.returncode == 0, run.stderr
    assert run.stdout.split() == ["launch_cg", "[]"], run.stdout


@pytest.fixture(scope="module")
def alpha_rocket():
    return windtunnel.load(ALPHA)


@pytest.mark.parametrize("grid", [np.linspace(0, 1.2, 13), np.linspace(0, 1.5, 16), np.arange(0, 1.55, 0.05),
                                  [0, 0.25, 0.75, 1.25], np.radians(np.arange(0, 91, 5)),
                                  np.linspace(0, np.pi / 2, 16)], ids=str)
def test_a_radians_grid_is_not_asked_whether_it_is_degrees(alpha_rocket, grid):
    """pivot(alpha=numpy.linspace(0, 1.2, 13)), tenths of a radian (0–69°), was warned of as reading as degrees
    (every angle a round hundredth): a grid in radians' own steps is silent, and runs in radians."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", UnitWarning)
        exp = windtunnel.pivot(alpha_rocket, alpha=grid, pivots=20)
    assert exp.sweep.alpha == pytest.approx(np.asarray(grid, dtype=float))


def test_a_grid_of_whole_and_half_degrees_is_asked_and_one_past_pi_over_2_refused(alpha_rocket):
    """A grid whose every angle is a whole or half degree, [0, 0.5, 1, 1.5], is how a grid in degrees is typed:
    warned once, naming both readings; numpy.linspace(0, 15, 16) reads as 0–859° in radians and is refused,
    naming alpha_deg (as before)."""
    with pytest.warns(UnitWarning, match=r"alpha \[0, 0.5, 1, 1.5\] is read in radians \(0–85.94°\), but reads as "
                                         r"degrees too \(0–1.5° in whole and half degrees\): for degrees give "
                                         r"alpha_deg=\[0, 0.5, 1, 1.5\]") as said:
        exp = windtunnel.pivot(alpha_rocket, alpha=[0, 0.5, 1, 1.5], pivots=20)
    assert len(said) == 1 and said[0].filename == __file__   # (at the caller's line)
    assert exp.sweep.alpha[-1] == pytest.approx(1.5)   # read as documented: radians
    with pytest.raises(InputError, match=r"alpha: .*reads as degrees \(0–15°, as radians 0–859.4°\): give "
                                         r"alpha_deg=\[0, 1, 2, 3, 4, 5, …\]"):
        windtunnel.pivot(alpha_rocket, alpha=np.linspace(0, 15, 16), pivots=20)


def test_analyze_alpha_takes_its_unit_and_a_bare_number_stays_degrees(alpha_rocket):
    """analyze(alpha=) is degrees where pivot(alpha=) is radians: a bare number keeps its documented meaning
    (degrees, as --alpha), one that reads as radians is warned of at the caller's line, and either unit may be
    written: "0.26 rad" is the CP at 14.9°, as alpha=math.degrees(0.26) gives it."""
    deg = windtunnel.analyze(alpha_rocket, alpha=15).to_dict()["cp_at_alpha"]
    assert windtunnel.analyze(alpha_rocket, alpha="15 deg").to_dict()["cp_at_alpha"] == deg
    with warnings.catch_warnings():
        warnings.simplefilter("error", UnitWarning)
        rad = windtunnel.analyze(alpha_rocket, alpha="0.26 rad").to_dict()["cp_at_alpha"]
    assert rad == windtunnel.analyze(alpha_rocket, alpha=math.degrees(0.26)).to_dict()["cp_at_alpha"]
    assert rad["alpha_deg"] == pytest.approx(math.degrees(0.26), rel=1e-12)
    with pytest.warns(UnitWarning, match=r'alpha=0.26 is read in degrees.*\(0.26 rad = 14.9°\): for that give '
                                         r'alpha="0.26 rad"') as said:
        bare = windtunnel.analyze(alpha_rocket, alpha=0.26).to_dict()["cp_at_alpha"]
    assert said[0].filename == __file__ and bare["alpha_deg"] == 0.26
    for slip, words in (("15", r"'15' has no unit"), ("15 kg", "not of angle"), ([0, 5, 10], "pivot's alpha"),
                        (120, "outside 0–90")):
        with pytest.raises(InputError, match=words):
            windtunnel.analyze(alpha_rocket, alpha=slip)
    for field, value in (("alpha", 15), ("alpha_deg", 15.0)):   # pivot's grid given one angle, as analyze takes
        with pytest.raises(InputError, match=rf"{field}: is pivot's α grid in .*not one angle.*analyze\(alpha=15\)"):
            windtunnel.pivot(alpha_rocket, **{field: value})


def test_a_bare_fraction_is_read_alike_by_infill_and_turbulence(run_cli):
    """--turbulence 0.3 was read as 30 % with a warning where --infill 0.2 was refused: one rule now, a bare number
    below 1 is a fraction, read so and said; --infill 0.2 builds the print --infill 20 builds (its mass and margin),
    and load(infill=0.2) the one load(infill=20) does, said in a UnitWarning."""
    import json
    mesh, extras = ROOT / "meshes" / "alpha.stl", ROOT / "meshes" / "extras" / "alpha.toml"
    build = ("analyze", mesh, "--units", "mm", "--material", "PLA", "--wall", "1.2 mm", "--with", extras, "--json")
    code, out, err = run_cli(*build, "--infill", "0.2")
    assert code == 0 and "--infill 0.2 is read as the fraction 20 %; write 20% or 0.2% to say which" in err, err
    code20, out20, err20 = run_cli(*build, "--infill", "20")
    assert code20 == 0 and "fraction" not in err20
    fraction, percent = json.loads(out), json.loads(out20)
    assert fraction == percent   # (the whole document: margins, mass, build, warnings)
    code, _, err = run_cli("analyze", ALPHA, "--wind", "5 m/s", "--turbulence", "0.3")
    assert code == 0 and "--turbulence 0.3 is read as the fraction 30 %" in err
    with pytest.warns(UnitWarning, match=r"load: infill 0.2 is read as the fraction 20 %"):
        bare = windtunnel.load(mesh, wall="1.2 mm", infill=0.2, material="PLA")
    for same in (20, "20%"):
        assert windtunnel.analyze(windtunnel.load(mesh, wall="1.2 mm", infill=same, material="PLA")).launch.mass \
            == windtunnel.analyze(bare).launch.mass


def test_a_batch_row_says_its_warnings_in_words(run_cli, tmp_path):
    """A batch row carried a warnings count and no text: its warning_text now holds them, each of analyze --json's
    warnings and its warning checks' messages of that file, in the CSV and JSON, not on the terminal."""
    import csv
    import json
    mesh, ork = ROOT / "meshes" / "alpha.stl", ROOT.parent / "shared" / "reference" / "openrocket"
    files = [ALPHA, mesh, *(sorted(ork.glob("a-simple*.ork")))]
    code, out, err = run_cli("batch", *files, "--json", "--workers", "1")
    assert code == 0, err
    rows = json.loads(out)["rows"]
    for path, row in zip(files, rows):
        code, own, _ = run_cli("analyze", path, "--json")
        analyzed = json.loads(own)
        said = analyzed["warnings"] + [f"{c['name']}: {c['message']}" for c in analyzed["checks"]
                                       if c["status"] == "warn"]
        assert row["warning_text"] == " | ".join(said), path
        assert len(analyzed["warnings"]) == row["warning_count"]
    assert "units: assumed mm" in rows[1]["warning_text"] and "motor: No motor in the design" in rows[1]["warning_text"]
    assert rows[0]["warning_text"] == ""
    table = tmp_path / "rows.csv"
    code, shown, _ = run_cli("batch", *files, "-o", table, "--workers", "1")
    assert code == 0 and "warning_text" not in shown and "units: assumed" not in shown
    written = list(csv.DictReader(table.open(encoding="utf-8")))
    assert [r["warning_text"] for r in written] == [r["warning_text"] for r in rows]


DESIGN = """name = "fit"
units = {{ length = "{u}", mass = "g" }}
[[component]]
kind = "nose"
shape = "ogive"
length = {nose}
diameter = {d}
thickness = {wall}
material = "polystyrene"
[[component]]
kind = "body"
length = {body}
diameter = {d}
thickness = {wall}
material = "cardboard"
[[component]]
kind = "body"
name = "tail"
length = {tail}
diameter = {d}
thickness = {wall}
material = "cardboard"
[[fins]]
kind = "trapezoidal"
count = 3
root_chord = {chord}
tip_chord = {tip}
span = {span}
sweep = {tip}
thickness = {fin}
material = "balsa"
[motor]
designation = "G80"
mount_diameter = {bore}
[recovery]
kind = "parachute"
diameter = {chute}
cd = 0.8
"""


@pytest.mark.parametrize("unit", ["mm", "cm", "m", "in", "ft"])
@pytest.mark.parametrize("off", [-1e-5, 2e-5])   # m: the tail tube a hundredth of a mm short, the bore 0.02 mm wide
def test_a_motor_fit_says_its_two_numbers_apart_where_they_differ(tmp_path, unit, off):
    """A cm design's motor-fit warning read "12.4 cm" beside "12.4 cm" for a motor 0.01 mm longer than its tube:
    in every unit, a finding's value and limit differ as text wherever its two numbers (number, bound) differ."""
    import re
    from windtunnel import units
    from windtunnel.plausibility.motor_mount import motor_fit
    motor_length, motor_d = 0.124, 0.029   # (the bundled G80's, checked below)
    sizes = dict(nose=0.15, body=0.4, tail=motor_length + min(off, 0.0), d=0.041, wall=0.0005, chord=0.08,
                 tip=0.04, span=0.06, fin=0.003, chute=0.6, bore=motor_d + max(off, 0.0))
    path = tmp_path / f"fit_{unit}.toml"
    path.write_text(DESIGN.format(u=unit, **{k: f"{units.to(v, unit):.9g}" for k, v in sizes.items()}))
    rocket = windtunnel.load(path)
    assert rocket.motor.motor.length == pytest.approx(motor_length) and rocket.motor.motor.diameter == motor_d
    (fit,) = motor_fit(rocket)
    assert fit.status == ("warn" if off < 0 else "pass") and abs(fit.number - fit.bound) > 5e-6

    def shown(text: str) -> str:   # the number in the file's unit ("29 mm (1.142 in) motor": 1.142)
        return re.findall(rf"([0-9.e+-]+) {unit}\b", text)[-1]
    assert shown(fit.value) != shown(fit.limit), (fit.value, fit.limit)


def test_a_rocket_built_in_code_with_a_part_missing_or_of_the_wrong_kind_is_one_input_error(alpha_rocket):
    """MotorMount(None, x_aft=…) was an AttributeError from deep inside api_rocket; a string among the body, a
    number for the recovery, a tuple for a MassItem likewise or worse; a Rocket built in mm (a 270 m rocket) was
    analysed as one. Each is one InputError naming the part, as load refuses a file's."""
    from dataclasses import replace
    from windtunnel import MotorMount
    slips = {"Rocket.motor.motor": dict(motor=MotorMount(None, x_aft=0.27)),
             r"Rocket.body\[1\]": dict(body=(alpha_rocket.body[0], "tube")),
             "Rocket.recovery": dict(recovery=0.3),
             r"Rocket.masses\[0\]": dict(masses=(("chute", 0.01, 0.1),)),
             "Rocket.motor": dict(motor=alpha_rocket.motor.motor)}
    for field, change in slips.items():
        for call in (windtunnel.analyze, windtunnel.pivot, windtunnel.fly):
            with pytest.raises(InputError, match=rf"^examples/alpha.toml: {field}: expected a windtunnel\.|"
                                                 rf"{field}: expected a windtunnel\."):
                call(replace(alpha_rocket, **change))
    in_mm = replace(alpha_rocket, source="", body=tuple(replace(s, x0=s.x0 * 1000, length=s.length * 1000,
                                                                    r_fore=s.r_fore * 1000, r_aft=s.r_aft * 1000)
                                                          for s in alpha_rocket.body), fins=(), lugs=(), motor=None,
                    masses=(), recovery=None)
    for call in (windtunnel.analyze, windtunnel.pivot):
        with pytest.raises(InputError, match=r"length: the rocket is 2.7e\+05 mm long, outside the 0.05–20 m"):
            call(in_mm)
