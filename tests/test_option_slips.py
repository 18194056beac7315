"""Options and studies that took a slip in silence: an option given twice (the last won), a bare turbulence or wind
height read otherwise than the design's [launch] reads it, a --dt no method stepped, a wind limit of no wind, a batch
option wrong for every mesh as an error in every row (exit 0), a sweep no variant of which gave a result (exit 0),
--compare of no .ork, and OBJ errors that named no line."""
import json

import pytest

from conftest import EXAMPLES

ALPHA = EXAMPLES / "alpha.toml"
MESH = EXAMPLES.parent / "meshes" / "alpha.stl"


def refused(run_cli, *args) -> str:
    """The one error line of a command that must refuse its input (exit 2, nothing on stdout)."""
    code, out, err = run_cli(*args)
    assert code == 2 and out == "" and "Traceback" not in err, (code, out, err)
    assert len(err.strip().splitlines()) == 1, err
    return err.strip()


@pytest.mark.parametrize("args, option, values", [
    (("analyze", ALPHA, "--cg", "180", "--cg", "200"), "--cg", ("'180'", "'200'")),
    (("analyze", MESH, "--units", "mm", "--units", "cm"), "--units", ("'mm'", "'cm'")),
    (("fly", ALPHA, "--rail", "1 m", "--rail", "2 m"), "--rail", ("'1 m'", "'2 m'")),
    (("fly", ALPHA, "--wind", "3", "--wind", "4"), "--wind", ("'3'", "'4'")),
    (("analyze", ALPHA, "--min-margin", "1", "--min-margin", "2"), "--min-margin", ("'1'", "'2'")),
    (("batch", ALPHA, "-o", "a.csv", "--output", "b.csv"), "-o/--output", ("'a.csv'", "'b.csv'")),   # as typed
    (("analyze", ALPHA, "--motor", "C6-5", "--motor", "C6-7"), "--motor", ("'C6-5'", "'C6-7'")),
])
def test_an_option_of_one_value_given_twice_is_refused_naming_both(run_cli, args, option, values):
    """`--cg 180 --cg 200` read 200 (MARGINAL) in silence: click keeps the last. --motor twice was refused without
    its values."""
    line = refused(run_cli, *args)
    assert f"error: {option}: given twice, {values[0]} and {values[1]}" in line, line


def test_the_same_value_twice_and_options_that_take_several_keep_working(run_cli, tmp_path):
    base = run_cli("analyze", ALPHA, "--json", "--cg", "190")
    assert base[0] == 0, base[2]
    for args in (("--cg", "190", "--cg", "190"), ("--cg", "190", "--mach", "0.3", "--mach=0.30"),
                 ("--cg", "190", "--motor", "C6-5", "--motor", "C6-5"), ("--cg", "190", "--json")):
        code, out, err = run_cli("analyze", ALPHA, "--json", *args)
        assert code == 0 and json.loads(out)["launch"] == json.loads(base[1])["launch"], err
    code, out, err = run_cli("demo", ALPHA, "-o", tmp_path / "p.gif", "--pivot", "100", "--pivot", "200",
                             "--duration", "0.2")
    assert code == 0 and "pivot at 100.0 mm" in out and "pivot at 200.0 mm" in out, err


def test_a_bare_turbulence_below_1_is_read_as_a_fraction_and_said_so(run_cli):
    """`fly --turbulence 0.3` flew 30 % gusts without a word, where dispersion warns of a bare spread it reads as a
    fraction."""
    code, out, err = run_cli("fly", ALPHA, "--wind", "3", "--turbulence", "0.3", "--json")
    percent = run_cli("fly", ALPHA, "--wind", "3", "--turbulence", "30%", "--json")
    assert code == 0 and out == percent[1], err
    assert "warning: --turbulence 0.3 is read as the fraction 30 %; write 30% or 0.3% to say which" in err
    assert "warning" not in percent[2] and "warning" not in run_cli("fly", ALPHA, "--wind", "3", "--turbulence",
                                                                    "10", "--json")[2]


def test_a_time_step_no_method_steps_is_refused(run_cli):
    """`fly --dt 0.01` without --method memo was ignored: the rigid and point methods choose their own steps."""
    line = refused(run_cli, "fly", ALPHA, "--dt", "0.01")
    assert "--dt: is the time step of --method memo's fixed-step recipe; the rigid method" in line
    code, out, err = run_cli("fly", ALPHA, "--dt", "0.01", "--method", "memo", "--json")
    assert code == 0, err


