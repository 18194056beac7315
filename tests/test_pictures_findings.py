"""Pictures checked against what they were given (find_pictures): a name with $ signs in it is drawn as written."""
from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest

import windtunnel

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
# Between two $ signs matplotlib read TeX: "Cheap 5rocket, 10 motor" in italics, and "$_$" a ParseSyntaxException
NAME = "Kit $_$ for a $5 rocket, $10 motor"


@pytest.fixture(scope="module")
def dollar_rocket(tmp_path_factory):
    text = (EXAMPLES / "alpha.toml").read_text()
    assert 'name = "Alpha-like"' in text
    path = tmp_path_factory.mktemp("dollar") / "dollar.toml"
    path.write_text(text.replace('name = "Alpha-like"', f'name = "{NAME}"', 1))
    return windtunnel.load(path)


def _drawn_as_written(fig, text) -> None:
    """``text`` (an artist of ``fig``) is as wide as the same string set with mathtext off: no TeX read in it."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    FigureCanvasAgg(fig).print_png(io.BytesIO())   # (the old code raised here)
    renderer = fig.canvas.get_renderer()
    plain = fig.text(0, 0, text.get_text(), fontsize=text.get_fontsize(), weight=text.get_weight(),
                     parse_math=False)
    assert NAME in text.get_text()
    assert text.get_window_extent(renderer).width == pytest.approx(plain.get_window_extent(renderer).width, rel=1e-3)


def test_pivot_plot_draws_a_dollar_name_as_written(dollar_rocket):
    from test_pivot import experiment
    from windtunnel.present import pivot_plots
    fig = pivot_plots.pivot_figure(experiment(dollar_rocket, pivots=30))
    _drawn_as_written(fig, fig._suptitle)


def test_forum_picture_draws_a_dollar_name_as_written(dollar_rocket):
    from windtunnel.present import report_png
    fig = report_png.forum_figure(windtunnel.analyze(dollar_rocket))
    _drawn_as_written(fig, next(t for t in fig.texts if t.get_text() == NAME))



def test_pivot_plot_of_a_part_alone_says_so_in_its_title(tmp_path, dollar_rocket):
    # the terminal said "incomplete — the pivot test of this model as it is, not of a whole rocket: a nose cone
    # alone", the picture only "Nose alone: the emulated pivot experiment", as a whole rocket's reads
    from test_pivot import experiment
    from windtunnel.present import pivot_plots
    text = (EXAMPLES / "alpha.toml").read_text()
    nose = text[:text.index('[[component]]\nkind = "body"')]
    path = tmp_path / "nose.toml"
    path.write_text(nose.replace('name = "Alpha-like"', 'name = "Nose alone"', 1))
    fig = pivot_plots.pivot_figure(experiment(windtunnel.load(path), pivots=30))
    assert fig._suptitle.get_text() == ("Nose alone: the emulated pivot experiment "
                                        "(a nose cone alone: not a whole rocket)")
    whole = pivot_plots.pivot_figure(experiment(dollar_rocket, pivots=30))
    assert whole._suptitle.get_text() == f"{NAME}: the emulated pivot experiment"



@pytest.fixture(scope="module")
def weak_stack(tmp_path_factory):
    """examples/two_stage.toml with the sustainer's fins cut to 30/15 mm chords and 12 mm span: the stack 2.51 cal
    at launch, the sustainer alone -2.05 cal as it lights, the verdict's."""
    text = (EXAMPLES / "two_stage.toml").read_text()
    weak = text.replace("root_chord = 55\ntip_chord = 28\nspan = 42", "root_chord = 30\ntip_chord = 15\nspan = 12")
    assert weak != text
    path = tmp_path_factory.mktemp("weak") / "weak.toml"
    path.write_text(weak)
    a = windtunnel.assess(path)
    assert a.verdict == "unstable" and a.launch_margin.calibers > 1
    return a


def test_page_one_names_the_full_stack_whose_margins_it_tabulates_under_an_upper_stages_verdict(weak_stack):
    # UNSTABLE · NO-GO for the sustainer (-2.05 cal at ignition), and right under the banner a bold unnamed
    # "Static margin 2.51 cal | 2.57 cal | 3.14 cal": the stack's
    from windtunnel.present import report, report_summary

    def header(a):
        pages = report.Pages("a4", a.rocket.name)
        pages.new_page(None)
        report_summary._states(pages, a)
        texts = [t.get_text() for t in pages.fig.texts]
        return texts[texts.index("Mass") - 4]   # the row labels' column heading, before its three states

    assert header(weak_stack) == "the full stack"
    assert header(windtunnel.assess(EXAMPLES / "two_stage.toml")) == ""   # its verdict the stack's own


