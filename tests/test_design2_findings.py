"""Tester "design"'s findings: a warning whose other reading of the design takes the launch margin below the one
required left GO (a step's lift the CP leaves out, a span read tip to tip, a weighed mass in another unit, a density
in lb/ft³)."""
from __future__ import annotations

import json

# The tester's hand-check rocket: a 40 mm body, a balsa cone, three 4 mm birch plywood fins (18.1 g computed),
# 20 g of payload and a C6: MARGINAL 0.88 cal, NO-GO, as it stands.
DESIGN = """name = "Hand check"
units = {{ length = "mm", mass = "g" }}
motor = {{ designation = "C6-5", mount_diameter = 18 }}
recovery = {{ kind = "parachute", diameter = 300 }}

[[component]]
kind = "nose"
shape = "conical"
length = 100
diameter = {nose}
material = "balsa"
{nose_extra}
[[component]]
kind = "body"
length = 400
diameter = 40
thickness = 1
material = "cardboard"

[[fins]]
kind = "trapezoidal"
count = 3
root_chord = 80
tip_chord = 40
span = {span}
sweep = 30
thickness = 4
{fin_material}
{fin_extra}
[[mass]]
name = "payload"
mass = 20
position = 200
"""


def design(tmp_path, name="d.toml", nose=40, span=40, nose_extra="", fin_extra="",
           fin_material='material = "birch plywood"'):
    path = tmp_path / name
    path.write_text(DESIGN.format(nose=nose, span=span, nose_extra=nose_extra, fin_extra=fin_extra,
                                  fin_material=fin_material))
    return path


def ready_line(out: str) -> str:
    return next(line for line in out.splitlines() if line.strip().startswith("ready:"))


def test_a_step_that_takes_the_margin_below_the_required_fails(run_cli, tmp_path):
    """A 20 mm nose on the 40 mm body read STABLE 1.97 cal, GO, while its own step warning said the margin shown was
    overstated by about 1.3 cal (by hand: a zero-length transition's CNα 2(1 − 0.25) = 1.5 at 100 mm puts the CP
    at 372 mm, 0.66 cal). Read so the margin is below 1 cal: the step fails, no-go."""
    code, out, err = run_cli("analyze", design(tmp_path, nose=20))
    assert code == 0, err
    line = ready_line(out)
    assert "NO-GO" in line and "overstated by about 1.3 cal" in line, line
    assert "read so, the launch margin is 0.66 cal, below the 1 cal required" in line, line
    # a small step out (a 36 mm nose) on a rocket stable enough stays a warning: read so, the margin still passes
    code, out, err = run_cli("analyze", design(tmp_path, "small.toml", nose=36, span=50))
    body = next(line for line in out.splitlines() if line.strip().startswith("body ") and "→" in line)
    assert code == 0 and " warn " in body and "overstated" in body and "ready: GO" in out, out


def test_a_span_tip_to_tip_that_flips_the_verdict_is_incomplete_and_leads(run_cli, tmp_path):
    """span = 120 (the fins' width tip to tip: 40 mm a fin) read 1.60 cal, GO — 6 warnings, the first the wind
    limit's; the one that decides the verdict (read so, 0.88 cal) was second. One reading GO, the other NO-GO: ready
    is incomplete, and the ready line is that warning."""
    path = design(tmp_path, span=120)
    code, out, err = run_cli("analyze", path)
    assert code == 0, err
    line = ready_line(out)
    assert "INCOMPLETE — One reading of the design is GO, the other NO-GO: '3 trapezoidal fins' span 120 mm" in line
    assert "read so, the launch margin is 0.88 cal, not 1.60); that is below the 1 cal required" in line, line
    code, out, err = run_cli("analyze", path, "--json")
    data = json.loads(out)
    assert data["ready"] == "incomplete" and data["ready_reason"].startswith("One reading of the design is GO")
    assert [c["name"] for c in data["checks"] if c.get("undecided")] == ["fins"]


