"""windtunnel sweep: a variant is the user's own design file with one field changed; the grid; bad --vary."""
from __future__ import annotations

import csv
import dataclasses
import io
import json
import os
import re
import time
import tomllib

import numpy as np
import pytest

import windtunnel
from windtunnel.errors import InputError
from windtunnel.inputs import design
from windtunnel.inputs.design.keys import BARE_KIND
from windtunnel.studies import vary

from conftest import EXAMPLES, ROOT

ALPHA = EXAMPLES / "alpha.toml"


def _rows(out: str) -> list[dict]:
    return list(csv.DictReader(io.StringIO(out)))


def _edited(write_design, field_line: str, new_line: str, name: str):
    """alpha.toml as a user would edit it by hand: one line replaced (the independent path)."""
    text = ALPHA.read_text()
    assert text.count(field_line) == 1
    return write_design(text.replace(field_line, new_line), name)   # its motor file: the bundled one


def test_each_variant_is_what_analyze_says_of_the_file_edited_by_hand(run_cli, write_design, tmp_path):
    out_csv = tmp_path / "sweep.csv"
    code, _, err = run_cli("sweep", ALPHA, "--vary", "fins[0].span=30 mm:60 mm:4", "--workers", "1", "-o", out_csv)
    assert code == 0, err
    rows = _rows(out_csv.read_text())
    assert [float(r["fins[0].span_mm"]) for r in rows] == [30.0, 40.0, 50.0, 60.0]
    for row, span in zip(rows, (30, 40, 50, 60)):
        path = _edited(write_design, "span = 50 ", f"span = {span} ", f"span{span}.toml")
        code, out, err = run_cli("analyze", path, "--json")
        assert code == 0, err
        said = json.loads(out)
        assert row["verdict"] == said["verdict"]
        assert float(row["launch_margin_cal"]) == said["launch"]["margin_cal"]
        assert float(row["burnout_margin_cal"]) == said["burnout"]["margin_cal"]
        assert float(row["at_max_q_margin_cal"]) == said["at_max_q"]["margin_cal"]
        assert float(row["rail_exit_margin_cal"]) == said["rail_exit"]["margin_cal"]
        weighed = [said[k]["margin_cal"] for k in ("launch", "burnout", "at_max_mach", "at_max_q")]
        assert float(row["min_margin_cal"]) == min(weighed)
        assert float(row["cp"]) == said["cp"]
        assert float(row["launch_cg"]) == said["launch"]["cg"]
        assert int(row["warning_count"]) == len(said["warnings"])
        assert row["error"] == ""
    # Bigger fins move the CP aft: the margin grows with the span (Barrowman's fin term grows with s).
    margins = [float(r["launch_margin_cal"]) for r in rows]
    assert margins == sorted(margins) and margins[0] < margins[-1]


def test_the_full_grid_last_field_fastest_and_a_motor_list(run_cli):
    code, out, err = run_cli("sweep", ALPHA, "--vary", "fins[0].span=40:50:2", "--vary", "motor.designation=C6-5,D12-5",
                             "--workers", "1", "--json")
    assert code == 0, err
    data = json.loads(out)
    rows = data["rows"]
    assert [(r["fins[0].span_mm"], r["motor.designation"]) for r in rows] == [
        (40, "C6-5"), (40, "D12-5"), (50, "C6-5"), (50, "D12-5")]
    assert [r["variant"] for r in rows] == [0, 1, 2, 3]
    # The heavier D12 moves the launch CG aft: a smaller launch margin than the C6 with the same fins.
    assert rows[1]["launch_margin_cal"] < rows[0]["launch_margin_cal"]
    # The file names its motor by file: varying the designation replaces it, as a user's edit would.
    base = windtunnel.analyze(windtunnel.load(ALPHA))
    assert rows[2]["cp"] == base.aero.cp
    assert rows[2]["launch_margin_cal"] == pytest.approx(base.launch_margin.calibers, rel=1e-3)


def test_an_invalid_variant_gets_its_error_and_the_sweep_goes_on(run_cli, tmp_path):
    out_csv = tmp_path / "s.csv"
    # A span of -20 or 0 mm is refused by the reader (swept tips behind the tail now analyse: issue 11).
    code, out, err = run_cli("sweep", ALPHA, "--vary", "fins[0].span=-20:40:4", "--workers", "1", "-o", out_csv)
    assert code == 0, err
    rows = _rows(out_csv.read_text())
    assert [bool(r["error"]) for r in rows] == [True, True, False, False]
    assert "fins[0].span" in rows[0]["error"] and "must be > 0" in rows[0]["error"]
    assert rows[0]["verdict"] == "" and rows[2]["verdict"] != ""
    assert rows[3]["verdict"] in ("stable", "marginal", "overstable")
    assert "2 with an error" in err


def test_fly_adds_the_flight_of_each_variant(run_cli):
    code, out, err = run_cli("sweep", ALPHA, "--vary", "motor.designation=C6-5,D12-5", "--fly", "--workers", "1",
                             "--json")
    assert code == 0, err
    rows = json.loads(out)["rows"]
    for row, motor in zip(rows, ("C6-5", "D12-5")):
        data = vary.apply(tomllib.loads(ALPHA.read_text()), [vary.parse_path("motor.designation")], [motor])
        rocket = design.from_dict(data, str(ALPHA), base=ALPHA.parent)
        flight = windtunnel.fly(rocket)
        assert row["apogee_altitude"] == flight.apogee.altitude
        assert row["max_speed"] == flight.max_speed
        # The rail exit is analyze's scipy-free RK4 (the flight margins' test uses 2e-3 between the two integrators).
        assert row["rail_exit_speed"] == pytest.approx(flight.rail_exit.speed, rel=1e-3)
    assert rows[1]["apogee_altitude"] > rows[0]["apogee_altitude"]   # twice the impulse flies higher


def test_plots_one_field_and_a_map(run_cli, tmp_path):
    line, grid = tmp_path / "line.png", tmp_path / "map.png"
    code, _, err = run_cli("sweep", ALPHA, "--vary", "fins[0].span=30:60:4", "--vary", "motor.designation=C6-5,D12-5",
                           "--workers", "1", "--plot", line)
    assert code == 0, err
    code, _, err = run_cli("sweep", ALPHA, "--vary", "fins[0].span=20:60:5", "--vary", "fins[0].tip_chord=10:30:3",
                           "--workers", "1", "--plot", grid, "--min-margin", "1.5")
    assert code == 0, err
    for path in (line, grid):
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and path.stat().st_size > 10_000


def test_range_values_units_and_whole_numbers():
    data = {"units": {"length": "mm"}, "component": [{"kind": "nose"}], "fins": [{"span": 50, "count": 3}]}
    v = vary.parse("fins[0].span=1 in:76.2 mm:3", data, "x.toml")
    assert v.numbers == pytest.approx((1.0, 2.0, 3.0), abs=1e-12) and v.unit == "in"   # the stop in the start's unit
    assert v.values[:2] == ("1.0 in", "2.0 in")
    v = vary.parse("fins[0].count=3:5:3", data, "x.toml")
    assert v.values == (3, 4, 5) and all(isinstance(x, int) for x in v.values)
    v = vary.parse("fins[0].span=40.1:40.3:3", data, "x.toml")
    assert v.values[-1] == 40.3   # the ends exactly as given
    assert vary.grid([v, vary.parse("fins[0].count=3,4", data, "x.toml")])[:3] == [(0, 0), (0, 1), (1, 0)]


