"""The Python API as a notebook user meets it (api2): a fin of no thickness built in code, a ground temperature with
its unit, sub-degree pivot releases and a degree α grid, load's gram and millimetre arguments, the results' reprs."""
from __future__ import annotations

import os
from dataclasses import replace

import pytest

import windtunnel
from windtunnel import InputError

from conftest import EXAMPLES, ROOT
from test_api_rocket import hand_rocket


def test_a_fin_of_no_thickness_built_in_code_is_refused_a_meshs_is_read():
    """FinSet(thickness=0) built in code read GO with a "thinner than paper" warning; a design file and an .ork
    refuse a fin of no thickness, and so does the API now. A mesh's fins may be read 0 thick (their plates gave no
    thickness): a Rocket that load read from a mesh keeps working."""
    rocket = hand_rocket()
    flat = replace(rocket, fins=(replace(rocket.fins[0], thickness=0.0),))
    for call in (windtunnel.analyze, windtunnel.assess, windtunnel.pivot, windtunnel.fly):
        with pytest.raises(InputError, match=r"Rocket.fins\[0\] \('fins'\).thickness: 0 m: a fin has a thickness"):
            call(flat)
    mesh = windtunnel.load(ROOT / "meshes" / "alpha.stl", material="PLA")
    assert mesh.mesh is not None and mesh.fins[0].thickness > 0
    unmeasured = replace(mesh, fins=tuple(replace(f, thickness=0.0) for f in mesh.fins))
    read, as_loaded = windtunnel.analyze(unmeasured), windtunnel.analyze(mesh)   # read, not refused
    assert read.verdict == as_loaded.verdict and read.aero.cp == pytest.approx(as_loaded.aero.cp)


def test_atmosphere_takes_a_ground_temperature_with_its_unit():
    """Atmosphere(temperature=30) was a TypeError. With its unit it is the ground's temperature, as --temperature
    reads it; a bare number is refused naming the readings that are a launch day's (in SI it would be 30 K)."""
    from windtunnel.flight.atmosphere import standard
    for text, celsius in (("30 C", 30.0), ("86 F", 30.0), ("303.15 K", 30.0), ("-5 C", -5.0)):
        air = windtunnel.Atmosphere(1000.0, temperature=text)
        assert air.state(0.0).temperature == pytest.approx(celsius + 273.15)
        assert air.temperature_offset == pytest.approx(celsius + 273.15 - standard(1000.0)[0])
    assert windtunnel.Atmosphere(temperature="15 C") == windtunnel.Atmosphere()   # the standard day at sea level
    for bare, said in ((30, r'"30 C" \(30 °C\) or "30 F" \(-1 °C\)'), ("30", '"30 C"'), (300, r'"300 K" \(27 °C\)'),
                       (1000, "no reading of it")):
        with pytest.raises(InputError, match=f"Atmosphere.temperature: a bare .* has no unit: .*{said}"):
            windtunnel.Atmosphere(temperature=bare)
    with pytest.raises(InputError, match="not both"):
        windtunnel.Atmosphere(temperature="30 C", temperature_offset=5.0)
    with pytest.raises(InputError, match="site_temperature|launch site's ground temperature"):
        windtunnel.Atmosphere(temperature="90 C")
    hot = windtunnel.Launch(atmosphere=windtunnel.Atmosphere(temperature="40 C"))
    cool = windtunnel.Launch(atmosphere=windtunnel.Atmosphere(temperature="0 C"))
    alpha = EXAMPLES / "alpha.toml"
    assert windtunnel.fly(alpha, launch=hot).apogee.altitude > windtunnel.fly(alpha, launch=cool).apogee.altitude


