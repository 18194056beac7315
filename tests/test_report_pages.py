"""What a reader of the report sees on its pages: a sign-off that names what it signs, a CG the model does
not know never shown as known, labels and legends clear of the curves and leader lines, and no paragraph
left alone on a page (positions read back from the drawn figures, as a PDF viewer shows them)."""
from __future__ import annotations

import hashlib
import math
from pathlib import Path

import matplotlib as mpl
import numpy as np
import pytest

import windtunnel
from windtunnel import stability
from windtunnel.judging.analysis import run
from windtunnel.present import drawing, report
from windtunnel.present.report_layout import Pages
from windtunnel.present.report_summary import stations, summary_page

from conftest import EXAMPLES
from test_design_errors import GOOD

REALMESH = Path("/work/shared/reference/realmesh")
ORK = Path(__file__).parent / "data" / "ork"
needs_realmesh = pytest.mark.skipif(not REALMESH.is_dir(), reason="no real meshes here")


def page_one(a, sources=()) -> list:
    """Page 1 (and the sign-off's page, if it moved) as `windtunnel report` lays it out, drawn with Agg."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    with mpl.rc_context(report.STYLE):
        pages = Pages("a4", a.rocket.name)
        summary_page(pages, a, report.Context(sources=tuple(sources)), report.report_time())
        for fig in pages.figures:
            FigureCanvasAgg(fig).draw()
    return pages.figures


def all_text(fig) -> str:
    from matplotlib.text import Text
    return " ".join(t.get_text() for t in fig.findobj(Text))


def test_the_sign_off_names_the_rocket_every_input_file_and_its_hash():
    """On page 1 too (not only on a page of its own): the rocket, the report's time and each input file
    with the start of its SHA-256 (hashed here independently): the design and the motor file it names."""
    design = EXAMPLES / "alpha.toml"
    a = run(windtunnel.load(design))
    motor = Path(a.rocket.motor.motor.source)   # its [motor] file = "Estes_C6.eng"
    [fig] = page_one(a, (design,))
    text = all_text(fig)
    digests = [hashlib.sha256(p.read_bytes()).hexdigest()[:12] for p in (design, motor)]
    assert (f"alpha.toml (SHA-256 {digests[0]}…), Estes_C6.eng (bundled, SHA-256 {digests[1]}…)." in text
            and "For Alpha-like, report of " in text)
    # a bundled motor file by its name, not its install path (…/src/windtunnel/data/motors/Estes_C6.eng)
    assert "Source: Estes_C6.eng (bundled with windtunnel " in text and str(motor) not in text


def _sign_off_hint(fig) -> str:
    row = next(t for t in fig.texts if t.get_text().startswith("Measured CG"))
    return next(t.get_text() for t in fig.texts if t is not row and abs(t.get_position()[1] - row.get_position()[1])
                < 1e-6 and t.get_text() not in ("", "date"))


def test_a_balance_point_given_with_cg_is_not_called_a_prediction():
    rocket = windtunnel.load(EXAMPLES / "unstable.toml")
    computed = windtunnel.analyze(rocket).launch.cg
    [fig] = page_one(run(rocket))
    assert _sign_off_hint(fig) == f"predicted {computed * 1000:.1f} mm"
    [fig] = page_one(run(rocket, cg_text="230 mm"))
    assert _sign_off_hint(fig) == "given 230.0 mm (--cg; its parts: 240.2 mm)"


def test_a_cg_predicted_without_a_motor_says_so_beside_the_blank_for_it_ready_to_fly(write_design):
    """A design with no motor: the sign-off read "Measured CG, ready to fly with motor … predicted 194.9 mm", the CG
    without the motor the officer weighs it with. The prediction now says so; a CG given with --cg (measured ready
    to fly) is at launch, a motor known or not."""
    rocket = windtunnel.load(write_design(GOOD))
    assert rocket.motor is None
    [fig] = page_one(run(rocket))
    assert _sign_off_hint(fig) == f"predicted {windtunnel.analyze(rocket).launch.cg * 1000:.1f} mm without a motor"
    labels = [t.get_text() for t in fig.texts]
    assert "Measured CG, without a motor" in labels and "Measured CG, ready to fly with motor" not in labels
    measured = run(rocket, cg_text="200 mm")
    assert stability.launch_state(measured.rocket) == "at launch" and "at launch" in measured.reason


@needs_realmesh
def test_a_mesh_whose_cg_is_only_assumed_shows_no_cg_as_known():
    """Page 1 says the CG is not known; the side view drew "CG 243.2 mm" (solid PLA) all the same, and the
    CP-against-α, pivot and Mach pages named it plainly "CG"."""
    a = run(windtunnel.load(REALMESH / "epr1_sestava.stl"))
    assert a.rocket.assumed_cg is not None
    kinds = [s.kind for s in stations(a)]   # its CP is whole (only the mass is assumed): drawn, as the terminal says
    assert "cg" not in kinds and kinds[:2] == ["cp", "cla"]
    figures = report.build(a)
    view = [t.get_text() for ax in figures[0].axes for t in ax.texts]
    assert "Drawn at 1:" in all_text(figures[0])            # the side view found room on page 1 (it did not)
    assert not [t for t in view if t.startswith(("CG ", "burnout CG"))] and any(t.startswith("CLA ") for t in view)
    legends = [t.get_text() for fig in figures for ax in fig.axes if ax.get_legend()
               for t in ax.get_legend().get_texts() if "CG" in t.get_text()]
    assert legends and all("(assumed: as solid PLA)" in t for t in legends), legends
    assert "whole rocket (assumed: as solid PLA)" in " ".join(all_text(f) for f in figures[1:3])


def test_an_assumed_builds_burnout_is_never_shown_as_known():
    """A mesh of no mass given, its launch CG measured (--cg): page 1 and analyze said burnout CG "not known", margin
    "not assessed", but the side view drew "burnout CG 180.7 mm", the pivot and Mach tables had its margins and the
    forum picture read "1.50 cal at launch · 1.58 cal at burnout": numbers resting on the assumed mass."""
    from windtunnel.present import report_png
    from windtunnel.present.summary import render_mach_sweep
    from windtunnel.aero.mach_sweep import default_machs, mach_sweep
    a = run(windtunnel.load(Path(__file__).parents[1] / "meshes" / "alpha.stl",
                            extras=Path(__file__).parents[1] / "meshes" / "extras" / "alpha.toml"), cg_text="184 mm")
    assert a.rocket.mass_assumed and a.rocket.motor is not None and math.isfinite(a.burnout.cg)
    burnout = f"{a.burnout.cg * 1000:.1f} mm"
    assert [s.label for s in stations(a) if s.kind == "cg"] == ["CG 184.0 mm (given)"]   # (--cg: said so)
    figures = report.build(a)
    text = " ".join(all_text(f) for f in figures)
    assert burnout not in text and "CG at burnout" not in text   # neither drawn nor in a legend
    assert text.count("not assessed") >= 5 + 9   # the pivot readings' and the Mach table's burnout columns
    assert f"{(a.aero.cp - a.burnout.cg) / a.rocket.reference_diameter:.2f} cal" not in text
    ticks = [t.get_text() for f in figures for ax in f.axes for t in ax.get_yticklabels()]
    # the mass bars' label whole, on two lines ("mesh (solid PLA), placed to b…" said nothing of what it is)
    assert "mesh (solid PLA), placed to\nbalance at the measured CG" in ticks, ticks
    picture = all_text(report_png.forum_figure(a))
    assert "at launch · not assessed at burnout" in picture
    table = render_mach_sweep(a, mach_sweep(a.rocket, default_machs()))
    assert all(line.count(" cal") == 1 for line in table.splitlines()[2:]), table


ENVELOPES = [EXAMPLES / n for n in ("alpha.toml", "freeform.toml", "supersonic.toml", "unstable.toml")] + [
    pytest.param(ORK / "pods-airframes-and-winglets.ork", marks=pytest.mark.skipif(not ORK.is_dir(), reason="no .ork"))]


@pytest.mark.parametrize("design", ENVELOPES, ids=lambda p: Path(p).stem)
def test_no_margin_curve_runs_through_the_envelope_plot_label_or_legend(design):
    """The "1 cal required" label sat at the left end of its line and the legend at the lower left, where the
    curves of freeform, supersonic, pods and unstable ran through them."""
    [fig, *_] = page_one(run(windtunnel.load(design)))
    ax = next(ax for ax in fig.axes if any("cal required" in t.get_text() for t in ax.texts))
    renderer = fig.canvas.get_renderer()
    label = next(t for t in ax.texts if "cal required" in t.get_text()).get_window_extent(renderer)
    legend = [t.get_window_extent(renderer) for t in ax.get_legend().get_texts()]
    curves = [line for line in ax.get_lines() if line.get_label() in ("launch", "rail exit", "burnout")]
    assert len(curves) >= 2
    for line in curves:
        x, y = line.get_xdata(), line.get_ydata()
        fine = np.linspace(x.min(), x.max(), 2000)       # between the samples too
        points = ax.transData.transform(np.column_stack([fine, np.interp(fine, x, y)]))
        for name, box in [("label", label)] + [("legend", b) for b in legend]:
            inside = ((points[:, 0] > box.x0) & (points[:, 0] < box.x1) & (points[:, 1] > box.y0)
                      & (points[:, 1] < box.y1))
            assert not inside.any(), (line.get_label(), "through the", name)


@pytest.mark.parametrize("example", ["alpha.toml", "unstable.toml"])
def test_the_length_dimension_text_stands_between_the_leader_lines(example):
    """Its text sat midway along the rocket, where the unstable example's three leaders ran into it."""
    a = windtunnel.analyze(windtunnel.load(EXAMPLES / example))
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    length = drawing.units_text(a.rocket.length, "mm", si=True)
    fig, ax, text = next((fig, ax, t) for fig in report.build(a)[:2] for ax in fig.axes for t in ax.texts
                         if t.get_text() == length)           # the side view: on page 1 or opening page 2
    FigureCanvasAgg(fig).draw()
    box = text.get_window_extent(fig.canvas.get_renderer()).transformed(ax.transData.inverted())
    leaders = [s.x * 1000 for s in stations(a)]
    assert len(leaders) >= 4 and not [x for x in leaders if box.x0 <= x <= box.x1]