@pytest.mark.parametrize("spec, said", [
    ("fins[0].span=20 kg:70 kg:5", "span is a length, and kg is not a unit of one"),
    ("fins[0].roll=5 mm:10 mm:2", "roll is an angle, and mm is not a unit of one"),
    ("fins[0].span=0.02:0.07:5", "over 20× from the design's 50 mm; give the unit (0.02–0.07 m is 20–70 mm)"),
    ("mass[0].mass=0.005,0.02", "over 20× from the design's 8 g; give the unit (0.005–0.02 kg is 5–20 g)"),
    ("mass[0].mass=0:0.02:3", "0–0.02 g, over 20× from the design's 8 g; give the unit (0–0.02 kg is 0–20 g)"),
    # a bare number among typed ones: the file's unit or the others'? (it flew 0.02 g, go; "4 cm,6" flew 6 mm)
    ("mass[0].mass=8 g,0.02", "'8 g,0.02' mixes numbers with and without a unit: give each its unit (a bare one is "
                              "read in the file's g, not the others')"),
    ("mass[0].mass=8 g:0.02:2", "'8 g:0.02:2' gives a unit on one end only: give it on both"),
    ("fins[0].span=4 cm,6", "mixes numbers with and without a unit"),
    ("fins[0].span=50 mm,2 in,0.06", "mixes numbers with and without a unit"),
    # a decimal comma reads as the list 1 (mm), 5 cm: both readings named (it said the list's alone)
    ("fins[0].span=1,5 cm", "'1,5 cm': did you mean \"1.5 cm\" (a decimal comma: write a decimal point)? As a list "
                            "it mixes numbers with and without a unit"),
    ("fins[0].span=2 cm,1,5 cm", "did you mean \"2 cm,1.5 cm\""),
    ("fins[0].span=1,500 cm", "'1,500 cm' mixes numbers")])   # (1500 or 1.5: the thousands reading too)
def test_a_unit_of_another_quantity_or_a_bare_slip_is_one_line(run_cli, spec, said):
    """`span=20 kg:70 kg:5` gave five row errors and exit 0; `span=0.02:0.07:5` in a mm file (meant as metres) gave
    five 'unstable' rows of 0.02 mm fins. Both are now one line, exit 2, before any variant is run."""
    code, out, err = run_cli("sweep", ALPHA, "--vary", spec, "--workers", "1")
    assert code == 2 and said in err and len(err.strip().splitlines()) == 1, err


@pytest.mark.parametrize("spec", ["fins[0] .span=30", "fins [0].span=30,40", "fins[0].\tspan=30:40:2"])
def test_a_space_inside_a_field_path_is_one_line_naming_the_path_meant(run_cli, spec):
    """`fins[0] .span=30` was taken, its column named "fins[0] .span_mm"; around the path a space is still fine."""
    code, out, err = run_cli("sweep", ALPHA, "--vary", spec, "--workers", "1")
    assert code == 2 and "has a space inside it" in err and "did you mean fins[0].span?" in err, err
    assert len(err.strip().splitlines()) == 1
    code, out, err = run_cli("sweep", ALPHA, "--vary", " fins[0].span =30", "--workers", "1", "--json")
    assert code == 0 and "fins[0].span_mm" in json.loads(out)["columns"], err


def test_bare_millimetres_in_an_inch_design_are_refused():
    """25.4×, under the first rule's 30×: `span=40:60:3` in an inch design flew 40–60 inch fins on a 1-inch rocket."""
    data = {"units": {"length": "in"}, "component": [{"kind": "nose"}], "fins": [{"span": 1.969}]}
    with pytest.raises(InputError, match=r"over 20× from the design's 1.969 in; give the unit \(\S+ mm is "):
        vary.parse("fins[0].span=40:60:3", data, "x.toml")
    assert vary.parse("fins[0].span=1:3:3", data, "x.toml").unit == "in"


def test_bare_numbers_near_the_designs_value_or_with_no_other_reading_are_taken_as_written():
    data = {"units": {"length": "mm"}, "component": [{"kind": "nose"}], "fins": [{"span": 50, "count": 3}]}
    for spec in ("fins[0].span=2:7:5", "fins[0].span=0.5:1:3", "fins[0].span=20:200:3"):
        assert vary.parse(spec, data, "x.toml").unit == "mm"


def test_bare_numbers_are_in_the_files_unit_and_the_column_says_which(run_cli):
    """alpha.toml is in mm and g: `span=30:50:3` is 30–50 mm, and its column says mm as `30 mm:50 mm:3`'s does
    (it was `fins[0].span`, whose numbers a reader could take for cm or inches). An end without a unit beside one
    with it is refused: `30:5 cm:3` was 30 cm down to 5 cm, then 30 mm; `4 cm,6` read 6 mm where 6 cm was meant."""
    def sweep(spec):
        code, out, err = run_cli("sweep", ALPHA, "--vary", spec, "--workers", "1", "--json")
        assert code == 0, err
        return json.loads(out)
    typed = sweep("fins[0].span=30 mm:50 mm:3")
    for spec in ("fins[0].span=30:5 cm:3", "fins[0].span=30,4 cm,50 mm"):
        code, out, err = run_cli("sweep", ALPHA, "--vary", spec, "--workers", "1")
        assert code == 2 and ("one end only" in err or "mixes numbers with and without a unit" in err), err
    for spec in ("fins[0].span=30:50:3", "fins[0].span=30 mm,4 cm,50 mm"):
        data = sweep(spec)
        assert data["fields"][0]["unit"] == "mm" and "fins[0].span" not in data["columns"], spec
        assert [r["fins[0].span_mm"] for r in data["rows"]] == pytest.approx([30.0, 40.0, 50.0]), spec
        assert [r["launch_margin_cal"] for r in data["rows"]] == [r["launch_margin_cal"] for r in typed["rows"]]


def test_a_list_in_several_units_is_one_numeric_column():
    data = {"units": {"length": "mm", "mass": "g"}, "component": [{"kind": "nose"}], "fins": [{"span": 50}],
            "mass": [{"mass": 8, "position": 100}], "launch": {"wind": 3}}
    v = vary.parse("fins[0].span=30 mm,4 cm,2 in", data, "x.toml")
    assert v.unit == "mm" and v.numbers == pytest.approx((30.0, 40.0, 50.8))
    assert v.values == ("30 mm", "4 cm", "2 in")          # each read by the design reader as typed
    v = vary.parse("mass[0].mass=0.001:0.005:3", data, "x.toml")   # kilograms meant, grams read: the column says g
    assert v.column == "mass[0].mass_g" and v.values == (0.001, 0.003, 0.005)
    assert vary.parse("fins[0].roll=0:30:2", data, "x.toml").column == "fins[0].roll_deg"
    assert vary.parse("launch.wind=2,4", data, "x.toml").column == "launch.wind_m_s"
    assert vary.parse("fins[0].count=3,4", data, "x.toml").column == "fins[0].count"
    with pytest.raises(InputError, match="different quantities"):
        vary.parse("fins[0].span=30 mm,4 g", data, "x.toml")


