"""A range-safety officer's and a teacher's findings (d): the pivot's lateral area at the roll it draws, the
report's banner, memo-rule line, angle-of-attack legend and sign-off place, the demo GIF's size in the README."""
from __future__ import annotations

import math
from pathlib import Path

import pytest

import windtunnel
from windtunnel import pivot as pv
from windtunnel.aero.alpha import Coefficients
from windtunnel.aero.lateral import outline

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def test_pivot_centre_of_lateral_area_follows_the_roll(run_cli):
    """`pivot four_fin_cone.toml --roll 0` drew the 0° outline and its CP curve but listed, drew and legended the 45°
    outline's centre of lateral area (238.4 mm): a class matching a 0° cutout found another balance point. Now it is
    the centroid of the outline at the model's roll, and the table names that roll."""
    rocket = windtunnel.load(EXAMPLES / "four_fin_cone.toml")
    at_zero = outline(rocket, 0.0).centroid.x
    exp = pv.run(rocket, coefficients=Coefficients(roll=0.0))
    assert exp.lateral_roll == 0.0
    assert exp.lateral_centroid == pytest.approx(at_zero, abs=1e-6)
    default = pv.run(rocket)
    assert math.degrees(default.lateral_roll) == pytest.approx(45)
    assert abs(default.lateral_centroid - at_zero) > 0.01       # the two outlines' centres differ by 13 mm
    code, out, _ = run_cli("pivot", EXAMPLES / "four_fin_cone.toml", "--roll", "0")
    line = next(x for x in out.splitlines() if "centre of lateral area" in x)
    assert f"{at_zero * 1000:.1f} mm" in line and "at roll 0°" in line
    from windtunnel.present.pivot_plots import _marks
    assert _marks(exp)["lateral"] == pytest.approx(at_zero, abs=1e-6)