def test_the_forum_pictures_ruler_names_the_stack_under_an_upper_stages_verdict(weak_stack):
    # under the red UNSTABLE banner the stack's CG 270.3 and CP 332.5 mm with "calibers from the CG at launch", 0-4
    from windtunnel.present import report_png
    texts = [t.get_text() for ax in report_png.forum_figure(weak_stack).axes for t in ax.texts]
    assert "calibers from the full stack's CG at launch (1 caliber = 24.8 mm)" in texts

def _motor_outlines(rocket):
    """The side view's dashed motor outlines ((fore, aft) in mm) and its texts."""
    from matplotlib.figure import Figure
    from windtunnel.present import drawing
    fig = Figure(figsize=(210 / 25.4, 297 / 25.4))
    ax = fig.add_axes([0.1, 0.4, 0.8, 0.3])
    drawing.side_view(ax, rocket, [], unit="mm", labels=False, dimensions=False)
    boxes = sorted((round(min(line.get_xdata()), 1), round(max(line.get_xdata()), 1)) for line in ax.lines
                   if line.get_color() == "#78909c" and len(line.get_xdata()) == 5)
    return boxes, [t.get_text() for t in ax.texts]


def test_the_side_view_draws_every_motor_of_a_stack_and_counts_a_cluster(tmp_path):
    # two_stage.toml ("staged C6-0 → C6-7") drew the booster's C6 alone, not the sustainer's carried above it; a
    # 3-ring cluster ("Estes 3×C6") one motor on the axis, as a single motor is drawn
    from test_honest_words import FINS
    from test_ork_components import MOUNT, nose, ork_xml, tube
    boxes, _ = _motor_outlines(windtunnel.load(EXAMPLES / "two_stage.toml"))
    assert boxes == [(250.0, 320.0), (325.0, 395.0)]   # each C6 70 mm long, flush with its stage's aft end
    ring = ("<innertube><name>MMT</name><axialoffset method='bottom'>0</axialoffset><material type='bulk' "
            "density='700'>P</material><length>0.07</length><outerradius>0.0095</outerradius><thickness>0.0005"
            "</thickness><clusterconfiguration>3-ring</clusterconfiguration>"
            + MOUNT.format(overhang=0, designation="C6", delay="5") + "</innertube>")
    path = tmp_path / "ring.ork"
    path.write_text(ork_xml(nose() + tube(children=ring + FINS, radius="0.03", length=0.4)), encoding="utf-8")
    rocket = windtunnel.load(path)
    assert rocket.motor.count == 3
    boxes, texts = _motor_outlines(rocket)
    assert len(boxes) == 1 and "3×" in texts
    assert "1×" not in _motor_outlines(windtunnel.load(EXAMPLES / "alpha.toml"))[1]


def test_the_pivot_maps_zero_angle_row_is_coloured_as_each_pin_leaves_zero(dollar_rocket):
    # at α = 0 no pivot has a moment, and the row was drawn "turns away" red on every pin, the pins ahead of the CP
    # (which return) too: a pale red strip along the foot of the map, 1/60 of it on --alpha 0:30:1
    from matplotlib.figure import Figure
    from test_pivot import experiment
    from windtunnel.present import pivot_plots
    exp = experiment(dollar_rocket, pivots=30)
    fig = Figure()
    ax_map, ax_out = fig.subplots(2, 1, sharex=True)
    pivot_plots.draw_pivot_map(ax_map, ax_out, exp)
    rgb = ax_map.images[0].get_array()            # (α, pivot, RGB)
    ahead = exp.sweep.pivots < 0.9 * exp.rocket.length * 0.5   # well ahead of the CP (223.5 mm of 270)
    assert (rgb[0, ahead, 2] > rgb[0, ahead, 0]).all()          # bluer than red: returns, as at α = 1°
    assert (rgb[0, -1, 0] > rgb[0, -1, 2])                      # the tail pin turns away


def test_a_vertical_flights_path_draws_its_climb_over_its_fall():
    # in still air the fall retraces the climb, and the descent drawn last hid it: the path panel one green line
    from windtunnel.flight.trajectory import Launch, fly
    from windtunnel.present.flight_plots import PHASE_COLOURS, flight_figure
    fig = flight_figure(fly(windtunnel.load(EXAMPLES / "alpha.toml"), Launch(), method="rigid"))
    for ylabel in ("altitude (m)", "north of the pad (m)"):
        ax = next(ax for ax in fig.axes if ax.get_ylabel() == ylabel)
        order = {line.get_color(): line.get_zorder() for line in ax.lines}
        assert order[PHASE_COLOURS["descent"]] < min(order[PHASE_COLOURS[n]] for n in ("powered", "coast"))