def test_every_field_the_reader_reads_as_a_quantity_has_its_bare_unit():
    """keys.BARE_KIND names each key the reader reads with ``length(``, ``mass(`` or ``angle(``."""
    inputs = ROOT / "src" / "windtunnel" / "inputs"
    source = "".join(f.read_text() for f in (*sorted((inputs / "design").glob("*.py")), inputs / "design_stages.py"))
    for method, kind in (("length", "length"), ("mass", "mass"), ("angle", "angle")):
        for key in set(re.findall(rf'\.{method}\("(\w+)"', source)):
            assert BARE_KIND.get(key) == kind, key


@pytest.mark.parametrize("spec, words", [
    ("fins[3].span=1:2:3", "no fins[3]"),
    ("fins[0].spam=1:2:3", "has no field 'spam' (did you mean 'span'?"),
    ("fins[0].chord_root=1:2:3", "has no field 'chord_root' (did you mean 'root_chord'?"),   # the words swapped
    ("rocket.span=1:2:3", "no rocket table"),
    ("fins.span=1:2:3", "give an index"),
    ("fins[0].span=30 mm-60 mm", "unknown unit"),
    ("fins[0].span=30 mm:60 mm", "is not a range"),
    ("fins[0].span=a:60 mm:3", "is not a number"),
    ("fins[0].span=30 mm:60 kg:3", "not the same kind"),
    ("fins[0].span=30 mm:60 mm:0", "whole number ≥ 1"),
    ("fins[0].span=30 mm:60 mm:-4", "whole number ≥ 1"),
    ("fins[0].span=30 mm:60 mm:2.5", "whole number ≥ 1"),
    ("fins[0].span", "expected FIELD="),
])
def test_bad_vary_is_one_line_and_exit_2(run_cli, spec, words):
    code, out, err = run_cli("sweep", ALPHA, "--vary", spec, "--workers", "1")
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and err.startswith("windtunnel: error:")
    assert words in err and "--vary" in err


@pytest.mark.parametrize("args, words", [
    (["--workers", "0"], "--workers: 0 is outside"),
    (["--workers", "-2"], "--workers: -2 is outside"),
    (["--workers", "2", "--scheduler", "127.0.0.1:1"], "with --scheduler the cluster's own workers"),
    (["--vary", "fins[0].tip_chord=10:20:1001", "--vary", "fins[0].root_chord=40:60:1001"], "variants in one sweep"),
    (["--vary", "fins[0].span=40:50:3"], "fins[0].span is varied twice"),
    (["--plot", "x.png", "--vary", "fins[0].root_chord=40:60:2", "--vary", "fins[0].tip_chord=10:20:2"],
     "here fins[0].span, fins[0].root_chord, fins[0].tip_chord vary: give the others one value each"),
    (["--plot", "x.png", "--vary", "fins[0].root_chord=40:60:2", "--vary", "motor.designation=C6-5,B6-4"],
     "fins[0].span, fins[0].root_chord (numbers) and motor.designation vary"),
])
def test_bad_engine_and_grid_options_exit_2(run_cli, args, words):
    code, _, err = run_cli("sweep", ALPHA, "--vary", "fins[0].span=30:60:2", *args)
    assert code == 2
    assert len(err.strip().splitlines()) == 1 and words in err


@pytest.fixture
def not_dask():
    """A server on a free port of 127.0.0.1 that speaks something else: ``answer`` bytes to each connection
    (an HTTP 400, as a dashboard or proxy), or nothing at all while it holds it (b"", an idle http.server)."""
    import socket
    import threading

    servers = []

    def start(answer: bytes) -> str:
        server = socket.create_server(("127.0.0.1", 0))
        held = []

        def serve():
            while True:
                try:
                    conn, _ = server.accept()
                except OSError:   # closed by the test's end
                    return
                if answer:
                    conn.sendall(answer)
                    conn.close()
                else:
                    held.append(conn)

        threading.Thread(target=serve, daemon=True).start()
        servers.append((server, held))
        return f"tcp://127.0.0.1:{server.getsockname()[1]}"
    yield start
    for server, held in servers:
        server.close()
        for conn in held:
            conn.close()


@pytest.mark.parametrize("answer, why", [(b"HTTP/1.1 400 Bad Request\r\nconnection: close\r\n\r\n",
                                          "its reply is not Dask's protocol"),
                                         (b"", "no Dask handshake within 2 s")])
@pytest.mark.parametrize("command", [("sweep", ALPHA, "--vary", "fins[0].span=20:40:3"),
                                     ("dispersion", ALPHA, "-n", "4", "--wind", "4±2"), ("batch", ALPHA)])
def test_a_scheduler_that_is_not_dask_is_one_line_within_the_timeout(run_cli, not_dask, answer, why, command):
    """It was a traceback of a 3 EiB allocation (the HTTP reply read as a message's length), or a wait for good."""
    address = not_dask(answer)
    start = time.perf_counter()
    code, _, err = run_cli(*command, "--scheduler", address, "--timeout", "2")
    assert code == 2 and err.strip() == (f"windtunnel: error: --scheduler: {address} answers, but not as a Dask "
                                         f"scheduler ({why})")
    assert time.perf_counter() - start < 10


def test_a_mesh_is_not_swept(run_cli):
    code, _, err = run_cli("sweep", EXAMPLES.parent / "meshes" / "alpha.stl", "--vary", "fins[0].span=1:2:2")
    assert code == 2 and "batch analyses meshes" in err and len(err.strip().splitlines()) == 1


def test_timeout_bounds_the_wait_for_an_unreachable_scheduler(run_cli):
    start = time.perf_counter()
    code, _, err = run_cli("sweep", ALPHA, "--vary", "fins[0].span=30:60:2", "--scheduler", "tcp://127.0.0.1:9",
                           "--timeout", "1")
    assert code == 2 and "cannot reach a Dask scheduler at tcp://127.0.0.1:9 within 1 s" in err
    assert time.perf_counter() - start < 15


def test_the_plot_gives_no_colour_to_a_failed_or_incomplete_variant():
    from windtunnel.present.study_plots import _governing
    rows = [{"verdict": "stable", "min_margin_cal": 1.4}, {"error": "x"},
            {"verdict": "incomplete", "min_margin_cal": 2.0}]
    margin = _governing(rows)
    assert margin[0] == 1.4 and all(m != m for m in margin[1:])


