"""Drag past Mach 1 and the margin at the flight's maximum Mach, for the supersonic example (a 54 mm J rocket).

References written out here: OpenRocket's supersonic stagnation, base and cone-wave-drag formulas (Niskanen
eq. 3.87–3.94), and the margin at max Mach recomputed from the flight's own samples by another path
(mass.at_time for the CG, barrowman at that Mach for the CP).
"""
import dataclasses
import math

import numpy as np
import pytest

import windtunnel
from conftest import EXAMPLES
from windtunnel import mass
from windtunnel.aero.barrowman import barrowman
from windtunnel.flight import drag, drag_mach
from windtunnel.flight.max_mach import add_max_mach, margin_check, powered_flight
from windtunnel.flight.trajectory import fly
from windtunnel.inputs import motors
from windtunnel.inputs.design import from_dict
from windtunnel.model import MotorMount
from windtunnel.present import report

R, NOSE, TUBE = 0.02, 0.1, 0.4      # m: a conical nose on a 40 mm tube


@pytest.fixture(scope="module")
def supersonic():
    return windtunnel.load(EXAMPLES / "supersonic.toml")


@pytest.fixture(scope="module")
def flight(supersonic):
    return fly(supersonic)


def test_supersonic_stagnation_and_base_drag_by_hand():
    for m in (1.2, 2.0, 3.0):
        assert drag.stagnation_cd(m) == pytest.approx(0.85 * (1.84 - 0.76 / m**2 + 0.166 / m**4 + 0.035 / m**6))
        assert drag.base_cd(m) == pytest.approx(0.25 / m)
    assert drag.base_cd(1.0) == pytest.approx(0.25)                     # the two branches meet at M 1
    assert drag.stagnation_cd(1.0 + 1e-9) == pytest.approx(drag.stagnation_cd(1.0), rel=6e-3)   # 1.281 vs 1.275


def test_cone_wave_drag_by_hand():
    """An 11.3° cone: OpenRocket's 2.1 sin²φ + 0.5 sin φ/√(M² − 1) itself above Mach 1.3 (Niskanen eq. 3.88),
    Hoerner's 0.8 sin²φ up to Mach 0.8, and between them the a M^b fit's value at 0.8 (above Hoerner's) fading
    out linearly to Mach 1; the supersonic value does not carry the subsonic build-up's offset."""
    r = from_dict({"component": [
        {"kind": "nose", "shape": "conical", "length": NOSE, "diameter": 2 * R, "material": "PLA"},
        {"kind": "body", "length": TUBE, "diameter": 2 * R, "thickness": 0.001, "material": "cardboard"}]})
    model = drag.build(r)
    s = R / math.hypot(R, NOSE)
    cd0 = 0.8 * s * s
    v1, slope = s, 4 / 2.4 * (1 - 0.5 * s)               # the subsonic fit a M^b + cd0 through M 1
    b = slope / (v1 - cd0)
    at_onset = (v1 - cd0) * 0.8**b + cd0
    for m in (1.5, 2.0, 3.0):
        assert model.nose_cd(m) == pytest.approx(2.1 * s * s + 0.5 * s / math.sqrt(m * m - 1), rel=1e-3)
    fit = (v1 - cd0) * 0.9**b + cd0
    assert model.nose_cd(0.9) == pytest.approx(fit - 0.5 * (at_onset - cd0), rel=1e-3)   # half faded at 0.9
    assert model.nose_cd(0.5) == pytest.approx(cd0, rel=1e-3)          # subsonic: Hoerner's value unchanged
    assert model.nose_cd(0.8) == pytest.approx(cd0, rel=1e-3)


def test_cd_is_continuous_and_rises_through_transonic(supersonic):
    model = drag.build(supersonic)
    machs = np.round(np.arange(0.05, 3.0001, 0.01), 2)
    cd = np.array([model.cd(m, 5e6) for m in machs])
    assert np.max(np.abs(np.diff(cd)) / cd[:-1]) < 0.05
    assert cd[machs == 1.0][0] > 1.2 * cd[machs == 0.5][0]            # the transonic drag rise
    assert cd[-1] < cd[machs == 1.0][0]                                  # falling off again supersonic
    # terms() and cd() are the same build-up everywhere
    for m in (0.3, 0.95, 1.3, 2.5):
        assert model.terms(m, 5e6).total == pytest.approx(model.cd(m, 5e6), rel=1e-12)


def test_fly_reports_max_mach_margin_and_drag_table_past_mach_1(supersonic, flight):
    assert flight.max_mach > 1.2
    assert flight.cd_table[-1][0] >= flight.max_mach                    # the table covers the flight
    assert not any("misses the transonic" in w for w in flight.warnings)
    p = flight.at_max_mach
    assert p.mach == pytest.approx(flight.max_mach, rel=1e-9)
    cg = mass.at_time(supersonic, p.time).cg                            # another path to the CG
    assert p.cg == pytest.approx(cg, rel=1e-6)
    assert p.cp == pytest.approx(barrowman(supersonic, p.mach).cp, rel=1e-12)
    assert p.margin_calibers == pytest.approx((p.cp - cg) / supersonic.reference_diameter, rel=1e-6)
    assert flight.at_max_q.dynamic_pressure >= p.dynamic_pressure * (1 - 1e-9)
    summary = flight.summary()
    assert summary["at_max_mach"]["margin_cal"] == pytest.approx(p.margin_calibers)


