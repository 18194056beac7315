"""A tumbling spent stage: its drag (OpenRocket technical documentation §3.5) against the techdoc's drop tests and
by hand, the descent flown on it against the closed forms of a quadratic-drag fall, and the one classification of
how a spent stage comes down."""
import dataclasses
import math
from pathlib import Path

import pytest

from windtunnel import analyze
from windtunnel.checks.stages import _spent_stages
from windtunnel.flight import drag as drag_mod
from windtunnel.flight import spent
from windtunnel.flight.rail import Launch
from windtunnel.flight.staging import fly_staged
from windtunnel.flight.tumble import tumble_cds
from windtunnel.inputs.design_stages import stack
from windtunnel.model import BodySegment, FinSet, Recovery, Rocket

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "two_stage.toml"
G = 9.80665

# Techdoc Table 3.3: fins, root chord, tip chord, span, body diameter, body length (mm), mass (g) and the measured
# terminal speed v0 (m/s, ±0.3) of five lower-stage models dropped from 22 m in air of 1.31 kg/m³.
DROPS = {"#1": (3, 70, 40, 60, 44, 108, 18.0, 5.6), "#2": (4, 70, 40, 60, 44, 108, 22.0, 6.3),
         "#3": (3, 200, 140, 130, 103, 290, 160.0, 6.6), "#4": (0, 0, 0, 0, 44, 100, 6.8, 5.4),
         "#5": (4, 85, 85, 50, 0, 0, 11.5, 5.0)}
DROP_AIR = 1.31
MODEL_ERROR, MEASURED = 0.14, 0.3      # the techdoc: predictions 3–14 % from the measurements, each ±0.3 m/s


def _model(fins, root, tip, span, diameter, length) -> Rocket:
    r = diameter / 2000.0
    body = (BodySegment("body", "tube", 0.0, length / 1000.0, r, r),) if diameter else ()
    outline = ((0.0, 0.0), (0.0, span / 1000.0), (tip / 1000.0, span / 1000.0), (root / 1000.0, 0.0))
    finset = (FinSet("fins", fins, outline, 0.0, 0.002, r),) if fins else ()
    return Rocket("drop model", body, finset)


@pytest.mark.parametrize("name", DROPS)
def test_the_tumbling_drag_predicts_the_techdocs_drop_tests(name):
    *shape, mass, measured = DROPS[name]
    predicted = math.sqrt(2 * mass / 1000.0 * G / (DROP_AIR * tumble_cds(_model(*shape))))   # eq. 3.98
    assert abs(predicted - measured) <= MODEL_ERROR * measured + MEASURED, (predicted, measured)


def test_the_example_boosters_tumbling_drag_by_hand():
    """Its 75 mm × 24.8 mm tube at C_D 0.56 and three 60/30 × 50 mm trapezoids, one fin's area × 1.50
    (Table 3.4, three fins) at C_D 1.42."""
    _, parts, _ = stack(EXAMPLE)
    fin = (0.060 + 0.030) / 2 * 0.050
    assert tumble_cds(parts[0]) == pytest.approx(0.56 * 0.075 * 0.0248 + 1.42 * 1.50 * fin, rel=1e-9)


@pytest.fixture(scope="module")
def example():
    phases, parts, events = stack(EXAMPLE)
    return parts, fly_staged(phases, parts, events, Launch(), drag_mod.build)


def test_a_tumbling_booster_lands_at_its_tumbling_terminal_speed(example):
    """No device and unstable alone: from its apogee it falls on the tumbling C_D·A, and lands at
    √(2mg/(ρ C_D·A)) with its burnout mass (mass.py) in the ground's 1.225 kg/m³ (ISA)."""
    parts, staged = example
    (_, booster, _), how = staged.dropped[0], staged.descents[0]
    assert how.kind == spent.TUMBLES and not how.stable
    m, cds = analyze(parts[0]).burnout.mass, tumble_cds(parts[0])
    terminal = math.sqrt(2 * m * G / (1.225 * cds))
    assert booster.descent_rate == pytest.approx(terminal, rel=1e-4)
    assert how.landing_speed == booster.descent_rate
    # It tumbles from its apogee (OpenRocket 13.05), at rest there in still air: the fall from rest through
    # height h with drag ∝ v² takes (v_t/g) arcosh(exp(g h / v_t²)) (constant air; 1.5 % thinner at its top)
    h = booster.apogee.altitude
    fall = terminal / G * math.acosh(math.exp(G * h / terminal ** 2))
    assert booster.ejection.time == booster.apogee.time
    assert booster.landing.time - booster.apogee.time == pytest.approx(fall, rel=1e-2)


def test_a_recovery_that_never_opens_is_a_fail(example):
    """A parachute on a charge that fires after it has landed: the one classification says so (unopened,
    landing at its impact speed) and the check fails."""
    parts, _ = example
    booster = parts[0]
    late = dataclasses.replace(booster, motor=dataclasses.replace(booster.motor, delay=60.0),
                               recovery=Recovery("parachute", diameter=0.3))
    phases, _, events = stack(EXAMPLE)
    relaunched = fly_staged(phases, [late, *parts[1:]], events, Launch(), drag_mod.build)
    flight, how = relaunched.dropped[0][1], relaunched.descents[0]
    assert flight.ejection is None and how.kind == spent.UNOPENED
    assert how.landing_speed == flight.landing.speed
    check = _spent_stages(None, relaunched)[0]
    assert check.status == "fail" and f"{flight.landing.speed:.0f} m/s" in check.message


def test_the_reports_method_page_says_how_the_booster_tumbles(tmp_path, run_cli):
    import pypdf
    pdf = tmp_path / "r.pdf"
    code, _, err = run_cli("report", EXAMPLE, "-o", pdf)
    assert code == 0, err
    text = " ".join(p.extract_text().replace("\n", " ") for p in pypdf.PdfReader(pdf).pages)
    by_hand = (0.56 * 75 * 24.8 + 1.42 * 1.50 * (60 + 30) / 2 * 50)     # mm², as in the hand check above
    assert "A spent stage that tumbles" in text and f"The booster: C_D·A {by_hand:,.0f} mm²" in text
