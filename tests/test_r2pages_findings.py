"""Round-2 page findings: the length of a rocket whose fins reach past its body's end or whose motor hangs out of
its tail (find_teach 6, find_design's min-dia note), and the labels a leader or CP line ran through (8, 9)."""
from __future__ import annotations

from pathlib import Path

import pytest

import windtunnel
from windtunnel import pivot as pv

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def _design(tmp_path, name, old, new):
    text = (EXAMPLES / "alpha.toml").read_text()
    assert old in text
    path = tmp_path / name
    path.write_text(text.replace(old, new, 1))
    return windtunnel.load(path)


def _dimension_texts(rocket):
    from matplotlib.figure import Figure
    from windtunnel.present import drawing
    fig = Figure(figsize=(210 / 25.4, 297 / 25.4))
    ax = fig.add_axes([0.1, 0.4, 0.8, 0.3])
    drawing.side_view(ax, rocket, [], unit="mm", labels=False)
    return ax, [t.get_text() for t in ax.texts]


def test_fins_swept_past_the_tail_make_the_rocket_that_long(tmp_path):
    """The Alpha with its fins swept 45 mm: tips 25 mm behind the 270 mm body. Every page said "length 270.0 mm",
    the margins' % were of 270 mm, the side view's dimension stopped at the body's end and the pivots ran 0-270 mm.
    Now the overall length (OpenRocket's: its components' extent) is 295 mm and each says it."""
    from windtunnel.present.summary import render
    rocket = _design(tmp_path, "swept.toml", "sweep = 20 ", "sweep = 45 ")
    assert rocket.length == pytest.approx(0.270) and rocket.overall_length == pytest.approx(0.295)
    a = windtunnel.analyze(rocket)
    assert a.launch_margin.percent == pytest.approx(100 * (a.aero.cp - a.launch.cg) / 0.295)
    assert "length 270.0 mm (295.0 mm overall)" in render(a)
    exp = pv.run(rocket, pivots=20, displacements=(15.0,))
    assert exp.sweep.pivots[-1] == pytest.approx(0.295)
    assert "295.0 mm" in _dimension_texts(rocket)[1]
    plain = windtunnel.load(EXAMPLES / "alpha.toml")         # fins within the body: one length, said once
    assert plain.overall_length == plain.length and "overall" not in render(windtunnel.analyze(plain))


def test_a_motor_out_of_the_tail_is_drawn_and_dimensioned(tmp_path):
    """A motor hanging 20 mm out of a tail: the side view drew its outline dashed inside the body only, and gave
    the length as the airframe's. Now the part outside is drawn solid and the dimension reaches its end."""
    from matplotlib.patches import Rectangle
    rocket = _design(tmp_path, "out.toml", "# position = 270 ", "position = 290 ")
    ax, texts = _dimension_texts(rocket)
    assert rocket.drawn_length == pytest.approx(0.290) and "290.0 mm" in texts
    out = [p for p in ax.patches if isinstance(p, Rectangle)]
    assert len(out) == 1 and out[0].get_x() == pytest.approx(270) and out[0].get_width() == pytest.approx(20)


def test_the_pivot_map_names_its_regions_clear_of_the_cg_and_cp_lines():
    """The Alpha's map wrote "turns away" across the Barrowman CP's dashed line (the middle of the red region, which
    that line splits). Now the CG's and CPs' lines cut a region's run and the name goes in the widest piece."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from windtunnel.present import pivot_plots
    exp = pv.run(windtunnel.load(EXAMPLES / "alpha.toml"), pivots=120, displacements=(15.0, 90.0))
    fig = Figure(figsize=(4, 4))
    ax_map, ax_outline = fig.add_axes([0.15, 0.4, 0.8, 0.5]), fig.add_axes([0.15, 0.1, 0.8, 0.25])
    pivot_plots.draw_pivot_map(ax_map, ax_outline, exp)
    renderer = FigureCanvasAgg(fig).get_renderer()
    names = [t for t in ax_map.texts if t.get_text() in ("returns", "turns\naway")]
    assert len(names) == 2
    lines = [ln for ln in ax_map.lines if len(set(ln.get_xdata())) == 1 and ln.get_label() != "_nolegend_"]
    assert lines
    for t in names:
        box = t.get_window_extent(renderer)
        for ln in lines:
            x = ax_map.transData.transform((ln.get_xdata()[0], 0.0))[0]
            assert not box.x0 <= x <= box.x1, (t.get_text(), ln.get_label())


ORK = Path("/work/shared/reference/openrocket/3d-printable-nose-cone-and-fins.ork")


@pytest.mark.skipif(not ORK.exists(), reason="reference .ork not here")
def test_the_span_label_is_clear_of_the_leader_lines():
    """The 3D-printable rocket's "span 30.0 mm", set ahead of the fins' leading edge for want of room aft, had the
    CG's and burnout CG's leaders (235.5, 230.2 mm) running down through it. Now it goes ahead of the leaders."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from windtunnel.present import drawing
    from windtunnel.present.report_summary import stations
    a = windtunnel.analyze(windtunnel.load(ORK))
    fig = Figure(figsize=(210 / 25.4, 297 / 25.4))
    ax = fig.add_axes([16 / 210, 0.5, 178 / 210, 0.3])        # the report's A4 text width, 16 mm margins
    marks = stations(a)
    shape = drawing.lateral_outline(a.rocket, a.lateral)
    drawing.side_view(ax, a.rocket, marks, unit=a.rocket.length_unit, outline=shape,
                      ruler_from=a.launch.cg, margin_calibers=a.launch_margin.calibers, shrink=True)
    renderer = FigureCanvasAgg(fig).get_renderer()
    span = [t for t in ax.texts if "span" in t.get_text()]
    assert len(span) == 1
    box = span[0].get_window_extent(renderer)
    to = 1.0 / windtunnel.units.LENGTH[a.rocket.length_unit]
    for s in marks:
        x = ax.transData.transform((s.x * to, 0.0))[0]
        assert not box.x0 <= x <= box.x1, s.label