def test_between_picks_the_gap_nearest_the_middle_that_holds_the_text():
    assert drawing._between([100, 105, 110], 0, 270, 30) == pytest.approx(190)     # not (0, 100): further out
    assert drawing._between([100, 105, 110], 0, 270, 200) == pytest.approx(190)    # none holds it: the widest
    assert drawing._between([], 0, 270, 30) == pytest.approx(135)


def test_the_cp_at_90_degrees_differs_from_the_cp_in_shape_not_only_in_colour():
    from matplotlib.figure import Figure
    ax = Figure().add_subplot()
    shapes = [[m.get_marker() for m in drawing.symbol_artists(ax, k, [0], [0])] for k in ("cp", "cp_high")]
    assert shapes[0] != shapes[1]


def test_a_short_paragraph_is_never_split_over_two_pages():
    pages = Pages("a4", "test")
    pages.new_page("Method and assumptions")
    step = Pages.line_height(8)
    pages.y = pages.bottom - 2.5 * step                      # room for two of its three lines
    text = " ".join(["word"] * 60)
    assert len(Pages.wrap(text, pages.text_width, 8)) == 3
    pages.text(text, size=8)
    assert len(pages.figures) == 2 and all("word" not in t.get_text() for t in pages.figures[0].texts)


@pytest.mark.parametrize("example", ["alpha.toml", "supersonic.toml"])
def test_the_method_pages_end_without_a_page_for_a_line_or_two(example):
    """Alpha's method section ended with one bullet on a page of its own, supersonic's with one line."""
    design = EXAMPLES / example
    a = run(windtunnel.load(design))     # as the command makes it, with its sources and command line
    figures = report.build(a, context=report.Context(sources=(design,), command=f"windtunnel report {design} "
                                                                               "-o report.pdf"))
    for fig in figures:
        header = [t.get_text() for t in fig.texts if "Stability report · " in t.get_text()]
        if header and header[0].endswith("Method and assumptions (continued)"):
            body = [t for t in fig.texts if t.get_text() not in ("•",)][2:-3]   # less its header and footer
            assert len(body) > 6, [t.get_text() for t in body]


