"""The report's layout: no axes title collides with another axes (its ticks, labels or title) or leaves the
page, on every page of every bundled example, on A4 and Letter; the forum-sized --png figure."""
from __future__ import annotations

from pathlib import Path

import pytest

import windtunnel
from windtunnel import stability
from windtunnel.judging import analysis as analyze_command
from windtunnel.present import report

from conftest import EXAMPLES


def title_collisions(fig) -> list[str]:
    """Each axes title whose drawn box overlaps another axes (its tick marks, tick labels and title: the
    renderer's tight box) or runs off the page."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    FigureCanvasAgg(fig)
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    page = fig.bbox
    found = []
    for ax in fig.axes:
        for title in (ax.title, ax._left_title, ax._right_title):
            if not title.get_text() or not title.get_visible():
                continue
            box = title.get_window_extent(r)
            name = title.get_text()[:40]
            if box.x0 < page.x0 or box.x1 > page.x1 or box.y1 > page.y1:
                found.append(f"{name!r} leaves the page")
            for other in fig.axes:
                if other is ax or not other.get_visible() or ax._twinned_axes.joined(ax, other):
                    continue
                if box.overlaps(other.get_tightbbox(r)):
                    found.append(f"{name!r} collides with the axes at y {other.bbox.y0:.0f}–{other.bbox.y1:.0f}")
    return found


# Every example on A4; on Letter (shorter, wider: the pages break elsewhere) the two whose pages differ most.
CASES = [(p.name, "a4") for p in sorted(EXAMPLES.glob("*.toml"))] + [("alpha.toml", "letter"),
                                                                     ("big_vonkarman.toml", "letter")]


@pytest.mark.parametrize("example, paper", CASES)
def test_no_title_collides_on_any_page(example, paper):
    analysis = windtunnel.analyze(windtunnel.load(EXAMPLES / example))
    for number, fig in enumerate(report.build(analysis, paper), 1):
        assert title_collisions(fig) == [], f"{paper} page {number}"


def _texts(fig) -> str:
    return " ".join(t.get_text() for t in fig.findobj(lambda a: hasattr(a, "get_text")))


@pytest.mark.parametrize("example, word", [("alpha.toml", "STABLE · GO"), ("unstable.toml", "UNSTABLE · NO-GO")])
def test_forum_figure_says_the_verdict_and_the_margins(example, word):
    from windtunnel.present.report_png import DPI, forum_figure
    from windtunnel.present.report_text import caliber_text
    # as `windtunnel report` analyses it: with the rail exit and the go / no-go checks
    a = analyze_command.run(windtunnel.load(EXAMPLES / example), design=EXAMPLES / example)
    fig = forum_figure(a)
    assert tuple(round(v * DPI) for v in fig.get_size_inches()) == (1200, 600)
    text = _texts(fig)
    assert word in text
    rail = a.extras["rail_exit"]
    rail_margin = stability.margin(rail["cp"], rail["cg"], a.rocket.reference_diameter, a.rocket.length)
    for margin, where in ((a.launch_margin, "launch"), (rail_margin, "rail exit"), (a.burnout_margin, "burnout")):
        assert f"{caliber_text(margin.calibers)} at {where}" in text
    assert "CG " in text and "CP " in text                  # the side view's two stations, named
    assert title_collisions(fig) == []


def test_forum_figure_says_the_warning_the_report_banner_says():
    """A go with a warning (Alpha at a 190 mm CG: fly only below 6 m/s) read "STABLE · GO" and the margin alone
    on the forum picture, where the report's banner gave the warning too."""
    from windtunnel.present.report_png import forum_figure
    a = analyze_command.run(windtunnel.load(EXAMPLES / "alpha.toml"), design=EXAMPLES / "alpha.toml", cg_text="190 mm")
    assert a.ready == "go" and any(c.status == "warn" for c in a.checks)
    text = " ".join(_texts(forum_figure(a)).split())
    assert "1 warning, the first: Fly only in winds below" in text


def test_forum_figure_of_an_incomplete_rocket_gives_no_margin():
    from dataclasses import replace

    from windtunnel.present.report_png import forum_figure
    rocket = replace(windtunnel.load(EXAMPLES / "alpha.toml"), incomplete=("a nose cone alone: no fins",))
    text = _texts(forum_figure(windtunnel.analyze(rocket)))
    assert "not assessed: a nose cone alone" in text and " cal at launch" not in text and "CP " not in text