def test_a_landing_at_the_pad_shows_on_the_ground_track():
    # in still air the Alpha lands at the pad: the filled pad ■ drawn over the landing ▼ hid it. The pad is now an
    # open square, wider, beneath the landing (single-stage and staged plots)
    from windtunnel.flight.trajectory import Launch, fly
    from windtunnel.present.flight_plots import flight_figure
    flight = fly(windtunnel.load(EXAMPLES / "alpha.toml"), Launch(), method="rigid")
    assert flight.landing.distance < 1.0
    ax = next(ax for ax in flight_figure(flight).axes if ax.get_ylabel() == "north of the pad (m)")
    marks = {line.get_label(): line for line in ax.lines}
    pad, landing = marks["pad"], marks["landing"]
    assert pad.get_markerfacecolor() == "none" and pad.get_markersize() > landing.get_markersize()
    assert pad.get_zorder() < landing.get_zorder()


def test_the_mass_breakdowns_colours_have_a_key():
    # two_stage's sustainer motor (carried unlit, a given mass: orange) beside the booster's (lit: red) had no key
    import matplotlib.colors
    import matplotlib.pyplot as plt
    from windtunnel.judging.analysis import run
    from windtunnel.present.report_components import BAR_COLOURS, _mass_bars, breakdown
    design = EXAMPLES / "two_stage.toml"
    a = run(windtunnel.load(design), design=design)
    parts = breakdown(a.parts)
    fig, ax = plt.subplots()
    _mass_bars(ax, parts, None, "g", unlit=bool(a.rocket.unlit_motors))
    key = ax.get_legend()
    said = {t.get_text(): h.get_facecolor() for t, h in zip(key.get_texts(), key.legend_handles)}
    assert len(said) == len({BAR_COLOURS[p.kind] for p in parts})   # one entry a colour drawn
    assert said["motor lit at launch"] == matplotlib.colors.to_rgba(BAR_COLOURS["motor"])
    assert said["motor carried unlit, given mass"] == matplotlib.colors.to_rgba(BAR_COLOURS["mass"])
    plt.close(fig)


def test_the_mass_breakdowns_key_says_how_each_orange_mass_was_found():
    """Every orange bar's key read "given mass": an .ork's centering rings, parachute and bulkheads are computed from
    OpenRocket's material and size (its "mass from" column says so), a solid mesh from its volume, a weighed mesh
    weighed. The key names each origin drawn, as the components table does, and no other."""
    import matplotlib.colors
    import matplotlib.pyplot as plt
    from windtunnel.present.report_components import BAR_COLOURS, _mass_bars, breakdown, mass_source
    reference = Path("/work/shared/reference")
    if not reference.is_dir():
        pytest.skip("no reference files here")
    ORK, REALMESH = reference / "openrocket", reference / "realmesh"
    cases = [(ORK / "a-simple-model-rocket.ork", {}, {"computed mass", "given mass"}),
             (EXAMPLES / "alpha.toml", {}, {"given mass"})]
    cases += [(REALMESH / "olx_nose.stl", {"material": "PLA"}, {"computed mass"}),
              (REALMESH / "dom_rocket_seated.stl", {"mass": "143 g"}, {"weighed mass"})]
    for path, options, words in cases:
        rocket = windtunnel.load(path, **options)
        parts = breakdown(windtunnel.analyze(rocket).parts)
        fig, ax = plt.subplots()
        _mass_bars(ax, parts, None, "g")
        [orange] = [t.get_text() for t, h in zip(ax.get_legend().get_texts(), ax.get_legend().legend_handles)
                    if h.get_facecolor()[:3] == matplotlib.colors.to_rgb(BAR_COLOURS["mass"])]
        assert set(orange.split(", ")) == words, (path.name, orange)
        sources = {mass_source(rocket, p.source) for p in parts if p.kind == "mass"}
        assert ("computed from its material and size" in sources or "computed from the mesh's volume and density"
                in sources) == ("computed mass" in words), sources
        plt.close(fig)


def test_a_vertical_flights_apogee_and_landing_marks_do_not_overlap_in_the_ground_track():
    # in still air apogee and landing are both at the pad: ▲ over ▼ drew one hourglass in the pad's square; they
    # now stand side by side, a marker's width apart, and the landing reads "at the pad", not "0 m towards 0°"
    from windtunnel.flight.trajectory import Launch, fly
    from windtunnel.present.flight_plots import flight_figure
    fig = flight_figure(fly(windtunnel.load(EXAMPLES / "alpha.toml"), Launch(), method="rigid"))
    fig.canvas.draw()
    ax = next(ax for ax in fig.axes if ax.get_ylabel() == "north of the pad (m)")
    marks = {line.get_label(): line for line in ax.lines}
    at = {name: marks[name].get_transform().transform(np.column_stack(marks[name].get_data()))[0]
          for name in ("apogee", "landing")}
    apart = float(np.hypot(*(at["apogee"] - at["landing"]))) * 72.0 / fig.dpi   # points
    assert apart >= marks["apogee"].get_markersize(), apart
    assert "at the pad" in [t.get_text() for t in ax.texts]
