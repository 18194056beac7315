"""Findings of the cad tester: the descent under a canopy far too large (stiff drag on a fixed step), fly saying
analyze's finding of an implausible recovery size, and the launch lugs of a mesh."""
from __future__ import annotations

import math
import re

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
    assert "km in a 20 mph wind; a 202.9 mm parachute gives 4.5 m/s (check its size)." in line
    rate = float(re.search(r"descent rate\s+([0-9.]+) m/s \(eq. 26: ([0-9.]+)\)", out).group(1))
    assert math.isclose(rate, 0.08, abs_tol=0.005)
