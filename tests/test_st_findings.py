"""Findings of the studies tester: a motor file's folder typed wrong, a sweep's smallest margin, batch's words,
a --vary's bare numbers, a calm dispersion's ground plot."""
from __future__ import annotations

from pathlib import Path

import pytest

from windtunnel.inputs.motors import bundled_folder

ALPHA = Path(__file__).resolve().parents[1] / "examples" / "alpha.toml"


def _alpha_with_motor_file(tmp_path: Path, file: str) -> Path:
    text = ALPHA.read_text(encoding="utf-8")
    start = text.index("[motor]")
    end = text.index("\n[", start + 1)
    path = tmp_path / "design.toml"
    path.write_text(text[:start] + f'[motor]\nfile = "{file}"\nmount_diameter = 18\n' + text[end:], encoding="utf-8")
    return path


def test_a_motor_file_in_a_folder_that_is_not_there_is_refused_not_the_bundled_one(run_cli, tmp_path):
    (tmp_path / "mymotors").mkdir()
    (tmp_path / "mymotors" / "Estes_C6.eng").write_bytes((bundled_folder() / "Estes_C6.eng").read_bytes())
    design = _alpha_with_motor_file(tmp_path, "mymotor/Estes_C6.eng")   # a slip for mymotors/
    for command in ("analyze", "fly"):
        code, out, err = run_cli(command, design)
        assert code == 2, (command, out)
        assert "motor.file: motor file not found" in err
        assert "there is no folder" in err and "did you mean" in err and "mymotors/Estes_C6.eng?" in err


def test_a_motor_file_in_a_folder_that_lacks_it_is_refused(run_cli, tmp_path):
    (tmp_path / "mymotors").mkdir()
    code, _, err = run_cli("analyze", _alpha_with_motor_file(tmp_path, "mymotors/Estes_C6.eng"))
    assert code == 2 and "motor file not found" in err


def test_a_bare_motor_file_name_still_finds_the_bundled_file(run_cli, tmp_path):
    code, out, _ = run_cli("analyze", _alpha_with_motor_file(tmp_path, "Estes_C6.eng"))
    assert code == 0 and "motor Estes C6" in out


def _short_finned_alpha(tmp_path: Path) -> Path:
    """The Alpha-like with 35 mm fins: 1.24 cal at launch, 0.81 cal at the α an 8 m/s wind gives it."""
    path = tmp_path / "short.toml"
    path.write_text(ALPHA.read_text(encoding="utf-8").replace("span = 50 ", "span = 35 "), encoding="utf-8")
    return path


def test_a_sweeps_smallest_margin_counts_the_margin_in_its_wind_as_analyze_says_it(run_cli, tmp_path):
    import json
    design = _short_finned_alpha(tmp_path)
    code, out, err = run_cli("sweep", design, "--vary", "launch.wind=0:8:2", "--workers", "1", "--json")
    assert code == 0, err
    calm, windy = json.loads(out)["rows"]
    code, out, _ = run_cli("analyze", design, "--wind", "8", "--json")
    in_wind = next(c for c in json.loads(out)["checks"] if c["name"] == "margin_in_wind")
    # (below the required margin in a stated wind: a failed check, no longer a warning)
    assert in_wind["status"] == "fail" and in_wind["value"] < 1.0 and windy["ready"] == "no-go"
    # the windy row's smallest margin is analyze's margin in that wind (it was the launch margin, 1.24)
    assert windy["min_margin_cal"] == windy["wind_margin_cal"] == in_wind["value"] < windy["launch_margin_cal"]
    assert calm["min_margin_cal"] == min(calm["launch_margin_cal"], calm["burnout_margin_cal"],
                                         calm["rail_exit_margin_cal"])
    code, out, _ = run_cli("sweep", design, "--vary", "launch.wind=0:8:2", "--workers", "1")
    header, _, row = out.splitlines()[:3]
    # (the table's margin as analyze's own check row shows it: "0.81", where it printed four figures)
    code, text, _ = run_cli("analyze", design, "--wind", "8")
    said = next(line.split()[2] for line in text.splitlines() if line.strip().startswith("margin_in_wind "))
    assert "wind_margin_cal" in header and said in row.split() and float(said) == pytest.approx(in_wind["value"],
                                                                                                 abs=0.005)