def test_a_bare_rail_length_is_in_the_designs_unit_as_for_analyze(run_cli):
    """alpha.toml is in mm: a bare 36 is 36 mm (refused, "did you mean 36 in"), a bare 1200 is 1.2 m."""
    spec = ("--vary", "fins[0].span=40 mm:50 mm:2", "--workers", "1", "--json")
    code, _, err = run_cli("sweep", ALPHA, *spec, "--rail", "36")
    assert code == 2 and '"36 in"' in err
    bare, metres = (run_cli("sweep", ALPHA, *spec, "--rail", rail) for rail in ("1200", "1.2 m"))
    assert bare[0] == metres[0] == 0, bare[2] + metres[2]
    assert json.loads(bare[1])["rows"] == json.loads(metres[1])["rows"]
    default = json.loads(run_cli("sweep", ALPHA, *spec)[1])["rows"]
    assert default[0]["rail_exit_speed"] < json.loads(bare[1])["rows"][0]["rail_exit_speed"]


def test_a_field_the_reader_would_ignore_is_refused(run_cli):
    """The freeform example's fins are given by their points: a sweep of their span gave one row many times."""
    code, out, err = run_cli("sweep", EXAMPLES / "freeform.toml", "--vary", "fins[0].span=30 mm:60 mm:3",
                             "--workers", "1")
    assert code == 2 and out == "" and "fins[0] is freeform: 'span' applies only to elliptical and trapezoidal" in err


def test_the_terminal_table_says_why_a_variant_is_no_go(run_cli):
    """A D12 in the Alpha's 18 mm mount: `no-go` and nothing more on the terminal (the reason only in the CSV).
    The table shows the failing checks, those analyze gives for the file with that motor."""
    code, out, err = run_cli("sweep", ALPHA, "--vary", "fins[0].span=50 mm:50 mm:1", "--vary",
                             "motor.designation=D12-5", "--workers", "1")
    assert code == 0, err
    header, row = out.splitlines()[:2]
    assert "failed_checks" in header.split()
    code, said, _ = run_cli("analyze", ALPHA, "--motor", "D12-5", "--json")
    failing = [c["name"] for c in json.loads(said)["checks"] if c["status"] == "fail"]
    assert "motor_fit" in failing and f"no-go  {json.loads(said)['verdict']}  {' '.join(failing)}  " in row


def test_a_staged_designs_field_is_pointed_into_its_stages(run_cli):
    code, out, err = run_cli("sweep", EXAMPLES / "two_stage.toml", "--vary", "fins[0].span=30:50:2")
    assert code == 2 and out == "" and "no fins table" in err and "stage[0].fins[0].span" in err
    code, out, err = run_cli("sweep", EXAMPLES / "two_stage.toml", "--vary", "stage[0].fins[0].span=30:50:2",
                             "--workers", "1", "--json")
    assert code == 0, err
    assert json.loads(out)["columns"][1] == "stage[0].fins[0].span_mm"


@pytest.mark.parametrize("command, args", [("sweep", (ALPHA, "--vary", "fins[0].span=40:50:2")),
                                           ("batch", (ALPHA, EXAMPLES / "unstable.toml"))])
def test_o_json_writes_what_json_prints(run_cli, tmp_path, command, args):
    """`-o x.json` was refused ("name the file .csv") while dispersion wrote JSON: it writes --json's document."""
    out = tmp_path / "table.json"
    code, printed, err = run_cli(command, *args, "--workers", "1", "--json", "-o", out)
    assert code == 0, err
    assert out.read_text() == printed and json.loads(printed)["rows"]
    code, _, err = run_cli(command, *args, "-o", tmp_path / "table.xlsx")
    assert code == 2 and "(.csv) or as --json prints it (.json)" in err


def test_a_plot_in_no_image_format_is_refused_before_the_sweep(run_cli, tmp_path):
    """`--plot map.txt` ran the whole sweep, then ended in matplotlib's traceback."""
    code, out, err = run_cli("sweep", ALPHA, "--vary", "fins[0].span=30:50:2", "--plot", tmp_path / "map.txt")
    assert code == 2 and out == "" and "--plot: unknown image format (use .png" in err and len(err.splitlines()) == 1


def test_a_value_quoted_as_in_toml_is_read_as_its_value():
    """The issue's own `fins[0].span="30 mm:60 mm:16"`, typed inside the shell's single quotes, kept its double
    quotes: "the start '"30 mm' is not a number", and motor "C6-5" was no motor."""
    data = {"units": {"length": "mm"}, "component": [{"kind": "nose"}], "fins": [{"span": 50}],
            "motor": {"designation": "C6-5"}}
    plain = vary.parse("fins[0].span=30 mm:60 mm:16", data, "x.toml")
    for spec in ('fins[0].span="30 mm:60 mm:16"', "fins[0].span='30 mm:60 mm:16'", 'fins[0].span="30 mm":"60 mm":16'):
        assert vary.parse(spec, data, "x.toml").values == plain.values, spec
    for spec in ('motor.designation="C6-5","D12-5"', 'motor.designation="C6-5,D12-5"'):
        assert vary.parse(spec, data, "x.toml").values == ("C6-5", "D12-5"), spec


def test_a_text_field_takes_words_that_start_as_numbers_do(run_cli):
    """`motor.designation=1/2A6,A8-3` (Estes' smallest motors) was refused: "'1/2A6' has an unknown unit
    '/2A6'"; a name list of numbers became numbers, which the reader refuses as a name."""
    data = {"name": "x", "component": [{"kind": "nose", "material": "balsa"}], "motor": {"designation": "C6-5"}}
    assert vary.parse("motor.designation=1/2A6,A8-3", data, "x.toml").values == ("1/2A6", "A8-3")
    assert vary.parse("name=1,2.5", data, "x.toml").values == ("1", "2.5")
    assert vary.parse("component[0].material=a:b", data, "x.toml").values == ("a:b",)
    code, out, err = run_cli("sweep", ALPHA, "--vary", "motor.designation=1/2A6,C6-5", "--workers", "1", "--json")
    assert code == 0, err
    rows = json.loads(out)["rows"]
    assert [r["motor.designation"] for r in rows] == ["1/2A6", "C6-5"]
    assert all(r.get("error") is None and r["launch_mass"] > 0 for r in rows)


def test_a_list_item_in_quotes_keeps_its_comma(run_cli, tmp_path):
    """Cesaroni's `O25,000-VM-P` (a catalogue designation with a comma) could not be given in a list: it split into
    "O25" and "000-VM-P". Quoted it is one item; a quote left open is one line, exit 2."""
    data = {"name": "x", "component": [{"kind": "nose", "material": "balsa"}], "motor": {"designation": "C6-5"}}
    assert vary.parse("""motor.designation="O25,000-VM-P",C6-5""", data, "x.toml").values == ("O25,000-VM-P", "C6-5")
    assert vary.parse("name=O'Brien,B", data, "x.toml").values == ("O'Brien", "B")
    code, out, err = run_cli("sweep", ALPHA, "--vary", 'motor.designation="O25,000-VM-P",C6-5', "--workers", "1",
                             "--json")
    assert code == 0, err
    rows = json.loads(out)["rows"]
    assert [r["motor.designation"] for r in rows] == ["O25,000-VM-P", "C6-5"]
    assert "the 1407 mm motor" in rows[0]["error"] and rows[1].get("error") is None   # found: too long for it
    code, out, err = run_cli("sweep", ALPHA, "--vary", 'motor.designation="O25,000-VM-P,C6-5', "--workers", "1")
    assert code == 2 and "a quote in its list is not closed" in err and len(err.strip().splitlines()) == 1