def test_a_results_repr_is_one_short_line_its_data_kept(tmp_path):
    """demo() and fly() results printed 2–35 KB of repr in a notebook (every array of a Flight). Each result's repr
    is now one line, its verdict, margins, apogee …, said as the result's own fields are; the data stays in them."""
    import math
    alpha = EXAMPLES / "alpha.toml"
    checked, flight, exp = windtunnel.assess(alpha), windtunnel.fly(alpha), windtunnel.pivot(alpha)
    said = repr(checked)
    assert said.startswith("<Analysis 'Alpha-like': go, stable; margin ")
    assert f"{checked.launch_margin.calibers:.2f} cal at launch, {checked.burnout_margin.calibers:.2f} cal" in said
    assert f"{len(checked.checks)} checks, none failing" in said
    said = repr(flight)
    assert f"apogee {flight.apogee.altitude:.1f} m at {flight.apogee.time:.2f} s" in said
    assert f"{len(flight.t)} samples" in said and len(flight.t) > 100
    said = repr(exp)
    assert f"CP reading {exp.low_alpha.cp:.3f} m at 15°, {exp.high_alpha.cp:.3f} m at 90°" in said
    assert "α 0–90° (91 angles)" in said
    demo = windtunnel.demo(alpha, tmp_path / "pivot.gif", duration=1.0)
    assert repr(demo) == (f"<Demo '{tmp_path / 'pivot.gif'}': {demo.frames} frames at 15 fps, {demo.size[0]}×"
                          f"{demo.size[1]} px; returns, holds, points downstream (.to_dict() for all)>")
    sheet = windtunnel.worksheet(alpha, tmp_path / "sheet.pdf")
    assert f"{sheet.pages} pages (a4), 1 cutout sheet; centre of lateral area {sheet.lateral_centroid:.3f} m" in \
        repr(sheet)
    incomplete = windtunnel.analyze(windtunnel.load(ROOT / "meshes" / "alpha.stl"))   # a bare mesh: no margin said
    assert repr(incomplete).startswith("<Analysis 'alpha': incomplete: ") and " cal" not in repr(incomplete)
    for result in (checked, flight, exp, incomplete, demo, sheet, windtunnel.analyze(alpha)):
        assert len(repr(result)) < 400 and "\n" not in repr(result) and repr(result).endswith("(.to_dict() for all)>")
    assert math.isclose(flight.to_dict()["apogee"]["altitude"], flight.apogee.altitude)


def test_pivot_takes_a_sub_degree_release_with_its_unit_and_a_degree_grid_by_alpha_deg():
    """A sub-degree release could not be asked for: displacements=(0.5,) was refused as radians (the CLI's --low
    only warns), and an α grid in degrees (numpy.linspace(0, 1.5, 16)) was taken as radians, 0–86°. Now a
    displacement may carry its unit ("0.5 deg", "0.2618 rad"), a bare fraction still refused naming both readings,
    and alpha_deg= is the grid in degrees (alpha= in radians, as a Launch's angle and angle_deg)."""
    import math

    import numpy as np
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    half = windtunnel.pivot(rocket, displacements=("0.5 deg", 90))
    assert half.low_alpha.displacement == pytest.approx(math.radians(0.5))
    # the reading at 0.5° is the model's CP there, between Barrowman's (α → 0) and the one at 15°
    assert half.low_alpha.cp == pytest.approx(half.low_alpha.model_cp, abs=2e-3)
    assert windtunnel.pivot(rocket).low_alpha.cp < half.low_alpha.cp <= half.barrowman_cp + 1e-9
    same = windtunnel.pivot(rocket, displacements=(f"{math.radians(15)} rad", "90°"))
    assert same.low_alpha.cp == pytest.approx(windtunnel.pivot(rocket).low_alpha.cp, abs=1e-9)
    with pytest.raises(InputError, match=r'displacements\[0\]: 0.5 reads as radians \(0.5 rad = 28.65°.*give 28.6 for '
                                         r'0.5 rad, or "0.5 deg" for 0.5°'):
        windtunnel.pivot(rocket, displacements=(0.5, 90))
    with pytest.raises(InputError, match=r"displacements\[0\]: '0.5' has no unit"):
        windtunnel.pivot(rocket, displacements=("0.5",))
    with pytest.raises(InputError, match=r"displacements\[1\]: "):
        windtunnel.pivot(rocket, displacements=(15, "100 deg"))
    grid = np.linspace(0, 1.5, 16)
    degrees = windtunnel.pivot(rocket, alpha_deg=grid)
    assert degrees.sweep.alpha == pytest.approx(np.radians(grid))
    radians = windtunnel.pivot(rocket, alpha=grid)   # (tenths of a radian: not asked, api3_findings)
    assert "α 0–1.5° (16 angles)" in repr(degrees) and "α 0–85.94° (16 angles)" in repr(radians)
    # the same numbers as radians: the repr says which was run
    assert windtunnel.pivot.run(rocket, alpha_deg=list(range(0, 91, 5))).to_dict() == \
        windtunnel.pivot(rocket, alpha=np.radians(np.arange(0.0, 91.0, 5.0))).to_dict()
    with pytest.raises(InputError, match="alpha_deg: give the α grid once"):
        windtunnel.pivot(rocket, alpha=np.radians(grid), alpha_deg=grid)
    with pytest.raises(InputError, match=r"alpha_deg: the α grid rises from 0 .* to at most 90°"):
        windtunnel.pivot(rocket, alpha_deg=[0, 45, 120])
    with pytest.raises(InputError, match=r"reads as degrees .*: give alpha_deg=\[0, 1, 2, 3\]"):
        windtunnel.pivot(rocket, alpha=[0, 1, 2, 3])


