"""Tester recheck13's findings fixed by "edges": a value just past its limit rounded onto it ("14.998 m/s" read
"15.0 m/s, below the 15 m/s guideline"), in every check's value and sentence, fly's text and the margin table
(sided.py, the one helper)."""
from __future__ import annotations

import math
import re
from pathlib import Path

import pytest

from conftest import EXAMPLES

import windtunnel
from windtunnel.checks import assess
from windtunnel.checks.check import _comparison
from windtunnel.sided import nearest, pair, sided


def test_a_value_past_its_limit_keeps_the_digits_that_show_it_there():
    assert (sided(4.9987, 5, 1, "at_least"), sided(14.998, 15, 1, "at_least"), sided(6.0008, 6, 1, "at_most"),
            sided(0.9996, 1, 2, "at_least")) == ("4.999", "14.998", "6.001", "0.9996")
    # on the side that passes, the limit itself may be shown (5.0004 passes "≥ 5"); with no side given, neither
    assert (sided(5.0004, 5, 1, "at_least"), sided(5.0004, 5, 1), sided(5.04, 5, 0, "at_most")) == \
        ("5.0", "5.0004", "5.04")
    assert sided(1 - 1e-12, 1.0, 2, "at_least") == repr(1 - 1e-12)   # never the limit, however near
    assert nearest(1.0004, ((1.0, "at_most"), (5.0, "at_least")), 1) == "1.0004"
    assert pair(5.91, 5.93, 1, "at_least") == ("5.91", "5.93") and pair(328, 2.6, 1) == ("328.0", "2.6")


def _alpha(tmp_path, *edits: tuple[str, str]):
    text = (EXAMPLES / "alpha.toml").read_text().replace('file = "Estes_C6.eng"', 'designation = "C6-5"')
    for old, new in edits:
        assert old in text
        text = text.replace(old, new, 1)
    path = tmp_path / "design.toml"
    path.write_text(text)
    return path


# recheck13's designs (found by bisection on the int branch): thrust-to-weight 4.9987, rail exit 14.998 m/s, a
# margin of 0.999 cal, a landing at 6.0008 m/s
DESIGNS = {"tw5": [("mass = 8\n", "mass = 104.6875\n")], "bis": [("mass = 8\n", "mass = 51.97265625\n")],
           "bis2": [("mass = 8\nposition = 120", "mass = 30\nposition = 200.46875")],
           "bis3": [("diameter = 300", "diameter = 152.148438")]}
JUDGED = ("margin_", "overstable", "rail_exit_speed", "thrust_to_weight", "descent_rate", "deployment_speed",
          "opening_height", "envelope", "liftoff_weight")


@pytest.mark.parametrize("name", sorted(DESIGNS))
def test_no_check_shows_a_value_on_the_other_side_of_its_limit(tmp_path, name):
    """recheck13: "thrust_to_weight warn 5.0 ≥ 5 … below 5", "at 15.0 m/s, below the 15 m/s guideline", "It lands
    at 6.0 m/s" beside "≤ 6 m/s". Every judged check's shown value, and its sentence, is on its number's side."""
    a = assess(windtunnel.analyze(windtunnel.load(_alpha(tmp_path, *DESIGNS[name]))))
    seen = 0
    for c in a.checks:
        if not c.name.startswith(JUDGED) or c.number is None or c.bound is None or not math.isfinite(c.number):
            continue
        shown = float(re.match(r"-?[\d.]+", c.value).group())
        comparison = c.comparison or _comparison(c.limit)
        on_side = shown > c.bound or (comparison == "at_least" and shown == c.bound) if c.number > c.bound else \
            shown < c.bound or (comparison == "at_most" and shown == c.bound) if c.number < c.bound else True
        assert on_side, (c.name, c.value, c.number, c.bound)
        if c.number != c.bound and abs(c.number - c.bound) < 0.01 * abs(c.bound):   # the near ones: said alike
            assert c.value.split()[0] in c.message, (c.value, c.message)
            seen += 1
    assert seen   # each design has a value within 1% of its limit


