"""A range safety officer's findings: what page 1 of the report, analyze's text and pivot's text say to the one who
signs or teaches from them."""
from __future__ import annotations

from pathlib import Path

import pypdf
import pytest

from windtunnel.cli import main

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
ORK = Path("/work/shared/reference/openrocket")
SIGN_OFF = "Range safety check (fill in by hand)"


def page_one(tmp_path, *args) -> str:
    out = tmp_path / "r.pdf"
    main(["report", *map(str, args), "-o", str(out)])
    return " ".join(pypdf.PdfReader(out).pages[0].extract_text().split())


def test_page_one_names_the_parachute_its_size_cd_and_event(tmp_path, capsys):
    """Page 1 said "parachute" only in the descent checks: the 300 mm canopy and its 0.8 were nowhere in the report;
    the sign-off stays on page 1."""
    page = page_one(tmp_path, EXAMPLES / "alpha.toml")
    assert "Recovery: parachute Ø 300.0 mm, Cd 0.8, at the motor's ejection charge." in page
    assert SIGN_OFF in page


def test_page_one_names_a_streamer_by_its_length_and_width(tmp_path, capsys):
    design = tmp_path / "streamer.toml"
    text = (EXAMPLES / "alpha.toml").read_text()
    chute = 'kind = "parachute"\ndiameter = 300'
    assert chute in text
    design.write_text(text.replace(chute, 'kind = "streamer"\nlength = 900\nwidth = 60'))
    assert "Recovery: streamer 900.0 mm × 60.0 mm, Cd " in page_one(tmp_path, design)


@pytest.mark.skipif(not (ORK / "two-stage-high-power-rocket.ork").exists(), reason="reference .ork not here")
def test_page_one_names_every_device_of_a_staged_dual_deploy(tmp_path, capsys):
    """Its 3 devices: page 1 said only "The drogue deploys at 0.0 m/s" and "The main opens at 152 m"."""
    page = page_one(tmp_path, ORK / "two-stage-high-power-rocket.ork")
    assert ("Recovery of the Sustainer: drogue parachute Ø 304.8 mm, Cd 0.8, at apogee (electronics); main parachute "
            "Ø 914.4 mm, Cd 0.8, at 152 m on the way down; the spent Booster's: parachute Ø 609.6 mm, Cd 0.8, at "
            "apogee (electronics).") in page


def test_page_one_says_a_booster_without_a_device_has_none(tmp_path, capsys):
    page = page_one(tmp_path, EXAMPLES / "two_stage.toml")
    assert "Recovery of the sustainer: parachute Ø 300.0 mm, Cd 0.8, at the motor's ejection charge; the spent " \
           "booster's: none." in page


DOM = Path("/work/shared/reference/realmesh/dom_rocket_seated.stl")
needs_dom = pytest.mark.skipif(not DOM.exists(), reason="reference mesh not here")


@needs_dom
def test_an_incomplete_no_go_banner_says_why_it_is_incomplete_too(tmp_path, capsys):
    """The banner gave the no-go's reason (no recovery device) and not the incomplete's (the CG is not known), which
    was only in the checks table; the report's line on the terminal said "incomplete" and not "no-go"."""
    capsys.readouterr()
    page = page_one(tmp_path, DOM, "--mass", "143 g", "--motor", "C6-3")
    banner = page[page.index("INCOMPLETE · NO-GO"):page.index("at launch")]
    assert "No recovery device: it falls at 36 m/s" in banner
    assert "Cannot assess the stability: the CG is not known" in banner
    err = capsys.readouterr().err
    assert ": incomplete, no-go — No recovery device: it falls at 36 m/s" in err
    assert "Cannot assess the stability: the CG is not known" in err


@needs_dom
@pytest.mark.parametrize("options, part", [(["--mass", "143 g"], "mesh (measured 143 g)"),
                                           ([], "mesh (solid PLA)")])
def test_the_parts_table_shows_no_cg_for_an_assumed_build(capsys, options, part):
    """ "mesh (measured 143 g) 143.0 g 222.7 mm" beside "launch … CG not known": the uniform solid's CG as a result."""
    capsys.readouterr()
    main(["analyze", str(DOM), *options, "--motor", "C6-3"])
    row = next(line for line in capsys.readouterr().out.splitlines() if line.strip().startswith(part))
    assert row.split()[-2:] == ["not", "known"] and " mm" not in row


@needs_dom
def test_a_measured_cg_shows_the_mesh_part_where_it_is_placed(capsys):
    capsys.readouterr()
    main(["analyze", str(DOM), "--mass", "143 g", "--motor", "C6-3", "--cg", "300 mm"])
    row = next(line for line in capsys.readouterr().out.splitlines() if "placed to balance" in line)
    assert row.rstrip().endswith("mm") and "not known" not in row


