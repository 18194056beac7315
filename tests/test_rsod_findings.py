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
    from windtunnel.checks.margins import _memo_rule

    row = next(c for c in o70_assessed.checks if c.name == "memo_rule")
    assert row.value == "1.62 cal"
    assert row.message == ("Conservative design rule met: CG ≥ 1 cal ahead of the lateral area's centre at all α "
                           "(memo fig. 9-17).")
    assert _memo_rule(0.4).message.endswith("not met: CG ≥ 1 cal ahead of the lateral area's centre at all α (memo "
                                            "fig. 9-17); the crosswind check decides.")


@pytest.mark.parametrize("legend_below", [True, False])
def test_the_cp_against_alpha_legend_covers_none_of_its_lines(o70, legend_below):
    """On the report's angle-of-attack page the CP(α) legend stood inside the plot, over the CG (launch) line at
    148.7 mm (o70) or the Barrowman CP line (unstable.toml): no place inside is sure to be clear. It now stands below
    the plot, in the map legend's band or, where the page keeps none (a tall outline), in room the plot gives up,
    above the tables."""
    import matplotlib as mpl
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from windtunnel.present import report
    from windtunnel.present.report_alpha import _alpha_page
    from windtunnel.present.report_layout import Pages

    a = windtunnel.analyze(windtunnel.load(o70))
    with mpl.rc_context(report.STYLE):
        pages = Pages("a4", "t")
        _alpha_page(pages, a, legend_below=legend_below)
        [fig] = pages.figures
        FigureCanvasAgg(fig).draw()
        renderer = fig.canvas.get_renderer()
        ax = next(ax for ax in fig.axes if ax.get_title() == "centre of pressure against angle of attack")
        box = ax.get_legend().get_window_extent(renderer)
        assert not box.overlaps(ax.bbox) and box.y1 < ax.bbox.y0
        assert box.y1 < ax.xaxis.label.get_window_extent(renderer).y0      # below the axis label too
        heading = next(t for t in fig.texts if t.get_text() == "The memo's pivot readings, emulated")
        assert box.y0 > heading.get_window_extent(renderer).y1             # and above the tables


def test_the_pivot_plot_legend_stands_below_its_cp_curve(o70):
    """`pivot --plot` drew the CP(α) legend at matplotlib's best place inside, which can still cover a mark."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from windtunnel.present.pivot_plots import pivot_figure

    fig = pivot_figure(pv.run(windtunnel.load(o70), pivots=40))
    FigureCanvasAgg(fig).draw()
    ax = next(ax for ax in fig.axes if ax.get_title() == "centre of pressure against angle of attack")
    assert ax.get_legend() is None
    [legend] = [lg for sub in fig.subfigs for lg in sub.legends]
    box = legend.get_window_extent(fig.canvas.get_renderer())
    assert box.y1 < ax.bbox.y0 and box.y0 >= 0


def test_the_readme_gives_the_demo_s_size_with_three_and_four_tunnels():
    """The README said the demo is "1280 px wide at the default --dpi 100 … 2.3 MB with four tunnels"; with four
    (`--free-flight`) it is 1706 × 580 px (measured: demo examples/unstable.toml --free-flight). The sizes it gives
    are the ones animate's panels make at 100 dpi."""
    from windtunnel.present.animate import PANEL_WIDTH

    readme = " ".join((EXAMPLES.parent / "README.md").read_text(encoding="utf-8").split())
    height = round(PANEL_WIDTH * 1.36 * 100)
    for tunnels in (3, 4):
        assert f"{int(PANEL_WIDTH * tunnels * 100)} × {height} px" in readme     # (the canvas truncates)
    assert "1280 px wide at the default" not in readme


SIGN_OFF = "Range safety check (fill in by hand)"


@pytest.mark.parametrize("design", ["four_fin_cone.toml", "freeform.toml"])
def test_a_page_one_nearly_full_keeps_its_sign_off(tmp_path, design):
    """The sign-off went to page 2 of four_fin_cone (13.1 mm short) and freeform (5.4 mm), page 2 then the banner
    and the block alone: the checks table, 16 rows whose findings wrap, took page 1's room. At 6.5 pt, its rows
    0.8 mm apart and its finding column 3 mm wider, the sign-off stays on page 1."""
    import pypdf

    from windtunnel.cli import main

    out = tmp_path / "r.pdf"
    main(["report", str(EXAMPLES / design), "-o", str(out)])
    first = " ".join(pypdf.PdfReader(out).pages[0].extract_text().split())
    assert SIGN_OFF in first and "Range safety check (sign-off) on page" not in first
    assert "Ejection delay" in first                          # the whole checks table with it
