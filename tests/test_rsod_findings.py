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


@pytest.fixture(scope="module")
def o70(tmp_path_factory) -> Path:
    """The tester's o70.toml: the Alpha with 70 mm fins and a 15 g mass at 40 mm, 3.36 cal at launch, 4.16 at
    burnout: an overstable verdict with the overstable check as its one warning."""
    text = (EXAMPLES / "alpha.toml").read_text().replace("span = 50", "span = 70")
    assert "span = 70" in text
    path = tmp_path_factory.mktemp("o70") / "o70.toml"
    path.write_text(text + '\n[[mass]]\nname = "weight"\nmass = 15\nposition = 40\n', encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def o70_assessed(o70):
    return windtunnel.assess(o70)


def test_the_overstable_banner_says_why_once(o70_assessed):
    """The banner (report page 1, the forum picture) and analyze's ready line said "more than it needs, and it swings
    into each gust at once" in the verdict's reason and again in the overstable warning after it. The warning the
    verdict explains is now named by its head alone; its full message stays in the checks table."""
    from windtunnel.present.report_summary import banner_words
    from windtunnel.present.summary import render

    a = o70_assessed
    assert a.verdict == "overstable" and a.ready == "go"
    word, reason = banner_words(a)
    assert reason.count("swings into each gust") == 1, reason
    assert reason.endswith("1 warning, the first: Overstable at burnout (4.16 cal)."), reason
    ready = next(x for x in render(a).splitlines() if x.strip().startswith("ready:"))
    assert "swings" not in ready and "Overstable at burnout (4.16 cal)." in ready
    check = next(c for c in a.checks if c.name == "overstable")
    assert "swings into each gust" in check.message          # the table's row keeps it


def test_the_memo_rule_met_leaves_nothing_for_the_crosswind_check_to_decide(o70_assessed):
    """Met, the memo-rule row said "…(memo fig. 9-17); the crosswind check decides.", as though it had not been; that
    clause is now only where the rule is not met (there the envelope decides)."""
    from windtunnel.checks import _memo_rule

    row = next(c for c in o70_assessed.checks if c.name == "memo_rule")
    assert row.value == "1.62 cal"
    assert row.message == ("Conservative design rule met: CG ≥ 1 cal ahead of the lateral area's centre at all α "
                           "(memo fig. 9-17).")
    assert _memo_rule(0.4).message.endswith("not met: CG ≥ 1 cal ahead of the lateral area's centre at all α (memo "
                                            "fig. 9-17); the crosswind check decides.")
