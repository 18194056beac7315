"""``fly --plot`` on a staged flight: the file is written, and what it draws is the staged flight's own numbers
as ``fly --json`` prints them (each stage's apogee, landing and top speed; the events at their times)."""
import json
from pathlib import Path

import numpy as np
import pytest

from windtunnel.flight import drag as drag_mod
from windtunnel.flight.staging import fly_staged
from windtunnel.flight.trajectory import Launch
from windtunnel.inputs import design_stages
from windtunnel.present.staged_plot import staged_figure

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "two_stage.toml"
TWO_STAGE_ORK = Path(__file__).parent / "data" / "ork" / "two-stage-high-power-rocket.ork"


def _lines(fig, gid):
    """Every curve drawn with this gid, on every axis."""
    return [ln for ax in fig.axes for ln in ax.get_lines() if ln.get_gid() == gid]


@pytest.fixture(scope="module")
def example():
    staged = fly_staged(*design_stages.stack(EXAMPLE), Launch(), drag_mod.build)
    return staged, staged_figure(staged)


def test_the_plot_is_written_and_draws_the_flown_numbers(example, tmp_path, run_cli):
    plot = tmp_path / "staged.png"
    code, out, err = run_cli("fly", EXAMPLE, "--plot", plot, "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["plot"] == str(plot) and plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    flight = data["flight"]
    upper, booster = flight["upper_stage"], flight["dropped"][0]
    _, fig = example
    altitude, speed = fig.axes[0], fig.axes[2]          # the ascent halves of the broken time axes
    sustainer = [ln for ln in altitude.get_lines() if ln.get_gid() == "stage sustainer"]
    spent = [ln for ln in altitude.get_lines() if ln.get_gid() == "stage booster (spent)"]
    assert sustainer and spent
    top = max(float(np.max(ln.get_ydata())) for ln in sustainer)
    assert top == pytest.approx(upper["apogee"]["altitude"], rel=1e-4)
    assert top == pytest.approx(flight["apogee_altitude"], rel=1e-4)
    assert max(float(np.max(ln.get_ydata())) for ln in spent) == pytest.approx(booster["apogee"]["altitude"], rel=1e-4)
    # each stage ends where it lands, on the time since launch
    for gid, landing in (("stage sustainer", upper["landing"]["time"]),
                         ("stage booster (spent)", booster["landing"]["time"])):
        end = max(float(np.max(ln.get_xdata())) for ln in _lines(fig, gid))
        assert end == pytest.approx(landing, abs=1e-6)
    # the stack from the pad to its separation, then the sustainer on from there
    stack = [ln for ln in altitude.get_lines() if ln.get_gid() == "stage stack"]
    separation = flight["phases"][0]["separation"]
    assert float(stack[0].get_xdata()[0]) == 0.0
    assert float(stack[0].get_xdata()[-1]) == pytest.approx(separation["time"], abs=1e-9)
    assert float(stack[0].get_ydata()[-1]) == pytest.approx(separation["altitude"], abs=1e-6)
    fastest = max(float(np.max(ln.get_ydata())) for ln in speed.get_lines() if ln.get_gid() == "stage sustainer")
    assert fastest == pytest.approx(upper["max_speed"], rel=1e-3)
    # the events are marked at their times
    marked = {round(float(ln.get_xdata()[0]), 6) for ax in fig.axes for ln in ax.get_lines()
              if (ln.get_gid() or "").startswith("event ")}
    for when in (separation["time"], upper["apogee"]["time"], upper["ejection"]["time"], upper["landing"]["time"],
                 booster["apogee"]["time"], booster["landing"]["time"]):
        assert round(when, 6) in marked


def test_the_booster_and_the_sustainer_are_told_apart(example):
    staged, fig = example
    colours = {ln.get_gid(): ln.get_color() for ax in fig.axes for ln in ax.get_lines()
               if (ln.get_gid() or "").startswith("stage ")}
    assert len({colours["stage stack"], colours["stage sustainer"], colours["stage booster (spent)"]}) == 3
    legends = [ax.get_legend() for ax in fig.axes if ax.get_legend()] + list(fig.legends)
    assert {"stack", "sustainer", "booster (spent)"} <= {t.get_text() for g in legends for t in g.get_texts()}


def test_the_legend_covers_no_panel(example):
    """Inside the flight-path panel it hid the top of a vertical flight's path, which runs up its middle."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    _, fig = example
    renderer = FigureCanvasAgg(fig).get_renderer()
    fig.draw(renderer)
    boxes = [g.get_window_extent(renderer) for g in [ax.get_legend() for ax in fig.axes if ax.get_legend()]
             + list(fig.legends)]
    assert boxes
    for box in boxes:
        assert not any(box.overlaps(ax.get_window_extent(renderer)) for ax in fig.axes)


def test_the_landing_labels_stay_on_the_ground_track():
    """In a wind the sustainer lands far downwind, at the ground track's east edge: its label ran off the
    panel (and the figure)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from windtunnel.flight.wind import Wind
    staged = fly_staged(*design_stages.stack(EXAMPLE), Launch(wind=Wind(speed=4.0)), drag_mod.build)
    fig = staged_figure(staged)
    renderer = FigureCanvasAgg(fig).get_renderer()
    fig.draw(renderer)
    ground = next(ax for ax in fig.axes if ax.get_title().startswith("ground track"))
    labels = [t for t in ground.texts if "towards" in t.get_text()]
    assert len(labels) == 2
    panel = ground.get_window_extent(renderer)
    for t in labels:
        box = t.get_window_extent(renderer)
        assert panel.x0 <= box.x0 and box.x1 <= panel.x1, t.get_text()


def test_a_staged_ork_is_drawn_too(tmp_path, run_cli):
    plot = tmp_path / "ork.png"
    code, out, err = run_cli("fly", TWO_STAGE_ORK, "--plot", plot)
    assert code == 0, err
    assert "plot written to" in out and plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    code, out, err = run_cli("fly", EXAMPLE, "--plot", EXAMPLE)      # never over the design it reads
    assert code == 2 and "--plot" in err and err.count("\n") == 1


def test_a_stage_landing_at_the_pad_is_not_hidden_by_the_pad(example):
    """In still air the stages land at the pad; the filled pad ■, drawn last, hid their landing ▼s. The pad is now an
    open square, wider, beneath them."""
    staged, fig = example
    ground = next(ax for ax in fig.axes if ax.get_title().startswith("ground track"))
    pad = next(line for line in ground.lines if line.get_label() == "pad")
    landings = [line for line in ground.lines if line.get_marker() == "v"]
    assert landings and pad.get_markerfacecolor() == "none"
    assert all(pad.get_zorder() < line.get_zorder() and pad.get_markersize() > line.get_markersize()
               for line in landings)


@pytest.mark.parametrize("design", [EXAMPLE, ROOT / "tests" / "data" / "three_stage.toml", TWO_STAGE_ORK])
def test_no_event_label_is_crossed_by_a_curve(design):
    """The booster's "apogee, tumbles 4.6 s" stood at the bottom of the altitude axis across its own rising curve
    (and the top labels across the sustainer's): a label now stands where no curve runs, measured in display
    coordinates (each curve's segments, densely sampled, against the label's box)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from windtunnel.inputs.staged import stack
    staged = fly_staged(*stack(design), Launch(), drag_mod.build)
    fig = staged_figure(staged)
    renderer = FigureCanvasAgg(fig).get_renderer()
    fig.draw(renderer)
    labels = 0
    for ax in fig.axes:
        curves = [ln for ln in ax.get_lines() if (ln.get_gid() or "").startswith("stage ")]
        for text in (t for t in ax.texts if (t.get_gid() or "").startswith("event ")):
            box, labels = text.get_window_extent(renderer), labels + 1
            for ln in curves:
                xy = ln.get_transform().transform(ln.get_xydata())
                s = np.linspace(0.0, 1.0, 50)[:, None, None]
                dense = (xy[:-1] + s * (xy[1:] - xy[:-1])).reshape(-1, 2)
                inside = ((dense[:, 0] > box.x0) & (dense[:, 0] < box.x1) & (dense[:, 1] > box.y0)
                          & (dense[:, 1] < box.y1))
                assert not inside.any(), (design.name, text.get_text(), ln.get_gid())
    assert labels >= 3


def test_an_event_named_above_the_panel_names_its_stage():
    """With no free place beside its line, an event is named in the black "also:" line above the altitude panel,
    where its stage's colour is lost: the booster's "apogee, tumbles 4.6 s" read as whose? A stage's own event
    there now names the stage; the stack's (rail exit, burnout, separation, ignition) stays as it was."""
    from windtunnel.inputs.staged import stack
    staged = fly_staged(*stack(ROOT / "tests" / "data" / "three_stage.toml"), Launch(), drag_mod.build)
    also = staged_figure(staged).axes[0].get_title(loc="left").replace("\n", " ")
    said = [part.strip() for part in also.removeprefix("also:").split(";")]
    stages = {"booster", "middle", "sustainer"}
    own = [s for s in said if any(w in s for w in ("apogee", "tumbles", "ejection", "landing", "main"))]
    assert own and all(s.split()[0] in stages for s in own), also
    assert all(s.split()[0] not in stages for s in said if s.startswith(("rail exit", "burnout, separation"))), also
