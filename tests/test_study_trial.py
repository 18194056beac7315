"""What a club designer, a contest organiser and a flyer stumbled on trying sweep, batch and dispersion on a
fresh clone (trial 3): each test fails on the code they tried."""
from __future__ import annotations

import pytest

from conftest import EXAMPLES

ALPHA = EXAMPLES / "alpha.toml"


@pytest.mark.parametrize("command", [
    ["sweep", ALPHA, "--vary", "fins[0].span=30 mm:60 mm:2"],
    ["batch", ALPHA],
    ["dispersion", ALPHA, "-n", "2"],
])
def test_a_max_margin_not_above_the_min_margin_is_refused_as_analyze_refuses_it(run_cli, command):
    """`--min-margin 1.5 --max-margin 1` ran every study, and a 1.6-caliber variant came out "go, overstable":
    analyze refuses the band; so do the studies, before any variant runs."""
    code, said, err = run_cli("analyze", ALPHA, "--min-margin", "1.5", "--max-margin", "1")
    assert code == 2
    code, out, err2 = run_cli(*command, "--min-margin", "1.5", "--max-margin", "1", "--workers", "1")
    assert code == 2 and out == "" and err2 == err and len(err2.strip().splitlines()) == 1


def test_a_dispersion_says_what_it_holds_fixed_and_when_every_flight_is_the_same(run_cli):
    """`dispersion --wind 4` (no ±: a fixed 4 m/s, a bare speed in m/s as fly reads it) printed "uncertain:
    nothing" and percentiles all alike, with no word of the wind it flew in: the summary now names the fixed
    inputs as read, and says when nothing varies."""
    import json
    code, out, err = run_cli("dispersion", ALPHA, "-n", "2", "--wind", "4", "--workers", "1")
    assert code == 0, err
    assert "fixed: wind 4 m/s from 270°, rail 0° from the vertical" in out
    assert "every flight is the same" in out
    code, doc, _ = run_cli("dispersion", ALPHA, "-n", "2", "--wind", "4", "--workers", "1", "--json")
    assert [row["wind_speed"] for row in json.loads(doc)["rows"]] == [4.0, 4.0]   # what the line says was flown
    code, out, err = run_cli("dispersion", ALPHA, "-n", "2", "--wind", "4 m/s±2", "--angle", "5", "--workers", "1")
    assert code == 0, err
    assert "fixed: wind from 270°, rail 5° from the vertical" in out and "every flight is the same" not in out


def test_the_readmes_first_sweep_gives_the_fin_spans_it_states(run_cli):
    """The README's first sweep asked for 1.5 calibers without --min-margin: run as written, its first `go` was at
    25 and 35 mm (1 caliber), not the 35 and 45 mm it stated. Its command, as the README writes it, must give
    the spans its sentence states."""
    import re
    import shlex

    from conftest import ROOT
    readme = (ROOT / "README.md").read_text()
    line = next(ln for ln in readme.splitlines() if ln.startswith("windtunnel sweep examples/alpha.toml")
                and "B6-4,C6-5" in ln)
    stated = re.search(r"first\s+`go` is at (\d+) mm with the B6 and (\d+) mm with the C6", readme)
    args = shlex.split(line)[2:]
    args[0] = str(ROOT / args[0])
    code, out, err = run_cli("sweep", *args, "--workers", "1", "--json")
    assert code == 0, err
    rows = __import__("json").loads(out)["rows"]
    first = {m: min(r["fins[0].span_mm"] for r in rows if r["motor.designation"] == m and r["ready"] == "go")
             for m in ("B6-4", "C6-5")}
    assert stated and first == {"B6-4": float(stated.group(1)), "C6-5": float(stated.group(2))}


def test_a_dispersion_of_flights_that_tumble_says_so_rather_than_nan(run_cli, tmp_path):
    """Every flight of the unstable example tumbles (analyze --wind: margin_in_wind "tumbles"): its smallest
    margin printed "nan nan nan" and its histogram was an empty panel with a broken axis. Now the percentiles
    say "tumbles", and the panel says every flight tumbled."""
    unstable = EXAMPLES / "unstable.toml"
    code, said, _ = run_cli("analyze", unstable, "--wind", "4 m/s", "--json")
    assert next(c for c in __import__("json").loads(said)["checks"]
                if c["name"] == "margin_in_wind")["value_text"] == "tumbles"
    code, out, err = run_cli("dispersion", unstable, "-n", "3", "--wind", "4 m/s±1", "--workers", "1",
                             "--plot", tmp_path / "d.png")
    assert code == 0, err
    line = next(x for x in out.splitlines() if x.strip().startswith("smallest margin"))
    assert line.split()[-3:] == ["tumbles"] * 3 and "nan" not in out