def test_the_sweep_plot_marks_a_go_under_the_margin_and_a_tumble():
    from windtunnel.present.study_plots import WARNED, WIND_LABEL, sweep_figure
    import tomllib
    from windtunnel.studies.vary import parse
    varies = [parse("launch.wind=0:8:3", tomllib.loads(ALPHA.read_text(encoding="utf-8")), str(ALPHA))]
    rows = [{"ready": "go", "verdict": "stable", "min_margin_cal": 1.2, "wind_margin_cal": 1.2},
            {"ready": "go", "verdict": "stable", "min_margin_cal": 0.8, "wind_margin_cal": 0.8},
            {"ready": "no-go", "verdict": "stable", "min_margin_cal": -float("inf"), "wind_margin_cal": None}]
    ax = sweep_figure(varies, [(0,), (1,), (2,)], rows).axes[0]
    assert ax.get_ylabel() == WIND_LABEL
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert WARNED in labels and "tumbles in its wind (no margin)" in labels


def test_batch_of_one_unreadable_file_says_it_could_not_be_analysed(run_cli, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[[component]\n", encoding="utf-8")
    code, _, err = run_cli("batch", bad)
    assert code == 2
    assert err.strip().splitlines()[-1] == ("windtunnel: error: the one file could not be analysed: see the error "
                                            "in the table")


def test_a_vary_of_bare_numbers_says_the_unit_it_read_them_in(run_cli):
    code, _, err = run_cli("sweep", ALPHA, "--vary", "fins[0].span=40:60:3", "--workers", "1", "--json")
    assert code == 0 and "note: --vary fins[0].span 40–60: bare, read in the file's mm" in err
    code, _, err = run_cli("sweep", ALPHA, "--vary", "fins[0].span=40 mm:60 mm:3", "--workers", "1", "--json")
    assert code == 0 and "bare, read in" not in err   # its unit given: nothing to say
    code, _, err = run_cli("sweep", ALPHA, "--vary", "launch.wind=0,8", "--workers", "1", "--json")
    assert code == 0 and "note: --vary launch.wind 0, 8: bare, read in m/s" in err


def test_a_calm_dispersions_ground_plot_is_metres_wide_with_its_landings_over_the_pad(monkeypatch, tmp_path):
    from windtunnel.present import dispersion_plot as plot
    figures = []
    monkeypatch.setattr(plot, "_save", lambda fig, path: figures.append(fig))
    rows = [{"ready": "go", "landing_east": 0.01 * k, "landing_north": -0.01 * k, "apogee_altitude": 414.0,
             "min_margin_cal": 1.2} for k in range(3)]
    plot.dispersion_plot(rows, {}, str(tmp_path / "d.png"), 1.0, "calm")
    ground = figures[0].axes[0]
    figures[0].canvas.draw()
    low, high = ground.get_xlim()
    assert high - low >= 2 * plot.GROUND_HALF_WIDTH - 1e-9   # it was ±0.03 m
    pad = next(line for line in ground.get_lines() if line.get_label() == "pad")
    landings = [c for c in ground.collections if c.get_label() == "landing (go)"]
    assert landings and landings[0].get_zorder() > pad.get_zorder() and pad.get_markerfacecolor() == "none"


def test_a_vary_of_a_misspelt_table_names_the_one_the_design_has(run_cli):
    code, _, err = run_cli("sweep", ALPHA, "--vary", "fin[0].span=30:40:2")
    assert code == 2 and "the design has no fin table; did you mean fins[0].span?" in err
    code, _, err = run_cli("sweep", ALPHA, "--vary", "lanch.wind=0:4:2")   # [launch], which alpha.toml leaves out
    assert code == 2 and "did you mean launch.wind?" in err
