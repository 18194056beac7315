"""Findings of the cad tester: the descent under a canopy far too large (stiff drag on a fixed step), fly saying
analyze's finding of an implausible recovery size, and the launch lugs of a mesh."""
from __future__ import annotations

import math
import re

import numpy as np
import pytest

from windtunnel.inputs import design

from conftest import EXAMPLES

ALPHA = EXAMPLES / "alpha.toml"


def _alpha_with(tmp_path, diameter: str, name: str = "alpha.toml"):
    """alpha.toml with its parachute's diameter written as ``diameter`` (its motor the bundled library's)."""
    text = ALPHA.read_text().replace("diameter = 300          #", f"diameter = {diameter}          #", 1)
    assert f"diameter = {diameter} " in text
    path = tmp_path / name
    path.write_text(text)
    return path


@pytest.mark.parametrize("diameter", ["6000", "12000"])
def test_a_canopy_far_too_large_lands_at_its_own_eq_26_speed(tmp_path, diameter):
    """A 6 m canopy on the 40 g Alpha sinks at about 0.2 m/s (memo eq. 26): a drag time constant of 10 ms, where
    the descent's 50 ms step diverged (0.07 m/s printed beside eq. 26's 0.21; at 12 m it never landed, or a
    'Mach 67' blamed on the motor). The landing is eq. 26's to 0.1 %."""
    from windtunnel.flight.trajectory import fly
    rocket = design.load(_alpha_with(tmp_path, diameter))
    flight = fly(rocket, method="rigid")
    assert flight.terminal_speed < 0.3
    assert flight.descent_rate == pytest.approx(flight.terminal_speed, rel=1e-3)
    assert flight.max_mach < 0.5


