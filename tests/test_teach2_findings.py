"""Findings of a teacher's classroom run (teach2): angles typed in radians, the exception note's reason, the demo's
Mach."""
from __future__ import annotations

import math
from pathlib import Path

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
    code, out, err = run_cli("pivot", EXAMPLES / "alpha.toml", "--low", "15°", "--high", "90", "--roll", "45",
                             "--pivots", "20", "--alpha", "0:90:5")
    assert code == 0 and "radians" not in err, err
    from windtunnel.commands.demo import command
    start = next(p for p in command.params if p.name == "start")
    assert start.type.convert("1.5708", start, None) == pytest.approx(1.5708)
    assert "--from 1.5708 reads as radians" in capsys.readouterr().err
    assert [units.bare_radians(x, math.pi / 2) for x in (0.2618, 1.5708, 1.5, 15, 1, 2.5)] == \
        [True, True, True, False, False, False]
    assert [units.bare_radians(x, 2 * math.pi) for x in (0.785, 6.2832, 22.5, 45)] == [True, True, False, False]
