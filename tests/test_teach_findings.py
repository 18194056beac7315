"""Findings of a teacher's and an RSO's run: the demo's swing at any frame rate, the side view's roll, the mesh build
on the sign-off, the Letter margins, the motor curve's source, a roll a person can set, and smaller wording."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import windtunnel
from windtunnel import pivot as pv

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


# --- 1. the demo's outcome does not depend on --fps ----------------------------------------------------------

def test_where_a_swing_ends_does_not_depend_on_the_frame_rate():
    """At 2 fps the Alpha on 215 mm / 240 mm pins "trimmed at −139° / −160°" (at 15 fps +221° / +200°): θ was recorded
    wrapped to ±180° once a frame and unwrapped frame by frame, so a swing of over 180° between two frames was
    unwrapped the wrong way (and the solver's step was 1/(40·fps)). Now it is integrated and unwrapped on a fixed
    step, the frames only sample it."""
    exp = pv.run(windtunnel.load(EXAMPLES / "alpha.toml"), displacements=(15.0, 90.0), mach=0.03)
    ends, at_two = {}, {}
    for fps in (1, 2, 3, 15):
        m = pv.simulate(exp.model, [0.215, 0.240], math.radians(15), 10.0, exp.inertia, exp.mass, exp.cg, 20.0, fps)
        ends[fps] = tuple(round(math.degrees(a)) for a in m.final_theta)
        at_two[fps] = m.theta[int(2 * fps)]          # the frame at t = 2 s
        assert m.outcome == ("trims", "trims")
    assert len(set(ends.values())) == 1, ends
    assert all(a > 180 for a in ends[2])       # released at +15°, it swings round past +180°, not back through 0°
    for fps in (1, 2, 3):
        np.testing.assert_allclose(at_two[fps], at_two[15], atol=1e-9)   # the same motion, sampled


def test_the_demo_says_the_same_trims_at_2_fps_as_at_15(run_cli, tmp_path):
    said = {}
    for fps in ("2", "15"):
        code, out, err = run_cli("demo", EXAMPLES / "alpha.toml", "--pivot", "215 mm", "--pivot", "240 mm",
                                 "--duration", "20", "--fps", fps, "-o", tmp_path / f"d{fps}.gif")
        assert code == 0, err
        said[fps] = [line for line in out.splitlines() if line.startswith("  pivot at")]
    assert said["2"] == said["15"] and "−" not in " ".join(said["2"])


# --- 2. the report's side view is drawn at the roll its CLA is for -------------------------------------------

def test_the_side_view_is_the_outline_its_cla_balances():
    """The four-fin cone's report drew its side view with the first fin upright (its outline balances at 251.8 mm)
    and marked on it the CLA of the 45° outline (238.4 mm). Now the view is drawn at the CLA's roll, and says it."""
    from windtunnel.present import drawing
    from windtunnel.present.report_summary import _caption

    a = windtunnel.analyze(windtunnel.load(EXAMPLES / "four_fin_cone.toml"))
    assert round(math.degrees(a.lateral.roll_angle)) == 45
    shape = drawing.lateral_outline(a.rocket, a.lateral)
    assert shape.centroid.x == pytest.approx(a.lateral.centroid, abs=1e-4)
    assert drawing.side_outline(a.rocket, 0.0).centroid.x - a.lateral.centroid > 0.01   # the old drawing's

    class _Paper:
        width = 210.0
    caption = _caption(_Paper(), a, 2.5)
    assert "fin roll of 45°" in caption and "with the first fin upright" not in caption


# --- 3. page 1 and the sign-off name how a mesh was built ------------------------------------------------------

REALMESH = Path("/work/shared/reference/realmesh")


@pytest.mark.skipif(not (REALMESH / "dom_rocket_seated.stl").exists(), reason="reference meshes not here")
def test_the_mesh_build_is_on_page_one_and_in_the_sign_off(tmp_path, run_cli):
    """The build alone flips the verdict (solid PLA overstable, the PETG print stable), yet the sign-off named only the
    files' SHA-256: two reports of one mesh, built otherwise, signed alike. Now page 1 says the build and the
    sign-off's identity line names it."""
    import pypdfium2 as pdfium

    out = tmp_path / "x.pdf"
    code, _, err = run_cli("report", REALMESH / "dom_rocket_seated.stl", "--material", "PETG", "--wall", "0.45 mm",
                           "--infill", "5", "-o", out)
    assert code == 0, err
    text = pdfium.PdfDocument(str(out))[0].get_textpage().get_text_range().replace("\r", "").replace("\n", " ")
    build = "a 3D print in PETG, 0.45 mm walls, 5 % infill"
    assert f"Mesh build: {build}." in text
    signed = text[text.index("Range safety check"):]
    assert "mesh build: a 3D print in PETG, 0.45 mm" in signed


def test_the_build_words_say_each_build():
    from windtunnel.inputs.mesh.mass_model import build_words
    assert build_words("", 1240.0, None, None, None) == "solid PLA (assumed)"
    assert build_words("PETG", 1270.0, 4.5e-4, None, None) == "a 3D print in PETG, 0.45 mm walls, 20 % infill (assumed)"
    assert build_words("", 1240.0, None, None, 0.0989) == "weighed 98.9 g (--mass)"


# --- 4. the cutout sheets' check-bar words stay inside a printer's margin ------------------------------------------

@pytest.mark.parametrize("paper", ["a4", "letter"])
def test_the_check_bar_words_keep_ten_mm_from_the_edge(tmp_path, run_cli, paper):
    """On Letter the one-line caption "10 cm check bar… Scale 1:1." ended 3.5 mm from the paper's edge (12.3 mm on
    A4), inside most printers' unprintable margin. Now it wraps inside the sheet's margin on both papers."""
    import pypdfium2 as pdfium

    out = tmp_path / "s.pdf"
    code, _, err = run_cli("worksheet", EXAMPLES / "alpha.toml", "-o", out, "--paper", paper)
    assert code == 0, err
    pdf, seen = pdfium.PdfDocument(str(out)), 0
    for page in pdf:
        text = page.get_textpage()
        words = text.get_text_range()
        if "check bar" not in words:
            continue
        seen += 1
        width = page.get_width()
        right = max(text.get_charbox(i)[2] for i in range(text.count_chars()) if not words[i].isspace())
        assert (width - right) * 25.4 / 72 >= 10.0
    assert seen >= 1


# --- 5. the motor curve's source said plainly ---------------------------------------------------------------------

ORK = Path("/work/shared/reference/openrocket/a-simple-model-rocket.ork")


@pytest.mark.skipif(not ORK.exists(), reason="reference .ork files not here")
def test_the_method_page_says_whose_curve_it_is_plainly():
    """The method page said "Motor C6 from Estes_C6.rse (user curve)" while the sign-off said "C6-5 (bundled)": an RSO
    reads "user" as a file they supplied. thrustcurve.org's data-source word is now named as its."""
    from windtunnel.present.report_method import motor_line

    line = motor_line(windtunnel.load(ORK))
    assert "user curve" not in line
    assert "Estes_C6.rse (bundled; thrustcurve.org data source: user-submitted):" in line


# --- 6. a roll a person can set -------------------------------------------------------------------------------------

def test_where_roll_barely_moves_the_cla_a_settable_roll_is_named(run_cli, tmp_path):
    """The tiny-fin example's search landed at a 3.9° roll (its body hides the small fins: 0° is 0.002 mm aft), and the
    worksheet told the class to set "the fins at a 4° roll". Within SETTABLE_TOLERANCE of the best, 0° (or between
    two fins) is taken; where roll matters (the four-fin cone: 45°, 13 mm ahead of 0°) the search's roll stays."""
    from windtunnel.aero import lateral, lateral_chunk

    tiny = windtunnel.load(EXAMPLES / "unstable.toml")
    assert lateral.search_roll(tiny) == 0.0
    area = lateral.shadow_centroids(tiny, np.array([lateral._furthest_forward_roll(tiny), 0.0]))[1]
    assert 0 <= area[1] - area[0] <= lateral.SETTABLE_TOLERANCE
    cone = windtunnel.load(EXAMPLES / "four_fin_cone.toml")
    assert round(math.degrees(lateral.search_roll(cone))) == 45
    together = lateral_chunk._lateral_areas([tiny, windtunnel.load(EXAMPLES / "unstable.toml")])   # a sweep's way
    assert [a.roll_angle for a in together] == [0.0, 0.0]
    out = tmp_path / "su.pdf"
    code, _, err = run_cli("worksheet", EXAMPLES / "unstable.toml", "-o", out)
    assert code == 0, err
    import pypdfium2 as pdfium
    text = " ".join(page.get_textpage().get_text_range() for page in pdfium.PdfDocument(str(out)))
    assert "4° roll" not in text and "a 0° roll" in text


# --- 7. smaller: the demo's Mach said, a pivot range of one, the rail as typed, the degree sign ----------------------

def test_the_demo_says_the_mach_its_cp_pivot_is_at(run_cli, tmp_path):
    """The demo's "(b) pivot at the low-α CP (15°)" was at 214.7 mm (the tunnel's Mach 0.03) where pivot and the report
    say 215.0 mm (Mach 0.3): its label says the Mach now. And --from takes the degree sign ("'15°' is not a valid
    number")."""
    code, out, err = run_cli("demo", EXAMPLES / "alpha.toml", "--from", "15°", "--duration", "1", "--fps", "2",
                             "-o", tmp_path / "d.gif")
    assert code == 0, err
    assert "(b) pivot at the low-α CP (15°, Mach 0.03)" in out


def test_a_pivot_range_of_one_pivot_is_that_pivot(run_cli):
    code, out, _ = run_cli("pivot", EXAMPLES / "alpha.toml")
    assert code == 0
    rows = [line for line in out.splitlines() if line.startswith("      ") and " mm " in line]
    assert rows and not any(line.split()[0:2] == line.split()[2:4] for line in rows)
    assert any(line.split()[2] == "only" for line in rows)   # the Alpha's 187.2 mm: "187.2 mm – 187.2 mm" before


def test_the_rail_is_said_as_typed_with_its_si_value(run_cli):
    from windtunnel.judging.analysis import run
    from windtunnel.present.report_summary import _settings_words

    code, out, _ = run_cli("analyze", EXAMPLES / "alpha.toml", "--rail", "3 ft")
    assert code == 0 and "rail exit (3 ft = 0.914 m rail)" in out
    a = run(windtunnel.load(EXAMPLES / "alpha.toml"), rail_text="3 ft")
    assert "3 ft = 914.4 mm rail" in _settings_words(a)
