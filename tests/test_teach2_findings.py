"""Findings of a teacher's classroom run (teach2): angles typed in radians, the exception note's reason, the demo's
Mach."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from windtunnel import units

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def test_a_release_angle_or_roll_in_radians_is_said(run_cli, capsys):
    """pivot --low 0.2618 --high 1.5708 (π/12 and π/2) printed "high-α CP (displaced 1.5708°) 222.6 mm", the
    Barrowman CP, as the Alpha's high-α reading (187.7 mm at 90°) without a word; demo --from and --roll 0.785 (π/4)
    likewise. Each is now said on stderr with the degrees meant; whole degrees and a unit stay silent."""
    code, out, err = run_cli("pivot", EXAMPLES / "alpha.toml", "--low", "0.2618", "--high", "1.5708", "--roll",
                             "0.785", "--pivots", "20", "--alpha", "0:90:5")
    assert code == 0, err
    assert "--low 0.2618 reads as radians (0.2618 rad = 15°)" in err and "give --low 15 " in err, err
    assert "--high 1.5708 reads as radians (1.5708 rad = 90°)" in err and "give --high 90 " in err, err
    assert "--roll 0.785 reads as radians" in err and "give --roll 45 " in err, err
    from windtunnel.commands import demo, pivot
    start = next(p for p in demo.command.params if p.name == "start")
    assert start.type.convert("1.5708", start, None) == pytest.approx(1.5708)
    assert "--from 1.5708 reads as radians" in capsys.readouterr().err
    options = {p.name: p for p in pivot.command.params}
    for name, typed in (("low", "15°"), ("high", "90"), ("roll", "45"), ("roll", "0.785 deg")):
        options[name].type.convert(typed, options[name], None)
    assert "radians" not in capsys.readouterr().err
    assert [units.bare_radians(x, math.pi / 2) for x in (0.2618, 1.5708, 1.5, 15, 1, 2.5)] == \
        [True, True, True, False, False, False]
    assert [units.bare_radians(x, 2 * math.pi) for x in (0.785, 6.2832, 22.5, 45)] == [True, True, False, False]


# the hand-checked rocket's nose and tube (no braces: HAND is formatted), alone the finless tube of NO_FINS
TUBE = """
[[component]]
kind = "nose"
shape = "conical"
length = 100
diameter = 40
material = "balsa"
[[component]]
kind = "body"
length = 400
diameter = 40
thickness = 1
material = "cardboard"
"""
HAND = """
name = "Hand check"
units = {{ length = "mm", mass = "g" }}
""" + TUBE + """[[fins]]
kind = "trapezoidal"
count = {count}
root_chord = {root}
tip_chord = 40
span = {span}
sweep = 40
thickness = 2
material = "balsa"
{position}
"""


@pytest.mark.parametrize("fins, said", [
    (dict(count=4, root=80, span=60, position="position = 120"), "its fins stand ahead of the middle of its body"),
    (dict(count=4, root=200, span=300, position=""), "its fins carry most of the force at every angle"),
    (dict(count=2, root=80, span=60, position=""), "its fins are edge-on to the wind and give no lift"),
])
def test_the_exception_note_names_the_fins_as_they_are(write_design, fins, said):
    """The note on a high-α CP behind the low-α one said "its fins are small beside its body, so at small angles the
    nose's lift keeps the CP forward" for fins 1.5 body diameters in span standing at 120-200 mm of a 500 mm rocket
    (their lift keeps it forward: Barrowman 144.9 mm, high-α 236.0 mm), for fins 7.5 diameters in span (CNα 265 of
    267) and for two fins edge-on at the roll tested (CNα 0). The reason now comes from the model's terms; a small
    fin set at the tail (examples/unstable.toml) keeps the memo's usual words."""
    import windtunnel
    from windtunnel import pivot as pv

    rocket = windtunnel.load(write_design(HAND.format(**fins)))
    exp = pv.run(rocket, alpha=np.radians(np.arange(0, 91, 5.0)), pivots=20)
    assert pv.high_behind_low(exp.readings, rocket.reference_diameter)
    note = pv.high_behind_low_note(rocket, exp.model)
    assert said in note and "small beside its body" not in note, note
    unstable = windtunnel.load(EXAMPLES / "unstable.toml")
    exp = pv.run(unstable, alpha=np.radians(np.arange(0, 91, 5.0)), pivots=20)
    assert pv.high_behind_low(exp.readings, unstable.reference_diameter)
    assert pv.high_behind_low_note(unstable, exp.model) == pv.HIGH_BEHIND_LOW