def test_a_settling_descent_under_a_huge_canopy_flown_together_is_the_one_flown_alone():
    """``rigid_phases.descents_together`` steps a canopy far too large as ``RigidFlight.descent`` does, to the bit,
    and both settle into the closed form (two segments) at eq. 26's speed."""
    import numpy as np

    from windtunnel.flight.rail import Launch
    from windtunnel.flight.recovery import terminal_speed
    from windtunnel.flight.rigid import Descent, Recorder, RigidFlight
    from windtunnel.flight.rigid_phases import phases_together
    from windtunnel.flight.vehicle import vehicle_of
    rocket = design.load(ALPHA)
    up = [0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
    cases = [(22.6, 5.0, [0.0, 0.0, 300.0, 0.0, 0.0, -5.0] + up), (5.0, 5.0, [0.0, 0.0, 200.0, 1.0, 0.0, 3.0] + up),
             (0.05, 4.0, [0.0, 0.0, 150.0, 0.0, 0.0, -8.0] + up)]

    def descents():
        launch = Launch(rail_length=1.0)
        return [Descent(RigidFlight(rocket, vehicle_of(rocket, launch.atmosphere), launch), Recorder(), t, list(s),
                        cds, {"ejection": (t, s[:6])}, None) for cds, t, s in cases]

    def numbers(d, result):
        segments = [[np.asarray(x).tolist() if x is not None else None for x in seg] for seg in d.rec.segments]
        return segments, {k: (float(v[0]), np.asarray(v[1]).tolist()) for k, v in d.events.items()}, repr(result)
    alone = []
    for d in descents():
        alone.append(numbers(d, d.alone()))
    together = descents()
    assert [numbers(d, r) for d, r in zip(together, phases_together(together))] == alone
    huge = together[0]
    assert len(huge.rec.segments) == 2   # stepped, then settled: the closed form
    weight = huge.flight.body.thrust_and_mass(10.0)[1] * 9.80665
    landing = huge.rec.segments[-1][1][5][-1]
    assert -landing == pytest.approx(terminal_speed(weight, 22.6, 1.225), rel=1e-3)


def test_a_descent_past_mach_3_is_not_blamed_on_the_motor():
    from windtunnel.flight.max_mach import too_fast
    said = too_fast(67.38, 0.27)
    assert "descent reaches Mach 67.38" in said and "climb peaks at Mach 0.27" in said
    assert "smaller motor" not in said
    assert "smaller motor" in too_fast(3.2)


def _line(text: str, start: str) -> str:
    return next(line.strip() for line in text.splitlines() if line.strip().startswith(start))


@pytest.mark.parametrize("diameter, unit", [("12", "mm"), ("300", "cm")])
def test_fly_says_analyze_s_recovery_size_slip(tmp_path, run_cli, diameter, unit):
    """A 12 mm parachute (meant 12 in) or a 3 m one (300 in a cm file, meant mm): analyze's descent_rate no-go
    names the unit; fly says the same finding of its own flight (it said a hard landing, or nothing)."""
    path = _alpha_with(tmp_path, diameter)
    if unit == "cm":   # the design's lengths in cm, its parachute's 300 kept as written
        text = path.read_text()
        text = re.sub(r"^(\s*(?:length|diameter|thickness|root_chord|tip_chord|span|sweep|position|"
                      r"mount_diameter|inner_diameter) = )([0-9.]+)",
                      lambda m: m.group(1) + (m.group(2) if m.group(2) == "300" else f"{float(m.group(2)) / 10:g}"),
                      text, flags=re.M)
        path.write_text(text.replace('length = "mm"', 'length = "cm"', 1))
    code, out, _ = run_cli("analyze", path)
    line = _line(out, "descent_rate")
    said = line[line.index(": is its diameter"):]   # (the landing before it: each command's own flight's)
    assert f"not the file's {unit}?" in said
    code, out, err = run_cli("fly", path)
    assert code == 0, err
    assert _line(out, "warning: It ").endswith(f"{said} (analyze: no-go)")


def test_fly_says_analyze_s_parachute_too_large_to_land(tmp_path, run_cli):
    """A 12 m parachute in a mm file (12000): analyze warns it lands at 0.1 m/s, drifting tens of km; fly says so
    (it said only 'had not landed 3600 s after launch')."""
    path = _alpha_with(tmp_path, "12000")
    _, out, _ = run_cli("analyze", path)
    said = _line(out, "descent_rate")
    assert "drifts about" in said and "(check its size)" in said
    code, out, err = run_cli("fly", path)
    assert code == 0, err
    line = _line(out, "warning: It lands at 0.1 m/s under the parachute")
    assert "km in a 20 mph wind (" in line and "; a 202.9 mm parachute would give 4.5 m/s (check its size)." in line
    rate = float(re.search(r"descent rate\s+([0-9.]+) m/s \(eq. 26: ([0-9.]+)\)", out).group(1))
    assert math.isclose(rate, 0.08, abs_tol=0.005)


# --- launch lugs on meshes: off the body, their roll, their unit ---------------------------------------------------

def _alpha_lug(tmp_path, off: float, roll: float, unit: str = "mm", turned: float = 37.0):
    """The Alpha drawn solid with a 5 mm rod 30 mm long standing ``off`` m off its body at design roll ``roll``°,
    the whole mesh then turned ``turned``° about its axis (its roll reference the mesh's own, not the design's),
    written in ``unit``."""
    import trimesh

    from windtunnel import meshing, units
    rocket = design.load(ALPHA)
    rod = trimesh.creation.cylinder(radius=0.0025, height=0.03, sections=32)
    rod.apply_transform(trimesh.transformations.rotation_matrix(math.pi / 2, [0, 1, 0]))
    r = rocket.fins[0].body_radius + 0.0025 + off
    rod.apply_translation([0.15, r * math.cos(math.radians(roll)), r * math.sin(math.radians(roll))])
    tris = np.concatenate([meshing.rocket_mesh(rocket, lugs=False), np.asarray(rod.triangles)])
    a = math.radians(turned)
    y, z = tris[:, :, 1].copy(), tris[:, :, 2].copy()
    tris[:, :, 1], tris[:, :, 2] = math.cos(a) * y - math.sin(a) * z, math.sin(a) * y + math.cos(a) * z
    path = tmp_path / f"lug_{off * 1000:g}mm_{unit}.stl"
    path.write_bytes(meshing.stl_bytes(tris / units.LENGTH[unit]))
    return path


def _lug_note(rocket) -> str:
    return next(w for w in rocket.warnings if w.startswith("a protrusion that is not a fin"))


@pytest.mark.parametrize("off, apart", [(0.0003, False), (0.001, True), (0.002, True)])
def test_a_lug_off_the_body_is_a_part_apart_as_a_fin_off_it_is(tmp_path, off, apart):
    """A lug 1 mm off the body was read as on it (the gap measured over the whole rocket's surface, to within
    2 mm), though fins 0.5 mm off are an exploded view; measured over the lug and the tube beside it, 0.3 mm is a
    glue line and 1 mm is a part apart."""
    import windtunnel
    rocket = windtunnel.load(_alpha_lug(tmp_path, off, 60.0), units="mm", material="PLA")
    said = [w for w in rocket.incomplete if "a separate part beside the rocket touches no other" in w]
    assert bool(said) == apart, rocket.incomplete
    if apart:
        gap = float(re.search(r"([0-9.]+) mm from the nearest", said[0])[1])
        assert gap == pytest.approx(off * 1000, abs=0.05)


@pytest.mark.parametrize("roll", [20.0, 45.0])
def test_a_lug_s_roll_is_from_the_first_fin_in_the_design_s_sense_and_from_the_nearest(tmp_path, roll):
    """A lug drawn at design roll 20° (45°) beside the Alpha's fins at 0/120/240°, the mesh turned 37°: its roll was
    the mesh's own frame's (57°, any number); it is from the first fin, in the design's sense (20°, 140° or 260°:
    which fin is first is the mesh's chance), and 20° from the nearest fin."""
    import windtunnel
    note = _lug_note(windtunnel.load(_alpha_lug(tmp_path, -0.0005, roll), units="mm", material="PLA"))
    found = re.search(r"roll (\d+)°, (\d+)° from the nearest fin", note)
    assert found, note
    assert int(found[1]) in {round(roll + k * 120) % 360 for k in range(3)}, note
    assert int(found[2]) == round(min(roll, 120 - roll))


def test_a_lug_in_an_inch_file_is_said_in_inches(tmp_path):
    """The lug's note gave mm in an inch file, where the mesh's other notes give its own unit."""
    import windtunnel
    note = _lug_note(windtunnel.load(_alpha_lug(tmp_path, -0.0005, 60.0, "in"), units="in", material="PLA"))
    # 5 mm set 0.5 mm into the body: 4.5 mm (0.177 in) high; 30 mm (1.18 in) long from 135 mm (5.315 in)
    found = re.search(r"\(0\.177 in high, ([0-9.]+) in long at x = 5\.315 in,", note)
    assert found and float(found[1]) == pytest.approx(1.18, abs=0.02) and " mm" not in note, note