@pytest.mark.parametrize("example", ["unstable.toml", "four_fin_cone.toml", "supersonic.toml", "alpha.toml"])
def test_pivot_ranges_agree_with_the_barrowman_cp_at_small_angles(example):
    """A pin at 158.6–160.7 mm, behind the 157.8 mm Barrowman CP, read "restoring: returns to 0° from any angle":
    the signs were taken from the grid's 1° on, missing the turn-away below it. Every range that returns from
    small angles now lies ahead of the CP, every one that leaves 0° behind it."""
    import windtunnel
    exp = windtunnel.pivot(windtunnel.load(EXAMPLES / example))
    for r in exp.ranges:
        if r.pattern.startswith("+"):
            assert r.stop < exp.barrowman_cp, r
        else:
            assert r.start > exp.barrowman_cp, r


def test_unstable_pivot_table_ends_the_restoring_range_ahead_of_the_cp(capsys):
    capsys.readouterr()
    main(["pivot", str(EXAMPLES / "unstable.toml")])
    out = capsys.readouterr().out
    assert "0.0 mm    156.6 mm   restoring: returns to 0° from any angle up to 90°" in out
    # (a pivot just behind the CP trims a hair off 0°: "leaves 0° and trims at 0°" said nothing)
    assert "158.6 mm    218.4 mm   leaves 0° and trims at 0.3°–87° (stable)" in out
    assert "(returns all the way to 0° only ahead of 157.8 mm)" in out


def test_the_forum_picture_names_a_stacks_motors_as_staged():
    """It said "Estes C6" of a stack flown C6-0 → C6-7, as page 1's motor line has it."""
    import windtunnel
    from windtunnel.present.report_png import forum_figure
    a = windtunnel.assess(EXAMPLES / "two_stage.toml")
    texts = [t.get_text() for t in forum_figure(a).texts]
    assert "staged C6-0 → C6-7" in texts and "Estes C6" not in texts


@pytest.mark.parametrize("option", ["-o", "--png"])
def test_an_empty_output_path_is_said_so(tmp_path, capsys, option):
    """-o "" answered ".: -o: is a folder" (Path("") is the current folder)."""
    args = ["report", str(EXAMPLES / "alpha.toml"), "-o", str(tmp_path / "r.pdf") if option == "--png" else ""]
    if option == "--png":
        args += ["--png", ""]
    with pytest.raises(SystemExit) as exit_:
        main(args)
    assert exit_.value.code == 2
    assert capsys.readouterr().err.strip() == (f"windtunnel: error: {option}: the path is empty; give the name of a "
                                               "file to write")


def test_page_one_marks_a_given_cg_where_it_shows_it(tmp_path, capsys):
    """--cg "205 mm": page 1 showed "CG from the nose tip 205.0 mm" with no mark that it was given (said only on the
    Method page and the sign-off line); the side view's label and the forum picture's too."""
    import windtunnel
    from windtunnel.present.report_summary import stations
    page = page_one(tmp_path, EXAMPLES / "alpha.toml", "--cg", "205 mm")
    assert "CG (launch: given, --cg) 205.0 mm" in page and "CG from the nose tip" not in page
    a = windtunnel.assess(EXAMPLES / "alpha.toml", cg=0.205)
    assert [s.label for s in stations(a) if s.kind == "cg"][0] == "CG 205.0 mm (given)"
    predicted = windtunnel.assess(EXAMPLES / "alpha.toml")
    assert [s.label for s in stations(predicted) if s.kind == "cg"][0] == "CG 184.3 mm"
    assert "CG from the nose tip 184.3 mm" in page_one(tmp_path, EXAMPLES / "alpha.toml")


EXCEPTION = "This rocket is an exception to the memo's rule that the high-α CP is generally ahead of the low-α one"


@pytest.mark.parametrize("example, said", [("unstable.toml", True), ("alpha.toml", False)])
def test_pivot_says_when_the_high_alpha_cp_is_behind_the_low_alpha_one(capsys, example, said):
    """unstable.toml reads 181.5 mm at 15° and 219.7 mm at 90°, contrary to the memo's "generally ahead", and nothing
    said so: a class comparing with fig. 9-17 would think they measured wrong."""
    capsys.readouterr()
    main(["pivot", str(EXAMPLES / example)])
    out = capsys.readouterr().out
    assert (EXCEPTION in out) == said
    if said:
        lines = out.splitlines()
        high = next(k for k, line in enumerate(lines) if line.strip().startswith("high-α CP"))
        assert lines[high + 1].strip().startswith("note: " + EXCEPTION)   # beside the two readings
        assert "body's crossflow lift" in lines[high + 1]