def test_a_density_lighter_than_any_foam_is_said_with_its_lb_ft3_reading(run_cli, tmp_path):
    """`density = 10` (meant as lb/ft³, 160 kg/m³) on the nose was taken as 10 kg/m³, lighter than any foam (15),
    and not said. It warns now, with the number as lb/ft³ (×16.018) and the launch margin read so."""
    path = design(tmp_path, nose_extra="", span=50)
    path.write_text(path.read_text().replace('diameter = 40\nmaterial = "balsa"', 'diameter = 40\ndensity = 10', 1))
    code, out, err = run_cli("analyze", path)
    assert code == 0, err
    size = next(line for line in out.splitlines() if line.strip().startswith("size "))
    assert " warn " in size and "'nose': 10 kg/m³ is lighter than any foam" in size, size
    assert "10 lb/ft³ is density = 160.2 (read so, the launch margin is" in size, size


def test_a_mesh_density_lighter_than_any_foam_warns(run_cli):
    """The same for a mesh's --density: `--density 10` was read as 10 kg/m³ in silence."""
    from conftest import ROOT
    code, out, err = run_cli("analyze", ROOT / "meshes" / "alpha.stl", "--density", "10", "--with",
                             ROOT / "meshes" / "extras" / "alpha.toml")
    assert code == 0, err
    assert ("warning: --density: 10 kg/m³ is lighter than any foam (the lightest are 15–40 kg/m³): densities are in "
            "kg/m³, and 10 lb/ft³ is --density 160.2") in out, out


def test_a_weighed_mass_in_another_unit_that_flips_the_verdict_is_incomplete(run_cli, tmp_path):
    """Plywood fins weighed 18.1 g typed `mass = 0.0181` (kg) in a file of grams read 18 mg: STABLE 1.60 cal, GO, the
    fins 0.0 g, where the same fins computed from their material read 0.88 cal, NO-GO. The weighed mass is held to
    what the material weighs for the part's size: far off, the reading in another unit that fits is named, the
    margin read so, and one reading GO, the other NO-GO, is incomplete."""
    code, out, err = run_cli("analyze", design(tmp_path, fin_extra="mass = 0.0181"))
    assert code == 0, err
    line = ready_line(out)
    assert "INCOMPLETE — One reading of the design is GO, the other NO-GO: '3 trapezoidal fins': mass = 0.0181 (g)" \
        in line, line
    assert 'did you mean mass = "0.0181 kg" (18.1 g)? Read so, the launch margin is 0.88 cal, not 1.60' in line


def test_a_weighed_nose_far_from_its_material_is_said(run_cli, tmp_path):
    """A balsa cone (7.12 g solid) given `mass = 0.25` (0.25 oz, 7.09 g) read 1.43 cal for 1.92 without a word, and a
    700 g one, denser than steel, passed too: each warns, the first with its ounce reading, the other asking
    whether the number is wrong, each with the margin read so; a plausible 7 g one says nothing."""
    found = {}
    for mass in ("0.25", "700", "7"):
        path = design(tmp_path, f"n{mass}.toml", span=50, nose_extra=f"mass = {mass}\n",
                      fin_material='material = "balsa"')
        code, out, err = run_cli("analyze", path)
        assert code == 0, err
        found[mass] = [line for line in out.splitlines() if line.strip().startswith("size ")] + [ready_line(out)]
    assert "'nose': mass = 0.25 (g), where a balsa nose of its size weighs" in found["0.25"][0]
    assert 'did you mean mass = "0.25 oz" (7.09 g)? Read so, the launch margin is' in found["0.25"][0]
    assert "a nose weight inside it is a [[mass]]): is the number wrong? Read as its material's" in found["700"][0]
    assert "GO — " in found["0.25"][-1] and "NO-GO" not in found["0.25"][-1]   # (no flip: both readings pass)
    assert found["7"][:-1] == []