@pytest.mark.parametrize("paper", ["a4", "letter"])
def test_every_table_of_a_staged_report_fits_between_the_margins(run_cli, tmp_path, monkeypatch, paper):
    """The two-stage report's table of every flight configuration was 192 mm wide, 14 mm past A4's 178 mm between
    the margins (12 mm from the paper's edge where every other page keeps 16 mm)."""
    from windtunnel.present.report_layout import Pages
    drawn, table = [], Pages.table

    def measured(self, columns, rows, *args, **kwargs):
        drawn.append((sum(c.width for c in columns), self.text_width, columns[0].header))
        return table(self, columns, rows, *args, **kwargs)
    monkeypatch.setattr(Pages, "table", measured)
    code, _, err = run_cli("report", EXAMPLES / "two_stage.toml", "--paper", paper, "-o", tmp_path / "r.pdf")
    assert code == 0, err
    assert any(header == "configuration" for *_, header in drawn)
    assert [d for d in drawn if d[0] > d[1] + 1e-9] == []


def test_the_mass_chart_keeps_its_axis_labels_above_the_footer():
    """Where the bars alone just fitted, the tick labels and "mass, g" below them ran over the page footer
    (tube-fin-rocket.ork's page 2): at every start on the page the chart, labels included, ends above it."""
    import matplotlib as mpl
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from windtunnel.present.report_components import mass_chart
    from windtunnel.present.report_layout import Pages
    a = windtunnel.analyze(windtunnel.load(EXAMPLES / "alpha.toml"))
    with mpl.rc_context(report.STYLE):
        for start in range(150, 270, 3):
            pages = Pages("a4", "test")
            pages.new_page("Components")
            pages.y = float(start)
            mass_chart(pages, a, a.launch.mass)
            fig = pages.fig
            FigureCanvasAgg(fig).draw()
            [ax] = fig.axes
            low = ax.get_tightbbox(fig.canvas.get_renderer()).y0 / fig.bbox.height   # figure fraction, from below
            assert low >= pages.fy(pages.bottom) - 1e-3, f"from y {start} mm the labels end below the page's bottom"


REALMESH = Path("/work/shared/reference/realmesh")


@pytest.mark.skipif(not REALMESH.is_dir(), reason="no real meshes here")
def test_no_bar_label_of_the_mass_chart_runs_under_its_colour_key():
    """A weighed mesh is one bar, the page's width long: its label "143.0 g (100.0 %)" was printed through the key's
    "colour" in the lower right (dom_rocket_seated.stl --mass "143 g", the report's page 3). Each label, as drawn,
    is clear of the key, and the key still names the bar's colour; Alpha's six bars keep their 1.32 × range."""
    import matplotlib as mpl
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from windtunnel.present.report_components import mass_chart
    from windtunnel.present.report_layout import Pages
    for path, options in ((REALMESH / "dom_rocket_seated.stl", {"mass": "143 g"}), (EXAMPLES / "alpha.toml", {})):
        a = windtunnel.analyze(windtunnel.load(path, **options))
        with mpl.rc_context(report.STYLE):
            pages = Pages("a4", "test")
            pages.new_page("Components")
            mass_chart(pages, a, a.launch.mass)
            fig = pages.fig
            FigureCanvasAgg(fig).draw()
            r = fig.canvas.get_renderer()
            [ax] = fig.axes
            key = ax.get_legend().get_window_extent(r)
            labels = [t for t in ax.texts if "%" in t.get_text()]
            assert labels and [t.get_text() for t in labels if t.get_window_extent(r).overlaps(key)] == [], path.name
            assert "weighed mass" in [t.get_text() for t in ax.get_legend().get_texts()] or path.suffix == ".toml"
            if path.suffix == ".toml":
                assert ax.get_xlim()[1] == pytest.approx(1.32 * max(p.mass for p in a.parts) * 1000)


def test_the_two_legends_of_the_angle_of_attack_page_do_not_overlap(monkeypatch):
    """A bare mesh's CG is "CG without a motor (assumed: as solid PLA) 90.49 mm": the CP(α) legend, that wide, ran
    into the pivot map's beside it and hid the readings ("pivot reading at 15°: 73.98 mm" under "returns", the
    contest's rt_demo.stl). Their long labels now take two lines. (The Alpha design with that label: quicker.)"""
    import matplotlib as mpl
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.text import Text

    from windtunnel.present import report_text
    from windtunnel.present.report_alpha import alpha_page
    from windtunnel.present.report_layout import Pages
    monkeypatch.setattr(report_text, "cg_assumed_text", lambda rocket: " (assumed: as solid PLA)")
    a = windtunnel.analyze(windtunnel.load(EXAMPLES / "alpha.toml"))
    with mpl.rc_context(report.STYLE):
        pages = Pages("a4", a.rocket.name)
        alpha_page(pages, a)
        fig = pages.fig
        FigureCanvasAgg(fig).draw()
        r = fig.canvas.get_renderer()
        boxes = [ax.get_legend().get_window_extent(r) for ax in fig.axes if ax.get_legend() is not None]
    assert "(assumed: as solid" in " ".join(t.get_text() for t in fig.findobj(Text)) and len(boxes) == 2
    assert not boxes[0].overlaps(boxes[1]), boxes