def test_a_check_never_says_what_the_numbers_beside_it_deny(tmp_path):
    """The envelope check of a design with no rail exit said "The margin stays ≥ 1 cal up to α = 0.0°" for
    a margin of 0.28 cal; an ejection 0.04 s early showed "-0.0 s" (OpenRocket's 3D-printable example)."""
    text = (EXAMPLES / "alpha.toml").read_text(encoding="utf-8")
    start, end = text.index("[motor]"), text.index("[recovery]")
    path = tmp_path / "no_motor.toml"
    path.write_text(text[:start] + text[end:], encoding="utf-8")
    a = run(windtunnel.load(path), cg_text="215 mm")
    assert 0 < a.launch_margin.calibers < 1
    envelope = next(c for c in a.checks if c.name == "envelope")
    assert "stays" not in envelope.message and "already at α = 0" in envelope.message
    design = ORK / "3d-printable-nose-cone-and-fins.ork"
    if design.is_file():
        delay = next(c for c in run(windtunnel.load(design)).checks if c.name == "ejection_delay")
        assert abs(delay.number) < 0.05 and delay.value == "+0.0 s"
        assert "fires within 0.05 s of apogee" in delay.message and "0.0 s before" not in delay.message


@needs_realmesh
def test_report_takes_a_motor_as_analyze_does(tmp_path, capsys):
    """`report mesh.stl --motor C6-3`: the option analyze has was refused here ("No such option")."""
    import json

    import pypdf

    from windtunnel.cli import main
    given = [str(REALMESH / "dom_rocket_seated.stl"), "--wall", "0.45 mm", "--infill", "5", "--motor", "C6-3"]
    main(["analyze", *given, "--json"])
    data = json.loads(capsys.readouterr().out)
    main(["report", *given, "-o", str(tmp_path / "r.pdf")])
    page1 = pypdf.PdfReader(tmp_path / "r.pdf").pages[0].extract_text()
    assert data["motor"]["designation"] == "C6" and "Motor: Estes C6" in page1
    assert f"{data['launch']['margin_cal']:.2f} cal" in page1 and data["ready"].upper() in page1