def test_load_mass_and_wall_take_their_unit_and_a_bare_slip_names_both_readings():
    """load(mass=) was grams and wall= mm where the API is otherwise SI, with no word of it: a 45 g print given as
    mass=0.045 (kg meant) was refused as 0.045 g pointing at --mass. Now both take their unit ("45 g", "0.045 kg",
    "0.8 mm"); a bare number keeps its meaning (g, mm: a call written so reads as before), and a bare one no rocket
    or print has is refused naming both readings, its hint said as load's argument, not the command's option."""
    mesh = ROOT / "meshes" / "alpha.stl"
    with pytest.warns(windtunnel.UnitWarning, match=r'a bare mass=45 is read in g \(45 g\).*write mass="45 g"'):
        grams = windtunnel.load(mesh, mass=45)
    for same in ("45 g", "0.045 kg", "45 grams"):
        assert windtunnel.load(mesh, mass=same).masses[0].mass == pytest.approx(grams.masses[0].mass)
    assert grams.masses[0].mass == pytest.approx(0.045)
    with pytest.warns(windtunnel.UnitWarning, match=r'a bare wall=0.8 is read in mm \(0.8 mm\)'):
        shell = windtunnel.load(mesh, wall=0.8)
    assert windtunnel.analyze(windtunnel.load(mesh, wall="0.8 mm")).launch.mass == \
        pytest.approx(windtunnel.analyze(shell).launch.mass)
    with pytest.raises(InputError) as refused:
        windtunnel.load(mesh, mass=0.045)
    said = str(refused.value)
    assert said.startswith(f"{mesh}: mass: 0.045 g over the mesh's volume") and 'did you mean mass="45 g"?' in said
    assert 'a bare mass is read in grams, as --mass reads it' in said and 'mass="0.045 kg" or mass="0.045 g"' in said
    assert "--mass \"" not in said
    with pytest.raises(InputError, match=r'wall: 0.0008 mm is no printed wall .*wall="0.0008 m" or '
                                         r'wall="0.0008 mm"'):
        windtunnel.load(mesh, wall=0.0008)
    with pytest.raises(InputError, match=r'units: the rocket is 270 m long.*did you mean units="mm" \(0.27 m\)'):
        windtunnel.load(mesh, units="m")
    with pytest.raises(InputError, match=r'mass: .*did you mean units="mm"'):   # not '--units mm'
        windtunnel.load(mesh, units="cm", mass=45)


_HERE = {**os.environ, "PYTHONPATH": str(ROOT / "src")}   # this checkout's windtunnel in the fresh Python