def test_fly_without_a_motor_is_refused_before_the_sweep(run_cli, write_design):
    """Every row's error said "the design has no motor" after the whole sweep had run."""
    from test_design_errors import GOOD
    code, out, err = run_cli("sweep", write_design(GOOD), "--vary", "fins[0].span=30:50:2", "--fly")
    assert code == 2 and out == "" and "--fly: the design has no [motor] table to fly" in err


def test_fly_flies_each_variant_in_its_launch_table_as_fly_does(run_cli, write_design):
    """sweep --fly flew every variant in still air from a 1 m rail: a [launch] wind (or a varied one) was
    ignored, so `launch.wind=2,12 mph` gave two identical apogees. Each row is now what `fly` says of the file
    edited so; --rail still overrides the table's rail, as in fly."""
    path = write_design(ALPHA.read_text() + '\n[launch]\nwind = "3 m/s"\nrail_length = "1.5 m"\n', "windy.toml")
    code, out, err = run_cli("sweep", path, "--vary", 'launch.wind=2 m/s,12 mph', "--fly", "--workers", "1", "--json")
    assert code == 0, err
    rows = json.loads(out)["rows"]
    for row, wind in zip(rows, ("2 m/s", "12 mph")):
        code, said, err = run_cli("fly", path, "--wind", wind, "--json")
        assert code == 0, err
        assert row["apogee_altitude"] == json.loads(said)["flight"]["apogee"]["altitude"]
    assert rows[0]["apogee_altitude"] != rows[1]["apogee_altitude"]
    code, out, _ = run_cli("sweep", path, "--vary", 'launch.wind=2 m/s', "--fly", "--rail", "36 in", "--workers",
                           "1", "--json")
    code, said, _ = run_cli("fly", path, "--wind", "2 m/s", "--rail", "36 in", "--json")
    assert json.loads(out)["rows"][0]["apogee_altitude"] == json.loads(said)["flight"]["apogee"]["altitude"]


def _sweep_figure(run_cli, *specs, min_margin=1.0):
    """The sweep plot of alpha.toml over ``specs`` (a line or a map), from the rows the sweep gives."""
    from windtunnel.present.study_plots import sweep_figure
    args = [a for spec in specs for a in ("--vary", spec)]
    code, out, err = run_cli("sweep", ALPHA, *args, "--min-margin", str(min_margin), "--workers", "1", "--json")
    assert code == 0, err
    data = tomllib.loads(ALPHA.read_text())
    varies = [vary.parse(spec, data, str(ALPHA)) for spec in specs]
    rows = json.loads(out)["rows"]
    return sweep_figure(varies, vary.grid(varies), rows, min_margin, title="Alpha-like"), rows


def test_a_line_plots_caliber_labels_sit_inside_the_axes_clear_of_its_spine(run_cli):
    """The 1-cal and --min-margin labels at the right end of their lines: flush with the right spine, "1 cal"
    read as "1 ca|" (trial 3); each must lie inside the axes, its last letter at least 2 px from the spine."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from windtunnel.present.study_plots import DPI
    fig, _ = _sweep_figure(run_cli, "fins[0].span=30 mm:60 mm:4", min_margin=1.5)
    fig.set_dpi(DPI)   # as saved
    renderer = FigureCanvasAgg(fig).get_renderer()
    fig.draw(renderer)
    ax = fig.axes[0]
    box = ax.get_window_extent(renderer)
    labels = [t for t in ax.texts if "cal" in t.get_text()]
    assert {t.get_text() for t in labels} == {"1 cal", "1.5 cal (--min-margin)"}
    for text in labels:
        extent = text.get_window_extent(renderer)
        assert box.x0 <= extent.x0 and extent.x1 <= box.x1 - 2, (text.get_text(), extent, box)
        assert box.y0 <= extent.y0 and extent.y1 <= box.y1


def test_a_no_go_variant_is_drawn_hollow_on_a_line_plot(run_cli):
    """A D12 (24 mm) does not fit alpha.toml's 18 mm mount: every D12 variant is no-go whatever its margin, and
    its curve must not read as fins that would fly; each no-go point is drawn hollow, each go point filled."""
    fig, rows = _sweep_figure(run_cli, "fins[0].span=30 mm:60 mm:4", "motor.designation=C6-5,D12-5")
    assert all("motor_fit" in r["failed_checks"].split() for r in rows if r["motor.designation"] == "D12-5")
    ax = fig.axes[0]
    hollow = sum(len(line.get_xdata()) for line in ax.lines if line.get_markerfacecolor() == "white")
    assert hollow == sum(r["ready"] == "no-go" for r in rows) > 4
    assert any("no-go" in t.get_text() for t in ax.get_legend().get_texts())


def test_a_launch_field_is_varied_whether_or_not_the_file_writes_it(run_cli, write_design):
    """`--vary launch.rail_length=…` on a file without [launch] was refused ("no launch table"), and on one whose
    [launch] gives only a wind, every other launch field was ("known: wind"). Each variant is now the file with
    the table written by hand, and says what analyze says of that file."""
    code, out, err = run_cli("sweep", ALPHA, "--vary", "launch.rail_length=0.5 m,2 m", "--workers", "1", "--json")
    assert code == 0, err
    rows = json.loads(out)["rows"]
    for row, rail in zip(rows, ("0.5 m", "2 m")):
        path = write_design(ALPHA.read_text() + f'\n[launch]\nrail_length = "{rail}"\n', "rail.toml")
        code, said, err = run_cli("analyze", path, "--json")
        assert code == 0, err
        assert row["rail_exit_speed"] == json.loads(said)["rail_exit"]["speed"]
    assert rows[0]["rail_exit_speed"] < rows[1]["rail_exit_speed"]   # a longer rail, a faster exit
    windy = write_design(ALPHA.read_text() + '\n[launch]\nwind = "4 m/s"\n', "windy.toml")
    code, out, err = run_cli("sweep", windy, "--vary", "launch.wind_from=0,90", "--fly", "--workers", "1", "--json")
    assert code == 0, err
    assert [r["error"] for r in json.loads(out)["rows"]] == [None, None]


def test_a_turbulence_varied_in_percent_is_read_as_the_field_reads_it(run_cli, write_design):
    """'5%,10%' was refused ("unknown unit '%'") though turbulence = "10%" is the documented form."""
    windy = write_design(ALPHA.read_text() + '\n[launch]\nwind = "4 m/s"\n', "windy.toml")
    code, out, err = run_cli("sweep", windy, "--vary", "launch.turbulence=5%,10%", "--fly", "--workers", "1", "--json")
    assert code == 0, err
    rows = json.loads(out)["rows"]
    assert [r["error"] for r in rows] == [None, None] and rows[0]["apogee_altitude"] != rows[1]["apogee_altitude"]


def test_a_turbulence_range_in_percent_gives_the_rows_of_the_files_with_those_percents(run_cli, write_design):
    """"10%:45%:2" was refused "unknown unit '%'", though the warning on a bare fraction range says to write each
    with %. Each row is now the file with that percent; % on a field that is no percentage is refused in one line."""
    windy = ALPHA.read_text() + '\n[launch]\nwind = "4 m/s"\n'
    code, out, err = run_cli("sweep", write_design(windy, "windy.toml"), "--vary", "launch.turbulence=10%:45%:2",
                             "--fly", "--workers", "1", "--json")
    assert code == 0, err
    rows = json.loads(out)["rows"]
    assert [r["launch.turbulence_percent"] for r in rows] == [10, 45]
    for row, percent in zip(rows, ("10%", "45%")):
        path = write_design(windy + f'turbulence = "{percent}"\n', "gusty.toml")
        code, said, err = run_cli("fly", path, "--json")
        assert code == 0, err
        assert row["apogee_altitude"] == pytest.approx(json.loads(said)["flight"]["apogee"]["altitude"], rel=1e-9)
    code, out, err = run_cli("sweep", ALPHA, "--vary", "fins[0].span=10%:45%:2", "--workers", "1")
    assert code == 2 and len(err.strip().splitlines()) == 1 and "span is not a percentage" in err


def test_a_wind_field_varied_in_still_air_without_fly_is_refused(run_cli):
    """Without a wind, launch.turbulence (or wind_from) varied without --fly gave rows all alike, read as "it does
    not matter"."""
    code, out, err = run_cli("sweep", ALPHA, "--vary", "launch.turbulence=0.1,0.3", "--workers", "1")
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert "--vary launch.turbulence: changes only a flight in a wind" in err and "add --fly" in err