# A launch lug for the freeform example, which has none: its page 1 is full to the sign-off, and the rail exit line's
# "no launch lug or rail button in the design: …" takes the line that leaves the sign-off on page 1.
FREEFORM_LUG = '\n[[lug]]\nlength = 50\ndiameter = 5\ninner_diameter = 4\nposition = 395\nmaterial = "cardboard"\n'


@pytest.mark.parametrize("example, on_page_1, added", [("alpha.toml", True, ""), ("four_fin_cone.toml", True, ""),
                                                       ("freeform.toml", True, FREEFORM_LUG),
                                                       ("freeform.toml", True, ""), ("supersonic.toml", False, "")])
def test_page_1_leaves_no_empty_band_above_the_sign_off(example, on_page_1, added, tmp_path):
    """Where the side view did not fit, ~45 mm stood empty above the sign-off: now lines for remarks. A sign-off
    with no room for one (the supersonic example's checks leave less; the four-fin cone's and freeform's did
    before the checks table's rows were set closer) went without its Remarks line, where the officer writes the
    wind limit he sets: it goes on the next page, with them, and page 1 says so."""
    from windtunnel.present.report_summary import SIGN_OFF_GAP, SIGN_OFF_ROW
    design = tmp_path / example
    design.write_text((EXAMPLES / example).read_text() + added)
    figs = page_one(run(windtunnel.load(design)))
    assert len(figs) == (1 if on_page_1 else 2)
    if not on_page_1:
        assert "Range safety check (sign-off) on page 2." in all_text(figs[0])
        assert "Remarks" in all_text(figs[1])
        return
    [fig] = figs
    remarks = True
    height = fig.get_figheight() * 25.4
    ys = {t.get_text(): (1 - t.get_position()[1]) * height for t in fig.texts}     # mm from the top
    title = ys["Range safety check (fill in by hand)"]
    above = max(y for y in ys.values() if y < title - 1.0)
    assert ("Remarks" in ys) == remarks and "Drawn at 1:" not in all_text(fig)
    # from the last line above: its row's foot, the gap kept, less than a row left over, the title's line
    assert title - above < 2 * SIGN_OFF_ROW + SIGN_OFF_GAP + 3.0


def test_a_table_broken_over_pages_says_so_and_repeats_its_header():
    from windtunnel.present.report_layout import Column
    pages = Pages("a4", "test")
    pages.new_page("Components")
    pages.table([Column("part", 60.0), Column("mass", 30.0, "right")], [[f"part {i}", f"{i} g"] for i in range(90)])
    first, *rest = ([t.get_text() for t in fig.texts] for fig in pages.figures)
    assert rest and first.count("part") == 1 and "continued on the next page" in first
    assert rest[0].count("part") == 1 and "part 89" in rest[-1] and "continued on the next page" not in rest[-1]


