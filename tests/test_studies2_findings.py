"""Findings of the second studies tester: a --vary that an option overrides, dispersion's probabilities with their
sample counts, the dispersion plot's titles, batch's dangling links."""
from __future__ import annotations

import math

import pytest

from conftest import EXAMPLES

ALPHA = EXAMPLES / "alpha.toml"


def test_a_varied_rail_length_with_rail_given_is_refused(run_cli):
    """--rail "1 m" flew every row on 1 m: the 0.3 m and 2 m rows both read rail exit 19.8 m/s, no warning, where
    each alone gives 11.6 m/s (warned) and 31.3 m/s."""
    code, out, err = run_cli("sweep", ALPHA, "--vary", "launch.rail_length=0.3 m,2 m", "--rail", "1 m",
                             "--workers", "1")
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert "--vary launch.rail_length" in err and "--rail 1 m sets every variant's rail" in err


def test_a_dispersions_probabilities_say_how_sure_their_samples_make_them():
    """-n 20 said "P(no-go) 0.0 %" with no count: 0 of 20 says only that it is below about 16 %."""
    from windtunnel.studies.dispersion_summary import SPREAD, interval_words, summary, wilson

    low, high = wilson(0, 20)
    assert low == 0 and high == pytest.approx(1.959964 ** 2 / (20 + 1.959964 ** 2))   # z²/(n + z²) at 0 of n
    low, high = wilson(1, 20)   # Wilson 1927 by hand: centre 0.1225, half-width 0.1136
    assert (low, high) == (pytest.approx(0.00889, abs=1e-4), pytest.approx(0.2361, abs=1e-4))
    assert wilson(20, 20)[1] == 1.0 and wilson(500, 1000)[0] == pytest.approx(1 - wilson(500, 1000)[1])
    # ten calm samples, all go, one below the required margin only in the flight (as a row from dispersion reads)
    rows = [{"ready": "go", "failed_checks": "", "min_margin_cal": 1.5 - (k == 3), "landing_east": 0.0,
             "landing_north": 0.0, **{key: 1.0 for key in SPREAD if key != "min_margin_cal"}} for k in range(10)]
    facts = summary(rows, 1.0)
    high = 1.959964 ** 2 / (10 + 1.959964 ** 2)   # 27.8 %
    assert facts["p_no_go"] == 0 and facts["p_no_go_interval"] == [0.0, pytest.approx(high)]
    assert facts["p_below_required_margin_interval"] == pytest.approx(wilson(1, 10))
    assert interval_words(facts) == ("from 10 samples, 95 % intervals (Wilson): P(no-go) 0.0–27.8 %, "
                                     "P(smallest margin below 1 cal) 1.8–40.4 %")


def test_the_dispersion_plots_margin_title_stays_inside_the_figure(monkeypatch, tmp_path):
    """"margin: P(< 1 cal) = 100.0 %, P(no-go) = 100.0 %" ran past the figure's right edge: cut at "100.0 9"."""
    from windtunnel.present import dispersion_plot as plot
    from windtunnel.studies.dispersion_summary import SPREAD, summary
    figures = []
    monkeypatch.setattr(plot, "_save", lambda fig, path: fig.tight_layout() or figures.append(fig))   # as saved
    # twelve tumbling samples in a line of landings: the ground panel's legend lists the ellipses, as a real run's
    rows = [{"ready": "no-go", "failed_checks": "margin_launch", "landing_east": 20.0 + 0.5 * k, "landing_north": 0.0,
             **{key: 1.0 + k for key in SPREAD}, "min_margin_cal": -math.inf} for k in range(12)]
    facts = summary(rows, 1.0)
    plot.dispersion_plot(rows, facts, str(tmp_path / "d.png"), 1.0, "Tiny fins (unstable): 12 flights")
    fig = figures[0]
    width = fig.get_window_extent().width
    title = fig.axes[2].title
    box = title.get_window_extent(fig.canvas.get_renderer())
    assert "P(no-go) = 100.0 % of 12 samples" in title.get_text()
    assert 0 <= box.x0 and box.x1 <= width


def test_a_folders_link_to_a_missing_design_is_its_row_not_left_out_as_no_design(tmp_path):
    """batch of a folder left a .toml link to a missing file out as "not a design, mesh or .ork file"."""
    from windtunnel.studies import batch

    (tmp_path / "alpha.toml").write_text(ALPHA.read_text())
    (tmp_path / "notes.txt").write_text("x")
    (tmp_path / "dangling.toml").symlink_to(tmp_path / "nowhere.toml")
    paths, left_out, _ = batch.expand([str(tmp_path)])
    assert [p.name for p in paths] == ["alpha.toml", "dangling.toml"] and left_out == [str(tmp_path / "notes.txt")]


def test_a_wind_field_a_calm_flight_never_reads_is_refused_with_fly_too(run_cli):
    """--vary launch.wind_height=2 m,10 m --fly on a calm design gave two identical rows without a word (without
    --fly it is refused, and its advice was to add --fly)."""
    for spec in ("launch.wind_height=2 m,10 m", "launch.wind_profile=uniform,power", "launch.seed=1,2"):
        code, out, err = run_cli("sweep", ALPHA, "--vary", spec, "--fly", "--workers", "1")
        assert code == 2 and out == "" and len(err.strip().splitlines()) == 1, err
        assert f"--vary {spec.split('=')[0]}: changes only a flight in a wind" in err and "add a [launch] wind" in err
