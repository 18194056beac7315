"""Studies findings (second round): a sweep's and a dispersion's plots of a variant neither go nor no-go."""
from __future__ import annotations

import tomllib

from windtunnel.studies import vary

from conftest import EXAMPLES

ALPHA = EXAMPLES / "alpha.toml"
UNSURE = {"ready": "incomplete", "verdict": "stable", "incomplete": "One reading of the design is GO, the other NO-GO"}


def _varies(*specs):
    data = tomllib.loads(ALPHA.read_text(encoding="utf-8"))
    return [vary.parse(spec, data, str(ALPHA)) for spec in specs]


def test_a_map_hatches_the_cells_neither_go_nor_no_go_and_counts_them():
    """`ready` incomplete with a verdict (one reading of the fins GO, the other NO-GO) was drawn as solid green
    as a go, the title silent: only a verdict of "incomplete" was greyed. Each is hatched over its margin's colour,
    keyed, counted in the title, and no diamond (a go under the margin) marks it."""
    from windtunnel.present.study_plots import UNDECIDED, WARNED, sweep_figure
    varies = _varies("fins[0].span=40 mm:70 mm:4", "fins[0].tip_chord=10 mm:30 mm:3")
    grid = vary.grid(varies)
    rows = [{"ready": "go", "verdict": "stable", "min_margin_cal": 1.2 + 0.1 * i + 0.05 * j} for i, j in grid]
    unsure = [k for k, (i, _) in enumerate(grid) if i == 3]   # the 70 mm span
    rows[unsure[0]]["min_margin_cal"] = 0.9   # below the required: still no "go under the margin" diamond
    for k in unsure:
        rows[k] = {**rows[k], **UNSURE}
    fig = sweep_figure(varies, grid, rows, 1.0, title="Alpha-like")
    ax = fig.axes[0]
    assert "3 incomplete, neither go nor no-go, hatched" in fig._suptitle.get_text()
    hatched = [c for c in ax.collections if c.get_hatch() == "//"]
    assert len(hatched) == 1 and len(hatched[0].get_paths()) == len(unsure)
    # each over its own cell: 70 mm, half a step (5 mm) either side
    xs = {round(float(x), 6) for p in hatched[0].get_paths() for x in p.vertices[:, 0]}
    assert xs == {65.0, 75.0}
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert UNDECIDED in labels and WARNED not in labels


def test_a_curve_draws_a_variant_neither_go_nor_no_go_as_a_grey_square_not_a_go_dot():
    from windtunnel.present.study_plots import UNDECIDED, UNDECIDED_GREY, sweep_figure
    varies = _varies("fins[0].span=50 mm:90 mm:5")
    rows = [{"ready": "go", "verdict": "stable", "min_margin_cal": 1.6 + 0.05 * k} for k in range(5)]
    rows[3] = {**rows[3], **UNSURE}
    fig = sweep_figure(varies, vary.grid(varies), rows, 1.0)
    ax = fig.axes[0]
    squares = [line for line in ax.lines if line.get_marker() == "s" and len(line.get_xdata())]
    assert len(squares) == 1 and list(squares[0].get_xdata()) == [80.0]
    assert squares[0].get_markerfacecolor() == "white" and squares[0].get_color() == UNDECIDED_GREY
    assert UNDECIDED in [t.get_text() for t in ax.get_legend().get_texts()]
    assert "1 incomplete, neither go nor no-go, grey squares" in fig._suptitle.get_text()


def test_a_failed_cell_is_hatched_grey_as_the_readme_says():
    """pcolormesh draws no hatch: the "hatched" failed cells were a flat light grey."""
    from windtunnel.present.study_plots import sweep_figure
    varies = _varies("fins[0].span=40 mm:70 mm:4", "fins[0].tip_chord=10 mm:30 mm:3")
    grid = vary.grid(varies)
    rows = [{"ready": "go", "verdict": "stable", "min_margin_cal": 1.5} for _ in grid]
    rows[0] = {"error": "x"}
    ax = sweep_figure(varies, grid, rows).axes[0]
    crossed = [c for c in ax.collections if c.get_hatch() == "xx"]
    assert len(crossed) == 1 and len(crossed[0].get_paths()) == 1


def test_a_dispersions_ground_plot_does_not_call_an_incomplete_landing_go(monkeypatch, tmp_path):
    from windtunnel.present import dispersion_plot as plot
    figures = []
    monkeypatch.setattr(plot, "_save", lambda fig, path: figures.append(fig))
    rows = [{"ready": ready, "landing_east": 1.0 * k, "landing_north": 0.0, "apogee_altitude": 300.0 + k,
             "min_margin_cal": 1.8} for k, ready in enumerate(("go", "incomplete", "incomplete"))]
    plot.dispersion_plot(rows, {}, str(tmp_path / "d.png"), 1.0, "t")
    ground = figures[0].axes[0]
    counts = {c.get_label(): len(c.get_offsets()) for c in ground.collections}
    assert counts["landing (go)"] == 1 and counts["landing (incomplete)"] == 2


def test_a_calm_sample_is_checked_as_analyze_checks_a_design_in_still_air(run_cli):
    """A calm dispersion failed margin_in_wind (the rail-exit margin at α 0, one failure under two names), a check
    analyze --wind 0 does not make. A calm sample now has analyze's checks; one in a wind keeps it."""
    import json
    args = ("--min-margin", "1.7", "--workers", "1", "--json")
    code, out, err = run_cli("analyze", ALPHA, "--wind", "0", *args[:2], "--json")
    assert code == 0, err
    said = json.loads(out)["checks"]
    code, out, err = run_cli("dispersion", ALPHA, "-n", "1", *args)
    assert code == 0, err
    row = json.loads(out)["rows"][0]
    assert row["failed_checks"].split() == [c["name"] for c in said if c["status"] == "fail"]
    assert "margin_rail_exit" in row["failed_checks"] and row["wind_margin_cal"] is None
    code, out, err = run_cli("dispersion", ALPHA, "-n", "1", "--wind", "3 m/s", *args)
    assert code == 0, err
    row = json.loads(out)["rows"][0]
    assert "margin_in_wind" in row["failed_checks"].split() and row["wind_margin_cal"] < 1.7