@pytest.mark.skipif(not ORK.is_dir(), reason="no .ork")
def test_a_chart_heading_stays_with_its_chart():
    """On US Letter the two-stage high-power rocket's "Mass breakdown at launch" stood alone at the foot of
    a page, its chart on the next."""
    a = run(windtunnel.load(ORK / "two-stage-high-power-rocket.ork"))
    [fig] = [f for f in report.build(a, "letter") if "Mass breakdown at launch" in [t.get_text() for t in f.texts]]
    assert any(ax.get_xlabel().startswith("mass") for ax in fig.axes)


@pytest.mark.parametrize("example", ["freeform.toml", "two_stage.toml"])
def test_a_go_banner_says_what_analyze_says_beside_its_go(example, run_cli):
    """`analyze` gives "ready: GO — 2 warnings, the first: Fly only in winds below 2.6 m/s…"; the report's
    banner gave only the verdict's reason, so a crosswind limit was one orange row among fifteen."""
    code, out, _ = run_cli("analyze", EXAMPLES / example)
    said = next(line for line in out.splitlines() if line.strip().startswith("ready: GO — ")).split(" — ", 1)[1]
    assert "warning" in said
    # (flown as analyze flies it, staged: the two-stage example's first warning is its staged flight's delay)
    [fig, *_] = page_one(run(windtunnel.load(EXAMPLES / example), design=EXAMPLES / example, staged_inputs=({}, ())))
    assert " ".join(said.split()) in " ".join(all_text(fig).split())