def test_a_percentile_next_to_a_tumble_is_a_samples_own_margin():
    """Interpolating between two -inf margins gave NaN; with tumbles each percentile is a sample's value."""
    import math

    from windtunnel.studies.dispersion_summary import _percentiles
    margins = [-math.inf] * 3 + [0.5 + 0.1 * i for i in range(17)]   # 3 of 20 tumbled
    p = _percentiles(margins)
    assert p["p5"] == -math.inf and p["p50"] in margins and p["p95"] in margins
    assert _percentiles([1.0, 2.0, 3.0])["p50"] == 2.0   # no tumble: as before (linear)


def test_the_margin_panel_counts_the_flights_that_tumbled(tmp_path, monkeypatch):
    import math

    from windtunnel.present import dispersion_plot as dp
    shown = {}
    monkeypatch.setattr(dp, "_save", lambda fig, path: shown.setdefault("fig", fig))
    rows = [{"landing_east": 10.0 * i, "landing_north": 0.0, "ready": "no-go", "apogee_altitude": 20.0 + i,
             "min_margin_cal": -math.inf} for i in range(4)]
    dp.dispersion_plot(rows, {"percentiles": {}}, str(tmp_path / "x.png"), 1.0, "t")
    ground, _, margin = shown["fig"].axes
    assert any(t.get_text() == "every flight tumbled (4)" for t in margin.texts)
    assert "landing (go)" not in [t.get_text() for t in ground.get_legend().get_texts()]   # none is go


def test_an_ork_to_sweep_is_pointed_to_the_export_that_makes_it_a_design_file(run_cli, tmp_path, monkeypatch):
    """`sweep rocket.ork` said only "sweep varies a design file; batch analyses .ork files": the way there,
    export, was not named. The command it names works, and what it writes sweeps."""
    import re
    import shlex
    import shutil

    from conftest import ROOT
    ork = tmp_path / "simple.ork"
    shutil.copy(ROOT / "tests" / "data" / "ork" / "a-simple-model-rocket.ork", ork)
    monkeypatch.chdir(tmp_path)
    code, out, err = run_cli("sweep", "simple.ork", "--vary", "fins[0].span=20 mm:40 mm:2")
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    named = re.search(r"\((windtunnel export [^)]*)\)", err).group(1)
    code, _, err = run_cli(*shlex.split(named)[1:])
    assert code == 0, err
    code, out, err = run_cli("sweep", "simple.toml", "--vary", "fins[0].span=20 mm:40 mm:2", "--workers", "1")
    assert code == 0 and "error" in out.splitlines()[0] and len(out.splitlines()) == 3, err


def test_every_check_a_study_row_names_is_in_the_readmes_table(run_cli, tmp_path):
    """A contest organiser's CSV said `failed_checks: coverage` or `motor_fit envelope` with no word anywhere of
    what each name means. Every name these batches and a dispersion give is in the README's table."""
    import csv
    import json
    import re

    from conftest import ROOT
    readme = (ROOT / "README.md").read_text()
    table = readme[readme.index("| name | fails when |"):]
    table = table[:table.index("\n\n")]
    listed = {n for row in table.splitlines()[2:] for n in re.findall(r"`([a-z_0-9]+)`", row.split("|")[1])}
    d12 = tmp_path / "d12.toml"
    d12.write_text(ALPHA.read_text().replace('file = "Estes_C6.eng"', 'designation = "D12-5"'))
    out = tmp_path / "b.csv"
    code, _, err = run_cli("batch", EXAMPLES, ROOT / "meshes" / "alpha.stl", d12,
                           ROOT / "tests" / "data" / "ork" / "a-simple-model-rocket.ork", "--workers", "1", "-o", out)
    assert code == 0, err
    named = {n for row in csv.DictReader(out.open()) for n in row["failed_checks"].split()}
    code, doc, err = run_cli("dispersion", EXAMPLES / "unstable.toml", "-n", "2", "--wind", "4 m/s", "--workers", "1",
                             "--json")
    named |= set(json.loads(doc)["summary"]["p_fail"])
    assert {"coverage", "motor_fit", "margin_in_wind", "margin_launch"} <= named
    assert named <= listed, named - listed


def test_a_bare_relative_spread_of_one_is_one_percent():
    """`--cd ±1` was read as the fraction 1 (100 %) and refused, while ±1.5 was 1.5 %: a bare spread of 1 or more
    is a percentage (a 1σ of 100 % is no build tolerance); below 1 it is a fraction, and the refusal of one out
    of range says how to write half a percent."""
    from windtunnel.errors import InputError
    from windtunnel.studies.uncertain import fraction
    assert fraction("±1", "--cd") == fraction("±1%", "--cd")
    assert fraction("±1", "--cd").sigma == pytest.approx(0.01)
    assert fraction("±0.05", "--cd") == fraction("±5%", "--cd")   # as before: a fraction
    with pytest.raises(InputError, match=r"write ±0\.5% for 0\.5 %"):
        fraction("±0.5", "--cd")