def test_without_fly_each_variant_is_checked_and_flown_in_its_wind_as_analyze_does(run_cli, write_design):
    """A sweep's checks flew in still air: launch.wind varied without --fly was refused, and a design's own
    [launch] wind gave no margin in the wind, where analyze gives one. Each row now has analyze's checks of the
    file edited so, its margin in that wind among them."""
    path = write_design(ALPHA.read_text() + '\n[launch]\nwind = "3 m/s"\n', "windy.toml")
    code, out, err = run_cli("sweep", path, "--vary", "launch.wind=3 m/s,25 mph", "--workers", "1", "--json")
    assert code == 0, err
    rows = json.loads(out)["rows"]
    for row, wind in zip(rows, ("3 m/s", "25 mph")):
        code, said, err = run_cli("analyze", path, "--wind", wind, "--json")
        assert code == 0, err
        checks = json.loads(said)["checks"]
        assert row["failed_checks"].split() == [c["name"] for c in checks if c["status"] == "fail"]
        assert row["wind_margin_cal"] == next(c["value"] for c in checks if c["name"] == "margin_in_wind")
    assert "launch_wind" in rows[1]["failed_checks"].split() and rows[0]["wind_margin_cal"] > rows[1]["wind_margin_cal"]


def test_a_map_marks_the_cells_no_go_by_a_check_other_than_the_margin(run_cli):
    """A map over the fins with the D12 coloured every cell by its margin alone: the green right half read as
    fins that fly, though the 24 mm motor fits none of them. Each no-go cell whose margin is met is marked."""
    fig, rows = _sweep_figure(run_cli, "fins[0].span=40 mm:70 mm:4", "fins[0].tip_chord=10 mm:30 mm:3",
                             "motor.designation=D12-5")
    marked = sum(len(line.get_xdata()) for line in fig.axes[0].lines if line.get_marker() == "x")
    expected = sum(r["ready"] == "no-go" and r["min_margin_cal"] >= 1.0 for r in rows)
    assert marked == expected > 0
    assert all("motor_fit" in r["failed_checks"].split() for r in rows)


def test_a_map_ticks_only_the_values_swept_and_keys_a_tumble_in_a_colour_of_its_own(run_cli, tmp_path, monkeypatch):
    """Over winds of 0 and 3 m/s the axis was ticked from -1.5 to 4.5 m/s (a negative wind labelled), and a
    tumbling cell (-inf) had the scale's dark red of a margin below -1 cal, with no entry in the key."""
    from matplotlib.colors import to_hex

    from windtunnel.present import study_plots
    drawn, figure = [], study_plots.sweep_figure
    monkeypatch.setattr(study_plots, "sweep_figure", lambda *a, **k: drawn.append(figure(*a, **k)) or drawn[-1])
    code, _, err = run_cli("sweep", EXAMPLES / "unstable.toml", "--vary", "launch.wind=0 m/s,3 m/s", "--vary",
                           "fins[0].span=10 mm:60 mm:6", "--workers", "1", "-o", tmp_path / "u.csv",
                           "--plot", tmp_path / "u.png")
    assert code == 0, err
    ax = drawn[0].axes[0]
    assert list(ax.get_xticks()) == [0.0, 3.0] and list(ax.get_yticks()) == [10.0, 20.0, 30.0, 40.0, 50.0, 60.0]
    tumbles = sum(row["min_margin_cal"] == "-inf" for row in _rows((tmp_path / "u.csv").read_text()))
    assert tumbles > 0
    keyed = dict(zip((t.get_text() for t in ax.get_legend().get_texts()), ax.get_legend().legend_handles))
    assert to_hex(keyed[study_plots.TUMBLES].get_color()) == study_plots.TUMBLED
    painted = [m for m in ax.collections if to_hex(m.get_cmap()(0.5)) == study_plots.TUMBLED]
    assert len(painted) == 1 and np.ma.count(painted[0].get_array()) == tumbles


def test_a_line_plot_over_motors_draws_points_not_a_line_through_them(run_cli):
    """Over motor.designation the curve joined A8 to D12 as if a motor between them had a margin between."""
    fig, _ = _sweep_figure(run_cli, "motor.designation=B6-4,C6-5,D12-5")
    curves = [line for line in fig.axes[0].lines if len(line.get_xdata()) == 3]
    assert curves and all(line.get_linestyle() == "None" for line in curves)
    fig, _ = _sweep_figure(run_cli, "fins[0].span=30 mm:60 mm:3")
    assert any(line.get_linestyle() == "-" for line in fig.axes[0].lines if len(line.get_xdata()) == 3)


def test_fly_refuses_each_variant_that_fly_refuses_in_its_words(run_cli, write_design):
    """sweep --fly flew a variant `windtunnel fly` refuses (a model not of the whole rocket: its flight is another
    rocket's), its apogee in the table as the rocket's. Each such row now holds fly's own refusal line as its
    error, beside its analysis, and no flight."""
    path = write_design('incomplete = ["its tube fins are not modelled"]\n' + ALPHA.read_text(), "part.toml")
    code, _, refused = run_cli("fly", path)
    assert code == 2
    code, out, err = run_cli("sweep", path, "--vary", "fins[0].span=40 mm,50 mm", "--fly", "--workers", "1", "--json")
    assert code == 0, err
    rows = json.loads(out)["rows"]
    assert len(rows) == 2
    for row in rows:
        assert f"windtunnel: error: {row['error']}" == refused.strip()   # the same rule, the same words
        assert row.get("apogee_altitude") is None and row["verdict"] == "incomplete"