def test_a_bare_wind_height_is_in_the_design_unit_as_its_launch_table_reads_it(run_cli, write_design):
    """`--wind-height 10` in a mm file flew 10 m, where `[launch] wind_height = 10` is refused as 10 mm."""
    from windtunnel.judging.day import wind_height
    line = refused(run_cli, "fly", ALPHA, "--wind", "3", "--wind-height", "10")
    assert 'error: --wind-height: 10 mm is not the height a wind speed is measured at' in line
    assert line.endswith('did you mean "10 m" or "10 ft"?')   # (both fit: the metric file's first)
    in_file = write_design(ALPHA.read_text().replace('file = "Estes_C6.eng"', 'designation = "C6"')
                           + '\n[launch]\nwind = 3\nwind_height = 10\n')
    assert refused(run_cli, "fly", in_file).endswith('did you mean "10 m" or "10 ft"?')
    # a height is read in metres or feet: a bare 200 in the mm file was "did you mean "200 in"?", 5 m
    in_file = write_design(in_file.read_text().replace("wind_height = 10", "wind_height = 200"))
    assert refused(run_cli, "fly", in_file).endswith('did you mean "200 ft"?')
    assert wind_height("10", "m") == 10.0 and wind_height("33", "ft") == pytest.approx(33 * 0.3048)
    assert wind_height("10 m", "mm") == 10.0 and wind_height(None, "mm") is None


@pytest.mark.parametrize("number", ["1000", "5000", "2500"])
def test_a_bare_wind_height_in_range_in_a_mm_file_is_asked_as_one_out_of_range_is(run_cli, write_design, number):
    """`--wind-height 1000` in the mm Alpha flew 1 m (α 14.0° at rail exit, not the 10.2° of 10 m) where a bare
    300 (300 mm) was asked 'did you mean "300 ft"?': a height is given in metres or feet, in range or not. Where
    neither fits, the design's own reading is offered in metres too (a 1 m handheld reading is what it likely means)."""
    line = refused(run_cli, "fly", ALPHA, "--wind", "5", "--wind-height", number)
    metres = float(number) / 1000
    assert line.endswith(f'--wind-height: a bare {number} reads as {number} mm ({metres:.3g} m), the design\'s length '
                         f'unit, but the height a wind speed is measured at is given in metres or feet: give its unit, '
                         f'"{metres:.3g} m" or "{number} mm"'), line
    in_file = write_design(ALPHA.read_text().replace('file = "Estes_C6.eng"', 'designation = "C6"')
                           + f'\n[launch]\nwind = 5\nwind_height = {number}\n')
    assert refused(run_cli, "fly", in_file).endswith(f'launch.wind_height: a bare {number} reads as {number} mm '
                                                     f'({metres:.3g} m), the design\'s length unit, but the height a '
                                                     f'wind speed is measured at is given in metres or feet: give its '
                                                     f'unit, "{metres:.3g} m" or "{number} mm"')
    code, out, err = run_cli("fly", ALPHA, "--wind", "5", "--wind-height", f"{number} mm")
    assert code == 0 and f"at {metres:g} m" in out, err


def test_a_bare_wind_height_in_an_inch_file_that_fits_feet_and_metres_names_both():
    from windtunnel import limits
    asked = limits.bare_height_asked(40, "in", limits.RANGES["wind_height"])
    assert asked.endswith('give its unit, "40 ft" or "40 m" or "40 in"'), asked
    assert limits.bare_height_asked(40, "ft", limits.RANGES["wind_height"]) is None
    assert limits.bare_height_asked(300, "mm", limits.RANGES["wind_height"]) is None   # (the range says it)


def test_a_bare_site_altitude_is_in_feet_in_a_foot_design(run_cli):
    """`--site-altitude 4600` in a foot design flew 4600 m where its `site_altitude = 4600` is 4600 ft."""
    from windtunnel.judging.day import site_altitude
    assert site_altitude("4600", "ft") == pytest.approx(4600 * 0.3048)
    assert site_altitude("1190", "m") == site_altitude("1190 m", "ft") == site_altitude("1190 m", "mm") == 1190.0