def test_the_margin_table_and_rail_exit_lines_show_the_value_past_the_limit(run_cli, tmp_path):
    """The margin table's launch row read 1.00 cal beside the check's 0.999 cal FAIL; the rail exit line and fly's
    read "15.0 m/s … (15 m/s guideline: LOW)" for 14.998."""
    code, out, _ = run_cli("analyze", _alpha(tmp_path, *DESIGNS["bis2"]))
    row = next(line for line in out.splitlines() if line.startswith("  launch ") and "cal" in line)
    assert " 0.999 cal " in row, row
    code, out, _ = run_cli("analyze", _alpha(tmp_path, *DESIGNS["bis"]))
    assert "rail exit (1 m rail): 14.998 m/s" in out and "It leaves the 1 m rail at 14.998 m/s, below" in out
    code, out, err = run_cli("fly", _alpha(tmp_path, *DESIGNS["bis"]))
    assert code == 0 and re.search(r"rail exit +14\.998 m/s at [\d.]+ s \(15 m/s guideline: LOW\)", out), err


# --- recheck13: a lug reaching ahead of the nose tip ---------------------------------------------------------------

def _lug_ahead(tmp_path):
    """The simple rocket's lug moved to ``top`` −0.11 m of its tube: from −10 to 25 mm, its middle on the body."""
    import zipfile
    from conftest import ROOT
    text = zipfile.ZipFile(ROOT / "tests" / "data" / "ork" / "a-simple-model-rocket.ork").read("rocket.ork").decode()
    lug = text.index("<launchlug>")
    old = '<axialoffset method="middle">0.0</axialoffset>\n                <position type="middle">0.0</position>'
    assert text.index(old, lug) < text.index("</launchlug>", lug)
    text = text[:lug] + text[lug:].replace(old, '<axialoffset method="top">-0.11</axialoffset>\n'
                                                '                <position type="top">-0.11</position>', 1)
    path = tmp_path / "lug_ahead.ork"
    path.write_text(text, encoding="utf-8")
    return path


def test_a_lug_ahead_of_the_nose_tip_is_said_and_its_export_reads_back(run_cli, tmp_path):
    """recheck13: no word of a lug from −10 mm, and its export (position = -9.99999999999999) was refused by the
    design reader, "lug[0].position: must be ≥ 0" (exit 2). Said as a lug past the tail is; the export reads back
    to the same words."""
    said = "'Launch lug' reaches 10 mm ahead of the nose tip (25 mm of its 35 mm on the body): read as it is"
    code, out, err = run_cli("analyze", _lug_ahead(tmp_path))
    assert code == 0 and said in out, err
    code, _, err = run_cli("export", _lug_ahead(tmp_path), "-o", tmp_path / "x.toml")
    assert code == 0, err
    code, out, err = run_cli("analyze", tmp_path / "x.toml")
    assert code == 0 and said in out, err


def test_a_design_lug_with_its_middle_ahead_of_the_nose_tip_is_refused(run_cli, tmp_path):
    path = _alpha(tmp_path, ("position = 150\nmaterial = \"cardboard\"", "position = -30\nmaterial = \"cardboard\""))
    code, _, err = run_cli("analyze", path)
    assert code == 2 and "lug[0].position: puts the lug's middle ahead of the nose tip: it guides nothing" in err, err


REFERENCE = sorted(Path("/work/shared/reference/openrocket").glob("*.ork"))


@pytest.mark.parametrize("path", REFERENCE + sorted((Path(__file__).parent / "data").rglob("*.ork")),
                         ids=lambda p: p.stem)
def test_an_exported_design_file_is_one_its_reader_reads(tmp_path, path):
    """Export never writes a design file that its own reader refuses (an .ork it cannot write is refused)."""
    from windtunnel import design_writer
    from windtunnel.errors import InputError
    try:
        rocket = windtunnel.load(path)
        design_writer.write(rocket, tmp_path / "x.toml")
    except InputError:
        return
    assert windtunnel.load(tmp_path / "x.toml").length == pytest.approx(rocket.length)