def test_a_studys_assessment_flies_what_analyze_flies():
    """batch and sweep rows (studies.assess) flew the max-Mach flight of a model analyze does not fly (a part
    missing): each now flies exactly when analyze does."""
    from windtunnel.judging import analysis as analyze_command
    from windtunnel.studies.assess import assess
    whole = windtunnel.load(ALPHA)
    part = dataclasses.replace(whole, incomplete=("its tube fins are not modelled",))
    for rocket, flown in ((whole, True), (part, False)):
        ours, analyze_s = assess(rocket), analyze_command.run(rocket, design=ALPHA)
        assert ("max_mach" in ours.extras) is ("max_mach" in analyze_s.extras) is flown


def test_a_variant_analyze_refuses_is_an_error_row_not_a_verdict(run_cli, write_design):
    """mass[0].mass=1000 (grams) in the Alpha made it heavier than its outline full of steel: analyze and batch
    refuse such a file in one line, the sweep gave it margins and a verdict. Its row now holds analyze's line."""
    code, out, err = run_cli("sweep", ALPHA, "--vary", "mass[0].mass=8,1000", "--workers", "1", "--json")
    assert code == 0, err
    rows = json.loads(out)["rows"]
    assert rows[0]["error"] is None and rows[0]["ready"] == "go"
    heavy = write_design(ALPHA.read_text().replace("mass = 8\n", "mass = 1000\n", 1), "heavy.toml")
    code, _, said = run_cli("analyze", heavy)
    assert code == 2 and "more than its outline full of steel" in said
    assert rows[1].get("verdict") in (None, "") and "more than its outline full of steel" in rows[1]["error"]


def test_the_launch_temperature_is_swept_in_any_unit_the_design_takes(run_cli):
    """`--vary launch.temperature="0 °C:30 °C:3"` (or F, K) was "unknown unit", where `--temperature "20 °C"` and a
    design's `temperature = "86 F"` are read. Each row is the design with that temperature, as analyze reads it."""
    def apogees(spec):
        code, out, err = run_cli("sweep", ALPHA, "--vary", spec, "--workers", "1", "--fly", "--json")
        assert code == 0, err
        return [r["apogee_altitude"] for r in json.loads(out)["rows"]]
    celsius = apogees("launch.temperature=0 °C:30 °C:3")
    assert apogees("launch.temperature=273.15 K:303.15 K:3") == pytest.approx(celsius, rel=1e-9)
    assert celsius[0] < celsius[-1]   # warm air is thinner: higher
    assert apogees("launch.temperature=32 F,86 F") == pytest.approx([celsius[0], celsius[-1]], rel=1e-9)
    code, _, err = run_cli("sweep", ALPHA, "--vary", "launch.temperature=0 C:80 F:3")
    assert code == 2 and "give both in one unit" in err


def test_a_file_every_variant_of_which_is_refused_alike_is_one_line_and_exit_2(run_cli, write_design):
    """A design with a fin 2 mm thick written -2: `--vary launch.wind=2,4` gave two rows of the same error and exit
    0. Every variant refused in the same words is the file's error: one line, exit 2. A variant refused for its own
    value still gets its row."""
    broken = write_design(ALPHA.read_text().replace("thickness = 2\n", "thickness = -2\n", 1), "broken.toml")
    code, out, err = run_cli("sweep", broken, "--vary", "launch.wind=2,4", "--workers", "1")
    assert code == 2 and out == "" and err.strip().endswith("fins[0].thickness: must be > 0 (got -2 mm)"), err
    code, out, err = run_cli("sweep", ALPHA, "--vary", "fins[0].thickness=2 mm,-2 mm", "--workers", "1", "--json")
    assert code == 0 and [r["error"] is None for r in json.loads(out)["rows"]] == [True, False], err


# Run in a process of its own: in a test worker, what earlier tests left in the shared caches (let go as this
# chunk fills them) was garbage of theirs, counted as this chunk's (35, 87 objects, in some orders only).
_LETS_GO = """
import gc, sys, tomllib
from pathlib import Path
from windtunnel import geometry
from windtunnel.inputs import design
from windtunnel.studies import vary
from windtunnel.studies.sweep import SweepOptions, run_chunk
ALPHA = Path(sys.argv[1])
text = ALPHA.read_text()
v = vary.parse("fins[0].span=30 mm:60 mm:30", tomllib.loads(text), str(ALPHA))   # lock-step: 24 or more
run_chunk(text, str(ALPHA), (v.path,), list(enumerate((x,) for x in v.values)), SweepOptions())   # warm
spans = [f"{30 + i * 0.999} mm" for i in range(30)]   # others, not seen
gc.collect()
gc.disable()
rows = run_chunk(text, str(ALPHA), (v.path,), list(enumerate((x,) for x in spans)), SweepOptions())
left = gc.collect()
outline = design.from_dict(vary.apply(tomllib.loads(text), [v.steps], [spans[0]]), str(ALPHA),
                           ALPHA.parent).fins[0].planform
print(left, len(rows), sum("error" in row for row in rows), geometry.PLANFORMS_AHEAD.get(outline) is None)
"""


def test_a_chunk_lets_go_of_what_it_kept_with_its_rows():
    """What a chunk keeps on its variants' rockets and vehicles (much of it pointing back at them: reference
    cycles) and the outlines it works out ahead are let go with its rows: nothing is left for the cyclic
    collector alone to free (it would trace every object the chunk made), nor held until the next chunk."""
    import subprocess
    import sys
    done = subprocess.run([sys.executable, "-c", _LETS_GO, str(ALPHA)], capture_output=True, text=True,
                          env={**os.environ, "PYTHONPATH": str(ROOT / "src")}, timeout=300)
    assert done.returncode == 0, done.stderr
    left, rows, errors, outline_let_go = done.stdout.split()
    assert int(left) == 0                                     # nothing for the cyclic collector alone
    assert (int(rows), int(errors)) == (30, 0)
    assert outline_let_go == "True"


def test_a_tumble_in_the_designs_wind_is_minus_inf_in_the_csv_not_an_empty_cell(run_cli, tmp_path):
    """The unstable example in a [launch] wind tumbles (analyze: margin_in_wind fails, "tumbles"); its CSV's
    wind_margin_cal was empty, as a row with no wind is, so a spreadsheet's minimum skipped the worst rows."""
    design = tmp_path / "uw.toml"
    design.write_text((EXAMPLES / "unstable.toml").read_text() + '\n[launch]\nwind = "2 m/s"\n')
    out_csv = tmp_path / "uw.csv"
    code, out, err = run_cli("sweep", design, "--vary", "launch.wind=2 m/s,4 m/s", "--workers", "1", "-o", out_csv)
    assert code == 0, err
    rows = list(csv.DictReader(out_csv.open()))
    assert [r["wind_margin_cal"] for r in rows] == ["-inf", "-inf"]
    assert all("margin_in_wind" in r["failed_checks"].split() for r in rows)
    calm = tmp_path / "calm.csv"   # no wind: no such margin, an empty cell
    code, out, err = run_cli("sweep", EXAMPLES / "unstable.toml", "--vary", "fins[0].span=50 mm,60 mm",
                             "--workers", "1", "-o", calm)
    assert code == 0 and {r.get("wind_margin_cal", "") for r in csv.DictReader(calm.open())} == {""}