def test_a_wind_limit_of_no_wind_is_refused(run_cli):
    """`--wind-limit 0` was taken: "envelope pass 9.4 m/s ≥ 0.0 m/s wind"."""
    for limit in ("0", "0.2 mph"):
        assert "--wind-limit: " in refused(run_cli, "analyze", ALPHA, "--wind-limit", limit)
    assert run_cli("analyze", ALPHA, "--wind-limit", "0.5", "--json")[0] == 0


@pytest.mark.parametrize("option, said", [
    (("--density", "1.24"), "--density: 1.24 kg/m³ is lighter than any solid"),
    (("--material", "PLAA"), "--material: unknown material 'PLAA' (did you mean 'pla'?)"),
    (("--wall=-1 mm",), "--wall: must be > 0"),
])
def test_a_batch_option_wrong_for_every_mesh_is_refused_before_the_batch(run_cli, option, said):
    """Each was an error in every mesh's row, and exit 0."""
    line = refused(run_cli, "batch", MESH, ALPHA, "--workers", "1", *option)
    assert line == f"windtunnel: error: {said}" or line.startswith(f"windtunnel: error: {said}"), line


def test_a_mesh_option_of_a_batch_with_no_mesh_is_refused(run_cli):
    line = refused(run_cli, "batch", ALPHA, "--workers", "1", "--density", "1240")
    assert "--density: applies to mesh input only" in line


def test_a_report_folder_is_made_only_in_a_folder_that_exists(run_cli, tmp_path):
    """`--report-dir nodir2/sub` made both folders in silence, where -o refuses a folder that does not exist."""
    line = refused(run_cli, "batch", ALPHA, "--workers", "1", "--report-dir", tmp_path / "nodir" / "sub")
    assert f"--report-dir: the folder {tmp_path / 'nodir'} does not exist" in line
    assert not (tmp_path / "nodir").exists()
    code, out, err = run_cli("batch", ALPHA, "--workers", "1", "--report-dir", tmp_path / "reports")
    assert code == 0 and (tmp_path / "reports" / "alpha.pdf").is_file(), err


def test_a_sweep_no_variant_of_which_gives_a_result_exits_2_with_the_first_error_and_the_count(run_cli):
    """`--vary launch.rail_length=36,48` (mm: no rail) gave a table of two errors, exit 0: each refusal's words
    name its value, so the rule for a file refused alike did not see them."""
    line = refused(run_cli, "sweep", ALPHA, "--vary", "launch.rail_length=36,48", "--workers", "1")
    assert line.startswith("windtunnel: error: all 2 variants are refused, each for its value; the first: ")
    assert line.endswith('launch.rail_length: 36 mm is not a launch rail or rod (300–10000 mm); did you mean "36 in" '
                         'or "36 cm"?')
    line = refused(run_cli, "sweep", ALPHA, "--vary", "launch.rail_length=36", "--workers", "1")
    assert line.startswith("windtunnel: error: the one variant is refused: ")
    code, out, err = run_cli("sweep", ALPHA, "--vary", "launch.rail_length=36,1000", "--workers", "1", "--json")
    assert code == 0 and [r["error"] is None for r in json.loads(out)["rows"]] == [False, True], err


def test_compare_of_a_design_file_is_refused_as_config_is(run_cli):
    """`analyze x.toml --compare` printed "only for .ork input" and exited 0."""
    line = refused(run_cli, "analyze", ALPHA, "--compare")
    assert line.endswith("--compare: applies to OpenRocket (.ork) files only: it sets OpenRocket's stored CG and "
                         "CP beside ours")


def _obj(tmp_path, lines) -> str:
    path = tmp_path / "bad.obj"
    path.write_text("\n".join(lines) + "\n")
    return str(path)


@pytest.mark.parametrize("lines, said", [
    (["v 0 0 0", "# a comment", "v a b c", "v 0 1 0", "f 1 2 3"], "line 3: a vertex coordinate is not a number: 'a'"),
    (["v 0 0 0", "v 1 0 0", "v 0 1 0", "f 1 2 3", "f 1 2 9"], "line 5: a face refers to vertex 9, but the file has "
                                                              "only 3 vertices"),
    (["v 0 0 0", "v 1 0 0", "v 0 nan 0", "f 1 2 3"], "line 3: vertex 3 has a NaN or infinite coordinate"),
])
def test_an_obj_error_names_its_line(run_cli, tmp_path, lines, said):
    """Every other OBJ error named its line; these named 'v' or 'f' alone."""
    path = _obj(tmp_path, lines)
    assert refused(run_cli, "analyze", path) == f"windtunnel: error: {path}: {said}"