@pytest.mark.skipif(not ORK.is_dir(), reason="no .ork")
def test_the_pivot_map_legend_hides_none_of_its_lines():
    """Inside the map's upper left corner it covered the centre of lateral area's line (and on other rockets
    the CG's) from 55° up: it now stands below the panels."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    a = windtunnel.analyze(windtunnel.load(ORK / "two-stage-high-power-rocket.ork"))
    fig = next(f for f in report.build(a) if any("moment about the pivot" in ax.get_title() for ax in f.axes))
    FigureCanvasAgg(fig).draw()
    ax = next(ax for ax in fig.axes if "moment about the pivot" in ax.get_title())
    legend = ax.get_legend().get_window_extent(fig.canvas.get_renderer())
    assert not legend.overlaps(ax.bbox) and legend.y1 < ax.bbox.y0


def test_an_early_ejection_is_timed_against_the_apogee_it_would_coast_to():
    """Page 1 read "apogee 264 m at 4.9 s … ejection 2.8 s before apogee": the apogee shown is where the early
    charge cut the climb, and the 2.8 s are to the apogee it would have coasted to (fly's "had it coasted")."""
    from windtunnel.present.report_summary import _flight_facts
    alpha = run(windtunnel.load(EXAMPLES / "alpha.toml"))   # its C6-5 fires 0.5 s early
    line = next(t for t in _flight_facts(alpha) if t.startswith("Flight with drag ("))
    assert "; ejection 0.5 s before the apogee it would coast to (ideal delay" in line, line


def test_the_mach_page_says_tube_fins_keep_one_lift_slope(tmp_path, run_cli):
    """The tube-fin rocket's Mach page said its fins follow Diederich's and Busemann's theory, above a table of one
    CNα (39.85) and one CP at every Mach, unexplained."""
    import pypdf
    design = ORK / "tube-fin-rocket.ork"
    if not design.is_file():
        pytest.skip("the OpenRocket examples are not here")
    code, _, err = run_cli("report", design, "-o", tmp_path / "t.pdf")
    assert code == 0, err
    pages = [p.extract_text() for p in pypdf.PdfReader(tmp_path / "t.pdf").pages]
    mach = next(t for t in pages if "CNα, CP and the margins against Mach" in t)
    assert "Its tube fins keep their subsonic ring-wing lift slope at every Mach" in " ".join(mach.split())


def test_the_flight_line_names_its_method_apart_from_the_memos_hand_method():
    """The report's "memo method" flight (apogee 377 m) read as fly's "memo hand method, no drag" (2622 m)."""
    from windtunnel.present.report_summary import _flight_facts
    [line] = [t for t in _flight_facts(run(windtunnel.load(EXAMPLES / "alpha.toml"))) if t.startswith("Flight")]
    # as fly's column "with drag (memo)"; its apogee the one it rises to under its parachute after an ejection 0.5 s
    # early (377 m was that ejection's height)
    assert line.startswith("Flight with drag (memo; no wind, sea level, 15 °C): apogee 378 m"), line


def test_a_launch_lug_with_a_bore_is_said_a_tube_on_the_components_page(write_design):
    """Page 2 said the Alpha's lug (5 mm, inner_diameter 4) was "cardboard, solid", where its mass is a tube's
    (mass.lug_part); a lug with no bore is a solid rod, and says so."""
    from windtunnel.present.report_components import components_page

    def page_two(path) -> str:
        with mpl.rc_context(report.STYLE):
            pages = Pages("a4", "t")
            components_page(pages, run(windtunnel.load(path)))
            return " ".join(all_text(fig) for fig in pages.figures)
    alpha = (EXAMPLES / "alpha.toml").read_text(encoding="utf-8")
    assert "cardboard, tube, wall 0.5 mm" in page_two(EXAMPLES / "alpha.toml")
    rod = page_two(write_design(alpha.replace("inner_diameter = 4\n", "")))
    assert "cardboard, tube" not in rod and "cardboard, solid" in rod


@pytest.mark.parametrize("case", ["mass assumed", "never off the rail"])
def test_the_mach_page_says_the_one_reason_there_is_no_flight(tmp_path, run_cli, case):
    """meshes/alpha.stl with --cg "184 mm" and a C6, its mass only assumed: the Mach page's "In flight" said "The
    powered flight was not computed (or the rocket never leaves the rail, or its CP there is not covered: see the
    summary)", three reasons for the one that holds. The Alpha with 800 g of lead, which a C6 never lifts, likewise."""
    import pypdf
    if case == "mass assumed":
        args = (EXAMPLES.parent / "meshes" / "alpha.stl", "--cg", "184 mm", "--motor", "C6-5")
        want = "The C6 is not flown: its mass is only assumed"
    else:
        text = (EXAMPLES / "alpha.toml").read_text().replace('file = "Estes_C6.eng"', 'designation = "C6"')
        lead = '[[mass]]\nname = "lead"\nmass = "800 g"\nposition = 60\n\n'
        (tmp_path / "heavy.toml").write_text(text.replace("[[mass]]", lead + "[[mass]]", 1))
        args, want = (tmp_path / "heavy.toml",), "The C6 never lifts it off a 1 m rail"
    code, _, err = run_cli("report", *args, "-o", tmp_path / "r.pdf")
    assert code == 0, err
    pages = [" ".join(p.extract_text().split()) for p in pypdf.PdfReader(tmp_path / "r.pdf").pages]
    mach = next(t for t in pages if "CNα, CP and the margins against Mach" in t)
    said = mach[mach.index("In flight"):]
    assert want in said and not any(w in said for w in ("not computed", "never leaves", "not covered")), said


@pytest.mark.parametrize("launch", ["", "rail_angle = 20\nrail_bearing = 90",
                                    'rail_angle = 20\nrail_bearing = 90\nwind = "5 m/s"\nwind_from = 90'])
def test_the_envelope_plots_crosswind_scale_meets_the_alpha_limit_at_the_max_crosswind(tmp_path, launch):
    """Off alpha.toml's 20° rail leaning downwind the top scale stayed V·tan α: 9.4 m/s at the α limit's line, the
    label above it "max 8.6" (Envelope.crosswind, V sin α / cos(α − β)). The scale now is Envelope.crosswind, so
    the two agree at the line (leaning into the wind too); a plumb rail's scale is V·tan α, as before."""
    path = tmp_path / "tilted.toml"
    path.write_text((EXAMPLES / "alpha.toml").read_text() + (f"\n[launch]\n{launch}\n" if launch else ""))
    a = run(windtunnel.load(path), design=path)   # (the design's [launch] tilt and wind, as the report reads them)
    env = a.envelope
    assert bool(env.rail_tilt) == bool(launch) and math.isfinite(env.max_crosswind)
    [fig, *_] = page_one(a)
    ax = next(ax for ax in fig.axes if any("cal required" in t.get_text() for t in ax.texts))
    [top] = ax.child_axes
    assert f"max {env.max_crosswind:.1f}" in top.get_xlabel()
    at_line = ax.transData.transform((math.degrees(env.alpha_limit), 0.0))[0]
    assert top.transData.transform((env.max_crosswind, 0.0))[0] == pytest.approx(at_line, abs=0.5)   # pixels
    plumb = env.rail_speed * math.tan(env.alpha_limit)
    assert (abs(top.transData.transform((plumb, 0.0))[0] - at_line) < 0.5) == (not launch)