def _readme_block(marker: str) -> str:
    """The README's first ```python block after ``marker``."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    after = text[text.index(marker):]
    return after[after.index("```python\n") + len("```python\n"):after.index("\n```", after.index("```python"))]


def test_the_readmes_rocket_built_in_code_runs_and_is_its_design_file():
    """There was no documented way to build a Rocket or a Motor in code. The README's example, run in a fresh
    Python as a notebook runs it, prints what it says; its Rocket is examples/alpha.toml with Estes_C6.eng, so its
    margins, CG, CP and flight are the file's, and its checks go as api_rocket holds a file's."""
    import subprocess
    import sys
    code = _readme_block("**A rocket built in code.**")
    run = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         timeout=300, env=_HERE)
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == "go 1.63"
    scope: dict = {}
    exec(compile(code.rsplit("\nprint(", 1)[0], "README", "exec"), scope)   # (its last line prints)
    built, design = scope["rocket"], EXAMPLES / "alpha.toml"
    mine, theirs = windtunnel.analyze(built), windtunnel.analyze(design)
    for a, b in ((mine.launch_margin.calibers, theirs.launch_margin.calibers), (mine.launch.cg, theirs.launch.cg),
                 (mine.burnout_margin.calibers, theirs.burnout_margin.calibers), (mine.aero.cp, theirs.aero.cp),
                 (mine.launch.mass, theirs.launch.mass)):
        assert a == pytest.approx(b, rel=1e-9)
    assert windtunnel.fly(built).apogee.altitude == pytest.approx(windtunnel.fly(design).apogee.altitude, rel=1e-6)
    with pytest.raises(InputError, match=r"Rocket.fins\[0\] \('fins'\).cant: 5 rad"):
        windtunnel.analyze(replace(built, fins=(replace(built.fins[0], cant=5),)))


def test_the_readmes_api_example_runs_in_a_fresh_python(tmp_path):
    """The README's Python API block was run by no test: run as a notebook user pastes it, in a fresh Python in a
    folder holding the examples, every line runs and writes the files it names."""
    import shutil
    import subprocess
    import sys
    shutil.copytree(EXAMPLES, tmp_path / "examples")
    code = _readme_block("`motors` are commands only")
    run = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True,
                         timeout=600, env=_HERE)
    assert run.returncode == 0, run.stderr
    assert run.stdout.splitlines()[0].startswith("stable 1.63")
    assert {"report.pdf", "pivot.gif", "sheet.pdf", "alpha.stl"} <= {p.name for p in tmp_path.iterdir()}


def test_the_apis_argument_checks_stand_on_no_command_line_module():
    """api_args reached into commands/ for click's option types (and pivot.run and api_args imported each other):
    the API's checks now read the rules the commands build their click types from (option_rules), so a notebook's
    analyze, assess and pivot load neither click nor a command, and each option's range is its argument's."""
    import subprocess
    import sys
    code = ("import sys, windtunnel\nrocket = windtunnel.load('examples/alpha.toml')\n"
            "windtunnel.analyze(rocket, mach=0.5); windtunnel.assess(rocket); windtunnel.pivot(rocket, pivots=50)\n"
            "print(sorted(m for m in sys.modules if m == 'click' or m.startswith('windtunnel.commands')))")
    run = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         timeout=300, env=_HERE)
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == "[]"
    import click
    from windtunnel.commands import analyze, demo, fly, pivot
    from windtunnel.option_rules import CHOICES, SPANS

    def param(command, name):
        return next(p for p in command.command.params if p.name == name).type
    for command, name, rule in ((analyze, "min_margin", "min_margin"), (analyze, "max_margin", "max_margin"),
                                (demo, "start", "release"), (demo, "duration", "demo_duration"),
                                (demo, "fps", "demo_fps"), (demo, "dpi", "demo_dpi"), (pivot, "pivots", "pivots"),
                                (pivot, "low", "release"), (pivot, "high", "release"), (fly, "dt", "flight_dt"),
                                (fly, "delay", "delay"), (pivot, "cdc", "crossflow_cd")):
        kind, span = param(command, name), SPANS[rule]
        assert (kind.min, kind.max, kind.min_open) == (span.low, span.high, span.low_open), (name, kind)
        assert isinstance(kind, click.IntRange) == span.whole
    for command, name in ((fly, "method"), (fly, "eject")):
        assert tuple(param(command, name).choices) == CHOICES[name]
    with pytest.raises(InputError, match=r"^mach: 5 is outside 0–3"):   # was a ValueError past the argument checks
        windtunnel.assess(EXAMPLES / "alpha.toml", mach=5)