def test_the_worksheet_answers_say_so_too(tmp_path, capsys):
    out = tmp_path / "w.pdf"
    main(["worksheet", str(EXAMPLES / "unstable.toml"), "-o", str(out)])
    text = " ".join(" ".join(p.extract_text() for p in pypdf.PdfReader(out).pages).split())
    assert "The memo's readings from the tool's model: low-α CP (15°) 181 mm, high-α CP (90°) 220 mm. " \
           + EXCEPTION in text


def _checks(capsys, *args) -> tuple[dict, dict]:
    import json
    main(["analyze", *map(str, args), "--json"])
    doc = json.loads(capsys.readouterr().out)
    return doc, {c["name"]: c for c in doc["checks"]}


def test_a_stated_wind_past_the_rockets_own_limit_is_no_go(tmp_path, capsys):
    """Freeform fins in the stated 5 m/s read GO on page 1 with the envelope's "fly only in winds below 3.5 m/s at
    10 m" and a margin of 0.89 cal in that wind (both only warned). The day's wind is no hypothetical one: both now
    fail, each sentence naming the wind and the limit; in 2 m/s, within its own limit, it is GO."""
    doc, checks = _checks(capsys, EXAMPLES / "freeform.toml", "--wind", "5 m/s")
    flown, envelope = checks["margin_in_wind"], checks["envelope"]
    assert doc["ready"] == "no-go" and flown["status"] == "fail" and 0 < flown["value"] < 1, flown
    assert flown["message"].endswith("That is below the 1 cal required: no-go in 5 m/s of wind.")
    assert envelope["status"] == "fail" and envelope["value"] < envelope["fail_limit"] == 5.0, envelope
    assert "The day's 5 m/s wind at 10 m is above it: no-go in this wind." in envelope["message"]
    page = page_one(tmp_path, EXAMPLES / "freeform.toml", "--wind", "5 m/s")
    assert "STABLE · NO-GO" in page and "STABLE · GO" not in page
    doc, checks = _checks(capsys, EXAMPLES / "freeform.toml", "--wind", "2 m/s")
    assert doc["ready"] == "go" and checks["envelope"]["status"] == "warn"   # the code's 20 mph: a warning
    assert checks["margin_in_wind"]["status"] == "pass"


def test_the_alpha_keeps_its_go_in_five_metres_a_second(capsys):
    doc, checks = _checks(capsys, EXAMPLES / "alpha.toml", "--wind", "5 m/s")
    assert doc["ready"] == "go" and checks["margin_in_wind"]["value"] >= 1.0


def test_each_dispersion_sample_in_a_stated_wind_fails_below_the_margin(capsys):
    """A dispersion sample is judged as analyze judges it: below the required margin in its wind, no-go."""
    import json
    main(["dispersion", str(EXAMPLES / "freeform.toml"), "-n", "2", "--wind", "5 m/s", "--json"])
    rows = json.loads(capsys.readouterr().out)["rows"]
    low = [r for r in rows if r["wind_margin_cal"] < 1.0]
    assert low and all(r["ready"] == "no-go" and "margin_in_wind" in r["failed_checks"].split() for r in low), rows


@pytest.mark.parametrize("args", [(EXAMPLES / "alpha.toml", "--wind", "5 m/s"), (EXAMPLES / "two_stage.toml",)])
def test_page_one_says_where_the_sign_off_went(tmp_path, capsys, args):
    """The checks table filled page 1 (the Alpha in 5 m/s, the two-stage example) and the sign-off went to page 2
    with no line on page 1 saying so: that line was written only if one 8 pt line still fit. Its line is now kept
    at page 1's foot, whether the table ends there or goes on overleaf."""
    out = tmp_path / "r.pdf"
    main(["report", *map(str, args), "-o", str(out)])
    pages = [" ".join(p.extract_text().split()) for p in pypdf.PdfReader(out).pages]
    signed = next(i for i, page in enumerate(pages) if SIGN_OFF in page) + 1
    assert signed > 1 and f"Range safety check (sign-off) on page {signed}." in pages[0], pages[0][-300:]
    assert SIGN_OFF not in pages[0]


def test_a_balance_below_one_degree_is_said_to_a_tenth():
    from windtunnel.pivot import _span
    assert [_span([0.34, 87.2]), _span([0.02, 5.0]), _span([1.4]), _span([0.96, 1.2])] == \
        ["0.3°–87°", "just off 0°–5°", "1°", "1°"]