def test_the_demo_names_the_mach_of_the_airstream_it_draws(run_cli, tmp_path):
    """demo --speed 100 was titled "in a 100 m/s airstream" with panel (b) "(15°, Mach 0.03)": --mach's default,
    not the 0.29 of 100 m/s at sea level. Not given, the Mach is now the airstream's (10 m/s: 0.03 as before);
    given, it is kept."""
    runs = {}
    for extra in ([], ["--speed", "100"], ["--speed", "100", "--mach", "0.05"]):
        code, out, err = run_cli("demo", EXAMPLES / "alpha.toml", "-o", tmp_path / "d.gif", "--duration", "0.1",
                                 "--fps", "10", "--dpi", "30", *extra)
        assert code == 0, err
        runs[" ".join(extra)] = out
    assert "(b) pivot at the low-α CP (15°, Mach 0.03)" in runs[""]
    assert "(b) pivot at the low-α CP (15°, Mach 0.29)" in runs["--speed 100"]
    assert "(b) pivot at the low-α CP (15°, Mach 0.05)" in runs["--speed 100 --mach 0.05"]


def test_a_pin_row_with_several_balances_says_what_the_model_does():
    """sv_engine-mount.3mf's pivot table printed "moment signs +-+- over α; balances at 4°, 12°, 76°" and
    "moment signs -+- over α; balances at 14°–35°, 46°–71°" to a class: what the model does at that pin was not
    said, nor where it ends beyond 90°. Any such pattern is now said in the words of the other rows."""
    from windtunnel import pivot as pv

    said = pv.describe("+-+-", 90.0, [[4.0], [12.0], [76.0]], [101.0])
    assert said == ("returns from below an unstable balance at 4°; further out, a stable trim at 12°, then an "
                    "unstable balance at 76°; displaced beyond the last, turns past 90° and trims at 101°")
    said = pv.describe("-+-", 90.0, [[14.0, 35.0], [46.0, 71.0]], None)
    assert said == ("leaves 0° and trims at 14°–35° (stable); further out, an unstable balance at 46°–71°; "
                    "displaced beyond the last, turns past 90° to point downstream (tail into the wind)")
    assert "moment signs" not in pv.describe("-+-+", 90.0, [[10.0], [40.0], [70.0]])


def test_a_roll_past_a_turn_is_refused_as_a_design_s_fin_roll_is(run_cli):
    """pivot --roll 400 was taken and printed "fins at roll 400°" while drawn and computed at 40°. A roll outside
    the design's fin roll range (-360–360°) is now refused in one line, exit 2, as --low 100 is; its ends are
    taken."""
    code, out, err = run_cli("pivot", EXAMPLES / "alpha.toml", "--roll", "400", "--pivots", "20", "--alpha", "0:90:5")
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1 and "'--roll'" in err, err
    code, out, err = run_cli("pivot", EXAMPLES / "alpha.toml", "--roll", "-360", "--pivots", "20", "--alpha", "0:90:5")
    assert code == 0 and "fins at roll -360°" in out, err


NO_FINS = """\
name = "Tube no fins"
units = { length = "mm", mass = "g" }
""" + TUBE


def test_the_cp_plot_s_legend_gives_positions_with_the_pivot_table_s_digits(write_design):
    """The legend read "Barrowman CP 66.67 mm" (a 100 mm cone's 2/3 of its length, :.4g) beside "274.1 mm" and the
    table's 66.7 mm; every position in it now has the table's decimals for the unit (one for mm)."""
    import re

    import matplotlib
    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    import windtunnel
    from windtunnel import pivot as pv
    from windtunnel.present import pivot_plots
    exp = pv.run(windtunnel.load(write_design(NO_FINS)), alpha=np.radians(np.arange(0, 91, 5)), pivots=20)
    ax = Figure().subplots()
    pivot_plots.draw_cp_vs_alpha(ax, exp, legend_at=(0.5, 0.1))
    labels = ax.get_legend_handles_labels()[1]
    assert exp.barrowman_cp == pytest.approx(2 / 3 * 0.1, rel=1e-3)
    assert any(t.startswith("Barrowman CP") and t.endswith(" 66.7 mm") for t in labels), labels
    positions = [m for t in labels for m in re.findall(r"(\d+(?:\.\d+)?) mm", t)]
    assert len(positions) >= 4 and all(re.fullmatch(r"\d+\.\d", p) for p in positions), labels