def test_a_count_takes_whole_numbers_and_a_stage_its_optional_fields(run_cli):
    """`count=3:4:3` refused 3 and 4 in their rows as "got 3.0" (and 3.5 too); `count=3,4.0` refused 4.0. A range
    of whole steps or a list of whole values now flies them, one that gives 3.5 is one line. `stage[1].separation`
    was refused as no field of the stage when the file leaves it out, though the reader takes it."""
    code, out, err = run_cli("sweep", ALPHA, "--vary", "fins[0].count=3,4.0", "--workers", "1", "--json")
    assert code == 0, err
    rows = json.loads(out)["rows"]
    assert [r.get("error") for r in rows] == [None, None] and rows[0]["cp"] != rows[1]["cp"]
    code, out, err = run_cli("sweep", ALPHA, "--vary", "fins[0].count=3:4:3", "--workers", "1")
    assert code == 2 and "takes whole numbers: '3:4:3' gives 3.5" in err and len(err.strip().splitlines()) == 1
    two = EXAMPLES / "two_stage.toml"
    assert "\nseparation" not in two.read_text()
    code, out, err = run_cli("sweep", two, "--vary", "stage[1].separation=burnout,ejection", "--workers", "1",
                             "--json")
    assert code == 0, err
    assert [r.get("error") for r in json.loads(out)["rows"]] == [None, None]


def test_a_fin_count_is_drawn_as_a_curve_per_count_and_a_sweep_of_no_margin_draws_nothing(run_cli, tmp_path):
    """A span × fin-count sweep was drawn as a map, coloured between 3 and 4 fins (ticks at 2.75 fins); a sweep whose
    every variant failed wrote an empty plot of a −0.04…0.04 axis."""
    from windtunnel.present.study_plots import _layout
    data = tomllib.loads(ALPHA.read_text())
    span, count = (vary.parse(s, data, str(ALPHA)) for s in ("fins[0].span=30 mm:60 mm:4", "fins[0].count=3,4,5"))
    assert _layout([span, count]) == ("line", [0, 1]) and _layout([count, span]) == ("line", [1, 0])
    root = vary.parse("fins[0].root_chord=40 mm:60 mm:3", data, str(ALPHA))
    assert _layout([span, root])[0] == "map"
    from windtunnel.present.study_plots import sweep_figure   # a count along the axis: whole ticks only
    rows = [{"verdict": "stable", "ready": "go", "min_margin_cal": 1.5 + 0.1 * k} for k in range(3)]
    ax = sweep_figure([count], [(k,) for k in range(3)], rows).axes[0]
    assert all(float(t).is_integer() for t in ax.get_xticks() if 3 <= t <= 5)
    plot = tmp_path / "none.png"   # every variant refused: the sweep itself is (exit 2), and draws nothing
    code, out, err = run_cli("sweep", ALPHA, "--vary", "fins[0].position=500 mm,600 mm", "--plot", plot,
                             "--workers", "1")
    assert code == 2 and not plot.exists() and "all 2 variants are refused, each for its value" in err
    text = ALPHA.read_text()   # every variant incomplete (six fins sharing three places with the three): no plot
    fins = re.search(r"\[\[fins\]\].*?(?=\n\[)", text, re.S).group(0)
    shared = tmp_path / "shared.toml"
    shared.write_text(text.replace(fins, fins + "\n\n" + fins.replace("count = 3", "count = 6"))
                      .replace('file = "Estes_C6.eng"', 'designation = "C6"'))
    code, out, err = run_cli("sweep", shared, "--vary", "mass[0].mass=8,9", "--plot", plot, "--workers", "1")
    assert code == 0 and not plot.exists() and "no plot written" in err and out.count("incomplete") >= 2, err


def test_a_freeform_fins_points_are_said_to_be_a_list_not_a_table(run_cli):
    code, out, err = run_cli("sweep", EXAMPLES / "freeform.toml", "--vary", "fins[0].points=1,2", "--workers", "1")
    assert code == 2 and "is a list of numbers, which --vary cannot set" in err and "table" not in err

def test_a_boattail_narrower_than_its_motor_is_no_go_in_every_row_it_is(run_cli):
    """The Big Von Karman's boattail swept down to 1 cm: every row was `go stable`, though its 29 mm G80 sits
    5 cm into it, 1 cm wide at its aft end. A row whose boattail is narrower inside than the motor is no-go by
    motor_fit; the bundled 3.4 cm one (2.99 cm inside) fits."""
    code, out, err = run_cli("sweep", EXAMPLES / "big_vonkarman.toml", "--vary", "component[2].aft_diameter=1:3.4:4",
                             "--json", "--workers", "1")
    assert code == 0, err
    rows = json.loads(out)["rows"]
    ready = {round(r["component[2].aft_diameter_cm"], 1): (r["ready"], r["failed_checks"].split()) for r in rows}
    assert ready == {1.0: ("no-go", ["motor_fit"]), 1.8: ("no-go", ["motor_fit"]), 2.6: ("no-go", ["motor_fit"]),
                     3.4: ("go", [])}


def test_a_line_plot_keys_a_curve_of_errors_only_and_one_hidden_under_its_twin(run_cli):
    """X99-9 (no such motor: every row an error) had a key entry and no curve; C6-7's margins, the same as C6-5's,
    hid them with no word. Now the errors are said in the key and drawn as nothing, and a twin names the hidden."""
    fig, rows = _sweep_figure(run_cli, "fins[0].span=30 mm:60 mm:3", "motor.designation=C6-5,X99-9,C6-7")
    assert all(r["error"] for r in rows if r["motor.designation"] == "X99-9")
    said = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert "motor.designation = X99-9 (every row an error: see the table)" in said
    assert "motor.designation = C6-7 (the same as motor.designation = C6-5, drawn over it)" in said
    assert "motor.designation = C6-5" in said


def test_a_map_s_key_sits_below_its_axes_clear_of_the_cells(run_cli):
    """A 2-field map's key sat in its top-left corner, over the cells there."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    fig, _ = _sweep_figure(run_cli, "fins[0].span=40 mm:70 mm:4", "fins[0].tip_chord=10 mm:30 mm:3",
                           "motor.designation=D12-5")
    renderer = FigureCanvasAgg(fig).get_renderer()
    fig.draw(renderer)
    ax = fig.axes[0]
    key, box = ax.get_legend().get_window_extent(renderer), ax.get_window_extent(renderer)
    assert key.y1 <= box.y0 and fig.bbox.y0 <= key.y0   # under the axes, inside the figure