def test_analyze_powered_flight_matches_the_full_flight(supersonic, flight):
    """The scipy-free RK4 to burnout that analyze uses finds the same max Mach as fly's solve_ivp."""
    t, y, mach, q = powered_flight(supersonic)
    assert mach.max() == pytest.approx(flight.max_mach, rel=2e-3)
    a = add_max_mach(windtunnel.analyze(supersonic), 1.0)
    assert a.extras["max_mach"]["margin_cal"] == pytest.approx(flight.at_max_mach.margin_calibers, abs=0.02)


def test_verdict_takes_the_smallest_margin_in_flight(supersonic):
    """Moving the CG aft until the margin at max Mach is below 1 caliber while launch and burnout are fine
    at the analysis Mach would be a confident wrong STABLE; the verdict must take the flight's margin."""
    a = add_max_mach(windtunnel.analyze(supersonic), 1.0)
    point = a.extras["max_mach"]
    worst = min(a.launch_margin.calibers, a.burnout_margin.calibers, point["margin_cal"],
                a.extras["max_q"]["margin_cal"])
    assert f"{worst:.2f}" in a.reason
    ok, line = margin_check(dataclasses.replace(_point(point), margin_calibers=0.5))
    assert not ok and "LOW" in line


def _point(d):
    from windtunnel.flight.max_mach import FlightPoint
    d = dict(d)
    return FlightPoint(what="max Mach", margin_calibers=d.pop("margin_cal"), **d)


def test_above_mach_3_is_an_error_not_an_extrapolation(supersonic):
    motor, _ = motors.find("M1939W")
    hot = dataclasses.replace(supersonic, motor=MotorMount(motor=motor, x_aft=supersonic.length, delay=10.0))
    with pytest.raises(ValueError, match="above 3"):
        fly(hot)
    with pytest.raises(ValueError, match="above 3"):
        add_max_mach(windtunnel.analyze(hot), 1.0)


def test_subsonic_flight_unchanged_below_the_onset():
    """Below Mach 0.8 the new terms are the old subsonic formulas, written out."""
    m = 0.5
    assert drag_mach.stagnation_cd(m) == pytest.approx(0.85 * (1 + m**2 / 4 + m**4 / 40))
    assert drag_mach.base_cd(m) == pytest.approx(0.12 + 0.13 * m**2)
    assert drag_mach.rounded_le_cd(m) == pytest.approx((1 - m**2) ** -0.417 - 1)
    assert drag_mach.turbulent_compressibility(m) == pytest.approx(1 - 0.1 * m**2)


def test_cli_mach_range_sweep_and_flight_lines(run_cli):
    design = EXAMPLES / "supersonic.toml"
    for command in ("analyze", "pivot", "report"):
        code, _, err = run_cli(command, design, "--mach", "3.5")
        assert code == 2 and "--mach" in err and "outside 0–3" in err and len(err.strip().splitlines()) == 1
    code, out, _ = run_cli("analyze", design, "--mach", "2.5", "--json")
    import json
    data = json.loads(out)
    assert data["mach"] == 2.5 and data["cp"] == pytest.approx(barrowman(windtunnel.load(design), 2.5).cp)
    assert data["at_max_mach"]["mach"] > 1.2 and "at_max_q" in data
    code, out, _ = run_cli("analyze", design, "--mach-sweep", "--json")
    sweep = json.loads(out)["mach_sweep"]
    assert len(sweep["mach"]) == 301 and sweep["mach"][-1] == pytest.approx(3.0)
    code, out, _ = run_cli("analyze", design, "--mach-sweep")
    assert code == 0 and "CNα and CP against Mach" in out and "transonic" in out
    code, out, _ = run_cli("fly", design)
    assert code == 0 and "max q" in out and "M 1.5:" in out


def test_fins_outside_the_cp_method_make_the_flight_margin_incomplete(supersonic, tmp_path):
    """Strakes (2 s²/A below 0.485) have no trustworthy CP past Mach 0.5: the verdict says so, fly warns."""
    strakes = dataclasses.replace(supersonic.fins[0], planform=((0.0, 0.0), (0.3, 0.0), (0.3, 0.01), (0.0, 0.01)))
    r = dataclasses.replace(supersonic, fins=(strakes,))
    a = add_max_mach(windtunnel.analyze(r), 1.0)
    # (1 cm strakes leave it unstable at launch: unstable whatever its margin in flight, which is not assessed)
    assert a.launch_margin.calibers < 0 and a.verdict == "unstable"
    assert "aspect ratio" in a.reason and a.extras["max_mach"] is None and a.extras["not_assessed_in_flight"]
    f = fly(r)
    assert f.at_max_mach is None and any("no margin at max Mach" in w for w in f.warnings)
    assert report.write(a, tmp_path / "strakes.pdf") == 5       # the report says so rather than fail
